#pragma once
// The interactive viewer of a simulated run and its HTML report (docs/viewer.md).
//
// The viewer is a folder of static files that plays the run in a browser, offline, from file://
// or any web server: index.html, viewer.js (three.js and the viewer, bundled at build time and
// built into rubicon), viewer.css, and data.js, the run itself: every body's shape, its motion as
// keyframes, the tasks, the Gantt chart and the cost curve. The page never simulates: it draws
// what the replay recorded.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rubicon::render {

struct ViewerOptions {
    // Keyframes are dropped where straight-line (and slerp) interpolation between the ones kept
    // stays this close to every committed step; positions are then kept to the millimetre.
    double positionTolerance = 0.01;  // metres
    double angleTolerance = 0.5;      // degrees
    // A body that stood still longer than this between two of its moves is held until the move
    // starts; a shorter stand is interpolated through (a crane's slew, trolley and hoist steps
    // take turns, and play as one smooth motion).
    double holdAfter = 1.0;  // seconds
};

struct ViewerSummary {
    std::size_t bodies = 0, meshes = 0, tracks = 0, keys = 0;
    std::size_t steps = 0;  // replay frames read
    std::uintmax_t dataBytes = 0, totalBytes = 0;
};

// data.js for a run folder (report.json and replay.rbr, as `rubicon simulate` writes them):
// `window.RUBICON_VIEWER_DATA = {...};` (the format is in docs/viewer.md). The same run gives the
// same bytes. Throws InputError for a missing or bad report or replay.
std::string viewerData(const std::filesystem::path& run, const ViewerOptions& options = {}, ViewerSummary* summary = nullptr);

// The viewer's index.html for a run (the charts are drawn into it).
std::string viewerIndexHtml(const std::filesystem::path& run);

// The viewer's files (index.html, viewer.js, viewer.css, data.js), all made before any is
// written (the caller stages them: rubicon view writes them as a folder of kind "viewer").
// Throws InputError for a bad run.
struct ViewerFile {
    std::string name;
    std::string contents;
};
std::vector<ViewerFile> viewerFiles(const std::filesystem::path& run, const ViewerOptions& options = {}, ViewerSummary* summary = nullptr);

// The run as one self-contained HTML page: the summary, the Gantt chart by agent, the running
// cost, the cost by agent, the rejected tasks with their reasons, and every task. No scripts are
// needed to read it, it opens offline and it prints on A4 (landscape). Throws InputError.
std::string reportHtml(const std::filesystem::path& run);
// Whether a file's first bytes are an HTML report rubicon wrote (it may replace one).
bool isReportHtml(std::string_view firstBytes);

}  // namespace rubicon::render
