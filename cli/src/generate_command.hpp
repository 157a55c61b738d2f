#pragma once
#include <filesystem>

#include "rubicon/scenes/building.hpp"

namespace rubicon::cli {

struct GenerateOptions {
    std::filesystem::path output;  // the plan file to write
    scenes::BuildingParameters building;
    bool quiet = false;
    bool force = false;
};

// rubicon generate-building -o FILE: writes the demonstration building's task plan
// (docs/demo-building.md). The robots and behaviours folders are named relative to FILE's folder.
int runGenerateBuilding(GenerateOptions options);

}  // namespace rubicon::cli
