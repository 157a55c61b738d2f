#pragma once
// The side file of `rubicon import ifc` (docs/import.md, "The side file"): what the model does
// not say about the site (where pieces are delivered, the crane), and choices about what is
// imported (densities, kinds, storeys) and in which order.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::interchange::ifc {

enum class OrderRule : std::uint8_t { farFirst, nearFirst, xThenY };

struct SideCrane {
    std::optional<std::pair<double, double>> position;      // metres, site frame
    std::optional<double> height, jib;                      // metres
    std::optional<std::filesystem::path> robot, behaviour;  // absolute (relative to the side file as written)
    SourceLocation where;
};

struct SideFile {
    std::optional<std::array<double, 3>> delivery;  // metres: the middle of the delivery area's surface
    SourceLocation deliveryWhere;
    std::optional<SideCrane> crane;
    std::vector<std::pair<std::string, double>> densities;  // material words (lower case) -> kg/m3, before the built-in table
    std::vector<std::string> include, exclude;              // the plan's kinds
    std::vector<std::string> storeys;                       // storey names; empty: all
    SourceLocation storeysWhere, includeWhere;
    OrderRule order = OrderRule::farFirst;
    std::shared_ptr<const SourceText> source;
};

// The kinds a lift unit may have, in the default erection order within a storey.
const std::vector<std::string>& unitKinds();

// Reads the side file (every problem located in it, reported to `diagnostics`).
SideFile readSideFile(const std::filesystem::path& path, Diagnostics& diagnostics);

}  // namespace rubicon::interchange::ifc
