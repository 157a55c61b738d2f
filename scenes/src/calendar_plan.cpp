// A plan's working calendar: start, time zone, hours by weekday, breaks, holidays.
#include "calendar_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>

namespace rubicon::scenes::detail {

namespace {

using text::MapReader;
using text::YamlFile;

constexpr std::array<std::string_view, 7> kDays{"mon", "tue", "wed", "thu", "fri", "sat", "sun"};

// MS Project's standard calendar, what a scheduler expects where nothing is said.
std::vector<DaySpan> standardDay() { return {{8 * 3600, 12 * 3600}, {13 * 3600, 17 * 3600}}; }

// A list of "HH:MM-HH:MM" spans that do not overlap, sorted.
std::optional<std::vector<DaySpan>> readSpans(const YamlFile& file, const YAML::Node& node, std::string_view what, Diagnostics& d) {
    if (!node.IsSequence()) {
        d.error(file.locate(node), fmt::format("{} is a list of spans like [\"08:00-12:00\", \"13:00-17:00\"]", what));
        return std::nullopt;
    }
    std::vector<std::pair<DaySpan, YAML::Node>> spans;
    bool ok = true;
    for (const YAML::Node& item : node) {
        const auto text = text::readString(file, item, what, d);
        DaySpan span;
        if (!text) {
            ok = false;
        } else if (!parseDaySpan(*text, span)) {
            d.error(file.locate(item), fmt::format("'{}' is not a span of a day: write it as 08:00-12:00 (from before to, 24:00 at most)", *text));
            ok = false;
        } else {
            spans.emplace_back(span, item);
        }
    }
    std::stable_sort(spans.begin(), spans.end(), [](const auto& a, const auto& b) { return a.first.from < b.first.from; });
    for (std::size_t i = 1; i < spans.size(); ++i)
        if (spans[i].first.from < spans[i - 1].first.to) {
            d.error(file.locate(spans[i].second),
                    fmt::format("'{}' overlaps '{}' in {}", spans[i].second.Scalar(), spans[i - 1].second.Scalar(), what));
            ok = false;
        }
    if (!ok) return std::nullopt;
    std::vector<DaySpan> out;
    for (const auto& [span, item] : spans) out.push_back(span);
    return out;
}

// The day's spans with the breaks taken out.
std::vector<DaySpan> withoutBreaks(const std::vector<DaySpan>& day, const std::vector<DaySpan>& breaks) {
    std::vector<DaySpan> out = day;
    for (const DaySpan& b : breaks) {
        std::vector<DaySpan> next;
        for (const DaySpan& s : out) {
            if (b.to <= s.from || b.from >= s.to) {
                next.push_back(s);
                continue;
            }
            if (s.from < b.from) next.push_back({s.from, b.from});
            if (b.to < s.to) next.push_back({b.to, s.to});
        }
        out = std::move(next);
    }
    return out;
}

}  // namespace

std::optional<WorkingCalendar> readCalendar(const YamlFile& file, const YAML::Node& node, Diagnostics& d) {
    const std::size_t errorsBefore = d.errorCount();
    MapReader map(file, node, "'calendar'", d);
    if (!map.valid()) return std::nullopt;
    WorkingCalendar calendar;
    calendar.timeZone = "UTC";
    std::optional<YAML::Node> startNode = map.required("start"), zoneNode = map.optional("time_zone");
    if (startNode) calendar.start = text::readString(file, *startNode, "'start' (a local date and time)", d).value_or("");
    if (zoneNode) calendar.timeZone = text::readString(file, *zoneNode, "'time_zone' (an IANA name)", d).value_or("UTC");

    std::array<std::vector<DaySpan>, 7> hours;
    hours.fill(standardDay());
    hours[5].clear();
    hours[6].clear();
    if (auto n = map.optional("hours")) {
        MapReader days(file, *n, "'hours'", d);
        if (days.valid()) {
            if (auto w = days.optional("weekdays"))
                if (auto spans = readSpans(file, *w, "'weekdays'", d))
                    for (std::size_t i = 0; i < 5; ++i) hours[i] = *spans;
            for (std::size_t i = 0; i < kDays.size(); ++i)
                if (auto day = days.optional(kDays[i]))
                    if (auto spans = readSpans(file, *day, fmt::format("'{}'", kDays[i]), d)) hours[i] = *spans;
            days.finish();
        }
    }
    if (auto n = map.optional("breaks"))
        if (auto spans = readSpans(file, *n, "'breaks'", d)) calendar.breaks = *spans;
    std::vector<std::pair<std::string, YAML::Node>> holidays;
    if (auto n = map.optional("holidays")) {
        if (!n->IsSequence()) d.error(file.locate(*n), "'holidays' is a list of dates like [2027-05-01, 2027-05-08]");
        else
            for (const YAML::Node& item : *n)
                if (auto text = text::readString(file, item, "a holiday (a date)", d)) {
                    std::int32_t day = 0;
                    if (!parseIsoDate(*text, day)) d.error(file.locate(item), fmt::format("'{}' is not a date: write it as 2027-05-01", *text));
                    else calendar.holidays.push_back(*text);
                }
    }
    map.finish();
    if (d.errorCount() > errorsBefore) return std::nullopt;

    for (std::size_t i = 0; i < hours.size(); ++i) calendar.week[i] = withoutBreaks(hours[i], calendar.breaks);
    if (std::all_of(calendar.week.begin(), calendar.week.end(), [](const std::vector<DaySpan>& day) { return day.empty(); })) {
        d.error(file.locate(node), "the calendar has no working time: no weekday has hours left outside its breaks");
        return std::nullopt;
    }
    try {
        calendar.prepare();
    } catch (const std::invalid_argument& e) {
        const bool zone = std::string_view(e.what()).find("time zone") != std::string_view::npos;
        d.error(file.locate(zone && zoneNode ? *zoneNode : *startNode), e.what());
        return std::nullopt;
    }
    return calendar;
}

}  // namespace rubicon::scenes::detail
