#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/tolerances.hpp"

#include <array>
#include <cmath>

namespace rubicon::engine {

void fillSlots(const RobotModel& model, std::span<const double> values, std::span<double> slots) {
    const std::size_t n = model.parameterCount();
    for (std::size_t i = 0; i < n; ++i) {
        slots[i] = values[i];
        slots[n + i] = model.parameter(i).initial;
        slots[2 * n + i] = 0.0;
    }
}

namespace {
// pose * elementary transform, written out: forward kinematics runs for every proposed step.
void applyElementary(Pose& pose, const ElementaryTransform& e, std::span<const double> slots) {
    using Kind = ElementaryTransform::Kind;
    if (e.kind == Kind::translate) {
        const Eigen::Vector3d t(e.arguments[0].evaluate(slots), e.arguments[1].evaluate(slots), e.arguments[2].evaluate(slots));
        pose.translation() += pose.linear() * t;
        return;
    }
    const double angle = e.arguments[0].evaluate(slots);
    if (angle == 0.0) return;
    const double c = std::cos(angle), s = std::sin(angle);
    auto r = pose.linear();
    // Right-multiplying by a rotation about one axis mixes the other two columns.
    const Eigen::Index a = e.kind == Kind::rotate_x ? 1 : e.kind == Kind::rotate_y ? 2 : 0;
    const Eigen::Index b = e.kind == Kind::rotate_x ? 2 : e.kind == Kind::rotate_y ? 0 : 1;
    const Eigen::Vector3d ca = r.col(a), cb = r.col(b);
    r.col(a) = c * ca + s * cb;
    r.col(b) = -s * ca + c * cb;
}
}  // namespace

void computeFramePoses(const RobotModel& model, const Pose& placement, std::span<const double> values, std::span<Pose> out) {
    std::array<double, 3 * kMaxParameters> slots{};
    fillSlots(model, values, slots);
    for (std::size_t index : model.frameOrder()) {
        const FrameSpec& frame = model.frames()[index];
        Pose pose = frame.parent ? out[*frame.parent] : placement;
        for (const ElementaryTransform& e : frame.chain) applyElementary(pose, e, slots);
        out[index] = pose;
    }
}

void updateFramePoses(const RobotModel& model, const Pose& placement, std::span<const double> values, std::span<const Pose> current,
                      std::uint64_t moved, std::span<Pose> out) {
    std::array<double, 3 * kMaxParameters> slots{};
    fillSlots(model, values, slots);
    for (std::size_t index : model.frameOrder()) {
        if (!((moved >> index) & 1u)) {
            out[index] = current[index];
            continue;
        }
        const FrameSpec& frame = model.frames()[index];
        Pose pose = frame.parent ? out[*frame.parent] : placement;
        for (const ElementaryTransform& e : frame.chain) applyElementary(pose, e, slots);
        out[index] = pose;
    }
}

double toolRadius(std::span<const Pose> frames) {
    Eigen::Vector3d tool = baseToTool(frames).translation();
    return std::hypot(tool.x(), tool.y());
}

double ropeLength(const RopeSpan& rope, std::span<const Pose> frames) {
    return (frames[rope.toFrame].translation() - frames[rope.fromFrame].translation()).norm();
}

Pose cylinderAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& direction) {
    // A cylinder is the same shape either way up: take its axis pointing up, never opposite to Z,
    // where turning Z onto it is ill-defined (and slow).
    Pose pose = Pose::Identity();
    pose.translation() = centre;
    const double length = direction.norm();
    if (length < tolerance::kSame) return pose;
    Eigen::Vector3d axis = direction / length;
    if (axis.z() < 0.0) axis = -axis;
    if ((axis - Eigen::Vector3d::UnitZ()).squaredNorm() > tolerance::kSameSquared)
        pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    return pose;
}

RopeGeometry ropeGeometry(const RopeSpan& rope, std::span<const Pose> frames) {
    const Eigen::Vector3d a = frames[rope.fromFrame].translation();
    const Eigen::Vector3d b = frames[rope.toFrame].translation();
    return RopeGeometry{cylinderAlong(0.5 * (a + b), b - a), (b - a).norm()};
}

}  // namespace rubicon::engine
