#include "rubicon/engine/robot_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace rubicon::engine {

std::string_view name(TransformId t) { return t == TransformId::base ? "base" : "tool"; }

std::string_view name(Axis a) {
    switch (a) {
        case Axis::x: return "x";
        case Axis::y: return "y";
        case Axis::z: return "z";
        case Axis::psi: return "psi";
        case Axis::phi: return "phi";
        case Axis::theta: return "theta";
    }
    return "?";
}

std::optional<Axis> axisFromName(std::string_view ascii) {
    for (Axis a : {Axis::x, Axis::y, Axis::z, Axis::psi, Axis::phi, Axis::theta})
        if (name(a) == ascii) return a;
    return std::nullopt;
}

std::string ParameterSpec::qualifiedName() const { return fmt::format("{}.{}", name(transform), name(axis)); }

double LoadSpec::capacityAt(double radius) const {
    if (chart.empty()) return maximumMass;
    if (radius <= chart.front().radius) return std::min(maximumMass, chart.front().capacity);
    for (std::size_t i = 1; i < chart.size(); ++i) {
        const LoadChartPoint& a = chart[i - 1];
        const LoadChartPoint& b = chart[i];
        if (radius <= b.radius) {
            double t = (b.radius > a.radius) ? (radius - a.radius) / (b.radius - a.radius) : 1.0;
            return std::min(maximumMass, a.capacity + t * (b.capacity - a.capacity));
        }
    }
    return 0.0;
}

namespace {

std::vector<std::size_t> orderFrames(const std::vector<FrameSpec>& frames) {
    // Parents before children; a cycle is a programming error here (the loader reports it).
    std::vector<std::size_t> order;
    std::vector<int> state(frames.size(), 0);  // 0 new, 1 visiting, 2 done
    auto visit = [&](auto&& self, std::size_t i) -> void {
        if (state[i] == 2) return;
        if (state[i] == 1) throw std::invalid_argument("frame '" + frames[i].name + "' is its own ancestor");
        state[i] = 1;
        if (frames[i].parent) {
            if (*frames[i].parent >= frames.size()) throw std::invalid_argument("frame '" + frames[i].name + "' has no such parent");
            self(self, *frames[i].parent);
        }
        state[i] = 2;
        order.push_back(i);
    };
    for (std::size_t i = 0; i < frames.size(); ++i) visit(visit, i);
    return order;
}

bool rotationDependsOn(const std::vector<FrameSpec>& frames, const SlotLayout& slots, const std::vector<std::size_t>& changed) {
    for (const FrameSpec& f : frames)
        for (const ElementaryTransform& e : f.chain) {
            if (e.kind == ElementaryTransform::Kind::translate) {
                for (const Expression& arg : e.arguments) {
                    int dependent = 0;
                    for (std::size_t p : changed) {
                        if (!arg.dependsOn(slots.value(p))) continue;
                        ++dependent;
                        if (!arg.isAffineIn(slots.value(p))) return true;
                    }
                    if (dependent > 1) return true;
                }
            } else {
                for (std::size_t p : changed)
                    if (e.arguments[0].dependsOn(slots.value(p))) return true;
            }
        }
    return false;
}

}  // namespace

