// Pictures of a run: the report and replay read back, the video's frames and window, fast play
// without robots, stills of each phase of the paper's panel, and the panel drawn where the replay
// puts it.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <variant>

#include "rubicon/render/sequence.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "run_fixture.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

using test::paperPanelRun;

render::PictureOptions small() {
    render::PictureOptions p;
    p.width = 320;
    p.height = 180;
    return p;
}

// Stills of each phase of the paper panel's task, small, from the video's camera.
render::StillsJob panelTaskStills() {
    render::StillsJob job;
    job.run = paperPanelRun();
    job.task = "T-panel";
    job.overview = false;
    job.picture = small();
    return job;
}

// Pixels close to the crane's yellow (#f2c100) under any light: strong red and green, little blue.
std::size_t yellowPixels(const render::Image& image) {
    std::size_t n = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (p[0] > 90 && p[1] > 0.6 * p[0] && p[1] < 0.95 * p[0] && p[2] < 0.35 * p[0]) ++n;
        }
    return n;
}

render::Image readPng(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return render::decodePng(bytes);
}

}  // namespace

TEST(Sequence, ClockText) {
    EXPECT_EQ(render::clockText(0), "0:00:00");
    EXPECT_EQ(render::clockText(43387), "12:03:07");
    EXPECT_EQ(render::clockText(408190.4), "113:23:10");
}

TEST(Sequence, TheReportReadsBack) {
    const auto run = scenes::readRunReport(paperPanelRun() / "report.json");
    EXPECT_EQ(run.plan, "paper-panel");
    ASSERT_EQ(run.tasks.size(), 2u);
    EXPECT_EQ(run.tasks[1].id, "T-panel");
    EXPECT_EQ(run.tasks[1].agent, "crane");
    EXPECT_EQ(run.tasks[1].crew, "crew");
    ASSERT_EQ(run.tasks[1].phases.size(), 4u);
    EXPECT_EQ(run.tasks[1].phases[0].name, "to_pickup");
    EXPECT_DOUBLE_EQ(run.makespan, run.tasks[1].end);
}

