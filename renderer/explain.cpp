#include "renderer/explain.hpp"

#include "renderer/fragment_ops.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "renderer/clip.hpp"
#include "renderer/fragment_ops.hpp"
#include "renderer/lighting.hpp"
#include "renderer/batch_plan.hpp"
#include "renderer/primitive_assembly.hpp"
#include "renderer/raster.hpp"
#include "renderer/setup.hpp"
#include "renderer/shaders.hpp"

namespace glim::render {

namespace {

void zero_rgb(glm::vec4& c) { c.r = c.g = c.b = 0.0f; }

}  // namespace

Scene scene_with_terms(const Scene& scene, unsigned keep) {
    Scene s = scene;
    for (RenderState& st : s.states) {
        if (!st.lighting) {
            if (keep & term_emission) continue;
            // Lighting with nothing to light it: every term is zero, so the
            // geometry still covers (and hides) what it covers, in black;
            // colour material on the (unlit) diffuse keeps the vertex alpha,
            // which the alpha test and blending read.
            st.lighting = true;
            for (Light& l : st.lights) l.enabled = false;
            zero_rgb(st.light_model.ambient);
            zero_rgb(st.front.emission);
            zero_rgb(st.back.emission);
            st.color_material = true;
            st.color_material_front = st.color_material_back = true;
            st.color_material_mode = ColorMaterialMode::diffuse;
            continue;
        }
        if (!(keep & term_ambient)) {
            zero_rgb(st.light_model.ambient);
            for (Light& l : st.lights) zero_rgb(l.ambient);
        }
        for (Light& l : st.lights) {
            if (!(keep & term_diffuse)) zero_rgb(l.diffuse);
            if (!(keep & term_specular)) zero_rgb(l.specular);
        }
        if (!(keep & term_emission)) {
            zero_rgb(st.front.emission);
            zero_rgb(st.back.emission);
            // Colour material in GL_EMISSION mode only replaces e_cm.
            if (st.color_material && st.color_material_mode == ColorMaterialMode::emission) st.color_material = false;
        }
    }
    return s;
}

// ---- the ID pass ------------------------------------------------------------

namespace {

/// A byte b as the float that unorm8_from_float maps back to b exactly.
float byte_float(std::uint32_t b) { return static_cast<float>(b & 0xffu) / 255.0f; }

}  // namespace

PixelSource PixelSources::at(int x, int y) const {
    PixelSource src;
    if (x < 0 || y < 0 || x >= width || y >= height) return src;
    const std::uint32_t id = ids[static_cast<std::size_t>(y) * width + x];
    if (id == no_triangle_id) return src;
    auto it = std::upper_bound(ranges.begin(), ranges.end(), id,
                               [](std::uint32_t v, const Range& r) { return v < r.first_id; });
    if (it == ranges.begin()) return src;
    --it;
    src.drawn = true;
    src.kind = it->kind;
    src.command = it->command;
    src.batch = it->batch;
    src.element = id - it->first_id;
    return src;
}

namespace {

/// How the id pass spells a primitive's number: in all four bytes, or, when
/// some batch has the alpha test on, in the three colour bytes, the alpha
/// byte keeping the fragment's own alpha so that the test rejects the same
/// fragments as in the image.
struct IdSpelling {
    bool alpha_test = false;
    std::optional<ShadeModel> shading_override;
    std::uint32_t none() const { return alpha_test ? 0xffffffu : no_triangle_id; }
    bool flat(const RenderState& st) const { return shading_override.value_or(st.shade_model) == ShadeModel::flat; }
};

glm::vec4 id_color(std::uint32_t id, const IdSpelling& spelling, float alpha) {
    return {byte_float(id), byte_float(id >> 8), byte_float(id >> 16),
            spelling.alpha_test ? alpha : byte_float(id >> 24)};
}

/// The alpha of the fragments at vertex v under `st`: the lit alpha is the
/// diffuse material's (the vertex colour's under colour material), front
/// face (GL 1.x section 2.13.1); unlit, the vertex colour's.
float vertex_alpha(const Scene& scene, const RenderState& st, std::uint32_t v) {
    if (v >= scene.vertices.size()) return 1.0f;
    const float vertex = clamp01(scene.vertices.color[v].a);
    if (!st.lighting) return vertex;
    const bool tracked = st.color_material && st.color_material_front &&
                         (st.color_material_mode == ColorMaterialMode::diffuse ||
                          st.color_material_mode == ColorMaterialMode::ambient_and_diffuse);
    return tracked ? vertex : clamp01(st.front.diffuse.a);
}

/// The id colour of vertex v of a primitive numbered `id` drawn with state `state`.
glm::vec4 id_vertex_color(const Scene& scene, std::uint32_t state, std::uint32_t v, std::uint32_t id,
                          const IdSpelling& spelling) {
    const float alpha = spelling.alpha_test && state < scene.states.size() ? vertex_alpha(scene, scene.states[state], v) : 1.0f;
    return id_color(id, spelling, alpha);
}

/// A vertex of the id scene: the source's position (or the origin for an
/// index past the arrays: a w = 0 vertex is dropped like a bad index).
std::uint32_t add_id_vertex(const Scene& scene, std::uint32_t v, const glm::vec4& color, Scene& ids) {
    const std::uint32_t index = static_cast<std::uint32_t>(ids.vertices.size());
    ids.vertices.position_eye.push_back(v < scene.vertices.size() ? scene.vertices.position_eye[v] : glm::vec4(0.0f));
    ids.vertices.normal_eye.push_back(glm::vec3(0, 0, 1));
    ids.vertices.color.push_back(color);
    return index;
}

bool add_triangle_ids(const Scene& scene, std::uint32_t ci, Scene& ids, std::uint32_t& next_id, const IdSpelling& spelling,
                      PixelSources& out) {
    const Command& cmd = scene.commands[ci];
    if (cmd.index >= scene.batches.size()) return true;
    const DrawBatch& b = scene.batches[cmd.index];
    if (b.first_index > scene.indices.size() || b.index_count > scene.indices.size() - b.first_index) return true;
    const std::uint32_t tris = b.index_count / 3;
    if (static_cast<std::uint64_t>(next_id) + tris >= spelling.none()) return false;
    out.ranges.push_back({next_id, ci, cmd.index, SourceKind::triangle});
    DrawBatch nb = b;
    nb.first_index = static_cast<std::uint32_t>(ids.indices.size());
    nb.index_count = tris * 3;
    const bool has_flags = scene.edge_flags.size() * 3 == scene.indices.size();
    const std::uint32_t* provoking = batch_provoking(scene, b);
    const bool flat = b.state < scene.states.size() && spelling.flat(scene.states[b.state]);
    for (std::uint32_t t = 0; t < tris; ++t, ++next_id) {
        // Flat shading takes every fragment's alpha from the provoking vertex.
        const std::uint32_t* tri = scene.indices.data() + b.first_index + 3 * t;
        std::uint32_t alpha_vertex = tri[2];
        if (provoking && provoking[t] < scene.vertices.size()) alpha_vertex = provoking[t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = flat ? alpha_vertex : tri[k];
            ids.indices.push_back(add_id_vertex(scene, tri[k], id_vertex_color(scene, b.state, v, next_id, spelling), ids));
        }
        ids.edge_flags.push_back(has_flags ? scene.edge_flags[b.first_index / 3 + t] : std::uint8_t{7});
    }
    ids.batches.push_back(nb);
    ids.commands.push_back({Command::Kind::draw, static_cast<std::uint32_t>(ids.batches.size() - 1)});
    return true;
}

bool add_line_ids(const Scene& scene, std::uint32_t ci, Scene& ids, std::uint32_t& next_id, const IdSpelling& spelling,
                  PixelSources& out) {
    const Command& cmd = scene.commands[ci];
    if (cmd.index >= scene.line_batches.size() || scene.line_indices.size() != 2 * scene.line_flags.size()) return true;
    const PrimitiveBatch& b = scene.line_batches[cmd.index];
    if (b.first > scene.line_flags.size() || b.count > scene.line_flags.size() - b.first) return true;
    if (static_cast<std::uint64_t>(next_id) + b.count >= spelling.none()) return false;
    out.ranges.push_back({next_id, ci, cmd.index, SourceKind::line});
    PrimitiveBatch nb = b;
    nb.first = static_cast<std::uint32_t>(ids.line_flags.size());
    for (std::uint32_t k = b.first; k < b.first + b.count; ++k, ++next_id) {
        for (int e = 0; e < 2; ++e) {
            const std::uint32_t v = scene.line_indices[2 * std::size_t{k} + e];
            ids.line_indices.push_back(add_id_vertex(scene, v, id_vertex_color(scene, b.state, v, next_id, spelling), ids));
        }
        ids.line_flags.push_back(scene.line_flags[k]);
    }
    ids.line_batches.push_back(nb);
    ids.commands.push_back({Command::Kind::lines, static_cast<std::uint32_t>(ids.line_batches.size() - 1)});
    return true;
}

bool add_point_ids(const Scene& scene, std::uint32_t ci, Scene& ids, std::uint32_t& next_id, const IdSpelling& spelling,
                   PixelSources& out) {
    const Command& cmd = scene.commands[ci];
    if (cmd.index >= scene.point_batches.size()) return true;
    const PrimitiveBatch& b = scene.point_batches[cmd.index];
    if (b.first > scene.point_indices.size() || b.count > scene.point_indices.size() - b.first) return true;
    if (static_cast<std::uint64_t>(next_id) + b.count >= spelling.none()) return false;
    out.ranges.push_back({next_id, ci, cmd.index, SourceKind::point});
    PrimitiveBatch nb = b;
    nb.first = static_cast<std::uint32_t>(ids.point_indices.size());
    for (std::uint32_t k = b.first; k < b.first + b.count; ++k, ++next_id) {
        const std::uint32_t v = scene.point_indices[k];
        ids.point_indices.push_back(add_id_vertex(scene, v, id_vertex_color(scene, b.state, v, next_id, spelling), ids));
    }
    ids.point_batches.push_back(nb);
    ids.commands.push_back({Command::Kind::points, static_cast<std::uint32_t>(ids.point_batches.size() - 1)});
    return true;
}

}  // namespace

PixelSources find_pixel_sources(const Scene& scene, const RenderOptions& options) {
    PixelSources out;
    Scene ids;
    ids.width = scene.width;
    ids.height = scene.height;
    ids.states = scene.states;
    ids.buffers = scene.buffers;
    ids.buffers.alpha = true;  // the id needs all four bytes (blending, which reads alpha, is off)
    IdSpelling spelling;
    spelling.alpha_test = std::any_of(scene.states.begin(), scene.states.end(),
                                      [](const RenderState& st) { return st.fragment.alpha_test; });
    spelling.shading_override = options.shading_override;
    for (RenderState& st : ids.states) {
        // With the alpha in the id, it is interpolated as the image's is; the
        // three id bytes are equal at every vertex, so interpolation keeps them.
        st.shade_model = spelling.alpha_test && !spelling.flat(st) ? ShadeModel::smooth : ShadeModel::flat;
        st.lighting = false;
        st.texture_unit.texture = -1;  // the id scene has no texture images or coordinates
        // The operations that change a fragment's colour would garble its id;
        // those that decide whether it is written (scissor, alpha and stencil tests, depth) stay.
        FragmentState& f = st.fragment;
        f.fog = f.blend = f.logic_op = false;
        f.color_mask = 0xF;
    }
    ids.clears = scene.clears;
    for (ClearOp& c : ids.clears) {
        c.clear_color = glm::vec4(1.0f);  // all bytes 255: no_triangle_id
        c.color_mask = 0xF;
    }

    // Every primitive gets vertices of its own whose colour spells its number
    // in RGBA bytes; flat shading writes exactly that colour.
    std::uint32_t next_id = 0;
    for (std::uint32_t ci = 0; ci < scene.commands.size(); ++ci) {
        const Command& cmd = scene.commands[ci];
        bool room = true;
        switch (cmd.kind) {
            case Command::Kind::clear: ids.commands.push_back(cmd); break;
            case Command::Kind::draw: room = add_triangle_ids(scene, ci, ids, next_id, spelling, out); break;
            case Command::Kind::lines: room = add_line_ids(scene, ci, ids, next_id, spelling, out); break;
            case Command::Kind::points: room = add_point_ids(scene, ci, ids, next_id, spelling, out); break;
            case Command::Kind::accum: break;  // glAccum moves colours, not which primitive drew them
        }
        if (!room) break;
    }

    RenderOptions id_options = options;
    id_options.shading_override.reset();  // each id state has its shading
    const Framebuffer fb = render(ids, id_options);
    out.width = fb.width;
    out.height = fb.height;
    out.ids.resize(static_cast<std::size_t>(fb.width) * fb.height);
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const RGBA8 c = fb.at(x, y);
            const std::uint32_t id = static_cast<std::uint32_t>(c.r) | static_cast<std::uint32_t>(c.g) << 8 |
                                     static_cast<std::uint32_t>(c.b) << 16 |
                                     (spelling.alpha_test ? 0u : static_cast<std::uint32_t>(c.a) << 24);
            out.ids[static_cast<std::size_t>(y) * fb.width + x] = id < next_id ? id : no_triangle_id;
        }
    return out;
}

