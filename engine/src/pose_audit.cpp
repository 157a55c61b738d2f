// The audit of recorded poses (pose_audit.hpp): bodies moved by keyframes, sampled finely by
// screw motion, each sample's moving bodies tested with GJK/EPA against what stands (the audits'
// grid) and against the other bodies that move.
#include "rubicon/engine/pose_audit.hpp"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "audit_geometry.hpp"
#include "bullet_bridge.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::engine {

Pose screwInterpolate(const Pose& from, const Pose& to, double f) {
    // The motion that takes `from` to `to` in the site frame: x -> R x + p.
    const Eigen::Matrix3d R = to.linear() * from.linear().transpose();
    const Eigen::Vector3d p = to.translation() - R * from.translation();
    const Eigen::AngleAxisd turn(R);
    Pose at = Pose::Identity();
    // Below a microradian the axis is lost in float32 noise: the chord and the slerp are the screw
    // to far under a micrometre for any body on a site.
    if (turn.angle() < tolerance::kSameDirection) {
        at.linear() = Eigen::Quaterniond(from.linear()).slerp(f, Eigen::Quaterniond(to.linear())).toRotationMatrix();
        at.translation() = from.translation() + f * (to.translation() - from.translation());
        return at;
    }
    // A turn by theta about the axis w through c, and a slide d along it (Chasles): p = (I - R) c
    // + d w with c perpendicular to w, so c = (p_perp + cot(theta / 2) w x p_perp) / 2.
    const Eigen::Vector3d w = turn.axis();
    const double theta = turn.angle();
    const double d = w.dot(p);
    const Eigen::Vector3d pPerp = p - d * w;
    const Eigen::Vector3d c = 0.5 * (pPerp + w.cross(pPerp) / std::tan(0.5 * theta));
    const Eigen::Matrix3d Rf = Eigen::AngleAxisd(f * theta, w).toRotationMatrix();
    at.linear() = Rf * from.linear();
    at.translation() = Rf * (from.translation() - c) + c + f * d * w;
    return at;
}

