// Scanline rasterization (llvmpipe's "rast" role): walks the edges that setup
// computed, row by row, and shades each span. The shader is a template
// parameter: no virtual call per pixel.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>

#include "renderer/fragment_ops.hpp"
#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"
#include "renderer/deferred/records.hpp"
#include "renderer/setup.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

/// Rows are grouped in bands of 2^band_shift scanlines; band k belongs to
/// worker k % workers, which clears, draws and resolves it. The worker walks
/// the triangles of a band in order and touches only the band's rows, so
/// each pixel sees the same operations in the same order for any worker
/// count: the image is bit-identical.
/// 32-row bands: most small triangles fall in one band (set up once), a band
/// of a 1920-pixel row (colour, depth, deferred ids) stays in a core's L2
/// cache, and 1080 rows still give 34 bands to balance.
inline constexpr int band_shift = 5;

/// The rows [begin, end) one pass of a stage works on: a band, or every row.
struct RowBand {
    int begin = 0, end = 1 << 30;

    static RowBand of(int band) { return {band << band_shift, (band + 1) << band_shift}; }
    /// Whether rows [lo, hi] include one of the band's.
    bool touches(int lo, int hi) const { return lo <= hi && lo < end && hi >= begin; }
};

/// Depth state of a batch and the framebuffer planes.
struct RasterTarget {
    RGBA8* color = nullptr;
    float* depth = nullptr;
    std::uint8_t* stencil = nullptr;  // null: the surface has no stencil plane
    int width = 0;
    int pitch = 0;  // elements from one row to the next, in every plane (Framebuffer::pitch)
    FragmentOps ops;  // the batch's per-fragment operations
    // Per-pixel index into `deferred` (no_deferred when the colour buffer
    // holds the final colour); null when the frame draws no Phong batch.
    std::uint32_t* deferred_ids = nullptr;
    DeferredArena* deferred = nullptr;  // this worker's records
};

/// Per-worker counters, summed after the frame.
struct RasterCounters {
    std::uint64_t fragments = 0;  // covered pixels
    std::uint64_t shaded = 0;     // fragments that passed the depth test
    std::uint64_t deferred_shaded = 0;  // Phong lighting evaluations at resolve
};

/// A row of a set-up triangle as both rasterizers start it: the planes at
/// the row (z, oow, varyings; x still to add) and the row's buffers.
template <int N>
struct RowStart {
    float z, oow;
    float var[N > 0 ? N : 1];
    RGBA8* color;
    float* depth;
    std::uint32_t* ids;  // null without deferred shading
};
/// Without `varyings` (deferred shading interpolates at resolve), only z.
template <int N, bool varyings = true>
inline RowStart<N> start_row(const TriSetup<N>& t, const RasterTarget& target, int row) {
    RowStart<N> rs;
    const float yr = static_cast<float>(row) - t.y0;
    rs.z = t.z.base + t.z.dy * yr;
    rs.oow = 0.0f;
    if constexpr (varyings) {
        if constexpr (N > 0) rs.oow = t.oow.base + t.oow.dy * yr;
        for (int k = 0; k < N; ++k) rs.var[k] = t.var[k].base + t.var[k].dy * yr;
    }
    const std::size_t row_offset = static_cast<std::size_t>(row) * target.pitch;
    rs.color = target.color + row_offset;
    rs.depth = target.depth + row_offset;
    rs.ids = target.deferred_ids ? target.deferred_ids + row_offset : nullptr;
    return rs;
}

