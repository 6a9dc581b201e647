#include "renderer/render.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "renderer/pipeline.hpp"
#include "renderer/shaders.hpp"
#include "renderer/thread_pool.hpp"

namespace glim::render {

namespace {

/// Guard band around the scissor rectangle, in pixels: side clipping only
/// happens beyond it, and it bounds window coordinates for the fixed-point
/// edge functions (|X| < 2^23 in 8-bit sub-pixel units).
constexpr float guard_band_pixels = 4096.0f;

}  // namespace

void widen_vertex_range(const Scene& scene, const DrawBatch& batch, std::uint32_t first, std::uint32_t last,
                        SimdKernels kernels, VertexRange& range) {
    if (first >= last) return;
    const std::uint32_t vcount = static_cast<std::uint32_t>(scene.vertices.size());
    const auto index_range = kernels == SimdKernels::sse2 ? &index_range_baseline : &index_range_avx2;
    index_range(scene.indices.data() + batch.first_index + 3 * std::size_t{first}, 3 * std::size_t{last - first},
                vcount, range.lo, range.hi);
    if (const std::uint32_t* provoking = batch_provoking(scene, batch))
        index_range(provoking + first, last - first, vcount, range.lo, range.hi);
}

bool plan_batch(const Scene& scene, const DrawBatch& batch, const RenderOptions& options, BatchPlan& plan,
                const VertexRange* range) {
    if (batch.state >= scene.states.size()) return false;
    if (!batch_indices_valid(scene, batch)) return false;
    const RenderState& st = scene.states[batch.state];
    plan.batch = &batch;
    plan.state = &st;
    plan.vertices = &scene.vertices;
    plan.shading = options.shading_override.value_or(st.shade_model);
    plan.lighting = st.lighting;
    plan.kernels = usable_kernels(options.kernels);
    if (plan.lighting) plan.lighting_context = prepare_lighting(st);

    const Viewport& vp = st.viewport;
    if (vp.width <= 0 || vp.height <= 0) return false;
    plan.scissor.x0 = std::max(vp.x, 0);
    plan.scissor.y0 = std::max(vp.y, 0);
    plan.scissor.x1 = static_cast<int>(std::min<long long>(static_cast<long long>(vp.x) + vp.width, scene.width) - 1);
    plan.scissor.y1 = static_cast<int>(std::min<long long>(static_cast<long long>(vp.y) + vp.height, scene.height) - 1);
    if (plan.scissor.x0 > plan.scissor.x1 || plan.scissor.y0 > plan.scissor.y1) return false;

    ViewportTransform& xf = plan.viewport;
    xf.sx = static_cast<float>(vp.width) * 0.5f;
    xf.tx = static_cast<float>(vp.x) + xf.sx;
    xf.sy = static_cast<float>(vp.height) * 0.5f;
    xf.ty = static_cast<float>(vp.y) + xf.sy;
    const float n = std::clamp(st.depth_near, 0.0f, 1.0f), f = std::clamp(st.depth_far, 0.0f, 1.0f);
    xf.sz = (f - n) * 0.5f;
    xf.tz = (f + n) * 0.5f;

    // Side planes at the guard band, in NDC: x_ndc = (x_window - tx) / sx.
    const float gx0 = (static_cast<float>(plan.scissor.x0) - guard_band_pixels - xf.tx) / xf.sx;
    const float gx1 = (static_cast<float>(plan.scissor.x1 + 1) + guard_band_pixels - xf.tx) / xf.sx;
    const float gy0 = (static_cast<float>(plan.scissor.y0) - guard_band_pixels - xf.ty) / xf.sy;
    const float gy1 = (static_cast<float>(plan.scissor.y1 + 1) + guard_band_pixels - xf.ty) / xf.sy;
    ClipPlanes& cp = plan.planes;
    cp.plane[0] = glm::vec4(0, 0, 1, 1);     // near: z >= -w
    cp.plane[1] = glm::vec4(0, 0, -1, 1);    // far: z <= w
    cp.plane[2] = glm::vec4(1, 0, 0, -gx0);  // x >= gx0 w
    cp.plane[3] = glm::vec4(-1, 0, 0, gx1);  // x <= gx1 w
    cp.plane[4] = glm::vec4(0, 1, 0, -gy0);
    cp.plane[5] = glm::vec4(0, -1, 0, gy1);
    cp.plane[6] = glm::vec4(0, 0, 0, 1);     // w >= 0; w == 0 is rejected at the divide

    plan.depth_test = st.depth_test;
    plan.front_is_ccw = st.front_face == FrontFace::ccw;
    plan.cull_front = st.cull && (st.cull_mode == CullMode::front || st.cull_mode == CullMode::front_and_back);
    plan.cull_back = st.cull && (st.cull_mode == CullMode::back || st.cull_mode == CullMode::front_and_back);

    // The vertex range the batch references (indices past the arrays are skipped later).
    VertexRange own;
    if (!range) {
        widen_vertex_range(scene, batch, 0, batch.index_count / 3, plan.kernels, own);
        range = &own;
    }
    if (range->lo > range->hi) return false;
    plan.vertex_begin = range->lo;
    plan.vertex_end = range->hi + 1;
    select_stages(plan);
    return true;
}

namespace {

/// glClear on the rows of one band (the whole width: glClear ignores the viewport).
void clear_band(Framebuffer& fb, const ClearOp& op, int band) {
    const RGBA8 c{unorm8_from_float(op.clear_color.r), unorm8_from_float(op.clear_color.g),
                  unorm8_from_float(op.clear_color.b), unorm8_from_float(op.clear_color.a)};
    const float d = op.clear_depth > 0.0f ? std::min(op.clear_depth, 1.0f) : 0.0f;
    const RowBand rows = RowBand::of(band);
    const std::size_t first = static_cast<std::size_t>(rows.begin) * fb.pitch;
    const std::size_t last = static_cast<std::size_t>(std::min(fb.height, rows.end)) * fb.pitch;
    if (op.color) std::fill(fb.color.begin() + first, fb.color.begin() + last, c);
    if (op.depth) std::fill(fb.depth.begin() + first, fb.depth.begin() + last, d);
}

/// Frame scratch kept between render() calls: re-touching fresh pages costs
/// more than the vertex stage itself on large scenes (page faults). One
/// render at a time may borrow it; concurrent renders allocate their own.
class ScratchCache {
  public:
    std::unique_ptr<FrameArrays> take() {
        std::lock_guard lock(mutex_);
        if (cached_) return std::move(cached_);
        return std::make_unique<FrameArrays>();
    }
    void give_back(std::unique_ptr<FrameArrays> a) {
        std::lock_guard lock(mutex_);
        // Keep at most one; drop very large ones so a single huge scene does not pin memory.
        if (a->post.capacity() <= (std::size_t{1} << 22)) cached_ = std::move(a);
    }

