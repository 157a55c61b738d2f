// Resources choosing the agent (docs/schedules.md, "Resources choose the agent"): a schedule's
// crane resource picks a linked lift's crane, a crew resource its crew; by the resource's name or
// the plan's map; each bad assignment located at its <Assignment> with the task's UID; the file
// MS Project wrote (its tasks assigned to the unassigned resource only); and a plan simulated,
// its schedule written out and read back in choosing the same agents.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon/schedules/run_schedule.hpp"
#include "rubicon/schedules/schedule_resources.hpp"
#include "rubicon/schedules/schedule_writer.hpp"
#include "run_folders.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

// Two cranes that both reach both blocks (45 m apart, 30 m jibs, one's jib above the other's; each
// goes home out of the other's reach after its last lift), two crews; the plan gives every task
// crane-a and crew-a.
std::string resourcePlanText(const std::string& resources) {
    const std::string root = test::sourceRoot().string();
    return fmt::format(R"yaml(plan: resources
site:
  ground: {{size: [120, 100], centre: [20, 0]}}
components:
  B-1: {{kind: block, box: [1, 1, 1], mass: 1 t, delivery: "translate(20, 0, 0.5)", placement: "translate(22, 8, 0.5)", hold: "translate(0, 0, 0.5)"}}
  B-2: {{kind: block, box: [1, 1, 1], mass: 1 t, delivery: "translate(20, 3, 0.5)", placement: "translate(18, 10, 0.5)", hold: "translate(0, 0, 0.5)"}}
agents:
  crane-a:
    robot: {0}/robots/tower-crane.robot.yaml
    behaviour: {0}/behaviours/tower-crane.site.motion
    configure: {{height: 30 m, jib: 30 m}}
    initial: {{theta: 180, x: 10, z: 20}}
    home: "translate(-10, 0, 20)"
  crane-b:
    robot: {0}/robots/tower-crane.robot.yaml
    behaviour: {0}/behaviours/tower-crane.site.motion
    configure: {{height: 50 m, jib: 30 m}}
    placement: "translate(45, 0, 0)"
    initial: {{theta: 0, x: 10, z: 40}}
    home: "translate(55, 0, 40)"
  crew-a: {{crew: 2}}
  crew-b: {{crew: 3}}
schedule: {{file: resources.xml, link: {{by: name, pattern: "Do {{task}}"}}{1}}}
tasks:
  - {{id: T-1, component: B-1, robot: crane-a, crew: crew-a, connect: 1 min}}
  - {{id: T-2, component: B-2, robot: crane-a, crew: crew-a, connect: 1 min, after: [T-1]}}
  - {{id: G-1, crew: crew-a, duration: 10 min, after: [T-2]}}
)yaml",
                       root, resources);
}

// An MSPDI file: each task "Do ID" with the resources named, by name, and more lines as given.
struct ResourceTask {
    std::string id;
    std::vector<std::string> resources;
};
std::string resourceSchedule(const std::vector<ResourceTask>& tasks, const std::vector<std::string>& resources, const std::string& extra = "") {
    std::string x = "<?xml version=\"1.0\"?>\n<Project xmlns=\"http://schemas.microsoft.com/project\">\n<Tasks>\n";
    for (std::size_t t = 0; t < tasks.size(); ++t)
        x += fmt::format("<Task><UID>{}</UID><Name>Do {}</Name><Duration>PT0H10M0S</Duration></Task>\n", t + 1, tasks[t].id);
    x += "</Tasks>\n<Resources>\n";
    for (std::size_t r = 0; r < resources.size(); ++r) x += fmt::format("<Resource><UID>{}</UID><Name>{}</Name></Resource>\n", r + 1, resources[r]);
    x += "</Resources>\n<Assignments>\n";
    for (std::size_t t = 0; t < tasks.size(); ++t)
        for (const std::string& name : tasks[t].resources) {
            const auto r = std::find(resources.begin(), resources.end(), name);
            x += fmt::format("<Assignment><TaskUID>{}</TaskUID><ResourceUID>{}</ResourceUID></Assignment>\n", t + 1,
                             r == resources.end() ? 99 : r - resources.begin() + 1);
        }
    return x + extra + "</Assignments>\n</Project>\n";
}

