#include <fmt/format.h>

#include "rubicon/text/expression.hpp"

namespace rubicon::text {

namespace {

class Parser {
public:
    explicit Parser(TokenStream& tokens) : t_(tokens) {}

    std::optional<ExprNode> expression(int depth) {
        if (depth > kMaxExpressionDepth) {
            t_.diagnostics().error(t_.peek().where, "expression is nested too deeply");
            return std::nullopt;
        }
        std::optional<ExprNode> left = term(depth);
        while (left && (t_.at(TokenKind::plus) || t_.at(TokenKind::minus))) {
            const Token& op = t_.next();
            std::optional<ExprNode> right = term(depth);
            if (!right) return std::nullopt;
            left = binary(op.kind == TokenKind::plus ? ExprNode::Kind::add : ExprNode::Kind::subtract, op, std::move(*left), std::move(*right));
        }
        return left;
    }

private:
    static ExprNode binary(ExprNode::Kind kind, const Token& op, ExprNode a, ExprNode b) {
        ExprNode n;
        n.kind = kind;
        n.where = op.where;
        n.children.push_back(std::move(a));
        n.children.push_back(std::move(b));
        return n;
    }

    std::optional<ExprNode> term(int depth) {
        std::optional<ExprNode> left = unary(depth);
        while (left && (t_.at(TokenKind::star) || t_.at(TokenKind::slash))) {
            const Token& op = t_.next();
            std::optional<ExprNode> right = unary(depth);
            if (!right) return std::nullopt;
            left = binary(op.kind == TokenKind::star ? ExprNode::Kind::multiply : ExprNode::Kind::divide, op, std::move(*left), std::move(*right));
        }
        return left;
    }

    std::optional<ExprNode> unary(int depth) {
        if (t_.at(TokenKind::minus)) {
            const Token& op = t_.next();
            if (depth + 1 > kMaxExpressionDepth) {
                t_.diagnostics().error(op.where, "expression is nested too deeply");
                return std::nullopt;
            }
            std::optional<ExprNode> operand = unary(depth + 1);
            if (!operand) return std::nullopt;
            ExprNode n;
            n.kind = ExprNode::Kind::negate;
            n.where = op.where;
            n.children.push_back(std::move(*operand));
            return n;
        }
        return primary(depth);
    }

    std::optional<ExprNode> primary(int depth) {
        const Token& token = t_.peek();
        if (token.kind == TokenKind::number) {
            t_.next();
            ExprNode n;
            n.kind = ExprNode::Kind::number;
            n.value = token.value;
            n.where = token.where;
            if (token.unit) {
                n.hasUnit = true;
                n.unitDimension = token.unit->dimension;
            }
            return n;
        }
        if (token.kind == TokenKind::identifier) {
            t_.next();
            ExprNode n;
            n.name = token.name;
            n.where = token.where;
            if (!t_.at(TokenKind::left_paren)) {
                n.kind = ExprNode::Kind::name;
                return n;
            }
            const Token& open = t_.next();
            n.kind = ExprNode::Kind::call;
            if (!t_.at(TokenKind::right_paren)) {
                do {
                    std::optional<ExprNode> argument = expression(depth + 1);
                    if (!argument) return std::nullopt;
                    n.children.push_back(std::move(*argument));
                } while (t_.accept(TokenKind::comma));
            }
            if (!t_.at(TokenKind::right_paren)) {
                t_.diagnostics().error(t_.peek().where,
                                       fmt::format("expected ')' to close '(' at column {}, found {}", open.where.column, quoted(t_.peek())));
                return std::nullopt;
            }
            t_.next();
            return n;
        }
        if (token.kind == TokenKind::left_paren) {
            const Token& open = t_.next();
            std::optional<ExprNode> inner = expression(depth + 1);
            if (!inner) return std::nullopt;
            if (!t_.at(TokenKind::right_paren)) {
                t_.diagnostics().error(t_.peek().where,
                                       fmt::format("expected ')' to close '(' at column {}, found {}", open.where.column, quoted(t_.peek())));
                return std::nullopt;
            }
            t_.next();
            return inner;
        }
        t_.diagnostics().error(token.where, fmt::format("expected a number, a name or '(', found {}", quoted(token)));
        return std::nullopt;
    }

    TokenStream& t_;
};

}  // namespace

std::optional<ExprNode> parseExpression(TokenStream& tokens) { return Parser(tokens).expression(0); }

std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
    auto distance = [](std::string_view a, std::string_view b) {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j) {
                std::size_t above = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
                diagonal = above;
            }
        }
        return row[b.size()];
    };
    std::optional<std::string> best;
    std::size_t bestDistance = std::max<std::size_t>(1, word.size() / 3) + 1;  // suggest within a third of the word
    for (const std::string& c : candidates) {
        std::size_t d = distance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best;
}

std::string suggestion(std::string_view word, const std::vector<std::string>& candidates) {
    if (auto best = closestMatch(word, candidates)) return fmt::format("did you mean '{}'?", *best);
    if (candidates.empty()) return "none are declared";
    std::string list;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (i > 0) list += (i + 1 == candidates.size()) ? " or " : ", ";
        list += candidates[i];
    }
    return "expected " + list;
}

}  // namespace rubicon::text
