#pragma once
// What `rubicon import ifc` takes from an IFC file, in rubicon's own terms: every IfcElement but
// openings, with its GlobalId, name, class, storey, materials, quantities, aggregate relations and
// tessellated body in metres in the site frame (docs/import.md, "IFC"). IFC++ (and its Carve
// geometry) appears only in ifc_model.cpp, which fills this; nothing of it leaks here.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rubicon::interchange::ifc {

struct ElementMesh {
    std::vector<std::array<double, 3>> vertices;          // metres, site frame
    std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

struct Storey {
    int stepId = 0;
    std::string name;
    double elevation = 0.0;  // metres (its Elevation, or 0 where the file gives none)
};

struct Element {
    int stepId = 0;
    std::string globalId, name, entity;                   // entity: the IFC class, "IfcWallStandardCase"
    int storey = 0;                                       // the step id of its storey (its own or its aggregate's), 0: none
    int aggregate = 0;                                    // the element it is a part of (IfcRelAggregates), 0: none
    std::vector<std::string> materials;                   // its own, else its type's
    std::vector<std::pair<std::string, double>> volumes;  // IfcQuantityVolume by name, as the file gives them (m3)
    std::optional<double> weight;                         // IfcQuantityWeight (kg)
    ElementMesh body;                                     // its closed solids
    bool openSurfaces = false;                            // it has body geometry that is not closed
};

struct Message {
    int stepId = 0;  // the entity it is about, 0: none
    std::string text;
};

struct Model {
    double metresPerUnit = 1.0;  // the file's length unit
    bool hasProject = false;
    std::size_t entities = 0;
    std::vector<Storey> storeys;
    std::vector<Element> elements;          // by step id
    std::vector<Message> errors, warnings;  // reading the file
    std::vector<Message> geometryErrors;    // tessellating it (a solid Carve could not make, an opening it could not cut)
    bool tessellating = false;
};

// Reads a whole STEP file's text (already checked to be complete and of a schema IFC++ reads) and
// tessellates its elements' bodies, openings subtracted.
Model readModel(std::string content);

}  // namespace rubicon::interchange::ifc