  private:
    std::mutex mutex_;
    std::unique_ptr<FrameArrays> cached_;
};

ScratchCache& scratch_cache() {
    static ScratchCache cache;
    return cache;
}

/// The vertex, bin and lighting passes split a run's work into slices, two
/// per worker when there are several: consecutive stretches of the run's
/// items (vertices or triangles), batch after batch. A slice's bins then
/// hold triangles in triangle order, and the bins of slices 0, 1, ... in
/// turn hold the run's triangles in order, whatever the worker count.
class RunSlices {
  public:
    static int per_worker(int workers) { return workers == 1 ? 1 : 2; }
    /// How many slices a run has for `workers` workers.
    static int count(int workers) { return workers * per_worker(workers); }

    /// Items of batch k of the run: items_of(k).
    template <class ItemsOf>
    RunSlices(std::size_t batches, int workers, ItemsOf items_of)
        : slices_(count(workers)), starts_(batches + 1, 0) {
        for (std::size_t k = 0; k < batches; ++k) starts_[k + 1] = starts_[k] + items_of(k);
    }
    /// Calls f(k, begin, end) for each batch k with items [begin, end) in slice s.
    template <class F>
    void for_each_part(int s, F f) const {
        const std::uint64_t total = starts_.back();
        const std::uint64_t lo = total * static_cast<std::uint64_t>(s) / static_cast<std::uint64_t>(slices_);
        const std::uint64_t hi = total * static_cast<std::uint64_t>(s + 1) / static_cast<std::uint64_t>(slices_);
        if (lo >= hi) return;
        // The first batch that ends after lo.
        std::size_t k =
            static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), lo) - starts_.begin()) - 1;
        for (; k + 1 < starts_.size() && starts_[k] < hi; ++k) {
            const std::uint64_t b = std::max(lo, starts_[k]), e = std::min(hi, starts_[k + 1]);
            if (b < e) f(k, static_cast<std::uint32_t>(b - starts_[k]), static_cast<std::uint32_t>(e - starts_[k]));
        }
    }

  private:
    int slices_;
    std::vector<std::uint64_t> starts_;
};

