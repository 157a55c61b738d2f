// Loading task plans (docs/task-plans.md): every field checked, every reference resolved.
#include "rubicon/scenes/task_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <queue>
#include <tuple>

#include "calendar_plan.hpp"
#include "lifts.hpp"
#include "plan_schedule.hpp"
#include "plan_world.hpp"
#include "rubicon/robots/mesh_import.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "rubicon/scenes/site.hpp"
#include "rubicon/text/shape_text.hpp"
#include "rubicon/text/transform_text.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::scenes {

namespace fs = std::filesystem;
using text::MapReader;
using text::YamlFile;

namespace {

class PlanLoader {
public:
    PlanLoader(const YamlFile& file, Diagnostics& d) : file_(file), d_(d) {}

    TaskPlan load() {
        TaskPlan plan;
        plan.file = file_.source()->path;
        MapReader root(file_, file_.root(), "a task plan", d_);
        if (!root.valid()) return plan;
        if (auto n = root.required("plan")) plan.name = text::readString(file_, *n, "'plan' (its name)", d_).value_or("");
        root.optional("description");
        if (auto n = root.optional("currency")) plan.currency = text::readString(file_, *n, "'currency'", d_).value_or("JPY");
        defaults_ = text::readDefaultUnits(file_, root.optional("units"), d_);
        if (auto n = root.optional("wait_limit")) {
            if (auto t = text::readQuantity(file_, *n, units::time, defaults_, "'wait_limit'", d_)) {
                if (*t < 0.0) d_.error(file_.locate(*n), "'wait_limit' must not be negative");
                else if (durationBounded(*t, *n, "'wait_limit'")) plan.waitLimit = *t;
            }
        }
        if (auto n = root.optional("planner_seed")) {
            if (auto seed = count(*n, "'planner_seed'", 0, std::numeric_limits<std::int64_t>::max())) plan.plannerSeed = *seed;
        }
        if (auto n = root.optional("lifts")) plan.lifts = detail::readLiftThresholds(file_, *n, d_);
        if (auto n = root.optional("calendar")) plan.calendar = detail::readCalendar(file_, *n, d_);
        if (auto n = root.required("site")) readSite(*n, plan);
        if (auto n = root.required("components")) readComponents(*n, plan);
        if (auto n = root.required("agents")) readAgents(*n, plan);
        plan.robotPriority.assign(plan.robots.size(), plan.robots.size());
        if (auto n = root.optional("priority")) readPriority(*n, plan);
        std::optional<YAML::Node> zones = root.optional("keep_out");
        if (auto n = root.required("tasks")) readTasks(*n, plan);
        if (zones) readZones(*zones, plan);
        std::optional<YAML::Node> schedule = root.optional("schedule");
        if (schedule && !d_.hasErrors()) detail::applySchedule(file_, *schedule, defaults_, plan, d_);
        root.finish();
        if (!d_.hasErrors()) checkPlan(plan);
        if (!d_.hasErrors()) checkStartStates(plan);
        if (!d_.hasErrors()) warnOfZonesOnTheirOwnRobot(plan);
        if (!d_.hasErrors()) resolveStagedPickUps(plan);
        return plan;
    }

private:
    SourceLocation at(const YAML::Node& n) const { return file_.locate(n); }

    // A whole number from `least` to `most`.
    std::optional<std::uint64_t> count(const YAML::Node& n, std::string_view what, std::int64_t least, std::int64_t most) {
        long long value = 0;
        bool whole = false;
        if (n.IsScalar()) {
            const std::string& text = n.Scalar();
            std::size_t used = 0;
            try {
                value = std::stoll(text, &used);
                whole = used == text.size() && !text.empty();
            } catch (const std::exception&) {}
        }
        if (!whole || value < least || value > most) {
            d_.error(at(n), fmt::format("{} is a whole number from {} to {}", what, least, most));
            return std::nullopt;
        }
        return static_cast<std::uint64_t>(value);
    }

    // `planner: none`, `planner: RRTConnect`, or `planner: {algorithm: ..., budget: ..., seed: ...}`.
    std::optional<behaviours::PlannerSettings> readPlanner(const YAML::Node& n, std::uint64_t seed) {
        behaviours::PlannerSettings settings;
        settings.seed = seed;
        auto algorithm = [&](const YAML::Node& name) {
            const std::optional<std::string> text = text::readString(file_, name, "a planner", d_);
            if (!text) return false;
            if (*text == "none") {
                settings.algorithm = "none";
                return true;
            }
            const auto& names = behaviours::plannerAlgorithms();
            if (std::find(names.begin(), names.end(), *text) == names.end()) {
                std::vector<std::string> choices = names;
                choices.push_back("none");
                std::string message = fmt::format("no planner '{}'; {}", *text, text::suggestion(*text, choices));
                if (text::closestMatch(*text, choices)) {
                    message += " (the planners are ";
                    for (std::size_t i = 0; i < choices.size(); ++i) message += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
                    message += ")";
                }
                d_.error(at(name), message);
                return false;
            }
            settings.algorithm = *text;
            return true;
        };
        if (n.IsScalar()) {
            if (!algorithm(n)) return std::nullopt;
            return settings;
        }
        MapReader f(file_, n, "'planner'", d_);
        if (!f.valid()) return std::nullopt;
        bool ok = true;
        if (auto a = f.optional("algorithm")) ok = algorithm(*a) && ok;
        if (auto b = f.optional("budget")) {
            if (auto v = count(*b, "a planner's budget (step checks)", 1, static_cast<std::int64_t>(kMaxPlannerBudget))) settings.budget = *v;
            else ok = false;
        }
        if (auto s = f.optional("seed")) {
            if (auto v = count(*s, "a planner's seed", 0, std::numeric_limits<std::int64_t>::max())) settings.seed = *v;
            else ok = false;
        }
        f.finish();
        if (!ok) return std::nullopt;
        return settings;
    }

