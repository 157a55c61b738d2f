#include "validate_command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <map>

#include "console.hpp"
#include "exit_codes.hpp"
#include "rubicon/behaviours/program.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;

namespace {

enum class FileKind { plan, robot, script, unknown };

// One input file, read once (it may be a pipe, which can be read only once): its text, what kind of
// file it is (by its name first, its top-level key second), and its YAML when it is YAML.
struct Input {
    FileKind kind = FileKind::unknown;
    std::shared_ptr<const SourceText> source;
    std::optional<text::YamlFile> yaml;
};

Input readInput(const fs::path& path, Diagnostics& d) {
    Input in;
    in.source = text::readSourceFile(path, d);
    if (!in.source) return in;
    const std::string name = path.filename().string();
    if (name.ends_with(".motion")) {
        in.kind = FileKind::script;
        return in;
    }
    in.yaml = text::YamlFile::parse(in.source, d);
    if (!in.yaml) return in;
    if (name.ends_with(".robot.yaml")) in.kind = FileKind::robot;
    else if (name.ends_with(".plan.yaml") || name.ends_with(".plan.yml") || name.ends_with(".plan.json")) in.kind = FileKind::plan;
    else if (in.yaml->root().IsMap() && in.yaml->root()["robot"]) in.kind = FileKind::robot;
    else if (in.yaml->root().IsMap() && in.yaml->root()["plan"]) in.kind = FileKind::plan;
    else
        d.error(in.yaml->locate(in.yaml->root()),
                "cannot tell what kind of file this is; expected a task plan (*.plan.yaml, with a "
                "'plan:' key), a robot file (*.robot.yaml, with a 'robot:' key) or a behaviour script (*.motion)");
    return in;
}

}  // namespace

int runValidate(const std::vector<fs::path>& files, const fs::path& robotOption, bool quiet) {
    std::size_t bad = 0;
    std::map<std::string, std::shared_ptr<const engine::RobotModel>> robots;  // by robot name
    std::shared_ptr<const engine::RobotModel> forced;
    if (!robotOption.empty()) {
        Diagnostics d;
        forced = robots::loadRobotFile(robotOption, d);
        if (!d.all().empty()) err(d.formatAll());
        if (!forced) return kExitBadInput;
    }
    std::vector<Input> inputs(files.size());
    std::vector<Diagnostics> found(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        inputs[i] = readInput(files[i], found[i]);
        if (inputs[i].kind == FileKind::robot)
            if (auto model = robots::loadRobotFile(*inputs[i].yaml, found[i])) robots[model->name()] = model;
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        const fs::path& path = files[i];
        const FileKind kind = inputs[i].kind;
        Diagnostics& d = found[i];
        std::string note;
        if (kind == FileKind::plan) {
            try {
                const scenes::TaskPlan plan = scenes::loadTaskPlan(*inputs[i].yaml);
                d.append(plan.warnings);
                note = fmt::format(" (task plan '{}': {} components, {} agents, {} tasks)", printable(plan.name), plan.components.size(),
                                   plan.robots.size() + plan.crews.size(), plan.tasks.size());
            } catch (const InputError& e) {
                d.append(e.diagnostics());
            }
        }
        if (kind == FileKind::script) {
            std::optional<behaviours::Script> script = behaviours::parseScript(inputs[i].source, d);
            std::shared_ptr<const engine::RobotModel> robot = forced;
            const std::string stem = path.filename().string();
            for (const auto& [name, model] : robots)
                if (!robot && (stem.starts_with(name + ".") || stem == name + ".motion")) robot = model;
            if (script && robot) {
                behaviours::bindScript(*script, robot, d);
                note = fmt::format(" (for robot '{}')", printable(robot->name()));
            } else if (script) {
                note = " (syntax only: give its robot file too, or --robot, to check its names)";
            }
            d.sortByLocation();
        }
        if (!d.all().empty()) err(d.formatAll());
        if (d.hasErrors()) {
            ++bad;
        } else if (!quiet) {
            say("{}: ok{}\n", printable(path.string()), note);
        }
    }
    if (bad > 0) {
        complain("{} of {} file{} invalid\n", bad, files.size(), files.size() == 1 ? "" : "s");
        return kExitBadInput;
    }
    return kExitOk;
}

}  // namespace rubicon::cli
