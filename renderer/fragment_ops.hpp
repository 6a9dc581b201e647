// The per-fragment operations of GL 1.x (section 4.1), applied in the
// specification's order to each fragment that rasterization produces:
//   1. pixel ownership   (always owned: glim draws off-screen)
//   2. scissor test      the plan's scissor rectangle, which set-up already
//                        turns into the rows and columns a triangle may touch
//   3. alpha test        not yet
//   4. stencil test      not yet
//   5. depth test        depth_passes / depth_passes_lanes below, and the
//                        depth write (glDepthMask)
//   6. blending          not yet
//   7. dithering         not yet (GL allows none; llvmpipe does none on RGBA8)
//   8. logical operation not yet
//   then the colour write.
// Every rasterizer (raster.hpp's spans, raster_lanes.hpp's lanes, the
// deferred walk in deferred/small_walk.cpp) reads a batch's FragmentOps and
// applies them through the functions here, so an operation added here is
// added to all of them.
#pragma once

#include <type_traits>

#include "renderer/scene.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

/// A batch's per-fragment state, from its RenderState.
struct FragmentOps {
    DepthFunc depth_func = DepthFunc::less;
    bool depth_write = true;  // glDepthMask
};

inline FragmentOps fragment_ops_of(const RenderState& state) { return {state.depth_func, state.depth_write}; }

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

}  // namespace glim::render
