// Replay files (docs/replay-format.md): round trips, the byte layout, determinism, every refusal
// the reader makes, and the state a renderer keeps.

#include "rubicon/scenes/replay.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "test_support.hpp"

namespace rubicon::scenes {
namespace {

constexpr std::uint32_t jib = 0, hoistRope = 1, panel = 2, fence = 3;

engine::Pose rotatedAboutZ(double angle, const Eigen::Vector3d& translation) {
    engine::Pose pose = engine::Pose::Identity();
    pose.translation() = translation;
    pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return pose;
}

ReplayBody bodyOf(const std::string& name, ReplayBody::Kind kind, const std::string& owner) {
    ReplayBody body;
    body.name = name;
    body.kind = kind;
    body.owner = owner;
    return body;
}

ReplayFrame eventsAt(double time, std::vector<ReplayEvent> events) {
    ReplayFrame frame;
    frame.time = time;
    frame.events = std::move(events);
    return frame;
}

// One body of every kind, with every kind of shape.
ReplayHeader sampleHeader() {
    ReplayHeader header;
    header.plan = "two-storey demo";
    ReplayBody jibBody = bodyOf("crane-1 jib", ReplayBody::Kind::robot_part, "crane-1");
    jibBody.pieces.push_back({engine::BoxShape{Eigen::Vector3d(20.0, 0.6, 0.9)}, rotatedAboutZ(0.5, {10.0, 0.0, 30.0})});
    jibBody.pieces.push_back({engine::CylinderShape{0.3, 1.5}, engine::Pose::Identity()});
    jibBody.colour = {0.9f, 0.8f, 0.1f};
    ReplayBody rope = bodyOf("crane-1 hoist rope", ReplayBody::Kind::rope, "crane-1");
    rope.ropeRadius = 0.012;
    ReplayBody wall = bodyOf("W-1-01-A", ReplayBody::Kind::component, "W-1-01-A");
    wall.componentKind = "wall_panel";
    wall.pieces.push_back(
        {engine::ConvexHullShape{{{-2.5, -0.09, -1.35}, {2.5, -0.09, -1.35}, {0.0, 0.09, 1.35}, {0.0, 0.0, 1.35}}}, engine::Pose::Identity()});
    wall.colour = {0.7f, 0.7f, 0.65f};
    ReplayBody site = bodyOf("site fence", ReplayBody::Kind::site, "");
    site.pieces.push_back({engine::BoxShape{Eigen::Vector3d(50.0, 0.05, 1.0)}, rotatedAboutZ(0.0, {0.0, -40.0, 1.0})});
    header.bodies = {jibBody, rope, wall, site};
    header.meta = R"({"tasks":[{"component":"W-1-01-A","id":"T1"}]})";
    return header;
}

BodyPose poseOf(std::uint32_t body, const Eigen::Vector3d& position, double yaw) {
    return {body, position, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
}

// A task starts, its panel appears and is lifted, and is placed; two frames share a time.
std::vector<ReplayFrame> sampleFrames() {
    std::vector<ReplayFrame> frames(3);
    frames[0].time = 0.0;
    frames[0].poses = {poseOf(jib, {0, 0, 30}, 0.0), poseOf(panel, {25.5, -3.25, 1.35}, 1.0), poseOf(fence, {0, -40, 1}, 0.0)};
    frames[0].ropes = {{hoistRope, {20, 0, 29.5}, {20, 0, 3}}};
    frames[0].events = {{ReplayEventKind::task_started, 0, panel}, {ReplayEventKind::component_appeared, 0, panel}};
    frames[1].time = 12.5;
    frames[1].poses = {poseOf(jib, {0, 0, 30}, -2.0), poseOf(panel, {-3.125, 7.75, 12.0}, -2.0)};
    frames[1].ropes = {{hoistRope, {-3.125, 7.75, 29.5}, {-3.125, 7.75, 13.35}}};
    frames[1].events = {{ReplayEventKind::component_attached, 0, panel}};
    frames[2].time = 12.5;
    frames[2].events = {{ReplayEventKind::component_placed, 0, panel}, {ReplayEventKind::task_ended, 0, panel}};
    return frames;
}

std::string writeReplay(const ReplayHeader& header, const std::vector<ReplayFrame>& frames) {
    std::ostringstream out(std::ios::binary);
    ReplayWriter writer(out, header);
    for (const ReplayFrame& frame : frames) writer.write(frame);
    writer.finish();
    return out.str();
}

struct ReadBack {
    ReplayHeader header;
    std::vector<ReplayFrame> frames;
};

ReadBack readReplay(std::istream& in) {
    ReplayReader reader(in, "test.replay");
    ReadBack result{reader.header(), {}};
    while (std::optional<ReplayFrame> frame = reader.next()) result.frames.push_back(std::move(*frame));
    EXPECT_FALSE(reader.next()) << "next() after the end record must stay at the end";
    return result;
}

ReadBack readReplay(const std::string& bytes) {
    std::istringstream in(bytes, std::ios::binary);
    return readReplay(in);
}

void expectSameHeader(const ReplayHeader& expected, const ReplayHeader& actual) {
    EXPECT_EQ(actual.plan, expected.plan);
    EXPECT_EQ(actual.meta, expected.meta);
    ASSERT_EQ(actual.bodies.size(), expected.bodies.size());
    for (std::size_t b = 0; b < expected.bodies.size(); ++b) {
        SCOPED_TRACE(expected.bodies[b].name);
        const ReplayBody &e = expected.bodies[b], &a = actual.bodies[b];
        EXPECT_EQ(a.name, e.name);
        EXPECT_EQ(a.kind, e.kind);
        EXPECT_EQ(a.owner, e.owner);
        EXPECT_EQ(a.componentKind, e.componentKind);
        EXPECT_EQ(a.ropeRadius, e.ropeRadius);
        EXPECT_EQ(a.colour.r, e.colour.r);
        EXPECT_EQ(a.colour.g, e.colour.g);
        EXPECT_EQ(a.colour.b, e.colour.b);
        ASSERT_EQ(a.pieces.size(), e.pieces.size());
        for (std::size_t p = 0; p < e.pieces.size(); ++p) {
            ASSERT_EQ(a.pieces[p].shape.index(), e.pieces[p].shape.index());
            EXPECT_TRUE(a.pieces[p].offset.isApprox(e.pieces[p].offset, 1e-12));
            if (const auto* box = std::get_if<engine::BoxShape>(&e.pieces[p].shape)) {
                EXPECT_EQ(std::get<engine::BoxShape>(a.pieces[p].shape).halfExtents, box->halfExtents);
            } else if (const auto* cylinder = std::get_if<engine::CylinderShape>(&e.pieces[p].shape)) {
                EXPECT_EQ(std::get<engine::CylinderShape>(a.pieces[p].shape).radius, cylinder->radius);
                EXPECT_EQ(std::get<engine::CylinderShape>(a.pieces[p].shape).halfLength, cylinder->halfLength);
            } else {
                EXPECT_EQ(std::get<engine::ConvexHullShape>(a.pieces[p].shape).points, std::get<engine::ConvexHullShape>(e.pieces[p].shape).points);
            }
        }
    }
}

// Positions come back as float32: within 0.1 mm on a site a kilometre across.
void expectSameFrames(const std::vector<ReplayFrame>& expected, const std::vector<ReplayFrame>& actual) {
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t f = 0; f < expected.size(); ++f) {
        SCOPED_TRACE(testing::Message() << "frame " << f);
        const ReplayFrame &e = expected[f], &a = actual[f];
        EXPECT_EQ(a.time, e.time);
        ASSERT_EQ(a.poses.size(), e.poses.size());
        for (std::size_t i = 0; i < e.poses.size(); ++i) {
            EXPECT_EQ(a.poses[i].body, e.poses[i].body);
            EXPECT_LT((a.poses[i].position - e.poses[i].position).norm(), 1e-5);
            EXPECT_LT(a.poses[i].orientation.angularDistance(e.poses[i].orientation), 1e-6);
            EXPECT_NEAR(a.poses[i].orientation.norm(), 1.0, 1e-12);
        }
        ASSERT_EQ(a.ropes.size(), e.ropes.size());
        for (std::size_t i = 0; i < e.ropes.size(); ++i) {
            EXPECT_EQ(a.ropes[i].body, e.ropes[i].body);
            EXPECT_LT((a.ropes[i].from - e.ropes[i].from).norm(), 1e-5);
            EXPECT_LT((a.ropes[i].to - e.ropes[i].to).norm(), 1e-5);
        }
        ASSERT_EQ(a.events.size(), e.events.size());
        for (std::size_t i = 0; i < e.events.size(); ++i) {
            EXPECT_EQ(a.events[i].kind, e.events[i].kind);
            EXPECT_EQ(a.events[i].task, e.events[i].task);
            EXPECT_EQ(a.events[i].body, e.events[i].body);
        }
    }
}

std::uint32_t u32At(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 4; i-- > 0;) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
}
void putU32(std::string& bytes, std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) bytes[at + i] = static_cast<char>((v >> (8 * i)) & 0xFFu);
}
void putF64(std::string& bytes, std::size_t at, double v) {
    char raw[8];
    std::memcpy(raw, &v, sizeof raw);  // the test machine is little-endian, as the file is
    bytes.replace(at, sizeof raw, raw, sizeof raw);
}

