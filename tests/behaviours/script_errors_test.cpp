// Parsing and binding scripts: the shipped scripts are valid; mistakes are located errors.
#include <gtest/gtest.h>

#include "rubicon/behaviours/program.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

std::vector<std::string> errors(const std::string& script, const std::string& robot = "tower-crane.robot.yaml") {
    Diagnostics d;
    auto source = std::make_shared<SourceText>(SourceText{"s.motion", script});
    auto parsed = behaviours::parseScript(source, d);
    if (parsed) behaviours::bindScript(*parsed, test::shippedRobot(robot), d);
    std::vector<std::string> out;
    for (const Diagnostic& item : d.all())
        if (item.severity == Severity::error)
            out.push_back(std::to_string(item.where.line) + ":" + std::to_string(item.where.column) + ": " + item.message);
    return out;
}
std::string first(const std::string& script, const std::string& robot = "tower-crane.robot.yaml") {
    auto all = errors(script, robot);
    return all.empty() ? "(no error)" : all.front();
}

}  // namespace

TEST(Scripts, TheShippedScriptsBindToTheirRobots) {
    for (const auto& [script, robot] :
         {std::pair{"tower-crane.paper.motion", "tower-crane.robot.yaml"}, std::pair{"tower-crane.site.motion", "tower-crane.robot.yaml"},
          std::pair{"tow-motor.motion", "tow-motor.robot.yaml"}}) {
        EXPECT_NO_THROW(behaviours::loadProgram(test::sourceRoot() / "behaviours" / script, test::shippedRobot(robot))) << script;
    }
    auto paper = behaviours::loadProgram(test::sourceRoot() / "behaviours/tower-crane.paper.motion", test::shippedRobot("tower-crane.robot.yaml"));
    ASSERT_EQ(paper.statements.size(), 5u);
    EXPECT_EQ(paper.statements[2].commands.size(), 2u);
    EXPECT_EQ(paper.statements[4].modules.size(), 2u);
    EXPECT_EQ(paper.statements[2].commands[0].text, "move_to (θ, goal(θ))");
}

TEST(Scripts, SyntaxErrorsAreLocated) {
    EXPECT_EQ(first("chain { move_to(z, ) };"), "1:20: expected a number, a name or '(', found ')'");
    EXPECT_EQ(first("chain { move_to(z 1) };"), "1:19: expected ',' after the parameter, found '1'");
    EXPECT_EQ(first("chain { move_to(z, 1) ;"), "1:23: expected ',' or '}' after a command of the chain, found ';'");
    EXPECT_EQ(first("chain { jump(z, 1) };"), "1:9: expected a command (move_to, move_dir or search), found 'jump'");
    EXPECT_EQ(first("chain { search(z) };"), "1:16: search takes nothing: it goes to the phase's goal; found 'z'");
    EXPECT_EQ(first("chain { search(), search };"), "(no error)");
    EXPECT_EQ(first("move_to(z, 1);"), "1:1: a command must be inside chain { ... } or each { ... }, like chain { move_to(...) }");
    EXPECT_EQ(first("which { transprt: chain { move_to(z, 1) }; };"), "1:9: unknown label 'transprt'; did you mean 'transport'?");
    EXPECT_EQ(first("units length deg;"), "1:14: 'deg' is not a unit of length");
    EXPECT_EQ(first("chain { move_to(z, max(z, 30 + goal(z)) };"), "1:41: expected ')' to close '(' at column 16, found '}'");
    EXPECT_EQ(first("each { a = 1 };"), "1:8: a member of each is a command, a chain, an each or a which, not 'a'");
    EXPECT_EQ(first("chain { move_to(z, 1) } $"), "1:25: unexpected character '$'");
}

TEST(Scripts, SeveralSyntaxErrorsInOnePass) {
    const auto all =
        errors("chain { move_to(z, ) };\nchain { move_to(x 1) };\nchain { move_to(θ, goal(θ)) };\nwhich { nowhere: chain { move_to(z, 1) }; };\n");
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].substr(0, 4), "1:20");
    EXPECT_EQ(all[1].substr(0, 4), "2:19");
    EXPECT_EQ(all[2].substr(0, 3), "4:9");
}

TEST(Scripts, NamesAndDimensionsAreCheckedAgainstTheRobot) {
    EXPECT_EQ(first("chain { move_to(w, 1) };"), "1:17: robot 'tower-crane' has no parameter 'w'; did you mean 'x'?");
    EXPECT_EQ(first("chain { move_to(z, 30 deg) };"), "1:20: expected a length, but this is an angle");
    EXPECT_EQ(first("chain { move_dir(z, 5 deg) };"),
              "1:21: move_dir takes a direction (a plain number) or an amount of tool.z (a length), not an angle");
    EXPECT_EQ(first("chain { move_to(θ, goal(x)) };"), "1:20: expected an angle, but this is a length");
    EXPECT_EQ(first("chain { move_to(z, clear) };\nclear = 3;"), "1:20: variable 'clear' is used before it is set");
    EXPECT_EQ(first("z = 3;"), "1:1: 'z' is a parameter of robot 'tower-crane' and cannot be assigned; use var(z) = ... for a value kept with it");
    EXPECT_EQ(first("chain { move_to(z, var(z)) };"), "1:20: var(z) is used before it is set");
    EXPECT_EQ(first("chain { move_to(z, goal(3)) };"), "1:20: goal takes one parameter name, like goal(z)");
    EXPECT_EQ(first("chain { move_to(x, sin(z)) };"), "1:24: sin expects an angle, not a length");
    // The tow-motor's y has no step of its own: rules 3 and 4 move it.
    EXPECT_EQ(first("chain { move_to(y, 1) };", "tow-motor.robot.yaml"),
              "1:17: base.y has no step of its own (its step is 0), so a command cannot move it");
}

TEST(Scripts, AnAmbiguousBareNameNeedsItsTransform) {
    const auto model = test::robotFromText(R"(
robot: both
base:
  parameters:
    x: {initial: 0, step: 1, min: -5, max: 5}
tool:
  parameters:
    x: {initial: 0, step: 1, min: -5, max: 5}
parts:
  b: {box: [1, 1, 1]}
)");
    Diagnostics d;
    auto source = std::make_shared<SourceText>(SourceText{"s.motion", "chain { move_to(x, 1) };\nchain { move_to(tool.x, base.x) };"});
    auto parsed = behaviours::parseScript(source, d);
    ASSERT_TRUE(parsed);
    EXPECT_FALSE(behaviours::bindScript(*parsed, model, d));
    ASSERT_EQ(d.errorCount(), 1u) << d.formatAll();
    EXPECT_EQ(d.all()[0].message, "'x' is ambiguous for robot 'both': write 'base.x' or 'tool.x'");
    EXPECT_EQ(d.all()[0].where.line, 1u);
}

TEST(Scripts, HostileNestingIsRefusedNotFollowed) {
    std::string deep;
    for (int i = 0; i < 200; ++i) deep += "each { ";
    EXPECT_NE(first(deep).find("nested too deeply"), std::string::npos);
    EXPECT_NE(first("chain { move_to(z, " + std::string(500, '(') + "1" + std::string(500, ')') + ") };").find("nested too deeply"),
              std::string::npos);
}
