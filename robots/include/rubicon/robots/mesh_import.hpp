#pragma once
// Meshes in (OBJ, STL, glTF through assimp) and their split into convex pieces for collision.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/shapes.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::robots {

struct MeshImportOptions {
    double scale = 1.0;  // metres per file unit (0.001 for a millimetre STL)
    char up = 'z';       // the file's up axis; glTF is always Y-up and converted to rubicon's Z-up
};

// Reads every triangle of the file (node transforms applied) into metres, Z up.
std::optional<engine::TriangleMesh> importMesh(const std::filesystem::path& path, const MeshImportOptions& options, const SourceLocation& where,
                                               Diagnostics& diagnostics);

// Splits a mesh into convex pieces: each connected component that is convex becomes one hull;
// a non-convex component is decomposed with HACD (Bullet's extras). A component too large to
// decompose is replaced by its hull, which covers it (a warning says so).
std::vector<engine::ShapePiece> convexPieces(const engine::TriangleMesh& mesh, const SourceLocation& where, Diagnostics& diagnostics);

// A shape read from `mesh: {file, units, scale, up}` in a YAML file (the path relative to that
// file): its convex pieces for collision, and its triangles for pictures.
struct MeshShape {
    std::vector<engine::ShapePiece> pieces;
    engine::TriangleMesh triangles;
};
std::optional<MeshShape> readMeshShape(const text::YamlFile& file, const YAML::Node& node, const std::string& what,
                                       const units::DefaultUnits& defaults, Diagnostics& diagnostics);

// A mesh file is at most this large, and has at most this many vertices (a million-triangle mesh
// has about half a million).
inline constexpr std::uint64_t kMaxMeshBytes = 256ull << 20;
inline constexpr std::size_t kMaxMeshVertices = 1'000'000;

// Triangles a component may have for HACD to decompose it within a few seconds.
inline constexpr std::size_t kMaxDecomposedTriangles = 20000;
// Points a convex piece may have: a sweep's cost grows with them (a hull of 50,000 points makes
// a step take a tenth of a second), so a piece with more is replaced by a polytope of at most
// a few hundred vertices that covers it (its support planes in 126 directions).
inline constexpr std::size_t kMaxHullPoints = 1000;

}  // namespace rubicon::robots