// A replay with the given header text and no frames, made by hand as another writer would.
std::string replayWithHeader(const std::string& json) {
    std::string bytes("RUBICON-REPLAY\0\0", 16);
    bytes += std::string(8, '\0') + json + std::string(17, '\0');
    putU32(bytes, 16, 2);
    putU32(bytes, 20, static_cast<std::uint32_t>(json.size()));
    return bytes;
}

// The documented size of a frame record.
std::size_t frameSize(const ReplayFrame& frame) {
    return 1 + 8 + 4 + 32 * frame.poses.size() + 4 + 28 * frame.ropes.size() + 4 + 9 * frame.events.size();
}
std::size_t firstRecord(const std::string& bytes) { return 24 + u32At(bytes, 20); }

// Reads the whole replay expecting a refusal; returns the message.
std::string refusal(const std::string& bytes) {
    std::istringstream in(bytes, std::ios::binary);
    try {
        ReplayReader reader(in, "bad.replay");
        while (reader.next()) {}
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "the replay was accepted";
    return {};
}

// ---- round trips and layout ----------------------------------------------------------------

TEST(ReplayFile, RoundTripsThroughAStringStream) {
    const ReplayHeader header = sampleHeader();
    const std::vector<ReplayFrame> frames = sampleFrames();
    ReadBack back = readReplay(writeReplay(header, frames));
    expectSameHeader(header, back.header);
    expectSameFrames(frames, back.frames);
}

TEST(ReplayFile, RoundTripsThroughAFile) {
    const std::filesystem::path path = test::temporaryFolder() / "demo.replay";
    const ReplayHeader header = sampleHeader();
    const std::vector<ReplayFrame> frames = sampleFrames();
    {
        std::ofstream out(path, std::ios::binary);
        ReplayWriter writer(out, header);
        for (const ReplayFrame& frame : frames) writer.write(frame);
        writer.finish();
        EXPECT_EQ(writer.bytesWritten(), writeReplay(header, frames).size());
    }
    EXPECT_EQ(std::filesystem::file_size(path), writeReplay(header, frames).size());
    std::ifstream in(path, std::ios::binary);
    ReadBack back = readReplay(in);
    expectSameHeader(header, back.header);
    expectSameFrames(frames, back.frames);
}

TEST(ReplayFile, HasTheDocumentedLayout) {
    const std::vector<ReplayFrame> frames = sampleFrames();
    const std::string bytes = writeReplay(sampleHeader(), frames);
    EXPECT_EQ(bytes.substr(0, 16), std::string("RUBICON-REPLAY\0\0", 16));
    EXPECT_EQ(u32At(bytes, 16), 2u);
    const std::string json = bytes.substr(24, u32At(bytes, 20));
    EXPECT_EQ(json.front(), '{');
    EXPECT_EQ(json.back(), '}');
    // Compact, keys sorted, the colour as the shortest decimal of its float.
    EXPECT_NE(json.find(R"("bodies":[{"colour":[0.9,0.8,0.1],"componentKind":"","kind":"robot_part")"), std::string::npos) << json;
    EXPECT_NE(json.find(R"("meta":{"tasks":[{"component":"W-1-01-A","id":"T1"}]},"plan":"two-storey demo"})"), std::string::npos) << json;
    std::size_t expectedSize = 24 + json.size() + 17;  // the end record: its type and the run id
    for (const ReplayFrame& frame : frames) expectedSize += frameSize(frame);
    EXPECT_EQ(bytes.size(), expectedSize);
    const std::size_t first = firstRecord(bytes);
    EXPECT_EQ(bytes[first], 1);
    EXPECT_EQ(u32At(bytes, first + 9), 3u);    // poses in the first frame
    EXPECT_EQ(u32At(bytes, first + 13), jib);  // its first pose's body
    EXPECT_EQ(bytes[first + frameSize(frames[0])], 1);
    EXPECT_EQ(bytes[bytes.size() - 17], 0);
}

TEST(ReplayFile, TheEndRecordNamesTheRun) {
    io::Digest run;
    for (std::size_t i = 0; i < run.bytes.size(); ++i) run.bytes[i] = static_cast<std::uint8_t>(0xA0 + i);
    std::ostringstream out(std::ios::binary);
    ReplayWriter writer(out, sampleHeader());
    for (const ReplayFrame& frame : sampleFrames()) writer.write(frame);
    writer.finish(run);
    const std::string bytes = out.str();
    EXPECT_EQ(bytes.substr(bytes.size() - 16), std::string(reinterpret_cast<const char*>(run.bytes.data()), 16));
    {
        std::istringstream in(bytes, std::ios::binary);
        ReplayReader reader(in, "run.replay");
        reader.expectRun(run);
        while (reader.next()) {}
        ASSERT_TRUE(reader.runId().has_value());
        EXPECT_EQ(*reader.runId(), run);
    }
    // Read as another run's replay, it is refused at its end record.
    io::Digest other = run;
    other.bytes[0] ^= 1;
    std::istringstream in(bytes, std::ios::binary);
    ReplayReader reader(in, "run.replay");
    reader.expectRun(other);
    try {
        while (reader.next()) {}
        FAIL() << "another run's replay was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  fmt::format("run.replay: byte {}: this replay is of run {}, not of run {} (the run folder's)", bytes.size() - 16, run.hex(),
                              other.hex()));
    }
    // An end record cut short is truncated.
    EXPECT_EQ(refusal(bytes.substr(0, bytes.size() - 3)),
              fmt::format("bad.replay: byte {}: truncated end record (the file ends at byte {})", bytes.size() - 17, bytes.size() - 3));
}

