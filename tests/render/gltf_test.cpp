// glTF export: the file loads back (assimp), the scene is turned Y-up, every body is a node, and
// the animation puts the panel where the replay does, hidden until it is delivered; each node's
// extras say what it is, its task, floor and times, and rubicon is the generator.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "rubicon/render/gltf_export.hpp"
#include "rubicon/render/sequence.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "run_fixture.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;

namespace {

const aiNodeAnim* channelOf(const aiAnimation& a, const std::string& node) {
    for (unsigned i = 0; i < a.mNumChannels; ++i)
        if (node == a.mChannels[i]->mNodeName.C_Str()) return a.mChannels[i];
    return nullptr;
}

// The channel's position and scale at a time (seconds of animation), linearly between keys.
Eigen::Vector3d positionAt(const aiNodeAnim& c, double t) {
    auto v = [](const aiVector3D& a) { return Eigen::Vector3d(a.x, a.y, a.z); };
    if (t <= c.mPositionKeys[0].mTime) return v(c.mPositionKeys[0].mValue);
    for (unsigned k = 1; k < c.mNumPositionKeys; ++k)
        if (t <= c.mPositionKeys[k].mTime) {
            const auto& a = c.mPositionKeys[k - 1];
            const auto& b = c.mPositionKeys[k];
            const double f = (t - a.mTime) / (b.mTime - a.mTime);
            return v(a.mValue) + f * (v(b.mValue) - v(a.mValue));
        }
    return v(c.mPositionKeys[c.mNumPositionKeys - 1].mValue);
}
// The JSON chunk of a .glb, read as the glTF specification lays it out (little-endian words).
nlohmann::json glbJson(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto word = [&](std::size_t at) {
        std::uint32_t w = 0;
        for (std::size_t i = 0; i < 4; ++i) w |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes.at(at + i))) << (8 * i);
        return w;
    };
    EXPECT_EQ(word(0), 0x46546C67u);  // "glTF"
    EXPECT_EQ(word(8), bytes.size());
    EXPECT_EQ(word(16), 0x4E4F534Au);  // "JSON"
    EXPECT_EQ(word(12) % 4, 0u);
    const std::size_t binary = 20 + word(12);
    EXPECT_EQ(word(binary) + binary + 8, bytes.size());  // the binary chunk follows, to the end
    EXPECT_EQ(word(binary + 4), 0x004E4942u);            // "BIN"
    return nlohmann::json::parse(bytes.substr(20, word(12)));
}

const nlohmann::json& nodeNamed(const nlohmann::json& gltf, const std::string& name) {
    for (const auto& node : gltf.at("nodes"))
        if (node.value("name", "") == name) return node;
    throw std::runtime_error("no node " + name);
}

double scaleAt(const aiNodeAnim& c, double t) {
    double s = c.mScalingKeys[0].mValue.x;
    for (unsigned k = 0; k < c.mNumScalingKeys && c.mScalingKeys[k].mTime <= t; ++k) s = c.mScalingKeys[k].mValue.x;
    return s;
}

}  // namespace

