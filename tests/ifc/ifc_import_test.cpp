// `rubicon import ifc` (docs/import.md, "IFC"): the small models of tests/data/ifc (one element of
// each kind, with known sizes, placements and materials), the ISO wall example, the buildingSMART
// Duplex (a real model nobody here wrote), and every kind of bad input.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "ifc_model.hpp"
#include "rubicon/interchange/ifc_import.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "test_support.hpp"

using namespace rubicon;
using namespace rubicon::interchange;
namespace fs = std::filesystem;

namespace {

fs::path data(const std::string& name) { return test::sourceRoot() / "tests/data/ifc" / name; }

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Imported {
    IfcImport result;
    fs::path folder, plan;
};

// Imports into a fresh folder, the meshes written where the plan's check and a later load read them.
Imported importModel(const fs::path& model, const std::string& side = "", bool allowPartial = false, const fs::path& base = {}) {
    Imported out;
    out.folder = test::temporaryFolder();
    IfcImportOptions options;
    options.model = model;
    options.output = out.plan = out.folder / "model.plan.yaml";
    options.shippedData = test::sourceRoot();
    options.allowPartial = allowPartial;
    options.base = base;
    if (!side.empty()) options.site = test::writeFile("side.yaml", side);
    const fs::path meshes = out.folder / ifcMeshFolderName(options.output);
    out.result = importIfc(options, [&](const std::vector<IfcMeshFile>& files) {
        fs::create_directories(meshes);
        for (const IfcMeshFile& f : files) std::ofstream(meshes / f.name, std::ios::binary) << f.text;
        return meshes;
    });
    std::ofstream(out.plan, std::ios::binary) << out.result.plan;
    return out;
}

std::string importErrors(const fs::path& model, const std::string& side = "") {
    try {
        importModel(model, side);
    } catch (const InputError& e) {
        return e.diagnostics().formatAll();
    }
    return "(no error)";
}

fs::path writeModel(const std::string& name, const std::string& text) { return test::writeFile(name, text); }

struct MeshFigures {
    double volume = 0.0;
    std::array<double, 3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
};

MeshFigures figuresOf(const std::string& obj) {
    MeshFigures m;
    std::vector<std::array<double, 3>> v;
    std::istringstream in(obj);
    std::string word;
    for (std::string line; std::getline(in, line);) {
        std::istringstream l(line);
        word.clear();
        l >> word;
        if (word == "v") {
            std::array<double, 3> p{};
            l >> p[0] >> p[1] >> p[2];
            v.push_back(p);
            for (int i = 0; i < 3; ++i) m.lo[i] = std::min(m.lo[i], p[i]), m.hi[i] = std::max(m.hi[i], p[i]);
        } else if (word == "f") {
            std::size_t a = 0, b = 0, c = 0;
            l >> a >> b >> c;
            const auto &p = v[a - 1], &q = v[b - 1], &r = v[c - 1];
            m.volume += (p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0]) + p[2] * (q[0] * r[1] - q[1] * r[0])) / 6.0;
        }
    }
    return m;
}

const IfcMeshFile& meshOf(const IfcImport& r, const std::string& id) {
    for (const IfcMeshFile& f : r.meshes)
        if (f.name == id + ".obj") return f;
    throw std::runtime_error("no mesh " + id);
}

std::string kindsText() { return slurp(data("kinds.ifc")); }

}  // namespace

