#include "rubicon/scenes/step_script.hpp"

#include <fmt/format.h>

#include "rubicon/robots/robot_file.hpp"
#include "rubicon/scenes/site.hpp"
#include "rubicon/text/transform_text.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes {

using text::MapReader;

namespace {

void readRobots(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits& defaults, StepScript& script, Diagnostics& d) {
    MapReader map(file, node, "'robots'", d);
    if (!map.valid()) return;
    for (const auto& [key, value] : map.entries()) {
        map.optional(key.Scalar());
        ScriptRobot robot;
        robot.name = key.Scalar();
        MapReader fields(file, value, fmt::format("robot '{}'", robot.name), d);
        if (!fields.valid()) continue;
        if (auto f = fields.required("file")) {
            if (auto path = text::readString(file, *f, "a robot file", d)) {
                Diagnostics robotErrors;
                robot.model = robots::loadRobotFile(file.directory() / *path, robotErrors);
                d.append(robotErrors);
                if (!robot.model) d.note(file.locate(*f), fmt::format("robot file '{}' named here has errors", *path));
            }
        }
        if (auto p = fields.optional("placement")) {
            if (auto pose = text::readConstantPose(file, *p, defaults, d)) robot.placement = *pose;
        }
        if (robot.model) robot.initial = robot.model->initialValues();
        if (auto init = fields.optional("initial"); init && robot.model) {
            if (auto values = readConfiguration(file, *init, *robot.model, robot.name, defaults, d)) robot.initial = *values;
        }
        if (auto load = fields.optional("load")) {
            MapReader l(file, *load, fmt::format("the load of '{}'", robot.name), d);
            engine::CarriedLoad carried;
            carried.name = l.optional("name") ? text::readString(file, *l.optional("name"), "a load's name", d).value_or("load") : "load";
            std::optional<engine::ConvexShape> shape = readShape(file, l, file.locate(*load), defaults, d);
            double density = 0.0;
            if (auto rho = l.optional("density")) density = readDensity(file, *rho, d).value_or(0.0);
            if (auto t = l.optional("tool_to_object")) {
                if (auto pose = text::readConstantPose(file, *t, defaults, d)) carried.toolToObject = *pose;
            }
            l.finish();
            if (shape) {
                carried.mass = engine::volume(*shape) * density;
                carried.pieces.push_back({std::move(*shape), engine::Pose::Identity()});
                robot.load = std::move(carried);
            }
            if (robot.model && !robot.model->load())
                d.error(file.locate(*load), fmt::format("robot '{}' has no 'load' section, so it cannot carry one", robot.name));
        }
        fields.finish();
        script.robots.push_back(std::move(robot));
    }
    map.finish();
}

void readSteps(const text::YamlFile& file, const YAML::Node& node, StepScript& script, Diagnostics& d) {
    if (!node.IsSequence()) {
        d.error(file.locate(node), "'steps' must be a list like [{robot: crane, step: +theta, count: 10}]");
        return;
    }
    for (const YAML::Node& item : node) {
        MapReader fields(file, item, "a step", d);
        if (!fields.valid()) continue;
        ScriptStep step;
        step.where = file.locate(item);
        std::optional<std::string> robotName, stepText;
        if (auto r = fields.required("robot")) robotName = text::readString(file, *r, "a step's robot", d);
        std::optional<YAML::Node> stepNode = fields.required("step");
        if (stepNode) stepText = text::readString(file, *stepNode, "a step", d);
        if (auto c = fields.optional("count")) {
            try {
                step.count = c->as<int>();
            } catch (const YAML::Exception&) {
                step.count = -1;
            }
            if (step.count < 1 || step.count > 1000000) {
                d.error(file.locate(*c), "count must be a whole number from 1 to 1000000");
                step.count = 1;
            }
        }
        if (auto r = fields.optional("resting")) step.resting = text::readBool(file, *r, "resting", d).value_or(false);
        fields.finish();
        if (!robotName || !stepText) continue;
        auto it = std::find_if(script.robots.begin(), script.robots.end(), [&](const ScriptRobot& r) { return r.name == *robotName; });
        if (it == script.robots.end()) {
            std::vector<std::string> names;
            for (const ScriptRobot& r : script.robots) names.push_back(r.name);
            d.error(file.locate(*fields.optional("robot")), fmt::format("unknown robot '{}'; {}", *robotName, text::suggestion(*robotName, names)));
            continue;
        }
        step.robot = static_cast<std::size_t>(it - script.robots.begin());
        if (!it->model) continue;
        std::string name = *stepText;
        if (name.empty() || (name[0] != '+' && name[0] != '-')) {
            d.error(file.locate(*stepNode), "a step is a sign and a parameter, like '+tool.theta' or '-z'");
            continue;
        }
        step.direction = name[0] == '+' ? 1 : -1;
        name = text::canonicalName(name.substr(1));
        std::optional<std::size_t> p = it->model->findParameter(name);
        if (!p || !it->model->parameter(*p).steppable()) {
            d.error(file.locate(*stepNode), fmt::format("robot '{}' has no steppable parameter '{}'", it->name, name));
            continue;
        }
        step.parameter = *p;
        script.steps.push_back(step);
    }
}

}  // namespace

StepScript loadStepScript(const std::filesystem::path& path) {
    Diagnostics d;
    std::optional<text::YamlFile> file = text::YamlFile::load(path, d);
    if (!file) throw InputError(std::move(d));
    StepScript script;
    MapReader root(*file, file->root(), "a step script", d);
    if (root.valid()) {
        const units::DefaultUnits defaults = text::readDefaultUnits(*file, root.optional("units"), d);
        if (auto obstacles = root.optional("obstacles")) script.obstacles = readObstacles(*file, *obstacles, defaults, d);
        if (auto robots = root.required("robots")) readRobots(*file, *robots, defaults, script, d);
        if (auto steps = root.required("steps")) readSteps(*file, *steps, script, d);
        root.finish();
    }
    if (d.hasErrors()) throw InputError(std::move(d));
    return script;
}

StepRun runStepScript(const StepScript& script) {
    engine::CollisionWorld world;
    for (const engine::ObstacleSpec& o : script.obstacles) world.addObstacle(o);
    std::vector<engine::RobotId> ids;
    for (const ScriptRobot& r : script.robots) {
        ids.push_back(world.addRobot(r.name, r.model, r.placement, r.initial));
        if (r.load) world.attachLoad(ids.back(), *r.load);
    }
    StepRun run;
    for (std::size_t entry = 0; entry < script.steps.size(); ++entry) {
        const ScriptStep& s = script.steps[entry];
        const engine::RobotId id = ids[s.robot];
        const engine::RobotModel& model = world.model(id);
        const engine::MotionStep step = engine::fullStep(model, s.parameter, s.direction);
        for (int i = 0; i < s.count; ++i) {
            engine::StepVerdict verdict = world.checkStep(id, step, engine::ContactPolicy{s.resting});
            StepRecord record;
            record.entry = entry;
            record.robot = script.robots[s.robot].name;
            record.step = engine::describe(model, step);
            record.outcome = verdict.outcome;
            if (verdict.valid()) {
                world.setConfiguration(id, verdict.values);
                run.time += engine::stepDuration(model, step);
                ++run.committed;
            } else {
                record.detail = engine::describe(model, step, verdict);
                ++run.refused;
            }
            record.time = run.time;
            record.values.assign(world.configuration(id).begin(), world.configuration(id).end());
            run.records.push_back(std::move(record));
            if (!verdict.valid()) break;
        }
    }
    return run;
}

}  // namespace rubicon::scenes
