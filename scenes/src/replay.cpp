#include "rubicon/scenes/replay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

// The byte layout is docs/replay-format.md; keep the two together.

namespace rubicon::scenes {

using Json = nlohmann::json;

namespace {

constexpr char magic[16] = "RUBICON-REPLAY";  // 14 characters, padded with zero bytes to 16
constexpr std::uint32_t formatVersion = 2;    // 2: the end record names the run
constexpr std::uint64_t headerStart = 24;     // magic, version, header length
constexpr std::uint32_t maximumHeaderLength = 256u << 20;
constexpr std::uint8_t endRecord = 0, frameRecord = 1;
constexpr std::size_t poseBytes = 4 + 7 * 4, ropeBytes = 4 + 6 * 4, eventBytes = 1 + 4 + 4;
// Deeper JSON than this is refused: dumping the meta back to text recurses once per level.
constexpr std::size_t maximumJsonDepth = 256;
// A float32 quaternion of a unit quaternion is within about 1e-7 of unit length; anything much
// farther was not written as a rotation.
constexpr double quaternionTolerance = 1e-4;

constexpr std::array<ReplayBody::Kind, 4> bodyKinds = {ReplayBody::Kind::robot_part, ReplayBody::Kind::rope, ReplayBody::Kind::component,
                                                       ReplayBody::Kind::site};

}  // namespace

bool eventMayHaveNoBody(ReplayEventKind kind) {
    return kind == ReplayEventKind::task_started || kind == ReplayEventKind::task_ended || kind == ReplayEventKind::task_rejected;
}

namespace {

bool knownEventKind(std::uint8_t kind) {
    return kind >= static_cast<std::uint8_t>(ReplayEventKind::task_started) && kind <= static_cast<std::uint8_t>(ReplayEventKind::component_placed);
}

// ---- numbers -------------------------------------------------------------------------------

// The same rotation always as the same four numbers: unit length, and q rather than -q (the first
// non-zero of w, x, y, z positive), so equal rotations give equal bytes.
std::optional<Eigen::Quaterniond> canonicalRotation(const Eigen::Quaterniond& q) {
    const double norm = q.norm();
    if (!std::isfinite(norm) || norm == 0.0) return std::nullopt;
    Eigen::Quaterniond unit(q.coeffs() / norm);
    for (double c : {unit.w(), unit.x(), unit.y(), unit.z()}) {
        if (c > 0.0) break;
        if (c < 0.0) {
            unit.coeffs() = -unit.coeffs();
            break;
        }
    }
    return unit;
}

bool fitsFloat32(double value) { return std::isfinite(value) && std::abs(value) <= static_cast<double>(std::numeric_limits<float>::max()); }

// A float32 of `value`, with -0 written as +0 (they are the same coordinate; equal bytes).
// `what` and `body` only make the message: nothing is formatted unless the value is refused.
float toFloat32(double value, const char* what, std::uint32_t body) {
    if (!fitsFloat32(value)) throw std::invalid_argument(fmt::format("replay: {} of body {} ({}) does not fit a float32", what, body, value));
    const auto narrowed = static_cast<float>(value);
    return narrowed == 0.0f ? 0.0f : narrowed;
}

// `value`, with -0 as +0 (nlohmann writes "-0.0"; the same number must give the same bytes).
double finiteNumber(double value, const std::string& what) {
    if (!std::isfinite(value)) throw std::invalid_argument(fmt::format("replay: {} is not finite", what));
    return value == 0.0 ? 0.0 : value;
}

// A colour channel as the shortest decimal that reads back as the same float ("0.7", not
// "0.699999988079071"), so the header stays readable.
double shortestDecimal(float value, const std::string& what) {
    if (!std::isfinite(value)) throw std::invalid_argument(fmt::format("replay: {} is not finite", what));
    const std::string text = fmt::format("{}", value == 0.0f ? 0.0f : value);
    double result = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), result);
    return result;
}

