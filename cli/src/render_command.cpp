#include "render_command.hpp"

#include <fmt/format.h>

#include <cmath>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "progress_bar.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;

void checkVideoSettings(const VideoSettings& s) {
    const render::PictureOptions& p = s.picture;
    if (p.width < 16 || p.width > 7680 || p.height < 16 || p.height > 4320 || p.width % 2 || p.height % 2)
        throw ArgumentError(
            fmt::format("--width and --height must be even numbers of pixels from 16 by 16 to 7680 by 4320 (8K); got {} by {}", p.width, p.height));
    if (s.fps < 1 || s.fps > 240) throw ArgumentError(fmt::format("--fps must be from 1 to 240 frames a second; got {}", s.fps));
    if (!(s.speed > 0.0) || !std::isfinite(s.speed) || s.speed > 1e9)
        throw ArgumentError(fmt::format("--speed must be above 0 and at most 1e9 simulated seconds a second of video; got {:g}", s.speed));
    if (!(p.gridSpacing > 0.0) || !std::isfinite(p.gridSpacing) || p.gridSpacing > 10000.0)
        throw ArgumentError(fmt::format("--grid-spacing must be above 0 and at most 10 km; got {:g}", p.gridSpacing));
    bool known = false;
    for (const std::string& name : kX264Presets) known = known || name == s.preset;
    if (!known)
        throw ArgumentError(
            fmt::format("--preset '{}' is not a libx264 preset: ultrafast, superfast, veryfast, faster, fast, medium, slow, "
                        "slower, veryslow or placebo",
                        printable(s.preset)));
    if (s.crf < 0 || s.crf > 51) throw ArgumentError(fmt::format("--crf must be from 0 (best) to 51; got {}", s.crf));
}

render::VideoResult renderVideoTo(const fs::path& run, const fs::path& staged, const VideoSettings& settings, bool quiet) {
    render::VideoJob job;
    job.run = run;
    job.video = staged;
    job.picture = settings.picture;
    job.fps = settings.fps;
    job.speed = settings.speed;
    job.fromTask = settings.fromTask;
    job.toTask = settings.toTask;
    job.encoder.preset = settings.preset;
    job.encoder.crf = settings.crf;
    ProgressBar bar("frames", !quiet);
    job.progress = [&bar](std::int64_t done, std::int64_t total) { bar.update(static_cast<std::size_t>(done), static_cast<std::size_t>(total)); };
    return render::renderVideo(job);
}

int runRender(const RenderCommandOptions& options) {
    if (options.video.empty() && !options.stillsTask && !options.overview) {
        complain("rubicon render: nothing to make; give --video FILE.mp4, --stills TASK or --overview\n");
        return kExitBadInput;
    }
    checkVideoSettings(options.settings);
    const scenes::RunFolder run = scenes::RunFolder::open(options.run);
    io::OutputTransaction outputs(inputSet(run.files()), options.force);
    fs::path video;
    if (!options.video.empty()) video = outputs.file({options.video, "the video (--video)", isMp4});
    io::StagedFolder* stills = nullptr;
    if (options.stillsTask || options.overview)
        stills = &outputs.folder({options.run / "stills", "the stills folder (RUN/stills)", "stills", /*accumulate=*/true});

    std::string report;
    if (!video.empty()) {
        const render::VideoResult r = renderVideoTo(options.run, video, options.settings, options.quiet);
        report += fmt::format("wrote {}: {} frame{} at {} fps, {}x{}, process time {} to {} at {:g} s a second\n", printable(options.video.string()),
                              r.frames, r.frames == 1 ? "" : "s", options.settings.fps, options.settings.picture.width,
                              options.settings.picture.height, render::clockText(r.from), render::clockText(r.to), options.settings.speed);
    }
    if (stills) {
        render::StillsJob job;
        job.run = options.run;
        job.place = [stills](const std::string& name) { return stills->stage(name); };
        job.task = options.stillsTask;
        job.overview = options.overview || options.stillsTask.has_value();
        job.picture = options.settings.picture;
        for (const std::string& name : render::renderStills(job))
            report += fmt::format("wrote {}\n", printable((options.run / "stills" / name).string()));
        stills->setRunId(run.runId().hex());
    }
    outputs.commit();
    if (!options.quiet) out(report);
    return kExitOk;
}

int runExport(const ExportCommandOptions& options) {
    if (options.gltf.empty() && !options.schedule.wanted()) {
        complain("rubicon export: nothing to export; give --gltf FILE.glb, --msproject FILE.xml or --csv FILE.csv\n");
        return kExitBadInput;
    }
    const scenes::RunFolder run = scenes::RunFolder::open(options.run);
    io::OutputTransaction outputs(inputSet(run.files()), options.force);
    std::string said;
    fs::path staged;  // every target is declared before any work
    if (!options.gltf.empty()) staged = outputs.file({options.gltf, "the glTF file (--gltf)", isGlb});
    if (options.schedule.wanted()) said += exportSchedule(options.run, options.schedule, outputs);
    if (!options.gltf.empty()) {
        const render::GltfSummary summary = render::exportGltf(options.run, staged, options.gltfOptions);
        said += fmt::format("wrote {}: {} nodes, {} meshes, {} animated with {} keyframes, {:.1f} s of animation\n", printable(options.gltf.string()),
                            summary.nodes, summary.meshes, summary.channels, summary.keys, summary.duration);
    }
    outputs.commit();
    if (!options.quiet) out(said);
    return kExitOk;
}

}  // namespace rubicon::cli
