// The viewer's data file, its folder and the HTML report (render/src/viewer*.cpp, report_html.cpp):
// keyframes within their tolerances of every committed step, the same bytes for the same run,
// every task and every rejection in the report, located errors for a bad run folder.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/render/viewer.hpp"
#include "rubicon/scenes/floors.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/run_folder.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "run_fixture.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

namespace rubicon {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A plan simulated into a folder of the test's own.
fs::path simulated(const std::string& plan, const std::string& name, bool replay = true, bool trace = false) {
    return test::writeRunFolder(scenes::loadTaskPlan(test::sourceRoot() / plan), test::temporaryFolder() / name, replay, trace);
}

// The viewer's files written into `folder` (rubicon view stages them: here they go straight in).
render::ViewerSummary writeViewer(const fs::path& run, const fs::path& folder) {
    fs::create_directories(folder);
    render::ViewerSummary summary;
    for (const render::ViewerFile& file : render::viewerFiles(run, {}, &summary))
        std::ofstream(folder / file.name, std::ios::binary) << file.contents;
    return summary;
}

json parseData(const std::string& text) {
    const std::string prefix = "window.RUBICON_VIEWER_DATA = ";
    const std::size_t at = text.find(prefix);
    EXPECT_NE(at, std::string::npos);
    EXPECT_EQ(text.substr(text.size() - 2), ";\n");
    return json::parse(text.substr(at + prefix.size(), text.size() - at - prefix.size() - 2));
}

// One body's keyframes from data.js, decoded as the page decodes them (tracks.js).
struct Decoded {
    std::vector<double> t;
    std::vector<Eigen::Vector3d> p;
    std::vector<Eigen::Quaterniond> q;

