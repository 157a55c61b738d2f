#pragma once
// Small scenes for the behaviour tests: a crane lifting a wall panel, a tow-motor and a pallet.

#include <string>
#include <vector>

#include "rubicon/behaviours/runner.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "test_support.hpp"

namespace rubicon::test {

// A 5 x 0.18 x 2.7 m precast wall panel of 2,400 kg/m3, its frame at its centre.
behaviours::PickAndPlaceTask wallPanelTask(const std::string& name, const engine::Pose& pick, const engine::Pose& place);
// A 1.2 x 1.0 x 0.144 m pallet (three runners and a deck, its frame at its centre) with 1 t on it.
behaviours::PickAndPlaceTask palletTask(const std::string& name, const engine::Pose& pick, const engine::Pose& place);

engine::Pose at(double x, double y, double z, double yawDegrees = 0.0);

// A plan's robot task as the audit takes it (behaviours::auditTrack): its component, picked up
// where the task says or at the component's delivery, set down where the task says or at its
// placement.
behaviours::PickAndPlaceTask auditedJob(const scenes::TaskPlan& plan, std::size_t task);

// Consecutive committed steps of the same command, merged: what a trace shows a person.
struct Run {
    const behaviours::BoundCommand* command;
    behaviours::Phase phase;
    std::size_t steps;
};
std::vector<Run> runsOf(const behaviours::TaskRun& run);

// The errors of `e`, each as "line:column: message" (warnings left out).
std::vector<std::string> errorLines(const InputError& e);

// The outcome of the task `id` in a simulation's result; throws std::out_of_range if it has none.
const scenes::TaskOutcome& taskOutcome(const scenes::SimulationResult& result, const std::string& id);
std::string describe(const std::vector<Run>& runs);

}  // namespace rubicon::test
