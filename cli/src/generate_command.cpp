#include "generate_command.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/output.hpp"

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
    const fs::path root = RUBICON_SOURCE_ROOT;
    options.building.robotsFolder = relativeTo(options.output, root / "robots");
    options.building.behavioursFolder = relativeTo(options.output, root / "behaviours");
    io::OutputTransaction outputs(io::InputSet{}, options.force);
    const fs::path staged = outputs.file({options.output, "the plan (-o)", isGeneratedPlan, /*stream=*/true});
    std::string plan;
    try {
        plan = scenes::generateBuildingPlan(options.building);
    } catch (const std::invalid_argument& e) {
        complain("rubicon generate-building: {}\n", e.what());
        return kExitBadInput;
    }
    outputs.write(staged, plan);
    outputs.commit();
    if (!options.quiet && fs::is_regular_file(options.output)) {
        const scenes::BuildingCounts c = scenes::countBuilding(options.building);
        say("wrote {}: {} stories of {} units; {} wall panels, {} floor slabs, {} balcony slabs, {} pallets; "
                   "{} robot tasks, {} crew tasks\n",
                   printable(options.output.string()), options.building.stories, options.building.unitsPerFloor, c.wallPanels, c.floorSlabs,
                   c.balconySlabs, c.pallets, c.robotTasks, c.crewTasks);
    }
    return kExitOk;
}

}  // namespace rubicon::cli
