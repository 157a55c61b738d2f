#pragma once
// A number as the plans rubicon writes show it: at most `decimals` decimals, no trailing zeros,
// no "-0" (`3000 mm` is `3`, not `3.0000000000000004`).

#include <fmt/format.h>

#include <string>

namespace rubicon::interchange::detail {

inline std::string decimalText(double value, int decimals = 4) {
    std::string s = fmt::format("{:.{}f}", value, decimals);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

}  // namespace rubicon::interchange::detail