TEST(IfcImport, EachKindIsOneLiftUnitWithItsSizeMassAndPlacement) {
    const Imported imported = importModel(data("kinds.ifc"));
    const IfcImport& r = imported.result;
    const std::map<std::string, std::size_t> kinds = {{"assembly", 1}, {"beam", 1}, {"column", 1}, {"footing", 1},
                                                      {"member", 1},   {"slab", 1}, {"stair", 1},  {"wall", 1}};
    EXPECT_EQ(r.unitsByKind, kinds);  // the door is not lifted; the stair's flight and the truss's plates are parts
    EXPECT_EQ(r.storeys, 2u);

    const scenes::TaskPlan plan = scenes::loadTaskPlan(imported.plan);
    std::map<std::string, const scenes::ComponentSpec*> byId;
    for (const auto& c : plan.components) byId[c.id] = &c;
    ASSERT_EQ(byId.size(), 8u);
    // The lowest point (the footing's underside, z = -0.5 m) is put on the ground: every z is 0.5 m up.
    struct Expected {
        std::string id;
        double mass, x, y, z, sx, sy, sz;
    };
    for (const Expected& e : std::vector<Expected>{{"F1", 0.5 * 2400, 0, 0, 0.25, 1, 1, 0.5},    // concrete
                                                   {"C1", 0.48 * 2400, 0, 0, 2.0, 0.4, 0.4, 3},  // concrete
                                                   {"W1", 3.0 * 1900, 3, 0, 2.0, 0.2, 5, 3},  // "Masonry - Brick": turned 90 degrees by its placement
                                                   {"B1", 0.75 * 7850, 0, 2.5, 3.25, 5, 0.3, 0.5},    // S355 steel
                                                   {"ST1", 4.5 * 2400, -3, 0, 1.25, 1, 3, 1.5},       // its flight
                                                   {"S1", 12000, 1, 1, 3.6, 6, 4, 0.2},               // its IfcQuantityWeight, not 4.8 m3 x 2400
                                                   {"A1", 0.4 * 500, 0, -2.75, 4.0, 2, 0.6, 1},       // two glulam plates
                                                   {"M1", 0.02 * 2400, -1, -1, 4.5, 0.1, 0.1, 2}}) {  // an unknown material: the default
        SCOPED_TRACE(e.id);
        ASSERT_TRUE(byId.contains(e.id));
        const scenes::ComponentSpec& c = *byId[e.id];
        EXPECT_NEAR(c.mass, e.mass, 0.1);
        EXPECT_NEAR(c.placement.translation().x(), e.x, 1e-4);
        EXPECT_NEAR(c.placement.translation().y(), e.y, 1e-4);
        EXPECT_NEAR(c.placement.translation().z(), e.z, 1e-4);
        EXPECT_NEAR(c.hold.translation().z(), e.sz / 2, 1e-4);  // the top of its box
        const MeshFigures m = figuresOf(meshOf(r, e.id).text);
        EXPECT_NEAR(m.hi[0] - m.lo[0], e.sx, 1e-4);
        EXPECT_NEAR(m.hi[1] - m.lo[1], e.sy, 1e-4);
        EXPECT_NEAR(m.hi[2] - m.lo[2], e.sz, 1e-4);
        EXPECT_NEAR(m.hi[0] + m.lo[0], 0.0, 1e-4);  // the frame at the box's centre
        EXPECT_NEAR(m.volume, e.id == "A1" ? 0.4 : e.sx * e.sy * e.sz, 1e-6);
    }
    EXPECT_EQ(byId["W1"]->source.globalId, "0000000000000000000138");
    EXPECT_EQ(byId["W1"]->source.name, "W1");
    EXPECT_EQ(byId["W1"]->source.entity, "IfcWall");
    EXPECT_EQ(byId["W1"]->source.file, "kinds.ifc");
    EXPECT_NE(r.warnings.formatAll().find("'M1': no material of a known density ('Unobtainium')"), std::string::npos) << r.warnings.formatAll();
}

TEST(IfcImport, TheOrderIsStoreyByStoreyThenByKindEachGroupAfterTheOneBefore) {
    const Imported imported = importModel(data("kinds.ifc"));
    const scenes::TaskPlan plan = scenes::loadTaskPlan(imported.plan);
    std::vector<std::string> order;
    for (const auto& t : plan.tasks) order.push_back(plan.components[t.component].id);
    EXPECT_EQ(order, (std::vector<std::string>{"F1", "C1", "W1", "B1", "ST1", "M1", "A1", "S1"}));
    const std::string& text = imported.result.plan;
    EXPECT_NE(text.find("  - id: T-M1\n    component: M1\n    robot: crane-1\n    after: [T-ST1]\n"), std::string::npos) << text;
}

