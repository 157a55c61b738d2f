#pragma once
// Which agent does a linked task, from the resources the schedule assigns to it (docs/schedules.md,
// "Resources choose the agent"): each resource is a plan agent by its name, or by the plan's map
// from resource names to agents; a robot picks a robot task's robot, a crew picks a task's crew
// (a lift's with its robot: a crew does not lift).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/schedules/schedule_link.hpp"

namespace rubicon::schedules {

struct ResourceRule {
    enum class By : std::uint8_t { name, map };
    By by = By::name;
    // By map: a resource's name to an agent id; none: the resource is no agent (a site manager).
    // A resource the map does not have is an error where it is assigned to a linked task.
    std::map<std::string, std::optional<std::string>> agents;
    SourceLocation where;  // the plan's `resources:`
};

// What the assignment rule needs to know of a plan: its agents' ids, and which tasks are crew
// work (in the order of the plan's tasks).
struct PlanAgents {
    std::vector<std::string> robots, crews;
    std::vector<bool> crewTask;
};

// The agents a linked task's resources choose (indices into PlanAgents' robots and crews); none
// where its resources name none (MS Project's unassigned resource, a resource mapped to none).
struct ChosenAgents {
    std::optional<std::size_t> robot, crew;
};

// For each plan task (the order of `linked`), the agents its schedule task's assignments choose.
// Errors into `d`, at the assignment (file:line:column) with the task's UID: a resource the file
// does not have, one that is no agent of the plan (by name) or not in the map, a robot assigned
// to a crew task, a crew assigned to a lift without its robot, and two resources that are
// different robots, or different crews, of one task.
std::vector<ChosenAgents> chooseAgents(const Schedule& schedule, const std::vector<std::optional<LinkedTask>>& linked, const ResourceRule& rule,
                                       const PlanAgents& plan, Diagnostics& d);

}  // namespace rubicon::schedules