/// Runs job(worker, slice) once for every slice of RunSlices: worker w
/// takes its own slices (w * per_worker, ...) first, in order, then those
/// of the other workers that no worker has taken yet. Each pass thus keeps
/// to the slices the worker had in the pass before (the vertices it
/// transformed are mostly those its binning reads, in its own cache), and
/// on this shared host, where one vCPU often runs slower than the other for
/// a while, the faster worker takes over what the slower has not started.
template <class Job>
void run_slices(ThreadPool& pool, Job job) {
    const int workers = pool.size(), per_worker = RunSlices::per_worker(workers);
    const std::unique_ptr<std::atomic<int>[]> taken(new std::atomic<int>[static_cast<std::size_t>(workers)]());
    pool.run([&](int w) {
        for (int k = 0; k < workers; ++k) {
            const int owner = (w + k) % workers;
            std::atomic<int>& next = taken[static_cast<std::size_t>(owner)];
            for (int i = next.fetch_add(1, std::memory_order_relaxed); i < per_worker;
                 i = next.fetch_add(1, std::memory_order_relaxed))
                job(w, owner * per_worker + i);
        }
    });
}

/// Every batch's widen_vertex_range, the workers taking the scene's
/// triangles in slices as the passes of a run do. Planned batch by batch
/// in the loop over the commands, this one pass over all the indices was
/// the serial part of a frame: 0.5 ms of heavy_grid's 20 ms, and 0.04 ms
/// of the 8-layer overdraw frame.
std::vector<VertexRange> vertex_ranges(ThreadPool& pool, const Scene& scene, SimdKernels kernels) {
    const std::size_t n = scene.batches.size();
    const auto triangles = [&](std::size_t k) {
        const DrawBatch& b = scene.batches[k];
        return batch_indices_valid(scene, b) ? std::uint64_t{b.index_count / 3} : 0;
    };
    const RunSlices slices(n, pool.size(), triangles);
    // A batch may lie in several slices: each slice keeps its own part of
    // the batches it has, merged after.
    struct Part {
        std::size_t batch;
        VertexRange range;
    };
    std::vector<std::vector<Part>> parts(static_cast<std::size_t>(RunSlices::count(pool.size())));
    run_slices(pool, [&](int, int s) {
        slices.for_each_part(s, [&](std::size_t k, std::uint32_t begin, std::uint32_t end) {
            Part& p = parts[static_cast<std::size_t>(s)].emplace_back(Part{k, {}});
            widen_vertex_range(scene, scene.batches[k], begin, end, kernels, p.range);
        });
    });
    std::vector<VertexRange> ranges(n);
    for (const std::vector<Part>& slice : parts)
        for (const Part& p : slice) ranges[p.batch].widen(p.range);
    return ranges;
}

bool vertex_data_consistent(const Scene& scene) {
    const std::size_t n = scene.vertices.position_eye.size();
    return scene.vertices.normal_eye.size() == n && scene.vertices.color.size() == n;
}

}  // namespace

Framebuffer render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    Framebuffer fb(scene.width, scene.height);
    render_into(scene, fb, options, stats);
    return fb;
}

