// Each construct of the motion language alone: chain, each, which, assignments, budgets, livelock.
#include <gtest/gtest.h>

#include <algorithm>

#include "rubicon/behaviours/program.hpp"
#include "rubicon/behaviours/runner.hpp"
#include "rubicon/engine/units.hpp"
#include "scenes.hpp"

using namespace rubicon;
using behaviours::Phase;

namespace {

// What the interpreter tried, in order: "+" committed, "-" refused, then the command's text.
struct Log : behaviours::Observer {
    std::vector<std::string> events;
    void committed(const behaviours::Proposal& p) override { events.push_back("+" + p.command->text); }
    void refused(const behaviours::Proposal& p, const engine::StepVerdict&) override { events.push_back("-" + p.command->text); }
    void replaced(const behaviours::BoundStatement&, std::size_t member) override {
        events.push_back("replaced by member " + std::to_string(member + 1));
    }
    void finished(const behaviours::Finished& f) override {
        static const char* const causes[] = {"none", "blocked", "over_capacity", "livelock", "budget", "internal"};
        events.push_back(f.success ? std::string("done") : std::string("failed: ") + causes[static_cast<int>(f.cause)]);
    }
};

struct Box {
    std::shared_ptr<const engine::RobotModel> model = test::boxRobot({1, 1, 1}, 0.5, 5.0);
    engine::CollisionWorld world;
    engine::RobotId id = world.addRobot("box", model, engine::Pose::Identity(), model->initialValues());
    std::vector<behaviours::CommittedStep> trajectory;
    Log log;

    double value(const char* p) const { return world.configuration(id)[*model->findParameter(p)]; }
    behaviours::BehaviourRun run(const std::string& script, behaviours::Situation situation = {Phase::transport, false},
                                 behaviours::Budget budget = {}) {
        Diagnostics d;
        auto source = std::make_shared<SourceText>(SourceText{"test.motion", script});
        auto parsed = behaviours::parseScript(source, d);
        EXPECT_TRUE(parsed) << d.formatAll();
        if (!parsed) return failed("did not parse");
        program_ = behaviours::bindScript(*parsed, model, d);
        EXPECT_TRUE(program_) << d.formatAll();
        if (!program_) return failed("did not bind");
        std::vector<double> goals(model->parameterCount(), 0.0);
        behaviours::RunOptions options;
        options.observer = &log;
        options.budget = budget;
        return behaviours::runBehaviour(world, id, *program_, goals, situation, {}, 0.0, trajectory, options);
    }

private:
    static behaviours::BehaviourRun failed(std::string why) {
        behaviours::BehaviourRun run;
        run.success = false;
        run.reason = std::move(why);
        return run;
    }
    std::optional<behaviours::Program> program_;
};

int count(const std::vector<std::string>& events, const std::string& e) { return static_cast<int>(std::count(events.begin(), events.end(), e)); }

}  // namespace

TEST(Chain, FallsBackWhenBlockedAndReturnsToThePreviousCommand) {
    Box b;
    b.world.addObstacle(test::box("wall", {0.2, 10, 2}, {2.0, 0, 0}));  // x from 1.9 to 2.1, top at z = 1
    auto run = b.run("chain { move_to(x, 4), move_dir(z, 1) };");
    ASSERT_TRUE(run.success) << run.reason;
    EXPECT_DOUBLE_EQ(b.value("x"), 4.0);
    // The 1 m box slides over the wall only with its bottom above the top: at z = 1.5 it would
    // touch it, which a strict step may not, so z = 2 after four raises. After every raise the
    // chain tries x again, refused until the box clears.
    EXPECT_DOUBLE_EQ(b.value("z"), 2.0);
    const std::vector<std::string> expected{"+move_to(x, 4)", "+move_to(x, 4)",  "-move_to(x, 4)", "+move_dir(z, 1)",
                                            "-move_to(x, 4)", "+move_dir(z, 1)", "-move_to(x, 4)", "+move_dir(z, 1)",
                                            "-move_to(x, 4)", "+move_dir(z, 1)", "+move_to(x, 4)"};
    ASSERT_GE(b.log.events.size(), expected.size());
    EXPECT_EQ(std::vector<std::string>(b.log.events.begin(), b.log.events.begin() + 11), expected);
    EXPECT_EQ(b.log.events.back(), "done") << "the observer hears the end, once";
    EXPECT_EQ(std::count(b.log.events.begin(), b.log.events.end(), "done"), 1);
}

