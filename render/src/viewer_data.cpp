// data.js: a run as the viewer page draws it (docs/viewer.md, "The data file"). The replay is read
// once; each body's poses become keyframes, thinned to those that straight-line interpolation
// needs, quantised (times to the millisecond, positions to the millimetre, quaternions to 1e-4)
// and delta-coded; the shapes become triangle meshes, each distinct one once.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <variant>

#include "calendar_axis.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/tolerances.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/render/renderer.hpp"
#include "rubicon/render/viewer.hpp"
#include "rubicon/scenes/floors.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/trace_reader.hpp"
#include "run_input.hpp"
#include "scene_meshes.hpp"
#include "viewer_run.hpp"

namespace rubicon::render {

namespace fs = std::filesystem;

namespace {

using nlohmann::ordered_json;
using Kind = scenes::ReplayBody::Kind;

// A body's pose at one time: its frame (position, orientation), or a rope's two ends (a, b).
struct Key {
    long long ms = 0;  // the time, in milliseconds: what the page interpolates with
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();  // ropes: the other end
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

struct Track {
    std::vector<Key> keys;
    std::vector<long long> toggles;  // ms: where its visibility changes (components)
};

// The keys that straight-line interpolation needs for every key to stay within the tolerances.
// From each kept key, the next one kept is found by doubling the span while it fits and then
// halving between the last span that fitted and the first that did not (n log n, not n squared);
// every span kept is checked against every key it skips.
std::vector<Key> simplified(const std::vector<Key>& keys, bool rope, double positionTolerance, double angleTolerance) {
    if (keys.size() <= 2) return keys;
    auto fits = [&](std::size_t from, std::size_t to) {
        const Key& a = keys[from];
        const Key& b = keys[to];
        const bool turns = !rope && a.q.angularDistance(b.q) > engine::tolerance::kSame;
        for (std::size_t k = from + 1; k < to; ++k) {
            const Key& key = keys[k];
            const double f = b.ms > a.ms ? static_cast<double>(key.ms - a.ms) / static_cast<double>(b.ms - a.ms) : 0.0;
            if ((a.a + f * (b.a - a.a) - key.a).norm() > positionTolerance) return false;
            if (rope) {
                if ((a.b + f * (b.b - a.b) - key.b).norm() > positionTolerance) return false;
            } else {
                const Eigen::Quaterniond q = turns ? a.q.slerp(f, b.q) : a.q;
                if (q.angularDistance(key.q) > angleTolerance) return false;
            }
        }
        return true;
    };
    std::vector<Key> out{keys.front()};
    std::size_t last = 0;
    const std::size_t end = keys.size() - 1;
    while (last < end) {
        // The farthest key `good` that the span from `last` fits (the next key always does).
        std::size_t good = last + 1, bad = 0, span = 2;
        while (good < end) {
            const std::size_t candidate = std::min(last + span, end);
            if (!fits(last, candidate)) {
                bad = candidate;
                break;
            }
            good = candidate;
            span *= 2;
        }
        if (bad != 0)
            while (bad - good > 1) {
                const std::size_t mid = good + (bad - good) / 2;
                if (fits(last, mid)) good = mid;
                else bad = mid;
            }
        out.push_back(keys[good]);
        last = good;
    }
    return out;
}

long long toMs(double seconds) { return std::llround(seconds * 1000.0); }
long long toMm(double metres) { return std::llround(metres * 1000.0); }
long long toE4(double v) { return std::llround(v * 10000.0); }

// Delta-coding: each number after the first of its column is the difference from the one before.
struct DeltaColumns {
    std::vector<long long> last;
    explicit DeltaColumns(std::size_t columns) : last(columns, 0) {}
    void push(ordered_json& into, std::size_t column, long long value) {
        into.push_back(value - last[column]);
        last[column] = value;
    }
};

bool isDefaultColour(const engine::Colour& c) {
    const engine::Colour standard;
    return c.r == standard.r && c.g == standard.g && c.b == standard.b;
}

// The colour the renderer gives it (renderer.cpp): its own, or the ground's, a rope's, its kind's.
engine::Colour colourOf(const scenes::ReplayBody& body) {
    if (!isDefaultColour(body.colour)) return body.colour;
    if (body.componentKind == "ground") return {0.53f, 0.52f, 0.43f};
    if (body.kind == Kind::rope) return {0.16f, 0.16f, 0.17f};
    return kindColour(body.componentKind);
}

double threeDecimals(double v) {
    const double r = std::round(v * 1000.0) / 1000.0;
    return r == 0.0 ? 0.0 : r;
}

// A quaternion with w >= 0 (the first non-zero of x, y, z positive when w is 0): one sign for
// each rotation, so that equal rotations give equal numbers.
Eigen::Quaterniond canonical(Eigen::Quaterniond q) {
    q.normalize();
    const double c[4] = {q.w(), q.x(), q.y(), q.z()};
    for (const double v : c)
        if (v != 0.0) {
            if (v < 0.0) q.coeffs() = -q.coeffs();
            break;
        }
    return q;
}

struct ReadReplay {
    scenes::ReplayHeader header;
    std::vector<Track> tracks;
    std::vector<std::array<long long, 3>> placements;  // ms, task, body
    std::vector<std::array<long long, 2>> rejections;  // ms, task
    std::size_t frames = 0;
    long long endMs = 0;
};

ReadReplay readReplay(const scenes::RunFolder& run, long long holdAfter) {
    RunReplay replay(run);
    scenes::ReplayReader& reader = replay.reader;
    ReadReplay r;
    r.header = reader.header();
    const std::size_t n = r.header.bodies.size();
    r.tracks.resize(n);
    std::vector<bool> shown(n);
    for (std::size_t b = 0; b < n; ++b) shown[b] = r.header.bodies[b].kind != Kind::component;
    long long previousFrame = 0;
    auto push = [&](std::uint32_t body, Key key) {
        std::vector<Key>& keys = r.tracks[body].keys;
        // Between two moves a body stands still: after a pause, it is held until the frame
        // before this one, so that interpolation does not spread the move over the pause. A
        // shorter stand (a crane's slew, trolley and hoist steps take turns) is interpolated
        // through, so that the motion plays smoothly.
        if (!keys.empty() && previousFrame > keys.back().ms + holdAfter && key.ms > previousFrame) {
            Key hold = keys.back();
            hold.ms = previousFrame;
            keys.push_back(hold);
        }
        if (!keys.empty() && keys.back().ms == key.ms) keys.back() = key;
        else keys.push_back(key);
    };
    while (auto frame = reader.next()) {
        if ((r.frames & 4095u) == 0) io::checkInterrupted();
        const long long ms = toMs(frame->time);
        for (const scenes::BodyPose& p : frame->poses) {
            Key k;
            k.ms = ms;
            k.a = p.position;
            k.q = p.orientation.normalized();
            push(p.body, k);
        }
        for (const scenes::RopePose& rope : frame->ropes) {
            Key k;
            k.ms = ms;
            k.a = rope.from;
            k.b = rope.to;
            push(rope.body, k);
        }
        for (const scenes::ReplayEvent& e : frame->events) {
            using K = scenes::ReplayEventKind;
            if (e.kind == K::component_placed) r.placements.push_back({ms, e.task, e.body});
            if (e.kind == K::task_rejected) r.rejections.push_back({ms, e.task});
            if (!e.hasBody() || r.header.bodies[e.body].kind != Kind::component) continue;
            const bool visible = e.kind == K::component_appeared ? true : e.kind == K::component_released ? false : shown[e.body];
            if (visible != shown[e.body]) {
                shown[e.body] = visible;
                std::vector<long long>& toggles = r.tracks[e.body].toggles;
                // Appearing and going again within one millisecond cancel out.
                if (!toggles.empty() && toggles.back() == ms) toggles.pop_back();
                else toggles.push_back(ms);
            }
        }
        previousFrame = ms;
        r.endMs = ms;
        ++r.frames;
    }
    return r;
}

Eigen::AlignedBox3d pieceBox(const engine::ShapePiece& piece, const Eigen::Isometry3d& pose) {
    const Eigen::AlignedBox3d local = shapeBox(piece.shape);
    Eigen::AlignedBox3d box;
    for (int i = 0; i < 8; ++i) box.extend(pose * piece.offset * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    return box;
}

// What moved each robot when (docs/viewer.md, "The data file"): from a run simulated with
// --trace, each robot's script as text, and each run of committed steps of one command (a row of
// `rubicon explain`) as [robot, task, phase, start ms, end ms, line, column, command, by, steps,
// refused just before or on the way], by start time.
ordered_json traceData(const scenes::RunTrace& trace, const viewer::RunReport& report) {
    std::map<std::string, std::size_t> taskIndex, robotIndex;
    for (std::size_t t = 0; t < report.tasks.size(); ++t) taskIndex.emplace(report.tasks[t].id, t);
    ordered_json scripts = ordered_json::array();
    for (const scenes::TraceRobot& r : trace.robots) {
        robotIndex.emplace(r.id, scripts.size());
        scripts.push_back({{"robot", r.id}, {"behaviour", r.behaviour}, {"text", r.script}});
    }
    std::vector<ordered_json> moves;
    std::vector<long long> starts;
    for (const scenes::TaskTrace& t : trace.tasks) {
        const auto robot = robotIndex.find(t.robot);
        const auto task = taskIndex.find(t.id);
        if (robot == robotIndex.end() || task == taskIndex.end()) continue;
        for (const scenes::TraceRow& row : t.rows) {
            if (row.kind != scenes::TraceRow::Kind::steps) continue;
            std::string refused;
            for (const scenes::TraceRefusal& r : row.refused)
                refused += fmt::format("{}{} x {}: {}", refused.empty() ? "" : "\n", r.count, r.what, r.why);
            const long long start = std::llround(row.start * 1000.0);
            moves.push_back({robot->second, task->second, row.phase, start, std::llround(row.end * 1000.0), row.line, row.column, row.command, row.by,
                             row.steps, refused});
            starts.push_back(start);
        }
    }
    std::vector<std::size_t> order(moves.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return starts[a] < starts[b]; });
    ordered_json sorted = ordered_json::array();
    for (std::size_t i : order) sorted.push_back(std::move(moves[i]));
    return {{"scripts", std::move(scripts)}, {"moves", std::move(sorted)}};
}

// A task's lift as report.json has it (docs/cli.md, "lift"), for the pick panel and the colouring
// by share; null where it has none.
// A calendar run's time axis for the scrubber: ticks and periods as [seconds, label], the time
// outside working hours as [from, to].
ordered_json calendarAxisData(const scenes::WorkingCalendar& calendar, double end) {
    const viewer::CalendarAxisMarks marks = viewer::calendarAxisMarks(calendar, end);
    ordered_json axis = {{"ticks", ordered_json::array()}, {"periods", ordered_json::array()}, {"off_shift", ordered_json::array()}};
    for (const viewer::CalendarTick& t : marks.ticks) axis["ticks"].push_back({threeDecimals(t.time), t.label});
    for (const viewer::CalendarTick& p : marks.periods) axis["periods"].push_back({threeDecimals(p.time), p.label});
    for (const auto& [from, to] : marks.offShift) axis["off_shift"].push_back({threeDecimals(from), threeDecimals(to)});
    return axis;
}

ordered_json liftData(const std::optional<scenes::RunLift>& lift) {
    if (!lift) return nullptr;
    auto orNull = [](const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); };
    return {{"mass_kg", lift->mass},
            {"rigging_mass_kg", lift->riggingMass},
            {"load_kg", lift->load},
            {"pick_up_radius_m", lift->pickUpRadius},
            {"pick_up_capacity_kg", lift->pickUpCapacity},
            {"pick_up_share", orNull(lift->pickUpShare)},
            {"path_worst_radius_m", orNull(lift->pathWorstRadius)},
            {"path_worst_capacity_kg", orNull(lift->pathWorstCapacity)},
            {"path_worst_share", orNull(lift->pathWorstShare)},
            {"set_down_radius_m", lift->setDownRadius},
            {"set_down_capacity_kg", lift->setDownCapacity},
            {"set_down_share", orNull(lift->setDownShare)},
            {"chart_share", orNull(lift->chartShare)},
            {"flag", lift->flag}};
}

}  // namespace

std::string viewerData(const fs::path& run, const ViewerOptions& options, ViewerSummary* summary) {
    if (!(options.positionTolerance >= 0.0) || !(options.angleTolerance >= 0.0) || !(options.holdAfter >= 0.0))
        throw std::invalid_argument("the viewer's keyframe tolerances must not be negative");
    const scenes::RunFolder folder = scenes::RunFolder::open(run);
    const viewer::RunReport report = viewer::readRunReport(folder.report());
    ReadReplay replay = readReplay(folder, toMs(options.holdAfter));
    const std::vector<std::optional<int>> floors = scenes::componentFloors(folder);
    const auto& bodies = replay.header.bodies;
    ViewerSummary s;
    s.bodies = bodies.size();
    s.steps = replay.frames;

    ordered_json data;
    data["format"] = "rubicon viewer 1";
    data["run_id"] = folder.runId().hex();
    data["plan"] = report.plan;
    data["currency"] = report.currency;
    data["makespan"] = report.makespan;
    data["end"] = static_cast<double>(std::max(replay.endMs, toMs(report.makespan))) / 1000.0;
    // The browser turns a second into a date itself (Intl, the same IANA zones): docs/viewer.md.
    if (report.calendar) {
        data["calendar"] = {{"start_utc_s", report.calendar->startUtc}, {"time_zone", report.calendar->timeZone}};
        // The scrubber's axis: the marks of the charts' (calendar_axis.hpp), computed once here.
        data["calendar"]["axis"] = calendarAxisData(*report.calendar, data["end"].get<double>());
    }
    data["tolerance"] = {{"position_m", options.positionTolerance}, {"angle_deg", options.angleTolerance}, {"hold_after_s", options.holdAfter}};
    data["units"] = {{"time", "ms"}, {"position", "mm"}, {"quaternion", 1e-4}, {"normal", 1e-3}};

    // Meshes: each distinct shape once, as triangles in the shape's own frame. The rope's is a
    // unit cylinder from z = 0 to 1, scaled to each rope's radius and length.
    ordered_json meshes = ordered_json::array();
    std::map<std::vector<double>, std::size_t> meshOfKey;
    auto addMesh = [&](const MeshGeometry& geometry, double lift) {
        ordered_json positions = ordered_json::array(), normals = ordered_json::array();
        for (const MeshVertex& v : geometry.triangles) {
            positions.push_back(toMm(v.position[0]));
            positions.push_back(toMm(v.position[1]));
            positions.push_back(toMm(v.position[2] + lift));
            for (const float c : v.normal) normals.push_back(std::llround(c * 1000.0));
        }
        meshes.push_back({{"positions", std::move(positions)}, {"normals", std::move(normals)}});
        return meshes.size() - 1;
    };
    std::size_t ropeMesh = SIZE_MAX;

    ordered_json bodyList = ordered_json::array();
    Eigen::AlignedBox3d bounds;
    const double angleTolerance = options.angleTolerance * units::degree;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        const scenes::ReplayBody& body = bodies[b];
        const bool rope = body.kind == Kind::rope;
        ordered_json j;
        j["name"] = body.name;
        j["kind"] = scenes::replayBodyKindName(body.kind);
        j["owner"] = body.owner;
        j["componentKind"] = body.componentKind;
        j["floor"] = floors[b] ? ordered_json(*floors[b]) : ordered_json(nullptr);
        const engine::Colour colour = colourOf(body);
        j["colour"] = {threeDecimals(colour.r), threeDecimals(colour.g), threeDecimals(colour.b)};
        ordered_json pieces = ordered_json::array();
        if (rope) {
            if (ropeMesh == SIZE_MAX) ropeMesh = addMesh(cylinderMesh(1.0, 0.5, 8), 0.5);
            pieces.push_back({ropeMesh, 0, 0, 0, 0, 0, 0, 10000});
            j["ropeRadius"] = body.ropeRadius;
        }
        for (const engine::ShapePiece& piece : body.pieces) {
            const std::vector<double> key = shapeKey(piece.shape);
            auto it = meshOfKey.find(key);
            if (it == meshOfKey.end()) it = meshOfKey.emplace(key, addMesh(shapeMesh(piece.shape), 0.0)).first;
            const Eigen::Quaterniond q = canonical(Eigen::Quaterniond(piece.offset.linear()));
            const Eigen::Vector3d t = piece.offset.translation();
            pieces.push_back({it->second, toMm(t.x()), toMm(t.y()), toMm(t.z()), toE4(q.x()), toE4(q.y()), toE4(q.z()), toE4(q.w())});
        }
        j["pieces"] = std::move(pieces);

        Track& track = replay.tracks[b];
        const std::vector<Key> keys = simplified(track.keys, rope, options.positionTolerance, angleTolerance);
        if (!keys.empty()) {
            ordered_json t = ordered_json::array(), p = ordered_json::array(), q = ordered_json::array(), e = ordered_json::array();
            DeltaColumns columns(11);
            Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
            for (const Key& k : keys) {
                columns.push(t, 0, k.ms);
                for (int c = 0; c < 3; ++c) columns.push(p, 1 + static_cast<std::size_t>(c), toMm(k.a[c]));
                if (rope) {
                    for (int c = 0; c < 3; ++c) columns.push(e, 4 + static_cast<std::size_t>(c), toMm(k.b[c]));
                } else {
                    // The sign nearest the previous key's: the same rotation, smaller differences.
                    Eigen::Quaterniond here = k.q;
                    if (here.dot(previous) < 0.0) here.coeffs() = -here.coeffs();
                    previous = here;
                    columns.push(q, 7, toE4(here.x()));
                    columns.push(q, 8, toE4(here.y()));
                    columns.push(q, 9, toE4(here.z()));
                    columns.push(q, 10, toE4(here.w()));
                }
            }
            ordered_json motion{{"t", std::move(t)}, {"p", std::move(p)}};
            if (rope) motion["e"] = std::move(e);
            else motion["q"] = std::move(q);
            j["track"] = std::move(motion);
            ++s.tracks;
            s.keys += keys.size();
        }
        if (!track.toggles.empty()) j["toggles"] = track.toggles;
        j["shown"] = body.kind != Kind::component;
        bodyList.push_back(std::move(j));

        // What the camera frames first: everything standing at the end but the ground.
        const bool visibleAtEnd = body.kind != Kind::component || track.toggles.size() % 2 == 1;
        if (visibleAtEnd && body.componentKind != "ground" && !rope) {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            if (!track.keys.empty()) {
                pose.translation() = track.keys.back().a;
                pose.linear() = track.keys.back().q.toRotationMatrix();
            }
            for (const engine::ShapePiece& piece : body.pieces) bounds.extend(pieceBox(piece, pose));
        }
    }
    if (bounds.isEmpty()) bounds = Eigen::AlignedBox3d(Eigen::Vector3d(-10, -10, 0), Eigen::Vector3d(10, 10, 10));
    data["bounds"] = {{"min", {threeDecimals(bounds.min().x()), threeDecimals(bounds.min().y()), threeDecimals(bounds.min().z())}},
                      {"max", {threeDecimals(bounds.max().x()), threeDecimals(bounds.max().y()), threeDecimals(bounds.max().z())}}};
    data["meshes"] = std::move(meshes);
    data["bodies"] = std::move(bodyList);
    s.meshes = data["meshes"].size();

