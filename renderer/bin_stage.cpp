// The bin stage: every triangle of a run classified once (rejected, drawn
// directly or clipped; facing; culling) and appended, in triangle order, to
// the bins of the bands of rows it touches. Where the CPU has AVX-512,
// sixteen triangles at a time: the lanes decide the direct ones whose
// snapped coordinates they hold exactly, and leave the others (triangles to
// clip, far coordinates) to the one-at-a-time classification, each in its
// place in the order. Binning is a fixed cost per triangle that every layer
// of overdraw pays again, which is why it runs in lanes.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>

#include "renderer/batch_plan.hpp"
#include "renderer/post_lanes.hpp"
#include "renderer/primitive_assembly.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

namespace {

/// Whether a triangle that needs no clipping can draw: within the
/// scissor's columns, not degenerate once snapped, and not culled.
inline bool direct_triangle(const BatchPlan& plan, const PostVertex& A, const PostVertex& B, const PostVertex& C,
                            bool& back, std::int64_t& area) {
    return has_column(A.X, B.X, C.X, plan.scissor.x0, plan.scissor.x1) && direct_facing(plan, A, B, C, back, area) &&
           !culled(plan, back);
}

/// Whether a triangle that needs clipping can draw: not degenerate, not culled.
inline bool clipped_triangle(const BatchPlan& plan, const PostVertex& A, const PostVertex& B, const PostVertex& C,
                             bool& ccw, bool& back) {
    return clipped_facing(plan, A.clip, B.clip, C.clip, ccw, back) && !culled(plan, back);
}

/// Rows a triangle that needs clipping can cover, within the scissor. When
/// every vertex is in front of the eye (w > 0 holds on the whole triangle),
/// its clipped pieces lie inside its projection, so the vertices' window rows
/// bound them (widened by a row for the rounding of clipped vertices);
/// otherwise the projection is unbounded and every scissor row may be hit.
inline void clipped_row_range(const BatchPlan& plan, const PostVertex& A, const PostVertex& B,
                              const PostVertex& C, int& lo, int& hi) {
    lo = plan.scissor.y0;
    hi = plan.scissor.y1;
    float x, ya, yb, yc, z, oow;
    if (!to_window(A.clip, plan.viewport, x, ya, z, oow) || !to_window(B.clip, plan.viewport, x, yb, z, oow) ||
        !to_window(C.clip, plan.viewport, x, yc, z, oow))
        return;
    const float y_min = std::min({ya, yb, yc}) - 1.0f, y_max = std::max({ya, yb, yc}) + 1.0f;
    // Compared in float before any conversion: a far vertex's row exceeds
    // int (and NaN compares false, keeping the scissor's rows).
    if (y_min > static_cast<float>(hi) || y_max < static_cast<float>(lo)) {
        hi = lo - 1;  // no row
        return;
    }
    if (y_min > static_cast<float>(lo)) lo = static_cast<int>(std::floor(y_min));
    if (y_max < static_cast<float>(hi)) hi = static_cast<int>(std::ceil(y_max));
}

/// What classifying a batch's triangles reads, and the bins it appends to.
struct BinContext {
    const BatchPlan& plan;
    const std::uint32_t* indices;    // the batch's, 3 per triangle
    const std::uint32_t* provoking;  // batch_provoking()
    std::uint32_t vertex_count;
    const PostVertex* post;
    std::atomic<std::uint8_t>* needed;  // vertices to light, or null (no marking)
    Bin* bins;                          // the source slice's, one per band
    int band_count;
    std::uint32_t run_index;
    std::uint64_t& clipped;
};

/// Flags the vertices of triangle t (one that can draw) as needed for lighting.
inline void mark_vertices(const BinContext& c, std::uint32_t t) {
    if (c.needed == nullptr) return;
    const std::uint32_t* idx = c.indices + 3 * static_cast<std::size_t>(t);
    for (int j = 0; j < 3; ++j) c.needed[idx[j]].store(1, std::memory_order_relaxed);
    if (c.provoking != nullptr && c.provoking[t] < c.vertex_count)
        c.needed[c.provoking[t]].store(1, std::memory_order_relaxed);
}

/// Appends bt to the bins of the bands that rows [lo, hi] touch.
inline void append(const BinContext& c, const BinnedTriangle& bt, int lo, int hi) {
    const int last_band = std::min(hi >> band_shift, c.band_count - 1);
    for (int band = std::max(lo, 0) >> band_shift; band <= last_band; ++band) c.bins[band].triangles.push_back(bt);
}

/// Classifies triangle t of the batch and, if it can draw, marks its
/// vertices and bins it.
inline void bin_triangle(const BinContext& c, std::uint32_t t) {
    const BatchPlan& plan = c.plan;
    const std::uint32_t* idx = c.indices + 3 * static_cast<std::size_t>(t);
    const std::uint32_t i0 = idx[0], i1 = idx[1], i2 = idx[2];
    if (i0 >= c.vertex_count || i1 >= c.vertex_count || i2 >= c.vertex_count) return;
    const PostVertex& A = c.post[i0];
    const PostVertex& B = c.post[i1];
    const PostVertex& C = c.post[i2];
    if ((A.outcode & B.outcode & C.outcode) != 0) return;  // entirely outside one plane
    BinnedTriangle bt{t, 0, c.run_index, 0};
    bool back = false;
    int lo = 0, hi = -1;
    if ((A.outcode | B.outcode | C.outcode) == 0) {
        snapped_row_range(A.Y, B.Y, C.Y, lo, hi);
        lo = std::max(lo, plan.scissor.y0);
        hi = std::min(hi, plan.scissor.y1);
        if (lo > hi) return;
        if (!direct_triangle(plan, A, B, C, back, bt.area)) return;
    } else {
        ++c.clipped;
        bool ccw;
        if (!clipped_triangle(plan, A, B, C, ccw, back)) return;
        bt.flags = BinnedTriangle::clipped | (ccw ? BinnedTriangle::ccw : 0u);
        clipped_row_range(plan, A, B, C, lo, hi);
        if (lo > hi) return;
    }
    if (back) bt.flags |= BinnedTriangle::back;
    mark_vertices(c, t);
    append(c, bt, lo, hi);
}

#if defined(GLIM_AVX512_INTRINSICS)

using namespace post_lanes;

/// Vertex j (0-2) of each of the 16 triangles whose 3 n indices start at
/// `words` (zero past them): the 48 words as three vectors, and lane k's
/// word 3 k + j picked from the first two or from the third.
[[GLIM_AVX512_INTRINSICS]] inline void load_vertex_indices(const std::uint32_t* words, int n, __m512i vertex[3]) {
    __m512i w[3];
    for (int q = 0; q < 3; ++q) {
        const int left = std::clamp(3 * n - 16 * q, 0, 16);
        w[q] = _mm512_maskz_loadu_epi32(static_cast<__mmask16>((1u << left) - 1), words + 16 * q);
    }
    const __m512i lane3 = _mm512_mullo_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                                             _mm512_set1_epi32(3));
    for (int j = 0; j < 3; ++j) {
        const __m512i word = _mm512_add_epi32(lane3, _mm512_set1_epi32(j));
        const __mmask16 in_third = _mm512_cmpge_epi32_mask(word, _mm512_set1_epi32(32));
        const __m512i first_two = _mm512_permutex2var_epi32(w[0], word, w[1]);
        vertex[j] = _mm512_mask_permutexvar_epi32(first_two, in_third, _mm512_sub_epi32(word, _mm512_set1_epi32(32)),
                                                  w[2]);
    }
}

