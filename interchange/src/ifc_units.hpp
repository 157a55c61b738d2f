#pragma once
// The lift units of an IFC model (docs/import.md, "What is read"): the elements a crane sets one
// at a time, each with its kind, storey and body (an element assembly's or a stair's the union of
// its parts'), and the elements that cannot be one, with why.

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

#include "ifc_model.hpp"
#include "ifc_side_file.hpp"
#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::interchange::ifc {

struct LiftUnit {
    const Element* element = nullptr;    // the unit's own element (an assembly, not its parts)
    std::string kind;                    // one of unitKinds()
    std::size_t storey = 0;              // index into UnitSet::storeys
    ElementMesh body;                    // its own and its parts' closed solids
    std::vector<std::string> materials;  // its own, then its parts'
    std::size_t parts = 0;
};

struct UnitSet {
    std::vector<Storey> storeys;    // by elevation (a single unnamed one when the model has none)
    std::vector<LiftUnit> units;    // by step id
    std::size_t otherElements = 0;  // elements of classes that are not lifted (doors, windows, furniture ...)
};

// The plan's kind of an element's class ("IfcWallStandardCase" -> "wall"), or "" for a class
// that is not a lift unit.
std::string unitKindOf(const std::string& entity);

// The units the side file selects. An element that cannot be imported (no body, a body that is
// not closed, a body Carve failed on) is an error at its record, or with `allowPartial` a warning,
// and is left out.
UnitSet liftUnits(const Model& model, const SideFile& side, const std::unordered_map<int, SourceLocation>& records, bool allowPartial,
                  Diagnostics& diagnostics);

// "#302 IfcWallStandardCase 0czCsOQ5z4dg8QGBRFInu2 'Basic Wall'": how messages name an element.
std::string elementLabel(const Element& element);

}  // namespace rubicon::interchange::ifc
