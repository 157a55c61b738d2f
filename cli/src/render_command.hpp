#pragma once
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rubicon/render/gltf_export.hpp"
#include "rubicon/render/sequence.hpp"
#include "schedule_export.hpp"

namespace rubicon::cli {

// A command-line argument out of its range: exit 2, before anything is read or written.
struct ArgumentError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct VideoSettings {
    render::PictureOptions picture;
    int fps = 30;
    double speed = 3600.0;
    std::optional<std::string> fromTask, toTask;
    std::string preset = "veryfast";
    int crf = 23;
};
// libx264's speed presets, fastest first: what --preset takes.
inline const std::vector<std::string> kX264Presets{"ultrafast", "superfast", "veryfast", "faster",   "fast",
                                                   "medium",    "slow",      "slower",   "veryslow", "placebo"};

// Throws ArgumentError for a size, rate, speed, preset or quality rubicon will not make a video of.
void checkVideoSettings(const VideoSettings& settings);

struct RenderCommandOptions {
    std::filesystem::path run;              // the folder `rubicon simulate` wrote
    std::filesystem::path video;            // --video FILE.mp4
    std::optional<std::string> stillsTask;  // --stills TASK
    bool overview = false;                  // --overview
    VideoSettings settings;
    bool quiet = false;
    bool force = false;
};

// rubicon render RUN --video FILE.mp4 | --stills TASK | --overview (docs/rendering.md).
int runRender(const RenderCommandOptions& options);

// Renders a run's video into `staged` (a path an output transaction gave), with a progress bar.
render::VideoResult renderVideoTo(const std::filesystem::path& run, const std::filesystem::path& staged, const VideoSettings& settings, bool quiet);

struct ExportCommandOptions {
    std::filesystem::path run;   // the folder `rubicon simulate` wrote
    std::filesystem::path gltf;  // --gltf FILE.glb
    render::GltfOptions gltfOptions;
    ScheduleExportOptions schedule;  // --msproject, --csv, --start
    bool quiet = false;
    bool force = false;
};

// rubicon export RUN --gltf FILE.glb (docs/rendering.md) --msproject FILE.xml --csv FILE.csv (docs/schedules.md).
int runExport(const ExportCommandOptions& options);

}  // namespace rubicon::cli
