#include "row_places.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "decimal_text.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::interchange::detail {

namespace {

// The yaw on the area that the slew from the area to the place turns into the placement's yaw. A
// placement given as a transform text has no centre and yaw known here: the area's heading, 0, is
// kept.
double yawForTheSlew(const ImportedRow& item, const DeliveryArea& area, const std::optional<PlacedAt>& placed, const RowContext& context) {
    const auto robot = std::find_if(context.robots.begin(), context.robots.end(), [&](const RobotBase& r) { return r.id == item.robot; });
    if (!placed || robot == context.robots.end()) return 0.0;
    const double slewAtPick = std::atan2(area.y - robot->y, area.x - robot->x), slewAtPlace = std::atan2(placed->y - robot->y, placed->x - robot->x);
    double turned = placed->yaw - slewAtPlace + slewAtPick;
    while (turned > std::numbers::pi) turned -= 2.0 * std::numbers::pi;
    while (turned <= -std::numbers::pi) turned += 2.0 * std::numbers::pi;
    return turned;
}

}  // namespace

std::string poseText(double x, double y, double z, double yaw) {
    std::string s = fmt::format("translate({}, {}, {})", decimalText(x), decimalText(y), decimalText(z));
    const std::string degrees = decimalText(yaw * 180.0 / std::numbers::pi);
    if (degrees != "0") s += fmt::format(" * rotate_z({})", degrees);
    return s;
}

std::optional<CellPose> poseOfCell(const RowReader& row, std::string_view column, const ImportedRow& item, const std::optional<PlacedAt>& placed,
                                   const RowContext& context) {
    const std::optional<std::string> text = row.text(column);
    if (!text) return std::nullopt;
    // A word alone is the name of an area; a pose is a transform (`translate(...)`).
    if (!isPlanId(*text)) return CellPose{*text, true};
    const auto area = std::find_if(context.areas.begin(), context.areas.end(), [&](const DeliveryArea& a) { return a.name == *text; });
    if (area == context.areas.end()) {
        std::vector<std::string> names;
        for (const DeliveryArea& a : context.areas) names.push_back(a.name);
        row.error(column,
                  context.areas.empty() ? fmt::format("'{}' names a delivery area, but none are given (--delivery-areas FILE)", *text)
                                        : fmt::format("unknown delivery area '{}'; {}", *text, text::suggestion(*text, names)));
        return std::nullopt;
    }
    // A box stands on the area's surface; a mesh's own frame is put there.
    const double lift = item.box ? (*item.box)[2] / 2.0 : 0.0;
    return CellPose{poseText(area->x, area->y, area->z + lift, area->yaw ? *area->yaw : yawForTheSlew(item, *area, placed, context)), false};
}

}  // namespace rubicon::interchange::detail
