// Triangles and edges of boxes, cylinders and convex hulls, flat-shaded where faces are flat.
#include "scene_meshes.hpp"
#include "rubicon/engine/tolerances.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

namespace rubicon::render {

namespace {

MeshVertex vertex(const Eigen::Vector3d& position, const Eigen::Vector3d& normal) {
    return MeshVertex{{static_cast<float>(position.x()), static_cast<float>(position.y()), static_cast<float>(position.z())},
                      {static_cast<float>(normal.x()), static_cast<float>(normal.y()), static_cast<float>(normal.z())}};
}

void addTriangle(MeshGeometry& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& normal) {
    mesh.triangles.push_back(vertex(a, normal));
    mesh.triangles.push_back(vertex(b, normal));
    mesh.triangles.push_back(vertex(c, normal));
}

void addEdge(MeshGeometry& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    mesh.edges.push_back(vertex(a, Eigen::Vector3d::Zero()));
    mesh.edges.push_back(vertex(b, Eigen::Vector3d::Zero()));
}

// A convex polygon as a fan, counter-clockwise seen from the side `normal` points to.
void addPolygon(MeshGeometry& mesh, const std::vector<Eigen::Vector3d>& corners, const Eigen::Vector3d& normal) {
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) addTriangle(mesh, corners[0], corners[i], corners[i + 1], normal);
}

}  // namespace

MeshGeometry boxMesh(const Eigen::Vector3d& halfExtents) {
    MeshGeometry mesh;
    const Eigen::Vector3d& h = halfExtents;
    for (int a = 0; a < 3; ++a) {
        // u x v = a, so corners counter-clockwise in (u, v) face +a; the -a face takes them reversed.
        const int u = (a + 1) % 3, v = (a + 2) % 3;
        for (const double side : {1.0, -1.0}) {
            std::vector<Eigen::Vector3d> corners;
            for (const auto& [i, j] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
                Eigen::Vector3d p;
                p[a] = side * h[a];
                p[u] = i * h[u];
                p[v] = j * h[v];
                corners.push_back(p);
            }
            if (side < 0.0) std::swap(corners[1], corners[3]);
            addPolygon(mesh, corners, side * Eigen::Vector3d::Unit(a));
        }
        for (const double i : {-1.0, 1.0})
            for (const double j : {-1.0, 1.0}) {
                Eigen::Vector3d from, to;
                from[a] = -h[a];
                to[a] = h[a];
                from[u] = to[u] = i * h[u];
                from[v] = to[v] = j * h[v];
                addEdge(mesh, from, to);
            }
    }
    return mesh;
}

bool isLatticeMember(const Eigen::Vector3d& halfExtents) {
    Eigen::Vector3d sides = halfExtents;
    std::sort(sides.data(), sides.data() + 3);
    return sides[1] >= kLatticeMinimumWidth / 2.0 && sides[2] >= kLatticeSlenderness * sides[1];
}

namespace {

// A flat bar `thickness` wide from `from` to `to`, lying in the plane whose normal is `normal`
// (at right angles to the bar): one quad, drawn from both sides.
void addStrip(MeshGeometry& mesh, const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& normal, double thickness) {
    const Eigen::Vector3d across = normal.cross(to - from).normalized() * (thickness / 2.0);
    addPolygon(mesh, {from - across, to - across, to + across, from + across}, normal);
}

}  // namespace