    bool durationBounded(double seconds, const YAML::Node& n, std::string_view what) {
        if (seconds <= kMaxDuration) return true;
        d_.error(at(n),
                 fmt::format("{} is {:.10g} s ({:.4g} days); rubicon takes durations of at most 365 days ({:.0f} s)", what, seconds,
                             seconds / 86400.0, kMaxDuration));
        return false;
    }

    // An hourly cost: not negative, and small enough that every total stays a number.
    std::optional<double> hourlyCost(const YAML::Node& n) {
        std::optional<double> cost = text::readQuantity(file_, n, units::dimensionless, defaults_, "an hourly cost", d_);
        if (!cost) return std::nullopt;
        if (*cost < 0.0) {
            d_.error(at(n), "an hourly cost must not be negative");
            return std::nullopt;
        }
        if (*cost > kMaxHourlyCost) {
            d_.error(at(n),
                     fmt::format("an hourly cost is {:.10g}; rubicon takes hourly costs of at most {:.0f} (a robot, or a person of a "
                                 "crew)",
                                 *cost, kMaxHourlyCost));
            return std::nullopt;
        }
        return *cost + 0.0;  // never -0
    }

    std::optional<std::string> id(const YAML::Node& key, std::string_view what) {
        const std::string name = key.Scalar();
        const bool ok = !name.empty() &&
            std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_' || c == '.'; });
        if (!ok) {
            d_.error(at(key), fmt::format("'{}' is not a valid {} id: use letters, digits, '-', '_' and '.'", name, what));
            return std::nullopt;
        }
        return name;
    }

    std::optional<engine::Pose> pose(const YAML::Node& n) { return text::readConstantPose(file_, n, defaults_, d_); }

    void readSite(const YAML::Node& node, TaskPlan& plan) {
        MapReader site(file_, node, "'site'", d_);
        if (!site.valid()) return;
        if (auto g = site.optional("ground")) {
            MapReader ground(file_, *g, "'site.ground'", d_);
            Eigen::Vector2d size(200, 200), centre(0, 0);
            auto pair = [&](const YAML::Node& n, Eigen::Vector2d& out, const char* what) {
                if (!n.IsSequence() || n.size() != 2) {
                    d_.error(at(n), fmt::format("{} is a list of two lengths, like [160, 120]", what));
                    return;
                }
                for (std::size_t i = 0; i < 2; ++i)
                    if (auto q = text::readQuantity(file_, n[i], units::length, defaults_, what, d_)) out[static_cast<Eigen::Index>(i)] = *q;
            };
            if (auto n = ground.optional("size")) pair(*n, size, "the ground's size");
            if (auto n = ground.optional("centre")) pair(*n, centre, "the ground's centre");
            ground.finish();
            if ((size.array() <= 0.0).any()) d_.error(at(*g), "the ground's size must be positive");
            engine::ObstacleSpec spec;
            spec.name = "ground";
            spec.kind = engine::ObstacleKind::ground;
            spec.pieces.push_back({engine::BoxShape{Eigen::Vector3d(size.x() / 2, size.y() / 2, 0.5)}, engine::Pose::Identity()});
            spec.pose.translation() = Eigen::Vector3d(centre.x(), centre.y(), -0.5);
            plan.site.push_back(std::move(spec));
        }
        if (auto o = site.optional("obstacles")) {
            for (auto& spec : readObstacles(file_, *o, defaults_, d_)) plan.site.push_back(std::move(spec));
        }
        site.finish();
    }

    void readComponents(const YAML::Node& node, TaskPlan& plan) {
        MapReader map(file_, node, "'components'", d_);
        if (!map.valid()) return;
        for (const auto& [key, value] : map.entries()) {
            map.optional(key.Scalar());
            std::optional<std::string> name = id(key, "component");
            if (!name) continue;
            ComponentSpec c;
            c.id = *name;
            c.where = at(key);
            MapReader f(file_, value, fmt::format("component '{}'", c.id), d_);
            if (!f.valid()) continue;
            bool ok = true;
            if (auto k = f.required("kind")) c.kind = text::readString(file_, *k, "a component's kind", d_).value_or("");
            ok = ok && readComponentShape(f, c);
            std::optional<YAML::Node> mass = f.optional("mass");
            std::optional<YAML::Node> density = f.optional("density");
            double volume = 0.0;
            for (const auto& piece : c.pieces) volume += engine::volume(piece.shape);
            if (mass.has_value() == density.has_value()) {
                d_.error(c.where, fmt::format("component '{}' needs exactly one of mass or density", c.id));
                ok = false;
            } else if (mass) {
                std::optional<double> m = text::readQuantity(file_, *mass, units::mass, defaults_, "a component's mass", d_);
                if (m && *m <= 0.0) d_.error(at(*mass), "a component's mass must be positive");
                ok = ok && m && *m > 0.0;
                if (m) c.mass = *m;
            } else {
                std::optional<double> rho = readDensity(file_, *density, d_);
                ok = ok && rho && *rho > 0.0;
                if (rho && *rho <= 0.0) d_.error(at(*density), "a density must be positive");
                if (rho) c.mass = *rho * volume;
            }
            if (auto n = f.required("delivery")) {
                if (auto p = pose(*n)) c.delivery = *p;
                else ok = false;
            } else {
                ok = false;
            }
            if (auto n = f.required("placement")) {
                if (auto p = pose(*n)) c.placement = *p;
                else ok = false;
            } else {
                ok = false;
            }
            if (auto n = f.optional("hold")) {
                if (auto p = pose(*n)) c.hold = *p;
                else ok = false;
            }
            if (auto n = f.optional("colour")) c.colour = readColour(*n);
            if (auto n = f.optional("source")) c.source = readComponentSource(file_, *n, d_);
            f.finish();
            if (ok && (piecesInPlan_ += c.pieces.size()) > kMaxPlanPieces) {
                if (!reportedTooManyPieces_)
                    d_.error(c.where,
                             fmt::format("with component '{}' the plan has more than {} convex pieces in all; rubicon takes at "
                                         "most that many",
                                         c.id, kMaxPlanPieces));
                reportedTooManyPieces_ = true;
                ok = false;
            }
            if (ok) {
                componentIndex_[c.id] = plan.components.size();
                plan.components.push_back(std::move(c));
            } else {
                brokenComponents_.push_back(c.id);
            }
        }
        map.finish();
    }