TEST(Chain, ThreeCommandsClimbBackOneAtATime) {
    Box b;
    b.world.addObstacle(test::box("wall", {0.2, 10, 2}, {0.7, 0, 0}));   // blocks x at once
    b.world.addObstacle(test::box("roof", {10, 10, 0.2}, {0, 0, 0.7}));  // blocks z at once
    auto run = b.run("chain { move_to(x, 1), move_dir(z, 1), move_dir(y, -1) };");
    ASSERT_TRUE(run.success) << run.reason;  // once y has taken it past the 10 m wall, x goes on
    // x blocked, z blocked, y committed: then z is tried again (the previous command), not x.
    ASSERT_GE(b.log.events.size(), 4u);
    EXPECT_EQ(b.log.events[0], "-move_to(x, 1)");
    EXPECT_EQ(b.log.events[1], "-move_dir(z, 1)");
    EXPECT_EQ(b.log.events[2], "+move_dir(y, -1)");
    EXPECT_EQ(b.log.events[3], "-move_dir(z, 1)");
}

TEST(Chain, FailsWhenEveryCommandIsBlockedAndSaysWhy) {
    Box b;
    b.world.addObstacle(test::box("wall", {0.2, 10, 10}, {1.2, 0, 0}));
    auto run = b.run("chain { move_to(x, 3),\n  move_dir(z, dir(z, max(z))) };", {}, {5, 1000});
    ASSERT_FALSE(run.success);
    // Five raises (the budget), then the run stops with where it was.
    EXPECT_NE(run.reason.find("test.motion:1: step budget exhausted: 5 steps committed"), std::string::npos) << run.reason;
    EXPECT_EQ(run.cause, behaviours::Cause::budget);
    ASSERT_FALSE(b.log.events.empty());
    EXPECT_EQ(b.log.events.back(), "failed: budget");
}

TEST(Chain, ALimitBlocksLikeAnObstacle) {
    Box b;
    b.world.addObstacle(test::box("wall", {0.2, 5000, 10}, {1.2, 0, 0}));
    auto run = b.run("chain { move_to(x, 3), move_dir(y, -1) };", {}, {100000, 1000000});
    ASSERT_FALSE(run.success);
    EXPECT_EQ(run.cause, behaviours::Cause::blocked);
    ASSERT_FALSE(b.log.events.empty());
    EXPECT_EQ(b.log.events.back(), "failed: blocked");
    EXPECT_NE(run.reason.find("chain failed: every command was blocked; move_to(x, 3): body would hit 'wall'"), std::string::npos) << run.reason;
    EXPECT_NE(run.reason.find("move_dir(y, -1): base.y would be"), std::string::npos) << run.reason;
    EXPECT_DOUBLE_EQ(b.value("y"), -1000.0);  // it went to its limit first
    // The same as data: the chain, where it is, and what stopped each command.
    const behaviours::Reason& why = run.why;
    EXPECT_EQ(why.of, behaviours::Reason::Of::chain);
    EXPECT_EQ(why.where.line, 1u);
    EXPECT_EQ(why.where.column, 1u);
    ASSERT_EQ(why.parts.size(), 2u);
    EXPECT_EQ(why.parts[0].what, behaviours::Reason::What::obstacle);
    EXPECT_EQ(why.parts[0].blocker, "wall");
    EXPECT_EQ(why.parts[0].command, "move_to(x, 3)");
    EXPECT_EQ(why.parts[0].parameter, "base.x");
    EXPECT_EQ(why.parts[0].where.column, 9u);
    EXPECT_EQ(why.parts[1].what, behaviours::Reason::What::limit);
    EXPECT_EQ(why.parts[1].parameter, "base.y");
    EXPECT_EQ(why.parts[1].where.column, 24u);
    EXPECT_EQ(why.sentence(), run.reason) << "the sentence is made from the data";
    EXPECT_EQ(why.cause(), run.cause);
}

