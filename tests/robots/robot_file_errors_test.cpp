// Bad robot files: each gives an error at file:line:column saying what was expected.
#include <gtest/gtest.h>

#include "test_support.hpp"

using namespace rubicon;

namespace {

// A valid file with one line replaced, so that each test names only what it breaks.
std::string robotWith(const std::string& parameterLines, const std::string& extra = "",
                      const std::string& parts = "  hook: {frame: tool, box: [1, 1, 1]}\n") {
    return "robot: test\ntool:\n  parameters:\n" + parameterLines + "  transform: translate(x, 0, z)\n" + extra + "parts:\n" + parts;
}
const std::string kGood = "    x: {initial: 1, step: 0.5, min: 0, max: 10}\n    z: {initial: 1, step: 0.5, min: 0, max: 10}\n";

// The first error as "line:column: message".
std::string firstError(const std::string& yaml) {
    Diagnostics d = test::robotErrors(yaml);
    for (const Diagnostic& item : d.all())
        if (item.severity == Severity::error) return std::to_string(item.where.line) + ":" + std::to_string(item.where.column) + ": " + item.message;
    return "(no error)";
}

}  // namespace

TEST(RobotFileErrors, TheGoodBaseFileLoads) { EXPECT_TRUE(test::robotFromText(robotWith(kGood))); }

TEST(RobotFileErrors, UnknownParameter) {
    EXPECT_EQ(firstError(robotWith(kGood + "    w: {initial: 0, step: 1, min: 0, max: 1}\n")),
              "6:5: unknown parameter 'w'; expected x, y, z, psi, phi or theta (did you mean 'x'?)");
}

TEST(RobotFileErrors, RuleNamingAnUnknownVariable) {
    EXPECT_EQ(firstError(robotWith(kGood, "rules:\n  - x <- x + q_step\n")), "8:14: unknown name 'q_step'; did you mean 'x_step'?");
}

TEST(RobotFileErrors, MinimumGreaterThanMaximum) {
    EXPECT_EQ(firstError(robotWith("    x: {initial: 1, step: 0.5, min: 12, max: 10}\n    z: {initial: 1, step: 0.5, min: 0, max: 10}\n")),
              "4:37: min of tool.x (12 m) is greater than its max (10 m)");
}

TEST(RobotFileErrors, InitialValueOutsideItsLimits) {
    EXPECT_EQ(firstError(robotWith("    x: {initial: 11, step: 0.5, min: 0, max: 10}\n    z: {initial: 1, step: 0.5, min: 0, max: 10}\n")),
              "4:18: initial value of tool.x (11 m) is outside its limits [0 m, 10 m]");
}

TEST(RobotFileErrors, NegativeStep) {
    EXPECT_EQ(firstError(robotWith("    x: {initial: 1, step: -0.5, min: 0, max: 10}\n    z: {initial: 1, step: 0.5, min: 0, max: 10}\n")),
              "4:27: step of tool.x is -0.5 m; a step must not be negative (its sign is chosen when it is taken)");
}

TEST(RobotFileErrors, NotANumberAndInfinity) {
    for (const char* bad : {".nan", ".inf", "-.inf", "nan", "inf", "1e999"}) {
        const std::string line =
            std::string("    x: {initial: ") + bad + ", step: 0.5, min: 0, max: 10}\n" + "    z: {initial: 1, step: 0.5, min: 0, max: 10}\n";
        const std::string message = firstError(robotWith(line));
        EXPECT_EQ(message.substr(0, 5), "4:18:") << bad << ": " << message;
        EXPECT_NE(message.find("initial of tool.x must be a length"), std::string::npos) << message;
    }
}

TEST(RobotFileErrors, WrongUnit) {
    EXPECT_EQ(firstError(robotWith("    x: {initial: 1, step: 5 deg, min: 0, max: 10}\n    z: {initial: 1, step: 0.5, min: 0, max: 10}\n")),
              "4:27: step of tool.x must be a length, but 'deg' is a unit of angle");
}

TEST(RobotFileErrors, MissingMesh) {
    EXPECT_EQ(firstError(robotWith(kGood, "", "  hook: {frame: tool, mesh: {file: missing.obj}}\n")),
              "8:36: mesh file '" + (test::temporaryFolder() / "missing.obj").string() + "' does not exist");
}

