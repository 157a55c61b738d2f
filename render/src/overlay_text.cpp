// The title card's and the overlay's text about time (overlay_text.hpp).
#include "rubicon/render/overlay_text.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "rubicon/render/sequence.hpp"

namespace rubicon::render {

std::string overlayTimeLine(const scenes::RunReport& report, double time) {
    return fmt::format("{}   process time {}{}", report.plan, clockText(time),
                       report.calendar ? "   " + report.calendar->displayTime(time) : std::string());
}

std::vector<std::string> titleCardLines(const scenes::RunReport& report, std::size_t components) {
    std::vector<std::string> robots;
    for (const scenes::RunTask& t : report.tasks)
        if (t.kind == "robot" && !t.agent.empty() && std::find(robots.begin(), robots.end(), t.agent) == robots.end()) robots.push_back(t.agent);
    std::string agents;
    for (const std::string& r : robots) agents += (agents.empty() ? "" : ", ") + r;
    std::vector<std::string> lines{
        report.plan, "",
        fmt::format("{} component{}, {} task{}", components, components == 1 ? "" : "s", report.tasks.size(), report.tasks.size() == 1 ? "" : "s")};
    if (!agents.empty()) lines.push_back(fmt::format("placed by {}", agents));
    lines.push_back(fmt::format("process time {} to {}", clockText(0.0), clockText(report.makespan)));
    if (report.calendar)
        lines.push_back(fmt::format("{} to {}", report.calendar->displayTime(report.firstStart), report.calendar->displayTime(report.lastEnd)));
    lines.push_back("");
    lines.push_back("simulated by rubicon");
    return lines;
}

}  // namespace rubicon::render
