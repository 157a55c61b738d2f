#include "test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rubicon/robots/robot_file.hpp"

namespace rubicon::test {

namespace fs = std::filesystem;

fs::path sourceRoot() { return fs::path(RUBICON_SOURCE_ROOT); }

fs::path temporaryFolder() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? fmt::format("{}.{}", info->test_suite_name(), info->name()) : "rubicon-test";
    for (char& c : name)
        if (c == '/') c = '_';
    fs::path folder = fs::temp_directory_path() / "rubicon-tests" / name;
    static std::string last;
    if (last != folder.string()) {
        fs::remove_all(folder);
        last = folder.string();
    }
    fs::create_directories(folder);
    return folder;
}

fs::path writeFile(const std::string& name, const std::string& text) {
    fs::path path = temporaryFolder() / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

std::shared_ptr<const engine::RobotModel> robotFromText(const std::string& yaml, const std::string& name) {
    Diagnostics d;
    auto model = robots::loadRobotFile(writeFile(name, yaml), d);
    EXPECT_TRUE(model) << d.formatAll();
    return model;
}

Diagnostics robotErrors(const std::string& yaml, const std::string& name) {
    Diagnostics d;
    auto model = robots::loadRobotFile(writeFile(name, yaml), d);
    EXPECT_FALSE(model) << "expected the robot file to be refused";
    return d;
}

std::shared_ptr<const engine::RobotModel> shippedRobot(const std::string& fileName) {
    return robots::loadRobotFile(sourceRoot() / "robots" / fileName);
}

engine::ObstacleSpec box(const std::string& name, const Eigen::Vector3d& size, const Eigen::Vector3d& centre, engine::ObstacleKind kind) {
    engine::ObstacleSpec spec;
    spec.name = name;
    spec.kind = kind;
    spec.pieces.push_back({engine::BoxShape{0.5 * size}, engine::Pose::Identity()});
    spec.pose = engine::Pose::Identity();
    spec.pose.translation() = centre;
    return spec;
}

std::shared_ptr<const engine::RobotModel> boxRobot(const Eigen::Vector3d& size, double linearStep, double angularStepDeg) {
    return robotFromText(fmt::format(R"(
robot: box
base:
  parameters:
    x: {{initial: 0, step: {0}, min: -1000, max: 1000}}
    y: {{initial: 0, step: {0}, min: -1000, max: 1000}}
    z: {{initial: 0, step: {0}, min: -1000, max: 1000}}
    theta: {{initial: 0, step: {1} deg, min: -720, max: 720}}
parts:
  body: {{frame: base, box: [{2}, {3}, {4}]}}
load: {{max: 10 t}}
)",
                                     linearStep, angularStepDeg, size.x(), size.y(), size.z()),
                         "box.robot.yaml");
}

}  // namespace rubicon::test
