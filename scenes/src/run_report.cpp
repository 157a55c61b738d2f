// Reading a run's report.json back (rubicon/scenes/run_report.hpp).
#include "rubicon/scenes/run_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::scenes {

namespace fs = std::filesystem;

namespace {

using nlohmann::ordered_json;

std::shared_ptr<const SourceText> readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        Diagnostics d;
        d.error(SourceLocation{std::make_shared<SourceText>(SourceText{path.string(), ""}), 0, 0, 1},
                "cannot read this file; a run folder holds the report.json and replay.rbr that `rubicon simulate` writes");
        throw InputError(std::move(d));
    }
    std::ostringstream text;
    text << in.rdbuf();
    return std::make_shared<SourceText>(SourceText{path.string(), text.str()});
}

[[noreturn]] void fault(const std::shared_ptr<const SourceText>& source, std::size_t byte, const std::string& message) {
    std::uint32_t line = 1, column = 1;
    for (std::size_t i = 0; i < byte && i < source->text.size(); ++i) {
        if (source->text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(source->text[i]) & 0xC0) != 0x80) {
            ++column;
        }
    }
    Diagnostics d;
    d.error(SourceLocation{source, line, column, 1}, message);
    throw InputError(std::move(d));
}

// The calendar block of a report (docs/cli.md, "Dates"), back as the calendar that wrote it.
void readCalendar(const std::shared_ptr<const SourceText>& source, const ordered_json& json, const ordered_json& totals, RunReport& run) {
    constexpr std::array<const char*, 7> days{"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
    const auto spans = [&](const ordered_json& list) {
        std::vector<DaySpan> out;
        for (const auto& item : list) {
            DaySpan span;
            if (!parseDaySpan(item.get<std::string>(), span))
                fault(source, 0, fmt::format("not a rubicon report: '{}' is not a span of a day", item.dump()));
            out.push_back(span);
        }
        return out;
    };
    WorkingCalendar calendar;
    const std::string start = json.at("start").get<std::string>();
    calendar.start = start.substr(0, 19);
    calendar.timeZone = json.at("time_zone").get<std::string>();
    for (std::size_t i = 0; i < days.size(); ++i) calendar.week[i] = spans(json.at("hours").at(days[i]));
    calendar.breaks = spans(json.at("breaks"));
    calendar.holidays = json.at("holidays").get<std::vector<std::string>>();
    try {
        calendar.prepare();
        calendar.setStartFromIsoWithOffset(start);
    } catch (const std::invalid_argument& e) {
        fault(source, 0, fmt::format("not a rubicon report: its calendar: {}", e.what()));
    }
    run.calendar = std::move(calendar);
    run.firstStart = run.tasks.empty() ? 0.0 : run.tasks.front().start;
    for (const RunTask& t : run.tasks) {
        run.firstStart = std::min(run.firstStart, t.start);
        run.lastEnd = std::max(run.lastEnd, t.end);
    }
    if (totals.contains("makespan_working_days")) run.workingDays = totals.at("makespan_working_days").get<double>();
    if (totals.contains("overtime_s")) run.overtime = totals.at("overtime_s").get<double>();
}

std::string textOr(const ordered_json& j, const char* key) {
    const ordered_json& v = j.at(key);
    return v.is_null() ? std::string() : v.get<std::string>();
}

double numberOr(const ordered_json& j, const char* key, double otherwise) {
    const auto it = j.find(key);
    return it == j.end() || it->is_null() ? otherwise : it->get<double>();
}

}  // namespace

namespace {

// The figures of a lift that later reports added (docs/cli.md, "lift"); absent in older ones.
void readLiftShares(const ordered_json& l, RunLift& lift) {
    auto number = [&](const char* key) {
        return l.contains(key) && !l.at(key).is_null() ? std::optional<double>(l.at(key).get<double>()) : std::nullopt;
    };
    lift.pickUpShare = number("pick_up_share");
    lift.setDownShare = number("set_down_share");
    lift.pathWorstRadius = number("path_worst_radius_m");
    lift.pathWorstCapacity = number("path_worst_capacity_kg");
    lift.pathWorstShare = number("path_worst_share");
    if (l.contains("flag")) lift.flag = l.at("flag").get<std::string>();
}

RunLiftSettings readLiftSettings(const ordered_json& l) {
    RunLiftSettings settings;
    settings.warning = l.at("warning").get<double>();
    settings.critical = l.at("critical").get<double>();
    for (const ordered_json& c : l.at("charts")) {
        RunLoadChart chart{c.at("robot").get<std::string>(), c.at("max_kg").get<double>(), {}};
        for (const ordered_json& p : c.at("chart")) chart.points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
        settings.charts.push_back(std::move(chart));
    }
    return settings;
}

}  // namespace

