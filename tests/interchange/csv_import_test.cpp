// Rows of a components table as components and tasks (units, order, predecessors, errors), and
// the whole import: the shipped example round trip, CSV -> plan -> simulate.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "import_files.hpp"
#include "rubicon/interchange/component_rows.hpp"
#include "rubicon/interchange/csv_import.hpp"
#include "rubicon/interchange/csv_reader.hpp"
#include "rubicon/interchange/plan_writer.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "test_support.hpp"

using namespace rubicon;
using namespace rubicon::interchange;
namespace fs = std::filesystem;

namespace {

interchange::RowContext context() {
    RowContext c;
    c.robots = {{"crane-1", 0.0, 0.0}};
    c.crews = {"crew-a"};
    c.areas = {{"truck", 0.0, -20.0, 1.2, std::nullopt, {}}, {"bay", 10.0, 0.0, 0.0, 0.0, {}}};
    return c;
}

ImportedRows rows(const std::string& csv, Diagnostics& d, const RowContext& c = context()) {
    const CsvTable table = readCsv(std::make_shared<const SourceText>(SourceText{"c.csv", csv}), d);
    return readComponentRows(table, c, d);
}

std::string errorsOf(const std::string& csv) {
    Diagnostics d;
    rows(csv, d);
    return d.formatAll();
}

// The rows a row's lift comes after (each predecessor's lift).
std::vector<std::size_t> liftsBefore(const ImportedRow& row) {
    std::vector<std::size_t> out;
    for (const Predecessor& p : row.after) {
        EXPECT_EQ(p.role, TaskRole::lift);
        out.push_back(p.row);
    }
    return out;
}

const std::string kHeader = "id,kind,floor,size_x_mm,size_y_mm,size_z_mm,mass_kg,x_mm,y_mm,z_mm,yaw_deg,delivery,connect_s,after\n";

TEST(ComponentRows, UnitsInTheHeaderAreConvertedToSi) {
    Diagnostics d;
    const auto r = rows(kHeader + "A,wall_panel,1,3000,180,2700,2400,1500,90,1550,90,bay,180,\n", d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    ASSERT_EQ(r.rows.size(), 1u);
    const ImportedRow& a = r.rows[0];
    EXPECT_EQ((*a.box)[0], 3.0);
    EXPECT_NEAR(*a.mass, 2400.0, 1e-9);
    EXPECT_EQ(a.placement, "translate(1.5, 0.09, 1.55) * rotate_z(90)");
    EXPECT_EQ(a.delivery, "translate(10, 0, 1.35)") << "a box stands on the area's surface";
    EXPECT_EQ(a.hold, "translate(0, 0, 1.35)") << "lifted by anchors in its top face";
    EXPECT_EQ(a.connect, 180.0);
    EXPECT_EQ(a.task, "T-A");
    EXPECT_EQ(a.robot, "crane-1") << "the base plan's only robot";
    EXPECT_EQ(a.crew, "crew-a") << "the base plan's only crew";
    EXPECT_EQ(durationText(a.connect), "3 min");
    EXPECT_EQ(durationText(90.0), "90 s");
    EXPECT_EQ(massText(*a.mass), "2.4 t");
}

TEST(ComponentRows, BareColumnsTakeTheUnitsStatedOnce) {
    RowContext c = context();
    c.units = parseUnitList("mm, t, min");
    Diagnostics d;
    const auto r = rows("id,kind,floor,size_x,size_y,size_z,mass,x,y,z,delivery,connect\nA,w,0,1000,200,500,1.5,2000,0,250,bay,2\n", d, c);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    EXPECT_EQ((*r.rows[0].box)[2], 0.5);
    EXPECT_EQ(*r.rows[0].mass, 1500.0);
    EXPECT_EQ(r.rows[0].connect, 120.0);
    EXPECT_THROW(parseUnitList("mm,furlong"), std::invalid_argument);
}

TEST(ComponentRows, AnAreaWithoutAHeadingTurnsTheLoadForTheSlew) {
    Diagnostics d;
    // The crane at the origin slews from the truck (bearing -90) to the place (bearing 0): the
    // load turns with the jib by +90, so it lies on the truck turned back by 90.
    const auto r = rows(kHeader + "A,w,1,3000,180,2700,2400,10000,0,1550,0,truck,,\n", d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    EXPECT_EQ(r.rows[0].delivery, "translate(0, -20, 2.55) * rotate_z(-90)");
}

TEST(ComponentRows, FloorsGoUpInOrderAndEachComesAfterTheFloorBelow) {
    Diagnostics d;
    const auto r = rows(kHeader +
                            "U1,w,2,1000,1000,1000,100,0,0,0,0,bay,,\n"
                            "L1,w,1,1000,1000,1000,100,0,0,0,0,bay,,\n"
                            "U2,w,2,1000,1000,1000,100,0,0,0,0,bay,,L2\n"
                            "L2,w,1,1000,1000,1000,100,0,0,0,0,bay,,\n"
                            "U3,w,2,1000,1000,1000,100,0,0,0,0,bay,,\n",
                        d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    std::vector<std::string> order;
    for (const ImportedRow& row : r.rows) order.push_back(row.id);
    EXPECT_EQ(order, (std::vector<std::string>{"L1", "L2", "U1", "U2", "U3"}));
    EXPECT_TRUE(r.rows[0].after.empty());
    EXPECT_TRUE(r.rows[1].after.empty()) << "the lowest floor has no floor below";
    EXPECT_EQ(liftsBefore(r.rows[2]), (std::vector<std::size_t>{0, 1})) << "U1, the floor's first that names none: after every row of floor 1";
    EXPECT_EQ(liftsBefore(r.rows[3]), (std::vector<std::size_t>{1})) << "U2 names its own";
    EXPECT_EQ(liftsBefore(r.rows[4]), (std::vector<std::size_t>{2})) << "U3 names none: after the floor's first, U1 (so after floor 1 too)";
}

TEST(ComponentRows, BadRowsAreLocatedAtTheirCell) {
    EXPECT_NE(
        errorsOf(kHeader + "A,w,1,1000,1000,1000,heavy,0,0,0,0,bay,,\n").find("c.csv:2:22: error: row 2, column 'mass': 'heavy' is not a number"),
        std::string::npos);
    EXPECT_NE(errorsOf(kHeader + "A,w,1,1,1,1,1,0,0,0,0,bay,,\nA,w,1,1,1,1,1,5,0,0,0,bay,,\n")
                  .find("c.csv:3:1: error: row 3: duplicate component id 'A' (row 2 has it already)"),
              std::string::npos);
    EXPECT_NE(
        errorsOf(kHeader + "A,w,1,1,1,1,1,0,0,0,0,bay,,\"B; Z\"\n").find("c.csv:2:29: error: row 2, column 'after': unknown component or task 'B'"),
        std::string::npos)
        << errorsOf(kHeader + "A,w,1,1,1,1,1,0,0,0,0,bay,,\"B; Z\"\n");
    const std::string cycle = errorsOf(kHeader + "A,w,1,1,1,1,1,0,0,0,0,bay,,B\nB,w,1,1,1,1,1,0,0,0,0,bay,,A\n");
    EXPECT_NE(
        cycle.find(
            "c.csv:3:28: error: row 3, column 'after': a cycle of predecessors: 'A' (row 2), which comes after 'B' (row 3), which comes after 'A'"),
        std::string::npos)
        << cycle;
    EXPECT_NE(errorsOf(kHeader + "A,w,1,1,1,1,1,0,0,0,0,dock,,\n").find("row 2, column 'delivery': unknown delivery area 'dock'"), std::string::npos);
    EXPECT_NE(errorsOf("id,kind,floor,size_x_kg,size_y,size_z,mass,x,y,z,delivery\n")
                  .find("c.csv:1:15: error: the unit 'kg' is a mass, but column 'size_x' holds a length"),
              std::string::npos);
    EXPECT_NE(errorsOf("id,kind,floor,size_x,size_y,size_z,x,y,z,delivery\n")
                  .find("c.csv:1:1: error: a column is missing: the header names none for the mass"),
              std::string::npos);
    EXPECT_NE(
        errorsOf("id,kind,flor,size_x,size_y,size_z,mass,x,y,z,delivery\n").find("c.csv:1:9: error: unknown column 'flor'; did you mean 'floor'?"),
        std::string::npos);
}

using test::fileText;

CsvImportOptions example(const fs::path& output) {
    const fs::path folder = test::sourceRoot() / "scenes" / "import-example";
    return {folder / "components.csv", folder / "base.plan.yaml", folder / "delivery-areas.csv", output, ""};
}

// The shipped plan is what the import writes from the shipped table, byte for byte (and twice
// the same), and it is built with nothing rejected.
TEST(CsvImport, TheShippedExampleRoundTripsToAPlanThatIsBuilt) {
    const fs::path shipped = test::sourceRoot() / "scenes" / "import-example" / "building.plan.yaml";
    const CsvImport first = importCsv(example(shipped));
    EXPECT_EQ(first.plan, importCsv(example(shipped)).plan);
    EXPECT_EQ(first.plan, fileText(shipped)) << "regenerate scenes/import-example/building.plan.yaml (docs/import.md)";
    EXPECT_EQ(first.components, 28u);
    EXPECT_EQ(first.floors, 4u);
    const scenes::TaskPlan plan = scenes::loadTaskPlan(shipped);
    EXPECT_EQ(plan.tasks.size(), 32u) << "28 lifts, and the grouting of each floor's slab joints";
    const scenes::SimulationResult result = scenes::simulate(plan);
    EXPECT_EQ(result.rejected, 0u);
}

fs::path baseIn(const fs::path& folder) { return test::exampleBaseIn(folder); }

// A mesh is named from the table's folder; the plan names it from its own.
TEST(CsvImport, AMeshIsNamedRelativeToThePlan) {
    const fs::path folder = test::temporaryFolder();
    fs::create_directories(folder / "meshes");
    fs::create_directories(folder / "plans");  // as the command makes it before the import
    fs::copy_file(test::sourceRoot() / "tests" / "data" / "meshes" / "l-shape.obj", folder / "meshes" / "l-shape.obj");
    std::ofstream(folder / "c.csv")
        << "id,kind,floor,mesh,density_t_m3,x,y,z,delivery\nL,bracket,1,meshes/l-shape.obj,7.85,10,0,1,\"translate(3, -20, 2)\"\n";
    const CsvImport imported = importCsv({folder / "c.csv", baseIn(folder), {}, folder / "plans" / "out.plan.yaml", ""});
    EXPECT_NE(imported.plan.find("    mesh: {file: \"../meshes/l-shape.obj\"}\n    density: 7850 kg/m3\n"), std::string::npos) << imported.plan;
    EXPECT_EQ(imported.plan.find("hold:"), std::string::npos) << "a mesh is held at its frame";
}

// A problem only the plan loader finds (a bad transform in a cell) is told at the table's cell.
TEST(CsvImport, AProblemInTheWrittenPlanIsToldAtItsCell) {
    const fs::path folder = test::temporaryFolder();
    const fs::path base = baseIn(folder);
    std::ofstream(folder / "c.csv")
        << "id,kind,floor,size_x,size_y,size_z,mass,x,y,z,delivery\nA,w,1,1,1,1,100,10,0,0.7,\"translate(3, -20, 1.7) * rotat_z(3)\"\n";
    try {
        importCsv({folder / "c.csv", base, {}, folder / "out.plan.yaml", ""});
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string text = e.diagnostics().formatAll();
        EXPECT_NE(text.find("c.csv:2:52: error: unknown transform 'rotat_z'"), std::string::npos) << text;
    }
    EXPECT_FALSE(fs::exists(folder / "out.plan.yaml"));
}

}  // namespace
