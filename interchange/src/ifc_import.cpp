#include "rubicon/interchange/ifc_import.hpp"

#include <fmt/format.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include "decimal_text.hpp"
#include "ifc_densities.hpp"
#include "ifc_model.hpp"
#include "ifc_side_file.hpp"
#include "ifc_step_text.hpp"
#include "ifc_units.hpp"
#include "rubicon/interchange/component_rows.hpp"
#include "rubicon/interchange/plan_writer.hpp"
#include "rubicon/scenes/task_plan.hpp"

namespace rubicon::interchange {

namespace fs = std::filesystem;
using detail::decimalText;
using ifc::LiftUnit;

namespace {

// Pieces lie on timber bearers on the delivery area, as precast pieces are stored: a lift
// starts clear of the ground.
constexpr double kBearerHeight = 0.1;
// The default crane stands this far outside the model's footprint (its foundation is 6 m square).
constexpr double kCraneOffset = 8.0;

struct Box {
    std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity()};
    std::array<double, 3> hi{-lo[0], -lo[1], -lo[2]};
    void add(const std::array<double, 3>& p) {
        for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    }
    double centre(int i) const { return (lo[i] + hi[i]) / 2; }
    double half(int i) const { return (hi[i] - lo[i]) / 2; }
};

double meshVolume(const ifc::ElementMesh& mesh) {
    double six = 0.0;
    for (const auto& t : mesh.triangles) {
        const auto &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        six += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    return six / 6.0;
}

std::string number(double v) { return decimalText(std::abs(v) < 5e-5 ? 0.0 : v, 4); }

// A plan id from an element's name (letters, digits, '-', '_', '.'; other runs become one '-').
std::string idFromText(const std::string& text) {
    std::string id;
    for (const char c : text) {
        const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
        if (keep) id += c;
        else if (!id.empty() && id.back() != '-') id += '-';
        if (id.size() >= 48) break;
    }
    while (!id.empty() && (id.back() == '-' || id.back() == '.')) id.pop_back();
    while (!id.empty() && !std::isalnum(static_cast<unsigned char>(id.front()))) id.erase(0, 1);
    return id;
}

// The mesh in the component's frame, at its box's centre. The model's vertices and the box are
// both in the model's frame, so the site's lift (zShift) moves the placement, never the mesh.
std::string objText(const ifc::ElementMesh& mesh, const Box& box, const std::string& label) {
    std::string out = fmt::format("# {} (rubicon import ifc): metres, Z up, the component's frame at its box's centre\n", label);
    for (const auto& v : mesh.vertices)
        out += fmt::format("v {} {} {}\n", number(v[0] - box.centre(0)), number(v[1] - box.centre(1)), number(v[2] - box.centre(2)));
    for (const auto& t : mesh.triangles) out += fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    return out;
}

struct Crane {
    std::string id = "crane-1";
    double x = 0.0, y = 0.0;
};

std::string relativeTo(const fs::path& file, const fs::path& folder) { return fs::relative(fs::weakly_canonical(file), folder).generic_string(); }

// The base plan the model's extent makes when none is given: the ground, a tower crane, no crew.
std::string defaultBase(const std::string& planName, const Box& site, const Crane& crane, double height, double jib, const fs::path& robot,
                        const fs::path& behaviour, const fs::path& planFolder) {
    return fmt::format(
        "plan: {}\n"
        "description: \"Imported from an IFC model by rubicon import ifc; the site and the crane derived from the model's extent "
        "(docs/import.md).\"\n"
        "site:\n  ground: {{size: [{}, {}], centre: [{}, {}]}}\n"
        "components: {{}}\n"
        "agents:\n  {}:\n    robot: {}\n    behaviour: {}\n    placement: \"translate({}, {}, 0)\"\n"
        "    configure: {{height: {} m, jib: {} m}}\n    initial: {{theta: 0, x: 10, z: {}}}\n"
        "tasks: []\n",
        planName, number(site.hi[0] - site.lo[0]), number(site.hi[1] - site.lo[1]), number(site.centre(0)), number(site.centre(1)), crane.id,
        relativeTo(robot, planFolder), relativeTo(behaviour, planFolder), number(crane.x), number(crane.y), number(height), number(jib),
        number(height - 5.0));
}

// Messages about the plan moved to the element each line came from.
Diagnostics located(const Diagnostics& found, const WrittenPlan& plan, const std::string& planPath) {
    Diagnostics out;
    for (const Diagnostic& diagnostic : found.all()) {
        Diagnostic moved = diagnostic;
        const auto line = diagnostic.where.line;
        if (diagnostic.where.source && diagnostic.where.source->path == planPath && line >= 1 && line <= plan.origins.size() &&
            plan.origins[line - 1].known()) {
            moved.where = plan.origins[line - 1];
            moved.message = fmt::format("{} (in the plan it makes, line {})", diagnostic.message, line);
        }
        if (moved.severity == Severity::error) out.error(moved.where, moved.message);
        else if (moved.severity == Severity::warning) out.warning(moved.where, moved.message);
        else out.note(moved.where, moved.message);
    }
    return out;
}

// The reader's message about the file, and the entity it is about: IFC++ names it in the text
// ("#318=IfcExtrudedAreaSolid: readEntityReference: object with id 999 not found") more often
// than it passes it.
std::pair<int, std::string> readerMessage(const ifc::Message& m) {
    std::string text = m.text;
    while (!text.empty() && (std::isspace(static_cast<unsigned char>(text.back())) != 0 || text.ends_with("\\n")))
        text.resize(text.ends_with("\\n") ? text.size() - 2 : text.size() - 1);
    int id = m.stepId;
    if (const std::size_t hash = text.find('#'); id == 0 && hash != std::string::npos) {
        for (std::size_t i = hash + 1; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])) && id < 100'000'000; ++i)
            id = id * 10 + (text[i] - '0');
    }
    return {id, text};
}

}  // namespace

