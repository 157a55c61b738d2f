// A plan's `schedule:` key and lags in `after` (docs/schedules.md, "In a task plan").
#include "plan_schedule.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "rubicon/schedules/schedule_link.hpp"
#include "rubicon/schedules/schedule_resources.hpp"
#include "rubicon/text/expression.hpp"

namespace rubicon::scenes::detail {

namespace fs = std::filesystem;
using text::MapReader;

std::optional<AfterEntry> readAfterEntry(const text::YamlFile& file, const YAML::Node& n, const units::DefaultUnits& defaults, Diagnostics& d) {
    if (n.IsScalar()) return AfterEntry{n.Scalar(), file.locate(n), 0.0};
    if (!n.IsMap()) {
        d.error(file.locate(n), "'after' lists task ids, or {task: ID, lag: DURATION}, or {task: ID, elapsed_lag: DURATION}");
        return std::nullopt;
    }
    MapReader f(file, n, "an 'after' entry", d);
    AfterEntry entry;
    entry.where = file.locate(n);
    bool ok = true;
    if (auto t = f.required("task")) {
        if (t->IsScalar()) {
            entry.task = t->Scalar();
            entry.where = file.locate(*t);
        } else {
            d.error(file.locate(*t), "'task' is a task id");
            ok = false;
        }
    } else {
        ok = false;
    }
    const std::optional<YAML::Node> workingLag = f.optional("lag"), elapsedLag = f.optional("elapsed_lag");
    if (workingLag && elapsedLag) {
        d.error(file.locate(*elapsedLag), "an 'after' entry has 'lag' (working time) or 'elapsed_lag' (continuous time), not both");
        ok = false;
    }
    entry.elapsed = elapsedLag.has_value();
    const YAML::Node* lag = elapsedLag ? &*elapsedLag : workingLag ? &*workingLag : nullptr;
    if (lag) {
        std::optional<double> seconds = text::readQuantity(file, *lag, units::time, defaults, "a lag", d);
        if (!seconds) ok = false;
        else if (*seconds < 0.0 || *seconds > kMaxDuration) {
            d.error(file.locate(*lag), fmt::format("a lag is from 0 to 365 days; got {:.10g} s", *seconds));
            ok = false;
        } else {
            entry.lag = *seconds + 0.0;
        }
    }
    f.finish();
    if (!ok) return std::nullopt;
    return entry;
}

namespace {

// `resources: {by: name}` or `resources: {by: map, agents: {"Tower crane 1": crane, "Site manager": ~}}`.
std::optional<schedules::ResourceRule> readResourceRule(const text::YamlFile& file, const YAML::Node& node, const TaskPlan& plan, Diagnostics& d) {
    MapReader r(file, node, "'schedule.resources'", d);
    if (!r.valid()) return std::nullopt;
    schedules::ResourceRule rule;
    rule.where = file.locate(node);
    std::optional<YAML::Node> agents = r.optional("agents");
    bool ok = true;
    if (auto by = r.required("by")) {
        const std::string how = by->IsScalar() ? by->Scalar() : "";
        if (how == "name" && !agents) {
            rule.by = schedules::ResourceRule::By::name;
        } else if (how == "map" && agents && agents->IsMap()) {
            rule.by = schedules::ResourceRule::By::map;
            std::vector<std::string> names;
            for (const RobotAgent& a : plan.robots) names.push_back(a.id);
            for (const CrewAgent& a : plan.crews) names.push_back(a.id);
            for (const auto& entry : *agents) {
                const std::string resource = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
                std::optional<std::string> agent;
                if (!entry.second.IsNull()) {
                    agent = text::readString(file, entry.second, "an agent id (or ~ for a resource that is no agent)", d);
                    if (!agent) {
                        ok = false;
                        continue;
                    }
                    if (std::find(names.begin(), names.end(), *agent) == names.end()) {
                        d.error(file.locate(entry.second),
                                fmt::format("resource '{}' is mapped to '{}', which is no agent of the plan; {}", resource, *agent,
                                            text::suggestion(*agent, names)));
                        ok = false;
                    }
                }
                rule.agents[resource] = agent;
            }
        } else {
            d.error(file.locate(*by), "'resources' is {by: name} (a resource is the agent of its name) or {by: map, agents: {RESOURCE: AGENT}}");
            ok = false;
        }
    } else {
        ok = false;
    }
    r.finish();
    if (!ok) return std::nullopt;
    return rule;
}

// A linked task's robot and crew are those its resources choose; a task they choose none for keeps
// the plan's. A robot task given a crew is aided by it.
void applyAssignments(const schedules::Schedule& schedule, const std::vector<std::optional<schedules::LinkedTask>>& linked,
                      const schedules::ResourceRule& rule, TaskPlan& plan, Diagnostics& d) {
    schedules::PlanAgents agents;
    for (const RobotAgent& a : plan.robots) agents.robots.push_back(a.id);
    for (const CrewAgent& a : plan.crews) agents.crews.push_back(a.id);
    for (const TaskSpec& t : plan.tasks) agents.crewTask.push_back(t.kind == TaskSpec::Kind::crew);
    const std::vector<schedules::ChosenAgents> chosen = schedules::chooseAgents(schedule, linked, rule, agents, d);
    for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
        if (chosen[t].robot) plan.tasks[t].robot = *chosen[t].robot;
        if (chosen[t].crew) plan.tasks[t].crew = *chosen[t].crew;
    }
}

}  // namespace

