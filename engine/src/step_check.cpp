// Generate and test, the test half: sweeping a robot's moving pieces over one motion step.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>

#include "rubicon/engine/tolerances.hpp"
#include "world_impl.hpp"

namespace rubicon::engine {

using namespace bullet;

namespace {

// Contacts closer than this count as touching in a strict step.
constexpr double kStrictClearance = 1e-6;

// Skips what the moving robot ignores (its own objects, its crew's zones); counts what the
// broadphase offers.
struct SweepCallback : btCollisionWorld::ClosestConvexResultCallback {
    const CollisionWorld::Impl* world;
    int ignoredOwner;
    mutable int candidates = 0;
    SweepCallback(const CollisionWorld::Impl* w, int owner, int group, int mask)
        : ClosestConvexResultCallback(btVector3(0, 0, 0), btVector3(0, 0, 0)), world(w), ignoredOwner(owner) {
        m_collisionFilterGroup = group;
        m_collisionFilterMask = mask;
    }
    bool needsCollision(btBroadphaseProxy* proxy) const override {
        if (!ClosestConvexResultCallback::needsCollision(proxy)) return false;
        if (world->ignores(ignoredOwner, static_cast<const btCollisionObject*>(proxy->m_clientObject))) return false;
        ++candidates;
        return true;
    }
};

// Whether anything the moving robot does not ignore has a broadphase box meeting `min..max`: a
// straight sweep whose swept box meets nothing cannot hit anything, and Bullet's own sweep (which
// works out a turning velocity even for a piece that only slides) is not needed.
struct AnyCandidate : btBroadphaseAabbCallback {
    const CollisionWorld::Impl* world;
    int ignoredOwner, group, mask;
    bool found = false;
    AnyCandidate(const CollisionWorld::Impl* w, int owner, int g, int m) : world(w), ignoredOwner(owner), group(g), mask(m) {}
    bool process(const btBroadphaseProxy* proxy) override {
        if (found || !(proxy->m_collisionFilterGroup & mask) || !(group & proxy->m_collisionFilterMask)) return true;
        found = !world->ignores(ignoredOwner, static_cast<const btCollisionObject*>(proxy->m_clientObject));
        return true;
    }
};

// Records the deepest contact of a probe object with anything not owned by the robot.
struct ContactCallback : btCollisionWorld::ContactResultCallback {
    const CollisionWorld::Impl* world;
    int ignoredOwner;
    const btCollisionObject* probe;
    // (owner, index, kind) -> the object and its smallest signed distance; keyed by ids, not
    // addresses, so that the order of reports is the same on every run.
    std::map<std::tuple<int, int, int>, std::pair<const btCollisionObject*, double>> closest;
    ContactCallback(const CollisionWorld::Impl* w, int owner, const btCollisionObject* p, int group, int mask, double threshold)
        : world(w), ignoredOwner(owner), probe(p) {
        m_collisionFilterGroup = group;
        m_collisionFilterMask = mask;
        m_closestDistanceThreshold = threshold;
    }
    bool needsCollision(btBroadphaseProxy* proxy) const override {
        if (!ContactResultCallback::needsCollision(proxy)) return false;
        return !world->ignores(ignoredOwner, static_cast<const btCollisionObject*>(proxy->m_clientObject));
    }
    btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper* a, int, int, const btCollisionObjectWrapper* b, int,
                             int) override {
        const btCollisionObject* other = a->getCollisionObject() == probe ? b->getCollisionObject() : a->getCollisionObject();
        const auto key = std::make_tuple(other->getUserIndex(), other->getUserIndex2(), other->getUserIndex3());
        auto [it, inserted] = closest.emplace(key, std::make_pair(other, point.getDistance()));
        if (!inserted) it->second.second = std::min(it->second.second, point.getDistance());
        return 0;
    }
};

bool samePose(const Pose& a, const Pose& b) {
    return (a.translation() - b.translation()).squaredNorm() < tolerance::kSameSquared &&
        (a.linear() - b.linear()).squaredNorm() < tolerance::kSameSquared;
}

// A rope cut to `length` from its upper end, as a centred cylinder pose.
Pose ropeSweepPose(const RopeSpan& rope, std::span<const Pose> frames, double length) {
    const Eigen::Vector3d a = frames[rope.fromFrame].translation();
    const Eigen::Vector3d b = frames[rope.toFrame].translation();
    const double full = (b - a).norm();
    const Eigen::Vector3d down = full > tolerance::kSame ? Eigen::Vector3d((b - a) / full) : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
    return cylinderAlong(a + down * (0.5 * length), down);
}

}  // namespace

