// Safety of results (docs/reliability.md): the whole demonstration building, simulated, then
// checked independently of the sweeps that validated it. Every committed trajectory passes the
// engine's audit (discrete overlap tests at fine sub-steps against everything that stood on the
// site at the time); every control parameter stays within its limits at every step and moves
// continuously from step to step; every placed component ends at its placement pose, in the
// simulation's result and in its replay.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/behaviours/runner.hpp"
#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/scenes/replay_audit.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon_process.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;
using behaviours::CommittedStep;
using behaviours::Phase;
namespace fs = std::filesystem;

namespace {

// Keeps only what is drawn as the run ends: every body's latest pose, and which components were placed.
struct ReplayEnd : scenes::ReplaySink {
    std::optional<scenes::ReplayHeader> head;
    std::optional<scenes::ReplayState> state;
    std::map<std::uint32_t, int> placed;  // component body: how many times placed
    std::size_t frames = 0;
    double lastTime = 0.0;
    bool inOrder = true;
    void header(const scenes::ReplayHeader& h) override {
        head = h;
        state.emplace(h);
    }
    void frame(const scenes::ReplayFrame& f) override {
        inOrder = inOrder && f.time >= lastTime;
        lastTime = f.time;
        ++frames;
        state->apply(f);
        for (const scenes::ReplayEvent& e : f.events)
            if (e.kind == scenes::ReplayEventKind::component_placed) ++placed[e.body];
    }
};

// A component standing somewhere on the site from one time to another.
struct Presence {
    std::size_t component;
    engine::Pose pose;
    double from, to;
};

const behaviours::PhaseRun* phaseOf(const scenes::TaskOutcome& t, Phase p) {
    for (const behaviours::PhaseRun& r : t.phases)
        if (r.phase == p) return &r;
    return nullptr;
}

struct Building {
    scenes::TaskPlan plan = scenes::loadTaskPlan(test::sourceRoot() / "scenes/demo-building/building.plan.yaml");
    ReplayEnd replay;
    scenes::SimulationResult result;
    std::vector<engine::Pose> pick, place;  // by task
    std::vector<Presence> presences;

    Building() {
        scenes::SimulationOptions options;
        options.keepTrajectories = true;
        options.replaySink = &replay;
        result = scenes::simulate(plan, options);
        pick.resize(plan.tasks.size());
        place.resize(plan.tasks.size());
        // Where each component stood when: at its pick-up from its first task's start until the
        // crew connected it; wherever a task set it down from when the crew disconnected it until
        // its next task's crew connected it again, or for good.
        std::vector<std::optional<std::size_t>> lastTask(plan.components.size());
        for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
            const scenes::TaskSpec& task = plan.tasks[t];
            if (task.kind != scenes::TaskSpec::Kind::robot) continue;
            const scenes::ComponentSpec& c = plan.components[task.component];
            pick[t] = task.pick.value_or(c.delivery);
            place[t] = task.place.value_or(c.placement);
            const scenes::TaskOutcome& out = result.tasks[t];
            const behaviours::PhaseRun* toPickup = phaseOf(out, Phase::to_pickup);
            const behaviours::PhaseRun* placing = phaseOf(out, Phase::placing);
            if (!toPickup || !placing) continue;  // rejected: the test fails on that anyway
            const double attached = toPickup->end + task.connectTime, released = placing->end + task.disconnectTime;
            if (lastTask[task.component]) presences[*lastTask[task.component]].to = attached;
            else presences.push_back({task.component, pick[t], out.start, attached});
            lastTask[task.component] = presences.size();
            presences.push_back({task.component, place[t], released, std::numeric_limits<double>::infinity()});
        }
    }
};

const Building& building() {
    static const Building b;
    return b;
}

// The audit samples every step so that no point of the robot or its load moves farther than the
// resolution between two samples. Its default, 2.5 mm, takes about 90 s of two cores for the
// building's 286,000 steps; this test takes 10 mm (a penetration deeper than the 5 mm tolerance
// plus half that cannot pass between two samples). RUBICON_AUDIT_RESOLUTION_MM=2.5 runs it finer.
// Under AddressSanitizer (CI's second run, which looks for memory errors, not collisions) the
// audit takes every fourth robot task at 40 mm: the same code over a quarter of the building, in a
// minute instead of four. The first run audits every task at 10 mm.
#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kAuditedTaskStride = 4;
#else
constexpr std::size_t kAuditedTaskStride = 1;
#endif

