// Frame::draw_lines, draw_points and draw_unfilled: a batch's points or
// lines are lit once per vertex, set up in slices of consecutive primitives
// (one slice per worker share, as the triangle passes split a run), binned
// into bands of rows, and drawn band by band, each band by one worker taking
// the slices' bins in order, so every pixel sees the primitives in the
// script's order whatever the thread count.
#include <algorithm>

#include "renderer/fragment_ops.hpp"
#include "renderer/frame.hpp"
#include "renderer/primitive_pass.hpp"
#include "renderer/raster.hpp"
#include "renderer/run_slices.hpp"
#include "renderer/shaders.hpp"

namespace glim::render {

namespace {

/// The fragment operations (fragment_ops.hpp) and the colour write of one
/// fragment of a point or line.
inline void write_fragment(Framebuffer& fb, const FragmentOps& ops, bool depth_test, int x, int y, float z,
                           const glm::vec4& color, float fog) {
    const std::size_t i = fb.index(x, y);
    const PixelRef px{&fb.color[i], &fb.depth[i], fb.stencil.empty() ? nullptr : &fb.stencil[i]};
    process_fragment(ops, depth_test, px, z, color, fog);
}

}  // namespace

void Frame::settle() {
    flush_run(true);
    clear_now();
    resolve();
}

// setup(begin, end, out) sets up primitives [begin, end) of the batch;
// row(setup, j, ops, depth_test) draws one of its rows.
template <class Setup>
void SetupSlice<Setup>::bin(int band_count) {
    bins.resize(static_cast<std::size_t>(band_count));
    for (std::vector<std::uint32_t>& b : bins) b.clear();
    for (std::uint32_t k = 0; k < setups.size(); ++k) {
        const int lo = std::max(setups[k].row_lo, 0) >> band_shift;
        const int hi = std::min(setups[k].row_hi >> band_shift, band_count - 1);
        for (int b = lo; b <= hi; ++b) bins[static_cast<std::size_t>(b)].push_back(k);
    }
}

template <class Setup, class SetupFn, class RowFn>
void Frame::draw_sliced(std::vector<SetupSlice<Setup>>& parts, std::uint32_t count, bool in_order,
                        const RenderState& st, SetupFn&& setup, RowFn&& row) {
    if (count == 0) return;
    const int slices = in_order ? 1 : slice_count_;
    // The frame keeps the slices' storage from draw to draw.
    parts.resize(static_cast<std::size_t>(std::max(slices, static_cast<int>(parts.size()))));
    for (SetupSlice<Setup>& part : parts) part.setups.clear();
    const RunSlices split(1, in_order ? 1 : workers_, [&](std::size_t) { return std::uint64_t{count}; });
    const auto make = [&](int s) {
        SetupSlice<Setup>& part = parts[static_cast<std::size_t>(s)];
        split.for_each_part(s, [&](std::size_t, std::uint32_t b, std::uint32_t e) { setup(b, e, part.setups); });
        part.bin(band_count_);
    };
    if (in_order) make(0);
    else run_slices(pool_, [&](int, int s) { make(s); });

    FragmentOps ops = fragment_ops_of(st, scene_.buffers);
    ops.program = fragment_program_of(st.fragment, scene_.buffers);
    const bool depth_test = st.depth_test && scene_.buffers.depth_bits > 0;
    pool_.run([&](int w) {
        for (int band = w; band < band_count_; band += workers_) {
            const RowBand rows = RowBand::of(band);
            for (int p = 0; p < slices; ++p) {
                const SetupSlice<Setup>& part = parts[static_cast<std::size_t>(p)];
                for (std::uint32_t k : part.bins[static_cast<std::size_t>(band)]) {
                    const Setup& s = part.setups[k];
                    const int lo = std::max(s.row_lo, rows.begin), hi = std::min(s.row_hi, rows.end - 1);
                    for (int j = lo; j <= hi; ++j) row(s, j, ops, depth_test);
                }
            }
        }
    });
}

// Lights the vertices [begin, end) once, in slices, into the frame's lit arrays.
void Frame::light_primitive_vertices(PrimitivePlan& plan, std::uint32_t begin, std::uint32_t end) {
    if (plan.per_pixel || !plan.lighting || begin >= end) return;
    const RunSlices split(1, workers_, [&](std::size_t) { return std::uint64_t{end - begin}; });
    glm::vec4* lit0 = arrays_.lit[0].data();
    glm::vec4* lit1 = arrays_.lit[1].data();
    run_slices(pool_, [&](int, int s) {
        split.for_each_part(s, [&](std::size_t, std::uint32_t b, std::uint32_t e) {
            light_vertices(scene_, plan, begin + b, begin + e, lit0, lit1);
        });
    });
    plan.lit[0] = lit0;
    plan.lit[1] = lit1;
}

namespace {

/// The vertices indices idx[0..n) use, as [begin, end) (empty when none is valid).
void index_span(const std::uint32_t* idx, std::size_t n, std::uint32_t vcount, SimdKernels kernels,
                std::uint32_t& begin, std::uint32_t& end) {
    VertexRange range;
    widen_index_range(idx, n, vcount, kernels, range);
    begin = range.lo;
    end = range.lo > range.hi ? range.lo : range.hi + 1;
}

}  // namespace

void Frame::draw_line_setups(const PrimitivePlan& plan, std::uint32_t count, bool in_order,
                             const std::function<void(std::uint32_t, std::uint32_t, std::vector<LineSetup>&)>& setup) {
    draw_sliced<LineSetup>(arrays_.line_slices, count, in_order, *plan.state, setup,
                           [&](const LineSetup& s, int j, const FragmentOps& ops, bool depth_test) {
                               int lo, hi;
                               line_row_span(s, j, lo, hi);
                               for (int i = lo; i <= hi; ++i) {
                                   const int m = s.x_major ? i : j;
                                   write_fragment(fb_, ops, depth_test, i, j, s.depth_at(m),
                                                  line_fragment_color(s, plan, m), s.fog_at(m));
                               }
                           });
}

void Frame::draw_point_setups(const PrimitivePlan& plan, std::uint32_t count, bool in_order,
                              const std::function<void(std::uint32_t, std::uint32_t, std::vector<PointSetup>&)>& setup) {
    draw_sliced<PointSetup>(arrays_.point_slices, count, in_order, *plan.state, setup,
                            [&](const PointSetup& p, int j, const FragmentOps& ops, bool depth_test) {
                                for (int i = p.col_lo; i <= p.col_hi; ++i)
                                    write_fragment(fb_, ops, depth_test, i, j, p.z, p.color, p.fog);
                            });
}

void Frame::draw_lines(std::uint32_t index) {
    if (index >= scene_.line_batches.size()) return;
    const PrimitiveBatch& batch = scene_.line_batches[index];
    PrimitivePlan plan;
    if (!plan_primitives(scene_, batch.state, options_, plan)) return;
    if (batch.first > scene_.line_flags.size() || batch.count > scene_.line_flags.size() - batch.first ||
        scene_.line_indices.size() != 2 * scene_.line_flags.size())
        return;
    settle();
    std::uint32_t begin, end;
    index_span(scene_.line_indices.data() + 2 * std::size_t{batch.first}, 2 * std::size_t{batch.count},
               static_cast<std::uint32_t>(scene_.vertices.size()), usable_kernels(options_.kernels), begin, end);
    light_primitive_vertices(plan, begin, end);
    // The stipple count runs on from line to line: one slice keeps it.
    draw_line_setups(plan, batch.count, plan.state->line_stipple,
                     [&](std::uint32_t b, std::uint32_t e, std::vector<LineSetup>& out) {
                         setup_line_batch(scene_, batch, plan, out, nullptr, b, e);
                     });
}

void Frame::draw_points(std::uint32_t index) {
    if (index >= scene_.point_batches.size()) return;
    const PrimitiveBatch& batch = scene_.point_batches[index];
    PrimitivePlan plan;
    if (!plan_primitives(scene_, batch.state, options_, plan)) return;
    if (batch.first > scene_.point_indices.size() || batch.count > scene_.point_indices.size() - batch.first) return;
    settle();
    std::uint32_t begin, end;
    index_span(scene_.point_indices.data() + batch.first, batch.count,
               static_cast<std::uint32_t>(scene_.vertices.size()), usable_kernels(options_.kernels), begin, end);
    light_primitive_vertices(plan, begin, end);
    draw_point_setups(plan, batch.count, false, [&](std::uint32_t b, std::uint32_t e, std::vector<PointSetup>& out) {
        setup_point_batch(scene_, batch, plan, out, nullptr, b, e);
    });
}

void Frame::draw_unfilled(const BatchPlan& tri_plan) {
    PrimitivePlan plan;
    if (!plan_primitives(scene_, tri_plan.batch->state, options_, plan)) return;
    settle();
    light_primitive_vertices(plan, tri_plan.vertex_begin, tri_plan.vertex_end);
    const std::uint32_t triangles = tri_plan.batch->index_count / 3;
    // Each slice's set-ups go to its own vectors; the other kind is dropped.
    draw_line_setups(plan, triangles, false, [&](std::uint32_t b, std::uint32_t e, std::vector<LineSetup>& out) {
        std::vector<PointSetup> points;
        setup_unfilled_batch(scene_, tri_plan, plan, out, points, nullptr, b, e);
    });
    if (tri_plan.state->polygon_mode_front != PolygonMode::point && tri_plan.state->polygon_mode_back != PolygonMode::point)
        return;
    draw_point_setups(plan, triangles, false, [&](std::uint32_t b, std::uint32_t e, std::vector<PointSetup>& out) {
        std::vector<LineSetup> lines;
        setup_unfilled_batch(scene_, tri_plan, plan, lines, out, nullptr, b, e);
    });
}

}  // namespace glim::render