std::string_view name(StepOutcome outcome) {
    switch (outcome) {
        case StepOutcome::valid: return "valid";
        case StepOutcome::outside_limits: return "outside_limits";
        case StepOutcome::contact: return "contact";
        case StepOutcome::penetration: return "penetration";
        case StepOutcome::too_coarse: return "too_coarse";
        case StepOutcome::over_capacity: return "over_capacity";
    }
    return "?";
}

std::string_view name(HitKind kind) {
    switch (kind) {
        case HitKind::none: return "none";
        case HitKind::ground: return "ground";
        case HitKind::site: return "site";
        case HitKind::component: return "component";
        case HitKind::keep_out: return "keep_out";
        case HitKind::robot: return "robot";
    }
    return "?";
}

std::string describe(const RobotModel& model, const MotionStep& step, const StepVerdict& verdict) {
    const std::string what = describe(model, step);
    switch (verdict.outcome) {
        case StepOutcome::valid: return fmt::format("{} is free", what);
        case StepOutcome::outside_limits: return describe(model, *verdict.limit);
        case StepOutcome::contact:
            return fmt::format("{} would hit '{}' {:.0f}% into {}", verdict.movingBody, verdict.obstacle, 100.0 * verdict.fraction, what);
        case StepOutcome::penetration:
            return fmt::format("{} would end {:.1f} mm inside '{}' after {}", verdict.movingBody, 1000.0 * verdict.depth, verdict.obstacle, what);
        case StepOutcome::too_coarse:
            return fmt::format("{} turns too far in one step to sweep reliably ({} sub-steps needed)", what, verdict.substeps);
        case StepOutcome::over_capacity:
            return fmt::format("{} would exceed the capacity of {:.2f} t at {:.2f} m radius after {}", verdict.movingBody, verdict.capacity / 1000.0,
                               verdict.radius, what);
    }
    return what;
}

