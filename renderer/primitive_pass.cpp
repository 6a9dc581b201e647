#include "renderer/primitive_pass.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/batch_plan.hpp"
#include "renderer/fragment_ops.hpp"
#include "renderer/primitive_assembly.hpp"
#include "renderer/render.hpp"
#include "renderer/shaders.hpp"

namespace glim::render {

namespace {

/// A vertex after the per-vertex operations: clip position and front colour.
struct LitClipVertex {
    glm::vec4 clip;
    glm::vec4 color;  // lit, or the vertex colour when lit per pixel
    glm::vec3 eye, normal;
    float fog = 0;  // the fog coordinate (fragment_ops.hpp)
};

/// Vertex v's colour for `face`: lit (once, by light_vertices, when the plan
/// has them), or unlit, or the vertex colour when lit per pixel. Points and
/// lines take the front colour (GL 1.x section 2.13.1).
glm::vec4 vertex_color(const Scene& scene, const PrimitivePlan& plan, std::uint32_t v, int face) {
    const VertexArrays& va = scene.vertices;
    if (plan.per_pixel) return va.color[v];
    if (plan.lit[face]) return plan.lit[face][v];
    if (!plan.lighting) return unlit_color(va.color[v]);
    const glm::vec3 n = face == 1 ? -va.normal_eye[v] : va.normal_eye[v];
    return light_face<lf_all>(plan.lighting_context, face, eye_point(va.position_eye[v]), n, va.color[v]);
}

/// Vertex v after the per-vertex operations, lit for `face` (the back face
/// only for a two-sided polygon's outline or vertices, its normal negated).
LitClipVertex shade_vertex(const Scene& scene, const PrimitivePlan& plan, std::uint32_t v, int face = 0) {
    const VertexArrays& va = scene.vertices;
    LitClipVertex out;
    out.clip = plan.state->clip_from_eye * va.position_eye[v];
    out.eye = eye_point(va.position_eye[v]);
    out.normal = face == 1 ? -va.normal_eye[v] : va.normal_eye[v];
    out.color = vertex_color(scene, plan, v, face);
    out.fog = fog_coordinate(va.position_eye[v]);
    return out;
}

/// The view volume's planes: dot(plane, clip) >= 0 inside. Lines are cut at
/// them exactly (no guard band), as Mesa's draw module clips lines.
constexpr glm::vec4 view_volume[] = {
    {0, 0, 1, 1}, {0, 0, -1, 1}, {1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1}, {0, -1, 0, 1},
};

}  // namespace

bool inside_view_volume(const glm::vec4& c) {
    for (const glm::vec4& p : view_volume)
        if (!(glm::dot(p, c) >= 0.0f)) return false;
    return true;
}

namespace {

/// Whether a clip position lies inside the plan's user clip planes.
bool inside_user_planes(const PrimitivePlan& plan, const glm::vec4& c) {
    for (int i = 0; i < plan.user_plane_count; ++i)
        if (!(glm::dot(plan.user_planes[i], c) >= 0.0f)) return false;
    return true;
}

}  // namespace

bool inside_clip_volume(const PrimitivePlan& plan, const glm::vec4& clip) {
    return inside_view_volume(clip) && inside_user_planes(plan, clip);
}

namespace {

/// Cuts the segment at the view volume and the user clip planes; the new ends
/// take the attributes interpolated in clip space. False when nothing is left.
bool clip_segment(const PrimitivePlan& plan, LitClipVertex& a, LitClipVertex& b, bool user_planes) {
    float t0, t1;
    if (!segment_inside(view_volume, a.clip, b.clip, t0, t1)) return false;
    if (user_planes && plan.user_plane_count > 0) {
        float u0, u1;
        if (!segment_inside(plan.user_planes, plan.user_plane_count, a.clip, b.clip, u0, u1)) return false;
        t0 = std::max(t0, u0);
        t1 = std::min(t1, u1);
        if (t0 > t1) return false;
    }
    const LitClipVertex a0 = a;
    const auto at = [&](float t) {
        return LitClipVertex{a0.clip + t * (b.clip - a0.clip), a0.color + t * (b.color - a0.color),
                             a0.eye + t * (b.eye - a0.eye), a0.normal + t * (b.normal - a0.normal),
                             a0.fog + t * (b.fog - a0.fog)};
    };
    if (t1 < 1.0f) b = at(t1);
    if (t0 > 0.0f) a = at(t0);
    return true;
}

/// Window coordinates (not shifted); false for positions no raster can take.
bool to_primitive_vertex(const LitClipVertex& c, const ViewportTransform& xf, PrimitiveVertex& v) {
    if (!(c.clip.w > 0.0f)) return false;
    v.oow = 1.0f / c.clip.w;
    v.x = c.clip.x * v.oow * xf.sx + xf.tx;
    v.y = c.clip.y * v.oow * xf.sy + xf.ty;
    v.z = c.clip.z * v.oow * xf.sz + xf.tz;
    v.color = c.color;
    v.eye = c.eye;
    v.normal = c.normal;
    v.fog = c.fog;
    constexpr float limit = 1 << 24;
    return std::fabs(v.x) < limit && std::fabs(v.y) < limit && std::isfinite(v.z) && std::isfinite(v.oow);
}

/// A segment clipped and in window coordinates; false when nothing is left to draw.
bool segment_to_window(const PrimitivePlan& plan, LitClipVertex a, LitClipVertex b, PrimitiveVertex& wa,
                       PrimitiveVertex& wb, bool user_planes = true) {
    return clip_segment(plan, a, b, user_planes) && to_primitive_vertex(a, plan.viewport, wa) && to_primitive_vertex(b, plan.viewport, wb);
}

/// A point in window coordinates with its colour, or false when its centre
/// leaves the view volume. Lit per pixel, each fragment has the vertex's
/// position and normal, so the point is lit once there.
bool point_to_window(const PrimitivePlan& plan, const LitClipVertex& c, int face, PrimitiveVertex& v,
                     bool user_planes = true) {
    if (!inside_view_volume(c.clip) || (user_planes && !inside_user_planes(plan, c.clip)) ||
        !to_primitive_vertex(c, plan.viewport, v))
        return false;
    if (plan.per_pixel) v.color = light_face<lf_all>(plan.lighting_context, face, v.eye, safe_normalize(v.normal), v.color);
    return true;
}

PrimitiveVertex lerp(const PrimitiveVertex& a, const PrimitiveVertex& b, float t) {
    return {a.x + t * (b.x - a.x),          a.y + t * (b.y - a.y),
            a.z + t * (b.z - a.z),          a.oow + t * (b.oow - a.oow),
            a.color + t * (b.color - a.color), a.eye + t * (b.eye - a.eye),
            a.normal + t * (b.normal - a.normal), a.fog + t * (b.fog - a.fog)};
}

/// Line stipple: the segment is cut in window space into its "on" runs, one
/// pattern bit per pixel step along the longer axis, counting on from the
/// previous segment of a strip or loop; each run is set up as a segment of
/// its own (with its own diamond-exit ends) and attributes lerped in window
/// space, as Mesa's draw module stipples.
class Stippler {
  public:
    Stippler(const RenderState& st) : factor_(static_cast<unsigned>(st.line_stipple_factor)),
                                      pattern_(st.line_stipple_pattern) {}

