// Limits (docs/reliability.md): a behaviour that never ends, a plan of 100,000 components, a
// chain of 20,000 predecessors, a mesh of a million triangles. rubicon stops with a located
// message or finishes within the bounds docs/reliability.md states, and its memory stays
// bounded. The big inputs are written at test time into the test's temporary folder.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "rubicon/robots/mesh_import.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon_process.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

// Bounds asserted here are a few times what this machine takes (docs/reliability.md has the
// figures); an instrumented build (AddressSanitizer) gets more. Time is the processor time of the
// run (ProcessResult::cpuSeconds), not the wall's: the bounds are there to catch work that grows
// out of proportion (a quadratic search), and must not fail because other work shares the
// machine; how fast rubicon is, the benchmarks measure (docs/performance.md).
// Under AddressSanitizer (CI's second run, for memory errors, not for sizes) the inputs are a
// fifth as big.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSlower = 6.0;
constexpr int kShrink = 5;
#else
constexpr double kSlower = 1.0;
constexpr int kShrink = 1;
#endif
constexpr long kMiB = 1024L * 1024L;

fs::path catalogue() { return test::sourceRoot() / "tests/data/bad-input"; }

// The good plan with its crane's planner off: what the script alone does.
std::string scriptOnly(std::string plan) {
    const std::string cost = "hourly_cost: 25000";
    plan.replace(plan.find(cost), cost.size(), cost + "\n    planner: none");
    return plan;
}

std::string summaryReason(const test::ProcessResult& r) {
    const std::size_t at = r.out.find("  T-panel: ");
    return at == std::string::npos ? r.out : r.out.substr(at, r.out.find('\n', at) - at);
}