TEST(Sequence, AReportThatIsNotASimulationIsRefused) {
    const auto dir = test::temporaryFolder();
    std::ofstream(dir / "garbage.json") << "{\n  \"format\": oops\n}\n";
    try {
        scenes::readRunReport(dir / "garbage.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("garbage.json:2:"), std::string::npos) << e.diagnostics().formatAll();
    }
    const auto plan = scenes::loadTaskPlan(test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml");
    std::ofstream(dir / "check.json") << scenes::reportJson(plan, scenes::checkFeasibility(plan));
    try {
        scenes::readRunReport(dir / "check.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("rubicon check"), std::string::npos) << e.diagnostics().formatAll();
    }
}

TEST(Sequence, ThePlayerKnowsWhatRunsAndWhatIsCarried) {
    const auto run = scenes::readRunReport(paperPanelRun() / "report.json");
    render::ReplayPlayer player(scenes::RunFolder::open(paperPanelRun()));
    std::uint32_t panel = 0;
    for (std::uint32_t b = 0; b < player.header().bodies.size(); ++b)
        if (player.header().bodies[b].name == "W-panel") panel = b;
    const auto& task = run.tasks[1];
    const double transporting = 0.5 * (task.phases[1].start + task.phases[1].end);
    player.advanceTo(transporting);
    EXPECT_EQ(player.runningTasks(), std::vector<std::uint32_t>{1});
    EXPECT_EQ(player.carriedComponents(), std::vector<std::uint32_t>{panel});
    EXPECT_TRUE(player.state().visible(panel));
    player.advanceTo(run.makespan + 1e-3);  // report.json keeps milliseconds
    EXPECT_TRUE(player.runningTasks().empty());
    EXPECT_TRUE(player.carriedComponents().empty());
    EXPECT_NEAR(player.state().pose(panel).translation().x(), 18.0, 1e-3);
    EXPECT_NEAR(player.time(), run.makespan, 1e-3);
}

TEST(Sequence, TheVideoHasAFrameForEachStepOfTimeAndCanBeCut) {
    const auto dir = test::temporaryFolder();
    render::VideoJob job;
    job.run = paperPanelRun();
    job.video = dir / "panel.mp4";
    job.picture = small();
    job.fps = 10;
    job.speed = 60.0;  // a minute a second: 6 s of process time a frame
    const auto result = render::renderVideo(job);
    const auto run = scenes::readRunReport(paperPanelRun() / "report.json");
    EXPECT_EQ(result.frames, static_cast<std::int64_t>(std::floor(run.makespan / 6.0)) + 1);
    const auto info = render::readVideoInfo(job.video);
    EXPECT_EQ(info.codec, "h264");
    EXPECT_EQ(info.width, 320);
    EXPECT_EQ(info.height, 180);
    EXPECT_EQ(info.frames, result.frames);
    EXPECT_NEAR(info.duration, static_cast<double>(result.frames) / 10.0, 0.11);

    job.video = dir / "cut.mp4";
    job.fromTask = "T-panel";
    job.toTask = "T-panel";
    const auto cut = render::renderVideo(job);
    EXPECT_DOUBLE_EQ(cut.from, run.tasks[1].start);
    EXPECT_DOUBLE_EQ(cut.to, run.tasks[1].end);
    EXPECT_EQ(cut.frames, static_cast<std::int64_t>(std::floor((cut.to - cut.from) / 6.0)) + 1);
    EXPECT_EQ(render::readVideoInfo(job.video).frames, cut.frames);

    job.toTask = "T-nothing";
    EXPECT_THROW(render::renderVideo(job), InputError);
}

// Renders the stills of a job into `folder`; their paths, in order.
std::vector<std::filesystem::path> stillsInto(render::StillsJob job, const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    job.place = [&](const std::string& name) { return folder / name; };
    std::vector<std::filesystem::path> paths;
    for (const std::string& name : render::renderStills(job)) paths.push_back(folder / name);
    return paths;
}

TEST(Sequence, FastPlayHasNoRobotPixels) {
    const auto dir = test::temporaryFolder();
    render::StillsJob job;
    job.run = paperPanelRun();
    job.picture = small();
    job.picture.overlay = false;
    const auto normal = stillsInto(job, dir / "normal");
    job.picture.fast = true;
    const auto fast = stillsInto(job, dir / "fast");
    ASSERT_EQ(normal.size(), 1u);
    ASSERT_EQ(fast.size(), 1u);
    EXPECT_GT(yellowPixels(readPng(normal[0])), 20u);  // the crane's mast and jib
    EXPECT_EQ(yellowPixels(readPng(fast[0])), 0u);
}

TEST(Sequence, StillsOfEachPhaseOfTheTaskAndTheFinishedBuilding) {
    const auto dir = test::temporaryFolder();
    render::StillsJob job;
    job.run = paperPanelRun();
    job.task = "T-panel";
    job.picture = small();
    const auto files = stillsInto(job, dir);
    std::vector<std::string> names;
    for (const auto& f : files) names.push_back(f.filename().string());
    const std::vector<std::string> expected{"T-panel-0-start.png",   "T-panel-1-to_pickup.png", "T-panel-2-transport.png",
                                            "T-panel-3-placing.png", "T-panel-4-returning.png", "overview.png"};
    EXPECT_EQ(names, expected);
    for (const auto& f : files) {
        const render::Image image = readPng(f);
        EXPECT_EQ(image.width, 320);
        EXPECT_EQ(image.height, 180);
    }
}

TEST(Sequence, ThePanelIsDrawnWhereTheReplayPutsIt) {
    // The overview of the finished run, from the camera the sequence uses, without overlay or grid.
    const auto dir = test::temporaryFolder();
    render::StillsJob job;
    job.run = paperPanelRun();
    job.picture = small();
    job.picture.overlay = false;
    job.picture.grid = false;
    const render::Image image = readPng(stillsInto(job, dir).at(0));

    render::ReplayPlayer player(scenes::RunFolder::open(paperPanelRun()));
    player.advanceTo(1e9);
    // The camera: the overview of the components as the run ends, from the diagonal side away
    // from the robots, as renderStills frames the finished building.
    Eigen::AlignedBox3d building;
    Eigen::Vector2d robots = Eigen::Vector2d::Zero();
    int parts = 0;
    for (std::uint32_t b = 0; b < player.header().bodies.size(); ++b) {
        const auto& body = player.header().bodies[b];
        if (body.kind == scenes::ReplayBody::Kind::robot_part) {
            robots += player.state().pose(b).translation().head<2>();
            ++parts;
        }
        if (body.kind != scenes::ReplayBody::Kind::component) continue;
        for (const auto& piece : body.pieces) {
            const auto* box = std::get_if<engine::BoxShape>(&piece.shape);
            if (!box) continue;
            for (int i = 0; i < 8; ++i) {
                const Eigen::Vector3d c((i & 1) ? box->halfExtents.x() : -box->halfExtents.x(),
                                        (i & 2) ? box->halfExtents.y() : -box->halfExtents.y(),
                                        (i & 4) ? box->halfExtents.z() : -box->halfExtents.z());
                building.extend(player.state().pose(b) * (piece.offset * c));
            }
        }
    }
    const Eigen::Vector2d away = building.center().head<2>() - robots / parts;
    const render::Camera camera = render::overviewCamera(building, 320.0 / 180.0, Eigen::Vector2d(away.x() < 0 ? -1 : 1, away.y() < 0 ? -1 : 1));
    // The panel's face towards the camera, at its middle: the panel's blue (#5a78c8).
    const auto at = render::project(camera, 320, 180, Eigen::Vector3d(18.0, 8.0, 1.55));
    ASSERT_TRUE(at.has_value());
    const std::uint8_t* p = image.pixel(static_cast<int>(std::lround(at->x())), static_cast<int>(std::lround(at->y())));
    EXPECT_GT(p[2], p[0] + 25) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);  // blue over red
    EXPECT_GT(p[2], p[1]) << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
}

// ---- For a client: framing, highlight, close-up, title card, overlay, floors ---------------------

namespace {

// The camera the video's overview uses for the panel's run.
render::Camera videoCameraOf(const std::filesystem::path& run, int width, int height) {
    const auto report = scenes::readRunReport(run / "report.json");
    const render::VideoFraming framing = render::videoFraming(scenes::RunFolder::open(run), report, static_cast<double>(width) / height);
    return render::overviewCamera(framing.bounds, static_cast<double>(width) / height, framing.side);
}

std::uint32_t componentBody(const scenes::ReplayHeader& header, const std::string& component) {
    for (std::uint32_t b = 0; b < header.bodies.size(); ++b)
        if (header.bodies[b].kind == scenes::ReplayBody::Kind::component && header.bodies[b].owner == component) return b;
    ADD_FAILURE() << "no component " << component;
    return 0;
}

}  // namespace

struct Silhouette {
    double share = 0.0;  // of the picture's pixels
    int left = 0, right = -1, top = 0, bottom = -1;
};

// The silhouette of what was built: where the finished run differs from the empty site, both
// drawn without robots or grid from the video's camera.
Silhouette builtSilhouette(const std::filesystem::path& run, int width, int height) {
    const render::Camera camera = videoCameraOf(run, width, height);
    const auto report = scenes::readRunReport(run / "report.json");
    render::ReplayPlayer empty(scenes::RunFolder::open(run)), finished(scenes::RunFolder::open(run));
    finished.advanceTo(report.makespan);
    const auto context = render::GlContext::create(render::GlBackend::automatic, width, height);
    render::Renderer renderer(*context, empty.header());
    render::RenderOptions options;
    options.robots = false;
    options.grid = false;
    render::Image before, after;
    renderer.render(empty.state(), camera, options, before);
    renderer.render(finished.state(), camera, options, after);
    Silhouette s{0.0, width, -1, height, -1};
    int covered = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::uint8_t* a = before.pixel(x, y);
            const std::uint8_t* b = after.pixel(x, y);
            if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 24) continue;
            ++covered;
            s.left = std::min(s.left, x);
            s.right = std::max(s.right, x);
            s.top = std::min(s.top, y);
            s.bottom = std::max(s.bottom, y);
        }
    s.share = static_cast<double>(covered) / (width * height);
    return s;
}

