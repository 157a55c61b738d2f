#include "scenes.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "rubicon/engine/units.hpp"

namespace rubicon::test {

engine::Pose at(double x, double y, double z, double yawDegrees) {
    engine::Pose p = engine::Pose::Identity();
    p.translation() = Eigen::Vector3d(x, y, z);
    p.linear() = Eigen::AngleAxisd(yawDegrees * units::degree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return p;
}

behaviours::PickAndPlaceTask wallPanelTask(const std::string& name, const engine::Pose& pick, const engine::Pose& place) {
    behaviours::PickAndPlaceTask task;
    task.component = name;
    task.pieces.push_back({engine::BoxShape{Eigen::Vector3d(2.5, 0.09, 1.35)}, engine::Pose::Identity()});
    task.mass = 5 * 0.18 * 2.7 * 2400;
    task.pickPose = pick;
    task.placePose = place;
    task.holdPoint = at(0, 0, 1.35);  // the lifting anchors on the panel's top edge
    return task;
}

behaviours::PickAndPlaceTask palletTask(const std::string& name, const engine::Pose& pick, const engine::Pose& place) {
    behaviours::PickAndPlaceTask task;
    task.component = name;
    const double half = 0.072;  // the frame is at the pallet's centre, 72 mm above its bottom
    for (double y : {-0.45, 0.0, 0.45}) task.pieces.push_back({engine::BoxShape{Eigen::Vector3d(0.6, 0.05, 0.05)}, at(0, y, -half + 0.05)});
    task.pieces.push_back({engine::BoxShape{Eigen::Vector3d(0.6, 0.5, 0.022)}, at(0, 0, 0.10 - half + 0.022)});
    task.mass = 1000;
    task.pickPose = pick;
    task.placePose = place;
    task.holdPoint = at(0, 0, 0.10 - half);  // the fork tops under the deck
    return task;
}

std::vector<Run> runsOf(const behaviours::TaskRun& run) {
    std::vector<Run> runs;
    for (const auto& s : run.trajectory) {
        if (!runs.empty() && runs.back().command == s.command && runs.back().phase == s.phase) {
            ++runs.back().steps;
            continue;
        }
        runs.push_back({s.command, s.phase, 1});
    }
    return runs;
}

std::string describe(const std::vector<Run>& runs) {
    std::string out;
    for (const Run& r : runs)
        out += fmt::format("{} line {}: {} x{}\n", behaviours::name(r.phase), r.command ? r.command->where.line : 0,
                           r.command ? r.command->text : std::string("crew turns the load"), r.steps);
    return out;
}

behaviours::PickAndPlaceTask auditedJob(const scenes::TaskPlan& plan, std::size_t task) {
    const scenes::TaskSpec& spec = plan.tasks[task];
    const scenes::ComponentSpec& c = plan.components[spec.component];
    behaviours::PickAndPlaceTask job;
    job.component = c.id;
    job.pieces = c.pieces;
    job.mass = c.mass;
    job.pickPose = spec.pick.value_or(c.delivery);
    job.placePose = spec.place.value_or(c.placement);
    return job;
}

const scenes::TaskOutcome& taskOutcome(const scenes::SimulationResult& result, const std::string& id) {
    for (const scenes::TaskOutcome& t : result.tasks)
        if (t.id == id) return t;
    throw std::out_of_range("no task " + id);
}

std::vector<std::string> errorLines(const InputError& e) {
    std::vector<std::string> out;
    for (const Diagnostic& d : e.diagnostics().all())
        if (d.severity == Severity::error) out.push_back(fmt::format("{}:{}: {}", d.where.line, d.where.column, d.message));
    return out;
}

}  // namespace rubicon::test
