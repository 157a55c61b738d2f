#include "rubicon/robots/mesh_import.hpp"

#include <HACD/hacdHACD.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <string>

#include "rubicon/io/input_file.hpp"

namespace rubicon::robots {

namespace fs = std::filesystem;
using engine::TriangleMesh;

std::optional<TriangleMesh> importMesh(const fs::path& path, const MeshImportOptions& options, const SourceLocation& where,
                                       Diagnostics& diagnostics) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
        diagnostics.error(where, fmt::format("mesh file '{}' does not exist", path.string()));
        return std::nullopt;
    }
    try {
        io::requireRegularFile(path, kMaxMeshBytes);
    } catch (const io::InputFault& e) {
        diagnostics.error(where, fmt::format("mesh file '{}': {}", path.string(), e.what()));
        return std::nullopt;
    }
    Assimp::Importer importer;
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(
        path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode) {
        diagnostics.error(where, fmt::format("cannot read mesh '{}': {}", path.string(), importer.GetErrorString()));
        return std::nullopt;
    }
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
    const bool yUp = options.up == 'y' || extension == ".gltf" || extension == ".glb";

    std::size_t vertices = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) vertices += scene->mMeshes[m]->mNumVertices;
    if (vertices > kMaxMeshVertices) {
        diagnostics.error(
            where,
            fmt::format("mesh '{}' has {} vertices; rubicon takes meshes of at most {} (simplify it)", path.string(), vertices, kMaxMeshVertices));
        return std::nullopt;
    }
    TriangleMesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* in = scene->mMeshes[m];
        if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (unsigned v = 0; v < in->mNumVertices; ++v) {
            const aiVector3D& p = in->mVertices[v];
            const double s = options.scale;
            // Y-up (x, y, z) becomes Z-up (x, -z, y).
            Eigen::Vector3f q = yUp ? Eigen::Vector3f(float(p.x * s), float(-p.z * s), float(p.y * s))
                                    : Eigen::Vector3f(float(p.x * s), float(p.y * s), float(p.z * s));
            mesh.positions.push_back(q);
        }
        for (unsigned f = 0; f < in->mNumFaces; ++f) {
            const aiFace& face = in->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(base + face.mIndices[k]);
        }
    }
    for (const Eigen::Vector3f& p : mesh.positions) {
        if (!p.allFinite()) {
            diagnostics.error(where, fmt::format("mesh '{}' has a vertex that is not a finite number", path.string()));
            return std::nullopt;
        }
        if (p.cast<double>().norm() > text::kMaxLength) {
            diagnostics.error(where,
                              fmt::format("mesh '{}' has a vertex {:g} m from its origin; rubicon takes lengths of at most {:g} km", path.string(),
                                          p.cast<double>().norm(), text::kMaxLength / 1000));
            return std::nullopt;
        }
    }
    if (mesh.triangleCount() == 0) {
        diagnostics.error(where, fmt::format("mesh '{}' has no triangles", path.string()));
        return std::nullopt;
    }
    return mesh;
}

