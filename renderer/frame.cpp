#include "renderer/frame.hpp"

#include <algorithm>
#include <atomic>
#include <mutex>

#include "renderer/accumulation.hpp"
#include "renderer/deferred/resolve.hpp"
#include "renderer/run_slices.hpp"

namespace glim::render {

namespace {

/// glClear on the rows of one band, within the scissor box and under the
/// colour, depth and stencil write masks (glClear ignores the viewport).
void clear_band(Framebuffer& fb, const ClearOp& op, int band) {
    const RGBA8 c{unorm8_from_float(op.clear_color.r), unorm8_from_float(op.clear_color.g),
                  unorm8_from_float(op.clear_color.b), unorm8_from_float(op.clear_color.a)};
    const float d = op.clear_depth > 0.0f ? std::min(op.clear_depth, 1.0f) : 0.0f;
    const RowBand rows = RowBand::of(band);
    const PixelRect r = scissored_rect(fb, op.scissor_test, op.scissor_box);
    const int y0 = std::max(r.y0, rows.begin), y1 = std::min(r.y1, rows.end);
    if (y0 >= y1 || r.x0 >= r.x1) return;
    const bool color = op.color && op.color_mask != 0;
    const bool depth = op.depth && op.depth_write;
    if (r.x0 == 0 && r.x1 == fb.width && (!color || op.color_mask == 0xF)) {
        // Whole rows: one fill of each plane, padding included.
        const std::size_t first = static_cast<std::size_t>(y0) * fb.pitch;
        const std::size_t last = static_cast<std::size_t>(y1) * fb.pitch;
        if (color) std::fill(fb.color.begin() + first, fb.color.begin() + last, c);
        if (depth) std::fill(fb.depth.begin() + first, fb.depth.begin() + last, d);
    } else {
        for (int y = y0; y < y1; ++y) {
            for (int x = r.x0; x < r.x1; ++x) {
                const std::size_t i = fb.index(x, y);
                if (color) fb.color[i] = masked_color(c, fb.color[i], op.color_mask);
                if (depth) fb.depth[i] = d;
            }
        }
    }
    if (op.stencil && !fb.stencil.empty()) {
        const std::uint8_t wm = static_cast<std::uint8_t>(op.stencil_write_mask & 0xFFu);
        const std::uint8_t v = static_cast<std::uint8_t>(op.clear_stencil & 0xFF);
        for (int y = y0; y < y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) {
                std::uint8_t& s = fb.stencil[fb.index(x, y)];
                s = static_cast<std::uint8_t>((s & ~wm) | (v & wm));
            }
    }
    if (op.accum && !fb.accum.empty()) {
        const std::int16_t a[4] = {accum_clear_value(op.clear_accum.r), accum_clear_value(op.clear_accum.g),
                                   accum_clear_value(op.clear_accum.b), accum_clear_value(op.clear_accum.a)};
        for (int y = y0; y < y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) std::copy(a, a + 4, fb.accum.begin() + 4 * fb.index(x, y));
    }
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

/// Every batch's widen_vertex_range, the workers taking the scene's
/// triangles in slices as the passes of a run do. Done batch by batch in the
/// loop over the commands, this pass over all the indices would be the
/// frame's only serial part.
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

}  // namespace

Frame::Frame(const Scene& scene, Framebuffer& fb, const RenderOptions& options, const RenderStats* stats)
    : scene_(scene),
      fb_(fb),
      options_(options),
      count_lit_vertices_(stats != nullptr),
      pool_(options.threads),
      workers_(pool_.size()),
      band_count_((fb.height + (1 << band_shift) - 1) >> band_shift),
      slice_count_(RunSlices::count(workers_)),
      scratch_(scratch_cache().take()),
      arrays_(*scratch_) {
    stats_.threads = workers_;
    // Every entry a batch reads is written by its vertex stage first, so
    // resize() without clearing is enough.
    arrays_.post.resize(scene.vertices.size());
    arrays_.lit[0].resize(scene.vertices.size());
    arrays_.lit[1].resize(scene.vertices.size());
    if (arrays_.needed_size < scene.vertices.size()) {
        arrays_.needed = std::make_unique<std::atomic<std::uint8_t>[]>(scene.vertices.size());
        arrays_.needed_size = scene.vertices.size();
    }

    // Deferred Phong needs a per-pixel index plane, only if some batch shades per pixel.
    for (const DrawBatch& b : scene.batches) {
        if (b.state >= scene.states.size()) continue;
        const RenderState& st = scene.states[b.state];
        if (st.lighting && options.shading_override.value_or(st.shade_model) == ShadeModel::phong) uses_deferred_ = true;
    }
    // A frame ends with every id reset (resolve forgets what it shades), so
    // a cached plane of the right size needs no 4-bytes-per-pixel fill.
    ids_were_clean_ = arrays_.deferred_ids_clean && arrays_.deferred_ids.size() == fb.color.size();
    arrays_.deferred_ids_clean = false;
    if (uses_deferred_ && !ids_were_clean_) arrays_.deferred_ids.assign(fb.color.size(), no_deferred);
    arrays_.deferred.resize(static_cast<std::size_t>(workers_));

    contexts_.resize(static_cast<std::size_t>(workers_));
    for (int w = 0; w < workers_; ++w) {
        DrawContext& c = contexts_[static_cast<std::size_t>(w)];
        c.scene = &scene;
        c.arrays = &arrays_;
        c.target.color = fb.color.data();
        c.target.depth = fb.depth.data();
        c.target.stencil = fb.stencil.empty() ? nullptr : fb.stencil.data();
        c.target.width = fb.width;
        c.target.pitch = fb.pitch;
        if (uses_deferred_) {
            c.target.deferred_ids = arrays_.deferred_ids.data();
            c.target.deferred = &arrays_.deferred[static_cast<std::size_t>(w)];
            c.target.deferred->clear();
        }
    }
    ranges_ = vertex_ranges(pool_, scene, usable_kernels(options.kernels));
}

Frame::~Frame() {
    if (scratch_) scratch_cache().give_back(std::move(scratch_));
}

void Frame::clear(const ClearOp& op) {
    const bool discards_deferred = clears_every_color(op, fb_) && uses_deferred_;
    flush_run(!discards_deferred);
    clear_now();  // an earlier clear that no draw followed
    if (discards_deferred) {
        // The clear overwrites every deferred pixel: nothing to shade.
        if (ids_dirty_) std::fill(arrays_.deferred_ids.begin(), arrays_.deferred_ids.end(), no_deferred);
        for (auto& list : arrays_.deferred) list.clear();
    } else {
        resolve();
    }
    ids_dirty_ = false;
    pending_clear_ = op;
    ++stats_.clears;
}

void Frame::draw(std::uint32_t index) {
    if (index >= scene_.batches.size()) return;
    const DrawBatch& batch = scene_.batches[index];
    stats_.triangles += batch.index_count / 3;
    ++stats_.batches;
    BatchPlan& plan = plans_.emplace_back();
    if (!plan_batch(scene_, batch, options_, plan, &ranges_[index])) {
        plans_.pop_back();
        return;
    }
    for (const BatchPlan* other : run_) {
        if (plan.vertex_begin < other->vertex_end && other->vertex_begin < plan.vertex_end) {
            flush_run(false);
            break;
        }
    }
    if (run_.size() == BinnedTriangle::max_plans) flush_run(false);
    // Blending, logic op and the colour mask read the colour a pixel has:
    // pixels still waiting for deferred shading get it first.
    if (plan.ops.general && plan.ops.program.reads_color()) {
        const bool deferred_pending =
            ids_dirty_ || std::any_of(run_.begin(), run_.end(), [](const BatchPlan* p) { return p->deferred; });
        if (deferred_pending) {
            flush_run(true);
            resolve();
        }
    }
    // glPolygonMode: the filled faces go through the triangle passes, the
    // others are drawn as edges or vertices once the run so far is drawn.
    const RenderState& st = *plan.state;
    const bool front_fill = st.polygon_mode_front == PolygonMode::fill;
    const bool back_fill = st.polygon_mode_back == PolygonMode::fill;
    if (front_fill && back_fill) {
        run_.push_back(&plan);
        return;
    }
    if (front_fill || back_fill) {
        BatchPlan& filled = plans_.emplace_back(plan);
        filled.cull_front = filled.cull_front || !front_fill;
        filled.cull_back = filled.cull_back || !back_fill;
        run_.push_back(&filled);
    }
    draw_unfilled(plan);
}

void Frame::accum(std::uint32_t index) {
    if (index >= scene_.accum_ops.size() || fb_.accum.size() != 4 * fb_.color.size()) return;
    settle();
    const AccumCommand& op = scene_.accum_ops[index];
    pool_.run([&](int w) {
        for (int band = w; band < band_count_; band += workers_) {
            const RowBand rows = RowBand::of(band);
            accumulate_rows(fb_, op, rows.begin, std::min(rows.end, fb_.height));
        }
    });
}

RenderStats Frame::finish() {
    flush_run(true);
    clear_now();
    resolve();
    arrays_.deferred_ids_clean = uses_deferred_ || ids_were_clean_;
    for (const DrawContext& c : contexts_) {
        stats_.fragments += c.counters.fragments;
        stats_.shaded_fragments += c.counters.shaded;
        stats_.phong_evaluations += c.counters.deferred_shaded;
        stats_.clipped_triangles += c.clipped;
    }
    scratch_cache().give_back(std::move(scratch_));
    return stats_;
}

void Frame::clear_now() {
    if (!pending_clear_) return;
    pool_.run([&](int w) {
        for (int band = w; band < band_count_; band += workers_) clear_band(fb_, *pending_clear_, band);
    });
    pending_clear_.reset();
}

void Frame::resolve() {
    if (!ids_dirty_) return;
    pool_.run([&](int w) {
        DrawContext& ctx = contexts_[static_cast<std::size_t>(w)];
        for (int band = w; band < band_count_; band += workers_)
            ctx.counters.deferred_shaded += resolve_deferred(ctx.target, RowBand::of(band), fb_.height);
        ctx.target.deferred->clear();
    });
    ids_dirty_ = false;
}

// With `then_resolve` (a resolve follows the run), each band is resolved as
// soon as it is drawn, while its pixels and the records its triangles just
// wrote are still in the core's cache.
void Frame::flush_run(bool then_resolve) {
    if (run_.empty()) return;
    vertex_pass();
    bin_pass();
    lighting_pass();
    const bool draws_deferred = std::any_of(run_.begin(), run_.end(), [](const BatchPlan* p) { return p->deferred; });
    const bool resolve_bands = then_resolve && (ids_dirty_ || draws_deferred);
    draw_pass(draws_deferred, resolve_bands);
    pending_clear_.reset();
    ids_dirty_ = !resolve_bands && (ids_dirty_ || draws_deferred);
    run_.clear();
}

void Frame::vertex_pass() {
    const RunSlices slices(run_.size(), workers_, [&](std::size_t k) {
        return std::uint64_t{run_[k]->vertex_end - run_[k]->vertex_begin};
    });
    run_slices(pool_, [&](int, int s) {
        slices.for_each_part(s, [&](std::size_t k, std::uint32_t begin, std::uint32_t end) {
            const BatchPlan& plan = *run_[k];
            plan.vertex_stage(plan, scene_, arrays_, plan.vertex_begin + begin, plan.vertex_begin + end);
        });
    });
}

// Classifies every triangle once, each slice of the run's triangles into its
// own per-band bins, and marks the vertices to light.
void Frame::bin_pass() {
    const std::size_t bin_count = static_cast<std::size_t>(slice_count_) * band_count_;
    if (arrays_.bins.size() != bin_count) arrays_.bins.assign(bin_count, Bin{});
    const RunSlices slices(run_.size(), workers_,
                           [&](std::size_t k) { return std::uint64_t{run_[k]->batch->index_count / 3}; });
    run_slices(pool_, [&](int w, int s) {
        Bin* bins = arrays_.bins.data() + static_cast<std::size_t>(s) * band_count_;
        for (int b = 0; b < band_count_; ++b) bins[b].triangles.clear();
        slices.for_each_part(s, [&](std::size_t k, std::uint32_t begin, std::uint32_t end) {
            const BatchPlan* p = run_[k];
            bin_stage(*p, scene_, arrays_, s, band_count_, static_cast<std::uint32_t>(k), begin, end,
                      p->lighting_stage != nullptr, contexts_[static_cast<std::size_t>(w)].clipped);
        });
    });
}

void Frame::lighting_pass() {
    if (std::none_of(run_.begin(), run_.end(), [](const BatchPlan* p) { return p->lighting_stage; })) return;
    const RunSlices slices(run_.size(), workers_, [&](std::size_t k) {
        return run_[k]->lighting_stage ? std::uint64_t{run_[k]->vertex_end - run_[k]->vertex_begin} : 0;
    });
    run_slices(pool_, [&](int, int s) {
        slices.for_each_part(s, [&](std::size_t k, std::uint32_t begin, std::uint32_t end) {
            const BatchPlan& p = *run_[k];
            p.lighting_stage(p, scene_, arrays_, p.vertex_begin + begin, p.vertex_begin + end);
        });
    });
    if (!count_lit_vertices_) return;
    for (const BatchPlan* p : run_) {
        if (!p->lighting_stage) continue;
        for (std::uint32_t v = p->vertex_begin; v < p->vertex_end; ++v)
            stats_.lit_vertices += arrays_.needed[v].load(std::memory_order_relaxed);
    }
}

// Each worker draws its bands one at a time, so that a band's rows can stay
// in cache through every batch drawn over them. A worker takes the next band
// that no worker has taken yet, so a core that runs slower for a while does
// not hold up the frame, unless the deferred ids of a band must stay with the
// worker whose records they name: ids of an earlier run, or ids this run
// leaves for a later resolve (resolve() walks the bands a worker owns, band %
// workers).
void Frame::draw_pass(bool draws_deferred, bool resolve_bands) {
    const bool dynamic = !ids_dirty_ && (resolve_bands || !draws_deferred);
    std::atomic<int> next_band{0};
    pool_.run([&](int w) {
        DrawContext& ctx = contexts_[static_cast<std::size_t>(w)];
        // Records of earlier runs (not yet resolved) lie below this id;
        // those a band of this run pushes only its own resolve reads.
        const std::uint32_t run_records = ctx.target.deferred ? ctx.target.deferred->next_id() : 0;
        auto take_band = [&](int owned) { return dynamic ? next_band.fetch_add(1, std::memory_order_relaxed) : owned; };
        for (int band = take_band(w); band < band_count_; band = take_band(band + workers_)) {
            if (pending_clear_) clear_band(fb_, *pending_clear_, band);
            draw_band(ctx, band);
            if (resolve_bands) {
                ctx.counters.deferred_shaded += resolve_deferred(ctx.target, ctx.band, fb_.height);
                // The next band reuses this band's records, so the arena stays
                // small enough to remain in the core's cache.
                ctx.target.deferred->truncate(run_records);
            }
        }
        if (resolve_bands) ctx.target.deferred->clear();
    });
}

// The band's triangles in order: the bins of the slices in turn, which hold
// consecutive stretches of the run's triangles, so the batches in order and
// each batch's triangles in order.
void Frame::draw_band(DrawContext& ctx, int band) {
    ctx.band = RowBand::of(band);
    for (int slice = 0; slice < slice_count_; ++slice) {
        const std::vector<BinnedTriangle>& tris =
            arrays_.bins[static_cast<std::size_t>(slice) * band_count_ + band].triangles;
        for (std::size_t first = 0, last = 0; first < tris.size(); first = last) {
            const std::uint32_t k = tris[first].plan;
            while (last < tris.size() && tris[last].plan == k) ++last;
            const BatchPlan& plan = *run_[k];
            ctx.target.ops = plan.ops;
            plan.draw(plan, ctx, tris.data() + first, last - first);
        }
    }
}

}  // namespace glim::render
