#pragma once
// The collision world: static obstacles and the robots moving among them, on Bullet. Bullet
// stays behind this header; callers hold value ids, never Bullet pointers. One world is used by
// one thread at a time (Debian's Bullet is not built thread-safe): give each thread its own.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/shapes.hpp"
#include "rubicon/engine/swept_volume.hpp"

namespace rubicon::engine {

struct ObstacleId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;
    friend bool operator==(const ObstacleId&, const ObstacleId&) = default;
};
struct RobotId {
    std::uint32_t index = 0;
    std::uint32_t generation = 0;
    friend bool operator==(const RobotId&, const RobotId&) = default;
};

enum class ObstacleKind : std::uint8_t {
    ground,     // the surface vehicles stand on
    site,       // trucks, storage racks, site offices, anything fixed
    component,  // a placed building component
    keep_out,   // a volume loads must not enter (robot parts may)
};

// A static obstacle. Each piece becomes its own Bullet rigid body with mass from its volume and
// the density (0 for massless site objects).
struct ObstacleSpec {
    std::string name;
    ObstacleKind kind = ObstacleKind::site;
    std::vector<ShapePiece> pieces;
    Pose pose = Pose::Identity();
    double density = 0.0;  // kg/m^3
    // A keep-out zone where this robot's own crew works is no obstacle for that robot.
    std::optional<RobotId> exempt;
};

// A load carried by a robot: its shape in the object frame and T_O, the object frame in the tool
// (load-attachment) frame.
struct CarriedLoad {
    std::string name;
    std::vector<ShapePiece> pieces;
    Pose toolToObject = Pose::Identity();
    double mass = 0.0;  // kg
};

struct WorldSettings {
    // Touching within this depth is resting contact (pick-up, placement), not collision.
    double restingTolerance = 0.005;
    // A sweep moves each piece along the chord between its poses; a step is split until no point
    // of a moving piece is farther than this from its true path (docs/collision.md).
    double chordTolerance = 0.001;
    // Bullet collision margin for boxes and cylinders (kept inside the shape: faces stay exact).
    double shapeMargin = 0.001;
    // A step needing more sweeps per piece than this is refused as too coarse.
    std::uint32_t maxSubsteps = 1024;
};

// How a step may touch things. Resting steps (lifting off and setting down) may touch and overlap
// by up to the resting tolerance; strict steps may not touch at all.
struct ContactPolicy {
    bool allowResting = false;
};

enum class StepOutcome : std::uint8_t {
    valid,           // no contact: the step may be committed
    outside_limits,  // a parameter would leave [minimum, maximum]
    contact,         // a sweep found contact on the way
    penetration,     // the end pose overlaps an obstacle deeper than allowed
    too_coarse,      // the step would need more sub-sweeps than WorldSettings::maxSubsteps
    over_capacity,   // the carried load would exceed the robot's capacity (load chart) where the step ends
};

// What a refused step would have touched.
enum class HitKind : std::uint8_t { none, ground, site, component, keep_out, robot };

struct StepVerdict {
    StepOutcome outcome = StepOutcome::valid;
    std::vector<double> values;           // the configuration after the step
    std::optional<LimitViolation> limit;  // for outside_limits
    std::string movingBody;               // the robot part or load that would touch
    std::string obstacle;                 // what it would touch
    HitKind hitKind = HitKind::none;      // what kind of thing that is (another robot or its load: robot)
    ObstacleId hitObstacle;               // when it is an obstacle
    std::optional<RobotId> hitRobot;      // when it is another robot (or the load it carries)
    double capacity = 0.0, radius = 0.0;  // over_capacity: the capacity (kg) at that radius (m)
    double fraction = 1.0;                // where along the step the contact is found, 0..1
    double depth = 0.0;                   // penetration depth at the end pose, metres
    std::uint32_t substeps = 1;           // sweeps per moving piece
    std::uint32_t sweeps = 0;             // convex sweeps done
    bool valid() const { return outcome == StepOutcome::valid; }
};

// A sentence for a verdict, e.g. "load 'W1' would hit 'wall' 42% into +tool.theta 1 deg".
std::string describe(const RobotModel& model, const MotionStep& step, const StepVerdict& verdict);
// "valid", "outside_limits", "contact", ... and "none", "ground", "site", ... as the outputs name them.
std::string_view name(StepOutcome outcome);
std::string_view name(HitKind kind);

// A contact between a robot's body and something else at one configuration.
struct BodyContact {
    std::string movingBody;
    std::string obstacle;
    double depth = 0.0;  // metres, positive when overlapping
};