MeshGeometry latticeMesh(const Eigen::Vector3d& halfExtents) {
    MeshGeometry mesh;
    int a = 0;
    for (int i = 1; i < 3; ++i)
        if (halfExtents[i] > halfExtents[a]) a = i;
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    const double width = 2.0 * std::min(halfExtents[u], halfExtents[v]);
    // Bars a tenth of the section thick (real chords are angles of 0.1 to 0.2 m on a 1.6 m mast).
    const double bar = std::clamp(0.09 * width, 0.04, 0.3);
    const double length = 2.0 * halfExtents[a];
    const int bays = std::max(1, static_cast<int>(std::lround(length / (2.0 * std::max(halfExtents[u], halfExtents[v])))));
    // The strips' middles lie inside the box by half a bar, so that the truss fills the box.
    Eigen::Vector3d inner = halfExtents - Eigen::Vector3d::Constant(bar / 2.0);
    inner[a] = halfExtents[a];
    const auto at = [&](double along, double i, double j) {
        Eigen::Vector3d p;
        p[a] = along;
        p[u] = i * inner[u];
        p[v] = j * inner[v];
        return p;
    };
    const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    mesh.twoSided = true;
    // Each chord as a strip in both faces that meet along it.
    for (const auto& c : corners)
        for (const int normal : {u, v})
            addStrip(mesh, at(-halfExtents[a], c[0], c[1]), at(halfExtents[a], c[0], c[1]), c[normal == u ? 0 : 1] * Eigen::Vector3d::Unit(normal),
                     bar);
    for (int k = 0; k <= bays; ++k) {
        const double x = -halfExtents[a] + length * k / bays;
        for (int f = 0; f < 4; ++f) {
            const auto& p = corners[f];
            const auto& q = corners[(f + 1) % 4];
            // Each face's outward direction: along the two corners' shared coordinate.
            const Eigen::Vector3d out = p[0] == q[0] ? p[0] * Eigen::Vector3d::Unit(u) : p[1] * Eigen::Vector3d::Unit(v);
            addStrip(mesh, at(x, p[0], p[1]), at(x, q[0], q[1]), out, bar);
            if (k == bays) continue;
            // Diagonals zigzag: each bay's leans the other way from the last.
            const double next = -halfExtents[a] + length * (k + 1) / bays;
            if (k % 2 == 0) addStrip(mesh, at(x, p[0], p[1]), at(next, q[0], q[1]), out, bar);
            else addStrip(mesh, at(x, q[0], q[1]), at(next, p[0], p[1]), out, bar);
        }
    }
    return mesh;
}

MeshGeometry cylinderMesh(double radius, double halfLength, int segments) {
    MeshGeometry mesh;
    const auto rim = [&](int k, double z) {
        const double angle = 2.0 * std::numbers::pi * k / segments;
        return Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), z);
    };
    const auto outward = [&](int k) {
        const double angle = 2.0 * std::numbers::pi * k / segments;
        return Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    };
    const Eigen::Vector3d top(0, 0, halfLength), bottom(0, 0, -halfLength);
    for (int k = 0; k < segments; ++k) {
        const Eigen::Vector3d p0 = rim(k, -halfLength), p1 = rim(k + 1, -halfLength);
        const Eigen::Vector3d q0 = rim(k, halfLength), q1 = rim(k + 1, halfLength);
        const Eigen::Vector3d n0 = outward(k), n1 = outward(k + 1);
        mesh.triangles.push_back(vertex(p0, n0));
        mesh.triangles.push_back(vertex(p1, n1));
        mesh.triangles.push_back(vertex(q1, n1));
        mesh.triangles.push_back(vertex(p0, n0));
        mesh.triangles.push_back(vertex(q1, n1));
        mesh.triangles.push_back(vertex(q0, n0));
        addTriangle(mesh, top, q0, q1, Eigen::Vector3d::UnitZ());
        addTriangle(mesh, bottom, p1, p0, -Eigen::Vector3d::UnitZ());
        addEdge(mesh, p0, p1);
        addEdge(mesh, q0, q1);
    }
    return mesh;
}

