// Rasterization of small triangles (most of a tessellated surface), as
// llvmpipe does it: instead of walking edges row by row with divisions and
// data-dependent branches, evaluate the three edge functions over the
// bounding box, W pixels at a time (4 or 8), and let masks decide
// coverage, the depth test and the stores. Each lane computes exactly what
// raster_triangle computes for its pixel, so the image is the same.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "renderer/raster.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

template <int W>
inline simd::I<W> depth_passes_lanes(DepthFunc f, simd::F<W> z, simd::F<W> stored) {
    const simd::I<W> all = simd::splat<W>(0.0f) == 0.0f;
    switch (f) {
        case DepthFunc::never: return ~all;
        case DepthFunc::less: return z < stored;
        case DepthFunc::equal: return z == stored;
        case DepthFunc::lequal: return z <= stored;
        case DepthFunc::greater: return z > stored;
        case DepthFunc::notequal: return z != stored;
        case DepthFunc::gequal: return z >= stored;
        case DepthFunc::always: return all;
    }
    return ~all;
}

/// W consecutive 4-byte values (floats, ids, RGBA8) of a row at `p`; `fits` says all W lie in the
/// row, otherwise only lanes set in `mask` are read (the rest are 0) and
/// written, so nothing outside the framebuffer row is touched.
template <class V, class T>
inline V load_lanes(const T* p, bool fits, decltype(V{} == V{}) mask) {
    V v{};
    if (fits) {
        std::memcpy(&v, static_cast<const void*>(p), sizeof v);
    } else {
        for (int k = 0; k < static_cast<int>(sizeof(V) / 4); ++k)
            if (mask[k]) std::memcpy(reinterpret_cast<char*>(&v) + 4 * k, static_cast<const void*>(p + k), 4);
    }
    return v;
}
template <class V, class T>
inline void store_lanes(T* p, V v, bool fits, decltype(V{} == V{}) mask) {
    if (fits) {
        std::memcpy(static_cast<void*>(p), &v, sizeof v);
    } else {
        for (int k = 0; k < static_cast<int>(sizeof(V) / 4); ++k)
            if (mask[k]) std::memcpy(static_cast<void*>(p + k), reinterpret_cast<const char*>(&v) + 4 * k, 4);
    }
}

