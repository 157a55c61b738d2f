// Dimension checking and code generation for ExprNode trees.
#include <fmt/format.h>

#include <cmath>

#include "rubicon/text/expression.hpp"

namespace rubicon::text {

namespace {

using engine::Expression;
using Op = Expression::Op;
using units::Dimension;

// A compiled subtree. A "bare" value is a constant made only of numbers written without units;
// it has no dimension yet and adopts one from its context.
struct Typed {
    std::vector<Expression::Instruction> code;
    Dimension dimension;
    bool bare = false;
    double bareValue = 0.0;
};

std::string dimensionName(const Typed& t) { return t.bare ? "a plain number" : units::describeWithArticle(t.dimension); }

class Compiler {
public:
    Compiler(const NameResolver& resolve, const units::DefaultUnits& defaults, Diagnostics& d, const CompileOptions& options)
        : resolve_(resolve), defaults_(defaults), d_(d), options_(options) {}

    std::optional<Typed> compile(const ExprNode& n) {
        using Kind = ExprNode::Kind;
        switch (n.kind) {
            case Kind::number: {
                Typed t;
                if (n.hasUnit) {
                    t.code.push_back({Op::constant, 0, n.value});
                    t.dimension = n.unitDimension;
                } else {
                    t.bare = true;
                    t.bareValue = n.value;
                }
                return t;
            }
            case Kind::name: {
                std::optional<NameBinding> binding = resolve_(n, d_);
                if (!binding) return std::nullopt;
                Typed t;
                if (binding->constant) t.code.push_back({Op::constant, 0, *binding->constant});
                else t.code.push_back({Op::slot, binding->slot, 0.0});
                t.dimension = binding->dimension;
                return t;
            }
            case Kind::negate: {
                std::optional<Typed> a = compile(n.children[0]);
                if (!a) return std::nullopt;
                if (a->bare) {
                    a->bareValue = -a->bareValue;
                } else {
                    a->code.push_back({Op::negate, 0, 0.0});
                }
                return a;
            }
            case Kind::add:
            case Kind::subtract: return additive(n);
            case Kind::multiply:
            case Kind::divide: return multiplicative(n);
            case Kind::call: return call(n);
        }
        return std::nullopt;
    }

    // Gives a bare value the dimension `d` in the file's default unit.
    void adopt(Typed& t, const Dimension& d) {
        if (!t.bare) return;
        t.bare = false;
        t.dimension = d;
        t.code = {{Op::constant, 0, t.bareValue * defaults_.factorFor(d)}};
    }
    static void materialise(Typed& t) {
        if (t.bare) t.code = {{Op::constant, 0, t.bareValue}};
    }

private:
    static Typed combine(Typed a, Typed b, Op op, const Dimension& result) {
        Typed t;
        t.code = std::move(a.code);
        t.code.insert(t.code.end(), b.code.begin(), b.code.end());
        t.code.push_back({op, 0, 0.0});
        t.dimension = result;
        return t;
    }

    // Operands that must share a dimension (+, -, min, max, atan2); a bare side adopts the other's.
    bool unify(Typed& a, Typed& b, const ExprNode& where, std::string_view verb) {
        if (a.bare && !b.bare) adopt(a, b.dimension);
        if (b.bare && !a.bare) adopt(b, a.dimension);
        if (a.bare && b.bare) return true;
        if (a.dimension != b.dimension) {
            d_.error(where.where, fmt::format("cannot {} {} and {}", verb, dimensionName(a), dimensionName(b)));
            return false;
        }
        return true;
    }

    std::optional<Typed> additive(const ExprNode& n) {
        std::optional<Typed> a = compile(n.children[0]);
        std::optional<Typed> b = compile(n.children[1]);
        if (!a || !b) return std::nullopt;
        const bool add = n.kind == ExprNode::Kind::add;
        if (!unify(*a, *b, n, add ? "add" : "subtract")) return std::nullopt;
        if (a->bare && b->bare) {
            a->bareValue = add ? a->bareValue + b->bareValue : a->bareValue - b->bareValue;
            return a;
        }
        const Dimension d = a->dimension;
        return combine(std::move(*a), std::move(*b), add ? Op::add : Op::subtract, d);
    }

