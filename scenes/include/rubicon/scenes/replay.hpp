#pragma once
// Replay files: every body's pose at every committed step of a simulation, and what happened
// (tasks starting and ending, components appearing and being placed), in a compact binary file
// that is written and read one frame at a time (docs/replay-format.md). A renderer reads one back
// without the plan, the robot files or Bullet: the header carries every body's shape.

#include <Eigen/Geometry>
#include <cstdint>
#include <istream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/kinematics.hpp"
#include "rubicon/engine/shapes.hpp"
#include "rubicon/io/hash.hpp"

namespace rubicon::scenes {

// Something drawn: a robot's part, a rope, a component or a site object.
struct ReplayBody {
    enum class Kind : std::uint8_t { robot_part, rope, component, site };
    std::string name;  // "crane-1 jib", "W-1-01-A"
    Kind kind = Kind::robot_part;
    std::string owner;                       // the robot's id for robot parts and ropes; the component's id for components
    std::string componentKind;               // components: wall_panel, floor_slab, ...
    std::vector<engine::ShapePiece> pieces;  // its shape in its own frame (ropes: none)
    double ropeRadius = 0.0;                 // ropes, metres
    engine::Colour colour;
};

struct ReplayHeader {
    std::string plan;                // the plan's name
    std::vector<ReplayBody> bodies;  // body ids are indices into this
    // Free JSON text (an object) passed through, e.g. the tasks list; may be empty. It comes back
    // from a file compacted, with its keys sorted.
    std::string meta;
};

// Where a body's frame is in the site frame (metres); stored as float32.
struct BodyPose {
    std::uint32_t body = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// A rope's two ends in the site frame, metres; drawn as a cylinder of the body's ropeRadius.
struct RopePose {
    std::uint32_t body = 0;
    Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
};

enum class ReplayEventKind : std::uint8_t {
    task_started = 1,
    task_ended = 2,
    task_rejected = 3,
    component_appeared = 4,
    component_attached = 5,
    component_released = 6,
    component_placed = 7,
};
// "task_started", ... (the names docs/replay-format.md uses).
const char* replayEventKindName(ReplayEventKind kind);
const char* replayBodyKindName(ReplayBody::Kind kind);

// The body of a task event that concerns no body (a crew task's start and end).
inline constexpr std::uint32_t kNoBody = 0xFFFFFFFFu;

struct ReplayEvent {
    ReplayEventKind kind = ReplayEventKind::task_started;
    std::uint32_t task = 0;  // an index into the plan's tasks
    // The body it concerns: the component, for component events; a task event's component, or
    // kNoBody for a task of no component (a crew's).
    std::uint32_t body = 0;
    bool hasBody() const { return body != kNoBody; }
};
// Whether an event of this kind may name no body (task events).
bool eventMayHaveNoBody(ReplayEventKind kind);

// What changed at one committed time: the bodies that moved (a frame may list only those), the
// ropes, and the events. Time in seconds of process time.
struct ReplayFrame {
    double time = 0.0;
    std::vector<BodyPose> poses;
    std::vector<RopePose> ropes;
    std::vector<ReplayEvent> events;
};

// Writes a replay to a stream as the simulation goes. The writer checks what it is given, so that
// every file it writes is one the reader accepts: a mistake is a std::invalid_argument at the
// call that made it, not a bad file found later.
class ReplayWriter {
public:
    // Writes the header. Throws std::invalid_argument if a number in it is not finite, a name is
    // not UTF-8 or meta is not a JSON object.
    ReplayWriter(std::ostream& out, const ReplayHeader& header);
    // Frames must come in non-decreasing, finite time and name bodies of the header (poses for
    // bodies that are not ropes, rope poses for ropes); throws std::invalid_argument otherwise,
    // and std::logic_error after finish().
    void write(const ReplayFrame& frame);
    // Writes the end record, which names the run the replay belongs to (its run id,
    // docs/cli.md); idempotent. A replay without one (the writer was destroyed first: the
    // simulation failed) reads back as truncated, on purpose.
    void finish(const io::Digest& runId = {});

    std::uint64_t bytesWritten() const { return bytesWritten_; }

private:
    void emit(const std::string& bytes);

    std::ostream& out_;
    std::vector<ReplayBody::Kind> kinds_;
    std::optional<double> lastTime_;
    bool finished_ = false;
    std::uint64_t bytesWritten_ = 0;
};

// Reads a replay one frame at a time. Every fault (wrong magic, unknown version, bad header,
// truncation, a body id out of range, time going back) is an InputError naming the byte offset:
// "replay: byte 1234: truncated frame".
class ReplayReader {
public:
    // Reads the header; `name` (the file's path, say) starts every message.
    explicit ReplayReader(std::istream& in, std::string name = "replay");
    const ReplayHeader& header() const { return header_; }
    // The next frame, or nullopt at the end record (and after it).
    std::optional<ReplayFrame> next();
    // The end record must name this run (a replay read from a run folder); otherwise reading it is
    // an InputError.
    void expectRun(const io::Digest& runId) { expectedRun_ = runId; }
    // The run the end record names, once it has been read.
    const std::optional<io::Digest>& runId() const { return runId_; }

private:
    [[noreturn]] void fail(std::uint64_t offset, const std::string& message) const;
    // Reads exactly `size` bytes or fails with "truncated <what>" at `start`.
    void readExactly(char* into, std::size_t size, std::uint64_t start, const char* what);

    std::istream& in_;
    std::shared_ptr<const SourceText> source_;
    ReplayHeader header_;
    std::uint64_t offset_ = 0;  // of the next byte to read
    std::optional<double> lastTime_;
    bool ended_ = false;
    std::optional<io::Digest> expectedRun_, runId_;
};

// Every body's latest pose while frames are applied in order: what a renderer needs at a time.
class ReplayState {
public:
    explicit ReplayState(const ReplayHeader& header);
    // Throws std::invalid_argument for a body id outside the header.
    void apply(const ReplayFrame& frame);
    // Identity until a pose arrives. Body ids outside the header throw std::out_of_range.
    const engine::Pose& pose(std::uint32_t body) const;
    // Null until one arrives.
    const RopePose* rope(std::uint32_t body) const;
    // Robot parts, ropes and site bodies always; a component from component_appeared until
    // component_released (a rejected task takes it away again); placed components stay.
    bool visible(std::uint32_t body) const;
    // The latest frame's time (0 before any).
    double time() const { return time_; }

private:
    std::vector<ReplayBody::Kind> kinds_;
    std::vector<engine::Pose> poses_;
    std::vector<std::optional<RopePose>> ropes_;
    std::vector<bool> appeared_;
    double time_ = 0.0;
};

}  // namespace rubicon::scenes
