#pragma once
// Draws a replay's bodies as they are at one moment (a ReplayState): the ground and site, the
// building as built so far, the robots and the carried load, with ambient and diffuse light, a
// ground grid, and an overlay of text lines.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/render/camera.hpp"
#include "rubicon/render/gl_context.hpp"
#include "rubicon/render/image.hpp"
#include "rubicon/scenes/replay.hpp"

namespace rubicon::render {

struct RenderOptions {
    bool robots = true;        // false: the paper's fast play, without the robots (and their ropes)
    bool grid = true;          // lines on the ground
    double gridSpacing = 5.0;  // metres
    Eigen::Vector3f sky{0.78f, 0.85f, 0.93f};
    std::vector<std::string> overlay;  // lines of text, drawn at the top left (empty: none)
    // Bodies drawn in highlightColour instead of their own: the component being placed.
    std::vector<std::uint32_t> highlighted;
    // A second view of the same moment drawn into a rectangle of the picture (a close-up of the
    // load), inside a light border. Pixels from the picture's top-left.
    struct Inset {
        Camera camera;
        int x = 0, y = 0, width = 0, height = 0;
    };
    std::optional<Inset> inset;
};

// What a highlighted body is drawn in: a safety orange that no shipped part or kind uses.
inline constexpr engine::Colour highlightColour{1.0f, 0.50f, 0.05f};

// A component's colour when its body has none: by its kind (wall_panel, floor_slab, ...).
engine::Colour kindColour(const std::string& componentKind);

class Renderer {
public:
    // Builds the GPU meshes of every body of the header (boxes, cylinders, hulls) once.
    Renderer(GlContext& context, const scenes::ReplayHeader& header);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws the visible bodies at their poses in `state` and reads the picture into `out`
    // (resized to the context's size).
    void render(const scenes::ReplayState& state, const Camera& camera, const RenderOptions& options, Image& out);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubicon::render
