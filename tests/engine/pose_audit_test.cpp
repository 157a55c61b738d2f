// The audit of recorded poses (engine::auditPoses): screw motion between keyframes, contact
// episodes with their depth, what is tested against what.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubicon/engine/pose_audit.hpp"

using namespace rubicon::engine;
using Kind = AuditedBody::Kind;

namespace {

Pose at(const Eigen::Vector3d& position, double turnZ = 0.0) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(turnZ, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.translation() = position;
    return p;
}

AuditedBody boxBody(const std::string& name, const std::string& group, Kind kind, const Eigen::Vector3d& half, const Pose& offset, const Pose& pose) {
    AuditedBody b;
    b.name = name;
    b.group = group;
    b.kind = kind;
    b.pieces.push_back({BoxShape{half}, offset});
    b.keys.push_back({0.0, 0.0, pose});
    return b;
}

// A jib-like box 20 m out on an arm, turned 90 degrees about the vertical axis in one key, and a
// post standing on its arc half-way (at 45 degrees): the chord between the two end poses passes
// the post 5.9 m inside it, so a straight-line interpolation misses it; the screw does not.
PoseAuditInput slewPastPost(double postRadius) {
    PoseAuditInput input;
    AuditedBody jib = boxBody("crane jib", "crane", Kind::robot_part, {0.5, 0.5, 0.5}, at({20, 0, 0}), Pose::Identity());
    jib.keys.push_back({0.0, 10.0, at({0, 0, 0}, std::numbers::pi / 2)});
    input.bodies.push_back(std::move(jib));
    const double a = std::numbers::pi / 4;
    input.bodies.push_back(
        boxBody("post", "post", Kind::site, {0.1, 0.1, 3}, Pose::Identity(), at({postRadius * std::cos(a), postRadius * std::sin(a), 0})));
    input.tasks.push_back({"T-slew", "crane", 0.0, 10.0});
    return input;
}

}  // namespace

TEST(PoseAudit, ScrewMotionFollowsTheArcOfATurn) {
    const Pose from = at({20, 0, 5}), to = at({0, 20, 5}, std::numbers::pi / 2);
    // A turn of the frame about the site's z axis: the body's origin goes round the axis.
    const Pose origin = at({0, 0, 0}, std::numbers::pi / 2) * from;
    ASSERT_TRUE(origin.isApprox(to, 1e-12));
    for (double f : {0.25, 0.5, 0.75}) {
        const Pose mid = screwInterpolate(from, to, f);
        EXPECT_NEAR(mid.translation().head<2>().norm(), 20.0, 1e-9) << f;
        EXPECT_NEAR(std::atan2(mid.translation().y(), mid.translation().x()), f * std::numbers::pi / 2, 1e-9) << f;
        EXPECT_NEAR(mid.translation().z(), 5.0, 1e-9);
    }
    // A slide is a straight line; a turn and a slide along the axis, a helix.
    const Pose slide = screwInterpolate(at({1, 2, 3}), at({1, 2, 7}), 0.25);
    EXPECT_TRUE(slide.translation().isApprox(Eigen::Vector3d(1, 2, 4), 1e-12));
    const Pose helix = screwInterpolate(at({20, 0, 0}), at({0, 0, 4}) * at({0, 0, 0}, std::numbers::pi) * at({20, 0, 0}), 0.5);
    EXPECT_TRUE(helix.translation().isApprox(Eigen::Vector3d(0, 20, 2), 1e-9)) << helix.translation().transpose();
}

TEST(PoseAudit, ATurnSampledOnItsArcFindsAPostTheChordWouldMiss) {
    // The chord's midpoint is 14.1 m from the axis, the post at 20 m: straight-line interpolation
    // would pass 5.9 m inside it.
    const PoseAuditReport report = auditPoses(slewPastPost(20.0));
    ASSERT_EQ(report.findings.size(), 1u);
    const PoseAuditFinding& f = report.findings.front();
    EXPECT_EQ(f.task, "T-slew");
    EXPECT_EQ(f.body, "crane jib");
    EXPECT_EQ(f.other, "post");
    // Deepest half-way through the turn (at 45 degrees): the post's full width inside the box.
    EXPECT_NEAR(f.time, 5.0, 0.05);
    EXPECT_GT(f.depth, 0.15);
    // The samples: a 31.4 m arc of the box's far corner at 2.5 mm.
    EXPECT_GT(report.samples, 12000u);
    // A post just off the arc, beyond the box's reach: clean.
    EXPECT_TRUE(auditPoses(slewPastPost(21.0)).clean());
}

TEST(PoseAudit, AThinSheetCrossedInOneKeyIsFoundAtTheResolution) {
    PoseAuditInput input;
    AuditedBody box = boxBody("tow hook", "tow", Kind::robot_part, {0.2, 0.2, 0.2}, Pose::Identity(), at({0, 0, 1}));
    box.keys.push_back({0.0, 1.0, at({10, 0, 1})});
    input.bodies.push_back(std::move(box));
    input.bodies.push_back(boxBody("sheet", "sheet", Kind::site, {0.004, 2, 2}, Pose::Identity(), at({5, 0, 1})));
    AuditSettings settings;
    const PoseAuditReport fine = auditPoses(input, settings);
    ASSERT_EQ(fine.findings.size(), 1u);
    EXPECT_GT(fine.findings.front().depth, 0.005);
    EXPECT_NEAR(fine.findings.front().time, 0.5, 0.03);
}

