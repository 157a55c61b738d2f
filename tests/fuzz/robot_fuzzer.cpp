// libFuzzer target: the robot-file loader (YAML, units, expressions, transforms, frames, parts,
// meshes named relative to the file: tests/data/meshes) on arbitrary bytes; a robot that loads is
// put through forward kinematics at its initial configuration. Errors in the input are expected
// (located diagnostics); anything else is a bug (fuzz_support.hpp).
#include <vector>

#include "fuzz_support.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/robots/robot_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path path = rubicon::fuzz::writeInput("fuzz.robot.yaml", data, size);
    rubicon::Diagnostics diagnostics;
    std::shared_ptr<const rubicon::engine::RobotModel> model = rubicon::robots::loadRobotFile(path, diagnostics);
    if (!model) {
        rubicon::fuzz::checkLocated(diagnostics);
        return 0;
    }
    if (diagnostics.hasErrors()) rubicon::fuzz::bug("a robot loaded despite errors");
    (void)diagnostics.formatAll();  // warnings
    const std::vector<double> values = model->initialValues();
    std::vector<rubicon::engine::Pose> frames(model->frames().size(), rubicon::engine::Pose::Identity());
    rubicon::engine::computeFramePoses(*model, rubicon::engine::Pose::Identity(), values, frames);
    return 0;
}
