#pragma once
// glTF 2.0 export of a run: every body as a node with its meshes and colour, and one animation
// that moves them as the replay does, in metres and Y-up as glTF requires (rubicon is Z-up: the
// root node turns the scene). Opens in Blender and three.js.

#include <cstddef>
#include <filesystem>

namespace rubicon::render {

struct GltfOptions {
    double speed = 3600.0;            // simulated seconds per second of animation
    double positionTolerance = 0.01;  // metres: keyframes are dropped where straight-line
    double angleTolerance = 0.5;      // degrees  interpolation stays this close to the replay
    bool robots = true;               // false: only the site and the components
};

struct GltfSummary {
    std::size_t nodes = 0, meshes = 0, channels = 0, keys = 0;
    double duration = 0.0;  // seconds of animation
};

// Reads run/replay.rbr and writes a binary glTF (.glb) at `file`, all at once. Throws InputError
// for a missing or bad replay, std::runtime_error if assimp cannot write the file.
GltfSummary exportGltf(const std::filesystem::path& run, const std::filesystem::path& file, const GltfOptions& options = {});

}  // namespace rubicon::render
