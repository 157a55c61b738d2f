// The demonstration building's generator (docs/demo-building.md): what its plan contains, that the
// plan reads as a task plan (docs/task-plans.md) with rubicon's own readers, that nothing in it
// overlaps, that every lift is within the crane's load chart, and that its tasks are in order.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "rubicon/engine/units.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "rubicon/scenes/building.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/site.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/text/transform_text.hpp"
#include "rubicon/text/yaml_reader.hpp"
#include "test_support.hpp"

using namespace rubicon;
using scenes::BuildingParameters;

namespace {

// ---- The plan, read back with the readers the task-plan loader uses -----------------------------

struct Piece {
    Eigen::Vector3d half;
    engine::Pose offset;  // in the component's frame
};

struct PlanComponent {
    std::string id, kind;
    std::vector<Piece> pieces;
    double mass = 0.0;
    engine::Pose delivery, placement, hold;
};

struct PlanTask {
    std::string id, component, robot, crew;
    std::optional<engine::Pose> pick, place, hold;
    bool final = true;
    std::vector<std::string> after;
};

struct PlanRobot {
    std::string robotFile, behaviourFile;
    engine::Pose placement;
    bool crane = false;
};

struct Box {
    std::string owner;
    Eigen::Vector3d half;
    engine::Pose pose;  // in the site
};

struct Plan {
    std::vector<std::string> topKeys, duplicateIds;
    std::vector<PlanComponent> components;
    std::map<std::string, std::size_t> componentIndex;
    std::map<std::string, PlanRobot> robots;
    std::set<std::string> crews;
    std::vector<Box> site;
    std::map<std::string, std::vector<std::string>> zonesDuring;  // keep-out zone: its tasks
    std::vector<PlanTask> tasks;

    const PlanComponent& component(const std::string& id) const { return components.at(componentIndex.at(id)); }
};

class PlanReader {
public:
    explicit PlanReader(const std::string& yaml) {
        auto source = std::make_shared<SourceText>(SourceText{"building.plan.yaml", yaml});
        file_ = text::YamlFile::parse(source, d_);
    }
    ~PlanReader() { EXPECT_FALSE(d_.hasErrors()) << d_.formatAll(); }
    PlanReader(const PlanReader&) = delete;
    PlanReader& operator=(const PlanReader&) = delete;

    Plan read() {
        Plan plan;
        if (!file_) return plan;
        const YAML::Node& root = file_->root();
        for (const auto& entry : root) plan.topKeys.push_back(entry.first.Scalar());
        readSite(root["site"], plan);
        readComponents(root["components"], plan);
        readAgents(root["agents"], plan);
        std::set<std::string> zoneIds;
        for (const auto& zone : root["keep_out"]) {
            note(zoneIds, zone.first.Scalar(), plan);
            std::vector<std::string>& during = plan.zonesDuring[zone.first.Scalar()];
            for (const auto& t : zone.second["during"]) during.push_back(t.Scalar());
        }
        readTasks(root["tasks"], plan);
        return plan;
    }

private:
    engine::Pose pose(const YAML::Node& node) { return text::readConstantPose(*file_, node, {}, d_).value_or(engine::Pose::Identity()); }
    double quantity(const YAML::Node& node, units::Dimension dimension) {
        return text::readQuantity(*file_, node, dimension, {}, "a quantity", d_).value_or(0.0);
    }
    Eigen::Vector3d half(const YAML::Node& box) {
        return Eigen::Vector3d(quantity(box[0], units::length), quantity(box[1], units::length), quantity(box[2], units::length)) / 2;
    }
    static void note(std::set<std::string>& seen, const std::string& id, Plan& plan) {
        if (!seen.insert(id).second) plan.duplicateIds.push_back(id);
    }

    void readSite(const YAML::Node& site, Plan& plan) {
        std::set<std::string> ids;
        for (const auto& o : site["obstacles"]) {
            note(ids, o.first.Scalar(), plan);
            plan.site.push_back({o.first.Scalar(), half(o.second["box"]), pose(o.second["pose"])});
        }
    }

    void readComponents(const YAML::Node& components, Plan& plan) {
        std::set<std::string> ids;
        for (const auto& entry : components) {
            const YAML::Node& c = entry.second;
            PlanComponent component;
            component.id = entry.first.Scalar();
            note(ids, component.id, plan);
            component.kind = c["kind"].Scalar();
            if (c["box"]) component.pieces.push_back({half(c["box"]), engine::Pose::Identity()});
            for (const auto& piece : c["boxes"]) component.pieces.push_back({half(piece["box"]), pose(piece["pose"])});
            double volume = 0.0;
            for (const Piece& piece : component.pieces) volume += 8 * piece.half.prod();
            if (c["mass"]) component.mass = quantity(c["mass"], units::mass);
            if (c["density"]) component.mass = scenes::readDensity(*file_, c["density"], d_).value_or(0.0) * volume;
            component.delivery = pose(c["delivery"]);
            component.placement = pose(c["placement"]);
            component.hold = c["hold"] ? pose(c["hold"]) : engine::Pose::Identity();
            plan.componentIndex[component.id] = plan.components.size();
            plan.components.push_back(std::move(component));
        }
    }

    void readAgents(const YAML::Node& agents, Plan& plan) {
        std::set<std::string> ids;
        for (const auto& entry : agents) {
            note(ids, entry.first.Scalar(), plan);
            const YAML::Node& a = entry.second;
            if (a["crew"]) {
                plan.crews.insert(entry.first.Scalar());
                continue;
            }
            PlanRobot robot{a["robot"].Scalar(), a["behaviour"].Scalar(), pose(a["placement"]), false};
            robot.crane = robot.behaviourFile.ends_with("tower-crane.site.motion");  // whichever crane file it names
            plan.robots[entry.first.Scalar()] = robot;
        }
    }

