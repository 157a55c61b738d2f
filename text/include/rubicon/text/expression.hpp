#pragma once
// Arithmetic expressions with units: the syntax tree shared by rubicon's small languages, its
// parser, and a compiler that checks dimensions and produces engine::Expression programs.
//
//   expression := term (('+' | '-') term)*
//   term       := unary (('*' | '/') unary)*
//   unary      := '-' unary | primary
//   primary    := number [unit] | name | name '(' [expression (',' expression)*] ')' | '(' expression ')'
//
// A number without a unit takes the file's default unit for the dimension its context needs:
// in `z + 30` the 30 is a length (metres unless the file says otherwise), in `sin(30)` an angle.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/engine/expression.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/text/lexer.hpp"

namespace rubicon::text {

struct ExprNode {
    enum class Kind : std::uint8_t { number, name, negate, add, subtract, multiply, divide, call };
    Kind kind = Kind::number;
    double value = 0.0;  // numbers: SI when hasUnit, else as written
    bool hasUnit = false;
    units::Dimension unitDimension;
    std::string name;  // names and called functions, ASCII spelling
    std::vector<ExprNode> children;
    SourceLocation where;
};

// Deeper nesting than this is refused (it protects the parser's stack from hostile input).
inline constexpr int kMaxExpressionDepth = 48;

// Parses one expression at the stream's position; reports errors and returns nothing on failure.
std::optional<ExprNode> parseExpression(TokenStream& tokens);

// What a name in an expression stands for.
struct NameBinding {
    std::uint32_t slot = 0;
    units::Dimension dimension;
    std::optional<double> constant;  // a named constant (a robot file's dimension): its SI value, and no slot

    NameBinding() = default;
    NameBinding(std::uint32_t slotIndex, units::Dimension of) : slot(slotIndex), dimension(of) {}
    static NameBinding constantValue(double value, units::Dimension of) {
        NameBinding b(0, of);
        b.constant = value;
        return b;
    }
};

// Named constants a file declares, which its quantities, shapes and transforms may use: a robot
// file's dimensions (docs/robot-files.md, "Dimensions").
struct NamedConstant {
    std::string name;
    double value = 0.0;  // SI
    units::Dimension dimension;
};
using Constants = std::vector<NamedConstant>;
const NamedConstant* findConstant(const Constants& constants, std::string_view name);

// Resolves names; reports its own errors (unknown, ambiguous) and returns nothing for them.
using NameResolver = std::function<std::optional<NameBinding>(const ExprNode& name, Diagnostics& diagnostics)>;
// Resolves the constants' names (it keeps a reference to them), and refuses every other name.
NameResolver constantResolver(const Constants& constants);

// Calls a language resolves to a value slot (the motion language's goal(p), min(p), var(p) ...).
struct CallBinding {
    enum class Status : std::uint8_t { not_mine, bound, error } status = Status::not_mine;
    NameBinding binding;
};
using CallResolver = std::function<CallBinding(const ExprNode& call, Diagnostics& diagnostics)>;

struct CompileOptions {
    const CallResolver* calls = nullptr;  // tried before the built-in functions
    // The motion language's functions: dir(p, v) is the sign of v - p; axis(p, v) is the angle v
    // moved by half-turns to within a quarter-turn of p.
    bool motionFunctions = false;
};

struct CompiledExpression {
    engine::Expression expression;
    units::Dimension dimension;
};

// Compiles with dimension checking; functions: sin cos tan atan2 sqrt abs min max. With
// `expected`, the result must have that dimension (a bare number adopts it).
std::optional<CompiledExpression> compileExpression(const ExprNode& node, const NameResolver& resolve, const units::DefaultUnits& defaults,
                                                    std::optional<units::Dimension> expected, Diagnostics& diagnostics);
std::optional<CompiledExpression> compileExpression(const ExprNode& node, const NameResolver& resolve, const units::DefaultUnits& defaults,
                                                    std::optional<units::Dimension> expected, Diagnostics& diagnostics,
                                                    const CompileOptions& options);

// The closest of `candidates` to `word` by edit distance, if it is close enough to suggest.
std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates);
// "did you mean 'x'?" or "expected one of a, b, c" for messages.
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace rubicon::text
