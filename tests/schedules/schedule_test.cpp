// Schedules in MS Project's XML (docs/schedules.md): a file MS Project wrote, read with its
// counts; each bad input located; the linking rule (names, fields, through unlinked and summary
// tasks, lags); a plan with a schedule simulated, written out and read in again.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/schedules/run_schedule.hpp"
#include "rubicon/schedules/schedule.hpp"
#include "rubicon/schedules/schedule_link.hpp"
#include "rubicon/schedules/schedule_writer.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;
using schedules::LinkType;
namespace fs = std::filesystem;

namespace {

fs::path sample(const std::string& name) { return test::sourceRoot() / "tests/data/schedules" / name; }

std::string fileText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The first diagnostic of a schedule that is refused.
Diagnostic refusal(const std::string& xml) {
    try {
        schedules::parseMsProject(xml, "bad.xml");
    } catch (const InputError& e) {
        return e.diagnostics().all().front();
    }
    ADD_FAILURE() << "the schedule was read";
    return {};
}

std::string task(int uid, const std::string& name, const std::string& more = "", const std::string& duration = "PT1H0M0S") {
    return "<Task><UID>" + std::to_string(uid) + "</UID><Name>" + name + "</Name><Duration>" + duration + "</Duration>" + more + "</Task>\n";
}
std::string link(int from, int type = 1, int lag = 0) {
    return "<PredecessorLink><PredecessorUID>" + std::to_string(from) + "</PredecessorUID><Type>" + std::to_string(type) + "</Type><LinkLag>" +
        std::to_string(lag) + "</LinkLag></PredecessorLink>";
}
std::string project(const std::string& tasks) {
    return "<?xml version=\"1.0\"?>\n<Project xmlns=\"http://schemas.microsoft.com/project\">\n<Tasks>\n" + tasks + "</Tasks>\n</Project>\n";
}

std::vector<schedules::PlanTaskRef> planTasks() { return {{"T-1", "W-1"}, {"T-2", "W-2"}, {"G-1", ""}}; }

std::vector<std::optional<schedules::LinkedTask>> linkByName(const std::string& xml, const std::string& pattern, Diagnostics& d) {
    schedules::LinkRule rule;
    rule.pattern = pattern;
    return schedules::linkSchedule(schedules::parseMsProject(xml, "s.xml"), rule, planTasks(), d);
}

}  // namespace

TEST(MsProject, TheTaskLinksSampleMsProject2019WroteIsReadWithItsCounts) {
    const schedules::Schedule s = schedules::readMsProject(sample("task-links-project2019-mspdi.xml"));
    EXPECT_EQ(s.tasks.size(), 17u);
    EXPECT_EQ(s.links(), 8u);
    EXPECT_EQ(s.resources.size(), 1u);
    EXPECT_EQ(s.assignments, 16u);
    std::map<LinkType, int> types;
    for (const auto& t : s.tasks)
        for (const auto& l : t.predecessors) ++types[l.type];
    EXPECT_EQ(types[LinkType::finish_start], 5);
    EXPECT_EQ(types[LinkType::start_start], 1);
    EXPECT_EQ(types[LinkType::start_finish], 1);
    EXPECT_EQ(types[LinkType::finish_finish], 1);
    ASSERT_NE(s.task(0), nullptr);
    EXPECT_TRUE(s.task(0)->summary);
    EXPECT_DOUBLE_EQ(s.task(0)->duration, 96 * 3600.0);
    ASSERT_NE(s.task(4), nullptr);
    EXPECT_EQ(s.task(4)->name, "Task 2");
    EXPECT_DOUBLE_EQ(s.task(4)->duration, 8 * 3600.0);
    ASSERT_EQ(s.task(4)->predecessors.size(), 1u);
    EXPECT_EQ(s.task(4)->predecessors[0].predecessorUid, 3);
    // 4800 tenths of a minute: 8 hours (one working day, as MS Project shows it).
    EXPECT_DOUBLE_EQ(s.task(4)->predecessors[0].lag, 8 * 3600.0);
    EXPECT_DOUBLE_EQ(s.task(10)->predecessors[0].lag, 80 * 3600.0);
    EXPECT_EQ(s.startDate.value_or(""), "2018-10-18T08:00:00");
}