    void readTasks(const YAML::Node& tasks, Plan& plan) {
        std::set<std::string> ids;
        for (const YAML::Node& t : tasks) {
            PlanTask task;
            task.id = t["id"].Scalar();
            note(ids, task.id, plan);
            if (t["component"]) task.component = t["component"].Scalar();
            if (t["robot"]) task.robot = t["robot"].Scalar();
            if (t["crew"]) task.crew = t["crew"].Scalar();
            if (t["pick"]) task.pick = pose(t["pick"]);
            if (t["place"]) task.place = pose(t["place"]);
            if (t["hold"]) task.hold = pose(t["hold"]);
            if (t["final"]) task.final = t["final"].as<bool>();
            for (const auto& a : t["after"]) task.after.push_back(a.Scalar());
            plan.tasks.push_back(std::move(task));
        }
    }

    Diagnostics d_;
    std::optional<text::YamlFile> file_;
};

// The plan and its counts for a plan written to scenes/demo-building/, where the default folders
// find the shipped robot files.
std::filesystem::path demoFolder() { return test::sourceRoot() / "scenes/demo-building"; }
std::string generate(const BuildingParameters& parameters) { return scenes::generateBuildingPlan(parameters, demoFolder()); }
scenes::BuildingCounts count(const BuildingParameters& parameters) { return scenes::countBuilding(parameters, demoFolder()); }

Plan readPlan(const BuildingParameters& parameters) { return PlanReader(generate(parameters)).read(); }

const Plan& defaultPlan() {
    static const Plan plan = readPlan({});
    return plan;
}

// ---- Geometry -------------------------------------------------------------------------------------

double yawOf(const engine::Pose& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); }

double angleBetween(double a, double b) { return std::abs(std::remainder(a - b, 2 * std::numbers::pi)); }

// How deep two oriented boxes overlap: the least overlap of their projections on the 15 axes that
// can separate them (negative: the gap between them).
double penetration(const Box& a, const Box& b) {
    const Eigen::Matrix3d A = a.pose.linear(), B = b.pose.linear();
    const Eigen::Vector3d between = b.pose.translation() - a.pose.translation();
    std::vector<Eigen::Vector3d> axes;
    for (int i = 0; i < 3; ++i) {
        axes.push_back(A.col(i));
        axes.push_back(B.col(i));
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d c = A.col(i).cross(B.col(k));
            if (c.norm() > 1e-6) axes.push_back(c.normalized());  // parallel edges add no axis
        }
    }
    double depth = 1e300;
    for (const Eigen::Vector3d& axis : axes) {
        double reach = 0.0;
        for (int i = 0; i < 3; ++i) reach += a.half[i] * std::abs(A.col(i).dot(axis)) + b.half[i] * std::abs(B.col(i).dot(axis));
        depth = std::min(depth, reach - std::abs(between.dot(axis)));
    }
    return depth;
}

std::vector<Box> boxesAt(const PlanComponent& c, const engine::Pose& at, const std::string& owner) {
    std::vector<Box> boxes;
    for (const Piece& piece : c.pieces) boxes.push_back({owner, piece.half, at * piece.offset});
    return boxes;
}

std::vector<Box> craneFixedParts();  // below

// The site's fixed objects: its obstacles, and each crane's foundation and mast (as
// robots/tower-crane.robot.yaml has them at its default height).
std::vector<Box> siteBoxes(const Plan& plan) {
    std::vector<Box> boxes = plan.site;
    for (const auto& [id, robot] : plan.robots) {
        if (!robot.crane) continue;
        for (const Box& part : craneFixedParts()) boxes.push_back({id + " " + part.owner, part.half, robot.placement * part.pose});
    }
    return boxes;
}

// Pairs of boxes from different owners that overlap by more than 1 mm (touching is fine).
std::vector<std::string> overlaps(const std::vector<Box>& boxes) {
    std::vector<std::string> found;
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t k = i + 1; k < boxes.size(); ++k) {
            const Box &a = boxes[i], &b = boxes[k];
            if (a.owner == b.owner) continue;
            if ((a.pose.translation() - b.pose.translation()).norm() > a.half.norm() + b.half.norm()) continue;
            const double depth = penetration(a, b);
            if (depth > 1e-3) found.push_back(fmt::format("{} and {} overlap by {:.4f} m", a.owner, b.owner, depth));
        }
    return found;
}

// ---- The tower crane's figures, read from its robot file ----------------------------------------

struct CraneFile {
    engine::LoadSpec load;  // its maximum and chart, as the loader read them
    double minRadius = 0.0, maxRadius = 0.0, hookRange = 0.0;
    Box hook;                // the hook block in the tool frame
    std::vector<Box> fixed;  // the parts that never move (foundation, mast) in the base frame

    double capacity(double radius) const { return load.capacityAt(radius); }
};

// A crane's figures, from its model (so from the robot file at the dimensions its plan gave it).
CraneFile craneFigures(const engine::RobotModel& model) {
    CraneFile c;
    c.load = *model.load();
    for (const engine::ParameterSpec& p : model.parameters()) {
        if (p.transform != engine::TransformId::tool) continue;
        if (p.axis == engine::Axis::x) {
            c.minRadius = p.minimum;
            c.maxRadius = p.maximum;
        }
        if (p.axis == engine::Axis::z) c.hookRange = p.maximum;
    }
    for (const engine::PartSpec& part : model.parts()) {
        if (part.pieces.empty()) continue;  // the rope
        const auto& box = std::get<engine::BoxShape>(part.pieces.front().shape);
        const Box inFrame{part.name, box.halfExtents, part.offset * part.pieces.front().offset};
        if (part.name == "hook") c.hook = inFrame;
        if (part.frame == engine::RobotModel::baseFrame) c.fixed.push_back(inFrame);
    }
    return c;
}

const CraneFile& craneFile() {
    static const CraneFile crane = craneFigures(*robots::loadRobotFile(test::sourceRoot() / "robots/tower-crane.robot.yaml"));
    return crane;
}

std::vector<Box> craneFixedParts() { return craneFile().fixed; }

