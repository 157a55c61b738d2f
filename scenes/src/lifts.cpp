// A crane lift's share of its load chart: the worst point of the committed path, the flag against
// the plan's thresholds, and the figures report.json and the summary give (docs/cli.md, "lift").
#include "lifts.hpp"

#include <fmt/format.h>

#include <cmath>

#include "report_numbers.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/kinematics.hpp"

namespace rubicon::scenes::detail {

namespace {

using nlohmann::ordered_json;

// A share as report.json writes it (to 1e-4): what the flags are decided on, so that a share the
// report shows as 0.75 is never flagged above a 75 % line.
std::optional<double> shareOf(double load, double capacity) {
    if (capacity <= 0.0) return std::nullopt;
    return rounded(load / capacity, 1e4);
}

// One lift's figures at its three points, its largest share and where that is.
struct LiftShares {
    LiftFigures figures;
    std::optional<CarriedLiftPoint> onTheWay;  // the committed path's worst point
    std::optional<double> pickUp, way, setDown;
    std::optional<double> largest;  // none: some point is beyond the chart
    const char* where = "at the pick-up";
    double whereRadius = 0.0;
};

std::optional<LiftShares> sharesOf(const TaskPlan& plan, const TaskSpec& task, const TaskOutcome& outcome) {
    std::optional<LiftFigures> figures = liftFigures(plan, task);
    if (!figures) return std::nullopt;
    LiftShares s;
    s.figures = *figures;
    s.onTheWay = outcome.worstCarried;
    s.pickUp = shareOf(figures->mass, figures->pickUpCapacity);
    s.setDown = shareOf(figures->mass, figures->setDownCapacity);
    if (s.onTheWay) s.way = shareOf(figures->mass, s.onTheWay->capacity);
    if (!s.pickUp || !s.setDown || (s.onTheWay && !s.way)) {  // beyond the chart somewhere: no share
        if (!s.pickUp) s.whereRadius = figures->pickUpRadius;
        else if (s.onTheWay && !s.way) s.where = "on the way", s.whereRadius = s.onTheWay->radius;
        else s.where = "at the set-down", s.whereRadius = figures->setDownRadius;
        return s;
    }
    s.largest = s.pickUp;
    s.whereRadius = figures->pickUpRadius;
    if (s.way && *s.way > *s.largest) s.largest = s.way, s.where = "on the way", s.whereRadius = s.onTheWay->radius;
    if (*s.setDown > *s.largest) s.largest = s.setDown, s.where = "at the set-down", s.whereRadius = figures->setDownRadius;
    return s;
}

ordered_json shareJson(const std::optional<double>& share) { return share ? ordered_json(*share) : ordered_json(nullptr); }

std::string percent(const std::optional<double>& share) { return share ? fmt::format("{:.1f}%", 100.0 * *share) : "beyond the chart"; }

}  // namespace

void noteCarriedLift(TaskOutcome& out, const engine::CollisionWorld& world, engine::RobotId robot) {
    const engine::CarriedLoad* load = world.load(robot);
    const engine::RobotModel& model = world.model(robot);
    if (!load || !model.load() || model.load()->chart.empty()) return;
    const double radius = engine::toolRadius(world.framePoses(robot));
    const double capacity = model.load()->capacityAt(radius);
    // The largest share is the smallest capacity: the load is the same all the way. The first
    // such point is kept, so the same run always names the same one.
    if (!out.worstCarried || capacity < out.worstCarried->capacity) out.worstCarried = CarriedLiftPoint{radius, capacity};
}

std::string_view liftFlag(std::optional<double> share, const LiftThresholds& lines) {
    if (!share || *share > lines.critical) return "critical";
    if (*share > lines.warning) return "warning";
    return "none";
}

ordered_json liftJson(const TaskPlan& plan, const TaskSpec& task, const TaskOutcome& outcome, bool motionSimulated) {
    const std::optional<LiftShares> s = sharesOf(plan, task, outcome);
    if (!s) return nullptr;
    const bool way = motionSimulated && s->onTheWay;
    return {{"mass_kg", rounded(s->figures.componentMass, 1e3)},
            {"rigging_mass_kg", rounded(s->figures.riggingMass, 1e3)},
            {"load_kg", rounded(s->figures.mass, 1e3)},
            {"pick_up_radius_m", rounded(s->figures.pickUpRadius, 1e3)},
            {"pick_up_capacity_kg", rounded(s->figures.pickUpCapacity, 1e3)},
            {"pick_up_share", shareJson(s->pickUp)},
            {"path_worst_radius_m", way ? ordered_json(rounded(s->onTheWay->radius, 1e3)) : ordered_json(nullptr)},
            {"path_worst_capacity_kg", way ? ordered_json(rounded(s->onTheWay->capacity, 1e3)) : ordered_json(nullptr)},
            {"path_worst_share", way ? shareJson(s->way) : ordered_json(nullptr)},
            {"set_down_radius_m", rounded(s->figures.setDownRadius, 1e3)},
            {"set_down_capacity_kg", rounded(s->figures.setDownCapacity, 1e3)},
            {"set_down_share", shareJson(s->setDown)},
            {"chart_share", shareJson(s->largest)},
            {"flag", std::string(liftFlag(s->largest, plan.lifts))}};
}

ordered_json liftsJson(const TaskPlan& plan, const SimulationResult& result) {
    std::size_t lifts = 0, warnings = 0, criticals = 0;
    for (const TaskOutcome& t : result.tasks) {
        const std::optional<LiftShares> s = sharesOf(plan, plan.tasks[t.task], t);
        if (!s) continue;
        ++lifts;
        const std::string_view flag = liftFlag(s->largest, plan.lifts);
        warnings += flag == "warning" ? 1 : 0;
        criticals += flag == "critical" ? 1 : 0;
    }
    ordered_json charts = ordered_json::array();
    for (const RobotAgent& r : plan.robots) {
        const engine::LoadSpec* load = r.model->load() ? &*r.model->load() : nullptr;
        if (!load || load->chart.empty()) continue;
        ordered_json points = ordered_json::array();
        for (const engine::LoadChartPoint& p : load->chart)
            points.push_back({rounded(p.radius, 1e3), rounded(std::min(p.capacity, load->maximumMass), 1e3)});
        charts.push_back({{"robot", r.id}, {"max_kg", rounded(load->maximumMass, 1e3)}, {"chart", std::move(points)}});
    }
    return {{"warning", plan.lifts.warning}, {"critical", plan.lifts.critical}, {"lifts", lifts},
            {"warnings", warnings},          {"criticals", criticals},          {"charts", std::move(charts)}};
}

std::string liftSummary(const TaskPlan& plan, const SimulationResult& result) {
    std::size_t lifts = 0;
    std::optional<std::size_t> highest;
    std::optional<double> highestShare = 0.0;
    std::string flagged;
    std::size_t warnings = 0, criticals = 0;
    for (const TaskOutcome& t : result.tasks) {
        const std::optional<LiftShares> s = sharesOf(plan, plan.tasks[t.task], t);
        if (!s) continue;
        ++lifts;
        // A lift beyond the chart (no share) is the highest of all; among those, the first.
        if (!highest || (highestShare && (!s->largest || *s->largest > *highestShare))) {
            highest = t.task;
            highestShare = s->largest;
        }
        const std::string_view flag = liftFlag(s->largest, plan.lifts);
        if (flag == "none") continue;
        (flag == "critical" ? criticals : warnings) += 1;
        const std::string largest = s->largest ? fmt::format("{} of the chart", percent(s->largest)) : std::string("beyond the chart");
        const std::string way = s->onTheWay && result.motionSimulated ? fmt::format("on the way {}, ", percent(s->way)) : std::string();
        // The rigging is said where there is some: what the shares are of is then not the component alone.
        const std::string rigging = s->figures.riggingMass > 0.0
            ? fmt::format("; load {:.2f} t with {:.2f} t of rigging", s->figures.mass / 1000.0, s->figures.riggingMass / 1000.0)
            : std::string();
        flagged += fmt::format("  {}: {}: {} {} ({:.1f} m); pick-up {}, {}set-down {}{}\n", printable(t.id), flag, largest, s->where, s->whereRadius,
                               percent(s->pickUp), way, percent(s->setDown), rigging);
    }
    if (lifts == 0) return {};
    return fmt::format("lifts: {} against a load chart, the highest {} ({}); over the warning line ({:g}%): {}, over the critical line ({:g}%): {}\n",
                       lifts, percent(highestShare), printable(plan.tasks[*highest].id), 100.0 * plan.lifts.warning, warnings,
                       100.0 * plan.lifts.critical, criticals) +
        flagged;
}

}  // namespace rubicon::scenes::detail