namespace {

// Vertices welded by exact position, then triangles grouped by shared vertices.
std::vector<std::vector<std::uint32_t>> connectedComponents(const TriangleMesh& mesh) {
    std::map<std::array<float, 3>, std::uint32_t> weld;
    std::vector<std::uint32_t> vertexId(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Eigen::Vector3f& p = mesh.positions[i];
        vertexId[i] = weld.emplace(std::array<float, 3>{p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(weld.size())).first->second;
    }
    std::vector<std::uint32_t> parent(weld.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    const std::size_t triangles = mesh.triangleCount();
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t a = find(vertexId[mesh.indices[3 * t]]);
        for (int k = 1; k < 3; ++k) parent[find(vertexId[mesh.indices[3 * t + k]])] = a;
    }
    std::map<std::uint32_t, std::vector<std::uint32_t>> groups;
    for (std::size_t t = 0; t < triangles; ++t) groups[find(vertexId[mesh.indices[3 * t]])].push_back(static_cast<std::uint32_t>(t));
    std::vector<std::vector<std::uint32_t>> result;
    for (auto& [root, tris] : groups) result.push_back(std::move(tris));
    return result;
}

// Volume enclosed by a closed triangle set (divergence theorem); meaningless for open meshes.
double enclosedVolume(const TriangleMesh& mesh, const std::vector<std::uint32_t>& triangles) {
    double sixTimes = 0.0;
    for (std::uint32_t t : triangles) {
        const Eigen::Vector3d a = mesh.positions[mesh.indices[3 * t]].cast<double>();
        const Eigen::Vector3d b = mesh.positions[mesh.indices[3 * t + 1]].cast<double>();
        const Eigen::Vector3d c = mesh.positions[mesh.indices[3 * t + 2]].cast<double>();
        sixTimes += a.dot(b.cross(c));
    }
    return std::abs(sixTimes) / 6.0;
}

engine::ShapePiece hullOf(const std::vector<Eigen::Vector3d>& points) {
    return engine::ShapePiece{engine::ConvexHullShape{points}, Eigen::Isometry3d::Identity()};
}

// A polytope that covers the points: the intersection of their support half-spaces in 126
// directions (the 26 of the axes, the edges' and the corners' diagonals, so that a box stays
// itself, and 100 spread evenly), given by its vertices.
std::vector<Eigen::Vector3d> coveringPolytope(const std::vector<Eigen::Vector3d>& points) {
    std::vector<Eigen::Vector3d> directions;
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z)
                if (x || y || z) directions.push_back(Eigen::Vector3d(x, y, z).normalized());
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < 100; ++i) {
        const double z = 1.0 - (i + 0.5) / 50.0, r = std::sqrt(1.0 - z * z);
        directions.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
    }
    std::vector<double> support(directions.size(), -std::numeric_limits<double>::infinity());
    for (const Eigen::Vector3d& p : points)
        for (std::size_t k = 0; k < directions.size(); ++k) support[k] = std::max(support[k], directions[k].dot(p));
    // Each vertex is where three of the planes meet, inside all the others.
    const double scale = std::max(1.0, *std::max_element(support.begin(), support.end()));
    std::vector<Eigen::Vector3d> vertices;
    const std::size_t n = directions.size();
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b)
            for (std::size_t c = b + 1; c < n; ++c) {
                Eigen::Matrix3d m;
                m << directions[a].transpose(), directions[b].transpose(), directions[c].transpose();
                if (std::abs(m.determinant()) < 1e-6) continue;
                const Eigen::Vector3d v = m.partialPivLu().solve(Eigen::Vector3d(support[a], support[b], support[c]));
                bool inside = true;
                for (std::size_t k = 0; k < n && inside; ++k) inside = directions[k].dot(v) <= support[k] + 1e-9 * scale;
                if (!inside) continue;
                bool known = false;
                for (const Eigen::Vector3d& w : vertices) known = known || (w - v).norm() <= 1e-9 * scale;
                if (!known) vertices.push_back(v);
            }
    return vertices;
}

std::vector<engine::ShapePiece> decompose(const TriangleMesh& mesh, const std::vector<std::uint32_t>& triangles) {
    std::map<std::uint32_t, long> local;
    std::vector<HACD::Vec3<HACD::Real>> points;
    std::vector<HACD::Vec3<long>> faces;
    for (std::uint32_t t : triangles) {
        long ids[3];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.indices[3 * t + k];
            auto [it, inserted] = local.emplace(v, static_cast<long>(points.size()));
            if (inserted) {
                const Eigen::Vector3f& p = mesh.positions[v];
                points.emplace_back(p.x(), p.y(), p.z());
            }
            ids[k] = it->second;
        }
        faces.emplace_back(ids[0], ids[1], ids[2]);
    }
    HACD::HACD hacd;
    hacd.SetPoints(points.data());
    hacd.SetNPoints(points.size());
    hacd.SetTriangles(faces.data());
    hacd.SetNTriangles(faces.size());
    hacd.SetCompacityWeight(0.1);
    hacd.SetVolumeWeight(0.0);
    hacd.SetNClusters(1);
    hacd.SetNVerticesPerCH(64);
    hacd.SetConcavity(10.0);  // in HACD's normalised units: 1% of the mesh's extent
    hacd.SetAddExtraDistPoints(true);
    hacd.SetAddNeighboursDistPoints(true);
    hacd.SetAddFacesPoints(true);
    std::vector<engine::ShapePiece> pieces;
    if (!hacd.Compute()) return pieces;
    for (std::size_t c = 0; c < hacd.GetNClusters(); ++c) {
        std::vector<HACD::Vec3<HACD::Real>> hullPoints(hacd.GetNPointsCH(c));
        std::vector<HACD::Vec3<long>> hullFaces(hacd.GetNTrianglesCH(c));
        if (hullPoints.size() < 4 || !hacd.GetCH(c, hullPoints.data(), hullFaces.data())) continue;
        std::vector<Eigen::Vector3d> cloud;
        for (const auto& p : hullPoints) cloud.emplace_back(p.X(), p.Y(), p.Z());
        pieces.push_back(hullOf(cloud));
    }
    return pieces;
}

}  // namespace

