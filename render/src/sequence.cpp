// Pictures of a run: the replay played forward, a camera per frame, the overlay, and the video or
// the stills they make.
#include "rubicon/render/sequence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <system_error>
#include <variant>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/tolerances.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/render/overlay_text.hpp"
#include "rubicon/scenes/floors.hpp"
#include "run_input.hpp"
#include "text_overlay.hpp"

namespace rubicon::render {

namespace fs = std::filesystem;

// ---- ReplayPlayer -------------------------------------------------------------------------------

struct ReplayPlayer::Impl {
    RunReplay replay;
    scenes::ReplayState state;
    std::optional<scenes::ReplayFrame> next;  // read but not applied: it is later than asked
    bool ended = false;
    double time = 0.0;
    std::vector<std::uint32_t> running, carried, carrying;
    std::vector<bool> placed;
    std::size_t placedCount = 0;

    explicit Impl(const scenes::RunFolder& run) : replay(run), state(replay.reader.header()), placed(replay.reader.header().bodies.size(), false) {}

    void drop(std::uint32_t body) {
        for (std::size_t i = carried.size(); i-- > 0;)
            if (carried[i] == body) {
                carried.erase(carried.begin() + static_cast<std::ptrdiff_t>(i));
                carrying.erase(carrying.begin() + static_cast<std::ptrdiff_t>(i));
            }
    }

