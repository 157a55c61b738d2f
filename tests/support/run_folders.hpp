#pragma once
// Run folders for the tests that read one (render, viewer, benchmarks): a plan simulated and
// written as `rubicon simulate -o` writes it, manifest and run id included.

#include <filesystem>

#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"

namespace rubicon::test {

// Simulates `plan` and writes its run folder at `folder` (new, or a run folder); returns it.
// `trace`: with trace.jsonl, as `rubicon simulate --trace`.
std::filesystem::path writeRunFolder(const scenes::TaskPlan& plan, const std::filesystem::path& folder, bool replay = true, bool trace = false);

// After a test changed a file of a run folder on purpose: its manifest lists the files as they
// are now (sizes and hashes), so that what is read next is the changed file itself.
void resealRunFolder(const std::filesystem::path& folder);

// Makes `replay` (any bytes) the replay of the run folder: as if the run had written it. The run
// takes the id its end record names (all zeros where it names none), report.json and the manifest
// with it, and the manifest lists the files as they are; a missing `replay` removes replay.rbr
// and leaves the manifest listing it.
void standInReplay(const std::filesystem::path& folder, const std::filesystem::path& replay);

}  // namespace rubicon::test