namespace {

// A sweep does not see an overlap it starts in, so the end pose is checked as well: each piece in
// scratch's moving list at its end pose (piecePoses[2 i + 1]; ropes from `endFrames`), against
// everything the robot does not pass through. A piece whose sweep met nothing in the broadphase
// cannot overlap anything where it ends, and is skipped. (A strict step sweeps slightly grown
// shapes, so that a face it touches is met in the broadphase too.)
// `guarded`: strict checks use the pieces grown by kGuardInflation, as strict sweeps do (Bullet's
// box-box test reports only touching and overlap, so the grown shape is how "within 0.1 mm" is
// seen), for a configuration that must be one the robot can leave by a strict step.
void checkEndPoses(const CollisionWorld::Impl& w, const RobotSlot& robot, std::span<const Pose> endFrames, ContactPolicy policy, StepVerdict& verdict,
                   bool guarded = false) {
    StepScratch& s = w.scratch;
    const std::size_t count = s.moving.size();
    const double tolerance = w.settings.restingTolerance;
    for (std::size_t i = 0; i < count; ++i) {
        const MovingPiece& m = s.moving[i];
        if (!m.hadCandidates) continue;
        std::optional<btCylinderShapeZ> ropeShapeHere;
        const bool grown = guarded && !policy.allowResting;
        const btConvexShape* shape = grown ? m.piece->guarded.get() : m.piece->exact.get();
        Pose end = s.piecePoses[2 * i + 1];
        if (m.piece->rope) {
            const RopeGeometry g = ropeGeometry(*m.piece->rope, endFrames);
            const double r = m.piece->ropeRadius + (grown ? kGuardInflation : 0.0);
            ropeShapeHere.emplace(btVector3(r, r, std::max(tolerance::kThinnestShape, 0.5 * g.length)));
            ropeShapeHere->setMargin(std::min(w.settings.shapeMargin, 0.5 * m.piece->ropeRadius));
            shape = &*ropeShapeHere;
            end = g.pose;
        }
        btCollisionObject probe;
        probe.setCollisionShape(const_cast<btConvexShape*>(shape));
        probe.setWorldTransform(toBt(end));
        const int group = m.piece->isLoad ? kLoad : kRobotPart;
        const int endMask = m.piece->sweepMask | (m.piece->onGround ? kGround : 0);
        ContactCallback callback(&w, robot.owner, &probe, group, endMask, policy.allowResting ? 0.0 : tolerance::kContactSlop);
        w.world.contactTest(&probe, callback);
        ++w.statistics.contactTests;
        for (const auto& [key, entry] : callback.closest) {
            const auto [other, distance] = entry;
            const bool ground = (other->getBroadphaseHandle()->m_collisionFilterGroup & kGround) != 0;
            const bool resting = policy.allowResting || (m.piece->onGround && ground);
            const bool refused = resting ? distance < -tolerance : distance < kStrictClearance;
            if (refused && (verdict.outcome != StepOutcome::penetration || -distance > verdict.depth)) {
                verdict.outcome = StepOutcome::penetration;
                verdict.depth = std::max(0.0, -distance);
                verdict.movingBody = m.piece->label;
                verdict.obstacle = w.labelOf(other);
                verdict.hitKind = w.kindOf(other);
                verdict.hitObstacle = w.obstacleIdOf(other);
                verdict.hitRobot = w.robotIdOf(other);
            }
        }
    }
}

// Sweeps the moving pieces listed in scratch (with their start and end poses), splitting curved
// motion, then checks the end poses. `posesAt(fraction, out)` gives every moving piece's pose at a
// fraction of the motion; `endFrames` are the robot's frames at the end (for ropes).
template <class PosesAt>
void sweepMoving(const CollisionWorld::Impl& w, const RobotSlot& robot, bool straight, PosesAt&& posesAt, std::span<const Pose> endFrames,
                 ContactPolicy policy, StepVerdict& verdict) {
    StepScratch& s = w.scratch;
    const std::size_t count = s.moving.size();

    // A sweep moves each piece's origin along the chord and turns it about that origin. Where the
    // true motion is curved (a slew), a piece is swept in parts until its chord stays within the
    // chord tolerance of the arc: the deviation of an arc falls with the square of the parts.
    std::uint32_t parts = 1;
    if (!straight) {
        s.midPoses.resize(count);
        posesAt(0.5, std::span<Pose>(s.midPoses));
        // Turning off the slerp between the end orientations, per turn group (a robot frame): every
        // piece of a group turns alike, and slerp commutes with a piece's fixed offset.
        s.turnDeviation.assign(kMaxFrames + 1, -1.0);
        auto turnDeviation = [](const Eigen::Matrix3d& r0, const Eigen::Matrix3d& r1, const Eigen::Matrix3d& rm) {
            Eigen::Quaterniond q0(r0), q1(r1), qm(rm);
            if (q0.dot(q1) < 0.0) q1.coeffs() = -q1.coeffs();
            const Eigen::Quaterniond half = Eigen::Quaterniond((q0.coeffs() + q1.coeffs()).normalized());  // slerp at 1/2
            const double d = std::min(1.0, std::abs(half.dot(qm)));
            return std::numbers::pi * std::sqrt(std::max(0.0, 1.0 - d * d));  // an upper bound of the angle between them
        };
        for (std::size_t i = 0; i < count; ++i) {
            MovingPiece& m = s.moving[i];
            const Pose& a = s.piecePoses[2 * i];
            const Pose& b = s.piecePoses[2 * i + 1];
            const Pose& mid = s.midPoses[i];
            const double offChord = (mid.translation() - 0.5 * (a.translation() + b.translation())).norm();
            double deviation = 0.0;  // how far the piece is, half-way, from where Bullet interpolates it
            if (m.piece->rope) {
                // A rope's turning is its axis swinging: compare the mid axis with the mean of the end axes.
                const Eigen::Vector3d halfway = (a.linear().col(2) + b.linear().col(2)).normalized();
                const double sine = halfway.cross(mid.linear().col(2)).norm();
                deviation = offChord + std::numbers::pi / 2 * std::min(1.0, sine) * 0.5 * m.ropeLength;
            } else {
                double& turn = s.turnDeviation[m.turnGroup];
                if (turn < 0.0) turn = turnDeviation(a.linear(), b.linear(), mid.linear());
                deviation = offChord + turn * m.piece->radius;
            }
            const double needed = std::ceil(std::sqrt(deviation / w.settings.chordTolerance) - tolerance::kWhole);
            if (needed > w.settings.maxSubsteps) {
                verdict.outcome = StepOutcome::too_coarse;
                verdict.substeps = static_cast<std::uint32_t>(std::min(needed, 1e9));
                return;
            }
            m.substeps = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(needed));
            parts = std::max(parts, m.substeps);
        }
    }
    verdict.substeps = parts;
    // Pieces that need splitting all use the largest count, so they share the poses computed at
    // each interior boundary; the others keep one sweep.
    const std::size_t interiorBase = s.piecePoses.size();
    if (parts > 1) {
        s.piecePoses.resize(interiorBase + (parts - 1) * count);
        for (std::size_t k = 1; k < parts; ++k)
            posesAt(static_cast<double>(k) / parts, std::span<Pose>(s.piecePoses).subspan(interiorBase + (k - 1) * count, count));
    }
    // The pose of moving piece i at boundary k of its own sweeps.
    auto boundary = [&](std::size_t i, std::uint32_t k) -> const Pose& {
        const MovingPiece& m = s.moving[i];
        if (k == 0) return s.piecePoses[2 * i];
        if (k == m.substeps) return s.piecePoses[2 * i + 1];
        return s.piecePoses[interiorBase + (k - 1) * count + i];
    };

