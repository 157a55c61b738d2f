// Simulating a task plan: a discrete-event scheduler over the agents' actions in simulated time.
#include "rubicon/scenes/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>

#include "lifts.hpp"
#include "plan_world.hpp"
#include "rubicon/scenes/trace.hpp"

namespace rubicon::scenes {

namespace {

using behaviours::CommittedStep;
using behaviours::PickAndPlaceExecution;

enum class Status : std::uint8_t { pending, running, done, rejected };

// Bodies of the replay: each robot's parts, each component, each site object.
struct ReplayBodies {
    std::vector<std::vector<std::uint32_t>> robotParts;  // [robot][part]
    std::vector<std::uint32_t> components;               // [component]
};

ReplayBodies describeBodies(const TaskPlan& plan, ReplayHeader& header) {
    ReplayBodies bodies;
    header.plan = plan.name;
    for (const RobotAgent& robot : plan.robots) {
        std::vector<std::uint32_t> parts;
        for (const engine::PartSpec& part : robot.model->parts()) {
            ReplayBody b;
            b.name = fmt::format("{} {}", robot.id, part.name);
            b.owner = robot.id;
            b.colour = part.colour;
            if (part.rope) {
                b.kind = ReplayBody::Kind::rope;
                b.ropeRadius = part.rope->radius;
            } else {
                b.kind = ReplayBody::Kind::robot_part;
                b.pieces = part.pieces;
            }
            parts.push_back(static_cast<std::uint32_t>(header.bodies.size()));
            header.bodies.push_back(std::move(b));
        }
        bodies.robotParts.push_back(std::move(parts));
    }
    for (const ComponentSpec& c : plan.components) {
        ReplayBody b;
        b.name = c.id;
        b.kind = ReplayBody::Kind::component;
        b.owner = c.id;
        b.componentKind = c.kind;
        b.pieces = c.pieces;
        b.colour = c.colour;
        bodies.components.push_back(static_cast<std::uint32_t>(header.bodies.size()));
        header.bodies.push_back(std::move(b));
    }
    for (const engine::ObstacleSpec& o : plan.site) {
        ReplayBody b;
        b.name = o.name;
        b.kind = ReplayBody::Kind::site;
        b.owner = o.name;
        b.componentKind = o.kind == engine::ObstacleKind::ground ? "ground" : "site";
        for (const engine::ShapePiece& piece : o.pieces) b.pieces.push_back({piece.shape, o.pose * piece.offset});
        header.bodies.push_back(std::move(b));
    }
    return bodies;
}

BodyPose poseOf(std::uint32_t body, const engine::Pose& pose) { return BodyPose{body, pose.translation(), Eigen::Quaterniond(pose.linear())}; }

class Simulation {
public:
    Simulation(const TaskPlan& plan, const SimulationOptions& options)
        : plan_(plan), options_(options), w_(plan), status_(plan.tasks.size(), Status::pending), robotBusy_(plan.robots.size(), false),
          crewBusy_(plan.crews.size(), false), componentObstacle_(plan.components.size()), zoneObstacle_(plan.zones.size()),
          lastTool_(plan.robots.size()), underWay_(plan.robots.size()) {
        result_.plan = plan.name;
        result_.currency = plan.currency;
        result_.calendar = plan.calendar;
        result_.tasks.resize(plan.tasks.size());
        for (std::size_t t = 0; t < plan.tasks.size(); ++t) result_.tasks[t] = detail::blankOutcome(plan, t);
        for (std::size_t r = 0; r < plan.robots.size(); ++r) lastTool_[r] = toolPosition(r);
        // The robot's last task (in the order it does them) sends it home.
        startOrder_ = startOrder(plan);
        startPosition_.resize(plan.tasks.size());
        for (std::size_t k = 0; k < startOrder_.size(); ++k) startPosition_[startOrder_[k]] = k;
        lastTaskOf_.assign(plan.robots.size(), std::numeric_limits<std::size_t>::max());
        for (std::size_t t : startOrder_)
            if (plan.tasks[t].kind == TaskSpec::Kind::robot) lastTaskOf_[plan.tasks[t].robot] = t;
        if (options.recordReplay) {
            bodies_ = describeBodies(plan, result_.replayHeader);
            if (options.replaySink) options.replaySink->header(result_.replayHeader);
            ReplayFrame first;
            for (std::size_t r = 0; r < plan.robots.size(); ++r) addRobotPoses(r, first, ~std::uint64_t{0});
            std::uint32_t body = static_cast<std::uint32_t>(result_.replayHeader.bodies.size() - plan.site.size());
            for (std::size_t s = 0; s < plan.site.size(); ++s) first.poses.push_back(poseOf(body++, engine::Pose::Identity()));
            emit(std::move(first));
        }
    }