void render_into(const Scene& scene, Framebuffer& fb, const RenderOptions& options, RenderStats* stats) {
    if (fb.width != std::max(scene.width, 0) || fb.height != std::max(scene.height, 0) ||
        fb.pitch != plane_pitch(fb.width) || fb.color.size() != static_cast<std::size_t>(fb.pitch) * fb.height ||
        fb.depth.size() != fb.color.size()) {
        fb = Framebuffer(scene.width, scene.height);
    } else {
        // Reused storage: restore GL's initial contents unless the first
        // command clears both planes anyway.
        const bool first_clears_all = !scene.commands.empty() &&
                                      scene.commands.front().kind == Command::Kind::clear &&
                                      scene.commands.front().index < scene.clears.size() &&
                                      scene.clears[scene.commands.front().index].color &&
                                      scene.clears[scene.commands.front().index].depth;
        if (!first_clears_all) {
            std::fill(fb.color.begin(), fb.color.end(), RGBA8{});
            std::fill(fb.depth.begin(), fb.depth.end(), 1.0f);
        }
    }
    RenderStats local;
    if (fb.width == 0 || fb.height == 0 || !vertex_data_consistent(scene)) {
        if (stats) *stats = local;
        return;
    }

    ThreadPool pool(options.threads);
    const int workers = pool.size();
    // Worker w owns bands w, w + workers, ... (clear, draw and resolve
    // alike), except where a draw pass lets the workers take bands in turn.
    const int band_count = (fb.height + (1 << band_shift) - 1) >> band_shift;
    const int slice_count = RunSlices::count(workers);
    local.threads = workers;

    std::unique_ptr<FrameArrays> scratch = scratch_cache().take();
    FrameArrays& arrays = *scratch;
    // Every entry a batch reads is written by its vertex stage first, so
    // resize() without clearing is enough.
    arrays.post.resize(scene.vertices.size());
    arrays.lit[0].resize(scene.vertices.size());
    arrays.lit[1].resize(scene.vertices.size());
    if (arrays.needed_size < scene.vertices.size()) {
        arrays.needed = std::make_unique<std::atomic<std::uint8_t>[]>(scene.vertices.size());
        arrays.needed_size = scene.vertices.size();
    }

    // Deferred Phong needs a per-pixel index plane, only if some batch shades per pixel.
    bool uses_deferred = false;
    for (const DrawBatch& b : scene.batches) {
        if (b.state >= scene.states.size()) continue;
        const RenderState& st = scene.states[b.state];
        if (st.lighting && options.shading_override.value_or(st.shade_model) == ShadeModel::phong) uses_deferred = true;
    }
    // A frame ends with every id reset (resolve forgets what it shades), so
    // a cached plane of the right size needs no 4-bytes-per-pixel fill.
    const bool ids_were_clean = arrays.deferred_ids_clean && arrays.deferred_ids.size() == fb.color.size();
    arrays.deferred_ids_clean = false;
    if (uses_deferred && !ids_were_clean) arrays.deferred_ids.assign(fb.color.size(), no_deferred);
    arrays.deferred.resize(static_cast<std::size_t>(workers));

    std::vector<DrawContext> contexts(static_cast<std::size_t>(workers));
    for (int w = 0; w < workers; ++w) {
        DrawContext& c = contexts[static_cast<std::size_t>(w)];
        c.scene = &scene;
        c.arrays = &arrays;
        c.target.color = fb.color.data();
        c.target.depth = fb.depth.data();
        c.target.width = fb.width;
        c.target.pitch = fb.pitch;
        if (uses_deferred) {
            c.target.deferred_ids = arrays.deferred_ids.data();
            c.target.deferred = &arrays.deferred[static_cast<std::size_t>(w)];
            c.target.deferred->clear();
        }
    }
    // A clear waits for the next draw pass, which clears each band just
    // before drawing it: the band's rows are then in the core's cache when
    // the first triangles test their depth (cleared all at once, the
    // framebuffer left the cache before most bands were drawn, and a
    // frame's first depth test of each pixel waited on memory).
    std::optional<ClearOp> pending_clear;
    auto clear_now = [&] {
        if (!pending_clear) return;
        pool.run([&](int w) {
            for (int band = w; band < band_count; band += workers) clear_band(fb, *pending_clear, band);
        });
        pending_clear.reset();
    };
    // Whether some pixel may hold a deferred id (resolve and the clear of
    // colour forget them all; a clean cached plane starts the frame clean).
    // Only deferred batches set it, so it implies uses_deferred.
    bool ids_dirty = false;
    auto resolve = [&] {
        if (!ids_dirty) return;
        pool.run([&](int w) {
            DrawContext& ctx = contexts[static_cast<std::size_t>(w)];
            for (int band = w; band < band_count; band += workers)
                ctx.counters.deferred_shaded += resolve_deferred(ctx.target, RowBand::of(band), fb.height);
            ctx.target.deferred->clear();
        });
        ids_dirty = false;
    };

    // Consecutive draws form a run: one parallel vertex pass, then one
    // parallel raster pass over all of them in order. A run ends at a clear
    // or when a batch reuses vertices of an earlier batch in the run (their
    // vertex-stage results would differ).
    // Plans live until the end of the frame: deferred Phong pixels point at
    // their lighting contexts.
    std::deque<BatchPlan> plans;
    std::vector<const BatchPlan*> run;
    const std::vector<VertexRange> ranges = vertex_ranges(pool, scene, usable_kernels(options.kernels));
    // With `then_resolve` (a resolve follows the run), each band is
    // resolved as soon as it is drawn, while its pixels and the records its
    // triangles just wrote are still in the core's cache: resolved after
    // the whole frame, the first bands' records had gone to memory.
    auto flush_run = [&](bool then_resolve) {
        if (run.empty()) return;
        const RunSlices vertex_slices(run.size(), workers, [&](std::size_t k) {
            return std::uint64_t{run[k]->vertex_end - run[k]->vertex_begin};
        });
        run_slices(pool, [&](int, int s) {
            vertex_slices.for_each_part(s, [&](std::size_t k, std::uint32_t begin, std::uint32_t end) {
                const BatchPlan& plan = *run[k];
                plan.vertex_stage(plan, scene, arrays, plan.vertex_begin + begin, plan.vertex_begin + end);
            });
        });
        // Classify every triangle once, each slice of the run's triangles
        // into its own per-band bins (and mark the vertices to light).
        const std::size_t bin_count = static_cast<std::size_t>(slice_count) * band_count;
        if (arrays.bins.size() != bin_count) arrays.bins.assign(bin_count, Bin{});
        const RunSlices triangle_slices(run.size(), workers,
                                        [&](std::size_t k) { return std::uint64_t{run[k]->batch->index_count / 3}; });
        run_slices(pool, [&](int w, int s) {
            Bin* bins = arrays.bins.data() + static_cast<std::size_t>(s) * band_count;
            for (int b = 0; b < band_count; ++b) bins[b].triangles.clear();
            triangle_slices.for_each_part(s, [&](std::size_t k, std::uint32_t begin, std::uint32_t end) {
                const BatchPlan* p = run[k];
                bin_stage(*p, scene, arrays, s, band_count, static_cast<std::uint32_t>(k), begin, end,
                          p->lighting_stage != nullptr, contexts[static_cast<std::size_t>(w)].clipped);
            });
        });
        const bool any_lit = std::any_of(run.begin(), run.end(), [](const BatchPlan* p) { return p->lighting_stage; });
        if (any_lit) {
            const RunSlices lit_slices(run.size(), workers, [&](std::size_t k) {
                return run[k]->lighting_stage ? std::uint64_t{run[k]->vertex_end - run[k]->vertex_begin} : 0;
            });
            run_slices(pool, [&](int, int s) {
                lit_slices.for_each_part(s, [&](std::size_t k, std::uint32_t begin, std::uint32_t end) {
                    const BatchPlan& p = *run[k];
                    p.lighting_stage(p, scene, arrays, p.vertex_begin + begin, p.vertex_begin + end);
                });
            });
            if (stats) {
                for (const BatchPlan* p : run) {
                    if (!p->lighting_stage) continue;
                    for (std::uint32_t v = p->vertex_begin; v < p->vertex_end; ++v)
                        local.lit_vertices += arrays.needed[v].load(std::memory_order_relaxed);
                }
            }
        }
        const bool draws_deferred =
            std::any_of(run.begin(), run.end(), [](const BatchPlan* p) { return p->deferred; });
        const bool resolve_bands = then_resolve && (ids_dirty || draws_deferred);
        // Each worker draws its bands one at a time, so that a band's rows
        // can stay in cache through every batch drawn over them. Within a
        // band: the bins of the slices in turn, which hold consecutive
        // stretches of the run's triangles, so the batches in order and
        // each batch's triangles in order.
        // A worker takes the next band that no worker has taken yet, unless
        // the deferred ids of a band must stay with the worker whose records
        // they name: ids of an earlier run, or ids this run leaves for a
        // later resolve (resolve() walks the bands a worker owns, band %
        // workers). On this shared host one vCPU often runs slower than the
        // other for a while: when each worker owned every other band, the
        // 1-layer overdraw frame waited on one worker's 3.8 ms while the
        // other's took 3.2.
        const bool dynamic = !ids_dirty && (resolve_bands || !draws_deferred);
        std::atomic<int> next_band{0};
        pool.run([&](int w) {
            DrawContext& ctx = contexts[static_cast<std::size_t>(w)];
            // Records of earlier runs (not yet resolved) lie below this id;
            // those a band of this run pushes only its own resolve reads.
            const std::uint32_t run_records = ctx.target.deferred ? ctx.target.deferred->next_id() : 0;
            auto take_band = [&](int owned) {
                return dynamic ? next_band.fetch_add(1, std::memory_order_relaxed) : owned;
            };
            for (int band = take_band(w); band < band_count; band = take_band(band + workers)) {
                if (pending_clear) clear_band(fb, *pending_clear, band);
                ctx.band = RowBand::of(band);
                for (int slice = 0; slice < slice_count; ++slice) {
                    const std::vector<BinnedTriangle>& tris =
                        arrays.bins[static_cast<std::size_t>(slice) * band_count + band].triangles;
                    for (std::size_t first = 0, last = 0; first < tris.size(); first = last) {
                        const std::uint32_t k = tris[first].plan;
                        while (last < tris.size() && tris[last].plan == k) ++last;
                        const BatchPlan& plan = *run[k];
                        ctx.target.depth_func = plan.state->depth_func;
                        ctx.target.depth_write = plan.state->depth_write;
                        plan.draw(plan, ctx, tris.data() + first, last - first);
                    }
                }
                if (resolve_bands) {
                    ctx.counters.deferred_shaded += resolve_deferred(ctx.target, ctx.band, fb.height);
                    // The next band reuses this band's records, so the
                    // arena stays in the core's cache: kept to the run's
                    // end, the records of the 8-layer overdraw benchmark
                    // grew to 1 MB per worker at 2 threads.
                    ctx.target.deferred->truncate(run_records);
                }
            }
            if (resolve_bands) ctx.target.deferred->clear();
        });
        pending_clear.reset();
        ids_dirty = !resolve_bands && (ids_dirty || draws_deferred);
        run.clear();
    };

    for (const Command& cmd : scene.commands) {
        if (cmd.kind == Command::Kind::clear) {
            if (cmd.index >= scene.clears.size()) continue;
            const ClearOp& op = scene.clears[cmd.index];
            const bool discards_deferred = op.color && uses_deferred;
            flush_run(!discards_deferred);
            clear_now();  // an earlier clear that no draw followed
            if (discards_deferred) {
                // The clear overwrites every deferred pixel: nothing to shade.
                if (ids_dirty) std::fill(arrays.deferred_ids.begin(), arrays.deferred_ids.end(), no_deferred);
                for (auto& list : arrays.deferred) list.clear();
            } else {
                resolve();
            }
            ids_dirty = false;
            pending_clear = op;
            ++local.clears;
            continue;
        }
        if (cmd.index >= scene.batches.size()) continue;
        const DrawBatch& batch = scene.batches[cmd.index];
        local.triangles += batch.index_count / 3;
        ++local.batches;
        BatchPlan& plan = plans.emplace_back();
        if (!plan_batch(scene, batch, options, plan, &ranges[cmd.index])) {
            plans.pop_back();
            continue;
        }
        for (const BatchPlan* other : run) {
            if (plan.vertex_begin < other->vertex_end && other->vertex_begin < plan.vertex_end) {
                flush_run(false);
                break;
            }
        }
        if (run.size() == BinnedTriangle::max_plans) flush_run(false);
        run.push_back(&plan);
    }
    flush_run(true);
    clear_now();
    resolve();
    arrays.deferred_ids_clean = uses_deferred || ids_were_clean;

    for (const DrawContext& c : contexts) {
        local.fragments += c.counters.fragments;
        local.shaded_fragments += c.counters.shaded;
        local.phong_evaluations += c.counters.deferred_shaded;
        local.clipped_triangles += c.clipped;
    }
    scratch_cache().give_back(std::move(scratch));
    if (stats) *stats = local;
}

}  // namespace glim::render