    engine::Colour readColour(const YAML::Node& n) {
        unsigned r = 0, g = 0, b = 0;
        if (n.IsScalar() && n.Scalar().size() == 7 && n.Scalar()[0] == '#' && std::sscanf(n.Scalar().c_str() + 1, "%2x%2x%2x", &r, &g, &b) == 3)
            return engine::Colour{float(r) / 255.f, float(g) / 255.f, float(b) / 255.f};
        d_.error(at(n), "a colour is written '#rrggbb', like '#b8b0a0'");
        return {};
    }

    bool readComponentShape(MapReader& f, ComponentSpec& c) {
        std::optional<YAML::Node> box = f.optional("box");
        std::optional<YAML::Node> cylinder = f.optional("cylinder");
        std::optional<YAML::Node> boxes = f.optional("boxes");
        std::optional<YAML::Node> mesh = f.optional("mesh");
        if (int(box.has_value()) + int(cylinder.has_value()) + int(boxes.has_value()) + int(mesh.has_value()) != 1) {
            d_.error(c.where, fmt::format("component '{}' needs exactly one shape: box, cylinder, boxes or mesh", c.id));
            return false;
        }
        if (mesh) {
            // Its frame is the mesh file's origin; its convex pieces collide, as a robot part's do.
            std::optional<robots::MeshShape> shape = robots::readMeshShape(file_, *mesh, fmt::format("component '{}'", c.id), defaults_, d_);
            if (shape) c.pieces = std::move(shape->pieces);
            return shape.has_value();
        }
        if (box) {
            std::optional<engine::BoxShape> b = text::readBox(file_, *box, defaults_, d_);
            if (b) c.pieces.push_back({*b, engine::Pose::Identity()});
            return b.has_value();
        }
        if (cylinder) {
            std::optional<engine::CylinderShape> s = text::readCylinder(file_, *cylinder, defaults_, d_);
            if (s) c.pieces.push_back({*s, engine::Pose::Identity()});
            return s.has_value();
        }
        if (!boxes->IsSequence() || boxes->size() == 0) {
            d_.error(at(*boxes), "'boxes' is a list of {box: [sx, sy, sz], pose: '...'}");
            return false;
        }
        if (boxes->size() > engine::kMaxPiecesPerBody) {
            d_.error(at(*boxes),
                     fmt::format("component '{}' has {} boxes; rubicon takes at most {} pieces for one body", c.id, boxes->size(),
                                 engine::kMaxPiecesPerBody));
            return false;
        }
        bool ok = true;
        for (const YAML::Node& item : *boxes) {
            MapReader piece(file_, item, fmt::format("a box of component '{}'", c.id), d_);
            if (!piece.valid()) {
                ok = false;
                continue;
            }
            std::optional<engine::BoxShape> b;
            if (auto n = piece.required("box")) b = text::readBox(file_, *n, defaults_, d_);
            engine::Pose offset = engine::Pose::Identity();
            if (auto n = piece.optional("pose")) {
                if (auto p = pose(*n)) offset = *p;
                else ok = false;
            }
            piece.finish();
            if (b) c.pieces.push_back({*b, offset});
            else ok = false;
        }
        return ok;
    }

    void readAgents(const YAML::Node& node, TaskPlan& plan) {
        MapReader map(file_, node, "'agents'", d_);
        if (!map.valid()) return;
        for (const auto& [key, value] : map.entries()) {
            map.optional(key.Scalar());
            std::optional<std::string> name = id(key, "agent");
            if (!name) continue;
            MapReader f(file_, value, fmt::format("agent '{}'", *name), d_);
            if (!f.valid()) continue;
            if (f.optional("crew")) {
                readCrew(*name, key, f, plan);
            } else {
                readRobot(*name, key, f, plan);
            }
        }
        map.finish();
    }

