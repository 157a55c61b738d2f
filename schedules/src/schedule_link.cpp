// Linking a schedule's tasks to a plan's (docs/schedules.md, "Linking"): which is which, and the
// predecessors each linked task gets through the tasks rubicon does not simulate.
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "rubicon/schedules/schedule_link.hpp"

namespace rubicon::schedules {

namespace {

class Linker {
public:
    Linker(const Schedule& s, const LinkRule& rule, const std::vector<PlanTaskRef>& tasks, Diagnostics& d)
        : s_(s), rule_(rule), tasks_(tasks), d_(d) {}

    std::vector<std::optional<LinkedTask>> link() {
        std::vector<std::optional<LinkedTask>> out(tasks_.size());
        if (!ruleIsValid()) return out;
        for (std::size_t i = 0; i < s_.tasks.size(); ++i) index_[s_.tasks[i].uid] = i;
        findAncestors();
        linkTasks();
        if (d_.hasErrors()) return out;
        if (std::none_of(planOf_.begin(), planOf_.end(), [](const auto& p) { return p.has_value(); })) {
            d_.error(rule_.where, fmt::format("the rule links no task of {} to a task of the plan", s_.file.string()));
            return out;
        }
        const std::vector<std::size_t> order = leavesInOrder();
        if (d_.hasErrors()) return out;
        // For each leaf, in an order with its predecessors first: the linked tasks it must wait
        // for, each with the time from that task's end to its own start.
        std::vector<std::map<std::size_t, PathLag>> reached(s_.tasks.size());
        for (std::size_t t : order) {
            std::map<std::size_t, PathLag>& mine = reached[t];
            for (const auto& [p, link] : effectivePredecessors(t)) {
                if (!finishToStart(*link, t)) continue;
                const PathLag own{link->lag, link->elapsed};
                if (planOf_[p]) raise(mine, *planOf_[p], own);
                else
                    for (const auto& [q, after] : reached[p]) raise(mine, q, after.then({s_.tasks[p].duration, false}).then(own));
            }
            if (!planOf_[t]) continue;
            LinkedTask linked;
            linked.uid = s_.tasks[t].uid;
            linked.duration = s_.tasks[t].duration;
            linked.where = s_.tasks[t].where;
            for (const auto& [q, after] : mine) {
                if (after.seconds < 0.0)
                    d_.error(s_.tasks[t].where,
                             fmt::format("{}: it may start {:g} s before '{}' ends (a lead); rubicon's tasks start after "
                                         "their predecessors end",
                                         s_.tasks[t].label(), -after.seconds, tasks_[q].id));
                linked.predecessors.push_back({q, std::max(after.seconds, 0.0) + 0.0, after.elapsed});
            }
            out[*planOf_[t]] = std::move(linked);
        }
        return out;
    }

private:
    // The time along a path of links from a linked task's end, and whether it is elapsed time:
    // only where every part of it that takes time is (an unlinked task's duration is working time),
    // since rubicon keeps one kind of lag for each predecessor (docs/schedules.md).
    struct PathLag {
        double seconds = 0.0;
        bool elapsed = false;
        PathLag then(const PathLag& next) const {
            if (next.seconds == 0.0) return *this;
            if (seconds == 0.0) return next;
            return {seconds + next.seconds, elapsed && next.elapsed};
        }
    };

    static void raise(std::map<std::size_t, PathLag>& m, std::size_t task, const PathLag& lag) {
        auto [it, inserted] = m.emplace(task, lag);
        // The longest wins; of two as long, the working one (never shorter on a calendar).
        if (!inserted && (lag.seconds > it->second.seconds || (lag.seconds == it->second.seconds && it->second.elapsed && !lag.elapsed)))
            it->second = lag;
    }

    std::string_view placeholder() const { return rule_.pattern.find("{component}") != std::string::npos ? "{component}" : "{task}"; }

    bool ruleIsValid() {
        if (rule_.by == LinkRule::By::field) return true;
        const std::size_t c = rule_.pattern.find("{component}"), t = rule_.pattern.find("{task}");
        if ((c == std::string::npos) == (t == std::string::npos)) {
            d_.error(rule_.where,
                     fmt::format("a name pattern has either {{component}} or {{task}} in it, once (like \"Place {{component}}\"); "
                                 "got \"{}\"",
                                 rule_.pattern));
            return false;
        }
        return true;
    }

    // The id a schedule task's name or field gives, if its name fits the pattern.
    std::optional<std::string> key(const ScheduleTask& task) const {
        if (rule_.by == LinkRule::By::field) {
            auto it = task.fields.find(rule_.field);
            if (it == task.fields.end() || it->second.empty()) return std::nullopt;
            return it->second;
        }
        const std::string_view mark = placeholder();
        const std::size_t at = rule_.pattern.find(mark);
        const std::string prefix = rule_.pattern.substr(0, at), suffix = rule_.pattern.substr(at + mark.size());
        const std::string& name = task.name;
        if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) return std::nullopt;
        return name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    }

