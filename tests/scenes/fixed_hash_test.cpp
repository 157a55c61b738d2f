// A fixed determinism hash (docs/reliability.md, "Determinism"): the paper-panel run's outputs
// hashed against values checked in with the tests, so that a change in results between commits
// or compilers is seen, and made only on purpose. Other tests check that two runs agree; this one
// checks that they agree with yesterday's.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "rubicon/io/hash.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

const char* kHashes = "tests/data/determinism/paper-panel.hashes";

// "<output> <32 hex digits>" per line; '#' starts a comment.
std::map<std::string, std::string> checkedIn() {
    std::ifstream in(test::sourceRoot() / kHashes);
    std::map<std::string, std::string> values;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string name, hex;
        if (fields >> name >> hex) values[name] = hex;
    }
    return values;
}

}  // namespace

TEST(FixedHash, ThePaperPanelRunGivesTheOutputsCheckedIn) {
    const scenes::TaskPlan plan = scenes::loadTaskPlan(test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
    scenes::SimulationOptions options;
    options.recordReplay = true;
    const scenes::SimulationResult result = scenes::simulate(plan, options);
    ASSERT_EQ(result.rejected, 0u);
    std::ostringstream replay;
    {
        scenes::ReplayWriter writer(replay, result.replayHeader);
        for (const scenes::ReplayFrame& frame : result.replay) writer.write(frame);
        writer.finish();  // no run id: it names the inputs and the program, not the results
    }
    const std::map<std::string, std::string> got{
        {"report.json", io::hashBytes(scenes::reportJson(plan, result)).hex()},
        {"timeline.csv", io::hashBytes(scenes::timelineCsv(result)).hex()},
        {"summary.txt", io::hashBytes(scenes::summaryText(plan, result)).hex()},
        {"replay.rbr", io::hashBytes(replay.str()).hex()},
    };
    const std::map<std::string, std::string> expected = checkedIn();
    ASSERT_FALSE(expected.empty()) << "cannot read " << kHashes;
    std::string now;
    for (const auto& [name, hex] : got) now += name + " " + hex + "\n";
    for (const auto& [name, hex] : got)
        EXPECT_EQ(hex, expected.count(name) ? expected.at(name) : std::string("(none)"))
            << "the paper-panel run's " << name << " is not what it was. If that is on purpose, put these in " << kHashes
            << " and say why in the commit:\n"
            << now;
}
