// The planner's benchmark (docs/performance.md, "The planner behind the scripts"): seeded obstacle
// courses, a tower crane among tall obstacles and a tow-motor in a yard of walls with gaps, one
// pick-and-place task each, run side by side by the script alone, the script with each planner
// behind it, and the planner alone (a behaviour of nothing but `search`). A task is solvable
// when any of them, or a long run of the default planner (a budget many times the default), found
// a motion: every motion found was swept step by step, so it is a proof.
//
//   planner_bench [--crane N] [--tow N] [--seed S] [--planners A,B,...|all] [--truth-factor F]
//                 [--keep DIR]
//
// Prints, per course kind and way of running: the share of solvable tasks solved, the planning
// time per task where the planner ran (median and p95, wall clock), and the robot's process time
// against the script's on the tasks both solve. Not a test: it asserts nothing, and it reports
// wall-clock time.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rubicon/behaviours/planner.hpp"
#include "rubicon/behaviours/program.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"

namespace fs = std::filesystem;
using namespace rubicon;

namespace {

const fs::path kRoot = RUBICON_SOURCE_ROOT;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Random {
    std::mt19937_64 engine;
    explicit Random(std::uint64_t seed) : engine(seed) {}
    double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(engine); }
    int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(engine); }
    bool chance(double p) { return uniform(0, 1) < p; }
};

// A box obstacle standing on the ground: centre, size, turn about the vertical (radians).
struct Block {
    double x, y, yaw, length, width, height;
    // Distance in plan from (px, py) to the block's footprint (0 inside).
    double distanceTo(double px, double py) const {
        const double c = std::cos(yaw), s = std::sin(yaw);
        const double lx = c * (px - x) + s * (py - y), ly = -s * (px - x) + c * (py - y);
        const double dx = std::max(std::abs(lx) - length / 2, 0.0), dy = std::max(std::abs(ly) - width / 2, 0.0);
        return std::hypot(dx, dy);
    }
    std::string yaml(const std::string& name) const {
        return fmt::format("    {}: {{kind: site, box: [{:.3f}, {:.3f}, {:.3f}], pose: \"translate({:.3f}, {:.3f}, {:.3f}) * rotate_z({:.3f})\"}}\n",
                           name, length, width, height, x, y, height / 2, yaw / kDeg);
    }
};

double clearance(const std::vector<Block>& blocks, double x, double y) {
    double d = std::numeric_limits<double>::infinity();
    for (const Block& b : blocks) d = std::min(d, b.distanceTo(x, y));
    return d;
}