RunReport readRunReport(const fs::path& reportJson) {
    const auto source = readText(reportJson);
    ordered_json j;
    try {
        j = ordered_json::parse(source->text);
    } catch (const nlohmann::json::parse_error& e) {
        fault(source, e.byte > 0 ? e.byte - 1 : 0, "this is not JSON: a report.json written by `rubicon simulate` was expected");
    }
    try {
        if (!j.is_object() || !j.contains("format") || j["format"] != "rubicon report 1")
            fault(source, 0, "not a rubicon report: expected \"format\": \"rubicon report 1\"");
        if (j.at("mode") != "simulate")
            fault(source, 0,
                  "this report is from `rubicon check`, which moves nothing: pictures, the viewer and the report need a `rubicon simulate` run");
        RunReport run;
        run.plan = j.at("plan").get<std::string>();
        run.currency = j.at("currency").get<std::string>();
        for (const auto& t : j.at("tasks")) {
            RunTask task;
            task.id = t.at("id").get<std::string>();
            task.kind = t.at("kind").get<std::string>();
            task.agent = textOr(t, "agent");
            task.crew = textOr(t, "crew");
            task.component = textOr(t, "component");
            task.feasible = t.at("feasible").get<bool>();
            task.reasonCode = textOr(t, "reason_code");
            task.reason = textOr(t, "reason");
            task.start = numberOr(t, "start_s", 0.0);
            task.end = numberOr(t, "end_s", task.start);
            task.cost = numberOr(t, "cost", 0.0);
            task.distance = numberOr(t, "distance_m", 0.0);
            task.waited = numberOr(t, "waited_s", 0.0);
            task.steps = t.at("steps").get<long long>();
            if (t.contains("after"))  // reports before schedules have none
                for (const auto& a : t.at("after"))
                    task.after.push_back({a.at("task").get<std::string>(), a.at("lag_s").get<double>(), a.value("elapsed", false)});
            for (const auto& p : t.at("phases"))
                task.phases.push_back({p.at("phase").get<std::string>(), p.at("start_s").get<double>(), p.at("end_s").get<double>(),
                                       p.contains("moved_by") ? textOr(p, "moved_by") : std::string(),
                                       p.contains("planned_steps") ? p.at("planned_steps").get<long long>() : 0});
            if (t.contains("lift") && !t.at("lift").is_null()) {
                const ordered_json& l = t.at("lift");
                const ordered_json& share = l.at("chart_share");
                RunLift lift;
                lift.mass = l.at("mass_kg").get<double>();
                lift.riggingMass = numberOr(l, "rigging_mass_kg", 0.0);
                lift.load = numberOr(l, "load_kg", lift.mass + lift.riggingMass);
                lift.pickUpRadius = l.at("pick_up_radius_m").get<double>();
                lift.pickUpCapacity = l.at("pick_up_capacity_kg").get<double>();
                lift.setDownRadius = l.at("set_down_radius_m").get<double>();
                lift.setDownCapacity = l.at("set_down_capacity_kg").get<double>();
                if (!share.is_null()) lift.chartShare = share.get<double>();
                task.lift = lift;
                readLiftShares(l, *task.lift);
            }
            run.tasks.push_back(std::move(task));
        }
        const ordered_json& totals = j.at("totals");
        run.makespan = totals.at("makespan_s").get<double>();
        run.cost = totals.at("cost").get<double>();
        run.steps = totals.at("steps").get<long long>();
        run.distance = totals.at("distance_m").get<double>();
        run.waited = totals.at("waited_s").get<double>();
        run.feasible = totals.at("feasible").get<std::size_t>();
        run.rejected = totals.at("rejected").get<std::size_t>();
        for (const auto& [agent, cost] : totals.at("cost_by_agent").items()) run.costByAgent.emplace_back(agent, cost.get<double>());
        if (j.contains("lifts")) run.lifts = readLiftSettings(j.at("lifts"));
        if (j.contains("calendar")) readCalendar(source, j.at("calendar"), totals, run);
        return run;
    } catch (const nlohmann::json::exception& e) {
        fault(source, 0, fmt::format("not a rubicon report: {}", e.what()));
    }
}

}  // namespace rubicon::scenes
