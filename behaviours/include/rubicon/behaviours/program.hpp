#pragma once
// A motion-language script bound to one robot type: names resolved to parameters, dimensions
// checked, expressions compiled. This is what the interpreter runs.

#include <memory>
#include <string>
#include <vector>

#include "rubicon/behaviours/script.hpp"
#include "rubicon/engine/expression.hpp"
#include "rubicon/engine/robot_model.hpp"

namespace rubicon::behaviours {

// Expressions read value slots laid out in blocks of the robot's parameter count n: current
// values, goals, relative goals, minimums, maximums, var(p); then the script's named variables.
struct ProgramSlots {
    std::uint32_t parameters = 0;
    std::uint32_t variables = 0;
    std::uint32_t value(std::size_t p) const { return static_cast<std::uint32_t>(p); }
    std::uint32_t goal(std::size_t p) const { return parameters + static_cast<std::uint32_t>(p); }
    std::uint32_t relativeGoal(std::size_t p) const { return 2 * parameters + static_cast<std::uint32_t>(p); }
    std::uint32_t minimum(std::size_t p) const { return 3 * parameters + static_cast<std::uint32_t>(p); }
    std::uint32_t maximum(std::size_t p) const { return 4 * parameters + static_cast<std::uint32_t>(p); }
    std::uint32_t parameterVariable(std::size_t p) const { return 5 * parameters + static_cast<std::uint32_t>(p); }
    std::uint32_t variable(std::size_t v) const { return 6 * parameters + static_cast<std::uint32_t>(v); }
    std::uint32_t size() const { return 6 * parameters + variables; }
};

struct BoundCommand {
    Command::Kind kind = Command::Kind::move_to;
    std::size_t parameter = 0;
    engine::Expression argument;
    // move_dir only: the argument is an amount of the parameter (a length or an angle), so the
    // step is shortened to it and a zero amount means done; otherwise only its sign counts.
    bool argumentIsAmount = false;
    std::uint32_t relativeGoals = 0;  // bit p: the argument reads r_goal(p), computed when it is evaluated
    SourceLocation where;
    std::string text;
};

struct BoundStatement;

struct BoundModule {
    Label label = Label::default_;
    SourceLocation where;
    std::vector<BoundStatement> body;
};

struct BoundStatement {
    Statement::Kind kind = Statement::Kind::chain;
    SourceLocation where;
    std::vector<BoundCommand> commands;   // chain
    std::vector<BoundStatement> members;  // each
    std::vector<BoundModule> modules;     // which
    std::uint32_t targetSlot = 0;         // assign
    engine::Expression value;             // assign
    std::uint32_t relativeGoals = 0;      // assign: bit p: the value reads r_goal(p)
};

struct Program {
    std::string file;
    std::shared_ptr<const engine::RobotModel> robot;
    ProgramSlots slots;
    std::vector<std::string> variables;  // names of the named variables, by slot
    std::vector<BoundStatement> statements;
    bool usesRelativeGoals = false;  // whether any expression reads r_goal()
};

// Binds a parsed script to a robot; reports unknown or ambiguous names, commands on parameters
// without a step of their own, dimension mistakes and variables used before they are set.
std::optional<Program> bindScript(const Script& script, std::shared_ptr<const engine::RobotModel> robot, Diagnostics& diagnostics);

// Loads, parses and binds; throws InputError with every diagnostic.
Program loadProgram(const std::filesystem::path& path, std::shared_ptr<const engine::RobotModel> robot);

}  // namespace rubicon::behaviours