    // Sweep every moving piece; keep the earliest contact.
    double earliest = std::numeric_limits<double>::infinity();
    const btCollisionObject* hitObject = nullptr;
    const BodyPiece* hitPiece = nullptr;
    for (std::size_t i = 0; i < count; ++i) {
        MovingPiece& m = s.moving[i];
        std::optional<btCylinderShapeZ> ropeShapeHere;
        const btConvexShape* shape = nullptr;
        if (m.piece->rope) {
            const double r =
                std::max(tolerance::kThinnestShape, m.piece->ropeRadius + (policy.allowResting ? -w.settings.restingTolerance : kGuardInflation));
            ropeShapeHere.emplace(btVector3(r, r, 0.5 * m.ropeLength));
            ropeShapeHere->setMargin(std::min(w.settings.shapeMargin, 0.5 * r));
            shape = &*ropeShapeHere;
        } else {
            shape = policy.allowResting ? m.piece->shrunk.get() : m.piece->guarded.get();
        }
        const int group = m.piece->isLoad ? kLoad : kRobotPart;
        for (std::uint32_t k = 0; k < m.substeps; ++k) {
            if (static_cast<double>(k) >= earliest * m.substeps) break;  // cannot beat the contact found
            const btTransform from = toBt(boundary(i, k)), to = toBt(boundary(i, k + 1));
            ++verdict.sweeps;
            if (straight) {
                // Sliding without turning, the piece stays inside the box around both its ends:
                // that box holds every box Bullet's sweep would look in.
                btVector3 lo, hi, endLo, endHi;
                shape->getAabb(from, lo, hi);
                shape->getAabb(to, endLo, endHi);
                lo.setMin(endLo);
                hi.setMax(endHi);
                AnyCandidate any(&w, robot.owner, group, m.piece->sweepMask);
                w.broadphase.aabbTest(lo, hi, any);
                if (!any.found) continue;
            }
            SweepCallback callback(&w, robot.owner, group, m.piece->sweepMask);
            w.world.convexSweepTest(shape, from, to, callback, 0.0);
            m.hadCandidates = m.hadCandidates || callback.candidates > 0;
            if (callback.hasHit()) {
                const double fraction = (k + callback.m_closestHitFraction) / m.substeps;
                if (fraction < earliest) {
                    earliest = fraction;
                    hitObject = callback.m_hitCollisionObject;
                    hitPiece = m.piece;
                }
                break;
            }
        }
    }
    w.statistics.sweeps += verdict.sweeps;
    if (hitObject) {
        verdict.outcome = StepOutcome::contact;
        verdict.fraction = earliest;
        verdict.movingBody = hitPiece->label;
        verdict.obstacle = w.labelOf(hitObject);
        verdict.hitKind = w.kindOf(hitObject);
        verdict.hitObstacle = w.obstacleIdOf(hitObject);
        verdict.hitRobot = w.robotIdOf(hitObject);
        return;
    }