    SimulationResult run() {
        double now = 0.0;
        for (;;) {
            // Only an ending or a rejection can let another task start.
            while (schedulingChanged_) {
                schedulingChanged_ = false;
                lagEnds_ = std::numeric_limits<double>::infinity();
                startReadyTasks(now);
            }
            // The earliest next event: a robot's next action or a crew's work ending.
            double next = std::numeric_limits<double>::infinity();
            std::size_t which = 0;
            bool robotEvent = false;
            for (std::size_t i = 0; i < running_.size(); ++i)
                if (running_[i].execution->time() < next) {
                    next = running_[i].execution->time();
                    which = i;
                    robotEvent = true;
                }
            bool completion = false;
            for (std::size_t i = 0; i < crewWork_.size(); ++i)
                if (crewWork_[i].end < next || (crewWork_[i].end == next && !robotEvent)) {
                    next = crewWork_[i].end;
                    which = i;
                    robotEvent = false;
                }
            // A robot task whose last action (a crew step) ends later frees its agents then.
            for (std::size_t i = 0; i < completions_.size(); ++i)
                if (completions_[i].execution->time() < next) {
                    next = completions_[i].execution->time();
                    which = i;
                    robotEvent = false;
                    completion = true;
                }
            // Tasks ready outside working time start when it begins (docs/task-plans.md, "calendar").
            const bool shiftStarts = wakeAt_ < next;
            if (shiftStarts) next = wakeAt_;
            // The end of a lag lets a task start (nothing else happens then), unless working time begins
            // first.
            if (lagEnds_ < next && lagEnds_ > now) {
                now = lagEnds_;
                lagEnds_ = std::numeric_limits<double>::infinity();
                schedulingChanged_ = true;
                continue;
            }
            if (!std::isfinite(next)) break;
            if (options_.checkpoint && (++actions_ & 255u) == 0) options_.checkpoint();
            now = std::max(now, next);
            flushFrames(now);
            if (shiftStarts) {
                wakeAt_ = std::numeric_limits<double>::infinity();
                schedulingChanged_ = true;
            } else if (robotEvent) advanceRobot(which);
            else if (completion) complete(which);
            else endCrewWork(which);
        }
        // Whatever is still pending could never start.
        for (std::size_t t = 0; t < plan_.tasks.size(); ++t)
            if (status_[t] == Status::pending)
                reject(t, now, Rejection::never_started,
                       "its agents or predecessors never became free: the plan's order and predecessors wait on each other");
        finishResult();
        return std::move(result_);
    }

private:
    // Watches a task's refused steps for keep-out zones (the report says which it met).
    struct KeepOutLog : behaviours::Observer {
        const TaskPlan* plan = nullptr;
        std::vector<KeepOutEncounter> met;
        // By the zone's id, found from the name its volume has in the world.
        KeepOutEncounter& of(const std::string& obstacle) {
            std::string zone = obstacle;
            for (const KeepOutZone& z : plan->zones)
                if (z.volume.name == obstacle) zone = z.id;
            for (KeepOutEncounter& e : met)
                if (e.zone == zone) return e;
            met.push_back({zone, 0.0, 0});
            return met.back();
        }
        void refused(const behaviours::Proposal&, const engine::StepVerdict& verdict) override {
            if (verdict.hitKind == engine::HitKind::keep_out) ++of(verdict.obstacle).refusedSteps;
        }
    };
    struct Running {
        std::size_t task;
        std::unique_ptr<KeepOutLog> keepOut;                   // outlives the execution that reports to it
        std::unique_ptr<behaviours::ExecutionObserver> trace;  // likewise
        std::unique_ptr<PickAndPlaceExecution> execution;
        std::optional<std::size_t> givingWayTo;  // the robot (plan index) it backs off for
    };
    // A robot's last committed motion, and until when it is under way. Its region is computed
    // (once) only while it is under way, when the robot stands where the step ends: as the step
    // taken back from there, which passes the same places.
    struct StepUnderWay {
        double until = -std::numeric_limits<double>::infinity();
        CommittedStep::Kind kind = CommittedStep::Kind::robot_step;
        engine::MotionStep back;
        engine::Pose turnBack = engine::Pose::Identity();
        std::optional<engine::SweptVolume> region;
        StepUnderWay() = default;
        explicit StepUnderWay(const CommittedStep& step)
            : until(step.start + step.duration), kind(step.kind), back(step.step), turnBack(step.turnFrom) {
            back.direction = -back.direction;
        }
        engine::SweptVolume regionFromEnd(const engine::CollisionWorld& world, engine::RobotId robot) const {
            return kind == CommittedStep::Kind::load_turn ? world.loadTurnVolume(robot, turnBack) : world.sweptVolume(robot, back);
        }
    };
    struct CrewWork {
        std::size_t task;
        double start, end;
    };

