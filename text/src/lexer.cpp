#include "rubicon/text/lexer.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <utility>

namespace rubicon::text {

std::string_view describe(TokenKind kind) {
    switch (kind) {
        case TokenKind::end: return "end of input";
        case TokenKind::number: return "a number";
        case TokenKind::identifier: return "a name";
        case TokenKind::plus: return "'+'";
        case TokenKind::minus: return "'-'";
        case TokenKind::star: return "'*'";
        case TokenKind::slash: return "'/'";
        case TokenKind::left_paren: return "'('";
        case TokenKind::right_paren: return "')'";
        case TokenKind::left_brace: return "'{'";
        case TokenKind::right_brace: return "'}'";
        case TokenKind::comma: return "','";
        case TokenKind::semicolon: return "';'";
        case TokenKind::colon: return "':'";
        case TokenKind::arrow: return "'<-'";
        case TokenKind::equals: return "'='";
        case TokenKind::invalid: return "an invalid character";
    }
    return "a token";
}

namespace {

constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kGreek{
    {{"\u03b8", "theta"}, {"\u03c8", "psi"}, {"\u03d5", "phi"}, {"\u03c6", "phi"}}};

// Length in bytes of a Greek parameter letter at the start of s, or 0.
std::size_t greekAt(std::string_view s) {
    for (const auto& [letter, ascii] : kGreek)
        if (s.substr(0, letter.size()) == letter) return letter.size();
    return 0;
}

bool isIdentifierStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentifierPart(char c) { return isIdentifierStart(c) || isDigit(c) || c == '.'; }

class Scanner {
public:
    Scanner(std::string_view text, const SourceLocation& start, Diagnostics& d)
        : text_(text), line_(start.line), column_(start.column), source_(start.source), diagnostics_(d) {}

    std::vector<Token> run() {
        std::vector<Token> tokens;
        for (;;) {
            skipSpaceAndComments();
            Token t = scan();
            const bool done = t.kind == TokenKind::end;
            if (t.kind != TokenKind::invalid) tokens.push_back(std::move(t));
            if (done) return tokens;
        }
    }

private:
    SourceLocation here(std::uint32_t length = 1) const { return SourceLocation{source_, line_, column_, length}; }

    void advance(std::size_t bytes) {
        for (std::size_t i = 0; i < bytes && pos_ < text_.size(); ++i, ++pos_) {
            const unsigned char c = static_cast<unsigned char>(text_[pos_]);
            if (c == '\n') {
                ++line_;
                column_ = 1;
            } else if ((c & 0xC0u) != 0x80u) {
                ++column_;
            }
        }
    }
    std::string_view rest() const { return text_.substr(pos_); }

