#include "rubicon/engine/audit.hpp"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

#include "audit_geometry.hpp"
#include "bullet_bridge.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::engine {

namespace audit_detail {

Aabb boundsOf(const ConvexShape& shape, const Pose& pose) {
    Aabb box;
    const Eigen::Matrix3d absR = pose.linear().cwiseAbs();
    auto centred = [&](const Eigen::Vector3d& half) {
        const Eigen::Vector3d extent = absR * half;
        box.min = pose.translation() - extent;
        box.max = pose.translation() + extent;
    };
    if (const auto* b = std::get_if<BoxShape>(&shape)) centred(b->halfExtents);
    else if (const auto* c = std::get_if<CylinderShape>(&shape)) centred({c->radius, c->radius, c->halfLength});
    else
        for (const Eigen::Vector3d& p : std::get<ConvexHullShape>(shape).points) {
            const Eigen::Vector3d q = pose * p;
            box.min = box.min.cwiseMin(q);
            box.max = box.max.cwiseMax(q);
        }
    return box;
}

RobotBodies robotBodies(const AuditTrack& track, const std::string& labelPrefix) {
    RobotBodies bodies;
    for (const PartSpec& part : track.model->parts()) {
        if (part.rope) {
            bodies.ropes.push_back(&part);
            continue;
        }
        for (const ShapePiece& piece : part.pieces)
            bodies.parts.push_back({AuditShape{piece.shape, bullet::makeShape(piece.shape, kAuditMargin), piece.offset, {}, labelPrefix + part.name},
                                    &part, boundingRadius(piece.shape) + piece.offset.translation().norm()});
    }
    for (const CarriedLoad& load : track.loads) {
        std::vector<Body> pieces;
        for (const ShapePiece& piece : load.pieces)
            pieces.push_back(
                {AuditShape{
                     piece.shape, bullet::makeShape(piece.shape, kAuditMargin), piece.offset, {}, fmt::format("{}load '{}'", labelPrefix, load.name)},
                 nullptr, boundingRadius(piece.shape) + piece.offset.translation().norm()});
        bodies.loads.push_back(std::move(pieces));
    }
    return bodies;
}

double stepDisplacement(const AuditTrack& track, const RobotBodies& bodies, const AuditedStep& s, int loadIndex) {
    const RobotModel& model = *track.model;
    std::vector<double> values(model.parameterCount());
    std::vector<std::vector<Pose>> at(3, std::vector<Pose>(model.frames().size()));
    for (int k = 0; k < 3; ++k) {
        MotionStep part = s.step;
        part.magnitude = s.step.magnitude * k / 2.0;
        applyStep(model, s.from, part, values);
        computeFramePoses(model, track.placement, values, at[k]);
    }
    double worst = 0.0;
    auto measure = [&](auto&& poseAt, double radius) {
        double total = 0.0;
        for (int k = 0; k < 2; ++k) {
            const Pose a = poseAt(at[k]), b = poseAt(at[k + 1]);
            total += (b.translation() - a.translation()).norm() + Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * radius;
        }
        worst = std::max(worst, total);
    };
    for (const Body& b : bodies.parts) measure([&](const std::vector<Pose>& f) { return partPose(*b.part, f) * b.shape.pose; }, b.radius);
    if (loadIndex >= 0)
        for (const Body& b : bodies.loads[static_cast<std::size_t>(loadIndex)])
            measure(
                [&](const std::vector<Pose>& f) {
                    return f[model.load()->frame] * track.loads[static_cast<std::size_t>(loadIndex)].toolToObject * b.shape.pose;
                },
                b.radius);
    for (const PartSpec* rope : bodies.ropes) {
        measure([&](const std::vector<Pose>& f) { return f[rope->rope->fromFrame]; }, 0.0);
        measure([&](const std::vector<Pose>& f) { return f[rope->rope->toFrame]; }, 0.0);
    }
    return 1.01 * worst;
}

Pose turnAt(const AuditedStep& s, double fraction) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond(s.turnFrom.linear()).slerp(fraction, Eigen::Quaterniond(s.turnTo.linear())).toRotationMatrix();
    p.translation() = (1.0 - fraction) * s.turnFrom.translation() + fraction * s.turnTo.translation();
    return p;
}

}  // namespace audit_detail

using bullet::toBt;
using namespace audit_detail;

AuditReport audit(std::span<const ObstacleSpec> obstacles, const AuditTrack& track, const AuditSettings& settings) {
    std::vector<AuditObstacle> always;
    for (const ObstacleSpec& o : obstacles) always.push_back({o, 0});
    return audit(std::span<const AuditObstacle>(always), track, settings);
}