TEST(ReplayFile, NamesKindsAsTheFormatDoes) {
    EXPECT_STREQ(replayBodyKindName(ReplayBody::Kind::robot_part), "robot_part");
    EXPECT_STREQ(replayBodyKindName(ReplayBody::Kind::site), "site");
    EXPECT_STREQ(replayEventKindName(ReplayEventKind::task_rejected), "task_rejected");
    EXPECT_STREQ(replayEventKindName(ReplayEventKind::component_released), "component_released");
}

TEST(ReplayFile, EmptyMetaAndNoFrames) {
    ReplayHeader header = sampleHeader();
    header.meta.clear();
    const std::string bytes = writeReplay(header, {});
    EXPECT_EQ(bytes.find("\"meta\""), std::string::npos);
    ReadBack back = readReplay(bytes);
    EXPECT_TRUE(back.header.meta.empty());
    EXPECT_TRUE(back.frames.empty());
}

TEST(ReplayFile, MetaComesBackCompactWithSortedKeys) {
    ReplayHeader header = sampleHeader();
    header.meta = R"({ "tasks": [ {"id": "T1", "component": "W-1-01-A"} ],
                       "currency": "JPY" })";
    EXPECT_EQ(readReplay(writeReplay(header, {})).header.meta, R"({"currency":"JPY","tasks":[{"component":"W-1-01-A","id":"T1"}]})");
}