    void skipSpaceAndComments() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                advance(1);
            } else if (c == '#' || rest().substr(0, 2) == "//") {
                while (pos_ < text_.size() && text_[pos_] != '\n') advance(1);
            } else {
                return;
            }
        }
    }

    Token make(TokenKind kind, std::size_t bytes) {
        Token t;
        t.kind = kind;
        t.raw = text_.substr(pos_, bytes);
        t.where = here(codePointCount(t.raw));
        advance(bytes);
        return t;
    }

    Token scan() {
        if (pos_ >= text_.size()) {
            Token t;
            t.where = here();
            return t;
        }
        const std::string_view r = rest();
        const char c = r[0];
        if (isDigit(c) || (c == '.' && r.size() > 1 && isDigit(r[1]))) return number();
        if (isIdentifierStart(c) || greekAt(r) > 0) return identifier();
        if (r.substr(0, 2) == "<-") return make(TokenKind::arrow, 2);
        if (r.substr(0, 3) == "\u2190") return make(TokenKind::arrow, 3);
        switch (c) {
            case '+': return make(TokenKind::plus, 1);
            case '-': return make(TokenKind::minus, 1);
            case '*': return make(TokenKind::star, 1);
            case '/': return make(TokenKind::slash, 1);
            case '(': return make(TokenKind::left_paren, 1);
            case ')': return make(TokenKind::right_paren, 1);
            case '{': return make(TokenKind::left_brace, 1);
            case '}': return make(TokenKind::right_brace, 1);
            case ',': return make(TokenKind::comma, 1);
            case ';': return make(TokenKind::semicolon, 1);
            case ':': return make(TokenKind::colon, 1);
            case '=': return make(TokenKind::equals, 1);
            default: break;
        }
        // One code point that starts no token.
        std::size_t bytes = 1;
        while (bytes < r.size() && (static_cast<unsigned char>(r[bytes]) & 0xC0u) == 0x80u) ++bytes;
        Token bad = make(TokenKind::invalid, bytes);
        const unsigned char first = static_cast<unsigned char>(c);
        if (first < 0x20 || first == 0x7f) diagnostics_.error(bad.where, fmt::format("unexpected control character 0x{:02x}", first));
        else diagnostics_.error(bad.where, fmt::format("unexpected character '{}'", bad.raw));
        return bad;
    }

    Token identifier() {
        std::size_t length = 0;
        const std::string_view r = rest();
        while (length < r.size()) {
            if (isIdentifierPart(r[length])) {
                ++length;
            } else if (std::size_t g = greekAt(r.substr(length)); g > 0) {
                length += g;
            } else {
                break;
            }
        }
        Token t = make(TokenKind::identifier, length);
        t.name = canonicalName(t.raw);
        return t;
    }

    Token number() {
        const std::string_view r = rest();
        std::size_t length = 0;
        while (length < r.size() && isDigit(r[length])) ++length;
        if (length < r.size() && r[length] == '.') {
            ++length;
            while (length < r.size() && isDigit(r[length])) ++length;
        }
        if (length < r.size() && (r[length] == 'e' || r[length] == 'E')) {
            std::size_t e = length + 1;
            if (e < r.size() && (r[e] == '+' || r[e] == '-')) ++e;
            if (e < r.size() && isDigit(r[e])) {
                length = e;
                while (length < r.size() && isDigit(r[length])) ++length;
            }
        }
        Token t = make(TokenKind::number, length);
        double value = 0.0;
        const auto result = std::from_chars(t.raw.data(), t.raw.data() + t.raw.size(), value);
        if (result.ec != std::errc() || result.ptr != t.raw.data() + t.raw.size()) {
            diagnostics_.error(t.where, fmt::format("number '{}' is out of range", t.raw));
            value = 0.0;
        }
        t.value = value;
        unitSuffix(t);
        return t;
    }

    // A unit directly after a number, on the same line: "30 cm", "30cm", "90°", "90 deg".
    // A name followed by '(' is a function call, not a unit ("min(" is never minutes).
    void unitSuffix(Token& t) {
        std::size_t skip = 0;
        const std::string_view r = rest();
        while (skip < r.size() && (r[skip] == ' ' || r[skip] == '\t')) ++skip;
        const std::string_view after = r.substr(skip);
        std::size_t length = 0;
        if (after.substr(0, 2) == "\u00b0") {
            length = 2;
        } else {
            while (length < after.size() && (isIdentifierStart(after[length]) || isDigit(after[length]))) ++length;
            if (length == 0 || !isIdentifierStart(after[0])) return;
        }
        std::optional<units::Unit> unit = units::findUnit(after.substr(0, length));
        if (!unit) return;
        std::size_t next = length;
        while (next < after.size() && (after[next] == ' ' || after[next] == '\t')) ++next;
        if (next < after.size() && after[next] == '(') return;
        advance(skip);
        t.unit = unit;
        t.value *= unit->toSi;
        const std::size_t startByte = static_cast<std::size_t>(t.raw.data() - text_.data());
        advance(length);
        t.raw = text_.substr(startByte, pos_ - startByte);
        t.where.length = codePointCount(t.raw);
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::uint32_t line_;
    std::uint32_t column_;
    std::shared_ptr<const SourceText> source_;
    Diagnostics& diagnostics_;
};

}  // namespace

std::string canonicalName(std::string_view identifier) {
    std::string out;
    out.reserve(identifier.size() + 8);
    for (std::size_t i = 0; i < identifier.size();) {
        bool replaced = false;
        for (const auto& [letter, ascii] : kGreek) {
            if (identifier.substr(i, letter.size()) == letter) {
                out += ascii;
                i += letter.size();
                replaced = true;
                break;
            }
        }
        if (!replaced) out += identifier[i++];
    }
    return out;
}

std::vector<Token> tokenize(std::string_view text, const SourceLocation& start, Diagnostics& diagnostics) {
    SourceLocation origin = start;
    if (origin.line == 0) origin.line = 1;
    if (origin.column == 0) origin.column = 1;
    return Scanner(text, origin, diagnostics).run();
}

TokenStream::TokenStream(std::vector<Token> tokens, Diagnostics& diagnostics) : tokens_(std::move(tokens)), diagnostics_(diagnostics) {
    if (tokens_.empty() || tokens_.back().kind != TokenKind::end) tokens_.push_back(Token{});
}

const Token& TokenStream::peek(std::size_t ahead) const { return tokens_[std::min(index_ + ahead, tokens_.size() - 1)]; }

const Token& TokenStream::next() {
    const Token& t = tokens_[index_];
    if (index_ + 1 < tokens_.size()) ++index_;
    return t;
}

bool TokenStream::accept(TokenKind kind) {
    if (!at(kind)) return false;
    next();
    return true;
}

const Token* TokenStream::expect(TokenKind kind, std::string_view what) {
    if (at(kind)) return &next();
    diagnostics_.error(peek().where, fmt::format("expected {}, found {}", what, quoted(peek())));
    return nullptr;
}

std::string quoted(const Token& token) {
    if (token.kind == TokenKind::end) return "end of input";
    return fmt::format("'{}'", token.raw);
}

}  // namespace rubicon::text
