#pragma once
// How the outputs write a figure (report.json, the lift and calendar parts of it): rounded to what
// it means, so that a report reads well and a difference in the last bit of a double does not show.

#include <cmath>

namespace rubicon::scenes::detail {

// `value` to the nearest 1 / perUnit (milliseconds: 1e3, a hundredth of the currency: 1e2).
// `perUnit` is a power of ten: dividing by it gives the double nearest the decimal, which prints
// as that decimal.
inline double rounded(double value, double perUnit) {
    const double r = std::round(value * perUnit) / perUnit;
    return r == 0.0 ? 0.0 : r;  // no "-0"
}

}  // namespace rubicon::scenes::detail
