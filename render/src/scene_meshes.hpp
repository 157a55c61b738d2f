#pragma once
// The triangles and outline edges of the shapes bodies are made of, in the shape's own frame
// (metres), ready to upload: boxes, cylinders and convex hulls.

#include <Eigen/Geometry>
#include <vector>

#include "rubicon/engine/shapes.hpp"

namespace rubicon::render {

struct MeshVertex {
    float position[3];
    float normal[3];
};

struct MeshGeometry {
    std::vector<MeshVertex> triangles;  // three per triangle, counter-clockwise seen from outside
    std::vector<MeshVertex> edges;      // two per line: where faces meet at an angle (normals zero)
    bool twoSided = false;              // open surfaces (a lattice's strips): seen from behind too
};

// Flat faces, 12 triangles and 12 edges.
MeshGeometry boxMesh(const Eigen::Vector3d& halfExtents);
// A robot's box this slender (its longest side at least kLatticeSlenderness times its middle
// one, and that at least kLatticeMinimumWidth) is a truss: a mast, a jib, a boom.
inline constexpr double kLatticeSlenderness = 5.0;
inline constexpr double kLatticeMinimumWidth = 0.8;  // metres
bool isLatticeMember(const Eigen::Vector3d& halfExtents);
// The box as an open truss of flat bars in its long faces, drawn from both sides: a chord along
// each long edge, and on each long face a strut at every bay's end and a diagonal across it, the
// bays about as long as the box is wide. No outline edges (the bars are thin; outlines would
// make them black). Flat bars rather than solid ones: a sixth of the triangles, the same look.
MeshGeometry latticeMesh(const Eigen::Vector3d& halfExtents);
// Sides shaded smooth over `segments` facets, flat caps; the caps' rims as edges.
MeshGeometry cylinderMesh(double radius, double halfLength, int segments);
// The hull's faces (polygons of coplanar points) flat-shaded, and its edges. A hull of points in
// one plane is drawn from both sides; one of fewer than three points not in a line is empty.
MeshGeometry hullMesh(const std::vector<Eigen::Vector3d>& points);
MeshGeometry shapeMesh(const engine::ConvexShape& shape);

// The shape's bounding box in its own frame.
Eigen::AlignedBox3d shapeBox(const engine::ConvexShape& shape);

// Equal for equal shapes (the same numbers): each distinct shape is uploaded once.
std::vector<double> shapeKey(const engine::ConvexShape& shape);

}  // namespace rubicon::render
