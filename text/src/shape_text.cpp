#include "rubicon/text/shape_text.hpp"

namespace rubicon::text {

std::optional<engine::BoxShape> readBox(const YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, Diagnostics& d,
                                        const Constants* constants) {
    if (!node.IsSequence() || node.size() != 3) {
        d.error(file.locate(node), "a box is a list of three side lengths, like [5, 0.18, 2.7]");
        return std::nullopt;
    }
    Eigen::Vector3d size;
    for (std::size_t i = 0; i < 3; ++i) {
        std::optional<double> side = readQuantity(file, node[i], units::length, defaults, "a box side", d, constants);
        if (!side) return std::nullopt;
        if (*side <= 0.0) {
            d.error(file.locate(node[i]), "every side of a box must be longer than zero");
            return std::nullopt;
        }
        size[static_cast<Eigen::Index>(i)] = *side;
    }
    return engine::BoxShape{0.5 * size};
}

std::optional<engine::CylinderShape> readCylinder(const YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, Diagnostics& d,
                                                  const Constants* constants) {
    MapReader fields(file, node, "a cylinder", d);
    if (!fields.valid()) return std::nullopt;
    std::optional<double> radius, length;
    if (auto r = fields.required("radius")) radius = readQuantity(file, *r, units::length, defaults, "a cylinder's radius", d, constants);
    if (auto l = fields.required("length")) length = readQuantity(file, *l, units::length, defaults, "a cylinder's length", d, constants);
    fields.finish();
    if (!radius || !length) return std::nullopt;
    if (*radius <= 0.0 || *length <= 0.0) {
        d.error(file.locate(node), "a cylinder's radius and length must be greater than zero");
        return std::nullopt;
    }
    return engine::CylinderShape{*radius, 0.5 * *length};
}

}  // namespace rubicon::text