    void restart() { counter_ = 0; }

    template <class Emit>
    void segment(const PrimitiveVertex& a, const PrimitiveVertex& b, bool restart, Emit&& emit) {
        if (restart) counter_ = 0;
        const float length = std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y));
        const unsigned steps = std::isfinite(length) ? static_cast<unsigned>(std::ceil(length)) : 0u;
        bool on = false;
        float start = 0;
        for (unsigned i = 0; i < steps; ++i) {
            const bool bit = (pattern_ >> (((counter_ + i) / factor_) & 15u)) & 1u;
            if (bit == on) continue;
            if (on) emit(lerp(a, b, start / length), lerp(a, b, static_cast<float>(i) / length));
            else start = static_cast<float>(i);
            on = bit;
        }
        if (on && start < length) emit(lerp(a, b, start / length), b);
        counter_ += steps;
    }

  private:
    unsigned factor_;
    std::uint16_t pattern_;
    unsigned counter_ = 0;
};

}  // namespace

bool plan_primitives(const Scene& scene, std::uint32_t state, const RenderOptions& options, PrimitivePlan& plan) {
    if (state >= scene.states.size()) return false;
    const RenderState& st = scene.states[state];
    plan.state = &st;
    if (!plan_window(scene, st, plan.scissor, plan.viewport)) return false;
    plan.lighting = st.lighting;
    if (plan.lighting) plan.lighting_context = prepare_lighting(st);
    const ShadeModel shading = options.shading_override.value_or(st.shade_model);
    plan.flat = shading == ShadeModel::flat;
    plan.per_pixel = plan.lighting && shading == ShadeModel::phong;
    plan.fb_height = scene.height;
    plan.user_plane_count = user_clip_planes(st, plan.user_planes);
    return true;
}