    Eigen::Vector3d toolPosition(std::size_t robot) const {
        return w_.world.framePoses(w_.robots[robot])[engine::RobotModel::toolFrame].translation();
    }

    // A task may start when its predecessors have ended, its agents are free, and no task before
    // it in the start order waits for the same agent: each agent does its tasks in that order,
    // every task after its predecessors, the plan's order breaking ties (startOrder). A waiting
    // task therefore only ever holds an agent back from tasks after it, and the first pending task
    // waits only on running ones: no file order can leave a task never started.
    void startReadyTasks(double now) {
        std::vector<bool> robotClaimed(plan_.robots.size(), false), crewClaimed(plan_.crews.size(), false);
        const bool workingNow = !plan_.calendar || plan_.calendar->working(now);
        for (std::size_t t : startOrder_) {
            if (status_[t] != Status::pending) continue;
            const TaskSpec& task = plan_.tasks[t];
            bool predecessorRejected = false, predecessorsDone = true;
            for (std::size_t k = 0; k < task.predecessors.size(); ++k) {
                const std::size_t p = task.predecessors[k];
                predecessorRejected = predecessorRejected || status_[p] == Status::rejected;
                predecessorsDone = predecessorsDone && status_[p] == Status::done;
                // A lag: it starts no earlier than the predecessor's end plus the lag, and the
                // loop wakes then to look again (where that is outside working time, the shift's
                // start wakes it once more).
                if (status_[p] == Status::done && task.lagAfter(k) > 0.0) {
                    const double lagEnd = endOfLag(task, k, result_.tasks[p].end);
                    if (lagEnd > now) {
                        predecessorsDone = false;
                        lagEnds_ = std::min(lagEnds_, lagEnd);
                    }
                }
            }
            if (predecessorRejected) {
                std::size_t first = 0;
                for (std::size_t p : task.predecessors)
                    if (status_[p] == Status::rejected) first = p;
                reject(t, now, Rejection::predecessor_rejected, fmt::format("it comes after '{}', which was rejected", plan_.tasks[first].id));
                continue;
            }
            const bool isRobot = task.kind == TaskSpec::Kind::robot;
            const bool robotFree = !isRobot || (!robotBusy_[task.robot] && !robotClaimed[task.robot]);
            const bool crewFree = !task.crew || (!crewBusy_[*task.crew] && !crewClaimed[*task.crew]);
            if (predecessorsDone && robotFree && crewFree && !workingNow) wakeAt_ = std::min(wakeAt_, plan_.calendar->nextWorking(now));
            else if (predecessorsDone && robotFree && crewFree) {
                if (isRobot) startRobotTask(t, now);
                else startCrewTask(t, now);
                continue;
            }
            // Its agents stay reserved for it: later tasks of theirs wait their turn.
            if (isRobot) robotClaimed[task.robot] = true;
            if (task.crew) crewClaimed[*task.crew] = true;
        }
    }

    // When the k-th predecessor's lag, from that predecessor's end, is over: a working lag counts
    // working time only (as crew work does), an elapsed lag every second (docs/schedules.md,
    // "Lags in working time"); without a calendar both are continuous.
    double endOfLag(const TaskSpec& task, std::size_t k, double predecessorEnd) const {
        if (!plan_.calendar || task.lagIsElapsed(k)) return predecessorEnd + task.lagAfter(k);
        return plan_.calendar->afterWorkingTime(predecessorEnd, task.lagAfter(k));
    }

    void setZones(std::size_t task, bool active) {
        for (std::size_t z = 0; z < plan_.zones.size(); ++z) {
            const KeepOutZone& zone = plan_.zones[z];
            if (std::find(zone.duringTasks.begin(), zone.duringTasks.end(), task) == zone.duringTasks.end()) continue;
            if (active && !zoneObstacle_[z]) {
                engine::ObstacleSpec volume = zone.volume;
                // Where its own crew works, a robot's task is not kept out.
                if (plan_.tasks[task].kind == TaskSpec::Kind::robot) volume.exempt = w_.robots[plan_.tasks[task].robot];
                zoneObstacle_[z] = w_.world.addObstacle(std::move(volume));
            } else if (!active && zoneObstacle_[z]) {
                // Another running task may keep it open.
                bool stillActive = false;
                for (std::size_t other : zone.duringTasks) stillActive = stillActive || (other != task && status_[other] == Status::running);
                if (!stillActive) {
                    w_.world.removeObstacle(*zoneObstacle_[z]);
                    zoneObstacle_[z].reset();
                }
            }
        }
    }

