#pragma once
// The floor each component of a run is on, by the one rule that the glTF export, the video's
// overlay and the viewer all show (docs/rendering.md, "Floors").

#include <optional>
#include <vector>

#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/run_folder.hpp"

namespace rubicon::scenes {

// Floors from where the components stand at the end (`end`: every frame applied). Slabs (flat
// components, whatever their kind) that do not lie on the ground make the levels; a slab is on
// the floor it carries, anything else on the floor its base stands on. By body: 0 the ground
// floor; nullopt for bodies that are not components and components not standing at the end.
std::vector<std::optional<int>> componentFloors(const ReplayHeader& header, const ReplayState& end);

// The same for a run folder, from its replay read to the end. Throws InputError as the replay
// reader does.
std::vector<std::optional<int>> componentFloors(const RunFolder& run);

}  // namespace rubicon::scenes