TEST(ReplayFile, IdenticalInputGivesIdenticalBytes) {
    EXPECT_EQ(writeReplay(sampleHeader(), sampleFrames()), writeReplay(sampleHeader(), sampleFrames()));
}

TEST(ReplayFile, EqualRotationsAndZerosGiveEqualBytes) {
    std::vector<ReplayFrame> frames = sampleFrames();
    std::vector<ReplayFrame> flipped = frames;
    for (BodyPose& pose : flipped[0].poses) pose.orientation.coeffs() *= -3.0;  // -3q is the same rotation
    flipped[1].poses[0].position.x() = -0.0;
    frames[1].poses[0].position.x() = 0.0;
    EXPECT_EQ(writeReplay(sampleHeader(), frames), writeReplay(sampleHeader(), flipped));
    ReadBack back = readReplay(writeReplay(sampleHeader(), flipped));
    for (const BodyPose& pose : back.frames[0].poses) EXPECT_GE(pose.orientation.w(), 0.0);
}

// ---- the writer ----------------------------------------------------------------------------

TEST(ReplayWriter, RefusesTimeGoingBackAndKeepsTheFileValid) {
    std::ostringstream out(std::ios::binary);
    ReplayWriter writer(out, sampleHeader());
    std::vector<ReplayFrame> frames = sampleFrames();
    writer.write(frames[1]);
    EXPECT_THROW(writer.write(frames[0]), std::invalid_argument);
    ReplayFrame notFinite = frames[2];
    notFinite.time = std::nan("");
    EXPECT_THROW(writer.write(notFinite), std::invalid_argument);
    writer.write(frames[2]);
    writer.finish();
    ReadBack back = readReplay(out.str());
    expectSameFrames({frames[1], frames[2]}, back.frames);
}