TEST(IfcImport, WithinAKindFarthestFromTheCraneFirstOrAsTheSideFileSays) {
    // The Duplex's eight beams, the crane where the side file puts it.
    for (const std::string rule : {"far_first", "near_first"}) {
        const Imported imported =
            importModel(data("duplex.ifc"), fmt::format("crane: {{position: [-5 m, -20 m]}}\ninclude: [beam]\norder: {}\n", rule), true);
        const scenes::TaskPlan plan = scenes::loadTaskPlan(imported.plan);
        ASSERT_EQ(plan.tasks.size(), 8u);
        EXPECT_NEAR(plan.robots.front().placement.translation().x(), -5.0, 1e-9);
        std::vector<std::pair<std::size_t, double>> distances;  // (storey's order, distance)
        for (const auto& t : plan.tasks) {
            const auto& p = plan.components[t.component].placement.translation();
            distances.emplace_back(0, std::hypot(p.x() + 5.0, p.y() + 20.0));
        }
        // The beams are on two storeys; within each run of one storey the distance is monotone.
        std::size_t breaks = 0;
        for (std::size_t i = 1; i < distances.size(); ++i) {
            const bool ordered =
                rule == "far_first" ? distances[i].second <= distances[i - 1].second + 1e-3 : distances[i].second >= distances[i - 1].second - 1e-3;
            if (!ordered) ++breaks;
        }
        EXPECT_LE(breaks, 1u) << rule;  // at most where the storey changes
    }
}

TEST(IfcImport, TheSideFileOverridesDeliveryCraneDensitiesAndFilters) {
    const Imported imported = importModel(data("kinds.ifc"),
                                          "delivery: {x: 10 m, y: -20 m, z: 1.2 m}\n"
                                          "crane: {position: [5, -10], height: 40 m, jib: 45 m}\n"
                                          "densities: {unobtainium: 1000 kg/m3, concrete: 2.5 t/m3}\n"
                                          "storeys: [First]\n"
                                          "exclude: [slab]\n");
    const scenes::TaskPlan plan = scenes::loadTaskPlan(imported.plan);
    std::map<std::string, const scenes::ComponentSpec*> byId;
    for (const auto& c : plan.components) byId[c.id] = &c;
    EXPECT_EQ(byId.size(), 2u);  // M1 and A1: the slab excluded, the ground storey not chosen
    ASSERT_TRUE(byId.contains("M1"));
    EXPECT_NEAR(byId["M1"]->mass, 0.02 * 1000, 1e-6);
    EXPECT_NEAR(byId["M1"]->delivery.translation().x(), 10.0, 1e-9);
    EXPECT_NEAR(byId["M1"]->delivery.translation().z(), 1.2 + 0.1 + 1.0, 1e-9);  // on bearers, its centre half its height up
    EXPECT_NEAR(plan.robots.front().placement.translation().y(), -10.0, 1e-9);
    EXPECT_EQ(imported.result.warnings.formatAll().find("Unobtainium"), std::string::npos);
}

TEST(IfcImport, ABasePlanGivesTheSiteAndTheCrane) {
    const fs::path base = test::sourceRoot() / "scenes/import-example/base.plan.yaml";
    const Imported imported = importModel(data("kinds.ifc"), "", false, base);
    const scenes::TaskPlan plan = scenes::loadTaskPlan(imported.plan);
    const scenes::TaskPlan basePlan = scenes::loadTaskPlan(base);
    ASSERT_EQ(plan.robots.size(), 1u);
    EXPECT_EQ(plan.robots[0].id, "crane-1");
    EXPECT_TRUE(plan.robots[0].placement.isApprox(basePlan.robots[0].placement));
    EXPECT_EQ(plan.crews.size(), 1u);  // the base's crew, which no task of the model needs
    EXPECT_EQ(plan.site.size(), basePlan.site.size());
    EXPECT_EQ(plan.components.size(), 8u);
    // A crane in the side file as well is an error: the base plan's is the crane.
    try {
        importModel(data("kinds.ifc"), "crane: {jib: 40 m}\n", false, base);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.diagnostics().formatAll().find("side.yaml:1:8: error: with --base the crane is the base plan's"), std::string::npos)
            << e.diagnostics().formatAll();
    }
}

TEST(IfcImport, TheSameModelGivesTheSameBytes) {
    const Imported a = importModel(data("kinds.ifc")), b = importModel(data("kinds.ifc"));
    EXPECT_EQ(a.result.plan, b.result.plan);
    ASSERT_EQ(a.result.meshes.size(), b.result.meshes.size());
    for (std::size_t i = 0; i < a.result.meshes.size(); ++i) EXPECT_EQ(a.result.meshes[i].text, b.result.meshes[i].text);
}

