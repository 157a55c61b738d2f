#pragma once
// Pictures of a simulation run: a video of the construction sequence, stills of a task's phases
// and an overview of the finished building, made from a run's output folder (replay.rbr and
// report.json, written by `rubicon simulate`).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/render/camera.hpp"
#include "rubicon/render/gl_context.hpp"
#include "rubicon/render/renderer.hpp"
#include "rubicon/render/video_writer.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/run_folder.hpp"
#include "rubicon/scenes/run_report.hpp"

namespace rubicon::render {

// Plays a replay file forward in time, one frame at a time as needed, keeping what a picture
// needs: every body's pose, the tasks running, and the components being carried.
class ReplayPlayer {
public:
    // Reads the run's replay (InputError for a run without one, or one that does not belong to it).
    explicit ReplayPlayer(const scenes::RunFolder& run);
    ~ReplayPlayer();
    ReplayPlayer(const ReplayPlayer&) = delete;
    ReplayPlayer& operator=(const ReplayPlayer&) = delete;

    const scenes::ReplayHeader& header() const;
    // Applies every frame up to and including `time` (never backwards).
    void advanceTo(double time);
    const scenes::ReplayState& state() const;
    double time() const;                                          // of the last frame applied
    const std::vector<std::uint32_t>& runningTasks() const;       // by start
    const std::vector<std::uint32_t>& carriedComponents() const;  // attached to a robot now
    // The task that carries each of carriedComponents(), in the same order (an index into the
    // report's tasks).
    const std::vector<std::uint32_t>& carryingTasks() const;
    std::size_t placedCount() const;  // components placed so far

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

enum class CameraPreset : unsigned char { overview, crane_operator, follow_load };

struct PictureOptions {
    int width = 1280, height = 720;
    CameraPreset camera = CameraPreset::overview;
    bool fast = false;  // without the robots: the paper's fast play
    bool grid = true;
    double gridSpacing = 5.0;  // metres
    // Process time, progress, floor, tasks and agents at the top left; in a video also the title
    // card over its first seconds and the close-up of the load at the bottom right.
    bool overlay = true;
    GlBackend backend = GlBackend::automatic;
};

// A video has at most this many frames (at 30 fps, over nine hours): a slip such as --speed 1e-6
// must not ask for billions (docs/reliability.md, "Bounds").
inline constexpr std::int64_t kMaxVideoFrames = 1'000'000;

struct VideoJob {
    std::filesystem::path run;    // the folder `rubicon simulate` wrote (scenes::RunFolder)
    std::filesystem::path video;  // the MP4 to write, as it is (the caller stages it)
    PictureOptions picture;
    int fps = 30;
    double speed = 3600.0;                        // simulated seconds per second of video
    std::optional<std::string> fromTask, toTask;  // play from the first's start to the second's end
    VideoOptions encoder;                         // width, height and fps are taken from above
    std::function<void(std::int64_t done, std::int64_t total)> progress;
};
struct VideoResult {
    std::int64_t frames = 0;
    double from = 0.0, to = 0.0;  // the process times it shows
};
// The frames of a video from process time `from` to `to` (seconds) at `speed` simulated seconds a
// second and `fps`; throws RenderError past kMaxVideoFrames.
std::int64_t videoFrames(double from, double to, double speed, int fps);

// Throws InputError for a missing or bad run folder or an unknown task, RenderError when no
// picture or video can be made (or it would have more than kMaxVideoFrames frames, found before
// any is drawn), io::Interrupted on SIGINT or SIGTERM.
VideoResult renderVideo(const VideoJob& job);

struct StillsJob {
    std::filesystem::path run;
    // Where to write the PNG of a name ("T-1-0-start.png"): the caller stages them.
    std::function<std::filesystem::path(const std::string& name)> place;
    std::optional<std::string> task;  // one PNG at its start and at the end of each of its phases
    bool overview = true;             // overview.png: the finished building
    PictureOptions picture;
};
// The names of the files written, in order.
std::vector<std::string> renderStills(const StillsJob& job);

// What a video's overview camera frames at this aspect (width / height), and from where: the
// finished building (every component where the run leaves it) with headroom over its roof, from
// the side away from the cranes that place components (no mast stands in front of the work), of
// the three-quarter views 30° or 60° off the site's axes the one that shows the work largest.
struct VideoFraming {
    Eigen::AlignedBox3d bounds;
    Eigen::Vector2d side{-1, -1};  // horizontal, towards the eye
};
VideoFraming videoFraming(const scenes::RunFolder& run, const scenes::RunReport& report, double aspect);

// The title card covers a video's first seconds (its frames are the run's first frames, darkened
// under the title): this many frames of `total` at `fps`, at most a third of them.
std::int64_t titleFrames(std::int64_t total, int fps);
inline constexpr double kTitleSeconds = 2.5;

// "12:03:07" for 43387 s (hours may exceed 24).
std::string clockText(double seconds);

}  // namespace rubicon::render
