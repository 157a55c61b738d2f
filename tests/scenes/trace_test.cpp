// The behaviour trace (docs/trace-format.md): every event kind with its exact keys, on the plans
// that make each happen, and a traced run giving the same results as one not traced.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/scenes/trace.hpp"
#include "test_support.hpp"

namespace rubicon {
namespace {

using json = nlohmann::ordered_json;  // keys in the order the trace wrote them

struct Traced {
    scenes::SimulationResult result;
    std::string text;
    std::vector<json> lines;
    // The lines of one event kind.
    std::vector<json> of(const std::string& event) const {
        std::vector<json> found;
        for (const json& l : lines)
            if (l.value("event", "") == event) found.push_back(l);
        return found;
    }
};

Traced traced(const scenes::TaskPlan& plan, scenes::SimulationOptions options = {}) {
    std::ostringstream out(std::ios::binary);
    Traced t;
    {
        scenes::TraceWriter writer(out, plan);
        options.trace = &writer;
        t.result = scenes::simulate(plan, options);
        writer.finish(io::Digest{});
    }
    t.text = out.str();
    std::istringstream in(t.text);
    for (std::string line; std::getline(in, line);) {
        t.lines.push_back(json::parse(line));  // throws if a line is not JSON
    }
    return t;
}

scenes::TaskPlan shipped(const std::string& relative) { return scenes::loadTaskPlan(test::sourceRoot() / relative); }

std::vector<std::string> keys(const json& line) {
    std::vector<std::string> k;
    for (auto it = line.begin(); it != line.end(); ++it) k.push_back(it.key());
    return k;
}

using Keys = std::vector<std::string>;

// The first line of `event` for which `pick` holds, which must exist.
json first(
    const Traced& t, const std::string& event, const std::function<bool(const json&)>& pick = [](const json&) { return true; }) {
    for (const json& l : t.of(event))
        if (pick(l)) return l;
    ADD_FAILURE() << "no " << event << " line of that kind";
    return json::object();
}

TEST(Trace, ThePaperPanelsTraceHasEveryLineOfAPickAndPlaceWithItsKeys) {
    const scenes::TaskPlan plan = shipped("scenes/paper-panel/panel.plan.yaml");
    const Traced t = traced(plan);
    ASSERT_GT(t.lines.size(), 500u);
    EXPECT_EQ(t.lines.front(), json::parse(R"({"format":"rubicon trace 1","plan":"paper-panel"})"));
    EXPECT_EQ(keys(t.lines.back()), (Keys{"event", "run_id"}));
    EXPECT_EQ(t.lines.back()["event"], "end");

    const json robot = first(t, "robot");
    EXPECT_EQ(keys(robot), (Keys{"event", "robot", "behaviour", "parameters", "configuration", "script"}));
    EXPECT_NE(robot["script"].get<std::string>().find("chain { move_to (θ, goal(θ)),"), std::string::npos) << "the script's text, as it was read";
    EXPECT_EQ(robot["parameters"], json::parse(R"([{"name":"tool.theta","unit":"rad"},{"name":"tool.x","unit":"m"},{"name":"tool.z","unit":"m"}])"));
    EXPECT_NEAR(robot["configuration"][0].get<double>(), 120.0 * M_PI / 180.0, 1e-8);  // initial: {theta: 120, x: 14, z: 12}

    EXPECT_EQ(keys(first(t, "task_started")), (Keys{"event", "task", "time", "robot", "component", "crew"}));
    EXPECT_EQ(first(t, "task_started")["component"], "W-standing");
    EXPECT_EQ(keys(first(t, "phase_started")), (Keys{"event", "task", "phase", "time", "configuration"}));

    const json command = first(t, "command");
    EXPECT_EQ(keys(command), (Keys{"event", "id", "behaviour", "line", "column", "text", "kind", "parameter", "chain"}));
    EXPECT_EQ(command["text"], "move_to (θ, goal(θ))");
    EXPECT_EQ(command["line"], 14);
    EXPECT_TRUE(command["chain"].get<std::string>().ends_with("behaviours/tower-crane.paper.motion:14:1")) << command["chain"];

    const json committed = first(t, "step", [](const json& l) { return l["decision"] == "committed" && l["by"] == "script"; });
    EXPECT_EQ(
        keys(committed),
        (Keys{"event", "task", "phase", "time", "by", "command", "parameter", "direction", "magnitude", "decision", "duration", "configuration"}));
    EXPECT_EQ(committed["parameter"], "tool.theta");
    EXPECT_NEAR(committed["magnitude"].get<double>(), M_PI / 180.0, 1e-9);  // the crane's slew step, 1 degree

    // The standing wall refuses the panel's slew: what it would hit, where in the step, and why.
    const json refused = first(t, "step", [](const json& l) { return l["decision"] == "refused" && l["hit"] == "W-standing"; });
    EXPECT_EQ(keys(refused),
              (Keys{"event", "task", "phase", "time", "by", "command", "parameter", "direction", "magnitude", "decision", "outcome", "body", "hit",
                    "hit_kind", "fraction", "why"}));
    EXPECT_EQ(refused["task"], "T-panel");
    EXPECT_EQ(refused["phase"], "transport");
    EXPECT_EQ(refused["outcome"], "contact");
    EXPECT_EQ(refused["hit_kind"], "component");
    EXPECT_EQ(refused["body"], "load 'W-panel'");
    EXPECT_GT(refused["fraction"].get<double>(), 0.0);
    EXPECT_LT(refused["fraction"].get<double>(), 1.0);
    EXPECT_NE(refused["why"].get<std::string>().find("would hit 'W-standing'"), std::string::npos) << refused["why"];

    // ... so the chain raises the hook, and falls back to the slew.
    const json fellBack = first(t, "fell_back");
    EXPECT_EQ(keys(fellBack), (Keys{"event", "task", "phase", "time", "chain", "command"}));
    const json turn = first(t, "step", [](const json& l) { return l["by"] == "crew"; });
    EXPECT_EQ(keys(turn), (Keys{"event", "task", "phase", "time", "by", "turn", "decision", "duration", "configuration"}));
    EXPECT_EQ(turn["phase"], "transport");
    const json chose = first(t, "chose");
    EXPECT_EQ(keys(chose), (Keys{"event", "task", "phase", "time", "which", "module", "module_at"}));
    EXPECT_TRUE(chose["which"].get<std::string>().ends_with("behaviours/tower-crane.paper.motion:21:1")) << chose["which"];
    EXPECT_EQ(keys(first(t, "script_ended")), (Keys{"event", "task", "phase", "time", "success", "cause"}));
    EXPECT_EQ(keys(first(t, "phase_ended")),
              (Keys{"event", "task", "phase", "time", "success", "moved_by", "committed", "refused", "planned", "waited"}));
    const json crew = first(t, "crew");
    EXPECT_EQ(keys(crew), (Keys{"event", "task", "activity", "time", "end"}));
    EXPECT_EQ(crew["activity"], "connect");  // at the truck, before the transport
    const json ended = first(t, "task_ended");
    EXPECT_EQ(keys(ended), (Keys{"event", "task", "time", "feasible", "reason_code", "reason"}));
    EXPECT_TRUE(ended["feasible"].get<bool>());
    EXPECT_TRUE(ended["reason_code"].is_null());

    // Every step the report counts is in the trace, once, with its decision.
    std::size_t committedSteps = 0, refusedSteps = 0, reported = 0, reportedRefused = 0;
    for (const json& l : t.of("step")) (l["decision"] == "committed" ? committedSteps : refusedSteps) += 1;
    for (const auto& task : t.result.tasks)
        for (const auto& phase : task.phases) {
            reported += phase.run.committed;
            reportedRefused += phase.run.refused;
        }
    EXPECT_EQ(t.of("step").size(), committedSteps + refusedSteps) << "nothing waits in a plan of one robot";
    std::size_t crewTurns = 0;
    for (const json& l : t.of("step")) crewTurns += l["by"] == "crew" ? 1 : 0;
    EXPECT_EQ(committedSteps - crewTurns, reported);
    EXPECT_EQ(refusedSteps, reportedRefused);
}

TEST(Trace, ATracedRunGivesTheSameResultsAsOneNotTraced) {
    for (const char* path : {"scenes/paper-panel/panel.plan.yaml", "tests/data/plans/two-tow-motors.plan.yaml",
                             "tests/data/plans/two-cranes-head-on.plan.yaml", "scenes/infeasible/predecessor-rejected.plan.yaml"}) {
        SCOPED_TRACE(path);
        const scenes::TaskPlan plan = shipped(path);
        const scenes::SimulationResult plain = scenes::simulate(plan);
        const Traced t = traced(plan);
        EXPECT_EQ(scenes::reportJson(plan, plain), scenes::reportJson(plan, t.result));
        EXPECT_EQ(scenes::timelineCsv(plain), scenes::timelineCsv(t.result));
        std::ostringstream a(std::ios::binary), b(std::ios::binary);
        scenes::writeReplay(a, plan, plain);
        scenes::writeReplay(b, plan, t.result);
        EXPECT_EQ(a.str(), b.str());
        // ... and tracing again gives the same trace.
        EXPECT_EQ(traced(plan).text, t.text);
    }
}

TEST(Trace, AWaitForAnotherRobotIsAStepWaitingAndAWaitEnded) {
    const Traced t = traced(shipped("tests/data/plans/two-tow-motors.plan.yaml"));
    const json waiting = first(t, "step", [](const json& l) { return l["decision"] == "waiting"; });
    EXPECT_EQ(keys(waiting),
              (Keys{"event", "task", "phase", "time", "by", "command", "parameter", "direction", "magnitude", "decision", "for", "outcome", "body",
                    "hit", "hit_kind", "fraction", "why"}));
    EXPECT_EQ(waiting["task"], "T-1");
    EXPECT_EQ(waiting["for"], "tow-2");
    EXPECT_EQ(waiting["hit_kind"], "robot");
    const json ended = first(t, "wait_ended");
    EXPECT_EQ(keys(ended), (Keys{"event", "task", "phase", "time", "for", "started", "gave_up", "why"}));
    EXPECT_EQ(ended["for"], "tow-2");
    EXPECT_FALSE(ended["gave_up"].get<bool>());
    EXPECT_GT(ended["time"].get<double>(), ended["started"].get<double>());
    // The report's waits are the trace's.
    double reported = 0.0, inTrace = 0.0;
    for (const auto& task : t.result.tasks)
        for (const auto& phase : task.phases)
            for (const auto& w : phase.run.waits) reported += w.end - w.start;
    for (const json& w : t.of("wait_ended")) inTrace += w["time"].get<double>() - w["started"].get<double>();
    EXPECT_DOUBLE_EQ(reported, inTrace);
}

TEST(Trace, GivingWayIsAYieldOfStepsBack) {
    const Traced t = traced(shipped("tests/data/plans/two-cranes-head-on.plan.yaml"));
    const json started = first(t, "yield_started");
    EXPECT_EQ(keys(started), (Keys{"event", "task", "phase", "time", "to"}));
    const json ended = first(t, "yield_ended");
    EXPECT_EQ(keys(ended), (Keys{"event", "task", "phase", "time", "to", "steps_back", "why"}));
    EXPECT_EQ(started["to"], ended["to"]);
    const json back = first(t, "step", [](const json& l) { return l["by"] == "giving_way" && l["decision"] == "committed"; });
    EXPECT_EQ(keys(back),
              (Keys{"event", "task", "phase", "time", "by", "parameter", "direction", "magnitude", "decision", "duration", "configuration"}));
    std::size_t backSteps = 0, yielded = 0;
    for (const json& l : t.of("step")) backSteps += l["by"] == "giving_way" && l["decision"] == "committed" ? 1 : 0;
    for (const json& y : t.of("yield_ended")) yielded += y["steps_back"].get<std::size_t>();
    EXPECT_EQ(backSteps, yielded);
}

TEST(Trace, ThePlannersSearchesAndStepsAreMarkedAsSuch) {
    const Traced t = traced(shipped("scenes/planner/other-way-round.plan.yaml"));
    const json search = first(t, "search");
    EXPECT_EQ(keys(search), (Keys{"event", "task", "phase", "time", "for_command", "solved", "checks", "states", "steps", "summary"}));
    EXPECT_TRUE(search["solved"].get<bool>());
    EXPECT_FALSE(search["for_command"].get<bool>());
    const json failed = first(t, "script_ended", [](const json& l) { return !l["success"].get<bool>(); });
    EXPECT_EQ(keys(failed), (Keys{"event", "task", "phase", "time", "success", "cause", "reason", "stopped_by"}));
    EXPECT_EQ(failed["cause"], "blocked");
    // The paper's slew chain: the slew would hit the wall, the raise is at its limit.
    ASSERT_EQ(failed["stopped_by"].size(), 2u) << failed["stopped_by"];
    const json slew = failed["stopped_by"][0], raise = failed["stopped_by"][1];
    EXPECT_EQ(keys(slew), (Keys{"what", "at", "command", "parameter", "hit"}));
    EXPECT_EQ(slew["what"], "obstacle");
    EXPECT_EQ(slew["hit"], "wall");
    EXPECT_EQ(slew["parameter"], "tool.theta");
    EXPECT_TRUE(slew["at"].get<std::string>().ends_with("tower-crane.paper.motion:14:9")) << slew["at"];
    EXPECT_EQ(keys(raise), (Keys{"what", "at", "command", "parameter"}));
    EXPECT_EQ(raise["what"], "limit");
    EXPECT_EQ(raise["command"], "move_dir (z, dir(z, max(z)))");
    std::size_t planned = 0;
    for (const json& l : t.of("step"))
        if (l["by"] == "planner" && l["decision"] == "committed") {
            EXPECT_FALSE(l.contains("command")) << "the planner's way after the script is no command's";
            ++planned;
        }
    EXPECT_EQ(planned, search["steps"].get<std::size_t>()) << "every step of the way it found was committed";
}

TEST(Trace, ARejectedTaskEndsWithItsReasonCodeAndAFailedPhase) {
    const Traced t = traced(shipped("scenes/infeasible/predecessor-rejected.plan.yaml"));
    std::map<std::string, std::string> codes;
    for (const json& l : t.of("task_ended"))
        if (!l["feasible"].get<bool>()) codes[l["task"]] = l["reason_code"];
    EXPECT_EQ(codes["T-east"], "out_of_reach");
    EXPECT_EQ(codes["T-span"], "predecessor_rejected");
    // A task rejected on the way: its failed phase says why, as the report does.
    const Traced stuck = traced(shipped("scenes/infeasible/no-collision-free-motion.plan.yaml"));
    const json phase = first(stuck, "phase_ended", [](const json& l) { return !l["success"].get<bool>(); });
    EXPECT_EQ(keys(phase),
              (Keys{"event", "task", "phase", "time", "success", "moved_by", "committed", "refused", "planned", "waited", "cause", "reason"}));
    EXPECT_EQ(phase["cause"], "blocked");
    EXPECT_EQ(first(stuck, "task_ended")["reason_code"], "no_collision_free_motion");
}

// A behaviour whose `each` has a first member that cannot finish (lowering the hook until it
// meets the ground): the each replaces it by the second.
TEST(Trace, AnEachReplacingItsMemberIsTraced) {
    const std::filesystem::path dir = test::temporaryFolder();
    const std::filesystem::path script = dir / "tower-crane.each.motion";
    {
        std::ifstream paper(test::sourceRoot() / "behaviours/tower-crane.paper.motion");
        std::stringstream text;
        text << paper.rdbuf();
        std::string body = text.str();
        const std::string first = "chain { move_to (z, max(z, 30 + goal(z))) };";
        const auto at = body.find(first);
        ASSERT_NE(at, std::string::npos);
        body.replace(at, first.size(), "each { chain { move_dir (z, dir(z, min(z))) }, chain { move_to (z, max(z, 30 + goal(z))) } };");
        std::ofstream(script) << body;
    }
    std::ifstream in(test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
    std::string plan((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string root = test::sourceRoot().string();
    for (std::size_t at; (at = plan.find("../../")) != std::string::npos;) plan.replace(at, 6, root + "/");
    const std::string paperScript = root + "/behaviours/tower-crane.paper.motion";
    plan.replace(plan.find(paperScript), paperScript.size(), script.string());
    std::ofstream(dir / "each.plan.yaml") << plan;
    const Traced t = traced(scenes::loadTaskPlan(dir / "each.plan.yaml"));
    const json replaced = first(t, "replaced");
    EXPECT_EQ(keys(replaced), (Keys{"event", "task", "phase", "time", "each", "member"}));
    EXPECT_EQ(replaced["member"], 2);
    EXPECT_EQ(replaced["each"].get<std::string>().rfind(script.string() + ":", 0), 0u) << replaced["each"];
}

}  // namespace
}  // namespace rubicon