/// Rasterizes the rows of a small triangle (t.small) that `bands` owns.
/// Shader provides, besides what raster_triangle needs,
///   template <int W> simd::U<W> shade_lanes(const simd::F<W>* varyings) const;  // packed RGBA8
template <class Shader, bool DepthTest, int W>
void raster_small_triangle(const TriSetup<Shader::varyings>& t, const Shader& shader, const RasterTarget& target,
                           const BandSet& bands, RasterCounters& counters) {
    constexpr int N = Shader::varyings;
    using F = simd::F<W>;
    using I = simd::I<W>;
    using U = simd::U<W>;
    static_assert(sizeof(RGBA8) == 4 && std::endian::native == std::endian::little);  // packed as r | g << 8 | ...

    // E_k(i, j) = a_k i + b_k j + c_k >= 0 for every edge (see setup_triangle);
    // a missing edge is E = 0, which never excludes a pixel.
    std::int64_t a[3] = {0, 0, 0}, b[3] = {0, 0, 0}, c[3] = {0, 0, 0};
    for (int k = 0; k < t.edge_count; ++k) {
        const EdgeWalk& e = t.edges[k];
        a[k] = e.left ? e.d : -e.d;
        b[k] = e.b;
        c[k] = e.c;
    }
    const I lane = simd::lane_index<W>();
    I lane_step[3];
    for (int k = 0; k < 3; ++k) lane_step[k] = lane * static_cast<std::int32_t>(a[k]);
    const std::int32_t group_step[3] = {static_cast<std::int32_t>(a[0] * W), static_cast<std::int32_t>(a[1] * W),
                                        static_cast<std::int32_t>(a[2] * W)};

    const DepthFunc depth_func = target.depth_func;
    const bool depth_write = target.depth_write;
    const float z_dx = t.z.dx, x0 = t.x0;
    const float oow_dx = N > 0 ? t.oow.dx : 0.0f;
    float var_dx[N > 0 ? N : 1];
    for (int k = 0; k < N; ++k) var_dx[k] = t.var[k].dx;
    std::uint32_t deferred_index = no_deferred;
    std::uint64_t fragments = 0, shaded = 0;

    for (int row = bands.next_owned_row(t.row_begin); row < t.row_end; row = bands.next_owned_row(row)) {
        const int run_end = std::min(t.row_end, bands.run_end(row));
        for (; row < run_end; ++row) {
            // |E| < 2^28 over the box and the lanes beyond it (setup's bound).
            std::int32_t e_row[3];
            for (int k = 0; k < 3; ++k)
                e_row[k] = static_cast<std::int32_t>(a[k] * t.col_lo + b[k] * row + c[k]);

            const RowStart<N> rs = start_row(t, target, row);
            // The next row's buffers are a framebuffer row away (another
            // page): ask for them while this row is shaded.
            if (row + 1 < run_end) {
                __builtin_prefetch(rs.depth + target.width + t.col_lo, 1);
                __builtin_prefetch(rs.color + target.width + t.col_lo, 1);
            }

            for (int gx = t.col_lo; gx <= t.col_hi; gx += W) {
                const I x = lane + gx;
                const I e = (lane_step[0] + e_row[0]) | (lane_step[1] + e_row[1]) | (lane_step[2] + e_row[2]);
                for (int k = 0; k < 3; ++k) e_row[k] += group_step[k];
                I pass = (e >= 0) & (x <= t.col_hi);
                if (!simd::any<W>(pass)) continue;
                fragments += static_cast<std::uint64_t>(simd::count<W>(pass));
                const bool fits = gx + W <= target.width;
                const F xr = simd::to_float<W>(x) - x0;
                if constexpr (DepthTest) {
                    F z = rs.z + z_dx * xr;
                    z = simd::select<W>(z > 0.0f, simd::select<W>(z < 1.0f, z, simd::splat<W>(1.0f)),
                                        simd::splat<W>(0.0f));
                    const F stored = load_lanes<F>(rs.depth + gx, fits, pass);
                    pass &= depth_passes_lanes<W>(depth_func, z, stored);
                    if (!simd::any<W>(pass)) continue;
                    if (depth_write) store_lanes<F>(rs.depth + gx, simd::select<W>(pass, z, stored), fits, pass);
                }
                shaded += static_cast<std::uint64_t>(simd::count<W>(pass));
                if constexpr (Shader::deferred) {
                    if (deferred_index == no_deferred) {
                        deferred_index = push_deferred(*target.deferred, shader, t);
                    }
                    const U old = load_lanes<U>(rs.ids + gx, fits, pass);
                    store_lanes<U>(rs.ids + gx, simd::select<W>(pass, U{} + deferred_index, old), fits, pass);
                } else {
                    if (rs.ids) {
                        const U old = load_lanes<U>(rs.ids + gx, fits, pass);
                        store_lanes<U>(rs.ids + gx, simd::select<W>(pass, U{} + no_deferred, old), fits, pass);
                    }
                    U rgba;
                    if constexpr (N == 0) {
                        rgba = shader.template shade_lanes<W>(nullptr);
                    } else {
                        // Perspective-correct, as raster_triangle: var/w and 1/w
                        // linear in window space, then divided.
                        const F w = simd::reciprocal_or_zero<W>(rs.oow + oow_dx * xr);
                        F v[N];
                        for (int k = 0; k < N; ++k) v[k] = (rs.var[k] + var_dx[k] * xr) * w;
                        rgba = shader.template shade_lanes<W>(v);
                    }
                    const U old = load_lanes<U>(rs.color + gx, fits, pass);
                    store_lanes<U>(rs.color + gx, simd::select<W>(pass, rgba, old), fits, pass);
                }
            }
        }
    }
    counters.fragments += fragments;
    counters.shaded += shaded;
}

}  // namespace glim::render
