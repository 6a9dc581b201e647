// Rasterization of small triangles under deferred (Phong) shading: only the
// depth test and the triangle's id per pixel, since lighting waits for the
// resolve. This is what a layer of overdraw costs, so where the CPU has
// AVX-512 it is walked leaner than the general lane rasterizers can: the
// depth function is a template parameter and every load and store is
// masked to the covered lanes. The pixels, depths, ids and counts are
// exactly raster_triangle's.
#pragma once

#include <cstddef>
#include <cstdint>

#include "renderer/raster.hpp"
#include "renderer/render.hpp"
#include "renderer/setup.hpp"
#include "renderer/deferred/small_setup.hpp"

namespace glim::render {

/// Depth-tests the pixels of the small triangle `t` in `band` (with
/// `depth_test` false: no test, no depth write) and stores `id` as the
/// deferred id of those that pass; adds to `counters` and returns how many
/// passed. The caller pushed the record `id` names.
using DeferredSmallFn = std::uint64_t (*)(const SmallTriangle& t, const RasterTarget& target, const RowBand& band,
                                          std::uint32_t id, bool depth_test, RasterCounters& counters);

/// How many pixels a group of the walk covers: 8 (ymm registers) or 16
/// (zmm), or what this CPU runs faster (cpu_prefers_512bit_vectors()).
/// Both give the same pixels; tests compare them.
enum class DeferredWalkLanes { cpu_preference, eight, sixteen };

/// The walk for a render's kernels (usable_kernels()), or null where they
/// have none: then small triangles take the general lane rasterizers.
DeferredSmallFn deferred_small_walk(SimdKernels kernels,
                                    DeferredWalkLanes lanes = DeferredWalkLanes::cpu_preference);

/// Walks lanes [first, last) of `lanes`, all small, in order, as
/// raster_deferred_small_triangle walks each one's SmallTriangle: first
/// appends its record (`record_size` bytes: faces[0] or, for a
/// back-facing lane, faces[1] with the lane's plane reference, see
/// write_vertices_header, then its vertices), then walks it, then drops the
/// record again if no fragment passed. One call per run of small
/// triangles: the depth function is chosen and the counts are summed
/// across lanes once per run, not once per triangle.
using DeferredRunFn = void (*)(const SmallLanes& lanes, int first, int last, const DeferredHeader* faces,
                               std::size_t record_size, const RasterTarget& target, const RowBand& band,
                               bool depth_test, RasterCounters& counters);

/// The run walker for a render's kernels, or null where they have none.
DeferredRunFn deferred_run_walk(SimdKernels kernels, DeferredWalkLanes lanes = DeferredWalkLanes::cpu_preference);

/// A small triangle of a deferred shader through `walk`, for the record
/// `id` the caller pushed last: dropped again if no fragment passed.
inline void raster_deferred_small_triangle(DeferredSmallFn walk, const SmallTriangle& t, std::uint32_t id,
                                           const RasterTarget& target, const RowBand& band, bool depth_test,
                                           RasterCounters& counters) {
    if (walk(t, target, band, id, depth_test, counters) == 0) target.deferred->truncate(id);
}

}  // namespace glim::render