struct Lift {
    const PlanTask* task;
    const PlanComponent* component;
    const PlanRobot* crane;
    engine::Pose pick, place;  // the component's poses at both ends
    engine::Pose hold;         // where the hook takes it, in its frame
};

std::vector<Lift> craneLifts(const Plan& plan) {
    std::vector<Lift> lifts;
    for (const PlanTask& t : plan.tasks) {
        if (t.component.empty() || !plan.robots.at(t.robot).crane) continue;
        const PlanComponent& c = plan.component(t.component);
        lifts.push_back({&t, &c, &plan.robots.at(t.robot), t.pick.value_or(c.delivery), t.place.value_or(c.placement), t.hold.value_or(c.hold)});
    }
    return lifts;
}

// The crane's slew and the hook's position when it holds the component at `at`.
Eigen::Vector3d hookAt(const Lift& lift, const engine::Pose& at) { return (at * lift.hold).translation(); }
double slewFor(const Lift& lift, const Eigen::Vector3d& hook) {
    const Eigen::Vector3d base = lift.crane->placement.translation();
    return std::atan2(hook.y() - base.y(), hook.x() - base.x());
}

void expectLiftsWithinTheChart(const Plan& plan) {
    const CraneFile& crane = craneFile();
    ASSERT_EQ(crane.load.chart.size(), 8u);
    double worst = 0.0;
    std::string worstLift;
    for (const Lift& lift : craneLifts(plan)) {
        const Eigen::Vector3d base = lift.crane->placement.translation();
        for (const engine::Pose& at : {lift.pick, lift.place}) {
            const Eigen::Vector3d hook = hookAt(lift, at);
            const double radius = (hook - base).head<2>().norm(), capacity = crane.capacity(radius);
            EXPECT_GE(radius, crane.minRadius) << lift.task->id;
            EXPECT_LE(radius, crane.maxRadius) << lift.task->id;
            EXPECT_LE(lift.component->mass, capacity) << lift.task->id << " at " << radius << " m";
            EXPECT_GE(hook.z() - base.z(), 0.0) << lift.task->id << ": the hook cannot come below the crane's base";
            EXPECT_LE(hook.z() - base.z(), crane.hookRange) << lift.task->id;
            if (capacity > 0 && lift.component->mass / capacity > worst) worst = lift.component->mass / capacity, worstLift = lift.task->id;
        }
    }
    EXPECT_LT(worst, 1.0) << worstLift;
}

// The building as built, the yard with every pallet delivered, and the staging spots with one
// floor's pallets at a time (a spot is used again once its pallet has been lifted away).
void expectNothingOverlaps(const Plan& plan) {
    std::vector<Box> placed = siteBoxes(plan), yard = siteBoxes(plan);
    std::map<std::string, std::vector<Box>> staged;  // by floor
    for (const PlanComponent& c : plan.components) {
        for (const Box& b : boxesAt(c, c.placement, c.id)) placed.push_back(b);
        if (c.kind == "pallet")
            for (const Box& b : boxesAt(c, c.delivery, c.id)) yard.push_back(b);
    }
    for (const PlanTask& t : plan.tasks) {
        if (!t.place || t.final) continue;
        std::vector<Box>& floor = staged[t.component.substr(0, 4)];
        if (floor.empty()) floor = siteBoxes(plan);
        for (const Box& b : boxesAt(plan.component(t.component), *t.place, t.component)) floor.push_back(b);
    }
    const auto inBuilding = overlaps(placed), inYard = overlaps(yard);
    EXPECT_TRUE(inBuilding.empty()) << inBuilding.size() << " overlaps, the first: " << inBuilding.front();
    EXPECT_TRUE(inYard.empty()) << inYard.front();
    for (const auto& [floor, boxes] : staged) {
        const auto onStaging = overlaps(boxes);
        EXPECT_TRUE(onStaging.empty()) << floor << ": " << onStaging.front();
    }
}

std::map<std::string, int> countKinds(const Plan& plan) {
    std::map<std::string, int> n;
    for (const PlanComponent& c : plan.components) ++n[c.kind];
    return n;
}

int robotTasks(const Plan& plan) {
    return static_cast<int>(std::count_if(plan.tasks.begin(), plan.tasks.end(), [](const PlanTask& t) { return !t.component.empty(); }));
}

}  // namespace

// ---- Counts -------------------------------------------------------------------------------------

TEST(BuildingCounts, TheDefaultBuildingHasWhatFiveStoriesOfEightUnitsNeed) {
    const scenes::BuildingCounts n = count({});
    // A floor: 32 exterior panels, 9 cross walls of 3 panels, 16 interior walls; 48 slabs, 8 balconies.
    EXPECT_EQ(n.wallPanels, 5 * 75);
    EXPECT_EQ(n.floorSlabs, 5 * 48);
    EXPECT_EQ(n.balconySlabs, 5 * 8);
    EXPECT_EQ(n.pallets, 4 * 8);
    EXPECT_EQ(n.robotTasks, 375 + 240 + 40 + 2 * 32);
    EXPECT_EQ(n.crewTasks, 5);

    const Plan& plan = defaultPlan();
    auto kinds = countKinds(plan);
    EXPECT_EQ(kinds["wall_panel"], n.wallPanels);
    EXPECT_EQ(kinds["floor_slab"], n.floorSlabs);
    EXPECT_EQ(kinds["balcony_slab"], n.balconySlabs);
    EXPECT_EQ(kinds["pallet"], n.pallets);
    EXPECT_EQ(plan.components.size(), 375u + 240u + 40u + 32u);
    EXPECT_EQ(robotTasks(plan), n.robotTasks);
    EXPECT_EQ(static_cast<int>(plan.tasks.size()) - robotTasks(plan), n.crewTasks);
}

// ---- The plan as a task plan ----------------------------------------------------------------

