// glTF 2.0 export through assimp: the replay's bodies as nodes, their moves as one animation;
// then each node's extras (what it is, its task, floor and times) and rubicon as the generator,
// written into the file's JSON, which assimp cannot do.
#include "rubicon/render/gltf_export.hpp"

#include <assimp/scene.h>
#include <fmt/format.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <system_error>

#include "glb_json.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/engine/tolerances.hpp"
#include "rubicon/engine/units.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/render/render_error.hpp"
#include "rubicon/scenes/floors.hpp"
#include "rubicon/scenes/replay.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "run_input.hpp"
#include "scene_meshes.hpp"

namespace rubicon::render {

namespace fs = std::filesystem;

namespace {

// A rope is the unit cylinder scaled along its length: scales within this (metres) are the same,
// and no rope is drawn shorter.
constexpr double kRopeScaleTolerance = 1e-6;

struct Key {
    double time = 0.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};

Key interpolate(const Key& a, const Key& b, double time) {
    const double f = b.time > a.time ? (time - a.time) / (b.time - a.time) : 0.0;
    Key k;
    k.time = time;
    k.position = a.position + f * (b.position - a.position);
    k.rotation = a.rotation.slerp(f, b.rotation);
    k.scale = a.scale + f * (b.scale - a.scale);
    return k;
}

// The fewest keys whose straight-line (and slerp) interpolation stays within the tolerances of
// every key given: each kept key is as far along as the keys between it and the last kept one
// allow.
std::vector<Key> simplified(const std::vector<Key>& keys, double positionTolerance, double angleTolerance) {
    if (keys.size() <= 2) return keys;
    auto fits = [&](std::size_t from, std::size_t to) {
        for (std::size_t k = from + 1; k < to; ++k) {
            const Key between = interpolate(keys[from], keys[to], keys[k].time);
            if ((between.position - keys[k].position).norm() > positionTolerance) return false;
            if (between.rotation.angularDistance(keys[k].rotation) > angleTolerance) return false;
            if ((between.scale - keys[k].scale).norm() > kRopeScaleTolerance) return false;
        }
        return true;
    };
    std::vector<Key> out{keys.front()};
    std::size_t last = 0;
    while (last + 1 < keys.size()) {
        std::size_t next = last + 1;
        while (next + 1 < keys.size() && fits(last, next + 1)) ++next;
        out.push_back(keys[next]);
        last = next;
    }
    return out;
}

// What happened to one body in the replay.
struct Track {
    std::vector<Key> keys;
    bool everHidden = false;
};

struct ReadReplay {
    scenes::ReplayHeader header;
    std::vector<Track> tracks;  // by body
    double end = 0.0;
    std::vector<std::optional<int>> floors;  // by body, where the run ends (scenes::componentFloors)
};

Key keyOf(double time, const engine::Pose& pose) {
    Key k;
    k.time = time;
    k.position = pose.translation();
    k.rotation = Eigen::Quaterniond(pose.linear()).normalized();
    return k;
}

Key ropeKey(double time, const scenes::RopePose& rope) {
    Key k;
    k.time = time;
    k.position = rope.from;
    const Eigen::Vector3d along = rope.to - rope.from;
    const double length = along.norm();
    // The unit rope runs along +Z; turn it onto the span (a vertical rope hangs down: a half turn).
    if (length > engine::tolerance::kAtTarget) {
        const Eigen::Vector3d d = along / length;
        if (d.z() < -1.0 + engine::tolerance::kAtTarget) k.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
        else k.rotation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d);
    }
    k.scale = Eigen::Vector3d(1.0, 1.0, std::max(length, kRopeScaleTolerance));
    return k;
}

// The pose of a track at a time: held before its first key and after its last.
Key sampled(const std::vector<Key>& keys, double time) {
    if (time <= keys.front().time) return Key{time, keys.front().position, keys.front().rotation, keys.front().scale};
    if (time >= keys.back().time) return Key{time, keys.back().position, keys.back().rotation, keys.back().scale};
    const auto after = std::upper_bound(keys.begin(), keys.end(), time, [](double t, const Key& k) { return t < k.time; });
    return interpolate(*(after - 1), *after, time);
}

// Appearing and disappearing are steps of the scale between 0 and 1, a millisecond long.
std::vector<Key> withVisibility(const std::vector<Key>& motion, bool visibleAtStart, const std::vector<std::pair<double, bool>>& changes) {
    constexpr double step = 1e-3;
    std::vector<double> times;
    for (const Key& k : motion) times.push_back(k.time);
    for (const auto& [t, visible] : changes) {
        times.push_back(std::max(0.0, t - step));
        times.push_back(t);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::vector<Key> keys;
    for (double t : times) {
        Key k = sampled(motion, t);
        bool visible = visibleAtStart;
        for (const auto& [when, v] : changes)
            if (when <= t) visible = v;
        k.scale = visible ? Eigen::Vector3d::Ones() : Eigen::Vector3d::Zero();
        keys.push_back(k);
    }
    return keys;
}

ReadReplay readReplay(const scenes::RunFolder& run) {
    RunReplay replay(run);
    scenes::ReplayReader& reader = replay.reader;
    ReadReplay r;
    r.header = reader.header();
    const std::size_t n = r.header.bodies.size();
    r.tracks.resize(n);
    scenes::ReplayState state(r.header);
    std::vector<bool> shown(n), visibleAtStart(n);
    for (std::uint32_t b = 0; b < n; ++b) shown[b] = visibleAtStart[b] = state.visible(b);
    std::vector<std::vector<std::pair<double, bool>>> changes(n);
    double previousFrame = 0.0;
    auto push = [&](std::uint32_t b, const Key& key) {
        std::vector<Key>& keys = r.tracks[b].keys;
        // Between two moves a body stands still: hold it until the frame before this one, so that
        // interpolation does not spread the move over the pause.
        if (!keys.empty() && previousFrame > keys.back().time && key.time > previousFrame) {
            Key hold = keys.back();
            hold.time = previousFrame;
            keys.push_back(hold);
        }
        if (!keys.empty() && keys.back().time == key.time) keys.back() = key;
        else keys.push_back(key);
    };
    std::size_t frames = 0;
    while (auto frame = reader.next()) {
        if ((frames++ & 4095u) == 0) io::checkInterrupted();
        state.apply(*frame);
        for (const scenes::BodyPose& p : frame->poses) push(p.body, keyOf(frame->time, state.pose(p.body)));
        for (const scenes::RopePose& rope : frame->ropes) push(rope.body, ropeKey(frame->time, rope));
        for (std::uint32_t b = 0; b < n; ++b)
            if (state.visible(b) != shown[b]) {
                shown[b] = state.visible(b);
                changes[b].emplace_back(frame->time, shown[b]);
            }
        previousFrame = frame->time;
        r.end = frame->time;
    }
    for (std::uint32_t b = 0; b < n; ++b) {
        Track& track = r.tracks[b];
        if (track.keys.empty()) track.keys.push_back(keyOf(0.0, state.pose(b)));
        if (!changes[b].empty() || !visibleAtStart[b]) {
            track.keys = withVisibility(track.keys, visibleAtStart[b], changes[b]);
            track.everHidden = true;
        }
    }
    r.floors = scenes::componentFloors(r.header, state);
    return r;
}

aiVector3D toAi(const Eigen::Vector3d& v) {
    return aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()), static_cast<ai_real>(v.z()));
}
aiQuaternion toAi(const Eigen::Quaterniond& q) {
    return aiQuaternion(static_cast<ai_real>(q.w()), static_cast<ai_real>(q.x()), static_cast<ai_real>(q.y()), static_cast<ai_real>(q.z()));
}

