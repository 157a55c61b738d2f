#include <fmt/format.h>

#include <algorithm>

#include "rubicon/behaviours/program.hpp"

namespace rubicon::behaviours {

namespace {

using units::Dimension;

class Binder {
public:
    Binder(const Script& script, const engine::RobotModel& robot, Diagnostics& d) : script_(script), robot_(robot), d_(d) {
        slots_.parameters = static_cast<std::uint32_t>(robot.parameterCount());
        // Named variables are found first, so that their slots are known before any use.
        collectVariables(script.statements);
        slots_.variables = static_cast<std::uint32_t>(variables_.size());
        dimensions_.assign(variables_.size(), std::nullopt);
        parameterVariableSet_.assign(robot.parameterCount(), std::nullopt);
    }

    std::optional<Program> bind() {
        Program program;
        program.file = script_.source->path;
        program.slots = slots_;
        program.variables = variables_;
        const std::size_t errors = d_.errorCount();
        for (const Statement& s : script_.statements) program.statements.push_back(statement(s));
        if (d_.errorCount() > errors) return std::nullopt;
        program.usesRelativeGoals = usesRelativeGoals_;
        return program;
    }

private:
    void collectVariables(const std::vector<Statement>& statements) {
        for (const Statement& s : statements) {
            if (s.kind == Statement::Kind::assign && !s.parameterVariable &&
                std::find(variables_.begin(), variables_.end(), s.variable) == variables_.end())
                variables_.push_back(s.variable);
            collectVariables(s.members);
            for (const Module& m : s.modules) collectVariables(m.body);
        }
    }

    Dimension dimensionOf(std::size_t p) const { return robot_.parameter(p).angular() ? units::angle : units::length; }

    // A parameter named in a command or a function: qualified, or bare when unambiguous.
    std::optional<std::size_t> parameter(const std::string& name, const SourceLocation& where) {
        if (std::optional<std::size_t> p = robot_.findParameter(name)) return p;
        const std::vector<std::size_t> candidates = robot_.findParameterCandidates(name);
        if (candidates.size() > 1) {
            d_.error(where, fmt::format("'{}' is ambiguous for robot '{}': write 'base.{}' or 'tool.{}'", name, robot_.name(), name, name));
            return std::nullopt;
        }
        std::vector<std::string> names;
        for (const engine::ParameterSpec& spec : robot_.parameters()) {
            names.push_back(spec.qualifiedName());
            names.emplace_back(engine::name(spec.axis));
        }
        d_.error(where, fmt::format("robot '{}' has no parameter '{}'; {}", robot_.name(), name, text::suggestion(name, names)));
        return std::nullopt;
    }

    text::NameResolver names() {
        return [this](const text::ExprNode& n, Diagnostics& diagnostics) -> std::optional<text::NameBinding> {
            auto v = std::find(variables_.begin(), variables_.end(), n.name);
            if (v != variables_.end()) {
                const auto index = static_cast<std::size_t>(v - variables_.begin());
                if (!dimensions_[index]) {
                    diagnostics.error(n.where, fmt::format("variable '{}' is used before it is set", n.name));
                    return std::nullopt;
                }
                return text::NameBinding{slots_.variable(index), *dimensions_[index]};
            }
            std::optional<std::size_t> p = parameter(n.name, n.where);
            if (!p) return std::nullopt;
            return text::NameBinding{slots_.value(*p), dimensionOf(*p)};
        };
    }

    // goal(p), r_goal(p), min(p), max(p), var(p): reads of per-parameter slots.
    text::CallResolver calls() {
        return [this](const text::ExprNode& call, Diagnostics& diagnostics) -> text::CallBinding {
            using Status = text::CallBinding::Status;
            const std::string& f = call.name;
            const bool limit = (f == "min" || f == "max") && call.children.size() == 1;
            if (!(f == "goal" || f == "r_goal" || f == "var" || limit)) return {};
            if (call.children.size() != 1 || call.children[0].kind != text::ExprNode::Kind::name) {
                diagnostics.error(call.where, fmt::format("{} takes one parameter name, like {}(z)", f, f));
                return {Status::error, {}};
            }
            const text::ExprNode& arg = call.children[0];
            std::optional<std::size_t> p = parameter(arg.name, arg.where);
            if (!p) return {Status::error, {}};
            const Dimension d = dimensionOf(*p);
            if (f == "goal") return {Status::bound, {slots_.goal(*p), d}};
            if (f == "r_goal") {
                usesRelativeGoals_ = true;
                return {Status::bound, {slots_.relativeGoal(*p), d}};
            }
            if (f == "min") return {Status::bound, {slots_.minimum(*p), d}};
            if (f == "max") return {Status::bound, {slots_.maximum(*p), d}};
            if (!parameterVariableSet_[*p]) {
                diagnostics.error(call.where, fmt::format("var({}) is used before it is set", arg.name));
                return {Status::error, {}};
            }
            return {Status::bound, {slots_.parameterVariable(*p), d}};
        };
    }

    std::optional<text::CompiledExpression> compile(const text::ExprNode& e, std::optional<Dimension> expected) {
        const text::CallResolver resolver = calls();
        text::CompileOptions options;
        options.calls = &resolver;
        options.motionFunctions = true;
        return text::compileExpression(e, names(), script_.units, expected, d_, options);
    }

