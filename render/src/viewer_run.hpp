#pragma once
// What the viewer and the HTML report share: the run's report (read by the runs library), who
// moved a task, and the text helpers of their pages.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rubicon/scenes/run_report.hpp"

namespace rubicon::render::viewer {

// The report as every reader of a run has it (rubicon/scenes/run_report.hpp).
using RunPhase = scenes::RunPhase;
using RunTask = scenes::RunTask;
using RunReport = scenes::RunReport;
using scenes::readRunReport;

// Who moved a robot task: "script" where its script took every step, "script and planner: 412
// of 1,300 steps found by search (transport, placing)" where the planner took some, "" for a
// crew's task or a report from before the planner.
std::string movedBy(const RunTask& task);

// "1:02:03" for 3723 s; "12,345" for 12345.4; "12.5 h"; text escaped for HTML.
std::string clock(double seconds);
std::string grouped(double amount);
std::string escapeHtml(const std::string& text);

// A template with every {{NAME}} replaced by its value (std::logic_error for a name not given).
std::string filled(std::string_view templ, const std::vector<std::pair<std::string, std::string>>& values);
// Writes a whole file; RenderError when it cannot.
void writeFile(const std::filesystem::path& path, std::string_view contents);

}  // namespace rubicon::render::viewer
