// Per-batch data shared by the vertex stage, the shaders and the triangle
// loop: what plan_batch prepares once per batch (scissor, clip planes,
// viewport transform, culling, lighting context) and the stage instances it
// selects for the batch's shading and the CPU's kernels.
#pragma once

#include <algorithm>
#include <cstdint>

#include "renderer/clip.hpp"
#include "renderer/fragment_ops.hpp"
#include "renderer/deferred/small_walk.hpp"
#include "renderer/frame_arrays.hpp"
#include "renderer/lighting.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"
#include "renderer/setup.hpp"

namespace glim::render {

/// Stage over a range of vertices (vertex, lighting).
using VertexStageFn = void (*)(const BatchPlan&, const Scene&, FrameArrays&, std::uint32_t begin, std::uint32_t end);
/// Sets up and rasterizes binned triangles of the plan's batch, in order.
using DrawFn = void (*)(const BatchPlan&, DrawContext&, const BinnedTriangle* triangles, std::size_t count);

/// Classifies triangles [begin, end) of the plan's batch once (rejected,
/// direct or clipped; facing; culling) and appends those that can draw, as
/// the run's batch `run_index`, to the bins of slice `source` for
/// every band of rows they touch (of `band_count`); with `mark`, flags their
/// vertices as needed for lighting.
void bin_stage(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, int source, int band_count,
               std::uint32_t run_index, std::uint32_t begin, std::uint32_t end, bool mark, std::uint64_t& clipped);

struct BatchPlan {
    const DrawBatch* batch = nullptr;
    const RenderState* state = nullptr;
    const VertexArrays* vertices = nullptr;  // the scene's (deferred records read them at resolve)
    ShadeModel shading = ShadeModel::smooth;
    bool lighting = false;
    LightingContext lighting_context;
    ClipPlanes planes;
    Scissor scissor;
    ViewportTransform viewport;
    bool depth_test = false;  // enabled, and the surface has a depth buffer
    FragmentOps ops;           // the per-fragment operations (fragment_ops.hpp)
    float depth_offset = 0;    // glPolygonOffset for filled triangles: the factor is per triangle
    bool cull_front = false, cull_back = false;
    bool front_is_ccw = true;
    bool needs_back_colors = false;
    SimdKernels kernels = SimdKernels::sse2;  // usable_kernels(): the instances of the stages to run
    std::uint32_t vertex_begin = 0, vertex_end = 0;  // vertices the batch uses
    VertexStageFn vertex_stage = nullptr;    // positions (and unlit colours)
    VertexStageFn lighting_stage = nullptr;  // lit Gouraud/flat: colours of the vertices bin_stage marked
    DrawFn draw = nullptr;
    bool deferred = false;  // Phong: draw writes deferred ids, resolve lights them
    DeferredSmallFn deferred_small = nullptr;  // Phong: small triangles' depth test and ids, if the kernels have it
    SmallSetupFn small_setup = nullptr;        // with deferred_run: the set-up of 16 small triangles at once
    DeferredRunFn deferred_run = nullptr;      // and their walk, a run of them at a time
};

/// The provoking vertex array of a batch, or null (then the third vertex provokes).
inline const std::uint32_t* batch_provoking(const Scene& scene, const DrawBatch& batch) {
    if (scene.provoking.empty() || scene.provoking.size() * 3 < scene.indices.size() || batch.first_index % 3 != 0)
        return nullptr;
    return scene.provoking.data() + batch.first_index / 3;
}

/// Widens [lo, hi] to the values below `limit` among v[0..n); the AVX2
/// version only where the CPU has AVX2.
void index_range_baseline(const std::uint32_t* v, std::size_t n, std::uint32_t limit, std::uint32_t& lo,
                          std::uint32_t& hi);
void index_range_avx2(const std::uint32_t* v, std::size_t n, std::uint32_t limit, std::uint32_t& lo,
                      std::uint32_t& hi);

/// The vertices [lo, hi] that a batch's triangles reference (lo > hi: none).
struct VertexRange {
    std::uint32_t lo = UINT32_MAX, hi = 0;
    void widen(const VertexRange& o) {
        lo = std::min(lo, o.lo);
        hi = std::max(hi, o.hi);
    }
};

/// Whether the batch's indices lie within the scene's index array.
inline bool batch_indices_valid(const Scene& scene, const DrawBatch& batch) {
    return batch.first_index <= scene.indices.size() && batch.index_count <= scene.indices.size() - batch.first_index;
}

/// Widens `range` to the values below vcount among idx[0..n), with the kernels' index_range.
void widen_index_range(const std::uint32_t* idx, std::size_t n, std::uint32_t vcount, SimdKernels kernels,
                       VertexRange& range);
/// Widens `range` to the vertices below the vertex count that triangles
/// [first, last) of `batch` (batch_indices_valid) reference, their
/// provoking vertices included: those need vertex-stage colours too.
void widen_vertex_range(const Scene& scene, const DrawBatch& batch, std::uint32_t first, std::uint32_t last,
                        SimdKernels kernels, VertexRange& range);

/// Chooses the vertex stage and draw function instantiations for a plan.
void select_stages(BatchPlan& plan);

/// Prepares the plan of one batch exactly as render() does (scissor, clip
/// planes, viewport transform, culling, lighting context, stages); false when
/// the batch draws nothing. Public so that teaching tools (renderer/explain,
/// renderer/wireframe) rebuild the very plan that drew a pixel.
struct RenderOptions;
/// The pixels a state may draw (its viewport within the window) and its
/// window transform; false when no pixel is left.
bool plan_window(const Scene& scene, const RenderState& state, Scissor& scissor, ViewportTransform& xf);

/// `range`, where given, is the batch's whole widen_vertex_range (render()
/// computes every batch's at once, in parallel).
bool plan_batch(const Scene& scene, const DrawBatch& batch, const RenderOptions& options, BatchPlan& plan,
                const VertexRange* range = nullptr);

}  // namespace glim::render
