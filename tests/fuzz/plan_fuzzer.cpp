// libFuzzer target: the task-plan loader on arbitrary bytes (YAML, and JSON, which it reads as
// YAML; the seeds have both): every field and every reference. The plan is written into a scratch
// folder where the shipped plans' references ("../../robots/tower-crane.robot.yaml",
// "../../../behaviours/tow-motor.motion", meshes/*) resolve to the source tree's files
// (fuzz_support.hpp), so the robot files, scripts and meshes they name are loaded too. Errors in
// the input are expected (InputError, located); anything else is a bug.
#include "fuzz_support.hpp"
#include "rubicon/scenes/task_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::filesystem::path path = rubicon::fuzz::writeInput("fuzz.plan.yaml", data, size);
    try {
        const rubicon::scenes::TaskPlan plan = rubicon::scenes::loadTaskPlan(path);
        (void)plan;
    } catch (const rubicon::InputError& e) {
        rubicon::fuzz::checkLocated(e.diagnostics());
    }
    return 0;
}