    bool zoneWillClose(const engine::ObstacleId& id) const {
        for (std::size_t z = 0; z < plan_.zones.size(); ++z)
            if (zoneObstacle_[z] && *zoneObstacle_[z] == id) return true;
        return false;  // an `always` zone
    }

    void event(double time, ReplayEventKind kind, std::size_t task, std::uint32_t body) {
        if (!options_.recordReplay) return;
        ReplayFrame frame;
        frame.time = time;
        frame.events.push_back({kind, static_cast<std::uint32_t>(task), body});
        emit(std::move(frame));
    }
    std::uint32_t componentBody(std::size_t task) const {
        const TaskSpec& t = plan_.tasks[task];
        return t.kind == TaskSpec::Kind::robot && options_.recordReplay ? bodies_.components[t.component] : kNoBody;
    }

    void startCrewTask(std::size_t t, double now) {
        const TaskSpec& task = plan_.tasks[t];
        status_[t] = Status::running;
        crewBusy_[*task.crew] = true;
        result_.tasks[t].start = now;
        setZones(t, true);
        // A crew's work is counted in working time: it pauses over breaks, nights and holidays.
        crewWork_.push_back({t, now, plan_.calendar ? plan_.calendar->afterWorkingTime(now, task.duration) : now + task.duration});
        if (options_.trace) options_.trace->taskStarted(t, now);
        event(now, ReplayEventKind::task_started, t, kNoBody);
    }

    void endCrewWork(std::size_t index) {
        const CrewWork work = crewWork_[index];
        crewWork_.erase(crewWork_.begin() + static_cast<std::ptrdiff_t>(index));
        const TaskSpec& task = plan_.tasks[work.task];
        status_[work.task] = Status::done;
        crewBusy_[*task.crew] = false;
        setZones(work.task, false);
        TaskOutcome& out = result_.tasks[work.task];
        out.end = work.end;
        const CrewAgent& crew = plan_.crews[*task.crew];
        out.cost = crew.hourlyCost() * task.duration / 3600.0;
        result_.costByAgent[crew.id] += out.cost;
        if (!plan_.calendar) result_.timeline.push_back({task.id, crew.id, "work", work.start, work.end, {}});
        else
            for (const auto& [from, to] : plan_.calendar->workingStretches(work.start, work.end))
                result_.timeline.push_back({task.id, crew.id, "work", from, to, {}});
        event(work.end, ReplayEventKind::task_ended, work.task, kNoBody);
        if (options_.trace) options_.trace->taskEnded(out);
        progress(work.end);
    }

