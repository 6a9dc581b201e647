// Per-batch data shared by the vertex stage, the shaders and the triangle
// loop: what render.cpp prepares once per batch.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/clip.hpp"
#include "renderer/lighting.hpp"
#include "renderer/raster.hpp"
#include "renderer/raster_deferred.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"
#include "renderer/setup.hpp"

namespace glim::render {

/// A vertex after the vertex stage. When outcode == 0 the window position is
/// valid (x, y shifted by -0.5, see SetupVertex).
struct PostVertex {
    glm::vec4 clip;
    float x = 0, y = 0, z = 0, oow = 0;
    std::int32_t X = 0, Y = 0;
    std::uint32_t outcode = 0;
};

/// Window transform: glViewport and glDepthRange.
struct ViewportTransform {
    float sx = 0, tx = 0, sy = 0, ty = 0, sz = 0.5f, tz = 0.5f;
};

/// Clip space to window space as Mesa's draw module does it: divide, then
/// scale and translate. Returns false for w <= 0 (never drawn).
inline bool to_window(const glm::vec4& clip, const ViewportTransform& xf, float& x, float& y, float& z, float& oow) {
    if (!(clip.w > 0.0f)) return false;
    oow = 1.0f / clip.w;
    const float xw = clip.x * oow * xf.sx + xf.tx;
    const float yw = clip.y * oow * xf.sy + xf.ty;
    x = xw - 0.5f;
    y = yw - 0.5f;
    z = clip.z * oow * xf.sz + xf.tz;
    return true;
}

struct BatchPlan;

/// A triangle of a batch that can draw, as the bin stage classified it: the
/// raster stage walks only the triangles binned to the band it draws.
struct BinnedTriangle {
    enum Flags : std::uint32_t { back = 1, clipped = 2, ccw = 4 };
    static constexpr std::uint32_t max_plans = 1u << 24;  // per run
    std::uint32_t triangle;  // within the batch
    std::uint32_t flags : 8;
    std::uint32_t plan : 24;  // the batch's position in its run
    std::int64_t area;        // fixed_area, for direct (unclipped) triangles
};

/// The triangles one slice of a run (render.cpp's RunSlices) classified for
/// one band of rows, for every batch of the run in order (ascending `plan`).
struct alignas(cache_line) Bin {
    std::vector<BinnedTriangle> triangles;
};

/// Scratch buffers of the frame, indexed by scene vertex index.
struct FrameArrays {
    HugeVector<PostVertex> post;
    // Per vertex: 1 when a triangle that can draw uses it (set concurrently,
    // hence atomic; relaxed stores are plain byte stores).
    std::unique_ptr<std::atomic<std::uint8_t>[]> needed;
    std::size_t needed_size = 0;
    HugeVector<glm::vec4> lit[2];  // Gouraud/flat colours of the front and back face
    HugeVector<std::uint32_t> deferred_ids;                // per pixel, for deferred Phong
    bool deferred_ids_clean = false;  // every entry is no_deferred (true after a complete frame)
    std::vector<DeferredArena> deferred;    // per worker
    std::vector<Bin> bins;  // [slice * band count + band]
};

/// What one worker needs to draw a batch (and its counters).
struct alignas(cache_line) DrawContext {
    const Scene* scene = nullptr;
    FrameArrays* arrays = nullptr;
    RasterTarget target;
    RowBand band;  // the rows being drawn: one band at a time
    RasterCounters counters;
    std::uint64_t clipped = 0;
};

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
    bool depth_test = false;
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

/// Widens `range` to the vertices below the vertex count that triangles
/// [first, last) of `batch` (batch_indices_valid) reference, their
/// provoking vertices included: those need vertex-stage colours too.
void widen_vertex_range(const Scene& scene, const DrawBatch& batch, std::uint32_t first, std::uint32_t last,
                        SimdKernels kernels, VertexRange& range);

/// Chooses the vertex stage and draw function instantiations for a plan.
void select_stages(BatchPlan& plan);

/// Whether this CPU (and its OS) runs AVX2, or AVX-512 F/DQ/BW/VL (checked once).
bool cpu_has_avx2();
bool cpu_has_avx512();
/// Whether this CPU's AVX-512 runs 512-bit vectors at least as fast per lane
/// as 256-bit ones: AMD's. Zen 5 executes them at full width (measured:
/// raster_deferred.cpp), Zen 4 as two halves at the same rate per lane;
/// Intel's cores may lower their clock for 512-bit work, so they keep 256.
bool cpu_prefers_512bit_vectors();

/// Prepares the plan of one batch exactly as render() does (scissor, clip
/// planes, viewport transform, culling, lighting context, stages); false when
/// the batch draws nothing. Public so that teaching tools (renderer/explain,
/// renderer/wireframe) rebuild the very plan that drew a pixel.
struct RenderOptions;
/// `range`, where given, is the batch's whole widen_vertex_range (render()
/// computes every batch's at once, in parallel).
bool plan_batch(const Scene& scene, const DrawBatch& batch, const RenderOptions& options, BatchPlan& plan,
                const VertexRange* range = nullptr);

}  // namespace glim::render