/// Calls span(row, x_lo, x_hi) for each row of `t` in `band` that has
/// pixels: the exact covered columns, from a DDA of the edges (no division
/// per row; the band's first row starts it from scratch, so a row's span
/// does not depend on where the walk began).
template <int N, class SpanFn>
inline void for_each_span(const TriSetup<N>& t, const RowBand& band, SpanFn&& span) {
    // Setup leaves the DDA steps of small triangles to this walk.
    std::int64_t step_q[3], step_r[3];
    for (int k = 0; k < t.edge_count; ++k) {
        const EdgeWalk& e = t.edges[k];
        step_q[k] = t.small ? floor_div(e.b, e.d) : e.step_q;
        step_r[k] = t.small ? e.b - step_q[k] * e.d : e.step_r;
    }
    int row = std::max(t.row_begin, band.begin);
    const int row_end = std::min(t.row_end, band.end);
    if (row >= row_end) return;
    // Start each edge's DDA exactly at this row.
    std::int64_t q[3], r[3];
    for (int k = 0; k < t.edge_count; ++k) {
        const EdgeWalk& e = t.edges[k];
        const std::int64_t n = e.b * row + e.c;
        q[k] = floor_div(n, e.d);
        r[k] = n - q[k] * e.d;
    }
    for (; row < row_end; ++row) {
        std::int64_t lo = t.x_min, hi = t.x_max;
        for (int k = 0; k < t.edge_count; ++k) {
            const EdgeWalk& e = t.edges[k];
            if (e.left) lo = std::max(lo, -q[k]);
            else hi = std::min(hi, q[k]);
            // Step to the next row: q += step_q, r += step_r, and carry
            // once if r reached d. The carry comes without a branch (the
            // pattern of an edge's carries is irregular): over is -1 when
            // r >= d (r < 2d, so d - 1 - r is negative), else 0.
            q[k] += step_q[k];
            r[k] += step_r[k];
            const std::int64_t over = (e.d - 1 - r[k]) >> 63;
            q[k] -= over;
            r[k] -= over & e.d;
        }
        if (lo <= hi) span(row, static_cast<int>(lo), static_cast<int>(hi));
    }
}

/// Rasterizes the rows of `t` in `band`, one pixel at a time: the
/// reference for the lane rasterizers (raster_lanes.hpp), and what
/// explanations probe. Shader provides
///   static constexpr int varyings;
///   static constexpr bool deferred;
///   RGBA8 shade(const float* varyings) const;   // perspective-corrected values
///   using Record; void defer(const TriSetup&, Record&) const;  // when deferred
/// DepthTest false means GL_DEPTH_TEST disabled: no test, no depth write.
template <class Shader, bool DepthTest>
void raster_triangle(const TriSetup<Shader::varyings>& t, const Shader& shader, const RasterTarget& target,
                     const RowBand& band, RasterCounters& counters) {
    constexpr int N = Shader::varyings;
    std::uint32_t deferred_index = no_deferred;
    for_each_span(t, band, [&](int row, int x_lo, int x_hi) {
        counters.fragments += static_cast<std::uint64_t>(x_hi - x_lo + 1);
        const RowStart<N> rs = start_row(t, target, row);
        // The span loop works on locals only: colour stores are byte
        // stores, which may alias anything, so every value read through
        // a reference would otherwise be reloaded per pixel.
        const DepthFunc depth_func = target.ops.depth_func;
        const bool depth_write = target.ops.depth_write;
        const float z_dx = t.z.dx, x0 = t.x0;
        const float oow_dx = N > 0 ? t.oow.dx : 0.0f;
        float var_dx[N > 0 ? N : 1];
        for (int k = 0; k < N; ++k) var_dx[k] = t.var[k].dx;
        std::uint64_t shaded = 0;
        for (int x = x_lo; x <= x_hi; ++x) {
            const float xr = static_cast<float>(x) - x0;
            if constexpr (DepthTest) {
                float z = rs.z + z_dx * xr;
                z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
                if (!depth_passes(depth_func, z, rs.depth[x])) continue;
                if (depth_write) rs.depth[x] = z;
            }
            ++shaded;
            if constexpr (Shader::deferred) {
                if (deferred_index == no_deferred) {
                    deferred_index = push_deferred(*target.deferred, shader, t);
                }
                rs.ids[x] = deferred_index;
                continue;
            } else {
                if (rs.ids) rs.ids[x] = no_deferred;
            }
            if constexpr (N == 0) {
                rs.color[x] = shader.shade(nullptr);
            } else {
                // Perspective-correct: interpolate var/w and 1/w linearly
                // in window space, then divide.
                const float oow = rs.oow + oow_dx * xr;
                const float w = oow > 0.0f ? 1.0f / oow : 0.0f;
                float v[N];
                for (int k = 0; k < N; ++k) v[k] = (rs.var[k] + var_dx[k] * xr) * w;
                rs.color[x] = shader.shade(v);
            }
        }
        counters.shaded += shaded;
    });
}

}  // namespace glim::render