TEST(ReplayWriter, RefusesBodiesOutsideTheHeaderAndMisusedRopes) {
    std::ostringstream out(std::ios::binary);
    ReplayWriter writer(out, sampleHeader());
    const auto bytesBefore = writer.bytesWritten();
    ReplayFrame frame;
    frame.poses = {poseOf(4, {0, 0, 0}, 0.0)};
    EXPECT_THROW(writer.write(frame), std::invalid_argument);
    frame.poses = {poseOf(hoistRope, {0, 0, 0}, 0.0)};
    EXPECT_THROW(writer.write(frame), std::invalid_argument);
    frame.poses.clear();
    frame.ropes = {{jib, {0, 0, 0}, {0, 0, 1}}};
    EXPECT_THROW(writer.write(frame), std::invalid_argument);
    frame.ropes.clear();
    frame.events = {{ReplayEventKind::component_placed, 0, 17}};
    EXPECT_THROW(writer.write(frame), std::invalid_argument);
    frame.events = {{static_cast<ReplayEventKind>(9), 0, panel}};
    EXPECT_THROW(writer.write(frame), std::invalid_argument);
    frame.events.clear();
    frame.poses = {poseOf(jib, {1e39, 0, 0}, 0.0)};
    EXPECT_THROW(writer.write(frame), std::invalid_argument);
    frame.poses = {{jib, {0, 0, 0}, Eigen::Quaterniond(0, 0, 0, 0)}};
    EXPECT_THROW(writer.write(frame), std::invalid_argument);
    EXPECT_EQ(writer.bytesWritten(), bytesBefore) << "a refused frame must write nothing";
}

TEST(ReplayWriter, RefusesMetaThatIsNotAJsonObject) {
    std::ostringstream out(std::ios::binary);
    ReplayHeader header = sampleHeader();
    header.meta = "[1, 2]";
    EXPECT_THROW(ReplayWriter(out, header), std::invalid_argument);
    header.meta = "{not json";
    EXPECT_THROW(ReplayWriter(out, header), std::invalid_argument);
    // Deeper than the reader accepts: refused when writing, not found when reading.
    header.meta = "{\"a\":" + std::string(300, '[') + std::string(300, ']') + "}";
    EXPECT_THROW(ReplayWriter(out, header), std::invalid_argument);
    EXPECT_TRUE(out.str().empty());
}