TEST(Limits, ABehaviourThatComesBackToWhereItWasIsStoppedAtOnceWithItsPlace) {
    // Slews one way until the limit refuses the step, then one step back, then the first way
    // again: a livelock, found the first time the crane comes back.
    const fs::path work = test::temporaryFolder();
    test::writeBytes(work / "tower-crane.swing.motion", "chain { move_dir (θ, 1), move_dir (θ, -1) };\n");
    const std::string plan = test::goodPlan("behaviours/tower-crane.paper.motion", (work / "tower-crane.swing.motion").string());
    test::writeBytes(work / "swing.plan.yaml", scriptOnly(plan));
    const auto r = test::runRubicon({"simulate", (work / "swing.plan.yaml").string(), "-o", (work / "out").string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(summaryReason(r).find("tower-crane.swing.motion:1: livelock: the behaviour came back to a configuration"), std::string::npos) << r.out;
    EXPECT_LT(r.cpuSeconds, 20 * kSlower) << "wall " << r.seconds << " s";
    // With the planner behind it, the livelock is where the search starts, and the panel is placed.
    test::writeBytes(work / "planned.plan.yaml", plan);
    const auto planned = test::runRubicon({"simulate", (work / "planned.plan.yaml").string(), "-o", (work / "planned").string(), "-q"});
    EXPECT_EQ(planned.status, 0) << planned.out << planned.err;
    EXPECT_NE(test::readBytes(work / "planned/report.json").find("\"moved_by\": \"script and planner\""), std::string::npos);
}

TEST(Limits, ABehaviourThatWouldTakeMillionsOfStepsIsStoppedByTheStepBudget) {
    // A crane that slews a thousandth of a degree a step: the paper's script would take 240,000
    // steps to slew to the place; the budget of 100,000 committed steps a phase stops it.
    const fs::path work = test::temporaryFolder();
    std::string robot = test::readBytes(catalogue() / "robot/good.robot.yaml");
    const std::string from = "theta: {initial: 0, step: 1 deg,";
    ASSERT_NE(robot.find(from), std::string::npos);
    robot.replace(robot.find(from), from.size(), "theta: {initial: 0, step: 0.001 deg,");
    test::writeBytes(work / "slow.robot.yaml", robot);
    test::writeBytes(work / "slow.plan.yaml", scriptOnly(test::goodPlan("robots/tower-crane.robot.yaml", (work / "slow.robot.yaml").string())));
    const auto r = test::runRubicon({"simulate", (work / "slow.plan.yaml").string(), "-o", (work / "out").string()});
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(summaryReason(r).find("tower-crane.paper.motion:14: step budget exhausted: 100000 steps committed without finishing"),
              std::string::npos)
        << r.out;
    EXPECT_LT(r.cpuSeconds, 30 * kSlower) << "wall " << r.seconds << " s";
    // The replay holds what was done: about 200 bytes a committed step.
    EXPECT_LT(fs::file_size(work / "out/replay.rbr"), 60u * kMiB);
}

// A plan of `n` small blocks, each placed by the crane on a grid around it.
std::string manyComponents(int n) {
    std::string text = fmt::format("plan: many-{}\nsite:\n  ground: {{size: [400, 400]}}\ncomponents:\n", n);
    const int side = static_cast<int>(std::ceil(std::sqrt(n)));
    for (int i = 0; i < n; ++i)
        text += fmt::format(
            "  C-{}:\n    kind: block\n    box: [0.1, 0.1, 0.1]\n    mass: 10\n    delivery: \"translate(35, 0, 0.05)\"\n"
            "    placement: \"translate({:.4f}, {:.4f}, 0.05)\"\n",
            i, 5.0 + 25.0 * (i % side) / side, -12.5 + 25.0 * (i / side) / side);
    text += fmt::format("agents:\n  crane:\n    robot: {}\n    behaviour: {}\n    placement: \"translate(0, 0, 0)\"\ntasks:\n",
                        (test::sourceRoot() / "robots/tower-crane.robot.yaml").string(),
                        (test::sourceRoot() / "behaviours/tower-crane.site.motion").string());
    for (int i = 0; i < n; ++i) text += fmt::format("  - {{id: T-{}, component: C-{}, robot: crane}}\n", i, i);
    return text;
}

TEST(Limits, APlanOf100000ComponentsIsCheckedWithinBoundedTimeAndMemory) {
    const fs::path plan = test::temporaryFolder() / "many.plan.yaml";
    const int n = 100000 / kShrink;
    test::writeBytes(plan, manyComponents(n));
    const auto r = test::runRubicon({"check", plan.string(), "-q"}, std::chrono::seconds(600));
    // Every task has its verdict (the blocks a crane cannot reach in its 2.5 m inner radius or
    // that its own earlier blocks cover are rejected): exit 0 or 1, never bad input.
    EXPECT_LE(r.status, 1) << r.err.substr(0, 2000);
    EXPECT_NE(r.out.find(fmt::format("of {} tasks", n)), std::string::npos) << r.out.substr(0, 2000);
    EXPECT_LT(r.cpuSeconds, 60 * kSlower) << "wall " << r.seconds << " s";
    EXPECT_LT(test::peakChildMemory(), static_cast<long>(2500 * kSlower) * kMiB);
    fs::remove(plan);
}

// Crew tasks, each after the one before; `reversed` lists the last first.
std::string chain(int n, bool reversed) {
    std::string text = fmt::format(
        "plan: chain-{}\nsite:\n  ground: {{size: [100, 100]}}\ncomponents: {{}}\n"
        "agents:\n  crew:\n    crew: 2\n    hourly_cost: 4000\ntasks:\n",
        n);
    for (int k = 0; k < n; ++k) {
        const int i = reversed ? n - 1 - k : k;
        text += i == 0 ? "  - {id: G-0, crew: crew, duration: 1 s}\n"
                       : fmt::format("  - {{id: G-{}, crew: crew, duration: 1 s, after: [G-{}]}}\n", i, i - 1);
    }
    return text;
}

TEST(Limits, ALongChainOfPredecessorsNeitherOverflowsTheStackNorSlowsTheSimulation) {
    const fs::path work = test::temporaryFolder();
    // Listed last first, the search for cycles goes 20,000 tasks deep: on a 1 MiB stack that
    // crashed the recursive search rubicon had (under AddressSanitizer, 4,000 on the usual stack).
    test::writeBytes(work / "reversed.plan.yaml", chain(20000 / kShrink, true));
    const auto checked =
        test::runRubicon({"validate", (work / "reversed.plan.yaml").string()}, std::chrono::seconds(300), kShrink == 1 ? "ulimit -s 1024;" : "");
    EXPECT_EQ(checked.status, 0) << checked.err.substr(0, 2000);
    // `check` orders the tasks depth first too; on a 256 KiB stack its recursive search crashed.
    const auto feasibility =
        test::runRubicon({"check", (work / "reversed.plan.yaml").string()}, std::chrono::seconds(300), kShrink == 1 ? "ulimit -s 256;" : "");
    EXPECT_EQ(feasibility.status, 0) << feasibility.err.substr(0, 2000);
    EXPECT_NE(feasibility.out.find(fmt::format("rejected: 0 of {} tasks", 20000 / kShrink)), std::string::npos) << feasibility.out.substr(0, 2000);
    // In order, 10,000 tasks run one after another, an hour of them every 3,600.
    const int n = 10000 / kShrink;
    test::writeBytes(work / "chain.plan.yaml", chain(n, false));
    const auto r =
        test::runRubicon({"simulate", (work / "chain.plan.yaml").string(), "-o", (work / "out").string(), "-q"}, std::chrono::seconds(300));
    EXPECT_EQ(r.status, 0) << r.err.substr(0, 2000);
    EXPECT_NE(r.out.find(fmt::format("makespan: {:.2f} h ({} s)", n / 3600.0, n)), std::string::npos) << r.out.substr(0, 2000);
    EXPECT_LT(r.cpuSeconds, 30 * kSlower) << "wall " << r.seconds << " s";
}

// A sphere of about `triangles` triangles (rings and segments), radius `r` metres, as OBJ.
void writeSphere(const fs::path& file, int triangles, double r) {
    const int rings = static_cast<int>(std::sqrt(triangles / 2.0)), segments = rings;
    std::ofstream out(file);
    out << fmt::format("v 0 0 {}\n", r);
    for (int i = 1; i < rings; ++i) {
        const double theta = std::numbers::pi * i / rings;
        for (int j = 0; j < segments; ++j) {
            const double phi = 2 * std::numbers::pi * j / segments;
            out << fmt::format("v {:.6f} {:.6f} {:.6f}\n", r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                               r * std::cos(theta));
        }
    }
    out << fmt::format("v 0 0 {}\n", -r);
    const int last = 2 + (rings - 1) * segments;
    auto v = [&](int i, int j) { return 2 + (i - 1) * segments + (j % segments); };
    for (int j = 0; j < segments; ++j) out << fmt::format("f 1 {} {}\n", v(1, j), v(1, j + 1));
    for (int i = 1; i < rings - 1; ++i)
        for (int j = 0; j < segments; ++j)
            out << fmt::format("f {} {} {}\nf {} {} {}\n", v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j), v(i + 1, j + 1), v(i, j + 1));
    for (int j = 0; j < segments; ++j) out << fmt::format("f {} {} {}\n", v(rings - 1, j + 1), v(rings - 1, j), last);
}

// The good plan with its panel a mesh (a sphere of 1 m radius, 2 t).
std::string planWithMesh(const fs::path& mesh) {
    std::string text = test::goodPlan();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"box: [5, 0.18, 2.7]", fmt::format("mesh: {{file: {}}}", mesh.string())},
                                   std::pair<std::string, std::string>{"density: 2400 kg/m3", "mass: 2 t"}}) {
        EXPECT_NE(text.find(from), std::string::npos) << from;
        text.replace(text.find(from), from.size(), to);
    }
    return text;
}

