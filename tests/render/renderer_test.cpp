// The offscreen GL contexts (OSMesa and EGL), the renderer, the cameras and the overlay
// (render/src/gl_context*.cpp, renderer.cpp, camera.cpp, text_overlay.cpp).

#include "rubicon/render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <string>

#include "rubicon/render/video_writer.hpp"
#include "test_support.hpp"

namespace rubicon::render {
namespace {
namespace fs = std::filesystem;
using Kind = scenes::ReplayBody::Kind;

// An environment variable set for one scope, restored after it.
class ScopedEnvironment {
public:
    ScopedEnvironment(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) ::setenv(name, value, 1);
        else ::unsetenv(name);
    }
    ~ScopedEnvironment() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
        else ::unsetenv(name_);
    }
    ScopedEnvironment(const ScopedEnvironment&) = delete;
    ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

engine::Pose at(double x, double y, double z, double turnDegrees = 0.0) {
    engine::Pose pose = engine::Pose::Identity();
    pose.translation() = Eigen::Vector3d(x, y, z);
    pose.linear() = Eigen::AngleAxisd(turnDegrees * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return pose;
}

scenes::ReplayBody body(const std::string& name, Kind kind, engine::ConvexShape shape, engine::Colour colour = {}, std::string componentKind = "") {
    scenes::ReplayBody b;
    b.name = name;
    b.kind = kind;
    b.componentKind = std::move(componentKind);
    b.pieces.push_back({std::move(shape), engine::Pose::Identity()});
    b.colour = colour;
    return b;
}

// A ground 40 m square (its top at z = 0), a red box 2 m on a side standing at the origin, a
// blue robot part beside it, a yellow cylinder and a green hull behind, and a rope.
struct Scene {
    static constexpr std::uint32_t ground = 0, redBox = 1, robot = 2, cylinder = 3, hull = 4, rope = 5;
    static inline const Eigen::Vector3d redCentre{0, 0, 1}, robotCentre{4, 0, 2}, cylinderCentre{-4, 3, 1.5}, hullCentre{3, 6, 1};
    static inline const Eigen::Vector3d ropeTop{4, 0, 6}, ropeBottom{4, 0, 4};

    scenes::ReplayHeader header;
    scenes::ReplayState state;

    Scene() : header(makeHeader()), state(header) {
        scenes::ReplayFrame frame;
        frame.poses.push_back({ground, {0, 0, 0}, Eigen::Quaterniond::Identity()});
        frame.poses.push_back({redBox, redCentre, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()))});
        frame.poses.push_back({robot, robotCentre, Eigen::Quaterniond::Identity()});
        frame.poses.push_back({cylinder, cylinderCentre, Eigen::Quaterniond::Identity()});
        frame.poses.push_back({hull, hullCentre, Eigen::Quaterniond::Identity()});
        frame.ropes.push_back({rope, ropeTop, ropeBottom});
        for (std::uint32_t b : {redBox, cylinder, hull}) frame.events.push_back({scenes::ReplayEventKind::component_appeared, 0, b});
        state.apply(frame);
    }