TEST(PoseAudit, APlantedOverlapIsFoundWithItsDepthAndTouchingIsNot) {
    auto input = [](double overlap) {
        PoseAuditInput in;
        // A panel 3 m wide set beside a wall: `overlap` metres of it inside the wall.
        AuditedBody panel = boxBody("W-2", "W-2", Kind::component, {1.5, 0.1, 1}, Pose::Identity(), at({0, 0, 1}));
        panel.keys.front() = {5.0, 5.0, at({0, 0.2 - overlap, 1})};
        panel.presence.push_back({5.0, std::numeric_limits<double>::infinity(), "", "T-2"});
        in.bodies.push_back(std::move(panel));
        AuditedBody wall = boxBody("W-1", "W-1", Kind::component, {1.5, 0.1, 1}, Pose::Identity(), at({0, 0, 1}));
        wall.presence.push_back({0.0, std::numeric_limits<double>::infinity(), "", "T-1"});
        in.bodies.push_back(std::move(wall));
        return in;
    };
    const PoseAuditReport planted = auditPoses(input(0.030));
    ASSERT_EQ(planted.findings.size(), 1u);
    EXPECT_EQ(planted.findings.front().task, "T-2");
    EXPECT_EQ(planted.findings.front().body, "W-2");
    EXPECT_EQ(planted.findings.front().other, "W-1");
    EXPECT_NEAR(planted.findings.front().depth, 0.030, 1e-4);
    EXPECT_NEAR(planted.findings.front().time, 5.0, 1e-12);
    // Touching, and overlapping within the tolerance: no finding, but the overlap is seen.
    const PoseAuditReport touching = auditPoses(input(0.0));
    EXPECT_TRUE(touching.clean());
    const PoseAuditReport within = auditPoses(input(0.003));
    EXPECT_TRUE(within.clean());
    EXPECT_NEAR(within.deepest, 0.003, 1e-4);
}

TEST(PoseAudit, ALoadIsNotTestedAgainstItsOwnRobotButAgainstOthers) {
    PoseAuditInput input;
    input.bodies.push_back(boxBody("crane hook", "crane", Kind::robot_part, {0.3, 0.3, 0.3}, Pose::Identity(), at({0, 0, 2})));
    input.bodies.push_back(boxBody("crane-2 hook", "crane-2", Kind::robot_part, {0.3, 0.3, 0.3}, Pose::Identity(), at({0.75, 0, 2})));
    AuditedBody load = boxBody("P-1", "P-1", Kind::component, {0.5, 0.5, 0.5}, Pose::Identity(), at({0, 0, 2}));
    load.presence.push_back({0.0, std::numeric_limits<double>::infinity(), "crane", "T-1"});
    input.bodies.push_back(std::move(load));
    const PoseAuditReport report = auditPoses(input);
    ASSERT_EQ(report.findings.size(), 1u);
    EXPECT_EQ(report.findings.front().body, "crane-2 hook");
    EXPECT_EQ(report.findings.front().other, "P-1");
    EXPECT_EQ(report.findings.front().task, "T-1");  // crane-2 runs no task: the load's
}

TEST(PoseAudit, ARopeEndOnAPartTurnsWithIt) {
    // A rope hangs from a trolley 20 m out; the trolley slews 90 degrees. The rope's lower end
    // moves with the trolley's screw, on the arc; a post on the arc at 45 degrees is found.
    PoseAuditInput input;
    AuditedBody trolley = boxBody("crane trolley", "crane", Kind::robot_part, {0.3, 0.3, 0.3}, at({20, 0, 30}), Pose::Identity());
    trolley.keys.push_back({0.0, 10.0, at({0, 0, 0}, std::numbers::pi / 2)});
    input.bodies.push_back(std::move(trolley));
    AuditedBody rope;
    rope.name = "crane rope";
    rope.group = "crane";
    rope.kind = Kind::rope;
    rope.ropeRadius = 0.05;
    rope.ropeKeys.push_back({0.0, 0.0, {20, 0, 30}, {20, 0, 2}});
    rope.ropeKeys.push_back({0.0, 10.0, {0, 20, 30}, {0, 20, 2}});
    input.bodies.push_back(std::move(rope));
    const double a = std::numbers::pi / 4;
    input.bodies.push_back(boxBody("post", "post", Kind::site, {0.1, 0.1, 3}, Pose::Identity(), at({20 * std::cos(a), 20 * std::sin(a), 0})));
    const PoseAuditReport report = auditPoses(input);
    ASSERT_EQ(report.findings.size(), 1u);
    EXPECT_EQ(report.findings.front().body, "crane rope");
    EXPECT_NEAR(report.findings.front().time, 5.0, 0.1);
}
