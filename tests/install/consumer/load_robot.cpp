// Loads a shipped robot file from the installed data with the installed library, and prints what
// it read: the install test checks the robot's name and its parts.
#include <cstdio>

#include "rubicon/robots/robot_file.hpp"

int main() {
    const auto crane = rubicon::robots::loadRobotFile(RUBICON_DATA_DIR "/robots/tower-crane.robot.yaml");
    std::printf("%s: %zu parts\n", crane->name().c_str(), crane->parts().size());
    return 0;
}
