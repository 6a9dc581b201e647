// Polygon clipping in homogeneous clip space (Sutherland-Hodgman), with the
// shader's varyings interpolated linearly at the new vertices (linear in clip
// space is linear in eye space, so this is exact for any projection).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene.hpp"

namespace glim::render {

/// A vertex on its way through clipping: clip position plus N varyings.
template <int N>
struct ClipVertex {
    glm::vec4 clip;
    float var[N > 0 ? N : 1];
};

/// Planes as dot(plane, clip) >= 0 inside: near, far, left, right, bottom, top,
/// and w > 0, then the enabled user clip planes (GL 1.x section 2.11) in clip
/// space. The side planes sit on a guard band around the scissor rectangle,
/// so ordinary triangles are never cut there (coverage then equals llvmpipe's,
/// which does not clip at the sides either) while window coordinates stay small
/// enough for exact fixed-point edge functions.
struct ClipPlanes {
    static constexpr int view_count = 7;
    static constexpr int max_count = view_count + max_clip_planes;
    glm::vec4 plane[max_count];
    int count = view_count;  // view_count + the enabled user planes
};

/// The row vector `p` times `m` (a plane carried through the inverse of a
/// transform), summed in index order as Mesa's _mesa_transform_vector.
inline glm::vec4 plane_times(const glm::vec4& p, const glm::mat4& m) {
    glm::vec4 r;
    for (int c = 0; c < 4; ++c) r[c] = p[0] * m[c][0] + p[1] * m[c][1] + p[2] * m[c][2] + p[3] * m[c][3];
    return r;
}

/// The state's enabled user clip planes in clip space (eye plane times the
/// inverse projection, as Mesa clips them), into out[0..); returns how many.
inline int user_clip_planes(const RenderState& st, glm::vec4* out) {
    if (st.clip_plane_mask == 0) return 0;
    const glm::mat4 eye_from_clip = glm::inverse(st.clip_from_eye);
    int n = 0;
    for (int i = 0; i < max_clip_planes; ++i)
        if (st.clip_plane_mask >> i & 1u) out[n++] = plane_times(st.clip_plane_eye[i], eye_from_clip);
    return n;
}

/// The part [t0, t1] of the segment a + t (b - a), t in [0, 1], that lies
/// inside every plane (Liang-Barsky in homogeneous coordinates); false when
/// no part does. Lines and the teaching overlays clip their segments here.
inline bool segment_inside(const glm::vec4* planes, int count, const glm::vec4& a, const glm::vec4& b, float& t0,
                           float& t1) {
    t0 = 0.0f;
    t1 = 1.0f;
    for (int i = 0; i < count; ++i) {
        const glm::vec4& p = planes[i];
        const float da = glm::dot(p, a), db = glm::dot(p, b);
        if (da < 0.0f && db < 0.0f) return false;
        if (da >= 0.0f && db >= 0.0f) continue;
        const float t = da / (da - db);  // da and db differ in sign: no division by 0
        if (da < 0.0f) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    return true;
}
template <std::size_t N>
bool segment_inside(const glm::vec4 (&planes)[N], const glm::vec4& a, const glm::vec4& b, float& t0, float& t1) {
    return segment_inside(planes, static_cast<int>(N), a, b, t0, t1);
}

/// Bit i set when `clip` is outside plane i.
inline std::uint32_t outcode(const ClipPlanes& planes, const glm::vec4& clip) {
    std::uint32_t code = 0;
    for (int i = 0; i < planes.count; ++i)
        if (!(glm::dot(planes.plane[i], clip) >= 0.0f)) code |= 1u << i;
    return code;
}

/// Interpolates from the inside vertex towards the outside one, so a shared
/// edge yields the same new vertex from both triangles (no cracks).
template <int N>
ClipVertex<N> clip_intersection(const ClipVertex<N>& in, float d_in, const ClipVertex<N>& out, float d_out) {
    const float denom = d_in - d_out;  // > 0: d_in >= 0 > d_out
    const float t = denom > 0.0f ? d_in / denom : 0.0f;
    ClipVertex<N> v;
    v.clip = in.clip + t * (out.clip - in.clip);
    for (int k = 0; k < N; ++k) v.var[k] = in.var[k] + t * (out.var[k] - in.var[k]);
    return v;
}

/// Largest vertex count a triangle can reach after every plane.
inline constexpr int max_clipped_vertices = 3 + ClipPlanes::max_count;

/// Clips the convex polygon in `a` (count vertices) against the planes in
/// `mask`; `b` is scratch of the same size. Returns the resulting vertex
/// count and sets `result` to the buffer holding it.
template <int N>
int clip_polygon(const ClipPlanes& planes, std::uint32_t mask, ClipVertex<N>* a, ClipVertex<N>* b, int count,
                 ClipVertex<N>*& result) {
    ClipVertex<N>* src = a;
    ClipVertex<N>* dst = b;
    for (int p = 0; p < planes.count && count > 0; ++p) {
        if ((mask & (1u << p)) == 0) continue;
        const glm::vec4& plane = planes.plane[p];
        int n = 0;
        float d_prev = glm::dot(plane, src[count - 1].clip);
        for (int i = 0; i < count; ++i) {
            const ClipVertex<N>& prev = src[(i + count - 1) % count];
            const ClipVertex<N>& cur = src[i];
            const float d_cur = glm::dot(plane, cur.clip);
            const bool prev_in = d_prev >= 0.0f, cur_in = d_cur >= 0.0f;
            if (prev_in != cur_in && n < max_clipped_vertices) {
                dst[n++] = prev_in ? clip_intersection(prev, d_prev, cur, d_cur)
                                   : clip_intersection(cur, d_cur, prev, d_prev);
            }
            if (cur_in && n < max_clipped_vertices) dst[n++] = cur;
            d_prev = d_cur;
        }
        count = n;
        ClipVertex<N>* t = src;
        src = dst;
        dst = t;
    }
    result = src;
    return count;
}

}  // namespace glim::render