    static scenes::ReplayHeader makeHeader() {
        scenes::ReplayHeader h;
        h.plan = "renderer test";
        scenes::ReplayBody g = body("ground", Kind::site, engine::BoxShape{{20, 20, 0.5}}, {}, "ground");
        g.pieces.front().offset = at(0, 0, -0.5);
        h.bodies.push_back(g);
        h.bodies.push_back(body("red box", Kind::component, engine::BoxShape{{1, 1, 1}}, {0.9f, 0.1f, 0.1f}, "wall_panel"));
        scenes::ReplayBody arm = body("arm", Kind::robot_part, engine::BoxShape{{0.5, 0.5, 2}}, {0.1f, 0.3f, 0.95f});
        arm.owner = "robot-1";
        h.bodies.push_back(arm);
        h.bodies.push_back(body("tank", Kind::component, engine::CylinderShape{1.0, 1.5}, {0.95f, 0.8f, 0.1f}, "other"));
        // An octahedron with a doubled and an inner point: the hull must drop both.
        engine::ConvexHullShape octahedron;
        octahedron.points = {{1.2, 0, 0}, {-1.2, 0, 0}, {0, 1.2, 0}, {0, -1.2, 0}, {0, 0, 1}, {0, 0, -1}, {0, 0, 1}, {0.1, 0.1, 0.1}};
        h.bodies.push_back(body("gem", Kind::component, octahedron, {0.1f, 0.8f, 0.2f}, "other"));
        scenes::ReplayBody r;
        r.name = "hoist rope";
        r.kind = Kind::rope;
        r.owner = "robot-1";
        r.ropeRadius = 0.15;
        h.bodies.push_back(r);
        return h;
    }
};

Camera sceneCamera() {
    Camera camera;
    camera.eye = {-3, -14, 6};
    camera.target = {0.5, 1, 1.5};
    return camera;
}

struct Rgb {
    int r, g, b;
};

Rgb pixelAt(const Image& image, const Camera& camera, const Eigen::Vector3d& point) {
    const std::optional<Eigen::Vector2d> p = project(camera, image.width, image.height, point);
    EXPECT_TRUE(p) << "the point " << point.transpose() << " is out of the picture";
    if (!p) return {0, 0, 0};
    const std::uint8_t* px = image.pixel(std::min(static_cast<int>(p->x()), image.width - 1), std::min(static_cast<int>(p->y()), image.height - 1));
    return {px[0], px[1], px[2]};
}

::testing::AssertionResult near(const Rgb& actual, const Eigen::Vector3f& expected, int tolerance) {
    const int r = static_cast<int>(std::lround(expected.x() * 255)), g = static_cast<int>(std::lround(expected.y() * 255)),
              b = static_cast<int>(std::lround(expected.z() * 255));
    if (std::abs(actual.r - r) <= tolerance && std::abs(actual.g - g) <= tolerance && std::abs(actual.b - b) <= tolerance)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "pixel (" << actual.r << ", " << actual.g << ", " << actual.b << ") is not within " << tolerance
                                         << " of (" << r << ", " << g << ", " << b << ")";
}

std::string backendName(const ::testing::TestParamInfo<GlBackend>& info) { return info.param == GlBackend::osmesa ? "osmesa" : "egl"; }

// ---- Contexts ---------------------------------------------------------------------------------

class Backend : public ::testing::TestWithParam<GlBackend> {};

TEST_P(Backend, GivesASoftwareCoreProfileOfAtLeast33) {
    const auto context = GlContext::create(GetParam(), 64, 48);
    EXPECT_EQ(context->backend(), GetParam() == GlBackend::osmesa ? "osmesa" : "egl");
    const std::string renderer = context->renderer();
    EXPECT_TRUE(renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos) << renderer;
    int major = 0, minor = 0;
    ASSERT_EQ(std::sscanf(context->version().c_str(), "%d.%d", &major, &minor), 2) << context->version();
    EXPECT_GE(major * 10 + minor, 33) << context->version();
    EXPECT_EQ(context->width(), 64);
    EXPECT_EQ(context->height(), 48);
}