    checkEndPoses(w, robot, endFrames, policy, verdict);
}

}  // namespace

StepVerdict CollisionWorld::checkStep(RobotId id, const MotionStep& step, ContactPolicy policy) const {
    return checkStepFrom(id, impl_->robotSlot(id).values, step, policy);
}

StepVerdict CollisionWorld::checkStepFrom(RobotId id, std::span<const double> from, const MotionStep& step, ContactPolicy policy) const {
    const Impl& w = *impl_;
    const RobotSlot& robot = w.robotSlot(id);
    const RobotModel& model = *robot.model;
    const std::size_t n = model.parameterCount();
    ++w.statistics.stepsChecked;

    StepVerdict verdict;
    verdict.values.resize(n);
    applyStep(model, from, step, verdict.values);
    if (auto violation = findLimitViolation(model, verdict.values)) {
        verdict.outcome = StepOutcome::outside_limits;
        verdict.limit = violation;
        return verdict;
    }

    StepScratch& s = w.scratch;
    const std::size_t frameCount = model.frames().size();
    // From the committed configuration the robot's frames and pieces' poses are known already;
    // from any other (a planner's), they are computed.
    const bool committed = std::equal(from.begin(), from.end(), robot.values.begin(), robot.values.end());
    std::span<const Pose> fromFrames(robot.frames);
    if (!committed) {
        s.fromFrames.resize(frameCount);
        computeFramePoses(model, robot.placement, from, s.fromFrames);
        fromFrames = s.fromFrames;
    }
    const std::uint64_t moved = model.stepEffect(step.parameter).movedFrames;
    s.endFrames.resize(frameCount);
    updateFramePoses(model, robot.placement, verdict.values, fromFrames, moved, s.endFrames);
    auto movesWith = [moved](std::size_t frame) { return ((moved >> frame) & 1u) != 0; };

    // A load may not go where the robot cannot hold it: the load chart at the step's end.
    if (robot.load && model.load()) {
        const double radius = toolRadius(s.endFrames);
        const double capacity = model.load()->capacityAt(radius);
        if (robot.load->mass > capacity + tolerance::kMass) {
            verdict.outcome = StepOutcome::over_capacity;
            verdict.capacity = capacity;
            verdict.radius = radius;
            verdict.movingBody = fmt::format("load '{}'", robot.load->name);
            return verdict;
        }
    }

    // Which pieces move, loads first (they are what most often touches something), with their
    // poses at both ends. A rope is swept for the length it keeps through the step: what it pays
    // out or takes in lies on the path of the hook below it, which is swept itself.
    s.moving.clear();
    s.piecePoses.clear();
    auto consider = [&](const BodyPiece& piece) {
        if (piece.rope ? !movesWith(piece.rope->fromFrame) && !movesWith(piece.rope->toFrame) : !movesWith(piece.frame)) return;
        MovingPiece m{&piece};
        m.turnGroup = piece.frame;
        Pose start, end;
        if (piece.rope) {
            m.ropeLength = std::min(ropeLength(*piece.rope, fromFrames), ropeLength(*piece.rope, s.endFrames));
            if (m.ropeLength < tolerance::kShortestRope) return;
            start = ropeSweepPose(*piece.rope, fromFrames, m.ropeLength);
            end = ropeSweepPose(*piece.rope, s.endFrames, m.ropeLength);
        } else {
            start = committed ? piece.current : w.piecePose(robot, piece, fromFrames);
            end = w.piecePose(robot, piece, s.endFrames);
        }
        if (samePose(start, end)) return;
        s.moving.push_back(m);
        s.piecePoses.push_back(start);
        s.piecePoses.push_back(end);
    };
    for (const BodyPiece& piece : robot.loadPieces) consider(piece);
    for (const BodyPiece& piece : robot.pieces) consider(piece);
    if (!s.moving.empty()) {
        auto posesAt = [&](double fraction, std::span<Pose> out) {
            s.frames.resize(frameCount);
            s.values.resize(n);
            MotionStep part = step;
            part.magnitude = step.magnitude * fraction;
            applyStep(model, from, part, s.values);
            updateFramePoses(model, robot.placement, s.values, fromFrames, moved, s.frames);
            for (std::size_t i = 0; i < s.moving.size(); ++i) {
                const MovingPiece& m = s.moving[i];
                out[i] = m.piece->rope ? ropeSweepPose(*m.piece->rope, s.frames, m.ropeLength) : w.piecePose(robot, *m.piece, s.frames);
            }
        };
        sweepMoving(w, robot, model.stepEffect(step.parameter).straight, posesAt, s.endFrames, policy, verdict);
    }
    if (verdict.outcome == StepOutcome::valid) ++w.statistics.stepsValid;
    return verdict;
}

