// Expressions with units and dimensions, as robot-file rules and transforms use them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubicon/engine/units.hpp"
#include "rubicon/text/expression.hpp"

using namespace rubicon;
using units::Dimension;

namespace {
// Names: x (length, slot 0), theta (angle, slot 1).
std::optional<text::CompiledExpression> compile(const std::string& s, std::optional<Dimension> expected, Diagnostics& d,
                                                units::DefaultUnits defaults = {}) {
    auto source = std::make_shared<SourceText>(SourceText{"e", s});
    text::TokenStream tokens(text::tokenize(source->text, SourceLocation{source, 1, 1, 1}, d), d);
    auto tree = text::parseExpression(tokens);
    if (!tree) return std::nullopt;
    if (!tokens.at(text::TokenKind::end)) {
        d.error(tokens.peek().where, "trailing input");
        return std::nullopt;
    }
    text::NameResolver resolve = [](const text::ExprNode& n, Diagnostics& diag) -> std::optional<text::NameBinding> {
        if (n.name == "x") return text::NameBinding{0, units::length};
        if (n.name == "theta") return text::NameBinding{1, units::angle};
        diag.error(n.where, "unknown name '" + n.name + "'");
        return std::nullopt;
    };
    return text::compileExpression(*tree, resolve, defaults, expected, d);
}
double eval(const std::string& s, std::optional<Dimension> expected = std::nullopt, units::DefaultUnits defaults = {}) {
    Diagnostics d;
    auto c = compile(s, expected, d, defaults);
    EXPECT_TRUE(c) << d.formatAll();
    const double slots[] = {2.0, std::numbers::pi / 2};
    return c ? c->expression.evaluate(slots) : NAN;
}
std::string error(const std::string& s, std::optional<Dimension> expected = std::nullopt) {
    Diagnostics d;
    auto c = compile(s, expected, d);
    EXPECT_FALSE(c);
    return d.all().empty() ? "" : d.all()[0].where.describe() + ": " + d.all()[0].message;
}
}  // namespace

TEST(ExpressionCompile, BareNumbersTakeTheDefaultUnitOfTheirContext) {
    EXPECT_DOUBLE_EQ(eval("x + 30", units::length), 32.0);  // metres
    EXPECT_DOUBLE_EQ(eval("x + 30 cm", units::length), 2.3);
    units::DefaultUnits cm;
    cm.length = units::centimetre;
    EXPECT_DOUBLE_EQ(eval("x + 30", units::length, cm), 2.3);              // a script's declared unit
    EXPECT_DOUBLE_EQ(eval("theta + 90", units::angle), std::numbers::pi);  // degrees
    EXPECT_DOUBLE_EQ(eval("sin(30)"), 0.5);                                // an angle in degrees
    EXPECT_DOUBLE_EQ(eval("2 * x", units::length), 4.0);                   // a factor stays a number
    EXPECT_DOUBLE_EQ(eval("max(x, 30 + 5)", units::length), 35.0);
    EXPECT_DOUBLE_EQ(eval("5", units::length), 5.0);
    EXPECT_NEAR(eval("atan2(x, 2)"), std::numbers::pi / 4, 1e-15);
    EXPECT_DOUBLE_EQ(eval("sqrt(x * x + 0 m * 1 m)", units::length), 2.0);
    EXPECT_DOUBLE_EQ(eval("-(x - 3)", units::length), 1.0);
    EXPECT_DOUBLE_EQ(eval("abs(-x)", units::length), 2.0);
}

TEST(ExpressionCompile, DimensionMistakesAreLocatedErrors) {
    EXPECT_EQ(error("x + theta"), "e:1:3: cannot add a length and an angle");
    EXPECT_EQ(error("sin(x)"), "e:1:5: sin expects an angle, not a length");
    EXPECT_EQ(error("x * x", units::length), "e:1:3: expected a length, but this is length^2");
    EXPECT_EQ(error("theta", units::length), "e:1:1: expected a length, but this is an angle");
    EXPECT_EQ(error("cos(theta)", units::length), "e:1:1: expected a length, but this is a plain number");
    EXPECT_EQ(error("sqrt(x)"), "e:1:6: sqrt of a length has no dimension");
    EXPECT_EQ(error("foo(x)"), "e:1:1: unknown function 'foo'; expected sin, cos, tan, atan2, sqrt, abs, min or max");
    EXPECT_EQ(error("min(x)"), "e:1:1: min takes 2 arguments, not 1");
    EXPECT_EQ(error("x + y"), "e:1:5: unknown name 'y'");
    EXPECT_EQ(error("(x + 1"), "e:1:7: expected ')' to close '(' at column 1, found end of input");
    EXPECT_EQ(error("x +"), "e:1:4: expected a number, a name or '(', found end of input");
}

TEST(ExpressionCompile, RefusesHostileNesting) {
    EXPECT_NE(error(std::string(200, '(') + "x" + std::string(200, ')')).find("nested too deeply"), std::string::npos);
    EXPECT_NE(error(std::string(200, '-') + "x").find("nested too deeply"), std::string::npos);
}
