// A run's replay as bodies moving by keyframes, and its audit (rubicon/scenes/replay_audit.hpp).
#include "rubicon/scenes/replay_audit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::scenes {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

engine::AuditedBody::Kind kindOf(ReplayBody::Kind kind) {
    switch (kind) {
        case ReplayBody::Kind::robot_part: return engine::AuditedBody::Kind::robot_part;
        case ReplayBody::Kind::rope: return engine::AuditedBody::Kind::rope;
        case ReplayBody::Kind::component: return engine::AuditedBody::Kind::component;
        case ReplayBody::Kind::site: break;
    }
    return engine::AuditedBody::Kind::site;
}

// The plan's tasks as the header's meta lists them: each one's id, and the robot of a robot task.
struct MetaTask {
    std::string id;
    std::string robot;  // "" for a crew's task, or where the meta does not say
};

std::vector<MetaTask> metaTasks(const ReplayHeader& header) {
    std::vector<MetaTask> tasks;
    if (header.meta.empty()) return tasks;
    const nlohmann::json meta = nlohmann::json::parse(header.meta, nullptr, /*allow_exceptions=*/false);
    if (!meta.is_object() || !meta.contains("tasks") || !meta["tasks"].is_array()) return tasks;
    for (const nlohmann::json& t : meta["tasks"]) {
        MetaTask task;
        if (t.is_object() && t.contains("id") && t["id"].is_string()) task.id = t["id"].get<std::string>();
        // A robot task names its component; its robot is its first agent (report.cpp, replayMeta).
        if (t.is_object() && t.contains("component") && t.contains("agents") && t["agents"].is_array() && !t["agents"].empty() &&
            t["agents"][0].is_string())
            task.robot = t["agents"][0].get<std::string>();
        tasks.push_back(std::move(task));
    }
    return tasks;
}

engine::Pose poseOf(const BodyPose& p) {
    engine::Pose pose = engine::Pose::Identity();
    pose.linear() = p.orientation.toRotationMatrix();
    pose.translation() = p.position;
    return pose;
}

class Reader {
public:
    explicit Reader(const ReplayHeader& header) : tasks_(metaTasks(header)) {
        const std::size_t n = header.bodies.size();
        out_.plan = header.plan;
        bodyGroup_.assign(n, kNone);
        carriedBy_.assign(n, kNone);
        for (std::size_t b = 0; b < n; ++b) {
            const ReplayBody& body = header.bodies[b];
            engine::AuditedBody a;
            a.name = body.name;
            a.group = body.owner;
            a.kind = kindOf(body.kind);
            a.pieces = body.pieces;
            a.ropeRadius = body.ropeRadius;
            if (body.kind == ReplayBody::Kind::robot_part || body.kind == ReplayBody::Kind::rope) {
                auto [it, added] = groups_.emplace(body.owner, groupNames_.size());
                if (added) groupNames_.push_back(body.owner);
                bodyGroup_[b] = it->second;
            }
            out_.poses.bodies.push_back(std::move(a));
        }
        latest_.assign(groupNames_.size(), -kInfinity);
        before_.assign(groupNames_.size(), -kInfinity);
        carrying_.assign(groupNames_.size(), kNone);
        touched_.assign(groupNames_.size(), false);
        spanOf_.assign(tasks_.size(), kNone);
    }