aiMatrix4x4 toAi(const engine::Pose& pose) {
    const Eigen::Matrix4d m = pose.matrix();
    aiMatrix4x4 a;
    for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c) a[r][c] = static_cast<ai_real>(m(r, c));
    return a;
}

aiMesh* meshOf(const MeshGeometry& geometry, const engine::Pose& offset, unsigned material, const std::string& name) {
    auto* mesh = new aiMesh();
    mesh->mName = aiString(name);
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mMaterialIndex = material;
    const unsigned vertices = static_cast<unsigned>(geometry.triangles.size());
    mesh->mNumVertices = vertices;
    mesh->mVertices = new aiVector3D[vertices];
    mesh->mNormals = new aiVector3D[vertices];
    for (unsigned i = 0; i < vertices; ++i) {
        const MeshVertex& v = geometry.triangles[i];
        const Eigen::Vector3d p = offset * Eigen::Vector3d(v.position[0], v.position[1], v.position[2]);
        const Eigen::Vector3d nrm = offset.linear() * Eigen::Vector3d(v.normal[0], v.normal[1], v.normal[2]);
        mesh->mVertices[i] = toAi(p);
        mesh->mNormals[i] = toAi(nrm);
    }
    mesh->mNumFaces = vertices / 3;
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        mesh->mFaces[f].mNumIndices = 3;
        mesh->mFaces[f].mIndices = new unsigned[3]{3 * f, 3 * f + 1, 3 * f + 2};
    }
    return mesh;
}

