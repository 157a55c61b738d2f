// One rule for the floor of each component (docs/rendering.md, "Floors").
#include "rubicon/scenes/floors.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <memory>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::scenes {
namespace {

// Heights within this of each other are one level: a pallet on a slab, a slab a little thicker
// than the next, a wall set on mortar are all on the slab's floor.
constexpr double kSameLevel = 0.3;  // metres
// A component is a slab where both its sides across are at least this many times its thickness.
constexpr double kSlabFlatness = 4.0;

// Where a body's pieces are in the site frame: their bounding boxes' corners (a cylinder's box,
// a hull's points) placed.
Eigen::AlignedBox3d worldBox(const ReplayBody& body, const engine::Pose& pose) {
    Eigen::AlignedBox3d box;
    for (const engine::ShapePiece& piece : body.pieces) {
        Eigen::Vector3d half = Eigen::Vector3d::Zero();
        std::vector<Eigen::Vector3d> points;
        if (const auto* b = std::get_if<engine::BoxShape>(&piece.shape)) half = b->halfExtents;
        else if (const auto* c = std::get_if<engine::CylinderShape>(&piece.shape)) half = Eigen::Vector3d(c->radius, c->radius, c->halfLength);
        else points = std::get<engine::ConvexHullShape>(piece.shape).points;
        if (points.empty())
            for (int i = 0; i < 8; ++i)
                points.emplace_back((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : -half.z());
        for (const Eigen::Vector3d& p : points) box.extend(pose * (piece.offset * p));
    }
    return box;
}

bool isSlab(const Eigen::AlignedBox3d& box) {
    const Eigen::Vector3d size = box.sizes();
    return size.x() >= kSlabFlatness * size.z() && size.y() >= kSlabFlatness * size.z();
}

}  // namespace

std::vector<std::optional<int>> componentFloors(const ReplayHeader& header, const ReplayState& end) {
    const std::size_t n = header.bodies.size();
    std::vector<Eigen::AlignedBox3d> boxes(n);
    double ground = std::numeric_limits<double>::infinity();
    for (std::uint32_t b = 0; b < n; ++b) {
        if (header.bodies[b].kind != ReplayBody::Kind::component || !end.visible(b)) continue;
        boxes[b] = worldBox(header.bodies[b], end.pose(b));
        if (!boxes[b].isEmpty()) ground = std::min(ground, boxes[b].min().z());
    }
    // The levels above the ground floor: the tops of the slabs that do not lie on the ground (a
    // slab on the ground carries the ground floor), one of each cluster within kSameLevel.
    std::vector<double> tops;
    for (const Eigen::AlignedBox3d& box : boxes)
        if (!box.isEmpty() && isSlab(box) && box.min().z() > ground + kSameLevel) tops.push_back(box.max().z());
    std::sort(tops.begin(), tops.end());
    std::vector<double> levels;
    for (const double top : tops)
        if (levels.empty() || top > levels.back() + kSameLevel) levels.push_back(top);

    std::vector<std::optional<int>> floors(n);
    for (std::uint32_t b = 0; b < n; ++b) {
        if (boxes[b].isEmpty()) continue;
        // A slab is the floor it carries (its top); anything else stands on its base.
        const double height = isSlab(boxes[b]) ? boxes[b].max().z() : boxes[b].min().z();
        floors[b] = static_cast<int>(std::upper_bound(levels.begin(), levels.end(), height + kSameLevel) - levels.begin());
    }
    return floors;
}

std::vector<std::optional<int>> componentFloors(const RunFolder& run) {
    const std::filesystem::path path = run.replay();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(SourceLocation{std::make_shared<SourceText>(SourceText{path.string(), ""}), 0, 0, 1}, "cannot read this replay");
    ReplayReader reader(in, path.string());
    reader.expectRun(run.runId());
    ReplayState end(reader.header());
    while (const std::optional<ReplayFrame> frame = reader.next()) end.apply(*frame);
    return componentFloors(reader.header(), end);
}

}  // namespace rubicon::scenes
