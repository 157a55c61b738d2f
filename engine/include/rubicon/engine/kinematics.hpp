#pragma once
// Forward kinematics: from control-parameter values to the pose of every frame and part.
// U_B is the base frame in the universal frame, B_T the tool in the base, T_O a carried object
// in the tool; the object in the world is U_O = U_B * B_T * T_O.

#include <Eigen/Geometry>
#include <span>

#include "rubicon/engine/robot_model.hpp"

namespace rubicon::engine {

using Pose = Eigen::Isometry3d;

// Fills the slot block expressions read: values, initial values, and all step variables zero.
void fillSlots(const RobotModel& model, std::span<const double> values, std::span<double> slots);

// Poses of every frame in the universal frame. `placement` puts the robot on the site (its base
// chain is applied after it); `out` must hold model.frames().size() poses.
void computeFramePoses(const RobotModel& model, const Pose& placement, std::span<const double> values, std::span<Pose> out);

// The same, recomputing only the frames in `moved` (bit per frame) and copying the others from
// `current`: what a step cannot move stays where it is.
void updateFramePoses(const RobotModel& model, const Pose& placement, std::span<const double> values, std::span<const Pose> current,
                      std::uint64_t moved, std::span<Pose> out);

// U_B and B_T from the frame poses.
inline Pose universalToBase(std::span<const Pose> frames) { return frames[RobotModel::baseFrame]; }
inline Pose baseToTool(std::span<const Pose> frames) {
    return frames[RobotModel::baseFrame].inverse(Eigen::Isometry) * frames[RobotModel::toolFrame];
}
// U_O = U_B * B_T * T_O.
inline Pose universalToObject(const Pose& universalBase, const Pose& baseTool, const Pose& toolObject) {
    return universalBase * baseTool * toolObject;
}

// The horizontal distance from the base frame's Z axis to the tool origin: a crane's radius.
double toolRadius(std::span<const Pose> frames);

// The pose of a rigid part's pieces, given the frame poses.
inline Pose partPose(const PartSpec& part, std::span<const Pose> frames) { return frames[part.frame] * part.offset; }

// A rope between two frame origins: a cylinder pose (axis along local Z, centred) and its length.
struct RopeGeometry {
    Pose pose = Pose::Identity();
    double length = 0.0;
};
RopeGeometry ropeGeometry(const RopeSpan& rope, std::span<const Pose> frames);
double ropeLength(const RopeSpan& rope, std::span<const Pose> frames);
// The pose of a centred cylinder (axis along local Z) at `centre` with its axis along `direction`.
Pose cylinderAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& direction);

}  // namespace rubicon::engine
