// The motion planner behind the behaviours: OMPL's geometric planners over the robot's control
// parameters, every state and motion checked by the engine (planner.hpp).
#include "rubicon/behaviours/planner.hpp"

#include <fmt/format.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>

#include "resting.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/steering.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::behaviours {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Allocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

const std::vector<std::pair<std::string, Allocator>>& allocators() {
    static const std::vector<std::pair<std::string, Allocator>> all{
        {"RRTConnect", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTConnect>(si); }},
        {"RRT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRT>(si); }},
        {"RRTstar", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::RRTstar>(si); }},
        {"BiTRRT", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BiTRRT>(si); }},
        {"KPIECE1", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::KPIECE1>(si); }},
        {"BKPIECE1", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BKPIECE1>(si); }},
        {"LBKPIECE1", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LBKPIECE1>(si); }},
        {"EST", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::EST>(si); }},
        {"BiEST", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::BiEST>(si); }},
        {"SBL", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::SBL>(si); }},
        {"STRIDE", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::STRIDE>(si); }},
        {"LazyPRM", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LazyPRM>(si); }},
        {"LazyPRMstar", [](const ob::SpaceInformationPtr& si) { return std::make_shared<og::LazyPRMstar>(si); }},
    };
    return all;
}

// How far a tree grows towards a sample at once, in steps (search distances are in steps).
constexpr double kRange = 40.0;
// A lazy roadmap may hold one milestone for every this many step checks of its budget.
constexpr std::uint64_t kChecksPerMilestone = 20;
// A shortened way that ends this near a goal (in steps) ends at it.
constexpr double kSnapToGoal = 0.01;
// Steps of one parameter a way out of a tight place may take.
constexpr std::size_t kWayOutSteps = 40;

// OMPL's random numbers are drawn from one process-wide sequence of seeds, which OMPL lets be
// reset (it logs that it was already in use, to a log rubicon silences): each search resets it
// with its own seed and makes all its OMPL objects under this lock, so that what it finds depends
// on its seed alone, whatever ran before it or beside it in another thread.
std::mutex& planningLock() {
    static std::mutex lock;
    return lock;
}

std::uint32_t seed32(std::uint64_t seed) {
    std::uint64_t x = seed + 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    return static_cast<std::uint32_t>(x % 4294967291ull) + 1u;
}

// What the search shares with its checks: the robot, the rules, the counts.
struct Search {
    const engine::CollisionWorld& world;
    engine::RobotId robot;
    const engine::RobotModel& model;
    engine::Steering steering;
    detail::RestingRule resting;
    std::vector<double> fixed;        // every parameter where it is now (those not searched stay so)
    std::vector<SlewSector> sectors;  // the plan's slewing sectors for this robot
    std::uint64_t checks = 0;
    // Checks may not go past this: a motion is refused once the budget is spent, so that one long
    // motion cannot overrun it (a planner looks at its termination condition between motions).
    std::uint64_t limit = 0;
    std::size_t refusals = 0;
    std::map<std::string, std::size_t> blockers;
    std::string lastRefusal;

    std::optional<Eigen::AlignedBox2d> ground;  // where parts that stand on the ground may be
    std::vector<std::size_t> groundedFrames;

    Search(const engine::CollisionWorld& w, engine::RobotId r, const PlanRequest& request)
        : world(w), robot(r), model(w.model(r)), steering(model),
          resting(model, w.placement(r), w.configuration(r), request.restingPoints, request.restingReach),
          fixed(w.configuration(r).begin(), w.configuration(r).end()), sectors(request.sectors), ground(w.groundExtent()) {
        for (const engine::PartSpec& part : model.parts())
            if (part.onGround && !part.rope) groundedFrames.push_back(part.frame);
    }