    explicit Decoded(const json& track) {
        long long time = 0, pos[3] = {0, 0, 0}, quat[4] = {0, 0, 0, 0};
        const auto& ts = track.at("t");
        const auto& ps = track.at("p");
        const auto& qs = track.at("q");
        for (std::size_t k = 0; k < ts.size(); ++k) {
            time += ts[k].get<long long>();
            for (int c = 0; c < 3; ++c) pos[c] += ps[3 * k + c].get<long long>();
            for (int c = 0; c < 4; ++c) quat[c] += qs[4 * k + c].get<long long>();
            t.push_back(static_cast<double>(time) / 1000.0);
            const auto d = [](long long v, double per) { return static_cast<double>(v) / per; };
            p.emplace_back(d(pos[0], 1e3), d(pos[1], 1e3), d(pos[2], 1e3));
            q.push_back(Eigen::Quaterniond(d(quat[3], 1e4), d(quat[0], 1e4), d(quat[1], 1e4), d(quat[2], 1e4)).normalized());
        }
    }
    std::pair<Eigen::Vector3d, Eigen::Quaterniond> at(double time) const {
        if (time <= t.front()) return {p.front(), q.front()};
        if (time >= t.back()) return {p.back(), q.back()};
        std::size_t k = 0;
        while (t[k + 1] <= time) ++k;
        const double f = (time - t[k]) / (t[k + 1] - t[k]);
        return {p[k] + f * (p[k + 1] - p[k]), q[k].slerp(f, q[k + 1])};
    }
};

// The latest pose of each body at each millisecond of the replay: what the keyframes must keep.
std::map<std::uint32_t, std::map<long long, scenes::BodyPose>> replayPoses(const fs::path& run, std::size_t* count = nullptr) {
    std::ifstream in(run / "replay.rbr", std::ios::binary);
    scenes::ReplayReader reader(in);
    std::map<std::uint32_t, std::map<long long, scenes::BodyPose>> poses;
    std::size_t n = 0;
    while (auto frame = reader.next())
        for (const auto& p : frame->poses) {
            poses[p.body][std::llround(frame->time * 1000.0)] = p;
            ++n;
        }
    if (count) *count = n;
    return poses;
}

// The largest distance and angle between the keyframes and the replay's poses, over every pose.
std::pair<double, double> largestError(const json& data, const fs::path& run) {
    double distance = 0.0, angle = 0.0;
    for (const auto& [body, poses] : replayPoses(run)) {
        const json& b = data.at("bodies").at(body);
        if (b.at("kind") == "rope") continue;
        const Decoded track(b.at("track"));
        for (const auto& [ms, pose] : poses) {
            const auto [p, q] = track.at(static_cast<double>(ms) / 1000.0);
            distance = std::max(distance, (p - pose.position).norm());
            angle = std::max(angle, q.angularDistance(pose.orientation.normalized()) * 180.0 / M_PI);
        }
    }
    return {distance, angle};
}

TEST(ViewerData, KeyframesStayWithinTheirTolerancesOfEveryStep) {
    render::ViewerSummary summary;
    const json data = parseData(render::viewerData(test::paperPanelRun(), {}, &summary));
    EXPECT_EQ(data.at("format"), "rubicon viewer 1");
    EXPECT_EQ(data.at("plan"), "paper-panel");
    const auto [distance, angle] = largestError(data, test::paperPanelRun());
    // 1 cm and 0.5 degrees, and the millimetre (and 1e-4) of the quantisation on top.
    EXPECT_LE(distance, 0.01 + 0.0009);
    EXPECT_LE(angle, 0.5 + 0.02);
    // ... with far fewer keys than the replay has poses.
    std::size_t poses = 0;
    replayPoses(test::paperPanelRun(), &poses);
    EXPECT_GT(summary.keys, 10u);
    EXPECT_LT(summary.keys * 3, poses) << summary.keys << " keys for " << poses << " poses";
    EXPECT_EQ(summary.bodies, data.at("bodies").size());
}

TEST(ViewerData, WithNoToleranceEveryPoseIsKeptToTheMillimetre) {
    render::ViewerOptions exact;
    exact.positionTolerance = 0.0;
    exact.angleTolerance = 0.0;
    const json data = parseData(render::viewerData(test::paperPanelRun(), exact));
    const auto [distance, angle] = largestError(data, test::paperPanelRun());
    EXPECT_LE(distance, 0.0009);
    EXPECT_LE(angle, 0.02);
}

TEST(ViewerData, ThePanelAppearsAtItsDeliveryAndIsPlacedByItsTask) {
    const json data = parseData(render::viewerData(test::paperPanelRun()));
    const json& tasks = data.at("tasks");
    ASSERT_EQ(tasks.size(), 2u);
    EXPECT_EQ(tasks[1].at("id"), "T-panel");
    const long long panel = tasks[1].at("body").get<long long>();
    ASSERT_GE(panel, 0);
    const json& body = data.at("bodies").at(panel);
    EXPECT_EQ(body.at("name"), "W-panel");
    EXPECT_EQ(body.at("kind"), "component");
    EXPECT_FALSE(body.at("shown").get<bool>());
    ASSERT_EQ(body.at("toggles").size(), 1u);  // appears, and stays
    const double appears = body.at("toggles")[0].get<double>() / 1000.0;
    EXPECT_LE(appears, tasks[1].at("start").get<double>() + 1e-3);
    // Placed: the last placement is the panel's, by T-panel, at its place.
    const json& placements = data.at("placements");
    ASSERT_EQ(placements.size(), 2u);
    EXPECT_EQ(placements[1][1], 1);
    EXPECT_EQ(placements[1][2], panel);
    const Decoded track(body.at("track"));
    EXPECT_LT((track.p.back() - Eigen::Vector3d(18, 8, 1.55)).norm(), 2e-3);
    // The robots' parts are always shown; every body has its pieces' meshes.
    for (const json& b : data.at("bodies")) {
        if (b.at("kind") == "robot_part") {
            EXPECT_TRUE(b.at("shown").get<bool>());
        }
        for (const json& piece : b.at("pieces")) EXPECT_LT(piece[0].get<std::size_t>(), data.at("meshes").size());
    }
}

// The page shows the floors rubicon found (scenes::componentFloors), not its own.
TEST(ViewerData, EachBodyCarriesTheRunsFloor) {
    const json data = parseData(render::viewerData(test::demoBuildingRun()));
    const std::vector<std::optional<int>> floors = scenes::componentFloors(scenes::RunFolder::open(test::demoBuildingRun()));
    const json& bodies = data.at("bodies");
    ASSERT_EQ(bodies.size(), floors.size());
    int highest = -1;
    for (std::size_t b = 0; b < floors.size(); ++b) {
        if (floors[b]) EXPECT_EQ(bodies[b].at("floor"), *floors[b]) << bodies[b].at("name");
        else EXPECT_TRUE(bodies[b].at("floor").is_null()) << bodies[b].at("name");
        highest = std::max(highest, floors[b].value_or(-1));
    }
    EXPECT_EQ(highest, 5);  // five stories: the ground floor and five slab layers
}

TEST(ViewerData, TheSameRunGivesTheSameBytes) {
    EXPECT_EQ(render::viewerData(test::paperPanelRun()), render::viewerData(test::paperPanelRun()));
    const fs::path a = test::temporaryFolder() / "a", b = test::temporaryFolder() / "b";
    writeViewer(test::paperPanelRun(), a);
    writeViewer(test::paperPanelRun(), b);
    for (const char* file : {"index.html", "viewer.js", "viewer.css", "data.js"}) {
        ASSERT_TRUE(fs::exists(a / file)) << file;
        EXPECT_EQ(readFile(a / file), readFile(b / file)) << file;
    }
    EXPECT_EQ(render::reportHtml(test::paperPanelRun()), render::reportHtml(test::paperPanelRun()));
}

TEST(Viewer, TheFolderHoldsAPageThatNeedsNothingFromOutside) {
    const fs::path folder = test::temporaryFolder() / "viewer";
    writeViewer(test::paperPanelRun(), folder);
    const std::string index = readFile(folder / "index.html");
    EXPECT_NE(index.find("<script src=\"data.js\"></script>"), std::string::npos);
    EXPECT_NE(index.find("<script src=\"viewer.js\"></script>"), std::string::npos);
    EXPECT_EQ(index.find("{{"), std::string::npos);  // every placeholder filled
    // Nothing is fetched: the only address is SVG's namespace.
    std::string rest = index;
    for (std::size_t at; (at = rest.find("http://www.w3.org/2000/svg")) != std::string::npos;) rest.erase(at, 26);
    EXPECT_EQ(rest.find("http"), std::string::npos);
    // The Gantt chart has a bar for each task, on the crane's row and the crew's.
    EXPECT_NE(index.find("data-task=\"0\""), std::string::npos);
    EXPECT_NE(index.find("data-task=\"1\""), std::string::npos);
    EXPECT_NE(index.find(">crane</text>"), std::string::npos);
    EXPECT_NE(index.find(">crew</text>"), std::string::npos);
    // three.js is in the bundle, with its licence.
    const std::string script = readFile(folder / "viewer.js");
    EXPECT_GT(script.size(), 300000u);
    EXPECT_NE(script.find("Three.js Authors"), std::string::npos);
    // It names its run.
    const std::string run = scenes::reportedRunId(readFile(test::paperPanelRun() / "report.json"));
    EXPECT_EQ(run.size(), 32u);
    EXPECT_NE(index.find("<meta name=\"rubicon-run\" content=\"" + run + "\">"), std::string::npos);
    EXPECT_EQ(parseData(readFile(folder / "data.js")).at("run_id"), run);
}

TEST(Viewer, ABadRunFolderIsLocatedAndWritesNothing) {
    const fs::path empty = test::temporaryFolder() / "empty";
    fs::create_directories(empty);
    try {
        render::viewerFiles(empty);
        FAIL() << "an empty folder made a viewer";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.diagnostics().formatAll()).find("rubicon-manifest.json"), std::string::npos) << e.diagnostics().formatAll();
    }
    EXPECT_TRUE(fs::is_empty(empty));

    // A run without a replay (simulate --no-replay).
    const fs::path noReplay = simulated("scenes/paper-panel/panel.plan.yaml", "no-replay", false);
    try {
        render::viewerFiles(noReplay);
        FAIL() << "a run without its replay made a viewer";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.diagnostics().formatAll()).find("--no-replay"), std::string::npos) << e.diagnostics().formatAll();
    }
    // ... which the report does not need.
    EXPECT_NO_THROW(render::reportHtml(noReplay));

    // Not a report; a report of `rubicon check`; a report cut short: each with the run's id, and
    // the manifest brought up to date, so that it is the report itself that is read.
    const fs::path bad = simulated("scenes/paper-panel/panel.plan.yaml", "bad", false);
    const std::string id = scenes::reportedRunId(readFile(bad / "report.json"));
    auto reportIs = [&](const std::string& text) {
        std::ofstream(bad / "report.json", std::ios::trunc) << text;
        test::resealRunFolder(bad);
    };
    reportIs("{\"format\": \"something else\", \"run_id\": \"" + id + "\"}");
    EXPECT_THROW(render::reportHtml(bad), InputError);
    reportIs("{\"format\": \"rubicon report 1\", \"run_id\": \"" + id + "\", \"mode\": \"check\"}");
    try {
        render::reportHtml(bad);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("rubicon check"), std::string::npos) << e.diagnostics().formatAll();
    }
    reportIs("{\"format\": \"rubicon report 1\", \"run_id\": \"" + id + "\",\n \"mode\": ");
    try {
        render::reportHtml(bad);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("report.json:2:"), std::string::npos) << e.diagnostics().formatAll();
    }
    // A report that names no run, or another: refused before it is read.
    reportIs("{\"format\": \"rubicon report 1\", \"run_id\": \"00000000000000000000000000000000\"}");
    try {
        render::reportHtml(bad);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("belongs to run '00000000000000000000000000000000'"), std::string::npos)
            << e.diagnostics().formatAll();
    }
}