RobotModel::RobotModel(RobotDefinition definition) : def_(std::move(definition)) {
    const std::size_t n = def_.parameters.size();
    if (n > kMaxParameters) throw std::invalid_argument("a robot has at most 12 control parameters");
    if (def_.frames.size() < 2 || def_.frames[0].name != "base" || def_.frames[1].name != "tool")
        throw std::invalid_argument("frames[0] must be 'base' and frames[1] 'tool'");
    if (!(def_.timeStep > 0.0)) throw std::invalid_argument("the time step must be positive");
    for (const ParameterSpec& p : def_.parameters) {
        if (!(p.minimum <= p.maximum) || !(p.initial >= p.minimum && p.initial <= p.maximum) || !(p.step >= 0.0))
            throw std::invalid_argument("parameter " + p.qualifiedName() + " has inconsistent limits");
    }
    for (const MotionRule& r : def_.rules)
        if (r.target >= n) throw std::invalid_argument("a rule targets no parameter");
    for (const PartSpec& part : def_.parts) {
        if (part.frame >= def_.frames.size()) throw std::invalid_argument("part '" + part.name + "' has no frame");
        if (part.rope && (part.rope->fromFrame >= def_.frames.size() || part.rope->toFrame >= def_.frames.size()))
            throw std::invalid_argument("rope '" + part.name + "' names no frame");
    }
    if (def_.load && def_.load->frame >= def_.frames.size()) throw std::invalid_argument("the load names no frame");
    if (def_.frames.size() > kMaxFrames) throw std::invalid_argument("a robot has at most 64 frames");
    frameOrder_ = orderFrames(def_.frames);

    const SlotLayout layout = slots();
    std::vector<bool> hasOwnRule(n, false);
    for (const MotionRule& r : def_.rules) hasOwnRule[r.target] = true;
    effects_.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        StepEffect& effect = effects_[p];
        bool affine = true;
        for (std::size_t r = 0; r < def_.rules.size(); ++r) {
            if (!def_.rules[r].expression.dependsOn(layout.step(p))) continue;
            effect.rules.push_back(r);
            effect.changed.push_back(def_.rules[r].target);
            affine = affine && def_.rules[r].expression.isAffineIn(layout.step(p));
        }
        if (!hasOwnRule[p] && std::find(effect.changed.begin(), effect.changed.end(), p) == effect.changed.end())
            effect.changed.push_back(p);  // rule (2): p <- p + p_step
        std::sort(effect.changed.begin(), effect.changed.end());
        effect.changed.erase(std::unique(effect.changed.begin(), effect.changed.end()), effect.changed.end());
        effect.straight = affine && !rotationDependsOn(def_.frames, layout, effect.changed);
    }
    // Which frames each parameter moves, through the frame's own chain or its ancestors'.
    std::vector<std::uint64_t> readsParameter(def_.frames.size(), 0);  // bit p: frame f reads parameter p
    for (std::size_t index : frameOrder_) {
        const FrameSpec& f = def_.frames[index];
        std::uint64_t reads = f.parent ? readsParameter[*f.parent] : 0;
        for (const ElementaryTransform& e : f.chain)
            for (const Expression& arg : e.arguments)
                for (std::size_t p = 0; p < n; ++p)
                    if (arg.dependsOn(layout.value(p))) reads |= std::uint64_t{1} << p;
        readsParameter[index] = reads;
    }
    for (StepEffect& effect : effects_) {
        std::uint64_t changed = 0;
        for (std::size_t p : effect.changed) changed |= std::uint64_t{1} << p;
        for (std::size_t f = 0; f < def_.frames.size(); ++f)
            if (readsParameter[f] & changed) effect.movedFrames |= std::uint64_t{1} << f;
    }
}

std::optional<std::size_t> RobotModel::findFrame(std::string_view frameName) const {
    for (std::size_t i = 0; i < def_.frames.size(); ++i)
        if (def_.frames[i].name == frameName) return i;
    return std::nullopt;
}

std::vector<std::size_t> RobotModel::findParameterCandidates(std::string_view bareName) const {
    std::vector<std::size_t> found;
    for (std::size_t i = 0; i < def_.parameters.size(); ++i)
        if (engine::name(def_.parameters[i].axis) == bareName) found.push_back(i);
    return found;
}

std::optional<std::size_t> RobotModel::findParameter(std::string_view paramName) const {
    for (std::size_t i = 0; i < def_.parameters.size(); ++i)
        if (def_.parameters[i].qualifiedName() == paramName) return i;
    std::vector<std::size_t> bare = findParameterCandidates(paramName);
    if (bare.size() == 1) return bare.front();
    return std::nullopt;
}

std::vector<double> RobotModel::initialValues() const {
    std::vector<double> values;
    values.reserve(def_.parameters.size());
    for (const ParameterSpec& p : def_.parameters) values.push_back(p.initial);
    return values;
}

}  // namespace rubicon::engine