// A tower crane at the origin; a wall panel on the ground at its pick-up, to be set on the ground
// at its place; towers and radial walls 30 to 49 m high (half of them over 47.5 m), most of them across the short way
// between the two (the hook lifts the panel's underside to 47.3 m at most, so some can be passed
// over and some only beside, inside or the other way round, and some not at all).
std::string craneCourse(std::uint64_t seed) {
    Random r(seed);
    const double width = r.uniform(3, 6), height = 2.7;
    auto placeOnRing = [&](double& x, double& y, double& angle) {
        const double radius = r.uniform(12, 42);
        angle = r.uniform(-180, 180) * kDeg;
        x = radius * std::cos(angle);
        y = radius * std::sin(angle);
    };
    double px, py, pa, qx, qy, qa;
    placeOnRing(px, py, pa);
    do placeOnRing(qx, qy, qa);
    while (std::abs(std::remainder(qa - pa, 2 * std::numbers::pi)) < 40 * kDeg);
    std::vector<Block> blocks;
    const int wanted = r.integer(2, 6);
    // Most stand across the short way round between the pick-up and the place, where the
    // paper's script slews; the rest anywhere.
    const double shortWay = std::remainder(qa - pa, 2 * std::numbers::pi);
    const double rp = std::hypot(px, py), rq = std::hypot(qx, qy);
    for (int tries = 0; static_cast<int>(blocks.size()) < wanted && tries < 200; ++tries) {
        Block b{};
        const bool across = r.chance(0.7);
        const double angle = across ? pa + r.uniform(0.2, 0.8) * shortWay : r.uniform(-180, 180) * kDeg;
        const double tall = r.chance(0.5) ? r.uniform(47.5, 49) : r.uniform(30, 47);  // half of them too tall to pass over
        if (r.chance(0.5)) {                                                          // a tower
            const double radius = across ? std::clamp(r.uniform(std::min(rp, rq) - 8, std::max(rp, rq) + 8), 8.0, 48.0) : r.uniform(8, 46);
            b = {radius * std::cos(angle), radius * std::sin(angle), r.uniform(0, 90) * kDeg, r.uniform(3, 10), r.uniform(3, 10), tall};
        } else {  // a radial wall
            const double inner = r.uniform(5, 25), length = r.uniform(10, 35);
            const double mid = inner + length / 2;
            b = {mid * std::cos(angle), mid * std::sin(angle), angle, length, 0.6, tall};
        }
        // Room around the pick-up, the place and the mast's foundation and counterweight.
        if (b.distanceTo(px, py) < 4.5 || b.distanceTo(qx, qy) < 4.5 || b.distanceTo(0, 0) < 5) continue;
        if (b.height > 45 && b.distanceTo(0, 0) < 16) continue;  // the counterweight slews at 49 m
        blocks.push_back(b);
    }
    std::string y = fmt::format("# planner_bench crane course {}\nplan: crane-{}\nsite:\n  ground: {{size: [140, 140]}}\n  obstacles:\n", seed, seed);
    for (std::size_t i = 0; i < blocks.size(); ++i) y += blocks[i].yaml(fmt::format("block-{}", i + 1));
    y += fmt::format(
        "components:\n  W-panel:\n    kind: wall_panel\n    box: [{:.3f}, 0.18, {}]\n    density: 2400 kg/m3\n"
        "    delivery: \"translate({:.3f}, {:.3f}, {}) * rotate_z({:.3f})\"\n    placement: \"translate({:.3f}, {:.3f}, {}) * rotate_z({:.3f})\"\n"
        "    hold: \"translate(0, 0, {})\"\n",
        width, height, px, py, height / 2, r.uniform(-180, 180), qx, qy, height / 2, r.uniform(-180, 180), height / 2);
    y += fmt::format(
        "agents:\n  crane:\n    robot: {}\n    behaviour: {}\n    initial: {{theta: {:.3f}, x: {:.3f}, z: 45}}\n    hourly_cost: 25000\n"
        "  crew:\n    crew: 4\n    hourly_cost: 4500\n",
        (kRoot / "robots/tower-crane.robot.yaml").string(), (kRoot / "behaviours/tower-crane.paper.motion").string(), pa / kDeg, std::hypot(px, py));
    y += "tasks:\n  - {id: T-panel, component: W-panel, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}\n";
    return y;
}