MeshGeometry hullMesh(const std::vector<Eigen::Vector3d>& points) {
    MeshGeometry mesh;
    if (points.size() < 3) return mesh;
    // Bullet's hull is exact (integer arithmetic inside), merges coplanar points into polygons
    // and copes with points in a plane or in a line.
    btConvexHullComputer hull;
    hull.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)), static_cast<int>(points.size()), 0.0, 0.0);
    if (hull.faces.size() == 0) return mesh;

    const auto at = [&](int index) {
        const btVector3& p = hull.vertices[index];
        return Eigen::Vector3d(p.x(), p.y(), p.z());
    };
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int i = 0; i < hull.vertices.size(); ++i) centre += at(i);
    centre /= hull.vertices.size();
    double extent = 0.0;
    for (int i = 0; i < hull.vertices.size(); ++i) extent = std::max(extent, (at(i) - centre).norm());

    std::vector<Eigen::Vector3d> faceNormals(static_cast<std::size_t>(hull.faces.size()));
    std::vector<int> faceOfEdge(static_cast<std::size_t>(hull.edges.size()), -1);
    std::vector<Eigen::Vector3d> corners;
    for (int f = 0; f < hull.faces.size(); ++f) {
        corners.clear();
        const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
        const btConvexHullComputer::Edge* edge = first;
        do {
            corners.push_back(at(edge->getSourceVertex()));
            faceOfEdge[static_cast<std::size_t>(edge - &hull.edges[0])] = f;
            edge = edge->getNextEdgeOfFace();
        } while (edge != first);
        // Newell's normal: the polygon's area vector, sound for any number of corners.
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < corners.size(); ++i) normal += corners[i].cross(corners[(i + 1) % corners.size()]);
        if (normal.norm() <= engine::tolerance::kSame * extent * extent) continue;
        normal.normalize();
        faceNormals[static_cast<std::size_t>(f)] = normal;
        const double height = normal.dot(corners.front() - centre);
        // A flat hull's centre lies in its face: show the polygon from both sides.
        if (std::abs(height) <= engine::tolerance::kAtTarget * extent) {
            addPolygon(mesh, corners, normal);
            std::vector<Eigen::Vector3d> reversed(corners.rbegin(), corners.rend());
            addPolygon(mesh, reversed, -normal);
        } else if (height > 0.0) {
            addPolygon(mesh, corners, normal);
        } else {
            std::vector<Eigen::Vector3d> reversed(corners.rbegin(), corners.rend());
            faceNormals[static_cast<std::size_t>(f)] = -normal;
            addPolygon(mesh, reversed, -normal);
        }
    }
    // Each edge once (the half with the lower source), where its two faces are not coplanar.
    for (int e = 0; e < hull.edges.size(); ++e) {
        const btConvexHullComputer::Edge& edge = hull.edges[e];
        if (edge.getSourceVertex() > edge.getTargetVertex()) continue;
        const int f = faceOfEdge[static_cast<std::size_t>(e)];
        const int g = faceOfEdge[static_cast<std::size_t>(edge.getReverseEdge() - &hull.edges[0])];
        const bool crease = f < 0 || g < 0 || faceNormals[static_cast<std::size_t>(f)].dot(faceNormals[static_cast<std::size_t>(g)]) < 0.9998;
        if (crease) addEdge(mesh, at(edge.getSourceVertex()), at(edge.getTargetVertex()));
    }
    return mesh;
}

MeshGeometry shapeMesh(const engine::ConvexShape& shape) {
    if (const auto* box = std::get_if<engine::BoxShape>(&shape)) return boxMesh(box->halfExtents);
    if (const auto* cylinder = std::get_if<engine::CylinderShape>(&shape)) {
        // Facets about 0.3 m wide on big cylinders, never fewer than 24: round at any size.
        const int segments = static_cast<int>(std::clamp(std::ceil(2.0 * std::numbers::pi * cylinder->radius / 0.3), 24.0, 96.0));
        return cylinderMesh(cylinder->radius, cylinder->halfLength, segments);
    }
    return hullMesh(std::get<engine::ConvexHullShape>(shape).points);
}

Eigen::AlignedBox3d shapeBox(const engine::ConvexShape& shape) {
    if (const auto* box = std::get_if<engine::BoxShape>(&shape)) return {-box->halfExtents, box->halfExtents};
    if (const auto* cylinder = std::get_if<engine::CylinderShape>(&shape)) {
        const Eigen::Vector3d half(cylinder->radius, cylinder->radius, cylinder->halfLength);
        return {-half, half};
    }
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& p : std::get<engine::ConvexHullShape>(shape).points) box.extend(p);
    return box;
}

std::vector<double> shapeKey(const engine::ConvexShape& shape) {
    if (const auto* box = std::get_if<engine::BoxShape>(&shape)) return {0.0, box->halfExtents.x(), box->halfExtents.y(), box->halfExtents.z()};
    if (const auto* cylinder = std::get_if<engine::CylinderShape>(&shape)) return {1.0, cylinder->radius, cylinder->halfLength};
    std::vector<double> key{2.0};
    for (const Eigen::Vector3d& p : std::get<engine::ConvexHullShape>(shape).points) key.insert(key.end(), {p.x(), p.y(), p.z()});
    return key;
}

}  // namespace rubicon::render