engine::AuditSettings auditSettings() {
    engine::AuditSettings settings;
#if defined(__SANITIZE_ADDRESS__)
    settings.resolution = 0.040;  // CI's second run looks for memory errors; the first samples finely
#else
    settings.resolution = 0.010;
#endif
    if (const char* mm = std::getenv("RUBICON_AUDIT_RESOLUTION_MM")) settings.resolution = std::atof(mm) / 1000.0;
    return settings;
}

// The audit of one task's committed motion, against the site and every component that stood
// anywhere during any part of a step. A component that goes away during the task (lifted by
// this or another robot) ends a segment: the audit's obstacles can only appear.
engine::AuditReport auditTask(const Building& b, std::size_t t) {
    const scenes::TaskSpec& task = b.plan.tasks[t];
    const scenes::TaskOutcome& out = b.result.tasks[t];
    const scenes::RobotAgent& robot = b.plan.robots[task.robot];
    const scenes::ComponentSpec& component = b.plan.components[task.component];
    engine::CollisionWorld world;
    const engine::RobotId id = world.addRobot(robot.id, robot.model, robot.placement, robot.initial);
    behaviours::TaskRun run;
    run.trajectory = out.trajectory;
    behaviours::PickAndPlaceTask job;
    job.component = component.id;
    job.pieces = component.pieces;
    job.mass = component.mass;
    job.pickPose = b.pick[t];
    job.placePose = b.place[t];
    const engine::AuditTrack track = behaviours::auditTrack(world, id, run, job);
    const std::vector<CommittedStep>& steps = out.trajectory;
    const std::size_t n = steps.size();

    // For each presence, the steps it overlaps in time: [first, last].
    struct Span {
        const Presence* p;
        std::size_t first, last;
    };
    std::vector<Span> spans;
    std::vector<std::size_t> cuts{0, n};
    for (const Presence& p : b.presences) {
        std::size_t first = n, last = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double start = steps[i].start, end = steps[i].start + steps[i].duration;
            if (p.from <= end && start < p.to) {
                first = std::min(first, i);
                last = i;
            }
        }
        if (first == n) continue;
        spans.push_back({&p, first, last});
        if (last + 1 < n) cuts.push_back(last + 1);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

    engine::AuditReport all;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const std::size_t s0 = cuts[k], s1 = cuts[k + 1];
        std::vector<engine::AuditObstacle> obstacles;
        for (const engine::ObstacleSpec& o : b.plan.site) obstacles.push_back({o, 0});
        for (const Span& s : spans) {
            if (s.last < s0 || s.first >= s1) continue;
            const scenes::ComponentSpec& c = b.plan.components[s.p->component];
            engine::ObstacleSpec spec{c.id, engine::ObstacleKind::component, c.pieces, s.p->pose, 0.0, {}};
            obstacles.push_back({spec, s.first > s0 ? s.first - s0 : 0});
        }
        engine::AuditTrack segment{track.robot, track.model, track.placement, track.loads, {}};
        segment.steps.assign(track.steps.begin() + static_cast<std::ptrdiff_t>(s0), track.steps.begin() + static_cast<std::ptrdiff_t>(s1));
        engine::AuditReport r = engine::audit(obstacles, segment, auditSettings());
        for (engine::AuditFinding f : r.findings) {
            f.step += s0;
            all.findings.push_back(f);
        }
        all.samples += r.samples;
        all.pairTests += r.pairTests;
        all.deepest = std::max(all.deepest, r.deepest);
    }
    return all;
}

// The checks that need only the simulation's result, in one test so that the building is
// simulated once for them.
void expectNothingRejected(const Building& b) {
    std::string rejected;
    for (const scenes::TaskOutcome& t : b.result.tasks)
        if (!t.feasible) rejected += fmt::format("{}: {}\n", t.id, t.reason);
    EXPECT_EQ(b.result.rejected, 0u) << rejected;
    EXPECT_EQ(b.result.tasks.size(), 724u);
}