TEST(Gltf, TheRunExportsAndLoadsBackWithItsAnimation) {
    const auto file = test::temporaryFolder() / "panel.glb";
    render::GltfOptions options;
    options.speed = 60.0;
    const auto summary = render::exportGltf(test::paperPanelRun(), file, options);
    const auto report = scenes::readRunReport(test::paperPanelRun() / "report.json");
    EXPECT_NEAR(summary.duration, report.makespan / 60.0, 1e-3 / 60.0);  // report.json keeps milliseconds
    EXPECT_GT(summary.channels, 5u);

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(file.string(), 0);
    ASSERT_TRUE(scene) << importer.GetErrorString();
    // Y up: the root turns rubicon's Z onto glTF's Y.
    const aiVector3D up = scene->mRootNode->mTransformation * aiVector3D(0, 0, 1) - scene->mRootNode->mTransformation * aiVector3D(0, 0, 0);
    EXPECT_NEAR(up.y, 1.0, 1e-6);
    EXPECT_NEAR(up.z, 0.0, 1e-6);
    ASSERT_EQ(scene->mNumAnimations, 1u);
    const aiAnimation& animation = *scene->mAnimations[0];
    const double ticks = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 1.0;
    EXPECT_NEAR(animation.mDuration / ticks, summary.duration, 1e-3);
    // Every body is a node: the crane's parts, the components, the site.
    EXPECT_TRUE(scene->mRootNode->FindNode("crane jib"));
    EXPECT_TRUE(scene->mRootNode->FindNode("W-panel"));
    EXPECT_TRUE(scene->mRootNode->FindNode("truck"));

    const aiNodeAnim* panel = channelOf(animation, "W-panel");
    const auto at = [&](double animationSeconds) { return animationSeconds * ticks; };  // assimp keys glTF in ms
    ASSERT_TRUE(panel);
    const auto& task = report.tasks[1];
    // Hidden until delivered; at its placement at the end (in rubicon's frame, under the root).
    EXPECT_EQ(scaleAt(*panel, at(task.start / 60.0 - 1.0)), 0.0);
    EXPECT_EQ(scaleAt(*panel, at(summary.duration)), 1.0);
    EXPECT_LT((positionAt(*panel, at(summary.duration)) - Eigen::Vector3d(18, 8, 1.55)).norm(), 1e-3);
    // At the replay's frame halfway through the transport, where the replay has it, within the
    // keyframe tolerance (between frames the replay holds a pose and glTF interpolates).
    const double halfway = 0.5 * (task.phases[1].start + task.phases[1].end);
    render::ReplayPlayer player(scenes::RunFolder::open(test::paperPanelRun()));
    player.advanceTo(halfway);
    std::uint32_t body = 0;
    for (std::uint32_t b = 0; b < player.header().bodies.size(); ++b)
        if (player.header().bodies[b].name == "W-panel") body = b;
    EXPECT_LT((positionAt(*panel, at(player.time() / 60.0)) - player.state().pose(body).translation()).norm(), 0.05);
}

TEST(Gltf, WithoutRobotsOnlyTheSiteAndComponentsAreExported) {
    const auto file = test::temporaryFolder() / "fast.glb";
    render::GltfOptions options;
    options.robots = false;
    render::exportGltf(test::paperPanelRun(), file, options);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(file.string(), 0);
    ASSERT_TRUE(scene) << importer.GetErrorString();
    EXPECT_FALSE(scene->mRootNode->FindNode("crane jib"));
    EXPECT_TRUE(scene->mRootNode->FindNode("W-panel"));
}

TEST(Gltf, TheSameRunGivesTheSameBytes) {
    const auto a = test::temporaryFolder() / "a.glb";
    const auto b = test::temporaryFolder() / "b.glb";
    render::exportGltf(test::paperPanelRun(), a);
    render::exportGltf(test::paperPanelRun(), b);
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(fa)), std::istreambuf_iterator<char>());
    const std::string sb((std::istreambuf_iterator<char>(fb)), std::istreambuf_iterator<char>());
    EXPECT_FALSE(sa.empty());
    EXPECT_TRUE(sa == sb);
}

TEST(Gltf, AMissingRunIsAnInputError) {
    EXPECT_THROW(render::exportGltf(test::temporaryFolder() / "nothing", test::temporaryFolder() / "x.glb"), InputError);
}