nlohmann::ordered_json textOrNull(const std::string& text) { return text.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(text); }

std::string_view bodyName(scenes::ReplayBody::Kind kind) {
    switch (kind) {
        case scenes::ReplayBody::Kind::robot_part: return "robot_part";
        case scenes::ReplayBody::Kind::rope: return "rope";
        case scenes::ReplayBody::Kind::component: return "component";
        case scenes::ReplayBody::Kind::site: return "site";
    }
    return "?";
}

// A node's extras (docs/rendering.md, "glTF"): what the body is; for a component the task that put
// it where it ends (of its tasks done, the one that ended last; else the last listed), its floor
// and the task's times; for a robot's parts the span of the robot's tasks. Times are seconds of
// process time, as in report.json.
nlohmann::ordered_json extrasOf(const scenes::ReplayBody& body, std::optional<int> floor, const scenes::RunReport& report) {
    using nlohmann::ordered_json;
    const bool component = body.kind == scenes::ReplayBody::Kind::component;
    const bool robot = body.kind == scenes::ReplayBody::Kind::robot_part || body.kind == scenes::ReplayBody::Kind::rope;
    const scenes::RunTask *lastDone = nullptr, *last = nullptr;
    double start = std::numeric_limits<double>::infinity(), end = -std::numeric_limits<double>::infinity();
    std::vector<std::string> robotTasks;
    for (const scenes::RunTask& t : report.tasks) {
        if (component && t.component == body.owner) {
            last = &t;
            if (t.feasible && (!lastDone || t.end >= lastDone->end)) lastDone = &t;
        }
        if (robot && t.agent == body.owner && t.kind == "robot") {
            robotTasks.push_back(t.id);
            start = std::min(start, t.start);
            end = std::max(end, t.end);
        }
    }
    const scenes::RunTask* task = lastDone ? lastDone : last;
    ordered_json extras;
    extras["body"] = std::string(bodyName(body.kind));
    extras["kind"] = component ? textOrNull(body.componentKind) : ordered_json(nullptr);
    extras["component"] = component ? textOrNull(body.owner) : ordered_json(nullptr);
    extras["robot"] = robot ? textOrNull(body.owner) : task ? textOrNull(task->agent) : ordered_json(nullptr);
    extras["task"] = task ? ordered_json(task->id) : ordered_json(nullptr);
    extras["tasks"] = task ? ordered_json::array({task->id}) : ordered_json(robotTasks);
    extras["floor"] = floor ? ordered_json(*floor) : ordered_json(nullptr);
    extras["start_s"] = task ? ordered_json(task->start) : !robotTasks.empty() ? ordered_json(start) : ordered_json(nullptr);
    extras["end_s"] = task ? ordered_json(task->end) : !robotTasks.empty() ? ordered_json(end) : ordered_json(nullptr);
    extras["feasible"] = task ? ordered_json(task->feasible) : ordered_json(nullptr);
    return extras;
}

}  // namespace

