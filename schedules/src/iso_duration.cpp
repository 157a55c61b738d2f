// ISO 8601 durations as MSPDI writes them (PT8H0M0S), and the dates of an export's start.
#include <charconv>
#include <chrono>
#include <cmath>

#include "rubicon/schedules/schedule.hpp"
#include "rubicon/schedules/schedule_writer.hpp"

namespace rubicon::schedules {

std::optional<double> parseIsoDuration(const std::string& text) {
    std::size_t at = 0;
    const bool negative = !text.empty() && text[0] == '-';
    if (negative) ++at;
    if (at >= text.size() || text[at] != 'P') return std::nullopt;
    ++at;
    double seconds = 0.0;
    bool inTime = false, anyNumber = false;
    // The units allowed, in order: days before T; hours, minutes, seconds after it. Years and
    // months have no fixed length, so they are refused.
    int lastUnit = -1;
    while (at < text.size()) {
        if (text[at] == 'T') {
            if (inTime) return std::nullopt;
            inTime = true;
            ++at;
            continue;
        }
        const std::size_t begin = at;
        while (at < text.size() && (std::isdigit(static_cast<unsigned char>(text[at])) || text[at] == '.')) ++at;
        if (at == begin || at == text.size()) return std::nullopt;
        double value = 0.0;
        const auto [end, error] = std::from_chars(text.data() + begin, text.data() + at, value);
        if (error != std::errc() || end != text.data() + at || !std::isfinite(value)) return std::nullopt;
        const char unit = text[at++];
        int order = 0;
        double scale = 0.0;
        if (!inTime && unit == 'D') order = 0, scale = 86400.0;
        else if (inTime && unit == 'H') order = 1, scale = 3600.0;
        else if (inTime && unit == 'M') order = 2, scale = 60.0;
        else if (inTime && unit == 'S') order = 3, scale = 1.0;
        else return std::nullopt;
        if (order <= lastUnit) return std::nullopt;
        lastUnit = order;
        seconds += value * scale;
        anyNumber = true;
    }
    if (!anyNumber) return std::nullopt;
    return negative ? -seconds : seconds;
}

std::optional<long long> parseStartDate(const std::string& text) {
    // YYYY-MM-DDThh:mm, exactly.
    if (text.size() != 16 || text[4] != '-' || text[7] != '-' || text[10] != 'T' || text[13] != ':') return std::nullopt;
    auto number = [&](std::size_t from, std::size_t length) -> std::optional<int> {
        int value = 0;
        const auto [end, error] = std::from_chars(text.data() + from, text.data() + from + length, value);
        if (error != std::errc() || end != text.data() + from + length) return std::nullopt;
        return value;
    };
    const auto year = number(0, 4), month = number(5, 2), day = number(8, 2), hour = number(11, 2), minute = number(14, 2);
    if (!year || !month || !day || !hour || !minute || *hour > 23 || *minute > 59) return std::nullopt;
    const std::chrono::year_month_day date{std::chrono::year{*year}, std::chrono::month{static_cast<unsigned>(*month)},
                                           std::chrono::day{static_cast<unsigned>(*day)}};
    if (!date.ok() || *year < 1984) return std::nullopt;  // MS Project's dates begin in 1984
    const long long days = std::chrono::sys_days{date}.time_since_epoch().count();
    return days * 86400LL + *hour * 3600LL + *minute * 60LL;
}

}  // namespace rubicon::schedules
