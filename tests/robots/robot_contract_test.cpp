// One contract every robot file keeps: every shipped robot, and the gantry crane that exists only
// as a test file (rubicon has no code written for it).
#include <gtest/gtest.h>

#include <cmath>

#include "rubicon/behaviours/planner.hpp"
#include "rubicon/engine/collision_world.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/steering.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

// A robot file, at its dimensions' defaults or with a plan's settings of them.
struct RobotVariant {
    fs::path file;
    std::string label;  // "" at the defaults
    robots::Configuration configuration;
};

std::shared_ptr<const engine::RobotModel> load(const RobotVariant& v, Diagnostics& d) { return robots::loadRobotFile(v.file, d, v.configuration); }
std::shared_ptr<const engine::RobotModel> load(const RobotVariant& v) {
    Diagnostics d;
    auto model = load(v, d);
    if (!model) throw InputError(std::move(d));
    return model;
}

// Every shipped robot file and the gantry, each at its defaults and, where it declares
// dimensions, with all of them at their least and at their greatest.
std::vector<RobotVariant> robotVariants() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(test::sourceRoot() / "robots"))
        if (entry.path().string().ends_with(".robot.yaml")) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    files.push_back(test::sourceRoot() / "tests/data/gantry-crane.robot.yaml");
    std::vector<RobotVariant> variants;
    for (const fs::path& file : files) {
        variants.push_back({file, "", {}});
        const auto model = robots::loadRobotFile(file);
        if (model->definition().dimensions.empty()) continue;
        for (const char* end : {"least", "greatest"}) {
            RobotVariant v{file, end, {}};
            for (const engine::DimensionValue& dim : model->definition().dimensions) {
                robots::DimensionSetting setting;
                setting.name = dim.name;
                setting.value = std::string(end) == "least" ? dim.minimum : dim.maximum;
                setting.unit = dim.dimension;
                v.configuration.push_back(setting);
            }
            variants.push_back(std::move(v));
        }
    }
    return variants;
}

// A configuration in the middle of every range, where each parameter can step both ways.
std::vector<double> middle(const engine::RobotModel& m) {
    std::vector<double> v = m.initialValues();
    for (std::size_t p = 0; p < m.parameterCount(); ++p) {
        const auto& spec = m.parameter(p);
        if (spec.steppable()) v[p] = 0.5 * (spec.minimum + spec.maximum);
    }
    return v;
}

// Takes a planner's steps one at a time as the runner does: each committed only when its sweep
// is free. Returns the number taken before the first refused one (all of them when none is).
std::size_t follow(engine::CollisionWorld& world, engine::RobotId id, const std::vector<engine::MotionStep>& steps) {
    std::size_t taken = 0;
    for (const engine::MotionStep& step : steps) {
        const engine::StepVerdict verdict = world.checkStep(id, step, {});
        if (!verdict.valid()) break;
        world.setConfiguration(id, verdict.values);
        ++taken;
    }
    return taken;
}

// Whether the robot's every frame stands where it would at `goal` (an angle a whole turn away
// from the goal's value is the same place).
::testing::AssertionResult framesAt(const engine::CollisionWorld& world, engine::RobotId id, const engine::RobotModel& model,
                                    const std::vector<double>& goal) {
    std::vector<engine::Pose> expected(model.frames().size());
    engine::computeFramePoses(model, world.placement(id), goal, expected);
    const auto actual = world.framePoses(id);
    for (std::size_t f = 0; f < expected.size(); ++f)
        if (!actual[f].isApprox(expected[f], 1e-6))
            return ::testing::AssertionFailure() << "frame " << model.frames()[f].name << " is at " << actual[f].translation().transpose() << ", not "
                                                 << expected[f].translation().transpose();
    return ::testing::AssertionSuccess();
}

class RobotContract : public ::testing::TestWithParam<RobotVariant> {};

}  // namespace

TEST_P(RobotContract, LoadsWithoutErrorsOrWarnings) {
    Diagnostics d;
    auto model = load(GetParam(), d);
    ASSERT_TRUE(model) << d.formatAll();
    EXPECT_TRUE(d.all().empty()) << d.formatAll();
    EXPECT_FALSE(model->name().empty());
    EXPECT_FALSE(model->parts().empty());
    EXPECT_TRUE(model->load()) << "every shipped robot carries loads";
}

TEST_P(RobotContract, InitialConfigurationIsWithinLimits) {
    auto model = load(GetParam());
    EXPECT_FALSE(engine::findLimitViolation(*model, model->initialValues()));
}