    void startRobotTask(std::size_t t, double now) {
        const TaskSpec& task = plan_.tasks[t];
        const engine::RobotId robot = w_.robots[task.robot];
        result_.tasks[t].start = now;
        if (options_.trace) options_.trace->taskStarted(t, now);
        const detail::PreCheck check = detail::checkBeforeMotion(plan_, task, w_.world, robot);
        if (check.rejection != Rejection::none) {
            reject(t, now, check.rejection, check.reason);
            return;
        }
        const ComponentSpec& component = plan_.components[task.component];
        const detail::TaskPoses poses = detail::posesOf(plan_, task);
        // The component stands at its pick-up: delivered now, or where an earlier task staged it.
        if (!componentObstacle_[task.component]) {
            engine::ObstacleSpec standing = detail::componentObstacle(component, poses.pick);
            const auto blocked = w_.world.obstacleOverlaps(standing, w_.world.settings().restingTolerance);
            if (!blocked.empty()) {
                reject(t, now, Rejection::placement_occupied,
                       fmt::format("'{}' cannot be delivered: its pick-up pose intersects '{}'", component.id, blocked.front().obstacle));
                return;
            }
            componentObstacle_[task.component] = w_.world.addObstacle(std::move(standing));
            if (options_.recordReplay) {
                ReplayFrame frame;
                frame.time = now;
                frame.poses.push_back(poseOf(componentBody(t), poses.pick));
                frame.events.push_back({ReplayEventKind::task_started, static_cast<std::uint32_t>(t), componentBody(t)});
                frame.events.push_back({ReplayEventKind::component_appeared, static_cast<std::uint32_t>(t), componentBody(t)});
                emit(std::move(frame));
            }
        } else {
            event(now, ReplayEventKind::task_started, t, componentBody(t));
        }
        status_[t] = Status::running;
        robotBusy_[task.robot] = true;
        if (task.crew) crewBusy_[*task.crew] = true;
        setZones(t, true);

        behaviours::PickAndPlaceTask job;
        job.component = component.id;
        job.pieces = component.pieces;
        job.mass = component.mass;
        job.riggingMass = detail::riggingMass(plan_, task);
        job.pickPose = poses.pick;
        job.placePose = poses.place;
        job.holdPoint = poses.hold;
        job.connectTime = task.connectTime;
        job.alignTime = task.alignTime;
        job.disconnectTime = task.disconnectTime;
        job.standing = componentObstacle_[task.component];
        job.finalPlacement = task.final;
        const RobotAgent& agent = plan_.robots[task.robot];
        if ((lastTaskOf_[task.robot] == t || agent.homeAfterEachTask) && agent.home) job.returnTool = agent.home;

        behaviours::ExecutionHooks hooks;
        hooks.waitQuantum = options_.waitQuantum;
        hooks.waitLimit = plan_.waitLimit;
        auto keepOut = std::make_unique<KeepOutLog>();
        keepOut->plan = &plan_;
        hooks.transient = [this, log = keepOut.get()](const engine::StepVerdict& v) {
            if (v.hitKind == engine::HitKind::robot) return true;
            if (v.hitKind != engine::HitKind::keep_out || !zoneWillClose(v.hitObstacle)) return false;
            log->of(v.obstacle).waited += options_.waitQuantum;
            return true;
        };
        const std::size_t robotIndex = task.robot;
        hooks.committed = [this, t, robotIndex](const CommittedStep& step) {
            recordStep(t, robotIndex, step);
            underWay_[robotIndex] = StepUnderWay{step};
        };
        if (plan_.robots.size() > 1)
            hooks.crossing = [this, robotIndex](const std::function<engine::SweptVolume()>& region, double time) {
                return stepCrossed(robotIndex, region, time);
            };
        hooks.attached = [this, t](double time) {
            componentObstacle_[plan_.tasks[t].component].reset();  // the execution removed it from the world
            detail::noteCarriedLift(result_.tasks[t], w_.world, w_.robots[plan_.tasks[t].robot]);
            event(time, ReplayEventKind::component_attached, t, componentBody(t));
        };
        hooks.released = [this, t](double time) {
            if (plan_.tasks[t].final) event(time, ReplayEventKind::component_placed, t, componentBody(t));
        };
        behaviours::RunOptions run;
        run.budget = options_.budget;
        run.observer = keepOut.get();
        std::unique_ptr<behaviours::ExecutionObserver> trace = options_.trace ? options_.trace->observeTask(t) : nullptr;
        run.trace = trace.get();
        run.planner = agent.planner;
        run.sectors = agent.sectors;
        // Each task's searches have a seed of their own, from the plan's and the task's place in it.
        run.planSeed = agent.planner.seed * 0x9e3779b97f4a7c15ull + t + 1;
        running_.push_back({t, std::move(keepOut), std::move(trace),
                            std::make_unique<PickAndPlaceExecution>(w_.world, robot, *agent.behaviour, std::move(job), now, run, std::move(hooks)),
                            std::nullopt});
    }

    // A committed motion: the tool's path, and the replay frame of what moved.
    void recordStep(std::size_t task, std::size_t robot, const CommittedStep& step) {
        TaskOutcome& out = result_.tasks[task];
        ++out.steps;
        detail::noteCarriedLift(out, w_.world, w_.robots[robot]);
        const Eigen::Vector3d tool = toolPosition(robot);
        out.distance += (tool - lastTool_[robot]).norm();
        lastTool_[robot] = tool;
        if (!options_.recordReplay) return;
        ReplayFrame frame;
        frame.time = step.start + step.duration;
        if (step.kind == CommittedStep::Kind::robot_step) {
            const engine::RobotModel& model = *plan_.robots[robot].model;
            addRobotPoses(robot, frame, model.stepEffect(step.step.parameter).movedFrames);
        }
        if (auto load = w_.world.loadPose(w_.robots[robot])) frame.poses.push_back(poseOf(componentBody(task), *load));
        emit(std::move(frame));
    }

    void addRobotPoses(std::size_t robot, ReplayFrame& frame, std::uint64_t movedFrames) const {
        const engine::RobotModel& model = *plan_.robots[robot].model;
        const std::span<const engine::Pose> frames = w_.world.framePoses(w_.robots[robot]);
        for (std::size_t p = 0; p < model.parts().size(); ++p) {
            const engine::PartSpec& part = model.parts()[p];
            const std::uint32_t body = bodies_.robotParts[robot][p];
            if (part.rope) {
                if (!((movedFrames >> part.rope->fromFrame) & 1u) && !((movedFrames >> part.rope->toFrame) & 1u)) continue;
                frame.ropes.push_back(RopePose{body, frames[part.rope->fromFrame].translation(), frames[part.rope->toFrame].translation()});
                continue;
            }
            if (!((movedFrames >> part.frame) & 1u)) continue;
            frame.poses.push_back(poseOf(body, engine::partPose(part, frames)));
        }
    }

