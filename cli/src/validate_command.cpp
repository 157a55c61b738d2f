#include "validate_command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <map>

#include "console.hpp"
#include "exit_codes.hpp"
#include "rubicon/behaviours/program.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "rubicon/robots/yaml_reader.hpp"
#include "rubicon/scenes/task_plan.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;

namespace {

enum class FileKind { plan, robot, script, unknown };

// The kind of an input file, from its name first and its top-level key second.
FileKind kindOf(const fs::path& path, Diagnostics& d) {
    const std::string name = path.filename().string();
    if (name.ends_with(".robot.yaml")) return FileKind::robot;
    if (name.ends_with(".motion")) return FileKind::script;
    if (name.ends_with(".plan.yaml") || name.ends_with(".plan.yml") || name.ends_with(".plan.json")) return FileKind::plan;
    std::optional<text::YamlFile> file = text::YamlFile::load(path, d);
    if (!file) return FileKind::unknown;
    if (file->root().IsMap() && file->root()["robot"]) return FileKind::robot;
    if (file->root().IsMap() && file->root()["plan"]) return FileKind::plan;
    d.error(file->locate(file->root()), "cannot tell what kind of file this is; expected a task plan (*.plan.yaml, with a "
                                        "'plan:' key), a robot file (*.robot.yaml, with a 'robot:' key) or a behaviour script (*.motion)");
    return FileKind::unknown;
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
    std::vector<std::pair<fs::path, FileKind>> kinds;
    std::vector<Diagnostics> found(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        const FileKind kind = kindOf(files[i], found[i]);
        kinds.emplace_back(files[i], kind);
        if (kind == FileKind::robot)
            if (auto model = robots::loadRobotFile(files[i], found[i])) robots[model->name()] = model;
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
        const auto& [path, kind] = kinds[i];
        Diagnostics& d = found[i];
        std::string note;
        if (kind == FileKind::plan) {
            try {
                const scenes::TaskPlan plan = scenes::loadTaskPlan(path);
                d.append(plan.warnings);
                note = fmt::format(" (task plan '{}': {} components, {} agents, {} tasks)", plan.name, plan.components.size(),
                                   plan.robots.size() + plan.crews.size(), plan.tasks.size());
            } catch (const InputError& e) {
                d.append(e.diagnostics());
            }
        }
        if (kind == FileKind::script) {
            std::optional<behaviours::Script> script = behaviours::loadScript(path, d);
            std::shared_ptr<const engine::RobotModel> robot = forced;
            const std::string stem = path.filename().string();
            for (const auto& [name, model] : robots)
                if (!robot && (stem.starts_with(name + ".") || stem == name + ".motion")) robot = model;
            if (script && robot) {
                behaviours::bindScript(*script, robot, d);
                note = fmt::format(" (for robot '{}')", robot->name());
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
