#include <gtest/gtest.h>

#include "rubicon/engine/units.hpp"
#include "rubicon/text/lexer.hpp"

using namespace rubicon;
using text::TokenKind;

namespace {
std::vector<text::Token> lex(const std::string& s, Diagnostics* d = nullptr) {
    Diagnostics local;
    auto source = std::make_shared<SourceText>(SourceText{"t", s});
    return text::tokenize(source->text, SourceLocation{source, 1, 1, 1}, d ? *d : local);  // tokens keep source alive
}
std::vector<TokenKind> kinds(const std::vector<text::Token>& tokens) {
    std::vector<TokenKind> k;
    for (const auto& t : tokens) k.push_back(t.kind);
    return k;
}
}  // namespace

TEST(Lexer, ReadsTheRuleLanguage) {
    auto t = lex("x <- x + x_step * cos(theta) - y_step * sin(θ)");
    EXPECT_EQ(kinds(t),
              (std::vector<TokenKind>{TokenKind::identifier, TokenKind::arrow, TokenKind::identifier, TokenKind::plus, TokenKind::identifier,
                                      TokenKind::star, TokenKind::identifier, TokenKind::left_paren, TokenKind::identifier, TokenKind::right_paren,
                                      TokenKind::minus, TokenKind::identifier, TokenKind::star, TokenKind::identifier, TokenKind::left_paren,
                                      TokenKind::identifier, TokenKind::right_paren, TokenKind::end}));
    EXPECT_EQ(t[15].name, "theta");
    EXPECT_EQ(t[15].raw, "θ");
    EXPECT_EQ(t[15].where.column, 45u);  // columns count code points
}

TEST(Lexer, ReadsNumbersWithUnits) {
    auto t = lex("30 cm 30cm 90° 1.5e2 m 2 min(x) .5");
    ASSERT_EQ(t.size(), 11u);  // ... min ( x ) .5 end
    EXPECT_DOUBLE_EQ(t[0].value, 0.3);
    EXPECT_EQ(t[0].raw, "30 cm");
    EXPECT_DOUBLE_EQ(t[1].value, 0.3);
    EXPECT_DOUBLE_EQ(t[2].value, 90 * units::degree);
    EXPECT_DOUBLE_EQ(t[3].value, 150.0);
    EXPECT_FALSE(t[4].unit) << "min( is a call, not minutes";
    EXPECT_DOUBLE_EQ(t[4].value, 2.0);
    EXPECT_EQ(t[5].name, "min");
    EXPECT_DOUBLE_EQ(t[9].value, 0.5);
}

TEST(Lexer, QualifiedAndGreekNames) {
    auto t = lex("base.θ tool.x_step ψ ϕ φ ← <-");
    EXPECT_EQ(t[0].name, "base.theta");
    EXPECT_EQ(t[1].name, "tool.x_step");
    EXPECT_EQ(t[2].name, "psi");
    EXPECT_EQ(t[3].name, "phi");
    EXPECT_EQ(t[4].name, "phi");
    EXPECT_EQ(t[5].kind, TokenKind::arrow);
    EXPECT_EQ(t[6].kind, TokenKind::arrow);
}

TEST(Lexer, SkipsCommentsAndTracksLines) {
    auto t = lex("a # comment\n  b // another\nc");
    ASSERT_EQ(t.size(), 4u);
    EXPECT_EQ(t[1].where.line, 2u);
    EXPECT_EQ(t[1].where.column, 3u);
    EXPECT_EQ(t[2].where.line, 3u);
}

TEST(Lexer, ReportsStrayCharactersAndGoesOn) {
    Diagnostics d;
    auto t = lex("a $ b \x01 c", &d);
    EXPECT_EQ(d.errorCount(), 2u);
    EXPECT_EQ(d.all()[0].where.column, 3u);
    EXPECT_NE(d.all()[1].message.find("control character"), std::string::npos);
    EXPECT_EQ(t.size(), 4u);  // a b c end
    Diagnostics big;
    lex("1e999", &big);
    EXPECT_TRUE(big.hasErrors());
}
