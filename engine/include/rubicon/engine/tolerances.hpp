#pragma once
// The tolerances rubicon compares with, by name: what each one means and why it is that size.
// Where a number is a threshold of one algorithm only (a solver's step, a search's budget), it
// is named where that algorithm is; the ones shared by several parts are here.

namespace rubicon::engine::tolerance {

// Two computed values that should be equal, equal to rounding (metres, radians, or unit-vector
// components of magnitude about 1): a difference this small is none. Far below anything a robot
// does (a nanometre is 1e-9), far above double rounding of site-sized numbers (1e-16 relative).
inline constexpr double kSame = 1e-12;
inline constexpr double kSameSquared = kSame * kSame;

// A parameter at its target (metres or radians): a command is done, the planner is at its goal,
// a displacement is along a line. A nanometre: what a step landing on its target leaves.
inline constexpr double kAtTarget = 1e-9;

// A count computed by division that is whole to rounding (ceil(x - kWhole) does not add one).
inline constexpr double kWhole = 1e-9;

// A load over a capacity by more than rounding (kilograms).
inline constexpr double kMass = 1e-9;

// A tool at its pick-up or placement: the inverse kinematics' own tolerance (metres, radians).
inline constexpr double kArrival = 1e-3;
inline constexpr double kArrivalAngle = 1.745e-3;  // 0.1 degree

// A rope shorter than this (metres) is not drawn or checked: the hook is at its sheave.
inline constexpr double kShortestRope = 1e-3;

// The least half-length of a shape made for a check (metres): Bullet's shapes need some length.
inline constexpr double kThinnestShape = 1e-4;

// A contact shallower than this (metres) is no contact, where resting contact is not allowed:
// Bullet's contact points report touching surfaces at about its margin's depth.
inline constexpr double kContactSlop = 1e-4;

// A unit vector this near another (component-wise, or an angle in radians) is the same
// direction: the hook's axis is vertical, a turn is none.
inline constexpr double kSameDirection = 1e-6;

}  // namespace rubicon::engine::tolerance