// ---- little-endian bytes -------------------------------------------------------------------

class ByteWriter {
public:
    void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
    void u32(std::uint32_t v) {
        for (int shift = 0; shift < 32; shift += 8) bytes_.push_back(static_cast<char>((v >> shift) & 0xFFu));
    }
    void u64(std::uint64_t v) {
        for (int shift = 0; shift < 64; shift += 8) bytes_.push_back(static_cast<char>((v >> shift) & 0xFFu));
    }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    void raw(const char* data, std::size_t size) { bytes_.append(data, size); }
    const std::string& bytes() const { return bytes_; }

private:
    std::string bytes_;
};

std::uint32_t u32At(const char* p) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
    return v;
}
std::uint64_t u64At(const char* p) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
    return v;
}
float f32At(const char* p) { return std::bit_cast<float>(u32At(p)); }
double f64At(const char* p) { return std::bit_cast<double>(u64At(p)); }

// ---- header: writing -----------------------------------------------------------------------

struct TooDeep {};

// JSON text parsed, refusing nesting deeper than maximumJsonDepth (TooDeep); the writer and the
// reader share it so that the writer never writes a header the reader refuses.
Json parseJson(const std::string& text) {
    return Json::parse(text, [](int depth, Json::parse_event_t, Json&) {
        if (static_cast<std::size_t>(depth) > maximumJsonDepth) throw TooDeep{};
        return true;
    });
}

Json vectorJson(const Eigen::Vector3d& v, const std::string& what) {
    return Json::array({finiteNumber(v.x(), what), finiteNumber(v.y(), what), finiteNumber(v.z(), what)});
}

Json pieceJson(const engine::ShapePiece& piece, const std::string& what) {
    Json j = Json::object();
    if (const auto* box = std::get_if<engine::BoxShape>(&piece.shape)) {
        j["shape"] = "box";
        j["halfExtents"] = vectorJson(box->halfExtents, what + "'s half extents");
    } else if (const auto* cylinder = std::get_if<engine::CylinderShape>(&piece.shape)) {
        j["shape"] = "cylinder";
        j["radius"] = finiteNumber(cylinder->radius, what + "'s radius");
        j["halfLength"] = finiteNumber(cylinder->halfLength, what + "'s half length");
    } else {
        const auto& hull = std::get<engine::ConvexHullShape>(piece.shape);
        j["shape"] = "hull";
        Json points = Json::array();
        for (const Eigen::Vector3d& p : hull.points) points.push_back(vectorJson(p, what + "'s hull point"));
        j["points"] = std::move(points);
    }
    j["translation"] = vectorJson(piece.offset.translation(), what + "'s offset");
    // An offset is an isometry, so its linear part is the rotation itself.
    std::optional<Eigen::Quaterniond> q = canonicalRotation(Eigen::Quaterniond(piece.offset.linear()));
    if (!q) throw std::invalid_argument(fmt::format("replay: {}'s offset has no rotation", what));
    const std::string rotation = what + "'s offset rotation";
    j["quaternion"] =
        Json::array({finiteNumber(q->x(), rotation), finiteNumber(q->y(), rotation), finiteNumber(q->z(), rotation), finiteNumber(q->w(), rotation)});
    return j;
}

Json bodyJson(const ReplayBody& body, std::size_t index) {
    const std::string what = fmt::format("body {} ('{}')", index, body.name);
    Json pieces = Json::array();
    for (std::size_t i = 0; i < body.pieces.size(); ++i) pieces.push_back(pieceJson(body.pieces[i], fmt::format("{} piece {}", what, i)));
    return Json{
        {"name", body.name},
        {"kind", replayBodyKindName(body.kind)},
        {"owner", body.owner},
        {"componentKind", body.componentKind},
        {"pieces", std::move(pieces)},
        {"ropeRadius", finiteNumber(body.ropeRadius, what + "'s rope radius")},
        {"colour",
         Json::array({shortestDecimal(body.colour.r, what + "'s colour"), shortestDecimal(body.colour.g, what + "'s colour"),
                      shortestDecimal(body.colour.b, what + "'s colour")})},
    };
}

