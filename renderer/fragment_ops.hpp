// The per-fragment operations of GL 1.x (section 4.1), applied in the
// specification's order to each fragment that rasterization produces:
//   1. pixel ownership   (always owned: glim draws off-screen)
//   2. scissor test      the plan's scissor rectangle, which set-up already
//                        turns into the rows and columns a triangle may touch
//   3. alpha test        alpha_passes
//   4. stencil test      stencil_passes, and stencil_update after the depth test
//   5. depth test        depth_passes / depth_passes_lanes below, and the
//                        depth write (glDepthMask)
//   6. blending          blend_rgba8, on 8-bit values as llvmpipe blends
//   7. dithering         none (GL allows none; llvmpipe does none on RGBA8)
//   8. logical operation logic_op_rgba8 (it replaces blending when enabled)
//   then the colour write under the colour mask.
// Fog (GL 1.x section 3.10) comes before them, on the fragment's colour.
// Every rasterizer (raster.hpp's spans, raster_lanes.hpp's lanes, the
// deferred walk in deferred/small_walk.cpp) reads a batch's FragmentOps; a
// batch that needs more than the depth test (FragmentOps::general) is drawn
// fragment by fragment through process_fragment, as points and lines always
// are, so each operation exists once, here.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

/// The operations after rasterization that the depth-only fast paths cannot
/// do, with their constants prepared once per batch.
struct FragmentProgram {
    bool fog = false;
    FogMode fog_mode = FogMode::exp;
    float fog_scale = 0, fog_bias = 0;  // linear: f = c scale + bias; exp, exp2: the exponent's factor
    glm::vec4 fog_color{0};
    bool alpha_test = false;
    DepthFunc alpha_func = DepthFunc::always;
    std::uint8_t alpha_ref = 0;  // compared as 8-bit values, as llvmpipe does on RGBA8
    bool stencil_test = false;   // and a stencil buffer exists
    DepthFunc stencil_func = DepthFunc::always;
    std::uint8_t stencil_ref = 0, stencil_value_mask = 0xFF, stencil_write_mask = 0xFF;
    StencilOp stencil_fail = StencilOp::keep, stencil_depth_fail = StencilOp::keep,
              stencil_depth_pass = StencilOp::keep;
    bool blend = false;
    BlendFactor src_rgb = BlendFactor::one, dst_rgb = BlendFactor::zero;
    BlendFactor src_alpha = BlendFactor::one, dst_alpha = BlendFactor::zero;
    BlendEquation equation_rgb = BlendEquation::add, equation_alpha = BlendEquation::add;
    RGBA8 blend_color;
    bool dst_has_alpha = true;  // without an alpha buffer, destination alpha reads as 1
    bool logic_op = false;
    LogicOp logic_op_mode = LogicOp::copy;
    std::uint8_t color_mask = 0xF;

    bool reads_color() const { return blend || logic_op || color_mask != 0xF; }
};

/// A batch's per-fragment state, from its RenderState.
struct FragmentOps {
    DepthFunc depth_func = DepthFunc::less;
    bool depth_write = true;  // glDepthMask
    /// Some operation beyond the depth test is on, or polygon offset: the
    /// batch is drawn by the fragment path (fragment_raster.hpp) with `program`.
    bool general = false;
    FragmentProgram program;
};

/// GL's fog factor constants (GL 1.x section 3.10) in the form Mesa's
/// fixed-function shader evaluates them per fragment.
FragmentProgram fragment_program_of(const FragmentState& f, const SurfaceBuffers& buffers);

inline FragmentOps fragment_ops_of(const RenderState& state, const SurfaceBuffers& buffers) {
    FragmentOps ops;
    ops.depth_func = state.depth_func;
    ops.depth_write = state.depth_write;
    ops.general = state.fragment.any_per_fragment() || state.fragment.offset_fill;
    if (ops.general) ops.program = fragment_program_of(state.fragment, buffers);
    return ops;
}

/// f(std::integral_constant<DepthFunc, func>{}): a loop that takes the depth
/// function as a template parameter, chosen once per triangle or span.
template <class F>
inline decltype(auto) with_depth_func(DepthFunc func, F&& f) {
    using D = DepthFunc;
    switch (func) {
        case D::never: return f(std::integral_constant<D, D::never>{});
        case D::less: return f(std::integral_constant<D, D::less>{});
        case D::equal: return f(std::integral_constant<D, D::equal>{});
        case D::lequal: return f(std::integral_constant<D, D::lequal>{});
        case D::greater: return f(std::integral_constant<D, D::greater>{});
        case D::notequal: return f(std::integral_constant<D, D::notequal>{});
        case D::gequal: return f(std::integral_constant<D, D::gequal>{});
        case D::always: break;
    }
    return f(std::integral_constant<D, D::always>{});
}

