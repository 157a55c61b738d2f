#include "generate_command.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/output.hpp"
#include "shipped_data.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;

namespace {

// The shipped folder as the plan's folder sees it.
std::string relativeTo(const fs::path& plan, const fs::path& folder) {
    const fs::path from = fs::weakly_canonical(fs::absolute(plan)).parent_path();
    return fs::relative(fs::weakly_canonical(folder), from).generic_string();
}

}  // namespace

int runGenerateBuilding(GenerateOptions options) {
    const fs::path root = shippedDataFolder();
    options.building.robotsFolder = relativeTo(options.output, root / "robots");
    options.building.behavioursFolder = relativeTo(options.output, root / "behaviours");
    // A crane or tow-motor of the user's own: the plan names it from its folder, and the generator
    // reads it from there, so the building is laid out for the robot the plan will simulate.
    if (!options.crane.empty()) options.building.craneFile = relativeTo(options.output, options.crane);
    if (!options.towMotor.empty()) options.building.towMotorFile = relativeTo(options.output, options.towMotor);
    const fs::path planFolder = fs::weakly_canonical(fs::absolute(options.output)).parent_path();
    // The robot files it reads are its inputs: the plan may not be written over one of them.
    io::InputSet inputs;
    const scenes::BuildingRobotFiles robots = scenes::buildingRobotFiles(options.building, planFolder);
    inputs.add(robots.crane);
    inputs.add(robots.towMotor);
    io::OutputTransaction outputs(std::move(inputs), options.force);
    const fs::path staged = outputs.file({options.output, "the plan (-o)", isGeneratedPlan, /*stream=*/true});
    std::string plan;
    try {
        // A robot file it cannot read throws InputError: reported with its place, nothing written.
        plan = scenes::generateBuildingPlan(options.building, planFolder);
    } catch (const std::invalid_argument& e) {
        complain("rubicon generate-building: {}\n", e.what());
        return kExitBadInput;
    }
    outputs.write(staged, plan);
    outputs.commit();
    if (!options.quiet && fs::is_regular_file(options.output)) {
        const scenes::BuildingCounts c = scenes::countBuilding(options.building, planFolder);
        say("wrote {}: {} stories of {} units; {} wall panels, {} floor slabs, {} balcony slabs, {} pallets; "
            "{} robot tasks, {} crew tasks\n",
            printable(options.output.string()), options.building.stories, options.building.unitsPerFloor, c.wallPanels, c.floorSlabs, c.balconySlabs,
            c.pallets, c.robotTasks, c.crewTasks);
    }
    return kExitOk;
}

}  // namespace rubicon::cli