void light_vertices(const Scene& scene, const PrimitivePlan& plan, std::uint32_t begin, std::uint32_t end,
                    glm::vec4* lit0, glm::vec4* lit1) {
    const bool two_side = plan.lighting && plan.lighting_context.two_side;
    for (std::uint32_t v = begin; v < end; ++v) {
        lit0[v] = vertex_color(scene, plan, v, 0);
        if (two_side) lit1[v] = vertex_color(scene, plan, v, 1);
    }
}

void setup_line_batch(const Scene& scene, const PrimitiveBatch& batch, const PrimitivePlan& plan,
                      std::vector<LineSetup>& out, std::vector<std::uint32_t>* sources, std::uint32_t begin,
                      std::uint32_t end) {
    const std::size_t lines = scene.line_flags.size();
    if (scene.line_indices.size() != 2 * lines || batch.first > lines || batch.count > lines - batch.first) return;
    const std::uint32_t vcount = static_cast<std::uint32_t>(scene.vertices.size());
    const int width = line_pixel_width(plan.state->line_width);
    Stippler stippler(*plan.state);
    std::uint32_t k = batch.first + std::min(begin, batch.count);
    const auto emit = [&](const PrimitiveVertex& a, const PrimitiveVertex& b) {
        LineSetup s;
        if (!setup_line(a, b, width, plan.flat, plan.per_pixel, plan.fb_height, plan.scissor, s)) return;
        out.push_back(s);
        if (sources) sources->push_back(k - batch.first);
    };
    for (; k < batch.first + std::min(end, batch.count); ++k) {
        const std::uint32_t ia = scene.line_indices[2 * std::size_t{k}], ib = scene.line_indices[2 * std::size_t{k} + 1];
        if (ia >= vcount || ib >= vcount) continue;
        LitClipVertex a = shade_vertex(scene, plan, ia), b = shade_vertex(scene, plan, ib);
        // Flat shading: the end provokes, also for the ends clipping makes.
        if (plan.flat) a.color = b.color;
        const bool restart = scene.line_flags[k] & line_restarts_stipple;
        PrimitiveVertex wa, wb;
        if (!segment_to_window(plan, a, b, wa, wb)) {
            if (restart) stippler.restart();
            continue;
        }
        if (plan.state->line_stipple) stippler.segment(wa, wb, restart, emit);
        else emit(wa, wb);
    }
}

void setup_point_batch(const Scene& scene, const PrimitiveBatch& batch, const PrimitivePlan& plan,
                       std::vector<PointSetup>& out, std::vector<std::uint32_t>* sources, std::uint32_t begin,
                       std::uint32_t end) {
    const std::size_t points = scene.point_indices.size();
    if (batch.first > points || batch.count > points - batch.first) return;
    const std::uint32_t vcount = static_cast<std::uint32_t>(scene.vertices.size());
    const int size = point_pixel_size(plan.state->point_size);
    for (std::uint32_t k = batch.first + std::min(begin, batch.count); k < batch.first + std::min(end, batch.count); ++k) {
        const std::uint32_t i = scene.point_indices[k];
        if (i >= vcount) continue;
        PrimitiveVertex v;
        PointSetup p;
        if (!point_to_window(plan, shade_vertex(scene, plan, i), 0, v) || !setup_point(v, size, plan.scissor, p)) continue;
        out.push_back(p);
        if (sources) sources->push_back(k - batch.first);
    }
}

