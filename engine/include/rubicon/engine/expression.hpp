#pragma once
// A compiled arithmetic expression: a short postfix program over numbered value slots. Motion
// rules and frame transforms are stored this way; parsing them is the loaders' job.

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

namespace rubicon::engine {

// The angle equal to v up to whole half-turns that lies within a quarter-turn of p, in
// (p - pi/2, p + pi/2]: the axis of a vehicle that drives both ways (the motion language's axis()).
double axisAngle(double p, double v);

class Expression {
public:
    enum class Op : std::uint8_t {
        constant,
        slot,
        negate,
        add,
        subtract,
        multiply,
        divide,
        sin,
        cos,
        tan,
        atan2,
        sqrt,
        abs,
        min,
        max,
        sign,  // -1, 0 or +1 (0 within 1e-9 of zero)
        axis,  // axis(p, v): v moved by whole half-turns to within a quarter-turn of p
    };
    struct Instruction {
        Op op = Op::constant;
        std::uint32_t slot = 0;  // for Op::slot
        double value = 0.0;      // for Op::constant
    };

    // The deepest evaluation stack a program may need; loaders reject deeper expressions.
    static constexpr std::uint32_t kMaxStack = 64;

    Expression() : Expression(constantValue(0.0)) {}
    // Throws std::invalid_argument when the program does not leave exactly one value or needs
    // more than kMaxStack entries.
    explicit Expression(std::vector<Instruction> program);

    static Expression constant(double value) { return Expression(constantValue(value)); }
    static Expression slotValue(std::uint32_t slot) { return Expression(std::vector<Instruction>{{Op::slot, slot, 0.0}}); }

    // Evaluates with the given slot values; a slot beyond the span reads as 0.
    double evaluate(std::span<const double> slots) const noexcept {
        if (program_.size() == 1) {
            const Instruction& only = program_[0];
            if (only.op == Op::constant) return only.value;
            return only.slot < slots.size() ? slots[only.slot] : 0.0;
        }
        return run(slots);
    }

    bool dependsOn(std::uint32_t slot) const;
    // True when the value is an affine function of the slot (a + b * slot, with a and b free of it).
    bool isAffineIn(std::uint32_t slot) const;
    // The value if the program reads no slot.
    std::optional<double> constantResult() const;
    // The slot if the program is exactly one slot read.
    std::optional<std::uint32_t> singleSlot() const;

    const std::vector<Instruction>& program() const { return program_; }

private:
    double run(std::span<const double> slots) const noexcept;
    static std::vector<Instruction> constantValue(double v) { return {{Op::constant, 0, v}}; }
    std::vector<Instruction> program_;
};

}  // namespace rubicon::engine