    std::vector<double> configuration(const ob::State* state) const {
        const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
        std::vector<double> values = fixed;
        const auto& searched = steering.searched();
        for (std::size_t i = 0; i < searched.size(); ++i) values[searched[i]] = s->values[i] * steering.scale(searched[i]);
        return values;
    }
    void store(std::span<const double> values, ob::State* state) const {
        auto* s = state->as<ob::RealVectorStateSpace::StateType>();
        const auto& searched = steering.searched();
        for (std::size_t i = 0; i < searched.size(); ++i) s->values[i] = values[searched[i]] / steering.scale(searched[i]);
    }
    Eigen::Vector3d toolAt(std::span<const double> values) const {
        std::vector<engine::Pose> frames(model.frames().size());
        engine::computeFramePoses(model, world.placement(robot), values, frames);
        return frames[engine::RobotModel::toolFrame].translation();
    }
    void refused(const engine::StepVerdict& v) {
        ++refusals;
        lastRefusal = !v.obstacle.empty()                      ? v.obstacle
            : v.outcome == engine::StepOutcome::over_capacity  ? std::string("the load chart")
            : v.outcome == engine::StepOutcome::outside_limits ? std::string("the robot's limits")
                                                               : std::string("something");
        ++blockers[lastRefusal];
    }
    // A search keeps what stands on the ground (wheels, legs) over the ground: it does not drive a
    // vehicle off the site round the end of a wall.
    bool overGround(std::span<const double> values) const {
        if (!ground || groundedFrames.empty()) return true;
        std::vector<engine::Pose> frames(model.frames().size());
        engine::computeFramePoses(model, world.placement(robot), values, frames);
        for (std::size_t f : groundedFrames)
            if (!ground->contains(frames[f].translation().head<2>())) return false;
        return true;
    }
    // The range of parameter p, the others as in `at`, over which what stands on the ground stays
    // over it, widened by `margin`; none where p does not move those parts along a straight line
    // (a slew, a hoist), or nothing stands on the ground.
    std::optional<std::pair<double, double>> groundRange(std::span<const double> at, std::size_t p, double margin) const {
        if (!ground || groundedFrames.empty()) return std::nullopt;
        std::vector<double> values(at.begin(), at.end());
        std::vector<engine::Pose> frames(model.frames().size());
        auto positions = [&](double value) {
            values[p] = value;
            engine::computeFramePoses(model, world.placement(robot), values, frames);
            std::vector<Eigen::Vector2d> out;
            for (std::size_t f : groundedFrames) out.push_back(frames[f].translation().head<2>());
            return out;
        };
        const double origin = at[p];
        const std::vector<Eigen::Vector2d> here = positions(origin), one = positions(origin + 1.0), two = positions(origin + 2.0);
        double least = -std::numeric_limits<double>::infinity(), most = std::numeric_limits<double>::infinity();
        bool moves = false;
        for (std::size_t f = 0; f < here.size(); ++f) {
            const Eigen::Vector2d rate = one[f] - here[f];
            if ((two[f] - here[f] - 2.0 * rate).norm() > engine::tolerance::kAtTarget) return std::nullopt;  // not along a line
            for (int axis = 0; axis < 2; ++axis) {
                if (std::abs(rate[axis]) < engine::tolerance::kSame) continue;
                moves = true;
                double a = (ground->min()[axis] - here[f][axis]) / rate[axis], b = (ground->max()[axis] - here[f][axis]) / rate[axis];
                if (a > b) std::swap(a, b);
                least = std::max(least, origin + a);
                most = std::min(most, origin + b);
            }
        }
        if (!moves || least > most) return std::nullopt;
        return std::make_pair(least - margin, most + margin);
    }
    // How far what stands on the ground may lie apart: a turn of the robot moves it about that much.
    double groundedSpan(std::span<const double> at) const {
        std::vector<engine::Pose> frames(model.frames().size());
        engine::computeFramePoses(model, world.placement(robot), at, frames);
        double span = 0.0;
        for (std::size_t f : groundedFrames)
            for (std::size_t g : groundedFrames) span = std::max(span, (frames[f].translation() - frames[g].translation()).head<2>().norm());
        return span;
    }
    bool stateValid(std::span<const double> values) {
        if (checks >= limit) return false;
        ++checks;
        if (!overGround(values)) {
            ++refusals;
            lastRefusal = "the edge of the ground";
            ++blockers[lastRefusal];
            return false;
        }
        if (const SlewSector* sector = sectorEntered(sectors, world, robot, values, world.load(robot) != nullptr)) {
            ++refusals;
            lastRefusal = sector->name;
            ++blockers[lastRefusal];
            return false;
        }
        const engine::StepVerdict v = world.checkConfiguration(robot, values, engine::ContactPolicy{resting.allowsStanding(toolAt(values))});
        if (!v.valid()) refused(v);
        return v.valid();
    }
    // Checks the steps from `a` to `b`; the last configuration reached without a refusal, and
    // the share of the steps taken, go to `last` and `share`.
    bool motionValid(std::span<const double> a, std::span<const double> b, std::vector<double>* last = nullptr, double* share = nullptr) {
        std::vector<engine::MotionStep> steps;
        std::vector<double> reached;
        if (!steering.steer(a, b, steps, reached)) {
            if (last) last->assign(a.begin(), a.end());
            if (share) *share = 0.0;
            ++refusals;
            ++blockers["the robot's motion rules"];
            return false;
        }
        std::vector<double> cur(a.begin(), a.end());
        for (std::size_t k = 0; k < steps.size(); ++k) {
            if (checks >= limit) {
                if (last) *last = cur;
                if (share) *share = static_cast<double>(k) / static_cast<double>(steps.size());
                return false;
            }
            ++checks;
            const engine::StepVerdict v =
                world.checkStepFrom(robot, cur, steps[k], engine::ContactPolicy{resting.allowsStep(steps[k].parameter, toolAt(cur))});
            const SlewSector* sector = v.valid() ? sectorEntered(sectors, world, robot, v.values, world.load(robot) != nullptr) : nullptr;
            if (!v.valid() || sector) {
                if (sector) {
                    ++refusals;
                    lastRefusal = sector->name;
                    ++blockers[lastRefusal];
                } else {
                    refused(v);
                }
                if (last) *last = cur;
                if (share) *share = static_cast<double>(k) / static_cast<double>(steps.size());
                return false;
            }
            cur = v.values;
        }
        return true;
    }
};

}  // namespace

