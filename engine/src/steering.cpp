// Steering: a segment of configuration space as the robot's own motion steps (steering.hpp).
#include "rubicon/engine/steering.hpp"
#include "rubicon/engine/tolerances.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rubicon::engine {

namespace {

constexpr double kAligned = 1e-9;      // radians between a driver's direction and the displacement
constexpr double kBracketEnd = 1e-15;  // a search bracket this narrow (of the sampled span) is a point
constexpr double kReached = 1e-6;      // of a parameter's step: the segment's end is reached
constexpr double kNothing = 1e-12;     // a displacement this small is none

double angleBetween(const std::vector<double>& u, const std::vector<double>& v) {
    double dot = 0.0, uu = 0.0, vv = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) {
        dot += u[i] * v[i];
        uu += u[i] * u[i];
        vv += v[i] * v[i];
    }
    if (uu <= 0.0 || vv <= 0.0) return std::numbers::pi;
    return std::acos(std::clamp(dot / std::sqrt(uu * vv), -1.0, 1.0));
}

}  // namespace

Steering::Steering(const RobotModel& model) : model_(model) {
    const std::size_t n = model.parameterCount();
    kind_.assign(n, Kind::fixed);
    scale_.assign(n, 1.0);
    for (std::size_t p = 0; p < n; ++p) {
        if (!model.parameter(p).steppable()) continue;
        const StepEffect& e = model.stepEffect(p);
        const bool alone = e.rules.empty() && e.changed.size() == 1 && e.changed[0] == p;
        kind_[p] = alone ? Kind::direct : Kind::driver;
        scale_[p] = model.parameter(p).step;
        if (alone) direct_.push_back(p);
        else drivers_.push_back(p);
    }
    for (std::size_t d : drivers_) {
        moves_.push_back(model.stepEffect(d).changed);
        for (std::size_t q : moves_.back())
            if (kind_[q] == Kind::fixed) {
                kind_[q] = Kind::driven;
                scale_[q] = model.parameter(d).step;
            }
    }
    for (std::size_t p = 0; p < n; ++p)
        if (kind_[p] != Kind::fixed) searched_.push_back(p);
    // Which direct parameter turns each driver's direction: the one that changes it when it moves
    // a quarter of a turn (or a tenth of its range) from the initial configuration.
    const std::vector<double> q0 = model.initialValues();
    for (std::size_t i = 0; i < drivers_.size(); ++i) {
        std::vector<double> u0, u1;
        driveDirection(i, q0, u0);
        std::optional<std::size_t> orient;
        for (std::size_t o : direct_) {
            const ParameterSpec& spec = model.parameter(o);
            const double shift = spec.angular() ? std::numbers::pi / 2 : 0.1 * (spec.maximum - spec.minimum);
            std::vector<double> q = q0;
            q[o] = q[o] + shift <= spec.maximum ? q[o] + shift : q[o] - shift;
            driveDirection(i, q, u1);
            if (angleBetween(u0, u1) > tolerance::kSameDirection) {
                orient = o;
                break;
            }
        }
        orients_.push_back(orient);
    }
}

void Steering::driveDirection(std::size_t driver, std::span<const double> q, std::vector<double>& out) const {
    const std::size_t d = drivers_[driver];
    const MotionStep step = fullStep(model_, d, +1);
    std::vector<double> after(q.size());
    applyStep(model_, q, step, after);
    const std::vector<std::size_t>& moves = moves_[driver];
    out.resize(moves.size());
    for (std::size_t j = 0; j < moves.size(); ++j) out[j] = (after[moves[j]] - q[moves[j]]) / step.magnitude;
}

