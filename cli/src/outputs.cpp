#include "outputs.hpp"

namespace rubicon::cli {

bool isMp4(std::string_view b) { return b.size() >= 12 && b.substr(4, 4) == "ftyp"; }

bool isGlb(std::string_view b) { return b.substr(0, 4) == "glTF"; }

bool isCompareCsv(std::string_view b) { return b.substr(0, kCompareCsvHeader.size()) == kCompareCsvHeader; }

bool isGeneratedPlan(std::string_view b) {
    return b.starts_with("# rubicon task plan (docs/task-plans.md), written by the demonstration-building generator");
}

io::InputSet inputSet(const std::vector<std::filesystem::path>& paths) {
    io::InputSet set;
    for (const auto& p : paths) set.add(p);
    return set;
}

std::string_view programVersion() { return "rubicon " RUBICON_VERSION; }

}  // namespace rubicon::cli
