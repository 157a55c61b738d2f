#pragma once
// The densities of building materials by name (docs/import.md, "Materials and mass"): an IFC
// model names its materials ("Concrete - Precast", "Masonry - Brick - Brown", "S355") but gives no
// density, so a mass is the density a word of the name stands for, times the body's volume.

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rubicon::interchange::ifc {

struct DensityEntry {
    std::string words;     // lower case, one or more words, all of which the name must have
    double density = 0.0;  // kg/m3
};

// The built-in table, in the order it is searched.
const std::vector<DensityEntry>& builtInDensities();

// What an element made of no known material is taken to weigh per m3: precast concrete's
// 2400 kg/m3, the material most lifted pieces are of (a warning names each such element).
inline constexpr double kDefaultDensity = 2400.0;

struct DensityMatch {
    double density = 0.0;
    std::string material, words;  // the element's material that matched, and the entry's words
};

// The first entry of `overrides`, then of the built-in table, whose words are all words of one of
// `materials` (compared without case; a word is a run of letters and digits), the materials taken
// in their order (a layered wall's first layer first). Nothing when none matches.
std::optional<DensityMatch> densityOf(const std::vector<std::string>& materials, const std::vector<std::pair<std::string, double>>& overrides);

}  // namespace rubicon::interchange::ifc
