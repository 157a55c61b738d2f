// Simulating task plans: the paper's panel, agents in parallel, waiting for another robot and
// for a keep-out zone, a detour round an active zone, each reason a task is rejected, the fast
// feasibility check, the outputs, and determinism.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <sstream>

#include "rubicon/behaviours/runner.hpp"
#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/scenes/building.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;
using scenes::Rejection;
namespace fs = std::filesystem;

namespace {

scenes::TaskPlan shippedPlan(const std::string& relative) { return scenes::loadTaskPlan(test::sourceRoot() / relative); }

// The paper's panel plan as text, its robot and behaviour files named by absolute path, for a test
// to change and write elsewhere.
std::string paperPanelText() {
    std::ifstream in(test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string root = test::sourceRoot().string();
    for (std::size_t at; (at = text.find("../../")) != std::string::npos;) text.replace(at, 6, root + "/");
    return text;
}

std::string replayBytes(const scenes::TaskPlan& plan, const scenes::SimulationResult& result) {
    std::ostringstream out(std::ios::binary);
    scenes::writeReplay(out, plan, result);
    return out.str();
}

}  // namespace

TEST(Simulation, ThePaperPanelIsPlacedAfterTheStandingWall) {
    const auto plan = shippedPlan("scenes/paper-panel/panel.plan.yaml");
    const auto r = scenes::simulate(plan);
    ASSERT_EQ(r.rejected, 0u) << test::taskOutcome(r, "T-panel").reason;
    const auto& standing = test::taskOutcome(r, "T-standing");
    const auto& panel = test::taskOutcome(r, "T-panel");
    EXPECT_LT(panel.positionError, 1e-3);
    EXPECT_LT(panel.angleError, 0.01 * units::degree);
    // One crane: the panel's task starts when the standing wall's ends.
    EXPECT_DOUBLE_EQ(standing.start, 0.0);
    EXPECT_DOUBLE_EQ(panel.start, standing.end);
    EXPECT_DOUBLE_EQ(r.makespan, panel.end);
    // Every committed step advances time by its duration, crew steps by theirs: the task lasts its
    // phases plus the crew's 3 + 2 + 4 minutes.
    double motion = 0.0;
    for (const auto& p : panel.phases) motion += p.end - p.start;
    EXPECT_NEAR(panel.duration(), motion + 9 * 60.0, 1e-6);
    EXPECT_GT(panel.steps, 100u);
    EXPECT_GT(panel.distance, 20.0);
    // Cost: the crane and the crew of four for the task's hours.
    EXPECT_NEAR(panel.cost, (25000.0 + 4 * 4500.0) * panel.duration() / 3600.0, 1e-6);
    EXPECT_NEAR(r.totalCost, r.costByAgent.at("crane") + r.costByAgent.at("crew"), 1e-6);
    // The timeline has the crew's steps between the crane's phases.
    std::vector<std::string> activities;
    for (const auto& row : r.timeline)
        if (row.task == "T-panel") activities.push_back(row.agent + " " + row.activity);
    const std::vector<std::string> expected{"crane to_pickup", "crew connect",    "crane transport", "crew align",
                                            "crane placing",   "crew disconnect", "crane returning"};
    EXPECT_EQ(activities, expected);
}

TEST(Simulation, AgentsWorkInParallelAndARobotWaitsForAnother) {
    const auto plan = scenes::loadTaskPlan(test::sourceRoot() / "tests/data/plans/two-tow-motors.plan.yaml");
    const auto r = scenes::simulate(plan);
    ASSERT_EQ(r.rejected, 0u) << test::taskOutcome(r, "T-1").reason << test::taskOutcome(r, "T-2").reason;
    const auto& first = test::taskOutcome(r, "T-1");
    const auto& second = test::taskOutcome(r, "T-2");
    EXPECT_EQ(first.start, 0.0);
    EXPECT_EQ(second.start, 0.0);
    // tow-2 stands across tow-1's way while its pallet is strapped: tow-1 waits, and goes on
    // once tow-2 has left (after the crew's minute).
    EXPECT_GT(first.waited, 10.0);
    EXPECT_LT(first.waited, 90.0);
    EXPECT_EQ(second.waited, 0.0);
    EXPECT_GT(first.end, second.phases.front().end + 60.0);
    EXPECT_LT(first.positionError, 1e-3);
    EXPECT_LT(second.positionError, 1e-3);
    EXPECT_LT(r.makespan, first.end + second.end);  // in parallel, not one after the other
    // The timeline and the report show the wait: whom for, why, and when.
    bool waitingRow = false;
    for (const auto& row : r.timeline)
        if (row.task == "T-1" && row.activity == "waiting") {
            EXPECT_EQ(row.detail.rfind("for tow-2: ", 0), 0u) << row.detail;
            waitingRow = waitingRow || row.detail.find("would hit 'tow-2 ") != std::string::npos;
            EXPECT_GT(row.end, row.start);
        }
    EXPECT_TRUE(waitingRow) << "a wait that says what tow-1 would hit";
    const auto report = nlohmann::json::parse(scenes::reportJson(plan, r));
    double reported = 0.0;
    const auto& t1 = *std::find_if(report["tasks"].begin(), report["tasks"].end(), [](const auto& t) { return t["id"] == "T-1"; });
    for (const auto& phase : t1["phases"])
        for (const auto& wait : phase["waits"]) {
            EXPECT_EQ(wait["for"], "tow-2");
            EXPECT_FALSE(wait["gave_up"].get<bool>());
            reported += wait["end_s"].get<double>() - wait["start_s"].get<double>();
        }
    EXPECT_NEAR(reported, first.waited, 1.0) << "each wait runs from its first try to the step going ahead";
}

// A behaviour that commits a fallback step each time it is told it is blocked and then tries the
// blocked step again once waited wait_limit for each try (10 minutes per 25 cm of hoist: 31 hours
// a task). Now a wait that reaches the limit gives up on that robot for the rest of the phase.
TEST(Simulation, AWaitThatReachesTheLimitGivesUpOnThatRobotForTheRestOfThePhase) {
    auto plan = scenes::loadTaskPlan(test::sourceRoot() / "tests/data/plans/two-tow-motors.plan.yaml");
    plan.waitLimit = 5.0;
    const auto r = scenes::simulate(plan);
    const auto& first = test::taskOutcome(r, "T-1");
    bool gaveUp = false;
    for (const auto& phase : first.phases) {
        double waitedForTow2 = 0.0;
        bool givenUp = false;
        for (const auto& wait : phase.run.waits) {
            EXPECT_FALSE(givenUp && wait.forWhom == "tow-2") << "waited for tow-2 again after giving up on it";
            if (wait.forWhom == "tow-2") waitedForTow2 += wait.end - wait.start;
            givenUp = givenUp || (wait.gaveUp && wait.forWhom == "tow-2");
        }
        gaveUp = gaveUp || givenUp;
        EXPECT_LE(waitedForTow2, 5.0 + 1e-9) << "the whole of the waiting for one robot in a phase";
    }
    EXPECT_TRUE(gaveUp) << "tow-2 stands in the way for a minute, longer than the limit";
}

TEST(Simulation, KeepOutZonesMakeLoadsWaitOrGoRound) {
    const auto plan = shippedPlan("scenes/keep-out/keep-out.plan.yaml");
    const auto r = scenes::simulate(plan);
    ASSERT_EQ(r.rejected, 0u);
    const auto& grouting = test::taskOutcome(r, "G-foundation");
    const auto& panel = test::taskOutcome(r, "T-panel");
    const auto& pallet = test::taskOutcome(r, "T-pallet");
    // The crane reaches the grouting zone with its panel and waits until the crew is done.
    ASSERT_EQ(panel.keepOut.size(), 1u);
    EXPECT_EQ(panel.keepOut[0].zone, "grouting");
    EXPECT_GT(panel.keepOut[0].waited, 60.0);
    EXPECT_EQ(panel.keepOut[0].refusedSteps, 0u);
    EXPECT_DOUBLE_EQ(panel.waited, panel.keepOut[0].waited);
    const auto& transport = panel.phases[1];
    EXPECT_LT(transport.start, grouting.end);
    EXPECT_GT(transport.end, grouting.end);
    // The tow-motor's pallet may never cross the walkway: it goes round, never waiting.
    ASSERT_EQ(pallet.keepOut.size(), 1u);
    EXPECT_EQ(pallet.keepOut[0].zone, "walkway");
    EXPECT_GT(pallet.keepOut[0].refusedSteps, 0u);
    EXPECT_EQ(pallet.keepOut[0].waited, 0.0);
    EXPECT_LT(pallet.positionError, 1e-3);
}

TEST(Simulation, EveryReasonForRejectingATask) {
    struct Case {
        const char* plan;
        const char* task;
        Rejection why;
        const char* words;
    };
    const Case cases[] = {
        {"scenes/infeasible/out-of-reach.plan.yaml", "T-far", Rejection::out_of_reach, "out of reach of 'crane'"},
        {"scenes/infeasible/over-capacity.plan.yaml", "T-heavy", Rejection::over_capacity, "8.44 t at 38.0 m radius"},
        {"scenes/infeasible/placement-occupied.plan.yaml", "T-second", Rejection::placement_occupied, "intersects 'W-first'"},
        {"scenes/infeasible/no-collision-free-motion.plan.yaml", "T-covered", Rejection::no_collision_free_motion, "tower-crane.site.motion:"},
        {"scenes/infeasible/predecessor-rejected.plan.yaml", "T-span", Rejection::predecessor_rejected, "after 'T-east'"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.plan);
        const auto plan = shippedPlan(c.plan);
        const auto r = scenes::simulate(plan);
        const auto& task = test::taskOutcome(r, c.task);
        EXPECT_FALSE(task.feasible);
        EXPECT_EQ(task.rejection, c.why) << task.reason;
        EXPECT_NE(task.reason.find(c.words), std::string::npos) << task.reason;
        // The run goes on with the rest: only the expected tasks are rejected.
        for (const auto& t : r.tasks)
            if (t.id != c.task && t.id != std::string("T-east")) {
                EXPECT_TRUE(t.feasible) << t.id << ": " << t.reason;
            }
    }
}

// never_started cannot come from a plan file (loading refuses a cycle among predecessors): it is
// the simulation's last word on a plan whose tasks wait on each other. Made in memory here.
TEST(Simulation, TasksThatWaitOnEachOtherAreRejectedAsNeverStarted) {
    auto plan = shippedPlan("scenes/paper-panel/panel.plan.yaml");
    ASSERT_EQ(plan.tasks.size(), 2u);
    plan.tasks[0].predecessors = {1};  // T-standing after T-panel, which comes after T-standing
    const auto r = scenes::simulate(plan);
    EXPECT_EQ(r.rejected, 2u);
    for (const auto& t : r.tasks) {
        EXPECT_EQ(t.rejection, Rejection::never_started) << t.id << ": " << t.reason;
        EXPECT_NE(t.reason.find("never became free"), std::string::npos) << t.reason;
    }
    const auto report = nlohmann::json::parse(scenes::reportJson(plan, r));
    EXPECT_EQ(report["tasks"][0]["reason_code"], "never_started");
}

TEST(Simulation, TheBlockedBehaviourSaysWhereAndWhy) {
    const auto r = scenes::simulate(shippedPlan("scenes/infeasible/no-collision-free-motion.plan.yaml"));
    const std::string& reason = test::taskOutcome(r, "T-covered").reason;
    EXPECT_NE(reason.find("canopy"), std::string::npos) << reason;
    EXPECT_NE(reason.find("chain failed"), std::string::npos) << reason;
    // report.json says the same as data: each command of the chain, where it is and what it hit.
    const auto plan = shippedPlan("scenes/infeasible/no-collision-free-motion.plan.yaml");
    const auto report = nlohmann::json::parse(scenes::reportJson(plan, r));
    const auto& task = *std::find_if(report["tasks"].begin(), report["tasks"].end(), [](const auto& t) { return t["id"] == "T-covered"; });
    ASSERT_TRUE(task.contains("stopped_by")) << task.dump();
    ASSERT_EQ(task["stopped_by"].size(), 2u);
    EXPECT_EQ(task["stopped_by"][0]["what"], "obstacle");
    EXPECT_EQ(task["stopped_by"][0]["hit"], "canopy");
    EXPECT_EQ(task["stopped_by"][0]["parameter"], "tool.theta");
    EXPECT_TRUE(task["stopped_by"][0]["at"].get<std::string>().ends_with("tower-crane.site.motion:14:9")) << task["stopped_by"];
    EXPECT_EQ(task["stopped_by"][1]["command"], "move_dir (z, dir(z, max(z)))");
}

TEST(Simulation, TheFeasibilityCheckFindsWhatNeedsNoMotion) {
    const struct {
        const char* plan;
        const char* task;
        Rejection why;
    } cases[] = {
        {"scenes/infeasible/out-of-reach.plan.yaml", "T-far", Rejection::out_of_reach},
        {"scenes/infeasible/over-capacity.plan.yaml", "T-heavy", Rejection::over_capacity},
        {"scenes/infeasible/placement-occupied.plan.yaml", "T-second", Rejection::placement_occupied},
        {"scenes/infeasible/predecessor-rejected.plan.yaml", "T-span", Rejection::predecessor_rejected},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.plan);
        const auto r = scenes::checkFeasibility(shippedPlan(c.plan));
        EXPECT_FALSE(r.motionSimulated);
        EXPECT_EQ(test::taskOutcome(r, c.task).rejection, c.why);
    }
    // Motion it does not try: the covered panel passes the check and fails only in simulation.
    const auto covered = scenes::checkFeasibility(shippedPlan("scenes/infeasible/no-collision-free-motion.plan.yaml"));
    EXPECT_EQ(covered.rejected, 0u);
    EXPECT_EQ(scenes::checkFeasibility(shippedPlan("scenes/paper-panel/panel.plan.yaml")).rejected, 0u);
}

