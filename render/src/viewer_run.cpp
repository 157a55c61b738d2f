// What the viewer and the HTML report share (viewer_run.hpp).
#include "viewer_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rubicon/engine/markup_text.hpp"

namespace rubicon::render::viewer {

namespace fs = std::filesystem;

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

std::string escapeHtml(const std::string& text) { return markupEscaped(text); }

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