GltfSummary exportGltf(const fs::path& run, const fs::path& file, const GltfOptions& options) {
    if (!(options.speed > 0.0) || !std::isfinite(options.speed))
        throw std::invalid_argument(fmt::format("a glTF animation needs a speed above zero (got {})", options.speed));
    const scenes::RunFolder folder = scenes::RunFolder::open(run);
    const ReadReplay replay = readReplay(folder);
    const scenes::RunReport report = scenes::readRunReport(folder.report());
    const auto& bodies = replay.header.bodies;
    const std::vector<std::optional<int>>& floors = replay.floors;
    std::map<std::string, nlohmann::ordered_json> extrasByNode;
    auto exported = [&](const scenes::ReplayBody& b) {
        return options.robots || (b.kind != scenes::ReplayBody::Kind::robot_part && b.kind != scenes::ReplayBody::Kind::rope);
    };

    auto scene = std::make_unique<aiScene>();
    scene->mRootNode = new aiNode("rubicon");
    // Z up (rubicon) to Y up (glTF): a quarter turn about X.
    scene->mRootNode->mTransformation = toAi(engine::Pose(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX())));

    // Materials by colour, meshes by shape, offset and material: each written once.
    std::map<std::tuple<float, float, float>, unsigned> materialOf;
    std::vector<aiMaterial*> materials;
    std::map<std::vector<double>, unsigned> meshOfKey;
    std::vector<aiMesh*> meshes;
    std::vector<aiNode*> nodes;
    std::vector<std::uint32_t> nodeBody;
    std::set<std::string> names;
    for (std::uint32_t b = 0; b < bodies.size(); ++b) {
        const scenes::ReplayBody& body = bodies[b];
        if (!exported(body)) continue;
        const auto colourKey = std::make_tuple(body.colour.r, body.colour.g, body.colour.b);
        auto [m, fresh] = materialOf.try_emplace(colourKey, static_cast<unsigned>(materials.size()));
        if (fresh) {
            auto* material = new aiMaterial();
            const aiColor4D colour(body.colour.r, body.colour.g, body.colour.b, 1.0f);
            const aiColor3D diffuse(body.colour.r, body.colour.g, body.colour.b);
            material->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
            material->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
            const aiString materialName(fmt::format("colour-{}", materials.size()));
            material->AddProperty(&materialName, AI_MATKEY_NAME);
            materials.push_back(material);
        }
        std::vector<engine::ShapePiece> pieces = body.pieces;
        if (body.kind == scenes::ReplayBody::Kind::rope)  // a unit rope along +Z, scaled to its span
            pieces.push_back({engine::CylinderShape{body.ropeRadius, 0.5}, engine::Pose(Eigen::Translation3d(0, 0, 0.5))});
        std::vector<unsigned> used;
        for (const engine::ShapePiece& piece : pieces) {
            std::vector<double> key = shapeKey(piece.shape);
            const Eigen::Matrix4d o = piece.offset.matrix();
            key.insert(key.end(), o.data(), o.data() + 16);
            key.push_back(m->second);
            auto [it, added] = meshOfKey.try_emplace(key, static_cast<unsigned>(meshes.size()));
            if (added) meshes.push_back(meshOf(shapeMesh(piece.shape), piece.offset, m->second, fmt::format("mesh-{}", meshes.size())));
            used.push_back(it->second);
        }
        std::string name = body.name;
        for (int i = 2; names.count(name); ++i) name = fmt::format("{} ({})", body.name, i);
        names.insert(name);
        extrasByNode[name] = extrasOf(body, floors[b], report);
        auto* node = new aiNode(name);
        node->mNumMeshes = static_cast<unsigned>(used.size());
        node->mMeshes = new unsigned[used.size()];
        std::copy(used.begin(), used.end(), node->mMeshes);
        node->mParent = scene->mRootNode;
        const Track& track = replay.tracks[b];
        if (!track.keys.empty()) {
            const Key& first = track.keys.front();
            // A body hidden at the start rests at full size: assimp writes a node's matrix as
            // translation, rotation and scale, and a matrix scaled to nothing has no rotation (the
            // validator's ROTATION_NON_UNIT); the animation hides it.
            const Eigen::Vector3d restScale = first.scale.minCoeff() > 0.0 ? first.scale : Eigen::Vector3d::Ones();
            node->mTransformation = aiMatrix4x4(toAi(restScale), toAi(first.rotation), toAi(first.position));
        }
        nodes.push_back(node);
        nodeBody.push_back(b);
    }
    scene->mRootNode->mNumChildren = static_cast<unsigned>(nodes.size());
    scene->mRootNode->mChildren = new aiNode*[nodes.size()];
    std::copy(nodes.begin(), nodes.end(), scene->mRootNode->mChildren);
    scene->mNumMaterials = static_cast<unsigned>(materials.size());
    scene->mMaterials = new aiMaterial*[materials.size()];
    std::copy(materials.begin(), materials.end(), scene->mMaterials);
    scene->mNumMeshes = static_cast<unsigned>(meshes.size());
    scene->mMeshes = new aiMesh*[meshes.size()];
    std::copy(meshes.begin(), meshes.end(), scene->mMeshes);

    GltfSummary summary;
    summary.nodes = nodes.size() + 1;
    summary.meshes = meshes.size();
    summary.duration = replay.end / options.speed;

    // One animation: a channel for each body that moves or appears, times in seconds of animation.
    std::vector<aiNodeAnim*> channels;
    const double angleTolerance = options.angleTolerance * units::degree;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Track& track = replay.tracks[nodeBody[i]];
        if (track.keys.size() < 2 && !track.everHidden) continue;
        const std::vector<Key> keys = simplified(track.keys, options.positionTolerance, angleTolerance);
        // glTF keeps times as float32, and they must increase: keys closer than a float32 step of
        // animation time (7 ms of process time 22 s into the animation, at 3600x) are moved apart
        // by one step, so that a visibility step (1 ms) stays a step.
        std::vector<double> times;
        for (const Key& k : keys) {
            float t = static_cast<float>(k.time / options.speed);
            if (!times.empty() && t <= static_cast<float>(times.back())) t = std::nextafter(static_cast<float>(times.back()), INFINITY);
            times.push_back(static_cast<double>(t));
        }
        auto* channel = new aiNodeAnim();
        channel->mNodeName = nodes[i]->mName;
        const unsigned count = static_cast<unsigned>(keys.size());
        channel->mNumPositionKeys = channel->mNumRotationKeys = channel->mNumScalingKeys = count;
        channel->mPositionKeys = new aiVectorKey[count];
        channel->mRotationKeys = new aiQuatKey[count];
        channel->mScalingKeys = new aiVectorKey[count];
        for (unsigned k = 0; k < count; ++k) {
            const double t = times[k];
            channel->mPositionKeys[k] = aiVectorKey(t, toAi(keys[k].position));
            channel->mRotationKeys[k] = aiQuatKey(t, toAi(keys[k].rotation));
            channel->mScalingKeys[k] = aiVectorKey(t, toAi(keys[k].scale));
        }
        summary.keys += count;
        channels.push_back(channel);
    }
    summary.channels = channels.size();
    if (!channels.empty()) {
        auto* animation = new aiAnimation();
        animation->mName = aiString("construction");
        animation->mTicksPerSecond = 1.0;  // times are seconds (0 would give NaN times in the file)
        animation->mDuration = summary.duration;
        animation->mNumChannels = static_cast<unsigned>(channels.size());
        animation->mChannels = new aiNodeAnim*[channels.size()];
        std::copy(channels.begin(), channels.end(), animation->mChannels);
        scene->mNumAnimations = 1;
        scene->mAnimations = new aiAnimation* [1] { animation };
    }

    Assimp::Exporter exporter;
    const aiExportDataBlob* blob = exporter.ExportToBlob(scene.get(), "glb2");
    if (!blob || blob->next)
        throw RenderError(fmt::format("cannot write '{}': {}", file.string(), blob ? "assimp made more than one file" : exporter.GetErrorString()));
    std::string glb;
    try {
        glb = editGlbJson(std::string_view(static_cast<const char*>(blob->data), blob->size), [&](nlohmann::ordered_json& gltf) {
            gltf["asset"]["generator"] = "rubicon " RUBICON_VERSION;
            // The root by its place (the scene's top node), not by its name, which a body may share.
            const std::size_t root = gltf.at("scenes").at(gltf.value("scene", 0)).at("nodes").at(0).get<std::size_t>();
            nlohmann::ordered_json& written = gltf.at("nodes");
            for (std::size_t i = 0; i < written.size(); ++i) {
                if (i == root) written[i]["extras"] = {{"plan", report.plan}, {"run_id", folder.runId().hex()}, {"speed", options.speed}};
                else if (auto it = extrasByNode.find(written[i].value("name", "")); it != extrasByNode.end()) written[i]["extras"] = it->second;
            }
        });
    } catch (const std::exception& e) {  // the glTF's JSON not as assimp writes it: a rubicon bug
        throw RenderError(fmt::format("cannot write '{}': assimp's glTF: {}", file.string(), e.what()));
    }
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(glb.data(), static_cast<std::streamsize>(glb.size()));
    out.close();
    if (!out) throw RenderError(fmt::format("cannot write '{}'", file.string()));
    return summary;
}

}  // namespace rubicon::render
