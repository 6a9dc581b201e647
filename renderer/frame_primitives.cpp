// Frame::draw_lines and draw_points: a batch of points or lines is set up in
// order, then drawn band by band like triangles, each band by one worker, so
// that every pixel sees the primitives in the script's order whatever the
// thread count.
#include <algorithm>

#include "renderer/fragment_ops.hpp"
#include "renderer/frame.hpp"
#include "renderer/primitive_pass.hpp"
#include "renderer/raster.hpp"

namespace glim::render {

namespace {

/// The fragment operations (fragment_ops.hpp) and the colour write of one
/// fragment of a point or line.
inline void write_fragment(Framebuffer& fb, const FragmentOps& ops, bool depth_test, int x, int y, float z,
                           const glm::vec4& color) {
    const std::size_t i = fb.index(x, y);
    if (depth_test) {
        if (!depth_passes(ops.depth_func, z, fb.depth[i])) return;
        if (ops.depth_write) fb.depth[i] = z;
    }
    fb.color[i] = RGBA8{unorm8_from_float(color.r), unorm8_from_float(color.g), unorm8_from_float(color.b),
                        unorm8_from_float(color.a)};
}

}  // namespace

void Frame::settle() {
    flush_run(true);
    clear_now();
    resolve();
}

template <class Setup, class RowFn>
void Frame::draw_setups(const std::vector<Setup>& setups, const RenderState& st, RowFn&& row) {
    if (setups.empty()) return;
    const FragmentOps ops = fragment_ops_of(st);
    pool_.run([&](int w) {
        for (int band = w; band < band_count_; band += workers_) {
            const RowBand rows = RowBand::of(band);
            for (const Setup& s : setups) {
                const int lo = std::max(s.row_lo, rows.begin), hi = std::min(s.row_hi, rows.end - 1);
                for (int j = lo; j <= hi; ++j) row(s, j, ops, st.depth_test);
            }
        }
    });
}

void Frame::draw_lines(std::uint32_t index) {
    if (index >= scene_.line_batches.size()) return;
    const PrimitiveBatch& batch = scene_.line_batches[index];
    PrimitivePlan plan;
    if (!plan_primitives(scene_, batch.state, options_, plan)) return;
    settle();
    std::vector<LineSetup> setups;
    setup_line_batch(scene_, batch, plan, setups);
    draw_line_setups(setups, plan);
}

void Frame::draw_line_setups(const std::vector<LineSetup>& setups, const PrimitivePlan& plan) {
    draw_setups(setups, *plan.state, [&](const LineSetup& s, int j, const FragmentOps& ops, bool depth_test) {
        int lo, hi;
        line_row_span(s, j, lo, hi);
        for (int i = lo; i <= hi; ++i) {
            const int m = s.x_major ? i : j;
            write_fragment(fb_, ops, depth_test, i, j, s.depth_at(m), line_fragment_color(s, plan, m));
        }
    });
}

void Frame::draw_points(std::uint32_t index) {
    if (index >= scene_.point_batches.size()) return;
    const PrimitiveBatch& batch = scene_.point_batches[index];
    PrimitivePlan plan;
    if (!plan_primitives(scene_, batch.state, options_, plan)) return;
    settle();
    std::vector<PointSetup> setups;
    setup_point_batch(scene_, batch, plan, setups);
    draw_point_setups(setups, plan);
}

void Frame::draw_point_setups(const std::vector<PointSetup>& setups, const PrimitivePlan& plan) {
    draw_setups(setups, *plan.state, [&](const PointSetup& p, int j, const FragmentOps& ops, bool depth_test) {
        for (int i = p.col_lo; i <= p.col_hi; ++i) write_fragment(fb_, ops, depth_test, i, j, p.z, p.color);
    });
}

void Frame::draw_unfilled(const BatchPlan& tri_plan) {
    PrimitivePlan plan;
    if (!plan_primitives(scene_, tri_plan.batch->state, options_, plan)) return;
    settle();
    std::vector<LineSetup> lines;
    std::vector<PointSetup> points;
    setup_unfilled_batch(scene_, tri_plan, plan, lines, points);
    draw_line_setups(lines, plan);
    draw_point_setups(points, plan);
}

}  // namespace glim::render
