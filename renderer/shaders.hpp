// The three shading models as rasterizer shaders. Each is copied per worker:
// begin_triangle() picks the face, load() gives a vertex's varyings (before
// the divide by w), shade() turns interpolated varyings into a pixel.
#pragma once

#include <algorithm>
#include <cstring>

#include <glm/geometric.hpp>

#include "renderer/framebuffer.hpp"
#include "renderer/lighting.hpp"
#include "renderer/pipeline.hpp"

namespace glim::render {

inline RGBA8 to_rgba8(const glm::vec4& c) {
    return RGBA8{unorm8_from_float(c.r), unorm8_from_float(c.g), unorm8_from_float(c.b), unorm8_from_float(c.a)};
}

/// unorm8_from_float on lanes, each result in the low byte of its lane.
template <int W>
inline simd::U<W> unorm8_lanes(simd::F<W> v) {
    const simd::F<W> shifted = v * 255.0f + 12582912.0f;
    const simd::U<W> rounded = reinterpret_cast<simd::U<W>>(shifted) & 0xffu;
    return simd::select<W>(v > 0.0f, simd::select<W>(v >= 1.0f, simd::U<W>{} + 255u, rounded), simd::U<W>{});
}

/// Four channels' lanes packed as RGBA8 (r in the low byte, as RGBA8 lies in memory).
template <int W>
inline simd::U<W> pack_rgba_lanes(simd::F<W> r, simd::F<W> g, simd::F<W> b, simd::F<W> a) {
    return unorm8_lanes<W>(r) | (unorm8_lanes<W>(g) << 8) | (unorm8_lanes<W>(b) << 16) | (unorm8_lanes<W>(a) << 24);
}

inline std::uint32_t packed_rgba(RGBA8 c) {
    std::uint32_t u;
    std::memcpy(&u, &c, sizeof u);
    return u;
}

/// Eye position divided by w, as the lighting equation wants it.
inline glm::vec3 eye_point(const glm::vec4& p) {
    return p.w != 0.0f && p.w != 1.0f ? glm::vec3(p) / p.w : glm::vec3(p);
}

/// GL_FLAT: the provoking vertex's lit colour for the whole triangle (and for
/// every piece clipping makes of it).
struct FlatShader {
    static constexpr int varyings = 0;
    static constexpr bool deferred = false;
    const glm::vec4* lit[2];
    RGBA8 color;

    FlatShader(const BatchPlan&, const Scene&, const FrameArrays& a) : lit{a.lit[0].data(), a.lit[1].data()} {}
    void begin_triangle(std::uint32_t provoking, int face) { color = to_rgba8(lit[face][provoking]); }
    void load(std::uint32_t, float*) const {}
    RGBA8 shade(const float*) const { return color; }
    template <int W>
    simd::U<W> shade_lanes(const simd::F<W>*) const {
        return simd::U<W>{} + packed_rgba(color);
    }
};

/// GL_SMOOTH: per-vertex lit colours, interpolated perspective-correctly.
struct GouraudShader {
    static constexpr int varyings = 4;
    static constexpr bool deferred = false;
    const glm::vec4* lit[2];
    const glm::vec4* face_lit = nullptr;

    GouraudShader(const BatchPlan&, const Scene&, const FrameArrays& a) : lit{a.lit[0].data(), a.lit[1].data()} {}
    void begin_triangle(std::uint32_t, int face) { face_lit = lit[face]; }
    void load(std::uint32_t v, float* out) const {
        const glm::vec4& c = face_lit[v];
        out[0] = c.r;
        out[1] = c.g;
        out[2] = c.b;
        out[3] = c.a;
    }
    RGBA8 shade(const float* v) const {
        return RGBA8{unorm8_from_float(v[0]), unorm8_from_float(v[1]), unorm8_from_float(v[2]),
                     unorm8_from_float(v[3])};
    }
    template <int W>
    simd::U<W> shade_lanes(const simd::F<W>* v) const {
        return pack_rgba_lanes<W>(v[0], v[1], v[2], v[3]);
    }
};

/// GL_PHONG_WIN: eye position and normal (and the vertex colour when colour
/// material needs it) interpolated perspective-correctly; the normal is
/// renormalized and the same lighting equation runs per fragment. Shading is
/// deferred to the end of the frame (or the next clear), so it runs once per
/// visible pixel however much overdraw there is.
///
/// W is the lane width of its lighting (4, or 8 with AVX2: then the resolve
/// entry point is compiled for AVX2 and must only run where the CPU has it).
template <unsigned F, bool HasColor, int W = 4>
struct PhongShader {
    static constexpr int varyings = HasColor ? 10 : 6;
    static constexpr bool deferred = true;
    static_assert(varyings <= max_deferred_varyings);
    const LightingContext* lc;
    const glm::vec4* position;
    const glm::vec3* normal;
    const glm::vec4* color;
    int face = 0;

