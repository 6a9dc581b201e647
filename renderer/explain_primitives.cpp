// glim explain for a pixel a point or line drew: the set-ups the frame draws
// with (primitive_pass.hpp), so the explanation cannot disagree with the image.
#include <cmath>

#include "renderer/explain.hpp"
#include "renderer/primitive_pass.hpp"
#include "renderer/shaders.hpp"

namespace glim::render {

namespace {

void explain_vertex(const Scene& scene, const PrimitivePlan& plan, std::uint32_t v, VertexExplanation& ve,
                    int face = 0) {
    const VertexArrays& va = scene.vertices;
    ve.index = v;
    ve.position_eye = va.position_eye[v];
    float x, y, z, oow;
    if (to_window(plan.state->clip_from_eye * va.position_eye[v], plan.viewport, x, y, z, oow))
        ve.window = {x + 0.5f, y + 0.5f, z};  // to_window's x and y are shifted by -0.5
    const glm::vec3 n = face == 1 ? -va.normal_eye[v] : va.normal_eye[v];
    ve.lighting = plan.lighting ? explain_lighting(*plan.state, plan.lighting_context, face,
                                                   eye_point(va.position_eye[v]), n, va.color[v])
                                : explain_unlit(va.color[v]);
}

void finish(PixelExplanation& e, const glm::vec4& color) {
    e.final_color = clamp01(color);
    e.rgba8 = to_rgba8(color);
}

/// The perspective-correct weights of the line's two vertices at major
/// coordinate m, from their window positions and 1/w (unclipped lines).
glm::vec3 line_weights(const Scene& scene, const PrimitivePlan& plan, const PixelExplanation& e, bool x_major, int m) {
    const glm::vec3 a = e.vertices[0].window, b = e.vertices[1].window;
    const float m1 = x_major ? a.x : a.y, m2 = x_major ? b.x : b.y;
    const float wa = (plan.state->clip_from_eye * scene.vertices.position_eye[e.vertices[0].index]).w;
    const float wb = (plan.state->clip_from_eye * scene.vertices.position_eye[e.vertices[1].index]).w;
    if (m1 == m2 || !(wa > 0.0f) || !(wb > 0.0f)) return glm::vec3(0.0f);
    const float s = (static_cast<float>(m) + 0.5f - m1) / (m2 - m1);
    const float pa = (1.0f - s) / wa, pb = s / wb;
    const float w = pb / (pa + pb);
    return {1.0f - w, w, 0.0f};
}

bool covers(const LineSetup& s, int x, int y) {
    if (y < s.row_lo || y > s.row_hi) return false;
    int lo, hi;
    line_row_span(s, y, lo, hi);
    return x >= lo && x <= hi;
}

/// The fragment of set-up `s` at the pixel, as the frame draws it.
void explain_line_fragment(const Scene& scene, const PrimitivePlan& plan, const LineSetup& s, PixelExplanation& e) {
    const int m = s.x_major ? e.x : e.y;
    for (int k = 0; k < 2; ++k)
        e.clipped = e.clipped ||
                    !inside_clip_volume(plan, plan.state->clip_from_eye * scene.vertices.position_eye[e.vertices[k].index]);
    if (!e.clipped) e.barycentric = line_weights(scene, plan, e, s.x_major, m);
    e.depth = s.depth_at(m);
    e.fog_coordinate = s.fog_at(m);
    e.interpolated = s.color_at(m);
    if (s.per_pixel) {
        glm::vec3 eye, normal;
        s.surface_at(m, eye, normal);
        e.fragment = explain_lighting(*plan.state, plan.lighting_context, s.face, eye, safe_normalize(normal),
                                      e.interpolated);
    }
    finish(e, line_fragment_color(s, plan, m));
}

/// The last of the line's set-ups (a stippled line has several) covering the pixel.
void explain_line(const Scene& scene, const PrimitivePlan& plan, const PrimitiveBatch& batch, PixelExplanation& e) {
    std::vector<LineSetup> setups;
    std::vector<std::uint32_t> sources;
    setup_line_batch(scene, batch, plan, setups, &sources);
    const LineSetup* hit = nullptr;
    for (std::size_t k = 0; k < setups.size(); ++k)
        if (sources[k] == e.source.element && covers(setups[k], e.x, e.y)) hit = &setups[k];
    if (hit) explain_line_fragment(scene, plan, *hit, e);
}

void explain_point(const Scene& scene, const PrimitivePlan& plan, const PrimitiveBatch& batch, PixelExplanation& e) {
    std::vector<PointSetup> setups;
    std::vector<std::uint32_t> sources;
    setup_point_batch(scene, batch, plan, setups, &sources);
    for (std::size_t k = 0; k < setups.size(); ++k) {
        if (sources[k] != e.source.element) continue;
        e.depth = setups[k].z;
        e.fog_coordinate = setups[k].fog;
        e.interpolated = setups[k].color;
        e.barycentric = {1.0f, 0.0f, 0.0f};  // a point has its one vertex's attributes
        finish(e, setups[k].color);
    }
}

}  // namespace

void explain_primitive_pixel(const Scene& scene, const RenderOptions& options, PixelExplanation& e) {
    const bool line = e.source.kind == SourceKind::line;
    const std::vector<PrimitiveBatch>& batches = line ? scene.line_batches : scene.point_batches;
    if (e.source.batch >= batches.size()) return;
    const PrimitiveBatch& batch = batches[e.source.batch];
    PrimitivePlan plan;
    if (!plan_primitives(scene, batch.state, options, plan)) return;
    e.shading = plan.per_pixel ? ShadeModel::phong : plan.flat ? ShadeModel::flat : ShadeModel::smooth;
    e.vertex_count = line ? 2 : 1;
    const std::size_t first = static_cast<std::size_t>(batch.first) + e.source.element;
    for (int k = 0; k < e.vertex_count; ++k) {
        const std::uint32_t v = line ? scene.line_indices[2 * first + k] : scene.point_indices[first];
        if (v < scene.vertices.size()) explain_vertex(scene, plan, v, e.vertices[k]);
    }
    e.provoking = e.vertex_count - 1;  // a line's end, a point's only vertex
    e.provoking_index = e.vertices[e.provoking].index;
    if (line) explain_line(scene, plan, batch, e);
    else explain_point(scene, plan, batch, e);
}

bool explain_unfilled_pixel(const Scene& scene, const RenderOptions& options, const BatchPlan& tri_plan,
                            PixelExplanation& e) {
    const RenderState& st = *tri_plan.state;
    if (st.polygon_mode_front == PolygonMode::fill && st.polygon_mode_back == PolygonMode::fill) return false;
    PrimitivePlan plan;
    if (!plan_primitives(scene, tri_plan.batch->state, options, plan)) return false;
    std::vector<LineSetup> lines;
    std::vector<PointSetup> points;
    UnfilledSources sources;
    setup_unfilled_batch(scene, tri_plan, plan, lines, points, &sources);
    // The frame draws a batch's outlines, then its points: the last to cover the pixel shows.
    int line = -1, point = -1;
    for (std::size_t k = 0; k < lines.size(); ++k)
        if (sources.lines[k] / 4 == e.source.element && covers(lines[k], e.x, e.y)) line = static_cast<int>(k);
    for (std::size_t k = 0; k < points.size(); ++k) {
        const PointSetup& p = points[k];
        if (sources.points[k] / 4 == e.source.element && e.x >= p.col_lo && e.x <= p.col_hi && e.y >= p.row_lo &&
            e.y <= p.row_hi)
            point = static_cast<int>(k);
    }
    if (line < 0 && point < 0) return false;
    const std::uint32_t* idx = scene.indices.data() + tri_plan.batch->first_index + 3 * std::size_t{e.source.element};
    e.shading = plan.per_pixel ? ShadeModel::phong : plan.flat ? ShadeModel::flat : ShadeModel::smooth;
    if (point >= 0) {
        const int k = static_cast<int>(sources.points[static_cast<std::size_t>(point)] % 4);
        const int face = points[static_cast<std::size_t>(point)].face;
        e.unfilled_edge = k;
        e.vertex_count = 1;
        e.back_facing = face == 1;
        explain_vertex(scene, plan, idx[k], e.vertices[0], face);
        e.depth = points[static_cast<std::size_t>(point)].z;
        e.fog_coordinate = points[static_cast<std::size_t>(point)].fog;
        e.interpolated = points[static_cast<std::size_t>(point)].color;
        e.barycentric = {1.0f, 0.0f, 0.0f};
        finish(e, e.interpolated);
        return true;
    }
    const LineSetup& s = lines[static_cast<std::size_t>(line)];
    const int k = static_cast<int>(sources.lines[static_cast<std::size_t>(line)] % 4);
    e.unfilled_edge = k;
    e.vertex_count = 2;
    e.back_facing = s.face == 1;
    explain_vertex(scene, plan, idx[k], e.vertices[0], s.face);
    explain_vertex(scene, plan, idx[(k + 1) % 3], e.vertices[1], s.face);
    explain_line_fragment(scene, plan, s, e);
    return true;
}

}  // namespace glim::render