TEST(Simulation, TheSameInputsGiveTheSameBytes) {
    const auto plan = shippedPlan("scenes/keep-out/keep-out.plan.yaml");
    const auto a = scenes::simulate(plan);
    const auto b = scenes::simulate(shippedPlan("scenes/keep-out/keep-out.plan.yaml"));
    EXPECT_EQ(scenes::reportJson(plan, a), scenes::reportJson(plan, b));
    EXPECT_EQ(scenes::timelineCsv(a), scenes::timelineCsv(b));
    EXPECT_EQ(replayBytes(plan, a), replayBytes(plan, b));
}

TEST(Simulation, TheReportHoldsEveryTaskAndTheTotals) {
    const auto plan = shippedPlan("scenes/infeasible/predecessor-rejected.plan.yaml");
    const auto r = scenes::simulate(plan);
    const auto report = nlohmann::json::parse(scenes::reportJson(plan, r));
    ASSERT_EQ(report["tasks"].size(), 3u);
    for (const char* key :
         {"id", "component", "agent", "start_s", "end_s", "duration_s", "steps", "distance_m", "cost", "feasible", "reason_code", "reason"})
        EXPECT_TRUE(report["tasks"][0].contains(key)) << key;
    EXPECT_EQ(report["tasks"][0]["reason_code"], "out_of_reach");
    EXPECT_EQ(report["tasks"][1]["feasible"], true);
    EXPECT_EQ(report["tasks"][2]["reason_code"], "predecessor_rejected");
    EXPECT_EQ(report["totals"]["rejected"], 2);
    EXPECT_EQ(report["rejections"].size(), 2u);
    EXPECT_NEAR(report["totals"]["makespan_s"].get<double>(), r.makespan, 1e-3);
    EXPECT_NEAR(report["totals"]["cost_by_agent"]["crane"].get<double>() + report["totals"]["cost_by_agent"]["crew"].get<double>(),
                report["totals"]["cost"].get<double>(), 0.02);
    const std::string summary = scenes::summaryText(plan, r);
    EXPECT_NE(summary.find("rejected: 2 of 3 tasks"), std::string::npos) << summary;
    EXPECT_NE(summary.find("T-east: out_of_reach:"), std::string::npos) << summary;
    const std::string csv = scenes::timelineCsv(r);
    EXPECT_EQ(csv.rfind("task,agent,activity,start_s,end_s,duration_s,detail\n", 0), 0u);
    EXPECT_NE(csv.find("T-west,crane,to_pickup,"), std::string::npos);
}

