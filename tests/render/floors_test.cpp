// The one rule for a component's floor (scenes::componentFloors, docs/rendering.md "Floors"), on a
// hand-built stack of slabs and walls and on the demonstration building.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <optional>
#include <utility>

#include "rubicon/scenes/floors.hpp"
#include "rubicon/scenes/run_folder.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "run_fixture.hpp"

using namespace rubicon;

TEST(Floors, ASlabIsTheFloorItCarriesAndWallsTheFloorTheyStandOn) {
    using Kind = scenes::ReplayBody::Kind;
    scenes::ReplayHeader header;
    std::vector<double> centres;
    const auto add = [&](const Eigen::Vector3d& half, double centre, Kind kind = Kind::component) {
        scenes::ReplayBody b;
        b.kind = kind;
        b.componentKind = "anything";  // the rule goes by shape, not by what a plan calls it
        b.pieces.push_back({engine::BoxShape{half}, engine::Pose::Identity()});
        header.bodies.push_back(b);
        centres.push_back(centre);
    };
    add({3, 3, 0.1}, 0.1);                  // 0: a ground slab, on the ground
    add({0.1, 3, 1.5}, 1.7);                // 1: a wall on it
    add({3, 3, 0.1}, 3.3);                  // 2: the slab on the walls, top 3.4
    add({0.1, 3, 1.5}, 4.9);                // 3: a wall on that slab
    add({0.6, 0.5, 0.075}, 3.475);          // 4: a pallet on that slab (flat, but within its level)
    add({0.3, 0.3, 0.3}, 3.85);             // 5: a box on the pallet
    add({3, 3, 0.125}, 6.525);              // 6: the roof slab, a little thicker, top 6.65
    add({0.5, 0.5, 0.5}, 7.15);             // 7: a box on the roof
    add({0.1, 3, 1.5}, 20.0);               // 8: a wall still hanging: not standing at the end
    add({1, 1, 1}, 0.0, Kind::robot_part);  // 9: not a component
    scenes::ReplayState state(header);
    scenes::ReplayFrame frame;
    for (std::uint32_t b = 0; b < header.bodies.size(); ++b) {
        frame.poses.push_back({b, {0, 0, centres[b]}, Eigen::Quaterniond::Identity()});
        if (b < 8) frame.events.push_back({scenes::ReplayEventKind::component_appeared, 0, b});
    }
    state.apply(frame);
    const std::vector<std::optional<int>> expected{0, 0, 1, 1, 1, 1, 2, 2, std::nullopt, std::nullopt};
    EXPECT_EQ(scenes::componentFloors(header, state), expected);
}

TEST(Floors, ADemoBuildingOfFiveStoriesHasItsGroundFloorAndFiveSlabLayers) {
    const scenes::RunFolder run = scenes::RunFolder::open(test::demoBuildingRun());
    ASSERT_EQ(scenes::readRunReport(run.report()).rejected, 0u);
    scenes::ReplayHeader header;
    {
        std::ifstream in(run.replay(), std::ios::binary);
        header = scenes::ReplayReader(in).header();
    }
    const std::vector<std::optional<int>> floors = scenes::componentFloors(run);
    ASSERT_EQ(floors.size(), header.bodies.size());
    // Counted from the plan's description: 375 walls over 5 stories, 48 floor and roof slabs a
    // layer, no slab on the ground.
    std::map<std::pair<std::string, int>, int> count;
    for (std::size_t b = 0; b < floors.size(); ++b) {
        if (header.bodies[b].kind != scenes::ReplayBody::Kind::component) {
            EXPECT_FALSE(floors[b]) << header.bodies[b].name;
            continue;
        }
        ASSERT_TRUE(floors[b]) << header.bodies[b].name;
        ++count[{header.bodies[b].componentKind, *floors[b]}];
    }
    for (int storey = 0; storey < 5; ++storey) EXPECT_EQ((count[{"wall_panel", storey}]), 75) << "walls on floor " << storey;
    for (int layer = 1; layer <= 5; ++layer) EXPECT_EQ((count[{"floor_slab", layer}]), 48) << "slabs of floor " << layer;
    // Balconies and pallets go on the slab layers (floor 1 up), never under the first.
    EXPECT_EQ((count[{"balcony_slab", 0}]), 0);
    EXPECT_EQ((count[{"pallet", 0}]), 0);
}