scenes::TaskPlan resourcePlan(const std::string& resources, const std::string& xml) {
    test::writeFile("resources.xml", xml);
    return scenes::loadTaskPlan(test::writeFile("resources.plan.yaml", resourcePlanText(resources)));
}

// Every error as "FILE:line:column: message", FILE without its folder.
std::vector<std::string> resourceErrors(const std::string& resources, const std::string& xml) {
    std::vector<std::string> out;
    try {
        resourcePlan(resources, xml);
    } catch (const InputError& e) {
        for (const Diagnostic& d : e.diagnostics().all())
            if (d.severity == Severity::error)
                out.push_back(
                    fmt::format("{}:{}:{}: {}", fs::path(d.where.source->path).filename().string(), d.where.line, d.where.column, d.message));
    }
    return out;
}

const std::string kMap = ", resources: {by: map, agents: {Tower crane B: crane-b, Tower crane A: crane-a, Gang 2: crew-b, Site manager: ~}}";
const std::vector<std::string> kResources = {"Tower crane A", "Tower crane B", "Gang 2", "Site manager"};

std::string robotOf(const scenes::TaskPlan& plan, const std::string& id) {
    for (const scenes::TaskSpec& t : plan.tasks)
        if (t.id == id) return plan.robots[t.robot].id;
    return "?";
}
std::string crewOf(const scenes::TaskPlan& plan, const std::string& id) {
    for (const scenes::TaskSpec& t : plan.tasks)
        if (t.id == id) return t.crew ? plan.crews[*t.crew].id : "";
    return "?";
}

}  // namespace

TEST(ScheduleResources, ACraneResourcePicksTheCraneAndACrewResourceTheCrew) {
    const scenes::TaskPlan plan = resourcePlan(
        kMap, resourceSchedule({{"T-1", {"Tower crane B", "Gang 2"}}, {"T-2", {"Site manager"}}, {"G-1", {"Gang 2", "Site manager"}}}, kResources));
    EXPECT_EQ(robotOf(plan, "T-1"), "crane-b");
    EXPECT_EQ(crewOf(plan, "T-1"), "crew-b");
    EXPECT_EQ(robotOf(plan, "T-2"), "crane-a");  // a resource mapped to ~ chooses nobody: the plan's agents stay
    EXPECT_EQ(crewOf(plan, "T-2"), "crew-a");
    EXPECT_EQ(crewOf(plan, "G-1"), "crew-b");
    const scenes::SimulationResult r = scenes::simulate(plan);
    for (const scenes::TaskOutcome& t : r.tasks) EXPECT_TRUE(t.feasible) << t.id << ": " << t.reason;
    EXPECT_EQ(test::taskOutcome(r, "T-1").agents, (std::vector<std::string>{"crane-b", "crew-b"}));
    EXPECT_EQ(test::taskOutcome(r, "G-1").agents, (std::vector<std::string>{"crew-b"}));
}

TEST(ScheduleResources, ByNameAResourceIsTheAgentOfItsName) {
    const scenes::TaskPlan plan =
        resourcePlan(", resources: {by: name}",
                     resourceSchedule({{"T-1", {"crane-b"}}, {"T-2", {"crew-b", "crane-a"}}, {"G-1", {}}}, {"crane-b", "crew-b", "crane-a"}));
    EXPECT_EQ(robotOf(plan, "T-1"), "crane-b");
    EXPECT_EQ(crewOf(plan, "T-1"), "crew-a");  // no crew assigned: the plan's
    EXPECT_EQ(robotOf(plan, "T-2"), "crane-a");
    EXPECT_EQ(crewOf(plan, "T-2"), "crew-b");
    EXPECT_EQ(crewOf(plan, "G-1"), "crew-a");
    // Without `resources`, the assignments choose nothing (the rule before it existed).
    const scenes::TaskPlan without = resourcePlan("", resourceSchedule({{"T-1", {"crane-b"}}, {"T-2", {}}, {"G-1", {}}}, {"crane-b"}));
    EXPECT_EQ(robotOf(without, "T-1"), "crane-a");
}