    std::optional<Typed> multiplicative(const ExprNode& n) {
        std::optional<Typed> a = compile(n.children[0]);
        std::optional<Typed> b = compile(n.children[1]);
        if (!a || !b) return std::nullopt;
        const bool multiply = n.kind == ExprNode::Kind::multiply;
        if (a->bare && b->bare) {
            a->bareValue = multiply ? a->bareValue * b->bareValue : a->bareValue / b->bareValue;
            return a;
        }
        // A bare factor is a plain number: 2 * x doubles x.
        materialise(*a);
        materialise(*b);
        const Dimension d = multiply ? a->dimension * b->dimension : a->dimension / b->dimension;
        return combine(std::move(*a), std::move(*b), multiply ? Op::multiply : Op::divide, d);
    }

    std::optional<Typed> call(const ExprNode& n) {
        if (options_.calls) {
            const CallBinding bound = (*options_.calls)(n, d_);
            if (bound.status == CallBinding::Status::error) return std::nullopt;
            if (bound.status == CallBinding::Status::bound) {
                Typed t;
                t.code.push_back({Op::slot, bound.binding.slot, 0.0});
                t.dimension = bound.binding.dimension;
                return t;
            }
        }
        if (options_.motionFunctions && (n.name == "dir" || n.name == "axis")) return motionFunction(n);
        struct Function {
            std::string_view name;
            std::size_t arity;
            Op op;
        };
        static constexpr Function kFunctions[] = {
            {"sin", 1, Op::sin},   {"cos", 1, Op::cos}, {"tan", 1, Op::tan}, {"atan2", 2, Op::atan2},
            {"sqrt", 1, Op::sqrt}, {"abs", 1, Op::abs}, {"min", 2, Op::min}, {"max", 2, Op::max},
        };
        const Function* f = nullptr;
        for (const Function& candidate : kFunctions)
            if (candidate.name == n.name) f = &candidate;
        if (!f) {
            std::vector<std::string> names;
            for (const Function& candidate : kFunctions) names.emplace_back(candidate.name);
            if (options_.motionFunctions)
                for (const char* extra : {"goal", "r_goal", "dir", "axis", "var"}) names.emplace_back(extra);
            d_.error(n.where, fmt::format("unknown function '{}'; {}", n.name, suggestion(n.name, names)));
            return std::nullopt;
        }
        if (n.children.size() != f->arity) {
            d_.error(n.where, fmt::format("{} takes {} argument{}, not {}", f->name, f->arity, f->arity == 1 ? "" : "s", n.children.size()));
            return std::nullopt;
        }
        std::vector<Typed> args;
        for (const ExprNode& child : n.children) {
            std::optional<Typed> a = compile(child);
            if (!a) return std::nullopt;
            args.push_back(std::move(*a));
        }
        switch (f->op) {
            case Op::sin:
            case Op::cos:
            case Op::tan: {
                Typed& a = args[0];
                adopt(a, units::angle);
                if (a.dimension != units::angle && !a.dimension.dimensionless()) {
                    d_.error(n.children[0].where, fmt::format("{} expects an angle, not {}", f->name, dimensionName(a)));
                    return std::nullopt;
                }
                a.code.push_back({f->op, 0, 0.0});
                a.dimension = units::dimensionless;
                return std::move(a);
            }
            case Op::sqrt: {
                Typed& a = args[0];
                if (a.bare) {
                    a.bareValue = std::sqrt(a.bareValue);
                    return std::move(a);
                }
                const Dimension& d = a.dimension;
                if (d.length % 2 || d.angle % 2 || d.time % 2 || d.mass % 2) {
                    d_.error(n.children[0].where, fmt::format("sqrt of {} has no dimension", dimensionName(a)));
                    return std::nullopt;
                }
                a.dimension = Dimension{static_cast<std::int8_t>(d.length / 2), static_cast<std::int8_t>(d.angle / 2),
                                        static_cast<std::int8_t>(d.time / 2), static_cast<std::int8_t>(d.mass / 2)};
                a.code.push_back({Op::sqrt, 0, 0.0});
                return std::move(a);
            }
            case Op::abs: {
                Typed& a = args[0];
                if (a.bare) {
                    a.bareValue = std::abs(a.bareValue);
                    return std::move(a);
                }
                a.code.push_back({Op::abs, 0, 0.0});
                return std::move(a);
            }
            default: {  // min, max, atan2
                if (!unify(args[0], args[1], n, fmt::format("take {} of", f->name))) return std::nullopt;
                const bool bothBare = args[0].bare && args[1].bare;
                if (bothBare && f->op != Op::atan2) {
                    Typed t = args[0];
                    t.bareValue = f->op == Op::min ? std::min(args[0].bareValue, args[1].bareValue) : std::max(args[0].bareValue, args[1].bareValue);
                    return t;
                }
                materialise(args[0]);
                materialise(args[1]);
                const Dimension d = f->op == Op::atan2 ? units::angle : args[0].dimension;
                return combine(std::move(args[0]), std::move(args[1]), f->op, d);
            }
        }
    }