TEST(Simulation, TheReplayReadsBackWithEveryPlacedComponentWhereItBelongs) {
    const auto plan = shippedPlan("scenes/paper-panel/panel.plan.yaml");
    const auto r = scenes::simulate(plan);
    std::istringstream in(replayBytes(plan, r), std::ios::binary);
    scenes::ReplayReader reader(in, "paper-panel replay");
    scenes::ReplayState state(reader.header());
    std::size_t frames = 0;
    double lastTime = 0.0;
    while (auto frame = reader.next()) {
        state.apply(*frame);
        EXPECT_GE(frame->time, lastTime);
        lastTime = frame->time;
        ++frames;
    }
    EXPECT_EQ(frames, r.replay.size());
    EXPECT_NEAR(lastTime, r.makespan, 1e-9);
    // Every body is there; the placed components stand at their placements.
    const auto& bodies = reader.header().bodies;
    for (std::uint32_t b = 0; b < bodies.size(); ++b) {
        if (bodies[b].kind != scenes::ReplayBody::Kind::component) continue;
        const auto& spec = *std::find_if(plan.components.begin(), plan.components.end(), [&](const auto& c) { return c.id == bodies[b].name; });
        EXPECT_TRUE(state.visible(b)) << bodies[b].name;
        EXPECT_LT((state.pose(b).translation() - spec.placement.translation()).norm(), 1e-3) << bodies[b].name;  // float32 poses
    }
    EXPECT_NE(reader.header().meta.find("\"T-panel\""), std::string::npos);
}