TEST(ReplayReader, RefusesJsonNestedTooDeep) {
    const std::string json = R"({"bodies":[],"plan":"p","meta":{"a":)" + std::string(300, '[') + std::string(300, ']') + "}}";
    const std::string bytes = replayWithHeader(json);
    EXPECT_EQ(refusal(bytes), "bad.replay: byte 24: the header's JSON is nested more than 256 deep");
}

TEST(ReplayWriter, FinishIsIdempotentAndEndsWriting) {
    std::ostringstream out(std::ios::binary);
    ReplayWriter writer(out, sampleHeader());
    writer.write(sampleFrames()[0]);
    writer.finish();
    const std::string once = out.str();
    writer.finish();
    EXPECT_EQ(out.str(), once);
    EXPECT_THROW(writer.write(sampleFrames()[1]), std::logic_error);
    EXPECT_EQ(readReplay(once).frames.size(), 1u);
}

TEST(ReplayWriter, AnUnfinishedReplayReadsAsTruncated) {
    std::ostringstream out(std::ios::binary);
    {
        ReplayWriter writer(out, sampleHeader());
        writer.write(sampleFrames()[0]);
    }
    const std::string bytes = out.str();
    EXPECT_EQ(refusal(bytes), fmt::format("bad.replay: byte {}: truncated replay: the end record is missing", bytes.size()));
}

// ---- the reader's refusals -----------------------------------------------------------------

TEST(ReplayReader, RefusesTheWrongMagic) {
    std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    bytes[8] = 'X';
    EXPECT_EQ(refusal(bytes), "bad.replay: byte 0: not a rubicon replay (the magic 'RUBICON-REPLAY' is missing)");
    EXPECT_NE(refusal("{\"plan\": 1}").find("byte 0: not a rubicon replay"), std::string::npos);
}

TEST(ReplayReader, RefusesAnUnknownVersion) {
    std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    putU32(bytes, 16, 1);
    EXPECT_EQ(refusal(bytes), "bad.replay: byte 16: unknown replay format version 1 (this rubicon reads version 2)");
}

TEST(ReplayReader, RefusesAnOverlongHeaderWithoutReadingIt) {
    std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    putU32(bytes, 20, (256u << 20) + 1);
    EXPECT_NE(refusal(bytes).find("byte 20: the header claims 268435457 bytes"), std::string::npos);
}

TEST(ReplayReader, RefusesATruncatedHeader) {
    const std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    EXPECT_EQ(refusal(bytes.substr(0, 100)), "bad.replay: byte 24: truncated header (the file ends at byte 100)");
    EXPECT_EQ(refusal(bytes.substr(0, 20)), "bad.replay: byte 0: truncated header (the file ends at byte 20)");
    EXPECT_EQ(refusal(""), "bad.replay: byte 0: truncated header (the file ends at byte 0)");
}

TEST(ReplayReader, RefusesAHeaderThatIsNotJson) {
    std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    bytes[24 + 10] = '\x01';
    EXPECT_NE(refusal(bytes).find("bad.replay: byte 34: the header is not valid JSON"), std::string::npos);
}

TEST(ReplayReader, RefusesAHeaderMissingAField) {
    const std::string json = R"({"bodies":[{"kind":"robot_part","name":"jib"}],"plan":"p"})";
    const std::string bytes = replayWithHeader(json);
    EXPECT_EQ(refusal(bytes), "bad.replay: byte 24: header: body 0 has no 'owner'");
}

TEST(ReplayReader, RefusesATruncatedFrame) {
    const std::vector<ReplayFrame> frames = sampleFrames();
    const std::string bytes = writeReplay(sampleHeader(), frames);
    const std::size_t second = firstRecord(bytes) + frameSize(frames[0]);
    for (std::size_t cut : {second + 1, second + 20, second + frameSize(frames[1]) - 1}) {
        SCOPED_TRACE(cut);
        EXPECT_EQ(refusal(bytes.substr(0, cut)), fmt::format("bad.replay: byte {}: truncated frame (the file ends at byte {})", second, cut));
    }
}