    void frame(const ReplayFrame& f) {
        ++out_.frames;
        const double T = f.time;
        // The robots this frame is about: those of the bodies that moved, of the loads they
        // carry, and of the tasks its events concern.
        std::vector<std::size_t> touched;
        auto touch = [&](std::size_t g) {
            if (g == kNone || touched_[g]) return;
            touched_[g] = true;
            touched.push_back(g);
        };
        std::vector<bool> partMoved(groupNames_.size(), false);
        for (const BodyPose& p : f.poses) {
            if (bodyGroup_[p.body] != kNone) partMoved[bodyGroup_[p.body]] = true;
            touch(bodyGroup_[p.body] != kNone ? bodyGroup_[p.body] : carriedBy_[p.body]);
        }
        for (const RopePose& r : f.ropes) touch(bodyGroup_[r.body]);
        for (const ReplayEvent& e : f.events) touch(robotOf(e.task));
        // A robot that moves while carrying lists its load's pose (the simulation records it with
        // every step); one that moves without it has set it down, at the start of this step.
        for (std::size_t g : touched) {
            const std::size_t load = carrying_[g];
            if (load == kNone || !partMoved[g]) continue;
            const bool listed = std::any_of(f.poses.begin(), f.poses.end(), [&](const BodyPose& p) { return p.body == load; });
            if (!listed) setDown(load, std::max(previous(g, T), lastKeyEnd(load)));
        }
        for (const BodyPose& p : f.poses) {
            std::vector<engine::PoseKey>& keys = out_.poses.bodies[p.body].keys;
            const engine::Pose pose = poseOf(p);
            if (!keys.empty() && keys.back().end == T) {
                keys.back().pose = pose;  // a later pose at the same time wins
                continue;
            }
            const std::size_t g = bodyGroup_[p.body] != kNone ? bodyGroup_[p.body] : carriedBy_[p.body];
            // A robot's body (or its load) moves during the robot's step; what no robot moves
            // (a component delivered) is there at once.
            const double start = keys.empty() || g == kNone ? T : std::max(keys.back().end, previous(g, T));
            keys.push_back({start, T, pose});
        }
        for (const RopePose& r : f.ropes) {
            std::vector<engine::RopeKey>& keys = out_.poses.bodies[r.body].ropeKeys;
            if (!keys.empty() && keys.back().end == T) {
                keys.back().from = r.from;
                keys.back().to = r.to;
                continue;
            }
            const double start = keys.empty() ? T : std::max(keys.back().end, previous(bodyGroup_[r.body], T));
            keys.push_back({start, T, r.from, r.to});
        }
        for (const ReplayEvent& e : f.events) event(e, T);
        for (std::size_t g : touched) {
            touched_[g] = false;
            if (T > latest_[g]) {
                before_[g] = latest_[g];
                latest_[g] = T;
            }
        }
    }

    ReplayAuditInput finish() { return std::move(out_); }

private:
    // The robot's latest frame before T.
    double previous(std::size_t g, double T) const { return latest_[g] < T ? latest_[g] : before_[g]; }
    double lastKeyEnd(std::size_t b) const {
        const auto& keys = out_.poses.bodies[b].keys;
        return keys.empty() ? -kInfinity : keys.back().end;
    }

    std::size_t robotOf(std::uint32_t task) const {
        if (task >= tasks_.size()) return kNone;
        const auto it = groups_.find(tasks_[task].robot);
        return it == groups_.end() ? kNone : it->second;
    }
    std::string taskId(std::uint32_t task) const {
        return task < tasks_.size() && !tasks_[task].id.empty() ? tasks_[task].id : fmt::format("task {}", task);
    }

    void close(std::size_t body, double T) {
        std::vector<engine::Presence>& presence = out_.poses.bodies[body].presence;
        if (!presence.empty() && presence.back().to == kInfinity) presence.back().to = std::max(T, presence.back().from);
        std::erase_if(presence, [](const engine::Presence& p) { return p.to <= p.from; });
    }
    void open(std::size_t body, double T, std::string carrier, std::string task) {
        close(body, T);
        out_.poses.bodies[body].presence.push_back({T, kInfinity, std::move(carrier), std::move(task)});
    }
    void release(std::size_t body) {
        if (carriedBy_[body] != kNone) carrying_[carriedBy_[body]] = kNone;
        carriedBy_[body] = kNone;
    }
    // The load is set down where it is and stands from T.
    void setDown(std::size_t body, double T) {
        const std::vector<engine::Presence>& presence = out_.poses.bodies[body].presence;
        const std::string task = presence.empty() ? std::string() : presence.back().task;
        open(body, T, "", task);
        release(body);
    }