TEST(Simulation, AStreamedReplayIsTheSameAsOneWrittenAfterwards) {
    const auto plan = shippedPlan("scenes/keep-out/keep-out.plan.yaml");
    const auto kept = scenes::simulate(plan);
    std::ostringstream streamed(std::ios::binary);
    scenes::ReplayFileSink sink(streamed, plan);
    scenes::SimulationOptions options;
    options.replaySink = &sink;
    const auto r = scenes::simulate(plan, options);
    sink.finish();
    EXPECT_TRUE(r.replay.empty());
    EXPECT_EQ(streamed.str(), replayBytes(plan, kept));
    EXPECT_EQ(scenes::reportJson(plan, r), scenes::reportJson(plan, kept));
}

// The default demo end to end: every one of the building's tasks is done, with collision-free
// motion, in the plan's order where it must be.
TEST(Simulation, TheDemonstrationBuildingIsBuiltWithNothingRejected) {
    for (const char* file : {"scenes/demo-building/building.plan.yaml", "scenes/demo-building/variants/two-cranes.plan.yaml"}) {
        SCOPED_TRACE(file);
        const auto plan = shippedPlan(file);
        scenes::SimulationOptions options;
        options.recordReplay = false;
        const auto r = scenes::simulate(plan, options);
        EXPECT_EQ(r.rejected, 0u);
        for (const auto& t : r.tasks) {
            if (!t.feasible) ADD_FAILURE() << t.id << ": " << t.reason;
            if (!t.component.empty() && t.feasible) {
                EXPECT_LT(t.positionError, 1e-3) << t.id;
            }
            for (std::size_t p : plan.tasks[t.task].predecessors) EXPECT_GE(t.start, r.tasks[p].end) << t.id;
        }
        EXPECT_GT(r.makespan, 50 * 3600.0);
        EXPECT_LT(r.makespan, 200 * 3600.0);
    }
}

