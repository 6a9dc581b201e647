#include "renderer/normals_overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "renderer/batch_plan.hpp"
#include "renderer/primitive_assembly.hpp"
#include "renderer/wireframe.hpp"

namespace glim::render {

namespace {

/// The 3D point of a homogeneous eye position; false for w = 0 or overflow.
bool eye_point(const glm::vec4& p, glm::vec3& out) {
    if (!(p.w != 0.0f) || !std::isfinite(p.w)) return false;
    out = glm::vec3(p) / p.w;
    return std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
}

/// `v` scaled to length 1; false when it has no direction (or is not finite).
bool unit(const glm::vec3& v, glm::vec3& out) {
    const float len = glm::length(v);
    if (!(len > 0.0f) || !std::isfinite(len)) return false;
    out = v / len;
    return std::isfinite(out.x) && std::isfinite(out.y) && std::isfinite(out.z);
}

/// Largest window-depth change per pixel along x or y of a triangle whose
/// clip positions all have w > 0, capped; 0 when it cannot be computed (then
/// only the wireframe tolerance applies).
float depth_slope(const glm::vec4 clip[3], const ViewportTransform& xf) {
    float x[3], y[3], z[3];
    for (int k = 0; k < 3; ++k) {
        if (!(clip[k].w > 0.0f)) return 0.0f;
        const float oow = 1.0f / clip[k].w;
        x[k] = clip[k].x * oow * xf.sx + xf.tx;
        y[k] = clip[k].y * oow * xf.sy + xf.ty;
        z[k] = clip[k].z * oow * xf.sz + xf.tz;
    }
    const float ex1 = x[1] - x[0], ey1 = y[1] - y[0], ez1 = z[1] - z[0];
    const float ex2 = x[2] - x[0], ey2 = y[2] - y[0], ez2 = z[2] - z[0];
    const float area = ex1 * ey2 - ex2 * ey1;
    if (!(std::fabs(area) > 1e-6f) || !std::isfinite(area)) return 0.0f;  // edge-on: no usable plane
    const float dzdx = (ez1 * ey2 - ez2 * ey1) / area;
    const float dzdy = (ex1 * ez2 - ex2 * ez1) / area;
    const float m = std::max(std::fabs(dzdx), std::fabs(dzdy));
    return std::isfinite(m) ? std::min(m, normals_max_depth_slope) : normals_max_depth_slope;
}

struct DrawnTriangle {
    glm::vec3 p[3];
    float slope;
};

}  // namespace

float default_normal_length(const Scene& scene) {
    const std::size_t vcount = scene.vertices.size();
    const float inf = std::numeric_limits<float>::infinity();
    glm::vec3 lo(inf), hi(-inf);
    bool any = false;
    for (const Command& cmd : scene.commands) {
        if (cmd.kind != Command::Kind::draw || cmd.index >= scene.batches.size()) continue;
        const DrawBatch& batch = scene.batches[cmd.index];
        if (!batch_indices_valid(scene, batch)) continue;
        for (std::uint32_t i = 0; i < batch.index_count; ++i) {
            const std::uint32_t v = scene.indices[batch.first_index + i];
            glm::vec3 p;
            if (v >= vcount || !eye_point(scene.vertices.position_eye[v], p)) continue;
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
            any = true;
        }
    }
    if (!any) return 0.0f;
    const float radius = 0.5f * glm::length(hi - lo);
    return std::isfinite(radius) ? default_normal_length_fraction * radius : 0.0f;
}

NormalsCounts draw_normals(const Scene& scene, const RenderOptions& options, Framebuffer& fb,
                           const NormalsOptions& normals) {
    NormalsCounts counts;
    if (fb.width != scene.width || fb.height != scene.height) return counts;
    const std::size_t vcount = scene.vertices.size();
    if (scene.vertices.normal_eye.size() != vcount || scene.vertices.color.size() != vcount) return counts;
    const float length = normals.length > 0.0f && std::isfinite(normals.length) ? normals.length
                                                                                 : default_normal_length(scene);
    if (!(length > 0.0f) || !std::isfinite(length) || (normals.kinds & (face_normals | vertex_normals)) == 0)
        return counts;

    // Per vertex: the batch that last touched it (+1) and its largest foot slope there, so
    // that each vertex is drawn once per batch without clearing a vertex-sized array per batch.
    std::vector<std::uint32_t> stamp((normals.kinds & vertex_normals) ? vcount : 0, 0);
    std::vector<float> vertex_slope(stamp.size(), 0.0f);
    std::vector<std::uint32_t> touched;
    std::vector<DrawnTriangle> faces;
    std::uint32_t batch_number = 0;

    for_each_drawn_batch(scene, options, [&](const BatchPlan& plan) {
        ++batch_number;
        const RenderState& st = *plan.state;
        const bool depth_test = normals.honour_depth && plan.depth_test;
        touched.clear();
        faces.clear();
        for_each_drawn_triangle(scene, plan, [&](const std::uint32_t* idx, const glm::vec4* clip) {
            const float slope = depth_test ? depth_slope(clip, plan.viewport) : 0.0f;
            DrawnTriangle tri{{}, slope};
            bool points = true;
            for (int k = 0; k < 3; ++k) points = eye_point(scene.vertices.position_eye[idx[k]], tri.p[k]) && points;
            if (points && (normals.kinds & face_normals)) faces.push_back(tri);
            if (!(normals.kinds & vertex_normals)) return;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = idx[k];
                if (stamp[v] != batch_number) {
                    stamp[v] = batch_number;
                    vertex_slope[v] = slope;
                    touched.push_back(v);
                } else {
                    vertex_slope[v] = std::max(vertex_slope[v], slope);
                }
            }
        });
        auto segment = [&](const glm::vec3& foot, const glm::vec3& n, float slope, const RGBA8& color) {
            const glm::vec4 a = st.clip_from_eye * glm::vec4(foot, 1.0f);
            const glm::vec4 b = st.clip_from_eye * glm::vec4(foot + length * n, 1.0f);
            draw_clip_segment(plan, fb, a, b, depth_test, wireframe_depth_tolerance + slope, color);
        };
        for (const std::uint32_t v : touched) {
            glm::vec3 foot, n;
            if (!eye_point(scene.vertices.position_eye[v], foot) || !unit(scene.vertices.normal_eye[v], n)) continue;
            segment(foot, n, vertex_slope[v], normals.vertex_color);
            ++counts.vertex_segments;
        }
        for (const DrawnTriangle& tri : faces) {
            glm::vec3 n;
            if (!unit(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]), n)) continue;
            const glm::vec3 centroid = (tri.p[0] + tri.p[1] + tri.p[2]) / 3.0f;
            segment(centroid, n, tri.slope, normals.face_color);
            ++counts.face_segments;
        }
    });
    return counts;
}

}  // namespace glim::render
