#include "rubicon/scenes/component_source.hpp"

namespace rubicon::scenes {

ComponentSource readComponentSource(const text::YamlFile& file, const YAML::Node& node, Diagnostics& d) {
    ComponentSource source;
    text::MapReader map(file, node, "a component's 'source'", d);
    if (!map.valid()) return source;
    for (auto [key, target] : {std::pair{"file", &source.file}, std::pair{"global_id", &source.globalId}, std::pair{"name", &source.name},
                               std::pair{"entity", &source.entity}})
        if (auto n = map.optional(key)) *target = text::readString(file, *n, key, d).value_or("");
    map.finish();
    return source;
}

}  // namespace rubicon::scenes