namespace {

using namespace audit_detail;
using bullet::toBt;
using Kind = AuditedBody::Kind;

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A rope end that the screw of a moving part of its robot carries to within this is carried by
// that part (an end fixed on the trolley or the hook); float32 positions are good to 0.06 mm.
constexpr double kRopeCarryTolerance = 1e-4;

struct Piece {
    ConvexShape description;
    std::unique_ptr<btConvexShape> shape;
    Pose offset = Pose::Identity();
};

struct PlacedPiece {
    btTransform transform;
    Aabb bounds;
};

// Where a rope end goes during a key: carried by a part's key, or on its chord.
struct EndCarrier {
    std::size_t body = kNone, key = 0;
};

struct State {
    const AuditedBody* spec = nullptr;
    std::vector<Piece> pieces;
    double radius = 0.0;      // of the farthest point of its pieces from its frame's origin
    std::size_t applied = 0;  // keys whose end has passed
    Pose pose = Pose::Identity();
    Eigen::Vector3d ropeFrom = Eigen::Vector3d::Zero(), ropeTo = Eigen::Vector3d::Zero();
    std::vector<std::array<EndCarrier, 2>> ropeCarriers;  // by rope key
    // Presence (components): the episode in force, or none.
    std::size_t episode = kNone;
    bool present = true, carried = false;
    std::size_t group = 0;  // its robot's, its carrier's, or its own: bodies of one group are not tested together
    std::size_t ownGroup = 0;
    bool moves = false;  // it may move where it is (not in the grid of what stands)
    // The latest placement.
    std::size_t placedAt = kNone;
    std::vector<PlacedPiece> placed;
    std::unique_ptr<btConvexShape> ropeShape;
    Aabb bounds;
    std::size_t subjectAt = kNone;  // the sample at which it is tested
    bool dynamic = false;           // in the list of bodies that move
};

struct GridEntry {
    std::size_t body;
    double from, to;
};

class PoseAudit {
public:
    PoseAudit(const PoseAuditInput& input, const AuditSettings& settings) : input_(input), settings_(settings) {
        const std::size_t n = input.bodies.size();
        states_.resize(n);
        std::map<std::string, std::size_t> robotGroups;
        for (std::size_t b = 0; b < n; ++b) {
            const AuditedBody& spec = input.bodies[b];
            if (spec.kind == Kind::robot_part || spec.kind == Kind::rope) robotGroups.emplace(spec.group, robotGroups.size());
        }
        robotGroupCount_ = robotGroups.size();
        for (std::size_t b = 0; b < n; ++b) {
            State& s = states_[b];
            const AuditedBody& spec = input.bodies[b];
            s.spec = &spec;
            for (const ShapePiece& piece : spec.pieces) {
                s.pieces.push_back({piece.shape, bullet::makeShape(piece.shape, kAuditMargin), piece.offset});
                s.radius = std::max(s.radius, boundingRadius(piece.shape) + piece.offset.translation().norm());
            }
            if (!spec.keys.empty()) s.pose = spec.keys.front().pose;
            if (!spec.ropeKeys.empty()) {
                s.ropeFrom = spec.ropeKeys.front().from;
                s.ropeTo = spec.ropeKeys.front().to;
            }
            const bool robot = spec.kind == Kind::robot_part || spec.kind == Kind::rope;
            s.ownGroup = robot ? robotGroups.at(spec.group) : robotGroupCount_ + b;
            s.group = s.ownGroup;
            carrierGroups_.emplace_back();
            for (const Presence& p : spec.presence) {
                const auto it = p.carrier.empty() ? robotGroups.end() : robotGroups.find(p.carrier);
                carrierGroups_.back().push_back(it == robotGroups.end() ? kNone : it->second);
            }
            if (spec.kind == Kind::component) s.present = false;
        }
        findRopeCarriers();
        collectMoments();
        buildGrid();
        tasksByGroup_.resize(robotGroupCount_);
        for (const TaskSpan& t : input.tasks)
            if (auto it = robotGroups.find(t.group); it != robotGroups.end()) tasksByGroup_[it->second].push_back(&t);
        for (auto& list : tasksByGroup_)
            std::stable_sort(list.begin(), list.end(), [](const TaskSpan* a, const TaskSpan* b) { return a->start < b->start; });
    }

    PoseAuditReport run(const std::function<void(double, double)>& progress) {
        if (moments_.empty()) return report_;
        const double first = moments_.front(), last = moments_.back();
        // The first moment: everything there is tested against everything.
        floor_ = first;
        applyChanges(first, nullptr);
        ++sample_;
        ++report_.samples;
        for (std::size_t b = 0; b < states_.size(); ++b)
            if (states_[b].present) states_[b].subjectAt = sample_;
        for (std::size_t b = 0; b < states_.size(); ++b)
            if (states_[b].present) test(b, first);
        closeEpisodes();
        std::vector<std::size_t> changed, subjects;
        for (std::size_t i = 1; i < moments_.size(); ++i) {
            const double t0 = moments_[i - 1], t1 = moments_[i];
            floor_ = t0;
            updateActive(t0);
            if (progress && (i & 1023u) == 0) progress(t0 - first, last - first);
            // Enough samples that no point of a moving body moves farther than the resolution.
            double farthest = 0.0;
            for (const auto& [body, end] : active_) farthest = std::max(farthest, displacement(body, t0, t1));
            changed.clear();
            peekChanges(t1, changed);
            if (active_.empty() && changed.empty()) continue;
            ++report_.intervals;
            double wanted = std::ceil(farthest / settings_.resolution);
            if (wanted > static_cast<double>(kMaxSamplesPerInterval)) {
                ++report_.coarse;
                wanted = static_cast<double>(kMaxSamplesPerInterval);
            }
            const auto samples = static_cast<std::size_t>(std::max(1.0, wanted));
            for (std::size_t k = 1; k <= samples; ++k) {
                const bool end = k == samples;
                const double t = end ? t1 : t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(samples);
                ++sample_;
                ++report_.samples;
                subjects.clear();
                if (end) {
                    changed.clear();
                    applyChanges(t1, &changed);
                }
                for (const auto& [body, until] : active_) subjects.push_back(body);
                if (end) subjects.insert(subjects.end(), changed.begin(), changed.end());
                for (std::size_t b : subjects) states_[b].subjectAt = sample_;
                for (std::size_t b : subjects)
                    if (states_[b].present && states_[b].subjectAt == sample_) test(b, t);
                closeEpisodes();
            }
        }
        if (progress) progress(last - first, last - first);
        std::stable_sort(report_.findings.begin(), report_.findings.end(),
                         [](const PoseAuditFinding& a, const PoseAuditFinding& b) { return a.time < b.time; });
        return report_;
    }

private:
    // --- Where bodies are ---------------------------------------------------------------------