TEST(Gltf, EachNodeSaysWhatItIsItsTaskFloorAndTimesAndRubiconMadeTheFile) {
    const auto file = test::temporaryFolder() / "extras.glb";
    render::exportGltf(test::paperPanelRun(), file);
    const auto report = scenes::readRunReport(test::paperPanelRun() / "report.json");
    const nlohmann::json gltf = glbJson(file);
    const std::string generator = gltf.at("asset").at("generator");
    EXPECT_TRUE(std::regex_match(generator, std::regex("rubicon [0-9]+\\.[0-9]+\\.[0-9]+"))) << generator;

    const auto& task = report.tasks[1];
    ASSERT_EQ(task.component, "W-panel");
    const nlohmann::json& panel = nodeNamed(gltf, "W-panel").at("extras");
    EXPECT_EQ(panel.at("body"), "component");
    EXPECT_EQ(panel.at("kind"), "wall_panel");
    EXPECT_EQ(panel.at("component"), "W-panel");
    EXPECT_EQ(panel.at("task"), task.id);
    EXPECT_EQ(panel.at("robot"), "crane");
    EXPECT_EQ(panel.at("floor"), 0);
    EXPECT_EQ(panel.at("start_s").get<double>(), task.start);
    EXPECT_EQ(panel.at("end_s").get<double>(), task.end);
    EXPECT_EQ(panel.at("feasible"), true);

    // A robot's part: the robot, and the span of its tasks.
    const nlohmann::json& jib = nodeNamed(gltf, "crane jib").at("extras");
    EXPECT_EQ(jib.at("body"), "robot_part");
    EXPECT_EQ(jib.at("robot"), "crane");
    EXPECT_TRUE(jib.at("task").is_null());
    EXPECT_EQ(jib.at("tasks"), nlohmann::json::array({report.tasks[0].id, report.tasks[1].id}));
    EXPECT_EQ(jib.at("start_s").get<double>(), report.tasks[0].start);
    EXPECT_EQ(jib.at("end_s").get<double>(), report.tasks[1].end);
    EXPECT_TRUE(jib.at("floor").is_null());
    EXPECT_EQ(nodeNamed(gltf, "crane rope").at("extras").at("body"), "rope");

    // The site: no task, no floor, no times.
    const nlohmann::json& truck = nodeNamed(gltf, "truck").at("extras");
    EXPECT_EQ(truck.at("body"), "site");
    for (const char* key : {"kind", "component", "robot", "task", "floor", "start_s", "end_s"}) EXPECT_TRUE(truck.at(key).is_null()) << key;

    // The root: the plan, the run and the speed that turns process time into the animation's.
    const nlohmann::json& root = nodeNamed(gltf, "rubicon").at("extras");
    EXPECT_EQ(root.at("plan"), report.plan);
    EXPECT_EQ(root.at("speed"), 3600.0);
    EXPECT_EQ(root.at("run_id").get<std::string>().size(), 32u);
}

// Floors come from the one rule (scenes::componentFloors): slabs make the levels, so a panel set
// on top of another with no slab between is on the same floor.
TEST(Gltf, FloorsAreTheRunsOneRule) {
    const auto root = test::sourceRoot();
    const auto folder = test::temporaryFolder();
    const auto planFile = folder / "stacked.plan.yaml";
    std::string plan = R"yaml(plan: stacked
site:
  ground: {size: [100, 100], centre: [0, 5]}
components:
  lower:
    kind: wall_panel
    box: [5, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(-15, 10, 1.35) * rotate_z(146.31)"
    placement: "translate(18, 8, 1.35)"
    hold: "translate(0, 0, 1.35)"
  upper:
    kind: wall_panel
    box: [5, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(-15, 10, 1.35) * rotate_z(146.31)"
    placement: "translate(18, 8, 4.25)"
    hold: "translate(0, 0, 1.35)"
agents:
  crane:
    robot: ROOT/robots/tower-crane.robot.yaml
    behaviour: ROOT/behaviours/tower-crane.paper.motion
    initial: {theta: 120, x: 14, z: 12}
tasks:
  - {id: T-upper, component: upper, robot: crane, after: [T-lower]}
  - {id: T-lower, component: lower, robot: crane}
)yaml";
    for (std::size_t at = plan.find("ROOT"); at != std::string::npos; at = plan.find("ROOT")) plan.replace(at, 4, root.string());
    std::ofstream(planFile) << plan;
    const auto run = test::writeRunFolder(scenes::loadTaskPlan(planFile), folder / "run", true);
    const auto report = scenes::readRunReport(run / "report.json");
    ASSERT_EQ(report.rejected, 0u);
    const auto file = folder / "stacked.glb";
    render::exportGltf(run, file);
    const nlohmann::json gltf = glbJson(file);
    EXPECT_EQ(nodeNamed(gltf, "lower").at("extras").at("floor"), 0);
    EXPECT_EQ(nodeNamed(gltf, "upper").at("extras").at("floor"), 0);
    EXPECT_EQ(nodeNamed(gltf, "upper").at("extras").at("task"), "T-upper");
}
