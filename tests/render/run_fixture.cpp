#include "run_fixture.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>

#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

namespace rubicon::test {

const std::filesystem::path& paperPanelRun() {
    static const std::filesystem::path folder = [] {
        const auto plan = scenes::loadTaskPlan(sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
        return writeRunFolder(plan, std::filesystem::temp_directory_path() / fmt::format("rubicon-render-run-{}", ::getpid()));
    }();
    return folder;
}

const std::filesystem::path& demoBuildingRun() {
    static const std::filesystem::path folder = [] {
        const auto plan = scenes::loadTaskPlan(sourceRoot() / "scenes/demo-building/building.plan.yaml");
        return writeRunFolder(plan, std::filesystem::temp_directory_path() / fmt::format("rubicon-render-building-{}", ::getpid()));
    }();
    return folder;
}

}  // namespace rubicon::test
