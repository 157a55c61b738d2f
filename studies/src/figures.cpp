#include "rubicon/studies/figures.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "rubicon/scenes/report.hpp"

namespace rubicon::studies {

namespace {

using nlohmann::json;

const std::map<std::string, std::string>& figureColumns() {
    static const std::map<std::string, std::string> columns{{"makespan", "makespan_s"}, {"cost", "cost"},   {"rejected", "rejected"},
                                                            {"waits", "waits_s"},       {"tasks", "tasks"}, {"utilisation", "utilisation"}};
    return columns;
}

const std::map<std::string, std::string>& figurePaths() {
    static const std::map<std::string, std::string> paths{{"makespan", "totals.makespan_s"},
                                                          {"cost", "totals.cost"},
                                                          {"rejected", "totals.rejected"},
                                                          {"waits", "totals.waited_s"},
                                                          {"tasks", "totals.tasks"}};
    return paths;
}

const json* field(const json& report, const std::string& path) {
    const json* at = &report;
    std::string::size_type start = 0;
    while (true) {
        const auto dot = path.find('.', start);
        const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (!at->is_object() || !at->contains(key)) return nullptr;
        at = &(*at)[key];
        if (dot == std::string::npos) return at;
        start = dot + 1;
    }
}

// The share of the makespan its robots spent on their tasks, over all the plan's robots.
json utilisation(const json& report, std::size_t robots) {
    const double makespan = report["totals"]["makespan_s"].get<double>();
    if (robots == 0 || makespan <= 0.0) return nullptr;
    double busy = 0.0;
    for (const json& task : report["tasks"])
        if (task.value("kind", "") == "robot" && task.contains("duration_s") && task["duration_s"].is_number())
            busy += task["duration_s"].get<double>();
    return std::round(busy / (makespan * static_cast<double>(robots)) * 1e4) / 1e4;
}

}  // namespace

std::string figureColumn(const std::string& figure) {
    auto it = figureColumns().find(figure);
    return it == figureColumns().end() ? figure : it->second;
}

std::vector<std::string> collectFigures(const Study& study, const scenes::TaskPlan& plan, const scenes::SimulationResult& result) {
    const json report = json::parse(scenes::reportJson(plan, result));
    std::vector<std::string> figures;
    for (const Figure& figure : study.collect) {
        if (figure.name == "utilisation") {
            figures.push_back(utilisation(report, plan.robots.size()).dump());
            continue;
        }
        auto named = figurePaths().find(figure.name);
        const json* value = field(report, named == figurePaths().end() ? figure.name : named->second);
        // A list or an object is not a figure of one cell; a field this run's report lacks is empty.
        figures.push_back(value && !value->is_structured() ? value->dump() : std::string("null"));
    }
    return figures;
}

}  // namespace rubicon::studies
