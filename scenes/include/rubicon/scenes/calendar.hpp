#pragma once
// A plan's working calendar (docs/task-plans.md, "calendar"): when work happens, in a time zone,
// and the dates of a run's seconds. A run's time stays seconds from the calendar's start; this
// turns those seconds into dates and says which of them are working time.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rubicon::scenes {

// A stretch of a day, in seconds from its local midnight: [from, to).
struct DaySpan {
    int from = 0, to = 0;
};

struct WorkingCalendar {
    std::string start;     // the local date and time of second 0, as ISO 8601 without offset: 2027-04-05T08:00:00
    std::string timeZone;  // an IANA name (UTC by default)
    // Working hours by weekday, Monday first; each day's spans sorted and apart. Breaks already
    // taken out of them.
    std::array<std::vector<DaySpan>, 7> week;
    std::vector<DaySpan> breaks;        // as the plan gave them (taken out of every day)
    std::vector<std::string> holidays;  // ISO dates, sorted, no work on them

    // Second 0 as seconds since 1970 (UTC); set by prepare().
    std::int64_t startUtc = 0;

    // Checks the zone, the start and the dates (throws std::invalid_argument with a sentence).
    void prepare();

    bool working(double t) const;
    // The first working instant at or after t (t itself where it is working time).
    double nextWorking(double t) const;
    // Where the working stretch that holds t ends (t itself where t is not working time).
    double endOfWorking(double t) const;
    // Seconds of working time in [a, b).
    double workingTimeBetween(double a, double b) const;
    // When `work` seconds of working time are done, from t on (pausing outside working time).
    double afterWorkingTime(double t, double work) const;
    // The working stretches that overlap [a, b), clipped to it.
    std::vector<std::pair<double, double>> workingStretches(double a, double b) const;
    // The share of each working day in [a, b) that lies in working time, summed: a run from 08:00
    // on Monday to 12:00 on Tuesday in an eight-hour day is 1.5 working days.
    double workingDays(double a, double b) const;
    // t as ISO 8601 local time with the zone's offset then, to the second: 2027-04-05T08:00:00+02:00.
    std::string isoTime(double t) const;
    // t for people, to the minute, with the weekday and the zone's abbreviation: Fri 2027-04-30 16:50 CEST.
    std::string displayTime(double t) const;
    // For charts' time axes: the local day (days since 1970) that holds t; the run second of a
    // local time `secondsOfDay` into local day `day` (a time the clocks skip: the change itself);
    // t as local time in strftime's terms ("%a %d", "%H:%M").
    std::int32_t localDayOf(double t) const { return localDay(t); }
    double atLocalTime(std::int32_t day, int secondsOfDay) const;
    std::string localText(double t, const char* format) const;
    // Second 0 given as an ISO 8601 time with its offset (report.json's calendar.start), which
    // settles a local time the clocks pass twice; after prepare().
    void setStartFromIsoWithOffset(const std::string& iso);

private:
    std::vector<std::int32_t> holidayDays_;  // days since 1970-01-01, sorted
    // The working stretches of the local day `day` (days since 1970), in run seconds.
    std::vector<std::pair<double, double>> stretchesOfDay(std::int32_t day) const;
    std::int32_t localDay(double t) const;
};

// "08:00-12:00" as a span (24:00 may end one); false where it is not one.
bool parseDaySpan(const std::string& text, DaySpan& span);
// "2027-04-05" as days since 1970; false where it is not a date of the calendar.
bool parseIsoDate(const std::string& text, std::int32_t& day);

}  // namespace rubicon::scenes
