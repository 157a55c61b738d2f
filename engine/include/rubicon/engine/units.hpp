#pragma once
// Units at the edges, SI inside: every quantity rubicon stores is in metres, radians, seconds,
// kilograms (and their products). Files may write any unit this table knows.

#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace rubicon::units {

inline constexpr double metre = 1.0;
inline constexpr double kilometre = 1000.0;
inline constexpr double centimetre = 0.01;
inline constexpr double millimetre = 0.001;
inline constexpr double radian = 1.0;
inline constexpr double degree = std::numbers::pi / 180.0;
inline constexpr double second = 1.0;
inline constexpr double millisecond = 0.001;
inline constexpr double minute = 60.0;
inline constexpr double hour = 3600.0;
inline constexpr double day = 24.0 * hour;
inline constexpr double kilogram = 1.0;
inline constexpr double tonne = 1000.0;

// The physical dimension of a quantity as exponents of length, angle, time and mass.
// Angles are kept apart from plain numbers so that "sin of a length" is an error a user sees.
struct Dimension {
    std::int8_t length = 0;
    std::int8_t angle = 0;
    std::int8_t time = 0;
    std::int8_t mass = 0;

    friend constexpr bool operator==(const Dimension&, const Dimension&) = default;
    constexpr Dimension operator*(const Dimension& o) const {
        return {static_cast<std::int8_t>(length + o.length), static_cast<std::int8_t>(angle + o.angle), static_cast<std::int8_t>(time + o.time),
                static_cast<std::int8_t>(mass + o.mass)};
    }
    constexpr Dimension operator/(const Dimension& o) const {
        return {static_cast<std::int8_t>(length - o.length), static_cast<std::int8_t>(angle - o.angle), static_cast<std::int8_t>(time - o.time),
                static_cast<std::int8_t>(mass - o.mass)};
    }
    constexpr bool dimensionless() const { return *this == Dimension{}; }
};

inline constexpr Dimension dimensionless{};
inline constexpr Dimension length{1, 0, 0, 0};
inline constexpr Dimension angle{0, 1, 0, 0};
inline constexpr Dimension time{0, 0, 1, 0};
inline constexpr Dimension mass{0, 0, 0, 1};

// A named unit: what one of it is in SI.
struct Unit {
    std::string_view name;
    Dimension dimension;
    double toSi;
};

// Looks a unit up by the name files use: mm cm m km, deg ° rad, ms s min h, kg t.
std::optional<Unit> findUnit(std::string_view name);

// "length", "angle", "length^2", "length/time" ... for messages.
std::string describe(const Dimension& d);
// The same with an article where it reads naturally: "a length", "an angle", "length^2".
std::string describeWithArticle(const Dimension& d);

// The default units a file speaks when a number carries no suffix (metres and degrees).
struct DefaultUnits {
    double length = metre;
    double angle = degree;
    double time = second;
    double mass = kilogram;
    // The SI factor of a bare number standing for a quantity of dimension d (1 if d is not basic).
    double factorFor(const Dimension& d) const;
};

}  // namespace rubicon::units
