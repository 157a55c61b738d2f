// Draws a replay's bodies with GL: one static buffer holds every distinct shape's triangles and
// edges, and each frame draws each shape once, instanced, with a model matrix and colour per piece.
#include "rubicon/render/renderer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <variant>

#include "gl_functions.hpp"
#include "rubicon/engine/tolerances.hpp"
#include "scene_meshes.hpp"
#include "text_overlay.hpp"

namespace rubicon::render {

engine::Colour kindColour(const std::string& componentKind) {
    if (componentKind == "wall_panel") return {0.80f, 0.76f, 0.68f};    // light concrete
    if (componentKind == "floor_slab") return {0.62f, 0.65f, 0.70f};    // blue-grey
    if (componentKind == "balcony_slab") return {0.66f, 0.45f, 0.36f};  // terracotta
    if (componentKind == "pallet") return {0.55f, 0.36f, 0.17f};        // timber
    return {0.60f, 0.60f, 0.60f};
}

namespace {

using Kind = scenes::ReplayBody::Kind;

// The colours of what has none of its own.
constexpr float groundColour[3] = {0.53f, 0.52f, 0.43f};   // the plan's ground: trodden earth
constexpr float terrainColour[3] = {0.37f, 0.47f, 0.30f};  // the land around it, to the horizon
constexpr float ropeColour[3] = {0.16f, 0.16f, 0.17f};
constexpr float gridDarkening = 0.80f;  // grid lines: the ground's colour, a little darker
constexpr float edgeDarkening = 0.55f;  // outlines: the face's colour, darker
// Sunlight from behind the viewer's right shoulder and high, whichever way the camera looks: the
// two walls a view sees are lit differently, both apart from the roof, and neither in shade.
Eigen::Vector3f sunFor(const Camera& camera) {
    Eigen::Vector3d back = camera.eye - camera.target;
    back.z() = 0.0;
    if (back.squaredNorm() < engine::tolerance::kSame) back = Eigen::Vector3d(-1, -1, 0);
    back.normalize();
    const Eigen::Vector3d right(-back.y(), back.x(), 0.0);  // the viewer's right: (looking along -back) x up
    return (0.75 * back + 0.45 * right + Eigen::Vector3d(0, 0, 1.2)).normalized().cast<float>();
}
// The rope's mesh: radius 1, length 1, scaled to each rope; fewer facets, ropes are thin.
constexpr int ropeSegments = 8;
constexpr double terrainHalfSize = 20000.0;  // metres: past the fog, so the horizon is haze

// Lighting is worked out per vertex: faces are flat (one normal for all three corners), so that is
// exact for them and llvmpipe, which shades every pixel on the CPU, interpolates one colour instead
// of a normal and a colour and does no lighting per pixel. The fog too, for pieces and lines: they
// are small beside the distance the fog starts at (150 m or more), so its change across one is
// nearly linear (a few colour steps at most across the plan's ground). Only the terrain, one quad reaching to the
// horizon, takes its fog per pixel, in a program of its own (FOG_PER_PIXEL defined).
const char* const shaderVersion = "#version 330 core\n";
const char* const fogPerPixel = "#define FOG_PER_PIXEL\n";
const char* const vertexShader = R"glsl(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in mat4 model;  // per instance, locations 2 to 5
layout(location = 6) in vec3 colour;
uniform mat4 viewProjection;
uniform vec3 toSun;
uniform float lit;   // 1 for faces; 0 for lines, drawn in their colour times `tint`
uniform float tint;
out vec3 shaded;
#ifdef FOG_PER_PIXEL
out vec3 worldPosition;
#else
uniform vec3 eye;
uniform vec3 sky;
uniform float fogStart;
uniform float fogEnd;
#endif
void main() {
    vec4 world = model * vec4(position, 1.0);
    vec3 c = colour * tint;
    if (lit > 0.5) {
        // Pieces are rigid, and ropes scale their radius evenly: the model's rotation turns normals.
        vec3 n = normalize(mat3(model) * normal);
        // Ambient light brighter from the sky than from the ground, and the sun's Lambert term.
        float ambient = mix(0.30, 0.42, 0.5 + 0.5 * n.z);
        c = colour * (ambient + 0.68 * max(dot(n, toSun), 0.0));
    }
#ifdef FOG_PER_PIXEL
    worldPosition = world.xyz;
    shaded = c;
#else
    shaded = mix(c, sky, clamp((distance(world.xyz, eye) - fogStart) / (fogEnd - fogStart), 0.0, 1.0));
#endif
    gl_Position = viewProjection * world;
}
)glsl";

const char* const fragmentShader = R"glsl(
in vec3 shaded;
#ifdef FOG_PER_PIXEL
in vec3 worldPosition;
uniform vec3 eye;
uniform vec3 sky;
uniform float fogStart;
uniform float fogEnd;
#endif
out vec4 fragment;
void main() {
#ifdef FOG_PER_PIXEL
    float fog = clamp((distance(worldPosition, eye) - fogStart) / (fogEnd - fogStart), 0.0, 1.0);
    fragment = vec4(mix(shaded, sky, fog), 1.0);
#else
    fragment = vec4(shaded, 1.0);
#endif
}
)glsl";