bool SlewSector::contains(double bearing) const {
    const double turn = 2.0 * std::numbers::pi;
    const auto wrapped = [turn](double a) { return a - turn * std::floor(a / turn); };
    const double width = wrapped(to - from), into = wrapped(bearing - from);
    return into <= width;
}

const SlewSector* sectorEntered(std::span<const SlewSector> sectors, const engine::CollisionWorld& world, engine::RobotId robot,
                                std::span<const double> values, bool loaded) {
    if (sectors.empty()) return nullptr;
    const engine::RobotModel& model = world.model(robot);
    std::vector<engine::Pose> frames(model.frames().size());
    engine::computeFramePoses(model, world.placement(robot), values, frames);
    const Eigen::Vector3d base = world.placement(robot).translation(), tool = frames[engine::RobotModel::toolFrame].translation();
    const double bearing = std::atan2(tool.y() - base.y(), tool.x() - base.x());
    for (const SlewSector& sector : sectors)
        if ((!sector.loadedOnly || loaded) && sector.contains(bearing)) return &sector;
    return nullptr;
}

namespace {

// A way out of a tight place, in the robot's own steps: off what the tool touches (the reverse of a
// lift-off or a set-down), then along one parameter until every step of the robot is free. A
// search starts and ends where the robot has room to move; the way in and out of the tight place
// (a hook down onto a panel, forks into a pallet's pockets) is this, the way the robot can leave it.
struct WayOut {
    std::vector<engine::MotionStep> steps;
    std::vector<double> end;
};

// Steps of one parameter in one direction from `from`, each checked, until `done` holds (at most
// `most` steps); none when a step is refused first.
std::optional<WayOut> walk(Search& search, std::span<const double> from, std::size_t p, int direction, std::size_t most,
                           const std::function<bool(std::span<const double>)>& done) {
    const engine::RobotModel& model = search.model;
    const engine::ParameterSpec& spec = model.parameter(p);
    WayOut out{{}, {from.begin(), from.end()}};
    std::vector<double> after(from.size());
    for (std::size_t k = 0; k < most; ++k) {
        if (search.checks >= search.limit) return std::nullopt;
        engine::MotionStep step = engine::fullStep(model, p, direction);
        // To its limit, at most.
        engine::applyStep(model, out.end, step, after);
        if (after[p] > spec.maximum && out.end[p] < spec.maximum) step.magnitude = engine::landingMagnitude(model, out.end, step, p, spec.maximum);
        if (after[p] < spec.minimum && out.end[p] > spec.minimum) step.magnitude = engine::landingMagnitude(model, out.end, step, p, spec.minimum);
        ++search.checks;
        const engine::StepVerdict v =
            search.world.checkStepFrom(search.robot, out.end, step, engine::ContactPolicy{search.resting.allowsStep(p, search.toolAt(out.end))});
        if (!v.valid()) return std::nullopt;
        out.end = v.values;
        out.steps.push_back(step);
        if (done(out.end)) return out;
    }
    return std::nullopt;
}

// Whether every step of the robot's own, one way and the other, is free from `values` (steps
// outside its limits aside).
bool roomy(Search& search, std::span<const double> values) {
    const engine::RobotModel& model = search.model;
    for (std::size_t p = 0; p < model.parameterCount(); ++p) {
        if (!model.parameter(p).steppable()) continue;
        for (int direction : {+1, -1}) {
            if (search.checks >= search.limit) return false;
            ++search.checks;
            const engine::StepVerdict v = search.world.checkStepFrom(search.robot, values, engine::fullStep(model, p, direction), {});
            if (!v.valid() && v.outcome != engine::StepOutcome::outside_limits) return false;
        }
    }
    return true;
}

WayOut wayOut(Search& search, std::span<const double> from) {
    const engine::RobotModel& model = search.model;
    WayOut out{{}, {from.begin(), from.end()}};
    auto strictlyFree = [&](std::span<const double> values) {
        ++search.checks;
        return search.world.checkConfiguration(search.robot, values, {}).valid();
    };
    // Off what it touches: the vertical step, up or down, that frees it in the fewest steps.
    if (!strictlyFree(out.end) && search.resting.lifter()) {
        const std::size_t p = search.resting.lifter()->first;
        const auto most = static_cast<std::size_t>(std::ceil(search.resting.reach() / model.parameter(p).step)) + 1;
        std::optional<WayOut> best;
        for (int direction : {+1, -1})
            if (auto w = walk(search, out.end, p, direction, most, strictlyFree); w && (!best || w->steps.size() < best->steps.size())) best = w;
        if (!best) return out;
        out = std::move(*best);
    }
    // Then along the one parameter that gives it room soonest.
    if (roomy(search, out.end)) return out;
    std::optional<WayOut> best;
    for (std::size_t p = 0; p < model.parameterCount(); ++p) {
        if (!model.parameter(p).steppable()) continue;
        for (int direction : {+1, -1}) {
            auto w = walk(search, out.end, p, direction, kWayOutSteps, [&](std::span<const double> v) { return roomy(search, v); });
            if (w && (!best || w->steps.size() < best->steps.size())) best = std::move(w);
        }
    }
    if (best) {
        out.steps.insert(out.steps.end(), best->steps.begin(), best->steps.end());
        out.end = std::move(best->end);
    }
    return out;
}

// The steps of a way back: in reverse order, each the other way.
std::vector<engine::MotionStep> reversed(const std::vector<engine::MotionStep>& steps) {
    std::vector<engine::MotionStep> back(steps.rbegin(), steps.rend());
    for (engine::MotionStep& s : back) s.direction = -s.direction;
    return back;
}

// The search's space: the searched parameters, each in its steps. A vehicle's heading (a parameter
// that turns a driver's direction) follows the way it drives: a state made between two others
// faces along the drive, and headings weigh little in distances, so that a tree grows over the
// ground rather than turning on the spot.
// OMPL's sampler draws "near" a state between max(low, x - d) and min(high, x + d): for a state
// outside the bounds (a steered interpolation's heading, one the path simplifier's smoothing made)
// that asks for a number between a greater and a smaller one, and OMPL asserts, ending the
// program. Here the state is first brought inside the bounds; inside them nothing changes.
class NearInsideSampler : public ob::RealVectorStateSampler {
public:
    using ob::RealVectorStateSampler::RealVectorStateSampler;
    void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
        if (space_->satisfiesBounds(near)) {
            ob::RealVectorStateSampler::sampleUniformNear(state, near, distance);
            return;
        }
        ob::State* inside = space_->cloneState(near);
        space_->enforceBounds(inside);
        ob::RealVectorStateSampler::sampleUniformNear(state, inside, distance);
        space_->freeState(inside);
    }
};