// A task listed before its own predecessor, both on the same crane, once made every task wait for
// ever (the waiting task held the crane in file order). Tasks now start in the start order
// (scenes::startOrder): the plan's file order cannot decide whether it is built.
TEST(Simulation, ATaskListedBeforeItsPredecessorOnTheSameCraneStillRuns) {
    std::string text = paperPanelText();
    const std::size_t standing = text.find("  - {id: T-standing");
    const std::size_t panel = text.find("  - {id: T-panel");
    ASSERT_LT(standing, panel);
    const std::string standingLine = text.substr(standing, panel - standing);
    text.erase(standing, standingLine.size());
    text += standingLine;  // T-panel (after: [T-standing]) is now listed first
    const auto swapped = scenes::loadTaskPlan(test::writeFile("panel-swapped.plan.yaml", text));
    ASSERT_EQ(swapped.tasks[0].id, "T-panel");
    const auto original = scenes::simulate(shippedPlan("scenes/paper-panel/panel.plan.yaml"));
    const auto r = scenes::simulate(swapped);
    EXPECT_EQ(r.rejected, 0u) << r.tasks[0].reason;
    EXPECT_DOUBLE_EQ(r.makespan, original.makespan);
    EXPECT_DOUBLE_EQ(test::taskOutcome(r, "T-panel").start, test::taskOutcome(original, "T-panel").start);
    // check agrees: nothing it would refuse, in the same order.
    EXPECT_EQ(scenes::checkFeasibility(swapped).rejected, 0u);
}

// A task rejected after its component was set down (its crane could not get home) leaves nothing
// behind that the replay does not show: the component goes from the world as from the replay,
// and the next task for the same place is not refused against a panel nobody can see.
TEST(Simulation, ARejectedTaskThatSetItsComponentDownLeavesNothingBehind) {
    std::string text = paperPanelText();
    // Home inside the truck's deck: no way there, so every task fails on its way home.
    text.replace(text.find("    home: \"translate(-15, 10, 12)\""), 34,
                 "    home: \"translate(-15, 10, 0.6)\"\n    go_home: after_each_task\n    planner: none");
    // A second panel for the standing wall's place, by the same crane, after it (no predecessor).
    const std::size_t panel = text.find("  W-panel:");
    text.insert(panel,
                "  W-again:\n    kind: wall_panel\n    box: [6, 0.18, 2.7]\n    density: 2400 kg/m3\n"
                "    delivery: \"translate(-15, 10, 2.55) * rotate_z(146.31)\"\n"
                "    placement: \"translate(1.6211, 18.5292, 1.55) * rotate_z(85)\"\n    hold: \"translate(0, 0, 1.35)\"\n");
    text.replace(
        text.find("  - {id: T-panel"), text.size() - text.find("  - {id: T-panel"),
        "  - {id: T-again, component: W-again, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}\n"
        "  - {id: T-panel, component: W-panel, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min, after: [T-standing]}\n");
    const auto plan = scenes::loadTaskPlan(test::writeFile("home-in-the-truck.plan.yaml", text));
    scenes::SimulationOptions options;
    const auto r = scenes::simulate(plan, options);
    const auto& standing = test::taskOutcome(r, "T-standing");
    ASSERT_FALSE(standing.feasible);
    EXPECT_EQ(standing.rejection, Rejection::no_collision_free_motion) << standing.reason;
    ASSERT_FALSE(standing.phases.empty());
    EXPECT_EQ(standing.phases.back().phase, behaviours::Phase::returning) << "it failed on its way home, after setting down";
    // The next panel for that place is set down there too (and fails only on its own way home).
    const auto& again = test::taskOutcome(r, "T-again");
    EXPECT_NE(again.rejection, Rejection::placement_occupied) << again.reason;
    ASSERT_FALSE(again.phases.empty());
    EXPECT_EQ(again.phases.back().phase, behaviours::Phase::returning) << again.reason;
    // The replay shows neither panel at the end.
    std::istringstream bytes(replayBytes(plan, r), std::ios::binary);
    scenes::ReplayReader reader(bytes, "home-in-the-truck replay");
    scenes::ReplayState state(reader.header());
    while (auto frame = reader.next()) state.apply(*frame);
    const auto& bodies = reader.header().bodies;
    for (std::uint32_t b = 0; b < bodies.size(); ++b)
        if (bodies[b].name == "W-standing" || bodies[b].name == "W-again") {
            EXPECT_FALSE(state.visible(b)) << bodies[b].name;
        }
}

