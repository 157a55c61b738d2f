#include "ifc_units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

namespace rubicon::interchange::ifc {

std::string unitKindOf(const std::string& entity) {
    static const std::map<std::string, std::string> kinds = {
        {"IfcWall", "wall"},
        {"IfcWallStandardCase", "wall"},
        {"IfcWallElementedCase", "wall"},
        {"IfcSlab", "slab"},
        {"IfcSlabStandardCase", "slab"},
        {"IfcSlabElementedCase", "slab"},
        {"IfcBeam", "beam"},
        {"IfcBeamStandardCase", "beam"},
        {"IfcColumn", "column"},
        {"IfcColumnStandardCase", "column"},
        {"IfcStair", "stair"},
        {"IfcStairFlight", "stair"},
        {"IfcMember", "member"},
        {"IfcMemberStandardCase", "member"},
        {"IfcPlate", "plate"},
        {"IfcPlateStandardCase", "plate"},
        {"IfcFooting", "footing"},
        {"IfcElementAssembly", "assembly"},
        {"IfcBuildingElementPart", "part"},
    };
    const auto it = kinds.find(entity);
    return it == kinds.end() ? std::string() : it->second;
}

std::string elementLabel(const Element& e) {
    return fmt::format("#{} {} {} '{}'", e.stepId, e.entity, e.globalId.empty() ? "(no GlobalId)" : e.globalId, e.name);
}

namespace {

bool isAggregateKind(const std::string& kind) { return kind == "assembly" || kind == "stair"; }

// Parts that are not lift units of their own but travel with the piece they are part of: a
// precast unit's cast-in plates, anchors and reinforcement, a steel assembly's bolts. A stair's
// railing or a wall's covering is fitted later, by hand, and is not part of the lift.
bool travelsWithUnit(const std::string& entity) {
    static const std::set<std::string> classes = {"IfcBuildingElementPart",
                                                  "IfcDiscreteAccessory",
                                                  "IfcMechanicalFastener",
                                                  "IfcFastener",
                                                  "IfcReinforcingBar",
                                                  "IfcReinforcingMesh",
                                                  "IfcTendon",
                                                  "IfcTendonAnchor"};
    return !unitKindOf(entity).empty() || classes.contains(entity);
}

void append(ElementMesh& to, const ElementMesh& from) {
    const auto offset = static_cast<std::uint32_t>(to.vertices.size());
    to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
    for (const auto& t : from.triangles) to.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

double lowestZ(const ElementMesh& mesh) {
    double z = std::numeric_limits<double>::infinity();
    for (const auto& v : mesh.vertices) z = std::min(z, v[2]);
    return z;
}

}  // namespace

UnitSet liftUnits(const Model& model, const SideFile& side, const std::unordered_map<int, SourceLocation>& records, bool allowPartial,
                  Diagnostics& d) {
    UnitSet set;
    set.storeys = model.storeys;
    std::stable_sort(set.storeys.begin(), set.storeys.end(), [](const Storey& a, const Storey& b) { return a.elevation < b.elevation; });
    if (set.storeys.empty()) set.storeys.push_back({0, "", 0.0});
    for (const std::string& name : side.storeys) {
        if (std::none_of(set.storeys.begin(), set.storeys.end(), [&](const Storey& s) { return s.name == name; })) {
            std::string known;
            for (const Storey& s : set.storeys) known += fmt::format("{}'{}'", known.empty() ? "" : ", ", s.name);
            d.error(side.storeysWhere, fmt::format("'storeys': the model has no storey '{}'; its storeys are {}", name, known));
        }
    }

    std::unordered_map<int, const Element*> byId;
    for (const Element& e : model.elements) byId[e.stepId] = &e;
    // The aggregate (an assembly or a stair) an element is a part of, at any depth; none: itself.
    auto unitOf = [&](const Element& e) {
        const Element* unit = &e;
        for (int parent = e.aggregate, guard = 0; parent != 0 && guard < 64; ++guard) {
            const auto it = byId.find(parent);
            if (it == byId.end()) break;
            if (isAggregateKind(unitKindOf(it->second->entity))) unit = it->second;
            parent = it->second->aggregate;
        }
        return unit;
    };
    auto storeyIdOf = [&](const Element& e) {
        const Element* at = &e;
        for (int guard = 0; at->storey == 0 && at->aggregate != 0 && guard < 64; ++guard) {
            const auto it = byId.find(at->aggregate);
            if (it == byId.end()) break;
            at = it->second;
        }
        return at->storey;
    };
    auto selected = [&](const std::string& kind) {
        if (!side.include.empty() && std::find(side.include.begin(), side.include.end(), kind) == side.include.end()) return false;
        return std::find(side.exclude.begin(), side.exclude.end(), kind) == side.exclude.end();
    };

    std::map<int, std::size_t> unitIndex;  // the unit element's step id -> index in set.units
    std::map<int, std::vector<std::string>> problems;
    std::map<int, const Element*> problemUnits;
    auto problem = [&](const Element& unit, std::string text) {
        problems[unit.stepId].push_back(std::move(text));
        problemUnits[unit.stepId] = &unit;
    };
    std::unordered_map<int, std::vector<std::string>> geometryErrors;
    for (const Message& m : model.geometryErrors) geometryErrors[m.stepId].push_back(m.text);

    for (const Element& e : model.elements) {
        const Element& unitElement = *unitOf(e);
        const std::string kind = unitKindOf(unitElement.entity);
        if (kind.empty()) {
            if (&unitElement == &e) ++set.otherElements;
            continue;
        }
        if (!selected(kind)) continue;
        if (&unitElement != &e && !travelsWithUnit(e.entity)) {
            ++set.otherElements;
            continue;
        }
        auto [at, added] = unitIndex.try_emplace(unitElement.stepId, set.units.size());
        if (added) {
            LiftUnit unit;
            unit.element = &unitElement;
            unit.kind = kind;
            set.units.push_back(std::move(unit));
        }
        LiftUnit& unit = set.units[at->second];
        if (&unitElement != &e) ++unit.parts;
        append(unit.body, e.body);
        unit.materials.insert(unit.materials.end(), e.materials.begin(), e.materials.end());
        const std::string who = &unitElement == &e ? std::string("its body") : fmt::format("its part {}", elementLabel(e));
        if (e.openSurfaces) problem(unitElement, fmt::format("{} is not a closed solid (surfaces only), so it has no volume or mass", who));
        if (auto it = geometryErrors.find(e.stepId); it != geometryErrors.end())
            for (const std::string& text : it->second) problem(unitElement, fmt::format("{} could not be tessellated: {}", who, text));
    }
    for (const LiftUnit& unit : set.units)
        if (unit.body.triangles.empty() && !problems.contains(unit.element->stepId))
            problem(*unit.element, "it has no body geometry rubicon can tessellate (no closed solid)");

    // Left out: what has problems, and what is not on a storey the side file names.
    std::vector<LiftUnit> kept;
    for (LiftUnit& unit : set.units) {
        if (auto p = problems.find(unit.element->stepId); p != problems.end()) {
            const auto r = records.find(unit.element->stepId);
            const SourceLocation where = r != records.end() ? r->second : SourceLocation{};
            for (const std::string& text : p->second) {
                const std::string message = fmt::format("{}: {}", elementLabel(*unit.element), text);
                if (allowPartial) d.warning(where, message + "; left out (--allow-partial)");
                else d.error(where, message + " (--allow-partial imports the rest without it)");
            }
            continue;
        }
        const int storeyId = storeyIdOf(*unit.element);
        std::size_t storey = set.storeys.size();
        for (std::size_t i = 0; i < set.storeys.size(); ++i)
            if (set.storeys[i].stepId == storeyId && storeyId != 0) storey = i;
        if (storey == set.storeys.size()) {
            // Not on a storey: the highest whose elevation is at or below the unit's lowest point.
            const double z = lowestZ(unit.body) + 0.05;
            storey = 0;
            for (std::size_t i = 0; i < set.storeys.size(); ++i)
                if (set.storeys[i].elevation <= z) storey = i;
        }
        unit.storey = storey;
        if (!side.storeys.empty() && std::find(side.storeys.begin(), side.storeys.end(), set.storeys[storey].name) == side.storeys.end()) continue;
        kept.push_back(std::move(unit));
    }
    set.units = std::move(kept);
    return set;
}

}  // namespace rubicon::interchange::ifc