TEST_P(Backend, DrawsTheKnownSceneWhereItsPointsProject) {
    const auto context = GlContext::create(GetParam(), 320, 240);
    Scene scene;
    Renderer renderer(*context, scene.header);
    const Camera camera = sceneCamera();
    RenderOptions options;
    Image image;
    renderer.render(scene.state, camera, options, image);
    ASSERT_EQ(image.width, 320);
    ASSERT_EQ(image.height, 240);

    // The red box's visible faces are lit red; its centre is behind the face facing the camera.
    const Rgb red = pixelAt(image, camera, Scene::redCentre);
    EXPECT_GT(red.r, 120);
    EXPECT_LT(red.g, 60);
    EXPECT_LT(red.b, 60);
    const Rgb blue = pixelAt(image, camera, Scene::robotCentre);
    EXPECT_GT(blue.b, 120);
    EXPECT_LT(blue.r, 60);
    const Rgb yellow = pixelAt(image, camera, Scene::cylinderCentre);
    EXPECT_GT(yellow.r, 120);
    EXPECT_GT(yellow.g, 100);
    EXPECT_LT(yellow.b, 60);
    const Rgb green = pixelAt(image, camera, Scene::hullCentre);
    EXPECT_GT(green.g, 100);
    EXPECT_LT(green.r, 60);
    EXPECT_LT(green.b, 60);
    const Rgb rope = pixelAt(image, camera, 0.5 * (Scene::ropeTop + Scene::ropeBottom));
    EXPECT_LT(rope.r + rope.g + rope.b, 200);
    // Above the box and the horizon: sky, exactly its colour.
    EXPECT_TRUE(near(pixelAt(image, camera, {0, 0, 7}), options.sky, 1));
    // The ground in front of the box: not sky and not red.
    const Rgb ground = pixelAt(image, camera, {-1, -5, 0});
    EXPECT_FALSE(near(ground, options.sky, 20));
    EXPECT_LT(ground.r, 200);
    // The picture's top row is the sky, its bottom row the ground: rows come top first.
    EXPECT_TRUE(near(Rgb{image.pixel(5, 0)[0], image.pixel(5, 0)[1], image.pixel(5, 0)[2]}, options.sky, 1));
    EXPECT_FALSE(near(Rgb{image.pixel(5, 239)[0], image.pixel(5, 239)[1], image.pixel(5, 239)[2]}, options.sky, 20));
}

// The terrain's haze is worked out per pixel: its quad's corners lie far past the fog, so haze per
// vertex would make it all sky, and no haze would make it all one colour.
TEST_P(Backend, TheTerrainFadesIntoTheSkyWithDistance) {
    const auto context = GlContext::create(GetParam(), 320, 240);
    Scene scene;
    Renderer renderer(*context, scene.header);
    const Camera camera = sceneCamera();  // 16 m from its target: the haze goes from 150 to 900 m
    RenderOptions options;
    Image image;
    renderer.render(scene.state, camera, options, image);
    const Eigen::Vector3d ahead = Eigen::Vector3d(camera.target.x() - camera.eye.x(), camera.target.y() - camera.eye.y(), 0).normalized();
    const auto terrainAt = [&](double metres) {
        const Eigen::Vector3d flat = camera.eye + metres * ahead;
        return pixelAt(image, camera, {flat.x(), flat.y(), 0.0});
    };
    const auto skyDistance = [&](const Rgb& c) {
        return std::abs(c.r - std::lround(options.sky.x() * 255)) + std::abs(c.g - std::lround(options.sky.y() * 255)) +
            std::abs(c.b - std::lround(options.sky.z() * 255));
    };
    const Rgb near300 = terrainAt(300.0), near700 = terrainAt(700.0);
    EXPECT_FALSE(near(near300, options.sky, 10));
    EXPECT_LT(skyDistance(near700) + 10, skyDistance(near300));
}

TEST_P(Backend, WithoutRobotsTheirPartsAndRopesAreGoneAndTheRestStays) {
    const auto context = GlContext::create(GetParam(), 320, 240);
    Scene scene;
    Renderer renderer(*context, scene.header);
    const Camera camera = sceneCamera();
    RenderOptions options;
    Image withRobots, image;
    renderer.render(scene.state, camera, options, withRobots);
    options.robots = false;
    renderer.render(scene.state, camera, options, image);
    const Rgb where = pixelAt(image, camera, Scene::robotCentre);
    EXPECT_FALSE(where.b > 120 && where.r < 60) << "the robot part is still drawn";
    // Where the dark rope was, the distant land behind it shows instead.
    const Rgb ropeDrawn = pixelAt(withRobots, camera, 0.5 * (Scene::ropeTop + Scene::ropeBottom));
    const Rgb rope = pixelAt(image, camera, 0.5 * (Scene::ropeTop + Scene::ropeBottom));
    EXPECT_GT((rope.r + rope.g + rope.b) - (ropeDrawn.r + ropeDrawn.g + ropeDrawn.b), 60) << "the rope is still drawn";
    const Rgb red = pixelAt(image, camera, Scene::redCentre);
    EXPECT_GT(red.r, 120);
    EXPECT_LT(red.g, 60);
}