class CollisionWorld {
public:
    explicit CollisionWorld(WorldSettings settings = {});
    ~CollisionWorld();
    CollisionWorld(const CollisionWorld&) = delete;
    CollisionWorld& operator=(const CollisionWorld&) = delete;

    const WorldSettings& settings() const;

    ObstacleId addObstacle(ObstacleSpec spec);
    void removeObstacle(ObstacleId id);
    bool contains(ObstacleId id) const;
    const ObstacleSpec& obstacle(ObstacleId id) const;
    double obstacleMass(ObstacleId id) const;  // kg, from volume and density
    std::vector<ObstacleId> obstacles() const;
    // The horizontal extent of the ground obstacles (what vehicles stand on), if there are any.
    std::optional<Eigen::AlignedBox2d> groundExtent() const;

    RobotId addRobot(std::string name, std::shared_ptr<const RobotModel> model, const Pose& placement, std::span<const double> values);
    const RobotModel& model(RobotId id) const;
    const std::string& robotName(RobotId id) const;
    const Pose& placement(RobotId id) const;
    std::span<const double> configuration(RobotId id) const;
    std::span<const Pose> framePoses(RobotId id) const;
    // How many times the robot's bodies have moved or changed (a load taken, turned or let go):
    // while it stays the same, whatever the robot blocked, it still blocks.
    std::uint64_t bodyChanges(RobotId id) const;
    // Commits a configuration: moves the robot's bodies (and its load) there.
    void setConfiguration(RobotId id, std::span<const double> values);

    void attachLoad(RobotId id, CarriedLoad load);
    std::optional<CarriedLoad> detachLoad(RobotId id);
    const CarriedLoad* load(RobotId id) const;
    // U_O of the carried load at the current configuration.
    std::optional<Pose> loadPose(RobotId id) const;

    // Generate and test, the test half: sweeps every moving piece of the robot (and its load) over
    // the step from the current configuration, then checks the end pose. Commits nothing.
    StepVerdict checkStep(RobotId id, const MotionStep& step, ContactPolicy policy) const;
    // The same from another configuration of the robot (a planner's), everything else where it is
    // now. The robot's own bodies, at its committed configuration, are not obstacles to it.
    StepVerdict checkStepFrom(RobotId id, std::span<const double> from, const MotionStep& step, ContactPolicy policy) const;
    // Whether the robot (and its load) could stand at `values`: its limits, its load chart, and its
    // bodies against everything else, as a step's end pose is checked. Commits nothing.
    StepVerdict checkConfiguration(RobotId id, std::span<const double> values, ContactPolicy policy) const;

    // The same test for a crew turning (or shifting) the carried load on the hook: sweeps the load
    // from its current T_O to `toolToObject`, the robot standing still. Commits nothing.
    StepVerdict checkLoadTurn(RobotId id, const Pose& toolToObject, ContactPolicy policy) const;
    // Commits a new T_O for the carried load.
    void setLoadOffset(RobotId id, const Pose& toolToObject);

    // Where the robot's moving pieces (its ropes and load included) pass over the step from its
    // current configuration: what another robot moving at the same time must keep out of
    // (swept_volume.hpp). Checks nothing.
    SweptVolume sweptVolume(RobotId id, const MotionStep& step) const;
    // The same for the crew turning the carried load to `toolToObject`.
    SweptVolume loadTurnVolume(RobotId id, const Pose& toolToObject) const;

    // What a body would overlap, deeper than `minimumDepth`, among the obstacles (not robots):
    // whether a component's placement is free. Names of the obstacles, deepest first.
    std::vector<BodyContact> obstacleOverlaps(const ObstacleSpec& body, double minimumDepth) const;

    // Discrete check: every contact (touching or overlapping) of the robot's bodies with anything
    // else at `values`, deepest first, where the depth is at least `minimumDepth` metres.
    std::vector<BodyContact> contactsAt(RobotId id, std::span<const double> values, double minimumDepth) const;

    // Sweeps done and their cost, for profiles and benchmarks.
    struct Statistics {
        std::uint64_t stepsChecked = 0;
        std::uint64_t stepsValid = 0;
        std::uint64_t sweeps = 0;
        std::uint64_t contactTests = 0;
    };
    const Statistics& statistics() const;

    struct Impl;  // Bullet-side state, engine-internal
    // The Bullet-side state, for the engine's own benchmarks (engine/src/world_impl.hpp).
    Impl& internals() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubicon::engine