// A linked program and where its uniforms are.
struct Program {
    GLuint id = 0;
    GLint viewProjectionAt = -1, eyeAt = -1, toSunAt = -1, skyAt = -1, fogStartAt = -1, fogEndAt = -1, litAt = -1, tintAt = -1;
};

struct Instance {
    float model[16];  // column-major, as GL reads a mat4 attribute
    float colour[3];
};

// Where a shape's vertices are in the mesh buffer, and its pieces to draw this frame.
struct Mesh {
    GLint firstTriangleVertex = 0, triangleVertices = 0;
    GLint firstEdgeVertex = 0, edgeVertices = 0;
    std::vector<Instance> instances;
    std::size_t firstInstance = 0;  // in the instance buffer, this frame
    bool twoSided = false;
};

struct BodyPiece {
    std::size_t mesh = 0;
    engine::Pose offset;
    Eigen::AlignedBox3d localBox;  // the shape's, in its own frame
};

struct Body {
    Kind kind = Kind::robot_part;
    bool ground = false;
    std::vector<BodyPiece> pieces;
    double ropeRadius = 0.0;
    Eigen::Vector3f colour;
};

bool isDefaultColour(const engine::Colour& c) {
    const engine::Colour standard;
    return c.r == standard.r && c.g == standard.g && c.b == standard.b;
}

Eigen::Vector3f colourOf(const scenes::ReplayBody& body) {
    const auto vector = [](const float(&c)[3]) { return Eigen::Vector3f(c[0], c[1], c[2]); };
    if (!isDefaultColour(body.colour)) return {body.colour.r, body.colour.g, body.colour.b};
    if (body.componentKind == "ground") return vector(groundColour);
    if (body.kind == Kind::rope) return vector(ropeColour);
    const engine::Colour c = kindColour(body.componentKind);
    return {c.r, c.g, c.b};
}

// A light line around a rectangle of the picture (the inset), two pixels wide, inside it.
void drawFrame(Image& image, int x, int y, int width, int height) {
    constexpr std::uint8_t light[3] = {245, 245, 240};
    const int right = std::min(image.width, x + width), bottom = std::min(image.height, y + height);
    for (int row = std::max(0, y); row < bottom; ++row)
        for (int column = std::max(0, x); column < right; ++column) {
            const bool edge = row < y + 2 || row >= y + height - 2 || column < x + 2 || column >= x + width - 2;
            if (edge) std::copy(light, light + 3, image.pixel(column, row));
        }
}

Instance instanceOf(const Eigen::Matrix4f& model, const Eigen::Vector3f& colour) {
    Instance instance;
    std::copy(model.data(), model.data() + 16, instance.model);
    std::copy(colour.data(), colour.data() + 3, instance.colour);
    return instance;
}

}  // namespace

struct Renderer::Impl {
    GlContext& context;
    const GlFunctions& gl;
    std::vector<Body> bodies;
    std::vector<Mesh> meshes;
    std::size_t ropeMesh = 0, terrainMesh = 0;

    Program piecesProgram, terrainProgram;  // fog per vertex; fog per pixel
    GLuint meshArray = 0, gridArray = 0;
    GLuint meshBuffer = 0, gridBuffer = 0, instanceBuffer = 0;
    GLsizeiptr instanceCapacity = 0;  // bytes

