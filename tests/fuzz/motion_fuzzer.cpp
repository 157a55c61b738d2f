// libFuzzer target: the motion language's lexer, parser and binder on arbitrary bytes. Any
// crash, hang, leak or sanitizer report is a bug; errors in the input are the expected outcome.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "rubicon/behaviours/program.hpp"
#include "rubicon/robots/robot_file.hpp"

namespace {
std::shared_ptr<const rubicon::engine::RobotModel> crane() {
    static const auto model = rubicon::robots::loadRobotFile(RUBICON_SOURCE_ROOT "/robots/tower-crane.robot.yaml");
    return model;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto source = std::make_shared<rubicon::SourceText>(rubicon::SourceText{"fuzz.motion", std::string(reinterpret_cast<const char*>(data), size)});
    rubicon::Diagnostics diagnostics;
    std::optional<rubicon::behaviours::Script> script = rubicon::behaviours::parseScript(source, diagnostics);
    if (script) rubicon::behaviours::bindScript(*script, crane(), diagnostics);
    (void)diagnostics.formatAll();  // formatting messages (carets, UTF-8 columns) is under test too
    return 0;
}