class SteeredSpace : public ob::RealVectorStateSpace {
public:
    ob::StateSamplerPtr allocDefaultStateSampler() const override { return std::make_shared<NearInsideSampler>(this); }
    static constexpr double kHeadingWeight = 0.1;
    SteeredSpace(Search& search, unsigned dimensions) : ob::RealVectorStateSpace(dimensions), search_(search), weight_(dimensions, 1.0) {
        const auto& searched = search.steering.searched();
        for (std::size_t o : search.steering.orienting())
            for (std::size_t i = 0; i < searched.size(); ++i)
                if (searched[i] == o) weight_[i] = kHeadingWeight;
        heading_ = search.steering.orienting().size() > 0;
    }
    double distance(const ob::State* a, const ob::State* b) const override {
        const double* x = a->as<StateType>()->values;
        const double* y = b->as<StateType>()->values;
        double d = 0.0;
        for (std::size_t i = 0; i < weight_.size(); ++i) d += weight_[i] * weight_[i] * (x[i] - y[i]) * (x[i] - y[i]);
        return std::sqrt(d);
    }
    void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
        ob::RealVectorStateSpace::interpolate(from, to, t, state);
        if (!heading_) return;
        const std::vector<double> a = search_.configuration(from);
        std::vector<double> m = search_.configuration(state);
        if (search_.steering.headingTowards(a, m, m)) search_.store(m, state);
    }