    // `slewing_sectors: [{from: 200 deg, to: 250 deg}, {from: 90, to: 120, with_load: true}]`: the
    // bearings (from the site's x, counter-clockwise) a crane's tool may not enter (with a load).
    std::optional<std::vector<behaviours::SlewSector>> readSectors(const YAML::Node& node, const RobotAgent& robot, SourceLocation where) {
        bool slews = false;
        for (const engine::ParameterSpec& p : robot.model->parameters())
            slews = slews || (p.transform == engine::TransformId::tool && p.axis == engine::Axis::theta && p.steppable());
        if (!slews) {
            d_.error(where,
                     fmt::format("robot '{}' does not slew (its tool has no theta of its own): slewing sectors are for cranes; "
                                 "keep a robot that drives out of a place with a keep-out zone",
                                 robot.id));
            return std::nullopt;
        }
        if (!node.IsSequence() || node.size() == 0) {
            d_.error(at(node), "'slewing_sectors' is a list like [{from: 200 deg, to: 250 deg}, {from: 90, to: 120, with_load: true}]");
            return std::nullopt;
        }
        std::vector<behaviours::SlewSector> sectors;
        bool ok = true;
        for (const YAML::Node& item : node) {
            MapReader f(file_, item, "a slewing sector", d_);
            if (!f.valid()) {
                ok = false;
                continue;
            }
            behaviours::SlewSector sector;
            const auto from = f.required("from"), to = f.required("to");
            double a = 0.0, b = 0.0;
            bool bothRead = true;
            for (auto [field, into, what] : {std::tuple{from, &a, "a sector's 'from'"}, std::tuple{to, &b, "a sector's 'to'"}}) {
                std::optional<double> angle;
                if (field) angle = text::readQuantity(file_, *field, units::angle, defaults_, what, d_);
                if (angle) *into = *angle;
                else bothRead = false;
            }
            if (auto n = f.optional("with_load")) {
                if (auto loaded = text::readBool(file_, *n, "'with_load'", d_)) sector.loadedOnly = *loaded;
                else ok = false;
            }
            f.finish();
            if (!bothRead) {
                ok = false;
                continue;
            }
            sector.from = a;
            sector.to = b;
            sector.name = fmt::format("slewing sector {} of {} ({:g} deg to {:g} deg{})", sectors.size() + 1, robot.id, a / units::degree,
                                      b / units::degree, sector.loadedOnly ? ", with a load" : "");
            sectors.push_back(std::move(sector));
        }
        if (!ok) return std::nullopt;
        return sectors;
    }

    // `priority: [crane-1, crane-2]`: robots, highest first.
    void readPriority(const YAML::Node& node, TaskPlan& plan) {
        if (!node.IsSequence()) {
            d_.error(at(node), "'priority' is a list of robots, the one with right of way first, like [crane-1, crane-2]");
            return;
        }
        std::vector<std::string> robots;
        for (const RobotAgent& r : plan.robots) robots.push_back(r.id);
        std::size_t rank = 0;
        for (const YAML::Node& item : node) {
            const std::string name = item.IsScalar() ? item.Scalar() : std::string();
            if (crewIndex_.count(name)) {
                d_.error(at(item), fmt::format("'{}' is a crew: priority is between robots (a crew never stands in a robot's way)", name));
                continue;
            }
            auto it = robotIndex_.find(name);
            if (it == robotIndex_.end()) {
                if (std::find(brokenAgents_.begin(), brokenAgents_.end(), name) != brokenAgents_.end()) continue;
                d_.error(at(item), fmt::format("no robot '{}' among the agents; {}", name, text::suggestion(name, robots)));
                continue;
            }
            if (plan.robotPriority[it->second] != plan.robots.size()) {
                d_.error(at(item), fmt::format("robot '{}' is listed twice in 'priority'", name));
                continue;
            }
            plan.robotPriority[it->second] = rank++;
        }
    }

    void readCrew(const std::string& name, const YAML::Node& key, MapReader& f, TaskPlan& plan) {
        CrewAgent crew;
        crew.id = name;
        crew.where = at(key);
        const YAML::Node size = *f.optional("crew");
        bool ok = true;
        // Keys only a robot takes: said so, rather than "unknown key".
        static constexpr std::pair<std::string_view, std::string_view> kRobotOnly[] = {
            {"planner", "a crew has no planner (a planner searches for a robot's motion); give 'planner' to a robot"},
            {"configure", "a crew has no dimensions to configure (a robot file declares them); give 'configure' to a robot"},
        };
        for (const auto& [robotKey, why] : kRobotOnly) {
            if (!f.optional(robotKey)) continue;
            d_.error(f.keyLocation(robotKey), fmt::format("'{}' is a crew: {}", name, why));
            ok = false;
        }
        try {
            crew.size = size.as<int>();
        } catch (const YAML::Exception&) {
            crew.size = 0;
        }
        if (crew.size < 1 || crew.size > 1000) {
            d_.error(at(size), "a crew's size is a whole number of people from 1 to 1000");
            ok = false;
        }
        if (auto n = f.optional("hourly_cost")) {
            std::optional<double> cost = hourlyCost(*n);
            if (cost) crew.hourlyCostPerPerson = *cost;
            ok = ok && cost;
        }
        f.finish();
        if (ok) {
            crewIndex_[crew.id] = plan.crews.size();
            plan.crews.push_back(std::move(crew));
        } else {
            brokenAgents_.push_back(name);
        }
    }