TEST_P(Backend, DrawsTheSameStateTheSameWayTwice) {
    const auto context = GlContext::create(GetParam(), 160, 120);
    Scene scene;
    Renderer renderer(*context, scene.header);
    RenderOptions options;
    options.overlay = {"process time 0:12:34"};
    Image first, second;
    renderer.render(scene.state, sceneCamera(), options, first);
    renderer.render(scene.state, sceneCamera(), options, second);
    EXPECT_EQ(first.rgb, second.rgb);
}

INSTANTIATE_TEST_SUITE_P(Backends, Backend, ::testing::Values(GlBackend::osmesa, GlBackend::egl), backendName);

TEST(GlContext, RefusesSizesTheEncoderCannotTake) {
    for (const auto& [w, h] : {std::pair{63, 48}, {64, 47}, {8, 8}, {5000, 64}}) {
        try {
            GlContext::create(GlBackend::osmesa, w, h);
            ADD_FAILURE() << w << " x " << h << " was accepted";
        } catch (const RenderError& e) {
            EXPECT_NE(std::string(e.what()).find("even"), std::string::npos) << e.what();
        }
    }
}

TEST(GlContext, RubiconGlChoosesTheBackend) {
    {
        ScopedEnvironment egl("RUBICON_GL", "egl");
        EXPECT_EQ(GlContext::create(GlBackend::automatic, 32, 32)->backend(), "egl");
    }
    {
        ScopedEnvironment osmesa("RUBICON_GL", "osmesa");
        EXPECT_EQ(GlContext::create(GlBackend::automatic, 32, 32)->backend(), "osmesa");
        // Asking for one by name wins over the environment.
        EXPECT_EQ(GlContext::create(GlBackend::egl, 32, 32)->backend(), "egl");
    }
    {
        ScopedEnvironment unset("RUBICON_GL", nullptr);
        EXPECT_EQ(GlContext::create(GlBackend::automatic, 32, 32)->backend(), "osmesa");
    }
    ScopedEnvironment wrong("RUBICON_GL", "vulkan");
    try {
        GlContext::create(GlBackend::automatic, 32, 32);
        ADD_FAILURE() << "RUBICON_GL=vulkan was accepted";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("'osmesa' or 'egl'"), std::string::npos) << e.what();
    }
}

// Contexts of both backends in one process, drawn with in turn: each draws into its own picture.
TEST(GlContext, BothBackendsDrawInTurnInOneProcess) {
    Scene scene;
    const auto osmesa = GlContext::create(GlBackend::osmesa, 160, 120);
    const auto egl = GlContext::create(GlBackend::egl, 160, 120);
    Renderer fromOsmesa(*osmesa, scene.header), fromEgl(*egl, scene.header);
    RenderOptions withRobots, withoutRobots;
    withoutRobots.robots = false;
    Image a, b, c, d;
    fromOsmesa.render(scene.state, sceneCamera(), withRobots, a);
    fromEgl.render(scene.state, sceneCamera(), withoutRobots, b);
    fromOsmesa.render(scene.state, sceneCamera(), withoutRobots, c);
    fromEgl.render(scene.state, sceneCamera(), withRobots, d);
    // Both are Mesa's llvmpipe: the same picture to the byte.
    EXPECT_EQ(a.rgb, d.rgb);
    EXPECT_EQ(b.rgb, c.rgb);
    EXPECT_NE(a.rgb, b.rgb);
}