private:
    Search& search_;
    std::vector<double> weight_;
    bool heading_ = false;
};

class SteeredMotionValidator : public ob::MotionValidator {
public:
    SteeredMotionValidator(ob::SpaceInformation* si, Search& search) : ob::MotionValidator(si), search_(search) {}
    bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
        const bool ok = search_.motionValid(search_.configuration(s1), search_.configuration(s2));
        (ok ? valid_ : invalid_)++;
        return ok;
    }
    bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override {
        std::vector<double> last;
        double share = 0.0;
        const bool ok = search_.motionValid(search_.configuration(s1), search_.configuration(s2), &last, &share);
        if (!ok) {
            if (lastValid.first) search_.store(last, lastValid.first);
            lastValid.second = share;
        }
        (ok ? valid_ : invalid_)++;
        return ok;
    }

private:
    Search& search_;
};

std::string grouped(std::uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

}  // namespace

const std::vector<std::string>& plannerAlgorithms() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& [name, allocate] : allocators()) n.push_back(name);
        return n;
    }();
    return names;
}

std::string PlanOutcome::describe(const PlannerSettings& settings) const {
    const std::string which = fmt::format("the planner ({}, a budget of {} step checks)", settings.algorithm, grouped(settings.budget));
    if (solved)
        return fmt::format("{} found a way of {} steps through {} waypoints, after {} checks", which, grouped(steps.size()), waypoints,
                           grouped(checks));
    std::string out = fmt::format("{} found no way: {}; it kept {} states and spent {} checks", which, why, grouped(states), grouped(checks));
    if (std::isfinite(nearest)) out += fmt::format(", and came within {:.2f} m of the goal (the tool)", nearest);
    if (!blocker.empty())
        out += fmt::format("; what refused it most: '{}' ({} of {} refused steps and states)", blocker, grouped(blockerRefusals), grouped(refusals));
    return out;
}