TEST(ReportHtml, EveryTaskAndTheSummaryAreInIt) {
    const std::string html = render::reportHtml(test::paperPanelRun());
    EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
    for (const char* task : {"id=\"task-T-standing\"", "id=\"task-T-panel\"", "<h1>paper-panel</h1>", "Makespan", "Cost by agent",
                             "None: every task was feasible.", "@media print", "<svg", "class=\"gantt\"", "class=\"cost-curve\""})
        EXPECT_NE(html.find(task), std::string::npos) << task;
    EXPECT_EQ(html.find("<script"), std::string::npos);  // it reads without scripts
    EXPECT_EQ(html.find("<link"), std::string::npos);    // and fetches nothing
    // The costs of report.json, grouped.
    const json report = json::parse(readFile(test::paperPanelRun() / "report.json"));
    const long long total = std::llround(report.at("totals").at("cost").get<double>());
    const std::string grouped = std::to_string(total / 1000) + "," + fmt::format("{:03}", total % 1000);
    EXPECT_NE(html.find(grouped), std::string::npos) << grouped;

    EXPECT_TRUE(render::isReportHtml(html.substr(0, 4096)));
    EXPECT_FALSE(render::isReportHtml("<!doctype html><title>mine</title>"));
}

// With a trace: the viewer's data says which command moved each robot when, with the script's
// text, and the report lists the chains that fired in each task's phases and how often.
TEST(ViewerData, ATracedRunSaysWhichCommandMovedTheRobotWhen) {
    const fs::path run = simulated("scenes/paper-panel/panel.plan.yaml", "traced", true, true);
    const json data = parseData(render::viewerData(run));
    ASSERT_TRUE(data.contains("trace"));
    const json& trace = data.at("trace");
    ASSERT_EQ(trace.at("scripts").size(), 1u);
    EXPECT_EQ(trace["scripts"][0]["robot"], "crane");
    EXPECT_NE(trace["scripts"][0]["text"].get<std::string>().find("which {"), std::string::npos);
    const json& moves = trace.at("moves");
    ASSERT_GT(moves.size(), 20u);
    long long last = -1;
    std::size_t steps = 0;
    bool raiseAfterTheWall = false;
    for (const json& m : moves) {
        ASSERT_EQ(m.size(), 11u);
        EXPECT_GE(m[3].get<long long>(), last) << "moves by start time";
        last = m[3].get<long long>();
        EXPECT_GE(m[4].get<long long>(), m[3].get<long long>());
        steps += m[9].get<std::size_t>();
        if (m[5] == 16 && m[10].get<std::string>().find("would hit 'W-standing'") != std::string::npos) raiseAfterTheWall = true;
    }
    EXPECT_TRUE(raiseAfterTheWall) << "the raise at line 16 after the wall refused the slew";
    const json report = json::parse(readFile(run / "report.json"));
    std::size_t crewTurns = 0;
    std::istringstream lines(readFile(run / "trace.jsonl"));
    for (std::string line; std::getline(lines, line);)
        if (line.find("\"by\":\"crew\"") != std::string::npos && line.find("\"decision\":\"committed\"") != std::string::npos) ++crewTurns;
    EXPECT_GT(crewTurns, 0u);
    EXPECT_EQ(steps + crewTurns, report.at("totals").at("steps").get<std::size_t>()) << "every committed step but the crew's turns is in a move";
    // Without a trace there is none.
    EXPECT_FALSE(parseData(render::viewerData(test::paperPanelRun())).contains("trace"));

    const std::string html = render::reportHtml(run);
    EXPECT_NE(html.find("<section id=\"chains\">"), std::string::npos);
    EXPECT_NE(html.find("to pick-up: 10:1 ×6, 12:1 ×3, 14:1 ×62, 27:19 ×2 · transport: 14:1 ×130, 18:1 ×7, 24:19 ×10"), std::string::npos)
        << "T-panel's chains: the same as `rubicon explain` shows";
    EXPECT_EQ(render::reportHtml(test::paperPanelRun()).find("<section id=\"chains\">"), std::string::npos);
}

