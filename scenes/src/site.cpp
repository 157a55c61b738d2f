#include "rubicon/scenes/site.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "rubicon/engine/motion.hpp"
#include "rubicon/text/shape_text.hpp"
#include "rubicon/text/transform_text.hpp"

namespace rubicon::scenes {

using text::MapReader;

std::optional<double> readDensity(const text::YamlFile& file, const YAML::Node& node, Diagnostics& d) {
    const char* expectation = "a density is a number of kg/m3, like 2400, '2400 kg/m3' or '2.4 t/m3'";
    if (!node.IsScalar()) {
        d.error(file.locate(node), expectation);
        return std::nullopt;
    }
    std::string text = node.Scalar();
    double factor = 1.0;
    for (auto [suffix, f] : {std::pair{"kg/m3", 1.0}, std::pair{"kg/m^3", 1.0}, std::pair{"t/m3", 1000.0}, std::pair{"t/m^3", 1000.0}}) {
        const std::string s(suffix);
        if (text.size() > s.size() && text.ends_with(s)) {
            text.resize(text.size() - s.size());
            factor = f;
            break;
        }
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value) || value < 0.0) {
        d.error(file.locate(node), fmt::format("{}; found '{}'", expectation, node.Scalar()));
        return std::nullopt;
    }
    return value * factor;
}

std::optional<engine::ConvexShape> readShape(const text::YamlFile& file, MapReader& fields, const SourceLocation& owner,
                                             const units::DefaultUnits& defaults, Diagnostics& d) {
    std::optional<YAML::Node> box = fields.optional("box");
    std::optional<YAML::Node> cylinder = fields.optional("cylinder");
    if (int(box.has_value()) + int(cylinder.has_value()) != 1) {
        d.error(owner, "needs exactly one shape: box: [sx, sy, sz] or cylinder: {radius, length}");
        return std::nullopt;
    }
    if (box) {
        std::optional<engine::BoxShape> shape = text::readBox(file, *box, defaults, d);
        if (!shape) return std::nullopt;
        return *shape;
    }
    std::optional<engine::CylinderShape> shape = text::readCylinder(file, *cylinder, defaults, d);
    if (!shape) return std::nullopt;
    return *shape;
}

std::optional<std::vector<double>> readConfiguration(const text::YamlFile& file, const YAML::Node& node, const engine::RobotModel& model,
                                                     const std::string& robotName, const units::DefaultUnits& defaults, Diagnostics& d) {
    std::vector<double> values = model.initialValues();
    MapReader map(file, node, fmt::format("initial values of '{}'", robotName), d);
    if (!map.valid()) return std::nullopt;
    bool ok = true;
    for (const auto& [key, value] : map.entries()) {
        map.optional(key.Scalar());
        std::optional<std::size_t> p = model.findParameter(text::canonicalName(key.Scalar()));
        if (!p) {
            d.error(file.locate(key),
                    fmt::format("robot '{}' has no parameter '{}' (an ambiguous bare name needs 'base.' or "
                                "'tool.')",
                                robotName, key.Scalar()));
            ok = false;
            continue;
        }
        const engine::ParameterSpec& spec = model.parameter(*p);
        std::optional<double> v = text::readQuantity(file, value, spec.angular() ? units::angle : units::length, defaults, spec.qualifiedName(), d);
        if (!v) {
            ok = false;
            continue;
        }
        if (*v < spec.minimum || *v > spec.maximum) {
            d.error(file.locate(value),
                    fmt::format("{} = {} is outside its limits [{}, {}]", spec.qualifiedName(), engine::formatValue(spec, *v),
                                engine::formatValue(spec, spec.minimum), engine::formatValue(spec, spec.maximum)));
            ok = false;
            continue;
        }
        values[*p] = *v;
    }
    map.finish();
    if (!ok) return std::nullopt;
    return values;
}

std::vector<engine::ObstacleSpec> readObstacles(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults,
                                                Diagnostics& d) {
    std::vector<engine::ObstacleSpec> obstacles;
    MapReader map(file, node, "'obstacles'", d);
    if (!map.valid()) return obstacles;
    for (const auto& [key, value] : map.entries()) {
        map.optional(key.Scalar());
        engine::ObstacleSpec spec;
        spec.name = key.Scalar();
        MapReader fields(file, value, fmt::format("obstacle '{}'", spec.name), d);
        if (!fields.valid()) continue;
        bool ok = true;
        if (auto kind = fields.optional("kind")) {
            std::optional<std::string> k = text::readString(file, *kind, "an obstacle's kind", d);
            if (k == "ground") spec.kind = engine::ObstacleKind::ground;
            else if (k == "site") spec.kind = engine::ObstacleKind::site;
            else if (k == "component") spec.kind = engine::ObstacleKind::component;
            else if (k == "keep_out") spec.kind = engine::ObstacleKind::keep_out;
            else if (k) {
                d.error(file.locate(*kind),
                        fmt::format("unknown obstacle kind '{}'; {}", *k, text::suggestion(*k, {"ground", "site", "component", "keep_out"})));
                ok = false;
            }
        }
        if (auto pose = fields.optional("pose")) {
            std::optional<engine::Pose> p = text::readConstantPose(file, *pose, defaults, d);
            ok = ok && p;
            if (p) spec.pose = *p;
        }
        if (auto density = fields.optional("density")) {
            std::optional<double> rho = readDensity(file, *density, d);
            ok = ok && rho;
            if (rho) spec.density = *rho;
        }
        fields.optional("colour");  // for pictures; the collision world does not need it
        std::optional<engine::ConvexShape> shape = readShape(file, fields, file.locate(key), defaults, d);
        fields.finish();
        if (ok && shape) {
            spec.pieces.push_back({std::move(*shape), engine::Pose::Identity()});
            obstacles.push_back(std::move(spec));
        }
    }
    map.finish();
    return obstacles;
}

}  // namespace rubicon::scenes