glm::vec4 line_fragment_color(const LineSetup& s, const PrimitivePlan& plan, int m) {
    const glm::vec4 color = s.color_at(m);
    if (!s.per_pixel) return color;
    glm::vec3 eye, normal;
    s.surface_at(m, eye, normal);
    return light_face<lf_all>(plan.lighting_context, s.face, eye, safe_normalize(normal), color);
}

namespace {

void unfilled_edges(const PrimitivePlan& plan, const LitClipVertex* v, std::uint8_t edges, int face,
                    std::vector<LineSetup>& lines, std::uint32_t source, std::vector<std::uint32_t>* sources,
                    bool user_planes = true) {
    const int width = line_pixel_width(plan.state->line_width);
    for (int e : {2, 0, 1}) {
        if (!(edges >> e & 1)) continue;
        PrimitiveVertex wa, wb;
        if (!segment_to_window(plan, v[e], v[(e + 1) % 3], wa, wb, user_planes)) continue;
        LineSetup s;
        // Flat: the colours are already the provoking vertex's.
        if (!setup_line(wa, wb, width, false, plan.per_pixel, plan.fb_height, plan.scissor, s)) continue;
        s.face = face;
        lines.push_back(s);
        if (sources) sources->push_back(source + static_cast<std::uint32_t>(e));
    }
}

void unfilled_points(const PrimitivePlan& plan, const LitClipVertex* v, std::uint8_t edges, int face,
                     std::vector<PointSetup>& points, std::uint32_t source, std::vector<std::uint32_t>* sources,
                     bool user_planes = true) {
    const int size = point_pixel_size(plan.state->point_size);
    for (int k = 0; k < 3; ++k) {
        if (!(edges >> k & 1) && !(edges >> ((k + 2) % 3) & 1)) continue;  // a vertex of no polygon edge
        PrimitiveVertex w;
        PointSetup p;
        if (!point_to_window(plan, v[k], face, w, user_planes) || !setup_point(w, size, plan.scissor, p)) continue;
        p.face = face;
        points.push_back(p);
        if (sources) sources->push_back(source + static_cast<std::uint32_t>(k));
    }
}

/// A polygon's vertex on its way through the user clip planes, with the flag of
/// the edge that starts at it.
struct FlaggedVertex {
    LitClipVertex v;
    bool edge;
};

LitClipVertex lerp(const LitClipVertex& a, const LitClipVertex& b, float t) {
    return {a.clip + t * (b.clip - a.clip), a.color + t * (b.color - a.color), a.eye + t * (b.eye - a.eye),
            a.normal + t * (b.normal - a.normal)};
}

/// Clips the triangle at the user clip planes as Mesa's draw module does before it
/// outlines polygons: an edge made along a user plane is an edge of the polygon
/// (edge flag set), the parts of the triangle's edges keep their flags; then calls
/// emit(triangle, edge bits) for each triangle of the fan of what is left.
template <class Emit>
void clip_unfilled(const PrimitivePlan& plan, const LitClipVertex* tri, std::uint8_t edges, Emit&& emit) {
    constexpr int max_n = 3 + max_clip_planes;
    FlaggedVertex buf[2][max_n + 1];
    int n = 3;
    for (int k = 0; k < 3; ++k) buf[0][k] = {tri[k], (edges >> k & 1) != 0};
    int in = 0;
    for (int p = 0; p < plan.user_plane_count && n >= 3; ++p) {
        const glm::vec4& plane = plan.user_planes[p];
        FlaggedVertex* src = buf[in];
        FlaggedVertex* dst = buf[in ^ 1];
        int m = 0;
        const FlaggedVertex* prev = &src[n - 1];
        float d_prev = glm::dot(plane, prev->v.clip);
        for (int i = 0; i < n && m < max_n; ++i) {
            const FlaggedVertex& cur = src[i];
            const float d = glm::dot(plane, cur.v.clip);
            const bool prev_in = d_prev >= 0.0f, cur_in = d >= 0.0f;
            if (prev_in) dst[m++] = *prev;
            if (prev_in != cur_in && m < max_n) {
                // From the inside vertex towards the outside one, as the triangle clipper.
                const float t = prev_in ? d_prev / (d_prev - d) : d / (d - d_prev);
                const LitClipVertex x = prev_in ? lerp(prev->v, cur.v, t) : lerp(cur.v, prev->v, t);
                // Going out, the new edge runs along the plane: drawn. Coming in, it is
                // the rest of the edge it cuts.
                dst[m++] = {x, prev_in ? true : prev->edge};
            }
            prev = &cur;
            d_prev = d;
        }
        n = m;
        in ^= 1;
    }
    // The fan from the polygon's first vertex, each triangle ordered with that vertex
    // last (the provoking position), as the draw module emits it.
    const FlaggedVertex* poly = buf[in];
    for (int i = 2; i < n; ++i) {
        const LitClipVertex t[3] = {poly[i - 1].v, poly[i].v, poly[0].v};
        const std::uint8_t bits = static_cast<std::uint8_t>((poly[i - 1].edge ? 1 : 0) |
                                                            (i == n - 1 && poly[i].edge ? 2 : 0) |
                                                            (i == 2 && poly[0].edge ? 4 : 0));
        emit(t, bits);
    }
}

}  // namespace