TEST(Each, ReplacesItsMemberOnlyOnFailure) {
    Box free;
    ASSERT_TRUE(free.run("each { move_to(x, 2), move_to(y, 2) };").success);
    EXPECT_DOUBLE_EQ(free.value("x"), 2.0);
    EXPECT_DOUBLE_EQ(free.value("y"), 0.0) << "the second member never ran";

    Box blocked;
    blocked.world.addObstacle(test::box("wall", {0.2, 1.2, 10}, {1.7, 0, 0}));
    auto run = blocked.run("each { move_to(x, 2), move_to(y, 2) };");
    ASSERT_TRUE(run.success) << run.reason;
    EXPECT_DOUBLE_EQ(blocked.value("x"), 1.0) << "the first member went as far as it could";
    EXPECT_DOUBLE_EQ(blocked.value("y"), 2.0) << "then the second replaced it";
    EXPECT_EQ(count(blocked.log.events, "replaced by member 2"), 1);
}

TEST(Each, FailsWhenEveryMemberFails) {
    Box b;
    b.world.addObstacle(test::box("wall", {0.2, 10, 10}, {1.2, 0, 0}));
    b.world.addObstacle(test::box("side", {10, 0.2, 10}, {0, 1.2, 0}));
    auto run = b.run("each { move_to(x, 2), chain { move_to(y, 2) } };");
    ASSERT_FALSE(run.success);
    EXPECT_NE(run.reason.find("test.motion:1: each failed: every member failed; member 1: "), std::string::npos) << run.reason;
    EXPECT_NE(run.reason.find("member 2: "), std::string::npos) << run.reason;
    EXPECT_EQ(run.why.of, behaviours::Reason::Of::each);
    ASSERT_EQ(run.why.parts.size(), 2u);
    EXPECT_EQ(run.why.parts[1].of, behaviours::Reason::Of::chain);
    ASSERT_EQ(run.why.parts[1].parts.size(), 1u);
    EXPECT_EQ(run.why.parts[1].parts[0].blocker, "side");
    EXPECT_EQ(run.why.parts[1].parts[0].what, behaviours::Reason::What::obstacle);
    EXPECT_EQ(run.why.sentence(), run.reason);
}

TEST(Which, PicksTheFirstModuleWhoseLabelHolds) {
    const std::string script = R"(which {
  transport: chain { move_to(x, 1) };
  loaded:    chain { move_to(y, 1) };
  default:   chain { move_to(z, 1) };
};)";
    Box transport;
    ASSERT_TRUE(transport.run(script, {Phase::transport, true}).success);
    EXPECT_DOUBLE_EQ(transport.value("x"), 1.0);
    EXPECT_DOUBLE_EQ(transport.value("y"), 0.0);
    Box loaded;
    ASSERT_TRUE(loaded.run(script, {Phase::placing, true}).success);
    EXPECT_DOUBLE_EQ(loaded.value("y"), 1.0);
    EXPECT_DOUBLE_EQ(loaded.value("x"), 0.0);
    Box otherwise;
    ASSERT_TRUE(otherwise.run(script, {Phase::returning, false}).success);
    EXPECT_DOUBLE_EQ(otherwise.value("z"), 1.0);
    Box none;
    ASSERT_TRUE(none.run("which { placing: chain { move_to(x, 1) }; };", {Phase::returning, false}).success);
    EXPECT_DOUBLE_EQ(none.value("x"), 0.0) << "no module holds: nothing to do";
}

