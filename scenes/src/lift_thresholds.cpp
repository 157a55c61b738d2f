// The plan's keys about lifts (docs/task-plans.md): `lifts`, the shares of the load chart that
// flag a lift, and a task's own `rigging`.
#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "lifts.hpp"

namespace rubicon::scenes::detail {

namespace {

// "75 %" or "75%" as 0.75. A bare number is refused: 0.75 and 75 would both be read as someone's
// percentage, and the file should say which.
std::optional<double> readPercentage(const text::YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& d) {
    const std::optional<std::string> written = text::readString(file, node, what, d);
    if (!written) return std::nullopt;
    std::string_view s = *written;
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    const bool hasSign = !s.empty() && s.back() == '%';
    if (hasSign) s.remove_suffix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    double value = 0.0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (!hasSign || s.empty() || error != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) {
        d.error(file.locate(node), fmt::format("{} must be a percentage, like 75 %; found '{}'", what, *written));
        return std::nullopt;
    }
    if (value <= 0.0 || value > 100.0) {
        d.error(file.locate(node), fmt::format("{} must be above 0 % and at most 100 %; found {} %", what, value));
        return std::nullopt;
    }
    return value / 100.0;
}

}  // namespace

bool readTaskRigging(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, std::optional<double>& rigging,
                     Diagnostics& d) {
    const std::optional<double> mass = text::readQuantity(file, node, units::mass, defaults, "'rigging'", d);
    if (!mass) return false;
    if (*mass < 0.0) {
        d.error(file.locate(node), fmt::format("'rigging' (what hangs from the hook with the component) must not be negative; got {:g} kg", *mass));
        return false;
    }
    rigging = *mass + 0.0;
    return true;
}

LiftThresholds readLiftThresholds(const text::YamlFile& file, const YAML::Node& node, Diagnostics& d) {
    LiftThresholds lines;
    text::MapReader map(file, node, "'lifts'", d);
    if (!map.valid()) return lines;
    std::optional<YAML::Node> warningNode = map.optional("warning"), criticalNode = map.optional("critical");
    std::optional<double> warning = warningNode ? readPercentage(file, *warningNode, "'lifts.warning'", d) : std::nullopt;
    std::optional<double> critical = criticalNode ? readPercentage(file, *criticalNode, "'lifts.critical'", d) : std::nullopt;
    map.finish();
    if (warning) lines.warning = *warning;
    if (critical) lines.critical = *critical;
    const bool allRead = (!warningNode || warning) && (!criticalNode || critical);
    if ((warningNode || criticalNode) && allRead && lines.warning > lines.critical) {
        const YAML::Node& where = warningNode ? *warningNode : *criticalNode;
        d.error(file.locate(where),
                fmt::format("'lifts.warning' ({} %) is above 'lifts.critical' ({} %): a lift is a warning before it is critical",
                            100.0 * lines.warning, 100.0 * lines.critical));
    }
    return lines;
}

}  // namespace rubicon::scenes::detail