TEST_P(RobotContract, EveryParameterStepsBothWaysAndBack) {
    auto model = load(GetParam());
    const std::vector<double> start = middle(*model);
    std::vector<engine::Pose> before(model->frames().size()), after(model->frames().size()), back(model->frames().size());
    engine::computeFramePoses(*model, engine::Pose::Identity(), start, before);
    std::size_t steppable = 0;
    for (std::size_t p = 0; p < model->parameterCount(); ++p) {
        if (!model->parameter(p).steppable()) continue;
        ++steppable;
        for (int direction : {+1, -1}) {
            std::vector<double> there(start.size()), returned(start.size());
            engine::applyStep(*model, start, engine::fullStep(*model, p, direction), there);
            EXPECT_FALSE(engine::findLimitViolation(*model, there)) << model->parameter(p).qualifiedName();
            EXPECT_NE(there[p], start[p]) << "a step of " << model->parameter(p).qualifiedName() << " changes it";
            engine::applyStep(*model, there, engine::fullStep(*model, p, -direction), returned);
            for (std::size_t q = 0; q < start.size(); ++q) EXPECT_NEAR(returned[q], start[q], 1e-9);
            // Forward kinematics agrees: some frame moves, and stepping back restores every frame.
            engine::computeFramePoses(*model, engine::Pose::Identity(), there, after);
            engine::computeFramePoses(*model, engine::Pose::Identity(), returned, back);
            double moved = 0.0;
            for (std::size_t f = 0; f < before.size(); ++f) {
                moved = std::max(moved, (after[f].translation() - before[f].translation()).norm() + (after[f].linear() - before[f].linear()).norm());
                EXPECT_TRUE(back[f].isApprox(before[f], 1e-9)) << model->frames()[f].name;
            }
            EXPECT_GT(moved, 0.0) << model->parameter(p).qualifiedName() << " moves no frame";
        }
    }
    EXPECT_GT(steppable, 0u);
}

TEST_P(RobotContract, ForwardKinematicsComposesTheTransforms) {
    auto model = load(GetParam());
    engine::Pose placement = engine::Pose::Identity();
    placement.translation() = Eigen::Vector3d(12, -7, 0);
    placement.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::vector<engine::Pose> frames(model->frames().size()), local(model->frames().size());
    const auto values = middle(*model);
    engine::computeFramePoses(*model, placement, values, frames);
    engine::computeFramePoses(*model, engine::Pose::Identity(), values, local);
    for (std::size_t f = 0; f < frames.size(); ++f) EXPECT_TRUE(frames[f].isApprox(placement * local[f], 1e-9));
    EXPECT_TRUE((engine::universalToBase(frames) * engine::baseToTool(frames)).isApprox(frames[engine::RobotModel::toolFrame], 1e-9));
}

TEST_P(RobotContract, MovesFreelyInAnEmptyWorldWithALoad) {
    auto model = load(GetParam());
    engine::CollisionWorld world;
    auto id = world.addRobot("robot", model, engine::Pose::Identity(), middle(*model));
    engine::CarriedLoad load{"pallet", {{engine::BoxShape{Eigen::Vector3d(0.5, 0.4, 0.3)}, engine::Pose::Identity()}}, engine::Pose::Identity(), 500};
    load.toolToObject.translation() = Eigen::Vector3d(0, 0, model->kind().find("crane") != std::string::npos ? -0.3 : 0.3);
    world.attachLoad(id, load);
    for (std::size_t p = 0; p < model->parameterCount(); ++p) {
        if (!model->parameter(p).steppable()) continue;
        for (int direction : {+1, -1}) {
            const auto step = engine::fullStep(*model, p, direction);
            auto verdict = world.checkStep(id, step, {});
            EXPECT_TRUE(verdict.valid()) << engine::describe(*model, step, verdict);
        }
    }
}