    void advance(std::size_t b) {
        State& s = states_[b];
        const AuditedBody& spec = *s.spec;
        if (spec.kind == Kind::rope) {
            while (s.applied < spec.ropeKeys.size() && spec.ropeKeys[s.applied].end <= floor_) {
                s.ropeFrom = spec.ropeKeys[s.applied].from;
                s.ropeTo = spec.ropeKeys[s.applied].to;
                ++s.applied;
            }
            return;
        }
        while (s.applied < spec.keys.size() && spec.keys[s.applied].end <= floor_) s.pose = spec.keys[s.applied++].pose;
    }

    // The key of body b in force at t (kNone: none), and the pose it moves from.
    Pose poseAt(std::size_t b, double t) {
        advance(b);
        const State& s = states_[b];
        const std::vector<PoseKey>& keys = s.spec->keys;
        Pose at = s.pose;
        std::size_t j = s.applied;
        while (j < keys.size() && keys[j].end <= t) at = keys[j++].pose;
        if (j < keys.size() && keys[j].start < t) return screwInterpolate(at, keys[j].pose, (t - keys[j].start) / (keys[j].end - keys[j].start));
        return at;
    }

    std::pair<Eigen::Vector3d, Eigen::Vector3d> ropeAt(std::size_t b, double t) {
        advance(b);
        const State& s = states_[b];
        const std::vector<RopeKey>& keys = s.spec->ropeKeys;
        Eigen::Vector3d from = s.ropeFrom, to = s.ropeTo;
        std::size_t j = s.applied;
        while (j < keys.size() && keys[j].end <= t) {
            from = keys[j].from;
            to = keys[j].to;
            ++j;
        }
        if (j >= keys.size() || keys[j].start >= t) return {from, to};
        const RopeKey& k = keys[j];
        const double f = (t - k.start) / (k.end - k.start);
        auto end = [&](const Eigen::Vector3d& old, const Eigen::Vector3d& now, const EndCarrier& c) -> Eigen::Vector3d {
            if (old == now) return old;
            if (c.body == kNone) return old + f * (now - old);
            // Carried: the carrier's motion so far applied to where the end was.
            const std::vector<PoseKey>& ck = input_.bodies[c.body].keys;
            const Pose& before = ck[c.key - 1].pose;
            return poseAt(c.body, t) * (before.inverse() * old);
        };
        const std::array<EndCarrier, 2>& carriers = s.ropeCarriers[j];
        return {end(from, k.from, carriers[0]), end(to, k.to, carriers[1])};
    }

    // How far any point of body b moves from t0 to t1: over quarters of the span, the chord of
    // its origin plus its turn times its radius, and 1% more (a quarter of a slew is within 1% of
    // its arc for the turns rubicon's robots take in a step).
    double displacement(std::size_t b, double t0, double t1) {
        double total = 0.0;
        if (states_[b].spec->kind == Kind::rope) {
            auto previous = ropeAt(b, t0);
            double a = 0.0, c = 0.0;
            for (int q = 1; q <= 4; ++q) {
                const auto now = ropeAt(b, t0 + (t1 - t0) * q / 4.0);
                a += (now.first - previous.first).norm();
                c += (now.second - previous.second).norm();
                previous = now;
            }
            total = std::max(a, c);
        } else {
            Pose previous = poseAt(b, t0);
            for (int q = 1; q <= 4; ++q) {
                const Pose now = poseAt(b, t0 + (t1 - t0) * q / 4.0);
                total += (now.translation() - previous.translation()).norm() +
                    Eigen::AngleAxisd(previous.linear().transpose() * now.linear()).angle() * states_[b].radius;
                previous = now;
            }
        }
        return 1.01 * total;
    }

