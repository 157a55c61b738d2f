#include "rubicon/engine/expression.hpp"
#include "rubicon/engine/tolerances.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace rubicon::engine {

double axisAngle(double p, double v) {
    constexpr double half = std::numbers::pi;
    double k = std::round((v - p) / half);
    double r = v - k * half;
    // (p - 90 deg, p + 90 deg]: at exactly a quarter-turn, keep the forward direction.
    if (r <= p - half / 2) r += half;
    if (r > p + half / 2) r -= half;
    return r;
}

namespace {
// How many values an instruction pops and pushes.
int arity(Expression::Op op) {
    using Op = Expression::Op;
    switch (op) {
        case Op::constant:
        case Op::slot: return 0;
        case Op::negate:
        case Op::sin:
        case Op::cos:
        case Op::tan:
        case Op::sqrt:
        case Op::abs:
        case Op::sign: return 1;
        default: return 2;
    }
}
}  // namespace

Expression::Expression(std::vector<Instruction> program) : program_(std::move(program)) {
    int depth = 0;
    int deepest = 0;
    for (const Instruction& in : program_) {
        int n = arity(in.op);
        if (depth < n) throw std::invalid_argument("expression program pops an empty stack");
        depth = depth - n + 1;
        deepest = std::max(deepest, depth);
    }
    if (depth != 1) throw std::invalid_argument("expression program must leave exactly one value");
    if (deepest > static_cast<int>(kMaxStack)) throw std::invalid_argument("expression is nested too deeply");
}

double Expression::run(std::span<const double> slots) const noexcept {
    std::array<double, kMaxStack> stack;
    std::size_t top = 0;
    for (const Instruction& in : program_) {
        switch (in.op) {
            case Op::constant: stack[top++] = in.value; break;
            case Op::slot: stack[top++] = in.slot < slots.size() ? slots[in.slot] : 0.0; break;
            case Op::negate: stack[top - 1] = -stack[top - 1]; break;
            case Op::sin: stack[top - 1] = std::sin(stack[top - 1]); break;
            case Op::cos: stack[top - 1] = std::cos(stack[top - 1]); break;
            case Op::tan: stack[top - 1] = std::tan(stack[top - 1]); break;
            case Op::sqrt: stack[top - 1] = std::sqrt(stack[top - 1]); break;
            case Op::abs: stack[top - 1] = std::abs(stack[top - 1]); break;
            case Op::sign: {
                const double v = stack[top - 1];
                stack[top - 1] = v > tolerance::kAtTarget ? 1.0 : (v < -tolerance::kAtTarget ? -1.0 : 0.0);
                break;
            }
            default: {
                double b = stack[--top];
                double& a = stack[top - 1];
                switch (in.op) {
                    case Op::add: a = a + b; break;
                    case Op::subtract: a = a - b; break;
                    case Op::multiply: a = a * b; break;
                    case Op::divide: a = a / b; break;
                    case Op::atan2: a = std::atan2(a, b); break;
                    case Op::min: a = std::min(a, b); break;
                    case Op::max: a = std::max(a, b); break;
                    case Op::axis: a = axisAngle(a, b); break;
                    default: break;
                }
            }
        }
    }
    return stack[0];
}

bool Expression::dependsOn(std::uint32_t slot) const {
    return std::any_of(program_.begin(), program_.end(), [slot](const Instruction& in) { return in.op == Op::slot && in.slot == slot; });
}

bool Expression::isAffineIn(std::uint32_t slot) const {
    // 0: free of the slot, 1: affine in it, 2: anything else.
    std::array<int, kMaxStack> kind{};
    std::size_t top = 0;
    for (const Instruction& in : program_) {
        switch (in.op) {
            case Op::constant: kind[top++] = 0; break;
            case Op::slot: kind[top++] = in.slot == slot ? 1 : 0; break;
            case Op::negate: break;
            case Op::sin:
            case Op::cos:
            case Op::tan:
            case Op::sqrt:
            case Op::abs:
            case Op::sign: kind[top - 1] = kind[top - 1] == 0 ? 0 : 2; break;
            default: {
                int b = kind[--top];
                int& a = kind[top - 1];
                switch (in.op) {
                    case Op::add:
                    case Op::subtract: a = std::max(a, b); break;
                    case Op::multiply: a = (a > 0 && b > 0) ? 2 : std::max(a, b); break;
                    case Op::divide: a = b > 0 ? 2 : a; break;
                    default: a = (a > 0 || b > 0) ? 2 : 0; break;
                }
            }
        }
    }
    return kind[0] <= 1;
}

std::optional<double> Expression::constantResult() const {
    if (std::any_of(program_.begin(), program_.end(), [](const Instruction& in) { return in.op == Op::slot; })) return std::nullopt;
    return evaluate({});
}

std::optional<std::uint32_t> Expression::singleSlot() const {
    if (program_.size() == 1 && program_[0].op == Op::slot) return program_[0].slot;
    return std::nullopt;
}

}  // namespace rubicon::engine