    void linkTasks() {
        planOf_.assign(s_.tasks.size(), std::nullopt);
        std::map<std::string, std::size_t> byId, byComponent;
        for (std::size_t i = 0; i < tasks_.size(); ++i) {
            byId[tasks_[i].id] = i;
            if (!tasks_[i].component.empty()) byComponent[tasks_[i].component] = i;
        }
        const bool componentsOnly = rule_.by == LinkRule::By::name && placeholder() == "{component}";
        const bool tasksOnly = rule_.by == LinkRule::By::name && !componentsOnly;
        std::map<std::size_t, std::size_t> linkedFrom;  // plan task -> schedule task
        for (std::size_t i = 0; i < s_.tasks.size(); ++i) {
            const ScheduleTask& task = s_.tasks[i];
            if (task.summary) continue;  // a summary's links pass to the tasks under it
            const std::optional<std::string> id = key(task);
            if (!id) continue;
            std::optional<std::size_t> plan;
            if (!componentsOnly)
                if (auto it = byId.find(*id); it != byId.end()) plan = it->second;
            if (!plan && !tasksOnly)
                if (auto it = byComponent.find(*id); it != byComponent.end()) plan = it->second;
            if (!plan) {
                const char* what = componentsOnly ? "no component the plan places"
                    : tasksOnly                   ? "no task of the plan"
                                                  : "neither a task nor a component of the plan";
                const std::string source = rule_.by == LinkRule::By::field ? fmt::format("its field {}", rule_.field) : "its name";
                d_.error(task.where, fmt::format("{}: {} names '{}', {}", task.label(), source, *id, what));
                continue;
            }
            if (auto [it, inserted] = linkedFrom.emplace(*plan, i); !inserted) {
                d_.error(
                    task.where,
                    fmt::format("{} and {} are both linked to the plan's task '{}'", s_.tasks[it->second].label(), task.label(), tasks_[*plan].id));
                continue;
            }
            planOf_[i] = plan;
        }
    }

    // A summary's tasks are those after it in the file with a deeper outline level.
    void findAncestors() {
        ancestors_.assign(s_.tasks.size(), {});
        leavesOf_.assign(s_.tasks.size(), {});
        std::vector<std::size_t> open;
        for (std::size_t i = 0; i < s_.tasks.size(); ++i) {
            while (!open.empty() && s_.tasks[open.back()].outlineLevel >= s_.tasks[i].outlineLevel) open.pop_back();
            ancestors_[i] = open;
            if (s_.tasks[i].summary) open.push_back(i);
            else
                for (std::size_t a : open) leavesOf_[a].push_back(i);
        }
    }

    // A leaf's links and its summaries', each to a leaf (a link to a summary is a link to each
    // task under it).
    std::vector<std::pair<std::size_t, const ScheduleLink*>> effectivePredecessors(std::size_t t) const {
        std::vector<std::pair<std::size_t, const ScheduleLink*>> out;
        auto add = [&](std::size_t from) {
            for (const ScheduleLink& link : s_.tasks[from].predecessors) {
                auto it = index_.find(link.predecessorUid);
                if (it == index_.end()) continue;  // the reader refused it
                if (s_.tasks[it->second].summary)
                    for (std::size_t leaf : leavesOf_[it->second]) out.emplace_back(leaf, &link);
                else out.emplace_back(it->second, &link);
            }
        };
        add(t);
        for (std::size_t a : ancestors_[t]) add(a);
        return out;
    }

    bool finishToStart(const ScheduleLink& link, std::size_t t) {
        if (link.type == LinkType::finish_start) return true;
        if (reported_.insert(&link).second)
            d_.error(link.where,
                     fmt::format("{}: its link from UID {} is {}; rubicon's predecessors are finish-to-start only (docs/schedules.md)",
                                 s_.tasks[t].label(), link.predecessorUid, describe(link.type)));
        return false;
    }

    // The schedule's leaves, each after its predecessors (a depth-first search with its own
    // stack); a cycle is reported once, as its chain of tasks.
    std::vector<std::size_t> leavesInOrder() {
        std::vector<std::size_t> order;
        std::vector<int> state(s_.tasks.size(), 0);
        std::vector<std::vector<std::pair<std::size_t, const ScheduleLink*>>> preds(s_.tasks.size());
        for (std::size_t t = 0; t < s_.tasks.size(); ++t)
            if (!s_.tasks[t].summary) preds[t] = effectivePredecessors(t);
        for (std::size_t root = 0; root < s_.tasks.size(); ++root) {
            if (s_.tasks[root].summary || state[root] != 0) continue;
            std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
            state[root] = 1;
            while (!stack.empty()) {
                auto& [t, next] = stack.back();
                if (next == preds[t].size()) {
                    state[t] = 2;
                    order.push_back(t);
                    stack.pop_back();
                    continue;
                }
                const auto [p, link] = preds[t][next++];
                if (state[p] == 1) {
                    std::string chain;
                    bool in = false;
                    for (const auto& [u, n] : stack) {
                        in = in || u == p;
                        if (in) chain += fmt::format("UID {} -> ", s_.tasks[u].uid);
                    }
                    chain += fmt::format("UID {}", s_.tasks[p].uid);
                    d_.error(link->where, fmt::format("the schedule's links form a cycle: {} (each after the next)", chain));
                    return {};
                }
                if (state[p] == 0) {
                    state[p] = 1;
                    stack.emplace_back(p, 0);
                }
            }
        }
        return order;
    }

    const Schedule& s_;
    const LinkRule& rule_;
    const std::vector<PlanTaskRef>& tasks_;
    Diagnostics& d_;
    std::map<long long, std::size_t> index_;
    std::vector<std::optional<std::size_t>> planOf_;
    std::vector<std::vector<std::size_t>> ancestors_, leavesOf_;
    std::set<const ScheduleLink*> reported_;
};

}  // namespace

std::vector<std::optional<LinkedTask>> linkSchedule(const Schedule& schedule, const LinkRule& rule, const std::vector<PlanTaskRef>& tasks,
                                                    Diagnostics& d) {
    return Linker(schedule, rule, tasks, d).link();
}

}  // namespace rubicon::schedules