TEST(BuildingPlan, HasTheTopLevelKeysOfATaskPlanAndNamesShippedFiles) {
    const Plan& plan = defaultPlan();
    const std::set<std::string> known{"plan", "description", "currency", "units", "wait_limit", "site", "components", "agents", "keep_out", "tasks"};
    std::set<std::string> keys(plan.topKeys.begin(), plan.topKeys.end());
    for (const std::string& k : plan.topKeys) EXPECT_TRUE(known.count(k)) << "unknown top-level key " << k;
    for (const char* k : {"plan", "site", "components", "agents", "tasks"}) EXPECT_TRUE(keys.count(k)) << "missing " << k;
    EXPECT_TRUE(keys.count("keep_out"));
    // The default folders are right for a plan written to scenes/demo-building/.
    const std::filesystem::path folder = test::sourceRoot() / "scenes/demo-building";
    ASSERT_EQ(plan.robots.size(), 2u);
    for (const auto& [id, robot] : plan.robots) {
        EXPECT_TRUE(std::filesystem::exists((folder / robot.robotFile).lexically_normal())) << robot.robotFile;
        EXPECT_TRUE(std::filesystem::exists((folder / robot.behaviourFile).lexically_normal())) << robot.behaviourFile;
    }
    EXPECT_EQ(plan.crews, (std::set<std::string>{"crew-a", "crew-b"}));
}

TEST(BuildingPlan, IdsAreUniqueAndReadable) {
    const Plan& plan = defaultPlan();
    EXPECT_TRUE(plan.duplicateIds.empty()) << plan.duplicateIds.front();
    const std::regex idPattern("[A-Za-z0-9_.-]+");
    for (const PlanComponent& c : plan.components) EXPECT_TRUE(std::regex_match(c.id, idPattern)) << c.id;
    for (const PlanTask& t : plan.tasks) EXPECT_TRUE(std::regex_match(t.id, idPattern)) << t.id;
    for (const char* id : {"W-F1-U03-front-a", "W-F1-U03-back-b", "W-F1-U03-inner-a", "W-F1-U01-end-1", "W-F1-U03-U04-2", "W-F5-U08-end-3",
                           "S-F1-U03-2-1", "B-F1-U03", "P-F2-U03"})
        EXPECT_TRUE(plan.componentIndex.count(id)) << id;
    std::set<std::string> taskIds;
    for (const PlanTask& t : plan.tasks) taskIds.insert(t.id);
    for (const char* id : {"T-W-F1-U03-front-a", "T-P-F2-U03-stage", "T-P-F2-U03", "G-F1", "G-F5"}) EXPECT_TRUE(taskIds.count(id)) << id;
}

TEST(BuildingPlan, ABuildingOfOneUnitHasEveryIdOnce) {
    BuildingParameters one;
    one.unitsPerFloor = 1;
    one.stories = 2;
    const Plan plan = readPlan(one);
    EXPECT_TRUE(plan.duplicateIds.empty()) << plan.duplicateIds.front();
    for (const char* id : {"W-F1-U01-end-1", "W-F1-U01-far-end-1", "W-F2-U01-far-end-3"}) EXPECT_TRUE(plan.componentIndex.count(id)) << id;
}

TEST(BuildingPlan, NothingPlacedOverlapsAndTheYardAndStagingSpotsAreClear) { expectNothingOverlaps(defaultPlan()); }

TEST(BuildingPlan, EveryCraneLiftIsWithinTheLoadChart) { expectLiftsWithinTheChart(defaultPlan()); }

TEST(BuildingPlan, CraneLoadsArriveTurnedToTheirPlacementAndTheForksNeverTurnAPallet) {
    const Plan& plan = defaultPlan();
    // A hanging load turns with the jib: what it is turned to, less the slew, stays the same.
    for (const Lift& lift : craneLifts(plan)) {
        const double atPick = yawOf(lift.pick) - slewFor(lift, hookAt(lift, lift.pick));
        const double atPlace = yawOf(lift.place) - slewFor(lift, hookAt(lift, lift.place));
        EXPECT_LT(angleBetween(atPick, atPlace), 0.01 * units::degree) << lift.task->id;
    }
    for (const PlanTask& t : plan.tasks)
        if (t.robot == "tow-1") {
            EXPECT_LT(angleBetween(yawOf(plan.component(t.component).delivery), yawOf(*t.place)), 1e-9) << t.id;
        }
}

TEST(BuildingPlan, TheCraneHookTakesAPalletAboveItsLoadAndTheForksUnderItsDeck) {
    const Plan& plan = defaultPlan();
    const CraneFile& crane = craneFile();
    int pallets = 0;
    for (const Lift& lift : craneLifts(plan)) {
        if (lift.component->kind != "pallet") continue;
        ++pallets;
        // The hook block rests on the material, touching it and nothing else of the pallet.
        for (const engine::Pose& at : {lift.pick, lift.place}) {
            const Eigen::Vector3d hook = hookAt(lift, at);
            const engine::Pose tool = Eigen::Translation3d(hook) * Eigen::AngleAxisd(slewFor(lift, hook), Eigen::Vector3d::UnitZ());
            std::vector<Box> boxes = boxesAt(*lift.component, at, "pallet");
            boxes.push_back({"hook", crane.hook.half, tool * crane.hook.pose});
            const auto found = overlaps(boxes);
            EXPECT_TRUE(found.empty()) << lift.task->id << ": " << found.front();
            EXPECT_NEAR(hook.z() - at.translation().z(), 0.072 + 0.8, 1e-9) << lift.task->id;
        }
        // The tow-motor takes the component's hold: the fork tops, under the deck.
        EXPECT_NEAR(lift.component->hold.translation().z(), 0.028, 1e-9);
    }
    EXPECT_EQ(pallets, 32);
}

