#pragma once
// Step scripts: robots on a small site and a list of motion steps to try one at a time, to check
// a robot file's motion and collision behaviour without a behaviour or a task plan
// (docs/step-scripts.md).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "rubicon/engine/collision_world.hpp"

namespace rubicon::scenes {

struct ScriptRobot {
    std::string name;
    std::shared_ptr<const engine::RobotModel> model;
    engine::Pose placement = engine::Pose::Identity();
    std::vector<double> initial;
    std::optional<engine::CarriedLoad> load;
};

struct ScriptStep {
    std::size_t robot = 0;  // index into robots
    std::size_t parameter = 0;
    int direction = 1;
    int count = 1;         // how many times to take the step (stops early when blocked)
    bool resting = false;  // touching within the resting tolerance is allowed
    SourceLocation where;
};

struct StepScript {
    std::vector<engine::ObstacleSpec> obstacles;
    std::vector<ScriptRobot> robots;
    std::vector<ScriptStep> steps;
};

// Loads and checks a step script and the robot files it names; throws InputError.
StepScript loadStepScript(const std::filesystem::path& path);

// What happened to one try of a step.
struct StepRecord {
    std::size_t entry = 0;  // which line of the script's steps
    std::string robot;
    std::string step;  // "+tool.theta 1 deg"
    engine::StepOutcome outcome = engine::StepOutcome::valid;
    std::string detail;  // why it was refused
    double time = 0.0;   // process time after the step, seconds
    std::vector<double> values;
};

struct StepRun {
    std::vector<StepRecord> records;
    std::size_t committed = 0;
    std::size_t refused = 0;
    double time = 0.0;
};

// Builds the world and tries every step in order; each entry stops at its first refused step.
StepRun runStepScript(const StepScript& script);

}  // namespace rubicon::scenes