std::string headerText(const ReplayHeader& header) {
    Json bodies = Json::array();
    for (std::size_t i = 0; i < header.bodies.size(); ++i) bodies.push_back(bodyJson(header.bodies[i], i));
    Json root = {{"plan", header.plan}, {"bodies", std::move(bodies)}};
    if (!header.meta.empty()) {
        Json meta;
        try {
            meta = parseJson(header.meta);
        } catch (const Json::parse_error& e) {
            throw std::invalid_argument(fmt::format("replay: the header's meta is not JSON: {}", e.what()));
        } catch (const TooDeep&) {
            throw std::invalid_argument(fmt::format("replay: the header's meta is nested more than {} deep", maximumJsonDepth));
        }
        if (!meta.is_object()) throw std::invalid_argument("replay: the header's meta must be a JSON object");
        root["meta"] = std::move(meta);
    }
    try {
        // Keys come out sorted (nlohmann keeps objects in std::map) and numbers in their shortest
        // round-trip form: the same header, the same bytes.
        return root.dump(-1);
    } catch (const Json::type_error& e) {
        throw std::invalid_argument(fmt::format("replay: a name in the header is not UTF-8: {}", e.what()));
    }
}

// ---- header: reading -----------------------------------------------------------------------

// A fault in the header's JSON structure; reported at the header's first byte.
struct HeaderFault {
    std::string message;
};

const Json& member(const Json& object, const char* key, const std::string& context) {
    if (!object.is_object()) throw HeaderFault{fmt::format("{} must be a JSON object", context)};
    auto it = object.find(key);
    if (it == object.end()) throw HeaderFault{fmt::format("{} has no '{}'", context, key)};
    return *it;
}

double numberOf(const Json& j, const std::string& what) {
    if (!j.is_number()) throw HeaderFault{fmt::format("{} must be a number", what)};
    const double v = j.get<double>();
    if (!std::isfinite(v)) throw HeaderFault{fmt::format("{} is not finite", what)};
    return v;
}

std::string stringOf(const Json& j, const std::string& what) {
    if (!j.is_string()) throw HeaderFault{fmt::format("{} must be a string", what)};
    return j.get<std::string>();
}

const Json& arrayOf(const Json& j, std::size_t size, const std::string& what) {
    if (!j.is_array() || (size != 0 && j.size() != size))
        throw HeaderFault{size ? fmt::format("{} must be a list of {} numbers", what, size) : fmt::format("{} must be a list", what)};
    return j;
}

Eigen::Vector3d vectorOf(const Json& j, const std::string& what) {
    const Json& a = arrayOf(j, 3, what);
    return {numberOf(a[0], what), numberOf(a[1], what), numberOf(a[2], what)};
}

Eigen::Quaterniond rotationOf(const Json& j, const std::string& what) {
    const Json& a = arrayOf(j, 4, what);
    Eigen::Quaterniond q(numberOf(a[3], what), numberOf(a[0], what), numberOf(a[1], what), numberOf(a[2], what));
    if (std::abs(q.norm() - 1.0) > quaternionTolerance) throw HeaderFault{fmt::format("{} is not a unit quaternion", what)};
    return q.normalized();
}