TEST(Sequence, TheVideosFramingFillsThePictureWithTheWork) {
    constexpr int width = 320, height = 180;
    const auto fills = [&](const Silhouette& s) { return s.right - s.left > 0.7 * width || s.bottom - s.top > 0.7 * height; };
    // What was built spans most of the picture across or up, inside the border. A building (not
    // one thin panel) also covers a fifth of it at least: a long block seen at three-quarters
    // cannot cover much more of a 16:9 picture without being cut off.
    const Silhouette panel = builtSilhouette(paperPanelRun(), width, height);
    const Silhouette building = builtSilhouette(test::demoBuildingRun(), width, height);
    RecordProperty("panel_share", std::to_string(panel.share));
    RecordProperty("building_share", std::to_string(building.share));
    EXPECT_GT(building.share, 0.20);
    for (const Silhouette& s : {panel, building}) {
        EXPECT_TRUE(fills(s)) << s.left << " to " << s.right << ", " << s.top << " to " << s.bottom << ", share " << s.share;
        EXPECT_GT(s.left, 0);
        EXPECT_LT(s.right, width - 1);
        EXPECT_GT(s.top, 0);
        EXPECT_LT(s.bottom, height - 1);
    }
}

TEST(Sequence, TheComponentBeingCarriedIsHighlightedWhereTheReplayPutsIt) {
    const auto dir = test::temporaryFolder();
    render::StillsJob job = panelTaskStills();
    job.picture.overlay = false;
    job.picture.grid = false;
    const auto files = stillsInto(job, dir);
    const auto report = scenes::readRunReport(paperPanelRun() / "report.json");
    const scenes::RunTask& task = report.tasks.at(1);
    ASSERT_EQ(task.id, "T-panel");
    const render::Camera camera = videoCameraOf(paperPanelRun(), 320, 180);
    std::size_t checked = 0;
    for (std::size_t phase = 0; phase < task.phases.size(); ++phase) {
        render::ReplayPlayer player(scenes::RunFolder::open(paperPanelRun()));
        player.advanceTo(task.phases[phase].end);
        const std::uint32_t panel = componentBody(player.header(), task.component);
        const bool carried = !player.carriedComponents().empty() && player.carriedComponents().front() == panel;
        const auto at = render::project(camera, 320, 180, player.state().pose(panel).translation());
        if (!at) continue;
        const render::Image image = readPng(files.at(phase + 1));
        const std::uint8_t* p = image.pixel(static_cast<int>(at->x()), static_cast<int>(at->y()));
        const bool orange = p[0] > 150 && p[1] > 0.3 * p[0] && p[1] < 0.7 * p[0] && p[2] < 0.25 * p[0];
        EXPECT_EQ(orange, carried) << task.phases[phase].name << ": " << int(p[0]) << " " << int(p[1]) << " " << int(p[2]);
        if (carried) ++checked;
    }
    EXPECT_GT(checked, 0u) << "no phase ends with the panel carried";
}

