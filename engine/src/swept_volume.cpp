// Where a step's moving bodies pass (swept_volume.hpp): the boxes, their separating-axis test, and
// the volumes of a robot's step and of a crew's load turn.
#include "rubicon/engine/swept_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "rubicon/engine/tolerances.hpp"
#include "world_impl.hpp"

namespace rubicon::engine {

Eigen::AlignedBox3d OrientedBox::bounds() const {
    const Eigen::Vector3d reach = axes.cwiseAbs() * halfExtents;
    return {centre - reach, centre + reach};
}

bool overlap(const OrientedBox& a, const OrientedBox& b) {
    // Ericson, Real-Time Collision Detection, 4.4.1: b in a's frame, then each of the 15 axes.
    const Eigen::Matrix3d r = a.axes.transpose() * b.axes;
    const Eigen::Vector3d t = a.axes.transpose() * (b.centre - a.centre);
    const Eigen::Matrix3d absR = r.cwiseAbs().array() + tolerance::kSame;  // parallel edges: a cross axis of zero length
    const Eigen::Vector3d& ea = a.halfExtents;
    const Eigen::Vector3d& eb = b.halfExtents;
    for (int i = 0; i < 3; ++i)
        if (std::abs(t[i]) > ea[i] + eb.dot(absR.row(i))) return false;
    for (int j = 0; j < 3; ++j)
        if (std::abs(t.dot(r.col(j))) > ea.dot(absR.col(j)) + eb[j]) return false;
    for (int i = 0; i < 3; ++i) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; ++j) {
            const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            const double ra = ea[i1] * absR(i2, j) + ea[i2] * absR(i1, j);
            const double rb = eb[j1] * absR(i, j2) + eb[j2] * absR(i, j1);
            if (std::abs(t[i2] * r(i1, j) - t[i1] * r(i2, j)) > ra + rb) return false;
        }
    }
    return true;
}

void SweptVolume::add(const OrientedBox& box) {
    boxes.push_back(box);
    boxBounds.push_back(box.bounds());
    bounds.extend(boxBounds.back());
}

bool SweptVolume::meets(const SweptVolume& other) const {
    if (empty() || other.empty() || !bounds.intersects(other.bounds)) return false;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        if (!boxBounds[i].intersects(other.bounds)) continue;
        for (std::size_t j = 0; j < other.boxes.size(); ++j)
            if (boxBounds[i].intersects(other.boxBounds[j]) && overlap(boxes[i], other.boxes[j])) return true;
    }
    return false;
}