TEST(MsProject, IsoDurations) {
    EXPECT_EQ(schedules::parseIsoDuration("PT8H0M0S"), 28800.0);
    EXPECT_EQ(schedules::parseIsoDuration("PT0.5H"), 1800.0);
    EXPECT_EQ(schedules::parseIsoDuration("P1DT2H"), 93600.0);
    EXPECT_EQ(schedules::parseIsoDuration("PT90S"), 90.0);
    for (const char* bad : {"", "P", "PT", "8H", "PT8X", "PT1M2H", "P1Y", "PT-1H", "PT1H1H"}) EXPECT_FALSE(schedules::parseIsoDuration(bad)) << bad;
}

TEST(MsProject, ATruncatedFileIsRefusedWhereItEnds) {
    const std::string whole = fileText(sample("task-links-project2019-mspdi.xml"));
    const Diagnostic d = refusal(whole.substr(0, whole.size() / 2));
    EXPECT_NE(d.message.find("not well-formed XML"), std::string::npos) << d.message;
    EXPECT_GT(d.where.line, 800u);
    EXPECT_EQ(d.where.path(), "bad.xml");
}

TEST(MsProject, BadInputIsLocatedAtTheTaskAndField) {
    Diagnostic d = refusal(project(task(1, "A") + task(2, "B", "", "PT8X")));
    EXPECT_EQ(d.where.line, 5u);
    EXPECT_NE(d.message.find("task UID 2 'B': its Duration 'PT8X' is not an ISO 8601 duration"), std::string::npos) << d.message;

    d = refusal(project(task(1, "A") + task(2, "B", link(7))));
    EXPECT_EQ(d.where.line, 5u);
    EXPECT_NE(d.message.find("task UID 2 'B': its predecessor UID 7 is no task of the file"), std::string::npos) << d.message;

    d = refusal(project(task(1, "A") + task(1, "B")));
    EXPECT_NE(d.message.find("two tasks have UID 1"), std::string::npos) << d.message;

    d = refusal("<?xml version=\"1.0\"?>\n<Gantt/>\n");
    EXPECT_NE(d.message.find("has <Project> at its root"), std::string::npos) << d.message;
    EXPECT_EQ(d.where.line, 2u);
}

