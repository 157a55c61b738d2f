// The audit of a run as its replay shows it (scenes::auditRun, `rubicon audit RUN`): the paper's
// panel audited clean; the same run with a penetration planted in its replay (the crane's hook
// put inside a standing wall in one frame) found, by the library and by the command; a
// truncated replay refused, located.
#include "rubicon/scenes/replay_audit.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

const fs::path& panelRun() {
    static const fs::path folder = [] {
        const auto plan = scenes::loadTaskPlan(test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
        return test::writeRunFolder(plan, fs::temp_directory_path() / fmt::format("rubicon-audit-run-{}", ::getpid()));
    }();
    return folder;
}

std::uint32_t bodyNamed(const scenes::ReplayHeader& header, const std::string& name) {
    for (std::uint32_t b = 0; b < header.bodies.size(); ++b)
        if (header.bodies[b].name == name) return b;
    ADD_FAILURE() << "no body " << name;
    return 0;
}

// A copy of the panel's run whose replay puts the crane's hook inside the wall W-standing (where
// it stands, placed) in the first frame after it was placed, and leaves the rest as it was.
fs::path doctoredRun(const fs::path& folder) {
    fs::remove_all(folder);
    fs::copy(panelRun(), folder, fs::copy_options::recursive);
    std::ifstream in(panelRun() / "replay.rbr", std::ios::binary);
    scenes::ReplayReader reader(in, "replay.rbr");
    const scenes::ReplayHeader header = reader.header();
    const std::uint32_t hook = bodyNamed(header, "crane hook"), wall = bodyNamed(header, "W-standing");
    scenes::ReplayState state(header);
    std::ostringstream out;
    scenes::ReplayWriter writer(out, header);
    bool placed = false, planted = false;
    while (auto frame = reader.next()) {
        state.apply(*frame);
        if (placed && !planted && !frame->poses.empty()) {
            const engine::Pose at = state.pose(wall);
            frame->poses.push_back({hook, at.translation(), Eigen::Quaterniond(at.linear())});
            planted = true;
        }
        for (const scenes::ReplayEvent& e : frame->events)
            if (e.kind == scenes::ReplayEventKind::component_placed && e.body == wall) placed = true;
        writer.write(*frame);
    }
    EXPECT_TRUE(planted);
    writer.finish(*reader.runId());
    std::ofstream(folder / "replay.rbr", std::ios::binary | std::ios::trunc) << out.str();
    test::resealRunFolder(folder);
    return folder;
}

struct Ran {
    int status = -1;
    std::string output;
};

Ran runRubicon(const std::string& arguments) {
    Ran ran;
    const std::string command = fmt::format("'{}' {} 2>&1", RUBICON_PROGRAM, arguments);
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return ran;
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) ran.output.append(buffer, n);
    const int status = ::pclose(pipe);
    ran.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return ran;
}

}  // namespace

TEST(ReplayAudit, ThePaperPanelsRunIsClean) {
    const scenes::RunAudit audit = scenes::auditRun(panelRun());
    EXPECT_TRUE(audit.report.clean()) << audit.report.findings.front().body << " into " << audit.report.findings.front().other;
    EXPECT_EQ(audit.plan, "paper-panel");
    EXPECT_GT(audit.report.samples, 10000u);
    EXPECT_GT(audit.report.pairTests, 0u);
    EXPECT_LT(audit.report.deepest, 0.005);
}

TEST(ReplayAudit, APenetrationPlantedInTheReplayIsFoundWithItsBodiesAndTask) {
    const fs::path folder = doctoredRun(fs::temp_directory_path() / fmt::format("rubicon-audit-doctored-{}", ::getpid()));
    const scenes::RunAudit audit = scenes::auditRun(folder);
    ASSERT_FALSE(audit.report.clean());
    bool found = false;
    for (const engine::PoseAuditFinding& f : audit.report.findings)
        if (f.body == "crane hook" && f.other == "W-standing") {
            found = true;
            EXPECT_EQ(f.task, "T-panel");
            EXPECT_GT(f.depth, 0.1);  // deep: the hook (0.6 m by 0.4 m by 1.2 m) centred on the wall
        }
    EXPECT_TRUE(found);

    // The command: exit 1, each finding with its task, time, bodies and depth.
    const Ran text = runRubicon(fmt::format("audit '{}'", folder.string()));
    EXPECT_EQ(text.status, 1) << text.output;
    EXPECT_NE(text.output.find("T-panel: "), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("'crane hook' into 'W-standing' by "), std::string::npos) << text.output;
    const Ran json = runRubicon(fmt::format("audit '{}' --json", folder.string()));
    EXPECT_EQ(json.status, 1);
    EXPECT_NE(json.output.find("\"other\": \"W-standing\""), std::string::npos) << json.output;
    EXPECT_NE(json.output.find("\"clean\": false"), std::string::npos) << json.output;
    // ... and the run as simulated: exit 0.
    const Ran clean = runRubicon(fmt::format("audit -q '{}'", panelRun().string()));
    EXPECT_EQ(clean.status, 0) << clean.output;
    EXPECT_NE(clean.output.find("no penetration deeper than 5 mm"), std::string::npos) << clean.output;
    fs::remove_all(folder);
}

TEST(ReplayAudit, ATruncatedReplayIsRefusedWhereItEnds) {
    const fs::path folder = fs::temp_directory_path() / fmt::format("rubicon-audit-truncated-{}", ::getpid());
    fs::remove_all(folder);
    fs::copy(panelRun(), folder, fs::copy_options::recursive);
    fs::resize_file(folder / "replay.rbr", fs::file_size(folder / "replay.rbr") / 2);
    test::resealRunFolder(folder);  // the manifest agrees: only the replay itself is at fault
    try {
        scenes::auditRun(folder);
        ADD_FAILURE() << "a truncated replay was audited";
    } catch (const InputError& e) {
        const std::string message = e.diagnostics().formatAll();
        EXPECT_NE(message.find("replay.rbr"), std::string::npos) << message;
        EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    }
    const Ran ran = runRubicon(fmt::format("audit '{}'", folder.string()));
    EXPECT_EQ(ran.status, 2) << ran.output;
    EXPECT_NE(ran.output.find("replay.rbr: error: byte "), std::string::npos) << ran.output;
    fs::remove_all(folder);
}