    void readRobot(const std::string& name, const YAML::Node& key, MapReader& f, TaskPlan& plan) {
        RobotAgent robot;
        robot.id = name;
        robot.where = at(key);
        bool ok = true;
        std::optional<YAML::Node> robotNode = f.required("robot");
        std::optional<YAML::Node> behaviourNode = f.required("behaviour");
        robots::Configuration configuration;
        if (auto n = f.optional("configure")) {
            if (auto settings = readConfigure(*n)) configuration = std::move(*settings);
            else ok = false;
        }
        std::string robotKey;
        if (robotNode) {
            if (auto path = text::readString(file_, *robotNode, "a robot file", d_)) {
                robot.robotFile = (file_.directory() / *path).lexically_normal();
                robotKey = fs::weakly_canonical(robot.robotFile).string();
                for (const robots::DimensionSetting& s : configuration) robotKey += fmt::format("|{}={:a}", s.name, s.value);
                robot.model = loadRobot(robot.robotFile, robotKey, configuration, *robotNode);
            }
        }
        ok = ok && robot.model;
        if (behaviourNode && robot.model) {
            if (auto path = text::readString(file_, *behaviourNode, "a behaviour script", d_)) {
                robot.behaviourFile = (file_.directory() / *path).lexically_normal();
                robot.behaviour = loadBehaviour(robot.behaviourFile, robotKey, robot.model, *behaviourNode);
            }
            ok = ok && robot.behaviour;
        }
        if (auto n = f.optional("placement")) {
            if (auto p = pose(*n)) robot.placement = *p;
            else ok = false;
        }
        if (robot.model) robot.initial = robot.model->initialValues();
        if (auto n = f.optional("initial"); n && robot.model) {
            if (auto values = readConfiguration(file_, *n, *robot.model, robot.id, defaults_, d_)) robot.initial = *values;
            else ok = false;
        }
        if (auto n = f.optional("home")) {
            if (auto p = pose(*n)) robot.home = *p;
            else ok = false;
        }
        if (auto n = f.optional("slewing_sectors"); n && robot.model) {
            if (auto sectors = readSectors(*n, robot, f.keyLocation("slewing_sectors"))) robot.sectors = std::move(*sectors);
            else ok = false;
        }
        if (auto n = f.optional("go_home")) {
            const std::string when = n->IsScalar() ? n->Scalar() : std::string();
            if (when == "after_each_task") robot.homeAfterEachTask = true;
            else if (when != "after_last_task") d_.error(at(*n), "'go_home' is 'after_last_task' (the default) or 'after_each_task'");
            if (!f.optional("home")) d_.error(at(*n), "'go_home' needs a 'home' to go to");
        }
        if (auto n = f.optional("hourly_cost")) {
            std::optional<double> cost = hourlyCost(*n);
            if (cost) robot.hourlyCost = *cost;
            ok = ok && cost;
        }
        robot.planner.seed = plan.plannerSeed;
        if (auto n = f.optional("planner")) {
            if (auto settings = readPlanner(*n, plan.plannerSeed)) robot.planner = *settings;
            else ok = false;
        }
        f.finish();
        if (ok && robot.model && !robot.model->load()) {
            d_.error(robot.where,
                     fmt::format("robot '{}' ({}) has no 'load' section in its robot file, so it cannot carry components", robot.id,
                                 robot.robotFile.string()));
            ok = false;
        }
        if (ok) {
            robotIndex_[robot.id] = plan.robots.size();
            plan.robots.push_back(std::move(robot));
        } else {
            brokenAgents_.push_back(name);
        }
    }

    // `configure: {height: 40 m, jib: 45 m}`: the robot file's dimensions this agent sets.
    std::optional<robots::Configuration> readConfigure(const YAML::Node& node) {
        MapReader map(file_, node, "'configure'", d_);
        if (!map.valid()) return std::nullopt;
        robots::Configuration settings;
        bool ok = true;
        for (const auto& [key, value] : map.entries()) {
            map.optional(key.Scalar());
            robots::DimensionSetting s;
            s.name = key.Scalar();
            s.nameWhere = at(key);
            s.where = at(value);
            s.defaults = defaults_;
            // A number with or without a unit; its kind is checked against the dimension's.
            Diagnostics lexing;
            const std::vector<text::Token> tokens = value.IsScalar() ? text::scalarTokens(file_, value, lexing) : std::vector<text::Token>{};
            std::size_t i = 0;
            double sign = 1.0;
            if (i < tokens.size() && (tokens[i].kind == text::TokenKind::minus || tokens[i].kind == text::TokenKind::plus)) {
                sign = tokens[i].kind == text::TokenKind::minus ? -1.0 : 1.0;
                ++i;
            }
            if (lexing.hasErrors() || i + 2 != tokens.size() || tokens[i].kind != text::TokenKind::number ||
                tokens[i + 1].kind != text::TokenKind::end) {
                d_.error(at(value),
                         fmt::format("a dimension's value is a number with its unit, like '40 m'; found '{}'",
                                     value.IsScalar() ? value.Scalar() : std::string("a list or a mapping")));
                ok = false;
                continue;
            }
            s.value = sign * tokens[i].value;
            if (tokens[i].unit) s.unit = tokens[i].unit->dimension;
            settings.push_back(std::move(s));
        }
        map.finish();
        if (!ok) return std::nullopt;
        return settings;
    }

    std::shared_ptr<const engine::RobotModel> loadRobot(const fs::path& path, const std::string& key, const robots::Configuration& configuration,
                                                        const YAML::Node& where) {
        if (auto it = robots_.find(key); it != robots_.end()) return it->second;
        if (!fs::is_regular_file(path)) {
            d_.error(at(where), fmt::format("robot file '{}' does not exist (paths are relative to the plan's folder)", path.string()));
            return robots_[key] = nullptr;
        }
        Diagnostics robotErrors;
        auto model = robots::loadRobotFile(path, robotErrors, configuration);
        d_.append(robotErrors);
        // Where the errors are the plan's own (its settings of the robot's dimensions), the robot
        // file is not to blame.
        const bool fileErrors = std::any_of(robotErrors.all().begin(), robotErrors.all().end(),
                                            [&](const Diagnostic& e) { return e.severity == Severity::error && e.where.source != file_.source(); });
        if (!model && fileErrors) d_.note(at(where), fmt::format("robot file '{}' named here has errors", path.string()));
        robots_[key] = model;
        return model;
    }

