#pragma once
// The transform language of robot files and site descriptions: a product of factors,
//   [frame '*'] factor ('*' factor)*     factor := translate(x, y, z) | rotate_x(a) | rotate_y(a)
//                                                  | rotate_z(a) | identity
// read from a YAML scalar such as "base * rotate_z(theta) * translate(x, 0, 52 m)".

#include <optional>
#include <string>
#include <vector>

#include "rubicon/engine/kinematics.hpp"
#include "rubicon/text/expression.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::text {

struct TransformText {
    std::optional<std::string> parent;  // a leading frame name, if any
    SourceLocation parentWhere;
    std::vector<engine::ElementaryTransform> chain;
};

// Parses and compiles a transform. `allowParent` permits a leading frame name; names inside the
// arguments resolve through `resolve` (pass a resolver that refuses every name for constants).
std::optional<TransformText> readTransform(const YamlFile& file, const YAML::Node& node, bool allowParent, const NameResolver& resolve,
                                           const units::DefaultUnits& defaults, Diagnostics& diagnostics);

// A constant transform (no names) as a pose, e.g. a part's pose in its frame or an obstacle's pose.
// With `constants`, its arguments may use them (a robot file's dimensions).
std::optional<engine::Pose> readConstantPose(const YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults,
                                             Diagnostics& diagnostics, const Constants* constants = nullptr);

// A resolver that accepts no names: "'x' cannot be used here; this transform must be constant".
NameResolver constantsOnly();

// The pose a chain of constant elementary transforms describes.
engine::Pose evaluateConstantChain(const std::vector<engine::ElementaryTransform>& chain);

}  // namespace rubicon::text
