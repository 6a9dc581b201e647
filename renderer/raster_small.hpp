// Rasterization of small triangles (most of a tessellated surface), as
// llvmpipe does it: instead of walking edges row by row with divisions and
// data-dependent branches, evaluate the three edge functions over the
// bounding box, W pixels at a time (4 or 8), and let masks decide
// coverage; LaneShading does the depth test and the stores.
#pragma once

#include <cstdint>

#include "renderer/raster_lanes.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

/// Rasterizes the rows of a small triangle (t.small) in `band`.
template <class Shader, bool DepthTest, int W>
void raster_small_triangle(const TriSetup<Shader::varyings>& t, const Shader& shader, const RasterTarget& target,
                           const RowBand& band, RasterCounters& counters) {
    constexpr int N = Shader::varyings;
    using I = simd::I<W>;

    const EdgeFunctions edge = edge_functions(t);
    const std::int64_t* a = edge.a;
    const std::int64_t* b = edge.b;
    const std::int64_t* c = edge.c;
    const I lane = simd::lane_index<W>();
    I lane_step[3];
    for (int k = 0; k < 3; ++k) lane_step[k] = lane * static_cast<std::int32_t>(a[k]);
    const std::int32_t group_step[3] = {static_cast<std::int32_t>(a[0] * W), static_cast<std::int32_t>(a[1] * W),
                                        static_cast<std::int32_t>(a[2] * W)};

    LaneShading<Shader, DepthTest, W> lanes(t, shader, target);
    const int row_end = std::min(t.row_end, band.end);
    for (int row = std::max(t.row_begin, band.begin); row < row_end; ++row) {
        // |E| < 2^28 over the box and the lanes beyond it (setup's bound).
        std::int32_t e_row[3];
        for (int k = 0; k < 3; ++k)
            e_row[k] = static_cast<std::int32_t>(a[k] * t.col_lo + b[k] * row + c[k]);

        const RowStart<N> rs = start_row<N, !Shader::deferred>(t, target, row);
        // The next row's buffers are a framebuffer row away (another
        // page): ask for them while this row is shaded.
        if (row + 1 < row_end) {
            __builtin_prefetch(rs.depth + target.pitch + t.col_lo, 1);
            __builtin_prefetch(rs.color + target.pitch + t.col_lo, 1);
        }

        for (int gx = t.col_lo; gx <= t.col_hi; gx += W) {
            const I x = lane + gx;
            const I e = (lane_step[0] + e_row[0]) | (lane_step[1] + e_row[1]) | (lane_step[2] + e_row[2]);
            for (int k = 0; k < 3; ++k) e_row[k] += group_step[k];
            const I pass = (e >= 0) & (x <= t.col_hi);
            if (simd::any<W>(pass)) lanes.group(rs, gx, pass);
        }
    }
    lanes.finish(counters);
}

}  // namespace glim::render
