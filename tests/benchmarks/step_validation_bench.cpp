// Microseconds per validated crane step carrying a 5 x 2.7 x 0.18 m panel, (a) in free air and
// (b) within 1 m of a 1,500-panel building, beside the cost of bare Bullet convexSweepTest calls
// of the same moving parts between the same poses in a world of the same objects.
// Run: build/tests/benchmarks/step_validation_bench  (figures in docs/performance.md)
#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <chrono>
#include <memory>
#include <vector>

#include "rubicon/engine/collision_world.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "world_impl.hpp"  // engine-internal: the bare sweeps run in the very same Bullet world

using namespace rubicon;

namespace {

using engine::bullet::toBt;

engine::ObstacleSpec panel(std::string name, Eigen::Vector3d size, Eigen::Vector3d centre) {
    engine::ObstacleSpec o;
    o.name = std::move(name);
    o.kind = engine::ObstacleKind::component;
    o.pieces.push_back({engine::BoxShape{0.5 * size}, engine::Pose::Identity()});
    o.pose.translation() = centre;
    o.density = 2400;
    return o;
}

// A 5-story block of 48 x 24 m: walls on a 3 m grid both ways and floor slabs, about 1,500 panels.
std::vector<engine::ObstacleSpec> building() {
    std::vector<engine::ObstacleSpec> b;
    b.push_back(panel("ground", {400, 400, 1}, {24, 12, -0.5}));
    b.back().kind = engine::ObstacleKind::ground;
    for (int floor = 0; floor < 5; ++floor) {
        const double base = floor * 2.9;
        for (int i = 0; i < 16; ++i)
            for (int j = 0; j < 4; ++j) b.push_back(panel("slab", {3, 6, 0.2}, {1.5 + 3 * i, 3.0 + 6 * j, base + 0.1}));
        for (int line = 0; line <= 8; ++line)  // walls along x, every 3 m in y
            for (int k = 0; k < 9; ++k) b.push_back(panel("wall", {5, 0.18, 2.7}, {2.9 + 5.3 * k, 3.0 * line, base + 0.2 + 1.35}));
        for (int line = 0; line <= 16; ++line)  // walls along y, every 3 m in x
            for (int k = 0; k < 5; ++k) b.push_back(panel("wall", {0.18, 4.6, 2.7}, {3.0 * line, 2.4 + 4.8 * k, base + 0.2 + 1.35}));
    }
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 4; ++j) b.push_back(panel("roof", {3, 6, 0.2}, {1.5 + 3 * i, 3.0 + 6 * j, 14.5 + 0.1}));
    return b;
}

struct Scene {
    std::shared_ptr<const engine::RobotModel> crane = robots::loadRobotFile(RUBICON_SOURCE_ROOT "/robots/tower-crane.robot.yaml");
    std::vector<engine::ObstacleSpec> obstacles = building();
    engine::Pose placement = engine::Pose::Identity();
    engine::CarriedLoad load;
    std::size_t theta = *crane->findParameter("theta"), x = *crane->findParameter("x"), z = *crane->findParameter("z");

    Scene() {
        placement.translation() = Eigen::Vector3d(24, -8, 0);
        load.name = "panel";
        load.pieces.push_back({engine::BoxShape{Eigen::Vector3d(2.5, 0.09, 1.35)}, engine::Pose::Identity()});
        load.toolToObject.translation() = Eigen::Vector3d(0, 0, -1.35);
        load.mass = 5 * 0.18 * 2.7 * 2400;
    }
    // Free air (clearance < 0): the jib points away from the building, the hook 40 m up.
    // Otherwise the panel hangs over the building's middle with its bottom `clearance` metres
    // above the roof slabs (whose tops are at 14.7 m).
    std::vector<double> configuration(double clearance) const {
        std::vector<double> v = crane->initialValues();
        v[theta] = (clearance >= 0 ? 90 : -90) * units::degree;
        v[x] = 20;
        v[z] = clearance >= 0 ? 14.7 + clearance + 2.7 : 40;
        return v;
    }
};

const Scene& scene() {
    static const Scene s;
    return s;
}

struct Case {
    const char* name;
    double clearance;  // metres above the roof; negative: free air
    std::size_t Scene::*parameter;
    int direction;
};
constexpr Case kCases[] = {
    {"free_air/slew", -1, &Scene::theta, +1},
    {"free_air/trolley", -1, &Scene::x, +1},
    {"free_air/hoist", -1, &Scene::z, -1},
    {"1m_above_roof/slew", 1.0, &Scene::theta, +1},
    {"1m_above_roof/trolley", 1.0, &Scene::x, +1},
    {"1m_above_roof/hoist", 1.0, &Scene::z, -1},
    {"0.3m_above_roof/slew", 0.3, &Scene::theta, +1},
    {"0.3m_above_roof/trolley", 0.3, &Scene::x, +1},
    {"5mm_above_roof/slew", 0.005, &Scene::theta, +1},
    {"5mm_above_roof/hoist_up", 0.005, &Scene::z, +1},
};