TEST(IfcImport, TheIsoWallExampleIsOneBrickWallOfKnownVolume) {
    const Imported imported = importModel(data("wall-standard-case.ifc"));
    ASSERT_EQ(imported.result.meshes.size(), 1u);
    EXPECT_NEAR(figuresOf(imported.result.meshes[0].text).volume, 5.0 * 0.27 * 2.0, 1e-6);
    const scenes::TaskPlan plan = scenes::loadTaskPlan(imported.plan);
    ASSERT_EQ(plan.components.size(), 1u);
    EXPECT_EQ(plan.components[0].source.globalId, "0czCsOQ5z4dg8QGBRFInu2");
    EXPECT_NEAR(plan.components[0].mass, 2.7 * 1900, 0.1);  // its first layer, "Masonry - Brick - Brown"
    // The wall runs along x from 0 to 5 m, 0.27 m thick; the millimetre file is read in metres.
    EXPECT_NEAR(plan.components[0].placement.translation().x(), 2.5, 1e-4);
    EXPECT_NEAR(plan.components[0].placement.translation().y(), 0.135, 1e-4);
}

TEST(IfcImport, TheDuplexModelsElementsStoreysAndVolumes) {
    // buildingSMART's Duplex (Revit 2011, IFC2x3): one party wall is surfaces only.
    EXPECT_NE(importErrors(data("duplex.ifc"))
                  .find("#5399 IfcWall 2O2Fr$t4X7Zf8NOew3FKau 'Basic Wall:Party Wall - CMU Residential Unit Dimising "
                        "Wall:143239': its body is not a closed solid"),
              std::string::npos);
    const Imported imported = importModel(data("duplex.ifc"), "", /*allowPartial=*/true);
    const std::map<std::string, std::size_t> kinds = {{"beam", 8}, {"footing", 7}, {"slab", 21}, {"stair", 2}, {"wall", 56}};
    EXPECT_EQ(imported.result.unitsByKind, kinds);
    EXPECT_EQ(imported.result.storeys, 4u);
    EXPECT_NE(imported.result.warnings.formatAll().find("2O2Fr$t4X7Zf8NOew3FKau"), std::string::npos);

    const ifc::Model model = ifc::readModel(slurp(data("duplex.ifc")));
    std::map<std::string, double> storeys;
    for (const ifc::Storey& s : model.storeys) storeys[s.name] = s.elevation;
    EXPECT_EQ(storeys.size(), 4u);
    EXPECT_NEAR(storeys["T/FDN"], -1.25, 1e-9);
    EXPECT_NEAR(storeys["Level 2"], 3.1, 1e-9);
    EXPECT_NEAR(storeys["Roof"], 6.0, 1e-9);
    // The Duplex has no IfcElementQuantity of its elements' volumes: its footings' names give their
    // section ("Bearing Footing - 900 x 300"), so each one's volume is 0.9 m x 0.3 m times its length.
    int footings = 0;
    for (const ifc::Element& e : model.elements) {
        if (e.entity != "IfcFooting") continue;
        ++footings;
        MeshFigures m;
        for (const auto& v : e.body.vertices)
            for (int i = 0; i < 3; ++i) m.lo[i] = std::min(m.lo[i], v[i]), m.hi[i] = std::max(m.hi[i], v[i]);
        std::string obj;
        for (const auto& v : e.body.vertices) obj += fmt::format("v {} {} {}\n", v[0], v[1], v[2]);
        for (const auto& t : e.body.triangles) obj += fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
        const double length = std::max(m.hi[0] - m.lo[0], m.hi[1] - m.lo[1]);
        EXPECT_NEAR(m.hi[2] - m.lo[2], 0.3, 1e-6) << e.name;
        EXPECT_NEAR(figuresOf(obj).volume, 0.9 * 0.3 * length, 0.9 * 0.3 * length * 0.02) << e.name;
    }
    EXPECT_EQ(footings, 7);

    // The model's lowest point is 1.55 m below its origin, so the site is lifted to stand it on the
    // ground: that moves each placement, never a mesh in its component's frame (at its box's centre).
    ASSERT_EQ(imported.result.meshes.size(), 94u);
    for (const IfcMeshFile& mesh : imported.result.meshes) {
        const MeshFigures m = figuresOf(mesh.text);
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(m.lo[i] + m.hi[i], 0.0, 1e-3) << mesh.name << " is off its frame's centre along "
                                                      << "xyz"[i];
    }
}