    std::vector<Instance> staged;  // this frame's instances, grouped by mesh
    std::vector<MeshVertex> gridVertices;
    std::vector<double> gridKey;  // extent, height and spacing the grid buffer was built for
    GLint gridVertexCount = 0;
    std::unique_ptr<TextOverlay> overlay;

    Impl(GlContext& c, const scenes::ReplayHeader& header) : context(c), gl(c.gl()) {
        context.makeCurrent();
        piecesProgram = buildProgram(false);
        terrainProgram = buildProgram(true);
        buildMeshes(header);
        gl.GenBuffers(1, &instanceBuffer);
        gl.GenBuffers(1, &gridBuffer);
        gl.GenVertexArrays(1, &gridArray);
        gl.BindVertexArray(gridArray);
        gl.BindBuffer(GL_ARRAY_BUFFER, gridBuffer);
        pointVertexAttributes();
    }

    ~Impl() {
        context.makeCurrent();
        gl.DeleteVertexArrays(1, &meshArray);
        gl.DeleteVertexArrays(1, &gridArray);
        gl.DeleteBuffers(1, &meshBuffer);
        gl.DeleteBuffers(1, &gridBuffer);
        gl.DeleteBuffers(1, &instanceBuffer);
        gl.DeleteProgram(piecesProgram.id);
        gl.DeleteProgram(terrainProgram.id);
    }

    GLuint compile(GLenum stage, const char* source, bool perPixelFog) {
        const GLuint shader = gl.CreateShader(stage);
        const char* const parts[] = {shaderVersion, perPixelFog ? fogPerPixel : "", source};
        gl.ShaderSource(shader, 3, parts, nullptr);
        gl.CompileShader(shader);
        GLint ok = GL_FALSE;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (ok != GL_TRUE) {
            char log[2048] = {};
            gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
            gl.DeleteShader(shader);
            throw RenderError(fmt::format("the renderer's {} shader does not compile on {}: {}", stage == GL_VERTEX_SHADER ? "vertex" : "fragment",
                                          context.renderer(), log));
        }
        return shader;
    }