TEST(ReportHtml, RejectedTasksAreMarkedWithTheirReasons) {
    for (const char* plan : {"scenes/infeasible/predecessor-rejected.plan.yaml", "scenes/infeasible/out-of-reach.plan.yaml",
                             "scenes/infeasible/placement-occupied.plan.yaml"}) {
        SCOPED_TRACE(plan);
        const fs::path run = simulated(plan, fs::path(plan).stem().stem().string());
        const json report = json::parse(readFile(run / "report.json"));
        ASSERT_FALSE(report.at("rejections").empty());
        const std::string html = render::reportHtml(run);
        for (const json& task : report.at("tasks"))
            EXPECT_NE(html.find("id=\"task-" + task.at("id").get<std::string>() + "\""), std::string::npos) << task.at("id");
        for (const json& r : report.at("rejections")) {
            std::string reason = r.at("reason").get<std::string>();
            // As HTML writes it.
            std::string escaped;
            for (char c : reason)
                escaped += c == '\'' ? std::string("&#39;")
                    : c == '<'       ? std::string("&lt;")
                    : c == '>'       ? std::string("&gt;")
                    : c == '&'       ? std::string("&amp;")
                    : c == '"'       ? std::string("&quot;")
                                     : std::string(1, c);
            EXPECT_NE(html.find(escaped), std::string::npos) << reason;
            EXPECT_NE(html.find("<code>" + r.at("reason_code").get<std::string>() + "</code>"), std::string::npos);
        }
        EXPECT_NE(html.find("class=\"bar rejected\""), std::string::npos);  // marked in the chart
        EXPECT_EQ(html.find("None: every task was feasible."), std::string::npos);
        // The viewer's data carries the reasons too.
        const json data = parseData(render::viewerData(run));
        for (const json& t : data.at("tasks"))
            if (!t.at("feasible").get<bool>()) {
                EXPECT_FALSE(t.at("reason").get<std::string>().empty());
            }
    }
}

