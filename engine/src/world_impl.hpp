#pragma once
// Engine-internal: the Bullet-side state behind CollisionWorld.

#include <functional>
#include <memory>
#include <queue>
#include <string>
#include <vector>

#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "bullet_bridge.hpp"
#include "rubicon/engine/collision_world.hpp"

namespace rubicon::engine {

// One convex collision object of a robot: a piece of a part, of a rope, or of the carried load.
struct BodyPiece {
    std::string label;                      // "jib", "load 'W1'"
    std::unique_ptr<btConvexShape> exact;   // as described
    std::unique_ptr<btConvexShape> shrunk;  // inset by the resting tolerance, for resting steps
    // Grown by kGuardInflation, for strict steps: a face the piece touches and slides along then
    // lies strictly inside the sweep's broadphase box, so the end-pose check sees it.
    std::unique_ptr<btConvexShape> guarded;
    std::unique_ptr<btCollisionObject> object;  // in the world, so that others see it
    std::size_t part = 0;                       // index into the model's parts (unused for the load)
    bool isLoad = false;
    std::size_t frame = 0;           // the robot frame the piece is fixed in
    Pose offset = Pose::Identity();  // the piece's pose in that frame (part pose * piece pose, or T_O * piece pose)
    double radius = 0.0;             // bounding radius about the piece origin, metres
    bool onGround = false;
    const RopeSpan* rope = nullptr;  // for a rope: the span (its shape is rebuilt as it changes length)
    double ropeRadius = 0.0;
    int sweepMask = 0;                // groups this piece can collide with
    Pose current = Pose::Identity();  // world pose at the committed configuration (ropes: unused)
};

struct RobotSlot {
    std::string name;
    std::shared_ptr<const RobotModel> model;
    Pose placement = Pose::Identity();
    std::vector<double> values;
    std::vector<Pose> frames;
    std::vector<BodyPiece> pieces;      // parts, in file order
    std::vector<BodyPiece> loadPieces;  // the carried load's pieces
    std::optional<CarriedLoad> load;
    std::uint32_t generation = 0;
    bool alive = false;
    int owner = 0;                  // the user index its collision objects carry
    std::uint64_t bodyChanges = 0;  // CollisionWorld::bodyChanges
};

struct ObstacleSlot {
    ObstacleSpec spec;
    int exemptOwner = -1;  // the owner tag of a robot for which this obstacle is none (a crew's zone)
    std::vector<std::unique_ptr<btConvexShape>> shapes;
    std::vector<std::unique_ptr<btRigidBody>> bodies;
    double mass = 0.0;
    std::uint32_t generation = 0;
    bool alive = false;
};

// A piece that moves during the step being checked.
struct MovingPiece {
    const BodyPiece* piece = nullptr;
    double ropeLength = 0.0;     // ropes: the part that is rigid through the step
    std::uint32_t substeps = 1;  // sweeps needed for this piece
    std::size_t turnGroup = 0;   // pieces of one group turn alike (a robot frame; kMaxFrames: the load turning)
    bool hadCandidates = false;
};

// Owner tags carried in btCollisionObject::getUserIndex(): obstacles 0, robot slot i -> i + 1.
inline constexpr int kObstacleOwner = 0;

// Scratch space for checkStep, kept between calls to avoid allocation on the hot path.
struct StepScratch {
    std::vector<double> values;
    std::vector<Pose> endFrames, frames, fromFrames;
    std::vector<Pose> midPoses;  // the moving pieces half-way
    std::vector<MovingPiece> moving;
    std::vector<double> turnDeviation;  // per frame, radians; negative until computed
    std::vector<Pose> piecePoses;       // flattened [boundary][moving piece]
};

struct CollisionWorld::Impl {
    explicit Impl(WorldSettings s);
    ~Impl();

    WorldSettings settings;
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher;
    btNullPairCache pairCache;  // rubicon never asks for overlapping pairs, so none are kept
    mutable btDbvtBroadphase broadphase;
    // contactTest is not const in Bullet although it changes nothing rubicon can observe.
    mutable btCollisionWorld world;

    std::vector<std::unique_ptr<ObstacleSlot>> obstacles;
    // The slots of removed obstacles, lowest first: the next obstacle takes the lowest (a search
    // of every slot made placing 100,000 components take minutes).
    std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> freeObstacles;
    std::vector<std::unique_ptr<RobotSlot>> robots;
    mutable Statistics statistics;
    mutable StepScratch scratch;

    ObstacleSlot& obstacleSlot(ObstacleId id);
    const ObstacleSlot& obstacleSlot(ObstacleId id) const;
    RobotSlot& robotSlot(RobotId id);
    const RobotSlot& robotSlot(RobotId id) const;

    // Who a collision object belongs to, for messages: "wall" or "crane-2 jib".
    std::string labelOf(const btCollisionObject* object) const;
    // What kind of thing it is, and its obstacle id when it is one.
    HitKind kindOf(const btCollisionObject* object) const;
    std::optional<RobotId> robotIdOf(const btCollisionObject* object) const;
    ObstacleId obstacleIdOf(const btCollisionObject* object) const;
    // Whether a robot (by owner tag) passes through this object: its own parts and load, and
    // keep-out zones where its own crew works.
    bool ignores(int owner, const btCollisionObject* object) const {
        if (object->getUserIndex() == owner) return true;
        if (object->getUserIndex() != kObstacleOwner || !(object->getBroadphaseHandle()->m_collisionFilterGroup & bullet::kKeepOut)) return false;
        const auto index = static_cast<std::size_t>(object->getUserIndex2());
        return index < obstacles.size() && obstacles[index]->exemptOwner == owner;
    }

    // The world pose of a piece given the robot's frame poses (ropes: see ropePose).
    Pose piecePose(const RobotSlot& robot, const BodyPiece& piece, std::span<const Pose> frames) const;
    void moveBodies(RobotSlot& robot);
    void rebuildLoadPieces(RobotSlot& robot);
};

// T_O part of the way through a crew's turn of the load. The crew turns a hanging load about the
// hook, so the turn is a rotation about the tool's origin: an off-centre load's origin follows the
// arc about the hook, not the chord. What is left of the translation (nothing for an exact turn
// about the hook) is taken on a straight line.
inline Pose loadTurnOffset(const Pose& from, const Pose& to, double fraction) {
    const Eigen::Quaterniond whole(Eigen::Matrix3d(to.linear() * from.linear().transpose()));
    const Eigen::Matrix3d part = Eigen::Quaterniond::Identity().slerp(fraction, whole).toRotationMatrix();
    const Eigen::Vector3d residual = to.translation() - whole.toRotationMatrix() * from.translation();
    Pose p = Pose::Identity();
    p.linear() = part * from.linear();
    p.translation() = part * from.translation() + fraction * residual;
    return p;
}

// How much strict sweeps grow a piece (metres): far below every tolerance rubicon states.
inline constexpr double kGuardInflation = 1e-4;

}  // namespace rubicon::engine