    // dir(p, v) = sign(v - p): a plain number. axis(p, v): an angle.
    std::optional<Typed> motionFunction(const ExprNode& n) {
        if (n.children.size() != 2) {
            d_.error(n.where, fmt::format("{} takes 2 arguments, not {}", n.name, n.children.size()));
            return std::nullopt;
        }
        std::optional<Typed> a = compile(n.children[0]);
        std::optional<Typed> b = compile(n.children[1]);
        if (!a || !b) return std::nullopt;
        if (!unify(*a, *b, n, fmt::format("take {} of", n.name))) return std::nullopt;
        if (n.name == "axis") {
            adopt(*a, units::angle);
            adopt(*b, units::angle);
            if (a->dimension != units::angle) {
                d_.error(n.children[0].where, fmt::format("axis takes angles, not {}", dimensionName(*a)));
                return std::nullopt;
            }
            return combine(std::move(*a), std::move(*b), Op::axis, units::angle);
        }
        materialise(*a);
        materialise(*b);
        const units::Dimension d = a->dimension;
        Typed t = combine(std::move(*b), std::move(*a), Op::subtract, d);
        t.code.push_back({Op::sign, 0, 0.0});
        t.dimension = units::dimensionless;
        return t;
    }

    const NameResolver& resolve_;
    const units::DefaultUnits& defaults_;
    Diagnostics& d_;
    const CompileOptions& options_;
};

}  // namespace

std::optional<CompiledExpression> compileExpression(const ExprNode& node, const NameResolver& resolve, const units::DefaultUnits& defaults,
                                                    std::optional<units::Dimension> expected, Diagnostics& diagnostics) {
    return compileExpression(node, resolve, defaults, expected, diagnostics, CompileOptions{});
}

std::optional<CompiledExpression> compileExpression(const ExprNode& node, const NameResolver& resolve, const units::DefaultUnits& defaults,
                                                    std::optional<units::Dimension> expected, Diagnostics& diagnostics,
                                                    const CompileOptions& options) {
    Compiler compiler(resolve, defaults, diagnostics, options);
    std::optional<Typed> t = compiler.compile(node);
    if (!t) return std::nullopt;
    if (expected) {
        compiler.adopt(*t, *expected);
        if (t->dimension != *expected) {
            diagnostics.error(node.where, fmt::format("expected {}, but this is {}", units::describeWithArticle(*expected), dimensionName(*t)));
            return std::nullopt;
        }
    }
    Compiler::materialise(*t);
    for (const auto& in : t->code) {
        if (in.op == Expression::Op::constant && !std::isfinite(in.value)) {
            diagnostics.error(node.where, "this expression has a constant that is not a finite number");
            return std::nullopt;
        }
    }
    try {
        return CompiledExpression{Expression(std::move(t->code)), t->dimension};
    } catch (const std::invalid_argument&) {
        diagnostics.error(node.where, "expression is nested too deeply");
        return std::nullopt;
    }
}

}  // namespace rubicon::text