/// The depth test (GL 1.x section 4.1.6) of one fragment (Z = float) or of W
/// lanes (Z = simd::F<W>); `pass` and `fail` are what always and never give.
template <class Z, class Result>
inline Result depth_compare(DepthFunc f, Z z, Z stored, Result pass, Result fail) {
    switch (f) {
        case DepthFunc::never: return fail;
        case DepthFunc::less: return z < stored;
        case DepthFunc::equal: return z == stored;
        case DepthFunc::lequal: return z <= stored;
        case DepthFunc::greater: return z > stored;
        case DepthFunc::notequal: return z != stored;
        case DepthFunc::gequal: return z >= stored;
        case DepthFunc::always: return pass;
    }
    return fail;
}

inline bool depth_passes(DepthFunc f, float z, float stored) { return depth_compare(f, z, stored, true, false); }

template <int W>
inline simd::I<W> depth_passes_lanes(DepthFunc f, simd::F<W> z, simd::F<W> stored) {
    const simd::I<W> all = simd::splat<W>(0.0f) == 0.0f;
    return depth_compare<simd::F<W>, simd::I<W>>(f, z, stored, all, ~all);
}

/// depth_passes_lanes for a depth function known at compile time.
template <DepthFunc Func, int W>
inline simd::I<W> depth_passes_lanes(simd::F<W> z, simd::F<W> stored) {
    if constexpr (Func == DepthFunc::never || Func == DepthFunc::always) {
        const simd::I<W> all = simd::splat<W>(0.0f) == 0.0f;
        return Func == DepthFunc::always ? all : ~all;
    } else {
        return depth_passes_lanes<W>(Func, z, stored);
    }
}

/// glPolygonOffset's depth offset of a polygon with window-depth slopes
/// dz/dx, dz/dy: factor max(|dz/dx|, |dz/dy|) + units 2 / (2^bits - 1), as
/// llvmpipe computes it (the larger slope, not the gradient's length).
inline float polygon_offset(float factor, float units, float dzdx, float dzdy, int depth_bits) {
    const float slope = std::max(std::fabs(dzdx), std::fabs(dzdy));
    const double mrd = 1.0 / (std::ldexp(1.0, std::clamp(depth_bits, 1, 32)) - 1.0);
    const float offset = factor * slope + units * static_cast<float>(2.0 * mrd);
    return std::isfinite(offset) ? offset : 0.0f;
}

// ---- The fragment path: one fragment at a time, every operation in order.

/// The fog coordinate of a vertex: the eye-space distance along z, as Mesa's
/// fixed-function vertex program computes it (no divide by w).
inline float fog_coordinate(const glm::vec4& position_eye) { return std::fabs(position_eye.z); }

/// 2^x for x <= 0 on W lanes (x below -126 gives 0): 2^x = 2^n 2^f with n the
/// integer part and f in (-1, 0], 2^f by its Taylor series to degree 8
/// (relative error below 2e-8), the same operations at every lane width.
template <int W>
inline simd::F<W> exp2_nonpositive(simd::F<W> x) {
    using F = simd::F<W>;
    const simd::I<W> zero = (x < -126.0f) | ~(x == x);  // below the range, or NaN
    x = simd::select<W>((x > 0.0f) | zero, simd::splat<W>(0.0f), x);
    const simd::I<W> n = simd::to_int<W>(x);  // toward zero: n >= x
    const F t = (x - simd::to_float<W>(n)) * 0.693147180559945309f;
    F p = simd::splat<W>(1.0f / 40320.0f);
    constexpr float inverse_factorials[] = {1.0f / 5040.0f, 1.0f / 720.0f, 1.0f / 120.0f, 1.0f / 24.0f,
                                            1.0f / 6.0f,    0.5f,           1.0f,          1.0f};
    for (float c : inverse_factorials) p = p * t + c;
    const F scale = reinterpret_cast<F>((n + 127) << 23);
    return simd::select<W>(zero, simd::splat<W>(0.0f), p * scale);
}