void Steering::staircase(std::vector<double>& cur, std::span<const double> to, const std::vector<std::size_t>& which,
                         std::vector<MotionStep>& steps) const {
    std::vector<std::size_t> total(which.size()), taken(which.size(), 0);
    for (std::size_t i = 0; i < which.size(); ++i) {
        const double step = model_.parameter(which[i]).step;
        total[i] = static_cast<std::size_t>(std::ceil(std::abs(to[which[i]] - cur[which[i]]) / step - kReached));
    }
    std::vector<double> next(cur.size());
    for (;;) {
        // The parameter furthest behind its share of the way goes next (the lowest on ties).
        std::optional<std::size_t> pick;
        for (std::size_t i = 0; i < which.size(); ++i) {
            if (taken[i] >= total[i]) continue;
            if (!pick || taken[i] * total[*pick] < taken[*pick] * total[i]) pick = i;
        }
        if (!pick) return;
        const std::size_t p = which[*pick];
        const double remaining = to[p] - cur[p];
        MotionStep step = fullStep(model_, p, remaining > 0 ? +1 : -1);
        step.magnitude = std::min(step.magnitude, std::abs(remaining));
        applyStep(model_, cur, step, next);
        if (++taken[*pick] == total[*pick]) next[p] = to[p];  // land on it exactly
        cur.swap(next);
        steps.push_back(step);
    }
}

std::optional<double> Steering::alignment(std::size_t i, std::span<const double> cur, const std::vector<double>& delta) const {
    const std::size_t o = *orients_[i];
    const std::vector<std::size_t>& moves = moves_[i];
    // Turn the driver's direction onto the displacement, either way along it: the turn that
    // aligns it, of the candidates the least turning (forwards on a tie).
    const ParameterSpec& spec = model_.parameter(o);
    std::vector<double> u;
    driveDirection(i, cur, u);
    std::optional<double> best;
    auto consider = [&](double value) {
        if (value < spec.minimum - kLimitSlack || value > spec.maximum + kLimitSlack) return;
        std::vector<double> q(cur.begin(), cur.end());
        q[o] = value;
        std::vector<double> w;
        driveDirection(i, q, w);
        const double angle = angleBetween(w, delta);
        if (std::min(angle, std::numbers::pi - angle) > kAligned * 1e3) return;
        if (!best || std::abs(value - cur[o]) < std::abs(*best - cur[o]) - tolerance::kSame) best = value;
    };
    if (moves.size() == 2 && spec.angular()) {
        // A direction that turns with the parameter (rules 3 and 4): the turn is the angle between
        // them, or that less half a turn (backwards).
        const double turn = std::atan2(delta[1], delta[0]) - std::atan2(u[1], u[0]);
        for (int k = -3; k <= 3; ++k) consider(cur[o] + turn + k * std::numbers::pi);
    }
    if (best) return best;
    // Otherwise: search the parameter's range for where it points that way.
    const double lo = spec.angular() ? std::max(spec.minimum, cur[o] - std::numbers::pi) : spec.minimum;
    const double hi = spec.angular() ? std::min(spec.maximum, cur[o] + std::numbers::pi) : spec.maximum;
    constexpr int samples = 720;
    double bestAngle = std::numbers::pi, bestValue = cur[o];
    auto off = [&](double value) {
        std::vector<double> q(cur.begin(), cur.end()), w;
        q[o] = value;
        driveDirection(i, q, w);
        const double angle = angleBetween(w, delta);
        return std::min(angle, std::numbers::pi - angle);
    };
    for (int k = 0; k <= samples; ++k) {
        const double value = lo + (hi - lo) * k / samples;
        if (const double a = off(value); a < bestAngle) bestAngle = a, bestValue = value;
    }
    // Refine by halving the bracket around the best sample.
    double step = (hi - lo) / samples;
    for (int it = 0; it < 60 && step > kBracketEnd; ++it) {
        step *= 0.5;
        for (double value : {bestValue - step, bestValue + step}) {
            if (value < lo || value > hi) continue;
            if (const double a = off(value); a < bestAngle) bestAngle = a, bestValue = value;
        }
    }
    consider(bestValue);
    return best;
}

std::vector<std::size_t> Steering::orienting() const {
    std::vector<std::size_t> out;
    for (const auto& o : orients_)
        if (o && std::find(out.begin(), out.end(), *o) == out.end()) out.push_back(*o);
    return out;
}

bool Steering::headingTowards(std::span<const double> a, std::span<const double> b, std::span<double> out) const {
    bool any = false;
    for (std::size_t i = 0; i < drivers_.size(); ++i) {
        if (!orients_[i]) continue;
        std::vector<double> delta(moves_[i].size());
        double size = 0.0;
        for (std::size_t j = 0; j < moves_[i].size(); ++j) {
            delta[j] = b[moves_[i][j]] - a[moves_[i][j]];
            size = std::max(size, std::abs(delta[j]) / scale_[drivers_[i]]);
        }
        if (size < kReached) continue;
        if (const std::optional<double> v = alignment(i, a, delta)) {
            out[*orients_[i]] = *v;
            any = true;
        }
    }
    return any;
}