    std::shared_ptr<const behaviours::Program> loadBehaviour(const fs::path& path, const std::string& robotKey,
                                                             std::shared_ptr<const engine::RobotModel> model, const YAML::Node& where) {
        const std::string key = fs::weakly_canonical(path).string() + "|" + robotKey;
        if (auto it = programs_.find(key); it != programs_.end()) return it->second;
        if (!fs::is_regular_file(path)) {
            d_.error(at(where), fmt::format("behaviour script '{}' does not exist (paths are relative to the plan's folder)", path.string()));
            return programs_[key] = nullptr;
        }
        Diagnostics scriptErrors;
        std::shared_ptr<const behaviours::Program> program;
        if (std::optional<behaviours::Script> script = behaviours::loadScript(path, scriptErrors)) {
            if (auto bound = behaviours::bindScript(*script, model, scriptErrors))
                program = std::make_shared<const behaviours::Program>(std::move(*bound));
        }
        scriptErrors.sortByLocation();
        d_.append(scriptErrors);
        if (!program) d_.note(at(where), fmt::format("behaviour script '{}' named here has errors", path.string()));
        programs_[key] = program;
        return program;
    }

    void readTasks(const YAML::Node& node, TaskPlan& plan) {
        if (!node.IsSequence()) {
            d_.error(at(node), "'tasks' must be a list of tasks, each with an id");
            return;
        }
        std::vector<std::vector<detail::AfterEntry>> after;
        for (const YAML::Node& item : node) {
            MapReader f(file_, item, "a task", d_);
            if (!f.valid()) continue;
            TaskSpec task;
            task.where = at(item);
            bool ok = true;
            if (auto n = f.required("id")) {
                if (auto name = id(*n, "task")) {
                    task.id = *name;
                    if (taskIndex_.count(task.id)) {
                        d_.error(at(*n), fmt::format("task id '{}' is used twice", task.id));
                        ok = false;
                    }
                } else {
                    ok = false;
                }
            } else {
                ok = false;
            }
            std::optional<YAML::Node> component = f.optional("component");
            std::optional<YAML::Node> robot = f.optional("robot");
            std::optional<YAML::Node> crew = f.optional("crew");
            auto duration = [&](std::string_view field, double& out) {
                if (auto n = f.optional(field)) {
                    std::optional<double> t = text::readQuantity(file_, *n, units::time, defaults_, fmt::format("'{}'", field), d_);
                    if (t && *t < 0.0) d_.error(at(*n), fmt::format("'{}' must not be negative", field));
                    ok = ok && t && *t >= 0.0 && durationBounded(*t, *n, fmt::format("'{}'", field));
                    if (t) out = *t;
                }
            };
            auto optionalPose = [&](std::string_view field, std::optional<engine::Pose>& out) {
                if (auto n = f.optional(field)) {
                    out = pose(*n);
                    ok = ok && out.has_value();
                }
            };
            if (robot || component) {
                task.kind = TaskSpec::Kind::robot;
                if (!robot || !component) {
                    d_.error(task.where, "a robot task needs both 'component' and 'robot'");
                    ok = false;
                }
                if (component) ok = resolve(*component, componentIndex_, brokenComponents_, "component", task.component) && ok;
                if (robot) ok = resolve(*robot, robotIndex_, brokenAgents_, "robot", task.robot, &crewIndex_) && ok;
                if (crew) {
                    std::size_t c = 0;
                    ok = resolve(*crew, crewIndex_, brokenAgents_, "crew", c, &robotIndex_) && ok;
                    task.crew = c;
                }
                duration("connect", task.connectTime);
                duration("align", task.alignTime);
                duration("disconnect", task.disconnectTime);
                optionalPose("pick", task.pick);
                optionalPose("place", task.place);
                optionalPose("hold", task.hold);
                if (auto n = f.optional("final")) task.final = text::readBool(file_, *n, "'final'", d_).value_or(true);
                if (auto n = f.optional("rigging")) ok = detail::readTaskRigging(file_, *n, defaults_, task.rigging, d_) && ok;
                if (auto n = f.optional("duration")) d_.error(at(*n), "a robot task's duration comes from its motion; 'duration' is for crew tasks");
            } else {
                task.kind = TaskSpec::Kind::crew;
                if (!crew) {
                    d_.error(task.where, "a task needs 'component' and 'robot' (a robot task) or 'crew' and 'duration' (a crew task)");
                    ok = false;
                } else {
                    std::size_t c = 0;
                    ok = resolve(*crew, crewIndex_, brokenAgents_, "crew", c, &robotIndex_) && ok;
                    task.crew = c;
                }
                if (!f.optional("duration") && crew) {
                    d_.error(task.where, "a crew task needs 'duration'");
                    ok = false;
                }
                duration("duration", task.duration);
            }
            std::vector<detail::AfterEntry> predecessors;
            if (auto n = f.optional("after")) {
                if (!n->IsSequence()) {
                    d_.error(at(*n), "'after' is a list of task ids, like [T-1, T-2], or of {task: T-1, lag: 2 h} or {task: T-1, elapsed_lag: 7 d}");
                    ok = false;
                } else {
                    for (const YAML::Node& p : *n)
                        if (auto entry = detail::readAfterEntry(file_, p, defaults_, d_)) predecessors.push_back(std::move(*entry));
                }
            }
            f.finish();
            if (!ok) {
                brokenTasks_.push_back(task.id);
                continue;
            }
            taskIndex_[task.id] = plan.tasks.size();
            plan.tasks.push_back(std::move(task));
            after.push_back(std::move(predecessors));
        }
        // Predecessors may name tasks listed later.
        for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
            for (const auto& [name, where, lag, elapsed] : after[t]) {
                auto it = taskIndex_.find(name);
                if (it == taskIndex_.end()) {
                    if (std::find(brokenTasks_.begin(), brokenTasks_.end(), name) == brokenTasks_.end())
                        d_.error(where, fmt::format("no task '{}'; {}", name, text::suggestion(name, taskNames())));
                    continue;
                }
                if (it->second == t) {
                    d_.error(where, fmt::format("task '{}' cannot come after itself", name));
                    continue;
                }
                plan.tasks[t].predecessors.push_back(it->second);
                plan.tasks[t].predecessorLags.push_back(lag);
                plan.tasks[t].predecessorLagElapsed.push_back(elapsed);
            }
        }
    }