engine::ShapePiece pieceOf(const Json& j, const std::string& what) {
    engine::ShapePiece piece;
    const std::string shape = stringOf(member(j, "shape", what), what + "'s shape");
    if (shape == "box") {
        piece.shape = engine::BoxShape{vectorOf(member(j, "halfExtents", what), what + "'s halfExtents")};
    } else if (shape == "cylinder") {
        piece.shape = engine::CylinderShape{numberOf(member(j, "radius", what), what + "'s radius"),
                                            numberOf(member(j, "halfLength", what), what + "'s halfLength")};
    } else if (shape == "hull") {
        engine::ConvexHullShape hull;
        for (const Json& p : arrayOf(member(j, "points", what), 0, what + "'s points")) hull.points.push_back(vectorOf(p, what + "'s point"));
        piece.shape = std::move(hull);
    } else {
        throw HeaderFault{fmt::format("{} has shape '{}'; expected box, cylinder or hull", what, shape)};
    }
    piece.offset = engine::Pose::Identity();
    piece.offset.translation() = vectorOf(member(j, "translation", what), what + "'s translation");
    piece.offset.linear() = rotationOf(member(j, "quaternion", what), what + "'s quaternion").toRotationMatrix();
    return piece;
}

ReplayBody bodyOf(const Json& j, std::size_t index) {
    const std::string what = fmt::format("body {}", index);
    ReplayBody body;
    body.name = stringOf(member(j, "name", what), what + "'s name");
    const std::string kind = stringOf(member(j, "kind", what), what + "'s kind");
    auto known = std::find_if(bodyKinds.begin(), bodyKinds.end(), [&](ReplayBody::Kind k) { return kind == replayBodyKindName(k); });
    if (known == bodyKinds.end()) throw HeaderFault{fmt::format("{} has kind '{}'; expected robot_part, rope, component or site", what, kind)};
    body.kind = *known;
    body.owner = stringOf(member(j, "owner", what), what + "'s owner");
    body.componentKind = stringOf(member(j, "componentKind", what), what + "'s componentKind");
    const Json& pieces = arrayOf(member(j, "pieces", what), 0, what + "'s pieces");
    for (std::size_t i = 0; i < pieces.size(); ++i) body.pieces.push_back(pieceOf(pieces[i], fmt::format("{} piece {}", what, i)));
    body.ropeRadius = numberOf(member(j, "ropeRadius", what), what + "'s ropeRadius");
    const Json& colour = arrayOf(member(j, "colour", what), 3, what + "'s colour");
    std::array<float, 3> channels{};
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const double channel = numberOf(colour[i], what + "'s colour");
        if (!fitsFloat32(channel)) throw HeaderFault{fmt::format("{}'s colour does not fit a float32", what)};
        channels[i] = static_cast<float>(channel);
    }
    body.colour = {channels[0], channels[1], channels[2]};
    return body;
}

ReplayHeader headerOf(const Json& root) {
    ReplayHeader header;
    header.plan = stringOf(member(root, "plan", "the header"), "the header's plan");
    const Json& bodies = arrayOf(member(root, "bodies", "the header"), 0, "the header's bodies");
    if (bodies.size() > std::numeric_limits<std::uint32_t>::max()) throw HeaderFault{"the header has too many bodies"};
    for (std::size_t i = 0; i < bodies.size(); ++i) header.bodies.push_back(bodyOf(bodies[i], i));
    if (auto meta = root.find("meta"); meta != root.end()) {
        if (!meta->is_object()) throw HeaderFault{"the header's meta must be a JSON object"};
        header.meta = meta->dump(-1);
    }
    return header;
}

// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string plainMessage(const std::exception& e) {
    std::string_view text = e.what();
    if (auto close = text.find("] "); text.starts_with("[json.") && close != std::string_view::npos) text.remove_prefix(close + 2);
    return std::string(text);
}

}  // namespace

const char* replayEventKindName(ReplayEventKind kind) {
    switch (kind) {
        case ReplayEventKind::task_started: return "task_started";
        case ReplayEventKind::task_ended: return "task_ended";
        case ReplayEventKind::task_rejected: return "task_rejected";
        case ReplayEventKind::component_appeared: return "component_appeared";
        case ReplayEventKind::component_attached: return "component_attached";
        case ReplayEventKind::component_released: return "component_released";
        case ReplayEventKind::component_placed: return "component_placed";
    }
    return "unknown";
}

