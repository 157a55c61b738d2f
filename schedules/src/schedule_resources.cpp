// A linked task's agents from the resources assigned to it (docs/schedules.md, "Resources choose
// the agent").
#include "rubicon/schedules/schedule_resources.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace rubicon::schedules {

namespace {

class AgentChooser {
public:
    AgentChooser(const Schedule& s, const ResourceRule& rule, const PlanAgents& plan, Diagnostics& d) : s_(s), rule_(rule), plan_(plan), d_(d) {
        for (std::size_t i = 0; i < s_.tasks.size(); ++i) taskAt_.emplace(s_.tasks[i].uid, i);
        for (const ScheduleResource& r : s_.resources) resourceAt_.emplace(r.uid, &r);
        for (std::size_t i = 0; i < plan_.robots.size(); ++i) robotAt_.emplace(plan_.robots[i], i);
        for (std::size_t i = 0; i < plan_.crews.size(); ++i) crewAt_.emplace(plan_.crews[i], i);
    }

    ChosenAgents choose(const LinkedTask& linked, bool crewTask) {
        ChosenAgents chosen;
        auto it = taskAt_.find(linked.uid);
        if (it == taskAt_.end()) return chosen;
        const ScheduleTask& task = s_.tasks[it->second];
        // Which resource chose each agent, for the message about a second that disagrees.
        const ScheduleResource *robotFrom = nullptr, *crewFrom = nullptr;
        SourceLocation crewWhere;
        for (std::size_t k = 0; k < task.resources.size(); ++k) {
            const SourceLocation& where = k < task.assignmentsWhere.size() ? task.assignmentsWhere[k] : task.where;
            auto r = resourceAt_.find(task.resources[k]);
            if (r == resourceAt_.end()) {
                d_.error(where, fmt::format("{}: it is assigned resource UID {}, which is no resource of the file", task.label(), task.resources[k]));
                continue;
            }
            const ScheduleResource& resource = *r->second;
            const std::optional<std::string> agent = agentOf(resource, task, where);
            if (!agent) continue;
            if (auto robot = robotAt_.find(*agent); robot != robotAt_.end()) {
                if (crewTask) {
                    d_.error(where,
                             fmt::format("{}: resource '{}' is robot '{}', which cannot do crew work (a crew task needs a crew)", task.label(),
                                         resource.name, *agent));
                } else if (chosen.robot && *chosen.robot != robot->second) {
                    d_.error(where,
                             fmt::format("{}: resources '{}' and '{}' are robots '{}' and '{}'; a task has one robot", task.label(), robotFrom->name,
                                         resource.name, plan_.robots[*chosen.robot], *agent));
                } else {
                    chosen.robot = robot->second;
                    robotFrom = &resource;
                }
            } else if (auto crew = crewAt_.find(*agent); crew != crewAt_.end()) {
                if (chosen.crew && *chosen.crew != crew->second) {
                    d_.error(where,
                             fmt::format("{}: resources '{}' and '{}' are crews '{}' and '{}'; a task has one crew", task.label(), crewFrom->name,
                                         resource.name, plan_.crews[*chosen.crew], *agent));
                } else {
                    chosen.crew = crew->second;
                    crewFrom = &resource;
                    crewWhere = where;
                }
            } else {
                // Only by name: the plan's map names agents of the plan (its loader checks them).
                d_.error(where,
                         fmt::format("{}: it is assigned resource '{}', and the plan has no agent '{}' (a resource is the agent of its "
                                     "name; `schedule.resources: {{by: map, agents: {{...}}}}` maps other names)",
                                     task.label(), resource.name, *agent));
            }
        }
        // A crew aids a lift; it does not lift. A lift its resources give a crew and no robot
        // says a crew does it, which the plan's robot doing it instead would hide.
        if (!crewTask && chosen.crew && !chosen.robot)
            d_.error(crewWhere,
                     fmt::format("{}: resource '{}' is crew '{}', which cannot do a lift: a lift's resources name its robot "
                                 "(with the crew that aids it)",
                                 task.label(), crewFrom->name, plan_.crews[*chosen.crew]));
        return chosen;
    }

private:
    // The agent id a resource names; none where the map says it is no agent.
    std::optional<std::string> agentOf(const ScheduleResource& resource, const ScheduleTask& task, const SourceLocation& where) {
        if (rule_.by == ResourceRule::By::name) return resource.name;
        auto it = rule_.agents.find(resource.name);
        if (it == rule_.agents.end()) {
            d_.error(where,
                     fmt::format("{}: it is assigned resource '{}', which 'schedule.resources' does not map (to an agent, or to ~ where it "
                                 "is none)",
                                 task.label(), resource.name));
            return std::nullopt;
        }
        return it->second;
    }

    const Schedule& s_;
    const ResourceRule& rule_;
    const PlanAgents& plan_;
    Diagnostics& d_;
    std::map<long long, std::size_t> taskAt_;
    std::map<long long, const ScheduleResource*> resourceAt_;
    std::map<std::string, std::size_t> robotAt_, crewAt_;
};

}  // namespace

std::vector<ChosenAgents> chooseAgents(const Schedule& schedule, const std::vector<std::optional<LinkedTask>>& linked, const ResourceRule& rule,
                                       const PlanAgents& plan, Diagnostics& d) {
    std::vector<ChosenAgents> out(linked.size());
    AgentChooser chooser(schedule, rule, plan, d);
    for (std::size_t t = 0; t < linked.size(); ++t)
        if (linked[t]) out[t] = chooser.choose(*linked[t], t < plan.crewTask.size() && plan.crewTask[t]);
    return out;
}

}  // namespace rubicon::schedules