TEST(BuildingPlan, LoadsAsATaskPlanAndEveryTaskPassesTheFeasibilityCheck) {
    for (int cranes : {1, 2}) {
        BuildingParameters p;
        p.cranes = cranes;
        p.robotsFolder = (test::sourceRoot() / "robots").string();
        p.behavioursFolder = (test::sourceRoot() / "behaviours").string();
        const auto path = test::writeFile(fmt::format("building-{}.plan.yaml", cranes), generate(p));
        scenes::TaskPlan plan;
        try {
            plan = scenes::loadTaskPlan(path);
        } catch (const InputError& e) {
            FAIL() << e.diagnostics().formatAll();
        }
        const scenes::BuildingCounts n = count(p);
        EXPECT_EQ(plan.components.size(), static_cast<std::size_t>(n.wallPanels + n.floorSlabs + n.balconySlabs + n.pallets));
        EXPECT_EQ(plan.tasks.size(), static_cast<std::size_t>(n.robotTasks + n.crewTasks));
        EXPECT_EQ(plan.robots.size(), static_cast<std::size_t>(cranes + 1));
        const scenes::SimulationResult check = scenes::checkFeasibility(plan);
        std::string rejected;
        for (const scenes::TaskOutcome& t : check.tasks)
            if (!t.feasible && rejected.size() < 2000) rejected += fmt::format("{}: {}\n", t.id, t.reason);
        EXPECT_EQ(check.rejected, 0u) << cranes << " crane(s):\n" << rejected;
    }
}

// ---- Tasks --------------------------------------------------------------------------------------

TEST(BuildingTasks, PredecessorsExistComeEarlierAndFormNoCycle) {
    const Plan& plan = defaultPlan();
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) index[plan.tasks[i].id] = i;
    for (std::size_t i = 0; i < plan.tasks.size(); ++i)
        for (const std::string& a : plan.tasks[i].after) {
            ASSERT_TRUE(index.count(a)) << plan.tasks[i].id << " names " << a;
            EXPECT_LT(index[a], i) << plan.tasks[i].id << " comes before its predecessor " << a;
        }
    // Depth-first search over the predecessor graph: a task met again while on the path is a cycle.
    std::vector<int> state(plan.tasks.size(), 0);  // 0 unvisited, 1 on the path, 2 done
    std::function<bool(std::size_t)> acyclic = [&](std::size_t i) {
        if (state[i] == 1) return false;
        if (state[i] == 2) return true;
        state[i] = 1;
        for (const std::string& a : plan.tasks[i].after)
            if (!acyclic(index.at(a))) return false;
        state[i] = 2;
        return true;
    };
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) ASSERT_TRUE(acyclic(i)) << "a cycle through " << plan.tasks[i].id;
    // Every agent and zone task named exists.
    for (const PlanTask& t : plan.tasks) {
        if (!t.robot.empty()) {
            EXPECT_TRUE(plan.robots.count(t.robot)) << t.id;
        }
        EXPECT_TRUE(plan.crews.count(t.crew)) << t.id;
    }
    for (const auto& [zone, during] : plan.zonesDuring)
        for (const std::string& t : during) EXPECT_TRUE(index.count(t)) << zone;
}

TEST(BuildingTasks, EveryComponentIsPlacedOnceAndPalletsAreStagedFirst) {
    const Plan& plan = defaultPlan();
    std::map<std::string, int> finals;
    std::map<std::string, std::string> staging;
    std::map<std::string, engine::Pose> stagedAt;
    for (const PlanTask& t : plan.tasks) {
        if (t.component.empty()) continue;
        if (t.final) {
            ++finals[t.component];
            if (plan.component(t.component).kind == "pallet") {
                ASSERT_TRUE(staging.count(t.component)) << t.id;
                EXPECT_NE(std::find(t.after.begin(), t.after.end(), staging[t.component]), t.after.end()) << t.id;
                // The crane picks it up where the tow-motor set it down.
                ASSERT_TRUE(t.pick);
                EXPECT_TRUE(t.pick->isApprox(stagedAt.at(t.component), 1e-12)) << t.id;
            }
        } else {
            EXPECT_EQ(t.robot, "tow-1");
            ASSERT_TRUE(t.place);
            staging[t.component] = t.id;
            stagedAt[t.component] = *t.place;
        }
    }
    for (const PlanComponent& c : plan.components) EXPECT_EQ(finals[c.id], 1) << c.id;
    EXPECT_EQ(staging.size(), 32u);
}

TEST(BuildingTasks, FollowTheFloorByFloorOrder) {
    const Plan& plan = defaultPlan();
    std::map<std::string, std::set<std::string>> after;
    std::map<std::string, std::vector<std::string>> byGroup;  // "W-F2" -> its crane tasks
    for (const PlanTask& t : plan.tasks) {
        after[t.id] = std::set<std::string>(t.after.begin(), t.after.end());
        if (!t.component.empty() && t.final) byGroup[t.component.substr(0, 4)].push_back(t.id);
    }
    auto includesAll = [&](const std::string& task, const std::string& group) {
        for (const std::string& id : byGroup.at(group))
            if (!after[task].count(id)) return false;
        return true;
    };
    for (int f = 1; f <= 5; ++f) {
        const std::string F = fmt::format("F{}", f), below = fmt::format("F{}", f - 1);
        ASSERT_EQ(byGroup["W-" + F].size(), 75u);
        EXPECT_EQ(after["G-" + F].size(), 75u);
        EXPECT_TRUE(includesAll("G-" + F, "W-" + F));
        EXPECT_EQ(plan.zonesDuring.at("grouting-" + F), std::vector<std::string>{"G-" + F});
        for (const std::string& wall : byGroup["W-" + F]) {
            if (f == 1) {
                EXPECT_TRUE(after[wall].empty()) << wall;
            } else {
                EXPECT_TRUE(includesAll(wall, "S-" + below)) << wall;
                EXPECT_TRUE(includesAll(wall, "P-" + F)) << wall;
            }
        }
        for (const std::string& slab : byGroup["S-" + F]) EXPECT_EQ(after[slab], std::set<std::string>{"G-" + F}) << slab;
        for (const std::string& balcony : byGroup["B-" + F]) EXPECT_TRUE(includesAll(balcony, "S-" + F)) << balcony;
        if (f < 5)
            for (const std::string& pallet : byGroup["P-" + fmt::format("F{}", f + 1)]) {
                EXPECT_TRUE(includesAll(pallet, "S-" + F)) << pallet;
                EXPECT_TRUE(after[pallet].count(pallet + "-stage")) << pallet;
            }
        // A staging spot is used again, a floor up, once its pallet has been lifted away.
        if (f >= 2 && f < 5) {
            for (int u = 1; u <= 8; ++u)
                EXPECT_TRUE(after[fmt::format("T-P-F{}-U{:02}-stage", f + 1, u)].count(fmt::format("T-P-F{}-U{:02}", f, u))) << f << " " << u;
        }
    }
}