    std::vector<std::string> taskNames() const {
        std::vector<std::string> names;
        for (const auto& [name, index] : taskIndex_) names.push_back(name);
        return names;
    }

    // Resolves a reference to something declared under another key; `other` is where a reference of
    // the wrong kind would be found (a crew given as a robot).
    bool resolve(const YAML::Node& n, const std::map<std::string, std::size_t>& index, const std::vector<std::string>& broken, std::string_view what,
                 std::size_t& out, const std::map<std::string, std::size_t>* other = nullptr) {
        if (!n.IsScalar()) {
            d_.error(at(n), fmt::format("a {} is named by its id", what));
            return false;
        }
        const std::string& name = n.Scalar();
        if (auto it = index.find(name); it != index.end()) {
            out = it->second;
            return true;
        }
        if (std::find(broken.begin(), broken.end(), name) != broken.end()) return false;  // already reported
        if (other && other->count(name)) {
            d_.error(at(n), fmt::format("'{}' is not a {}", name, what));
            return false;
        }
        std::vector<std::string> names;
        for (const auto& [candidate, i] : index) names.push_back(candidate);
        d_.error(at(n), fmt::format("no {} '{}'; {}", what, name, text::suggestion(name, names)));
        return false;
    }

    void readZones(const YAML::Node& node, TaskPlan& plan) {
        MapReader map(file_, node, "'keep_out'", d_);
        if (!map.valid()) return;
        for (const auto& [key, value] : map.entries()) {
            map.optional(key.Scalar());
            std::optional<std::string> name = id(key, "keep-out zone");
            if (!name) continue;
            KeepOutZone zone;
            zone.id = *name;
            zone.where = at(key);
            MapReader f(file_, value, fmt::format("keep-out zone '{}'", zone.id), d_);
            if (!f.valid()) continue;
            bool ok = true;
            zone.volume.name = fmt::format("keep-out zone '{}'", zone.id);
            zone.volume.kind = engine::ObstacleKind::keep_out;
            std::optional<engine::ConvexShape> shape = readShape(file_, f, zone.where, defaults_, d_);
            if (shape) zone.volume.pieces.push_back({*shape, engine::Pose::Identity()});
            ok = ok && shape;
            if (auto n = f.optional("pose")) {
                if (auto p = pose(*n)) zone.volume.pose = *p;
                else ok = false;
            }
            std::optional<YAML::Node> active = f.optional("active");
            std::optional<YAML::Node> during = f.optional("during");
            if (active.has_value() == during.has_value()) {
                d_.error(zone.where, fmt::format("keep-out zone '{}' needs either 'active: always' or 'during: [task ids]'", zone.id));
                ok = false;
            } else if (active) {
                if (!active->IsScalar() || active->Scalar() != "always") {
                    d_.error(at(*active), "'active' can only be 'always'; for a zone active while tasks run, use 'during'");
                    ok = false;
                }
                zone.always = true;
            } else if (!during->IsSequence() || during->size() == 0) {
                d_.error(at(*during), "'during' is a list of task ids, like [G-1]");
                ok = false;
            } else {
                for (const YAML::Node& t : *during) {
                    auto it = t.IsScalar() ? taskIndex_.find(t.Scalar()) : taskIndex_.end();
                    if (it == taskIndex_.end()) {
                        d_.error(at(t),
                                 fmt::format("no task '{}'; {}", t.IsScalar() ? t.Scalar() : std::string("?"),
                                             text::suggestion(t.IsScalar() ? t.Scalar() : "", taskNames())));
                        ok = false;
                        continue;
                    }
                    zone.duringTasks.push_back(it->second);
                }
            }
            f.finish();
            if (ok) plan.zones.push_back(std::move(zone));
        }
        map.finish();
    }

    // A component set down on the way (`final: false`) is picked up by its next task where it was
    // set down, unless that task says otherwise.
    static void resolveStagedPickUps(TaskPlan& plan) {
        std::vector<std::optional<engine::Pose>> setDownAt(plan.components.size());
        for (std::size_t index : startOrder(plan)) {  // the order the tasks are done in
            TaskSpec& t = plan.tasks[index];
            if (t.kind != TaskSpec::Kind::robot) continue;
            if (!t.pick && setDownAt[t.component]) t.pick = setDownAt[t.component];
            if (t.final) setDownAt[t.component].reset();
            else setDownAt[t.component] = t.place.value_or(plan.components[t.component].placement);
        }
    }

