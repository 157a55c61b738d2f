// Writing a simulated schedule as MSPDI and as CSV (docs/schedules.md, "Export").
#include "rubicon/schedules/schedule_writer.hpp"

#include "rubicon/engine/markup_text.hpp"
#include "rubicon/schedules/schedule.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <map>

namespace rubicon::schedules {

namespace {

long long wholeSeconds(double seconds) { return std::llround(seconds); }

// "2027-01-04T08:00:00" of seconds since 1970 (no time zone: the plan's local time).
std::string dateTime(long long epochSeconds) {
    const long long days = epochSeconds >= 0 ? epochSeconds / 86400 : -((-epochSeconds + 86399) / 86400);
    const long long rest = epochSeconds - days * 86400;
    const std::chrono::year_month_day date{std::chrono::sys_days{std::chrono::days{days}}};
    return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}", static_cast<int>(date.year()), static_cast<unsigned>(date.month()),
                       static_cast<unsigned>(date.day()), rest / 3600, rest / 60 % 60, rest % 60);
}

std::string isoDuration(long long seconds) { return fmt::format("PT{}H{}M{}S", seconds / 3600, seconds / 60 % 60, seconds % 60); }

std::string xmlEscaped(std::string_view text) { return markupEscaped(text); }

std::string csvField(std::string_view text) {
    if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
    std::string out = "\"";
    for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string seconds3(double s) { return fmt::format("{:.3f}", s); }

}  // namespace

