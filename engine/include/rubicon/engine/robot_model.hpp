#pragma once
// The immutable description of one robot type: what its robot file says, checked and compiled.
// Nothing here changes while a simulation runs; the configuration lives in the caller's state.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/expression.hpp"
#include "rubicon/engine/shapes.hpp"
#include "rubicon/engine/units.hpp"

namespace rubicon::engine {

// The paper's two robot transforms: U_B (base in the universal frame) and B_T (tool in the base).
enum class TransformId : std::uint8_t { base, tool };
// The six control-parameter kinds: translations along and rotations about X, Y, Z.
enum class Axis : std::uint8_t { x, y, z, psi, phi, theta };

std::string_view name(TransformId t);
std::string_view name(Axis a);
std::optional<Axis> axisFromName(std::string_view ascii);
inline bool isAngular(Axis a) { return a == Axis::psi || a == Axis::phi || a == Axis::theta; }

// One control parameter. Lengths in metres, angles in radians.
struct ParameterSpec {
    TransformId transform = TransformId::base;
    Axis axis = Axis::x;
    double initial = 0.0;
    double step = 0.0;  // one motion step's magnitude; 0 means the parameter is not driven by its own step
    double minimum = 0.0;
    double maximum = 0.0;
    SourceLocation where;

    std::string qualifiedName() const;  // "tool.theta"
    bool angular() const { return isAngular(axis); }
    bool steppable() const { return step > 0.0; }
};

// Expressions in rules and transforms read slots laid out as: the parameters' current values,
// then their initial values, then their step variables (p_step), each block `parameterCount` long.
struct SlotLayout {
    std::uint32_t parameterCount = 0;
    std::uint32_t value(std::size_t p) const { return static_cast<std::uint32_t>(p); }
    std::uint32_t initial(std::size_t p) const { return parameterCount + static_cast<std::uint32_t>(p); }
    std::uint32_t step(std::size_t p) const { return 2 * parameterCount + static_cast<std::uint32_t>(p); }
    std::uint32_t size() const { return 3 * parameterCount; }
};

// "p <- expression": the value of parameter `target` at t + dt from the slots at t.
struct MotionRule {
    std::size_t target = 0;
    Expression expression;
    std::string text;
    SourceLocation where;
};

// One factor of a frame's transform.
struct ElementaryTransform {
    enum class Kind : std::uint8_t { translate, rotate_x, rotate_y, rotate_z };
    Kind kind = Kind::translate;
    std::array<Expression, 3> arguments;  // translate uses all three; a rotation uses the first
};

// A named frame: its parent's pose times a product of elementary transforms.
struct FrameSpec {
    std::string name;
    std::optional<std::size_t> parent;  // none: the robot's placement on the site (universal frame)
    std::vector<ElementaryTransform> chain;
    SourceLocation where;
};

// A straight hoist rope between the origins of two frames (it changes length as the hook moves).
struct RopeSpan {
    std::size_t fromFrame = 0;
    std::size_t toFrame = 0;
    double radius = 0.0;
};

// A moving part of the robot: one or more convex pieces fixed in a frame, or a rope.
struct PartSpec {
    std::string name;
    std::size_t frame = 0;
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  // pose of the part in its frame
    std::vector<ShapePiece> pieces;                            // in the part's pose; empty for a rope
    std::optional<RopeSpan> rope;
    std::optional<TriangleMesh> renderMesh;  // original mesh when the part came from a file
    Colour colour;
    bool onGround = false;  // stands or rolls on the ground: touching it is not a collision
    SourceLocation where;
};

// A point of the crane's load chart: capacity (kg) at radius (m).
struct LoadChartPoint {
    double radius = 0.0;
    double capacity = 0.0;
};

// Where and how much the robot can carry.
struct LoadSpec {
    std::size_t frame = 1;              // the frame the load hangs from or sits on (normally the tool)
    double maximumMass = 0.0;           // kg
    std::vector<LoadChartPoint> chart;  // sorted by radius; empty: maximumMass everywhere
    // Hook block, slings, spreader (kg): hung from the tool with every load, so counted in what
    // each lift takes of the chart; a task plan may give a lift its own (docs/robot-files.md).
    double riggingMass = 0.0;
    SourceLocation where;