/// The fog factor f (GL 1.x section 3.10) at fog coordinates c, clamped to [0, 1].
template <int W>
inline simd::F<W> fog_factor_lanes(const FragmentProgram& p, simd::F<W> c) {
    simd::F<W> f;
    switch (p.fog_mode) {
        case FogMode::linear: f = c * p.fog_scale + p.fog_bias; break;
        case FogMode::exp: f = exp2_nonpositive<W>(-(c * p.fog_scale)); break;
        default: {
            const simd::F<W> t = c * p.fog_scale;
            f = exp2_nonpositive<W>(-(t * t));
        }
    }
    return simd::select<W>(f > 0.0f, simd::select<W>(f < 1.0f, f, simd::splat<W>(1.0f)), simd::splat<W>(0.0f));
}

inline float fog_factor(const FragmentProgram& p, float coord) { return fog_factor_lanes<1>(p, simd::splat<1>(coord))[0]; }

/// Fog's blend of a fragment colour (alpha kept), with the factor computed
/// per fragment from the interpolated coordinate.
inline glm::vec4 apply_fog(const FragmentProgram& p, glm::vec4 c, float coord) {
    const float f = fog_factor(p, coord);
    for (int k = 0; k < 3; ++k) c[k] = p.fog_color[k] + f * (c[k] - p.fog_color[k]);
    return c;
}

/// Fog on W lanes of rgb (the same operations as apply_fog).
template <int W>
inline void apply_fog_lanes(const FragmentProgram& p, simd::F<W>* rgb, simd::F<W> coord) {
    const simd::F<W> f = fog_factor_lanes<W>(p, coord);
    for (int k = 0; k < 3; ++k) rgb[k] = p.fog_color[k] + f * (rgb[k] - p.fog_color[k]);
}

/// a b / 255 on 8-bit values, rounded as llvmpipe's lp_build_mul_norm.
inline std::uint32_t mul_norm8(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ab = a * b;
    return (ab + (ab >> 8) + 128) >> 8;
}

/// The 8-bit blend factor for channel k (3: alpha) of source s and destination d.
std::uint32_t blend_factor8(BlendFactor f, RGBA8 s, RGBA8 d, RGBA8 constant, int k);

/// GL 1.x section 4.1.7 on 8-bit values (the sum saturates).
RGBA8 blend_rgba8(const FragmentProgram& p, RGBA8 s, RGBA8 d);
/// GL 1.x section 4.1.10, on each channel's bits.
RGBA8 logic_op_rgba8(LogicOp op, RGBA8 s, RGBA8 d);
/// The stencil value after `op` (GL 1.x section 4.1.5), before the write mask.
std::uint8_t stencil_after(StencilOp op, std::uint8_t s, std::uint8_t ref);

inline bool stencil_passes(const FragmentProgram& p, std::uint8_t stored) {
    const std::uint32_t m = p.stencil_value_mask;
    return depth_compare(p.stencil_func, p.stencil_ref & m, stored & m, true, false);
}
inline void stencil_update(const FragmentProgram& p, StencilOp op, std::uint8_t& stored) {
    if (op == StencilOp::keep) return;
    const std::uint8_t v = stencil_after(op, stored, p.stencil_ref);
    stored = static_cast<std::uint8_t>((stored & ~p.stencil_write_mask) | (v & p.stencil_write_mask));
}

/// blend_factor8 on W lanes of unpacked channels s[k], d[k], constant[k].
template <int W>
inline simd::U<W> blend_factor_lanes(BlendFactor f, const simd::U<W>* s, const simd::U<W>* d, const simd::U<W>* c,
                                     int k) {
    using U = simd::U<W>;
    const U one = U{} + 255u;
    using B = BlendFactor;
    switch (f) {
        case B::zero: return U{};
        case B::one: return one;
        case B::src_color: return s[k];
        case B::one_minus_src_color: return one - s[k];
        case B::dst_color: return d[k];
        case B::one_minus_dst_color: return one - d[k];
        case B::src_alpha: return s[3];
        case B::one_minus_src_alpha: return one - s[3];
        case B::dst_alpha: return d[3];
        case B::one_minus_dst_alpha: return one - d[3];
        case B::constant_color: return c[k];
        case B::one_minus_constant_color: return one - c[k];
        case B::constant_alpha: return c[3];
        case B::one_minus_constant_alpha: return one - c[3];
        case B::src_alpha_saturate: {
            if (k == 3) return one;
            const U m = one - d[3];
            return simd::select<W>(s[3] < m, s[3], m);
        }
    }
    return one;
}

