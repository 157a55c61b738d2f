#pragma once
// The independent audit: re-checks a committed trajectory at fine sub-steps with discrete
// overlap tests (GJK/EPA pair tests over its own spatial grid), not with the sweeps that
// validated it, and reports every penetration deeper than the tolerance. It shares only the
// robot's kinematics and the shape descriptions with the step validator.

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rubicon/engine/collision_world.hpp"

namespace rubicon::engine {

struct AuditedStep {
    enum class Kind : std::uint8_t { robot_step, load_turn };
    MotionStep step;
    std::vector<double> from;  // the configuration the step started from
    int load = -1;             // index into AuditTrack::loads of what was carried, or -1
    Kind kind = Kind::robot_step;
    // load_turn: the robot stands still at `from` while a crew turns the load from T_O to T_O.
    Pose turnFrom = Pose::Identity(), turnTo = Pose::Identity();
    // When the step was taken, in process time (seconds): auditBetween places robots in time by it.
    double start = 0.0, duration = 0.0;
};

// One robot's committed motion.
struct AuditTrack {
    std::string robot;
    std::shared_ptr<const RobotModel> model;
    Pose placement = Pose::Identity();
    std::vector<CarriedLoad> loads;
    std::vector<AuditedStep> steps;
};

struct AuditSettings {
    double tolerance = 0.005;    // penetrations deeper than this are reported, metres
    double resolution = 0.0025;  // no point moves farther than this between two samples, metres
};

struct AuditFinding {
    std::size_t step = 0;   // index into the track's steps
    double fraction = 0.0;  // where in the step
    std::string body;       // the robot's part or load
    std::string obstacle;
    double depth = 0.0;  // metres
    double time = 0.0;   // auditBetween: when, in process time (seconds)
};

struct AuditReport {
    std::vector<AuditFinding> findings;
    std::size_t samples = 0;    // configurations checked
    std::size_t pairTests = 0;  // GJK/EPA tests run
    double deepest = 0.0;       // deepest overlap seen, even within the tolerance
    bool clean() const { return findings.empty(); }
};

// An obstacle present from one step of the track on (a component placed during it).
struct AuditObstacle {
    ObstacleSpec spec;
    std::size_t fromStep = 0;
};

AuditReport audit(std::span<const AuditObstacle> obstacles, const AuditTrack& track, const AuditSettings& settings = {});
// Audits a track against obstacles present all the time.
AuditReport audit(std::span<const ObstacleSpec> obstacles, const AuditTrack& track, const AuditSettings& settings = {});

// Robots against each other: every robot's parts, ropes and carried load against every other
// robot's, where both are at the same moment of the run. Each track is one robot's committed
// motion over the whole run (its tasks' tracks joined, appendTrack), its steps in time order and
// timed (start, duration). Between two steps a robot stands where the first left it, holding
// the load both steps carry, if any; before its first step it stands where that step starts. The
// moments checked are chosen so that two bodies cannot come nearer than the resolution between
// them: from one moment to the next, no two robots together move farther than their bodies were
// apart (conservative advancement), so robots far apart cost few samples. A finding's `step` is
// the index into the first robot's steps (track `track`), `body` and `obstacle` name the robots.
struct BetweenFinding : AuditFinding {
    std::size_t track = 0, other = 0;  // indices into the tracks
};
struct BetweenReport {
    std::vector<BetweenFinding> findings;
    std::size_t samples = 0;    // moments checked
    std::size_t pairTests = 0;  // GJK tests run
    double nearest = 0.0;       // the least distance seen between two robots' bodies (negative: overlap), metres
    bool clean() const { return findings.empty(); }
};
BetweenReport auditBetween(std::span<const AuditTrack> tracks, const AuditSettings& settings = {});

// Adds `more` (the same robot's motion, later) to `into`: its steps after into's, its loads too.
void appendTrack(AuditTrack& into, const AuditTrack& more);

}  // namespace rubicon::engine
