#pragma once
// Render-internal: the JSON chunk of a binary glTF (.glb) rewritten in place, its binary chunk
// kept byte for byte (the glTF 2.0 specification, "GLB File Format Specification").

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace rubicon::render {

// The .glb with its JSON replaced by what `edit` makes of it, the chunk padded with spaces to a
// multiple of four bytes and the lengths in the header made to match. Throws std::runtime_error
// for bytes that are not a glTF 2.0 binary with its JSON chunk first.
std::string editGlbJson(std::string_view glb, const std::function<void(nlohmann::ordered_json&)>& edit);

}  // namespace rubicon::render