TEST(ScheduleResources, BadAssignmentsAreLocatedWithTheTasksUid) {
    // The file's first assignment is its line 11 + the number of resources (3 tasks, a resource a
    // line); "<Assignment>" is at column 1.
    auto errors = [](const std::string& resources, const std::vector<ResourceTask>& tasks, const std::vector<std::string>& names) {
        return resourceErrors(resources, resourceSchedule(tasks, names));
    };
    EXPECT_EQ(errors(", resources: {by: name}", {{"T-1", {"Crane X"}}, {"T-2", {}}, {"G-1", {}}}, {"Crane X"}),
              std::vector<std::string>{"resources.xml:12:1: task UID 1 'Do T-1': it is assigned resource 'Crane X', and the plan has no agent "
                                       "'Crane X' (a resource is the agent of its name; `schedule.resources: {by: map, agents: {...}}` maps "
                                       "other names)"});
    EXPECT_EQ(errors(kMap, {{"T-1", {}}, {"T-2", {"Crane X"}}, {"G-1", {}}}, {"Crane X"}),
              std::vector<std::string>{"resources.xml:12:1: task UID 2 'Do T-2': it is assigned resource 'Crane X', which 'schedule.resources' "
                                       "does not map (to an agent, or to ~ where it is none)"});
    // A crane on crew work.
    EXPECT_EQ(errors(kMap, {{"T-1", {}}, {"T-2", {}}, {"G-1", {"Gang 2", "Tower crane B"}}}, kResources),
              std::vector<std::string>{"resources.xml:16:1: task UID 3 'Do G-1': resource 'Tower crane B' is robot 'crane-b', which cannot do "
                                       "crew work (a crew task needs a crew)"});
    // A crew alone on a lift: the schedule says a crew lifts it.
    EXPECT_EQ(errors(kMap, {{"T-1", {"Site manager", "Gang 2"}}, {"T-2", {}}, {"G-1", {}}}, kResources),
              std::vector<std::string>{"resources.xml:16:1: task UID 1 'Do T-1': resource 'Gang 2' is crew 'crew-b', which cannot do a lift: a "
                                       "lift's resources name its robot (with the crew that aids it)"});
    // Two cranes, and two crews, for one lift: at the second assignment.
    EXPECT_EQ(errors(kMap, {{"T-1", {"Tower crane A", "Tower crane B"}}, {"T-2", {}}, {"G-1", {}}}, kResources),
              std::vector<std::string>{"resources.xml:16:1: task UID 1 'Do T-1': resources 'Tower crane A' and 'Tower crane B' are robots "
                                       "'crane-a' and 'crane-b'; a task has one robot"});
    EXPECT_EQ(errors(", resources: {by: name}", {{"T-1", {}}, {"T-2", {}}, {"G-1", {"crew-a", "crew-b"}}}, {"crew-a", "crew-b"}),
              std::vector<std::string>{"resources.xml:14:1: task UID 3 'Do G-1': resources 'crew-a' and 'crew-b' are crews 'crew-a' and "
                                       "'crew-b'; a task has one crew"});
    EXPECT_EQ(
        errors(", resources: {by: name}", {{"T-1", {}}, {"T-2", {"crane-b", "crew-a", "crew-b"}}, {"G-1", {}}}, {"crane-b", "crew-a", "crew-b"}),
        std::vector<std::string>{"resources.xml:16:1: task UID 2 'Do T-2': resources 'crew-a' and 'crew-b' are crews 'crew-a' and "
                                 "'crew-b'; a task has one crew"});
    // An assignment to a resource the file does not have.
    EXPECT_EQ(errors(", resources: {by: name}", {{"T-1", {"nobody"}}, {"T-2", {}}, {"G-1", {}}}, {}),
              std::vector<std::string>{"resources.xml:11:1: task UID 1 'Do T-1': it is assigned resource UID 99, which is no resource of the file"});
}

TEST(ScheduleResources, BadRulesAreLocatedInThePlan) {
    const std::string xml = resourceSchedule({{"T-1", {}}, {"T-2", {}}, {"G-1", {}}}, {});
    // The plan's line 23 holds `schedule`.
    const std::vector<std::string> unknown = resourceErrors(", resources: {by: map, agents: {Crane: crane-c}}", xml);
    ASSERT_EQ(unknown.size(), 1u);
    EXPECT_TRUE(unknown[0].starts_with("resources.plan.yaml:23:")) << unknown[0];
    EXPECT_NE(unknown[0].find("resource 'Crane' is mapped to 'crane-c', which is no agent of the plan"), std::string::npos) << unknown[0];
    const std::vector<std::string> how = resourceErrors(", resources: {by: role}", xml);
    ASSERT_EQ(how.size(), 1u);
    EXPECT_TRUE(how[0].starts_with("resources.plan.yaml:23:")) << how[0];
    EXPECT_NE(how[0].find("'resources' is {by: name}"), std::string::npos) << how[0];
}

