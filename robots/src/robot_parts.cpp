// The 'parts' section of a robot file: geometry of each moving part.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "robot_loader.hpp"
#include "rubicon/robots/mesh_import.hpp"
#include "rubicon/text/shape_text.hpp"
#include "rubicon/text/transform_text.hpp"

namespace rubicon::robots::detail {

using text::MapReader;

namespace {

std::optional<engine::Colour> readColour(const text::YamlFile& file, const YAML::Node& node, Diagnostics& d) {
    if (node.IsScalar()) {
        const std::string& s = node.Scalar();
        unsigned r = 0, g = 0, b = 0;
        if (s.size() == 7 && s[0] == '#' && std::sscanf(s.c_str() + 1, "%2x%2x%2x", &r, &g, &b) == 3)
            return engine::Colour{float(r) / 255.f, float(g) / 255.f, float(b) / 255.f};
    }
    d.error(file.locate(node), "a colour is written '#rrggbb', like '#f2c100'");
    return std::nullopt;
}

std::optional<std::size_t> frameIndex(const RobotLoader& loader, const YAML::Node& node, std::string_view what) {
    std::optional<std::string> name = text::readString(loader.file, node, what, loader.d);
    if (!name) return std::nullopt;
    auto it = std::find(loader.frameNames.begin(), loader.frameNames.end(), *name);
    if (it == loader.frameNames.end()) {
        loader.d.error(loader.file.locate(node), fmt::format("unknown frame '{}'; {}", *name, text::suggestion(*name, loader.frameNames)));
        return std::nullopt;
    }
    return static_cast<std::size_t>(it - loader.frameNames.begin());
}

}  // namespace

void RobotLoader::readParts(const YAML::Node& node) {
    MapReader map(file, node, "'parts'", d);
    if (!map.valid()) return;
    if (map.entries().empty()) d.error(file.locate(node), "'parts' needs at least one part");
    for (const auto& [key, value] : map.entries()) {
        map.optional(key.Scalar());
        engine::PartSpec part;
        part.name = key.Scalar();
        part.where = file.locate(key);
        const std::string what = fmt::format("part '{}'", part.name);
        MapReader fields(file, value, what, d);
        if (!fields.valid()) continue;
        bool ok = true;
        if (auto frame = fields.optional("frame")) {
            std::optional<std::size_t> index = frameIndex(*this, *frame, "a part's frame");
            ok = ok && index;
            if (index) part.frame = *index;
        }
        if (auto pose = fields.optional("pose")) {
            std::optional<engine::Pose> p = text::readConstantPose(file, *pose, defaults, d, &constants);
            ok = ok && p;
            if (p) part.offset = *p;
        }
        if (auto colour = fields.optional("colour")) {
            std::optional<engine::Colour> c = readColour(file, *colour, d);
            if (c) part.colour = *c;
        }
        if (auto onGround = fields.optional("on_ground")) part.onGround = text::readBool(file, *onGround, "on_ground", d).value_or(false);

        const std::optional<YAML::Node> box = fields.optional("box");
        const std::optional<YAML::Node> cylinder = fields.optional("cylinder");
        const std::optional<YAML::Node> mesh = fields.optional("mesh");
        const std::optional<YAML::Node> rope = fields.optional("rope");
        const int geometries = int(box.has_value()) + int(cylinder.has_value()) + int(mesh.has_value()) + int(rope.has_value());
        if (geometries != 1) {
            d.error(part.where, fmt::format("{} needs exactly one of box, cylinder, mesh or rope (it has {})", what, geometries));
            fields.finish();
            continue;
        }
        if (box) {
            std::optional<engine::BoxShape> shape = text::readBox(file, *box, defaults, d, &constants);
            ok = ok && shape;
            if (shape) part.pieces.push_back({*shape, engine::Pose::Identity()});
        } else if (cylinder) {
            std::optional<engine::CylinderShape> shape = text::readCylinder(file, *cylinder, defaults, d, &constants);
            ok = ok && shape;
            if (shape) part.pieces.push_back({*shape, engine::Pose::Identity()});
        } else if (mesh) {
            std::optional<MeshShape> shape = readMeshShape(file, *mesh, what, defaults, d);
            if (shape) {
                part.pieces = std::move(shape->pieces);
                part.renderMesh = std::move(shape->triangles);
            }
            ok = ok && shape;
        } else {
            MapReader r(file, *rope, what + " rope", d);
            engine::RopeSpan span;
            std::optional<std::size_t> from, to;
            std::optional<double> radius;
            if (auto f = r.required("from")) from = frameIndex(*this, *f, "a rope's upper frame");
            if (auto t = r.required("to")) to = frameIndex(*this, *t, "a rope's lower frame");
            if (auto rr = r.required("radius")) radius = text::readQuantity(file, *rr, units::length, defaults, "a rope's radius", d, &constants);
            r.finish();
            if (radius && *radius <= 0.0) d.error(file.locate(*rope), "a rope's radius must be greater than zero");
            if (from && to && radius && *radius > 0.0) {
                span.fromFrame = *from;
                span.toFrame = *to;
                span.radius = *radius;
                part.rope = span;
                part.frame = *from;
            } else {
                ok = false;
            }
        }
        fields.finish();
        if (ok) def.parts.push_back(std::move(part));
    }
    map.finish();
}

}  // namespace rubicon::robots::detail