// ---- The golden picture -----------------------------------------------------------------------

// Regenerate with RUBICON_UPDATE_GOLDEN=1 (docs/rendering.md) after a deliberate change of look.
TEST(Renderer, MatchesTheGoldenPicture) {
    const fs::path golden = test::sourceRoot() / "tests/data/render/scene-160x120.png";
    Scene scene;
    RenderOptions options;
    options.gridSpacing = 2.0;
    for (GlBackend backend : {GlBackend::osmesa, GlBackend::egl}) {
        const auto context = GlContext::create(backend, 160, 120);
        Renderer renderer(*context, scene.header);
        Image image;
        renderer.render(scene.state, sceneCamera(), options, image);
        const char* update = std::getenv("RUBICON_UPDATE_GOLDEN");
        if (update && std::string(update) == "1" && backend == GlBackend::osmesa) {
            fs::create_directories(golden.parent_path());
            std::ofstream(golden, std::ios::binary) << encodePng(image);
            continue;
        }
        std::ifstream in(golden, std::ios::binary);
        ASSERT_TRUE(in) << "no golden picture " << golden << ": run the test with RUBICON_UPDATE_GOLDEN=1 to make it";
        const Image expected = decodePng(std::string(std::istreambuf_iterator<char>(in), {}));
        ASSERT_EQ(expected.width, image.width);
        ASSERT_EQ(expected.height, image.height);
        // Another Mesa or LLVM may round differently: allow a little everywhere and more on a few
        // pixels (edges), but not a different picture.
        double total = 0.0;
        std::size_t far = 0;
        for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
            int worst = 0;
            for (std::size_t c = 0; c < 3; ++c) {
                const int d = std::abs(image.rgb[i + c] - expected.rgb[i + c]);
                total += d;
                worst = std::max(worst, d);
            }
            if (worst > 32) ++far;
        }
        const double meanDifference = total / static_cast<double>(image.rgb.size());
        const double farShare = static_cast<double>(far) / static_cast<double>(image.rgb.size() / 3);
        EXPECT_LT(meanDifference, 2.0) << context->backend();
        EXPECT_LT(farShare, 0.01) << context->backend();
    }
}

// ---- Overlay ----------------------------------------------------------------------------------

TEST(Renderer, OverlayWritesWhiteTextOnADarkBoxAtTheTopLeft) {
    const auto context = GlContext::create(GlBackend::osmesa, 640, 360);
    Scene scene;
    Renderer renderer(*context, scene.header);
    RenderOptions plain, withText;
    withText.overlay = {"renderer test   process time 1:02:03", "T-01  (crane-1, crew-a) \xc2\xb0 \xe2\x80\x94"};
    Image without, with;
    renderer.render(scene.state, sceneCamera(), plain, without);
    renderer.render(scene.state, sceneCamera(), withText, with);
    // The box is 9 pixels in at this size; text starts inside it.
    int changed = 0, white = 0, darker = 0;
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 300; ++x) {
            const std::uint8_t* a = without.pixel(x, y);
            const std::uint8_t* b = with.pixel(x, y);
            if (!std::equal(a, a + 3, b)) ++changed;
            if (b[0] > 230 && b[1] > 230 && b[2] > 230) ++white;
            if (b[0] + b[1] + b[2] < a[0] + a[1] + a[2]) ++darker;
        }
    EXPECT_GT(changed, 300 * 40 / 2);
    EXPECT_GT(white, 200);
    EXPECT_GT(darker, 300 * 40 / 2);
    // Away from the box, nothing changed.
    for (int y = 200; y < 360; ++y)
        for (int x = 0; x < 640; ++x) ASSERT_TRUE(std::equal(without.pixel(x, y), without.pixel(x, y) + 3, with.pixel(x, y))) << x << ", " << y;
}