TEST(ReplayReader, RefusesABodyIdOutOfRange) {
    std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    const std::size_t firstPoseBody = firstRecord(bytes) + 13;
    putU32(bytes, firstPoseBody, 4);
    EXPECT_EQ(refusal(bytes), fmt::format("bad.replay: byte {}: a pose names body 4, but the header has 4 bodies", firstPoseBody));
}

TEST(ReplayReader, RefusesRopePosesForBodiesThatAreNotRopes) {
    const std::vector<ReplayFrame> frames = sampleFrames();
    std::string bytes = writeReplay(sampleHeader(), frames);
    const std::size_t firstRopeBody = firstRecord(bytes) + 13 + 32 * frames[0].poses.size() + 4;
    ASSERT_EQ(u32At(bytes, firstRopeBody), hoistRope);
    putU32(bytes, firstRopeBody, jib);
    EXPECT_NE(refusal(bytes).find(fmt::format("byte {}: a rope pose names body 0 ('crane-1 jib'), which is not a rope", firstRopeBody)),
              std::string::npos);
}

TEST(ReplayReader, RefusesAnUnknownEventKind) {
    const std::vector<ReplayFrame> frames = sampleFrames();
    std::string bytes = writeReplay(sampleHeader(), frames);
    const std::size_t firstEvent = firstRecord(bytes) + frameSize(frames[0]) - 9 * frames[0].events.size();
    ASSERT_EQ(bytes[firstEvent], static_cast<char>(ReplayEventKind::task_started));
    bytes[firstEvent] = 8;
    EXPECT_EQ(refusal(bytes), fmt::format("bad.replay: byte {}: unknown event kind 8", firstEvent));
}

TEST(ReplayReader, RefusesTimeGoingBack) {
    const std::vector<ReplayFrame> frames = sampleFrames();
    std::string bytes = writeReplay(sampleHeader(), frames);
    const std::size_t thirdTime = firstRecord(bytes) + frameSize(frames[0]) + frameSize(frames[1]) + 1;
    putF64(bytes, thirdTime, 12.25);
    EXPECT_EQ(refusal(bytes), fmt::format("bad.replay: byte {}: the frame's time 12.25 s is before the previous frame's 12.5 s", thirdTime));
    putF64(bytes, thirdTime, std::numeric_limits<double>::infinity());
    EXPECT_EQ(refusal(bytes), fmt::format("bad.replay: byte {}: the frame's time is not finite", thirdTime));
}

TEST(ReplayReader, RefusesUnknownRecordsAndDataAfterTheEnd) {
    std::string bytes = writeReplay(sampleHeader(), {});
    EXPECT_EQ(refusal(bytes + "x"), fmt::format("bad.replay: byte {}: data after the end record", bytes.size()));
    bytes[bytes.size() - 17] = 2;
    EXPECT_NE(refusal(bytes).find(fmt::format("byte {}: unknown record type 2", bytes.size() - 17)), std::string::npos);
}

TEST(ReplayReader, MessagesAreLocatedDiagnostics) {
    std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    putU32(bytes, 16, 7);
    std::istringstream in(bytes, std::ios::binary);
    try {
        ReplayReader reader(in, "site/plan.replay");
        FAIL() << "the replay was accepted";
    } catch (const InputError& e) {
        ASSERT_EQ(e.diagnostics().errorCount(), 1u);
        EXPECT_EQ(e.diagnostics().all()[0].where.path(), "site/plan.replay");
        EXPECT_EQ(e.diagnostics().formatAll(), "site/plan.replay: error: byte 16: unknown replay format version 7 (this rubicon reads version 2)\n");
    }
}

// ---- the state a renderer keeps ------------------------------------------------------------