    void event(const ReplayEvent& e, double T) {
        const std::size_t robot = robotOf(e.task);
        switch (e.kind) {
            case ReplayEventKind::task_started:
                if (robot != kNone) {
                    spanOf_[e.task] = out_.poses.tasks.size();
                    out_.poses.tasks.push_back({taskId(e.task), groupNames_[robot], T, kInfinity});
                }
                break;
            case ReplayEventKind::task_ended:
            case ReplayEventKind::task_rejected:
                if (e.task < spanOf_.size() && spanOf_[e.task] != kNone) out_.poses.tasks[spanOf_[e.task]].end = T;
                if (robot != kNone && carrying_[robot] != kNone) setDown(carrying_[robot], T);
                break;
            case ReplayEventKind::component_appeared:
                release(e.body);
                open(e.body, T, "", taskId(e.task));
                break;
            case ReplayEventKind::component_attached:
                release(e.body);
                open(e.body, T, robot == kNone ? std::string() : groupNames_[robot], taskId(e.task));
                if (robot != kNone) {
                    if (carrying_[robot] != kNone) setDown(carrying_[robot], T);
                    carrying_[robot] = e.body;
                    carriedBy_[e.body] = robot;
                }
                break;
            case ReplayEventKind::component_released:
                close(e.body, T);
                release(e.body);
                break;
            case ReplayEventKind::component_placed:
                release(e.body);
                open(e.body, T, "", taskId(e.task));
                break;
        }
    }

    std::vector<MetaTask> tasks_;
    ReplayAuditInput out_;
    std::map<std::string, std::size_t> groups_;  // robot id -> group
    std::vector<std::string> groupNames_;
    std::vector<std::size_t> bodyGroup_;   // by body: its robot's group (parts and ropes), or kNone
    std::vector<std::size_t> carriedBy_;   // by body: the group carrying it, or kNone
    std::vector<std::size_t> carrying_;    // by group: the body it carries, or kNone
    std::vector<double> latest_, before_;  // by group: its latest frame's time, and the one before
    std::vector<bool> touched_;
    std::vector<std::size_t> spanOf_;  // by task: its span in out_.poses.tasks
};

}  // namespace

ReplayAuditInput readReplayForAudit(ReplayReader& reader, const std::function<void()>& eachFrame) {
    Reader r(reader.header());
    while (auto frame = reader.next()) {
        if (eachFrame) eachFrame();
        r.frame(*frame);
    }
    return r.finish();
}

RunAudit auditRun(const std::filesystem::path& folder, const engine::AuditSettings& settings, const std::function<void(double, double)>& progress) {
    const RunFolder run = RunFolder::open(folder);
    const std::filesystem::path path = run.replay();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(SourceLocation{std::make_shared<SourceText>(SourceText{path.string(), ""}), 0, 0, 1}, "cannot read this replay");
    ReplayReader reader(in, path.string());
    reader.expectRun(run.runId());
    std::size_t frames = 0;
    ReplayAuditInput input = readReplayForAudit(reader, [&] {
        if ((++frames & 4095u) == 0) io::checkInterrupted();
    });
    RunAudit audit;
    audit.plan = input.plan;
    audit.frames = input.frames;
    audit.bodies = input.poses.bodies.size();
    for (const engine::AuditedBody& b : input.poses.bodies) {
        if (!b.keys.empty()) audit.duration = std::max(audit.duration, b.keys.back().end);
        if (!b.ropeKeys.empty()) audit.duration = std::max(audit.duration, b.ropeKeys.back().end);
    }
    audit.report = engine::auditPoses(input.poses, settings, [&](double done, double total) {
        io::checkInterrupted();
        if (progress) progress(done, total);
    });
    return audit;
}

}  // namespace rubicon::scenes
