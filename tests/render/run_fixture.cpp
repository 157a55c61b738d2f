#include "run_fixture.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>

#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "test_support.hpp"

namespace rubicon::test {

const std::filesystem::path& paperPanelRun() {
    static const std::filesystem::path folder = [] {
        const auto plan = scenes::loadTaskPlan(sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
        const auto result = scenes::simulate(plan);
        const auto dir = std::filesystem::temp_directory_path() / fmt::format("rubicon-render-run-{}", ::getpid());
        std::filesystem::create_directories(dir);
        std::ofstream(dir / "report.json", std::ios::binary) << scenes::reportJson(plan, result);
        std::ofstream replay(dir / "replay.rbr", std::ios::binary);
        scenes::writeReplay(replay, plan, result);
        return dir;
    }();
    return folder;
}

}  // namespace rubicon::test
