#pragma once
// Files the import tests share: a file's text, and the example's base plan in a folder of the
// test's own (its robot files named by absolute paths, so the plan may be written anywhere).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_support.hpp"

namespace rubicon::test {

inline std::string fileText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The example's base plan in `folder`, with `agents` (YAML lines, indented as agents are) added
// after its own.
inline std::filesystem::path exampleBaseIn(const std::filesystem::path& folder, const std::string& agents = "") {
    const std::filesystem::path base = folder / "base.plan.yaml";
    std::string baseText = fileText(sourceRoot() / "scenes" / "import-example" / "base.plan.yaml");
    for (std::size_t at; (at = baseText.find("../../")) != std::string::npos;) baseText.replace(at, 6, sourceRoot().string() + "/");
    if (!agents.empty()) baseText.replace(baseText.find("keep_out:"), 0, agents);
    std::ofstream(base) << baseText;
    return base;
}

}  // namespace rubicon::test