// The file MS Project 2019 wrote assigns each task to MS Project's unassigned resource (UID
// -65535) only: every task linked, nothing is chosen and nothing is wrong.
TEST(ScheduleResources, TheSampleMsProjectWroteChoosesNobody) {
    const schedules::Schedule s = schedules::readMsProject(test::sourceRoot() / "tests/data/schedules/task-links-project2019-mspdi.xml");
    std::vector<std::optional<schedules::LinkedTask>> linked;
    schedules::PlanAgents agents{{"crane"}, {"crew"}, {}};
    for (const schedules::ScheduleTask& t : s.tasks) {
        if (t.summary) continue;
        schedules::LinkedTask l;
        l.uid = t.uid;
        linked.push_back(l);
        agents.crewTask.push_back(false);
        EXPECT_TRUE(t.resources.empty()) << t.label();
    }
    ASSERT_EQ(linked.size(), 16u);
    for (const schedules::ResourceRule::By by : {schedules::ResourceRule::By::name, schedules::ResourceRule::By::map}) {
        schedules::ResourceRule rule;
        rule.by = by;
        Diagnostics d;
        const std::vector<schedules::ChosenAgents> chosen = schedules::chooseAgents(s, linked, rule, agents, d);
        EXPECT_FALSE(d.hasErrors()) << d.formatAll();
        for (const schedules::ChosenAgents& c : chosen) EXPECT_FALSE(c.robot || c.crew);
    }
}

// In (the map chooses crane-b and crew-b for T-1), simulated, out as MSPDI, and in again by name
// with the export's own field Text1: the same agents for every task.
TEST(ScheduleResources, InSimulateOutAndInAgainKeepsTheAssignments) {
    const scenes::TaskPlan plan =
        resourcePlan(kMap, resourceSchedule({{"T-1", {"Tower crane B", "Gang 2"}}, {"T-2", {}}, {"G-1", {"Gang 2"}}}, kResources));
    const fs::path run = test::writeRunFolder(plan, test::temporaryFolder() / "resources-run", false);
    const schedules::ExportedSchedule out = schedules::scheduleOfRun(scenes::readRunReport(run / "report.json"));
    const std::string xml = schedules::writeMsProject(out, *schedules::parseStartDate("2027-01-04T08:00"));
    const schedules::Schedule back = schedules::parseMsProject(xml, "exported.xml");
    ASSERT_EQ(back.tasks.size(), plan.tasks.size());
    for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
        std::vector<std::string> assigned;
        for (long long uid : back.tasks[t].resources) assigned.push_back(back.resource(uid)->name);
        std::vector<std::string> agents;
        if (plan.tasks[t].kind == scenes::TaskSpec::Kind::robot) agents.push_back(plan.robots[plan.tasks[t].robot].id);
        if (plan.tasks[t].crew) agents.push_back(plan.crews[*plan.tasks[t].crew].id);
        EXPECT_EQ(assigned, agents) << plan.tasks[t].id;
    }
    // In again: the plan says crane-a and crew-a everywhere; the export's assignments choose.
    test::writeFile("resources.xml", xml);
    std::string again = resourcePlanText(", resources: {by: name}");
    again.replace(again.find("link: {by: name, pattern: \"Do {task}\"}"), 38, "link: {by: field, field: Text1}");
    const scenes::TaskPlan back2 = scenes::loadTaskPlan(test::writeFile("resources.plan.yaml", again));
    for (const scenes::TaskSpec& t : plan.tasks) {
        EXPECT_EQ(robotOf(back2, t.id), robotOf(plan, t.id)) << t.id;
        EXPECT_EQ(crewOf(back2, t.id), crewOf(plan, t.id)) << t.id;
    }
    EXPECT_EQ(robotOf(back2, "T-1"), "crane-b");
    EXPECT_EQ(crewOf(back2, "G-1"), "crew-b");
}