TEST(ScheduleLink, ByNameThroughUnlinkedAndSummaryTasksWithTheirLags) {
    Diagnostics d;
    // Place W-1; a summary of two unlinked tasks (Cure 3 h after it, with a 1 h lag; Inspect
    // 30 min); then G-1 after the summary; Place W-2 after Place W-1 with a lag of 10 min.
    const std::string xml =
        project(task(1, "Place W-1") + "<Task><UID>2</UID><Name>Curing</Name><OutlineLevel>1</OutlineLevel><Summary>1</Summary></Task>\n" +
                "<Task><UID>3</UID><Name>Cure</Name><OutlineLevel>2</OutlineLevel><Duration>PT3H0M0S</Duration>" + link(1, 1, 600) +
                "</Task>\n<Task><UID>4</UID><Name>Inspect</Name><OutlineLevel>2</OutlineLevel><Duration>PT0H30M0S</Duration></Task>\n" +
                task(5, "Grout G-1", link(2), "PT2H0M0S") + task(6, "Place W-2", link(1, 1, 100)));
    schedules::LinkRule rule;
    rule.pattern = "Place {component}";
    auto linked = schedules::linkSchedule(schedules::parseMsProject(xml, "s.xml"), rule, planTasks(), d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    ASSERT_TRUE(linked[0] && linked[1]);
    EXPECT_TRUE(linked[0]->predecessors.empty());
    ASSERT_EQ(linked[1]->predecessors.size(), 1u);
    EXPECT_EQ(linked[1]->predecessors[0].task, 0u);
    EXPECT_DOUBLE_EQ(linked[1]->predecessors[0].lag, 600.0);
    EXPECT_FALSE(linked[2]);  // "Grout G-1" does not fit "Place {component}"

    // By task id, G-1 comes after the summary: after Cure (1 h lag + 3 h), after W-1 (Inspect has
    // no predecessor, so it constrains nothing).
    rule.pattern = "Grout {task}";
    Diagnostics d2;
    linked = schedules::linkSchedule(schedules::parseMsProject(xml, "s.xml"), rule, planTasks(), d2);
    ASSERT_FALSE(d2.hasErrors()) << d2.formatAll();
    ASSERT_TRUE(linked[2]);
    EXPECT_DOUBLE_EQ(linked[2]->duration, 7200.0);
    EXPECT_TRUE(linked[2]->predecessors.empty());  // its predecessor W-1 is linked by no rule here

    // By a field whose value is a task id or a component id.
    const std::string fields =
        project(task(1, "a", "<ExtendedAttribute><FieldID>188743731</FieldID><Value>W-1</Value></ExtendedAttribute>") +
                task(2, "b", link(1, 1, 60) + "<ExtendedAttribute><FieldID>188743731</FieldID><Value>G-1</Value></ExtendedAttribute>"));
    rule.by = schedules::LinkRule::By::field;
    rule.field = "Text1";
    Diagnostics d3;
    linked = schedules::linkSchedule(schedules::parseMsProject(fields, "s.xml"), rule, planTasks(), d3);
    ASSERT_FALSE(d3.hasErrors()) << d3.formatAll();
    ASSERT_TRUE(linked[0] && linked[2]);
    ASSERT_EQ(linked[2]->predecessors.size(), 1u);
    EXPECT_EQ(linked[2]->predecessors[0].task, 0u);
    EXPECT_DOUBLE_EQ(linked[2]->predecessors[0].lag, 360.0);
}

TEST(ScheduleLink, BadLinksAreLocated) {
    Diagnostics d;
    linkByName(project(task(1, "Place W-1") + task(2, "Place W-9")), "Place {component}", d);
    ASSERT_TRUE(d.hasErrors());
    EXPECT_NE(d.all()[0].message.find("task UID 2 'Place W-9': its name names 'W-9', no component the plan places"), std::string::npos)
        << d.formatAll();
    EXPECT_EQ(d.all()[0].where.line, 5u);

    Diagnostics cycle;
    linkByName(project(task(1, "Place W-1", link(3)) + task(2, "Place W-2", link(1)) + task(3, "Cure", link(2))), "Place {component}", cycle);
    ASSERT_TRUE(cycle.hasErrors());
    EXPECT_NE(cycle.all()[0].message.find("the schedule's links form a cycle"), std::string::npos) << cycle.formatAll();

    Diagnostics type;
    linkByName(project(task(1, "Place W-1") + task(2, "Place W-2", link(1, 3))), "Place {component}", type);
    ASSERT_TRUE(type.hasErrors());
    EXPECT_NE(type.all()[0].message.find("its link from UID 1 is start-to-start"), std::string::npos) << type.formatAll();
    EXPECT_EQ(type.all()[0].where.line, 5u);

    Diagnostics placeholder;
    linkByName(project(task(1, "Place W-1")), "Place", placeholder);
    ASSERT_TRUE(placeholder.hasErrors());
    EXPECT_NE(placeholder.all()[0].message.find("a name pattern has either {component} or {task}"), std::string::npos);

    Diagnostics nothing;
    linkByName(project(task(1, "Lift W-1")), "Place {component}", nothing);
    ASSERT_TRUE(nothing.hasErrors());
    EXPECT_NE(nothing.all()[0].message.find("the rule links no task"), std::string::npos);

    Diagnostics twice;
    linkByName(project(task(1, "Place W-1") + task(2, "Place W-1")), "Place {component}", twice);
    ASSERT_TRUE(twice.hasErrors());
    EXPECT_NE(twice.all()[0].message.find("are both linked to the plan's task 'T-1'"), std::string::npos);
}

namespace {

const std::string kCrewPlan =
    "plan: schedule test\n"
    "site: {ground: {size: [20, 20]}}\n"
    "components: {}\n"
    "agents:\n"
    "  crew-a: {crew: 2, hourly_cost: 1000}\n"
    "  crew-b: {crew: 1, hourly_cost: 1000}\n"
    "SCHEDULE"
    "tasks:\n"
    "  - {id: G-1, crew: crew-a, duration: 1 h}\n"
    "  - {id: G-2, crew: crew-b, duration: 1 h, after: [G-3]}\n"
    "  - {id: G-3, crew: crew-a, duration: 1 h, after: [{task: G-1, lag: 30 min}]}\n";

scenes::TaskPlan crewPlan(const std::string& schedule) {
    std::string text = kCrewPlan;
    text.replace(text.find("SCHEDULE"), 8, schedule);
    return scenes::loadTaskPlan(test::writeFile("crew.plan.yaml", text));
}

const scenes::TaskOutcome& outcome(const scenes::SimulationResult& r, const std::string& id) {
    for (const auto& t : r.tasks)
        if (t.id == id) return t;
    throw std::out_of_range(id);
}

}  // namespace

TEST(PlanSchedule, ALagDelaysTheTaskAndTheScheduleReplacesTheLinkedTasksAfterAndDurations) {
    scenes::TaskPlan plan = crewPlan("");
    scenes::SimulationResult r = scenes::simulate(plan);
    EXPECT_DOUBLE_EQ(outcome(r, "G-3").start, 3600.0 + 1800.0);  // G-1's end, plus the lag
    EXPECT_DOUBLE_EQ(outcome(r, "G-2").start, 3600.0 + 1800.0 + 3600.0);

    // erection.xml: "Do G-1" 2 h; Cure 3 h after it with a 1 h lag; "Do G-2" 1.5 h after Cure.
    fs::copy_file(sample("erection.xml"), test::temporaryFolder() / "erection.xml", fs::copy_options::overwrite_existing);
    plan = crewPlan("schedule: {file: erection.xml, link: {by: name, pattern: \"Do {task}\"}}\n");
    r = scenes::simulate(plan);
    EXPECT_DOUBLE_EQ(outcome(r, "G-1").end, 7200.0);
    EXPECT_DOUBLE_EQ(outcome(r, "G-2").start, 7200.0 + 3600.0 + 3 * 3600.0);  // not after G-3: the schedule replaces its `after`
    EXPECT_DOUBLE_EQ(outcome(r, "G-2").end - outcome(r, "G-2").start, 5400.0);
    EXPECT_DOUBLE_EQ(outcome(r, "G-3").start, 7200.0 + 1800.0);  // unlinked: its own `after`
}

TEST(PlanSchedule, BadSchedulesRefuseThePlanAtTheirPlace) {
    fs::copy_file(sample("erection.xml"), test::temporaryFolder() / "erection.xml", fs::copy_options::overwrite_existing);
    try {
        crewPlan("schedule: {file: erection.xml, link: {by: name, pattern: \"Place {component}\"}}\n");
        FAIL() << "the plan was loaded";
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("crew.plan.yaml:7:"), std::string::npos) << e.diagnostics().formatAll();
        EXPECT_NE(e.diagnostics().formatAll().find("the rule links no task"), std::string::npos) << e.diagnostics().formatAll();
    }
    test::writeFile("broken.xml", "<?xml version=\"1.0\"?>\n<Project>\n<Tasks>\n<Task><UID>1</UID>\n");
    try {
        crewPlan("schedule: {file: broken.xml, link: {by: field, field: Text1}}\n");
        FAIL() << "the plan was loaded";
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("broken.xml:4:19: error: not well-formed XML"), std::string::npos) << e.diagnostics().formatAll();
    }
}