// Two cranes whose jibs meet head-on each wait for the other: the wait-for graph finds the cycle
// and the one with less right of way backs off along its own steps, at once, until the other can
// go on; both finish, and the report and the timeline name each yield. The plan's `priority`
// turns it round.
TEST(Simulation, TwoCranesThatMeetHeadOnGiveWayByPriorityAndBothFinish) {
    auto plan = shippedPlan("tests/data/plans/two-cranes-head-on.plan.yaml");
    for (const std::string first : {"crane-1", "crane-2"}) {
        SCOPED_TRACE("priority to " + first);
        const std::string second = first == "crane-1" ? "crane-2" : "crane-1";
        if (first == "crane-2") plan.robotPriority = {1, 0};  // priority: [crane-2, crane-1]
        const auto r = scenes::simulate(plan);
        ASSERT_EQ(r.rejected, 0u) << r.tasks[0].reason << "\n" << r.tasks[1].reason;
        std::size_t yieldsOfFirst = 0, yieldsOfSecond = 0, stepsBack = 0;
        for (const auto& t : r.tasks)
            for (const auto& phase : t.phases)
                for (const auto& y : phase.run.yields) {
                    (t.agents.front() == first ? yieldsOfFirst : yieldsOfSecond) += 1;
                    EXPECT_EQ(y.toWhom, t.agents.front() == first ? second : first);
                    stepsBack += y.stepsBack;
                }
        EXPECT_EQ(yieldsOfFirst, 0u) << "the one with right of way never gives way";
        EXPECT_GT(yieldsOfSecond, 0u);
        EXPECT_GT(stepsBack, 0u);
        // Neither waited out the limit: they gave way instead.
        for (const auto& t : r.tasks) EXPECT_LT(t.waited, plan.waitLimit) << t.id;
        bool row = false;
        for (const auto& line : r.timeline)
            if (line.activity == "giving_way") {
                row = true;
                EXPECT_EQ(line.agent, second);
                EXPECT_EQ(line.detail.rfind("to " + first + ": ", 0), 0u) << line.detail;
            }
        EXPECT_TRUE(row);
        const auto report = nlohmann::json::parse(scenes::reportJson(plan, r));
        std::size_t reported = 0;
        for (const auto& t : report["tasks"])
            for (const auto& phase : t["phases"]) reported += phase["yields"].size();
        EXPECT_EQ(reported, yieldsOfSecond);
    }
}

// The demonstration building by two cranes, each with its own crew: crane 2's rope and crane 1's
// jib once waited on each other until wait_limit ran out, and 416 of the 724 tasks were rejected.
// Giving way, nothing is, and two cranes build it sooner than one.
// Each robot's committed motion over the whole run, its tasks' tracks joined in time order, as
// engine::auditBetween takes them.
std::vector<engine::AuditTrack> robotTracks(const scenes::TaskPlan& plan, const scenes::SimulationResult& result) {
    engine::CollisionWorld world;
    std::vector<engine::RobotId> ids;
    for (const scenes::RobotAgent& r : plan.robots) ids.push_back(world.addRobot(r.id, r.model, r.placement, r.initial));
    std::vector<std::size_t> order(plan.tasks.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return result.tasks[a].start < result.tasks[b].start; });
    std::vector<engine::AuditTrack> tracks(plan.robots.size());
    for (std::size_t t : order) {
        const scenes::TaskSpec& task = plan.tasks[t];
        if (task.kind != scenes::TaskSpec::Kind::robot || result.tasks[t].trajectory.empty()) continue;
        behaviours::TaskRun run;
        run.trajectory = result.tasks[t].trajectory;
        engine::appendTrack(tracks[task.robot], behaviours::auditTrack(world, ids[task.robot], run, test::auditedJob(plan, t)));
    }
    return tracks;
}