    // Capacity in kg at the given radius: linear between chart points, 0 beyond the chart,
    // never above maximumMass.
    double capacityAt(double radius) const;
};

// Everything a robot file says, before the engine derives its lookup tables.
// A named dimension of a robot type (a tower crane's height under the hook, its jib), as a task
// plan set it or at its default: docs/robot-files.md, "Dimensions".
struct DimensionValue {
    std::string name;
    double value = 0.0;                   // SI
    double minimum = 0.0, maximum = 0.0;  // the range the file allows
    units::Dimension dimension = units::length;
    bool setByPlan = false;
};

struct RobotDefinition {
    std::string name;
    std::string kind;
    std::string description;
    std::vector<std::string> sources;
    SourceLocation where;
    double timeStep = 0.25;  // seconds a full motion step takes
    std::vector<ParameterSpec> parameters;
    std::vector<MotionRule> rules;
    std::vector<FrameSpec> frames;  // frames[0] is "base" (U_B), frames[1] is "tool" (B_T)
    std::vector<PartSpec> parts;
    std::optional<LoadSpec> load;
    // Inverse kinematics in closed form, when the robot file gives it (its `goals:` section): per
    // parameter, an expression of the current values and the target tool pose in the base frame
    // (GoalSlots). Empty: goals are solved numerically.
    std::vector<std::optional<Expression>> goalFormulas;
    std::vector<DimensionValue> dimensions;  // in the order the file declares them
};

// Slots goal formulas read: the parameters' current values, then the target's x, y, z and yaw.
struct GoalSlots {
    std::uint32_t parameterCount = 0;
    std::uint32_t value(std::size_t p) const { return static_cast<std::uint32_t>(p); }
    std::uint32_t targetX() const { return parameterCount; }
    std::uint32_t targetY() const { return parameterCount + 1; }
    std::uint32_t targetZ() const { return parameterCount + 2; }
    std::uint32_t targetYaw() const { return parameterCount + 3; }
    std::uint32_t size() const { return parameterCount + 4; }
};

// What taking one parameter's step variable does.
struct StepEffect {
    // Rules to evaluate (indices into rules()), or empty when the parameter follows rule (2).
    std::vector<std::size_t> rules;
    // Parameters the step changes.
    std::vector<std::size_t> changed;
    // True when every point of every part moves on a straight line during the step (no frame
    // rotation depends on a changed parameter and every rule is affine in the step variable), so
    // a sweep along the chord is exact and needs no subdivision.
    bool straight = false;
    // Bit f is set when frame f (or one of its ancestors) depends on a changed parameter: the
    // frames that can move during the step.
    std::uint64_t movedFrames = 0;
};

class RobotModel {
public:
    // Checks the engine-level invariants (throws std::invalid_argument with a message) and
    // derives the step tables. Loaders report user errors with locations before calling this.
    explicit RobotModel(RobotDefinition definition);

    const std::string& name() const { return def_.name; }
    const std::string& kind() const { return def_.kind; }
    const RobotDefinition& definition() const { return def_; }
    double timeStep() const { return def_.timeStep; }
    const std::vector<ParameterSpec>& parameters() const { return def_.parameters; }
    const ParameterSpec& parameter(std::size_t i) const { return def_.parameters[i]; }
    std::size_t parameterCount() const { return def_.parameters.size(); }
    const std::vector<MotionRule>& rules() const { return def_.rules; }
    const std::vector<FrameSpec>& frames() const { return def_.frames; }
    const std::vector<std::size_t>& frameOrder() const { return frameOrder_; }
    const std::vector<PartSpec>& parts() const { return def_.parts; }
    const std::optional<LoadSpec>& load() const { return def_.load; }
    const std::vector<std::optional<Expression>>& goalFormulas() const { return def_.goalFormulas; }
    const StepEffect& stepEffect(std::size_t parameter) const { return effects_[parameter]; }
    SlotLayout slots() const { return SlotLayout{static_cast<std::uint32_t>(parameterCount())}; }

    static constexpr std::size_t baseFrame = 0;
    static constexpr std::size_t toolFrame = 1;
    std::optional<std::size_t> findFrame(std::string_view name) const;
    // Finds a parameter by qualified ("tool.x") or bare ("x") name; a bare name shared by the
    // base and the tool is ambiguous and finds nothing (see findParameterCandidates).
    std::optional<std::size_t> findParameter(std::string_view name) const;
    std::vector<std::size_t> findParameterCandidates(std::string_view bareName) const;
    std::vector<double> initialValues() const;

private:
    RobotDefinition def_;
    std::vector<std::size_t> frameOrder_;
    std::vector<StepEffect> effects_;
};

// The maximum number of control parameters (six per transform) and of frames.
inline constexpr std::size_t kMaxParameters = 12;
inline constexpr std::size_t kMaxFrames = 64;

}  // namespace rubicon::engine