void setup_unfilled_batch(const Scene& scene, const BatchPlan& tri_plan, const PrimitivePlan& plan,
                          std::vector<LineSetup>& lines, std::vector<PointSetup>& points, UnfilledSources* sources,
                          std::uint32_t begin, std::uint32_t end) {
    const DrawBatch& batch = *tri_plan.batch;
    const std::size_t vcount = scene.vertices.size();
    const bool has_flags = scene.edge_flags.size() * 3 == scene.indices.size();
    const std::uint32_t* provoking = batch_provoking(scene, batch);
    const RenderState& st = *plan.state;
    for (std::uint32_t t = begin; t < std::min(end, batch.index_count / 3); ++t) {
        const std::size_t first = std::size_t{batch.first_index} + 3 * std::size_t{t};
        const std::uint32_t* idx = scene.indices.data() + first;
        if (idx[0] >= vcount || idx[1] >= vcount || idx[2] >= vcount) continue;
        LitClipVertex v[3];
        for (int k = 0; k < 3; ++k) v[k].clip = st.clip_from_eye * scene.vertices.position_eye[idx[k]];
        bool ccw = false, back = false;
        if (!clipped_facing(tri_plan, v[0].clip, v[1].clip, v[2].clip, ccw, back) || culled(tri_plan, back)) continue;
        const PolygonMode mode = back ? st.polygon_mode_back : st.polygon_mode_front;
        if (mode == PolygonMode::fill) continue;
        const int face = plan.lighting && plan.lighting_context.two_side && back ? 1 : 0;
        for (int k = 0; k < 3; ++k) v[k] = shade_vertex(scene, plan, idx[k], face);
        if (plan.flat) {
            const std::uint32_t pv = provoking ? provoking[t] : idx[2];
            const glm::vec4 c = pv < vcount ? vertex_color(scene, plan, pv, face) : v[2].color;
            for (LitClipVertex& x : v) x.color = c;
        }
        const std::uint8_t edges = has_flags ? scene.edge_flags[first / 3] : 7;
        bool cut = false;
        for (int k = 0; k < 3 && !cut; ++k) cut = !inside_user_planes(plan, v[k].clip);
        if (cut) {
            // What the planes leave is drawn as it is: its edges are not cut again.
            clip_unfilled(plan, v, edges, [&](const LitClipVertex* part, std::uint8_t bits) {
                if (mode == PolygonMode::line)
                    unfilled_edges(plan, part, bits, face, lines, 4 * t, sources ? &sources->lines : nullptr, false);
                else
                    unfilled_points(plan, part, bits, face, points, 4 * t, sources ? &sources->points : nullptr, false);
            });
            continue;
        }
        if (mode == PolygonMode::line) unfilled_edges(plan, v, edges, face, lines, 4 * t, sources ? &sources->lines : nullptr);
        else unfilled_points(plan, v, edges, face, points, 4 * t, sources ? &sources->points : nullptr);
    }
}

}  // namespace glim::render