TEST(BuildingSimulation, ASmallBuildingIsBuiltWithCollisionFreeMotionAndNothingRejected) {
    BuildingParameters p;
    p.stories = 2;
    p.unitsPerFloor = 2;
    p.robotsFolder = (test::sourceRoot() / "robots").string();
    p.behavioursFolder = (test::sourceRoot() / "behaviours").string();
    const scenes::TaskPlan plan = scenes::loadTaskPlan(test::writeFile("small.plan.yaml", generate(p)));
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const scenes::SimulationResult result = scenes::simulate(plan, options);
    std::string rejected;
    for (const scenes::TaskOutcome& t : result.tasks)
        if (!t.feasible) rejected += fmt::format("{}: {}\n", t.id, t.reason);
    EXPECT_EQ(result.rejected, 0u) << rejected;
    EXPECT_EQ(result.tasks.size(), 76u);
    for (const scenes::TaskOutcome& t : result.tasks) EXPECT_LT(t.positionError, 1e-3) << t.id;
    EXPECT_GT(result.makespan, 3600.0);
    EXPECT_GT(result.totalCost, 0.0);
}

// ---- Determinism, variants and limits ---------------------------------------------------------

TEST(BuildingPlan, IsByteIdenticalForTheSameParameters) {
    const std::string first = generate({}), second = generate({});
    EXPECT_EQ(first, second);
    BuildingParameters lower;
    lower.stories = 3;
    const std::string three = generate(lower);
    EXPECT_NE(three, first);
    EXPECT_EQ(three, generate(lower));
}

TEST(BuildingVariants, TwoCranesShareTheWorkAndTheTallerOnePassesAbove) {
    BuildingParameters p;
    p.cranes = 2;
    const Plan plan = readPlan(p);
    ASSERT_TRUE(plan.robots.count("crane-2"));
    const Eigen::Vector3d first = plan.robots.at("crane-1").placement.translation(), second = plan.robots.at("crane-2").placement.translation();
    // Both stand on the ground; crane 2's mast is crane2Raise taller (its `height` configured).
    EXPECT_NEAR(first.z(), 0.0, 1e-9);
    EXPECT_NEAR(second.z(), 0.0, 1e-9);
    const std::string text = generate(p);
    EXPECT_EQ(text.find("configure: {height: 56.0000 m}"), text.rfind("configure:")) << "crane 2 alone is configured, 6 m taller";
    EXPECT_NE(text.find("configure: {height: 56.0000 m}"), std::string::npos);
    // The lower jib (52 m to its tip) cannot reach the higher mast (2 m square).
    EXPECT_GT((second - first).head<2>().norm(), 52.0 + std::sqrt(2.0));
    std::map<std::string, int> lifts;
    for (const Lift& lift : craneLifts(plan)) {
        ++lifts[lift.task->robot];
        if (lift.task->robot == "crane-2") {
            EXPECT_NE(lift.component->kind, "pallet");
        }
    }
    EXPECT_GT(lifts["crane-1"], 100);
    EXPECT_GT(lifts["crane-2"], 100);
    const scenes::BuildingCounts n = count(p);
    EXPECT_EQ(robotTasks(plan), n.robotTasks);
    expectLiftsWithinTheChart(plan);
    expectNothingOverlaps(plan);
}

TEST(BuildingVariants, ASingleStoryHasNoPallets) {
    BuildingParameters p;
    p.stories = 1;
    const Plan plan = readPlan(p);
    const scenes::BuildingCounts n = count(p);
    EXPECT_EQ(n.wallPanels, 75);
    EXPECT_EQ(n.pallets, 0);
    EXPECT_EQ(n.robotTasks, 75 + 48 + 8);
    EXPECT_EQ(n.crewTasks, 1);
    EXPECT_EQ(countKinds(plan)["pallet"], 0);
    EXPECT_EQ(robotTasks(plan), n.robotTasks);
    expectLiftsWithinTheChart(plan);
    expectNothingOverlaps(plan);
}

TEST(BuildingVariants, TheSmallestUnitsWithTheThickestWallsStillHoldAPalletClearOfThem) {
    BuildingParameters p;
    p.stories = 2;
    p.unitsPerFloor = 3;
    p.unitWidth = 4.0;
    p.unitDepth = 6.0;
    p.exteriorWallThickness = p.partyWallThickness = p.interiorWallThickness = 0.4;
    const Plan plan = readPlan(p);
    EXPECT_EQ(countKinds(plan)["pallet"], 3);
    expectNothingOverlaps(plan);
    expectLiftsWithinTheChart(plan);
}

