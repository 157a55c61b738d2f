// The interpreter's own cost per proposed step, beside the cost of validating that step.
// Scene: the paper's crane script carrying a panel over a wall (the transport phase: slews,
// raises while blocked, trolley, lowering). `full_run` runs it with validation; `interpreter`
// replays the same proposals and outcomes without the collision world.
// Run: build/tests/benchmarks/behaviour_bench  (figures in docs/performance.md)
#include <benchmark/benchmark.h>

#include <cmath>

#include "rubicon/behaviours/program.hpp"
#include "rubicon/behaviours/runner.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/robots/robot_file.hpp"

using namespace rubicon;

namespace {

engine::Pose at(double x, double y, double z, double yawDegrees = 0) {
    engine::Pose p = engine::Pose::Identity();
    p.translation() = Eigen::Vector3d(x, y, z);
    p.linear() = Eigen::AngleAxisd(yawDegrees * units::degree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return p;
}

engine::ObstacleSpec box(std::string name, Eigen::Vector3d size, const engine::Pose& pose) {
    engine::ObstacleSpec o;
    if (name == "ground") o.kind = engine::ObstacleKind::ground;
    o.name = std::move(name);
    o.pieces.push_back({engine::BoxShape{0.5 * size}, engine::Pose::Identity()});
    o.pose = pose;
    return o;
}

struct Scene {
    std::shared_ptr<const engine::RobotModel> robot;
    behaviours::Program program;
    engine::CollisionWorld world;
    engine::RobotId id;
    std::vector<double> start;
    engine::GoalSolution goal;

    Scene(const char* robotFile, const char* script)
        : robot(robots::loadRobotFile(std::string(RUBICON_SOURCE_ROOT) + robotFile)),
          program(behaviours::loadProgram(std::string(RUBICON_SOURCE_ROOT) + script, robot)) {}
    behaviours::BehaviourRun run(std::vector<behaviours::CommittedStep>& trajectory, behaviours::Observer* observer = nullptr) {
        world.setConfiguration(id, start);
        behaviours::RunOptions options;
        options.observer = observer;
        return behaviours::runBehaviour(world, id, program, goal.values, {behaviours::Phase::transport, true}, {}, 0.0, trajectory, options);
    }
};

// The paper's crane script carrying a panel over a wall: slews, raises while blocked, trolley, lowering.
void setUpCrane(Scene& s) {
    s.world.addObstacle(box("ground", {200, 200, 1}, at(0, 0, -0.5)));
    s.world.addObstacle(box("slab", {7, 7, 1}, at(18, 8, 0.5)));
    s.world.addObstacle(box("wall", {20, 0.3, 6}, at(20 * std::cos(85 * units::degree), 20 * std::sin(85 * units::degree), 3, 85)));
    s.start = s.robot->initialValues();
    s.start[*s.robot->findParameter("theta")] = 146.3 * units::degree;
    s.start[*s.robot->findParameter("x")] = std::hypot(15.0, 10.0);
    s.start[*s.robot->findParameter("z")] = 3.2;
    s.id = s.world.addRobot("crane", s.robot, engine::Pose::Identity(), s.start);
    s.world.attachLoad(
        s.id, engine::CarriedLoad{"W1", {{engine::BoxShape{Eigen::Vector3d(2.5, 0.09, 1.35)}, engine::Pose::Identity()}}, at(0, 0, -1.35), 5832});
    s.goal = engine::solveGoal(*s.robot, engine::Pose::Identity(), s.start, at(18, 8, 1.0 + 2.7));
}

// The tow-motor carrying a pallet 20 m past a stack: turns, drives, turns aside while blocked.
void setUpTowMotor(Scene& s) {
    s.world.addObstacle(box("ground", {200, 200, 1}, at(0, 0, -0.5)));
    s.world.addObstacle(box("stack", {2, 3, 2}, at(10, 0.5, 1)));
    s.start = s.robot->initialValues();
    s.start[*s.robot->findParameter("x")] = -1.85;
    s.start[*s.robot->findParameter("z")] = 0.3;
    s.id = s.world.addRobot("tow", s.robot, engine::Pose::Identity(), s.start);
    s.world.attachLoad(
        s.id, engine::CarriedLoad{"P1", {{engine::BoxShape{Eigen::Vector3d(0.6, 0.5, 0.072)}, engine::Pose::Identity()}}, at(0, 0, -0.028), 1000});
    s.goal = engine::solveGoal(*s.robot, engine::Pose::Identity(), s.start, at(20, 0, 0.3));
}

// What the interpreter was told after each proposal, and where the robot was then.
struct Recording : behaviours::Observer {
    struct Outcome {
        bool committed;
        std::vector<double> after;    // committed: the configuration it led to
        engine::StepVerdict verdict;  // refused: why
    };
    const engine::CollisionWorld* world = nullptr;
    engine::RobotId id;
    std::vector<Outcome> outcomes;
    void committed(const behaviours::Proposal&) override {
        outcomes.push_back({true, std::vector<double>(world->configuration(id).begin(), world->configuration(id).end()), {}});
    }
    void refused(const behaviours::Proposal&, const engine::StepVerdict& v) override { outcomes.push_back({false, {}, v}); }
};

Scene& scene(bool crane) {
    static Scene c("/robots/tower-crane.robot.yaml", "/behaviours/tower-crane.paper.motion");
    static Scene t("/robots/tow-motor.robot.yaml", "/behaviours/tow-motor.motion");
    static const bool ready = (setUpCrane(c), setUpTowMotor(t), true);
    (void)ready;
    return crane ? c : t;
}

void fullRun(benchmark::State& state, bool crane) {
    Scene& s = scene(crane);
    std::vector<behaviours::CommittedStep> trajectory;
    behaviours::BehaviourRun run;
    for (auto _ : state) {
        trajectory.clear();
        run = s.run(trajectory);
        benchmark::DoNotOptimize(run.committed);
    }
    if (!run.success) state.SkipWithError(run.reason.c_str());
    state.counters["committed"] = double(run.committed);
    const double proposals = double(run.committed + run.refused);
    state.counters["proposals"] = proposals;
    state.counters["refused"] = double(run.refused);
    state.counters["us_per_proposal"] =
        benchmark::Counter(double(state.iterations()) * proposals * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void interpreterOnly(benchmark::State& state, bool crane) {
    Scene& s = scene(crane);
    Recording recording;
    recording.world = &s.world;
    recording.id = s.id;
    std::vector<behaviours::CommittedStep> trajectory;
    s.run(trajectory, &recording);
    std::vector<engine::StepVerdict> verdicts;
    std::size_t proposals = 0;
    for (auto _ : state) {
        state.PauseTiming();
        verdicts.clear();
        for (const auto& o : recording.outcomes)
            if (!o.committed) verdicts.push_back(o.verdict);
        state.ResumeTiming();
        behaviours::Interpreter interpreter(s.program, s.goal.values, {behaviours::Phase::transport, true});
        const std::vector<double>* configuration = &s.start;
        std::size_t refused = 0;
        proposals = 0;
        for (const auto& o : recording.outcomes) {
            auto next = interpreter.next(*configuration);
            benchmark::DoNotOptimize(next);
            ++proposals;
            if (o.committed) {
                configuration = &o.after;
                interpreter.committed();
            } else {
                interpreter.refused(std::move(verdicts[refused++]));
            }
        }
        benchmark::DoNotOptimize(interpreter.next(*configuration));
    }
    state.counters["proposals"] = double(proposals);
    state.counters["us_per_proposal"] =
        benchmark::Counter(double(state.iterations()) * double(proposals) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(fullRun, paper_crane_transport, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(interpreterOnly, paper_crane_transport, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(fullRun, tow_motor_transport, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(interpreterOnly, tow_motor_transport, false)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