// One world per case holds the building, the crane and its panel. Each iteration validates the
// step with checkStep and then does the bare sweeps of the same moving pieces between the same
// poses in the very same Bullet world (same objects, same broadphase tree, same shapes), timing
// both: interleaving them cancels the machine's drift in speed, which is larger than the
// difference being measured.
void compare(benchmark::State& state, const Case& c) {
    using namespace rubicon::engine;
    using Clock = std::chrono::steady_clock;
    const Scene& s = scene();
    CollisionWorld world;
    for (const auto& o : s.obstacles) world.addObstacle(o);
    auto id = world.addRobot("crane", s.crane, s.placement, s.configuration(c.clearance));
    world.attachLoad(id, s.load);
    const MotionStep step = fullStep(*s.crane, s.*(c.parameter), c.direction);

    // The bare sweeps: every piece that moves, once, from its pose before to its pose after.
    CollisionWorld::Impl& w = world.internals();
    const RobotSlot& robot = *w.robots[id.index];
    std::vector<double> to(robot.values.size());
    applyStep(*s.crane, robot.values, step, to);
    std::vector<Pose> end(robot.frames.size());
    computeFramePoses(*s.crane, s.placement, to, end);
    struct Sweep {
        const btConvexShape* shape;
        btTransform a, b;
    };
    std::vector<Sweep> sweeps;
    std::vector<std::unique_ptr<btConvexShape>> ropes;
    auto add = [&](const BodyPiece& piece) {
        if (piece.rope) {
            const RopeGeometry g0 = ropeGeometry(*piece.rope, robot.frames), g1 = ropeGeometry(*piece.rope, end);
            if (g0.pose.isApprox(g1.pose, 1e-12)) return;
            ropes.push_back(std::make_unique<btCylinderShapeZ>(btVector3(piece.ropeRadius, piece.ropeRadius, 0.5 * std::min(g0.length, g1.length))));
            sweeps.push_back({ropes.back().get(), toBt(g0.pose), toBt(g1.pose)});
            return;
        }
        const Pose p1 = end[piece.frame] * piece.offset;
        if (piece.current.isApprox(p1, 1e-12)) return;
        sweeps.push_back({piece.exact.get(), toBt(piece.current), toBt(p1)});
    };
    for (const BodyPiece& piece : robot.loadPieces) add(piece);
    for (const BodyPiece& piece : robot.pieces) add(piece);

    StepVerdict verdict;
    bool hit = false;
    Clock::duration validatedTime{}, bareTime{};
    for (auto _ : state) {
        const auto t0 = Clock::now();
        verdict = world.checkStep(id, step, {});
        benchmark::DoNotOptimize(verdict.outcome);
        const auto t1 = Clock::now();
        for (const Sweep& sw : sweeps) {
            btCollisionWorld::ClosestConvexResultCallback callback(btVector3(0, 0, 0), btVector3(0, 0, 0));
            callback.m_collisionFilterMask = bullet::kGround | bullet::kSite | bullet::kComponent;  // not the crane itself
            w.world.convexSweepTest(sw.shape, sw.a, sw.b, callback, 0.0);
            hit = hit || callback.hasHit();
        }
        benchmark::DoNotOptimize(hit);
        const auto t2 = Clock::now();
        validatedTime += t1 - t0;
        bareTime += t2 - t1;
    }
    if (!verdict.valid() || hit) state.SkipWithError("the benchmark step should be free");
    const double n = double(state.iterations());
    const double validatedUs = std::chrono::duration<double, std::micro>(validatedTime).count() / n;
    const double bareUs = std::chrono::duration<double, std::micro>(bareTime).count() / n;
    state.counters["validated_us"] = validatedUs;
    state.counters["bare_us"] = bareUs;
    state.counters["ratio"] = validatedUs / bareUs;
    state.counters["sweeps"] = verdict.sweeps;
    state.counters["bare_sweeps"] = double(sweeps.size());
    state.counters["contact_tests"] = double(world.statistics().contactTests) / double(world.statistics().stepsChecked);
}

const int registered = [] {
    for (const Case& c : kCases) benchmark::RegisterBenchmark(c.name, [c](benchmark::State& st) { compare(st, c); });
    return 0;
}();

}  // namespace

BENCHMARK_MAIN();