// Two tower cranes at different heights, each with its own crew, their reaches overlapping over
// the building: crane 2's mast is 6 m taller than crane 1's (the plan configures its `height`,
// no copied robot file), so its jib passes over crane 1's, while its hook and load come down
// through crane 1's level. Nothing is rejected, the building is up sooner than with one crane,
// and the audit of robots against robots (engine::auditBetween: jib against jib, rope and load
// against jib and mast, at the same moments) runs over the whole of it.
TEST(Simulation, TwoCranesWithTheirOwnCrewsBuildTheDemoBuildingWithNothingRejectedAndSooner) {
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const scenes::TaskPlan plan = shippedPlan("scenes/demo-building/variants/two-cranes-two-crews.plan.yaml");
    ASSERT_GE(plan.robots.size(), 2u);
    const auto& lower = *plan.robots[0].model;
    const auto& higher = *plan.robots[1].model;
    const std::size_t hook = *lower.findParameter("z");
    EXPECT_DOUBLE_EQ(lower.parameter(hook).maximum, 50.0);
    EXPECT_DOUBLE_EQ(higher.parameter(*higher.findParameter("z")).maximum, 56.0) << "crane 2 is configured 6 m taller";
    EXPECT_EQ(plan.robots[0].placement.translation().z(), 0.0);
    EXPECT_EQ(plan.robots[1].placement.translation().z(), 0.0) << "both stand on the ground";
    options.keepTrajectories = true;
    const auto two = scenes::simulate(plan, options);
    options.keepTrajectories = false;
    const auto one = scenes::simulate(shippedPlan("scenes/demo-building/building.plan.yaml"), options);
    EXPECT_EQ(two.rejected, 0u);
    EXPECT_EQ(one.rejected, 0u);
    EXPECT_LT(two.makespan, one.makespan);
    std::size_t yields = 0;
    for (const auto& t : two.tasks)
        for (const auto& phase : t.phases) yields += phase.run.yields.size();
    EXPECT_GT(yields, 0u) << "the cranes met, and one gave way";
    const std::vector<engine::AuditTrack> tracks = robotTracks(plan, two);
    engine::AuditSettings settings;
    settings.resolution = 0.010;  // as the safety test's audit of the one-crane building
    const engine::BetweenReport audit = engine::auditBetween(tracks, settings);
    EXPECT_GT(audit.samples, 10000u);
    EXPECT_GT(audit.pairTests, 0u) << "the cranes came near each other";
    // Steps taken at the same time are kept apart by the regions they pass through (a step
    // waits while another robot's step under way meets its region): crane against crane, load
    // against crane, rope against jib, nothing overlaps at any moment.
    EXPECT_TRUE(audit.clean()) << audit.findings.size() << " overlaps, the first: "
                               << (audit.findings.empty()
                                       ? std::string()
                                       : fmt::format("{} in {} at {} s, {:.1f} mm", audit.findings[0].body, audit.findings[0].obstacle,
                                                     audit.findings[0].time, 1000 * audit.findings[0].depth));
    fmt::print("two cranes: makespan {:.0f} s (one crane {:.0f} s), audit nearest {:.3f} m, {} samples\n", two.makespan, one.makespan, audit.nearest,
               audit.samples);
}

// A 20-story building (2,944 tasks) with two cranes, each as tall as the building needs (the
// generator configures them: 74 m and 80 m under the hook, against 50 m at 5 stories) and a crew
// each: nothing is rejected. At 50 m one crane lost 534 of its tasks at 20 stories to the hook's
// height.
TEST(Simulation, ATwentyStoryBuildingWithTwoCranesAtDifferentHeightsIsBuiltWithNothingRejected) {
    scenes::BuildingParameters p;
    p.stories = 20;
    p.cranes = 2;
    p.crewPerCrane = true;
    p.robotsFolder = (test::sourceRoot() / "robots").string();
    p.behavioursFolder = (test::sourceRoot() / "behaviours").string();
    const fs::path file = fs::temp_directory_path() / fmt::format("rubicon-twenty-stories-{}.plan.yaml", ::getpid());
    std::ofstream(file) << scenes::generateBuildingPlan(p, file.parent_path());
    const scenes::TaskPlan plan = scenes::loadTaskPlan(file);
    fs::remove(file);
    ASSERT_EQ(plan.robots.size(), 3u);
    EXPECT_DOUBLE_EQ(plan.robots[0].model->parameter(*plan.robots[0].model->findParameter("z")).maximum, 74.0);
    EXPECT_DOUBLE_EQ(plan.robots[1].model->parameter(*plan.robots[1].model->findParameter("z")).maximum, 80.0);
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const scenes::SimulationResult r = scenes::simulate(plan, options);
    std::string rejected;
    for (const auto& t : r.tasks)
        if (!t.feasible && rejected.size() < 2000) rejected += fmt::format("\n  {}: {}", t.id, t.reason);
    EXPECT_EQ(r.tasks.size(), 2944u);
    EXPECT_EQ(r.rejected, 0u) << rejected;
}

