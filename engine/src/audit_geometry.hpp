#pragma once
// Engine-internal: what the audits share. Bounds of shapes computed here rather than asked of
// Bullet, and a robot's bodies (rigid pieces, ropes, carried loads) placed from its frames.

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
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

// Obstacles bucketed by a uniform grid; the largest (the ground) are kept apart and always tested.
// The audit of a trajectory and the audit of a replay (pose_audit.cpp) look obstacles up in it.
class ObstacleGrid {
public:
    static constexpr double kCell = 4.0;
    explicit ObstacleGrid(const std::vector<AuditShape>& shapes) : shapes_(shapes), stamp_(shapes.size(), 0) {
        for (std::size_t i = 0; i < shapes.size(); ++i) {
            const auto [lo, hi] = cells(shapes[i].bounds);
            const double count = double(hi[0] - lo[0] + 1) * double(hi[1] - lo[1] + 1) * double(hi[2] - lo[2] + 1);
            if (count > 512) {
                large_.push_back(i);
                continue;
            }
            for (long x = lo[0]; x <= hi[0]; ++x)
                for (long y = lo[1]; y <= hi[1]; ++y)
                    for (long z = lo[2]; z <= hi[2]; ++z) grid_[key(x, y, z)].push_back(i);
            for (int k = 0; k < 3; ++k) {
                occupiedLo_[k] = std::min(occupiedLo_[k], lo[k]);
                occupiedHi_[k] = std::max(occupiedHi_[k], hi[k]);
            }
        }
    }
    template <class F>
    void forCandidates(const Aabb& query, F&& visit) {
        ++generation_;
        for (std::size_t i : large_)
            if (shapes_[i].bounds.overlaps(query)) visit(i);
        // Only the cells that hold something: a jib high above the building looks up none.
        auto [lo, hi] = cells(query);
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::max(lo[k], occupiedLo_[k]);
            hi[k] = std::min(hi[k], occupiedHi_[k]);
        }
        for (long x = lo[0]; x <= hi[0]; ++x)
            for (long y = lo[1]; y <= hi[1]; ++y)
                for (long z = lo[2]; z <= hi[2]; ++z) {
                    auto it = grid_.find(key(x, y, z));
                    if (it == grid_.end()) continue;
                    for (std::size_t i : it->second) {
                        if (stamp_[i] == generation_) continue;
                        stamp_[i] = generation_;
                        if (shapes_[i].bounds.overlaps(query)) visit(i);
                    }
                }
    }

private:
    static std::pair<std::array<long, 3>, std::array<long, 3>> cells(const Aabb& b) {
        std::array<long, 3> lo{}, hi{};
        for (int k = 0; k < 3; ++k) {
            lo[k] = static_cast<long>(std::floor(std::clamp(b.min[k], -1e7, 1e7) / kCell));
            hi[k] = static_cast<long>(std::floor(std::clamp(b.max[k], -1e7, 1e7) / kCell));
        }
        return {lo, hi};
    }
    static std::uint64_t key(long x, long y, long z) {
        auto u = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & 0x1FFFFFu; };
        return (u(x) << 42) | (u(y) << 21) | u(z);
    }
    const std::vector<AuditShape>& shapes_;
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> grid_;
    std::vector<std::size_t> large_;
    std::array<long, 3> occupiedLo_{LONG_MAX, LONG_MAX, LONG_MAX}, occupiedHi_{LONG_MIN, LONG_MIN, LONG_MIN};  // cells in use
    std::vector<std::uint64_t> stamp_;
    std::uint64_t generation_ = 0;
};

// A crew turning the load: T_O moves from one offset to the other (origin on a line, slerp).
Pose turnAt(const AuditedStep& step, double fraction);

}  // namespace rubicon::engine::audit_detail
