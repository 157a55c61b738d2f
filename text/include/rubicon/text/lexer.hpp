#pragma once
// The lexer shared by rubicon's small languages: motion rules and transforms in robot files, and
// the motion language of behaviour scripts. Tokens keep their place in the file.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/units.hpp"

namespace rubicon::text {

enum class TokenKind : std::uint8_t {
    end,
    number,      // 30, 0.25, 1e-3, optionally followed by a unit: 30 cm, 90°
    identifier,  // x, tool.theta, x_step, θ (Greek letters read as theta, psi, phi)
    plus,
    minus,
    star,
    slash,
    left_paren,
    right_paren,
    left_brace,
    right_brace,
    comma,
    semicolon,
    colon,
    arrow,   // <- or ←
    equals,  // =
    invalid,
};

std::string_view describe(TokenKind kind);

struct Token {
    TokenKind kind = TokenKind::end;
    std::string_view raw;             // the token's text as written
    std::string name;                 // identifiers: with Greek letters spelled in ASCII
    double value = 0.0;               // numbers: in SI when a unit is given, else as written
    std::optional<units::Unit> unit;  // numbers: the unit written after them
    SourceLocation where;
};

// Splits `text` into tokens. `start` is where text begins in its file (line and column of its
// first character); comments (# or // to the end of the line) are skipped. Errors (a stray
// character, a number too large) are reported and the lexer goes on.
std::vector<Token> tokenize(std::string_view text, const SourceLocation& start, Diagnostics& diagnostics);

// The ASCII spelling of an identifier: θ -> theta, ψ -> psi, ϕ and φ -> phi.
std::string canonicalName(std::string_view identifier);

// A cursor over tokens for recursive-descent parsers.
class TokenStream {
public:
    TokenStream(std::vector<Token> tokens, Diagnostics& diagnostics);
    const Token& peek(std::size_t ahead = 0) const;
    const Token& next();
    bool at(TokenKind kind) const { return peek().kind == kind; }
    bool accept(TokenKind kind);
    // Consumes a token of the kind, or reports "expected <what>, found <token>" and returns null.
    const Token* expect(TokenKind kind, std::string_view what);
    Diagnostics& diagnostics() { return diagnostics_; }
    std::size_t position() const { return index_; }
    void seek(std::size_t position) { index_ = position; }

private:
    std::vector<Token> tokens_;
    std::size_t index_ = 0;
    Diagnostics& diagnostics_;
};

// "'foo'" for a token in messages, "end of input" at the end.
std::string quoted(const Token& token);

}  // namespace rubicon::text
