#pragma once

#include <filesystem>

namespace rubicon::cli {

// The folder that holds the shipped robots/ and behaviours/: share/rubicon beside an installed
// rubicon (docs/building.md), the source tree for the program in a build folder.
std::filesystem::path shippedDataFolder();

}  // namespace rubicon::cli