bool Steering::steerForward(std::span<const double> a, std::span<const double> b, std::vector<MotionStep>& steps,
                            std::vector<double>& reached) const {
    std::vector<double> cur(a.begin(), a.end()), next(a.size()), u;
    for (std::size_t i = 0; i < drivers_.size(); ++i) {
        const std::vector<std::size_t>& moves = moves_[i];
        std::vector<double> delta(moves.size());
        double size = 0.0;
        for (std::size_t j = 0; j < moves.size(); ++j) {
            delta[j] = b[moves[j]] - cur[moves[j]];
            size = std::max(size, std::abs(delta[j]));
        }
        if (size < kNothing) continue;
        if (const std::optional<std::size_t> o = orients_[i]) {
            const std::optional<double> best = alignment(i, cur, delta);
            if (!best) return false;
            std::vector<double> target(cur);
            target[*o] = *best;
            staircase(cur, target, {*o}, steps);
        }
        // Drive: the amount of the driver's step variable that covers the displacement.
        driveDirection(i, cur, u);
        double along = 0.0, uu = 0.0;
        for (std::size_t j = 0; j < moves.size(); ++j) {
            along += delta[j] * u[j];
            uu += u[j] * u[j];
        }
        if (uu <= 0.0) return false;
        const double amount = along / uu;
        double miss = 0.0;
        for (std::size_t j = 0; j < moves.size(); ++j) miss = std::max(miss, std::abs(delta[j] - amount * u[j]));
        if (miss > kReached * scale_[drivers_[i]]) return false;
        double left = std::abs(amount);
        const double full = model_.parameter(drivers_[i]).step;
        while (left > kReached * full) {
            MotionStep step = fullStep(model_, drivers_[i], amount > 0 ? +1 : -1);
            step.magnitude = std::min(full, left);
            applyStep(model_, cur, step, next);
            cur.swap(next);
            steps.push_back(step);
            left -= step.magnitude;
        }
    }
    staircase(cur, b, direct_, steps);
    for (std::size_t p : searched_)
        if (std::abs(cur[p] - b[p]) > kReached * scale_[p]) return false;
    reached = std::move(cur);
    return true;
}

bool Steering::steer(std::span<const double> a, std::span<const double> b, std::vector<MotionStep>& steps, std::vector<double>& reached) const {
    steps.clear();
    // One way of the pair, always the same, so that a segment sweeps the same space both ways.
    const bool backwards = std::lexicographical_compare(b.begin(), b.end(), a.begin(), a.end());
    if (!backwards) return steerForward(a, b, steps, reached);
    std::vector<MotionStep> forward;
    std::vector<double> ignored;
    if (!steerForward(b, a, forward, ignored)) return false;
    std::vector<double> cur(a.begin(), a.end()), next(a.size());
    for (auto it = forward.rbegin(); it != forward.rend(); ++it) {
        MotionStep step = *it;
        step.direction = -step.direction;
        applyStep(model_, cur, step, next);
        cur.swap(next);
        steps.push_back(step);
    }
    for (std::size_t p : searched_)
        if (std::abs(cur[p] - b[p]) > kReached * scale_[p]) return false;
    reached = std::move(cur);
    return true;
}

double Steering::distance(std::span<const double> a, std::span<const double> b) const {
    double d = 0.0;
    for (std::size_t p : direct_) d += std::abs(b[p] - a[p]) / scale_[p];
    std::vector<double> u;
    for (std::size_t i = 0; i < drivers_.size(); ++i) {
        driveDirection(i, a, u);
        double delta2 = 0.0, u2 = 0.0;
        for (std::size_t j = 0; j < moves_[i].size(); ++j) {
            const double dj = b[moves_[i][j]] - a[moves_[i][j]];
            delta2 += dj * dj;
            u2 += u[j] * u[j];
        }
        if (u2 > 0.0) d += std::sqrt(delta2 / u2) / scale_[drivers_[i]];
    }
    return d;
}

}  // namespace rubicon::engine