PlanOutcome planMotion(const engine::CollisionWorld& world, engine::RobotId robot, const PlanRequest& request, const PlannerSettings& settings) {
    PlanOutcome outcome;
    Search search(world, robot, request);
    const engine::RobotModel& model = search.model;
    const std::vector<std::size_t>& searched = search.steering.searched();
    const std::span<const double> now = world.configuration(robot);

    // The goal, and its equals a whole turn away where an angle's limits allow (a slew the other
    // way round): the search may reach any of them.
    std::vector<double> goal(now.begin(), now.end());
    for (std::size_t p = 0; p < goal.size() && p < request.goal.size(); ++p)
        if (std::isfinite(request.goal[p])) goal[p] = request.goal[p];
    std::vector<std::vector<double>> goals{goal};
    for (std::size_t p : searched) {
        const engine::ParameterSpec& spec = model.parameter(p);
        if (!spec.angular() || !spec.steppable()) continue;
        std::vector<std::vector<double>> more;
        for (const std::vector<double>& g : goals)
            for (int k = -2; k <= 2; ++k) {
                if (k == 0) continue;
                const double turned = g[p] + k * 2.0 * std::numbers::pi;
                if (turned < spec.minimum - engine::kLimitSlack || turned > spec.maximum + engine::kLimitSlack) continue;
                std::vector<double> alternative = g;
                alternative[p] = std::clamp(turned, spec.minimum, spec.maximum);
                more.push_back(std::move(alternative));
            }
        for (auto& g : more)
            if (goals.size() < 16) goals.push_back(std::move(g));
    }
    const Eigen::Vector3d goalTool = search.toolAt(goal);

    const auto allocator = std::find_if(allocators().begin(), allocators().end(), [&](const auto& a) { return a.first == settings.algorithm; });
    if (allocator == allocators().end()) throw std::invalid_argument(fmt::format("no planner '{}'", settings.algorithm));

    const std::lock_guard lock(planningLock());
    static std::once_flag quiet;
    std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
    ompl::RNG::setSeed(seed32(request.seed));

    const std::uint64_t budget = settings.budget;
    search.limit = budget;
    if (!search.stateValid(now)) {
        outcome.why = fmt::format("it cannot start where the script stopped, for the robot is not free there ('{}')", search.lastRefusal);
        outcome.checks = search.checks;
        return outcome;
    }

    // The bounds: the robot's limits, a heading no more than a turn either way of where it is.
    const std::vector<std::size_t> orienting = search.steering.orienting();
    std::vector<double> low(model.parameterCount()), high(model.parameterCount());
    for (std::size_t p : searched) {
        const engine::ParameterSpec& spec = model.parameter(p);
        low[p] = spec.minimum;
        high[p] = spec.maximum;
        if (std::find(orienting.begin(), orienting.end(), p) != orienting.end() && spec.angular()) {
            low[p] = std::max(spec.minimum, now[p] - 2.0 * std::numbers::pi);
            high[p] = std::min(spec.maximum, now[p] + 2.0 * std::numbers::pi);
        }
    }
    std::erase_if(goals, [&](const std::vector<double>& g) {
        for (std::size_t p : searched)
            if (g[p] < low[p] - engine::kLimitSlack || g[p] > high[p] + engine::kLimitSlack) return true;
        return false;
    });

    // The search runs between places where the robot has room to move: the way out of where it
    // is first, and the way into the goal (the way out of it, reversed) last.
    const WayOut departure = wayOut(search, now);
    std::vector<WayOut> approaches;  // per goal kept: its way out
    std::string takenBy;
    for (const std::vector<double>& g : goals) {
        if (!search.stateValid(g)) {
            if (takenBy.empty()) takenBy = search.lastRefusal;
            continue;
        }
        approaches.push_back(wayOut(search, g));
    }
    if (approaches.empty()) {
        outcome.why = fmt::format("the goal itself is not free ({})",
                                  takenBy == "the load chart"           ? "the load is over the load chart there"
                                      : takenBy == "the robot's limits" ? "it is outside the robot's limits"
                                                                        : fmt::format("'{}' is there", takenBy));
        outcome.checks = search.checks;
        outcome.nearest = (search.toolAt(now) - goalTool).norm();
        return outcome;
    }
    // Where the search starts and ends: its bounds take them in (below).
    const std::vector<double> here(now.begin(), now.end());
    std::vector<const std::vector<double>*> ends{&here, &departure.end};
    for (const std::vector<double>& g : goals) ends.push_back(&g);
    for (const WayOut& w : approaches) ends.push_back(&w.end);
    const double groundMargin = 2.0 * search.groundedSpan(now);
    for (std::size_t p : searched) {
        const engine::ParameterSpec& spec = model.parameter(p);
        // A vehicle is searched for over the ground, not over the whole of its limits (a forklift's
        // may be a kilometre across, the site 70 m): samples off the ground would be refused, and
        // a tree grown towards them spends its budget at the ground's edge. The margin takes in
        // where the parts on the ground lie at other headings.
        if (!spec.angular())
            if (const auto range = search.groundRange(now, p, groundMargin + spec.step)) {
                low[p] = std::max(low[p], range->first);
                high[p] = std::min(high[p], range->second);
            }
    }
    // The bounds take in where the search starts and ends, wherever that is: the robot may stand,
    // and a goal lie, up to the limits' slack outside them, and a way out of a tight place may turn
    // a heading past a turn from where it was. OMPL waits for ever for a goal outside its bounds,
    // and its samplers, drawing near a state outside them, would be asked for a number between a
    // greater and a smaller one (an assertion that ends the program).
    auto space = std::make_shared<SteeredSpace>(search, static_cast<unsigned>(searched.size()));
    ob::RealVectorBounds bounds(static_cast<unsigned>(searched.size()));
    for (std::size_t i = 0; i < searched.size(); ++i) {
        const std::size_t p = searched[i];
        double least = low[p], most = std::max(low[p], high[p]);
        for (const std::vector<double>* e : ends) {
            least = std::min(least, (*e)[p]);
            most = std::max(most, (*e)[p]);
        }
        const double scale = search.steering.scale(p);
        bounds.setLow(static_cast<unsigned>(i), least / scale);
        bounds.setHigh(static_cast<unsigned>(i), most / scale + (most > least ? 0.0 : engine::tolerance::kAtTarget));
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([&search](const ob::State* s) { return search.stateValid(search.configuration(s)); });
    si->setMotionValidator(std::make_shared<SteeredMotionValidator>(si.get(), search));
    si->setup();

    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    search.store(departure.end, start.get());
    problem->addStartState(start);
    auto goalStates = std::make_shared<ob::GoalStates>(si);
    for (const WayOut& approach : approaches) {
        ob::ScopedState<> state(space);
        search.store(approach.end, state.get());
        goalStates->addState(state);
    }
    problem->setGoal(goalStates);

    ob::PlannerPtr planner = allocator->second(si);
    // OMPL 1.5's LazyPRM frees its roadmap's states in clear() but not in its destructor (OMPL
    // issue 833, CVE-2021-41490: every search leaked its roadmap): cleared on every way out, after
    // the planner data below (which points into the roadmap) is gone.
    struct ClearedOnExit {
        ob::Planner& planner;
        ~ClearedOnExit() { planner.clear(); }
    } clearedOnExit{*planner};
    if (planner->params().hasParam("range")) planner->params().setParam("range", fmt::format("{}", kRange));
    planner->setProblemDefinition(problem);
    planner->setup();
    // The lazy roadmaps check nothing as they grow (only the edges of a path they would take), so
    // step checks alone do not bound their work: their milestones are counted too.
    const auto lazy = std::dynamic_pointer_cast<og::LazyPRM>(planner);
    const std::size_t milestones = std::max<std::size_t>(static_cast<std::size_t>(budget / kChecksPerMilestone), 1);
    const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition(
        [&search, budget, &lazy, milestones] { return search.checks >= budget || (lazy && lazy->milestoneCount() >= milestones); }));

    ob::PlannerData data(si);
    planner->getPlannerData(data);
    outcome.states = data.numVertices();
    // How near it came: of the states reached from the start (a bidirectional planner also grows
    // from the goal), the tool's closest to its goal.
    outcome.nearest = (search.toolAt(now) - goalTool).norm();
    {
        std::vector<std::vector<unsigned>> next(data.numVertices());
        for (unsigned v = 0; v < data.numVertices(); ++v) {
            std::vector<unsigned> out;
            data.getEdges(v, out);
            for (unsigned w : out) {
                next[v].push_back(w);
                next[w].push_back(v);
            }
        }
        std::vector<bool> seen(data.numVertices(), false);
        std::vector<unsigned> queue;
        for (unsigned i = 0; i < data.numStartVertices(); ++i) {
            const unsigned v = data.getStartIndex(i);
            if (v < seen.size() && !seen[v]) seen[v] = true, queue.push_back(v);
        }
        for (std::size_t k = 0; k < queue.size(); ++k) {
            const ob::State* s = data.getVertex(queue[k]).getState();
            if (s) outcome.nearest = std::min(outcome.nearest, (search.toolAt(search.configuration(s)) - goalTool).norm());
            for (unsigned w : next[queue[k]])
                if (!seen[w]) seen[w] = true, queue.push_back(w);
        }
    }

    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
        auto* path = problem->getSolutionPath()->as<og::PathGeometric>();
        // Shortened within a quarter more of the budget: shortcuts between its states and the
        // states it can do without, not OMPL's whole simplify(), whose B-spline smoothing fills a
        // way with states a vehicle reaches by turning on the spot again and again (and cost five
        // times the search's own checks on the demonstration site's tow-motor).
        const std::uint64_t simplifyBudget = search.checks + budget / 4;
        search.limit = simplifyBudget;
        og::PathSimplifier simplifier(si);
        const auto spent = [&search, simplifyBudget] { return search.checks >= simplifyBudget; };
        simplifier.reduceVertices(*path);
        for (int round = 0; round < 5 && !spent() && simplifier.shortcutPath(*path); ++round) {}
        if (!spent()) simplifier.reduceVertices(*path);
        if (!spent()) simplifier.collapseCloseVertices(*path);
        // A shortcut may end a rounding away from the goal it reached (a state made on the last
        // segment, snapped to its end): the way ends at that goal exactly, so that the way into
        // it follows on.
        {
            ob::State* end = path->getState(static_cast<unsigned>(path->getStateCount() - 1));
            std::size_t nearest = 0;
            for (std::size_t g = 1; g < approaches.size(); ++g)
                if (space->distance(end, goalStates->getState(static_cast<unsigned>(g))) <
                    space->distance(end, goalStates->getState(static_cast<unsigned>(nearest))))
                    nearest = g;
            if (space->distance(end, goalStates->getState(static_cast<unsigned>(nearest))) < kSnapToGoal)
                si->copyState(end, goalStates->getState(static_cast<unsigned>(nearest)));
        }
        outcome.waypoints = path->getStateCount();
        // The way as the robot's own steps, from where it is: out of where it was, the search's
        // way, and into the goal it reached.
        outcome.steps = departure.steps;
        std::vector<double> cur = departure.end;
        bool whole = true;
        for (std::size_t i = 1; i < path->getStateCount() && whole; ++i) {
            std::vector<engine::MotionStep> steps;
            std::vector<double> reached;
            whole = search.steering.steer(cur, search.configuration(path->getState(static_cast<unsigned>(i))), steps, reached);
            outcome.steps.insert(outcome.steps.end(), steps.begin(), steps.end());
            cur = reached;
        }
        const ob::State* last = path->getState(static_cast<unsigned>(path->getStateCount() - 1));
        for (std::size_t g = 0; g < approaches.size(); ++g)
            if (space->distance(last, goalStates->getState(static_cast<unsigned>(g))) < engine::tolerance::kAtTarget) {
                const std::vector<engine::MotionStep> in = reversed(approaches[g].steps);
                outcome.steps.insert(outcome.steps.end(), in.begin(), in.end());
                break;
            }
        outcome.solved = whole;
        if (!whole) outcome.why = "its way could not be followed by the robot's steps";
    } else {
        outcome.why = status == ob::PlannerStatus::INVALID_START ? "it cannot start where the script stopped"
            : status == ob::PlannerStatus::INVALID_GOAL          ? "the goal is not free"
                                                                 : "no way within the budget";
    }
    outcome.checks = search.checks;
    outcome.refusals = search.refusals;
    for (const auto& [name, count] : search.blockers)
        if (count > outcome.blockerRefusals) {
            outcome.blocker = name;
            outcome.blockerRefusals = count;
        }
    return outcome;
}

}  // namespace rubicon::behaviours
