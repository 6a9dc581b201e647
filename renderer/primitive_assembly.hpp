// Primitive assembly of a triangle after the vertex stage, as GL 1.x §2.13
// and llvmpipe order it: classify (facing, culling, degenerate), clip,
// window transform, snap to the sub-pixel grid and fan the clipped polygon
// into triangles for set-up. The bin and draw stages, `glim explain` and the
// wireframe overlay all decide a triangle's fate here, so a teaching tool
// can never disagree with the image.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "renderer/clip.hpp"
#include "renderer/batch_plan.hpp"
#include "renderer/setup.hpp"

namespace glim::render {

/// Homogeneous orientation: det[x y w] of the clip positions has the sign of
/// the window-space area once w > 0, and stays meaningful for triangles that
/// cross the eye plane (their clipped pieces all share it).
inline float homogeneous_det(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c) {
    return a.x * (b.y * c.w - c.y * b.w) - b.x * (a.y * c.w - c.y * a.w) + c.x * (a.y * b.w - b.y * a.w);
}

/// Whether a triangle is culled by glCullFace for its facing.
inline bool culled(const BatchPlan& plan, bool back) { return back ? plan.cull_back : plan.cull_front; }

/// Facing of a triangle that needs no clipping, as llvmpipe decides it: from
/// the float window area, and dropped when snapping collapses or flips it.
/// Sets `back` and the fixed-point `area`; returns false when it cannot draw.
inline bool direct_facing(const BatchPlan& plan, const PostVertex& A, const PostVertex& B, const PostVertex& C,
                          bool& back, std::int64_t& area) {
    const float det = (B.x - A.x) * (C.y - A.y) - (C.x - A.x) * (B.y - A.y);
    if (!(det != 0.0f)) return false;
    const bool ccw = det > 0.0f;
    back = ccw != plan.front_is_ccw;
    // The differences in 64 bits: exact for any snapped coordinates (those of
    // the vertex stage lie within the guard band, far inside 32 bits).
    const std::int64_t ax = A.X, ay = A.Y;
    area = (B.X - ax) * (C.Y - ay) - (C.X - ax) * (B.Y - ay);
    return area != 0 && (area > 0) == ccw;
}

/// Facing of a triangle that needs clipping, from its clip positions. Sets
/// `ccw` (window orientation) and `back`; returns false when it is degenerate.
inline bool clipped_facing(const BatchPlan& plan, const glm::vec4& a, const glm::vec4& b, const glm::vec4& c,
                           bool& ccw, bool& back) {
    const float hdet = homogeneous_det(a, b, c);
    if (!(hdet != 0.0f)) return false;
    ccw = hdet > 0.0f;
    back = ccw != plan.front_is_ccw;
    return true;
}

/// A post-vertex-stage vertex and its varyings (already multiplied by 1/w
/// for perspective-correct interpolation) as set-up reads them.
template <int N>
void make_setup_vertex(const PostVertex& pv, const float* var, SetupVertex<N>& sv) {
    sv.x = pv.x;
    sv.y = pv.y;
    sv.z = pv.z;
    sv.oow = pv.oow;
    sv.X = pv.X;
    sv.Y = pv.Y;
    for (int k = 0; k < N; ++k) sv.var[k] = var[k] * pv.oow;
}

/// Clips the triangle in buf_a[0..2] (clip positions and varyings) against
/// the planes its vertices' `outcodes` name, maps the polygon to window
/// coordinates, snaps it, and calls emit(a, b, c, area) for each triangle of
/// its fan whose fixed-point area keeps the orientation `ccw`. Nothing is
/// emitted when a clipped vertex has no window position.
template <int N, class Emit>
void assemble_clipped(const BatchPlan& plan, std::uint32_t outcodes, ClipVertex<N>* buf_a, ClipVertex<N>* buf_b,
                      bool ccw, Emit&& emit) {
    ClipVertex<N>* poly = nullptr;
    const int n = clip_polygon(plan.planes, outcodes, buf_a, buf_b, 3, poly);
    if (n < 3) return;
    SetupVertex<N> sv[max_clipped_vertices];
    for (int k = 0; k < n; ++k) {
        PostVertex pv;
        if (!to_window(poly[k].clip, plan.viewport, pv.x, pv.y, pv.z, pv.oow)) return;
        pv.X = snap(pv.x);
        pv.Y = snap(pv.y);
        make_setup_vertex(pv, poly[k].var, sv[k]);
    }
    for (int k = 1; k + 1 < n; ++k) {
        const std::int64_t area = fixed_area(sv[0], sv[k], sv[k + 1]);
        if (area == 0 || (area > 0) != ccw) continue;
        emit(sv[0], sv[k], sv[k + 1], area);
    }
}

/// Plans each batch the render draws, in command order, and calls f(plan): the teaching
/// overlays' view of the scene (wireframe, normals).
template <class F>
void for_each_drawn_batch(const Scene& scene, const RenderOptions& options, F&& f) {
    for (const Command& cmd : scene.commands) {
        if (cmd.kind != Command::Kind::draw || cmd.index >= scene.batches.size()) continue;
        BatchPlan plan;
        if (plan_batch(scene, scene.batches[cmd.index], options, plan)) f(plan);
    }
}

/// Calls f(indices, clip) for each triangle of the plan's batch that the render rasterizes:
/// its three vertex indices (within the vertex arrays) and clip positions, when it is not
/// degenerate and not culled by the homogeneous orientation, which has the sign of the
/// window area wherever the triangle is visible.
template <class F>
void for_each_drawn_triangle(const Scene& scene, const BatchPlan& plan, F&& f) {
    const std::size_t vcount = scene.vertices.size();
    const std::uint32_t* idx = scene.indices.data() + plan.batch->first_index;
    for (std::uint32_t t = 0; t < plan.batch->index_count / 3; ++t, idx += 3) {
        if (idx[0] >= vcount || idx[1] >= vcount || idx[2] >= vcount) continue;
        glm::vec4 clip[3];
        for (int k = 0; k < 3; ++k) clip[k] = plan.state->clip_from_eye * scene.vertices.position_eye[idx[k]];
        bool ccw = false, back = false;
        if (!clipped_facing(plan, clip[0], clip[1], clip[2], ccw, back) || culled(plan, back)) continue;
        f(idx, clip);
    }
}

}  // namespace glim::render