// A tow-motor in a 60 m yard crossed by walls 1.5 m high, each with a gap or two (or an open
// end), and crates; it fetches a pallet from one free spot and sets it down at another, each with
// room before it to drive in head-on.
std::string towCourse(std::uint64_t seed) {
    Random r(seed);
    std::vector<Block> blocks;
    const int walls = r.integer(1, 3);
    for (int w = 0; w < walls; ++w) {
        const bool alongY = r.chance(0.5);
        const double at = r.uniform(-15, 15);
        // Gaps along the wall, sorted, 3.5 to 5 m wide; a wall may also stop short of the edge.
        std::vector<std::pair<double, double>> gaps;
        const int n = r.integer(1, 2);
        for (int g = 0; g < n; ++g) {
            const double centre = r.uniform(-24, 24), half = r.uniform(3.5, 5) / 2;
            gaps.push_back({centre - half, centre + half});
        }
        std::sort(gaps.begin(), gaps.end());
        double from = -30, to = r.chance(0.3) ? r.uniform(10, 25) : 30;
        for (const auto& [a, b] : gaps) {
            if (a > from + 0.5 && a < to) {
                const double mid = (from + a) / 2, len = a - from;
                blocks.push_back(alongY ? Block{at, mid, 0, 0.3, len, 1.5} : Block{mid, at, 0, len, 0.3, 1.5});
            }
            from = std::max(from, b);
        }
        if (to > from + 0.5) {
            const double mid = (from + to) / 2, len = to - from;
            blocks.push_back(alongY ? Block{at, mid, 0, 0.3, len, 1.5} : Block{mid, at, 0, len, 0.3, 1.5});
        }
    }
    const int crates = r.integer(0, 5);
    for (int c = 0; c < crates; ++c)
        blocks.push_back({r.uniform(-26, 26), r.uniform(-26, 26), r.uniform(0, 90) * kDeg, r.uniform(1, 3), r.uniform(1, 3), r.uniform(1, 2)});

    // A free spot for a pallet facing `yaw`, with its approach (6 m behind it along its axis) clear.
    auto spot = [&](double& x, double& y, double& yaw, const std::vector<std::pair<double, double>>& taken) {
        for (int tries = 0; tries < 1000; ++tries) {
            x = r.uniform(-24, 24);
            y = r.uniform(-24, 24);
            yaw = r.uniform(-180, 180) * kDeg;
            bool free = clearance(blocks, x, y) > 1.6;
            for (double d = 1.0; free && d <= 6.0; d += 0.5)
                free = clearance(blocks, x - d * std::cos(yaw), y - d * std::sin(yaw)) > 1.6 && std::abs(x - d * std::cos(yaw)) < 28 &&
                    std::abs(y - d * std::sin(yaw)) < 28;
            for (const auto& [tx, ty] : taken) free = free && std::hypot(x - tx, y - ty) > 5;
            if (free) return;
        }
    };
    double px, py, pyaw, qx, qy, qyaw, sx, sy, syaw;
    spot(px, py, pyaw, {});
    spot(qx, qy, qyaw, {{px, py}});
    spot(sx, sy, syaw, {{px, py}, {qx, qy}});
    std::string y = fmt::format("# planner_bench tow course {}\nplan: tow-{}\nsite:\n  ground: {{size: [70, 70]}}\n  obstacles:\n", seed, seed);
    for (std::size_t i = 0; i < blocks.size(); ++i) y += blocks[i].yaml(fmt::format("block-{}", i + 1));
    y += fmt::format(
        "components:\n  P-1:\n    kind: pallet\n    boxes:\n"
        "      - {{box: [1.2, 0.1, 0.1], pose: \"translate(0, -0.45, -0.022)\"}}\n"
        "      - {{box: [1.2, 0.1, 0.1], pose: \"translate(0, 0, -0.022)\"}}\n"
        "      - {{box: [1.2, 0.1, 0.1], pose: \"translate(0, 0.45, -0.022)\"}}\n"
        "      - {{box: [1.2, 1.0, 0.044], pose: \"translate(0, 0, 0.05)\"}}\n"
        "      - {{box: [1.1, 0.9, 0.8], pose: \"translate(0, 0, 0.472)\"}}\n"
        "    mass: 1 t\n    delivery: \"translate({:.3f}, {:.3f}, 0.072) * rotate_z({:.3f})\"\n"
        "    placement: \"translate({:.3f}, {:.3f}, 0.072) * rotate_z({:.3f})\"\n    hold: \"translate(-0.03, 0, 0.028)\"\n",
        px, py, pyaw / kDeg, qx, qy, qyaw / kDeg);
    y += fmt::format(
        "agents:\n  tow:\n    robot: {}\n    behaviour: {}\n    placement: \"translate({:.3f}, {:.3f}, 0) * rotate_z({:.3f})\"\n    hourly_cost: "
        "6000\n",
        (kRoot / "robots/tow-motor.robot.yaml").string(), (kRoot / "behaviours/tow-motor.motion").string(), sx, sy, syaw / kDeg);
    y += "tasks:\n  - {id: T-pallet, component: P-1, robot: tow}\n";
    return y;
}

struct Mode {
    std::string name;       // "script alone", "script + RRTConnect", "planner alone (RRTConnect)"
    std::string algorithm;  // "none" for the script alone
    bool searchOnly = false;
    std::uint64_t budget = behaviours::kDefaultPlannerBudget;
};

struct Outcome {
    bool solved = false;
    bool searched = false;
    double planning = 0.0;  // wall seconds in searches
    double motion = 0.0;    // process seconds of the robot's phases
    std::string reason;     // why the task was rejected, when it was
};

