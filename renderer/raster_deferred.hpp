// Rasterization of small triangles under deferred (Phong) shading: only the
// depth test and the triangle's id per pixel, since lighting waits for the
// resolve. This is what a layer of overdraw costs, so it is walked leaner
// than the general lane rasterizers: the edges' DDA runs for all edges at
// once in 32-bit lanes, the depth function is a template parameter, and the
// spans need no per-pixel coverage test. The pixels, depths, ids and counts
// are exactly raster_triangle's.
#pragma once

#include <cstdint>

#include "renderer/raster.hpp"

namespace glim::render {

/// Depth-tests the pixels of the small triangle `t` (t.small) in `band` (with
/// `depth_test` false: no test, no depth write) and stores `id` as the
/// deferred id of those that pass; adds to `counters` and returns how many
/// passed. The caller pushed the record `id` names.
using DeferredSmallFn = std::uint64_t (*)(const TriCoverage& t, const RasterTarget& target, const RowBand& band,
                                          std::uint32_t id, bool depth_test, RasterCounters& counters);

/// 4 lanes of baseline x86-64 (or plain C++ elsewhere).
std::uint64_t raster_deferred_small_baseline(const TriCoverage& t, const RasterTarget& target, const RowBand& band,
                                             std::uint32_t id, bool depth_test, RasterCounters& counters);
/// 8 lanes; only where cpu_has_avx2().
std::uint64_t raster_deferred_small_avx2(const TriCoverage& t, const RasterTarget& target, const RowBand& band,
                                         std::uint32_t id, bool depth_test, RasterCounters& counters);
/// 16 lanes; only where cpu_has_avx512().
std::uint64_t raster_deferred_small_avx512(const TriCoverage& t, const RasterTarget& target, const RowBand& band,
                                           std::uint32_t id, bool depth_test, RasterCounters& counters);

/// A small triangle of a deferred shader through `rows`, one of the above:
/// its record first, dropped again if no fragment passed.
template <class Shader>
void raster_deferred_small_triangle(DeferredSmallFn rows, const TriSetup<Shader::varyings>& t, const Shader& shader,
                                    const RasterTarget& target, const RowBand& band, bool depth_test,
                                    RasterCounters& counters) {
    static_assert(Shader::deferred);
    const std::uint32_t id = push_deferred(*target.deferred, shader, t);
    if (rows(t, target, band, id, depth_test, counters) == 0) target.deferred->truncate(id);
}

}  // namespace glim::render
