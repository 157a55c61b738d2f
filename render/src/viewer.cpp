// Writing the viewer folder: the page (its template with the run's charts drawn in), the bundled
// script and style, and the run's data, staged beside the folder and renamed into place.
#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <system_error>

#include "rubicon/render/render_error.hpp"
#include "rubicon/render/viewer.hpp"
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
    const viewer::RunReport report = viewer::readRunReport(run / "report.json");
    const std::string facts = fmt::format("{} task{} · {} rejected · {} {}", report.tasks.size(), report.tasks.size() == 1 ? "" : "s",
                                          report.rejected, viewer::grouped(report.cost), viewer::escapeHtml(report.currency));
    return viewer::filled(viewer::asset("index.html"), {{"PLAN", viewer::escapeHtml(report.plan)},
                                                        {"END", viewer::clock(report.makespan)},
                                                        {"FACTS", facts},
                                                        {"GANTT", viewer::ganttSvg(report, false, chartLayout)},
                                                        {"COST", viewer::costCurveSvg(report, chartLayout)}});
}

ViewerSummary writeViewer(const fs::path& run, const fs::path& folder, const ViewerOptions& options) {
    // Everything is made before anything is written: a bad run writes nothing.
    ViewerSummary summary;
    const std::string data = viewerData(run, options, &summary);
    const std::string index = viewerIndexHtml(run);
    const std::vector<std::pair<std::string, std::string_view>> files{
        {"index.html", index}, {"viewer.js", viewer::asset("viewer.js")}, {"viewer.css", viewer::asset("viewer.css")}, {"data.js", data}};

    const fs::path target = folder.has_filename() ? folder : folder.parent_path();
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const fs::path staged = parent / fmt::format(".{}.rubicon-staging-{}", target.filename().string(), ::getpid());
    const fs::path old = parent / fmt::format(".{}.rubicon-old-{}", target.filename().string(), ::getpid());
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) throw RenderError(fmt::format("cannot create '{}': {}", parent.string(), ec.message()));
    fs::remove_all(staged, ec);
    fs::create_directory(staged, ec);
    if (ec) throw RenderError(fmt::format("cannot write the viewer into '{}': {}", parent.string(), ec.message()));
    try {
        for (const auto& [name, contents] : files) {
            viewer::writeFile(staged / name, contents);
            summary.totalBytes += contents.size();
        }
        if (fs::exists(target, ec)) {
            if (!fs::is_directory(target, ec)) throw RenderError(fmt::format("'{}' is a file; the viewer is a folder", target.string()));
            fs::rename(target, old, ec);
            if (ec) throw RenderError(fmt::format("cannot replace '{}': {}", target.string(), ec.message()));
        }
        fs::rename(staged, target, ec);
        if (ec) {
            const std::string why = ec.message();
            std::error_code back;
            if (fs::exists(old, back)) fs::rename(old, target, back);
            throw RenderError(fmt::format("cannot move the viewer into '{}': {}", target.string(), why));
        }
    } catch (...) {
        fs::remove_all(staged, ec);
        throw;
    }
    fs::remove_all(old, ec);
    summary.index = target / "index.html";
    return summary;
}

}  // namespace rubicon::render
