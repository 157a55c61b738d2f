// Writing the viewer folder: the page (its template with the run's charts drawn in), the bundled
// script and style, and the run's data, staged beside the folder and renamed into place.
#include <fmt/format.h>

#include <fstream>
#include <system_error>

#include "rubicon/render/render_error.hpp"
#include "rubicon/render/viewer.hpp"
#include "rubicon/scenes/run_folder.hpp"
#include "viewer_assets.hpp"
#include "viewer_charts.hpp"
#include "viewer_run.hpp"

namespace rubicon::render {

namespace fs = std::filesystem;

namespace viewer {

// Replaces every {{NAME}} of the template with its text.
std::string filled(std::string_view templ, const std::vector<std::pair<std::string, std::string>>& values) {
    std::string out;
    out.reserve(templ.size());
    std::size_t at = 0;
    while (at < templ.size()) {
        const std::size_t open = templ.find("{{", at);
        if (open == std::string_view::npos) break;
        const std::size_t close = templ.find("}}", open);
        if (close == std::string_view::npos) break;
        out.append(templ.substr(at, open - at));
        const std::string_view name = templ.substr(open + 2, close - open - 2);
        bool known = false;
        for (const auto& [key, value] : values)
            if (key == name) {
                out += value;
                known = true;
                break;
            }
        if (!known) throw std::logic_error(fmt::format("viewer template: no value for {{{{{}}}}}", name));
        at = close + 2;
    }
    out.append(templ.substr(at));
    return out;
}

void writeFile(const fs::path& path, std::string_view contents) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();
    if (!out) throw RenderError(fmt::format("cannot write '{}'", path.string()));
}

}  // namespace viewer

std::string viewerIndexHtml(const fs::path& run) {
    // The side panel is narrower than the report's page: fewer units across, larger text.
    const viewer::ChartLayout chartLayout{560.0, 78.0, 10.0};
    const scenes::RunFolder folder = scenes::RunFolder::open(run);
    const viewer::RunReport report = viewer::readRunReport(folder.report());
    const std::string facts = fmt::format("{} task{} · {} rejected · {} {}", report.tasks.size(), report.tasks.size() == 1 ? "" : "s",
                                          report.rejected, viewer::grouped(report.cost), viewer::escapeHtml(report.currency));
    return viewer::filled(viewer::asset("index.html"),
                          {{"PLAN", viewer::escapeHtml(report.plan)},
                           {"END", viewer::clock(report.makespan)},
                           {"FACTS", facts},
                           {"RUN", folder.runId().hex()},
                           {"GANTT", viewer::ganttSvg(report, false, chartLayout)},
                           {"COST", viewer::costCurveSvg(report, chartLayout)}});
}

std::vector<ViewerFile> viewerFiles(const fs::path& run, const ViewerOptions& options, ViewerSummary* summary) {
    // Everything is made before anything is written: a bad run writes nothing.
    ViewerSummary made;
    std::vector<ViewerFile> files;
    std::string data = viewerData(run, options, &made);
    files.push_back({"index.html", viewerIndexHtml(run)});
    files.push_back({"viewer.js", std::string(viewer::asset("viewer.js"))});
    files.push_back({"viewer.css", std::string(viewer::asset("viewer.css"))});
    files.push_back({"data.js", std::move(data)});
    for (const ViewerFile& f : files) made.totalBytes += f.contents.size();
    if (summary) *summary = made;
    return files;
}

}  // namespace rubicon::render