AuditReport audit(std::span<const AuditObstacle> obstacles, const AuditTrack& track, const AuditSettings& settings) {
    AuditReport report;
    const RobotModel& model = *track.model;

    std::vector<AuditShape> fixed;
    for (const AuditObstacle& a : obstacles)
        for (const ShapePiece& piece : a.spec.pieces) {
            AuditShape s{piece.shape, bullet::makeShape(piece.shape, kAuditMargin), a.spec.pose * piece.offset, {}, a.spec.name, a.fromStep};
            s.bounds = boundsOf(piece.shape, s.pose);
            fixed.push_back(std::move(s));
        }
    ObstacleGrid grid(fixed);

    // The robot's bodies: rigid pieces, and per load its pieces. Ropes are checked as cylinders
    // between their frame origins at each sample.
    const RobotBodies bodies = robotBodies(track);
    const std::vector<Body>& parts = bodies.parts;
    const std::vector<const PartSpec*>& ropes = bodies.ropes;
    const std::vector<std::vector<Body>>& loads = bodies.loads;

    std::vector<Pose> frames(model.frames().size());
    std::vector<double> values(model.parameterCount());
    Pose toolToObject = Pose::Identity();  // T_O of the load at the sample
    auto bodyPose = [&](const Body& b) {
        if (!b.part) return frames[model.load()->frame] * toolToObject * b.shape.pose;
        return partPose(*b.part, frames) * b.shape.pose;
    };

    // One finding per step, body and obstacle: the deepest.
    std::map<std::tuple<std::size_t, std::string, std::string>, std::size_t> reported;
    auto testShape = [&](const ConvexShape& description, const btConvexShape* shape, const Pose& pose, const std::string& label,
                         std::size_t stepIndex, double fraction) {
        const Aabb bounds = boundsOf(description, pose);
        const btTransform at = toBt(pose);
        grid.forCandidates(bounds, [&](std::size_t i) {
            if (fixed[i].fromStep > stepIndex) return;
            btGjkEpaSolver2::sResults result;
            ++report.pairTests;
            if (!btGjkEpaSolver2::Penetration(shape, at, fixed[i].shape.get(), toBt(fixed[i].pose), btVector3(1, 0, 0), result)) return;
            const double depth = -result.distance;
            report.deepest = std::max(report.deepest, depth);
            if (depth <= settings.tolerance) return;
            auto [it, inserted] = reported.emplace(std::make_tuple(stepIndex, label, fixed[i].label), report.findings.size());
            if (inserted) report.findings.push_back({stepIndex, fraction, label, fixed[i].label, depth});
            else if (depth > report.findings[it->second].depth) report.findings[it->second] = {stepIndex, fraction, label, fixed[i].label, depth};
        });
    };

    // `moving`: the frames that can move during the step (bit f: frame f). A part fixed in a frame
    // that does not move stands where it stood at the step's first sample: it is tested there only.
    auto checkSample = [&](std::size_t stepIndex, double fraction, int loadIndex, std::uint64_t moving = ~std::uint64_t{0}, bool loadMoving = true) {
        ++report.samples;
        computeFramePoses(model, track.placement, values, frames);
        for (const Body& b : parts)
            if ((moving >> b.part->frame) & 1u) testShape(b.shape.description, b.shape.shape.get(), bodyPose(b), b.shape.label, stepIndex, fraction);
        if (loadIndex >= 0 && (loadMoving || ((moving >> model.load()->frame) & 1u)))
            for (const Body& b : loads[static_cast<std::size_t>(loadIndex)])
                testShape(b.shape.description, b.shape.shape.get(), bodyPose(b), b.shape.label, stepIndex, fraction);
        for (const PartSpec* rope : ropes) {
            if (!((moving >> rope->rope->fromFrame) & 1u) && !((moving >> rope->rope->toFrame) & 1u)) continue;
            RopeGeometry g = ropeGeometry(*rope->rope, frames);
            if (g.length < tolerance::kShortestRope) continue;
            CylinderShape cylinder{rope->rope->radius, 0.5 * g.length};
            auto shape = bullet::makeShape(cylinder, kAuditMargin);
            testShape(cylinder, shape.get(), g.pose, rope->name, stepIndex, fraction);
        }
    };

    for (std::size_t i = 0; i < track.steps.size(); ++i) {
        const AuditedStep& s = track.steps[i];
        if (s.load >= 0 && s.kind == AuditedStep::Kind::robot_step) toolToObject = track.loads[static_cast<std::size_t>(s.load)].toolToObject;
        if (i == 0) {
            values = s.from;
            if (s.kind == AuditedStep::Kind::load_turn) toolToObject = s.turnFrom;
            checkSample(i, 0.0, s.load);
        }
        if (s.kind == AuditedStep::Kind::load_turn) {
            values = s.from;
            computeFramePoses(model, track.placement, values, frames);
            double radius = 0.0;
            for (const Body& b : loads[static_cast<std::size_t>(s.load)]) radius = std::max(radius, b.radius + b.shape.pose.translation().norm());
            const double turn = Eigen::AngleAxisd(s.turnFrom.linear().transpose() * s.turnTo.linear()).angle();
            const double shift = (s.turnTo.translation() - s.turnFrom.translation()).norm();
            const auto samples = static_cast<std::size_t>(std::max(1.0, std::ceil(1.01 * (turn * radius + shift) / settings.resolution)));
            for (std::size_t k = 1; k <= samples; ++k) {
                const double fraction = static_cast<double>(k) / static_cast<double>(samples);
                toolToObject = turnAt(s, fraction);
                // The robot stands still while the crew turns its load.
                checkSample(i, fraction, s.load, k == 1 ? ~std::uint64_t{0} : 0, true);
            }
            continue;
        }
        const std::uint64_t moving = model.stepEffect(s.step.parameter).movedFrames;
        const auto samples = static_cast<std::size_t>(std::max(1.0, std::ceil(stepDisplacement(track, bodies, s, s.load) / settings.resolution)));
        for (std::size_t k = 1; k <= samples; ++k) {
            MotionStep part = s.step;
            const double fraction = static_cast<double>(k) / static_cast<double>(samples);
            part.magnitude = s.step.magnitude * fraction;
            applyStep(model, s.from, part, values);
            checkSample(i, fraction, s.load, k == 1 ? ~std::uint64_t{0} : moving, false);
        }
    }
    return report;
}

}  // namespace rubicon::engine