TEST(BuildingParameters, OutOfRangeParametersAreRefused) {
    const std::vector<std::pair<const char*, std::function<void(BuildingParameters&)>>> wrong{
        {"no stories", [](BuildingParameters& p) { p.stories = 0; }},
        {"31 stories", [](BuildingParameters& p) { p.stories = 31; }},
        {"a crane taller than 90 m", [](BuildingParameters& p) { p.stories = 26; }},
        {"two cranes, the taller over 90 m",
         [](BuildingParameters& p) {
             p.stories = 24;
             p.cranes = 2;
         }},
        {"no units", [](BuildingParameters& p) { p.unitsPerFloor = 0; }},
        {"41 units", [](BuildingParameters& p) { p.unitsPerFloor = 41; }},
        {"negative width", [](BuildingParameters& p) { p.unitWidth = -6.0; }},
        {"no depth", [](BuildingParameters& p) { p.unitDepth = 0.0; }},
        {"NaN story height", [](BuildingParameters& p) { p.storyHeight = std::nan(""); }},
        {"no joint", [](BuildingParameters& p) { p.jointWidth = 0.0; }},
        {"no wall", [](BuildingParameters& p) { p.exteriorWallThickness = 0.0; }},
        {"negative density", [](BuildingParameters& p) { p.density = -2400.0; }},
        {"three cranes", [](BuildingParameters& p) { p.cranes = 3; }},
        {"cranes too close", [](BuildingParameters& p) { p.craneSeparation = 40.0; }},
        {"pallet too heavy for the forklift", [](BuildingParameters& p) { p.palletMass = 3000.0; }},
        {"negative step time", [](BuildingParameters& p) { p.wallSteps.align = -1.0; }},
        {"empty name", [](BuildingParameters& p) { p.name.clear(); }},
        {"name with a space", [](BuildingParameters& p) { p.name = "demo building"; }},
    };
    for (const auto& [what, change] : wrong) {
        BuildingParameters p;
        change(p);
        EXPECT_THROW(generate(p), std::invalid_argument) << what;
        EXPECT_THROW(count(p), std::invalid_argument) << what;
    }
    BuildingParameters largest;
    largest.stories = 25;  // its crane 88 m high (15 m over the roof at 72.7 m)
    largest.unitsPerFloor = 40;
    EXPECT_EQ(count(largest).pallets, 24 * 40);
    BuildingParameters twoCranes;
    twoCranes.stories = 23;  // 82 m and 88 m
    twoCranes.cranes = 2;
    EXPECT_NO_THROW(count(twoCranes));
}

// The shipped plans are the generator's output: regenerate them (docs/demo-building.md) after a
// change to the generator.
TEST(BuildingShippedPlans, AreWhatTheGeneratorWrites) {
    struct Shipped {
        const char* file;
        std::function<void(BuildingParameters&)> set;
    };
    const Shipped shipped[] = {
        {"scenes/demo-building/building.plan.yaml", [](BuildingParameters&) {}},
        {"scenes/demo-building/variants/two-cranes.plan.yaml",
         [](BuildingParameters& p) {
             p.name = "demo-building-two-cranes";
             p.cranes = 2;
         }},
        {"scenes/demo-building/variants/two-cranes-two-crews.plan.yaml",
         [](BuildingParameters& p) {
             p.name = "demo-building-two-cranes-two-crews";
             p.cranes = 2;
             p.crewPerCrane = true;
         }},
        {"scenes/demo-building/variants/crew-of-6.plan.yaml",
         [](BuildingParameters& p) {
             p.name = "demo-building-crew-of-6";
             p.crewASize = 6;
         }},
        {"scenes/demo-building/variants/along-the-building.plan.yaml",
         [](BuildingParameters& p) {
             p.name = "demo-building-along-the-building";
             p.order = BuildingParameters::Order::along_the_building;
         }},
    };
    for (const Shipped& s : shipped) {
        SCOPED_TRACE(s.file);
        BuildingParameters p;
        if (std::string(s.file).find("/variants/") != std::string::npos) {
            p.robotsFolder = "../../../robots";
            p.behavioursFolder = "../../../behaviours";
        }
        s.set(p);
        std::ifstream in(test::sourceRoot() / s.file, std::ios::binary);
        ASSERT_TRUE(in) << "missing";
        const std::string onDisk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_TRUE(onDisk == scenes::generateBuildingPlan(p, (test::sourceRoot() / s.file).parent_path()))
            << "regenerate it with rubicon generate-building";
    }
}

TEST(BuildingVariants, ABiggerCrewTakesLessTimeForEachStep) {
    BuildingParameters four, six;
    six.crewASize = 6;
    const std::string a = generate(four), b = generate(six);
    // Walls: 3 / 2 / 4 min for four people, two thirds of that for six.
    EXPECT_NE(a.find("connect: 3 min\n    align: 2 min\n    disconnect: 4 min"), std::string::npos);
    EXPECT_NE(b.find("connect: 2 min\n    align: 80 s\n    disconnect: 160 s"), std::string::npos);
}

// ---- The robots' figures come from their robot files ------------------------------------------

