// The task columns of a components table beyond the lift (docs/import.md, "Tasks"): a staged
// pick-up, the lift's own hold, crew work after the placement, and a mesh's units, scale and up.
// Each round trip: CSV -> plan -> validate (the plan loader) -> simulate, nothing rejected; each
// bad cell a located error with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "import_files.hpp"
#include "rubicon/interchange/component_rows.hpp"
#include "rubicon/interchange/csv_import.hpp"
#include "rubicon/interchange/csv_reader.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

using namespace rubicon;
using namespace rubicon::interchange;
namespace fs = std::filesystem;

namespace {

// A second crew beside the example's crew-a, for crew work of its own.
const std::string kGroutingCrew = "  crew-b:\n    crew: 2\n    hourly_cost: 4000\n";

struct Imported {
    fs::path folder;
    CsvImport import;
    scenes::TaskPlan plan;
};

// `csv` imported with the example's base plan, written, and loaded as `rubicon validate` loads it.
Imported importTable(const std::string& csv, const std::string& agents = "", const std::string& areas = "") {
    Imported result;
    result.folder = test::temporaryFolder();
    std::ofstream(result.folder / "c.csv") << csv;
    fs::path areasFile;
    if (!areas.empty()) std::ofstream(areasFile = result.folder / "areas.csv") << areas;
    const fs::path plan = result.folder / "out.plan.yaml";
    result.import = importCsv({result.folder / "c.csv", test::exampleBaseIn(result.folder, agents), areasFile, plan, ""});
    std::ofstream(plan, std::ios::binary) << result.import.plan;
    result.plan = scenes::loadTaskPlan(plan);
    return result;
}

// The errors of importing `csv` (none: "no error"); nothing may be written either way.
std::string importErrors(const std::string& csv, const std::string& agents = "") {
    const fs::path folder = test::temporaryFolder();
    std::ofstream(folder / "c.csv") << csv;
    try {
        importCsv({folder / "c.csv", test::exampleBaseIn(folder, agents), {}, folder / "out.plan.yaml", ""});
    } catch (const InputError& e) {
        EXPECT_FALSE(fs::exists(folder / "out.plan.yaml"));
        return e.diagnostics().formatAll();
    }
    return "no error";
}

std::size_t taskIndex(const scenes::TaskPlan& plan, const std::string& id) {
    const auto it = std::find_if(plan.tasks.begin(), plan.tasks.end(), [&](const scenes::TaskSpec& t) { return t.id == id; });
    EXPECT_NE(it, plan.tasks.end()) << "no task " << id;
    return static_cast<std::size_t>(it - plan.tasks.begin());
}

std::vector<std::string> predecessorsOf(const scenes::TaskPlan& plan, const std::string& id) {
    std::vector<std::string> names;
    for (const std::size_t p : plan.tasks[taskIndex(plan, id)].predecessors) names.push_back(plan.tasks[p].id);
    return names;
}

// A small wall panel standing on the ground 7 m from the example's crane, off the truck.
const std::string kWall = "1,0.2,1,1,10,-8,0.5,\"translate(3, -20, 1.7)\"";
const std::string kBoxColumns = "id,kind,floor,size_x,size_y,size_z,mass_t,x,y,z,delivery";

TEST(CsvTaskColumns, AStagedPickUpIsSetDownFirstThenLiftedFromThere) {
    // B, on A, is staged at the same place once A has left it: a stage comes after what its lift does.
    const Imported imported = importTable(kBoxColumns + ",stage,stage_hold,connect_s,disconnect_s\nA,wall_panel,1," + kWall +
                                          ",\"translate(12, -14, 0.5)\",\"translate(0, 0, 1.5)\",30,20\n" +
                                          "B,wall_panel,2,1,0.2,1,1,10,-8,1.5,\"translate(3, -20, 1.7)\",\"translate(12, -14, 0.5)\",,,\n");
    EXPECT_NE(imported.import.plan.find("  - id: T-A-stage\n    component: A\n    robot: crane-1\n    crew: crew-a\n    connect: 30 s\n"
                                        "    disconnect: 20 s\n    place: \"translate(12, -14, 0.5)\"\n    hold: \"translate(0, 0, 1.5)\"\n"
                                        "    final: false\n  - id: T-A\n    component: A\n    robot: crane-1\n    crew: crew-a\n"
                                        "    connect: 30 s\n    disconnect: 20 s\n    after: [T-A-stage]\n"),
              std::string::npos)
        << imported.import.plan;
    const scenes::TaskSpec& stage = imported.plan.tasks[taskIndex(imported.plan, "T-A-stage")];
    EXPECT_FALSE(stage.final);
    ASSERT_TRUE(stage.place && stage.hold);
    EXPECT_TRUE(stage.place->translation().isApprox(Eigen::Vector3d(12, -14, 0.5)));
    EXPECT_NEAR(stage.hold->translation().z(), 1.5, 1e-12) << "the stage's own hold: the hook 1 m above the top, on slings";
    EXPECT_FALSE(imported.plan.tasks[taskIndex(imported.plan, "T-A")].hold) << "the lift keeps the component's hold";
    EXPECT_EQ(predecessorsOf(imported.plan, "T-A"), std::vector<std::string>{"T-A-stage"});
    EXPECT_EQ(predecessorsOf(imported.plan, "T-B-stage"), std::vector<std::string>{"T-A"}) << "the floor below, as its lift";
    EXPECT_EQ(predecessorsOf(imported.plan, "T-B"), (std::vector<std::string>{"T-A", "T-B-stage"}));

    const scenes::SimulationResult result = scenes::simulate(imported.plan);
    EXPECT_EQ(result.rejected, 0u);
    const scenes::TaskOutcome& staged = test::taskOutcome(result, "T-A-stage");
    const scenes::TaskOutcome& lift = test::taskOutcome(result, "T-A");
    EXPECT_LE(staged.end, lift.start);
    EXPECT_LT(staged.positionError, 0.05) << "set down at the stage";
    EXPECT_LT(lift.positionError, 0.05) << "placed from the stage";
    EXPECT_GE(test::taskOutcome(result, "T-B-stage").start, lift.end);
}

TEST(CsvTaskColumns, AStageMayBeADeliveryAreaAndAnotherRobotsTaskOfItsOwnName) {
    RowContext context;
    context.robots = {{"crane-1", 0.0, 0.0}, {"tow-1", 0.0, -10.0}};
    context.areas = {{"laydown", 10.0, 0.0, 0.0, 0.0, {}}};
    Diagnostics d;
    const CsvTable table = readCsv(std::make_shared<const SourceText>(SourceText{"c.csv",
                                                                                 kBoxColumns +
                                                                                     ",robot,stage,stage_task,stage_robot\n"
                                                                                     "A,pallet,0,1,1,0.2,1,5,0,0.1,laydown,crane-1,"
                                                                                     "laydown,P-A,tow-1\n"}),
                                   d);
    const ImportedRows rows = readComponentRows(table, context, d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    ASSERT_TRUE(rows.rows[0].stage);
    EXPECT_EQ(rows.rows[0].stage->place, "translate(10, 0, 0.1)") << "a box stands on the area's surface";
    EXPECT_EQ(rows.rows[0].stage->task, "P-A");
    EXPECT_EQ(rows.rows[0].stage->robot, "tow-1");
}

// `after: B` where B is a component and another row's task too: the component.
TEST(CsvTaskColumns, ANameOfAComponentAndOfATaskMeansTheComponent) {
    RowContext context;
    context.robots = {{"crane-1", 0.0, 0.0}};
    Diagnostics d;
    const std::string csv = kBoxColumns + ",task,after\n" + "A,w,0," + kWall + ",B,\n" + "B,w,0," + kWall + ",,\n" + "C,w,0," + kWall + ",,B\n";
    const ImportedRows rows = readComponentRows(readCsv(std::make_shared<const SourceText>(SourceText{"c.csv", csv}), d), context, d);
    ASSERT_FALSE(d.hasErrors()) << d.formatAll();
    ASSERT_EQ(rows.rows.size(), 3u);
    EXPECT_EQ(rows.rows[2].after, (std::vector<Predecessor>{{1, TaskRole::lift}})) << "B's lift (T-B), not row A's task named B";
    EXPECT_EQ(rows.taskOf(rows.rows[2].after[0]), "T-B");
}

TEST(CsvTaskColumns, CrewWorkFollowsThePlacementAndTheFloorAboveWaitsForIt) {
    const Imported imported =
        importTable(kBoxColumns +
                        ",crew,work,work_crew,work_duration_min,after\n"
                        "A,wall_panel,1," +
                        kWall + ",crew-a,grout,crew-b,30,\n" + "C,wall_panel,1,1,0.2,1,1,12,-8,0.5,\"translate(3, -20, 1.7)\",crew-a,,,,T-A-grout\n" +
                        "B,wall_panel,2,1,0.2,1,1,10,-8,1.5,\"translate(3, -20, 1.7)\",crew-a,bolt,,10,\n",
                    kGroutingCrew);
    EXPECT_NE(imported.import.plan.find("  - id: T-A-grout\n    crew: crew-b\n    duration: 30 min\n    after: [T-A]\n"), std::string::npos)
        << imported.import.plan;
    const scenes::TaskSpec& grout = imported.plan.tasks[taskIndex(imported.plan, "T-A-grout")];
    EXPECT_EQ(grout.kind, scenes::TaskSpec::Kind::crew);
    EXPECT_EQ(grout.duration, 1800.0);
    EXPECT_EQ(predecessorsOf(imported.plan, "T-C"), std::vector<std::string>{"T-A-grout"}) << "'after' may name a task of the table";
    EXPECT_EQ(predecessorsOf(imported.plan, "T-B"), (std::vector<std::string>{"T-A", "T-A-grout", "T-C"}))
        << "the floor above comes after every task of the floor below";
    EXPECT_EQ(predecessorsOf(imported.plan, "T-B-bolt"), std::vector<std::string>{"T-B"});
    EXPECT_EQ(imported.plan.crews[imported.plan.tasks[taskIndex(imported.plan, "T-B-bolt")].crew.value()].id, "crew-a")
        << "without work_crew, the row's crew";

    const scenes::SimulationResult result = scenes::simulate(imported.plan);
    EXPECT_EQ(result.rejected, 0u);
    const scenes::TaskOutcome& a = test::taskOutcome(result, "T-A");
    const scenes::TaskOutcome& grouting = test::taskOutcome(result, "T-A-grout");
    EXPECT_GE(grouting.start, a.end);
    EXPECT_NEAR(grouting.duration(), 1800.0, 1e-6);
    EXPECT_GE(test::taskOutcome(result, "T-B").start, grouting.end);
    EXPECT_GE(test::taskOutcome(result, "T-C").start, grouting.end);
}

// A box of 1000 x 1000 x 200 mm in a y-up file (as glTF and many CAD exports are): its height is
// the file's y, from 0 (its frame at its base).
void writeYUpBox(const fs::path& path) {
    std::ofstream obj(path);
    for (const double x : {-500.0, 500.0})
        for (const double y : {0.0, 1000.0})
            for (const double z : {-100.0, 100.0}) obj << "v " << x << ' ' << y << ' ' << z << '\n';
    // Vertex k (1-based) is x-major: index = 4 * ix + 2 * iy + iz + 1.
    obj << "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
}

TEST(CsvTaskColumns, AMeshsUnitsScaleAndUpAndTheLiftsOwnHoldComeFromTheTable) {
    const fs::path folder = test::temporaryFolder();
    const Imported imported = [&] {
        const std::string csv =
            "id,kind,floor,mesh,mesh_units,mesh_scale,mesh_up,density_kg_m3,x,y,z,delivery,task_hold\n"
            "M,bracket,1,box.obj,mm,0.5,y,2400,10,-8,0,\"translate(3, -20, 1.2)\",\"translate(0, 0, 0.5)\"\n";
        Imported r;
        r.folder = folder;
        writeYUpBox(folder / "box.obj");
        std::ofstream(folder / "c.csv") << csv;
        const fs::path plan = folder / "out.plan.yaml";
        r.import = importCsv({folder / "c.csv", test::exampleBaseIn(folder), {}, plan, ""});
        std::ofstream(plan, std::ios::binary) << r.import.plan;
        r.plan = scenes::loadTaskPlan(plan);
        return r;
    }();
    EXPECT_NE(imported.import.plan.find("    mesh: {file: \"box.obj\", units: \"mm\", scale: 0.5, up: y}\n"), std::string::npos)
        << imported.import.plan;
    EXPECT_NE(imported.import.plan.find("    hold: \"translate(0, 0, 0.5)\"\n"), std::string::npos) << imported.import.plan;
    // Millimetres, halved, y up: 0.5 m wide, 0.1 m deep, 0.5 m high from its frame.
    Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
    for (const engine::ShapePiece& piece : imported.plan.components.at(0).pieces) {
        const auto* hull = std::get_if<engine::ConvexHullShape>(&piece.shape);
        ASSERT_NE(hull, nullptr);
        for (const Eigen::Vector3d& p : hull->points) {
            low = low.cwiseMin(piece.offset * p);
            high = high.cwiseMax(piece.offset * p);
        }
    }
    // (meshes are read in single precision)
    EXPECT_LT((low - Eigen::Vector3d(-0.25, -0.05, 0.0)).norm(), 1e-6) << low.transpose();
    EXPECT_LT((high - Eigen::Vector3d(0.25, 0.05, 0.5)).norm(), 1e-6) << high.transpose();
    EXPECT_NEAR(imported.plan.components.at(0).mass, 2400.0 * 0.5 * 0.1 * 0.5, 1e-3);
    const scenes::TaskSpec& lift = imported.plan.tasks.at(0);
    ASSERT_TRUE(lift.hold);
    EXPECT_NEAR(lift.hold->translation().z(), 0.5, 1e-12) << "the lift's own hold: the mesh's top, not its frame";

    const scenes::SimulationResult result = scenes::simulate(imported.plan);
    EXPECT_EQ(result.rejected, 0u);
}

// Each bad cell of the new columns: located at its row and column, nothing written.
TEST(CsvTaskColumns, BadCellsAreLocatedErrors) {
    const std::string stageHeader = kBoxColumns + ",stage,stage_task,stage_robot,stage_hold,task_hold\n";
    auto stageRow = [&](const std::string& cells) { return stageHeader + "A,w,1," + kWall + "," + cells + "\n"; };
    const std::string dock = importErrors(stageRow("dock,,,,"));
    EXPECT_NE(dock.find("c.csv:2:52: error: row 2, column 'stage': 'dock' names a delivery area, but none are given"), std::string::npos) << dock;
    const std::string robot = importErrors(stageRow("\"translate(12, -14, 0.5)\",,crane-9,,"));
    EXPECT_NE(robot.find("c.csv:2:79: error: row 2, column 'stage_robot': the base plan has no robot 'crane-9'; did you mean 'crane-1'?"),
              std::string::npos)
        << robot;
    const std::string alone = importErrors(stageRow(",,,\"translate(0, 0, 0.4)\","));
    EXPECT_NE(alone.find("c.csv:2:55: error: row 2, column 'stage_hold': given, but the row has no 'stage' it belongs to"), std::string::npos)
        << alone;
    const std::string transform = importErrors(stageRow("\"translate(12, -14, 0.5) * rotat_z(9)\",,,,"));
    EXPECT_NE(transform.find("c.csv:2:79: error: unknown transform 'rotat_z'"), std::string::npos) << transform;
    const std::string holdTransform = importErrors(stageRow(",,,,\"translat(0, 0, 1)\""));
    EXPECT_NE(holdTransform.find("c.csv:2:57: error: unknown transform 'translat'"), std::string::npos) << holdTransform;
    const std::string twice = importErrors(stageHeader + "A,w,1," + kWall +
                                           ",\"translate(12, -14, 0.5)\",T-B,,,\nB,w,1,1,0.2,1,1,12,-8,0.5,\"translate(3, -20, 1.7)\",,,,,\n");
    EXPECT_NE(twice.find("c.csv:3:1: error: row 3: duplicate task id 'T-B' (row 2 has it already)"), std::string::npos) << twice;

    const std::string workHeader = kBoxColumns + ",work,work_crew,work_duration_h,after\n";
    auto workRow = [&](const std::string& cells) { return workHeader + "A,w,1," + kWall + "," + cells + "\n"; };
    EXPECT_NE(importErrors(workRow("grout it,,1,")).find("c.csv:2:52: error: row 2, column 'work': 'grout it' is not an id"), std::string::npos);
    EXPECT_NE(
        importErrors(workRow("grout,,,")).find("c.csv:2:59: error: row 2, column 'work_duration': crew work needs its duration in 'work_duration'"),
        std::string::npos);
    EXPECT_NE(
        importErrors(workRow("grout,,0,")).find("c.csv:2:59: error: row 2, column 'work_duration': crew work takes more than 0 and at most 365 days"),
        std::string::npos);
    EXPECT_NE(importErrors(workRow("grout,,1 h,")).find("c.csv:2:59: error: row 2, column 'work_duration': '1 h' is not a number"),
              std::string::npos);
    EXPECT_NE(importErrors(workRow("grout,crew-c,1,")).find("c.csv:2:58: error: row 2, column 'work_crew': the base plan has no crew 'crew-c'"),
              std::string::npos);
    EXPECT_NE(
        importErrors(workRow(",crew-a,1,")).find("c.csv:2:53: error: row 2, column 'work_crew': given, but the row has no 'work' it belongs to"),
        std::string::npos);
    EXPECT_NE(importErrors(workRow("grout,,1,T-A-grout")).find("c.csv:2:61: error: row 2, column 'after': 'T-A-grout' is this row's own"),
              std::string::npos);
    const std::string noCrew = importErrors(kBoxColumns + ",crew,work,work_duration\nA,w,1," + kWall + ",,grout,60\n", kGroutingCrew);
    EXPECT_NE(noCrew.find("c.csv:2:53: error: row 2, column 'work': crew work needs a crew"), std::string::npos) << noCrew;

    const std::string meshHeader = "id,kind,floor,mesh,mesh_units,mesh_scale,mesh_up,mass,x,y,z,delivery\n";
    auto meshRow = [&](const std::string& cells) { return meshHeader + "M,w,1,box.obj," + cells + ",100,10,-8,0,\"translate(3, -20, 1.2)\"\n"; };
    EXPECT_NE(importErrors(meshRow("kg,,")).find("c.csv:2:15: error: row 2, column 'mesh_units': 'kg' is not a unit of length (mm, cm, m)"),
              std::string::npos);
    EXPECT_NE(importErrors(meshRow(",-2,")).find("c.csv:2:16: error: row 2, column 'mesh_scale': a mesh's scale must be more than 0"),
              std::string::npos);
    EXPECT_NE(importErrors(meshRow(",half,")).find("c.csv:2:16: error: row 2, column 'mesh_scale': 'half' is not a number; expected a plain number"),
              std::string::npos);
    EXPECT_NE(importErrors(meshRow(",,x")).find("c.csv:2:17: error: row 2, column 'mesh_up': 'x' is not an up axis; expected 'y' or 'z'"),
              std::string::npos);
    EXPECT_NE(importErrors("id,kind,floor,size_x,size_y,size_z,mesh_up,mass,x,y,z,delivery\nA,w,1,1,1,1,y,100,10,-8,0.5,\"translate(3, -20, 1.7)\"\n")
                  .find("c.csv:2:13: error: row 2, column 'mesh_up': given, but the row's shape is a box, not a mesh"),
              std::string::npos);
    EXPECT_NE(importErrors("id,kind,floor,mesh,mesh_scale_mm,mass,x,y,z,delivery\n")
                  .find("c.csv:1:20: error: column 'mesh_scale' holds a plain number and takes no unit ('mm')"),
              std::string::npos);
}

}  // namespace

namespace {

// The example's base plan with components and tasks of its own: a pallet the crane sets down and
// a crew's preparation of the first floor (in flow style, as a hand may write it).
fs::path baseWithTasks(const fs::path& folder) {
    fs::create_directories(folder / "meshes");
    writeYUpBox(folder / "meshes" / "box.obj");
    const fs::path base = test::exampleBaseIn(folder);
    std::string text = test::fileText(base);
    text.replace(text.find("components: {}"), 14,
                 "components:\n  P-1:\n    kind: pallet\n    mesh: {file: meshes/box.obj, units: mm, up: y}\n    mass: 200\n"
                 "    delivery: \"translate(3, -20, 1.2)\"\n    placement: \"translate(12, -12, 0)\"\n    hold: \"translate(0, 0, 1)\"\n");
    text.replace(text.find("keep_out:\n") + 10, 0, "  setting-out-zone: {box: [6, 6, 4], pose: \"translate(3, 3, 2)\", during: [setup]}\n");
    text.replace(text.find("tasks: []"), 9, "tasks: [{id: T-P-1, component: P-1, robot: crane-1}, {id: setup, crew: crew-a, duration: 10 min}]");
    std::ofstream(base) << text;
    return base;
}

TEST(CsvBaseTasks, ThePlanKeepsTheBasePlansTasksAndRowsMayComeAfterThem) {
    const fs::path folder = test::temporaryFolder();
    fs::create_directories(folder / "plans");
    std::ofstream(folder / "c.csv") << kBoxColumns << ",after\nA,wall_panel,1," << kWall << ",\"setup; T-P-1\"\n";
    const fs::path planFile = folder / "plans" / "out.plan.yaml";
    const CsvImport imported = importCsv({folder / "c.csv", baseWithTasks(folder), {}, planFile, ""});
    EXPECT_NE(imported.plan.find("components:\n  P-1:\n    kind: pallet\n    mesh: {file: ../meshes/box.obj, units: mm, up: y}\n"), std::string::npos)
        << "the base's components first, their meshes named from the plan\n"
        << imported.plan;
    EXPECT_NE(imported.plan.find("tasks:\n  - {id: T-P-1, component: P-1, robot: crane-1}\n  - {id: setup, crew: crew-a, duration: 10 min}\n"
                                 "  - id: T-A\n"),
              std::string::npos)
        << imported.plan;
    std::ofstream(planFile, std::ios::binary) << imported.plan;
    const scenes::TaskPlan plan = scenes::loadTaskPlan(planFile);
    EXPECT_EQ(predecessorsOf(plan, "T-A"), (std::vector<std::string>{"setup", "T-P-1"}));
    const auto zone = std::find_if(plan.zones.begin(), plan.zones.end(), [](const scenes::KeepOutZone& z) { return z.id == "setting-out-zone"; });
    ASSERT_NE(zone, plan.zones.end());
    EXPECT_EQ(zone->duringTasks, std::vector<std::size_t>{taskIndex(plan, "setup")}) << "a zone of the base plan during a task of its own";
    const scenes::SimulationResult result = scenes::simulate(plan);
    EXPECT_EQ(result.rejected, 0u);
    EXPECT_GE(test::taskOutcome(result, "T-A").start, test::taskOutcome(result, "setup").end);
    EXPECT_GE(test::taskOutcome(result, "T-A").start, test::taskOutcome(result, "T-P-1").end);
}

TEST(CsvBaseTasks, IdsTheBasePlanHasAndTasksItLacksAreLocatedErrors) {
    auto errors = [](const std::string& csv) {
        const fs::path folder = test::temporaryFolder();
        std::ofstream(folder / "c.csv") << csv;
        try {
            importCsv({folder / "c.csv", baseWithTasks(folder), {}, folder / "out.plan.yaml", ""});
        } catch (const InputError& e) {
            EXPECT_FALSE(fs::exists(folder / "out.plan.yaml"));
            return e.diagnostics().formatAll();
        }
        return std::string("no error");
    };
    const std::string header = kBoxColumns + ",task,after\n";
    EXPECT_NE(
        errors(header + "P-1,w,1," + kWall + ",,\n").find("c.csv:2:1: error: row 2: duplicate component id 'P-1' (the base plan has it already)"),
        std::string::npos);
    EXPECT_NE(
        errors(header + "A,w,1," + kWall + ",setup,\n").find("c.csv:2:52: error: row 2: duplicate task id 'setup' (the base plan has it already)"),
        std::string::npos)
        << errors(header + "A,w,1," + kWall + ",setup,\n");
    EXPECT_NE(errors(header + "A,w,1," + kWall + ",,set-up\n")
                  .find("c.csv:2:53: error: row 2, column 'after': unknown component or task 'set-up'; did you mean 'setup'?"),
              std::string::npos)
        << errors(header + "A,w,1," + kWall + ",,set-up\n");
}

}  // namespace

namespace {

// A base plan's calendar and lift lines are the plan's; its schedule, which would link the table's
// tasks, is refused rather than lost.
TEST(CsvBaseTasks, TheBasePlansCalendarAndLiftLinesAreKeptAndItsScheduleRefused) {
    const fs::path folder = test::temporaryFolder();
    const fs::path base = test::exampleBaseIn(folder);
    std::string text = test::fileText(base);
    text.replace(text.find("site:"), 0,
                 "calendar:\n  start: 2027-05-03T08:00\n  time_zone: Europe/Paris\n  hours: {weekdays: [\"08:00-12:00\", \"13:00-17:00\"]}\n"
                 "lifts: {warning: 60 %, critical: 80 %}\n");
    std::ofstream(base) << text;
    std::ofstream(folder / "c.csv") << kBoxColumns << "\nA,wall_panel,1," << kWall << "\n";
    const fs::path planFile = folder / "out.plan.yaml";
    const CsvImport imported = importCsv({folder / "c.csv", base, {}, planFile, ""});
    std::ofstream(planFile, std::ios::binary) << imported.plan;
    const scenes::TaskPlan plan = scenes::loadTaskPlan(planFile);
    EXPECT_TRUE(plan.calendar.has_value()) << imported.plan;
    EXPECT_DOUBLE_EQ(plan.lifts.warning, 0.6);
    EXPECT_DOUBLE_EQ(plan.lifts.critical, 0.8);
    EXPECT_EQ(scenes::simulate(plan).rejected, 0u);

    fs::copy_file(test::sourceRoot() / "tests" / "data" / "schedules" / "erection.xml", folder / "erection.xml");
    // A schedule of the base plan's own crew tasks, which it validates with.
    text = test::fileText(base);
    text.replace(text.find("tasks: []"), 9, "tasks: [{id: G-1, crew: crew-a, duration: 1 h}, {id: G-2, crew: crew-a, duration: 1 h}]");
    std::ofstream(base) << text << "schedule: {file: erection.xml, link: {by: name, pattern: \"Do {task}\"}}\n";
    ASSERT_NO_THROW(scenes::loadTaskPlan(base)) << "a base plan that validates";
    try {
        importCsv({folder / "c.csv", base, {}, folder / "again.plan.yaml", ""});
        FAIL() << "a base plan's schedule was dropped without a word";
    } catch (const InputError& e) {
        const std::string errors = e.diagnostics().formatAll();
        EXPECT_NE(errors.find("base.plan.yaml:"), std::string::npos) << errors;
        EXPECT_NE(errors.find("error: a base plan's schedule is not imported"), std::string::npos) << errors;
    }
}

}  // namespace