TEST(ReplayState, StartsWithIdentityPosesAndOnlyComponentsHidden) {
    ReplayState state(sampleHeader());
    EXPECT_EQ(state.time(), 0.0);
    EXPECT_TRUE(state.pose(jib).isApprox(engine::Pose::Identity()));
    EXPECT_EQ(state.rope(hoistRope), nullptr);
    EXPECT_TRUE(state.visible(jib));
    EXPECT_TRUE(state.visible(hoistRope));
    EXPECT_TRUE(state.visible(fence));
    EXPECT_FALSE(state.visible(panel));
    EXPECT_THROW(state.pose(4), std::out_of_range);
    EXPECT_THROW(state.visible(4), std::out_of_range);
}

TEST(ReplayState, KeepsEachBodysLatestPose) {
    const std::vector<ReplayFrame> frames = sampleFrames();
    ReplayState state(sampleHeader());
    state.apply(frames[0]);
    EXPECT_TRUE(state.visible(panel));
    EXPECT_TRUE(state.pose(panel).translation().isApprox(Eigen::Vector3d(25.5, -3.25, 1.35)));
    EXPECT_TRUE(state.pose(panel).linear().isApprox(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
    ASSERT_NE(state.rope(hoistRope), nullptr);
    EXPECT_EQ(state.rope(hoistRope)->to, Eigen::Vector3d(20, 0, 3));

    state.apply(frames[1]);
    state.apply(frames[2]);  // no poses: everything stays where frame 1 left it
    EXPECT_EQ(state.time(), 12.5);
    EXPECT_TRUE(state.pose(panel).translation().isApprox(Eigen::Vector3d(-3.125, 7.75, 12.0)));
    EXPECT_TRUE(state.pose(jib).linear().isApprox(Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix()));
    EXPECT_TRUE(state.pose(fence).translation().isApprox(Eigen::Vector3d(0, -40, 1)));
    EXPECT_EQ(state.rope(hoistRope)->from, Eigen::Vector3d(-3.125, 7.75, 29.5));
    EXPECT_TRUE(state.visible(panel)) << "a placed component stays";
}

TEST(ReplayState, ARejectedTaskTakesItsComponentAway) {
    ReplayState state(sampleHeader());
    state.apply(eventsAt(1.0, {{ReplayEventKind::task_started, 3, panel}, {ReplayEventKind::component_appeared, 3, panel}}));
    EXPECT_TRUE(state.visible(panel));
    state.apply(eventsAt(2.0, {{ReplayEventKind::task_rejected, 3, panel}, {ReplayEventKind::component_released, 3, panel}}));
    EXPECT_FALSE(state.visible(panel));
    EXPECT_TRUE(state.visible(jib));
    state.apply(eventsAt(3.0, {{ReplayEventKind::component_appeared, 4, panel}}));
    EXPECT_TRUE(state.visible(panel)) << "a later task may bring it back";
}

TEST(ReplayState, RefusesAFrameNamingAnUnknownBodyAndChangesNothing) {
    ReplayState state(sampleHeader());
    ReplayFrame frame = eventsAt(5.0, {});
    frame.poses = {poseOf(jib, {1, 2, 3}, 0.0), poseOf(9, {0, 0, 0}, 0.0)};
    EXPECT_THROW(state.apply(frame), std::invalid_argument);
    EXPECT_EQ(state.time(), 0.0);
    EXPECT_TRUE(state.pose(jib).isApprox(engine::Pose::Identity()));
}

TEST(ReplayState, FollowsAReplayReadFromBytes) {
    const std::string bytes = writeReplay(sampleHeader(), sampleFrames());
    std::istringstream in(bytes, std::ios::binary);
    ReplayReader reader(in);
    ReplayState state(reader.header());
    std::size_t applied = 0;
    while (std::optional<ReplayFrame> frame = reader.next()) {
        state.apply(*frame);
        ++applied;
    }
    EXPECT_EQ(applied, 3u);
    EXPECT_LT((state.pose(panel).translation() - Eigen::Vector3d(-3.125, 7.75, 12.0)).norm(), 1e-5);
    EXPECT_TRUE(state.visible(panel));
}

}  // namespace
}  // namespace rubicon::scenes