namespace {

// A moving piece reduced to points whose hull holds it: a rigid piece's box corners (its frame
// gives the boxes' axes), a rope's two ends (grown by its radius).
struct Tracked {
    const BodyPiece* piece = nullptr;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(), half = Eigen::Vector3d::Zero();  // rigid: the local box
};

// Where every tracked piece is at one moment of the motion.
struct Moment {
    std::vector<Eigen::Matrix3d> orientation;            // per tracked piece
    std::vector<std::array<Eigen::Vector3d, 8>> points;  // per tracked piece (ropes: the first two)
};

// Parts of a curved motion are chosen so that no point strays more than this from the chord of its
// part (it is then grown by that much): few boxes, none much larger than what they hold.
constexpr double kPartDeviation = 0.05;  // metres
constexpr std::uint32_t kMaxParts = 64;
// The half-way deviation bounds the whole of a part exactly for motion about one axis or along one
// line (what a step of one joint is); coupled rules may curve otherwise, hence the factor.
constexpr double kDeviationFactor = 2.0;
constexpr double kVolumeMargin = 1e-3;  // metres, on every box

void place(const std::vector<Tracked>& tracked, const std::function<Pose(const BodyPiece&)>& poseOf, std::span<const Pose> frames, Moment& out) {
    out.orientation.resize(tracked.size());
    out.points.resize(tracked.size());
    for (std::size_t i = 0; i < tracked.size(); ++i) {
        const BodyPiece& piece = *tracked[i].piece;
        if (piece.rope) {
            out.points[i][0] = frames[piece.rope->fromFrame].translation();
            out.points[i][1] = frames[piece.rope->toFrame].translation();
            continue;
        }
        const Pose pose = poseOf(piece);
        out.orientation[i] = pose.linear();
        for (int c = 0; c < 8; ++c) {
            const Eigen::Vector3d sign((c & 1) ? 1.0 : -1.0, (c & 2) ? 1.0 : -1.0, (c & 4) ? 1.0 : -1.0);
            out.points[i][c] = pose * (tracked[i].centre + sign.cwiseProduct(tracked[i].half));
        }
    }
}

std::size_t pointCount(const Tracked& t) { return t.piece->rope ? 2 : 8; }

// How far tracked piece i is, at `mid`, from the chords between `a` and `b`.
double deviation(const Tracked& t, std::size_t i, const Moment& a, const Moment& b, const Moment& mid) {
    double d = 0.0;
    for (std::size_t c = 0; c < pointCount(t); ++c) d = std::max(d, (mid.points[i][c] - 0.5 * (a.points[i][c] + b.points[i][c])).norm());
    return d;
}

// One box holding tracked piece i from moment a to moment b, grown by `grow`.
OrientedBox boxOver(const Tracked& t, std::size_t i, const Moment& a, const Moment& b, double grow) {
    OrientedBox box;
    if (t.piece->rope) {
        const Eigen::Vector3d along = a.points[i][1] - a.points[i][0];
        const Eigen::Vector3d z =
            along.norm() > tolerance::kAtTarget ? Eigen::Vector3d(along.normalized()) : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d x = z.unitOrthogonal();
        box.axes.col(0) = x;
        box.axes.col(1) = z.cross(x);
        box.axes.col(2) = z;
        grow += t.piece->ropeRadius;
    } else {
        box.axes = a.orientation[i];
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (const Moment* m : {&a, &b})
        for (std::size_t c = 0; c < pointCount(t); ++c) {
            const Eigen::Vector3d q = box.axes.transpose() * m->points[i][c];
            lo = lo.cwiseMin(q);
            hi = hi.cwiseMax(q);
        }
    box.centre = box.axes * (0.5 * (lo + hi));
    box.halfExtents = 0.5 * (hi - lo) + Eigen::Vector3d::Constant(grow + kVolumeMargin);
    return box;
}

// The volume of a motion: `at(fraction, moment)` places every tracked piece.
SweptVolume sweep(const std::vector<Tracked>& tracked, bool straight, const std::function<void(double, Moment&)>& at) {
    SweptVolume volume;
    if (tracked.empty()) return volume;
    Moment first, last, mid;
    at(0.0, first);
    at(1.0, last);
    std::uint32_t parts = 1;
    if (!straight) {
        at(0.5, mid);
        double worst = 0.0;
        for (std::size_t i = 0; i < tracked.size(); ++i) worst = std::max(worst, deviation(tracked[i], i, first, last, mid));
        parts = std::clamp<std::uint32_t>(static_cast<std::uint32_t>(std::ceil(std::sqrt(worst / kPartDeviation))), 1, kMaxParts);
    }
    if (parts == 1) {
        for (std::size_t i = 0; i < tracked.size(); ++i)
            volume.add(boxOver(tracked[i], i, first, last, straight ? 0.0 : kDeviationFactor * deviation(tracked[i], i, first, last, mid)));
        return volume;
    }
    Moment from = first, half, to;
    for (std::uint32_t k = 0; k < parts; ++k) {
        at((k + 0.5) / parts, half);
        if (k + 1 == parts) to = last;
        else at(static_cast<double>(k + 1) / parts, to);
        for (std::size_t i = 0; i < tracked.size(); ++i)
            volume.add(boxOver(tracked[i], i, from, to, kDeviationFactor * deviation(tracked[i], i, from, to, half)));
        std::swap(from, to);
    }
    return volume;
}

Tracked track(const BodyPiece& piece) {
    Tracked t{&piece};
    if (piece.rope) return t;
    btVector3 lo, hi;
    piece.exact->getAabb(btTransform::getIdentity(), lo, hi);
    t.centre = 0.5 * Eigen::Vector3d(lo.x() + hi.x(), lo.y() + hi.y(), lo.z() + hi.z());
    t.half = 0.5 * Eigen::Vector3d(hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z());
    return t;
}

}  // namespace

SweptVolume CollisionWorld::sweptVolume(RobotId id, const MotionStep& step) const {
    const Impl& w = *impl_;
    const RobotSlot& robot = w.robotSlot(id);
    const RobotModel& model = *robot.model;
    const std::uint64_t moved = model.stepEffect(step.parameter).movedFrames;
    auto movesWith = [moved](std::size_t frame) { return ((moved >> frame) & 1u) != 0; };
    std::vector<Tracked> tracked;
    for (const std::vector<BodyPiece>* pieces : {&robot.loadPieces, &robot.pieces})
        for (const BodyPiece& piece : *pieces)
            if (piece.rope ? movesWith(piece.rope->fromFrame) || movesWith(piece.rope->toFrame) : movesWith(piece.frame))
                tracked.push_back(track(piece));
    std::vector<double> values(model.parameterCount());
    std::vector<Pose> frames(model.frames().size());
    auto at = [&](double fraction, Moment& out) {
        MotionStep part = step;
        part.magnitude = step.magnitude * fraction;
        applyStep(model, robot.values, part, values);
        updateFramePoses(model, robot.placement, values, robot.frames, moved, frames);
        place(
            tracked, [&](const BodyPiece& piece) { return w.piecePose(robot, piece, frames); }, frames, out);
    };
    return sweep(tracked, model.stepEffect(step.parameter).straight, at);
}

SweptVolume CollisionWorld::loadTurnVolume(RobotId id, const Pose& toolToObject) const {
    const Impl& w = *impl_;
    const RobotSlot& robot = w.robotSlot(id);
    if (!robot.load) return {};
    std::vector<Tracked> tracked;
    for (const BodyPiece& piece : robot.loadPieces) tracked.push_back(track(piece));
    const Pose& loadFrame = robot.frames[robot.model->load()->frame];
    const Pose start = robot.load->toolToObject;
    auto at = [&](double fraction, Moment& out) {
        const Pose offset = loadTurnOffset(start, toolToObject, fraction);
        std::size_t k = 0;
        place(
            tracked, [&](const BodyPiece&) { return loadFrame * offset * robot.load->pieces[k++].offset; }, robot.frames, out);
    };
    const bool turns = Eigen::Quaterniond(start.linear()).angularDistance(Eigen::Quaterniond(toolToObject.linear())) > tolerance::kSame;
    return sweep(tracked, !turns, at);
}

}  // namespace rubicon::engine
