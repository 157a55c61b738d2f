#pragma once
// A simulated run's output folder for the render tests: the paper's panel, simulated once per
// test program, its report.json and replay.rbr in a temporary folder.
#include <filesystem>

namespace rubicon::test {

const std::filesystem::path& paperPanelRun();
// The 40-unit demonstration building, simulated once per test program (a few seconds).
const std::filesystem::path& demoBuildingRun();

}  // namespace rubicon::test