/// blend_rgba8 on W lanes of packed RGBA8 (the same integer operations).
template <int W>
inline simd::U<W> blend_lanes(const FragmentProgram& p, simd::U<W> src, simd::U<W> dst) {
    using U = simd::U<W>;
    if (!p.dst_has_alpha) dst |= 0xFF000000u;
    U s[4], d[4], c[4];
    const std::uint8_t constant[4] = {p.blend_color.r, p.blend_color.g, p.blend_color.b, p.blend_color.a};
    for (int k = 0; k < 4; ++k) {
        s[k] = (src >> (8 * k)) & 0xFFu;
        d[k] = (dst >> (8 * k)) & 0xFFu;
        c[k] = U{} + constant[k];
    }
    const auto mul = [](U a, U b) {
        const U ab = a * b;
        return (ab + (ab >> 8) + 128u) >> 8;
    };
    U out{};
    for (int k = 0; k < 4; ++k) {
        const bool alpha = k == 3;
        const BlendEquation eq = alpha ? p.equation_alpha : p.equation_rgb;
        U r;
        if (eq == BlendEquation::min) {
            r = simd::select<W>(s[k] < d[k], s[k], d[k]);
        } else if (eq == BlendEquation::max) {
            r = simd::select<W>(s[k] > d[k], s[k], d[k]);
        } else {
            const U a = mul(s[k], blend_factor_lanes<W>(alpha ? p.src_alpha : p.src_rgb, s, d, c, k));
            const U b = mul(d[k], blend_factor_lanes<W>(alpha ? p.dst_alpha : p.dst_rgb, s, d, c, k));
            if (eq == BlendEquation::add) r = simd::select<W>(a + b > 255u, U{} + 255u, a + b);
            else if (eq == BlendEquation::subtract) r = simd::select<W>(a > b, a - b, U{});
            else r = simd::select<W>(b > a, b - a, U{});
        }
        out |= r << (8 * k);
    }
    return out;
}

/// The bytes glColorMask lets through, as a packed RGBA8 mask.
inline std::uint32_t color_mask_bits(std::uint8_t mask) {
    return (mask & 1 ? 0xFFu : 0u) | (mask & 2 ? 0xFF00u : 0u) | (mask & 4 ? 0xFF0000u : 0u) | (mask & 8 ? 0xFF000000u : 0u);
}

/// `s` written under glColorMask's `mask` over `d`.
inline RGBA8 masked_color(RGBA8 s, RGBA8 d, std::uint8_t mask) {
    return RGBA8{(mask & 1) ? s.r : d.r, (mask & 2) ? s.g : d.g, (mask & 4) ? s.b : d.b, (mask & 8) ? s.a : d.a};
}

/// Whether a clear overwrites every colour of the window.
inline bool clears_every_color(const ClearOp& op, const Framebuffer& fb) {
    if (!op.color || op.color_mask != 0xF) return false;
    if (!op.scissor_test) return true;
    const Viewport& b = op.scissor_box;
    return b.x <= 0 && b.y <= 0 && static_cast<long long>(b.x) + b.width >= fb.width &&
           static_cast<long long>(b.y) + b.height >= fb.height;
}

/// The planes of one pixel a fragment may touch (stencil null: no stencil buffer).
struct PixelRef {
    RGBA8* color;
    float* depth;
    std::uint8_t* stencil;
};

/// Fog, alpha test, stencil test, depth test, blending or logic op and the
/// masked colour write of one fragment of window depth z (clamped) and
/// colour c; true when it reached the colour write.
inline bool process_fragment(const FragmentOps& ops, bool depth_test, const PixelRef& px, float z, glm::vec4 c,
                             float fog_coord) {
    const FragmentProgram& p = ops.program;
    if (p.fog) c = apply_fog(p, c, fog_coord);
    RGBA8 s{unorm8_from_float(c.r), unorm8_from_float(c.g), unorm8_from_float(c.b), unorm8_from_float(c.a)};
    if (p.alpha_test && !depth_compare(p.alpha_func, s.a, p.alpha_ref, true, false)) return false;
    const bool stencil = p.stencil_test && px.stencil;
    if (stencil && !stencil_passes(p, *px.stencil)) {
        stencil_update(p, p.stencil_fail, *px.stencil);
        return false;
    }
    if (depth_test) {
        if (!depth_passes(ops.depth_func, z, *px.depth)) {
            if (stencil) stencil_update(p, p.stencil_depth_fail, *px.stencil);
            return false;
        }
        if (ops.depth_write) *px.depth = z;
    }
    if (stencil) stencil_update(p, p.stencil_depth_pass, *px.stencil);
    const RGBA8 d = *px.color;
    if (p.logic_op) s = logic_op_rgba8(p.logic_op_mode, s, d);
    else if (p.blend) s = blend_rgba8(p, s, d);
    *px.color = p.color_mask == 0xF ? s : masked_color(s, d, p.color_mask);
    return true;
}

}  // namespace glim::render
