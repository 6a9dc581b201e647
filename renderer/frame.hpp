// One frame of the renderer: a Scene's clears and draws executed in order
// into a Framebuffer. render_into() is a loop over the commands that calls
// clear() and draw(), then finish().
//
// Consecutive draws form a run, drawn by four passes that each spread over
// the workers, named after GL's pipeline:
//   vertex pass    per-vertex operations: clip and window positions
//   bin pass       primitive assembly: facing, culling, clipping, and the
//                  bands of rows each triangle touches
//   lighting pass  vertex lighting of the vertices a drawable triangle uses
//   draw pass      rasterization and fragment operations, band by band,
//                  with deferred per-pixel Phong resolved band by band
// A run ends at a clear or when a batch reuses vertices of an earlier batch
// of the run (their vertex-stage results would differ).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "renderer/framebuffer.hpp"
#include "renderer/line_raster.hpp"
#include "renderer/batch_plan.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"
#include "renderer/thread_pool.hpp"

namespace glim::render {

struct PrimitivePlan;

class Frame {
  public:
    /// `fb` has the scene's size and consistent planes; `stats`, when given,
    /// also asks for the counts that cost a pass of their own (lit vertices).
    Frame(const Scene& scene, Framebuffer& fb, const RenderOptions& options, const RenderStats* stats);
    ~Frame();
    Frame(const Frame&) = delete;
    Frame& operator=(const Frame&) = delete;

    void clear(const ClearOp& op);
    /// Draws scene.batches[index] (after the run so far, in order).
    void draw(std::uint32_t index);
    /// Draws scene.line_batches[index] or point_batches[index] after
    /// everything drawn so far (primitive_pass.hpp, line_raster.hpp).
    void draw_lines(std::uint32_t index);
    void draw_points(std::uint32_t index);
    /// Carries out scene.accum_ops[index] (glAccum) after everything drawn so far.
    void accum(std::uint32_t index);
    /// Draws the last run, carries out a trailing clear, shades the deferred
    /// pixels, and returns the frame's counts.
    RenderStats finish();

  private:
    void flush_run(bool then_resolve);
    void vertex_pass();
    void bin_pass();
    void lighting_pass();
    void draw_pass(bool draws_deferred, bool resolve_bands);
    void draw_band(DrawContext& ctx, int band);
    void clear_now();
    void resolve();
    /// Finishes everything before a point or line batch: they write colour
    /// directly, so no earlier pixel may still wait for its shading.
    void settle();
    template <class Setup, class SetupFn, class RowFn>
    void draw_sliced(std::vector<SetupSlice<Setup>>& parts, std::uint32_t count, bool in_order,
                     const RenderState& state, SetupFn&& setup, RowFn&& row);
    void light_primitive_vertices(PrimitivePlan& plan, std::uint32_t begin, std::uint32_t end);
    /// Sets up `count` lines (points) with setup(begin, end, out) and draws them;
    /// `in_order`: one slice (the stipple count runs across the whole batch).
    void draw_line_setups(const PrimitivePlan& plan, std::uint32_t count, bool in_order,
                          const std::function<void(std::uint32_t, std::uint32_t, std::vector<LineSetup>&)>& setup);
    void draw_point_setups(const PrimitivePlan& plan, std::uint32_t count, bool in_order,
                           const std::function<void(std::uint32_t, std::uint32_t, std::vector<PointSetup>&)>& setup);
    /// The faces of a triangle batch that glPolygonMode draws as lines or points.
    void draw_unfilled(const BatchPlan& tri_plan);

    const Scene& scene_;
    Framebuffer& fb_;
    const RenderOptions& options_;
    const bool count_lit_vertices_;
    ThreadPool pool_;
    const int workers_, band_count_, slice_count_;
    std::unique_ptr<FrameArrays> scratch_;
    FrameArrays& arrays_;
    /// Some batch shades per pixel (deferred Phong), so the id plane is in use.
    bool uses_deferred_ = false;
    /// The cached id plane held no id when the frame began.
    bool ids_were_clean_ = false;
    /// Some pixel may hold a deferred id (resolve and the clear of colour
    /// forget them all). Only deferred batches set it.
    bool ids_dirty_ = false;
    std::vector<DrawContext> contexts_;  // one per worker
    /// A clear waits for the next draw pass, which clears each band just
    /// before drawing it, so the band's rows are in the core's cache when the
    /// first triangles test their depth.
    std::optional<ClearOp> pending_clear_;
    /// Plans live until the end of the frame: deferred Phong pixels point at
    /// their lighting contexts.
    std::deque<BatchPlan> plans_;
    std::vector<const BatchPlan*> run_;
    std::vector<VertexRange> ranges_;  // every batch's, found up front
    RenderStats stats_;
};

}  // namespace glim::render