namespace {

// A copy of a shipped robot file with `edit` applied, written into this test's temporary folder.
std::filesystem::path editedRobot(const std::string& shipped, const std::string& name, const std::function<std::string(std::string)>& edit) {
    std::ifstream in(test::sourceRoot() / "robots" / shipped, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string edited = edit(text);
    EXPECT_NE(edited, text) << "the edit changed nothing";
    return test::writeFile(name, edited);
}

// The tower crane with every capacity of its chart halved (its maximum stays).
std::string halveChart(std::string text) {
    static const std::regex point(R"(- \[([0-9.]+) m, ([0-9.]+) t\])");
    std::string out;
    auto from = text.cbegin();
    for (std::sregex_iterator it(text.begin(), text.end(), point), end; it != end; ++it) {
        out.append(from, (*it)[0].first);
        out += fmt::format("- [{} m, {} t]", (*it)[1].str(), std::stod((*it)[2].str()) / 2);
        from = (*it)[0].second;
    }
    return out.append(from, text.cend());
}

}  // namespace

// The generator gives each load to the crane that can lift it (radius, hook height, load chart)
// with the shorter reach, and what neither crane can lift to crane 1, for `rubicon check` to
// reject with its reason. The default building's loads are light enough for half the shipped
// chart, so this one is of heavy concrete (4 t/m3): its slabs (8.4 t) the shipped chart lifts
// wherever two cranes place them, the halved one (8 t at most) nowhere. With a crane file whose
// chart is half the shipped one's, the loads crane 2 lifted and now cannot go to crane 1, and
// `rubicon check` rejects every lift beyond the halved chart, and only those as over capacity: the
// generator read the file it was given (with a copy of the shipped chart nothing would move).
TEST(BuildingRobotFiles, AHalvedLoadChartGivesCrane1WhatNeitherCraneCanLiftAndCheckRejectsIt) {
    const std::filesystem::path file = editedRobot("tower-crane.robot.yaml", "half-chart.robot.yaml", halveChart);
    const CraneFile halved = craneFigures(*robots::loadRobotFile(file));
    ASSERT_EQ(halved.load.chart.size(), craneFile().load.chart.size());
    EXPECT_DOUBLE_EQ(halved.capacity(50.0), craneFile().capacity(50.0) / 2);

    BuildingParameters shipped, small;
    shipped.cranes = small.cranes = 2;
    shipped.density = small.density = 4000.0;
    small.craneFile = file.string();
    small.robotsFolder = (test::sourceRoot() / "robots").string();
    small.behavioursFolder = (test::sourceRoot() / "behaviours").string();
    const std::string text = generate(small);
    EXPECT_NE(text.find(fmt::format("robot: \"{}\"", file.string())), std::string::npos) << "the plan names the crane file it was laid out for";
    const Plan before = readPlan(shipped), after = PlanReader(text).read();
    std::map<std::string, std::string> craneBefore;
    for (const Lift& lift : craneLifts(before)) craneBefore[lift.task->id] = lift.task->robot;
    std::set<std::string> overTheChart;
    int moved = 0;
    for (const Lift& lift : craneLifts(after)) {
        const Eigen::Vector3d base = lift.crane->placement.translation();
        bool within = true;
        for (const engine::Pose& at : {lift.pick, lift.place})
            within = within && lift.component->mass <= halved.capacity((hookAt(lift, at) - base).head<2>().norm());
        if (!within) {
            overTheChart.insert(lift.task->id);
            EXPECT_EQ(lift.task->robot, "crane-1") << lift.task->id << ": a load neither crane can lift goes to crane 1";
        }
        if (craneBefore.at(lift.task->id) != lift.task->robot) {
            ++moved;
            EXPECT_FALSE(within) << lift.task->id << " moved to " << lift.task->robot << " though crane 2 could lift it";
        }
    }
    EXPECT_GT(moved, 0) << "the halved chart moved no load: the generator did not read it";
    EXPECT_FALSE(overTheChart.empty());

    const scenes::TaskPlan plan = scenes::loadTaskPlan(test::writeFile("half-chart.plan.yaml", text));
    // The first floor's are rejected as over capacity, the later ones' as their predecessors'.
    int overCapacity = 0;
    for (const scenes::TaskOutcome& t : scenes::checkFeasibility(plan).tasks) {
        if (t.rejection == scenes::Rejection::over_capacity) {
            ++overCapacity;
            EXPECT_TRUE(overTheChart.count(t.id)) << t.id << ": " << t.reason;
        }
        if (overTheChart.count(t.id)) {
            EXPECT_FALSE(t.feasible) << t.id << " is beyond the halved chart";
        }
    }
    EXPECT_GT(overCapacity, 0);
}

// The tow-motor's home (its forks at the start) is its base plus its tool's reach from its file.
TEST(BuildingRobotFiles, TheTowMotorsHomeFollowsItsForksReach) {
    BuildingParameters p;
    p.towMotorFile = editedRobot("tow-motor.robot.yaml", "long-forks.robot.yaml", [](std::string text) {
                         return std::regex_replace(text, std::regex(R"(transform: translate\(1\.85, 0, z\))"), "transform: translate(2.05, 0, z)");
                     }).string();
    const std::string shipped = generate({}), longer = generate(p);
    // Its base is parked at (-15.5, -10) in the default building.
    EXPECT_NE(shipped.find("home: \"translate(-13.6500, -10.0000, 0.3000)\""), std::string::npos);
    EXPECT_NE(longer.find("home: \"translate(-13.4500, -10.0000, 0.3000)\""), std::string::npos);
}

// A robot file the generator cannot read, or one that is not what the layout needs, is an
// InputError located in that file.
TEST(BuildingRobotFiles, AMissingInvalidOrWrongRobotFileIsALocatedInputError) {
    auto errorsOf = [](const BuildingParameters& p) -> std::string {
        try {
            generate(p);
        } catch (const InputError& e) {
            EXPECT_THROW(count(p), InputError);
            return e.diagnostics().formatAll();
        }
        ADD_FAILURE() << "no InputError";
        return "";
    };
    BuildingParameters missing;
    missing.craneFile = (test::temporaryFolder() / "no-such.robot.yaml").string();
    EXPECT_NE(errorsOf(missing).find("no-such.robot.yaml"), std::string::npos);

    BuildingParameters invalid;
    invalid.towMotorFile = test::writeFile("broken.robot.yaml", "robot: tow-motor\nparts: [\n").string();
    EXPECT_NE(errorsOf(invalid).find("broken.robot.yaml:"), std::string::npos);

    BuildingParameters forklift;
    forklift.craneFile = (test::sourceRoot() / "robots/tow-motor.robot.yaml").string();
    EXPECT_NE(errorsOf(forklift).find("which the building generator needs of a tower crane"), std::string::npos) << errorsOf(forklift);
}

// The bounds the crane file sets on the two-crane layout: the jib's far corner (52.006 m from the
// mast axis) and the mast's corner (1.414 m) with 0.4 m to spare; the slewing parts' span (from
// the counterweight's foot 1 m under `height` to the jib's top 3.8 m over it) with 0.5 m.
TEST(BuildingRobotFiles, TheTwoCraneBoundsAreTheShippedCranesOwn) {
    BuildingParameters p;
    p.cranes = 2;
    p.craneSeparation = 53.81;
    EXPECT_THROW(count(p), std::invalid_argument);
    p.craneSeparation = 53.83;
    EXPECT_NO_THROW(count(p));
    p.crane2Raise = 5.29;
    EXPECT_THROW(count(p), std::invalid_argument);
    p.crane2Raise = 5.31;
    EXPECT_NO_THROW(count(p));
}