TEST(IfcImport, ADuplexSubsetSimulatesWithNothingRejected) {
    // The whole Duplex is a cast-in-place house: its slabs and brick walls weigh up to 146 t, past
    // any tower crane; its beams and stairs are pieces a crane sets.
    const Imported imported = importModel(data("duplex.ifc"), "include: [beam, stair]\n", /*allowPartial=*/true);
    const scenes::TaskPlan plan = scenes::loadTaskPlan(imported.plan);
    EXPECT_EQ(plan.tasks.size(), 10u);
    const scenes::SimulationResult run = scenes::simulate(plan);
    EXPECT_EQ(run.rejected, 0u);
}

TEST(IfcImport, BadFilesAreLocatedErrors) {
    const std::string kinds = kindsText();
    EXPECT_NE(importErrors(writeModel("empty.ifc", "")).find("empty.ifc:1:1: error: the file is empty"), std::string::npos);
    EXPECT_NE(importErrors(writeModel("cut.ifc", kinds.substr(0, kinds.size() / 2))).find("error: the file is cut short"), std::string::npos);
    std::string x3 = kinds;
    x3.replace(x3.find("('IFC4')"), 8, "('IFC4X3')");
    EXPECT_NE(importErrors(writeModel("x3.ifc", x3)).find("x3.ifc:5:15: error: the schema IFC4X3 is not read"), std::string::npos)
        << importErrors(writeModel("x3.ifc", x3));
    std::string unknown = kinds;
    unknown.replace(unknown.find("('IFC4')"), 8, "('CIS2')");
    EXPECT_NE(importErrors(writeModel("cis.ifc", unknown)).find("error: unknown schema 'CIS2'"), std::string::npos);
    std::string noProject = kinds;
    const std::size_t project = noProject.find("#1=IFCPROJECT");
    noProject.erase(project, noProject.find('\n', project) - project + 1);
    EXPECT_NE(importErrors(writeModel("np.ifc", noProject)).find("error: the model has no IfcProject"), std::string::npos);
    EXPECT_NE(importErrors(writeModel("text.ifc", "hello\n")).find("error: not an IFC file"), std::string::npos);
    // A reference to an entity the file does not have: at the record that makes it.
    std::string dangling = kinds;
    const std::size_t solid = dangling.find("IFCEXTRUDEDAREASOLID(#");
    dangling.replace(solid + 21, dangling.find(',', solid) - solid - 21, "#99999");
    const std::string line = std::to_string(std::count(dangling.begin(), dangling.begin() + static_cast<std::ptrdiff_t>(solid), '\n') + 1);
    EXPECT_NE(importErrors(writeModel("dangling.ifc", dangling)).find("dangling.ifc:" + line + ":1: error: IFC4: #"), std::string::npos)
        << importErrors(writeModel("dangling.ifc", dangling));
}

TEST(IfcImport, AnElementThatIsNotASolidIsAnErrorOrWithAllowPartialLeftOut) {
    const std::string errors = importErrors(data("open-surface.ifc"));
    EXPECT_NE(errors.find("open-surface.ifc:"), std::string::npos) << errors;
    EXPECT_NE(errors.find("open-surface.ifc:38:1: error: #116 IfcSlab 0000000000000000000116 'Open slab': its body is not a closed solid"),
              std::string::npos)
        << errors;
    const Imported partial = importModel(data("open-surface.ifc"), "", /*allowPartial=*/true);
    EXPECT_EQ(partial.result.unitsByKind, (std::map<std::string, std::size_t>{{"wall", 1}}));
    EXPECT_NE(partial.result.warnings.formatAll().find("'Open slab'"), std::string::npos);
}

TEST(IfcImport, SideFileMistakesAreLocatedInIt) {
    EXPECT_NE(importErrors(data("kinds.ifc"), "include: [walls]\n").find("side.yaml:1:11: error: 'include': 'walls' is not a kind of lift unit"),
              std::string::npos)
        << importErrors(data("kinds.ifc"), "include: [walls]\n");
    EXPECT_NE(importErrors(data("kinds.ifc"), "storeys: [Attic]\n").find("the model has no storey 'Attic'; its storeys are 'Ground', 'First'"),
              std::string::npos);
    EXPECT_NE(importErrors(data("kinds.ifc"), "order: random\n").find("'order' is far_first, near_first or x_then_y"), std::string::npos);
    EXPECT_NE(importErrors(data("kinds.ifc"), "colour: red\n").find("side.yaml:1:1: error"), std::string::npos);
}