    std::uint32_t relativeGoalsRead(const engine::Expression& e) const {
        std::uint32_t mask = 0;
        for (std::size_t p = 0; p < robot_.parameterCount(); ++p)
            if (e.dependsOn(slots_.relativeGoal(p))) mask |= 1u << p;
        return mask;
    }

    BoundCommand command(const Command& c) {
        BoundCommand b = commandWithoutMask(c);
        b.relativeGoals = relativeGoalsRead(b.argument);
        return b;
    }

    BoundCommand commandWithoutMask(const Command& c) {
        BoundCommand b;
        b.kind = c.kind;
        b.where = c.where;
        b.text = c.text;
        if (c.kind == Command::Kind::search) return b;  // no parameter, no argument
        std::optional<std::size_t> p = parameter(c.parameter.name, c.parameter.where);
        if (!p) return b;
        b.parameter = *p;
        const engine::ParameterSpec& spec = robot_.parameter(*p);
        if (!spec.steppable()) {
            d_.error(c.parameter.where, fmt::format("{} has no step of its own (its step is 0), so a command cannot move it", spec.qualifiedName()));
            return b;
        }
        if (c.kind == Command::Kind::move_to) {
            if (auto e = compile(c.argument, dimensionOf(*p))) b.argument = std::move(e->expression);
            return b;
        }
        std::optional<text::CompiledExpression> e = compile(c.argument, std::nullopt);
        if (!e) return b;
        if (!e->dimension.dimensionless() && e->dimension != dimensionOf(*p)) {
            d_.error(c.argument.where,
                     fmt::format("move_dir takes a direction (a plain number) or an amount of {} ({}), "
                                 "not {}",
                                 spec.qualifiedName(), units::describeWithArticle(dimensionOf(*p)), units::describeWithArticle(e->dimension)));
            return b;
        }
        b.argumentIsAmount = !e->dimension.dimensionless();
        b.argument = std::move(e->expression);
        return b;
    }

    BoundStatement statement(const Statement& s) {
        BoundStatement b;
        b.kind = s.kind;
        b.where = s.where;
        switch (s.kind) {
            case Statement::Kind::chain:
                for (const Command& c : s.commands) b.commands.push_back(command(c));
                break;
            case Statement::Kind::each:
                for (const Statement& m : s.members) b.members.push_back(statement(m));
                break;
            case Statement::Kind::which:
                for (const Module& m : s.modules) {
                    BoundModule bm;
                    bm.label = m.label;
                    bm.where = m.where;
                    for (const Statement& inner : m.body) bm.body.push_back(statement(inner));
                    b.modules.push_back(std::move(bm));
                }
                break;
            case Statement::Kind::assign: {
                if (s.parameterVariable) {
                    std::optional<std::size_t> p = parameter(s.parameterVariable->name, s.parameterVariable->where);
                    if (!p) break;
                    if (auto e = compile(s.value, dimensionOf(*p))) b.value = std::move(e->expression);
                    b.targetSlot = slots_.parameterVariable(*p);
                    parameterVariableSet_[*p] = true;
                } else {
                    const auto index = static_cast<std::size_t>(std::find(variables_.begin(), variables_.end(), s.variable) - variables_.begin());
                    if (robot_.findParameter(s.variable) || !robot_.findParameterCandidates(s.variable).empty()) {
                        d_.error(s.where,
                                 fmt::format("'{}' is a parameter of robot '{}' and cannot be assigned; "
                                             "use var({}) = ... for a value kept with it",
                                             s.variable, robot_.name(), s.variable));
                        break;
                    }
                    std::optional<text::CompiledExpression> e = compile(s.value, dimensions_[index]);
                    if (!e) break;
                    dimensions_[index] = e->dimension;
                    b.value = std::move(e->expression);
                    b.targetSlot = slots_.variable(index);
                }
                break;
            }
        }
        if (b.kind == Statement::Kind::assign) b.relativeGoals = relativeGoalsRead(b.value);
        return b;
    }

    const Script& script_;
    const engine::RobotModel& robot_;
    Diagnostics& d_;
    ProgramSlots slots_;
    std::vector<std::string> variables_;
    std::vector<std::optional<Dimension>> dimensions_;
    std::vector<std::optional<bool>> parameterVariableSet_;
    bool usesRelativeGoals_ = false;
};

}  // namespace

std::optional<Program> bindScript(const Script& script, std::shared_ptr<const engine::RobotModel> robot, Diagnostics& diagnostics) {
    std::optional<Program> program = Binder(script, *robot, diagnostics).bind();
    if (program) program->robot = std::move(robot);
    return program;
}

Program loadProgram(const std::filesystem::path& path, std::shared_ptr<const engine::RobotModel> robot) {
    Diagnostics d;
    std::optional<Script> script = loadScript(path, d);
    std::optional<Program> program;
    if (script) program = bindScript(*script, std::move(robot), d);
    if (!program) {
        d.sortByLocation();
        throw InputError(std::move(d));
    }
    return std::move(*program);
}

}  // namespace rubicon::behaviours
