// The audit of robots against each other (audit.hpp, auditBetween): every robot placed at the same
// moments of the run, its bodies tested against every other robot's with GJK/EPA, the moments
// chosen by conservative advancement.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "audit_geometry.hpp"
#include "rubicon/engine/audit.hpp"
#include "rubicon/engine/motion.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::engine {

using namespace audit_detail;
using bullet::toBt;

namespace {

// One body of a robot where it is at a moment.
struct Placed {
    const btConvexShape* shape = nullptr;
    btTransform pose;
    Aabb bounds;
    const std::string* label = nullptr;
};

// A robot over the run: where it is at a moment, and how fast its fastest point moves then.
class Mover {
public:
    explicit Mover(const AuditTrack& track)
        : track_(track), model_(*track.model), bodies_(robotBodies(track, track.robot + "'s ")), values_(model_.parameterCount()),
          frames_(model_.frames().size()), speeds_(track.steps.size(), -1.0) {
        for (const PartSpec* rope : bodies_.ropes) ropeLabels_.push_back(track.robot + "'s " + rope->name);
    }

    const AuditTrack& track() const { return track_; }

    // Moves the cursor to moment `t` (never backwards) and places every body there.
    void placeAt(double t) {
        while (cursor_ < track_.steps.size() && end(cursor_) <= t) ++cursor_;
        placed_.clear();
        ropeShapes_.clear();
        const std::vector<AuditedStep>& steps = track_.steps;
        int load = -1;
        Pose toolToObject = Pose::Identity();
        if (steps.empty()) return;
        inside_ = cursor_ < steps.size() && steps[cursor_].start <= t && steps[cursor_].duration > 0.0;
        if (inside_) {
            const AuditedStep& s = steps[cursor_];
            fraction_ = std::clamp((t - s.start) / s.duration, 0.0, 1.0);
            load = s.load;
            if (s.kind == AuditedStep::Kind::load_turn) {
                values_ = s.from;
                toolToObject = turnAt(s, fraction_);
            } else {
                MotionStep part = s.step;
                part.magnitude = s.step.magnitude * fraction_;
                applyStep(model_, s.from, part, values_);
                if (load >= 0) toolToObject = track_.loads[static_cast<std::size_t>(load)].toolToObject;
            }
        } else if (cursor_ == 0) {
            values_ = steps.front().from;  // before its first step
        } else {
            // Between steps: where the last one left it, holding what both it and the next carry.
            const AuditedStep& last = steps[cursor_ - 1];
            if (last.kind == AuditedStep::Kind::load_turn) values_ = last.from;
            else applyStep(model_, last.from, last.step, values_);
            if (cursor_ < steps.size() && last.load >= 0 && steps[cursor_].load == last.load) {
                load = last.load;
                toolToObject = last.kind == AuditedStep::Kind::load_turn ? last.turnTo : track_.loads[static_cast<std::size_t>(load)].toolToObject;
            }
        }
        computeFramePoses(model_, track_.placement, values_, frames_);
        for (const Body& b : bodies_.parts) add(b, partPose(*b.part, frames_) * b.shape.pose);
        if (load >= 0)
            for (const Body& b : bodies_.loads[static_cast<std::size_t>(load)]) add(b, frames_[model_.load()->frame] * toolToObject * b.shape.pose);
        for (std::size_t r = 0; r < bodies_.ropes.size(); ++r) {
            const RopeGeometry g = ropeGeometry(*bodies_.ropes[r]->rope, frames_);
            if (g.length < tolerance::kShortestRope) continue;
            const CylinderShape cylinder{bodies_.ropes[r]->rope->radius, 0.5 * g.length};
            ropeShapes_.push_back(bullet::makeShape(cylinder, kAuditMargin));
            placed_.push_back({ropeShapes_.back().get(), toBt(g.pose), boundsOf(cylinder, g.pose), &ropeLabels_[r]});
        }
        bounds_ = Aabb{};
        for (const Placed& p : placed_) {
            bounds_.min = bounds_.min.cwiseMin(p.bounds.min);
            bounds_.max = bounds_.max.cwiseMax(p.bounds.max);
        }
    }

    // The fastest point's speed at the moment placed (metres per second): zero between steps.
    double speed() {
        if (!inside_) return 0.0;
        double& v = speeds_[cursor_];
        if (v < 0.0) {
            const AuditedStep& s = track_.steps[cursor_];
            double distance = 0.0;
            if (s.kind == AuditedStep::Kind::load_turn) {
                double radius = 0.0;
                for (const Body& b : bodies_.loads[static_cast<std::size_t>(s.load)])
                    radius = std::max(radius, b.radius + b.shape.pose.translation().norm());
                const double turn = Eigen::AngleAxisd(s.turnFrom.linear().transpose() * s.turnTo.linear()).angle();
                distance = 1.01 * (turn * radius + (s.turnTo.translation() - s.turnFrom.translation()).norm());
            } else {
                distance = stepDisplacement(track_, bodies_, s, s.load);
            }
            v = distance / s.duration;
        }
        return v;
    }

    // The next moment at which the robot starts or stops a step, after `t`.
    double nextChange(double t) const {
        for (std::size_t k = cursor_; k < track_.steps.size(); ++k) {
            if (track_.steps[k].start > t) return track_.steps[k].start;
            if (end(k) > t) return end(k);
        }
        return std::numeric_limits<double>::infinity();
    }

