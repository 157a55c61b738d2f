#pragma once
// Poses a row's cells make (docs/import.md): a placement from x, y, z and yaw, and a component
// set down on a named area (a truck's bed for its delivery, a laydown area for a staged pick-up).

#include <optional>
#include <string>
#include <string_view>

#include "rubicon/interchange/component_rows.hpp"

namespace rubicon::interchange::detail {

// Lengths in plans lie within this of the site's origin (docs/task-plans.md, "Conventions").
inline constexpr double kMaxLength = 10000.0;
inline constexpr double kMaxDuration = 365.0 * 86400.0;

// `translate(x, y, z) * rotate_z(deg)`, the turn left out where it is 0; metres and radians.
std::string poseText(double x, double y, double z, double yaw);

// A row's placement where it was given as x, y, z and yaw (not as a transform text).
struct PlacedAt {
    double x = 0.0, y = 0.0, yaw = 0.0;
};

// The pose a row's cell in `column` names: a pose as written (verbatim), or the name of a delivery
// area (a word alone), on which the component lies as docs/import.md says. Errors are reported at
// the cell; nothing is returned for them.
struct CellPose {
    std::string pose;
    bool verbatim = false;
};
std::optional<CellPose> poseOfCell(const RowReader& row, std::string_view column, const ImportedRow& item, const std::optional<PlacedAt>& placed,
                                   const RowContext& context);

}  // namespace rubicon::interchange::detail
