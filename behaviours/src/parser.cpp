#include <fmt/format.h>

#include <array>

#include "rubicon/behaviours/script.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::behaviours {

using text::Token;
using text::TokenKind;

namespace {

constexpr std::array<std::pair<std::string_view, Label>, 7> kLabels{{{"default", Label::default_},
                                                                     {"transport", Label::transport},
                                                                     {"to_pickup", Label::to_pickup},
                                                                     {"placing", Label::placing},
                                                                     {"returning", Label::returning},
                                                                     {"loaded", Label::loaded},
                                                                     {"empty", Label::empty}}};

// Statements nest at most this deep (each inside each ...); deeper input is refused.
constexpr int kMaxNesting = 32;

struct SyntaxError {};

class Parser {
public:
    Parser(std::shared_ptr<const SourceText> source, Diagnostics& d)
        : source_(source), d_(d), t_(text::tokenize(source->text, SourceLocation{source, 1, 1, 1}, d), d) {}

    std::optional<Script> script() {
        Script s;
        s.source = source_;
        const std::size_t errorsBefore = d_.errorCount();
        while (!t_.at(TokenKind::end)) {
            if (t_.accept(TokenKind::semicolon)) continue;
            try {
                if (atWord("units")) {
                    units(s.units);
                } else {
                    s.statements.push_back(statement(0));
                }
            } catch (const SyntaxError&) {
                synchronise();
            }
        }
        if (d_.errorCount() == errorsBefore && s.statements.empty())
            d_.error(SourceLocation{source_, 1, 1, 1}, "the script has no statements: it would never move the robot");
        if (d_.errorCount() > errorsBefore) return std::nullopt;
        return s;
    }

private:
    bool atWord(std::string_view word, std::size_t ahead = 0) const {
        const Token& t = t_.peek(ahead);
        return t.kind == TokenKind::identifier && t.name == word;
    }
    [[noreturn]] void fail(const Token& at, std::string message) {
        d_.error(at.where, std::move(message));
        throw SyntaxError{};
    }
    const Token& expect(TokenKind kind, std::string_view what) {
        if (!t_.at(kind)) fail(t_.peek(), fmt::format("expected {}, found {}", what, text::quoted(t_.peek())));
        if (kind == TokenKind::left_brace) ++openBraces_;
        if (kind == TokenKind::right_brace) --openBraces_;
        return t_.next();
    }
    // After an error: skip to the end of the statement (a ';' or the '}' closing the block it
    // is in), so that later statements are still checked.
    // After an error: skip to the end of the top-level statement it is in (the ';' or '}' that
    // closes the braces opened so far), so that later statements are still checked.
    void synchronise() {
        while (!t_.at(TokenKind::end)) {
            const TokenKind kind = t_.next().kind;
            if (kind == TokenKind::left_brace) ++openBraces_;
            if (kind == TokenKind::right_brace) --openBraces_;
            if (openBraces_ <= 0 && (kind == TokenKind::semicolon || kind == TokenKind::right_brace)) {
                openBraces_ = 0;
                t_.accept(TokenKind::semicolon);
                return;
            }
        }
        openBraces_ = 0;
    }

    // units length cm, angle rad;
    void units(units::DefaultUnits& defaults) {
        t_.next();
        do {
            const Token& dimension = expect(TokenKind::identifier, "'length' or 'angle'");
            const Token& unitName = expect(TokenKind::identifier, "a unit name, like cm or deg");
            std::optional<units::Unit> unit = units::findUnit(unitName.raw);
            const bool length = dimension.name == "length", angle = dimension.name == "angle";
            if (!length && !angle) fail(dimension, fmt::format("expected 'length' or 'angle', found {}", text::quoted(dimension)));
            if (!unit || unit->dimension != (length ? units::length : units::angle))
                fail(unitName, fmt::format("'{}' is not a unit of {}", unitName.raw, dimension.name));
            bool& given = length ? lengthUnitGiven_ : angleUnitGiven_;
            if (given) fail(dimension, fmt::format("the {} unit is given twice; give it once", dimension.name));
            given = true;
            (length ? defaults.length : defaults.angle) = unit->toSi;
        } while (t_.accept(TokenKind::comma));
        if (!t_.at(TokenKind::end)) expect(TokenKind::semicolon, "';' after the units");
    }

