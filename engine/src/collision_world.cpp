#include "rubicon/engine/collision_world.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "rubicon/engine/tolerances.hpp"
#include "world_impl.hpp"

namespace rubicon::engine {

using namespace bullet;

CollisionWorld::Impl::Impl(WorldSettings s)
    : settings(s), dispatcher(&configuration), broadphase(&pairCache), world(&dispatcher, &broadphase, &configuration) {
    // Bullet's own slack would report hits late; rubicon states its tolerances itself.
    world.getDispatchInfo().m_allowedCcdPenetration = 0.0;
}

CollisionWorld::Impl::~Impl() {
    for (auto& r : robots) {
        if (!r) continue;
        for (auto& p : r->pieces)
            if (p.object) world.removeCollisionObject(p.object.get());
        for (auto& p : r->loadPieces)
            if (p.object) world.removeCollisionObject(p.object.get());
    }
    for (auto& o : obstacles) {
        if (!o) continue;
        for (auto& b : o->bodies) world.removeCollisionObject(b.get());
    }
}

ObstacleSlot& CollisionWorld::Impl::obstacleSlot(ObstacleId id) {
    return const_cast<ObstacleSlot&>(static_cast<const Impl*>(this)->obstacleSlot(id));
}
const ObstacleSlot& CollisionWorld::Impl::obstacleSlot(ObstacleId id) const {
    if (id.index >= obstacles.size() || !obstacles[id.index]->alive || obstacles[id.index]->generation != id.generation)
        throw std::out_of_range("no such obstacle");
    return *obstacles[id.index];
}
RobotSlot& CollisionWorld::Impl::robotSlot(RobotId id) { return const_cast<RobotSlot&>(static_cast<const Impl*>(this)->robotSlot(id)); }
const RobotSlot& CollisionWorld::Impl::robotSlot(RobotId id) const {
    if (id.index >= robots.size() || !robots[id.index]->alive || robots[id.index]->generation != id.generation)
        throw std::out_of_range("no such robot");
    return *robots[id.index];
}

std::string CollisionWorld::Impl::labelOf(const btCollisionObject* object) const {
    const int owner = object->getUserIndex();
    const auto index = static_cast<std::size_t>(object->getUserIndex2());
    if (owner == kObstacleOwner) return index < obstacles.size() ? obstacles[index]->spec.name : "obstacle";
    const auto robot = static_cast<std::size_t>(owner - 1);
    if (robot >= robots.size()) return "robot";
    const RobotSlot& r = *robots[robot];
    const bool load = object->getUserIndex3() == 1;
    const auto& list = load ? r.loadPieces : r.pieces;
    return index < list.size() ? fmt::format("{} {}", r.name, list[index].label) : r.name;
}

HitKind CollisionWorld::Impl::kindOf(const btCollisionObject* object) const {
    const int group = object->getBroadphaseHandle() ? object->getBroadphaseHandle()->m_collisionFilterGroup : 0;
    if (group & (kRobotPart | kLoad)) return HitKind::robot;
    if (group & kGround) return HitKind::ground;
    if (group & kComponent) return HitKind::component;
    if (group & kKeepOut) return HitKind::keep_out;
    if (group & kSite) return HitKind::site;
    return HitKind::none;
}

std::optional<RobotId> CollisionWorld::Impl::robotIdOf(const btCollisionObject* object) const {
    const int owner = object->getUserIndex();
    if (owner == kObstacleOwner || owner < 1) return std::nullopt;
    const auto index = static_cast<std::uint32_t>(owner - 1);
    if (index >= robots.size()) return std::nullopt;
    return RobotId{index, robots[index]->generation};
}

ObstacleId CollisionWorld::Impl::obstacleIdOf(const btCollisionObject* object) const {
    if (object->getUserIndex() != kObstacleOwner) return {};
    const auto index = static_cast<std::uint32_t>(object->getUserIndex2());
    return index < obstacles.size() ? ObstacleId{index, obstacles[index]->generation} : ObstacleId{};
}

Pose CollisionWorld::Impl::piecePose(const RobotSlot& robot, const BodyPiece& piece, std::span<const Pose> frames) const {
    (void)robot;
    if (piece.rope) return ropeGeometry(*piece.rope, frames).pose;
    return frames[piece.frame] * piece.offset;
}

namespace {
std::unique_ptr<btCollisionObject> makeObject(btCollisionShape* shape, int owner, int index, int kind) {
    auto object = std::make_unique<btCollisionObject>();
    object->setCollisionShape(shape);
    object->setUserIndex(owner);
    object->setUserIndex2(index);
    object->setUserIndex3(kind);
    object->setCollisionFlags(object->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    return object;
}

std::unique_ptr<btConvexShape> ropeShape(double radius, double length, double margin) {
    return makeShape(CylinderShape{radius, std::max(0.5 * length, tolerance::kThinnestShape)}, margin);
}
}  // namespace

void CollisionWorld::Impl::moveBodies(RobotSlot& robot) {
    ++robot.bodyChanges;
    auto place = [&](BodyPiece& piece) {
        if (piece.rope) {
            RopeGeometry g = ropeGeometry(*piece.rope, robot.frames);
            piece.exact = ropeShape(piece.ropeRadius, g.length, settings.shapeMargin);
            piece.object->setCollisionShape(piece.exact.get());
        }
        piece.current = piecePose(robot, piece, robot.frames);
        piece.object->setWorldTransform(toBt(piece.current));
        world.updateSingleAabb(piece.object.get());
    };
    for (BodyPiece& piece : robot.pieces) place(piece);
    for (BodyPiece& piece : robot.loadPieces) place(piece);
}

CollisionWorld::CollisionWorld(WorldSettings settings) : impl_(std::make_unique<Impl>(settings)) {}
CollisionWorld::~CollisionWorld() = default;

const WorldSettings& CollisionWorld::settings() const { return impl_->settings; }
const CollisionWorld::Statistics& CollisionWorld::statistics() const { return impl_->statistics; }

namespace {
int groupOf(ObstacleKind kind) {
    switch (kind) {
        case ObstacleKind::ground: return kGround;
        case ObstacleKind::site: return kSite;
        case ObstacleKind::component: return kComponent;
        case ObstacleKind::keep_out: return kKeepOut;
    }
    return kSite;
}
}  // namespace

ObstacleId CollisionWorld::addObstacle(ObstacleSpec spec) {
    Impl& w = *impl_;
    std::size_t index = w.obstacles.size();
    if (!w.freeObstacles.empty()) {
        index = w.freeObstacles.top();
        w.freeObstacles.pop();
    }
    if (index == w.obstacles.size()) w.obstacles.push_back(std::make_unique<ObstacleSlot>());
    ObstacleSlot& slot = *w.obstacles[index];
    slot.spec = std::move(spec);
    slot.alive = true;
    slot.exemptOwner = slot.spec.exempt ? static_cast<int>(slot.spec.exempt->index) + 1 : -1;
    slot.mass = 0.0;
    slot.shapes.clear();
    slot.bodies.clear();
    for (const ShapePiece& piece : slot.spec.pieces) {
        auto shape = makeShape(piece.shape, w.settings.shapeMargin);
        const double mass = volume(piece.shape) * slot.spec.density;
        btVector3 inertia(0, 0, 0);
        if (mass > 0.0) shape->calculateLocalInertia(mass, inertia);
        btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
        info.m_startWorldTransform = toBt(slot.spec.pose * piece.offset);
        auto body = std::make_unique<btRigidBody>(info);
        body->setUserIndex(kObstacleOwner);
        body->setUserIndex2(static_cast<int>(index));
        body->setUserIndex3(0);
        w.world.addCollisionObject(body.get(), groupOf(slot.spec.kind), kAllGroups);
        slot.mass += mass;
        slot.shapes.push_back(std::move(shape));
        slot.bodies.push_back(std::move(body));
    }
    return ObstacleId{static_cast<std::uint32_t>(index), slot.generation};
}

void CollisionWorld::removeObstacle(ObstacleId id) {
    ObstacleSlot& slot = impl_->obstacleSlot(id);
    for (auto& body : slot.bodies) impl_->world.removeCollisionObject(body.get());
    slot.bodies.clear();
    slot.shapes.clear();
    slot.alive = false;
    ++slot.generation;
    impl_->freeObstacles.push(id.index);
}

bool CollisionWorld::contains(ObstacleId id) const {
    return id.index < impl_->obstacles.size() && impl_->obstacles[id.index]->alive && impl_->obstacles[id.index]->generation == id.generation;
}
const ObstacleSpec& CollisionWorld::obstacle(ObstacleId id) const { return impl_->obstacleSlot(id).spec; }
double CollisionWorld::obstacleMass(ObstacleId id) const { return impl_->obstacleSlot(id).mass; }

std::optional<Eigen::AlignedBox2d> CollisionWorld::groundExtent() const {
    std::optional<Eigen::AlignedBox2d> extent;
    for (const auto& slot : impl_->obstacles) {
        if (!slot->alive || slot->spec.kind != ObstacleKind::ground) continue;
        for (const ShapePiece& piece : slot->spec.pieces) {
            const Pose pose = slot->spec.pose * piece.offset;
            const double r = boundingRadius(piece.shape);
            Eigen::Vector2d half(r, r);
            if (const auto* box = std::get_if<BoxShape>(&piece.shape)) {
                // A box's corners, turned as it stands.
                const Eigen::Matrix3d& R = pose.linear();
                half = (R.cwiseAbs() * box->halfExtents).head<2>();
            }
            const Eigen::Vector2d c = pose.translation().head<2>();
            if (!extent) extent = Eigen::AlignedBox2d(c - half, c + half);
            else extent->extend(Eigen::AlignedBox2d(c - half, c + half));
        }
    }
    return extent;
}

std::vector<ObstacleId> CollisionWorld::obstacles() const {
    std::vector<ObstacleId> ids;
    for (std::size_t i = 0; i < impl_->obstacles.size(); ++i)
        if (impl_->obstacles[i]->alive) ids.push_back({static_cast<std::uint32_t>(i), impl_->obstacles[i]->generation});
    return ids;
}

RobotId CollisionWorld::addRobot(std::string name, std::shared_ptr<const RobotModel> model, const Pose& placement, std::span<const double> values) {
    if (!model) throw std::invalid_argument("addRobot needs a model");
    if (values.size() != model->parameterCount()) throw std::invalid_argument("configuration size does not match the robot");
    Impl& w = *impl_;
    const std::size_t index = w.robots.size();
    w.robots.push_back(std::make_unique<RobotSlot>());
    RobotSlot& robot = *w.robots.back();
    robot.name = std::move(name);
    robot.model = std::move(model);
    robot.placement = placement;
    robot.values.assign(values.begin(), values.end());
    robot.frames.resize(robot.model->frames().size());
    robot.alive = true;
    robot.owner = static_cast<int>(index) + 1;
    computeFramePoses(*robot.model, robot.placement, robot.values, robot.frames);

    const double tolerance = w.settings.restingTolerance;
    for (std::size_t p = 0; p < robot.model->parts().size(); ++p) {
        const PartSpec& part = robot.model->parts()[p];
        auto addPiece = [&](BodyPiece piece) {
            piece.part = p;
            piece.onGround = part.onGround;
            piece.sweepMask = (kAllGroups & ~kKeepOut) & ~(part.onGround ? kGround : 0);
            piece.object = makeObject(piece.exact.get(), robot.owner, static_cast<int>(robot.pieces.size()), 0);
            robot.pieces.push_back(std::move(piece));
        };
        if (part.rope) {
            BodyPiece piece;
            piece.label = part.name;
            piece.rope = &*part.rope;
            piece.ropeRadius = part.rope->radius;
            RopeGeometry g = ropeGeometry(*part.rope, robot.frames);
            piece.exact = ropeShape(piece.ropeRadius, g.length, w.settings.shapeMargin);
            piece.radius = 0.0;  // the rope's pose is computed, not rotated about an origin
            addPiece(std::move(piece));
            continue;
        }
        for (const ShapePiece& sp : part.pieces) {
            BodyPiece piece;
            piece.label = part.name;
            piece.frame = part.frame;
            piece.offset = part.offset * sp.offset;
            piece.exact = makeShape(sp.shape, w.settings.shapeMargin);
            piece.shrunk = makeShape(shrunk(sp.shape, tolerance), w.settings.shapeMargin);
            piece.guarded = makeShape(grown(sp.shape, kGuardInflation), w.settings.shapeMargin);
            piece.radius = boundingRadius(sp.shape);
            addPiece(std::move(piece));
        }
    }
    for (BodyPiece& piece : robot.pieces) w.world.addCollisionObject(piece.object.get(), kRobotPart, kAllGroups);
    w.moveBodies(robot);
    return RobotId{static_cast<std::uint32_t>(index), robot.generation};
}

const RobotModel& CollisionWorld::model(RobotId id) const { return *impl_->robotSlot(id).model; }
const std::string& CollisionWorld::robotName(RobotId id) const { return impl_->robotSlot(id).name; }
const Pose& CollisionWorld::placement(RobotId id) const { return impl_->robotSlot(id).placement; }
std::span<const double> CollisionWorld::configuration(RobotId id) const { return impl_->robotSlot(id).values; }
std::span<const Pose> CollisionWorld::framePoses(RobotId id) const { return impl_->robotSlot(id).frames; }
std::uint64_t CollisionWorld::bodyChanges(RobotId id) const { return impl_->robotSlot(id).bodyChanges; }

void CollisionWorld::setConfiguration(RobotId id, std::span<const double> values) {
    RobotSlot& robot = impl_->robotSlot(id);
    if (values.size() != robot.values.size()) throw std::invalid_argument("configuration size does not match the robot");
    robot.values.assign(values.begin(), values.end());
    computeFramePoses(*robot.model, robot.placement, robot.values, robot.frames);
    impl_->moveBodies(robot);
}

void CollisionWorld::Impl::rebuildLoadPieces(RobotSlot& robot) {
    ++robot.bodyChanges;
    for (BodyPiece& piece : robot.loadPieces) world.removeCollisionObject(piece.object.get());
    robot.loadPieces.clear();
    if (!robot.load) return;
    const double tolerance = settings.restingTolerance;
    for (const ShapePiece& sp : robot.load->pieces) {
        BodyPiece piece;
        piece.label = fmt::format("load '{}'", robot.load->name);
        piece.isLoad = true;
        piece.frame = robot.model->load()->frame;
        piece.offset = robot.load->toolToObject * sp.offset;
        piece.exact = makeShape(sp.shape, settings.shapeMargin);
        piece.shrunk = makeShape(shrunk(sp.shape, tolerance), settings.shapeMargin);
        piece.guarded = makeShape(grown(sp.shape, kGuardInflation), settings.shapeMargin);
        piece.radius = boundingRadius(sp.shape);
        piece.sweepMask = kAllGroups;  // loads also respect keep-out zones
        piece.object = makeObject(piece.exact.get(), robot.owner, static_cast<int>(robot.loadPieces.size()), 1);
        world.addCollisionObject(piece.object.get(), kLoad, kAllGroups);
        robot.loadPieces.push_back(std::move(piece));
    }
    moveBodies(robot);
}

void CollisionWorld::attachLoad(RobotId id, CarriedLoad load) {
    RobotSlot& robot = impl_->robotSlot(id);
    if (!robot.model->load()) throw std::invalid_argument("robot '" + robot.name + "' cannot carry a load");
    robot.load = std::move(load);
    impl_->rebuildLoadPieces(robot);
}

std::optional<CarriedLoad> CollisionWorld::detachLoad(RobotId id) {
    RobotSlot& robot = impl_->robotSlot(id);
    std::optional<CarriedLoad> load = std::move(robot.load);
    robot.load.reset();
    impl_->rebuildLoadPieces(robot);
    return load;
}

void CollisionWorld::setLoadOffset(RobotId id, const Pose& toolToObject) {
    RobotSlot& robot = impl_->robotSlot(id);
    if (!robot.load) throw std::invalid_argument("robot '" + robot.name + "' carries no load");
    robot.load->toolToObject = toolToObject;
    for (std::size_t i = 0; i < robot.loadPieces.size(); ++i) robot.loadPieces[i].offset = toolToObject * robot.load->pieces[i].offset;
    impl_->moveBodies(robot);
}

const CarriedLoad* CollisionWorld::load(RobotId id) const {
    const RobotSlot& robot = impl_->robotSlot(id);
    return robot.load ? &*robot.load : nullptr;
}

std::optional<Pose> CollisionWorld::loadPose(RobotId id) const {
    const RobotSlot& robot = impl_->robotSlot(id);
    if (!robot.load) return std::nullopt;
    return robot.frames[robot.model->load()->frame] * robot.load->toolToObject;
}

}  // namespace rubicon::engine
