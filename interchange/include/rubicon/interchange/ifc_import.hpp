#pragma once
// `rubicon import ifc`: a task plan from a building model in IFC (IFC2x3 or IFC4; docs/import.md,
// "IFC"). Each lift unit (a wall, slab, beam, column, stair, member, plate, footing, or an element
// assembly with its parts) becomes a component with its body as a mesh file, its mass from its
// materials' densities (or the model's own weight), and a crane task, in a default erection
// order: storey by storey, then by kind, then farthest from the crane first. The site and agents
// come from a base plan or are derived from the model's extent; a small side file overrides them.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::interchange {

// The first line of every plan `rubicon import ifc` writes, by which it knows one it may replace.
inline constexpr std::string_view kImportedIfcPlanHeading = "# rubicon task plan (docs/task-plans.md), written by `rubicon import ifc`";

struct IfcImportOptions {
    std::filesystem::path model;        // MODEL.ifc
    std::filesystem::path output;       // -o PLAN.yaml: its folder must exist
    std::filesystem::path site;         // --site SIDE.yaml (may be empty)
    std::filesystem::path base;         // --base PLAN.yaml (may be empty: a site and a crane from the model)
    std::filesystem::path shippedData;  // the folder of the shipped robots/ and behaviours/, for the default crane
    bool allowPartial = false;          // --allow-partial: import the rest when elements cannot be
};

// A mesh file the plan names, in its mesh folder.
struct IfcMeshFile {
    std::string name;  // "W-1.obj"
    std::string text;  // Wavefront OBJ, metres, the component's frame
};

struct IfcImport {
    std::string plan;        // the YAML text
    std::string meshFolder;  // the folder of its meshes, beside the plan: "duplex.meshes"
    std::vector<IfcMeshFile> meshes;
    std::map<std::string, std::size_t> unitsByKind;  // the lift units by the plan's kind
    std::size_t storeys = 0;
    Diagnostics warnings;  // elements skipped (--allow-partial), materials not known, the plan loader's
};

// The mesh folder's name for a plan file: "duplex.plan.yaml" -> "duplex.meshes".
std::string ifcMeshFolderName(const std::filesystem::path& plan);

// Writes the meshes where the plan's check can read them (the output's staging) and returns that
// folder.
using StageMeshes = std::function<std::filesystem::path(const std::vector<IfcMeshFile>&)>;

// Reads the model and makes the plan, checked as `rubicon validate` checks one with its meshes
// read from where `stage` put them. Throws InputError (every problem, located: the STEP record's
// line, the element's #id, GlobalId and name).
IfcImport importIfc(const IfcImportOptions& options, const StageMeshes& stage);

}  // namespace rubicon::interchange