    // The step of another robot under way at `time` whose region meets the one a robot's step
    // would pass through. Each region is computed only when a robot moving at the same time asks.
    std::optional<behaviours::StepInProgress> stepCrossed(std::size_t robot, const std::function<engine::SweptVolume()>& region, double time) {
        std::optional<engine::SweptVolume> mine;
        for (std::size_t r = 0; r < underWay_.size(); ++r) {
            StepUnderWay& other = underWay_[r];
            if (r == robot || other.until <= time) continue;
            if (!other.region) other.region = other.regionFromEnd(w_.world, w_.robots[r]);
            if (!mine) mine = region();
            if (mine->meets(*other.region)) return behaviours::StepInProgress{w_.robots[r], other.until};
        }
        return std::nullopt;
    }

    // The plan index of a robot of the world.
    std::optional<std::size_t> robotIndex(const engine::RobotId& id) const {
        for (std::size_t r = 0; r < w_.robots.size(); ++r)
            if (w_.robots[r] == id) return r;
        return std::nullopt;
    }
    // Which running task moves a robot (running_ index).
    std::optional<std::size_t> runningOf(std::size_t robot) const {
        for (std::size_t i = 0; i < running_.size(); ++i)
            if (plan_.tasks[running_[i].task].robot == robot) return i;
        return std::nullopt;
    }
    // Lower is more right of way: the plan's priority list, then the earlier task in the start order.
    std::pair<std::size_t, std::size_t> rightOfWay(std::size_t runningIndex) const {
        const std::size_t t = running_[runningIndex].task;
        return {plan_.robotPriority[plan_.tasks[t].robot], startPosition_[t]};
    }

    // The wait-for graph, as tower-crane anti-collision systems keep it: each running robot waits
    // for at most one other (the one its held step would hit). Where they wait on each other in a
    // cycle, the one with the least right of way gives way at once: it backs off along its own
    // steps for the one waiting for it, and goes on once that one could move. One whose steps
    // cannot be taken back leaves it to the next lowest. A robot giving way stops once the one it
    // gives way to waits for it no longer (held by it, or waiting for its step under way).
    void resolveWaits() {
        for (Running& r : running_) {
            if (!r.givingWayTo || !r.execution->yielding()) {
                r.givingWayTo.reset();
                continue;
            }
            const auto other = runningOf(*r.givingWayTo);
            const std::size_t self = plan_.tasks[r.task].robot;
            const auto held = other ? running_[*other].execution->waitsFor() : std::nullopt;
            const auto heldByRobot = held ? robotIndex(*held) : std::nullopt;
            if (!other || heldByRobot != self) {
                r.execution->endYield(fmt::format("'{}' could go on", plan_.robots[*r.givingWayTo].id));
                r.givingWayTo.reset();
            }
        }
        for (std::size_t start = 0; start < running_.size(); ++start) {
            std::vector<std::size_t> chain{start};  // running_ indices, each waiting for the next
            bool cycle = false;
            while (chain.size() <= running_.size()) {
                const auto held = running_[chain.back()].execution->heldBy();
                const auto robot = held ? robotIndex(*held) : std::nullopt;
                const auto next = robot ? runningOf(*robot) : std::nullopt;
                if (!next || running_[*next].execution->yielding()) break;
                if (*next == start) {
                    cycle = true;
                    break;
                }
                if (std::find(chain.begin(), chain.end(), *next) != chain.end()) break;  // a cycle not through start
                chain.push_back(*next);
            }
            if (!cycle) continue;
            std::vector<std::size_t> byRight(chain.size());
            for (std::size_t k = 0; k < chain.size(); ++k) byRight[k] = k;
            std::sort(byRight.begin(), byRight.end(), [&](std::size_t a, std::size_t b) { return rightOfWay(chain[a]) > rightOfWay(chain[b]); });
            for (std::size_t k : byRight) {
                // It gives way to the one waiting for it: the one before it in the chain.
                const std::size_t waiter = chain[(k + chain.size() - 1) % chain.size()];
                const std::size_t waiterRobot = plan_.tasks[running_[waiter].task].robot;
                Running& yielder = running_[chain[k]];
                if (yielder.execution->yieldTo(plan_.robots[waiterRobot].id)) {
                    yielder.givingWayTo = waiterRobot;
                    break;
                }
            }
        }
    }

    void advanceRobot(std::size_t index) {
        PickAndPlaceExecution& execution = *running_[index].execution;
        execution.advance();
        resolveWaits();
        if (!execution.finished()) return;
        completions_.push_back(std::move(running_[index]));
        running_.erase(running_.begin() + static_cast<std::ptrdiff_t>(index));
    }

