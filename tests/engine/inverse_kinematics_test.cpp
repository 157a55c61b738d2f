// Goals: inverse kinematics, numerical and in closed form, and relative goals.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "rubicon/engine/inverse_kinematics.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {
engine::Pose at(double x, double y, double z, double yawDegrees = 0) {
    engine::Pose p = engine::Pose::Identity();
    p.translation() = Eigen::Vector3d(x, y, z);
    p.linear() = Eigen::AngleAxisd(yawDegrees * units::degree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return p;
}
// The shipped crane without its `goals:` section: inverse kinematics is then numerical.
std::shared_ptr<const engine::RobotModel> numericalCrane() {
    std::ifstream in(test::sourceRoot() / "robots/tower-crane.robot.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text = text.substr(0, text.find("\ngoals:"));
    return test::robotFromText(text, "crane-numerical.robot.yaml");
}
}  // namespace

TEST(Goals, TheCraneReachesATargetInClosedFormAndNumericallyAlike) {
    auto closed = test::shippedRobot("tower-crane.robot.yaml");
    auto numerical = numericalCrane();
    ASSERT_FALSE(closed->goalFormulas().empty());
    ASSERT_TRUE(numerical->goalFormulas().empty());
    engine::Pose placement = at(5, -3, 0);
    for (const engine::Pose& target : {at(20, 8, 4), at(-15, 10, 3.2), at(5, -40, 30), at(50, -3, 0.5)}) {
        auto a = engine::solveGoal(*closed, placement, closed->initialValues(), target);
        auto b = engine::solveGoal(*numerical, placement, numerical->initialValues(), target);
        ASSERT_TRUE(a.reachable()) << a.positionError;
        ASSERT_TRUE(b.reachable()) << b.positionError;
        for (std::size_t p = 0; p < closed->parameterCount(); ++p) EXPECT_NEAR(a.values[p], b.values[p], 1e-6);
        EXPECT_FALSE(a.headingControlled);
    }
}

TEST(Goals, AnglesAreTheEquivalentNearestTheCurrentValue) {
    auto crane = test::shippedRobot("tower-crane.robot.yaml");
    std::vector<double> current = crane->initialValues();
    current[*crane->findParameter("theta")] = 350 * units::degree;
    auto goal = engine::solveGoal(*crane, engine::Pose::Identity(), current, at(20, -1, 10));  // at -2.86 deg
    EXPECT_NEAR(goal.values[*crane->findParameter("theta")], (360 - 2.862405226) * units::degree, 1e-6);
}

TEST(Goals, AnOutOfReachTargetIsSaid) {
    auto crane = test::shippedRobot("tower-crane.robot.yaml");
    auto far = engine::solveGoal(*crane, engine::Pose::Identity(), crane->initialValues(), at(70, 0, 10));
    EXPECT_FALSE(far.reachable());
    EXPECT_NEAR(far.positionError, 20.0, 1e-6);  // the trolley stops at 50 m
    auto near = engine::solveGoal(*numericalCrane(), engine::Pose::Identity(), crane->initialValues(), at(1, 0, 10));
    EXPECT_FALSE(near.reachable()) << "inside the trolley's 2.5 m minimum radius";
}

TEST(Goals, TheTowMotorMatchesPositionAndHeading) {
    auto tow = test::shippedRobot("tow-motor.robot.yaml");
    auto goal = engine::solveGoal(*tow, engine::Pose::Identity(), tow->initialValues(), at(10, 4, 0.1, 30));
    ASSERT_TRUE(goal.reachable()) << goal.positionError;
    EXPECT_TRUE(goal.headingControlled);
    EXPECT_LT(goal.headingError, 1e-9);
    const double theta = 30 * units::degree;
    EXPECT_NEAR(goal.values[*tow->findParameter("theta")], theta, 1e-9);
    EXPECT_NEAR(goal.values[*tow->findParameter("x")], 10 - 1.85 * std::cos(theta), 1e-7);
    EXPECT_NEAR(goal.values[*tow->findParameter("y")], 4 - 1.85 * std::sin(theta), 1e-7);
    EXPECT_NEAR(goal.values[*tow->findParameter("z")], 0.1, 1e-9);
}

TEST(Goals, RelativeGoalsFollowEachParametersOwnStep) {
    auto tow = test::shippedRobot("tow-motor.robot.yaml");
    const std::size_t x = *tow->findParameter("x"), y = *tow->findParameter("y"), theta = *tow->findParameter("theta"), z = *tow->findParameter("z");
    std::vector<double> now = tow->initialValues();
    now[theta] = 90 * units::degree;  // facing +y
    std::vector<double> goal = now;
    goal[x] = 1.0;  // one metre to its right
    goal[y] = 5.0;  // five metres ahead
    goal[z] = 1.0;
    EXPECT_NEAR(engine::relativeGoal(*tow, now, goal, x), 5.0, 1e-12) << "along its axis";
    EXPECT_NEAR(engine::relativeGoal(*tow, now, goal, y), -1.0, 1e-12) << "across it (to the left is +)";
    EXPECT_NEAR(engine::relativeGoal(*tow, now, goal, z), 1.0 - now[z], 1e-12) << "a plain parameter";
}

TEST(Goals, AClosedFormMustGiveEveryMovingParameter) {
    Diagnostics d = test::robotErrors(R"(robot: t
tool:
  parameters:
    x: {initial: 1, step: 0.5, min: 0, max: 10}
    z: {initial: 1, step: 0.5, min: 0, max: 10}
  transform: translate(x, 0, z)
parts:
  hook: {frame: tool, box: [1, 1, 1]}
goals:
  x: target.x
  z: target.q
)");
    const std::string all = d.formatAll();
    EXPECT_NE(all.find("11:6: error: unknown name 'target.q'"), std::string::npos) << all;
}