std::string writeMsProject(const ExportedSchedule& s, long long start) {
    long long finish = start;
    for (const ExportedTask& t : s.tasks) finish = std::max(finish, start + wholeSeconds(t.end));
    std::map<std::string, std::size_t> uidOf;
    for (std::size_t i = 0; i < s.tasks.size(); ++i) uidOf[s.tasks[i].id] = i + 1;
    std::string x;
    x += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n";
    x += std::string(kMsProjectComment) + "\n";
    x += "<Project xmlns=\"http://schemas.microsoft.com/project\">\n";
    x += fmt::format("  <Name>{}</Name>\n  <Title>{}</Title>\n", xmlEscaped(s.plan), xmlEscaped(s.plan));
    x += "  <ScheduleFromStart>1</ScheduleFromStart>\n";
    x += fmt::format("  <StartDate>{}</StartDate>\n  <FinishDate>{}</FinishDate>\n", dateTime(start), dateTime(finish));
    // Continuous time: every day a working day of 24 hours, so that a day in the other tool is a
    // day of the simulation and it moves no task.
    x += "  <CalendarUID>1</CalendarUID>\n  <MinutesPerDay>1440</MinutesPerDay>\n  <MinutesPerWeek>10080</MinutesPerWeek>\n";
    x += "  <DaysPerMonth>30</DaysPerMonth>\n";
    x += "  <ExtendedAttributes>\n    <ExtendedAttribute><FieldID>188743731</FieldID><FieldName>Text1</FieldName>"
         "<Alias>rubicon task</Alias></ExtendedAttribute>\n"
         "    <ExtendedAttribute><FieldID>188743734</FieldID><FieldName>Text2</FieldName>"
         "<Alias>rubicon outcome</Alias></ExtendedAttribute>\n  </ExtendedAttributes>\n";
    x += "  <Calendars>\n    <Calendar>\n      <UID>1</UID>\n      <Name>rubicon continuous time</Name>\n";
    x += "      <IsBaseCalendar>1</IsBaseCalendar>\n      <BaseCalendarUID>-1</BaseCalendarUID>\n      <WeekDays>\n";
    for (int day = 1; day <= 7; ++day)
        x += fmt::format(
            "        <WeekDay><DayType>{}</DayType><DayWorking>1</DayWorking><WorkingTimes><WorkingTime><FromTime>00:00:00</FromTime>"
            "<ToTime>00:00:00</ToTime></WorkingTime></WorkingTimes></WeekDay>\n",
            day);
    x += "      </WeekDays>\n    </Calendar>\n  </Calendars>\n  <Tasks>\n";
    for (std::size_t i = 0; i < s.tasks.size(); ++i) {
        const ExportedTask& t = s.tasks[i];
        const long long from = start + wholeSeconds(t.start), to = start + wholeSeconds(t.end);
        x += "    <Task>\n";
        x += fmt::format("      <UID>{}</UID>\n      <ID>{}</ID>\n      <Name>{}</Name>\n", i + 1, i + 1, xmlEscaped(t.id));
        x += "      <Type>1</Type>\n      <OutlineLevel>1</OutlineLevel>\n";
        x += fmt::format("      <Start>{}</Start>\n      <Finish>{}</Finish>\n", dateTime(from), dateTime(to));
        x += fmt::format("      <Duration>{}</Duration>\n      <DurationFormat>5</DurationFormat>\n", isoDuration(to - from));
        x += fmt::format("      <Milestone>{}</Milestone>\n      <Summary>0</Summary>\n", to == from ? 1 : 0);
        // Start No Earlier Than its simulated start: the links alone would move it earlier where
        // the simulation made it wait for its agents.
        x += fmt::format("      <ConstraintType>4</ConstraintType>\n      <ConstraintDate>{}</ConstraintDate>\n", dateTime(from));
        for (const ExportedLink& link : t.after) {
            auto it = uidOf.find(link.task);
            if (it == uidOf.end()) continue;
            // LinkLag is tenths of a minute; LagFormat shows it in hours, working (5) or elapsed (6).
            x += fmt::format(
                "      <PredecessorLink>\n        <PredecessorUID>{}</PredecessorUID>\n        <Type>1</Type>\n"
                "        <LinkLag>{}</LinkLag>\n        <LagFormat>{}</LagFormat>\n      </PredecessorLink>\n",
                it->second, std::llround(link.lag / 6.0), link.elapsed ? kLagFormatElapsedHours : kLagFormatHours);
        }
        x += fmt::format(
            "      <ExtendedAttribute><FieldID>188743731</FieldID><Value>{}</Value></ExtendedAttribute>\n"
            "      <ExtendedAttribute><FieldID>188743734</FieldID><Value>{}</Value></ExtendedAttribute>\n",
            xmlEscaped(t.id), t.feasible ? std::string("done") : xmlEscaped("rejected: " + t.reasonCode));
        x += "    </Task>\n";
    }
    x += "  </Tasks>\n  <Resources>\n";
    std::map<std::string, std::size_t> resourceOf;
    for (std::size_t r = 0; r < s.agents.size(); ++r) {
        resourceOf[s.agents[r]] = r + 1;
        x += fmt::format("    <Resource>\n      <UID>{}</UID>\n      <ID>{}</ID>\n      <Name>{}</Name>\n      <Type>1</Type>\n    </Resource>\n",
                         r + 1, r + 1, xmlEscaped(s.agents[r]));
    }
    x += "  </Resources>\n  <Assignments>\n";
    std::size_t assignment = 0;
    for (std::size_t i = 0; i < s.tasks.size(); ++i)
        for (const std::string* agent : {&s.tasks[i].agent, &s.tasks[i].crew}) {
            auto it = resourceOf.find(*agent);
            if (agent->empty() || it == resourceOf.end() || (agent == &s.tasks[i].crew && s.tasks[i].crew == s.tasks[i].agent)) continue;
            x += fmt::format(
                "    <Assignment>\n      <UID>{}</UID>\n      <TaskUID>{}</TaskUID>\n      <ResourceUID>{}</ResourceUID>\n"
                "      <Units>1</Units>\n    </Assignment>\n",
                ++assignment, i + 1, it->second);
        }
    x += "  </Assignments>\n</Project>\n";
    return x;
}

std::string writeScheduleCsv(const ExportedSchedule& s, long long start) {
    std::string out(kScheduleCsvHeader);
    for (const ExportedTask& t : s.tasks) {
        std::string after;
        for (const ExportedLink& link : t.after) {
            if (!after.empty()) after += ';';
            after += link.lag > 0.0 ? fmt::format("{}+{}{}", link.task, seconds3(link.lag), link.elapsed ? ":elapsed" : "") : link.task;
        }
        out +=
            fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", csvField(t.id), t.kind, csvField(t.agent), csvField(t.crew),
                        csvField(t.component), seconds3(t.start), seconds3(t.end), seconds3(t.end - t.start), dateTime(start + wholeSeconds(t.start)),
                        dateTime(start + wholeSeconds(t.end)), csvField(after), t.feasible ? "true" : "false", t.reasonCode);
    }
    return out;
}

}  // namespace rubicon::schedules
