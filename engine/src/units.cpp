#include "rubicon/engine/units.hpp"

#include <array>

namespace rubicon::units {

namespace {
constexpr std::array kUnits{
    Unit{"mm", length, millimetre}, Unit{"cm", length, centimetre}, Unit{"m", length, metre},   Unit{"km", length, kilometre},
    Unit{"deg", angle, degree},     Unit{"\u00b0", angle, degree},  Unit{"rad", angle, radian}, Unit{"ms", time, millisecond},
    Unit{"s", time, second},        Unit{"min", time, minute},      Unit{"h", time, hour},      Unit{"d", time, day},
    Unit{"kg", mass, kilogram},     Unit{"t", mass, tonne},
};
}  // namespace

std::optional<Unit> findUnit(std::string_view name) {
    for (const Unit& u : kUnits)
        if (u.name == name) return u;
    return std::nullopt;
}

std::string describe(const Dimension& d) {
    if (d.dimensionless()) return "a plain number";
    std::string numerator, denominator;
    auto add = [](std::string& out, const char* name, int exponent) {
        if (exponent == 0) return;
        if (!out.empty()) out += "*";
        out += name;
        if (exponent != 1) out += "^" + std::to_string(exponent);
    };
    const std::pair<const char*, int> parts[] = {{"length", d.length}, {"angle", d.angle}, {"time", d.time}, {"mass", d.mass}};
    for (auto [name, e] : parts) {
        if (e > 0) add(numerator, name, e);
        if (e < 0) add(denominator, name, -e);
    }
    if (numerator.empty()) numerator = "1";
    return denominator.empty() ? numerator : numerator + "/" + denominator;
}

std::string describeWithArticle(const Dimension& d) {
    if (d == angle) return "an angle";
    if (d == length || d == time || d == mass) return "a " + describe(d);
    return describe(d);
}

double DefaultUnits::factorFor(const Dimension& d) const {
    if (d == units::length) return length;
    if (d == units::angle) return angle;
    if (d == units::time) return time;
    if (d == units::mass) return mass;
    return 1.0;
}

}  // namespace rubicon::units
