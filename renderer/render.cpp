#include "renderer/render.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>

#include "renderer/fragment_ops.hpp"
#include "renderer/frame.hpp"
#include "renderer/batch_plan.hpp"
#include "renderer/shaders.hpp"
#include "renderer/thread_pool.hpp"

namespace glim::render {

namespace {

/// Guard band around the scissor rectangle, in pixels: side clipping only
/// happens beyond it, and it bounds window coordinates for the fixed-point
/// edge functions (|X| < 2^23 in 8-bit sub-pixel units).
constexpr float guard_band_pixels = 4096.0f;

}  // namespace

void widen_index_range(const std::uint32_t* idx, std::size_t n, std::uint32_t vcount, SimdKernels kernels,
                       VertexRange& range) {
    const auto index_range = kernels == SimdKernels::sse2 ? &index_range_baseline : &index_range_avx2;
    index_range(idx, n, vcount, range.lo, range.hi);
}

void widen_vertex_range(const Scene& scene, const DrawBatch& batch, std::uint32_t first, std::uint32_t last,
                        SimdKernels kernels, VertexRange& range) {
    if (first >= last) return;
    const std::uint32_t vcount = static_cast<std::uint32_t>(scene.vertices.size());
    widen_index_range(scene.indices.data() + batch.first_index + 3 * std::size_t{first}, 3 * std::size_t{last - first},
                      vcount, kernels, range);
    if (const std::uint32_t* provoking = batch_provoking(scene, batch))
        widen_index_range(provoking + first, last - first, vcount, kernels, range);
}

bool plan_window(const Scene& scene, const RenderState& st, Scissor& scissor, ViewportTransform& xf) {
    const Viewport& vp = st.viewport;
    if (vp.width <= 0 || vp.height <= 0) return false;
    scissor.x0 = std::max(vp.x, 0);
    scissor.y0 = std::max(vp.y, 0);
    scissor.x1 = static_cast<int>(std::min<long long>(static_cast<long long>(vp.x) + vp.width, scene.width) - 1);
    scissor.y1 = static_cast<int>(std::min<long long>(static_cast<long long>(vp.y) + vp.height, scene.height) - 1);
    if (st.fragment.scissor_test) {
        // glScissor: the pixels drawn are also those of the scissor box.
        const Viewport& box = st.fragment.scissor_box;
        scissor.x0 = std::max(scissor.x0, box.x);
        scissor.y0 = std::max(scissor.y0, box.y);
        scissor.x1 = static_cast<int>(std::min<long long>(scissor.x1, static_cast<long long>(box.x) + box.width - 1));
        scissor.y1 = static_cast<int>(std::min<long long>(scissor.y1, static_cast<long long>(box.y) + box.height - 1));
    }
    if (scissor.x0 > scissor.x1 || scissor.y0 > scissor.y1) return false;

    xf.sx = static_cast<float>(vp.width) * 0.5f;
    xf.tx = static_cast<float>(vp.x) + xf.sx;
    xf.sy = static_cast<float>(vp.height) * 0.5f;
    xf.ty = static_cast<float>(vp.y) + xf.sy;
    const float n = std::clamp(st.depth_near, 0.0f, 1.0f), f = std::clamp(st.depth_far, 0.0f, 1.0f);
    xf.sz = (f - n) * 0.5f;
    xf.tz = (f + n) * 0.5f;
    return true;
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

    if (!plan_window(scene, st, plan.scissor, plan.viewport)) return false;
    const ViewportTransform& xf = plan.viewport;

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
    cp.count = ClipPlanes::view_count + user_clip_planes(st, cp.plane + ClipPlanes::view_count);

    plan.depth_test = st.depth_test && scene.buffers.depth_bits > 0;
    plan.ops = fragment_ops_of(st, scene.buffers);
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

bool vertex_data_consistent(const Scene& scene) {
    const std::size_t n = scene.vertices.position_eye.size();
    return scene.vertices.normal_eye.size() == n && scene.vertices.color.size() == n;
}

bool uses_stencil(const Scene& scene) {
    if (scene.buffers.stencil_bits <= 0) return false;
    return std::any_of(scene.states.begin(), scene.states.end(), [](const RenderState& s) { return s.fragment.stencil_test; }) ||
           std::any_of(scene.clears.begin(), scene.clears.end(), [](const ClearOp& c) { return c.stencil; });
}
bool uses_accum(const Scene& scene) {
    if (scene.buffers.accum_bits <= 0) return false;
    return !scene.accum_ops.empty() ||
           std::any_of(scene.clears.begin(), scene.clears.end(), [](const ClearOp& c) { return c.accum; });
}

/// Gives `fb` the scene's size and GL's initial contents (colour 0, depth 1,
/// stencil 0, accumulation 0), reusing its storage when the size already
/// matches; the stencil and accumulation planes only when the scene uses them.
void prepare_framebuffer(const Scene& scene, Framebuffer& fb) {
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
                                      clears_every_color(scene.clears[scene.commands.front().index], fb) &&
                                      scene.clears[scene.commands.front().index].depth &&
                                      !scene.clears[scene.commands.front().index].scissor_test &&
                                      scene.clears[scene.commands.front().index].depth_write;
        if (!first_clears_all) {
            std::fill(fb.color.begin(), fb.color.end(), RGBA8{});
            std::fill(fb.depth.begin(), fb.depth.end(), 1.0f);
        }
    }
    if (uses_stencil(scene)) fb.stencil.assign(fb.color.size(), 0);
    else fb.stencil.clear();
    if (uses_accum(scene)) fb.accum.assign(4 * fb.color.size(), 0);
    else fb.accum.clear();
}

}  // namespace

Framebuffer render(const Scene& scene, const RenderOptions& options, RenderStats* stats) {
    Framebuffer fb(scene.width, scene.height);
    render_into(scene, fb, options, stats);
    return fb;
}

void render_into(const Scene& scene, Framebuffer& fb, const RenderOptions& options, RenderStats* stats) {
    prepare_framebuffer(scene, fb);
    if (fb.width == 0 || fb.height == 0 || !vertex_data_consistent(scene)) {
        if (stats) *stats = RenderStats{};
        return;
    }
    Frame frame(scene, fb, options, stats);
    for (const Command& cmd : scene.commands) {
        switch (cmd.kind) {
            case Command::Kind::clear:
                if (cmd.index < scene.clears.size()) frame.clear(scene.clears[cmd.index]);
                break;
            case Command::Kind::draw: frame.draw(cmd.index); break;
            case Command::Kind::lines: frame.draw_lines(cmd.index); break;
            case Command::Kind::points: frame.draw_points(cmd.index); break;
            case Command::Kind::accum: frame.accum(cmd.index); break;
        }
    }
    const RenderStats counts = frame.finish();
    if (stats) *stats = counts;
    // A surface without alpha bits reads back alpha 1, as glReadPixels gives it.
    if (!scene.buffers.alpha)
        for (RGBA8& c : fb.color) c.a = 255;
}

}  // namespace glim::render