// A schedule in, a plan simulated, its schedule written out and read in again: the same tasks and
// links, and a plan linked to the export by its field Text1 gets the same predecessors.
TEST(PlanSchedule, MsProjectInPlanSimulateOutAndInAgainKeepsTasksAndLinks) {
    fs::copy_file(sample("erection.xml"), test::temporaryFolder() / "erection.xml", fs::copy_options::overwrite_existing);
    const scenes::TaskPlan plan = crewPlan("schedule: {file: erection.xml, link: {by: name, pattern: \"Do {task}\"}}\n");
    const fs::path run = test::writeRunFolder(plan, test::temporaryFolder() / "run", false);
    const scenes::RunReport report = scenes::readRunReport(run / "report.json");
    const schedules::ExportedSchedule out = schedules::scheduleOfRun(report);
    const std::optional<long long> start = schedules::parseStartDate("2027-01-04T08:00");
    ASSERT_TRUE(start);
    const std::string xml = schedules::writeMsProject(out, *start);
    const fs::path written = test::writeFile("exported.xml", xml);
    const schedules::Schedule back = schedules::readMsProject(written);
    ASSERT_EQ(back.tasks.size(), plan.tasks.size());
    for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
        EXPECT_EQ(back.tasks[t].name, plan.tasks[t].id);
        EXPECT_EQ(back.tasks[t].fields.at("Text1"), plan.tasks[t].id);
        ASSERT_EQ(back.tasks[t].predecessors.size(), plan.tasks[t].predecessors.size());
        for (std::size_t k = 0; k < plan.tasks[t].predecessors.size(); ++k) {
            EXPECT_EQ(back.tasks[t].predecessors[k].predecessorUid, static_cast<long long>(plan.tasks[t].predecessors[k] + 1));
            EXPECT_DOUBLE_EQ(back.tasks[t].predecessors[k].lag, plan.tasks[t].lagAfter(k));
        }
        EXPECT_DOUBLE_EQ(back.tasks[t].duration, std::round(report.tasks[t].end - report.tasks[t].start));
    }
    EXPECT_EQ(back.resources.size(), 2u);
    EXPECT_EQ(back.assignments, 3u);
    EXPECT_EQ(back.startDate.value_or(""), "2027-01-04T08:00:00");

    // In again, linked by Text1: the same predecessors and lags.
    fs::copy_file(written, test::temporaryFolder() / "erection.xml", fs::copy_options::overwrite_existing);
    const scenes::TaskPlan again = crewPlan("schedule: {file: erection.xml, link: {by: field, field: Text1}}\n");
    for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
        EXPECT_EQ(again.tasks[t].predecessors, plan.tasks[t].predecessors) << plan.tasks[t].id;
        EXPECT_EQ(again.tasks[t].predecessorLags.size(), again.tasks[t].predecessors.size());
        for (std::size_t k = 0; k < plan.tasks[t].predecessors.size(); ++k) EXPECT_DOUBLE_EQ(again.tasks[t].lagAfter(k), plan.tasks[t].lagAfter(k));
    }
    // The CSV: a row a task, each with its predecessors.
    const std::string csv = schedules::writeScheduleCsv(out, *start);
    EXPECT_TRUE(csv.starts_with(schedules::kScheduleCsvHeader));
    EXPECT_NE(csv.find("G-2,crew,crew-b,crew-b,,21600.000,27000.000,5400.000,2027-01-04T14:00:00,2027-01-04T15:30:00,G-1+14400.000,true,"),
              std::string::npos)
        << csv;
}