TEST(Limits, AConvexMeshOfManyPointsIsCoveredByAPolytopeOfAFewHundred) {
    const fs::path work = test::temporaryFolder();
    writeSphere(work / "sphere.obj", 20000, 1.0);
    test::writeBytes(work / "sphere.plan.yaml", planWithMesh(work / "sphere.obj"));
    const scenes::TaskPlan plan = scenes::loadTaskPlan(work / "sphere.plan.yaml");
    ASSERT_EQ(plan.components.size(), 1u);
    const auto& pieces = plan.components[0].pieces;
    ASSERT_EQ(pieces.size(), 1u);
    const auto& hull = std::get<engine::ConvexHullShape>(pieces[0].shape);
    EXPECT_LE(hull.points.size(), 400u);
    EXPECT_GE(hull.points.size(), 100u);
    // It covers the sphere (every support point at least the radius out) and not by much.
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0.6, 0.8, 0), Eigen::Vector3d(0.48, 0.6, 0.64)}) {
        double support = -1e300;
        for (const Eigen::Vector3d& p : hull.points) support = std::max(support, d.dot(p));
        EXPECT_GE(support, 1.0 - 1e-9);
        EXPECT_LE(support, 1.1);
    }
    ASSERT_EQ(plan.warnings.all().size(), 1u);
    EXPECT_NE(plan.warnings.all()[0].message.find("a polytope of"), std::string::npos) << plan.warnings.formatAll();
    EXPECT_EQ(plan.warnings.all()[0].where.line, 11u) << plan.warnings.formatAll();
}

TEST(Limits, AMeshOfAMillionTrianglesIsSimulatedWithinBoundedTimeAndMemory) {
    const fs::path work = test::temporaryFolder();
    writeSphere(work / "sphere.obj", 1000000 / kShrink, 1.0);
    test::writeBytes(work / "sphere.plan.yaml", planWithMesh(work / "sphere.obj"));
    const auto r =
        test::runRubicon({"simulate", (work / "sphere.plan.yaml").string(), "-o", (work / "out").string(), "-q"}, std::chrono::seconds(600));
    EXPECT_EQ(r.status, 0) << r.err.substr(0, 2000) << r.out;
    EXPECT_LT(r.cpuSeconds, 60 * kSlower) << "wall " << r.seconds << " s";
    EXPECT_LT(test::peakChildMemory(), static_cast<long>(2500 * kSlower) * kMiB);
    fs::remove(work / "sphere.obj");
}

}  // namespace
