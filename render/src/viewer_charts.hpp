#pragma once
// The schedule as pictures, in SVG: a Gantt chart of every task by agent and the running cost,
// drawn the same way in the viewer (which moves their playheads and makes their bars clickable)
// and in the HTML report.

#include <string>

#include "viewer_run.hpp"

namespace rubicon::render::viewer {

// Both charts share the time axis: x = left + t / makespan * (width - left - right), in the SVG's
// own units (its viewBox), which the root element gives as data-left, data-right, data-width and
// data-end so that a script can map a time to x and back.
struct ChartLayout {
    double width = 1000.0;
    double left = 118.0, right = 14.0;
};

// One row for each robot and crew (report.json's cost_by_agent order): a bar for each task the
// agent takes part in (a robot task's phases shaded on its robot's row), a red mark for each
// rejected task. Every bar is a <g class="bar" data-task="INDEX"> with a <title>; with `links`,
// an <a href="#task-ID"> around it (the report's table of tasks).
std::string ganttSvg(const RunReport& run, bool links, const ChartLayout& layout = {});

// The total cost as it accrues: each task's cost spread over its duration, waiting included.
std::string costCurveSvg(const RunReport& run, const ChartLayout& layout = {});

// Horizontal bars of each agent's cost.
std::string costByAgentSvg(const RunReport& run);

// The running cost at a time (what the curve shows).
double costAt(const RunReport& run, double time);

// A number in an SVG: two decimals, no "-0.00".
std::string svgNumber(double v);

}  // namespace rubicon::render::viewer