// The demonstration plan with its tasks listed in 20 other orders, the predecessors the same: the
// file's order only breaks ties in the start order (scenes::startOrder), so every order can be
// built, and nothing is rejected in any of them. The makespans differ where ties are broken
// another way (tasks of one crane without predecessors between them change places); they stay
// within 2% of the plan's own (docs/task-plans.md, "What the simulation does with a plan";
// measured: 408,190 to 409,572 s against 408,190 s).
TEST(Simulation, TheDemoPlanInTwentyFileOrdersIsBuiltEveryTimeWithNothingRejected) {
    const auto shipped = shippedPlan("scenes/demo-building/building.plan.yaml");
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const double own = scenes::simulate(shipped, options).makespan;
    std::mt19937_64 random(20261216);
    double least = own, most = own;
    for (int order = 0; order < 20; ++order) {
        std::vector<std::size_t> listed(shipped.tasks.size());
        std::iota(listed.begin(), listed.end(), 0);
        std::shuffle(listed.begin(), listed.end(), random);
        std::vector<std::size_t> position(listed.size());
        for (std::size_t k = 0; k < listed.size(); ++k) position[listed[k]] = k;
        scenes::TaskPlan plan = shipped;
        for (std::size_t k = 0; k < listed.size(); ++k) {
            plan.tasks[k] = shipped.tasks[listed[k]];
            for (std::size_t& p : plan.tasks[k].predecessors) p = position[p];
        }
        for (scenes::KeepOutZone& z : plan.zones)
            for (std::size_t& t : z.duringTasks) t = position[t];
        const auto r = scenes::simulate(plan, options);
        std::string rejected;
        for (const auto& t : r.tasks)
            if (!t.feasible) rejected += fmt::format("\n  {}: {}", t.id, t.reason);
        EXPECT_EQ(r.rejected, 0u) << "order " << order << rejected;
        least = std::min(least, r.makespan);
        most = std::max(most, r.makespan);
    }
    EXPECT_GE(least, 0.98 * own) << "the plan's own makespan " << own << " s";
    EXPECT_LE(most, 1.02 * own) << "the plan's own makespan " << own << " s";
    std::printf("makespans of 20 file orders: %.0f to %.0f s (the plan's own: %.0f s)\n", least, most, own);
}

// Per-crane zoning: a slewing sector the crane may not enter with a load. The paper's crane,
// started a turn round (theta -240, the same bearing as 120), may not slew its loads through the
// sector between the truck and the standing wall's place: its script is refused there, and the
// planner takes the wall the long way round, within the crane's slewing limits. The panel's way
// from the truck to its place has no long way round within those limits, so it is rejected,
// naming the sector. No loaded step ends inside it.
TEST(Simulation, ACraneNeverSlewsItsLoadIntoASectorItsPlanForbids) {
    std::string text = paperPanelText();
    text.replace(text.find("initial: {theta: 120,"), 21, "initial: {theta: -240,");
    text.replace(text.find("    hourly_cost: 25000\n"), 0, "    slewing_sectors: [{from: 100 deg, to: 130 deg, with_load: true}]\n");
    const auto plan = scenes::loadTaskPlan(test::writeFile("sector.plan.yaml", text));
    ASSERT_EQ(plan.robots[0].sectors.size(), 1u);
    scenes::SimulationOptions options;
    options.keepTrajectories = true;
    options.recordReplay = false;
    const auto r = scenes::simulate(plan, options);
    const auto& standing = test::taskOutcome(r, "T-standing");
    EXPECT_TRUE(standing.feasible) << standing.reason;
    std::size_t planned = 0;
    for (const auto& phase : standing.phases) planned += phase.run.planned;
    EXPECT_GT(planned, 0u) << "the planner took it the long way round";
    const auto& panel = test::taskOutcome(r, "T-panel");
    EXPECT_FALSE(panel.feasible);
    EXPECT_NE(panel.reason.find("slewing sector 1 of crane (100 deg to 130 deg, with a load)"), std::string::npos) << panel.reason;
    // Replayed: between the crew's connect and disconnect, the tool's bearing from the mast never
    // lies in the sector at a step's end.
    const engine::RobotModel& model = *plan.robots[0].model;
    for (const auto* task : {&standing, &panel})
        for (const auto& step : task->trajectory) {
            if (step.kind != behaviours::CommittedStep::Kind::robot_step) continue;
            if (step.phase != behaviours::Phase::transport && step.phase != behaviours::Phase::placing) continue;
            std::vector<double> end(step.from);
            engine::applyStep(model, step.from, step.step, end);
            std::vector<engine::Pose> frames(model.frames().size());
            engine::computeFramePoses(model, plan.robots[0].placement, end, frames);
            const Eigen::Vector3d tool = frames[engine::RobotModel::toolFrame].translation();
            const double bearing = std::atan2(tool.y(), tool.x()) / units::degree;
            EXPECT_FALSE(bearing > 100.0 + 1e-6 && bearing < 130.0 - 1e-6) << task->id << " ends a loaded step at " << bearing << " deg";
        }
}
