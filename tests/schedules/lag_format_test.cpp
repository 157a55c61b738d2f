// A lag's kind in MSPDI (docs/schedules.md, "Lags in working time"): LagFormat's elapsed forms
// (em, eh, ed, ew, emo) are continuous time, the others working time; the kind passes through
// unlinked tasks only where every part of the path is elapsed; a plan's lags of both kinds go out
// with their LagFormat and come back in the same.
#include <gtest/gtest.h>

#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/schedules/run_schedule.hpp"
#include "rubicon/schedules/schedule.hpp"
#include "rubicon/schedules/schedule_link.hpp"
#include "rubicon/schedules/schedule_writer.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

std::string lagTask(int uid, const std::string& name, const std::string& links = "", const std::string& duration = "PT1H0M0S") {
    return "<Task><UID>" + std::to_string(uid) + "</UID><Name>" + name + "</Name><Duration>" + duration + "</Duration>" + links + "</Task>\n";
}
std::string lagLink(int from, int tenthsOfAMinute, int format) {
    return "<PredecessorLink><PredecessorUID>" + std::to_string(from) + "</PredecessorUID><Type>1</Type><LinkLag>" + std::to_string(tenthsOfAMinute) +
        "</LinkLag><LagFormat>" + std::to_string(format) + "</LagFormat></PredecessorLink>";
}
std::string lagProject(const std::string& tasks) {
    return "<?xml version=\"1.0\"?>\n<Project xmlns=\"http://schemas.microsoft.com/project\">\n<Tasks>\n" + tasks + "</Tasks>\n</Project>\n";
}

std::vector<std::optional<schedules::LinkedTask>> linkLagSchedule(const std::string& xml) {
    schedules::LinkRule rule;
    rule.pattern = "Do {task}";
    Diagnostics d;
    auto linked = schedules::linkSchedule(schedules::parseMsProject(xml, "lags.xml"), rule, {{"T-1", ""}, {"T-2", ""}, {"T-3", ""}}, d);
    EXPECT_FALSE(d.hasErrors()) << d.formatAll();
    return linked;
}

}  // namespace

TEST(LagFormat, ElapsedFormsAreTheEvenCodesFromEmToEmoAndTheirEstimatedForms) {
    for (long long f : {4, 6, 8, 10, 12, 36, 38, 40, 42, 44}) EXPECT_TRUE(schedules::elapsedLagFormat(f)) << f;
    for (long long f : {3, 5, 7, 9, 11, 35, 37, 39, 41, 43, 21, 53, 0}) EXPECT_FALSE(schedules::elapsedLagFormat(f)) << f;
}

TEST(LagFormat, ALinksLagFormatSaysWhetherItsLagIsElapsed) {
    // 1 elapsed day (ed, 8) and 1 working day of 8 hours (d, 7); a link without LagFormat works.
    const schedules::Schedule s = schedules::parseMsProject(
        lagProject(lagTask(1, "Do T-1") + lagTask(2, "Do T-2", lagLink(1, 14400, 8)) +
                   lagTask(3, "Do T-3",
                           lagLink(2, 4800, 7) + "<PredecessorLink><PredecessorUID>1</PredecessorUID><LinkLag>600</LinkLag></PredecessorLink>")),
        "lags.xml");
    ASSERT_EQ(s.tasks[1].predecessors.size(), 1u);
    EXPECT_TRUE(s.tasks[1].predecessors[0].elapsed);
    EXPECT_DOUBLE_EQ(s.tasks[1].predecessors[0].lag, 24 * 3600.0);
    ASSERT_EQ(s.tasks[2].predecessors.size(), 2u);
    EXPECT_FALSE(s.tasks[2].predecessors[0].elapsed);
    EXPECT_DOUBLE_EQ(s.tasks[2].predecessors[0].lag, 8 * 3600.0);
    EXPECT_FALSE(s.tasks[2].predecessors[1].elapsed);
}