    void apply(const scenes::ReplayFrame& frame) {
        state.apply(frame);
        time = frame.time;
        for (const scenes::ReplayEvent& e : frame.events) {
            using K = scenes::ReplayEventKind;
            auto forget = [](std::vector<std::uint32_t>& v, std::uint32_t x) { v.erase(std::remove(v.begin(), v.end(), x), v.end()); };
            switch (e.kind) {
                case K::task_started: running.push_back(e.task); break;
                case K::task_ended:
                case K::task_rejected: forget(running, e.task); break;
                case K::component_attached:
                    carried.push_back(e.body);
                    carrying.push_back(e.task);
                    break;
                case K::component_released: drop(e.body); break;
                case K::component_placed:
                    drop(e.body);
                    if (e.body < placed.size() && !placed[e.body]) {
                        placed[e.body] = true;
                        ++placedCount;
                    }
                    break;
                case K::component_appeared: break;
            }
        }
    }
};

ReplayPlayer::ReplayPlayer(const scenes::RunFolder& run) : impl_(std::make_unique<Impl>(run)) {}
ReplayPlayer::~ReplayPlayer() = default;
const scenes::ReplayHeader& ReplayPlayer::header() const { return impl_->replay.reader.header(); }
const scenes::ReplayState& ReplayPlayer::state() const { return impl_->state; }
double ReplayPlayer::time() const { return impl_->time; }
const std::vector<std::uint32_t>& ReplayPlayer::runningTasks() const { return impl_->running; }
const std::vector<std::uint32_t>& ReplayPlayer::carriedComponents() const { return impl_->carried; }
const std::vector<std::uint32_t>& ReplayPlayer::carryingTasks() const { return impl_->carrying; }
std::size_t ReplayPlayer::placedCount() const { return impl_->placedCount; }

void ReplayPlayer::advanceTo(double time) {
    Impl& p = *impl_;
    for (;;) {
        if (!p.next && !p.ended) {
            p.next = p.replay.reader.next();
            if (!p.next) p.ended = true;
        }
        if (!p.next || p.next->time > time) return;
        p.apply(*p.next);
        p.next.reset();
    }
}

// ---- Pictures -----------------------------------------------------------------------------------

std::string clockText(double seconds) {
    const long long s = std::llround(std::max(0.0, seconds));
    return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

namespace {

struct Run {
    scenes::RunFolder replay;  // what players read
    scenes::RunReport report;
};

Run openRun(const fs::path& path) {
    scenes::RunFolder folder = scenes::RunFolder::open(path);
    folder.replay();  // a run without one (--no-replay) is refused now, before anything is drawn
    scenes::RunReport report = scenes::readRunReport(folder.report());
    return Run{std::move(folder), std::move(report)};
}

const scenes::RunTask& findTask(const scenes::RunReport& run, const std::string& id, const fs::path& folder) {
    for (const scenes::RunTask& t : run.tasks)
        if (t.id == id) return t;
    Diagnostics d;
    d.error(SourceLocation{std::make_shared<SourceText>(SourceText{(folder / "report.json").string(), ""}), 0, 0, 1},
            fmt::format("the run has no task '{}'", id));
    throw InputError(std::move(d));
}

// The corners of a piece's bounding box in its body's frame (a cylinder's box, a hull's points).
std::vector<Eigen::Vector3d> pieceCorners(const engine::ShapePiece& piece) {
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> points;
    if (const auto* box = std::get_if<engine::BoxShape>(&piece.shape)) half = box->halfExtents;
    else if (const auto* c = std::get_if<engine::CylinderShape>(&piece.shape)) half = Eigen::Vector3d(c->radius, c->radius, c->halfLength);
    else points = std::get<engine::ConvexHullShape>(piece.shape).points;
    if (points.empty())
        for (int i = 0; i < 8; ++i)
            points.emplace_back((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : -half.z());
    for (Eigen::Vector3d& p : points) p = piece.offset * p;
    return points;
}

// What an overview frames, from where everything is as the run ends. The ground is left out (it
// is large and flat, and would make the building small), and so are the robots' far reaches (a
// jib sweeps a circle wider than the site): of a robot only its parts' origins count.
enum class Framing : unsigned char {
    building,  // the components
    site,      // the components, the site's obstacles and the robots' parts' origins
};
Eigen::AlignedBox3d finalBounds(const scenes::RunFolder& replay, double end, Framing framing) {
    ReplayPlayer player(replay);
    player.advanceTo(end);
    Eigen::AlignedBox3d box;
    using Kind = scenes::ReplayBody::Kind;
    for (std::uint32_t b = 0; b < player.header().bodies.size(); ++b) {
        const scenes::ReplayBody& body = player.header().bodies[b];
        if (body.componentKind == "ground" || body.kind == Kind::rope || !player.state().visible(b)) continue;
        if (framing == Framing::building && body.kind != Kind::component) continue;
        const engine::Pose& pose = player.state().pose(b);
        if (body.kind == Kind::robot_part) {
            box.extend(pose.translation());
            continue;
        }
        for (const engine::ShapePiece& piece : body.pieces)
            for (const Eigen::Vector3d& corner : pieceCorners(piece)) box.extend(pose * corner);
    }
    if (box.isEmpty() && framing == Framing::building) return finalBounds(replay, end, Framing::site);
    return box.isEmpty() ? sceneBounds(player.header(), player.state()) : box;
}

// The diagonal side of the building away from the robots as the run ends, so that no crane
// mast stands between the overview's eye and the building.
Eigen::Vector2d sideAwayFromRobots(const scenes::RunFolder& replay, double end, const Eigen::AlignedBox3d& building) {
    ReplayPlayer player(replay);
    player.advanceTo(end);
    Eigen::Vector2d robots = Eigen::Vector2d::Zero();
    int parts = 0;
    for (std::uint32_t b = 0; b < player.header().bodies.size(); ++b)
        if (player.header().bodies[b].kind == scenes::ReplayBody::Kind::robot_part && player.state().visible(b)) {
            robots += player.state().pose(b).translation().head<2>();
            ++parts;
        }
    const Eigen::Vector2d away = parts == 0 ? Eigen::Vector2d(-1, -1) : Eigen::Vector2d(building.center().head<2>() - robots / parts);
    return Eigen::Vector2d(away.x() < 0 ? -1 : 1, away.y() < 0 ? -1 : 1);
}

// Where a body's pieces are in the site frame now.
Eigen::AlignedBox3d worldBox(const scenes::ReplayBody& body, const engine::Pose& pose) {
    Eigen::AlignedBox3d box;
    for (const engine::ShapePiece& piece : body.pieces)
        for (const Eigen::Vector3d& corner : pieceCorners(piece)) box.extend(pose * corner);
    return box;
}

// "placed 12 of 40 components (30%)".
std::string progressText(std::size_t placed, std::size_t total) {
    const long long percent = total == 0 ? 100 : static_cast<long long>(100 * placed / total);
    return fmt::format("placed {} of {} component{} ({}%)", placed, total, total == 1 ? "" : "s", percent);
}

class Pictures {
public:
    Pictures(const PictureOptions& options, const scenes::ReplayHeader& header, const scenes::RunReport& report, Eigen::AlignedBox3d bounds,
             Eigen::Vector2d overviewSide, std::vector<std::optional<int>> floors)
        : options_(options), header_(header), report_(report), bounds_(bounds), overviewSide_(overviewSide), floors_(std::move(floors)),
          context_(GlContext::create(options.backend, options.width, options.height)), renderer_(*context_, header) {
        for (std::uint32_t b = 0; b < header.bodies.size(); ++b) {
            const scenes::ReplayBody& body = header.bodies[b];
            if (body.kind == scenes::ReplayBody::Kind::robot_part && body.name.ends_with(" cab") && !cab_) cab_ = b;
            if (body.kind == scenes::ReplayBody::Kind::component) {
                ++components_;
                componentBody_.emplace(body.owner, b);
            }
        }
    }

    // `title`: the share of the title card's darkening to draw over this frame, nothing for none.
    void draw(const ReplayPlayer& player, double time, Image& out, std::optional<double> title = std::nullopt) {
        RenderOptions render;
        render.robots = !options_.fast;
        render.grid = options_.grid;
        render.gridSpacing = options_.gridSpacing;
        render.highlighted = player.carriedComponents();
        if (options_.overlay && !title) {
            render.overlay = overlay(player, time);
            render.inset = inset(player);
        }
        renderer_.render(player.state(), camera(player), render, out);
        if (title) {
            if (!titleText_) titleText_ = std::make_unique<TextOverlay>(options_.height, 1.6);
            titleText_->drawCentred(titleLines(), *title, out);
        }
    }

    std::vector<std::string> titleLines() const { return titleCardLines(report_, components_); }

private:
    Camera camera(const ReplayPlayer& player) {
        const double aspect = static_cast<double>(options_.width) / options_.height;
        switch (options_.camera) {
            case CameraPreset::overview: return overviewCamera(bounds_, aspect, overviewSide_);
            case CameraPreset::crane_operator:
                if (cab_) return operatorCamera(player.state().pose(*cab_));
                return overviewCamera(bounds_, aspect, overviewSide_);
            case CameraPreset::follow_load:
                if (!player.carriedComponents().empty()) lastLoad_ = player.state().pose(player.carriedComponents().front()).translation();
                if (lastLoad_) return followCamera(*lastLoad_);
                return overviewCamera(bounds_, aspect, overviewSide_);
        }
        return overviewCamera(bounds_, aspect, overviewSide_);
    }

    // A close-up of the carried load at the bottom right, a third of the picture wide, seen from
    // the overview's side; none while nothing is carried or when the camera follows the load.
    std::optional<RenderOptions::Inset> inset(const ReplayPlayer& player) const {
        if (player.carriedComponents().empty() || options_.camera == CameraPreset::follow_load) return std::nullopt;
        // Of several loads (a crane's and a tow-motor's pallets), the one highest in the air.
        Eigen::AlignedBox3d box;
        for (const std::uint32_t load : player.carriedComponents()) {
            const Eigen::AlignedBox3d candidate = worldBox(header_.bodies[load], player.state().pose(load));
            if (!candidate.isEmpty() && (box.isEmpty() || candidate.min().z() > box.min().z())) box = candidate;
        }
        if (box.isEmpty()) return std::nullopt;
        RenderOptions::Inset inset;
        inset.width = 2 * static_cast<int>(std::lround(options_.width / 6.0));
        inset.height = 2 * static_cast<int>(std::lround(inset.width * static_cast<double>(options_.height) / options_.width / 2.0));
        const int margin = std::max(4, options_.height / 40);
        inset.x = options_.width - inset.width - margin;
        inset.y = options_.height - inset.height - margin;
        // Near enough that the load fills about half the inset, never closer than 6 m.
        inset.camera = followCamera(box.center(), std::max(6.0, 2.2 * box.diagonal().norm()), overviewSide_);
        return inset;
    }

    std::vector<std::string> overlay(const ReplayPlayer& player, double time) const {
        std::vector<std::string> lines;
        lines.push_back(overlayTimeLine(report_, time));
        lines.push_back(progressText(player.placedCount(), components_));
        std::size_t shown = 0;
        for (std::uint32_t t : player.runningTasks()) {
            if (t >= report_.tasks.size()) continue;
            if (++shown > 3) {
                lines.push_back(fmt::format("and {} more", player.runningTasks().size() - 3));
                break;
            }
            const scenes::RunTask& task = report_.tasks[t];
            std::string agents = task.agent;
            if (!task.crew.empty() && task.crew != task.agent) agents += ", " + task.crew;
            std::string what;
            if (auto body = componentBody_.find(task.component); body != componentBody_.end()) {
                what = "  " + task.component;
                if (body->second < floors_.size() && floors_[body->second]) what += fmt::format(", floor {}", *floors_[body->second] + 1);
            }
            lines.push_back(fmt::format("{}{}  ({})", task.id, what, agents));
        }
        return lines;
    }

    PictureOptions options_;
    const scenes::ReplayHeader& header_;
    const scenes::RunReport& report_;
    Eigen::AlignedBox3d bounds_;
    Eigen::Vector2d overviewSide_;
    std::vector<std::optional<int>> floors_;
    std::unique_ptr<GlContext> context_;
    Renderer renderer_;
    std::unique_ptr<TextOverlay> titleText_;
    std::optional<std::uint32_t> cab_;
    std::optional<Eigen::Vector3d> lastLoad_;
    std::size_t components_ = 0;
    std::map<std::string, std::uint32_t> componentBody_;
};

// videoFraming, from a player at the run's end.
VideoFraming framingOf(const ReplayPlayer& player, const scenes::RunFolder& run, const scenes::RunReport& report, double aspect) {
    std::set<std::string> placers;
    for (const scenes::RunTask& t : report.tasks)
        if (t.kind == "robot" && t.feasible && !t.component.empty() && !t.agent.empty()) placers.insert(t.agent);
    VideoFraming framing;
    // The lowest part's origin of each placing robot: its foot on the ground.
    std::map<std::string, Eigen::Vector3d> feet;
    for (std::uint32_t b = 0; b < player.header().bodies.size(); ++b) {
        const scenes::ReplayBody& body = player.header().bodies[b];
        if (!player.state().visible(b)) continue;
        if (body.kind == scenes::ReplayBody::Kind::component) framing.bounds.extend(worldBox(body, player.state().pose(b)));
        if (body.kind != scenes::ReplayBody::Kind::robot_part || !placers.contains(body.owner)) continue;
        const Eigen::Vector3d origin = player.state().pose(b).translation();
        auto [foot, isNew] = feet.try_emplace(body.owner, origin);
        if (!isNew && origin.z() < foot->second.z()) foot->second = origin;
    }
    if (framing.bounds.isEmpty()) framing.bounds = finalBounds(run, report.makespan, Framing::site);
    // Headroom over the roof, for the load on its way in and the jib over the work.
    framing.bounds.max().z() += 0.15 * framing.bounds.sizes().z();
    Eigen::Vector2d away = Eigen::Vector2d::Zero();
    for (const auto& [robot, foot] : feet) away += (framing.bounds.center() - foot).head<2>().normalized();
    // Of the three-quarter views (30° and 60° off the building's sides), the one that shows the
    // work largest, among those from the side away from the cranes.
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 8; ++k) {
        const double angle = (30.0 + 90.0 * (k / 2) + 30.0 * (k % 2)) * std::numbers::pi / 180.0;
        const Eigen::Vector2d side(std::cos(angle), std::sin(angle));
        if (side.dot(away) < 0.0) continue;
        const Camera camera = overviewCamera(framing.bounds, aspect, side);
        const double distance = (camera.eye - camera.target).norm();
        if (distance < nearest - engine::tolerance::kSame) {
            nearest = distance;
            framing.side = side;
        }
    }
    return framing;
}

// The framing and the floors of a run as it ends, from one reading of its replay.
struct Ending {
    VideoFraming framing;
    std::vector<std::optional<int>> floors;
};
Ending endingOf(const scenes::RunFolder& run, const scenes::RunReport& report, double aspect) {
    ReplayPlayer player(run);
    player.advanceTo(report.makespan);
    return Ending{framingOf(player, run, report, aspect), scenes::componentFloors(run)};
}

}  // namespace

std::int64_t videoFrames(double from, double to, double speed, int fps) {
    // Frame k shows the process time from + k * speed / fps; the last frame shows `to`.
    const double frames = std::floor((to - from) / (speed / fps) + engine::tolerance::kWhole) + 1.0;
    if (!(frames <= static_cast<double>(kMaxVideoFrames)))
        throw RenderError(
            fmt::format("this video would have {:.0f} frames ({} to {} at {:g} s a second and {} fps); rubicon makes "
                        "videos of at most {} frames: raise --speed, or narrow it with --from-task and --to-task",
                        frames, clockText(from), clockText(to), speed, fps, kMaxVideoFrames));
    return static_cast<std::int64_t>(frames);
}

VideoFraming videoFraming(const scenes::RunFolder& run, const scenes::RunReport& report, double aspect) {
    ReplayPlayer player(run);
    player.advanceTo(report.makespan);
    return framingOf(player, run, report, aspect);
}

std::int64_t titleFrames(std::int64_t total, int fps) { return std::min(static_cast<std::int64_t>(std::lround(kTitleSeconds * fps)), total / 3); }

VideoResult renderVideo(const VideoJob& job) {
    if (job.fps <= 0 || !(job.speed > 0.0) || !std::isfinite(job.speed))
        throw RenderError(fmt::format("a video needs a frame rate and a speed above zero (got {} fps and {} s a second)", job.fps, job.speed));
    const Run run = openRun(job.run);
    VideoResult result;
    result.from = 0.0;
    result.to = run.report.makespan;
    if (job.fromTask) result.from = findTask(run.report, *job.fromTask, job.run).start;
    if (job.toTask) result.to = findTask(run.report, *job.toTask, job.run).end;
    if (result.to < result.from)
        throw RenderError(fmt::format("'{}' ends at {} before '{}' starts at {}", job.toTask.value_or("the run"), clockText(result.to),
                                      job.fromTask.value_or("the run"), clockText(result.from)));

    const double step = job.speed / job.fps;
    const std::int64_t total = videoFrames(result.from, result.to, job.speed, job.fps);

    ReplayPlayer player(run.replay);
    const Ending ending = endingOf(run.replay, run.report, static_cast<double>(job.picture.width) / job.picture.height);
    Pictures pictures(job.picture, player.header(), run.report, ending.framing.bounds, ending.framing.side, ending.floors);
    const std::int64_t title = job.picture.overlay ? titleFrames(total, job.fps) : 0;
    VideoOptions encoder = job.encoder;
    encoder.width = job.picture.width;
    encoder.height = job.picture.height;
    encoder.fps = job.fps;
    VideoWriter writer(job.video, encoder);
    Image image;
    for (std::int64_t k = 0; k < total; ++k) {
        io::checkInterrupted();
        const double time = k + 1 == total ? result.to : result.from + static_cast<double>(k) * step;
        player.advanceTo(time);
        std::optional<double> shade;
        // Dark under the title, then lighter over its last half second.
        if (k < title) shade = 0.72 * std::min(1.0, static_cast<double>(title - k) / (0.5 * job.fps));
        pictures.draw(player, time, image, shade);
        writer.write(image);
        if (job.progress) job.progress(k + 1, total);
    }
    writer.finish();
    result.frames = total;
    return result;
}

std::vector<std::string> renderStills(const StillsJob& job) {
    const Run run = openRun(job.run);
    struct Shot {
        double time;
        std::string file;
    };
    std::vector<Shot> shots;
    if (job.task) {
        const scenes::RunTask& task = findTask(run.report, *job.task, job.run);
        shots.push_back({task.start, fmt::format("{}-0-start.png", task.id)});
        int n = 1;
        for (const scenes::RunPhase& p : task.phases) shots.push_back({p.end, fmt::format("{}-{}-{}.png", task.id, n++, p.name)});
    }
    if (job.overview) shots.push_back({run.report.makespan, "overview.png"});
    std::stable_sort(shots.begin(), shots.end(), [](const Shot& a, const Shot& b) { return a.time < b.time; });

    ReplayPlayer player(run.replay);
    PictureOptions picture = job.picture;

    // The task's stills framed as the video is.
    const Ending ending = endingOf(run.replay, run.report, static_cast<double>(picture.width) / picture.height);
    const std::vector<std::optional<int>>& floors = ending.floors;
    Pictures pictures(picture, player.header(), run.report, ending.framing.bounds, ending.framing.side, floors);
    // The finished building fills its picture, whatever the camera of the task's stills.
    PictureOptions overviewPicture = picture;
    overviewPicture.camera = CameraPreset::overview;
    std::optional<Pictures> overviewPictures;
    std::vector<std::string> written;
    Image image;
    for (const Shot& shot : shots) {
        player.advanceTo(shot.time);
        if (shot.file == "overview.png") {
            if (!overviewPictures) {
                const Eigen::AlignedBox3d building = finalBounds(run.replay, run.report.makespan, Framing::building);
                overviewPictures.emplace(overviewPicture, player.header(), run.report, building,
                                         sideAwayFromRobots(run.replay, run.report.makespan, building), floors);
            }
            overviewPictures->draw(player, shot.time, image);
        } else {
            pictures.draw(player, shot.time, image);
        }
        const fs::path target = job.place(shot.file);
        {
            std::ofstream out(target, std::ios::binary | std::ios::trunc);
            const std::string png = encodePng(image);
            out.write(png.data(), static_cast<std::streamsize>(png.size()));
            if (!out) throw RenderError(fmt::format("cannot write '{}'", target.string()));
        }
        written.push_back(shot.file);
    }
    return written;
}

}  // namespace rubicon::render
