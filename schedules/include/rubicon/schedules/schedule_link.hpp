#pragma once
// How a schedule's tasks become a plan's (docs/schedules.md, "Linking"): which schedule task is
// which plan task, and what each linked plan task takes from it: its predecessors with their lags
// (through unlinked and summary tasks), and its duration.

#include <optional>
#include <string>
#include <vector>

#include "rubicon/schedules/schedule.hpp"

namespace rubicon::schedules {

struct LinkRule {
    enum class By : std::uint8_t { name, field };
    By by = By::name;
    // By name: the task's whole name with "{component}" or "{task}" standing for an id
    // ("Place {component}"). By field: the custom field whose value is a task id or a component id.
    std::string pattern, field;
    SourceLocation where;  // the plan's `link:`, for errors about the rule itself
};

// What the linking needs to know of a plan's task.
struct PlanTaskRef {
    std::string id;
    std::string component;  // the component it places finally; "" for a crew task or a staging move
};

struct LinkedPredecessor {
    std::size_t task = 0;  // index into the plan's tasks
    double lag = 0.0;      // seconds after its end
    bool elapsed = false;  // continuous time; else working time (docs/schedules.md, "Lags in working time")
};

struct LinkedTask {
    long long uid = 0;
    double duration = 0.0;  // seconds: the schedule's
    std::vector<LinkedPredecessor> predecessors;
    SourceLocation where;
};

// For each plan task (the same order as `tasks`), what the schedule says of it; none where no
// schedule task links to it. Errors into `d`: a rule naming neither {component} nor {task}, a
// schedule task whose name or field names no plan task or component, two schedule tasks linked to
// one plan task, a link of another type than finish-to-start on a path between linked tasks, a
// cycle, and a rule that links nothing.
std::vector<std::optional<LinkedTask>> linkSchedule(const Schedule& schedule, const LinkRule& rule, const std::vector<PlanTaskRef>& tasks,
                                                    Diagnostics& d);

}  // namespace rubicon::schedules