StepVerdict CollisionWorld::checkConfiguration(RobotId id, std::span<const double> values, ContactPolicy policy) const {
    const Impl& w = *impl_;
    const RobotSlot& robot = w.robotSlot(id);
    const RobotModel& model = *robot.model;
    StepVerdict verdict;
    verdict.values.assign(values.begin(), values.end());
    if (auto violation = findLimitViolation(model, values)) {
        verdict.outcome = StepOutcome::outside_limits;
        verdict.limit = violation;
        return verdict;
    }
    StepScratch& s = w.scratch;
    s.endFrames.resize(model.frames().size());
    computeFramePoses(model, robot.placement, values, s.endFrames);
    if (robot.load && model.load()) {
        const double radius = toolRadius(s.endFrames);
        const double capacity = model.load()->capacityAt(radius);
        if (robot.load->mass > capacity + tolerance::kMass) {
            verdict.outcome = StepOutcome::over_capacity;
            verdict.capacity = capacity;
            verdict.radius = radius;
            verdict.movingBody = fmt::format("load '{}'", robot.load->name);
            return verdict;
        }
    }
    // Every piece that any step can move, where it would be (ropes from the frames), checked as a
    // step's end is. What no step moves (a crane's foundation and mast) is where the robot was
    // placed whatever the configuration.
    std::uint64_t movable = 0;
    for (std::size_t p = 0; p < model.parameterCount(); ++p) movable |= model.stepEffect(p).movedFrames;
    auto moves = [movable](std::size_t frame) { return ((movable >> frame) & 1u) != 0; };
    s.moving.clear();
    s.piecePoses.clear();
    auto add = [&](const BodyPiece& piece) {
        if (!piece.isLoad && (piece.rope ? !moves(piece.rope->fromFrame) && !moves(piece.rope->toFrame) : !moves(piece.frame))) return;
        MovingPiece m{&piece};
        m.hadCandidates = true;
        const Pose pose = piece.rope ? Pose::Identity() : w.piecePose(robot, piece, s.endFrames);
        s.moving.push_back(m);
        s.piecePoses.push_back(pose);
        s.piecePoses.push_back(pose);
    };
    for (const BodyPiece& piece : robot.loadPieces) add(piece);
    for (const BodyPiece& piece : robot.pieces) add(piece);
    // Strictly, as a strict step's grown shapes see it: a configuration the robot can leave by a
    // strict step.
    checkEndPoses(w, robot, s.endFrames, policy, verdict, /*guarded=*/true);
    return verdict;
}