const char* replayBodyKindName(ReplayBody::Kind kind) {
    switch (kind) {
        case ReplayBody::Kind::robot_part: return "robot_part";
        case ReplayBody::Kind::rope: return "rope";
        case ReplayBody::Kind::component: return "component";
        case ReplayBody::Kind::site: return "site";
    }
    return "unknown";
}

// ---- ReplayWriter --------------------------------------------------------------------------

ReplayWriter::ReplayWriter(std::ostream& out, const ReplayHeader& header) : out_(out) {
    if (header.bodies.size() > std::numeric_limits<std::uint32_t>::max()) throw std::invalid_argument("replay: too many bodies for 32-bit body ids");
    for (const ReplayBody& body : header.bodies) kinds_.push_back(body.kind);
    const std::string json = headerText(header);
    if (json.size() > maximumHeaderLength)
        throw std::invalid_argument(fmt::format("replay: the header is {} bytes; at most {} are allowed", json.size(), maximumHeaderLength));
    ByteWriter bytes;
    bytes.raw(magic, sizeof magic);
    bytes.u32(formatVersion);
    bytes.u32(static_cast<std::uint32_t>(json.size()));
    bytes.raw(json.data(), json.size());
    emit(bytes.bytes());
}

void ReplayWriter::write(const ReplayFrame& frame) {
    if (finished_) throw std::logic_error("replay: a frame written after finish()");
    if (!std::isfinite(frame.time)) throw std::invalid_argument(fmt::format("replay: frame time {} is not finite", frame.time));
    if (lastTime_ && frame.time < *lastTime_)
        throw std::invalid_argument(fmt::format("replay: frame time {} s is before the previous frame's {} s", frame.time, *lastTime_));
    constexpr std::size_t mostEntries = std::numeric_limits<std::uint32_t>::max();
    if (frame.poses.size() > mostEntries || frame.ropes.size() > mostEntries || frame.events.size() > mostEntries)
        throw std::invalid_argument("replay: a frame holds more than 2^32 - 1 entries of one kind");
    auto checkBody = [&](std::uint32_t body, bool rope, const char* what) {
        if (body >= kinds_.size())
            throw std::invalid_argument(fmt::format("replay: {} names body {}, but the header has {} bodies", what, body, kinds_.size()));
        if (rope != (kinds_[body] == ReplayBody::Kind::rope))
            throw std::invalid_argument(fmt::format("replay: {} names body {}, which is {}a rope", what, body, rope ? "not " : ""));
    };
    // The whole frame is encoded before any of it is written, so a refused frame leaves the file
    // as it was.
    ByteWriter bytes;
    bytes.u8(frameRecord);
    bytes.f64(frame.time == 0.0 ? 0.0 : frame.time);
    bytes.u32(static_cast<std::uint32_t>(frame.poses.size()));
    for (const BodyPose& pose : frame.poses) {
        checkBody(pose.body, false, "a pose");
        std::optional<Eigen::Quaterniond> q = canonicalRotation(pose.orientation);
        if (!q) throw std::invalid_argument(fmt::format("replay: the orientation of body {} is a zero or non-finite quaternion", pose.body));
        bytes.u32(pose.body);
        for (double c : {pose.position.x(), pose.position.y(), pose.position.z()}) bytes.f32(toFloat32(c, "the position", pose.body));
        for (double c : {q->x(), q->y(), q->z(), q->w()}) bytes.f32(toFloat32(c, "the orientation", pose.body));
    }
    bytes.u32(static_cast<std::uint32_t>(frame.ropes.size()));
    for (const RopePose& rope : frame.ropes) {
        checkBody(rope.body, true, "a rope pose");
        bytes.u32(rope.body);
        for (double c : {rope.from.x(), rope.from.y(), rope.from.z(), rope.to.x(), rope.to.y(), rope.to.z()})
            bytes.f32(toFloat32(c, "a rope end", rope.body));
    }
    bytes.u32(static_cast<std::uint32_t>(frame.events.size()));
    for (const ReplayEvent& event : frame.events) {
        const auto kind = static_cast<std::uint8_t>(event.kind);
        if (!knownEventKind(kind)) throw std::invalid_argument(fmt::format("replay: unknown event kind {}", kind));
        if (event.body >= kinds_.size() && !(event.body == kNoBody && eventMayHaveNoBody(event.kind)))
            throw std::invalid_argument(fmt::format("replay: an event names body {}, but the header has {} bodies", event.body, kinds_.size()));
        bytes.u8(kind);
        bytes.u32(event.task);
        bytes.u32(event.body);
    }
    emit(bytes.bytes());
    lastTime_ = frame.time;
}