TEST(Renderer, OverlayLongerThanThePictureIsCutOff) {
    const auto context = GlContext::create(GlBackend::osmesa, 32, 32);
    Scene scene;
    Renderer renderer(*context, scene.header);
    RenderOptions options;
    options.overlay.assign(20, std::string(200, 'W'));
    Image image;
    EXPECT_NO_THROW(renderer.render(scene.state, sceneCamera(), options, image));
}

// ---- Highlight, inset and lattices -------------------------------------------------------------

TEST(Renderer, AHighlightedBodyIsDrawnInTheHighlightColour) {
    const auto context = GlContext::create(GlBackend::osmesa, 320, 240);
    Scene scene;
    Renderer renderer(*context, scene.header);
    const Camera camera = sceneCamera();
    RenderOptions options;
    Image plain, highlighted;
    renderer.render(scene.state, camera, options, plain);
    options.highlighted = {Scene::redBox};
    renderer.render(scene.state, camera, options, highlighted);
    const Rgb before = pixelAt(plain, camera, Scene::redCentre);
    const Rgb after = pixelAt(highlighted, camera, Scene::redCentre);
    EXPECT_LT(before.g, 60);
    // Orange, lit: strong red, green about half of it, little blue.
    EXPECT_GT(after.r, 150);
    EXPECT_NEAR(static_cast<double>(after.g) / after.r, highlightColour.g / highlightColour.r, 0.12) << after.r << " " << after.g << " " << after.b;
    EXPECT_LT(after.b, after.r / 5);
    // The other bodies keep their colours.
    const Rgb blue = pixelAt(highlighted, camera, Scene::robotCentre);
    EXPECT_GT(blue.b, 120);
    EXPECT_LT(blue.r, 60);
}

TEST(Renderer, TheInsetShowsItsOwnViewInsideALightFrameAndNothingElseChanges) {
    const auto context = GlContext::create(GlBackend::osmesa, 320, 240);
    Scene scene;
    Renderer renderer(*context, scene.header);
    RenderOptions plain, withInset;
    RenderOptions::Inset inset;
    inset.x = 200;
    inset.y = 150;
    inset.width = 100;
    inset.height = 76;
    inset.camera = followCamera(Scene::hullCentre, 6.0);
    withInset.inset = inset;
    Image without, with;
    renderer.render(scene.state, sceneCamera(), plain, without);
    renderer.render(scene.state, sceneCamera(), withInset, with);
    // The frame, and the green gem filling the middle of the close-up.
    const std::uint8_t* frame = with.pixel(inset.x, inset.y + 10);
    EXPECT_GT(frame[0] + frame[1] + frame[2], 3 * 235);
    const std::uint8_t* middle = with.pixel(inset.x + inset.width / 2, inset.y + inset.height / 2);
    EXPECT_GT(middle[1], 100);
    EXPECT_LT(middle[0], 60);
    const std::uint8_t* before = without.pixel(inset.x + inset.width / 2, inset.y + inset.height / 2);
    EXPECT_FALSE(before[1] > 100 && before[0] < 60) << "the main view has the gem there too: move the test's inset";
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) {
            const bool inside = x >= inset.x && x < inset.x + inset.width && y >= inset.y && y < inset.y + inset.height;
            if (inside) continue;
            ASSERT_TRUE(std::equal(without.pixel(x, y), without.pixel(x, y) + 3, with.pixel(x, y))) << x << ", " << y;
        }
}

