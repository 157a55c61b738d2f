#pragma once
// Render-internal: a run folder's replay opened for reading, its end record checked to name the
// folder's run. Every picture, viewer and export of a run reads it through this.

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::render {

struct RunReplay {
    std::filesystem::path path;
    std::ifstream file;
    scenes::ReplayReader reader;

    explicit RunReplay(const scenes::RunFolder& run) : path(run.replay()), file(open(path)), reader(file, path.string()) {
        reader.expectRun(run.runId());
    }

    static std::ifstream open(const std::filesystem::path& path) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError(SourceLocation{std::make_shared<SourceText>(SourceText{path.string(), ""}), 0, 0, 1}, "cannot read this replay");
        return in;
    }
};

}  // namespace rubicon::render
