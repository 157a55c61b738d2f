#pragma once
// Helpers shared by rubicon's tests: inline robot files, the shipped data folders, small worlds.

#include <filesystem>
#include <memory>
#include <string>

#include "rubicon/engine/collision_world.hpp"
#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::test {

// The repository's root (set by CMake), for the shipped robot files and scenes.
std::filesystem::path sourceRoot();
// A fresh, empty temporary folder for this test.
std::filesystem::path temporaryFolder();
// Writes `text` to a file in the temporary folder and returns its path.
std::filesystem::path writeFile(const std::string& name, const std::string& text);

// Loads a robot file written inline; fails the test with the diagnostics if it does not load.
std::shared_ptr<const engine::RobotModel> robotFromText(const std::string& yaml, const std::string& name = "test.robot.yaml");
// Loads a robot file expecting errors; returns the diagnostics.
Diagnostics robotErrors(const std::string& yaml, const std::string& name = "test.robot.yaml");
std::shared_ptr<const engine::RobotModel> shippedRobot(const std::string& fileName);

// A static box obstacle.
engine::ObstacleSpec box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                         engine::ObstacleKind kind = engine::ObstacleKind::site);

// A free-flying box robot: base x, y, z, theta (rule 2 each), one box part of the given size.
std::shared_ptr<const engine::RobotModel> boxRobot(const Eigen::Vector3d& size, double linearStep = 0.5, double angularStepDeg = 5.0);

}  // namespace rubicon::test