    Statement statement(int depth) {
        if (depth > kMaxNesting) fail(t_.peek(), "statements are nested too deeply");
        const Token& first = t_.peek();
        Statement s;
        s.where = first.where;
        if (atWord("chain")) {
            t_.next();
            s.kind = Statement::Kind::chain;
            expect(TokenKind::left_brace, "'{' after chain");
            do {
                if (t_.at(TokenKind::right_brace)) break;  // a trailing comma
                s.commands.push_back(command());
            } while (t_.accept(TokenKind::comma));
            expect(TokenKind::right_brace, "',' or '}' after a command of the chain");
        } else if (atWord("each")) {
            t_.next();
            s.kind = Statement::Kind::each;
            expect(TokenKind::left_brace, "'{' after each");
            do {
                if (t_.at(TokenKind::right_brace)) break;
                if (atWord("move_to") || atWord("move_dir") || atWord("search")) {
                    Statement wrapped;
                    wrapped.kind = Statement::Kind::chain;
                    wrapped.where = t_.peek().where;
                    wrapped.commands.push_back(command());
                    s.members.push_back(std::move(wrapped));
                } else {
                    if (!atWord("chain") && !atWord("each") && !atWord("which"))
                        fail(t_.peek(), fmt::format("a member of each is a command, a chain, an each or a which, not {}", text::quoted(t_.peek())));
                    s.members.push_back(statement(depth + 1));
                }
                t_.accept(TokenKind::semicolon);
            } while (t_.accept(TokenKind::comma));
            expect(TokenKind::right_brace, "',' or '}' after a member of each");
        } else if (atWord("which")) {
            t_.next();
            s.kind = Statement::Kind::which;
            expect(TokenKind::left_brace, "'{' after which");
            while (!t_.at(TokenKind::right_brace) && !t_.at(TokenKind::end)) {
                const Token& labelToken = expect(TokenKind::identifier, "a label, like transport: or default:");
                std::optional<Label> label = labelFromName(labelToken.name);
                if (!label) {
                    std::vector<std::string> names;
                    for (const auto& [n, l] : kLabels) names.emplace_back(n);
                    fail(labelToken, fmt::format("unknown label '{}'; {}", labelToken.raw, text::suggestion(labelToken.name, names)));
                }
                expect(TokenKind::colon, "':' after the label");
                Module m;
                m.label = *label;
                m.where = labelToken.where;
                while (!t_.at(TokenKind::right_brace) && !t_.at(TokenKind::end) &&
                       !(t_.peek().kind == TokenKind::identifier && t_.peek(1).kind == TokenKind::colon)) {
                    if (t_.accept(TokenKind::semicolon)) continue;  // an empty module, or a stray ';'
                    m.body.push_back(statement(depth + 1));
                    while (t_.accept(TokenKind::semicolon)) {}
                }
                s.modules.push_back(std::move(m));
            }
            expect(TokenKind::right_brace, "'}' closing which");
            if (s.modules.empty()) fail(first, "which needs at least one module, like default: chain { ... }");
        } else if (atWord("var") && t_.peek(1).kind == TokenKind::left_paren) {
            t_.next();
            t_.next();
            s.kind = Statement::Kind::assign;
            const Token& p = expect(TokenKind::identifier, "a parameter name");
            s.parameterVariable = ParameterName{p.name, p.where};
            expect(TokenKind::right_paren, "')' after the parameter");
            expect(TokenKind::equals, "'=' to assign var(...)");
            s.value = expression();
        } else if (first.kind == TokenKind::identifier && t_.peek(1).kind == TokenKind::equals) {
            t_.next();
            t_.next();
            s.kind = Statement::Kind::assign;
            static constexpr std::array kReserved{"chain", "each", "which",  "move_to", "move_dir", "search", "units",
                                                  "var",   "goal", "r_goal", "dir",     "axis",     "min",    "max"};
            for (const char* word : kReserved)
                if (first.name == word) fail(first, fmt::format("'{}' is a word of the language and cannot be a variable", first.raw));
            s.variable = first.name;
            s.value = expression();
        } else if (atWord("move_to") || atWord("move_dir") || atWord("search")) {
            fail(first,
                 fmt::format("a command must be inside chain {{ ... }} or each {{ ... }}, like chain {{ {} }}",
                             std::string(first.raw) + (atWord("search") ? "" : "(...)")));
        } else {
            fail(first, fmt::format("expected a statement (chain, each, which or an assignment), found {}", text::quoted(first)));
        }
        return s;
    }