TEST(RobotFileErrors, UnreadableMesh) {
    test::writeFile("not-a-mesh.stl", "garbage that is no mesh at all\n");
    const std::string message = firstError(robotWith(kGood, "", "  hook: {frame: tool, mesh: {file: not-a-mesh.stl}}\n"));
    EXPECT_EQ(message.substr(0, 5), "8:36:") << message;
    EXPECT_NE(message.find("cannot read mesh"), std::string::npos) << message;
}

TEST(RobotFileErrors, AmbiguousBareName) {
    const std::string yaml =
        "robot: t\nbase:\n  parameters:\n    x: {initial: 0, step: 1, min: -5, max: 5}\n"
        "tool:\n  parameters:\n    x: {initial: 0, step: 1, min: -5, max: 5}\n"
        "rules:\n  - base.x <- x + base.x_step\nparts:\n  b: {box: [1, 1, 1]}\n";
    EXPECT_EQ(firstError(yaml), "9:15: 'x' is ambiguous: the base and the tool both have it; write 'base.x' or 'tool.x'");
}

TEST(RobotFileErrors, UnknownAndDuplicateKeys) {
    EXPECT_EQ(firstError(robotWith(kGood, "colour: red\n")),
              "7:1: unknown key 'colour' in a robot file; expected robot, kind, "
              "description, sources, units, dimensions, time_step, base, tool, rules, frames, parts, load or goals");
    EXPECT_EQ(firstError(robotWith(kGood, "", "  hook: {frame: tool, box: [1, 1, 1], frame: base}\n")), "8:39: duplicate key 'frame' in part 'hook'");
}

TEST(RobotFileErrors, SyntaxErrorsInRulesAndTransforms) {
    EXPECT_EQ(firstError(robotWith(kGood, "rules:\n  - x <- x + * 2\n")), "8:14: expected a number, a name or '(', found '*'");
    EXPECT_EQ(firstError(robotWith(kGood, "rules:\n  - x = x + x_step\n")), "8:7: expected '<-' after the rule's parameter, found '='");
    EXPECT_EQ(firstError(robotWith(kGood, "rules:\n  - x <- x + theta\n")),
              "8:14: unknown name 'theta'; expected tool.x, tool.x_initial, tool.x_step, tool.z, "
              "tool.z_initial, tool.z_step, x, x_initial, x_step, z, z_initial or z_step");
    EXPECT_EQ(firstError("robot: t\ntool:\n  parameters:\n" + kGood + "  transform: translate(x, 0) * rotat_z(z)\nparts:\n  b: {box: [1, 1, 1]}\n"),
              "6:14: translate takes 3 arguments, not 2");
}

TEST(RobotFileErrors, FrameCycleAndUnknownFrame) {
    EXPECT_EQ(firstError(robotWith(kGood, "frames:\n  a: b * translate(0, 0, 1)\n  b: a * translate(0, 0, 1)\n")),
              "8:3: frame 'a' is its own ancestor");
    EXPECT_EQ(firstError(robotWith(kGood, "frames:\n  a: jb * translate(0, 0, 1)\n")), "8:6: unknown frame 'jb'; expected base, tool or a");
}

TEST(RobotFileErrors, EmptyBinaryAndNonYamlFiles) {
    EXPECT_EQ(firstError(""), "1:1: file is empty; expected a YAML mapping");
    EXPECT_EQ(firstError(std::string("robot: t\0\x01\x02", 12)), "0:0: is a binary file, expected text (UTF-8)");
    EXPECT_EQ(firstError("robot: [unclosed\n"), "2:1: YAML syntax: end of sequence flow not found");
    EXPECT_EQ(firstError("- just\n- a list\n"), "1:1: a robot file must be a mapping of keys to values");
}

TEST(RobotFileErrors, SeveralErrorsInOnePass) {
    Diagnostics d =
        test::robotErrors(robotWith("    x: {initial: 11, step: -1, min: 0, max: 10}\n    w: {}\n", "", "  hook: {frame: tol, box: [1, 1, 1]}\n"));
    EXPECT_GE(d.errorCount(), 3u) << d.formatAll();
}
