// Cameras: the viewing matrices, the presets, and where a site point lands in the picture.
#include "rubicon/render/camera.hpp"
#include "rubicon/engine/tolerances.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

namespace rubicon::render {

namespace {

// A horizontal direction this short (squared, metres squared) has none: look from a default side.
constexpr double kDegenerateSquared = 1e-18;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// From the target towards the eye: towards `side` (x, y) and `elevationDegrees` above the horizon.
Eigen::Vector3d fromSide(const Eigen::Vector2d& side, double elevationDegrees) {
    const double e = radians(elevationDegrees);
    const Eigen::Vector2d d = side.squaredNorm() > kDegenerateSquared ? side.normalized() : Eigen::Vector2d(-1, -1).normalized();
    return Eigen::Vector3d(std::cos(e) * d.x(), std::cos(e) * d.y(), std::sin(e));
}

void extendByShape(Eigen::AlignedBox3d& box, const engine::Pose& pose, const engine::ConvexShape& shape) {
    const auto corners = [&](const Eigen::Vector3d& half) {
        for (int i = 0; i < 8; ++i)
            box.extend(pose * Eigen::Vector3d((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : -half.z()));
    };
    if (const auto* b = std::get_if<engine::BoxShape>(&shape)) corners(b->halfExtents);
    else if (const auto* c = std::get_if<engine::CylinderShape>(&shape)) corners(Eigen::Vector3d(c->radius, c->radius, c->halfLength));
    else
        for (const Eigen::Vector3d& p : std::get<engine::ConvexHullShape>(shape).points) box.extend(pose * p);
}

}  // namespace

Eigen::AlignedBox3d sceneBounds(const scenes::ReplayHeader& header, const scenes::ReplayState& state) {
    Eigen::AlignedBox3d box;
    for (std::uint32_t b = 0; b < header.bodies.size(); ++b) {
        if (!state.visible(b)) continue;
        const scenes::ReplayBody& body = header.bodies[b];
        if (body.kind == scenes::ReplayBody::Kind::rope) {
            if (const scenes::RopePose* rope = state.rope(b)) {
                const Eigen::Vector3d r = Eigen::Vector3d::Constant(body.ropeRadius);
                for (const Eigen::Vector3d& end : {rope->from, rope->to}) {
                    box.extend(end - r);
                    box.extend(end + r);
                }
            }
            continue;
        }
        const engine::Pose& pose = state.pose(b);
        for (const engine::ShapePiece& piece : body.pieces) extendByShape(box, pose * piece.offset, piece.shape);
    }
    return box;
}

Eigen::Matrix4d viewMatrix(const Camera& camera) {
    const Eigen::Vector3d forward = (camera.target - camera.eye).normalized();
    Eigen::Vector3d right = forward.cross(camera.up);
    // Looking straight along `up`: any right angle to it will do.
    if (right.squaredNorm() < kDegenerateSquared) right = forward.unitOrthogonal();
    right.normalize();
    const Eigen::Vector3d up = right.cross(forward);
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<1, 3>(0, 0) = right.transpose();
    view.block<1, 3>(1, 0) = up.transpose();
    view.block<1, 3>(2, 0) = -forward.transpose();
    view(0, 3) = -right.dot(camera.eye);
    view(1, 3) = -up.dot(camera.eye);
    view(2, 3) = forward.dot(camera.eye);
    return view;
}

Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect) {
    const double f = 1.0 / std::tan(radians(camera.fovDegrees) / 2.0);
    const double n = camera.near, fa = camera.far;
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (fa + n) / (n - fa);
    p(2, 3) = 2.0 * fa * n / (n - fa);
    p(3, 2) = -1.0;
    return p;
}

Camera overviewCamera(const Eigen::AlignedBox3d& bounds, double aspect, const Eigen::Vector2d& from) {
    Camera camera;
    if (bounds.isEmpty()) return camera;
    camera.target = bounds.center();
    // Low enough that the horizon and a band of sky stay in the picture, as a person on a nearby
    // rooftop would see the site.
    const Eigen::Vector3d back = fromSide(from, 20.0);
    const Eigen::Vector3d forward = -back;
    const Eigen::Vector3d right = forward.cross(camera.up).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    // The nearest eye along `back` that sees every corner of the box inside a 5% border: a corner
    // at (x, y) across the view and z along it is in view from distance D when
    // |x| <= (D + z) tan(half width) and |y| <= (D + z) tan(half height).
    const double tanHeight = 0.95 * std::tan(radians(camera.fovDegrees) / 2.0);
    const double tanWidth = tanHeight * aspect;
    double distance = 0.0;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner = bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - camera.target;
        const double z = corner.dot(forward);
        distance = std::max({distance, std::abs(corner.dot(right)) / tanWidth - z, std::abs(corner.dot(up)) / tanHeight - z});
    }
    const double radius = bounds.diagonal().norm() / 2.0;
    distance = std::max({distance, 1.05 * radius, 1.0});
    camera.eye = camera.target + distance * back;
    camera.near = std::clamp(0.01 * distance, 0.1, 5.0);
    camera.far = std::max(2000.0, 4.0 * (distance + radius));
    return camera;
}

Camera operatorCamera(const engine::Pose& cab) {
    Camera camera;
    camera.eye = cab.translation();
    Eigen::Vector3d ahead = cab.linear().col(0);
    ahead.z() = 0.0;
    // A cab tipped on end has no horizontal ahead: look where its X points.
    ahead = ahead.squaredNorm() > engine::tolerance::kSame ? ahead.normalized() : cab.linear().col(0).normalized();
    const double down = radians(20.0);
    camera.target = camera.eye + 10.0 * (std::cos(down) * ahead - std::sin(down) * Eigen::Vector3d::UnitZ());
    camera.fovDegrees = 60.0;
    camera.near = 0.1;
    return camera;
}

Camera followCamera(const Eigen::Vector3d& load, double distance, const Eigen::Vector2d& from) {
    Camera camera;
    camera.target = load;
    camera.eye = load + distance * fromSide(from, 35.0);
    camera.near = std::clamp(0.01 * distance, 0.05, 1.0);
    return camera;
}

std::optional<Eigen::Vector2d> project(const Camera& camera, int width, int height, const Eigen::Vector3d& point) {
    const Eigen::Vector4d clip = projectionMatrix(camera, static_cast<double>(width) / height) * viewMatrix(camera) * point.homogeneous();
    if (clip.w() <= 0.0) return std::nullopt;
    const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
    if (std::abs(x) > 1.0 || std::abs(y) > 1.0) return std::nullopt;
    return Eigen::Vector2d((x + 1.0) / 2.0 * width, (1.0 - y) / 2.0 * height);
}

}  // namespace rubicon::render
