// The three shading models as rasterizer shaders. Each is copied per worker:
// begin_triangle() picks the face, load() gives a vertex's varyings (before
// the divide by w), shade() turns interpolated varyings into a pixel.
#pragma once

#include <algorithm>
#include <bit>
#include <cstring>

#include <glm/geometric.hpp>

#include "renderer/framebuffer.hpp"
#include "renderer/lighting.hpp"
#include "renderer/batch_plan.hpp"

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
    glm::vec4 color_f{0};

    FlatShader(const BatchPlan&, const Scene&, const FrameArrays& a) : lit{a.lit[0].data(), a.lit[1].data()} {}
    void begin_triangle(std::uint32_t provoking, int face) {
        color_f = lit[face][provoking];
        color = to_rgba8(color_f);
    }
    void load(std::uint32_t, float*) const {}
    RGBA8 shade(const float*) const { return color; }
    /// The fragment's colour before conversion, for the fragment path (fragment_raster.hpp).
    glm::vec4 fragment_color(const float*) const { return color_f; }
    template <int W>
    void color_lanes(const simd::F<W>*, simd::F<W>* c) const {
        for (int k = 0; k < 4; ++k) c[k] = simd::splat<W>(color_f[k]);
    }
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
    glm::vec4 fragment_color(const float* v) const { return {v[0], v[1], v[2], v[3]}; }
    template <int W>
    void color_lanes(const simd::F<W>* v, simd::F<W>* c) const {
        for (int k = 0; k < 4; ++k) c[k] = v[k];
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
/// W is the lane width of its rasterization (4, or 8 with AVX2). Its
/// resolve lights 4, 8 or, where the plan allows AVX-512, 16 lanes; each
/// wide entry point is compiled for its instruction set and must only run
/// where the CPU has it.
template <unsigned F, bool HasColor, int W = 4>
struct PhongShader {
    static constexpr int varyings = HasColor ? 10 : 6;
    static constexpr bool deferred = true;
    const BatchPlan* plan;
    const LightingContext* lc;
    const VertexArrays* vertices;
    int face = 0;
    bool resolve_avx512_ok;

    PhongShader(const BatchPlan& p, const Scene& scene, const FrameArrays&)
        : plan(&p), lc(&p.lighting_context), vertices(&scene.vertices),
          resolve_avx512_ok(p.kernels == SimdKernels::avx512) {}
    void begin_triangle(std::uint32_t, int f) {
        // One-sided lighting lights back faces with the front material and
        // the normal as given; two-sided uses the back material and -n.
        face = lc->two_side ? f : 0;
    }
    static void load_vertex(const VertexArrays& va, std::uint32_t v, float* out) {
        const glm::vec3 p = eye_point(va.position_eye[v]);
        const glm::vec3& n = va.normal_eye[v];
        out[0] = p.x;
        out[1] = p.y;
        out[2] = p.z;
        out[3] = n.x;
        out[4] = n.y;
        out[5] = n.z;
        if constexpr (HasColor) {
            const glm::vec4& c = va.color[v];
            out[6] = c.r;
            out[7] = c.g;
            out[8] = c.b;
            out[9] = c.a;
        }
    }
    void load(std::uint32_t v, float* out) const { load_vertex(*vertices, v, out); }
    /// The packed RGBA8 colours of L points given as varying lanes.
    template <int L>
    static simd::U<L> shade_lanes(const LightingContext& lc, int face, const simd::F<L>* v) {
        const simd::Vec3<L> p{v[0], v[1], v[2]};
        const simd::Vec3<L> n =
            safe_normalize<L>(simd::Vec3<L>{v[3], v[4], v[5]}) * simd::splat<L>(face == 1 ? -1.0f : 1.0f);
        Color4<L> c{simd::splat3<L>(1.0f, 1.0f, 1.0f), simd::splat<L>(1.0f)};
        if constexpr (HasColor) c = Color4<L>{{v[6], v[7], v[8]}, v[9]};
        const Color4<L> lit = light_lanes<F, L>(lc, face, p, n, c);
        return pack_rgba_lanes<L>(lit.rgb.x, lit.rgb.y, lit.rgb.z, lit.a);
    }
    /// The lit colours of L fragments, unpacked.
    template <int L>
    void color_lanes(const simd::F<L>* v, simd::F<L>* out) const {
        const simd::Vec3<L> p{v[0], v[1], v[2]};
        const simd::Vec3<L> n =
            safe_normalize<L>(simd::Vec3<L>{v[3], v[4], v[5]}) * simd::splat<L>(face == 1 ? -1.0f : 1.0f);
        Color4<L> c{simd::splat3<L>(1.0f, 1.0f, 1.0f), simd::splat<L>(1.0f)};
        if constexpr (HasColor) c = Color4<L>{{v[6], v[7], v[8]}, v[9]};
        const Color4<L> lit = light_lanes<F, L>(*lc, face, p, n, c);
        out[0] = lit.rgb.x;
        out[1] = lit.rgb.y;
        out[2] = lit.rgb.z;
        out[3] = lit.a;
    }
    /// The lit colour of one fragment (lane 0 of a W-lane evaluation).
    glm::vec4 fragment_color(const float* v) const {
        simd::F<W> lanes[varyings], c[4];
        for (int k = 0; k < varyings; ++k) lanes[k] = simd::splat<W>(v[k]);
        color_lanes<W>(lanes, c);
        return {c[0][0], c[1][0], c[2][0], c[3][0]};
    }
    RGBA8 shade(const float* v) const {
        simd::F<W> lanes[varyings];
        for (int k = 0; k < varyings; ++k) lanes[k] = simd::splat<W>(v[k]);
        const std::uint32_t packed = shade_lanes<W>(*lc, face, lanes)[0];
        RGBA8 out;
        std::memcpy(static_cast<void*>(&out), &packed, sizeof out);
        return out;
    }

    using Record = DeferredRecord<varyings>;
    static_assert(sizeof(DeferredVertices) <= sizeof(Record::var));
    /// The complete record of a clipped piece of a triangle.
    void defer(const TriSetup<varyings>& t, Record& d) const {
        defer_header(t.x0, t.y0, d.header);
        d.header.oow = t.oow;
        for (int k = 0; k < varyings; ++k) d.var[k] = t.var[k];
        d.header.planes_pending = 0;
    }
    /// The record of an unclipped triangle, with its vertices instead of
    /// its planes (x0, y0: its planes' reference).
    void defer(float x0, float y0, const DeferredVertices& v, Record& d) const {
        defer_header(x0, y0, d.header);
        std::memcpy(static_cast<void*>(d.var), &v, sizeof v);
        d.header.planes_pending = 1;
    }
    void defer_header(float x0, float y0, DeferredHeader& h) const {
        h.x0 = x0;
        h.y0 = y0;
        h.shader_data = plan;
        h.face = static_cast<std::uint16_t>(face);
        if constexpr (W == 8) h.shade = resolve_avx512_ok ? &resolve_avx512 : &resolve_avx2;
        else h.shade = &resolve;
    }
    /// The planes a record of DeferredVertices lacks, computed as setup_triangle
    /// computes them from the same vertices (the same bits).
    static void complete(Record& d) {
        DeferredVertices v;
        std::memcpy(&v, static_cast<const void*>(d.var), sizeof v);
        const VertexArrays& va = *static_cast<const BatchPlan*>(d.header.shader_data)->vertices;
        SetupVertex<varyings> sv[3];
        for (int k = 0; k < 3; ++k) {
            float var[varyings];
            load_vertex(va, v.index[k], var);
            sv[k].oow = v.oow[k];
            for (int j = 0; j < varyings; ++j) sv[k].var[j] = var[j] * v.oow[k];
        }
        const PlaneBasis basis(v.x[0], v.y[0], v.x[1], v.y[1], v.x[2], v.y[2]);
        varying_planes(basis, sv[0], sv[1], sv[2], d.header.oow, d.var);
        d.header.planes_pending = 0;
    }
    /// Interpolates and lights the span's lanes (see DeferredShadeFn), N at a
    /// time. Interpolation runs once per distinct triangle of the N lanes,
    /// with its planes broadcast, and keeps the lanes of that triangle: per
    /// lane the arithmetic of raster_triangle's perspective-correct varyings.
    template <int N>
    static unsigned resolve_lanes(std::byte* records, const std::uint32_t* ids, unsigned lanes, int x, int y,
                                  RGBA8* color) {
        using L = simd::F<N>;  // N lanes of lighting (not the rasterizer's W)
        using M = simd::I<N>;
        using Packed = simd::U<N>;
        static_assert(deferred_group % N == 0);
        const DeferredHeader& lead = deferred_record<Record>(records, ids[std::countr_zero(lanes)]).header;
        const LightingContext& lc = static_cast<const BatchPlan*>(lead.shader_data)->lighting_context;
        const int face = lead.face;
        const float yf = static_cast<float>(y);
        unsigned others = 0;
        for (int first = 0; first < deferred_group; first += N) {
            unsigned pending = (lanes >> first) & ((1u << N) - 1u);
            if (pending == 0) continue;
            Packed id;
            std::memcpy(&id, ids + first, sizeof id);
            const L xf = simd::to_float<N>(simd::lane_index<N>() + (x + first));
            L v[varyings];
            for (int k = 0; k < varyings; ++k) v[k] = simd::splat<N>(0.0f);
            unsigned shaded = 0;
            while (pending != 0) {
                const std::uint32_t t = ids[first + std::countr_zero(pending)];
                // The lanes of triangle t (a triangle's lanes are all pending or none).
                const M mine = id == t;
                const unsigned bits = simd::sign_bits<N>(mine) & pending;
                pending &= ~bits;
                // A record of another shader only shares the header: read
                // the planes once the header says it is one of ours.
                const DeferredHeader& h = deferred_record<DeferredHeader>(records, t);
                if (h.shade != lead.shade || h.shader_data != lead.shader_data || h.face != lead.face) {
                    others |= bits << first;
                    continue;
                }
                shaded |= bits;
                Record& d = deferred_record<Record>(records, t);
                if (d.header.planes_pending != 0) complete(d);
                const float yr = yf - h.y0;
                const L xr = xf - h.x0;
                const L w = simd::reciprocal_or_zero<N>((h.oow.base + h.oow.dy * yr) + h.oow.dx * xr);
                for (int k = 0; k < varyings; ++k)
                    v[k] = simd::select<N>(mine, ((d.var[k].base + d.var[k].dy * yr) + d.var[k].dx * xr) * w, v[k]);
            }
            if (shaded == 0) continue;
            const Packed rgba = shade_lanes<N>(lc, face, v);
            if (shaded == (1u << N) - 1u) {
                std::memcpy(static_cast<void*>(color + first), &rgba, sizeof rgba);
                continue;
            }
            for (; shaded != 0; shaded &= shaded - 1) {
                const int lane = std::countr_zero(shaded);
                const std::uint32_t packed = rgba[lane];
                std::memcpy(static_cast<void*>(color + first + lane), &packed, sizeof packed);
            }
        }
        return others;
    }
    // The entry points resolve_deferred calls; flatten inlines the whole
    // lighting equation, so with AVX2 (AVX-512) all of it is compiled for it.
    [[GLIM_FLATTEN]] static unsigned resolve(std::byte* records, const std::uint32_t* ids, unsigned lanes,
                                             int x, int y, RGBA8* color) {
        return resolve_lanes<4>(records, ids, lanes, x, y, color);
    }
    [[GLIM_TARGET_AVX2, GLIM_FLATTEN]] static unsigned resolve_avx2(std::byte* records,
                                                                      const std::uint32_t* ids, unsigned lanes, int x,
                                                                      int y, RGBA8* color) {
        return resolve_lanes<8>(records, ids, lanes, x, y, color);
    }
    [[GLIM_TARGET_AVX512, GLIM_FLATTEN]] static unsigned resolve_avx512(std::byte* records,
                                                                          const std::uint32_t* ids, unsigned lanes,
                                                                          int x, int y, RGBA8* color) {
        return resolve_lanes<16>(records, ids, lanes, x, y, color);
    }
};

/// A deferred shader as the rasterizers see a triangle that needed no
/// clipping: coverage and depth only, no varyings. Its record keeps the
/// triangle's vertices, and resolve computes the planes of the records
/// still visible (see DeferredVertices).
template <class Shader>
struct DeferredByVertices {
    static constexpr int varyings = 0;
    static constexpr bool deferred = true;
    using Record = typename Shader::Record;
    const Shader* shader;
    DeferredVertices vertices;

    void defer(const TriSetup<0>& t, Record& d) const { shader->defer(t.x0, t.y0, vertices, d); }
};

}  // namespace glim::render