    Program buildProgram(bool perPixelFog) {
        const GLuint vertex = compile(GL_VERTEX_SHADER, vertexShader, perPixelFog);
        const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragmentShader, perPixelFog);
        Program program;
        program.id = gl.CreateProgram();
        gl.AttachShader(program.id, vertex);
        gl.AttachShader(program.id, fragment);
        gl.LinkProgram(program.id);
        gl.DeleteShader(vertex);
        gl.DeleteShader(fragment);
        GLint ok = GL_FALSE;
        gl.GetProgramiv(program.id, GL_LINK_STATUS, &ok);
        if (ok != GL_TRUE) {
            char log[2048] = {};
            gl.GetProgramInfoLog(program.id, sizeof log, nullptr, log);
            throw RenderError(fmt::format("the renderer's shaders do not link on {}: {}", context.renderer(), log));
        }
        const auto uniform = [&](const char* name) { return gl.GetUniformLocation(program.id, name); };
        program.viewProjectionAt = uniform("viewProjection");
        program.eyeAt = uniform("eye");
        program.toSunAt = uniform("toSun");
        program.skyAt = uniform("sky");
        program.fogStartAt = uniform("fogStart");
        program.fogEndAt = uniform("fogEnd");
        program.litAt = uniform("lit");
        program.tintAt = uniform("tint");
        return program;
    }

    // Positions and normals of the bound vertex buffer, for locations 0 and 1.
    void pointVertexAttributes() {
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex), reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
        gl.BindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
        for (GLuint location = 2; location <= 6; ++location) {
            gl.EnableVertexAttribArray(location);
            gl.VertexAttribDivisor(location, 1);
        }
    }

    // The instance attributes (locations 2 to 6) of the bound vertex array, from `first` on.
    void pointInstances(std::size_t first) {
        gl.BindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
        const std::size_t base = first * sizeof(Instance);
        for (GLuint column = 0; column < 4; ++column)
            gl.VertexAttribPointer(2 + column, 4, GL_FLOAT, GL_FALSE, sizeof(Instance),
                                   reinterpret_cast<const void*>(base + column * 4 * sizeof(float)));
        gl.VertexAttribPointer(6, 3, GL_FLOAT, GL_FALSE, sizeof(Instance), reinterpret_cast<const void*>(base + offsetof(Instance, colour)));
    }

    void buildMeshes(const scenes::ReplayHeader& header) {
        std::vector<MeshVertex> vertices;
        const auto add = [&](const MeshGeometry& geometry) {
            Mesh mesh;
            mesh.firstTriangleVertex = static_cast<GLint>(vertices.size());
            mesh.triangleVertices = static_cast<GLint>(geometry.triangles.size());
            vertices.insert(vertices.end(), geometry.triangles.begin(), geometry.triangles.end());
            mesh.firstEdgeVertex = static_cast<GLint>(vertices.size());
            mesh.edgeVertices = static_cast<GLint>(geometry.edges.size());
            mesh.twoSided = geometry.twoSided;
            vertices.insert(vertices.end(), geometry.edges.begin(), geometry.edges.end());
            meshes.push_back(std::move(mesh));
            return meshes.size() - 1;
        };
        std::map<std::vector<double>, std::size_t> byShape;
        for (const scenes::ReplayBody& b : header.bodies) {
            Body body;
            body.kind = b.kind;
            body.ground = b.componentKind == "ground";
            body.ropeRadius = b.ropeRadius;
            body.colour = colourOf(b);
            for (const engine::ShapePiece& piece : b.pieces) {
                // A robot's slender boxes are trusses (a crane's mast and jib): drawn as lattices.
                const auto* box = std::get_if<engine::BoxShape>(&piece.shape);
                const bool lattice = b.kind == Kind::robot_part && box != nullptr && isLatticeMember(box->halfExtents);
                std::vector<double> key = shapeKey(piece.shape);
                if (lattice) key.front() = -1.0;
                auto [found, isNew] = byShape.try_emplace(std::move(key), 0);
                if (isNew) found->second = add(lattice ? latticeMesh(box->halfExtents) : shapeMesh(piece.shape));
                body.pieces.push_back({found->second, piece.offset, shapeBox(piece.shape)});
            }
            bodies.push_back(std::move(body));
        }
        {
            MeshGeometry rope = cylinderMesh(1.0, 0.5, ropeSegments);
            // Its outline is the axis: a rope thinner than a pixel still shows as a line.
            rope.edges = {MeshVertex{{0, 0, -0.5f}, {0, 0, 0}}, MeshVertex{{0, 0, 0.5f}, {0, 0, 0}}};
            ropeMesh = add(rope);
        }
        {
            MeshGeometry terrain;
            const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
            for (const auto& [x, y] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}})
                terrain.triangles.push_back(MeshVertex{{x, y, 0.0f}, {up.x(), up.y(), up.z()}});
            terrainMesh = add(terrain);
        }
        gl.GenVertexArrays(1, &meshArray);
        gl.BindVertexArray(meshArray);
        gl.GenBuffers(1, &meshBuffer);
        gl.BindBuffer(GL_ARRAY_BUFFER, meshBuffer);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(MeshVertex)), vertices.data(), GL_STATIC_DRAW);
        pointVertexAttributes();
    }

    // Every visible piece as an instance of its mesh; the terrain under them all.
    void gatherInstances(const scenes::ReplayState& state, const RenderOptions& options, const Camera& camera, float groundHeight) {
        for (Mesh& mesh : meshes) mesh.instances.clear();
        for (std::uint32_t b = 0; b < bodies.size(); ++b) {
            const Body& body = bodies[b];
            if (!state.visible(b)) continue;
            if (!options.robots && (body.kind == Kind::robot_part || body.kind == Kind::rope)) continue;
            if (body.kind == Kind::rope) {
                const scenes::RopePose* rope = state.rope(b);
                if (rope == nullptr) continue;
                const Eigen::Vector3d along = rope->to - rope->from;
                const double length = along.norm();
                if (length <= 0.0 || body.ropeRadius <= 0.0) continue;
                const engine::Pose pose = engine::cylinderAlong(0.5 * (rope->from + rope->to), along);
                const Eigen::Matrix4d model = pose.matrix() * Eigen::Vector4d(body.ropeRadius, body.ropeRadius, length, 1.0).asDiagonal();
                meshes[ropeMesh].instances.push_back(instanceOf(model.cast<float>(), body.colour));
                continue;
            }
            const engine::Pose& pose = state.pose(b);
            const bool highlighted = std::find(options.highlighted.begin(), options.highlighted.end(), b) != options.highlighted.end();
            const Eigen::Vector3f colour = highlighted ? Eigen::Vector3f(highlightColour.r, highlightColour.g, highlightColour.b) : body.colour;
            for (const BodyPiece& piece : body.pieces)
                meshes[piece.mesh].instances.push_back(instanceOf((pose * piece.offset).matrix().cast<float>(), colour));
        }
        const Eigen::Vector4d terrainScale(terrainHalfSize, terrainHalfSize, 1.0, 1.0);
        Eigen::Matrix4d terrain = terrainScale.asDiagonal();
        terrain.block<3, 1>(0, 3) = Eigen::Vector3d(camera.eye.x(), camera.eye.y(), groundHeight);
        meshes[terrainMesh].instances.push_back(
            instanceOf(terrain.cast<float>(), Eigen::Vector3f(terrainColour[0], terrainColour[1], terrainColour[2])));

        // Nearest first: llvmpipe tests depth before shading, so what a nearer piece hides costs
        // little. When the work fills the picture most pieces are behind others.
        const Eigen::Vector3f eye = camera.eye.cast<float>();
        const auto distance = [&](const Instance& i) { return (Eigen::Vector3f(i.model[12], i.model[13], i.model[14]) - eye).squaredNorm(); };
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            if (m == terrainMesh) continue;
            std::vector<Instance>& list = meshes[m].instances;
            std::stable_sort(list.begin(), list.end(), [&](const Instance& a, const Instance& b) { return distance(a) < distance(b); });
        }
        staged.clear();
        for (Mesh& mesh : meshes) {
            mesh.firstInstance = staged.size();
            staged.insert(staged.end(), mesh.instances.begin(), mesh.instances.end());
        }
        // The grid's one instance: in place, in its colour.
        staged.push_back(instanceOf(Eigen::Matrix4f::Identity(), Eigen::Vector3f(groundColour[0], groundColour[1], groundColour[2]) * gridDarkening));

        const auto bytes = static_cast<GLsizeiptr>(staged.size() * sizeof(Instance));
        gl.BindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
        if (bytes > instanceCapacity) {
            instanceCapacity = std::max(bytes, 2 * instanceCapacity);
            gl.BufferData(GL_ARRAY_BUFFER, instanceCapacity, nullptr, GL_DYNAMIC_DRAW);
        }
        gl.BufferSubData(GL_ARRAY_BUFFER, 0, bytes, staged.data());
    }

    // Where a body is now: its pieces' boxes at its pose (a rope's ends and radius), site frame.
    Eigen::AlignedBox3d bodyBox(std::uint32_t b, const scenes::ReplayState& state) const {
        Eigen::AlignedBox3d box;
        const Body& body = bodies[b];
        if (body.kind == Kind::rope) {
            if (const scenes::RopePose* rope = state.rope(b)) {
                const Eigen::Vector3d r = Eigen::Vector3d::Constant(body.ropeRadius);
                box.extend(rope->from.cwiseMin(rope->to) - r);
                box.extend(rope->from.cwiseMax(rope->to) + r);
            }
            return box;
        }
        const engine::Pose& pose = state.pose(b);
        for (const BodyPiece& piece : body.pieces) {
            const engine::Pose at = pose * piece.offset;
            for (int corner = 0; corner < 8; ++corner) box.extend(at * piece.localBox.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
        }
        return box;
    }

    // The grid lies on the ground's top over its extent; without a ground, on z = 0 under
    // everything (rounded out, so that it changes seldom as the building grows). Returns the
    // height the terrain lies at.
    double updateGrid(const scenes::ReplayState& state, const RenderOptions& options) {
        Eigen::AlignedBox3d ground;
        for (std::uint32_t b = 0; b < bodies.size(); ++b)
            if (bodies[b].ground && state.visible(b)) ground.extend(bodyBox(b, state));
        const double height = ground.isEmpty() ? 0.0 : ground.max().z();
        double spacing = options.gridSpacing;
        if (!options.grid || !(spacing > 0.0) || !std::isfinite(spacing)) {
            gridVertexCount = 0;
            gridKey.clear();
            return height;
        }
        Eigen::AlignedBox2d area;
        if (!ground.isEmpty()) {
            area = Eigen::AlignedBox2d(ground.min().head<2>(), ground.max().head<2>());
        } else {
            Eigen::AlignedBox3d all;
            for (std::uint32_t b = 0; b < bodies.size(); ++b)
                if (state.visible(b)) all.extend(bodyBox(b, state));
            if (all.isEmpty()) {
                gridVertexCount = 0;
                return height;
            }
            const double step = 4.0 * spacing;
            area = Eigen::AlignedBox2d((all.min().head<2>() / step).array().floor().matrix() * step,
                                       (all.max().head<2>() / step).array().ceil().matrix() * step);
        }
        // Thousands of lines would only be noise: space them wider on a large ground.
        const Eigen::Vector2d size = area.sizes();
        const double lines = (size.x() + size.y()) / spacing;
        if (lines > 2000.0) spacing *= std::ceil(lines / 2000.0);

        std::vector<double> key{area.min().x(), area.min().y(), area.max().x(), area.max().y(), height, spacing};
        if (key == gridKey) return height;
        gridKey = std::move(key);
        gridVertices.clear();
        const auto point = [&](double x, double y) {
            return MeshVertex{{static_cast<float>(x), static_cast<float>(y), static_cast<float>(height)}, {0, 0, 0}};
        };
        for (double k = std::ceil(area.min().x() / spacing); k * spacing <= area.max().x(); ++k) {
            gridVertices.push_back(point(k * spacing, area.min().y()));
            gridVertices.push_back(point(k * spacing, area.max().y()));
        }
        for (double k = std::ceil(area.min().y() / spacing); k * spacing <= area.max().y(); ++k) {
            gridVertices.push_back(point(area.min().x(), k * spacing));
            gridVertices.push_back(point(area.max().x(), k * spacing));
        }
        gridVertexCount = static_cast<GLint>(gridVertices.size());
        gl.BindBuffer(GL_ARRAY_BUFFER, gridBuffer);
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(gridVertices.size() * sizeof(MeshVertex)), gridVertices.data(), GL_DYNAMIC_DRAW);
        return height;
    }

    void draw(const scenes::ReplayState& state, const Camera& camera, const RenderOptions& options) {
        const double groundHeight = updateGrid(state, options);
        gatherInstances(state, options, camera, static_cast<float>(groundHeight));

        const int width = context.width(), height = context.height();
        gl.BindFramebuffer(GL_FRAMEBUFFER, context.framebuffer());
        gl.Viewport(0, 0, width, height);
        gl.ClearColor(options.sky.x(), options.sky.y(), options.sky.z(), 1.0f);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        drawScene(camera, static_cast<double>(width) / height, options);
        if (const auto& inset = options.inset; inset && inset->width > 0 && inset->height > 0) {
            // GL counts rows from the bottom; the inset's rectangle is given from the top.
            const GLint x = inset->x, y = height - inset->y - inset->height;
            gl.Viewport(x, y, inset->width, inset->height);
            gl.Enable(GL_SCISSOR_TEST);
            gl.Scissor(x, y, inset->width, inset->height);
            gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            // The same instances: the terrain lies under the main eye, but it reaches far past both.
            drawScene(inset->camera, static_cast<double>(inset->width) / inset->height, options);
            gl.Disable(GL_SCISSOR_TEST);
        }
        gl.BindVertexArray(0);
    }

    // The staged instances seen from `camera` into the current viewport.
    void drawScene(const Camera& camera, double aspect, const RenderOptions& options) {
        const Eigen::Matrix4f viewProjection = (projectionMatrix(camera, aspect) * viewMatrix(camera)).cast<float>();
        const Eigen::Vector3f eye = camera.eye.cast<float>();
        const Eigen::Vector3f toSun = sunFor(camera);
        // Haze well beyond what the camera looks at: it hides the terrain's end in the horizon.
        const auto fogStart = static_cast<float>(std::max(150.0, 3.0 * (camera.target - camera.eye).norm()));
        for (const Program* program : {&terrainProgram, &piecesProgram}) {
            gl.UseProgram(program->id);
            gl.UniformMatrix4fv(program->viewProjectionAt, 1, GL_FALSE, viewProjection.data());
            gl.Uniform3fv(program->eyeAt, 1, eye.data());
            gl.Uniform3fv(program->toSunAt, 1, toSun.data());
            gl.Uniform3fv(program->skyAt, 1, options.sky.data());
            gl.Uniform1f(program->fogStartAt, fogStart);
            gl.Uniform1f(program->fogEndAt, 6.0f * fogStart);
            gl.Uniform1f(program->litAt, 1.0f);
            gl.Uniform1f(program->tintAt, 1.0f);
        }

        gl.BindVertexArray(meshArray);
        gl.FrontFace(GL_CCW);
        gl.CullFace(GL_BACK);
        gl.Enable(GL_CULL_FACE);
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        // Faces a little deeper than they are, so that their edges and the grid draw on top.
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PolygonOffset(1.0f, 1.0f);
        for (std::size_t m = 0; m < meshes.size(); ++m) {
            if (m == terrainMesh) continue;
            if (meshes[m].twoSided) gl.Disable(GL_CULL_FACE);
            drawMesh(meshes[m], GL_TRIANGLES);
            if (meshes[m].twoSided) gl.Enable(GL_CULL_FACE);
        }
        gl.Disable(GL_POLYGON_OFFSET_FILL);

        // The terrain is a backdrop like the sky: behind everything (at the far plane's depth, and
        // not clipped by it), drawn after the pieces so that llvmpipe shades only what they leave
        // uncovered, and writing no depth, so that edges and the grid draw over it as before.
        gl.DepthFunc(GL_LEQUAL);
        gl.DepthMask(GL_FALSE);
        gl.DepthRange(1.0, 1.0);
        gl.Enable(GL_DEPTH_CLAMP);
        gl.UseProgram(terrainProgram.id);
        drawMesh(meshes[terrainMesh], GL_TRIANGLES);
        gl.UseProgram(piecesProgram.id);
        gl.Disable(GL_DEPTH_CLAMP);
        gl.DepthRange(0.0, 1.0);
        gl.DepthMask(GL_TRUE);

        gl.Uniform1f(piecesProgram.litAt, 0.0f);
        gl.Uniform1f(piecesProgram.tintAt, edgeDarkening);
        for (const Mesh& mesh : meshes) drawMesh(mesh, GL_LINES);
        if (gridVertexCount > 0) {
            gl.Uniform1f(piecesProgram.tintAt, 1.0f);
            gl.BindVertexArray(gridArray);
            pointInstances(staged.size() - 1);
            gl.DrawArraysInstanced(GL_LINES, 0, gridVertexCount, 1);
        }
    }

    void drawMesh(const Mesh& mesh, GLenum mode) {
        const GLint first = mode == GL_LINES ? mesh.firstEdgeVertex : mesh.firstTriangleVertex;
        const GLint count = mode == GL_LINES ? mesh.edgeVertices : mesh.triangleVertices;
        if (mesh.instances.empty() || count == 0) return;
        pointInstances(mesh.firstInstance);
        gl.DrawArraysInstanced(mode, first, count, static_cast<GLsizei>(mesh.instances.size()));
    }
};

Renderer::Renderer(GlContext& context, const scenes::ReplayHeader& header) : impl_(std::make_unique<Impl>(context, header)) {}
Renderer::~Renderer() = default;

void Renderer::render(const scenes::ReplayState& state, const Camera& camera, const RenderOptions& options, Image& out) {
    Impl& r = *impl_;
    r.context.makeCurrent();
    r.draw(state, camera, options);
    r.context.readPixels(out);
    if (const auto& inset = options.inset; inset && inset->width > 0 && inset->height > 0)
        drawFrame(out, inset->x, inset->y, inset->width, inset->height);
    if (!options.overlay.empty()) {
        if (!r.overlay) r.overlay = std::make_unique<TextOverlay>(r.context.height());
        r.overlay->draw(options.overlay, out);
    }
}

}  // namespace rubicon::render