    const std::vector<Placed>& placed() const { return placed_; }
    const Aabb& bounds() const { return bounds_; }
    std::size_t step() const { return cursor_ < track_.steps.size() ? cursor_ : track_.steps.size() - 1; }
    double fraction() const { return inside_ ? fraction_ : 1.0; }

private:
    double end(std::size_t k) const { return track_.steps[k].start + track_.steps[k].duration; }
    void add(const Body& b, const Pose& pose) {
        placed_.push_back({b.shape.shape.get(), toBt(pose), boundsOf(b.shape.description, pose), &b.shape.label});
    }

    const AuditTrack& track_;
    const RobotModel& model_;
    RobotBodies bodies_;
    std::vector<std::string> ropeLabels_;
    std::vector<double> values_;
    std::vector<Pose> frames_;
    std::vector<double> speeds_;  // per step, once measured
    std::size_t cursor_ = 0;      // the step in progress, or the next one
    bool inside_ = false;
    double fraction_ = 0.0;
    std::vector<Placed> placed_;
    std::vector<std::unique_ptr<btConvexShape>> ropeShapes_;
    Aabb bounds_;
};

}  // namespace

void appendTrack(AuditTrack& into, const AuditTrack& more) {
    if (!into.model) {
        into = more;
        return;
    }
    const int offset = static_cast<int>(into.loads.size());
    into.loads.insert(into.loads.end(), more.loads.begin(), more.loads.end());
    for (AuditedStep s : more.steps) {
        if (s.load >= 0) s.load += offset;
        into.steps.push_back(std::move(s));
    }
}

BetweenReport auditBetween(std::span<const AuditTrack> tracks, const AuditSettings& settings) {
    BetweenReport report;
    report.nearest = std::numeric_limits<double>::infinity();
    std::vector<Mover> movers;
    movers.reserve(tracks.size());
    double begin = std::numeric_limits<double>::infinity(), finish = -std::numeric_limits<double>::infinity();
    for (const AuditTrack& t : tracks) {
        movers.emplace_back(t);
        if (t.steps.empty()) continue;
        begin = std::min(begin, t.steps.front().start);
        finish = std::max(finish, t.steps.back().start + t.steps.back().duration);
    }
    if (movers.size() < 2 || !std::isfinite(begin)) return report;

    // One finding per robot's step, body and other body: the deepest.
    std::map<std::tuple<std::size_t, std::size_t, std::string, std::string>, std::size_t> reported;
    struct Candidate {
        double gap;
        std::size_t a, b;
    };
    std::vector<Candidate> candidates;
    // The least distance between two robots' bodies at the moment placed (negative: overlap), and
    // every overlap deeper than the tolerance recorded.
    auto distance = [&](std::size_t r, std::size_t s, double t) {
        Mover& one = movers[r];
        Mover& two = movers[s];
        const double apart = one.bounds().gap(two.bounds());
        if (apart > 0.0) return apart;
        candidates.clear();
        for (std::size_t a = 0; a < one.placed().size(); ++a)
            for (std::size_t b = 0; b < two.placed().size(); ++b) candidates.push_back({one.placed()[a].bounds.gap(two.placed()[b].bounds), a, b});
        std::sort(candidates.begin(), candidates.end(),
                  [](const Candidate& x, const Candidate& y) { return std::tie(x.gap, x.a, x.b) < std::tie(y.gap, y.a, y.b); });
        double best = std::numeric_limits<double>::infinity();
        for (const Candidate& c : candidates) {
            if (c.gap > 0.0 && c.gap >= best) break;  // no pair after it can be nearer
            const Placed& x = one.placed()[c.a];
            const Placed& y = two.placed()[c.b];
            btGjkEpaSolver2::sResults result;
            ++report.pairTests;
            double d = 0.0;
            if (btGjkEpaSolver2::Distance(x.shape, x.pose, y.shape, y.pose, btVector3(1, 0, 0), result)) {
                d = result.distance;
            } else if (btGjkEpaSolver2::Penetration(x.shape, x.pose, y.shape, y.pose, btVector3(1, 0, 0), result)) {
                d = result.distance;  // negative: the depth
            }
            best = std::min(best, d);
            if (-d <= settings.tolerance) continue;
            BetweenFinding f;
            f.step = one.step();
            f.fraction = one.fraction();
            f.body = *x.label;
            f.obstacle = *y.label;
            f.depth = -d;
            f.time = t;
            f.track = r;
            f.other = s;
            auto [it, inserted] = reported.emplace(std::make_tuple(r, f.step, f.body, f.obstacle), report.findings.size());
            if (inserted) report.findings.push_back(std::move(f));
            else if (f.depth > report.findings[it->second].depth) report.findings[it->second] = std::move(f);
        }
        return best;
    };

    double t = begin;
    for (;;) {
        for (Mover& m : movers) m.placeAt(t);
        ++report.samples;
        // From here, no two robots may together move farther than they are apart (or than the
        // resolution, where they are nearer) before the next moment; nor past a robot's next change.
        double next = finish;
        for (const Mover& m : movers) next = std::min(next, m.nextChange(t));
        for (std::size_t r = 0; r < movers.size(); ++r)
            for (std::size_t s = r + 1; s < movers.size(); ++s) {
                const double d = distance(r, s, t);
                report.nearest = std::min(report.nearest, d);
                const double closing = movers[r].speed() + movers[s].speed();
                if (closing <= 0.0) continue;
                next = std::min(next, t + std::max(d, settings.resolution) / closing);
            }
        if (t >= finish) break;
        // A moment a little past t at the least: time is a double.
        t = std::max(next, std::nextafter(t, std::numeric_limits<double>::infinity()));
        t = std::min(t, finish);
    }
    if (!std::isfinite(report.nearest)) report.nearest = 0.0;
    return report;
}

}  // namespace rubicon::engine