    // Places body b's pieces at t (once a sample).
    void place(std::size_t b, double t) {
        State& s = states_[b];
        if (s.placedAt == sample_) return;
        s.placedAt = sample_;
        s.placed.clear();
        s.bounds = Aabb{};
        if (s.spec->kind == Kind::rope) {
            const auto [from, to] = ropeAt(b, t);
            const Eigen::Vector3d along = to - from;
            const double length = along.norm();
            if (length < tolerance::kShortestRope) return;
            const CylinderShape cylinder{s.spec->ropeRadius, 0.5 * length};
            Pose pose = Pose::Identity();
            pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), along / length).toRotationMatrix();
            pose.translation() = 0.5 * (from + to);
            s.ropeShape = bullet::makeShape(cylinder, kAuditMargin);
            s.placed.push_back({toBt(pose), boundsOf(cylinder, pose)});
        } else {
            const Pose pose = poseAt(b, t);
            for (const Piece& piece : s.pieces) {
                const Pose at = pose * piece.offset;
                s.placed.push_back({toBt(at), boundsOf(piece.description, at)});
            }
        }
        for (const PlacedPiece& p : s.placed) {
            s.bounds.min = s.bounds.min.cwiseMin(p.bounds.min);
            s.bounds.max = s.bounds.max.cwiseMax(p.bounds.max);
        }
    }
    const btConvexShape* shapeOf(std::size_t b, std::size_t piece) const {
        const State& s = states_[b];
        return s.spec->kind == Kind::rope ? s.ropeShape.get() : s.pieces[piece].shape.get();
    }

    // --- Set-up -------------------------------------------------------------------------------

    // A moving end of a rope goes with the part of its robot whose key over the same span carries
    // it from where it was to where it is; otherwise along its chord.
    void findRopeCarriers() {
        for (std::size_t r = 0; r < states_.size(); ++r) {
            const AuditedBody& rope = input_.bodies[r];
            if (rope.kind != Kind::rope) continue;
            std::vector<std::size_t> parts;
            for (std::size_t b = 0; b < states_.size(); ++b)
                if (input_.bodies[b].kind == Kind::robot_part && input_.bodies[b].group == rope.group) parts.push_back(b);
            std::vector<std::size_t> cursor(parts.size(), 0);
            State& s = states_[r];
            s.ropeCarriers.assign(rope.ropeKeys.size(), {});
            for (std::size_t k = 1; k < rope.ropeKeys.size(); ++k) {
                const RopeKey& key = rope.ropeKeys[k];
                const RopeKey& before = rope.ropeKeys[k - 1];
                for (std::size_t i = 0; i < parts.size(); ++i) {
                    const std::vector<PoseKey>& keys = input_.bodies[parts[i]].keys;
                    std::size_t& j = cursor[i];
                    while (j < keys.size() && keys[j].end < key.end) ++j;
                    if (j == 0 || j >= keys.size() || keys[j].end != key.end || keys[j].start != key.start) continue;
                    const Pose motion = keys[j].pose * keys[j - 1].pose.inverse();
                    const std::array<std::pair<Eigen::Vector3d, Eigen::Vector3d>, 2> ends{{{before.from, key.from}, {before.to, key.to}}};
                    for (int e = 0; e < 2; ++e)
                        if (s.ropeCarriers[k][e].body == kNone && (motion * ends[e].first - ends[e].second).norm() <= kRopeCarryTolerance)
                            s.ropeCarriers[k][e] = {parts[i], j};
                }
            }
        }
    }

    void collectMoments() {
        for (std::size_t b = 0; b < states_.size(); ++b) {
            const AuditedBody& spec = input_.bodies[b];
            for (std::size_t k = 0; k < spec.keys.size(); ++k) {
                const PoseKey& key = spec.keys[k];
                moments_.push_back(key.start);
                moments_.push_back(key.end);
                const bool still = k > 0 && key.pose.matrix() == spec.keys[k - 1].pose.matrix();
                if (key.start < key.end && !still) motions_.push_back({key.start, key.end, b});
                else if (k > 0 && !still) jumps_.push_back({key.end, b});
            }
            for (std::size_t k = 0; k < spec.ropeKeys.size(); ++k) {
                const RopeKey& key = spec.ropeKeys[k];
                moments_.push_back(key.start);
                moments_.push_back(key.end);
                const bool still = k > 0 && key.from == spec.ropeKeys[k - 1].from && key.to == spec.ropeKeys[k - 1].to;
                if (key.start < key.end && !still) motions_.push_back({key.start, key.end, b});
                else if (k > 0 && !still) jumps_.push_back({key.end, b});
            }
            for (const Presence& p : spec.presence) {
                moments_.push_back(p.from);
                changes_.push_back({p.from, b});
                if (std::isfinite(p.to)) {
                    moments_.push_back(p.to);
                    changes_.push_back({p.to, b});
                }
            }
        }
        std::sort(moments_.begin(), moments_.end());
        moments_.erase(std::unique(moments_.begin(), moments_.end()), moments_.end());
        std::sort(motions_.begin(), motions_.end(), [](const Motion& a, const Motion& b) { return a.start < b.start; });
        auto byTime = [](const Change& a, const Change& b) { return a.time < b.time; };
        std::stable_sort(jumps_.begin(), jumps_.end(), byTime);
        std::stable_sort(changes_.begin(), changes_.end(), byTime);
    }

    // Whether body b moves during [from, to).
    bool movesWithin(std::size_t b, double from, double to) const {
        for (const PoseKey& k : input_.bodies[b].keys)
            if (k.end > from && k.start < to) return true;
        return false;
    }

    // What stands still for a while goes into the grid for that while: site bodies that never
    // move, and each component's standing episodes in which it does not move.
    void buildGrid() {
        for (std::size_t b = 0; b < states_.size(); ++b) {
            State& s = states_[b];
            const AuditedBody& spec = input_.bodies[b];
            if (spec.kind == Kind::robot_part || spec.kind == Kind::rope) {
                s.moves = true;
                continue;
            }
            auto enter = [&](double from, double to) {
                floor_ = -kInfinity;
                const Pose pose = poseAt(b, from);
                for (const Piece& piece : s.pieces) {
                    AuditShape shape{piece.description, bullet::makeShape(piece.description, kAuditMargin), pose * piece.offset, {}, spec.name};
                    shape.bounds = boundsOf(piece.description, shape.pose);
                    standing_.push_back(std::move(shape));
                    entries_.push_back({b, from, to});
                }
            };
            if (spec.kind == Kind::site) {
                const double from = spec.keys.empty() ? -kInfinity : spec.keys.front().end;
                if (movesWithin(b, from, kInfinity)) s.moves = true;
                else enter(-kInfinity, kInfinity);
                continue;
            }
            for (const Presence& p : spec.presence)
                if (p.carrier.empty() && !movesWithin(b, p.from, p.to)) enter(p.from, p.to);
        }
        // Reset what enter() moved.
        for (State& s : states_) {
            s.applied = 0;
            if (!s.spec->keys.empty()) s.pose = s.spec->keys.front().pose;
        }
        grid_.emplace(standing_);
        for (std::size_t b = 0; b < states_.size(); ++b)
            if (states_[b].moves) {
                states_[b].dynamic = true;
                dynamic_.push_back(b);
            }
    }

    // --- Time ---------------------------------------------------------------------------------

    void updateActive(double t0) {
        std::erase_if(active_, [&](const std::pair<std::size_t, double>& a) { return a.second <= t0; });
        while (nextMotion_ < motions_.size() && motions_[nextMotion_].start <= t0) {
            const Motion& m = motions_[nextMotion_++];
            if (m.end > t0) active_.push_back({m.body, m.end});
        }
    }

    // Bodies that jump or change presence at t, without applying anything.
    void peekChanges(double t, std::vector<std::size_t>& into) const {
        for (std::size_t j = nextJump_; j < jumps_.size() && jumps_[j].time <= t; ++j) into.push_back(jumps_[j].body);
        for (std::size_t j = nextChange_; j < changes_.size() && changes_[j].time <= t; ++j) into.push_back(changes_[j].body);
    }

    // Applies the presence changes at or before t; collects the bodies that jump or change then.
    void applyChanges(double t, std::vector<std::size_t>* changed) {
        for (; nextJump_ < jumps_.size() && jumps_[nextJump_].time <= t; ++nextJump_)
            if (changed) changed->push_back(jumps_[nextJump_].body);
        for (; nextChange_ < changes_.size() && changes_[nextChange_].time <= t; ++nextChange_) {
            const std::size_t b = changes_[nextChange_].body;
            State& s = states_[b];
            const std::vector<Presence>& episodes = input_.bodies[b].presence;
            std::size_t e = s.episode == kNone ? 0 : s.episode;
            while (e < episodes.size() && episodes[e].to <= t) ++e;
            const bool present = e < episodes.size() && episodes[e].from <= t;
            s.episode = present ? e : kNone;
            s.present = present;
            s.carried = present && !episodes[e].carrier.empty();
            const std::size_t carrier = present ? carrierGroups_[b][e] : kNone;
            s.group = s.carried && carrier != kNone ? carrier : s.ownGroup;
            // A carried component, or one that moves where it stands, is looked at as a mover.
            const bool dynamic = present && (s.carried || movesWithin(b, episodes[e].from, episodes[e].to));
            if (dynamic != s.dynamic) {
                s.dynamic = dynamic;
                if (dynamic) dynamic_.push_back(b);
                else std::erase(dynamic_, b);
            }
            if (changed) changed->push_back(b);
        }
        if (changed) {
            std::sort(changed->begin(), changed->end());
            changed->erase(std::unique(changed->begin(), changed->end()), changed->end());
            std::erase_if(*changed,
                          [&](std::size_t b) { return std::any_of(active_.begin(), active_.end(), [&](const auto& a) { return a.first == b; }); });
        }
    }

    // --- Tests --------------------------------------------------------------------------------

    bool testable(std::size_t a, std::size_t b) const {
        if (a == b) return false;
        const State& sa = states_[a];
        const State& sb = states_[b];
        if (!sa.present || !sb.present) return false;
        if (sa.spec->kind == Kind::site && sb.spec->kind == Kind::site) return false;
        return sa.group != sb.group;
    }

    // Ranks a finding's two bodies: the one that moves (a robot's) names it.
    int rank(std::size_t b) const {
        const State& s = states_[b];
        if (s.spec->kind == Kind::robot_part || s.spec->kind == Kind::rope) return 0;
        if (s.carried) return 1;
        return s.spec->kind == Kind::component ? 2 : 3;
    }

    std::string taskOf(std::size_t b, double t) const {
        const State& s = states_[b];
        if (s.spec->kind == Kind::component) return s.episode == kNone ? std::string() : s.spec->presence[s.episode].task;
        if (s.spec->kind == Kind::site || s.ownGroup >= tasksByGroup_.size()) return {};
        const TaskSpan* found = nullptr;
        for (const TaskSpan* span : tasksByGroup_[s.ownGroup]) {
            if (span->start > t) break;
            if (span->end >= t) found = span;
        }
        return found ? found->task : std::string();
    }

    double pairDepth(const btConvexShape* a, const btTransform& ta, const btConvexShape* b, const btTransform& tb) {
        ++report_.pairTests;
        btGjkEpaSolver2::sResults result;
        if (!btGjkEpaSolver2::Penetration(a, ta, b, tb, btVector3(1, 0, 0), result)) return 0.0;
        const double depth = -result.distance;
        report_.deepest = std::max(report_.deepest, depth);
        return depth;
    }

    // Subject a against everything it may touch, at t.
    void test(std::size_t a, double t) {
        place(a, t);
        const State& sa = states_[a];
        if (sa.placed.empty()) return;
        // Another subject of this sample is tested against a once, by the lower index.
        auto skip = [&](std::size_t b) { return !testable(a, b) || (states_[b].subjectAt == sample_ && b < a); };
        for (std::size_t p = 0; p < sa.placed.size(); ++p)
            grid_->forCandidates(sa.placed[p].bounds, [&](std::size_t i) {
                const GridEntry& e = entries_[i];
                if (t < e.from || t >= e.to || skip(e.body)) return;
                const double depth = pairDepth(shapeOf(a, p), sa.placed[p].transform, standing_[i].shape.get(), toBt(standing_[i].pose));
                if (depth > settings_.tolerance) hit(a, e.body, depth, t);
            });
        for (std::size_t b : dynamic_) {
            if (skip(b)) continue;
            place(b, t);
            const State& sb = states_[b];
            if (sb.placed.empty() || !sa.bounds.overlaps(sb.bounds)) continue;
            double deepest = 0.0;
            for (std::size_t p = 0; p < sa.placed.size(); ++p)
                for (std::size_t q = 0; q < sb.placed.size(); ++q)
                    if (sa.placed[p].bounds.overlaps(sb.placed[q].bounds))
                        deepest = std::max(deepest, pairDepth(shapeOf(a, p), sa.placed[p].transform, shapeOf(b, q), sb.placed[q].transform));
            if (deepest > settings_.tolerance) hit(a, b, deepest, t);
        }
    }

    void hit(std::size_t a, std::size_t b, double depth, double t) {
        if (rank(b) < rank(a)) std::swap(a, b);
        std::string task = taskOf(a, t);
        if (task.empty()) task = taskOf(b, t);
        const auto key = std::make_pair(std::min(a, b), std::max(a, b));
        auto it = open_.find(key);
        if (it != open_.end() && report_.findings[it->second.finding].task != task) {
            open_.erase(it);
            it = open_.end();
        }
        if (it == open_.end()) {
            open_[key] = {report_.findings.size(), sample_};
            report_.findings.push_back({task, t, input_.bodies[a].name, input_.bodies[b].name, depth});
            return;
        }
        it->second.lastSample = sample_;
        PoseAuditFinding& f = report_.findings[it->second.finding];
        if (depth > f.depth) {
            f.depth = depth;
            f.time = t;
        }
    }

    // An episode ends at a sample that tested one of its bodies and did not find it again.
    void closeEpisodes() {
        std::erase_if(open_, [&](const auto& entry) {
            const auto& [key, episode] = entry;
            if (episode.lastSample == sample_) return false;
            return states_[key.first].subjectAt == sample_ || states_[key.second].subjectAt == sample_ || !states_[key.first].present ||
                !states_[key.second].present;
        });
    }

    struct Motion {
        double start, end;
        std::size_t body;
    };
    struct Change {
        double time;
        std::size_t body;
    };
    struct Episode {
        std::size_t finding, lastSample;
    };

    const PoseAuditInput& input_;
    AuditSettings settings_;
    PoseAuditReport report_;
    std::vector<State> states_;
    std::vector<std::vector<std::size_t>> carrierGroups_;  // by body, by presence: the carrier's group or kNone
    std::size_t robotGroupCount_ = 0;
    std::vector<std::vector<const TaskSpan*>> tasksByGroup_;
    std::vector<double> moments_;
    std::vector<Motion> motions_;
    std::vector<Change> jumps_, changes_;
    std::size_t nextMotion_ = 0, nextJump_ = 0, nextChange_ = 0;
    std::vector<std::pair<std::size_t, double>> active_;  // bodies moving now, until when
    std::vector<AuditShape> standing_;
    std::vector<GridEntry> entries_;
    std::optional<ObstacleGrid> grid_;
    std::vector<std::size_t> dynamic_;
    double floor_ = -kInfinity;  // no pose is asked for before this time again
    std::size_t sample_ = 0;
    std::map<std::pair<std::size_t, std::size_t>, Episode> open_;
};

}  // namespace

PoseAuditReport auditPoses(const PoseAuditInput& input, const AuditSettings& settings, const std::function<void(double, double)>& progress) {
    PoseAudit audit(input, settings);
    return audit.run(progress);
}

}  // namespace rubicon::engine
