#pragma once
// The demonstration building: a Japanese wall-type precast concrete (WR-PC) apartment block,
// generated as a task plan in the format of docs/task-plans.md. docs/demo-building.md describes
// the layout, the task order and where the figures come from.

#include <filesystem>
#include <string>

namespace rubicon::scenes {

// The crew's steps in one robot task, seconds (docs/task-plans.md: connect, align, disconnect).
struct CrewSteps {
    double connect = 0.0;     // slinging the component at the pick-up
    double align = 0.0;       // steadying and turning it above its place
    double disconnect = 0.0;  // fixing it and unslinging once it is set down
};

// Every length in metres, mass in kilograms, time in seconds, cost in yen per hour.
struct BuildingParameters {
    std::string name = "demo-building";  // the plan's name

    // The building: a row of units along x, a corridor along one long side (y = 0) and balconies
    // along the other (y = unitDepth).
    int stories = 5;                      // 1..30
    int unitsPerFloor = 8;                // 1..40
    double unitWidth = 6.0;               // along the corridor, party wall centre to party wall centre
    double unitDepth = 10.5;              // corridor face to balcony face
    double storyHeight = 2.9;             // floor to floor; the walls are this minus the slab
    double foundationThickness = 0.2;     // the cast-in-place slab the ground floor stands on
    double slabThickness = 0.2;           // precast floor and roof slabs
    double exteriorWallThickness = 0.18;  // corridor-side and balcony-side walls
    double partyWallThickness = 0.18;     // walls between units, and the two end walls
    double interiorWallThickness = 0.15;  // bearing walls inside a unit
    double balconyDepth = 1.8;            // how far a balcony slab reaches out of the balcony wall
    double balconyThickness = 0.15;       // its top is level with the floor slabs' top
    double jointWidth = 0.01;             // the gap between panels that meet, grouted later
    double density = 2400.0;              // reinforced concrete, kg/m3
    double palletMass = 1000.0;           // a pallet of interior materials, all in (at most the tow-motor's load)

    // The site. Crane 1 stands in front of the corridor side; its truck beyond it.
    int cranes = 1;                 // 1, or 2: the second behind the balcony side, its base raised
    double craneSetback = 8.0;      // crane masts from the corridor face (crane 1) and the balconies' edge (crane 2)
    double truckDistance = 12.0;    // from a crane's mast to the centre of the bed it picks from
    double craneSeparation = 54.0;  // between the two masts: beyond the lower jib's tip and the higher mast
    double crane2Raise = 6.0;       // crane 2's mast is this much taller than crane 1's, so its jib passes above
    double stagingOffset = 9.0;     // the first pallet staging spot, along crane 1's line away from the building's middle
    double stagingSpacing = 3.5;    // between staging spots (and between the yard's columns)
    double yardOffset = 5.0;        // the yard's first row, beyond the staging line from the building
    double yardRowSpacing = 3.0;    // between the yard's rows (one row per floor's pallets)

    // Agents: sizes and costs (docs/demo-building.md says where they come from).
    double craneHourlyCost = 25000.0;    // a tower crane with its operator
    double towMotorHourlyCost = 6000.0;  // a 2.5 t forklift with its driver
    int crewASize = 4;                   // the erection crew working with the cranes (crew-a)
    bool crewPerCrane = false;           // with 2 cranes: a second erection crew (crew-c) for crane 2
    int crewBSize = 3;                   // the crew working with the tow-motor and grouting
    double workerHourlyCost = 4500.0;    // per person, employer's costs included

    // The order each floor's walls, slabs and balconies go up in: the farthest from its crane
    // first (the hook never passes over what was just placed), or along the building from one end.
    enum class Order : unsigned char { farthest_first, along_the_building };
    Order order = Order::farthest_first;

    // Crew step times, for an erection crew of referenceCrewSize people; a crew of n people takes
    // referenceCrewSize / n times as long (rounded to the second).
    int referenceCrewSize = 4;
    CrewSteps wallSteps{180.0, 120.0, 240.0};  // walls need bracing before they are unslung
    CrewSteps slabSteps{120.0, 60.0, 180.0};
    CrewSteps balconySteps{180.0, 60.0, 240.0};
    CrewSteps palletSteps{60.0, 0.0, 60.0};   // crane: slings on and off
    CrewSteps stagingSteps{30.0, 0.0, 30.0};  // tow-motor: a banksman checks the load
    double groutingDuration = 5400.0;         // grouting one floor's wall joints

    // Where the shipped files are, relative to the folder the plan is written to.
    std::string robotsFolder = "../../robots";
    std::string behavioursFolder = "../../behaviours";
    // The robot files of the cranes and of the tow-motor, as the plan names them (relative to its
    // folder, or absolute); empty: the shipped ones in robotsFolder. The generator reads them and
    // lays the building out for them: their reach, hook heights, load chart, slewing parts, forks.
    std::string craneFile, towMotorFile;
};

// The plan as YAML text, for a plan that will be written into `planFolder`: the robot files it
// names are read from where that plan will find them, with the project's robot loader, and every
// figure of theirs the layout respects comes from them (docs/demo-building.md). The same
// parameters and robot files give the same bytes. Throws std::invalid_argument for parameters out
// of range, InputError (located in the file) for a robot file that cannot be read, is invalid, or
// lacks what the layout needs.
std::string generateBuildingPlan(const BuildingParameters& parameters, const std::filesystem::path& planFolder);

// What the plan for these parameters contains (walls include the end, party and interior walls;
// robot tasks count a pallet twice: staged by the tow-motor, lifted by a crane).
struct BuildingCounts {
    int wallPanels = 0, floorSlabs = 0, balconySlabs = 0, pallets = 0, robotTasks = 0, crewTasks = 0;
};
// The robot files the plan names, where a plan in `planFolder` finds them: what the generator reads.
struct BuildingRobotFiles {
    std::filesystem::path crane, towMotor;
};
BuildingRobotFiles buildingRobotFiles(const BuildingParameters& parameters, const std::filesystem::path& planFolder);

// Reads the robot files as generateBuildingPlan does: the parameters are checked against them.
BuildingCounts countBuilding(const BuildingParameters& parameters, const std::filesystem::path& planFolder);

}  // namespace rubicon::scenes