// A robot task linked by its component: the paper's panel goes up no earlier than 10 minutes
// after the standing wall, as the schedule says (its own `after` has no lag).
TEST(PlanSchedule, RobotTasksAreLinkedByTheirComponents) {
    std::ifstream in(test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string root = test::sourceRoot().string();
    for (std::size_t at; (at = text.find("../../")) != std::string::npos;) text.replace(at, 6, root + "/");
    text.replace(text.find("tasks:"), 6, "schedule: {file: panel.xml, link: {by: name, pattern: \"Place {component}\"}}\ntasks:");
    test::writeFile("panel.xml", project(task(1, "Place W-standing") + task(2, "Deliver") + task(3, "Place W-panel", link(1, 1, 100) + link(2))));
    const scenes::TaskPlan plan = scenes::loadTaskPlan(test::writeFile("panel.plan.yaml", text));
    ASSERT_EQ(plan.tasks[1].predecessors, std::vector<std::size_t>{0});
    EXPECT_EQ(plan.tasks[1].predecessorLags, std::vector<double>{600.0});
    const scenes::SimulationResult r = scenes::simulate(plan);
    ASSERT_TRUE(outcome(r, "T-panel").feasible) << outcome(r, "T-panel").reason;
    EXPECT_DOUBLE_EQ(outcome(r, "T-panel").start, outcome(r, "T-standing").end + 600.0);
}