std::string ifcMeshFolderName(const fs::path& plan) {
    std::string name = plan.filename().string();
    for (const char* suffix : {".yaml", ".yml", ".plan"})
        if (name.size() > std::string_view(suffix).size() && name.ends_with(suffix)) name.resize(name.size() - std::string_view(suffix).size());
    return name + ".meshes";
}

IfcImport importIfc(const IfcImportOptions& options, const StageMeshes& stage) {
    Diagnostics d;
    const std::shared_ptr<const SourceText> source = text::readSourceFile(options.model, d);
    if (!source) throw InputError(d);
    const std::string schema = ifc::checkStepFile(source, d);
    ifc::SideFile side;
    if (!options.site.empty()) side = ifc::readSideFile(options.site, d);
    if (d.hasErrors()) throw InputError(d);

    // The base plan is checked as a plan of its own first, so that its problems are told in it.
    std::optional<text::YamlFile> base;
    Crane crane;
    if (!options.base.empty()) {
        base = text::YamlFile::load(options.base, d);
        if (!base) throw InputError(d);
        const scenes::TaskPlan basePlan = scenes::loadTaskPlan(*base);
        for (const char* key : {"components", "tasks"})
            if (const YAML::Node value = base->root()[key]; value && value.size() > 0)
                d.error(base->locate(value), fmt::format("a base plan's {} are not imported: leave '{}' empty", key, key));
        if (base->root()["units"])
            d.error(base->locate(base->root()["units"]), "a base plan for `import ifc` may not change the units of bare numbers");
        if (basePlan.robots.empty()) d.error(base->locate(base->root()), "the base plan has no robot to set the pieces: give it a crane");
        else
            crane = {basePlan.robots.front().id, basePlan.robots.front().placement.translation().x(),
                     basePlan.robots.front().placement.translation().y()};
        if (side.crane) d.error(side.crane->where, "with --base the crane is the base plan's: leave 'crane' out of the side file");
        if (d.hasErrors()) throw InputError(d);
    }

    const std::unordered_map<int, SourceLocation> records = ifc::entityLocations(source);
    auto recordOf = [&](int id) {
        const auto it = records.find(id);
        return it != records.end() ? it->second : SourceLocation{source, 1, 1, 1};
    };
    const ifc::Model model = ifc::readModel(source->text);
    for (const ifc::Message& m : model.errors) {
        const auto [id, text] = readerMessage(m);
        d.error(recordOf(id), fmt::format("{}: {}", schema, text));
    }
    if (model.entities == 0) d.error(SourceLocation{source, 1, 1, 1}, "the file's DATA section has no entities");
    else if (!model.hasProject)
        d.error(SourceLocation{source, 1, 1, 1},
                "the model has no IfcProject: it is not a whole IFC model (its units and storeys hang from the project)");
    if (d.hasErrors()) throw InputError(d);

    IfcImport result;
    ifc::UnitSet set = ifc::liftUnits(model, side, records, options.allowPartial, d);
    if (d.hasErrors()) throw InputError(d);
    if (set.units.empty())
        throw InputError(SourceLocation{source, 1, 1, 1},
                         "the model has no lift units to import (walls, slabs, beams, columns, stairs, members, plates, "
                         "footings, element assemblies) of the kinds and storeys selected");
    result.warnings.append(d);

    // The site frame is the model's, lifted so that the lowest piece stands on the ground (z = 0).
    std::vector<Box> boxes(set.units.size());
    Box all;
    double reach = 0.0;
    for (std::size_t i = 0; i < set.units.size(); ++i) {
        for (const auto& v : set.units[i].body.vertices) boxes[i].add(v), all.add(v);
        reach = std::max(reach, std::hypot(boxes[i].half(0), boxes[i].half(1)));
    }
    const double zShift = -all.lo[2];
    if (!base) {
        crane.x = side.crane && side.crane->position ? side.crane->position->first : all.centre(0);
        crane.y = side.crane && side.crane->position ? side.crane->position->second : all.lo[1] - kCraneOffset;
    }
    std::array<double, 3> delivery{};
    if (side.delivery) {
        delivery = *side.delivery;
    } else {
        // Beyond the crane, away from the building, far enough that the largest piece clears the mast.
        double dx = crane.x - all.centre(0), dy = crane.y - all.centre(1);
        const double length = std::hypot(dx, dy);
        if (length < 1e-6) dx = 0.0, dy = -1.0;
        else dx /= length, dy /= length;
        delivery = {crane.x + dx * (reach + 6.0), crane.y + dy * (reach + 6.0), 0.0};
    }

    // The order: storey by storey, then by kind, then by the rule, GlobalIds breaking ties.
    const std::vector<std::string>& kinds = ifc::unitKinds();
    auto rank = [&](const std::string& kind) { return std::find(kinds.begin(), kinds.end(), kind) - kinds.begin(); };
    std::vector<std::size_t> order(set.units.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto key = [&](std::size_t i) {
        const double distance = std::hypot(boxes[i].centre(0) - crane.x, boxes[i].centre(1) - crane.y);
        const double mm = 1000.0;
        switch (side.order) {
            case ifc::OrderRule::farFirst: return std::pair{-std::round(distance * mm), 0.0};
            case ifc::OrderRule::nearFirst: return std::pair{std::round(distance * mm), 0.0};
            case ifc::OrderRule::xThenY: return std::pair{std::round(boxes[i].centre(0) * mm), std::round(boxes[i].centre(1) * mm)};
        }
        return std::pair{0.0, 0.0};
    };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const LiftUnit &ua = set.units[a], &ub = set.units[b];
        return std::tuple{ua.storey, rank(ua.kind), key(a), ua.element->globalId, ua.element->stepId} <
            std::tuple{ub.storey, rank(ub.kind), key(b), ub.element->globalId, ub.element->stepId};
    });

    // Ids: the element's name where it is unique, else the name and the GlobalId.
    std::map<std::string, std::size_t> nameCount;
    for (const LiftUnit& unit : set.units) ++nameCount[idFromText(unit.element->name)];
    ImportedRows rows;
    std::set<std::string> used;
    std::set<std::size_t> storeysUsed;
    double top = 0.0, farthest = std::hypot(delivery[0] - crane.x, delivery[1] - crane.y);
    const std::string fileName = options.model.filename().string();
    for (const std::size_t i : order) {
        const LiftUnit& unit = set.units[i];
        const ifc::Element& e = *unit.element;
        const Box& box = boxes[i];
        std::string id = idFromText(e.name);
        if (id.empty() || nameCount[id] > 1)
            id = (id.empty() ? unit.kind : id) + "-" + idFromText(e.globalId.empty() ? std::to_string(e.stepId) : e.globalId);
        for (std::size_t n = 2; used.contains(id); ++n) id = fmt::format("{}-{}", idFromText(e.name.empty() ? unit.kind : e.name), n);
        used.insert(id);

        ImportedRow row;
        row.row = rows.rows.size();
        row.where = recordOf(e.stepId);
        row.origins.fill(row.where);
        row.id = id;
        row.kind = unit.kind;
        row.task = "T-" + id;
        row.robot = crane.id;
        row.floor = static_cast<long long>(unit.storey);
        row.source = ElementSource{fileName, e.globalId, e.name, e.entity};
        const double volume = meshVolume(unit.body);
        if (e.weight && *e.weight > 0.0) {
            row.mass = *e.weight;
        } else {
            const auto match = ifc::densityOf(unit.materials, side.densities);
            if (!match)
                result.warnings.warning(
                    row.where,
                    fmt::format("{}: no material of a known density ({}); taken as {} kg/m3 (a side file's 'densities' "
                                "can name it)",
                                ifc::elementLabel(e), unit.materials.empty() ? std::string("it names none") : "'" + unit.materials.front() + "'",
                                ifc::kDefaultDensity));
            // A body inside out (its faces wound inward) has the same volume, negative.
            row.mass = (match ? match->density : ifc::kDefaultDensity) * std::abs(volume);
        }
        // Down to the plan's precision, 0.1 kg: a cast-in anchor or a bolt is lighter still, and a plan's mass is positive.
        row.mass = std::max(*row.mass, 0.1);
        const double cx = box.centre(0), cy = box.centre(1), cz = box.centre(2) + zShift;
        row.placement = fmt::format("translate({}, {}, {})", number(cx), number(cy), number(cz));
        // Turned for the slew: the crane's slew from the area to the place brings it there unturned.
        const double turn = std::atan2(delivery[1] - crane.y, delivery[0] - crane.x) - std::atan2(cy - crane.y, cx - crane.x);
        double degrees = std::remainder(turn * 180.0 / std::numbers::pi, 360.0);
        row.delivery = fmt::format("translate({}, {}, {}) * rotate_z({})", number(delivery[0]), number(delivery[1]),
                                   number(delivery[2] + kBearerHeight + box.half(2)), decimalText(std::round(degrees * 100.0) / 100.0, 2));
        row.hold = fmt::format("translate(0, 0, {})", number(box.half(2)));
        row.mesh = ifcMeshFolderName(options.output) + "/" + id + ".obj";
        result.meshes.push_back({id + ".obj", objText(unit.body, box, ifc::elementLabel(e))});
        ++result.unitsByKind[unit.kind];
        storeysUsed.insert(unit.storey);
        top = std::max(top, box.hi[2] + zShift);
        farthest = std::max(farthest, std::hypot(cx - crane.x, cy - crane.y) + reach);
        rows.rows.push_back(std::move(row));
    }
    result.storeys = storeysUsed.size();
    result.meshFolder = ifcMeshFolderName(options.output);

    // Predecessors: each (storey, kind) group comes after the group before it. Its first unit
    // waits for every unit of that group, its others for its first: one link a unit, about.
    std::size_t groupStart = 0, previousStart = 0;
    for (std::size_t r = 0; r < rows.rows.size(); ++r) {
        const LiftUnit& u = set.units[order[r]];
        if (r > 0) {
            const LiftUnit& before = set.units[order[r - 1]];
            if (before.storey != u.storey || before.kind != u.kind) previousStart = groupStart, groupStart = r;
        }
        if (r == groupStart && r > 0)
            for (std::size_t p = previousStart; p < r; ++p) rows.rows[r].after.push_back(Predecessor{p});
        else if (r > groupStart) rows.rows[r].after.push_back(Predecessor{groupStart});
    }

    PlanSources sources;
    const fs::path planFolder = fs::weakly_canonical(fs::absolute(options.output).parent_path());
    sources.planFolder = planFolder;
    sources.tableFolder = planFolder;
    sources.baseFolder = base ? fs::weakly_canonical(fs::absolute(options.base).parent_path()) : planFolder;
    sources.tableName = fileName;
    sources.baseName = base ? options.base.filename().string() : std::string("its extent");
    if (!base) {
        Box site = all;
        site.lo[2] = site.hi[2] = 0.0;
        site.add({crane.x - 10.0, crane.y - 10.0, 0.0}), site.add({crane.x + 10.0, crane.y + 10.0, 0.0});
        site.add({delivery[0] - reach - 5.0, delivery[1] - reach - 5.0, 0.0}), site.add({delivery[0] + reach + 5.0, delivery[1] + reach + 5.0, 0.0});
        const double height = std::clamp(std::ceil(top + 15.0), 20.0, 90.0), jib = std::clamp(std::ceil(farthest + 2.0), 30.0, 50.0);
        const fs::path robot = side.crane && side.crane->robot ? *side.crane->robot : options.shippedData / "robots/tower-crane.robot.yaml";
        const fs::path behaviour =
            side.crane && side.crane->behaviour ? *side.crane->behaviour : options.shippedData / "behaviours/tower-crane.site.motion";
        const double h = side.crane && side.crane->height ? *side.crane->height : height;
        const double j = side.crane && side.crane->jib ? *side.crane->jib : jib;
        std::string planName = idFromText(options.model.stem().string());
        if (planName.empty()) planName = "imported";
        const std::string text = defaultBase(planName, site, crane, h, j, robot, behaviour, planFolder);
        Diagnostics syntax;
        base = text::YamlFile::parse(std::make_shared<const SourceText>(SourceText{"(the site made from the model)", text}), syntax);
        if (!base) throw InputError(syntax);
    }
    sources.base = &*base;

    // Checked as `rubicon validate` would check it, its meshes read where they are staged.
    const fs::path staged = stage(result.meshes);
    ImportedRows checkRows = rows;
    for (ImportedRow& row : checkRows.rows) row.mesh = (staged / (row.id + ".obj")).string();
    const WrittenPlan checked = writePlan(sources, checkRows);
    const std::string planPath = (planFolder / options.output.filename()).string();
    const auto planSource = std::make_shared<const SourceText>(SourceText{planPath, checked.text});
    try {
        Diagnostics syntax;
        const std::optional<text::YamlFile> file = text::YamlFile::parse(planSource, syntax);
        if (!file) throw InputError(syntax);
        result.warnings.append(located(scenes::loadTaskPlan(*file).warnings, checked, planPath));
    } catch (const InputError& e) {
        throw InputError(located(e.diagnostics(), checked, planPath));
    }

    WrittenPlan written = writePlan(sources, rows);
    const std::size_t firstLine = written.text.find('\n');
    result.plan = fmt::format("{} from {} ({}) and {} (docs/import.md)", kImportedIfcPlanHeading, fileName, schema, sources.baseName) +
        written.text.substr(firstLine);
    return result;
}

}  // namespace rubicon::interchange