    void complete(std::size_t index) {
        Running done = std::move(completions_[index]);
        completions_.erase(completions_.begin() + static_cast<std::ptrdiff_t>(index));
        result_.tasks[done.task].keepOut = std::move(done.keepOut->met);
        finishRobotTask(done.task, *done.execution);
    }

    void finishRobotTask(std::size_t t, PickAndPlaceExecution& execution) {
        const TaskSpec& task = plan_.tasks[t];
        behaviours::TaskRun& run = execution.result();
        TaskOutcome& out = result_.tasks[t];
        out.end = run.time;
        out.waited = run.waited;
        out.phases = run.phases;
        out.positionError = run.positionError;
        out.angleError = run.angleError;
        robotBusy_[task.robot] = false;
        if (task.crew) crewBusy_[*task.crew] = false;
        status_[t] = Status::running;  // until decided below; zones look at running tasks
        setZones(t, false);
        // Costs: the robot and its crew are engaged for the whole task, waiting included.
        const double hours = (out.end - out.start) / 3600.0;
        // Overtime: a lift in hand is finished, never left on the hook at a shift's end.
        if (plan_.calendar) out.overtime = (out.end - out.start) - plan_.calendar->workingTimeBetween(out.start, out.end);
        const RobotAgent& robot = plan_.robots[task.robot];
        out.cost = robot.hourlyCost * hours;
        result_.costByAgent[robot.id] += robot.hourlyCost * hours;
        if (task.crew) {
            const CrewAgent& crew = plan_.crews[*task.crew];
            out.cost += crew.hourlyCost() * hours;
            result_.costByAgent[crew.id] += crew.hourlyCost() * hours;
        }
        addTimeline(t, run);
        if (options_.keepTrajectories) out.trajectory = run.trajectory;
        if (run.success) {
            status_[t] = Status::done;
            if (run.placed) componentObstacle_[task.component] = run.placed;  // staged or placed: an obstacle now
            event(out.end, ReplayEventKind::task_ended, t, componentBody(t));
            if (options_.trace) options_.trace->taskEnded(out);
            progress(out.end);
            return;
        }
        // Rejected after it started: the component goes away again (it was never part of the
        // building), and the robot stays where it stopped. That holds even where it was set down
        // before the robot failed (on its way home): the replay hides it (component_released), so
        // the world drops it too, and no later task is refused against a panel nobody can see.
        const engine::RobotId id = w_.robots[task.robot];
        if (w_.world.load(id)) w_.world.detachLoad(id);
        if (run.placed && w_.world.contains(*run.placed)) w_.world.removeObstacle(*run.placed);
        if (execution.task().standing && w_.world.contains(*execution.task().standing)) {
            w_.world.removeObstacle(*execution.task().standing);
            componentObstacle_[task.component].reset();
        }
        const Rejection why = run.failure == behaviours::TaskFailure::over_capacity ? Rejection::over_capacity
            : run.failure == behaviours::TaskFailure::out_of_reach                  ? Rejection::out_of_reach
                                                                                    : Rejection::no_collision_free_motion;
        reject(t, out.end, why, run.reason, true);
    }

    void addTimeline(std::size_t t, const behaviours::TaskRun& run) {
        const TaskSpec& task = plan_.tasks[t];
        const std::string robot = plan_.robots[task.robot].id;
        const std::string crew = task.crew ? plan_.crews[*task.crew].id : std::string();
        for (const behaviours::PhaseRun& phase : run.phases) {
            result_.timeline.push_back({task.id, robot, std::string(behaviours::name(phase.phase)), phase.start, phase.end, {}});
            for (const behaviours::Wait& wait : phase.run.waits)
                result_.timeline.push_back({task.id, robot, "waiting", wait.start, wait.end,
                                            fmt::format("for {}: {}{}", wait.forWhom, wait.why, wait.gaveUp ? " (gave up at the wait limit)" : "")});
            for (const behaviours::Yield& y : phase.run.yields)
                result_.timeline.push_back({task.id, robot, "giving_way", y.start, y.end,
                                            fmt::format("to {}: {} step{} back; {}", y.toWhom, y.stepsBack, y.stepsBack == 1 ? "" : "s", y.why)});
            if (crew.empty()) continue;
            if (phase.phase == behaviours::Phase::to_pickup && task.connectTime > 0.0)
                result_.timeline.push_back({task.id, crew, "connect", phase.end, phase.end + task.connectTime, {}});
            if (phase.phase == behaviours::Phase::transport && task.alignTime > 0.0)
                result_.timeline.push_back({task.id, crew, "align", phase.end, phase.end + task.alignTime, {}});
            if (phase.phase == behaviours::Phase::placing && task.disconnectTime > 0.0)
                result_.timeline.push_back({task.id, crew, "disconnect", phase.end, phase.end + task.disconnectTime, {}});
        }
    }

