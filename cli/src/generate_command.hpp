#pragma once
#include <filesystem>

#include "rubicon/scenes/building.hpp"

namespace rubicon::cli {

struct GenerateOptions {
    std::filesystem::path output;  // the plan file to write
    scenes::BuildingParameters building;
    std::filesystem::path crane, towMotor;  // robot files of the user's own (--crane, --tow-motor); empty: the shipped ones
    bool quiet = false;
    bool force = false;
};

// rubicon generate-building -o FILE: writes the demonstration building's task plan
// (docs/demo-building.md). The robots and behaviours folders are named relative to FILE's folder;
// the robot files are read, and the building laid out for them.
int runGenerateBuilding(GenerateOptions options);

}  // namespace rubicon::cli