Outcome runTask(const scenes::TaskPlan& course, const Mode& mode, const std::shared_ptr<const behaviours::Program>& searchOnly) {
    scenes::TaskPlan plan = course;
    for (scenes::RobotAgent& robot : plan.robots) {
        robot.planner.algorithm = mode.algorithm;
        robot.planner.budget = mode.budget;
        if (mode.searchOnly) robot.behaviour = searchOnly;
    }
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const scenes::SimulationResult result = scenes::simulate(plan, options);
    Outcome out;
    for (const scenes::TaskOutcome& t : result.tasks) {
        if (t.phases.empty() && t.feasible) continue;  // a crew's task
        out.solved = t.feasible;
        out.reason = t.reason;
        for (const behaviours::PhaseRun& p : t.phases) {
            out.motion += p.run.duration;
            for (const behaviours::PlannerAttempt& a : p.run.searches) {
                out.searched = true;
                out.planning += a.seconds;
            }
        }
    }
    return out;
}

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const double at = q * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(at)), hi = static_cast<std::size_t>(std::ceil(at));
    return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

struct Options {
    int crane = 200, tow = 200;
    std::uint64_t seed = 1;
    std::vector<std::string> planners;
    double truthFactor = 100;
    std::optional<fs::path> keep;
    bool failures = false;  // list, per way, the solvable courses it did not solve and why
};

[[noreturn]] void usage(const std::string& why) {
    std::fprintf(stderr,
                 "planner_bench: %s\nusage: planner_bench [--crane N] [--tow N] [--seed S] [--planners A,B,...|all] [--truth-factor F] [--keep DIR] "
                 "[--failures]\n",
                 why.c_str());
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options o;
    o.planners = {behaviours::plannerAlgorithms().front()};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(a + " needs a value");
            return argv[++i];
        };
        try {
            if (a == "--crane") o.crane = std::stoi(value());
            else if (a == "--tow") o.tow = std::stoi(value());
            else if (a == "--seed") o.seed = std::stoull(value());
            else if (a == "--truth-factor") o.truthFactor = std::stod(value());
            else if (a == "--keep") o.keep = value();
            else if (a == "--failures") o.failures = true;
            else if (a == "--planners") {
                const std::string list = value();
                o.planners.clear();
                if (list == "all") o.planners = behaviours::plannerAlgorithms();
                else {
                    std::stringstream in(list);
                    for (std::string name; std::getline(in, name, ',');) {
                        const auto& known = behaviours::plannerAlgorithms();
                        if (std::find(known.begin(), known.end(), name) == known.end()) usage("no planner '" + name + "'");
                        o.planners.push_back(name);
                    }
                }
            } else usage("unknown option " + a);
        } catch (const std::logic_error&) {
            usage("bad value for " + a);
        }
    }
    if (o.crane < 0 || o.tow < 0 || o.truthFactor < 1 || o.planners.empty()) usage("counts are 0 or more, the truth factor 1 or more");
    return o;
}

