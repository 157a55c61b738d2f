#include "view_command.hpp"

#include <fmt/format.h>

#include "exit_codes.hpp"
#include "rubicon/render/viewer.hpp"

namespace rubicon::cli {

namespace {

std::string megabytes(std::uintmax_t bytes) { return fmt::format("{:.1f} MB", static_cast<double>(bytes) / 1e6); }

}  // namespace

int runView(const ViewCommandOptions& options) {
    const std::filesystem::path folder = options.folder.empty() ? options.run / "viewer" : options.folder;
    const render::ViewerSummary s = render::writeViewer(options.run, folder);
    if (!options.quiet) {
        fmt::print("wrote {}: {} bodies ({} meshes), {} keyframes from {} replay frames, data {}, {} in all\n", folder.string(), s.bodies,
                   s.meshes, s.keys, s.steps, megabytes(s.dataBytes), megabytes(s.totalBytes));
        fmt::print("open {} in a browser (it works offline, from the file itself)\n", s.index.string());
    }
    return kExitOk;
}

int runReport(const ReportCommandOptions& options) {
    const std::filesystem::path file = options.file.empty() ? options.run / "report.html" : options.file;
    render::writeReportHtml(options.run, file);
    if (!options.quiet) fmt::print("wrote {}\n", file.string());
    return kExitOk;
}

}  // namespace rubicon::cli
