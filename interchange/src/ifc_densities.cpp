#include "ifc_densities.hpp"

#include <algorithm>
#include <cctype>

namespace rubicon::interchange::ifc {

const std::vector<DensityEntry>& builtInDensities() {
    // Mass concrete and masonry come before steel: "Concrete, steel reinforced" is concrete by its
    // mass. Values are common design densities (EN 1991-1-1 Annex A's ranges, their middle).
    static const std::vector<DensityEntry> table = {{"reinforced concrete", 2500},
                                                    {"concrete", 2400},
                                                    {"precast", 2400},
                                                    {"cement", 2400},
                                                    {"screed", 2000},
                                                    {"brick", 1900},
                                                    {"masonry", 1900},
                                                    {"block", 1400},
                                                    {"stone", 2600},
                                                    {"granite", 2700},
                                                    {"marble", 2700},
                                                    {"glass", 2500},
                                                    {"steel", 7850},
                                                    {"s235", 7850},
                                                    {"s275", 7850},
                                                    {"s355", 7850},
                                                    {"iron", 7250},
                                                    {"aluminium", 2700},
                                                    {"aluminum", 2700},
                                                    {"copper", 8900},
                                                    {"glulam", 500},
                                                    {"clt", 500},
                                                    {"timber", 500},
                                                    {"wood", 500},
                                                    {"plywood", 600},
                                                    {"gypsum", 900},
                                                    {"plasterboard", 900},
                                                    {"plaster", 1200},
                                                    {"insulation", 30},
                                                    {"mineral wool", 30}};
    return table;
}

namespace {

std::vector<std::string> wordsOf(std::string_view text) {
    std::vector<std::string> words;
    std::string word;
    for (const char c : text) {
        if (std::isalnum(static_cast<unsigned char>(c))) {
            word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        } else if (!word.empty()) {
            words.push_back(std::move(word));
            word.clear();
        }
    }
    if (!word.empty()) words.push_back(std::move(word));
    return words;
}

bool hasAll(const std::vector<std::string>& words, std::string_view entry) {
    const std::vector<std::string> needed = wordsOf(entry);
    return !needed.empty() &&
        std::all_of(needed.begin(), needed.end(), [&](const std::string& w) { return std::find(words.begin(), words.end(), w) != words.end(); });
}

}  // namespace

std::optional<DensityMatch> densityOf(const std::vector<std::string>& materials, const std::vector<std::pair<std::string, double>>& overrides) {
    for (const std::string& material : materials) {
        const std::vector<std::string> words = wordsOf(material);
        for (const auto& [entry, density] : overrides)
            if (hasAll(words, entry)) return DensityMatch{density, material, entry};
        for (const DensityEntry& entry : builtInDensities())
            if (hasAll(words, entry.words)) return DensityMatch{entry.density, material, entry.words};
    }
    return std::nullopt;
}

}  // namespace rubicon::interchange::ifc
