#pragma once
// The motion language's syntax tree and parser (docs/motion-language.md). A script is parsed
// without knowing its robot; binding it to a robot (program.hpp) resolves names and dimensions.
//
//   script    := { 'units' unit-decl ';' | statement }
//   statement := chain | each | which | assignment        (each may be followed by ';')
//   chain     := 'chain' '{' command { ',' command } '}'
//   each      := 'each' '{' member { ',' member } '}'      member := command | statement
//   which     := 'which' '{' { label ':' { statement } } '}'
//   assignment:= name '=' expr  |  'var' '(' parameter ')' '=' expr
//   command   := ('move_to' | 'move_dir') '(' parameter ',' expr ')'  |  'search'

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::behaviours {

struct ParameterName {
    std::string name;  // ASCII spelling: theta for θ
    SourceLocation where;
};

struct Command {
    // search: a step of a way to the phase's goal that the planner behind the script finds
    // (docs/motion-language.md, "Search"); it has no parameter or argument.
    enum class Kind : std::uint8_t { move_to, move_dir, search };
    Kind kind = Kind::move_to;
    ParameterName parameter;
    text::ExprNode argument;
    SourceLocation where;
    std::string text;  // as written, for traces and messages
};

// The situations a `which` module can be chosen for.
enum class Label : std::uint8_t { default_, transport, to_pickup, placing, returning, loaded, empty };
std::string_view name(Label label);
std::optional<Label> labelFromName(std::string_view name);

struct Statement;

struct Module {
    Label label = Label::default_;
    SourceLocation where;
    std::vector<Statement> body;
};

struct Statement {
    enum class Kind : std::uint8_t { chain, each, which, assign };
    Kind kind = Kind::chain;
    SourceLocation where;
    std::vector<Command> commands;   // chain
    std::vector<Statement> members;  // each: a bare command is a one-command chain
    std::vector<Module> modules;     // which
    // assign: `name = value` or `var(parameter) = value`
    std::string variable;
    std::optional<ParameterName> parameterVariable;
    text::ExprNode value;
};

struct Script {
    std::shared_ptr<const SourceText> source;
    units::DefaultUnits units;  // `units length cm;` changes what bare numbers mean
    std::vector<Statement> statements;
};

// Parses a script; reports every syntax error it can find (it resynchronises at ';' and '}')
// and returns nothing when there was one.
std::optional<Script> parseScript(std::shared_ptr<const SourceText> source, Diagnostics& diagnostics);
std::optional<Script> loadScript(const std::filesystem::path& path, Diagnostics& diagnostics);

}  // namespace rubicon::behaviours