    // What no single field can say: every component placed, no cycle among the predecessors.
    void checkPlan(const TaskPlan& plan) {
        std::vector<bool> placed(plan.components.size(), false);
        for (const TaskSpec& t : plan.tasks)
            if (t.kind == TaskSpec::Kind::robot && t.final) placed[t.component] = true;
        for (std::size_t c = 0; c < plan.components.size(); ++c)
            if (!placed[c])
                d_.error(plan.components[c].where,
                         fmt::format("component '{}' is placed by no task (a robot task with "
                                     "'component: {}' and final placement)",
                                     plan.components[c].id, plan.components[c].id));
        // Depth-first search for a cycle; report it once, as the chain of tasks. The search keeps
        // its own stack: a chain of 100,000 tasks, each after the next, must not overflow the
        // program's.
        std::vector<int> state(plan.tasks.size(), 0);
        std::vector<std::size_t> path;  // the tasks being visited, outermost first
        std::vector<std::size_t> next;  // for each of them, the next predecessor to look at
        bool reported = false;
        for (std::size_t root = 0; root < plan.tasks.size() && !reported; ++root) {
            if (state[root] != 0) continue;
            state[root] = 1;
            path.push_back(root);
            next.push_back(0);
            while (!path.empty() && !reported) {
                const std::size_t t = path.back();
                const std::vector<std::size_t>& predecessors = plan.tasks[t].predecessors;
                if (next.back() == predecessors.size()) {
                    state[t] = 2;
                    path.pop_back();
                    next.pop_back();
                    continue;
                }
                const std::size_t p = predecessors[next.back()++];
                if (state[p] == 1) {
                    std::string chain;
                    auto from = std::find(path.begin(), path.end(), p);
                    for (auto it = from; it != path.end(); ++it) chain += plan.tasks[*it].id + " -> ";
                    chain += plan.tasks[p].id;
                    d_.error(plan.tasks[t].where, fmt::format("the tasks' predecessors form a cycle: {} (each comes after the next)", chain));
                    reported = true;
                } else if (state[p] == 0) {
                    state[p] = 1;
                    path.push_back(p);
                    next.push_back(0);
                }
            }
        }
    }

    // Robots that start in each other, in the site or in an always-active keep-out zone, deeper than
    // the resting tolerance, could never make a step (every end pose would penetrate): refused here,
    // before any run, rather than found as hours of waiting. Each pair of robots is named once, at
    // the later agent of the two.
    void checkStartStates(const TaskPlan& plan) {
        detail::PlanWorld w(plan);
        const double tolerance = w.world.settings().restingTolerance;
        for (std::size_t r = 0; r < plan.robots.size(); ++r) {
            const RobotAgent& robot = plan.robots[r];
            for (const engine::BodyContact& c : w.world.contactsAt(w.robots[r], robot.initial, tolerance)) {
                std::size_t other = plan.robots.size();
                for (std::size_t j = 0; j < plan.robots.size(); ++j)
                    if (j != r && c.obstacle.starts_with(plan.robots[j].id + " ")) other = j;
                if (other < plan.robots.size() && other > r) continue;  // named at the later of the two
                const bool aRobot = other < plan.robots.size();
                d_.error(robot.where,
                         fmt::format("robot '{}' starts inside {}: its part '{}' overlaps '{}' by {:.0f} mm (more than the "
                                     "resting tolerance, {:.0f} mm); move it ('placement') or start it elsewhere ('initial')",
                                     robot.id, aRobot ? fmt::format("robot '{}'", plan.robots[other].id) : fmt::format("'{}'", c.obstacle),
                                     c.movingBody, c.obstacle, 1000.0 * c.depth, 1000.0 * tolerance));
                break;  // the deepest contact is enough to say where
            }
        }
    }

    // A zone active during a robot's task is no obstacle to that robot (it is where its own crew
    // works): legal, and often meant, but a zone meant to keep that robot's load out does nothing.
    void warnOfZonesOnTheirOwnRobot(const TaskPlan& plan) {
        for (const KeepOutZone& zone : plan.zones)
            for (std::size_t t : zone.duringTasks) {
                const TaskSpec& task = plan.tasks[t];
                if (task.kind != TaskSpec::Kind::robot) continue;
                d_.warning(zone.where,
                           fmt::format("keep-out zone '{}' is active during '{}', a task of robot '{}': it keeps other "
                                       "robots' loads out, not that robot's own (docs/task-plans.md, \"keep_out\")",
                                       zone.id, task.id, plan.robots[task.robot].id));
            }
    }

    const YamlFile& file_;
    Diagnostics& d_;
    units::DefaultUnits defaults_;
    std::map<std::string, std::size_t> componentIndex_, robotIndex_, crewIndex_, taskIndex_;
    std::vector<std::string> brokenComponents_, brokenAgents_, brokenTasks_;
    std::size_t piecesInPlan_ = 0;
    bool reportedTooManyPieces_ = false;
    std::map<std::string, std::shared_ptr<const engine::RobotModel>> robots_;
    std::map<std::string, std::shared_ptr<const behaviours::Program>> programs_;
};

}  // namespace

std::vector<std::size_t> startOrder(const TaskPlan& plan) {
    const std::size_t n = plan.tasks.size();
    std::vector<std::size_t> waitingOn(n, 0);
    std::vector<std::vector<std::size_t>> successors(n);
    for (std::size_t t = 0; t < n; ++t)
        for (std::size_t p : plan.tasks[t].predecessors) {
            ++waitingOn[t];
            successors[p].push_back(t);
        }
    std::priority_queue<std::size_t, std::vector<std::size_t>, std::greater<>> ready;
    for (std::size_t t = 0; t < n; ++t)
        if (waitingOn[t] == 0) ready.push(t);
    std::vector<std::size_t> order;
    order.reserve(n);
    while (!ready.empty()) {
        const std::size_t t = ready.top();
        ready.pop();
        order.push_back(t);
        for (std::size_t s : successors[t])
            if (--waitingOn[s] == 0) ready.push(s);
    }
    return order;
}

TaskPlan loadTaskPlan(const fs::path& path) {
    Diagnostics d;
    std::optional<YamlFile> file = YamlFile::load(path, d);
    if (!file) throw InputError(std::move(d));
    return loadTaskPlan(*file);
}

TaskPlan loadTaskPlan(const text::YamlFile& file) {
    Diagnostics d;
    TaskPlan plan = PlanLoader(file, d).load();
    d.sortByLocation();
    if (d.hasErrors()) throw InputError(std::move(d));
    plan.warnings = std::move(d);
    return plan;
}

}  // namespace rubicon::scenes