    PhongShader(const BatchPlan& plan, const Scene& scene, const FrameArrays&)
        : lc(&plan.lighting_context),
          position(scene.vertices.position_eye.data()),
          normal(scene.vertices.normal_eye.data()),
          color(scene.vertices.color.data()) {}
    void begin_triangle(std::uint32_t, int f) {
        // One-sided lighting lights back faces with the front material and
        // the normal as given; two-sided uses the back material and -n.
        face = lc->two_side ? f : 0;
    }
    void load(std::uint32_t v, float* out) const {
        const glm::vec3 p = eye_point(position[v]);
        const glm::vec3& n = normal[v];
        out[0] = p.x;
        out[1] = p.y;
        out[2] = p.z;
        out[3] = n.x;
        out[4] = n.y;
        out[5] = n.z;
        if constexpr (HasColor) {
            const glm::vec4& c = color[v];
            out[6] = c.r;
            out[7] = c.g;
            out[8] = c.b;
            out[9] = c.a;
        }
    }
    /// The packed RGBA8 colours of W points given as varying lanes.
    static simd::U<W> shade_lanes(const LightingContext& lc, int face, const simd::F<W>* v) {
        const simd::Vec3<W> p{v[0], v[1], v[2]};
        const simd::Vec3<W> n =
            safe_normalize<W>(simd::Vec3<W>{v[3], v[4], v[5]}) * simd::splat<W>(face == 1 ? -1.0f : 1.0f);
        Color4<W> c{simd::splat3<W>(1.0f, 1.0f, 1.0f), simd::splat<W>(1.0f)};
        if constexpr (HasColor) c = Color4<W>{{v[6], v[7], v[8]}, v[9]};
        const Color4<W> lit = light_lanes<F, W>(lc, face, p, n, c);
        return pack_rgba_lanes<W>(lit.rgb.x, lit.rgb.y, lit.rgb.z, lit.a);
    }
    RGBA8 shade(const float* v) const {
        simd::F<W> lanes[varyings];
        for (int k = 0; k < varyings; ++k) lanes[k] = simd::splat<W>(v[k]);
        const std::uint32_t packed = shade_lanes(*lc, face, lanes)[0];
        RGBA8 out;
        std::memcpy(static_cast<void*>(&out), &packed, sizeof out);
        return out;
    }

    void defer(const TriSetup<varyings>& t, DeferredTriangle& d) const {
        d.x0 = t.x0;
        d.y0 = t.y0;
        d.oow = t.oow;
        for (int k = 0; k < varyings; ++k) d.var[k] = t.var[k];
        d.shader_data = lc;
        d.face = face;
        if constexpr (W == 8) d.shade = &resolve_avx2;
        else d.shade = &resolve;
    }
    /// Interpolates and lights pixels (xs[i], y) of triangles tris[i], W at a
    /// time. Interpolation runs once per distinct triangle of the W lanes,
    /// with its planes broadcast, and keeps the lanes of that triangle: per
    /// lane the arithmetic of raster_triangle's perspective-correct varyings.
    static void resolve_lanes(const DeferredTriangle* const* tris, const int* xs, int count, int y, RGBA8* out) {
        using L = simd::F<W>;
        using M = simd::I<W>;
        const LightingContext& lc = *static_cast<const LightingContext*>(tris[0]->shader_data);
        const int face = tris[0]->face;
        for (int first = 0; first < count; first += W) {
            const int n = std::min(W, count - first);
            const DeferredTriangle* lane_tri[W];
            simd::I<W> x{};
            for (int lane = 0; lane < W; ++lane) {
                const int src = first + (lane < n ? lane : 0);
                lane_tri[lane] = tris[src];
                x[lane] = xs[src];
            }
            L v[varyings];
            for (int k = 0; k < varyings; ++k) v[k] = simd::splat<W>(0.0f);
            unsigned done = 0;
            for (int lane = 0; lane < W; ++lane) {
                if (done & (1u << lane)) continue;
                const DeferredTriangle& d = *lane_tri[lane];
                M mine{};
                for (int j = lane; j < W; ++j) {
                    if (lane_tri[j] != &d) continue;
                    mine[j] = -1;
                    done |= 1u << j;
                }
                const float yr = static_cast<float>(y) - d.y0;
                const L xr = simd::to_float<W>(x) - d.x0;
                const L w = simd::reciprocal_or_zero<W>((d.oow.base + d.oow.dy * yr) + d.oow.dx * xr);
                for (int k = 0; k < varyings; ++k)
                    v[k] = simd::select<W>(mine, ((d.var[k].base + d.var[k].dy * yr) + d.var[k].dx * xr) * w, v[k]);
            }
            const simd::U<W> rgba = shade_lanes(lc, face, v);
            for (int lane = 0; lane < n; ++lane) {
                const std::uint32_t packed = rgba[lane];
                std::memcpy(static_cast<void*>(out + first + lane), &packed, sizeof packed);
            }
        }
    }
    // The entry points resolve_deferred calls; flatten inlines the whole
    // lighting equation, so with AVX2 all of it is compiled for AVX2.
    [[GLIM_FLATTEN]] static void resolve(const DeferredTriangle* const* tris, const int* xs, int count, int y,
                                         RGBA8* out) {
        resolve_lanes(tris, xs, count, y, out);
    }
    [[GLIM_TARGET_AVX2, GLIM_FLATTEN]] static void resolve_avx2(const DeferredTriangle* const* tris, const int* xs,
                                                                  int count, int y, RGBA8* out) {
        resolve_lanes(tris, xs, count, y, out);
    }
};

}  // namespace glim::render
