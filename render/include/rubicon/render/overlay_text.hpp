#pragma once
// What a video's title card and overlay say about time (docs/rendering.md, "Overlay"): process
// time always, and the calendar's date and time where the run's plan has a calendar. Text, apart
// from the drawing, so that it is tested as text.

#include <cstddef>
#include <string>
#include <vector>

#include "rubicon/scenes/run_report.hpp"

namespace rubicon::render {

// The overlay's first line at process time `time`: "panel   process time 0:05:00", and with a
// calendar "   Fri 2027-04-30 16:55 CEST" after it.
std::string overlayTimeLine(const scenes::RunReport& report, double time);

// The title card's lines: the plan, its components and tasks, the robots that place them, the
// process time it covers and, with a calendar, the dates of its first start and last end.
std::vector<std::string> titleCardLines(const scenes::RunReport& report, std::size_t components);

}  // namespace rubicon::render