    ordered_json placements = ordered_json::array();
    for (const auto& p : replay.placements) placements.push_back(p);
    data["placements"] = std::move(placements);

    // Tasks: the report's, with the body of each task's component.
    std::map<std::string, long long> componentBody;
    for (std::size_t b = 0; b < bodies.size(); ++b)
        if (bodies[b].kind == Kind::component) componentBody.emplace(bodies[b].owner.empty() ? bodies[b].name : bodies[b].owner, b);
    ordered_json tasks = ordered_json::array();
    for (const viewer::RunTask& t : report.tasks) {
        ordered_json task;
        task["id"] = t.id;
        task["kind"] = t.kind;
        task["agent"] = t.agent;
        task["crew"] = t.crew;
        task["component"] = t.component;
        const auto body = componentBody.find(t.component);
        task["body"] = body == componentBody.end() ? -1 : body->second;
        task["feasible"] = t.feasible;
        if (!t.feasible) {
            task["reasonCode"] = t.reasonCode;
            task["reason"] = t.reason;
        }
        task["start"] = t.start;
        task["end"] = t.end;
        task["cost"] = t.cost;
        task["steps"] = t.steps;
        task["waited"] = t.waited;
        task["movedBy"] = viewer::movedBy(t);
        task["lift"] = liftData(t.lift);
        ordered_json phases = ordered_json::array();
        for (const viewer::RunPhase& p : t.phases) phases.push_back({p.name, p.start, p.end, p.movedBy, p.plannedSteps});
        task["phases"] = std::move(phases);
        tasks.push_back(std::move(task));
    }
    data["tasks"] = std::move(tasks);
    data["lifts"] = {{"warning", report.lifts.warning}, {"critical", report.lifts.critical}};
    if (folder.hasTrace()) data["trace"] = traceData(scenes::readTrace(folder), report);
    ordered_json agents = ordered_json::array();
    for (const auto& [agent, cost] : report.costByAgent) agents.push_back({{"id", agent}, {"cost", cost}});
    data["agents"] = std::move(agents);
    data["totals"] = {{"cost", report.cost},           {"feasible", report.feasible}, {"rejected", report.rejected}, {"steps", report.steps},
                      {"distance_m", report.distance}, {"waited_s", report.waited},   {"tasks", report.tasks.size()}};

    std::string text = "// rubicon viewer data (docs/viewer.md)\nwindow.RUBICON_VIEWER_DATA = ";
    // JSON is JavaScript; U+2028 and U+2029 are escaped by dump()'s ASCII mode, so any name is safe.
    text += data.dump(-1, ' ', true);
    text += ";\n";
    s.dataBytes = text.size();
    if (summary) *summary = s;
    return text;
}

}  // namespace rubicon::render
