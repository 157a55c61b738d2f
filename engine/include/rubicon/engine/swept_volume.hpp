#pragma once
// Where a step's moving bodies pass: a set of oriented boxes that together hold every point the
// robot's moving pieces (its ropes and its load included) occupy at any moment of the step. Two
// robots moving at the same time can meet only where their steps' volumes meet, so a simulation
// of several robots lets a step go ahead only while no other robot's step in progress has a
// volume it meets (docs/collision.md, "Robots moving at the same time").

#include <Eigen/Geometry>
#include <vector>

namespace rubicon::engine {

struct OrientedBox {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: the box's axes in the world
    Eigen::Vector3d halfExtents = Eigen::Vector3d::Zero();
    Eigen::AlignedBox3d bounds() const;
};

// Whether two oriented boxes overlap or touch (the separating-axis test over their 15 axes).
bool overlap(const OrientedBox& a, const OrientedBox& b);

struct SweptVolume {
    std::vector<OrientedBox> boxes;
    std::vector<Eigen::AlignedBox3d> boxBounds;  // each box's world bounds, for a quick rejection
    Eigen::AlignedBox3d bounds;                  // of them all (empty: nothing moves)

    void add(const OrientedBox& box);
    bool empty() const { return boxes.empty(); }
    // Whether any box of one overlaps any box of the other.
    bool meets(const SweptVolume& other) const;
};

}  // namespace rubicon::engine
