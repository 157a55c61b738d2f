#pragma once
// Engine-internal: what the audits share. Bounds of shapes computed here rather than asked of
// Bullet, and a robot's bodies (rigid pieces, ropes, carried loads) placed from its frames.

#include <memory>
#include <string>
#include <vector>

#include "bullet_bridge.hpp"
#include "rubicon/engine/audit.hpp"

namespace rubicon::engine::audit_detail {

// Shapes are made with this margin: small against the tolerance.
constexpr double kAuditMargin = 1e-4;

struct Aabb {
    Eigen::Vector3d min = Eigen::Vector3d::Constant(1e300);
    Eigen::Vector3d max = Eigen::Vector3d::Constant(-1e300);
    bool overlaps(const Aabb& o) const { return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all(); }
    // The distance between the boxes: no more than between anything inside them.
    double gap(const Aabb& o) const {
        const Eigen::Vector3d apart = (o.min - max).cwiseMax(min - o.max).cwiseMax(0.0);
        return apart.norm();
    }
};

Aabb boundsOf(const ConvexShape& shape, const Pose& pose);

struct AuditShape {
    ConvexShape description;
    std::unique_ptr<btConvexShape> shape;
    Pose pose;  // for obstacles: world pose; for bodies: offset in the part or object frame
    Aabb bounds;
    std::string label;
    std::size_t fromStep = 0;  // obstacles: present from this step on
};

struct Body {
    AuditShape shape;
    const PartSpec* part = nullptr;  // null for a load's piece
    double radius = 0.0;             // of the piece about its frame's origin
};

// A robot's bodies: its rigid pieces, its ropes, and the pieces of each load it carries.
struct RobotBodies {
    std::vector<Body> parts;
    std::vector<const PartSpec*> ropes;
    std::vector<std::vector<Body>> loads;  // by AuditTrack::loads
};
RobotBodies robotBodies(const AuditTrack& track, const std::string& labelPrefix = "");

// How far any point of the robot (and of load `loadIndex`, or none for -1) moves over a step from
// `from`: chord lengths of origins plus turning times radius, over the two halves of the step
// (which follows an arc within 1% for the steps rubicon takes), and 1% more.
double stepDisplacement(const AuditTrack& track, const RobotBodies& bodies, const AuditedStep& step, int loadIndex);

// A crew turning the load: T_O moves from one offset to the other (origin on a line, slerp).
Pose turnAt(const AuditedStep& step, double fraction);

}  // namespace rubicon::engine::audit_detail