// ---- the equation, term by term -------------------------------------------

namespace {

/// The material of `face` after colour material, as light_face takes it.
void material_for(const LightingContext& lc, int face, const glm::vec4& vertex_color, LightingExplanation& e) {
    const FaceMaterial& m = lc.face[face];
    e.ambient_cm = m.ambient;
    e.diffuse_cm = m.diffuse;
    e.specular_cm = m.specular;
    e.emission_cm = m.emission;
    e.shininess = m.shininess;
    if (lc.color_material && lc.color_material_face[face]) {
        switch (lc.color_material_mode) {
            case ColorMaterialMode::ambient: e.ambient_cm = vertex_color; break;
            case ColorMaterialMode::diffuse: e.diffuse_cm = vertex_color; break;
            case ColorMaterialMode::specular: e.specular_cm = vertex_color; break;
            case ColorMaterialMode::emission: e.emission_cm = vertex_color; break;
            case ColorMaterialMode::ambient_and_diffuse: e.ambient_cm = e.diffuse_cm = vertex_color; break;
        }
    }
}

}  // namespace

/// Every term of the equation at eye point p with normal n (already negated
/// for a two-sided back face), following light_face() step by step; `color`
/// is light_face's own result, the value the renderer uses.
LightingExplanation explain_lighting(const RenderState& st, const LightingContext& lc, int face, glm::vec3 p,
                                     glm::vec3 n, const glm::vec4& vertex_color) {
    LightingExplanation e;
    e.lit = true;
    e.face = face;
    e.position_eye = p;
    e.normal_eye = n;
    e.input_color = vertex_color;
    material_for(lc, face, vertex_color, e);
    e.global_ambient_light = lc.global_ambient;
    e.global_ambient = glm::vec3(e.ambient_cm) * lc.global_ambient;
    e.reflection_model = lc.reflection_model;
    e.separate_specular = lc.separate_specular;
    e.local_viewer = lc.local_viewer;
    const glm::vec3 to_eye = lc.local_viewer ? safe_normalize(-p) : glm::vec3(0, 0, 1);

    glm::vec3 sum = glm::vec3(e.emission_cm) + e.global_ambient;
    int prepared = 0;
    for (int i = 0; i < max_lights; ++i) {
        const Light& src = st.lights[i];
        if (!src.enabled) continue;
        LightExplanation le;
        le.gl_light = i;
        le.positional = src.position_eye.w != 0.0f;
        le.spot = src.spot_cutoff != 180.0f;
        if (le.spot) le.spot_cos_cutoff = std::max(0.0f, std::cos(glm::radians(src.spot_cutoff)));
        if (!le.positional && le.spot) {
            // prepare_lighting() folds a directional spot into the colours,
            // or drops the light outside the cone.
            le.to_light = safe_normalize(glm::vec3(src.position_eye));
            le.spot_cos = -glm::dot(le.to_light, safe_normalize(src.spot_direction_eye));
            if (!(le.spot_cos >= le.spot_cos_cutoff)) {
                le.outside_cone = true;
                le.spot_factor = 0;
                e.lights.push_back(le);
                continue;
            }
            le.spot_factor = src.spot_exponent != 0.0f ? fast_pow(le.spot_cos, src.spot_exponent) : 1.0f;
        }
        if (prepared >= lc.light_count) break;
        const PreparedLight& light = lc.lights[prepared++];

        glm::vec3 to_light = light.position;
        float att = 1.0f;
        if (light.positional) {
            const glm::vec3 d = light.position - p;
            const float dist2 = glm::dot(d, d);
            const float dist = std::sqrt(dist2);
            le.distance = dist;
            to_light = dist > 1e-30f ? d * (1.0f / dist) : glm::vec3(0);
            if (light.attenuated) {
                const float denom = light.kc + dist * (light.kl + dist * light.kq);
                att = 1.0f / std::max(denom, 1e-30f);
            }
            le.attenuation = att;
            if (light.spot) {
                le.spot_cos = -glm::dot(to_light, light.spot_direction);
                if (!(le.spot_cos >= light.cos_cutoff)) {
                    le.to_light = to_light;
                    le.outside_cone = true;
                    le.spot_factor = 0;
                    e.lights.push_back(le);
                    continue;
                }
                if (light.spot_exponent != 0.0f) {
                    le.spot_factor = fast_pow(le.spot_cos, light.spot_exponent);
                    att *= le.spot_factor;
                }
            }
        }
        le.to_light = to_light;
        le.ambient = glm::vec3(e.ambient_cm) * (att * light.ambient);
        const float n_dot_l = glm::dot(n, to_light);
        le.n_dot_l = std::max(n_dot_l, 0.0f);
        if (lc.reflection_model) {
            le.half_or_reflect = (2.0f * n_dot_l) * n - to_light;
        } else {
            le.half_or_reflect = (light.positional || lc.local_viewer) ? safe_normalize(to_light + to_eye)
                                                                       : light.half_infinite;
        }
        const float s = lc.reflection_model ? glm::dot(le.half_or_reflect, to_eye) : glm::dot(n, le.half_or_reflect);
        le.n_dot_h = std::max(s, 0.0f);
        if (n_dot_l > 0.0f) {
            le.diffuse = glm::vec3(e.diffuse_cm) * ((att * n_dot_l) * light.diffuse);
            if (light.has_specular) {
                le.specular_factor = specular_power(s, e.shininess);
                le.specular = glm::vec3(e.specular_cm) * ((att * le.specular_factor) * light.specular);
            }
        }
        sum += le.ambient + le.diffuse + le.specular;
        e.lights.push_back(le);
    }
    e.sum = sum;
    e.color = light_face<lf_all>(lc, face, p, n, vertex_color);
    return e;
}