// The planner has no code per robot type either: from the robot file alone it finds a way between
// two free configurations, made of the robot's own steps, and every step passes its sweep.
TEST_P(RobotContract, ThePlannerFindsAWayOfItsOwnStepsBetweenTwoConfigurations) {
    auto model = load(GetParam());
    engine::CollisionWorld world;
    world.addObstacle(test::box("ground", {400, 400, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground));
    const std::vector<double> start = middle(*model);
    const auto id = world.addRobot("robot", model, engine::Pose::Identity(), start);
    const engine::Steering steering(*model);
    ASSERT_FALSE(steering.searched().empty());
    // Every searched parameter a fifth of its range (or five of its steps) away from the middle.
    std::vector<double> goal = start;
    for (std::size_t p : steering.searched()) {
        const auto& spec = model->parameter(p);
        const double span = spec.maximum - spec.minimum;
        goal[p] += std::isfinite(span) && span > 0 ? 0.2 * span : 5 * steering.scale(p);
    }
    ASSERT_TRUE(world.checkConfiguration(id, goal, {}).valid()) << "the goal this test chose is free";

    behaviours::PlanRequest request;
    request.goal = goal;
    request.seed = 7;
    const behaviours::PlanOutcome outcome = behaviours::planMotion(world, id, request, {});
    ASSERT_TRUE(outcome.solved) << outcome.describe({});
    EXPECT_GT(outcome.checks, 0u);
    for (const engine::MotionStep& step : outcome.steps) {
        ASSERT_LT(step.parameter, model->parameterCount());
        EXPECT_TRUE(model->parameter(step.parameter).steppable()) << "a step of the robot's own";
        EXPECT_GT(step.magnitude, 0.0);
        EXPECT_LE(step.magnitude, model->parameter(step.parameter).step + 1e-12) << "no longer than its step";
    }
    EXPECT_EQ(follow(world, id, outcome.steps), outcome.steps.size());
    EXPECT_TRUE(framesAt(world, id, *model, goal));
}

TEST_P(RobotContract, LoadChartNeverRisesWithRadius) {
    auto model = load(GetParam());
    const auto& load = *model->load();
    double previous = load.capacityAt(0.0);
    EXPECT_GT(previous, 0.0);
    for (double r = 0.0; r <= 120.0; r += 0.5) {
        const double c = load.capacityAt(r);
        EXPECT_LE(c, previous + 1e-9) << "at " << r << " m";
        EXPECT_LE(c, load.maximumMass);
        previous = c;
    }
}

INSTANTIATE_TEST_SUITE_P(EveryRobotFile, RobotContract, ::testing::ValuesIn(robotVariants()),
                         [](const ::testing::TestParamInfo<RobotVariant>& param) {
                             std::string name = param.param.file.filename().string();
                             name = name.substr(0, name.find('.'));
                             if (!param.param.label.empty()) name += "_at_its_" + param.param.label;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

TEST(GantryCrane, ARobotTypeDefinedOnlyByAFileMovesAsItsRulesSay) {
    auto gantry = robots::loadRobotFile(test::sourceRoot() / "tests/data/gantry-crane.robot.yaml");
    EXPECT_EQ(gantry->parameterCount(), 3u);
    engine::CollisionWorld world;
    world.addObstacle(test::box("ground", {100, 100, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground));
    world.addObstacle(test::box("stack", {3, 3, 4}, {6, 0, 2}));
    auto id = world.addRobot("gantry", gantry, engine::Pose::Identity(), gantry->initialValues());
    const std::size_t x = *gantry->findParameter("x"), y = *gantry->findParameter("y"), z = *gantry->findParameter("z");
    auto stepMany = [&](std::size_t p, int direction, int n) {
        for (int i = 0; i < n; ++i) {
            auto verdict = world.checkStep(id, engine::fullStep(*gantry, p, direction), {});
            if (!verdict.valid()) return verdict;
            world.setConfiguration(id, verdict.values);
        }
        return engine::StepVerdict{};
    };
    EXPECT_TRUE(stepMany(y, +1, 4).valid());   // trolley 1 m along the bridge
    EXPECT_TRUE(stepMany(z, -1, 20).valid());  // hook down to 2 m
    auto blocked = stepMany(x, +1, 40);        // bridge travel: the hook meets the stack
    EXPECT_EQ(blocked.outcome, engine::StepOutcome::contact);
    EXPECT_EQ(blocked.obstacle, "stack");
    EXPECT_EQ(blocked.movingBody, "hook");
    const auto tool = world.framePoses(id)[engine::RobotModel::toolFrame].translation();
    EXPECT_NEAR(tool.y(), 1.0, 1e-9);
    EXPECT_NEAR(tool.z(), 2.0, 1e-9);
    EXPECT_LT(tool.x(), 6.0 - 1.5 - 0.2 + 1e-9);
    EXPECT_GT(tool.x(), 6.0 - 1.5 - 0.2 - 0.4 - 1e-9);
}

TEST(GantryCrane, ThePlannerLiftsTheHookOverWhatStandsInTheWay) {
    auto gantry = robots::loadRobotFile(test::sourceRoot() / "tests/data/gantry-crane.robot.yaml");
    engine::CollisionWorld world;
    world.addObstacle(test::box("ground", {100, 100, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground));
    world.addObstacle(test::box("wall", {3, 19, 4}, {6, 0, 2}));
    const std::size_t x = *gantry->findParameter("x"), z = *gantry->findParameter("z");
    std::vector<double> start = gantry->initialValues();
    start[z] = 2.0;  // the hook low, before a wall
    const auto id = world.addRobot("gantry", gantry, engine::Pose::Identity(), start);
    std::vector<double> goal = start;
    goal[x] = 12.0;  // low on its other side
    behaviours::PlanRequest request;
    request.goal = goal;
    const behaviours::PlanOutcome outcome = behaviours::planMotion(world, id, request, {});
    ASSERT_TRUE(outcome.solved) << outcome.describe({});
    double highest = 0.0;
    engine::CollisionWorld replayed;
    replayed.addObstacle(test::box("ground", {100, 100, 1}, {0, 0, -0.5}, engine::ObstacleKind::ground));
    replayed.addObstacle(test::box("wall", {3, 19, 4}, {6, 0, 2}));
    const auto again = replayed.addRobot("gantry", gantry, engine::Pose::Identity(), start);
    for (const engine::MotionStep& step : outcome.steps) {
        const engine::StepVerdict verdict = replayed.checkStep(again, step, {});
        ASSERT_TRUE(verdict.valid()) << engine::describe(*gantry, step, verdict);
        replayed.setConfiguration(again, verdict.values);
        highest = std::max(highest, verdict.values[z]);
    }
    EXPECT_GT(highest, 4.0) << "over the 4 m wall: it spans the bridge between its legs, so no way leads beside it";
    EXPECT_TRUE(framesAt(replayed, again, *gantry, goal));
}