// Who moved each robot task: the report and the viewer say where the planner took steps, and how
// many, and that the script took every step where it did.
TEST(ReportHtml, SaysWhoMovedEachRobotTask) {
    const fs::path run = simulated("scenes/planner/gap-on-the-other-side.plan.yaml", "gap");
    const json report = json::parse(readFile(run / "report.json"));
    long long planned = 0, steps = 0;
    for (const json& p : report.at("tasks").at(0).at("phases")) planned += p.at("planned_steps").get<long long>();
    steps = report.at("tasks").at(0).at("steps").get<long long>();
    ASSERT_GT(planned, 0) << "the scene's script is stuck where the planner finds a way";
    const std::string said = fmt::format("script and planner: {} of {} steps found by search", planned, steps);
    EXPECT_NE(render::reportHtml(run).find(said), std::string::npos) << said;
    EXPECT_NE(render::reportHtml(run).find("Moved by search</div><div class=\"v\">1 task</div>"), std::string::npos);
    const json data = parseData(render::viewerData(run));
    EXPECT_EQ(data.at("tasks").at(0).at("movedBy").get<std::string>().rfind(said, 0), 0u);

    const std::string paper = render::reportHtml(test::paperPanelRun());
    EXPECT_NE(paper.find("<td>script</td>"), std::string::npos) << "the paper's script moves its panel alone";
    EXPECT_NE(paper.find("every step from the scripts"), std::string::npos);
}