TEST(Assignments, VariablesAndVarOfAParameterKeepTheirValue) {
    Box b;
    auto run = b.run(R"(
start = x + 2;          # evaluated once, here
var(z) = 1.5;
chain { move_to(x, start) };
chain { move_to(z, var(z)) };
chain { move_to(y, start - 1) };   # x has moved, but start has not
)");
    ASSERT_TRUE(run.success) << run.reason;
    EXPECT_DOUBLE_EQ(b.value("x"), 2.0);
    EXPECT_DOUBLE_EQ(b.value("z"), 1.5);
    EXPECT_DOUBLE_EQ(b.value("y"), 1.0);
}

TEST(Commands, MoveToLandsOnItsTargetAndClampsItToTheLimits) {
    Box b;
    ASSERT_TRUE(b.run("chain { move_to(x, 1.3) }; chain { move_to(theta, 7 deg) };").success);
    EXPECT_DOUBLE_EQ(b.value("x"), 1.3);  // two full steps and a shortened one
    EXPECT_NEAR(b.value("theta"), 7 * units::degree, 1e-12);
    EXPECT_EQ(b.trajectory.size(), 5u);
    EXPECT_NEAR(b.trajectory[2].duration, 0.25 * 0.3 / 0.5, 1e-12);  // a shortened step takes less time
    Box c;
    ASSERT_TRUE(c.run("chain { move_to(z, 1200) };", {}, {10000, 100000}).success);
    EXPECT_DOUBLE_EQ(c.value("z"), 1000.0) << "beyond the limit: to the limit";
}

TEST(Commands, MoveDirTakesADirectionOrAnAmount) {
    Box b;
    // An amount of the parameter: shortened to it, and done when it is used up.
    ASSERT_TRUE(b.run("goal_x = x + 1.2;\nchain { move_dir(x, goal_x - x) };").success);
    EXPECT_DOUBLE_EQ(b.value("x"), 1.2);
    // A direction: a full step each time, until something stops it.
    Box c;
    c.world.addObstacle(test::box("wall", {0.2, 10, 10}, {2.2, 0, 0}));
    auto run = c.run("chain { move_dir(x, 1) };");
    EXPECT_FALSE(run.success);
    EXPECT_DOUBLE_EQ(c.value("x"), 1.5);
}

TEST(Termination, ALivelockIsFoundAndReported) {
    Box b;
    b.world.addObstacle(test::box("wall", {0.2, 10, 10}, {1.2, 0, 0}));
    // Blocked towards x = 3, the fallback steps back, the first command steps forward again ...
    auto run = b.run("chain { move_to(x, 3),\n        move_dir(x, -1) };");
    ASSERT_FALSE(run.success);
    EXPECT_NE(run.reason.find("test.motion:1: livelock"), std::string::npos) << run.reason;
    EXPECT_EQ(run.cause, behaviours::Cause::livelock);
    EXPECT_EQ(run.why.what, behaviours::Reason::What::livelock);
    EXPECT_EQ(run.why.where.line, 1u) << "the chain it went round in";
    ASSERT_FALSE(b.log.events.empty());
    EXPECT_EQ(b.log.events.back(), "failed: livelock");
    EXPECT_LT(run.committed, 10u);
}

TEST(Termination, TheStepBudgetStopsAScriptThatWouldNeverEnd) {
    Box b;
    auto run = b.run("chain { move_dir(theta, 1) };", {}, {50, 1000});  // turning for ever (within +-720 deg)
    ASSERT_FALSE(run.success);
    EXPECT_NE(run.reason.find("step budget exhausted: 50 steps committed"), std::string::npos) << run.reason;
    Box c;
    c.world.addObstacle(test::box("wall", {0.2, 10, 10}, {0.7, 0, 0}));
    auto refusedForEver = c.run("chain { move_to(x, 3), move_to(x, 3) };", {}, {1000, 7});
    ASSERT_FALSE(refusedForEver.success);
}