void ReplayWriter::finish(const io::Digest& runId) {
    if (finished_) return;
    ByteWriter bytes;
    bytes.u8(endRecord);
    bytes.raw(reinterpret_cast<const char*>(runId.bytes.data()), runId.bytes.size());
    emit(bytes.bytes());
    out_.flush();
    finished_ = true;
}

void ReplayWriter::emit(const std::string& bytes) {
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out_) throw std::runtime_error(fmt::format("replay: writing failed after {} bytes", bytesWritten_));
    bytesWritten_ += bytes.size();
}

// ---- ReplayReader --------------------------------------------------------------------------

ReplayReader::ReplayReader(std::istream& in, std::string name) : in_(in), source_(std::make_shared<SourceText>(SourceText{std::move(name), ""})) {
    char start[headerStart] = {};
    in_.read(start, static_cast<std::streamsize>(sizeof start));
    offset_ = static_cast<std::uint64_t>(in_.gcount());
    // Whatever of the magic there is must match: a short file of something else is not a replay,
    // and a replay cut inside its first bytes is truncated.
    if (std::memcmp(start, magic, std::min<std::size_t>(offset_, sizeof magic)) != 0)
        fail(0, "not a rubicon replay (the magic 'RUBICON-REPLAY' is missing)");
    if (offset_ < sizeof start) fail(0, fmt::format("truncated header (the file ends at byte {})", offset_));
    const std::uint32_t version = u32At(start + 16);
    if (version != formatVersion) fail(16, fmt::format("unknown replay format version {} (this rubicon reads version {})", version, formatVersion));
    const std::uint32_t length = u32At(start + 20);
    if (length > maximumHeaderLength) fail(20, fmt::format("the header claims {} bytes; at most {} are allowed", length, maximumHeaderLength));

    // Read in pieces rather than allocating the claimed length up front: a damaged length must
    // not cost 256 MiB before the truncation is found.
    std::string text;
    constexpr std::size_t chunk = 64 * 1024;
    while (text.size() < length) {
        const std::size_t size = std::min<std::size_t>(chunk, length - text.size());
        const std::size_t at = text.size();
        text.resize(at + size);
        readExactly(text.data() + at, size, headerStart, "header");
    }

    Json root;
    try {
        root = parseJson(text);
    } catch (const Json::parse_error& e) {
        fail(headerStart + (e.byte > 0 ? e.byte - 1 : 0), "the header is not valid JSON: " + plainMessage(e));
    } catch (const TooDeep&) {
        fail(headerStart, fmt::format("the header's JSON is nested more than {} deep", maximumJsonDepth));
    } catch (const Json::exception& e) {
        // A number too large for a double (0.5e1963), found by the replay fuzzer.
        fail(headerStart, "the header is not valid JSON: " + plainMessage(e));
    }
    try {
        header_ = headerOf(root);
    } catch (const HeaderFault& fault) {
        fail(headerStart, "header: " + fault.message);
    }
}