void expectEveryTrajectoryToPassTheAudit(const Building& b) {
    std::vector<std::size_t> robotTasks;
    std::size_t robotTaskCount = 0;
    for (std::size_t t = 0; t < b.plan.tasks.size(); ++t)
        if (b.plan.tasks[t].kind == scenes::TaskSpec::Kind::robot && robotTaskCount++ % kAuditedTaskStride == 0) robotTasks.push_back(t);
    EXPECT_EQ(robotTaskCount, 719u);
    // Two workers (the audits are independent): half the tasks each.
    auto audit = [&](std::size_t part) {
        std::vector<std::pair<std::size_t, engine::AuditReport>> reports;
        for (std::size_t i = part; i < robotTasks.size(); i += 2) reports.emplace_back(robotTasks[i], auditTask(b, robotTasks[i]));
        return reports;
    };
    auto second = std::async(std::launch::async, audit, 1);
    auto reports = audit(0);
    for (auto& r : second.get()) reports.push_back(std::move(r));
    std::size_t samples = 0, steps = 0;
    double deepest = 0.0;
    for (const auto& [t, report] : reports) {
        steps += b.result.tasks[t].trajectory.size();
        samples += report.samples;
        deepest = std::max(deepest, report.deepest);
        for (const engine::AuditFinding& f : report.findings)
            ADD_FAILURE() << fmt::format("{}: step {} ({:.0f}% into it): {} in '{}' by {:.1f} mm", b.plan.tasks[t].id, f.step, 100 * f.fraction,
                                         f.body, f.obstacle, 1000 * f.depth);
    }
    EXPECT_EQ(reports.size(), (719u + kAuditedTaskStride - 1) / kAuditedTaskStride);
    EXPECT_GT(steps, 200000u / kAuditedTaskStride);
    EXPECT_GT(samples, steps);
    ::testing::Test::RecordProperty("audited_steps", static_cast<int>(steps));
    ::testing::Test::RecordProperty("audit_samples", static_cast<int>(samples));
    ::testing::Test::RecordProperty("deepest_mm", fmt::format("{:.2f}", 1000 * deepest));
}

void expectEveryParameterWithinItsLimits(const Building& b) {
    // Each robot's configuration, carried from step to step and task to task.
    std::vector<std::vector<double>> now(b.plan.robots.size());
    std::vector<double> freeAt(b.plan.robots.size(), 0.0);
    for (std::size_t r = 0; r < b.plan.robots.size(); ++r) now[r] = b.plan.robots[r].initial;
    std::size_t checked = 0;
    for (std::size_t t = 0; t < b.plan.tasks.size(); ++t) {
        const scenes::TaskSpec& task = b.plan.tasks[t];
        if (task.kind != scenes::TaskSpec::Kind::robot) continue;
        const engine::RobotModel& model = *b.plan.robots[task.robot].model;
        std::vector<double>& values = now[task.robot];
        std::vector<double> after(model.parameterCount());
        for (const CommittedStep& s : b.result.tasks[t].trajectory) {
            SCOPED_TRACE(fmt::format("{} at {:.2f} s", task.id, s.start));
            ASSERT_EQ(s.from, values) << "the step does not start where the robot was";
            EXPECT_GE(s.start, freeAt[task.robot] - 1e-9) << "steps of one robot overlap in time";
            EXPECT_GE(s.duration, 0.0);
            freeAt[task.robot] = s.start + s.duration;
            if (s.kind == CommittedStep::Kind::load_turn) continue;
            const engine::ParameterSpec& p = model.parameter(s.step.parameter);
            ASSERT_TRUE(p.steppable());
            EXPECT_LE(std::abs(s.step.magnitude), p.step * (1 + 1e-12)) << "a step longer than its parameter's";
            engine::applyStep(model, s.from, s.step, after);
            for (const std::vector<double>* v : {&s.from, static_cast<const std::vector<double>*>(&after)})
                if (const auto violation = engine::findLimitViolation(model, *v)) ADD_FAILURE() << engine::describe(model, *violation);
            values = after;
            ++checked;
        }
    }
    EXPECT_GT(checked, 200000u);
}

void expectEveryComponentAtItsPlacement(const Building& b) {
    ASSERT_TRUE(b.replay.state);
    EXPECT_TRUE(b.replay.inOrder);
    std::map<std::string, std::uint32_t> body;
    for (std::uint32_t i = 0; i < b.replay.head->bodies.size(); ++i)
        if (b.replay.head->bodies[i].kind == scenes::ReplayBody::Kind::component) body[b.replay.head->bodies[i].name] = i;
    std::size_t placed = 0;
    for (std::size_t t = 0; t < b.plan.tasks.size(); ++t) {
        const scenes::TaskSpec& task = b.plan.tasks[t];
        if (task.kind != scenes::TaskSpec::Kind::robot) continue;
        const scenes::TaskOutcome& out = b.result.tasks[t];
        const scenes::ComponentSpec& c = b.plan.components[task.component];
        // The simulation's own measure, for every task (staging ones too).
        EXPECT_LT(out.positionError, 1e-6) << task.id;
        EXPECT_LT(out.angleError, 1e-6) << task.id;
        if (!task.final) continue;
        // The replay, as a renderer would draw it when the run ends (float32 positions).
        ++placed;
        ASSERT_TRUE(body.count(c.id)) << c.id;
        const std::uint32_t id = body.at(c.id);
        EXPECT_EQ(b.replay.placed.count(id) ? b.replay.placed.at(id) : 0, 1) << c.id << " placed once";
        EXPECT_TRUE(b.replay.state->visible(id)) << c.id;
        const engine::Pose& drawn = b.replay.state->pose(id);
        EXPECT_LT((drawn.translation() - c.placement.translation()).norm(), 1e-4) << c.id;
        EXPECT_LT(Eigen::AngleAxisd(drawn.linear().transpose() * c.placement.linear()).angle(), 1e-5) << c.id;
    }
    EXPECT_EQ(placed, b.plan.components.size());
}

