#include "rubicon/scenes/building.hpp"

#include "building_robots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rubicon::scenes {

namespace {

using detail::BuildingRobots;
using detail::CraneFigures;
namespace fs = std::filesystem;

// ---- What the layout keeps clear of the robots' limits -------------------------------------------

// The robots' own figures (the trolley's radius limits, the hook's heights, the load chart, the
// `height` dimension, the slewing parts and the mast; the tow-motor's forks and load) are read
// from the robot files the plan names, with the project's loader, at the height the plan gives
// each crane (building_robots.hpp, docs/demo-building.md): none is copied here, so a crane of the
// user's own (`--crane`) lays the building out for itself. What follows is the generator's own.

// A goal this far inside the hook's lowest limit (tool.z), so that the numerical goal solution is
// not pressed against it.
constexpr double kHookClearOfLimit = 0.05;
// A crane is as tall as its building needs: its hook this far above the building's top (a wall
// panel hanging below it, the counterweight above the top floor's walls), and never lower than
// its robot file's default height.
constexpr double kCraneClearanceOverBuilding = 15.0;
// Between one crane's jib and the other's mast, and between crane 2's lowest slewing part and
// crane 1's highest.
constexpr double kJibClearOfMast = 0.4, kJibClearOfJib = 0.5;

// A flatbed truck (docs/task-plans.md): components are delivered on the middle of its bed.
constexpr double kBedLength = 12.0, kBedWidth = 2.5, kBedHeight = 1.2;

// A pallet of interior materials, its frame at the pallet's centre: three runners and a deck as in
// tests/support/scenes.cpp (1.2 x 1.0 x 0.144 m) and the material strapped on the deck. The
// tow-motor holds it at the fork tops under the deck (the component's hold), 3 cm short of the
// centre on the side the forks come in from (-x): the shipped tow-motor's carriage and mast face
// stand half a pallet behind its tool, and would otherwise touch the pallet's edge as it drives
// in, which only a vertical step near a pick-up or placement may. The crane's task holds it at the
// top of the material, where the slings meet the hook.
constexpr double kPalletHalfHeight = 0.072;
constexpr double kPalletForkHold = 0.028, kPalletForkShort = 0.03;
constexpr double kMaterialLength = 1.1, kMaterialWidth = 0.9, kMaterialHeight = 0.8;
constexpr double kPalletCraneHold = kPalletHalfHeight + kMaterialHeight;
constexpr double kStagedPalletYaw = -90.0;  // the tow-motor faces -y when it sets one down or picks one up

constexpr const char* kWallColour = "#cdc5b4";     // light grey-beige
constexpr const char* kSlabColour = "#a3a3a3";     // grey
constexpr const char* kBalconyColour = "#7c7c7c";  // darker grey
constexpr const char* kPalletColour = "#8b5a2b";   // brown

// ---- Small geometry ---------------------------------------------------------------------------

struct Point {
    double x = 0.0, y = 0.0, z = 0.0;
};

struct Pose {
    Point at;
    double yaw = 0.0;  // degrees about z
};

double normalisedDegrees(double a) {
    a = std::fmod(a, 360.0);
    if (a <= -180.0) a += 360.0;
    if (a > 180.0) a -= 360.0;
    return a;
}

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

std::string number(double v) {
    std::string s = fmt::format("{:.4f}", v);
    return s == "-0.0000" ? "0.0000" : s;
}

std::string poseText(const Pose& p) {
    std::string s = fmt::format("translate({}, {}, {})", number(p.at.x), number(p.at.y), number(p.at.z));
    const double yaw = normalisedDegrees(p.yaw);
    if (number(yaw) != "0.0000") s += fmt::format(" * rotate_z({})", number(yaw));
    return s;
}

std::string boxText(const Point& size) { return fmt::format("[{}, {}, {}]", number(size.x), number(size.y), number(size.z)); }

std::string durationText(double seconds) {
    if (std::fmod(seconds, 60.0) == 0.0) return fmt::format("{:.0f} min", seconds / 60.0);
    if (std::fmod(seconds, 1.0) == 0.0) return fmt::format("{:.0f} s", seconds);
    return fmt::format("{:.3f} s", seconds);
}

// ---- Parameters -----------------------------------------------------------------------------

// The robot files as the plan names them, relative to its folder (or absolute).
std::string craneFileName(const BuildingParameters& p) { return p.craneFile.empty() ? p.robotsFolder + "/tower-crane.robot.yaml" : p.craneFile; }
std::string towMotorFileName(const BuildingParameters& p) {
    return p.towMotorFile.empty() ? p.robotsFolder + "/tow-motor.robot.yaml" : p.towMotorFile;
}

// The robots the plan names, each file read once.
BuildingRobots robotsOf(const BuildingParameters& p, const fs::path& planFolder) {
    const BuildingRobotFiles files = buildingRobotFiles(p, planFolder);
    return BuildingRobots(files.crane, files.towMotor);
}

void require(bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument("building parameters: " + message);
}

void requireWithin(double value, double low, double high, const char* name) {
    require(std::isfinite(value) && value >= low && value <= high, fmt::format("{} must be from {} to {} (it is {})", name, low, high, value));
}

void requirePositive(double value, double high, const char* name) {
    require(std::isfinite(value) && value > 0.0 && value <= high, fmt::format("{} must be more than 0 and at most {} (it is {})", name, high, value));
}

double buildingTop(const BuildingParameters& p);
double craneHeight(const BuildingParameters& p, double defaultHeight);

// Robot-file figures in messages and bounds, to the millimetre.
double millimetres(double metres) { return std::round(metres * 1000.0) / 1000.0; }

void requireSteps(const CrewSteps& s, const char* name) {
    for (double t : {s.connect, s.align, s.disconnect}) requireWithin(t, 0.0, 3600.0, name);
}

// Checks the parameters, against the robots too, and returns the cranes' figures as the plan
// configures them: crane 1's, and crane 2's (crane2Raise taller) when there are two.
std::vector<CraneFigures> validate(const BuildingParameters& p, const BuildingRobots& robots) {
    require(!p.name.empty() &&
                std::all_of(p.name.begin(), p.name.end(),
                            [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'; }),
            "name must be letters, digits, '-', '_' and '.'");
    require(p.stories >= 1 && p.stories <= 30, fmt::format("stories must be from 1 to 30 (it is {})", p.stories));
    require(p.unitsPerFloor >= 1 && p.unitsPerFloor <= 40, fmt::format("unitsPerFloor must be from 1 to 40 (it is {})", p.unitsPerFloor));
    require(p.cranes == 1 || p.cranes == 2, fmt::format("cranes must be 1 or 2 (it is {})", p.cranes));
    // Units smaller than these leave no room for a pallet clear of the walls.
    requireWithin(p.unitWidth, 4.0, 12.0, "unitWidth");
    requireWithin(p.unitDepth, 6.0, 20.0, "unitDepth");
    requireWithin(p.storyHeight, 2.5, 4.0, "storyHeight");
    requirePositive(p.foundationThickness, 1.0, "foundationThickness");
    requirePositive(p.slabThickness, 0.4, "slabThickness");
    // Japan's Building Standard Law asks 2.1 m of ceiling height in a habitable room.
    require(p.storyHeight - p.slabThickness >= 2.1, "storyHeight minus slabThickness must leave 2.1 m");
    requirePositive(p.exteriorWallThickness, 0.4, "exteriorWallThickness");
    requirePositive(p.partyWallThickness, 0.4, "partyWallThickness");
    requirePositive(p.interiorWallThickness, 0.4, "interiorWallThickness");
    requirePositive(p.balconyDepth, 3.0, "balconyDepth");
    requirePositive(p.balconyThickness, p.slabThickness, "balconyThickness (at most slabThickness)");
    requirePositive(p.jointWidth, 0.05, "jointWidth");
    requirePositive(p.density, 5000.0, "density");
    requirePositive(p.palletMass, robots.towMotor().maxLoad, "palletMass (at most the tow-motor's load)");
    // The tow-motor works between crane 1's staging line and the corridor face: it needs 7.5 m.
    requireWithin(p.craneSetback, 7.5, 20.0, "craneSetback");
    requireWithin(p.truckDistance, 6.0, 30.0, "truckDistance");
    // The cranes grow with the building (craneHeight), up to the robot file's greatest height.
    const double height = craneHeight(p, robots.defaultHeight());
    auto requireHeight = [&](double tallest) {
        require(tallest <= robots.greatestHeight(),
                fmt::format("a building {:.1f} m tall needs a crane {:.0f} m high (its hook {:.0f} m above the roof{}), above the tower "
                            "crane's greatest height, {:.0f} m: fewer stories, or lower ones",
                            buildingTop(p), tallest, kCraneClearanceOverBuilding, p.cranes == 2 ? ", crane 2 higher by crane2Raise" : "",
                            robots.greatestHeight()));
    };
    requireHeight(height);
    const CraneFigures first = robots.crane(height);
    // The lower crane's jib must not reach the higher crane's mast (both the same robot file).
    requireWithin(p.craneSeparation, millimetres(first.slewingReach + first.towerHalfWidth + kJibClearOfMast), 100.0, "craneSeparation");
    // Crane 2's lowest slewing part must pass above crane 1's highest: the same robot file, its
    // slewing parts stand on its mast as crane 1's do, so it must be taller by more than their span.
    requireWithin(p.crane2Raise, millimetres(first.slewingTop - first.slewingBottom + kJibClearOfJib), 20.0, "crane2Raise");
    if (p.cranes == 2) requireHeight(height + p.crane2Raise);
    requireWithin(p.stagingOffset, 7.5, 30.0, "stagingOffset");  // clear of the crane's foundation and the truck
    requireWithin(p.stagingSpacing, 3.0, 10.0, "stagingSpacing");
    requireWithin(p.yardOffset, 3.0, 20.0, "yardOffset");
    requireWithin(p.yardRowSpacing, 2.0, 10.0, "yardRowSpacing");
    for (double cost : {p.craneHourlyCost, p.towMotorHourlyCost, p.workerHourlyCost}) requireWithin(cost, 0.0, 1e7, "hourly costs");
    require(p.crewASize >= 1 && p.crewASize <= 20 && p.crewBSize >= 1 && p.crewBSize <= 20, "crew sizes must be from 1 to 20");
    require(p.referenceCrewSize >= 1 && p.referenceCrewSize <= 20, "referenceCrewSize must be from 1 to 20");
    requireSteps(p.wallSteps, "wallSteps");
    requireSteps(p.slabSteps, "slabSteps");
    requireSteps(p.balconySteps, "balconySteps");
    requireSteps(p.palletSteps, "palletSteps");
    requireSteps(p.stagingSteps, "stagingSteps");
    requirePositive(p.groutingDuration, 86400.0, "groutingDuration");
    for (const std::string* folder : {&p.robotsFolder, &p.behavioursFolder})
        require(!folder->empty() && folder->find_first_of("\"\\\n") == std::string::npos,
                "robotsFolder and behavioursFolder must be given, without quotes, backslashes or line breaks");
    for (const std::string* file : {&p.craneFile, &p.towMotorFile})
        require(file->find_first_of("\"\\\n") == std::string::npos, "craneFile and towMotorFile must be without quotes, backslashes or line breaks");
    std::vector<CraneFigures> cranes{first};
    if (p.cranes == 2) cranes.push_back(robots.crane(height + p.crane2Raise));
    return cranes;
}

// ---- The site -------------------------------------------------------------------------------

struct Crane {
    std::string id;
    Point base;              // the mast's foot, on the ground
    Point pickAt;            // the middle of the bed it picks from; z is the bed's top
    CraneFigures figures;    // as configured: figures.height is the hook's highest point above the base
    bool heightSet = false;  // the plan sets its height (`configure: {height: ...}`): not the file's default
};

struct Site {
    double length = 0.0;      // of the building, along x
    double outerDepth = 0.0;  // to the balconies' outer edge
    std::vector<Crane> cranes;
    Point office;
    Point towPark;           // the tow-motor's base at the start, facing +x
    double forkReach = 0.0;  // the tow-motor's tool (fork tops) ahead of its base
};

// Crane 1's height: its hook kCraneClearanceOverBuilding above the roof, in whole metres, and never
// under the robot file's default.
double craneHeight(const BuildingParameters& p, double defaultHeight) {
    return std::max(defaultHeight, std::ceil(buildingTop(p) + kCraneClearanceOverBuilding));
}

// `cranes`: their figures as validate() configured them, crane 1's first.
Site laySite(const BuildingParameters& p, const BuildingRobots& robots, const std::vector<CraneFigures>& cranes) {
    Site site;
    site.length = p.unitsPerFloor * p.unitWidth;
    site.outerDepth = p.unitDepth + p.jointWidth / 2 + p.balconyDepth;
    // One crane in the middle of the corridor side. With two, they stand at opposite corners, as
    // far apart as craneSeparation asks, each serving the half nearer it.
    const double front = -p.craneSetback, back = site.outerDepth + p.craneSetback;
    const double along = p.cranes == 2 ? std::sqrt(std::max(0.0, p.craneSeparation * p.craneSeparation - (back - front) * (back - front))) : 0.0;
    Crane first{"crane-1", {site.length / 2 - along / 2, front, 0.0}, {}, cranes.front(), cranes.front().height != robots.defaultHeight()};
    first.pickAt = {first.base.x, first.base.y - p.truckDistance, kBedHeight};
    site.cranes.push_back(first);
    if (p.cranes == 2) {
        // Its mast is taller by crane2Raise: both stand on the ground, its jib passes above crane 1's.
        Crane second{"crane-2", {site.length / 2 + along / 2, back, 0.0}, {}, cranes.back(), cranes.back().height != robots.defaultHeight()};
        second.pickAt = {second.base.x, second.base.y + p.truckDistance, kBedHeight};
        site.cranes.push_back(second);
    }
    // Nothing is ever carried there: no component lies in that direction from crane 1, and it is
    // beyond the radius at which loads slew.
    site.office = {first.base.x + 22.0, first.base.y - 8.0, 1.5};
    const double lastSpot = first.base.x - p.stagingOffset - p.stagingSpacing * (p.unitsPerFloor - 1);
    site.towPark = {lastSpot - 6.0, first.base.y - 2.0, 0.0};
    site.forkReach = robots.towMotor().forkReach;
    return site;
}

double horizontalDistance(const Point& a, const Point& b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The slew that puts the hook above `hook`, degrees.
double slewTowards(const Crane& crane, const Point& hook) { return degrees(std::atan2(hook.y - crane.base.y, hook.x - crane.base.x)); }

// Staging spot u and yard place (u, row) of a pallet, on and south of crane 1's line west of it.
Point stagingSpot(const BuildingParameters& p, const Site& site, int unit) {
    const Point& base = site.cranes.front().base;
    return {base.x - p.stagingOffset - p.stagingSpacing * unit, base.y, kPalletHalfHeight};
}

Point yardPlace(const BuildingParameters& p, const Site& site, int unit, int row) {
    const Point spot = stagingSpot(p, site, unit);
    return {spot.x, spot.y - p.yardOffset - p.yardRowSpacing * row, kPalletHalfHeight};
}

// ---- Components -----------------------------------------------------------------------------

enum class Kind : std::uint8_t { wall, slab, balcony, pallet };

struct Component {
    std::string id;
    Kind kind = Kind::wall;
    Point size;  // the box (pallets: their overall size)
    Pose placement;
    Pose delivery;
    double hold = 0.0;       // the hold point's height above the frame
    double holdAlong = 0.0;  // ... and how far along the frame's x
    double craneHold = 0.0;  // where a crane's hook takes it (above the frame), if not there
    double mass = 0.0;       // kg
    int level = 0;           // the floor (walls, pallets: the floor they are for) or slab layer, 0-based
    std::size_t crane = 0;
    std::optional<Pose> staging;  // pallets: where the tow-motor sets it down for the crane

    Point hookAt(const Pose& pose) const { return {pose.at.x, pose.at.y, pose.at.z + craneHold}; }
    std::string task() const { return "T-" + id; }
};

double floorLevel(const BuildingParameters& p, int floor) { return p.foundationThickness + floor * p.storyHeight; }
double buildingTop(const BuildingParameters& p) { return floorLevel(p, p.stories); }
double wallHeight(const BuildingParameters& p) { return p.storyHeight - p.slabThickness; }
std::string floorName(int floor) { return fmt::format("F{}", floor + 1); }
std::string unitName(int unit) { return fmt::format("U{:02}", unit + 1); }

Component concrete(const BuildingParameters& p, std::string id, Kind kind, Point size, Pose placement, int level) {
    Component c;
    c.id = std::move(id);
    c.kind = kind;
    c.size = size;
    c.placement = placement;
    c.hold = c.craneHold = size.z / 2;  // lifting anchors on the top face, above the centre
    c.mass = size.x * size.y * size.z * p.density;
    c.level = level;
    return c;
}

// The faces of the cross wall (end or party wall) on grid line `line` (0 .. units), along x.
std::pair<double, double> crossWallFaces(const BuildingParameters& p, int line) {
    const double x = line * p.unitWidth, t = p.partyWallThickness;
    if (line == 0) return {0.0, t};  // the end walls stand inside the footprint
    if (line == p.unitsPerFloor) return {x - t, x};
    return {x - t / 2, x + t / 2};
}

void addWalls(const BuildingParameters& p, int floor, std::vector<Component>& out) {
    const double W = p.unitWidth, D = p.unitDepth, j = p.jointWidth, h = wallHeight(p);
    const double te = p.exteriorWallThickness, ti = p.interiorWallThickness;
    const double z = floorLevel(p, floor) + h / 2;
    const std::string level = floorName(floor);
    auto wall = [&](std::string id, double length, double thickness, double x, double y, double yaw) {
        out.push_back(concrete(p, std::move(id), Kind::wall, {length, thickness, h}, {{x, y, z}, yaw}, floor));
    };
    for (int u = 0; u < p.unitsPerFloor; ++u) {
        const std::string unit = unitName(u);
        // Exterior walls: two panels a unit on each long side, end to end along the building.
        for (int half = 0; half < 2; ++half) {
            const double x = u * W + (half + 0.5) * W / 2;
            const char* letter = half == 0 ? "a" : "b";
            wall(fmt::format("W-{}-{}-front-{}", level, unit, letter), W / 2 - j, te, x, te / 2, 0.0);
            wall(fmt::format("W-{}-{}-back-{}", level, unit, letter), W / 2 - j, te, x, D - te / 2, 0.0);
        }
        // Interior walls: one across from the corridor wall to mid-depth, one along in the left half.
        const double acrossFrom = te + j, acrossTo = D / 2;
        wall(fmt::format("W-{}-{}-inner-a", level, unit), acrossTo - acrossFrom, ti, u * W + W / 2, (acrossFrom + acrossTo) / 2, 90.0);
        const double alongFrom = crossWallFaces(p, u).second + j, alongTo = u * W + W / 2;
        wall(fmt::format("W-{}-{}-inner-b", level, unit), alongTo - alongFrom, ti, (alongFrom + alongTo) / 2, 0.62 * D, 0.0);
    }
    // Cross walls on every grid line, between the exterior walls, in three panels.
    const double from = te + j, panel = (D - 2 * te - 4 * j) / 3;
    for (int line = 0; line <= p.unitsPerFloor; ++line) {
        const auto [left, right] = crossWallFaces(p, line);
        // A building of one unit has both end walls on that unit: the far one is told apart.
        const std::string name = line == 0 ? fmt::format("{}-end", unitName(0))
            : line == p.unitsPerFloor      ? fmt::format("{}-{}", unitName(line - 1), p.unitsPerFloor == 1 ? "far-end" : "end")
                                           : fmt::format("{}-{}", unitName(line - 1), unitName(line));
        for (int k = 0; k < 3; ++k)
            wall(fmt::format("W-{}-{}-{}", level, name, k + 1), panel, right - left, (left + right) / 2, from + k * (panel + j) + panel / 2, 90.0);
    }
}

void addSlabs(const BuildingParameters& p, int layer, std::vector<Component>& out) {
    const double W = p.unitWidth, D = p.unitDepth, j = p.jointWidth, t = p.slabThickness;
    const double z = floorLevel(p, layer) + wallHeight(p) + t / 2;
    for (int u = 0; u < p.unitsPerFloor; ++u)
        for (int across = 0; across < 3; ++across)
            for (int deep = 0; deep < 2; ++deep)
                out.push_back(concrete(p, fmt::format("S-{}-{}-{}-{}", floorName(layer), unitName(u), across + 1, deep + 1), Kind::slab,
                                       {W / 3 - j, D / 2 - j, t}, {{u * W + (across + 0.5) * W / 3, (deep + 0.5) * D / 2, z}, 0.0}, layer));
}

void addBalconies(const BuildingParameters& p, int layer, std::vector<Component>& out) {
    const double W = p.unitWidth, j = p.jointWidth, t = p.balconyThickness;
    const double top = floorLevel(p, layer + 1), y = p.unitDepth + j / 2 + p.balconyDepth / 2;
    for (int u = 0; u < p.unitsPerFloor; ++u)
        out.push_back(concrete(p, fmt::format("B-{}-{}", floorName(layer), unitName(u)), Kind::balcony, {W - j, p.balconyDepth, t},
                               {{u * W + W / 2, y, top - t / 2}, 0.0}, layer));
}

// One pallet a unit, on the floor of `floor`, in the middle of the unit's right half towards the
// balcony, between the interior walls' ends, the next cross wall and the balcony wall: at least
// 0.8 m from each (in the smallest unit with the thickest walls), so clear of them whichever way
// it is turned (its corners are 0.78 m from its centre). Crane 1 lifts it from its staging spot
// (on its side of the site), so it is turned for crane 1's slew.
void addPallets(const BuildingParameters& p, const Site& site, int floor, std::vector<Component>& out) {
    const Crane& crane = site.cranes.front();
    for (int u = 0; u < p.unitsPerFloor; ++u) {
        Component c;
        c.id = fmt::format("P-{}-{}", floorName(floor), unitName(u));
        c.kind = Kind::pallet;
        c.size = {1.2, 1.0, 2 * kPalletHalfHeight + kMaterialHeight};
        c.hold = kPalletForkHold;
        c.holdAlong = -kPalletForkShort;
        c.craneHold = kPalletCraneHold;
        c.mass = p.palletMass;
        c.level = floor;
        c.delivery = {yardPlace(p, site, u, floor - 1), kStagedPalletYaw};
        c.staging = Pose{stagingSpot(p, site, u), kStagedPalletYaw};
        const double left = u * p.unitWidth + p.unitWidth / 2, right = crossWallFaces(p, u + 1).first;
        const double front = p.unitDepth / 2, back = p.unitDepth - p.exteriorWallThickness;
        c.placement.at = {(left + right) / 2, (front + back) / 2, floorLevel(p, floor) + kPalletHalfHeight};
        c.placement.yaw = normalisedDegrees(c.staging->yaw - slewTowards(crane, c.hookAt(*c.staging)) + slewTowards(crane, c.hookAt(c.placement)));
        out.push_back(c);
    }
}

// ---- Cranes: which one lifts a component, and how it is delivered -----------------------------

struct Lift {
    Point pick, place;  // hook positions
};

bool canLift(const Crane& crane, const Lift& lift, double mass) {
    for (const Point& hook : {lift.pick, lift.place}) {
        const double r = horizontalDistance(crane.base, hook), above = hook.z - crane.base.z;
        const CraneFigures& f = crane.figures;
        if (r < f.minRadius || r > f.maxRadius || f.capacityAt(r) < mass) return false;
        if (above < f.hookLowest + kHookClearOfLimit || above > f.hookHighest) return false;
    }
    return true;
}

// A component lying or standing on the middle of crane `crane`'s bed, turned so that it arrives
// above its place already in its placement orientation: a hanging load turns with the jib.
Pose deliveryFor(const Component& c, const Crane& crane) {
    const Point bedMiddle{crane.pickAt.x, crane.pickAt.y, crane.pickAt.z + c.size.z / 2};
    const double slewAtPick = slewTowards(crane, bedMiddle), slewAtPlace = slewTowards(crane, c.hookAt(c.placement));
    return {bedMiddle, normalisedDegrees(c.placement.yaw - slewAtPlace + slewAtPick)};
}

// The crane that can lift it with the shorter reach (the larger of its pick and place radii);
// crane 1 when neither can (the plan then names a task rubicon will reject, with its reason).
void assignCrane(const Site& site, Component& c) {
    double best = 1e300;
    c.crane = 0;
    // A pallet is staged on crane 1's side and turned for its slew (addPallets): crane 1 lifts it.
    const std::size_t candidates = c.kind == Kind::pallet ? 1 : site.cranes.size();
    for (std::size_t i = 0; i < candidates; ++i) {
        const Crane& crane = site.cranes[i];
        const Pose pick = c.staging ? *c.staging : deliveryFor(c, crane);
        const Lift lift{c.hookAt(pick), c.hookAt(c.placement)};
        const double reach = std::max(horizontalDistance(crane.base, lift.pick), horizontalDistance(crane.base, lift.place));
        if (canLift(crane, lift, c.mass) && reach < best - 1e-9) {
            best = reach;
            c.crane = i;
        }
    }
    if (!c.staging) c.delivery = deliveryFor(c, site.cranes[c.crane]);
}

// ---- Tasks ------------------------------------------------------------------------------------

struct Task {
    std::string id;
    const Component* component = nullptr;  // none: a crew task
    std::string robot, crew;
    CrewSteps steps;
    std::optional<Pose> pick, place;
    std::optional<double> hold;  // instead of the component's
    bool final = true;
    double duration = 0.0;
    std::vector<std::string> after;
};

std::vector<std::string> taskIds(const std::vector<const Component*>& components) {
    std::vector<std::string> ids;
    for (const Component* c : components) ids.push_back(c->task());
    return ids;
}

// The components of one kind and level, in the order their crane should place them: farthest
// first, so that a load run out along the jib passes over places that are still empty.
std::vector<const Component*> select(const std::vector<Component>& all, const Site& site, Kind kind, int level, BuildingParameters::Order order) {
    std::vector<const Component*> out;
    for (const Component& c : all)
        if (c.kind == kind && c.level == level) out.push_back(&c);
    if (order == BuildingParameters::Order::along_the_building) {
        // From one end of the building to the other, as the units are numbered.
        std::stable_sort(out.begin(), out.end(), [](const Component* a, const Component* b) { return a->placement.at.x < b->placement.at.x - 1e-9; });
        return out;
    }
    auto reach = [&](const Component* c) { return horizontalDistance(site.cranes[c->crane].base, c->hookAt(c->placement)); };
    std::stable_sort(out.begin(), out.end(), [&](const Component* a, const Component* b) { return reach(a) > reach(b) + 1e-9; });
    return out;
}

// The tow-motor stages the next floor's pallets while the crane works on this one: unit by unit
// (its way to each spot passes the spots after it), each spot once the pallet staged there a floor
// below has been lifted away (`stagingBefore`, by unit).
void addStagingTasks(const BuildingParameters& p, const std::vector<const Component*>& pallets, const std::vector<std::string>& stagingBefore,
                     std::vector<Task>& tasks) {
    for (std::size_t u = 0; u < pallets.size(); ++u) {
        Task t;
        t.id = pallets[u]->task() + "-stage";
        t.component = pallets[u];
        t.robot = "tow-1";
        t.crew = "crew-b";
        t.steps = p.stagingSteps;
        t.place = pallets[u]->staging;
        t.final = false;
        if (u > 0) t.after.push_back(tasks.back().id);
        if (!stagingBefore[u].empty()) t.after.push_back(stagingBefore[u]);
        tasks.push_back(std::move(t));
    }
}

// Floor by floor: the next floor's pallets staged, this floor's walls, its grouting, the slabs
// above it, their balconies, and the next floor's pallets lifted onto them.
std::vector<Task> schedule(const BuildingParameters& p, const Site& site, const std::vector<Component>& components) {
    std::vector<Task> tasks;
    auto craneTask = [&](const Component* c, const CrewSteps& steps, std::vector<std::string> after) {
        Task t;
        t.id = c->task();
        t.component = c;
        t.robot = site.cranes[c->crane].id;
        // One erection crew for both cranes, or one each; a crew's steps take longer the fewer it is.
        t.crew = c->crane == 0 || !p.crewPerCrane ? "crew-a" : "crew-c";
        const double scale = static_cast<double>(p.referenceCrewSize) / p.crewASize;
        t.steps = CrewSteps{std::round(steps.connect * scale), std::round(steps.align * scale), std::round(steps.disconnect * scale)};
        t.after = std::move(after);
        if (c->staging) t.pick = c->staging;
        if (c->craneHold != c->hold || c->holdAlong != 0.0) t.hold = c->craneHold;
        tasks.push_back(std::move(t));
    };
    std::vector<std::string> previousSlabs, previousPallets;  // of the layer below, the pallets on it
    std::vector<std::string> stagingBefore(p.unitsPerFloor);  // the lift that last emptied each staging spot
    for (int f = 0; f < p.stories; ++f) {
        const bool palletsAbove = f + 1 < p.stories;
        std::vector<const Component*> pallets;  // the next floor's, unit by unit
        if (palletsAbove) {
            for (const Component& c : components)
                if (c.kind == Kind::pallet && c.level == f + 1) pallets.push_back(&c);
            addStagingTasks(p, pallets, stagingBefore, tasks);
        }
        std::vector<std::string> wallPredecessors = previousSlabs;
        wallPredecessors.insert(wallPredecessors.end(), previousPallets.begin(), previousPallets.end());
        const std::vector<const Component*> walls = select(components, site, Kind::wall, f, p.order);
        for (const Component* c : walls) craneTask(c, p.wallSteps, wallPredecessors);

        Task grouting;
        grouting.id = "G-" + floorName(f);
        grouting.crew = "crew-b";
        grouting.duration = p.groutingDuration;
        grouting.after = taskIds(walls);
        tasks.push_back(grouting);

        const std::vector<const Component*> slabs = select(components, site, Kind::slab, f, p.order);
        for (const Component* c : slabs) craneTask(c, p.slabSteps, {grouting.id});
        const std::vector<std::string> slabIds = taskIds(slabs);
        const std::vector<const Component*> balconies = select(components, site, Kind::balcony, f, p.order);
        for (const Component* c : balconies) craneTask(c, p.balconySteps, slabIds);

        previousPallets.clear();
        if (palletsAbove) {
            for (const Component* c : select(components, site, Kind::pallet, f + 1, BuildingParameters::Order::farthest_first)) {
                std::vector<std::string> after{c->task() + "-stage"};
                after.insert(after.end(), slabIds.begin(), slabIds.end());
                craneTask(c, p.palletSteps, after);
                previousPallets.push_back(c->task());
            }
            for (std::size_t u = 0; u < pallets.size(); ++u) stagingBefore[u] = pallets[u]->task();
        }
        // The next floor's walls come after this floor's balconies too: a balcony is set on the
        // walls below before the walls above stand over it (and its crane could no longer lower it
        // past the balcony above). Without it, only the plan's file order kept them so.
        previousSlabs = slabIds;
        for (const std::string& id : taskIds(balconies)) previousSlabs.push_back(id);
    }
    return tasks;
}

// ---- Writing the plan ---------------------------------------------------------------------------

struct Layout {
    Site site;
    std::vector<Component> components;
    std::vector<Task> tasks;
};

Layout layOut(const BuildingParameters& p, const BuildingRobots& robots) {
    Layout layout;
    layout.site = laySite(p, robots, validate(p, robots));
    std::vector<Component>& all = layout.components;
    for (int f = 0; f < p.stories; ++f) {
        addWalls(p, f, all);
        addSlabs(p, f, all);
        addBalconies(p, f, all);
        if (f + 1 < p.stories) addPallets(p, layout.site, f + 1, all);
    }
    for (Component& c : all) assignCrane(layout.site, c);
    layout.tasks = schedule(p, layout.site, all);
    return layout;
}

void writeSite(const BuildingParameters& p, const Site& site, std::string& out) {
    // The ground covers the building, the cranes with their beds, the yard and the office, with 15 m to spare.
    double minX = std::min({0.0, site.towPark.x - 3.0, site.office.x - 5.0}), maxX = std::max(site.length, site.office.x + 5.0);
    double minY = std::min(yardPlace(p, site, 0, std::max(0, p.stories - 2)).y, site.office.y - 4.0), maxY = site.outerDepth;
    for (const Crane& c : site.cranes) {
        minX = std::min({minX, c.base.x - kBedLength / 2, c.base.x - 16.0});
        maxX = std::max({maxX, c.base.x + kBedLength / 2, c.base.x + 16.0});
        minY = std::min({minY, c.pickAt.y, c.base.y});
        maxY = std::max({maxY, c.pickAt.y, c.base.y});
    }
    minX = std::floor(minX - 15.0), maxX = std::ceil(maxX + 15.0), minY = std::floor(minY - 15.0), maxY = std::ceil(maxY + 15.0);
    out += "site:\n";
    out += fmt::format("  ground: {{size: [{}, {}], centre: [{}, {}]}}\n", number(maxX - minX), number(maxY - minY), number((minX + maxX) / 2),
                       number((minY + maxY) / 2));
    out += "  obstacles:\n";
    auto obstacle = [&](const std::string& id, Point size, Point centre, const std::string& extra) {
        out += fmt::format("    {}: {{kind: site, box: {}, pose: \"{}\"{}}}\n", id, boxText(size), poseText({centre, 0.0}), extra);
    };
    obstacle("foundation", {site.length, site.outerDepth, p.foundationThickness}, {site.length / 2, site.outerDepth / 2, p.foundationThickness / 2},
             fmt::format(", density: {:.0f} kg/m3", p.density));
    const Crane& first = site.cranes.front();
    obstacle("truck-1", {kBedLength, kBedWidth, kBedHeight}, {first.pickAt.x, first.pickAt.y, kBedHeight / 2}, "");
    obstacle("site-office", {6.0, 3.0, 3.0}, site.office, "");
    if (site.cranes.size() > 1) {
        const Crane& second = site.cranes[1];
        obstacle("truck-2", {kBedLength, kBedWidth, kBedHeight}, {second.pickAt.x, second.pickAt.y, kBedHeight / 2}, "");
    }
}

void writePallet(const Component& c, std::string& out) {
    out += "    boxes:\n";
    for (double y : {-0.45, 0.0, 0.45})
        out += fmt::format("      - {{box: [1.2000, 0.1000, 0.1000], pose: \"{}\"}}\n", poseText({{0.0, y, -0.022}, 0.0}));
    out += fmt::format("      - {{box: [1.2000, 1.0000, 0.0440], pose: \"{}\"}}\n", poseText({{0.0, 0.0, 0.05}, 0.0}));
    out += fmt::format("      - {{box: {}, pose: \"{}\"}}\n", boxText({kMaterialLength, kMaterialWidth, kMaterialHeight}),
                       poseText({{0.0, 0.0, kPalletHalfHeight + kMaterialHeight / 2}, 0.0}));
    out += fmt::format("    mass: {:.0f} kg\n", c.mass);
}

void writeComponents(const BuildingParameters& p, const std::vector<Component>& components, std::string& out) {
    out += "components:\n";
    for (const Component& c : components) {
        static constexpr std::array<const char*, 4> kinds{"wall_panel", "floor_slab", "balcony_slab", "pallet"};
        static constexpr std::array<const char*, 4> colours{kWallColour, kSlabColour, kBalconyColour, kPalletColour};
        const auto k = static_cast<std::size_t>(c.kind);
        out += fmt::format("  {}:\n    kind: {}\n", c.id, kinds[k]);
        if (c.kind == Kind::pallet) {
            writePallet(c, out);
        } else {
            out += fmt::format("    box: {}\n    density: {:.0f} kg/m3\n", boxText(c.size), p.density);
        }
        out += fmt::format("    delivery: \"{}\"\n    placement: \"{}\"\n", poseText(c.delivery), poseText(c.placement));
        out += fmt::format("    hold: \"{}\"\n    colour: \"{}\"\n", poseText({{c.holdAlong, 0.0, c.hold}, 0.0}), colours[k]);
    }
}

void writeAgents(const BuildingParameters& p, const Site& site, std::string& out) {
    out += "agents:\n";
    for (const Crane& crane : site.cranes) {
        // It starts and ends with its hook 30 m above the middle of its bed.
        const double slew = slewTowards(crane, crane.pickAt), radius = horizontalDistance(crane.base, crane.pickAt);
        out +=
            fmt::format("  {}:\n    robot: \"{}\"\n    behaviour: \"{}/tower-crane.site.motion\"\n", crane.id, craneFileName(p), p.behavioursFolder);
        out += fmt::format("    placement: \"{}\"\n", poseText({crane.base, 0.0}));
        if (crane.heightSet) out += fmt::format("    configure: {{height: {} m}}\n", number(crane.figures.height));
        out += fmt::format("    initial: {{theta: {}, x: {}, z: {}}}\n", number(slew), number(radius), number(30.0));
        out += fmt::format("    home: \"{}\"\n", poseText({{crane.pickAt.x, crane.pickAt.y, 30.0}, 0.0}));
        // Two cranes' reaches overlap: each parks over its own truck after every task, its jib
        // out of the other's way (what a site's crane zoning asks of the drivers).
        if (site.cranes.size() > 1) out += "    go_home: after_each_task\n";
        out += fmt::format("    hourly_cost: {:.0f}\n", p.craneHourlyCost);
    }
    out += fmt::format("  tow-1:\n    robot: \"{}\"\n    behaviour: \"{}/tow-motor.motion\"\n", towMotorFileName(p), p.behavioursFolder);
    out += fmt::format("    placement: \"{}\"\n", poseText({site.towPark, 0.0}));
    out += fmt::format("    home: \"{}\"\n", poseText({{site.towPark.x + site.forkReach, site.towPark.y, 0.3}, 0.0}));
    out += fmt::format("    hourly_cost: {:.0f}\n", p.towMotorHourlyCost);
    for (const auto& [id, size] : {std::pair{"crew-a", p.crewASize}, std::pair{"crew-b", p.crewBSize}})
        out += fmt::format("  {}:\n    crew: {}\n    hourly_cost: {:.0f}\n", id, size, p.workerHourlyCost);
    if (site.cranes.size() > 1 && p.crewPerCrane)
        out += fmt::format("  crew-c:\n    crew: {}\n    hourly_cost: {:.0f}\n", p.crewASize, p.workerHourlyCost);
}

void writeZones(const BuildingParameters& p, const Site& site, std::string& out) {
    out += "keep_out:\n";
    out += fmt::format("  office-zone: {{box: [10.0000, 7.0000, 20.0000], pose: \"{}\", active: always}}\n",
                       poseText({{site.office.x, site.office.y, 10.0}, 0.0}));
    // While a floor's joints are grouted, no load comes within 4 m above that floor.
    for (int f = 0; f < p.stories; ++f)
        out += fmt::format("  grouting-{}: {{box: {}, pose: \"{}\", during: [G-{}]}}\n", floorName(f), boxText({site.length, p.unitDepth, 4.0}),
                           poseText({{site.length / 2, p.unitDepth / 2, floorLevel(p, f) + 2.0}, 0.0}), floorName(f));
}

std::string listText(const std::vector<std::string>& ids) {
    std::string s = "[";
    for (std::size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + ids[i];
    return s + "]";
}

void writeTasks(const std::vector<Task>& tasks, std::string& out) {
    out += "tasks:\n";
    for (const Task& t : tasks) {
        out += fmt::format("  - id: {}\n", t.id);
        if (t.component) out += fmt::format("    component: {}\n    robot: {}\n", t.component->id, t.robot);
        out += fmt::format("    crew: {}\n", t.crew);
        if (t.component) {
            if (t.steps.connect > 0) out += fmt::format("    connect: {}\n", durationText(t.steps.connect));
            if (t.steps.align > 0) out += fmt::format("    align: {}\n", durationText(t.steps.align));
            if (t.steps.disconnect > 0) out += fmt::format("    disconnect: {}\n", durationText(t.steps.disconnect));
        } else {
            out += fmt::format("    duration: {}\n", durationText(t.duration));
        }
        if (t.pick) out += fmt::format("    pick: \"{}\"\n", poseText(*t.pick));
        if (t.hold) out += fmt::format("    hold: \"{}\"\n", poseText({{0.0, 0.0, *t.hold}, 0.0}));
        if (t.place) out += fmt::format("    place: \"{}\"\n", poseText(*t.place));
        if (!t.final) out += "    final: false\n";
        if (!t.after.empty()) out += fmt::format("    after: {}\n", listText(t.after));
    }
}

}  // namespace

namespace {

// What the plan contains, of parameters already validated.
BuildingCounts counted(const BuildingParameters& parameters) {
    const int floors = parameters.stories, units = parameters.unitsPerFloor;
    BuildingCounts n;
    // A floor: 2 exterior panels a unit on each side, 3 panels on each of units + 1 cross walls, 2 interior walls a unit.
    n.wallPanels = floors * (4 * units + 3 * (units + 1) + 2 * units);
    n.floorSlabs = floors * 6 * units;
    n.balconySlabs = floors * units;
    n.pallets = (floors - 1) * units;
    n.robotTasks = n.wallPanels + n.floorSlabs + n.balconySlabs + 2 * n.pallets;
    n.crewTasks = floors;
    return n;
}

}  // namespace

BuildingRobotFiles buildingRobotFiles(const BuildingParameters& p, const fs::path& planFolder) {
    return {(planFolder / craneFileName(p)).lexically_normal(), (planFolder / towMotorFileName(p)).lexically_normal()};
}

BuildingCounts countBuilding(const BuildingParameters& parameters, const fs::path& planFolder) {
    validate(parameters, robotsOf(parameters, planFolder));
    return counted(parameters);
}

std::string generateBuildingPlan(const BuildingParameters& parameters, const fs::path& planFolder) {
    const Layout layout = layOut(parameters, robotsOf(parameters, planFolder));
    const BuildingCounts n = counted(parameters);
    std::string out;
    out += "# rubicon task plan (docs/task-plans.md), written by the demonstration-building generator\n";
    out += "# (docs/demo-building.md). Regenerate it rather than edit it.\n";
    out += fmt::format("plan: {}\n", parameters.name);
    out += fmt::format(
        "description: >-\n  A wall-type precast concrete (WR-PC) apartment block: {} stories of {} units, {} wall panels, {} floor "
        "and roof slabs, {} balcony slabs and {} pallets of interior materials, erected by {} tower crane{}, a tow-motor "
        "and two crews.\n",
        parameters.stories, parameters.unitsPerFloor, n.wallPanels, n.floorSlabs, n.balconySlabs, n.pallets, parameters.cranes,
        parameters.cranes == 1 ? "" : "s");
    out += "currency: JPY\nwait_limit: 10 min\n";
    writeSite(parameters, layout.site, out);
    writeComponents(parameters, layout.components, out);
    writeAgents(parameters, layout.site, out);
    writeZones(parameters, layout.site, out);
    writeTasks(layout.tasks, out);
    return out;
}

}  // namespace rubicon::scenes