TEST(LagFormat, ThroughAnUnlinkedTaskALagStaysElapsedOnlyWhereAllOfThePathIs) {
    // T-1, then "Cure" (no duration) 2 elapsed days after it, then T-2 6 elapsed hours after that:
    // elapsed throughout. T-3 comes after an unlinked "Inspect" of 1 hour (working time): working.
    const auto linked = linkLagSchedule(lagProject(lagTask(1, "Do T-1") + lagTask(2, "Cure", lagLink(1, 28800, 8), "PT0H0M0S") +
                                                   lagTask(3, "Do T-2", lagLink(2, 3600, 6)) + lagTask(4, "Inspect", lagLink(1, 0, 7)) +
                                                   lagTask(5, "Do T-3", lagLink(4, 600, 6))));
    ASSERT_TRUE(linked[1]);
    ASSERT_EQ(linked[1]->predecessors.size(), 1u);
    EXPECT_DOUBLE_EQ(linked[1]->predecessors[0].lag, 54 * 3600.0);
    EXPECT_TRUE(linked[1]->predecessors[0].elapsed);
    ASSERT_TRUE(linked[2]);
    ASSERT_EQ(linked[2]->predecessors.size(), 1u);
    EXPECT_DOUBLE_EQ(linked[2]->predecessors[0].lag, 2 * 3600.0);
    EXPECT_FALSE(linked[2]->predecessors[0].elapsed);
}

// A plan on a calendar with a working and an elapsed lag, simulated, exported (LagFormat 5 and
// 6), read back: each link keeps its kind, and a plan linked to the export gets the same lags.
TEST(LagFormat, TheMsProjectRoundTripKeepsEachLagsFormat) {
    const std::string plan =
        "plan: lag-format\ncalendar:\n  start: 2027-04-30T16:00\nsite:\n  ground: {size: [10, 10]}\ncomponents: {}\nagents:\n"
        "  crew-a: {crew: 1, hourly_cost: 1000}\ntasks:\n  - {id: T-1, crew: crew-a, duration: 30 min}\n"
        "  - {id: T-2, crew: crew-a, duration: 30 min, after: [{task: T-1, elapsed_lag: 48 h}]}\n"
        "  - {id: T-3, crew: crew-a, duration: 30 min, after: [{task: T-2, lag: 2 h}]}\nSCHEDULE";
    auto load = [&](const std::string& schedule) {
        std::string text = plan;
        text.replace(text.find("SCHEDULE"), 8, schedule);
        return scenes::loadTaskPlan(test::writeFile("lag-format.plan.yaml", text));
    };
    const scenes::TaskPlan original = load("");
    const fs::path run = test::writeRunFolder(original, test::temporaryFolder() / "lag-format-run", false);
    const schedules::ExportedSchedule out = schedules::scheduleOfRun(scenes::readRunReport(run / "report.json"));
    const std::string xml = schedules::writeMsProject(out, *schedules::parseStartDate("2027-04-30T16:00"));
    EXPECT_NE(xml.find("<LinkLag>28800</LinkLag>\n        <LagFormat>6</LagFormat>"), std::string::npos) << xml;
    EXPECT_NE(xml.find("<LinkLag>1200</LinkLag>\n        <LagFormat>5</LagFormat>"), std::string::npos) << xml;

    const schedules::Schedule back = schedules::readMsProject(test::writeFile("lag-format.xml", xml));
    ASSERT_EQ(back.tasks.size(), 3u);
    ASSERT_EQ(back.tasks[1].predecessors.size(), 1u);
    EXPECT_TRUE(back.tasks[1].predecessors[0].elapsed);
    ASSERT_EQ(back.tasks[2].predecessors.size(), 1u);
    EXPECT_FALSE(back.tasks[2].predecessors[0].elapsed);

    const scenes::TaskPlan again = load("schedule: {file: lag-format.xml, link: {by: field, field: Text1}}\n");
    for (std::size_t t = 0; t < original.tasks.size(); ++t) {
        EXPECT_EQ(again.tasks[t].predecessors, original.tasks[t].predecessors) << original.tasks[t].id;
        for (std::size_t k = 0; k < original.tasks[t].predecessors.size(); ++k) {
            EXPECT_DOUBLE_EQ(again.tasks[t].lagAfter(k), original.tasks[t].lagAfter(k));
            EXPECT_EQ(again.tasks[t].lagIsElapsed(k), original.tasks[t].lagIsElapsed(k)) << original.tasks[t].id;
        }
    }
    // The CSV marks the elapsed lag.
    const std::string csv = schedules::writeScheduleCsv(out, *schedules::parseStartDate("2027-04-30T16:00"));
    EXPECT_NE(csv.find(",T-1+172800.000:elapsed,"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",T-2+7200.000,"), std::string::npos) << csv;
}
