// glim explain for a pixel a point or line drew: the set-ups the frame draws
// with (primitive_pass.hpp), so the explanation cannot disagree with the image.
#include <cmath>

#include "renderer/explain.hpp"
#include "renderer/primitive_pass.hpp"
#include "renderer/shaders.hpp"

namespace glim::render {

namespace {

void explain_vertex(const Scene& scene, const PrimitivePlan& plan, std::uint32_t v, VertexExplanation& ve) {
    const VertexArrays& va = scene.vertices;
    ve.index = v;
    ve.position_eye = va.position_eye[v];
    const glm::vec4 clip = plan.state->clip_from_eye * va.position_eye[v];
    if (clip.w > 0.0f) {
        const ViewportTransform& xf = plan.viewport;
        ve.window = {clip.x / clip.w * xf.sx + xf.tx, clip.y / clip.w * xf.sy + xf.ty, clip.z / clip.w * xf.sz + xf.tz};
    }
    ve.lighting = plan.lighting ? explain_lighting(*plan.state, plan.lighting_context, 0,
                                                   eye_point(va.position_eye[v]), va.normal_eye[v], va.color[v])
                                : explain_unlit(va.color[v]);
}

void finish(PixelExplanation& e, const glm::vec4& color) {
    e.final_color = glm::vec4(clamp01(color.r), clamp01(color.g), clamp01(color.b), clamp01(color.a));
    e.rgba8 = RGBA8{unorm8_from_float(color.r), unorm8_from_float(color.g), unorm8_from_float(color.b),
                    unorm8_from_float(color.a)};
}

bool in_view_volume(const glm::vec4& c) {
    return std::fabs(c.x) <= c.w && std::fabs(c.y) <= c.w && std::fabs(c.z) <= c.w;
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

/// The last of the line's set-ups (a stippled line has several) covering the pixel.
void explain_line(const Scene& scene, const PrimitivePlan& plan, const PrimitiveBatch& batch, PixelExplanation& e) {
    std::vector<LineSetup> setups;
    std::vector<std::uint32_t> sources;
    setup_line_batch(scene, batch, plan, setups, &sources);
    const LineSetup* hit = nullptr;
    for (std::size_t k = 0; k < setups.size(); ++k) {
        if (sources[k] != e.source.element || e.y < setups[k].row_lo || e.y > setups[k].row_hi) continue;
        int lo, hi;
        line_row_span(setups[k], e.y, lo, hi);
        if (e.x >= lo && e.x <= hi) hit = &setups[k];
    }
    if (!hit) return;
    const int m = hit->x_major ? e.x : e.y;
    for (int k = 0; k < 2; ++k)
        e.clipped = e.clipped ||
                    !in_view_volume(plan.state->clip_from_eye * scene.vertices.position_eye[e.vertices[k].index]);
    if (!e.clipped) e.barycentric = line_weights(scene, plan, e, hit->x_major, m);
    e.depth = hit->depth_at(m);
    e.interpolated = hit->color_at(m);
    if (hit->per_pixel) {
        glm::vec3 eye, normal;
        hit->surface_at(m, eye, normal);
        e.fragment = explain_lighting(*plan.state, plan.lighting_context, 0, eye, safe_normalize(normal), e.interpolated);
    }
    finish(e, line_fragment_color(*hit, plan, m));
}

void explain_point(const Scene& scene, const PrimitivePlan& plan, const PrimitiveBatch& batch, PixelExplanation& e) {
    std::vector<PointSetup> setups;
    std::vector<std::uint32_t> sources;
    setup_point_batch(scene, batch, plan, setups, &sources);
    for (std::size_t k = 0; k < setups.size(); ++k) {
        if (sources[k] != e.source.element) continue;
        e.depth = setups[k].z;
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
    if (!plan_primitives(scene, batch, options, plan)) return;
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

}  // namespace glim::render
