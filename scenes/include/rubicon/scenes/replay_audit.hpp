#pragma once
// The audit of a run as its replay shows it (`rubicon audit RUN`, docs/audit.md): the replay's
// frames turned into bodies that move by keyframes, and engine::auditPoses over them. A replay
// holds no robot model and no committed steps, only where each body was when each step ended;
// between two such moments a body is taken to move by screw motion.

#include <filesystem>
#include <functional>
#include <string>

#include "rubicon/engine/pose_audit.hpp"
#include "rubicon/scenes/replay.hpp"

namespace rubicon::scenes {

struct ReplayAuditInput {
    engine::PoseAuditInput poses;
    std::string plan;
    std::size_t frames = 0;
};

// Reads every frame of `reader` (the header already read) into keyframes. A body's move to its
// pose in a frame is taken to start at its robot's previous frame (the previous step's end, or
// the task's start), not at its own previous pose: a robot stands still between its steps. A
// component is carried from component_attached by the robot of that task (the header's meta
// lists the tasks and their agents) until component_placed or component_released, or until its
// robot moves without it (a staging task sets it down without an event); it stands otherwise.
// Throws InputError where the replay is at fault (as the reader locates it).
ReplayAuditInput readReplayForAudit(ReplayReader& reader, const std::function<void()>& eachFrame = {});

struct RunAudit {
    engine::PoseAuditReport report;
    std::string plan;
    std::size_t frames = 0, bodies = 0;
    double duration = 0.0;  // the replay's last time, seconds
};

// Audits the replay of the run folder `folder` (RunFolder::open: checked against its manifest).
// `progress(done, total)` gets the audited time; reading checks for SIGINT and SIGTERM.
RunAudit auditRun(const std::filesystem::path& folder, const engine::AuditSettings& settings = {},
                  const std::function<void(double, double)>& progress = {});

}  // namespace rubicon::scenes
