// glTF export: the file loads back (assimp), the scene is turned Y-up, every body is a node, and
// the animation puts the panel where the replay does, hidden until it is delivered.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>

#include "rubicon/render/gltf_export.hpp"
#include "rubicon/render/sequence.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "run_fixture.hpp"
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