LightingExplanation explain_unlit(const glm::vec4& vertex_color) {
    LightingExplanation e;
    e.lit = false;
    e.input_color = vertex_color;
    e.sum = glm::vec3(vertex_color);
    e.color = unlit_color(vertex_color);
    return e;
}

namespace {

// ---- one triangle at one pixel, as draw_batch() rasterizes it ---------------

/// Wraps a shader and records what it computes at the single pixel the
/// one-pixel scissor lets through.
template <class Shader>
struct Probe {
    static constexpr int varyings = Shader::varyings;
    static constexpr bool deferred = false;
    const Shader* inner;
    mutable bool hit = false;
    mutable float values[varyings > 0 ? varyings : 1] = {};
    mutable RGBA8 color;

    RGBA8 shade(const float* v) const {
        hit = true;
        for (int k = 0; k < varyings; ++k) values[k] = v[k];
        color = inner->shade(v);
        return color;
    }
};

/// Perspective-correct barycentric weights: three one-hot varyings.
struct BarycentricShader {
    static constexpr int varyings = 3;
    static constexpr bool deferred = false;
    std::uint32_t v[3];
    void begin_triangle(std::uint32_t, int) {}
    void load(std::uint32_t index, float* out) const {
        for (int k = 0; k < 3; ++k) out[k] = index == v[k] ? 1.0f : 0.0f;
    }
    RGBA8 shade(const float*) const { return {}; }
};

/// The fog coordinate as the fragment path interpolates it (one varying of its own:
/// each varying's plane and interpolation depend on nothing but its own values).
struct FogCoordinateShader {
    static constexpr int varyings = 1;
    static constexpr bool deferred = false;
    const VertexArrays* vertices;
    void begin_triangle(std::uint32_t, int) {}
    void load(std::uint32_t index, float* out) const { out[0] = fog_coordinate(vertices->position_eye[index]); }
    RGBA8 shade(const float*) const { return {}; }
};

struct ProbeTriangle {
    std::uint32_t i[3];
    std::uint32_t provoking;
};

struct ProbeFacts {
    bool clipped = false, back = false;
    float depth = 0;
};

/// The per-triangle part of draw_batch() for one triangle, restricted to
/// pixel (x, y) by the scissor given to setup (the edge walk and the planes
/// do not depend on the scissor). Returns whether the pixel was covered.
template <class Shader>
bool probe_triangle(const BatchPlan& plan, Shader& shader, const FrameArrays& arrays, const ProbeTriangle& tri, int x,
                    int y, int width, std::vector<RGBA8>& scratch, Probe<Shader>& probe, ProbeFacts& facts) {
    constexpr int N = Shader::varyings;
    const PostVertex& A = arrays.post[tri.i[0]];
    const PostVertex& B = arrays.post[tri.i[1]];
    const PostVertex& C = arrays.post[tri.i[2]];
    const Scissor pixel{x, y, x, y};
    RasterTarget target;
    target.color = scratch.data();
    target.width = width;
    target.pitch = width;
    const RowBand every_row;
    RasterCounters counters;
    auto raster = [&](const SetupVertex<N>& a, const SetupVertex<N>& b, const SetupVertex<N>& c, std::int64_t area) {
        TriSetup<N> t;
        if (!setup_triangle(a, b, c, area, pixel, t)) return;
        const bool before = probe.hit;
        probe.hit = false;
        raster_triangle<Probe<Shader>, false>(t, probe, target, every_row, counters);
        if (probe.hit) {
            const float yr = static_cast<float>(y) - t.y0, xr = static_cast<float>(x) - t.x0;
            const float z = (t.z.base + t.z.dy * yr) + t.z.dx * xr;
            facts.depth = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
        }
        probe.hit = probe.hit || before;
    };

    if ((A.outcode | B.outcode | C.outcode) == 0) {
        std::int64_t area = 0;
        if (!direct_facing(plan, A, B, C, facts.back, area)) return false;
        shader.begin_triangle(tri.provoking, facts.back ? 1 : 0);
        SetupVertex<N> sa, sb, sc;
        float var[N > 0 ? N : 1];
        shader.load(tri.i[0], var);
        make_setup_vertex(A, var, sa);
        shader.load(tri.i[1], var);
        make_setup_vertex(B, var, sb);
        shader.load(tri.i[2], var);
        make_setup_vertex(C, var, sc);
        raster(sa, sb, sc, area);
        return probe.hit;
    }

    facts.clipped = true;
    bool ccw = false;
    if (!clipped_facing(plan, A.clip, B.clip, C.clip, ccw, facts.back)) return false;
    shader.begin_triangle(tri.provoking, facts.back ? 1 : 0);
    ClipVertex<N> buf_a[max_clipped_vertices + 1], buf_b[max_clipped_vertices + 1];
    buf_a[0].clip = A.clip;
    buf_a[1].clip = B.clip;
    buf_a[2].clip = C.clip;
    shader.load(tri.i[0], buf_a[0].var);
    shader.load(tri.i[1], buf_a[1].var);
    shader.load(tri.i[2], buf_a[2].var);
    assemble_clipped<N>(plan, A.outcode | B.outcode | C.outcode, buf_a, buf_b, ccw, raster);
    return probe.hit;
}

/// Runs Shader over the triangle at the pixel; the recorded varyings and colour land in `probe`.
template <class Shader>
bool run_probe(const BatchPlan& plan, const Scene& scene, const FrameArrays& arrays, const ProbeTriangle& tri, int x,
               int y, std::vector<RGBA8>& scratch, Probe<Shader>& probe, Shader& shader, ProbeFacts& facts) {
    probe.inner = &shader;
    return probe_triangle(plan, shader, arrays, tri, x, y, scene.width, scratch, probe, facts);
}

}  // namespace

