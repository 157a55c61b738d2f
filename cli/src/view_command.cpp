#include "view_command.hpp"

#include <fmt/format.h>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/render/viewer.hpp"
#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::cli {

namespace {

std::string megabytes(std::uintmax_t bytes) { return fmt::format("{:.1f} MB", static_cast<double>(bytes) / 1e6); }

}  // namespace

int runView(const ViewCommandOptions& options) {
    const std::filesystem::path folder = options.folder.empty() ? options.run / "viewer" : options.folder;
    const scenes::RunFolder run = scenes::RunFolder::open(options.run);
    io::OutputTransaction outputs(inputSet(run.files()), options.force);
    io::StagedFolder& viewer = outputs.folder({folder, options.folder.empty() ? "the viewer (RUN/viewer)" : "the viewer (-o)", "viewer"});
    render::ViewerSummary s;
    for (const render::ViewerFile& file : render::viewerFiles(options.run, {}, &s)) viewer.write(file.name, file.contents);
    viewer.setRunId(run.runId().hex());
    outputs.commit();
    if (!options.quiet) {
        say("wrote {}: {} bodies ({} meshes), {} keyframes from {} replay frames, data {}, {} in all\n", printable(folder.string()), s.bodies,
            s.meshes, s.keys, s.steps, megabytes(s.dataBytes), megabytes(s.totalBytes));
        say("open {} in a browser (it works offline, from the file itself)\n", printable((folder / "index.html").string()));
    }
    return kExitOk;
}

int runReport(const ReportCommandOptions& options) {
    const std::filesystem::path file = options.file.empty() ? options.run / "report.html" : options.file;
    const scenes::RunFolder run = scenes::RunFolder::open(options.run);
    io::OutputTransaction outputs(inputSet(run.files()), options.force);
    const std::filesystem::path staged =
        outputs.file({file, options.file.empty() ? "the report (RUN/report.html)" : "the report (-o)", render::isReportHtml, /*stream=*/true});
    outputs.write(staged, render::reportHtml(options.run));
    outputs.commit();
    // Written straight to a device or a FIFO (/dev/stdout), it speaks for itself.
    if (!options.quiet && std::filesystem::is_regular_file(file)) say("wrote {}\n", printable(file.string()));
    return kExitOk;
}

}  // namespace rubicon::cli
