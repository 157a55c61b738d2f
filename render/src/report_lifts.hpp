#pragma once
// The HTML report's section on crane lifts: a table of every lift and a chart of the share of the
// load chart each used against radius (docs/viewer.md, "The HTML report").

#include <string>

#include "viewer_run.hpp"

namespace rubicon::render {

// "" where no task has lift figures.
std::string liftsSectionHtml(const viewer::RunReport& run);

}  // namespace rubicon::render