// A slender box 12 m long and 1 m square, 6 m up against the sky, seen from the side.
struct Slender {
    scenes::ReplayHeader header;
    scenes::ReplayState state;
    explicit Slender(Kind kind) : header(makeHeader(kind)), state(header) {
        scenes::ReplayFrame frame;
        frame.poses.push_back({0, {0, 0, 6}, Eigen::Quaterniond::Identity()});
        frame.events.push_back({scenes::ReplayEventKind::component_appeared, 0, 0});
        state.apply(frame);
    }
    static scenes::ReplayHeader makeHeader(Kind kind) {
        scenes::ReplayHeader h;
        scenes::ReplayBody b = body("jib", kind, engine::BoxShape{{6, 0.5, 0.5}}, {0.95f, 0.76f, 0.0f}, kind == Kind::component ? "other" : "");
        b.owner = "crane";
        h.bodies.push_back(b);
        return h;
    }
};

// Of the pixels where the middle of the slender box projects, how many are the sky.
double skyShareAcross(const Slender& slender) {
    const auto context = GlContext::create(GlBackend::osmesa, 320, 240);
    Renderer renderer(*context, slender.header);
    Camera camera;
    camera.eye = {0, -14, 6};
    camera.target = {0, 0, 6};
    RenderOptions options;
    Image image;
    renderer.render(slender.state, camera, options, image);
    const auto from = project(camera, 320, 240, {-4, -0.5, 5.6});
    const auto to = project(camera, 320, 240, {4, -0.5, 6.4});
    EXPECT_TRUE(from && to);
    if (!from || !to) return 0.0;
    int sky = 0, all = 0;
    for (int y = static_cast<int>(to->y()); y <= static_cast<int>(from->y()); ++y)
        for (int x = static_cast<int>(from->x()); x <= static_cast<int>(to->x()); ++x) {
            ++all;
            if (near(Rgb{image.pixel(x, y)[0], image.pixel(x, y)[1], image.pixel(x, y)[2]}, options.sky, 6)) ++sky;
        }
    return static_cast<double>(sky) / all;
}

TEST(Renderer, ARobotsSlenderBoxIsALatticeTheSkyShowsThrough) {
    const double lattice = skyShareAcross(Slender(Kind::robot_part));
    EXPECT_GT(lattice, 0.25);  // the bays between the bars
    EXPECT_LT(lattice, 0.85);  // the chords, struts and diagonals
    // The same box as a component (a beam) stays solid.
    EXPECT_LT(skyShareAcross(Slender(Kind::component)), 0.02);
}

// ---- Colours and cameras ----------------------------------------------------------------------

TEST(Renderer, ComponentsOfTheDefaultColourTakeTheirKindsColour) {
    const auto context = GlContext::create(GlBackend::osmesa, 160, 120);
    scenes::ReplayHeader header;
    header.bodies.push_back(body("slab", Kind::component, engine::BoxShape{{3, 3, 3}}, {}, "pallet"));
    scenes::ReplayState state(header);
    scenes::ReplayFrame frame;
    frame.events.push_back({scenes::ReplayEventKind::component_appeared, 0, 0});
    state.apply(frame);
    Renderer renderer(*context, header);
    Camera camera;
    camera.eye = {0, 0, 12};
    camera.target = {0, 0, 0};
    camera.up = {0, 1, 0};
    RenderOptions options;
    options.grid = false;
    Image image;
    renderer.render(state, camera, options, image);
    // The top face, seen from above: the pallet's brown, lit.
    const Rgb top = pixelAt(image, camera, {0, 0, 3});
    const engine::Colour brown = kindColour("pallet");
    EXPECT_GT(top.r, top.g);
    EXPECT_GT(top.g, top.b);
    EXPECT_NEAR(static_cast<double>(top.g) / top.r, brown.g / brown.r, 0.05);
}

