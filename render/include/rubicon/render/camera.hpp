#pragma once
// 3D viewing parameters and the presets: an overview of the site, the crane operator's view from
// the cab, and a view that follows the carried load.

#include <Eigen/Geometry>
#include <optional>

#include "rubicon/engine/kinematics.hpp"
#include "rubicon/scenes/replay.hpp"

namespace rubicon::render {

struct Camera {
    Eigen::Vector3d eye{60, -60, 40};
    Eigen::Vector3d target{0, 0, 0};
    Eigen::Vector3d up{0, 0, 1};
    double fovDegrees = 45.0;         // vertical
    double near = 0.1, far = 2000.0;  // metres
};

// The box that holds every visible body's pieces now (site, robots, components), metres.
Eigen::AlignedBox3d sceneBounds(const scenes::ReplayHeader& header, const scenes::ReplayState& state);

// From above and from the side `from` points to (x east, y north; the south-west by default),
// the whole box in view at this aspect (width / height).
Camera overviewCamera(const Eigen::AlignedBox3d& bounds, double aspect, const Eigen::Vector2d& from = Eigen::Vector2d(-1, -1));
// From a robot part's frame (a crane's cab), looking along its X axis and a little down.
Camera operatorCamera(const engine::Pose& cab);
// Looking at a point (the carried load) from a fixed offset beside and above it, from the side
// `from` points to (the south-west by default).
Camera followCamera(const Eigen::Vector3d& load, double distance = 25.0, const Eigen::Vector2d& from = Eigen::Vector2d(-1, -1));

// The site-to-eye transform (OpenGL's convention: the eye looks down its -Z) and the perspective
// projection at this aspect (width / height): what the renderer draws with and project() uses.
Eigen::Matrix4d viewMatrix(const Camera& camera);
Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect);

// Where a point of the site appears in a width x height picture (pixels from the top-left), or
// nothing when it is behind the eye or outside the picture: what tests check pixels with.
std::optional<Eigen::Vector2d> project(const Camera& camera, int width, int height, const Eigen::Vector3d& point);

}  // namespace rubicon::render