/// 16 lanes widened to 64 bits, in two halves of 8 (for the fixed-point area's products).
struct Wide {
    __m512i lo, hi;
};
[[GLIM_AVX512_INTRINSICS]] inline Wide widen(__m512i v) {
    return {_mm512_maskz_cvtepi32_epi64(0xff, _mm512_maskz_extracti32x8_epi32(0xff, v, 0)),
            _mm512_maskz_cvtepi32_epi64(0xff, _mm512_maskz_extracti32x8_epi32(0xff, v, 1))};
}

/// The 64-bit products of 64-bit lanes that hold 32-bit values.
[[GLIM_AVX512_INTRINSICS]] inline __m512i product(__m512i a, __m512i b) { return _mm512_maskz_mul_epi32(0xff, a, b); }

/// Triangles [begin, end) of the batch, 16 at a time (vertex_count at most
/// max_gathered_vertex + 1): bin_triangle's decisions, lane by lane, with
/// the same integer and IEEE float operations, for the direct triangles
/// whose snapped coordinates lie within lane_coordinate_bound.
[[GLIM_AVX512_INTRINSICS]] void bin_lanes(const BinContext& c, std::uint32_t begin, std::uint32_t end) {
    const BatchPlan& plan = c.plan;
    const __m512i zero = _mm512_setzero_si512();
    alignas(64) std::int32_t row_lo[16], row_hi[16];
    alignas(64) std::int64_t area[16];
    for (std::uint32_t t = begin; t < end; t += 16) {
        const int n = static_cast<int>(std::min<std::uint32_t>(16, end - t));
        // Every fifth vertex two chunks ahead: a large scene's transformed
        // vertices lie beyond the core's L2, half of them written by the
        // other worker, and the gathers would otherwise wait on memory.
        if (end - t > 48) {
            const std::uint32_t* ahead = c.indices + 3 * static_cast<std::size_t>(t + 32);
            for (int w = 0; w < 48; w += 5)
                if (ahead[w] < c.vertex_count) __builtin_prefetch(&c.post[ahead[w]].x);
        }
        __m512i vertex[3];
        load_vertex_indices(c.indices + 3 * static_cast<std::size_t>(t), n, vertex);
        __mmask16 valid = static_cast<__mmask16>((1u << n) - 1);
        for (const __m512i& v : vertex)
            valid = _mm512_mask_cmplt_epu32_mask(valid, v, _mm512_set1_epi32(static_cast<int>(c.vertex_count)));
        __m512i offsets[3], outcode[3];
        for (int j = 0; j < 3; ++j) {
            offsets[j] = vertex_offsets(vertex[j]);
            outcode[j] = _mm512_mask_i32gather_epi32(zero, valid, offsets[j],
                                                     reinterpret_cast<const char*>(c.post) +
                                                         offsetof(PostVertex, outcode),
                                                     4);
        }
        const __m512i all_out = _mm512_ternarylogic_epi32(outcode[0], outcode[1], outcode[2], 0x80);  // a & b & c
        const __m512i any_out = _mm512_ternarylogic_epi32(outcode[0], outcode[1], outcode[2], 0xfe);  // a | b | c
        const __mmask16 kept = _mm512_mask_testn_epi32_mask(valid, all_out, all_out);
        const __mmask16 direct = _mm512_mask_testn_epi32_mask(kept, any_out, any_out);
        // To clip, or too far for the lanes: one at a time, in order.
        __mmask16 one_by_one = kept & ~direct;
        __mmask16 draws = 0, back = 0;
        if (direct != 0) {
            WindowLanes p[3];
            __mmask16 m = direct;
            for (int j = 0; j < 3; ++j) {
                p[j] = gather_window(direct, offsets[j], c.post);
                m = within_bound(within_bound(m, p[j].X), p[j].Y);
            }
            one_by_one |= direct & ~m;
            // snapped_row_range within the scissor's rows, and has_column.
            const __m512i Xs[3] = {p[0].X, p[1].X, p[2].X}, Ys[3] = {p[0].Y, p[1].Y, p[2].Y};
            const BoxLanes box = snapped_box_lanes(Xs, Ys, plan.scissor);
            const __m512i lo = box.row_lo, hi = box.row_hi;
            m = _mm512_mask_cmple_epi32_mask(m, lo, hi);
            m = _mm512_mask_cmple_epi32_mask(m, box.col_lo, box.col_hi);
            // direct_triangle: the float window area's sign, then culling.
            const __m512 det =
                _mm512_sub_ps(_mm512_mul_ps(_mm512_sub_ps(p[1].x, p[0].x), _mm512_sub_ps(p[2].y, p[0].y)),
                              _mm512_mul_ps(_mm512_sub_ps(p[2].x, p[0].x), _mm512_sub_ps(p[1].y, p[0].y)));
            m = _mm512_mask_cmp_ps_mask(m, det, _mm512_setzero_ps(), _CMP_NEQ_UQ);  // as det != 0: NaN passes
            const __mmask16 ccw = _mm512_mask_cmp_ps_mask(m, det, _mm512_setzero_ps(), _CMP_GT_OQ);
            back = plan.front_is_ccw ? static_cast<__mmask16>(m & ~ccw) : ccw;
            if (plan.cull_back) m &= ~back;
            if (plan.cull_front) m &= back;
            // The fixed-point area, in 64 bits: nonzero, with the float area's sign.
            const Wide dx1 = widen(_mm512_sub_epi32(p[1].X, p[0].X)), dy2 = widen(_mm512_sub_epi32(p[2].Y, p[0].Y));
            const Wide dx2 = widen(_mm512_sub_epi32(p[2].X, p[0].X)), dy1 = widen(_mm512_sub_epi32(p[1].Y, p[0].Y));
            const __m512i area_lo = _mm512_sub_epi64(product(dx1.lo, dy2.lo), product(dx2.lo, dy1.lo));
            const __m512i area_hi = _mm512_sub_epi64(product(dx1.hi, dy2.hi), product(dx2.hi, dy1.hi));
            const __mmask16 nonzero = static_cast<__mmask16>(_mm512_cmpneq_epi64_mask(area_lo, zero) |
                                                             _mm512_cmpneq_epi64_mask(area_hi, zero) << 8);
            const __mmask16 positive = static_cast<__mmask16>(_mm512_cmpgt_epi64_mask(area_lo, zero) |
                                                              _mm512_cmpgt_epi64_mask(area_hi, zero) << 8);
            draws = m & nonzero & static_cast<__mmask16>(~(positive ^ ccw));
            _mm512_store_si512(row_lo, lo);
            _mm512_store_si512(row_hi, hi);
            _mm512_store_si512(area, area_lo);
            _mm512_store_si512(area + 8, area_hi);
        }
        for (std::uint32_t todo = draws | one_by_one; todo != 0; todo &= todo - 1) {
            const int k = __builtin_ctz(todo);
            const std::uint32_t triangle = t + static_cast<std::uint32_t>(k);
            if ((one_by_one >> k) & 1u) {
                bin_triangle(c, triangle);
                continue;
            }
            mark_vertices(c, triangle);
            const BinnedTriangle bt{triangle, (back >> k) & 1u ? BinnedTriangle::back : 0u, c.run_index, area[k]};
            append(c, bt, row_lo[k], row_hi[k]);
        }
    }
}

#endif

}  // namespace

void bin_stage(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, int source, int band_count,
               std::uint32_t run_index, std::uint32_t begin, std::uint32_t end, bool mark, std::uint64_t& clipped) {
    const BinContext c{plan,
                       scene.indices.data() + plan.batch->first_index,
                       batch_provoking(scene, *plan.batch),
                       static_cast<std::uint32_t>(scene.vertices.size()),
                       arrays.post.data(),
                       mark ? arrays.needed.get() : nullptr,
                       arrays.bins.data() + static_cast<std::size_t>(source) * band_count,
                       band_count,
                       run_index,
                       clipped};
#if defined(GLIM_AVX512_INTRINSICS)
    if (plan.kernels == SimdKernels::avx512 && c.vertex_count <= max_gathered_vertex + 1)
        return bin_lanes(c, begin, end);
#endif
    for (std::uint32_t t = begin; t < end; ++t) bin_triangle(c, t);
}

}  // namespace glim::render
