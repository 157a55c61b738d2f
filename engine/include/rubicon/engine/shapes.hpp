#pragma once
// Convex shapes, in SI, described without reference to Bullet. Everything rubicon collides is
// convex: boxes, cylinders and convex hulls (non-convex meshes are split into hulls on loading).

#include <Eigen/Geometry>
#include <cstdint>
#include <variant>
#include <vector>

namespace rubicon::engine {

// A box centred on its frame; halfExtents in metres.
struct BoxShape {
    Eigen::Vector3d halfExtents = Eigen::Vector3d::Zero();
};

// A cylinder centred on its frame with its axis along local Z; metres.
struct CylinderShape {
    double radius = 0.0;
    double halfLength = 0.0;
};

// The convex hull of a point cloud given in the frame, metres.
struct ConvexHullShape {
    std::vector<Eigen::Vector3d> points;
};

using ConvexShape = std::variant<BoxShape, CylinderShape, ConvexHullShape>;

// A convex shape placed in a body's frame. Bodies made of several pieces (a mesh split into
// hulls, a pallet of runners and deck) keep each piece as its own collision object.
struct ShapePiece {
    ConvexShape shape;
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
};

// A body (a component, a robot's part) has at most this many convex pieces: each is swept on its
// own in every step, so a body of thousands makes every step slow (docs/reliability.md, "Bounds").
inline constexpr std::size_t kMaxPiecesPerBody = 1000;

// Volume in cubic metres (the hull's volume for a point cloud).
double volume(const ConvexShape& shape);
// Distance from the frame origin to the farthest point of the shape, metres.
double boundingRadius(const ConvexShape& shape);
// The same shape with every face moved inward by `inset` metres where the shape allows it
// (hulls shrink towards their centroid; see docs/collision.md).
ConvexShape shrunk(const ConvexShape& shape, double inset);
// The same shape grown outward by `outset` metres (hulls: scaled about their centroid).
ConvexShape grown(const ConvexShape& shape, double outset);

// A triangle mesh kept for drawing (the collision side uses its convex parts).
struct TriangleMesh {
    std::vector<Eigen::Vector3f> positions;  // metres
    std::vector<std::uint32_t> indices;      // three per triangle
    std::size_t triangleCount() const { return indices.size() / 3; }
};

// An RGB colour, each channel 0..1.
struct Colour {
    float r = 0.7f, g = 0.7f, b = 0.7f;
};

}  // namespace rubicon::engine