    // `started`: the task had begun (its component may have appeared and now goes away).
    void reject(std::size_t t, double time, Rejection why, std::string reason, bool started = false) {
        status_[t] = Status::rejected;
        TaskOutcome& out = result_.tasks[t];
        out.feasible = false;
        out.rejection = why;
        out.reason = std::move(reason);
        if (std::isnan(out.start)) out.start = time;
        if (std::isnan(out.end)) out.end = time;
        ++result_.rejected;
        if (options_.recordReplay) {
            ReplayFrame frame;
            frame.time = time;
            frame.events.push_back({ReplayEventKind::task_rejected, static_cast<std::uint32_t>(t), componentBody(t)});
            if (started && plan_.tasks[t].kind == TaskSpec::Kind::robot && !componentObstacle_[plan_.tasks[t].component])
                frame.events.push_back({ReplayEventKind::component_released, static_cast<std::uint32_t>(t), componentBody(t)});
            emit(std::move(frame));
        }
        if (options_.trace) options_.trace->taskEnded(out);
        progress(time);
    }

    // Frames are made a little out of order (a step's frame is timed at its end, an event at its
    // start) but never earlier than the event being processed: so every frame up to `now` can go
    // out, in time order and otherwise in the order made.
    void emit(ReplayFrame&& frame) { unsent_.push_back(std::move(frame)); }
    void flushFrames(double now) {
        if (unsent_.empty()) return;
        std::stable_sort(unsent_.begin(), unsent_.end(), [](const ReplayFrame& a, const ReplayFrame& b) { return a.time < b.time; });
        std::size_t ready = 0;
        while (ready < unsent_.size() && unsent_[ready].time <= now) ++ready;
        for (std::size_t i = 0; i < ready; ++i) {
            if (options_.replaySink) options_.replaySink->frame(unsent_[i]);
            else result_.replay.push_back(std::move(unsent_[i]));
        }
        unsent_.erase(unsent_.begin(), unsent_.begin() + static_cast<std::ptrdiff_t>(ready));
    }

    void progress(double time) {
        schedulingChanged_ = true;
        ++finished_;
        if (options_.progress) options_.progress(finished_, plan_.tasks.size(), time);
    }

    void finishResult() {
        double first = std::numeric_limits<double>::infinity(), last = 0.0;
        for (const TaskOutcome& t : result_.tasks) {
            if (!std::isnan(t.start)) first = std::min(first, t.start);
            if (!std::isnan(t.end)) last = std::max(last, t.end);
        }
        result_.makespan = std::isfinite(first) ? last - first : 0.0;
        for (const auto& [agent, cost] : result_.costByAgent) result_.totalCost += cost;
        std::stable_sort(result_.timeline.begin(), result_.timeline.end(),
                         [](const TimelineRow& a, const TimelineRow& b) { return a.start < b.start; });
        flushFrames(std::numeric_limits<double>::infinity());
        result_.collision = w_.world.statistics();
    }

    const TaskPlan& plan_;
    const SimulationOptions& options_;
    detail::PlanWorld w_;
    SimulationResult result_;
    ReplayBodies bodies_;
    std::vector<Status> status_;
    std::vector<bool> robotBusy_, crewBusy_;
    std::vector<std::optional<engine::ObstacleId>> componentObstacle_, zoneObstacle_;
    std::vector<Eigen::Vector3d> lastTool_;
    std::vector<std::size_t> lastTaskOf_;
    std::vector<std::size_t> startOrder_;
    std::vector<std::size_t> startPosition_;  // each task's place in startOrder_
    std::vector<Running> running_;
    std::vector<StepUnderWay> underWay_;  // per robot
    std::vector<Running> completions_;    // finished executions whose end time has not come yet
    std::vector<CrewWork> crewWork_;
    std::vector<ReplayFrame> unsent_;  // replay frames not yet in time order for certain
    std::size_t finished_ = 0;
    std::uint64_t actions_ = 0;
    bool schedulingChanged_ = true;                             // a task ended or was rejected since tasks were last started
    double lagEnds_ = std::numeric_limits<double>::infinity();  // the earliest end of a lag a pending task waits for
    double wakeAt_ = std::numeric_limits<double>::infinity();   // when working time begins for a task that is ready
};

}  // namespace

SimulationResult simulate(const TaskPlan& plan, const SimulationOptions& options) { return Simulation(plan, options).run(); }

}  // namespace rubicon::scenes