TEST(Sequence, AStillWhileALoadIsCarriedHasTheCloseUpAtTheBottomRight) {
    const auto dir = test::temporaryFolder();
    render::StillsJob job = panelTaskStills();
    const auto withOverlay = stillsInto(job, dir / "on");
    job.picture.overlay = false;
    const auto without = stillsInto(job, dir / "off");
    // The inset's light frame: pixels brighter than the sky in the bottom-right quarter.
    const auto light = [](const render::Image& image) {
        int n = 0;
        for (int y = image.height / 2; y < image.height; ++y)
            for (int x = image.width / 2; x < image.width; ++x)
                if (image.pixel(x, y)[0] > 238 && image.pixel(x, y)[1] > 238 && image.pixel(x, y)[2] > 232) ++n;
        return n;
    };
    // transport ends with the panel on the hook; returning ends with nothing carried.
    EXPECT_GT(light(readPng(withOverlay.at(2))) - light(readPng(without.at(2))), 300);
    EXPECT_EQ(light(readPng(withOverlay.at(4))), light(readPng(without.at(4))));
}

TEST(Sequence, TheVideoOpensWithATitleCardThenShowsTheOverlay) {
    const auto dir = test::temporaryFolder();
    render::VideoJob job;
    job.run = paperPanelRun();
    job.video = dir / "panel.mp4";
    job.picture = small();
    job.fps = 10;
    job.speed = 60.0;
    const auto result = render::renderVideo(job);
    const std::int64_t title = render::titleFrames(result.frames, job.fps);
    ASSERT_GT(title, 0);
    ASSERT_LT(title, result.frames);
    const auto whiteIn = [](const render::Image& image, int x0, int y0, int x1, int y1) {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                if (image.pixel(x, y)[0] > 200 && image.pixel(x, y)[1] > 200 && image.pixel(x, y)[2] > 200) ++n;
        return n;
    };
    const auto mean = [](const render::Image& image) {
        double sum = 0;
        for (const std::uint8_t v : image.rgb) sum += v;
        return sum / static_cast<double>(image.rgb.size());
    };
    const render::Image card = render::readVideoFrame(job.video, 0);
    const render::Image after = render::readVideoFrame(job.video, title);
    // The card: the picture darkened, white lines across its middle, no overlay box at the top left.
    EXPECT_LT(mean(card), 0.6 * mean(after));
    EXPECT_GT(whiteIn(card, 0, 180 / 4, 320, 3 * 180 / 4), 100);
    EXPECT_EQ(whiteIn(card, 0, 0, 100, 20), 0);
    // After it: the overlay's text at the top left, no title in the middle.
    EXPECT_GT(whiteIn(after, 0, 0, 160, 40), 50);
    // Without the overlay, no card: the first frame is the picture as it is.
    job.picture.overlay = false;
    job.video = dir / "plain.mp4";
    render::renderVideo(job);
    EXPECT_GT(mean(render::readVideoFrame(job.video, 0)), 1.5 * mean(card));
}
