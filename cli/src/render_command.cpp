#include "render_command.hpp"

#include <fmt/format.h>

#include "exit_codes.hpp"
#include "progress_bar.hpp"

namespace rubicon::cli {

int runRender(const RenderCommandOptions& options) {
    if (options.video.empty() && !options.stillsTask && !options.overview) {
        fmt::print(stderr, "rubicon render: nothing to make; give --video FILE.mp4, --stills TASK or --overview\n");
        return kExitBadInput;
    }
    if (!options.video.empty()) {
        render::VideoJob job;
        job.run = options.run;
        job.video = options.video;
        job.picture = options.picture;
        job.fps = options.fps;
        job.speed = options.speed;
        job.fromTask = options.fromTask;
        job.toTask = options.toTask;
        job.encoder.preset = options.preset;
        job.encoder.crf = options.crf;
        ProgressBar bar("frames", !options.quiet);
        job.progress = [&bar](std::int64_t done, std::int64_t total) {
            bar.update(static_cast<std::size_t>(done), static_cast<std::size_t>(total));
        };
        const render::VideoResult r = render::renderVideo(job);
        if (!options.quiet)
            fmt::print("wrote {}: {} frames at {} fps, {}x{}, process time {} to {} at {:g} s a second\n", options.video.string(), r.frames,
                       options.fps, options.picture.width, options.picture.height, render::clockText(r.from), render::clockText(r.to),
                       options.speed);
    }
    if (options.stillsTask || options.overview) {
        render::StillsJob job;
        job.run = options.run;
        job.folder = options.run / "stills";
        job.task = options.stillsTask;
        job.overview = options.overview || options.stillsTask.has_value();
        job.picture = options.picture;
        const auto written = render::renderStills(job);
        if (!options.quiet)
            for (const auto& f : written) fmt::print("wrote {}\n", f.string());
    }
    return kExitOk;
}

int runExport(const ExportCommandOptions& options) {
    const render::GltfSummary summary = render::exportGltf(options.run, options.gltf, options.gltfOptions);
    if (!options.quiet)
        fmt::print("wrote {}: {} nodes, {} meshes, {} animated with {} keyframes, {:.1f} s of animation\n", options.gltf.string(),
                   summary.nodes, summary.meshes, summary.channels, summary.keys, summary.duration);
    return kExitOk;
}

}  // namespace rubicon::cli