std::vector<engine::ShapePiece> convexPieces(const TriangleMesh& mesh, const SourceLocation& where, Diagnostics& diagnostics) {
    std::vector<engine::ShapePiece> pieces;
    const std::vector<std::vector<std::uint32_t>> components = connectedComponents(mesh);
    if (components.size() > engine::kMaxPiecesPerBody) {
        diagnostics.error(where,
                          fmt::format("the mesh has {} separate parts; rubicon takes at most {} convex pieces for one body (join "
                                      "its parts, or simplify it)",
                                      components.size(), engine::kMaxPiecesPerBody));
        return pieces;
    }
    for (const std::vector<std::uint32_t>& component : components) {
        std::vector<Eigen::Vector3d> points;
        for (std::uint32_t t : component)
            for (int k = 0; k < 3; ++k) points.push_back(mesh.positions[mesh.indices[3 * t + k]].cast<double>());
        std::sort(points.begin(), points.end(),
                  [](const auto& a, const auto& b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); });
        points.erase(std::unique(points.begin(), points.end()), points.end());
        if (points.size() < 4) continue;  // a flat scrap has no volume to collide with
        engine::ShapePiece hull = hullOf(points);
        auto bounded = [&](engine::ShapePiece piece) {
            const auto& cloud = std::get<engine::ConvexHullShape>(piece.shape).points;
            if (cloud.size() <= kMaxHullPoints) return piece;
            const std::vector<Eigen::Vector3d> cover = coveringPolytope(cloud);
            diagnostics.warning(where,
                                fmt::format("a convex part of {} points would make every step slow to check; a polytope "
                                            "of {} vertices that covers it stands in for it",
                                            cloud.size(), cover.size()));
            return hullOf(cover);
        };
        const double hullVolume = engine::volume(hull.shape);
        const double meshVolume = enclosedVolume(mesh, component);
        if (hullVolume <= 0.0) continue;
        if (meshVolume >= 0.98 * hullVolume) {
            pieces.push_back(bounded(std::move(hull)));
            continue;
        }
        if (component.size() > kMaxDecomposedTriangles) {
            diagnostics.warning(where,
                                fmt::format("a non-convex part of {} triangles is too large to split; its convex "
                                            "hull stands in for it, which covers it but also its hollows",
                                            component.size()));
            pieces.push_back(bounded(std::move(hull)));
            continue;
        }
        std::vector<engine::ShapePiece> split = decompose(mesh, component);
        if (split.empty()) {
            diagnostics.warning(where, "a non-convex part could not be split; its convex hull stands in for it");
            pieces.push_back(bounded(std::move(hull)));
        } else {
            for (auto& piece : split) pieces.push_back(std::move(piece));
        }
    }
    return pieces;
}

std::optional<MeshShape> readMeshShape(const text::YamlFile& file, const YAML::Node& node, const std::string& what,
                                       const units::DefaultUnits& defaults, Diagnostics& d) {
    text::MapReader m(file, node, what + " mesh", d);
    MeshImportOptions options;
    std::optional<std::string> path;
    std::optional<YAML::Node> fileNode = m.required("file");
    if (fileNode) path = text::readString(file, *fileNode, "a mesh file", d);
    if (auto s = m.optional("scale")) {
        std::optional<double> scale = text::readQuantity(file, *s, units::dimensionless, defaults, "a mesh scale", d);
        if (scale && *scale <= 0.0) d.error(file.locate(*s), "a mesh scale must be greater than zero");
        if (scale) options.scale = *scale;
    }
    if (auto u = m.optional("units")) {
        std::optional<std::string> name = text::readString(file, *u, "mesh units", d);
        std::optional<units::Unit> unit = name ? units::findUnit(*name) : std::nullopt;
        if (name && (!unit || unit->dimension != units::length))
            d.error(file.locate(*u), fmt::format("'{}' is not a unit of length (mm, cm, m)", *name));
        else if (unit) options.scale *= unit->toSi;
    }
    if (auto up = m.optional("up")) {
        std::optional<std::string> axis = text::readString(file, *up, "a mesh's up axis", d);
        if (axis && *axis != "y" && *axis != "z") d.error(file.locate(*up), "a mesh's up axis is 'y' or 'z'");
        else if (axis) options.up = (*axis)[0];
    }
    m.finish();
    if (!path) return std::nullopt;
    const SourceLocation where = file.locate(*fileNode);
    std::optional<engine::TriangleMesh> triangles = importMesh(file.directory() / *path, options, where, d);
    if (!triangles) return std::nullopt;
    MeshShape shape;
    const std::size_t errorsBefore = d.errorCount();
    shape.pieces = convexPieces(*triangles, where, d);
    if (shape.pieces.empty()) {
        if (d.errorCount() == errorsBefore) d.error(where, fmt::format("mesh '{}' encloses no volume", *path));
        return std::nullopt;
    }
    if (shape.pieces.size() > engine::kMaxPiecesPerBody) {
        d.error(where,
                fmt::format("mesh '{}' splits into {} convex pieces; rubicon takes at most {} for one body (join its parts, "
                            "or simplify it)",
                            *path, shape.pieces.size(), engine::kMaxPiecesPerBody));
        return std::nullopt;
    }
    shape.triangles = std::move(*triangles);
    return shape;
}

}  // namespace rubicon::robots
