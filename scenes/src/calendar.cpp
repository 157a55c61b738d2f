// The working calendar's arithmetic: local days and their working stretches, in run seconds.
#include "rubicon/scenes/calendar.hpp"

#include <date/date.h>
#include <date/tz.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace rubicon::scenes {

namespace {

using Seconds = std::chrono::seconds;

const date::time_zone* zoneNamed(const std::string& name) {
    try {
        return date::locate_zone(name);
    } catch (const std::exception&) {
        throw std::invalid_argument(fmt::format("unknown time zone '{}': give an IANA name such as Europe/Paris or Asia/Tokyo", name));
    }
}

bool digits(const std::string& text, std::size_t at, std::size_t count, int& value) {
    if (at + count > text.size()) return false;
    value = 0;
    for (std::size_t i = at; i < at + count; ++i) {
        if (text[i] < '0' || text[i] > '9') return false;
        value = value * 10 + (text[i] - '0');
    }
    return true;
}

// "HH:MM" at `at`, as seconds from midnight (24:00 is the day's end).
bool clockTime(const std::string& text, std::size_t at, int& secondsOfDay) {
    int h = 0, m = 0;
    if (!digits(text, at, 2, h) || at + 2 >= text.size() || text[at + 2] != ':' || !digits(text, at + 3, 2, m)) return false;
    if (m > 59 || h > 24 || (h == 24 && m != 0)) return false;
    secondsOfDay = h * 3600 + m * 60;
    return true;
}

}  // namespace

bool parseIsoDate(const std::string& text, std::int32_t& day) {
    int y = 0, m = 0, d = 0;
    if (text.size() != 10 || !digits(text, 0, 4, y) || text[4] != '-' || !digits(text, 5, 2, m) || text[7] != '-' || !digits(text, 8, 2, d))
        return false;
    const date::year_month_day ymd{date::year{y}, date::month{static_cast<unsigned>(m)}, date::day{static_cast<unsigned>(d)}};
    if (!ymd.ok()) return false;
    day = static_cast<std::int32_t>(date::sys_days{ymd}.time_since_epoch().count());
    return true;
}

bool parseDaySpan(const std::string& text, DaySpan& span) {
    if (text.size() != 11 || text[5] != '-') return false;
    if (!clockTime(text, 0, span.from) || !clockTime(text, 6, span.to)) return false;
    return span.from < 24 * 3600 && span.from < span.to;
}

void WorkingCalendar::prepare() {
    const date::time_zone* zone = zoneNamed(timeZone);
    // The start: a date, then 'T' or a space, then HH:MM and optionally :SS.
    std::int32_t day = 0;
    int time = 0, s = 0;
    const bool hasSeconds = start.size() == 19;
    if ((start.size() != 16 && !hasSeconds) || !parseIsoDate(start.substr(0, 10), day) || (start[10] != 'T' && start[10] != ' ') ||
        !clockTime(start, 11, time) || time >= 24 * 3600 || (hasSeconds && (start[16] != ':' || !digits(start, 17, 2, s) || s > 59)))
        throw std::invalid_argument(fmt::format("'{}' is not a local date and time: write it as 2027-04-05T08:00", start));
    const date::local_seconds local = date::local_days{date::days{day}} + Seconds{time + s};
    // A time a daylight-saving change skips is taken as the change itself.
    startUtc = zone->to_sys(local, date::choose::earliest).time_since_epoch().count();
    start = date::format("%FT%T", local);
    holidayDays_.clear();
    for (const std::string& h : holidays) {
        std::int32_t d = 0;
        if (!parseIsoDate(h, d)) throw std::invalid_argument(fmt::format("'{}' is not a date: write it as 2027-05-01", h));
        holidayDays_.push_back(d);
    }
    std::sort(holidayDays_.begin(), holidayDays_.end());
}

std::int32_t WorkingCalendar::localDay(double t) const {
    const date::sys_seconds at{Seconds{startUtc + std::llround(std::floor(t))}};
    const auto local = zoneNamed(timeZone)->to_local(at);
    return static_cast<std::int32_t>(date::floor<date::days>(local).time_since_epoch().count());
}

std::vector<std::pair<double, double>> WorkingCalendar::stretchesOfDay(std::int32_t day) const {
    std::vector<std::pair<double, double>> out;
    if (std::binary_search(holidayDays_.begin(), holidayDays_.end(), day)) return out;
    const date::local_days local{date::days{day}};
    const unsigned mondayFirst = (date::weekday{local}.c_encoding() + 6u) % 7u;
    const date::time_zone* zone = zoneNamed(timeZone);
    for (const DaySpan& span : week[mondayFirst]) {
        const auto from = zone->to_sys(local + Seconds{span.from}, date::choose::earliest).time_since_epoch().count();
        const auto to = zone->to_sys(local + Seconds{span.to}, date::choose::earliest).time_since_epoch().count();
        if (to > from) out.emplace_back(static_cast<double>(from - startUtc), static_cast<double>(to - startUtc));
    }
    return out;
}