void applySchedule(const text::YamlFile& file, const YAML::Node& node, const units::DefaultUnits&, TaskPlan& plan, Diagnostics& d) {
    MapReader s(file, node, "'schedule'", d);
    if (!s.valid()) return;
    fs::path path;
    if (auto f = s.required("file"))
        if (auto name = text::readString(file, *f, "'schedule.file' (an MS Project XML file)", d))
            path = fs::path(file.source()->path).parent_path() / *name;
    schedules::LinkRule rule;
    bool ok = !path.empty();
    if (auto l = s.required("link")) {
        rule.where = file.locate(*l);
        MapReader link(file, *l, "'schedule.link'", d);
        if (!link.valid()) return;
        std::optional<YAML::Node> pattern = link.optional("pattern"), field = link.optional("field");
        if (auto by = link.required("by")) {
            const std::string how = by->IsScalar() ? by->Scalar() : "";
            if (how == "name" && pattern && !field) {
                rule.by = schedules::LinkRule::By::name;
                rule.pattern = text::readString(file, *pattern, "'pattern'", d).value_or("");
                rule.where = file.locate(*pattern);
            } else if (how == "field" && field && !pattern) {
                rule.by = schedules::LinkRule::By::field;
                rule.field = text::readString(file, *field, "'field'", d).value_or("");
            } else {
                d.error(file.locate(*by), "'link' is {by: name, pattern: \"Place {component}\"} or {by: field, field: Text1}");
                ok = false;
            }
        } else {
            ok = false;
        }
        link.finish();
    } else {
        ok = false;
    }
    std::optional<schedules::ResourceRule> resources;
    if (auto r = s.optional("resources")) resources = readResourceRule(file, *r, plan, d);
    s.finish();
    if (!ok || d.hasErrors()) return;

    schedules::Schedule schedule;
    try {
        schedule = schedules::readMsProject(path);
    } catch (const InputError& e) {
        d.append(e.diagnostics());
        return;
    }
    std::vector<schedules::PlanTaskRef> refs;
    for (const TaskSpec& t : plan.tasks)
        refs.push_back({t.id, t.kind == TaskSpec::Kind::robot && t.final ? plan.components[t.component].id : std::string()});
    const std::vector<std::optional<schedules::LinkedTask>> linked = schedules::linkSchedule(schedule, rule, refs, d);
    if (resources && !d.hasErrors()) applyAssignments(schedule, linked, *resources, plan, d);
    // The schedule replaces a linked task's own `after` and a crew task's duration; a task it
    // does not link keeps what the plan says.
    for (std::size_t t = 0; t < plan.tasks.size(); ++t) {
        if (!linked[t]) continue;
        TaskSpec& task = plan.tasks[t];
        task.predecessors.clear();
        task.predecessorLags.clear();
        task.predecessorLagElapsed.clear();
        for (const schedules::LinkedPredecessor& p : linked[t]->predecessors) {
            task.predecessors.push_back(p.task);
            task.predecessorLags.push_back(p.lag);
            task.predecessorLagElapsed.push_back(p.elapsed);
        }
        if (task.kind == TaskSpec::Kind::crew) {
            if (linked[t]->duration > kMaxDuration)
                d.error(linked[t]->where, fmt::format("its Duration is more than 365 days, the most rubicon takes for a crew task ('{}')", task.id));
            else task.duration = linked[t]->duration;
        }
    }
}

}  // namespace rubicon::scenes::detail
