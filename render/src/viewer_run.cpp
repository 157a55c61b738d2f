// Reading a run's report.json for the viewer and the HTML report.
#include "viewer_run.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::render::viewer {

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

std::string textOr(const ordered_json& j, const char* key) {
    const ordered_json& v = j.at(key);
    return v.is_null() ? std::string() : v.get<std::string>();
}

double numberOr(const ordered_json& j, const char* key, double otherwise) {
    const auto it = j.find(key);
    return it == j.end() || it->is_null() ? otherwise : it->get<double>();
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
            fault(source, 0, "this report is from `rubicon check`, which moves nothing: the viewer and the report need a `rubicon simulate` run");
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
            for (const auto& p : t.at("phases"))
                task.phases.push_back({p.at("phase").get<std::string>(), p.at("start_s").get<double>(), p.at("end_s").get<double>(),
                                       p.contains("moved_by") ? textOr(p, "moved_by") : std::string(),
                                       p.contains("planned_steps") ? p.at("planned_steps").get<long long>() : 0});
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
        return run;
    } catch (const nlohmann::json::exception& e) {
        fault(source, 0, fmt::format("not a rubicon report: {}", e.what()));
    }
}

std::string clock(double seconds) {
    const long long s = std::llround(std::max(0.0, seconds));
    return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

std::string grouped(double amount) {
    const long long whole = std::llround(amount);
    const std::string digits = std::to_string(whole < 0 ? -whole : whole);
    std::string out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return (whole < 0 ? "-" : "") + out;
}

std::string escapeHtml(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string movedBy(const RunTask& task) {
    long long planned = 0;
    bool script = false, any = false;
    std::string where;
    for (const RunPhase& p : task.phases) {
        if (p.movedBy.empty()) continue;
        any = true;
        script = script || p.movedBy != "planner";
        if (p.plannedSteps > 0) {
            planned += p.plannedSteps;
            where += (where.empty() ? "" : ", ") + (p.name == "to_pickup" ? std::string("to pick-up") : p.name);
        }
    }
    if (!any) return "";
    if (planned == 0) return "script";
    return fmt::format("{}: {} of {} steps found by search ({})", script ? "script and planner" : "planner", grouped(static_cast<double>(planned)),
                       grouped(static_cast<double>(task.steps)), where);
}

}  // namespace rubicon::render::viewer