std::optional<PixelExplanation> explain_pixel(const Scene& scene, const RenderOptions& options, int x, int y) {
    if (x < 0 || y < 0 || x >= scene.width || y >= scene.height) return std::nullopt;
    return explain_pixel(scene, options, find_pixel_sources(scene, options), render(scene, options), x, y);
}

namespace {

/// The pixel no triangle drew: the last colour clear's colour.
void explain_background(const Scene& scene, PixelExplanation& e) {
    for (const Command& c : scene.commands) {
        if (c.kind != Command::Kind::clear || c.index >= scene.clears.size()) continue;
        if (!scene.clears[c.index].color) continue;
        e.cleared = true;
        e.clear_color = scene.clears[c.index].clear_color;
    }
    e.final_color = clamp01(e.clear_color);
    e.rgba8 = to_rgba8(e.final_color);
}

/// The triangle that drew the pixel, with its provoking vertex as draw_batch() takes it
/// (Scene::provoking); sets e.provoking to its corner, or -1 when it lies outside the triangle.
ProbeTriangle probed_triangle(const Scene& scene, const DrawBatch& batch, PixelExplanation& e) {
    const std::uint32_t base = batch.first_index + 3 * e.source.element;
    ProbeTriangle tri{{scene.indices[base], scene.indices[base + 1], scene.indices[base + 2]}, scene.indices[base + 2]};
    e.provoking = 2;
    if (const std::uint32_t* provoking = batch_provoking(scene, batch)) {
        const std::uint32_t pv = provoking[e.source.element];
        if (pv < scene.vertices.size()) tri.provoking = pv;
        e.provoking = -1;
        for (int k = 0; k < 3; ++k)
            if (tri.i[k] == tri.provoking) e.provoking = k;
    }
    e.provoking_index = tri.provoking;
    return tri;
}

/// The renderer's vertex stage for the triangle's vertices, and their colours with the
/// same equation the lighting stage evaluates (light_face).
void run_vertex_stages(const BatchPlan& plan, const Scene& scene, const ProbeTriangle& tri, FrameArrays& arrays) {
    arrays.post.resize(scene.vertices.size());
    arrays.lit[0].resize(scene.vertices.size());
    arrays.lit[1].resize(scene.vertices.size());
    const LightingContext& lc = plan.lighting_context;
    for (std::uint32_t v : {tri.i[0], tri.i[1], tri.i[2], tri.provoking}) {
        plan.vertex_stage(plan, scene, arrays, v, v + 1);
        const glm::vec4& c = scene.vertices.color[v];
        if (plan.lighting) {
            const glm::vec3 p = eye_point(scene.vertices.position_eye[v]);
            const glm::vec3 n = scene.vertices.normal_eye[v];
            arrays.lit[0][v] = light_face<lf_all>(lc, 0, p, n, c);
            arrays.lit[1][v] = lc.two_side ? light_face<lf_all>(lc, 1, p, -n, c) : arrays.lit[0][v];
        } else {
            arrays.lit[0][v] = arrays.lit[1][v] = unlit_color(c);
        }
    }
}

/// The lighting of vertex v for `face` (1: the back, with the normal reversed).
LightingExplanation explain_vertex_lighting(const BatchPlan& plan, const Scene& scene, int face, std::uint32_t v) {
    if (!plan.lighting) return explain_unlit(scene.vertices.color[v]);
    const glm::vec3 n = scene.vertices.normal_eye[v] * (face == 1 ? -1.0f : 1.0f);
    return explain_lighting(*plan.state, plan.lighting_context, face, eye_point(scene.vertices.position_eye[v]), n,
                            scene.vertices.color[v]);
}

/// What every pixel of the triangle is told: its vertices in eye and window space and their lighting.
void explain_vertices(const BatchPlan& plan, const Scene& scene, const ProbeTriangle& tri, const FrameArrays& arrays,
                      int face, bool phong, PixelExplanation& e) {
    for (int k = 0; k < 3; ++k) {
        VertexExplanation& ve = e.vertices[k];
        const std::uint32_t v = tri.i[k];
        const PostVertex& pv = arrays.post[v];
        ve.index = v;
        ve.position_eye = scene.vertices.position_eye[v];
        ve.window = glm::vec3(pv.x + 0.5f, pv.y + 0.5f, pv.z);
        ve.lighting = explain_vertex_lighting(plan, scene, face, v);
        if (plan.lighting && !phong) ve.lighting.color = arrays.lit[face][v];  // what the vertex stage stored
    }
}

/// Phong: the equation at the pixel, from the varyings the Phong shader interpolated there.
template <class Shader>
void explain_phong_fragment(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, const ProbeTriangle& tri,
                            int x, int y, std::vector<RGBA8>& scratch, PixelExplanation& e) {
    Shader shader(plan, scene, arrays);
    Probe<Shader> probe;
    ProbeFacts f;
    if (!run_probe(plan, scene, arrays, tri, x, y, scratch, probe, shader, f)) return;
    const float* v = probe.values;
    const glm::vec3 p(v[0], v[1], v[2]);
    const glm::vec3 n = safe_normalize(glm::vec3(v[3], v[4], v[5])) * (shader.face == 1 ? -1.0f : 1.0f);
    glm::vec4 c(1.0f);
    if constexpr (Shader::varyings > 6) c = glm::vec4(v[6], v[7], v[8], v[9]);
    e.fragment = explain_lighting(*plan.state, plan.lighting_context, shader.face, p, n, c);
    e.final_color = e.fragment.color;
    e.rgba8 = probe.color;
}

/// Flat: the provoking vertex's colour.
void explain_flat_fragment(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, const ProbeTriangle& tri,
                           int x, int y, int face, std::vector<RGBA8>& scratch, PixelExplanation& e) {
    FlatShader shader(plan, scene, arrays);
    Probe<FlatShader> probe;
    ProbeFacts f;
    run_probe(plan, scene, arrays, tri, x, y, scratch, probe, shader, f);
    e.final_color = arrays.lit[f.back && plan.lighting && plan.lighting_context.two_side ? 1 : 0][tri.provoking];
    e.rgba8 = probe.color;
    if (e.provoking < 0) {
        // A provoking vertex outside the triangle (a split quad): explain it too.
        e.fragment = explain_vertex_lighting(plan, scene, face, tri.provoking);
        e.fragment.color = e.final_color;
    }
}

/// Gouraud: the vertex colours interpolated at the pixel.
void explain_gouraud_fragment(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, const ProbeTriangle& tri,
                              int x, int y, std::vector<RGBA8>& scratch, PixelExplanation& e) {
    GouraudShader shader(plan, scene, arrays);
    Probe<GouraudShader> probe;
    ProbeFacts f;
    run_probe(plan, scene, arrays, tri, x, y, scratch, probe, shader, f);
    e.interpolated = glm::vec4(probe.values[0], probe.values[1], probe.values[2], probe.values[3]);
    e.final_color = clamp01(e.interpolated);
    e.rgba8 = probe.color;
}

}  // namespace

