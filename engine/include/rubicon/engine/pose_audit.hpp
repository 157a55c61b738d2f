#pragma once
// The audit of recorded poses: bodies that move by keyframes (a replay's frames, say), re-checked
// at fine sub-steps with discrete overlap tests (GJK/EPA over the audits' spatial grid). It needs
// no robot model and no committed steps: only each body's shape and where it was when. Between
// two keyframes a rigid body moves by screw motion (constant twist: a turn about one fixed axis
// and a slide along it), which is exact for a step of one revolute or one prismatic joint; a rope
// end moves with the part that carries it, or on a straight line (docs/audit.md).

#include <functional>
#include <string>
#include <vector>

#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/shapes.hpp"

namespace rubicon::engine {

// A rigid body reaches `pose` at `end`, moving from where the previous key left it during
// [start, end] (standing still before `start`). start == end: it is there at once (it jumped: a
// component delivered, a body's first pose). Times in seconds.
struct PoseKey {
    double start = 0.0, end = 0.0;
    Pose pose = Pose::Identity();
};

// A rope's two ends reach `from` and `to` at `end`, moving during [start, end].
struct RopeKey {
    double start = 0.0, end = 0.0;
    Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
};

// Where a component is on the site, from `from` until `to`: standing (carrier empty), or carried
// by the robot whose group is `carrier`. `task` is the task it is there for.
struct Presence {
    double from = 0.0, to = 0.0;
    std::string carrier;
    std::string task;
};

struct AuditedBody {
    enum class Kind : std::uint8_t { robot_part, rope, component, site };
    std::string name;   // "crane-1 jib", "W-1-01-A"
    std::string group;  // the robot's id for its parts and ropes; the component's or site object's own
    Kind kind = Kind::robot_part;
    std::vector<ShapePiece> pieces;  // in the body's frame (ropes: none)
    double ropeRadius = 0.0;         // ropes, metres
    std::vector<PoseKey> keys;       // rigid bodies, in time order; before the first key, at its pose
    std::vector<RopeKey> ropeKeys;   // ropes, in time order
    // Components: when and how they are on the site (in time order, not overlapping); absent
    // otherwise. Robot parts, ropes and site bodies are always there.
    std::vector<Presence> presence;
};

// A robot's task, from its start to its end: what a finding of that robot's bodies is part of.
struct TaskSpan {
    std::string task;
    std::string group;  // the robot
    double start = 0.0, end = 0.0;
};

struct PoseAuditInput {
    std::vector<AuditedBody> bodies;
    std::vector<TaskSpan> tasks;
};

// One contact episode of a moving body with another: from the first sample that finds them
// deeper than the tolerance to the first that does not, with the deepest depth and its time.
struct PoseAuditFinding {
    std::string task;  // the task of the moving body (or of the other, where the moving one has none); may be ""
    double time = 0.0;
    std::string body, other;
    double depth = 0.0;  // metres
};

struct PoseAuditReport {
    std::vector<PoseAuditFinding> findings;  // by time
    std::size_t intervals = 0;               // spans between two moments at which something moved
    std::size_t samples = 0;                 // moments checked
    std::size_t pairTests = 0;               // GJK/EPA tests run
    double deepest = 0.0;                    // deepest overlap seen, even within the tolerance, metres
    std::size_t coarse = 0;                  // intervals that would have needed more than kMaxSamplesPerInterval
    bool clean() const { return findings.empty(); }
};

// An interval is sampled at most this often (a doctored pose far away would ask for billions); one
// that would need more counts as `coarse`.
inline constexpr std::size_t kMaxSamplesPerInterval = 100000;

// What is tested against what, at each sample: a robot's parts and ropes against the site,
// standing components and every other robot's parts, ropes and load; a carried component against
// all of those but its own robot (the step check leaves a robot's own objects out too); a
// standing component against the site and other components. Parts of one robot are never tested
// against each other, nor site bodies against each other. Only what moved (or appeared, or was
// taken up or set down) at a sample is tested there; at the first moment, everything.
// `progress(done, total)` is called now and then with times (seconds); it may throw to stop.
PoseAuditReport auditPoses(const PoseAuditInput& input, const AuditSettings& settings = {}, const std::function<void(double, double)>& progress = {});

// Screw motion from `from` to `to` (both site-frame poses) at fraction f: T(f) = exp(f log(to
// from^-1)) from, a turn about one fixed axis with a slide along it.
Pose screwInterpolate(const Pose& from, const Pose& to, double f);

}  // namespace rubicon::engine
