// The vertex stage and the triangle loop, instantiated per shading model and
// lighting feature set; select_stages() picks the instances for a batch.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <utility>

#include "renderer/batch_plan.hpp"
#include "renderer/fragment_raster.hpp"
#include "renderer/position_lanes.hpp"
#include "renderer/primitive_assembly.hpp"
#include "renderer/raster_small.hpp"
#include "renderer/shaders.hpp"
#include "renderer/textured_shader.hpp"

namespace glim::render {

namespace {

/// Clip position, outcode and window position of every vertex in range
/// (16 at a time where the kernels have them: position_lanes); with
/// `UnlitColors` also the clamped vertex colours (lighting off).
template <bool UnlitColors>
void position_stage(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, std::uint32_t begin,
                    std::uint32_t end) {
    const RenderState& state = *plan.state;
    const VertexArrays& va = scene.vertices;
    if (!position_lanes(plan, scene, arrays, begin, end)) {
        for (std::uint32_t v = begin; v < end; ++v) {
            PostVertex& pv = arrays.post[v];
            pv.clip = state.clip_from_eye * va.position_eye[v];
            pv.outcode = outcode(plan.planes, pv.clip);
            if (pv.outcode == 0) {
                if (to_window(pv.clip, plan.viewport, pv.x, pv.y, pv.z, pv.oow)) {
                    pv.X = snap(pv.x);
                    pv.Y = snap(pv.y);
                } else {
                    pv.outcode = 1u << 6;  // w == 0: only the clipper may use it (and drops it)
                }
            }
        }
    }
    for (std::uint32_t v = begin; v < end; ++v) {
        if constexpr (UnlitColors) arrays.lit[0][v] = arrays.lit[1][v] = unlit_color(va.color[v]);
        if (arrays.needed) arrays.needed[v].store(0, std::memory_order_relaxed);
    }
}

/// Lights the vertices ids[0..count) (count <= W) as lanes; unused lanes
/// repeat the first.
template <unsigned F, int W>
void light_vertex_lanes(const LightingContext& lc, const Scene& scene, FrameArrays& arrays, const std::uint32_t* ids,
                        int count) {
    const VertexArrays& va = scene.vertices;
    float in[10][W];
    for (int lane = 0; lane < W; ++lane) {
        const std::uint32_t v = ids[lane < count ? lane : 0];
        const glm::vec3 p = eye_point(va.position_eye[v]);
        const glm::vec3& n = va.normal_eye[v];
        const glm::vec4& c = va.color[v];
        const float values[10] = {p.x, p.y, p.z, n.x, n.y, n.z, c.r, c.g, c.b, c.a};
        for (int k = 0; k < 10; ++k) in[k][lane] = values[k];
    }
    auto load = [&](int k) {
        simd::F<W> r;
        std::memcpy(&r, in[k], sizeof r);
        return r;
    };
    const simd::Vec3<W> p{load(0), load(1), load(2)};
    const simd::Vec3<W> n{load(3), load(4), load(5)};
    const Color4<W> c{{load(6), load(7), load(8)}, load(9)};
    auto store = [&](const Color4<W>& lit, HugeVector<glm::vec4>& out) {
        for (int lane = 0; lane < count; ++lane)
            out[ids[lane]] = glm::vec4(lit.rgb.x[lane], lit.rgb.y[lane], lit.rgb.z[lane], lit.a[lane]);
    };
    const Color4<W> front = light_lanes<F, W>(lc, 0, p, n, c);
    store(front, arrays.lit[0]);
    store(lc.two_side ? light_lanes<F, W>(lc, 1, p, -n, c) : front, arrays.lit[1]);
}

/// Gouraud/flat vertex lighting of both faces, only for the vertices of
/// triangles that can produce a fragment (bin_stage marks them): culled, clipped-away
/// and sub-pixel geometry costs only its rejection. W vertices at a time.
template <unsigned F, int W>
void lighting_stage(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, std::uint32_t begin,
                    std::uint32_t end) {
    const LightingContext& lc = plan.lighting_context;
    std::uint32_t ids[W];
    int count = 0;
    for (std::uint32_t v = begin; v < end; ++v) {
        if (arrays.needed[v].load(std::memory_order_relaxed) == 0) continue;
        ids[count++] = v;
        if (count == W) {
            light_vertex_lanes<F, W>(lc, scene, arrays, ids, count);
            count = 0;
        }
    }
    if (count > 0) light_vertex_lanes<F, W>(lc, scene, arrays, ids, count);
}

// The stages' entry points per instruction set. flatten inlines every call
// (lighting, setup, rasterization), so an AVX2 entry point compiles all of
// its code for AVX2 with 8 lanes, and no function shared with the baseline
// entry points is ever compiled for AVX2. No FMA: products and sums stay
// separately rounded, so both compute the same bits.
template <unsigned F>
[[GLIM_FLATTEN]] void lighting_stage_baseline(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays,
                                              std::uint32_t begin, std::uint32_t end) {
    lighting_stage<F, 4>(plan, scene, arrays, begin, end);
}
template <unsigned F>
[[GLIM_TARGET_AVX2, GLIM_FLATTEN]] void lighting_stage_avx2(const BatchPlan& plan, const Scene& scene,
                                                              FrameArrays& arrays, std::uint32_t begin,
                                                              std::uint32_t end) {
    lighting_stage<F, 8>(plan, scene, arrays, begin, end);
}
template <unsigned F>
[[GLIM_TARGET_AVX512, GLIM_FLATTEN]] void lighting_stage_avx512(const BatchPlan& plan, const Scene& scene,
                                                                  FrameArrays& arrays, std::uint32_t begin,
                                                                  std::uint32_t end) {
    lighting_stage<F, 16>(plan, scene, arrays, begin, end);
}

template <class Shader, bool DepthTest, int W>
void setup_and_raster(const SetupVertex<Shader::varyings>& a, const SetupVertex<Shader::varyings>& b,
                      const SetupVertex<Shader::varyings>& c, std::int64_t area, const BatchPlan& plan,
                      const Shader& shader, DrawContext& ctx) {
    TriSetup<Shader::varyings> t;
    if (!setup_triangle(a, b, c, area, plan.scissor, t)) return;
    if constexpr (requires { Shader::per_fragment; }) {
        const FragmentState& f = plan.state->fragment;
        if (f.offset_fill)
            t.z.base += polygon_offset(f.offset_factor, f.offset_units, t.z.dx, t.z.dy, ctx.scene->buffers.depth_bits);
        if constexpr (requires { decltype(shader.base)::needs_position; }) {
            // Textured: each fragment's level of detail needs its position and the triangle.
            raster_triangle_fragments<Shader, DepthTest>(t, shader, ctx.target, ctx.band, ctx.counters);
        } else {
            if (!lanes_serve(ctx.target.ops.program))
                raster_triangle_fragments<Shader, DepthTest>(t, shader, ctx.target, ctx.band, ctx.counters);
            else if (t.small && t.col_hi - t.col_lo < 2 * W)
                raster_small_triangle<Shader, DepthTest, W>(t, shader, ctx.target, ctx.band, ctx.counters);
            else
                raster_span_triangle<Shader, DepthTest, W>(t, shader, ctx.target, ctx.band, ctx.counters);
        }
    } else {
        if constexpr (Shader::deferred) {
            if (t.small && plan.deferred_small) {
                const std::uint32_t id = push_deferred(*ctx.target.deferred, shader, t);
                raster_deferred_small_triangle(plan.deferred_small, small_triangle_from(t), id, ctx.target, ctx.band,
                                               DepthTest, ctx.counters);
                return;
            }
        }
        if (t.small && t.col_hi - t.col_lo < 2 * W)
            raster_small_triangle<Shader, DepthTest, W>(t, shader, ctx.target, ctx.band, ctx.counters);
        else
            raster_span_triangle<Shader, DepthTest, W>(t, shader, ctx.target, ctx.band, ctx.counters);
    }
}

template <class Shader, bool DepthTest, int W>
void draw_batch(const BatchPlan& plan, DrawContext& ctx, const BinnedTriangle* binned, std::size_t count) {
    constexpr int N = Shader::varyings;
    const Scene& scene = *ctx.scene;
    const FrameArrays& arrays = *ctx.arrays;
    Shader shader(plan, scene, arrays);
    const std::uint32_t* indices = scene.indices.data() + plan.batch->first_index;
    const std::uint32_t* provoking = batch_provoking(scene, *plan.batch);
    const std::uint32_t vcount = static_cast<std::uint32_t>(scene.vertices.size());
    const PostVertex* post = arrays.post.data();
    const Scissor& sc = plan.scissor;

    // Deferred small triangles (plan.deferred_run): set up 16 at a time,
    // and walked a run of consecutive small ones at a time, with the
    // records' shading of either face made once.
    [[maybe_unused]] SmallLanes lanes;
    [[maybe_unused]] DeferredHeader faces[2]{};
    [[maybe_unused]] int lane_count = 0;
    const bool runs = Shader::deferred && plan.deferred_run != nullptr;
    if constexpr (Shader::deferred) {
        if (runs) {
            for (int f = 0; f < 2; ++f) {
                shader.begin_triangle(0, f);
                shader.defer_header(0.0f, 0.0f, faces[f]);
            }
        }
    }
    for (std::size_t entry = 0; entry < count; ++entry) {
        if constexpr (Shader::deferred) {
            if (runs) {
                const int lane = static_cast<int>(entry % small_setup_lanes);
                if (lane == 0) {
                    lane_count = static_cast<int>(std::min<std::size_t>(small_setup_lanes, count - entry));
                    plan.small_setup(post, indices, binned + entry, lane_count, plan.scissor, lanes);
                    // The next set-up's vertices, fetched while this one's
                    // triangles are walked, since the other worker's vertex
                    // stage may have written them and the gathers would
                    // otherwise wait on memory.
                    const std::size_t next_end = std::min<std::size_t>(count, entry + 2 * small_setup_lanes);
                    for (std::size_t e = entry + small_setup_lanes; e < next_end; ++e) {
                        const std::uint32_t* next = indices + 3 * static_cast<std::size_t>(binned[e].triangle);
                        for (int j = 0; j < 3; ++j) __builtin_prefetch(&post[next[j]].x);
                    }
                }
                if (lanes.kind[lane] == SmallSetup::empty) continue;
                if (lanes.kind[lane] == SmallSetup::small) {
                    int last = lane + 1;
                    while (last < lane_count && lanes.kind[last] == SmallSetup::small) ++last;
                    plan.deferred_run(lanes, lane, last, faces, sizeof(typename Shader::Record), ctx.target,
                                      ctx.band, DepthTest, ctx.counters);
                    entry += static_cast<std::size_t>(last - lane - 1);
                    continue;
                }
            }
        }
        const BinnedTriangle& bt = binned[entry];
        const std::uint32_t t = bt.triangle;
        const std::uint32_t* idx = indices + 3 * static_cast<std::size_t>(t);
        const std::uint32_t i0 = idx[0], i1 = idx[1], i2 = idx[2];
        std::uint32_t provoking_vertex = i2;
        if (provoking != nullptr && provoking[t] < vcount) provoking_vertex = provoking[t];
        const PostVertex& A = post[i0];
        const PostVertex& B = post[i1];
        const PostVertex& C = post[i2];
        const bool back = (bt.flags & BinnedTriangle::back) != 0;

        if ((bt.flags & BinnedTriangle::clipped) == 0) {
            shader.begin_triangle(provoking_vertex, back ? 1 : 0);
            if constexpr (Shader::deferred) {
                // Coverage and depth only; the record keeps the vertices.
                const DeferredByVertices<Shader> by_vertices{
                    &shader, {{i0, i1, i2}, {A.x, B.x, C.x}, {A.y, B.y, C.y}, {A.oow, B.oow, C.oow}}};
                SetupVertex<0> sa, sb, scv;
                make_setup_vertex(A, nullptr, sa);
                make_setup_vertex(B, nullptr, sb);
                make_setup_vertex(C, nullptr, scv);
                setup_and_raster<DeferredByVertices<Shader>, DepthTest, W>(sa, sb, scv, bt.area, plan, by_vertices,
                                                                            ctx);
                continue;
            }
            SetupVertex<N> sa, sb, scv;
            float var[N > 0 ? N : 1];
            shader.load(i0, var);
            make_setup_vertex(A, var, sa);
            shader.load(i1, var);
            make_setup_vertex(B, var, sb);
            shader.load(i2, var);
            make_setup_vertex(C, var, scv);
            setup_and_raster<Shader, DepthTest, W>(sa, sb, scv, bt.area, plan, shader, ctx);
            continue;
        }

        // Needs clipping: every worker clips (rare), each rasterizes its rows.
        const bool ccw = (bt.flags & BinnedTriangle::ccw) != 0;
        shader.begin_triangle(provoking_vertex, back ? 1 : 0);

        ClipVertex<N> buf_a[max_clipped_vertices + 1], buf_b[max_clipped_vertices + 1];
        buf_a[0].clip = A.clip;
        buf_a[1].clip = B.clip;
        buf_a[2].clip = C.clip;
        shader.load(i0, buf_a[0].var);
        shader.load(i1, buf_a[1].var);
        shader.load(i2, buf_a[2].var);
        assemble_clipped<N>(plan, A.outcode | B.outcode | C.outcode, buf_a, buf_b, ccw,
                            [&](const SetupVertex<N>& a, const SetupVertex<N>& b, const SetupVertex<N>& c,
                                std::int64_t area) {
                                int lo, hi;
                                snapped_row_range(a.Y, b.Y, c.Y, lo, hi);
                                if (!ctx.band.touches(std::max(lo, sc.y0), std::min(hi, sc.y1))) return;
                                setup_and_raster<Shader, DepthTest, W>(a, b, c, area, plan, shader, ctx);
                            });
    }
}

template <class Shader, bool DepthTest>
[[GLIM_FLATTEN]] void draw_batch_baseline(const BatchPlan& plan, DrawContext& ctx, const BinnedTriangle* binned,
                                          std::size_t count) {
    draw_batch<Shader, DepthTest, 4>(plan, ctx, binned, count);
}
template <class Shader, bool DepthTest>
[[GLIM_TARGET_AVX2, GLIM_FLATTEN]] void draw_batch_avx2(const BatchPlan& plan, DrawContext& ctx,
                                                          const BinnedTriangle* binned, std::size_t count) {
    draw_batch<Shader, DepthTest, 8>(plan, ctx, binned, count);
}

/// The draw function for a shader; Shader<4> and Shader<8> are its two widths.
template <template <int> class Shader>
DrawFn pick_draw(bool depth_test, bool avx2) {
    if (avx2) return depth_test ? &draw_batch_avx2<Shader<8>, true> : &draw_batch_avx2<Shader<8>, false>;
    return depth_test ? &draw_batch_baseline<Shader<4>, true> : &draw_batch_baseline<Shader<4>, false>;
}
template <int>
using Flat = FlatShader;
template <int>
using Gouraud = GouraudShader;
template <unsigned F, bool HasColor>
struct Phong {
    template <int W>
    using Shader = PhongShader<F, HasColor, W>;
};

/// The fragment path's draw functions (fragment_raster.hpp): Base<4> and Base<8> are its two widths.
template <template <int> class Base>
DrawFn pick_fragment_draw(bool depth_test, bool avx2) {
    if (avx2)
        return depth_test ? &draw_batch_avx2<FragmentShader<Base<8>>, true> : &draw_batch_avx2<FragmentShader<Base<8>>, false>;
    return depth_test ? &draw_batch_baseline<FragmentShader<Base<4>>, true>
                      : &draw_batch_baseline<FragmentShader<Base<4>>, false>;
}

/// Textured batches' draw functions (textured_shader.hpp): one fragment at a time.
template <class Base>
DrawFn pick_textured_draw(bool depth_test) {
    using S = FragmentShader<TexturedShader<Base>>;
    return depth_test ? &draw_batch_baseline<S, true> : &draw_batch_baseline<S, false>;
}

// Tables over the specialised feature bits (lf_all).
template <unsigned... Fs>
constexpr std::array<VertexStageFn, sizeof...(Fs)> lighting_table(std::integer_sequence<unsigned, Fs...>,
                                                                  SimdKernels kernels) {
    if (kernels == SimdKernels::avx512) return {&lighting_stage_avx512<Fs>...};
    if (kernels == SimdKernels::avx2) return {&lighting_stage_avx2<Fs>...};
    return {&lighting_stage_baseline<Fs>...};
}
template <bool HasColor, unsigned... Fs>
constexpr std::array<DrawFn, sizeof...(Fs)> phong_table(std::integer_sequence<unsigned, Fs...>, bool depth,
                                                        bool avx2) {
    return {pick_draw<Phong<Fs, HasColor>::template Shader>(depth, avx2)...};
}

/// Smallest and largest of the values below `limit` in v[0..n), W at a time
/// (the serial part of planning a batch: one pass over its indices).
template <int W>
void index_range(const std::uint32_t* v, std::size_t n, std::uint32_t limit, std::uint32_t& lo, std::uint32_t& hi) {
    using U = simd::U<W>;
    U lo_lanes = U{} + UINT32_MAX, hi_lanes = U{};
    std::size_t i = 0;
    for (; i + W <= n; i += W) {
        U x;
        std::memcpy(&x, v + i, sizeof x);
        const simd::I<W> valid = x < limit;
        lo_lanes = simd::select<W>(valid & (x < lo_lanes), x, lo_lanes);
        hi_lanes = simd::select<W>(valid & (x > hi_lanes), x, hi_lanes);
    }
    for (int k = 0; k < W; ++k) {
        lo = std::min(lo, lo_lanes[k]);
        hi = std::max(hi, hi_lanes[k]);
    }
    for (; i < n; ++i) {
        if (v[i] >= limit) continue;
        lo = std::min(lo, v[i]);
        hi = std::max(hi, v[i]);
    }
}

}  // namespace

[[GLIM_FLATTEN]] void index_range_baseline(const std::uint32_t* v, std::size_t n, std::uint32_t limit,
                                           std::uint32_t& lo, std::uint32_t& hi) {
    index_range<4>(v, n, limit, lo, hi);
}
[[GLIM_TARGET_AVX2, GLIM_FLATTEN]] void index_range_avx2(const std::uint32_t* v, std::size_t n,
                                                           std::uint32_t limit, std::uint32_t& lo,
                                                           std::uint32_t& hi) {
    index_range<8>(v, n, limit, lo, hi);
}

bool cpu_has_avx2() {
#if defined(__x86_64__) || defined(__i386__)
    static const bool has = __builtin_cpu_supports("avx2");
    return has;
#else
    return false;
#endif
}

bool cpu_has_avx512() {
#if defined(__x86_64__) || defined(__i386__)
    // libgcc's check includes the OS saving the ZMM state (XCR0).
    static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                            __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
    return has;
#else
    return false;
#endif
}

bool cpu_prefers_512bit_vectors() {
#if defined(__x86_64__) || defined(__i386__)
    static const bool prefers = cpu_has_avx512() && __builtin_cpu_is("amd");
    return prefers;
#else
    return false;
#endif
}

SimdKernels usable_kernels(SimdKernels requested) {
    const SimdKernels widest =
        cpu_has_avx512() ? SimdKernels::avx512 : cpu_has_avx2() ? SimdKernels::avx2 : SimdKernels::sse2;
    return requested == SimdKernels::best ? widest : std::min(requested, widest);
}

void select_stages(BatchPlan& plan) {
    // AVX-512 widens the lighting and has its own walk of deferred small
    // triangles; the rest of rasterization stays 8 lanes there.
    const bool avx2 = plan.kernels != SimdKernels::sse2;
    const unsigned f = plan.lighting ? (plan.lighting_context.features & lf_all) : 0;
    constexpr auto features = std::make_integer_sequence<unsigned, lf_all + 1>{};
    const bool phong = plan.shading == ShadeModel::phong && plan.lighting;
    plan.lighting_stage = nullptr;
    // Textured batches take the fragment path too (textured_shader.hpp), each base
    // shader wrapped by the texture lookup.
    const bool textured = plan.state->texture_unit.texture >= 0;
    plan.deferred = phong && !plan.ops.general && !textured;
    if (textured) {
        plan.vertex_stage = plan.lighting ? &position_stage<false> : &position_stage<true>;
        if (phong) {
            plan.draw = plan.lighting_context.color_material
                            ? pick_textured_draw<PhongShader<lf_all, true>>(plan.depth_test)
                            : pick_textured_draw<PhongShader<lf_all, false>>(plan.depth_test);
            return;
        }
        if (plan.lighting) plan.lighting_stage = lighting_table(features, plan.kernels)[f];
        plan.draw = plan.shading == ShadeModel::flat ? pick_textured_draw<FlatShader>(plan.depth_test)
                                                     : pick_textured_draw<GouraudShader>(plan.depth_test);
        return;
    }
    if (plan.ops.general) {
        plan.vertex_stage = plan.lighting ? &position_stage<false> : &position_stage<true>;
        if (phong) {
            plan.draw = plan.lighting_context.color_material
                            ? pick_fragment_draw<Phong<lf_all, true>::template Shader>(plan.depth_test, avx2)
                            : pick_fragment_draw<Phong<lf_all, false>::template Shader>(plan.depth_test, avx2);
            return;
        }
        if (plan.lighting) plan.lighting_stage = lighting_table(features, plan.kernels)[f];
        plan.draw = plan.shading == ShadeModel::flat ? pick_fragment_draw<Flat>(plan.depth_test, avx2)
                                                     : pick_fragment_draw<Gouraud>(plan.depth_test, avx2);
        return;
    }
    if (phong) {
        plan.vertex_stage = &position_stage<false>;
        const bool has_color = plan.lighting_context.color_material;
        plan.draw = has_color ? phong_table<true>(features, plan.depth_test, avx2)[f]
                              : phong_table<false>(features, plan.depth_test, avx2)[f];
        plan.deferred_small = deferred_small_walk(plan.kernels);
        plan.deferred_run = deferred_run_walk(plan.kernels);
        plan.small_setup = plan.deferred_run ? small_setup_batch(plan.kernels) : nullptr;
        if (!plan.small_setup) plan.deferred_run = nullptr;
        return;
    }
    if (plan.lighting) {
        plan.vertex_stage = &position_stage<false>;
        plan.lighting_stage = lighting_table(features, plan.kernels)[f];
    } else {
        plan.vertex_stage = &position_stage<true>;
    }
    plan.draw = plan.shading == ShadeModel::flat ? pick_draw<Flat>(plan.depth_test, avx2)
                                                 : pick_draw<Gouraud>(plan.depth_test, avx2);
}

}  // namespace glim::render