StepVerdict CollisionWorld::checkLoadTurn(RobotId id, const Pose& toolToObject, ContactPolicy policy) const {
    const Impl& w = *impl_;
    const RobotSlot& robot = w.robotSlot(id);
    ++w.statistics.stepsChecked;
    StepVerdict verdict;
    verdict.values = robot.values;
    if (!robot.load) return verdict;
    StepScratch& s = w.scratch;
    const Pose& start = robot.load->toolToObject;
    const Eigen::Quaterniond q0(start.linear()), q1(toolToObject.linear());
    auto offsetAt = [&](double fraction) { return loadTurnOffset(start, toolToObject, fraction); };
    const Pose& loadFrame = robot.frames[robot.model->load()->frame];
    s.moving.clear();
    s.piecePoses.clear();
    for (std::size_t i = 0; i < robot.loadPieces.size(); ++i) {
        const BodyPiece& piece = robot.loadPieces[i];
        MovingPiece m{&piece};
        m.turnGroup = kMaxFrames;
        const Pose end = loadFrame * toolToObject * robot.load->pieces[i].offset;
        if (samePose(piece.current, end)) continue;
        s.moving.push_back(m);
        s.piecePoses.push_back(piece.current);
        s.piecePoses.push_back(end);
    }
    if (!s.moving.empty()) {
        auto posesAt = [&](double fraction, std::span<Pose> out) {
            const Pose offset = offsetAt(fraction);
            std::size_t k = 0;
            for (std::size_t i = 0; i < robot.loadPieces.size() && k < s.moving.size(); ++i)
                if (s.moving[k].piece == &robot.loadPieces[i]) out[k++] = loadFrame * offset * robot.load->pieces[i].offset;
        };
        const bool turns = q0.angularDistance(q1) > tolerance::kSame;
        sweepMoving(w, robot, !turns, posesAt, robot.frames, policy, verdict);
    }
    if (verdict.outcome == StepOutcome::valid) ++w.statistics.stepsValid;
    return verdict;
}

std::vector<BodyContact> CollisionWorld::obstacleOverlaps(const ObstacleSpec& body, double minimumDepth) const {
    const Impl& w = *impl_;
    std::vector<BodyContact> found;
    for (const ShapePiece& piece : body.pieces) {
        std::unique_ptr<btConvexShape> shape = makeShape(piece.shape, w.settings.shapeMargin);
        btCollisionObject probe;
        probe.setCollisionShape(shape.get());
        probe.setWorldTransform(toBt(body.pose * piece.offset));
        ContactCallback callback(&w, -1, &probe, kComponent, kGround | kSite | kComponent, tolerance::kContactSlop);
        w.world.contactTest(&probe, callback);
        for (const auto& [key, entry] : callback.closest)
            if (-entry.second > minimumDepth) found.push_back({body.name, w.labelOf(entry.first), -entry.second});
    }
    std::sort(found.begin(), found.end(), [](const BodyContact& a, const BodyContact& b) {
        if (a.depth != b.depth) return a.depth > b.depth;
        return a.obstacle < b.obstacle;
    });
    return found;
}

std::vector<BodyContact> CollisionWorld::contactsAt(RobotId id, std::span<const double> values, double minimumDepth) const {
    const Impl& w = *impl_;
    const RobotSlot& robot = w.robotSlot(id);
    std::vector<Pose> frames(robot.model->frames().size());
    computeFramePoses(*robot.model, robot.placement, values, frames);
    std::vector<BodyContact> found;
    auto check = [&](const BodyPiece& piece) {
        std::unique_ptr<btConvexShape> ropeShapeHere;
        const btConvexShape* shape = piece.exact.get();
        Pose pose;
        if (piece.rope) {
            RopeGeometry g = ropeGeometry(*piece.rope, frames);
            ropeShapeHere = makeShape(CylinderShape{piece.ropeRadius, 0.5 * g.length}, w.settings.shapeMargin);
            shape = ropeShapeHere.get();
            pose = g.pose;
        } else {
            pose = w.piecePose(robot, piece, frames);
        }
        btCollisionObject probe;
        probe.setCollisionShape(const_cast<btConvexShape*>(shape));
        probe.setWorldTransform(toBt(pose));
        const int group = piece.isLoad ? kLoad : kRobotPart;
        const int mask = piece.sweepMask | (piece.onGround ? kGround : 0);
        ContactCallback callback(&w, robot.owner, &probe, group, mask, tolerance::kContactSlop);
        w.world.contactTest(&probe, callback);
        ++w.statistics.contactTests;
        for (const auto& [key, entry] : callback.closest)
            if (-entry.second >= minimumDepth) found.push_back({piece.label, w.labelOf(entry.first), -entry.second});
    };
    for (const BodyPiece& piece : robot.loadPieces) check(piece);
    for (const BodyPiece& piece : robot.pieces) check(piece);
    std::sort(found.begin(), found.end(), [](const BodyContact& a, const BodyContact& b) {
        if (a.depth != b.depth) return a.depth > b.depth;
        if (a.movingBody != b.movingBody) return a.movingBody < b.movingBody;
        return a.obstacle < b.obstacle;
    });
    return found;
}

}  // namespace rubicon::engine
