// report.json, timeline.csv, the summary and the replay of a simulation.
#include "rubicon/scenes/report.hpp"

#include <fmt/format.h>

#include <functional>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "calendar_report.hpp"
#include "lifts.hpp"
#include "plan_world.hpp"
#include "report_numbers.hpp"
#include "rubicon/engine/units.hpp"

namespace rubicon::scenes {

namespace {

using nlohmann::ordered_json;

using detail::rounded;
double seconds(double s) { return rounded(s, 1e3); }
double metres(double m) { return rounded(m, 1e3); }
double money(double c) { return rounded(c, 1e2); }

ordered_json timeOrNull(double t) { return std::isfinite(t) ? ordered_json(seconds(t)) : ordered_json(nullptr); }

std::string hours(double s) { return fmt::format("{:.2f} h", s / 3600.0); }

// 12345678.9 -> "12,345,679"
std::string grouped(double amount) {
    if (!std::isfinite(amount) || std::abs(amount) >= 9e18) return fmt::format("{:.6g}", amount);
    const long long whole = std::llround(amount);
    std::string digits = std::to_string(whole < 0 ? -whole : whole), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return (whole < 0 ? "-" : "") + out;  // never "-0": whole is 0 then
}

}  // namespace

std::string csvField(const std::string& text) {
    // A spreadsheet takes a cell that starts with one of these for a formula (CSV injection).
    std::string s = text;
    if (!s.empty() && std::string_view("=+-@\t\r").find(s.front()) != std::string_view::npos) s.insert(s.begin(), '\'');
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string quoted = "\"";
    for (char c : s) quoted += (c == '"') ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

namespace {

// What stopped a failed script, command by command: each command of a failed chain (an each's
// members' chains flattened), or the run's own reason (livelock, budget), with where it is.
ordered_json stoppedBy(const behaviours::Reason& why) {
    ordered_json all = ordered_json::array();
    std::function<void(const behaviours::Reason&)> add = [&](const behaviours::Reason& r) {
        if (!r.parts.empty()) {
            for (const behaviours::Reason& part : r.parts) add(part);
            return;
        }
        ordered_json entry{{"what", std::string(behaviours::name(r.what))},
                           {"at", r.where.known() ? fmt::format("{}:{}:{}", r.where.path(), r.where.line, r.where.column) : std::string()}};
        if (!r.command.empty()) entry["command"] = r.command;
        if (!r.parameter.empty()) entry["parameter"] = r.parameter;
        if (!r.blocker.empty()) entry["hit"] = r.blocker;
        all.push_back(std::move(entry));
    };
    add(why);
    return all;
}

}  // namespace

std::string stoppedByJson(const behaviours::Reason& why) { return stoppedBy(why).dump(); }

// A task's predecessors with their lags, for `rubicon export` (docs/schedules.md, "Export").
static ordered_json afterJson(const TaskPlan& plan, const TaskSpec& spec) {
    ordered_json after = ordered_json::array();
    for (std::size_t k = 0; k < spec.predecessors.size(); ++k) {
        after.push_back({{"task", plan.tasks[spec.predecessors[k]].id}, {"lag_s", seconds(spec.lagAfter(k))}});
        // Only where it is so: reports of plans without elapsed lags keep their bytes.
        if (spec.lagIsElapsed(k)) after.back()["elapsed"] = true;
    }
    return after;
}

std::string reportJson(const TaskPlan& plan, const SimulationResult& result, const std::string& runId) {
    ordered_json report;
    report["format"] = "rubicon report 1";
    if (!runId.empty()) report["run_id"] = runId;
    report["plan"] = result.plan;
    report["mode"] = result.motionSimulated ? "simulate" : "check";
    report["currency"] = result.currency;
    ordered_json tasks = ordered_json::array();
    std::size_t steps = 0;
    double distance = 0.0, waited = 0.0;
    for (const TaskOutcome& t : result.tasks) {
        const TaskSpec& spec = plan.tasks[t.task];
        ordered_json task;
        task["id"] = t.id;
        task["kind"] = spec.kind == TaskSpec::Kind::robot ? "robot" : "crew";
        task["component"] = t.component.empty() ? ordered_json(nullptr) : ordered_json(t.component);
        task["agent"] = t.agents.empty() ? ordered_json(nullptr) : ordered_json(t.agents.front());
        task["crew"] = spec.crew ? ordered_json(plan.crews[*spec.crew].id) : ordered_json(nullptr);
        task["after"] = afterJson(plan, spec);
        task["start_s"] = timeOrNull(t.start);
        task["end_s"] = timeOrNull(t.end);
        task["duration_s"] = timeOrNull(t.end - t.start);
        detail::addTaskDates(result, t, task);
        task["steps"] = t.steps;
        task["distance_m"] = metres(t.distance);
        task["waited_s"] = seconds(t.waited);
        ordered_json zones = ordered_json::array();
        for (const KeepOutEncounter& e : t.keepOut)
            zones.push_back({{"zone", e.zone}, {"waited_s", seconds(e.waited)}, {"refused_steps", e.refusedSteps}});
        task["keep_out"] = std::move(zones);
        task["cost"] = money(t.cost);
        task["feasible"] = t.feasible;
        task["reason_code"] = t.feasible ? ordered_json(nullptr) : ordered_json(std::string(code(t.rejection)));
        task["reason"] = t.feasible ? ordered_json(nullptr) : ordered_json(t.reason);
        if (!t.feasible)
            for (const behaviours::PhaseRun& p : t.phases)
                if (!p.run.success && !p.run.reason.empty() && p.run.cause != behaviours::Cause::none) task["stopped_by"] = stoppedBy(p.run.why);
        if (result.motionSimulated && spec.kind == TaskSpec::Kind::robot && t.feasible) {
            task["placement_error_mm"] = rounded(1000.0 * t.positionError, 1e3);
            task["placement_error_deg"] = rounded(t.angleError / units::degree, 1e4);
        }
        task["lift"] = detail::liftJson(plan, spec, t, result.motionSimulated);
        ordered_json phases = ordered_json::array();
        for (const behaviours::PhaseRun& p : t.phases) {
            ordered_json phase{{"phase", std::string(behaviours::name(p.phase))},
                               {"start_s", seconds(p.start)},
                               {"end_s", seconds(p.end)},
                               {"committed_steps", p.run.committed},
                               {"refused_steps", p.run.refused},
                               {"waited_s", seconds(p.run.waited)}};
            // Who moved it: the script, the planner behind it, or both (docs/cli.md).
            const std::string moved = p.run.movedBy();
            phase["moved_by"] = moved.empty() ? ordered_json(nullptr) : ordered_json(moved);
            phase["planned_steps"] = p.run.planned;
            // Each wait: whom for, why, and whether the limit ran out (docs/cli.md, "waits").
            ordered_json waits = ordered_json::array();
            for (const behaviours::Wait& w : p.run.waits)
                waits.push_back(
                    {{"for", w.forWhom}, {"start_s", seconds(w.start)}, {"end_s", seconds(w.end)}, {"why", w.why}, {"gave_up", w.gaveUp}});
            phase["waits"] = std::move(waits);
            ordered_json yields = ordered_json::array();
            for (const behaviours::Yield& y : p.run.yields)
                yields.push_back({{"to", y.toWhom},
                                  {"start_s", seconds(y.start)},
                                  {"end_s", seconds(y.end)},
                                  {"steps_back", y.stepsBack},
                                  {"why_it_ended", y.why}});
            phase["yields"] = std::move(yields);
            if (!p.run.searches.empty()) {
                ordered_json searches = ordered_json::array();
                for (const behaviours::PlannerAttempt& a : p.run.searches)
                    searches.push_back({{"for", a.forCommand ? "search command" : "script failed"},
                                        {"solved", a.solved},
                                        {"checks", a.checks},
                                        {"states", a.states},
                                        {"steps", a.steps},
                                        {"summary", a.summary}});
                phase["searches"] = std::move(searches);
            }
            phases.push_back(std::move(phase));
        }
        task["phases"] = std::move(phases);
        tasks.push_back(std::move(task));
        steps += t.steps;
        distance += t.distance;
        waited += t.waited;
    }
    report["tasks"] = std::move(tasks);

    ordered_json totals;
    totals["tasks"] = result.tasks.size();
    totals["feasible"] = result.tasks.size() - result.rejected;
    totals["rejected"] = result.rejected;
    totals["makespan_s"] = seconds(result.makespan);
    totals["makespan_h"] = rounded(result.makespan / 3600.0, 1e4);
    totals["cost"] = money(result.totalCost);
    ordered_json byAgent = ordered_json::object();
    for (const RobotAgent& r : plan.robots) byAgent[r.id] = money(result.costByAgent.count(r.id) ? result.costByAgent.at(r.id) : 0.0);
    for (const CrewAgent& c : plan.crews) byAgent[c.id] = money(result.costByAgent.count(c.id) ? result.costByAgent.at(c.id) : 0.0);
    totals["cost_by_agent"] = std::move(byAgent);
    totals["steps"] = steps;
    totals["distance_m"] = metres(distance);
    totals["waited_s"] = seconds(waited);
    report["totals"] = std::move(totals);
    detail::addRunDates(result, report);

    ordered_json rejections = ordered_json::array();
    for (const TaskOutcome& t : result.tasks)
        if (!t.feasible) rejections.push_back({{"task", t.id}, {"reason_code", std::string(code(t.rejection))}, {"reason", t.reason}});
    report["rejections"] = std::move(rejections);
    report["lifts"] = detail::liftsJson(plan, result);
    if (result.motionSimulated)
        report["collision"] = {{"steps_checked", result.collision.stepsChecked},
                               {"steps_valid", result.collision.stepsValid},
                               {"sweeps", result.collision.sweeps},
                               {"contact_tests", result.collision.contactTests}};
    return report.dump(2) + "\n";
}

std::string timelineCsv(const SimulationResult& result) {
    std::string csv = "task,agent,activity,start_s,end_s,duration_s,detail" + detail::timelineDateColumns(result) + "\n";
    for (const TimelineRow& row : result.timeline)
        csv += fmt::format("{},{},{},{:.3f},{:.3f},{:.3f},{}{}\n", csvField(row.task), csvField(row.agent), csvField(row.activity), row.start,
                           row.end, row.end - row.start, csvField(row.detail), detail::timelineDates(result, row));
    return csv;
}

std::string summaryText(const TaskPlan& plan, const SimulationResult& result) {
    std::size_t robotTasks = 0;
    for (const TaskSpec& t : plan.tasks) robotTasks += t.kind == TaskSpec::Kind::robot ? 1 : 0;
    // Text from the plan is shown escaped: a name may hold anything (docs/cli.md, "Text").
    const std::string currency = printable(result.currency);
    std::string out = fmt::format("plan: {} ({} robot task{}, {} crew task{})\n", printable(result.plan), robotTasks, robotTasks == 1 ? "" : "s",
                                  plan.tasks.size() - robotTasks, plan.tasks.size() - robotTasks == 1 ? "" : "s");
    if (result.motionSimulated) {
        out += fmt::format("makespan: {} ({:.0f} s)\n", hours(result.makespan), result.makespan);
        out += detail::summaryDates(result);
        out += fmt::format("cost: {} {}\n", grouped(result.totalCost), currency);
        for (const RobotAgent& r : plan.robots)
            out += fmt::format("  {}: {} {}\n", r.id, grouped(result.costByAgent.count(r.id) ? result.costByAgent.at(r.id) : 0.0), currency);
        for (const CrewAgent& c : plan.crews)
            out += fmt::format("  {}: {} {}\n", c.id, grouped(result.costByAgent.count(c.id) ? result.costByAgent.at(c.id) : 0.0), currency);
        double waited = 0.0;
        std::size_t metZones = 0;
        for (const TaskOutcome& t : result.tasks) {
            waited += t.waited;
            metZones += t.keepOut.empty() ? 0 : 1;
        }
        out += fmt::format("waiting: {:.0f} s in all; {} task{} met a keep-out zone\n", waited, metZones, metZones == 1 ? "" : "s");
        // Where the planner moved the robot: the script alone did not find the way.
        std::size_t plannedPhases = 0, plannedTasks = 0, plannedSteps = 0, searches = 0, found = 0;
        for (const TaskOutcome& t : result.tasks) {
            std::size_t here = 0;
            for (const behaviours::PhaseRun& p : t.phases) {
                if (p.run.planned > 0) {
                    ++here;
                    plannedSteps += p.run.planned;
                }
                searches += p.run.searches.size();
                for (const behaviours::PlannerAttempt& a : p.run.searches) found += a.solved ? 1 : 0;
            }
            plannedPhases += here;
            plannedTasks += here > 0 ? 1 : 0;
        }
        const bool anyPlanner = std::any_of(plan.robots.begin(), plan.robots.end(), [](const RobotAgent& r) { return r.planner.enabled(); });
        if (!anyPlanner) out += "planner: none (every robot's script runs alone)\n";
        else if (searches == 0) out += "planner: not needed (the scripts moved every phase)\n";
        else if (plannedPhases == 0)
            out += fmt::format("planner: {} search{}, {} of which found a way; it moved no phase\n", searches, searches == 1 ? "" : "es", found);
        else
            out += fmt::format("planner: {} phase{} of {} task{} moved in part by the planner ({} steps); {} search{}, {} of which found a way\n",
                               plannedPhases, plannedPhases == 1 ? "" : "s", plannedTasks, plannedTasks == 1 ? "" : "s",
                               grouped(static_cast<double>(plannedSteps)), searches, searches == 1 ? "" : "es", found);
    } else {
        out += "feasibility only: no motion was simulated (rubicon simulate finds collision-free motion)\n";
    }
    out += detail::liftSummary(plan, result);
    out += fmt::format("rejected: {} of {} task{}\n", result.rejected, result.tasks.size(), result.tasks.size() == 1 ? "" : "s");
    for (const TaskOutcome& t : result.tasks)
        if (!t.feasible) out += fmt::format("  {}: {}: {}\n", t.id, code(t.rejection), printable(t.reason));
    return out;
}

std::string replayMeta(const TaskPlan& plan) {
    nlohmann::json meta;
    meta["currency"] = plan.currency;
    nlohmann::json tasks = nlohmann::json::array();
    for (const TaskSpec& t : plan.tasks) {
        std::vector<std::string> agents;
        if (t.kind == TaskSpec::Kind::robot) agents.push_back(plan.robots[t.robot].id);
        if (t.crew) agents.push_back(plan.crews[*t.crew].id);
        nlohmann::json task{{"id", t.id}, {"agents", agents}};
        if (t.kind == TaskSpec::Kind::robot) task["component"] = plan.components[t.component].id;
        tasks.push_back(std::move(task));
    }
    meta["tasks"] = std::move(tasks);
    return meta.dump();
}

void writeReplay(std::ostream& out, const TaskPlan& plan, const SimulationResult& result) {
    ReplayFileSink sink(out, plan);
    sink.header(result.replayHeader);
    for (const ReplayFrame& frame : result.replay) sink.frame(frame);
    sink.finish();
}

ReplayFileSink::ReplayFileSink(std::ostream& out, const TaskPlan& plan) : out_(out), meta_(replayMeta(plan)) {}
ReplayFileSink::~ReplayFileSink() = default;

void ReplayFileSink::header(const ReplayHeader& header) {
    ReplayHeader withMeta = header;
    withMeta.meta = meta_;
    writer_ = std::make_unique<ReplayWriter>(out_, withMeta);
}

void ReplayFileSink::frame(const ReplayFrame& frame) {
    if (!writer_) throw std::logic_error("replay: a frame before the header");
    writer_->write(frame);
}

void ReplayFileSink::finish(const io::Digest& runId) {
    if (!writer_) throw std::logic_error("replay: finished before the header");
    writer_->finish(runId);
}

}  // namespace rubicon::scenes
