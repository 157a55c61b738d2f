#include "ifc_side_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

#include "rubicon/engine/units.hpp"
#include "rubicon/scenes/site.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::interchange::ifc {

namespace fs = std::filesystem;

const std::vector<std::string>& unitKinds() {
    // Footings and columns carry what comes after them; walls stand on the floor below; beams
    // rest on columns and walls; members and assemblies (trusses, frames) on beams; plates and
    // slabs on all of those; stairs are set on the landings the slabs make.
    static const std::vector<std::string> kinds = {"footing", "column", "wall", "beam", "member", "assembly", "plate", "slab", "stair", "part"};
    return kinds;
}

namespace {

std::string lowerCase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::optional<double> sideLength(const text::YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& d) {
    return text::readQuantity(file, node, units::length, units::DefaultUnits{}, what, d);
}

std::vector<std::string> wordList(const text::YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& d) {
    std::vector<std::string> out;
    if (!node.IsSequence()) {
        d.error(file.locate(node), fmt::format("{} is a list, like [wall, slab]", what));
        return out;
    }
    for (const YAML::Node& item : node)
        if (auto s = text::readString(file, item, what, d)) out.push_back(*s);
    return out;
}

void readKinds(const text::YamlFile& file, const YAML::Node& node, std::string_view what, std::vector<std::string>& kinds, Diagnostics& d) {
    for (std::size_t i = 0; i < node.size() && node.IsSequence(); ++i) {
        const std::string kind = node[i].IsScalar() ? node[i].Scalar() : std::string();
        if (std::find(unitKinds().begin(), unitKinds().end(), kind) == unitKinds().end()) {
            std::string known;
            for (const std::string& k : unitKinds()) known += (known.empty() ? "" : ", ") + k;
            d.error(file.locate(node[i]), fmt::format("{}: '{}' is not a kind of lift unit; the kinds are {}", what, kind, known));
        }
    }
    kinds = wordList(file, node, what, d);
}

SideCrane readCrane(const text::YamlFile& file, const YAML::Node& node, const fs::path& folder, Diagnostics& d) {
    SideCrane crane;
    crane.where = file.locate(node);
    text::MapReader map(file, node, "the side file's 'crane'", d);
    if (!map.valid()) return crane;
    if (auto n = map.optional("position")) {
        if (!n->IsSequence() || n->size() != 2) {
            d.error(file.locate(*n), "the crane's position is [x, y], like [12 m, -8 m]");
        } else {
            auto x = sideLength(file, (*n)[0], "the crane's x", d), y = sideLength(file, (*n)[1], "the crane's y", d);
            if (x && y) crane.position = std::pair{*x, *y};
        }
    }
    if (auto n = map.optional("height")) crane.height = sideLength(file, *n, "the crane's height", d);
    if (auto n = map.optional("jib")) crane.jib = sideLength(file, *n, "the crane's jib", d);
    for (auto [key, target] : {std::pair{"robot", &crane.robot}, std::pair{"behaviour", &crane.behaviour}})
        if (auto n = map.optional(key))
            if (auto s = text::readString(file, *n, fmt::format("the crane's {} file", key), d)) *target = fs::weakly_canonical(folder / *s);
    map.finish();
    return crane;
}

}  // namespace

SideFile readSideFile(const fs::path& path, Diagnostics& d) {
    SideFile side;
    const std::optional<text::YamlFile> file = text::YamlFile::load(path, d);
    if (!file) return side;
    side.source = file->locate(file->root()).source;
    const fs::path folder = fs::weakly_canonical(fs::absolute(path).parent_path());
    text::MapReader map(*file, file->root(), "the side file", d);
    if (!map.valid()) return side;
    if (auto n = map.optional("delivery")) {
        side.deliveryWhere = file->locate(*n);
        text::MapReader area(*file, *n, "the side file's 'delivery'", d);
        if (area.valid()) {
            std::array<std::optional<double>, 3> xyz;
            const char* names[] = {"x", "y", "z"};
            for (int i = 0; i < 3; ++i)
                if (auto v = area.required(names[i])) xyz[i] = sideLength(*file, *v, fmt::format("the delivery area's {}", names[i]), d);
            area.finish();
            if (xyz[0] && xyz[1] && xyz[2]) side.delivery = std::array<double, 3>{*xyz[0], *xyz[1], *xyz[2]};
        }
    }
    if (auto n = map.optional("crane")) side.crane = readCrane(*file, *n, folder, d);
    if (auto n = map.optional("densities")) {
        text::MapReader densities(*file, *n, "the side file's 'densities'", d);
        if (densities.valid()) {
            for (const auto& [key, value] : densities.entries()) {
                densities.optional(key.Scalar());
                if (auto rho = scenes::readDensity(*file, value, d)) {
                    if (*rho <= 0.0) d.error(file->locate(value), "a density must be positive");
                    else side.densities.emplace_back(lowerCase(key.Scalar()), *rho);
                }
            }
            densities.finish();
        }
    }
    if (auto n = map.optional("include")) {
        side.includeWhere = file->locate(*n);
        readKinds(*file, *n, "'include'", side.include, d);
    }
    if (auto n = map.optional("exclude")) readKinds(*file, *n, "'exclude'", side.exclude, d);
    if (auto n = map.optional("storeys")) {
        side.storeysWhere = file->locate(*n);
        side.storeys = wordList(*file, *n, "'storeys'", d);
    }
    if (auto n = map.optional("order")) {
        const std::string rule = n->IsScalar() ? n->Scalar() : std::string();
        if (rule == "far_first") side.order = OrderRule::farFirst;
        else if (rule == "near_first") side.order = OrderRule::nearFirst;
        else if (rule == "x_then_y") side.order = OrderRule::xThenY;
        else d.error(file->locate(*n), fmt::format("'order' is far_first, near_first or x_then_y, not '{}'", rule));
    }
    map.finish();
    return side;
}

}  // namespace rubicon::interchange::ifc
