#include "rubicon/engine/shapes.hpp"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bullet_bridge.hpp"
#include "rubicon/engine/tolerances.hpp"

namespace rubicon::engine {

namespace {

// The hull of the points with every face moved inward by `inset` (0: the plain hull).
btConvexHullComputer computeHull(const std::vector<Eigen::Vector3d>& points, double inset) {
    btConvexHullComputer hull;
    if (points.size() < 4) return hull;
    hull.compute(points.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)), static_cast<int>(points.size()), inset, inset > 0 ? 0.9 : 0.0);
    return hull;
}

double hullVolume(const btConvexHullComputer& hull) {
    if (hull.vertices.size() < 4) return 0.0;
    btVector3 reference = hull.vertices[0];
    double sixTimes = 0.0;
    for (int f = 0; f < hull.faces.size(); ++f) {
        const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
        btVector3 a = hull.vertices[first->getSourceVertex()];
        const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
        btVector3 b = hull.vertices[e->getSourceVertex()];
        for (e = e->getNextEdgeOfFace(); e != first; e = e->getNextEdgeOfFace()) {
            btVector3 c = hull.vertices[e->getSourceVertex()];
            sixTimes += (a - reference).dot((b - reference).cross(c - reference));
            b = c;
        }
    }
    return std::abs(sixTimes) / 6.0;
}

}  // namespace

double volume(const ConvexShape& shape) {
    if (const auto* box = std::get_if<BoxShape>(&shape)) return 8.0 * box->halfExtents.prod();
    if (const auto* cyl = std::get_if<CylinderShape>(&shape)) return std::numbers::pi * cyl->radius * cyl->radius * 2.0 * cyl->halfLength;
    return hullVolume(computeHull(std::get<ConvexHullShape>(shape).points, 0.0));
}

double boundingRadius(const ConvexShape& shape) {
    if (const auto* box = std::get_if<BoxShape>(&shape)) return box->halfExtents.norm();
    if (const auto* cyl = std::get_if<CylinderShape>(&shape)) return std::hypot(cyl->radius, cyl->halfLength);
    double r = 0.0;
    for (const Eigen::Vector3d& p : std::get<ConvexHullShape>(shape).points) r = std::max(r, p.norm());
    return r;
}

ConvexShape shrunk(const ConvexShape& shape, double inset) {
    constexpr double kThinnest = 1e-4;  // never shrink a dimension below 0.1 mm
    if (const auto* box = std::get_if<BoxShape>(&shape)) {
        BoxShape s = *box;
        for (int i = 0; i < 3; ++i) s.halfExtents[i] = std::max(kThinnest, s.halfExtents[i] - inset);
        return s;
    }
    if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
        return CylinderShape{std::max(kThinnest, cyl->radius - inset), std::max(kThinnest, cyl->halfLength - inset)};
    }
    btConvexHullComputer hull = computeHull(std::get<ConvexHullShape>(shape).points, inset);
    ConvexHullShape s;
    for (int i = 0; i < hull.vertices.size(); ++i) s.points.push_back(bullet::toEigen(hull.vertices[i]));
    if (s.points.size() < 4) return shape;
    return s;
}

ConvexShape grown(const ConvexShape& shape, double outset) {
    if (const auto* box = std::get_if<BoxShape>(&shape)) {
        return BoxShape{box->halfExtents.array() + outset};
    }
    if (const auto* cyl = std::get_if<CylinderShape>(&shape)) return CylinderShape{cyl->radius + outset, cyl->halfLength + outset};
    ConvexHullShape s = std::get<ConvexHullShape>(shape);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : s.points) centroid += p;
    centroid /= double(std::max<std::size_t>(1, s.points.size()));
    for (Eigen::Vector3d& p : s.points) {
        const Eigen::Vector3d d = p - centroid;
        const double r = d.norm();
        if (r > tolerance::kSame) p = centroid + d * ((r + outset) / r);
    }
    return s;
}

namespace bullet {

std::unique_ptr<btConvexShape> makeShape(const ConvexShape& shape, double margin) {
    if (const auto* box = std::get_if<BoxShape>(&shape)) {
        auto s = std::make_unique<btBoxShape>(toBt(box->halfExtents));
        s->setMargin(std::min(margin, 0.5 * box->halfExtents.minCoeff()));
        return s;
    }
    if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
        auto s = std::make_unique<btCylinderShapeZ>(btVector3(cyl->radius, cyl->radius, cyl->halfLength));
        s->setMargin(std::min(margin, 0.5 * std::min(cyl->radius, cyl->halfLength)));
        return s;
    }
    const auto& hull = std::get<ConvexHullShape>(shape);
    ConvexShape inner = shrunk(hull, margin);
    const auto& points = std::get<ConvexHullShape>(inner).points;
    auto s = std::make_unique<btConvexHullShape>();
    for (const Eigen::Vector3d& p : points) s->addPoint(toBt(p), false);
    s->recalcLocalAabb();
    s->setMargin(margin);
    return s;
}

}  // namespace bullet
}  // namespace rubicon::engine