// One test, so that the building is simulated once (3 s) for all of it.
TEST(SafetyOfResults, TheDemoBuildingPassesTheAuditStaysWithinItsLimitsAndEndsWhereItBelongs) {
    const Building& b = building();
    expectNothingRejected(b);
    expectEveryParameterWithinItsLimits(b);
    expectEveryComponentAtItsPlacement(b);
    expectEveryTrajectoryToPassTheAudit(b);
}

// `rubicon audit`'s audit (the replay as it is drawn, screw motion between frames: docs/audit.md)
// of the demo building's run finds nothing: no body, carried or standing, in another. At 40 mm
// between samples (the kinematic audit above samples at 10 mm): the whole building in about 20 s
// of one core, its simulation included. Under AddressSanitizer (CI's second run, which looks for
// memory errors, not collisions) it is skipped: reading the 288,000 frames alone takes minutes
// there, and the replay audit's code runs under it in tests/scenes/replay_audit_test.cpp.
TEST(SafetyOfResults, TheDemoBuildingsRunAuditsCleanAsItsReplayShowsIt) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "the whole building's replay audit runs in the first pass, without AddressSanitizer";
#endif
    const Building& b = building();
    const std::filesystem::path run = test::writeRunFolder(b.plan, test::temporaryFolder() / "demo-run");
    engine::AuditSettings settings;
    settings.resolution = 0.040;
    const scenes::RunAudit audit = scenes::auditRun(run, settings);
    EXPECT_GT(audit.frames, 280000u);
    EXPECT_GT(audit.report.samples, audit.frames) << "every step sampled at least once";
    EXPECT_GT(audit.report.pairTests, 0u);
    EXPECT_EQ(audit.report.coarse, 0u);
    ASSERT_TRUE(audit.report.clean()) << audit.report.findings.size() << " findings, the first: " << audit.report.findings.front().task << " at "
                                      << audit.report.findings.front().time << " s: " << audit.report.findings.front().body << " into "
                                      << audit.report.findings.front().other << " by " << audit.report.findings.front().depth << " m";
}

// A script that stops short of its goal does not make a task done: the crew connects a load only
// at its pick-up, and a component is set down only at its placement. (These were reported
// feasible, the panel "placed" 1 m above its slab.)
TEST(SafetyOfResults, AScriptThatStopsShortOfItsPickUpOrPlacementRejectsTheTask) {
    const fs::path work = test::temporaryFolder();
    const std::string paper = test::readBytes(test::sourceRoot() / "behaviours/tower-crane.paper.motion");
    const std::string lower = "  default:";
    ASSERT_NE(paper.find(lower), std::string::npos);
    struct Case {
        const char* name;
        const char* module;
        const char* reason;
    };
    for (const Case& c : {Case{"placing", "  placing: chain { move_to (z, goal(z) + 100) };\n",
                               "placing: {}: the script ended with the load 1.000 m and 0.00 deg from its placement"},
                          Case{"to-pickup", "  to_pickup: chain { move_to (z, goal(z) + 50) };\n",
                               "to the pick-up: {}: the script ended with the tool 0.500 m from the pick-up"}}) {
        SCOPED_TRACE(c.name);
        std::string script = paper;
        script.insert(script.find(lower), c.module);
        const fs::path file = work / fmt::format("tower-crane.{}.motion", c.name);
        test::writeBytes(file, script);
        const fs::path plan = work / fmt::format("{}.plan.yaml", c.name);
        test::writeBytes(plan, test::goodPlan("behaviours/tower-crane.paper.motion", file.string()));
        const auto r = test::runRubicon({"simulate", plan.string(), "-o", (work / c.name).string()});
        EXPECT_EQ(r.status, 1) << r.err;
        EXPECT_NE(r.out.find("T-panel: no_collision_free_motion: W-panel: " + fmt::format(fmt::runtime(c.reason), file.string())), std::string::npos)
            << r.out;
        const std::string report = test::readBytes(work / c.name / "report.json");
        EXPECT_NE(report.find("\"feasible\": false"), std::string::npos);
    }
}

}  // namespace