bool WorkingCalendar::working(double t) const {
    for (const auto& [from, to] : stretchesOfDay(localDay(t)))
        if (from <= t && t < to) return true;
    return false;
}

double WorkingCalendar::nextWorking(double t) const {
    const bool anyWork = std::any_of(week.begin(), week.end(), [](const std::vector<DaySpan>& d) { return !d.empty(); });
    if (!anyWork) return std::numeric_limits<double>::infinity();
    // Holidays are finite: past them, some weekday of every week works.
    const std::int32_t first = localDay(t);
    for (std::int32_t day = first; day <= first + static_cast<std::int32_t>(holidayDays_.size()) + 8; ++day)
        for (const auto& [from, to] : stretchesOfDay(day))
            if (to > t) return std::max(from, t);
    return std::numeric_limits<double>::infinity();
}

double WorkingCalendar::endOfWorking(double t) const {
    for (const auto& [from, to] : stretchesOfDay(localDay(t)))
        if (from <= t && t < to) return to;
    return t;
}

std::vector<std::pair<double, double>> WorkingCalendar::workingStretches(double a, double b) const {
    std::vector<std::pair<double, double>> out;
    if (!(b > a)) return out;
    for (std::int32_t day = localDay(a), last = localDay(b); day <= last; ++day)
        for (const auto& [from, to] : stretchesOfDay(day)) {
            const double lo = std::max(from, a), hi = std::min(to, b);
            if (hi > lo) out.emplace_back(lo, hi);
        }
    return out;
}

double WorkingCalendar::workingTimeBetween(double a, double b) const {
    double sum = 0.0;
    for (const auto& [from, to] : workingStretches(a, b)) sum += to - from;
    return sum;
}

double WorkingCalendar::afterWorkingTime(double t, double work) const {
    if (!(work > 0.0)) return t;
    double left = work;
    double from = nextWorking(t);
    while (std::isfinite(from)) {
        const double to = endOfWorking(from);
        if (left <= to - from) return from + left;
        left -= to - from;
        from = nextWorking(to);
    }
    return from;
}

double WorkingCalendar::workingDays(double a, double b) const {
    double days = 0.0;
    if (!(b > a)) return days;
    for (std::int32_t day = localDay(a), last = localDay(b); day <= last; ++day) {
        double whole = 0.0, used = 0.0;
        for (const auto& [from, to] : stretchesOfDay(day)) {
            whole += to - from;
            used += std::max(0.0, std::min(to, b) - std::max(from, a));
        }
        if (whole > 0.0) days += used / whole;
    }
    return days;
}

std::string WorkingCalendar::isoTime(double t) const {
    const date::sys_seconds at{Seconds{startUtc + std::llround(t)}};
    const date::sys_info info = zoneNamed(timeZone)->get_info(at);
    const long long offset = info.offset.count();
    const long long magnitude = offset < 0 ? -offset : offset;
    const date::local_seconds local{at.time_since_epoch() + info.offset};
    return fmt::format("{}{}{:02}:{:02}", date::format("%FT%T", local), offset < 0 ? '-' : '+', magnitude / 3600, magnitude % 3600 / 60);
}

std::string WorkingCalendar::displayTime(double t) const {
    const date::sys_seconds at{Seconds{startUtc + std::llround(t)}};
    const date::sys_info info = zoneNamed(timeZone)->get_info(at);
    const date::local_seconds local{at.time_since_epoch() + info.offset};
    return fmt::format("{} {}", date::format("%a %F %H:%M", local), info.abbrev);
}

double WorkingCalendar::atLocalTime(std::int32_t day, int secondsOfDay) const {
    const date::local_seconds local = date::local_days{date::days{day}} + Seconds{secondsOfDay};
    return static_cast<double>(zoneNamed(timeZone)->to_sys(local, date::choose::earliest).time_since_epoch().count() - startUtc);
}

std::string WorkingCalendar::localText(double t, const char* format) const {
    const date::sys_seconds at{Seconds{startUtc + std::llround(t)}};
    const date::sys_info info = zoneNamed(timeZone)->get_info(at);
    return date::format(format, date::local_seconds{at.time_since_epoch() + info.offset});
}

void WorkingCalendar::setStartFromIsoWithOffset(const std::string& iso) {
    std::int32_t day = 0;
    int time = 0, s = 0, oh = 0, om = 0;
    if (iso.size() != 25 || !parseIsoDate(iso.substr(0, 10), day) || !clockTime(iso, 11, time) || !digits(iso, 17, 2, s) ||
        (iso[19] != '+' && iso[19] != '-') || !digits(iso, 20, 2, oh) || !digits(iso, 23, 2, om))
        throw std::invalid_argument(fmt::format("'{}' is not a date and time with an offset, like 2027-04-30T16:50:00+02:00", iso));
    const std::int64_t offset = (iso[19] == '-' ? -1 : 1) * (oh * 3600 + om * 60);
    startUtc = std::int64_t{day} * 86400 + time + s - offset;
}

}  // namespace rubicon::scenes