TEST(KindColour, GivesEachComponentKindItsOwnColourAndOthersGrey) {
    const auto same = [](const engine::Colour& a, const engine::Colour& b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
    const std::vector<std::string> kinds{"wall_panel", "floor_slab", "balcony_slab", "pallet", "other"};
    for (std::size_t i = 0; i < kinds.size(); ++i)
        for (std::size_t j = i + 1; j < kinds.size(); ++j)
            EXPECT_FALSE(same(kindColour(kinds[i]), kindColour(kinds[j]))) << kinds[i] << " " << kinds[j];
    const engine::Colour grey = kindColour("something else");
    EXPECT_TRUE(grey.r == grey.g && grey.g == grey.b);
    EXPECT_TRUE(same(grey, kindColour("")));
}

TEST(Camera, ProjectsTheTargetToTheCentreAndRefusesWhatIsBehind) {
    Camera camera;
    camera.eye = {10, -10, 5};
    camera.target = {1, 2, 3};
    const auto centre = project(camera, 640, 480, camera.target);
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x(), 320.0, 1e-9);
    EXPECT_NEAR(centre->y(), 240.0, 1e-9);
    EXPECT_FALSE(project(camera, 640, 480, camera.eye - (camera.target - camera.eye)));
    // Up in the site is up in the picture (smaller y).
    const auto above = project(camera, 640, 480, camera.target + Eigen::Vector3d(0, 0, 1));
    ASSERT_TRUE(above);
    EXPECT_LT(above->y(), 240.0);
}

TEST(Camera, OverviewSeesEveryCornerOfTheBoundsFromTheSouthWest) {
    Scene scene;
    const Eigen::AlignedBox3d bounds = sceneBounds(scene.header, scene.state);
    EXPECT_NEAR(bounds.min().z(), -1.0, 1e-9);
    EXPECT_NEAR(bounds.max().x(), 20.0, 1e-9);
    for (const double aspect : {16.0 / 9.0, 1.0, 0.5}) {
        const Camera camera = overviewCamera(bounds, aspect);
        EXPECT_LT(camera.eye.x(), bounds.min().x());
        EXPECT_LT(camera.eye.y(), bounds.min().y());
        EXPECT_GT(camera.eye.z(), bounds.max().z());
        const int width = static_cast<int>(480 * aspect), height = 480;
        double nearestEdge = 1e9;
        for (int i = 0; i < 8; ++i) {
            const auto p = project(camera, width, height, bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
            ASSERT_TRUE(p) << "corner " << i << " at aspect " << aspect;
            nearestEdge = std::min({nearestEdge, p->x(), p->y(), width - p->x(), height - p->y()});
        }
        // In view and not lost in the middle: some corner comes near an edge.
        EXPECT_LT(nearestEdge, 0.1 * height);
    }
}

TEST(Camera, SceneBoundsLeaveOutWhatIsNotVisibleYet) {
    Scene scene;
    scenes::ReplayState fresh(scene.header);
    scenes::ReplayFrame frame;
    frame.poses.push_back({Scene::hull, {100, 0, 0}, Eigen::Quaterniond::Identity()});
    fresh.apply(frame);  // the hull moved far off, but has not appeared
    EXPECT_LT(sceneBounds(scene.header, fresh).max().x(), 25.0);
}

TEST(Camera, OperatorLooksAlongTheCabsXAndALittleDown) {
    const Camera camera = operatorCamera(at(5, 5, 40, 90));
    EXPECT_TRUE(camera.eye.isApprox(Eigen::Vector3d(5, 5, 40)));
    const Eigen::Vector3d look = (camera.target - camera.eye).normalized();
    EXPECT_NEAR(look.x(), 0.0, 1e-9);
    EXPECT_GT(look.y(), 0.8);
    EXPECT_LT(look.z(), -0.1);
}

TEST(Camera, FollowKeepsTheLoadInTheMiddle) {
    const Eigen::Vector3d load(12, -3, 20);
    const Camera camera = followCamera(load, 25.0);
    EXPECT_NEAR((camera.eye - load).norm(), 25.0, 1e-9);
    EXPECT_GT(camera.eye.z(), load.z());
    const auto p = project(camera, 1280, 720, load);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->x(), 640.0, 1e-6);
    EXPECT_NEAR(p->y(), 360.0, 1e-6);
}

}  // namespace
}  // namespace rubicon::render