namespace {

/// explain_pixel up to the fragment's shaded colour.
PixelExplanation explain_shaded_pixel(const Scene& scene, const RenderOptions& options, const PixelSources& sources,
                                      const Framebuffer& rendered, int x, int y) {
    PixelExplanation e;
    e.x = x;
    e.y = y;
    e.source = sources.at(x, y);
    if (x >= 0 && y >= 0 && x < rendered.width && y < rendered.height) e.rendered = rendered.at(x, y);
    if (!e.source.drawn) {
        explain_background(scene, e);
        return e;
    }

    if (e.source.kind != SourceKind::triangle) {
        explain_primitive_pixel(scene, options, e);
        return e;
    }
    const DrawBatch& batch = scene.batches[e.source.batch];
    BatchPlan plan;
    if (!plan_batch(scene, batch, options, plan)) return e;  // cannot happen for a drawn pixel
    if (explain_unfilled_pixel(scene, options, plan, e)) return e;
    const ProbeTriangle tri = probed_triangle(scene, batch, e);
    FrameArrays arrays;
    run_vertex_stages(plan, scene, tri, arrays);

    const bool phong = plan.shading == ShadeModel::phong && plan.lighting;
    e.shading = phong ? ShadeModel::phong : (plan.shading == ShadeModel::flat ? ShadeModel::flat : ShadeModel::smooth);
    std::vector<RGBA8> scratch(static_cast<std::size_t>(scene.width) * scene.height);

    // Barycentric weights of the pixel (also for the flat and Phong reports).
    ProbeFacts facts;
    BarycentricShader bary{{tri.i[0], tri.i[1], tri.i[2]}};
    Probe<BarycentricShader> probe;
    if (run_probe(plan, scene, arrays, tri, x, y, scratch, probe, bary, facts))
        e.barycentric = glm::vec3(probe.values[0], probe.values[1], probe.values[2]);
    e.clipped = facts.clipped;
    e.back_facing = facts.back;
    e.depth = facts.depth;
    if (plan.state->fragment.fog) {
        FogCoordinateShader fog{&scene.vertices};
        Probe<FogCoordinateShader> fog_probe;
        ProbeFacts fog_facts;
        if (run_probe(plan, scene, arrays, tri, x, y, scratch, fog_probe, fog, fog_facts)) e.fog_coordinate = fog_probe.values[0];
    }

    const int face = plan.lighting && plan.lighting_context.two_side && facts.back ? 1 : 0;
    explain_vertices(plan, scene, tri, arrays, face, phong, e);
    if (phong && plan.lighting_context.color_material)
        explain_phong_fragment<PhongShader<lf_all, true>>(plan, scene, arrays, tri, x, y, scratch, e);
    else if (phong)
        explain_phong_fragment<PhongShader<lf_all, false>>(plan, scene, arrays, tri, x, y, scratch, e);
    else if (e.shading == ShadeModel::flat)
        explain_flat_fragment(plan, scene, arrays, tri, x, y, face, scratch, e);
    else
        explain_gouraud_fragment(plan, scene, arrays, tri, x, y, scratch, e);
    return e;
}

}  // namespace

PixelExplanation explain_pixel(const Scene& scene, const RenderOptions& options, const PixelSources& sources,
                               const Framebuffer& rendered, int x, int y) {
    PixelExplanation e = explain_shaded_pixel(scene, options, sources, rendered, x, y);
    if (e.source.drawn) {
        const std::uint32_t state = e.source.kind == SourceKind::triangle ? scene.batches[e.source.batch].state
                                    : e.source.kind == SourceKind::line   ? scene.line_batches[e.source.batch].state
                                                                          : scene.point_batches[e.source.batch].state;
        if (state < scene.states.size()) {
            e.textured = scene.states[state].texture_unit.texture >= 0;
            explain_fragment_ops(scene, options, scene.states[state], e);
        }
    } else {
        // The clears are replayed on the pixel, from GL's initial colour.
        e.cleared = false;
        e.clear_color = glm::vec4(0.0f);
    }
    explain_later_writes(scene, options, e);
    return e;
}

}  // namespace glim::render