void ReplayReader::fail(std::uint64_t offset, const std::string& message) const {
    throw InputError(SourceLocation{source_, 0, 0, 1}, fmt::format("byte {}: {}", offset, message));
}

void ReplayReader::readExactly(char* into, std::size_t size, std::uint64_t start, const char* what) {
    in_.read(into, static_cast<std::streamsize>(size));
    const auto got = static_cast<std::uint64_t>(in_.gcount());
    offset_ += got;
    if (got != size) fail(start, fmt::format("truncated {} (the file ends at byte {})", what, offset_));
}

std::optional<ReplayFrame> ReplayReader::next() {
    if (ended_) return std::nullopt;
    const std::uint64_t recordStart = offset_;
    char type = 0;
    in_.read(&type, 1);
    if (in_.gcount() != 1) fail(recordStart, "truncated replay: the end record is missing");
    ++offset_;
    if (static_cast<std::uint8_t>(type) == endRecord) {
        io::Digest id;
        readExactly(reinterpret_cast<char*>(id.bytes.data()), id.bytes.size(), recordStart, "end record");
        ended_ = true;
        if (in_.peek() != std::char_traits<char>::eof()) fail(offset_, "data after the end record");
        if (expectedRun_ && id != *expectedRun_)
            fail(recordStart + 1, fmt::format("this replay is of run {}, not of run {} (the run folder's)", id.hex(), expectedRun_->hex()));
        runId_ = id;
        return std::nullopt;
    }
    if (static_cast<std::uint8_t>(type) != frameRecord)
        fail(recordStart,
             fmt::format("unknown record type {} (expected 1, a frame, or 0, the end)", static_cast<unsigned>(static_cast<unsigned char>(type))));

    const auto bodyCount = static_cast<std::uint32_t>(header_.bodies.size());
    auto checkBody = [&](std::uint32_t body, std::uint64_t at, const char* what) {
        if (body >= bodyCount) fail(at, fmt::format("{} names body {}, but the header has {} bodies", what, body, bodyCount));
    };
    auto count = [&]() {
        char bytes[4];
        readExactly(bytes, sizeof bytes, recordStart, "frame");
        return u32At(bytes);
    };
    // A damaged count must not reserve gigabytes before the truncation is found.
    auto reserveFor = [](std::uint32_t n) { return std::min<std::size_t>(n, 4096); };

    ReplayFrame frame;
    char timeBytes[8];
    readExactly(timeBytes, sizeof timeBytes, recordStart, "frame");
    frame.time = f64At(timeBytes);
    if (!std::isfinite(frame.time)) fail(recordStart + 1, "the frame's time is not finite");
    if (lastTime_ && frame.time < *lastTime_)
        fail(recordStart + 1, fmt::format("the frame's time {} s is before the previous frame's {} s", frame.time, *lastTime_));

    const std::uint32_t poseCount = count();
    frame.poses.reserve(reserveFor(poseCount));
    for (std::uint32_t i = 0; i < poseCount; ++i) {
        const std::uint64_t at = offset_;
        char b[poseBytes];
        readExactly(b, sizeof b, recordStart, "frame");
        BodyPose pose;
        pose.body = u32At(b);
        checkBody(pose.body, at, "a pose");
        if (header_.bodies[pose.body].kind == ReplayBody::Kind::rope)
            fail(at, fmt::format("a pose names body {} ('{}'), a rope: ropes have rope poses", pose.body, header_.bodies[pose.body].name));
        pose.position = {f32At(b + 4), f32At(b + 8), f32At(b + 12)};
        Eigen::Quaterniond q(f32At(b + 28), f32At(b + 16), f32At(b + 20), f32At(b + 24));
        if (!pose.position.allFinite()) fail(at, fmt::format("the position of body {} is not finite", pose.body));
        if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > quaternionTolerance)
            fail(at, fmt::format("the orientation of body {} is not a unit quaternion", pose.body));
        pose.orientation = q.normalized();
        frame.poses.push_back(pose);
    }

    const std::uint32_t ropeCount = count();
    frame.ropes.reserve(reserveFor(ropeCount));
    for (std::uint32_t i = 0; i < ropeCount; ++i) {
        const std::uint64_t at = offset_;
        char b[ropeBytes];
        readExactly(b, sizeof b, recordStart, "frame");
        RopePose rope;
        rope.body = u32At(b);
        checkBody(rope.body, at, "a rope pose");
        if (header_.bodies[rope.body].kind != ReplayBody::Kind::rope)
            fail(at, fmt::format("a rope pose names body {} ('{}'), which is not a rope", rope.body, header_.bodies[rope.body].name));
        rope.from = {f32At(b + 4), f32At(b + 8), f32At(b + 12)};
        rope.to = {f32At(b + 16), f32At(b + 20), f32At(b + 24)};
        if (!rope.from.allFinite() || !rope.to.allFinite()) fail(at, fmt::format("the ends of rope {} are not finite", rope.body));
        frame.ropes.push_back(rope);
    }

    const std::uint32_t eventCount = count();
    frame.events.reserve(reserveFor(eventCount));
    for (std::uint32_t i = 0; i < eventCount; ++i) {
        const std::uint64_t at = offset_;
        char b[eventBytes];
        readExactly(b, sizeof b, recordStart, "frame");
        const auto kind = static_cast<std::uint8_t>(b[0]);
        if (!knownEventKind(kind)) fail(at, fmt::format("unknown event kind {}", static_cast<unsigned>(kind)));
        ReplayEvent event{static_cast<ReplayEventKind>(kind), u32At(b + 1), u32At(b + 5)};
        if (!(event.body == kNoBody && eventMayHaveNoBody(event.kind))) checkBody(event.body, at + 5, "an event");
        frame.events.push_back(event);
    }
    lastTime_ = frame.time;
    return frame;
}