void runKind(const std::string& kind, int count, const Options& o, std::string (*generate)(std::uint64_t), const fs::path& folder) {
    if (count == 0) return;
    std::vector<Mode> modes{{"script alone", "none"}};
    for (const std::string& p : o.planners) modes.push_back({"script + " + p, p});
    modes.push_back({"planner alone (" + o.planners.front() + ")", o.planners.front(), true});

    std::vector<std::vector<Outcome>> outcomes(modes.size(), std::vector<Outcome>(static_cast<std::size_t>(count)));
    std::vector<bool> solvable(static_cast<std::size_t>(count)), truthRun(static_cast<std::size_t>(count));
    std::shared_ptr<const behaviours::Program> searchOnly;
    const auto began = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i) {
        const fs::path file = folder / fmt::format("{}-{:03}.plan.yaml", kind, i);
        // A course whose robot would start inside an obstacle (a plan rubicon refuses) is drawn
        // again, from the next seed of its own: the others stay the courses they always were.
        std::optional<scenes::TaskPlan> loaded;
        for (std::uint64_t draw = 0; !loaded; ++draw) {
            const std::uint64_t seed = o.seed * 1000003ull + static_cast<std::uint64_t>(i) + draw * 7919ull * 1000003ull;
            std::ofstream(file) << generate(seed);
            try {
                loaded = scenes::loadTaskPlan(file);
            } catch (const InputError&) {
                if (draw == 100) throw;
            }
        }
        const scenes::TaskPlan& course = *loaded;
        if (!searchOnly)
            searchOnly = std::make_shared<const behaviours::Program>(
                behaviours::loadProgram(kRoot / "tests/data/search-only.motion", course.robots.front().model));
        bool any = false;
        for (std::size_t m = 0; m < modes.size(); ++m) {
            outcomes[m][static_cast<std::size_t>(i)] = runTask(course, modes[m], searchOnly);
            any = any || outcomes[m][static_cast<std::size_t>(i)].solved;
        }
        if (!any) {  // the long run: the default planner behind the script with many times its budget
            truthRun[static_cast<std::size_t>(i)] = true;
            Mode truth{"truth", o.planners.front()};
            truth.budget = static_cast<std::uint64_t>(o.truthFactor * static_cast<double>(behaviours::kDefaultPlannerBudget));
            any = runTask(course, truth, searchOnly).solved;
        }
        solvable[static_cast<std::size_t>(i)] = any;
        std::fprintf(stderr, "\r%s: %d of %d courses", kind.c_str(), i + 1, count);
        std::fflush(stderr);
    }
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - began;
    std::fprintf(stderr, "\n");
    const auto solvableCount = std::count(solvable.begin(), solvable.end(), true);
    const auto truthRuns = std::count(truthRun.begin(), truthRun.end(), true);
    std::printf(
        "\n### %s: %d courses, %ld solvable (%ld solved by none of the ways below; the long run, %g times the default budget, "
        "solved %ld of them); %.0f s in all\n\n",
        kind.c_str(), count, static_cast<long>(solvableCount), static_cast<long>(truthRuns), o.truthFactor,
        static_cast<long>(solvableCount - (count - truthRuns)), took.count());
    std::printf(
        "| way | solved of solvable | planner ran on | planning time per task: median | p95 | process time against the script's (tasks both solve) "
        "|\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (std::size_t m = 0; m < modes.size(); ++m) {
        int solved = 0, ran = 0;
        std::vector<double> planning;
        double mine = 0, script = 0;
        int both = 0;
        for (int i = 0; i < count; ++i) {
            const Outcome& out = outcomes[m][static_cast<std::size_t>(i)];
            const Outcome& alone = outcomes[0][static_cast<std::size_t>(i)];
            if (out.solved && solvable[static_cast<std::size_t>(i)]) ++solved;
            if (out.searched) {
                ++ran;
                planning.push_back(out.planning);
            }
            if (out.solved && alone.solved) {
                ++both;
                mine += out.motion;
                script += alone.motion;
            }
        }
        const std::string share =
            solvableCount ? fmt::format("{} of {} ({:.1f}%)", solved, solvableCount, 100.0 * solved / static_cast<double>(solvableCount)) : "-";
        const std::string median = planning.empty() ? "-" : fmt::format("{:.3f} s", quantile(planning, 0.5));
        const std::string p95 = planning.empty() ? "-" : fmt::format("{:.3f} s", quantile(planning, 0.95));
        const std::string ratio = both && script > 0 ? fmt::format("{:.2f} ({} tasks)", mine / script, both) : "-";
        std::printf("| %s | %s | %d | %s | %s | %s |\n", modes[m].name.c_str(), share.c_str(), ran, median.c_str(), p95.c_str(), ratio.c_str());
    }
    if (o.failures)
        for (std::size_t m = 0; m < modes.size(); ++m)
            for (int i = 0; i < count; ++i) {
                const Outcome& out = outcomes[m][static_cast<std::size_t>(i)];
                if (out.solved || !solvable[static_cast<std::size_t>(i)]) continue;
                std::printf("\n%s, %s-%03d: %s\n", modes[m].name.c_str(), kind.c_str(), i, out.reason.c_str());
            }
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    fs::path folder;
    bool temporary = false;
    if (o.keep) {
        folder = *o.keep;
        fs::create_directories(folder);
    } else {
        folder = fs::temp_directory_path() / fmt::format("rubicon-planner-bench-{}", ::getpid());
        fs::create_directories(folder);
        temporary = true;
    }
    try {
        std::printf("planner_bench: seed %llu, default budget %llu step checks\n", static_cast<unsigned long long>(o.seed),
                    static_cast<unsigned long long>(behaviours::kDefaultPlannerBudget));
        runKind("crane", o.crane, o, craneCourse, folder);
        runKind("tow", o.tow, o, towCourse, folder);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "planner_bench: %s\n", e.what());
        if (temporary) fs::remove_all(folder);
        return 1;
    }
    if (temporary) fs::remove_all(folder);
    return 0;
}