    Command command() {
        const Token& word = t_.peek();
        Command c;
        c.where = word.where;
        if (atWord("move_to")) {
            c.kind = Command::Kind::move_to;
        } else if (atWord("move_dir")) {
            c.kind = Command::Kind::move_dir;
        } else if (atWord("search")) {
            // The planner's next step towards the goal: no parameter, no argument ("search" or "search()").
            c.kind = Command::Kind::search;
            t_.next();
            std::string_view last = word.raw;
            if (t_.at(TokenKind::left_paren)) {
                t_.next();
                if (!t_.at(TokenKind::right_paren))
                    fail(t_.peek(), fmt::format("search takes nothing: it goes to the phase's goal; found {}", text::quoted(t_.peek())));
                last = t_.next().raw;
            }
            const char* begin = word.raw.data();
            c.text = std::string(begin, static_cast<std::size_t>(last.data() + last.size() - begin));
            return c;
        } else {
            fail(word, fmt::format("expected a command (move_to, move_dir or search), found {}", text::quoted(word)));
        }
        t_.next();
        const Token& open = expect(TokenKind::left_paren, "'(' after the command");
        const Token& p = expect(TokenKind::identifier, "the parameter the command moves, like z or tool.theta");
        c.parameter = ParameterName{p.name, p.where};
        expect(TokenKind::comma, "',' after the parameter");
        c.argument = expression();
        if (!t_.at(TokenKind::right_paren))
            fail(t_.peek(), fmt::format("expected ')' to close '(' at column {}, found {}", open.where.column, text::quoted(t_.peek())));
        const Token& close = t_.next();
        const char* begin = word.raw.data();
        const char* end = close.raw.data() + close.raw.size();
        c.text = std::string(begin, static_cast<std::size_t>(end - begin));
        return c;
    }

    text::ExprNode expression() {
        std::optional<text::ExprNode> e = text::parseExpression(t_);
        if (!e) throw SyntaxError{};
        return std::move(*e);
    }

    std::shared_ptr<const SourceText> source_;
    bool lengthUnitGiven_ = false, angleUnitGiven_ = false;  // by a `units` line
    Diagnostics& d_;
    text::TokenStream t_;
    int openBraces_ = 0;  // braces of the current top-level statement not yet closed
};

}  // namespace

std::string_view name(Label label) {
    for (const auto& [n, l] : kLabels)
        if (l == label) return n;
    return "?";
}

std::optional<Label> labelFromName(std::string_view n) {
    for (const auto& [candidate, l] : kLabels)
        if (candidate == n) return l;
    return std::nullopt;
}

std::optional<Script> parseScript(std::shared_ptr<const SourceText> source, Diagnostics& diagnostics) {
    return Parser(std::move(source), diagnostics).script();
}

std::optional<Script> loadScript(const std::filesystem::path& path, Diagnostics& diagnostics) {
    std::shared_ptr<const SourceText> source = text::readSourceFile(path, diagnostics);
    if (!source) return std::nullopt;
    return parseScript(std::move(source), diagnostics);
}

}  // namespace rubicon::behaviours