TEST(ReportHtml, ListsEveryLiftWithItsSharesAndChartsThemAgainstRadius) {
    const std::string html = render::reportHtml(test::paperPanelRun());
    ASSERT_NE(html.find("<section id=\"lifts\">"), std::string::npos);
    EXPECT_NE(html.find("0 over the warning line (75%), 0 over the critical line (90%)"), std::string::npos);
    // The panel: 5.832 t, picked up at 18.0 m and set down at 19.7 m, both in the chart's flat
    // 16 t: 5832 / 16000 = 0.3645 at each end, and no farther out on the way (36.4%: 36.45 is a
    // hair under it as a double).
    EXPECT_NE(html.find("<td class=\"n\">5.83 t</td><td class=\"n\">18.0 m · 16.00 t · 36.4%</td>"), std::string::npos);
    EXPECT_NE(html.find("<td class=\"n\">19.7 m · 16.00 t · 36.4%</td><td class=\"n\"><strong>36.4%</strong></td>"), std::string::npos);
    // The chart: both threshold lines, the crane's load chart, a mark for each lift.
    EXPECT_NE(html.find("class=\"threshold warning\""), std::string::npos);
    EXPECT_NE(html.find("class=\"threshold critical\""), std::string::npos);
    EXPECT_NE(html.find("<polyline class=\"load-chart\""), std::string::npos);
    EXPECT_NE(html.find("<g class=\"lift\" data-task=\"T-standing\">"), std::string::npos);
    EXPECT_NE(html.find("<g class=\"lift\" data-task=\"T-panel\">"), std::string::npos);
}

TEST(ViewerData, EachLiftHasItsFlagAndThePlansLines) {
    const json data = parseData(render::viewerData(test::paperPanelRun(), {}));
    EXPECT_DOUBLE_EQ(data.at("lifts").at("warning").get<double>(), 0.75);
    EXPECT_DOUBLE_EQ(data.at("lifts").at("critical").get<double>(), 0.9);
    const json& lift = data.at("tasks").at(1).at("lift");
    EXPECT_EQ(lift.at("flag"), "none");
    EXPECT_DOUBLE_EQ(lift.at("path_worst_capacity_kg").get<double>(), 16000.0);
    EXPECT_DOUBLE_EQ(lift.at("chart_share").get<double>(), 0.3645);
}

// A lift with rigging (docs/robot-files.md, "Loads and load charts"): the HTML table's load and the
// viewer's are the panel and its rigging together, the rigging said; the shares are of both.
TEST(ReportHtml, ALiftsLoadCountsItsRigging) {
    std::ifstream in(test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at; (at = text.find("../../")) != std::string::npos;) text.replace(at, 6, test::sourceRoot().string() + "/");
    const std::string panelTask = "disconnect: 4 min, after: [T-standing]}";
    ASSERT_NE(text.find(panelTask), std::string::npos);
    text.replace(text.find(panelTask), panelTask.size(), "disconnect: 4 min, after: [T-standing], rigging: 500 kg}");
    const fs::path run = test::writeRunFolder(scenes::loadTaskPlan(test::writeFile("rigged.plan.yaml", text)), test::temporaryFolder() / "rigged");
    // 5.832 t and 0.5 t at 18.0 m, in the chart's flat 16 t: 6332 / 16000 = 39.6 %.
    const std::string html = render::reportHtml(run);
    EXPECT_NE(html.find("<td class=\"n\">6.33 t <small>(0.50 t rigging)</small></td><td class=\"n\">18.0 m · 16.00 t · 39.6%</td>"),
              std::string::npos);
    const json data = parseData(render::viewerData(run));
    const json& lift = data.at("tasks").at(1).at("lift");
    EXPECT_DOUBLE_EQ(lift.at("mass_kg").get<double>(), 5832.0);
    EXPECT_DOUBLE_EQ(lift.at("rigging_mass_kg").get<double>(), 500.0);
    EXPECT_DOUBLE_EQ(lift.at("load_kg").get<double>(), 6332.0);
}

TEST(ReportHtml, APlanWithACalendarShowsItsDatesInTheReportAndTheViewer) {
    const fs::path run = simulated("scenes/calendar/panel-shift.plan.yaml", "panel-shift");
    EXPECT_NE(render::reportHtml(run).find("Fri 2027-04-30 16:50 CEST to Tue 2027-05-04 13:15 CEST · overtime 0:10:12"), std::string::npos);
    const json data = parseData(render::viewerData(run));
    EXPECT_EQ(data.at("calendar").at("time_zone"), "Europe/Paris");
    EXPECT_EQ(data.at("calendar").at("start_utc_s"), 1809096600);  // 2027-04-30T14:50:00Z, 16:50 in Paris
    // A run without a calendar shows none.
    EXPECT_FALSE(parseData(render::viewerData(test::paperPanelRun())).contains("calendar"));
    EXPECT_EQ(render::reportHtml(test::paperPanelRun()).find("Working days"), std::string::npos);
}

}  // namespace
}  // namespace rubicon