// ---- ReplayState ---------------------------------------------------------------------------

ReplayState::ReplayState(const ReplayHeader& header)
    : poses_(header.bodies.size(), engine::Pose::Identity()), ropes_(header.bodies.size()), appeared_(header.bodies.size(), false) {
    for (const ReplayBody& body : header.bodies) kinds_.push_back(body.kind);
}

void ReplayState::apply(const ReplayFrame& frame) {
    // Checked first, so a bad frame changes nothing.
    auto check = [&](std::uint32_t body) {
        if (body >= kinds_.size())
            throw std::invalid_argument(fmt::format("replay: a frame names body {}, but there are {} bodies", body, kinds_.size()));
    };
    for (const BodyPose& p : frame.poses) check(p.body);
    for (const RopePose& r : frame.ropes) check(r.body);
    for (const ReplayEvent& e : frame.events)
        if (e.hasBody() || !eventMayHaveNoBody(e.kind)) check(e.body);

    for (const BodyPose& p : frame.poses) {
        engine::Pose pose = engine::Pose::Identity();
        pose.translation() = p.position;
        pose.linear() = p.orientation.normalized().toRotationMatrix();
        poses_[p.body] = pose;
    }
    for (const RopePose& r : frame.ropes) ropes_[r.body] = r;
    for (const ReplayEvent& e : frame.events) {
        if (e.kind == ReplayEventKind::component_appeared) appeared_[e.body] = true;
        if (e.kind == ReplayEventKind::component_released) appeared_[e.body] = false;
    }
    time_ = frame.time;
}

const engine::Pose& ReplayState::pose(std::uint32_t body) const { return poses_.at(body); }

const RopePose* ReplayState::rope(std::uint32_t body) const {
    const std::optional<RopePose>& rope = ropes_.at(body);
    return rope ? &*rope : nullptr;
}

bool ReplayState::visible(std::uint32_t body) const { return kinds_.at(body) != ReplayBody::Kind::component || appeared_[body]; }

}  // namespace rubicon::scenes
