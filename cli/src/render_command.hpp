#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "rubicon/render/gltf_export.hpp"
#include "rubicon/render/sequence.hpp"

namespace rubicon::cli {

struct RenderCommandOptions {
    std::filesystem::path run;              // the folder `rubicon simulate` wrote
    std::filesystem::path video;            // --video FILE.mp4
    std::optional<std::string> stillsTask;  // --stills TASK
    bool overview = false;                  // --overview
    render::PictureOptions picture;
    int fps = 30;
    double speed = 3600.0;
    std::optional<std::string> fromTask, toTask;
    std::string preset = "veryfast";
    int crf = 23;
    bool quiet = false;
};

// rubicon render RUN --video FILE.mp4 | --stills TASK | --overview (docs/rendering.md).
int runRender(const RenderCommandOptions& options);

struct ExportCommandOptions {
    std::filesystem::path run;   // the folder `rubicon simulate` wrote
    std::filesystem::path gltf;  // --gltf FILE.glb
    render::GltfOptions gltfOptions;
    bool quiet = false;
};

// rubicon export RUN --gltf FILE.glb (docs/rendering.md).
int runExport(const ExportCommandOptions& options);

}  // namespace rubicon::cli
