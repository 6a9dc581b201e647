#include "renderer/deferred/small_setup.hpp"

#include <algorithm>
#include <climits>
#include <cstddef>

#include "renderer/batch_plan.hpp"
#include "renderer/post_lanes.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

namespace {

#if defined(GLIM_AVX512_INTRINSICS)

using namespace post_lanes;

/// The greatest triangle whose vertex indices a 32-bit gather offset reaches.
constexpr std::uint32_t max_gathered_triangle = (INT_MAX - 2) / 3;

struct VertexLanes {
    __m512i X, Y;
    __m512 x, y, z, oow;
};

[[GLIM_AVX512_INTRINSICS]] inline VertexLanes gather_vertices(__mmask16 m, __m512i vertex,
                                                             const PostVertex* post) {
    static_assert(offsetof(PostVertex, oow) == offsetof(PostVertex, z) + 4);
    const __m512i offsets = vertex_offsets(vertex);
    const WindowLanes w = gather_window(m, offsets, post);
    VertexLanes v{w.X, w.Y, w.x, w.y, {}, {}};
    __m512i z, oow;
    gather_pairs(m, offsets, post, offsetof(PostVertex, z), z, oow);
    v.z = _mm512_castsi512_ps(z);
    v.oow = _mm512_castsi512_ps(oow);
    return v;
}

/// The fields of binned[0..count) a lane needs, loaded as vectors (16
/// entries of 4 dwords: triangle, flags and plan, area as 2 dwords) rather
/// than entry by entry: the vertex gathers then wait on no store.
struct BinnedLanes {
    __m512i triangle;
    __mmask16 direct;    // within count and not to be clipped
    __mmask16 back;      // back-facing
    __mmask16 negative;  // area < 0
};

/// Dword `field` of each of the 16 entries held by e[0..3] (4 entries each).
[[GLIM_AVX512_INTRINSICS]] inline __m512i entry_field(const __m512i e[4], int field) {
    const __m512i pick = _mm512_add_epi32(_mm512_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28, 0, 0, 0, 0, 0, 0, 0, 0),
                                          _mm512_set1_epi32(field));
    const __m512i lo = _mm512_permutex2var_epi32(e[0], pick, e[1]);
    const __m512i hi = _mm512_permutex2var_epi32(e[2], pick, e[3]);
    // Entries 0-7 from lo, then 8-15 from hi.
    return _mm512_maskz_shuffle_i64x2(static_cast<__mmask8>(0xff), lo, hi, _MM_SHUFFLE(1, 0, 1, 0));
}

[[GLIM_AVX512_INTRINSICS]] inline BinnedLanes binned_lanes(const BinnedTriangle* binned, int count) {
    static_assert(sizeof(BinnedTriangle) == 16 && offsetof(BinnedTriangle, area) == 8);
    const std::int32_t* words = reinterpret_cast<const std::int32_t*>(binned);
    __m512i e[4];
    for (int q = 0; q < 4; ++q) {
        const int entries = std::clamp(count - 4 * q, 0, 4);
        const __mmask16 m = static_cast<__mmask16>((1u << (4 * entries)) - 1);
        e[q] = _mm512_maskz_loadu_epi32(m, words + 16 * q);
    }
    const __m512i flags = entry_field(e, 1);
    const __mmask16 listed = static_cast<__mmask16>((1u << count) - 1);
    BinnedLanes b;
    b.triangle = entry_field(e, 0);
    b.direct = _mm512_mask_testn_epi32_mask(listed, flags, _mm512_set1_epi32(BinnedTriangle::clipped));
    b.back = _mm512_mask_test_epi32_mask(listed, flags, _mm512_set1_epi32(BinnedTriangle::back));
    // The area's sign is that of its high dword (little-endian).
    b.negative = _mm512_mask_cmplt_epi32_mask(listed, entry_field(e, 3), _mm512_setzero_si512());
    return b;
}

/// The lanes' kinds: empty where `empty`, small where `small`, else large.
[[GLIM_AVX512_INTRINSICS]] inline void store_kinds(SmallLanes& lanes, __mmask16 empty, __mmask16 small) {
    static_assert(sizeof(SmallSetup) == 4);
    __m512i kinds = _mm512_set1_epi32(static_cast<std::int32_t>(SmallSetup::large));
    kinds = _mm512_mask_mov_epi32(kinds, empty, _mm512_set1_epi32(static_cast<std::int32_t>(SmallSetup::empty)));
    kinds = _mm512_mask_mov_epi32(kinds, small, _mm512_set1_epi32(static_cast<std::int32_t>(SmallSetup::small)));
    _mm512_storeu_si512(lanes.kind, kinds);
}

/// The edge function from vertex (ax, ay) to (bx, by), relative to the
/// box's first pixel centre (origin): a = -256 dy, b = 256 dx,
/// c = dy (ax - origin_x) - dx (ay - origin_y) - tie, with the tie 0 for
/// left edges (dy < 0) and bottom horizontal ones (dy == 0, dx > 0).
struct EdgeLanes {
    __m512i a, b, c;
};
[[GLIM_AVX512_INTRINSICS]] inline EdgeLanes edge_lanes(__m512i ax, __m512i ay, __m512i bx, __m512i by,
                                                      __m512i origin_x, __m512i origin_y) {
    const __m512i zero = _mm512_setzero_si512();
    const __m512i dx = _mm512_sub_epi32(bx, ax), dy = _mm512_sub_epi32(by, ay);
    const __mmask16 inclusive = _mm512_cmplt_epi32_mask(dy, zero) |
                                _mm512_mask_cmpgt_epi32_mask(_mm512_cmpeq_epi32_mask(dy, zero), dx, zero);
    const __m512i tie = _mm512_maskz_mov_epi32(static_cast<__mmask16>(~inclusive), _mm512_set1_epi32(1));
    EdgeLanes e;
    e.a = _mm512_sub_epi32(zero, shift_left(dy, subpixel_bits));
    e.b = shift_left(dx, subpixel_bits);
    e.c = _mm512_sub_epi32(_mm512_sub_epi32(_mm512_mullo_epi32(dy, _mm512_sub_epi32(ax, origin_x)),
                                            _mm512_mullo_epi32(dx, _mm512_sub_epi32(ay, origin_y))),
                           tie);
    return e;
}

[[GLIM_AVX512_INTRINSICS]] inline __m512 to_float(__m512i v) { return _mm512_maskz_cvtepi32_ps(all_lanes, v); }

/// depths_inside_unit over the whole box, lane by lane (the same float
/// operations; a comparison with NaN fails, as there).
[[GLIM_AVX512_INTRINSICS]] inline __mmask16 depths_inside_unit_lanes(__mmask16 m, __m512i row_begin, __m512i row_end,
                                                                    __m512i col_lo, __m512i col_hi, __m512 x0,
                                                                    __m512 y0, __m512 z_base, __m512 z_dx,
                                                                    __m512 z_dy) {
    const __m512 dy_lo = _mm512_mul_ps(z_dy, _mm512_sub_ps(to_float(row_begin), y0));
    const __m512i last_row = _mm512_sub_epi32(row_end, _mm512_set1_epi32(1));
    const __m512 dy_hi = _mm512_mul_ps(z_dy, _mm512_sub_ps(to_float(last_row), y0));
    const __m512 dx_lo = _mm512_mul_ps(z_dx, _mm512_sub_ps(to_float(col_lo), x0));
    const __m512 dx_hi = _mm512_mul_ps(z_dx, _mm512_sub_ps(to_float(col_hi), x0));
    const __m512 bound = _mm512_set1_ps(4.0f), margin = _mm512_set1_ps(1.0f / 1024.0f),
                 top = _mm512_set1_ps(1.0f - 1.0f / 1024.0f);
    for (const __m512 term : {z_base, dy_lo, dy_hi, dx_lo, dx_hi})
        m = _mm512_mask_cmp_ps_mask(m, _mm512_abs_ps(term), bound, _CMP_LE_OQ);
    const __m512 lo = _mm512_add_ps(z_base, dy_lo), hi = _mm512_add_ps(z_base, dy_hi);
    for (const __m512 corner : {_mm512_add_ps(lo, dx_lo), _mm512_add_ps(lo, dx_hi), _mm512_add_ps(hi, dx_lo),
                                _mm512_add_ps(hi, dx_hi)}) {
        m = _mm512_mask_cmp_ps_mask(m, corner, margin, _CMP_GE_OQ);
        m = _mm512_mask_cmp_ps_mask(m, corner, top, _CMP_LE_OQ);
    }
    return m;
}

[[GLIM_AVX512_INTRINSICS]] void setup_small_triangles(const PostVertex* post, const std::uint32_t* indices,
                                                      const BinnedTriangle* binned, int count,
                                                      const Scissor& scissor, SmallLanes& lanes) {
    const BinnedLanes entries = binned_lanes(binned, count);
    // The vertex indices, where the lanes' gathers reach them.
    const __mmask16 listed = _mm512_mask_cmple_epu32_mask(entries.direct, entries.triangle,
                                                          _mm512_set1_epi32(max_gathered_triangle));
    const __m512i first_index = _mm512_mullo_epi32(entries.triangle, _mm512_set1_epi32(3));
    __mmask16 active = listed;
    __m512i vertex[3];
    for (int j = 0; j < 3; ++j) {
        vertex[j] = _mm512_mask_i32gather_epi32(_mm512_setzero_si512(), listed,
                                                _mm512_add_epi32(first_index, _mm512_set1_epi32(j)), indices, 4);
        active = _mm512_mask_cmple_epu32_mask(active, vertex[j], _mm512_set1_epi32(max_gathered_vertex));
        _mm512_store_si512(lanes.index[j], vertex[j]);
    }
    lanes.back = entries.back;
    lanes.inside_unit = 0;
    store_kinds(lanes, 0, 0);
    if (active == 0) return;
    const __mmask16 negative = entries.negative;
    VertexLanes v[3];
    for (int j = 0; j < 3; ++j) {
        v[j] = gather_vertices(active, vertex[j], post);
        _mm512_store_ps(lanes.x[j], v[j].x);
        _mm512_store_ps(lanes.y[j], v[j].y);
        _mm512_store_ps(lanes.oow[j], v[j].oow);
    }
    __mmask16 bounded = active;
    for (const VertexLanes& p : v) bounded = within_bound(within_bound(bounded, p.X), p.Y);

    // The snapped box (snapped_box), and its small test.
    const __m512i Xs[3] = {v[0].X, v[1].X, v[2].X}, Ys[3] = {v[0].Y, v[1].Y, v[2].Y};
    const BoxLanes box = snapped_box_lanes(Xs, Ys, scissor);
    const __m512i x_lo = box.x_lo, x_hi = box.x_hi, y_lo = box.y_lo, y_hi = box.y_hi;
    const __m512i row_lo = box.row_lo, row_hi = box.row_hi, col_lo = box.col_lo, col_hi = box.col_hi;
    const __mmask16 empty = _mm512_mask_cmpgt_epi32_mask(bounded, row_lo, row_hi) |
                            _mm512_mask_cmpgt_epi32_mask(bounded, col_lo, col_hi);
    const __m512i small_extent = _mm512_set1_epi32(small_triangle_pixels * static_cast<std::int32_t>(subpixel_one));
    const __mmask16 small =
        _mm512_mask_cmple_epi32_mask(_mm512_mask_cmple_epi32_mask(bounded & ~empty, _mm512_sub_epi32(x_hi, x_lo),
                                                                  small_extent),
                                     _mm512_sub_epi32(y_hi, y_lo), small_extent);
    if (small == 0) return store_kinds(lanes, empty, 0);

    // The edges counter-clockwise: vertices 1 and 2 swap where the area is negative.
    const __m512i p1x = _mm512_mask_blend_epi32(negative, v[1].X, v[2].X);
    const __m512i p1y = _mm512_mask_blend_epi32(negative, v[1].Y, v[2].Y);
    const __m512i p2x = _mm512_mask_blend_epi32(negative, v[2].X, v[1].X);
    const __m512i p2y = _mm512_mask_blend_epi32(negative, v[2].Y, v[1].Y);
    const __m512i origin_x = shift_left(col_lo, subpixel_bits);
    const __m512i origin_y = shift_left(row_lo, subpixel_bits);
    const EdgeLanes edges[3] = {edge_lanes(v[0].X, v[0].Y, p1x, p1y, origin_x, origin_y),
                                edge_lanes(p1x, p1y, p2x, p2y, origin_x, origin_y),
                                edge_lanes(p2x, p2y, v[0].X, v[0].Y, origin_x, origin_y)};

    // The depth plane (PlaneBasis::plane), from the unsnapped positions in the vertices' order.
    const __m512 e1x = _mm512_sub_ps(v[1].x, v[0].x), e1y = _mm512_sub_ps(v[1].y, v[0].y);
    const __m512 e2x = _mm512_sub_ps(v[2].x, v[0].x), e2y = _mm512_sub_ps(v[2].y, v[0].y);
    const __m512 farea = _mm512_sub_ps(_mm512_mul_ps(e1x, e2y), _mm512_mul_ps(e2x, e1y));
    const __mmask16 invertible = _mm512_cmp_ps_mask(_mm512_abs_ps(farea), _mm512_set1_ps(1e-30f), _CMP_GT_OQ);
    const __m512 inv_area = _mm512_maskz_div_ps(invertible, _mm512_set1_ps(1.0f), farea);
    const __m512 d1 = _mm512_sub_ps(v[1].z, v[0].z), d2 = _mm512_sub_ps(v[2].z, v[0].z);
    __m512 z_dx = _mm512_mul_ps(_mm512_sub_ps(_mm512_mul_ps(d1, e2y), _mm512_mul_ps(d2, e1y)), inv_area);
    __m512 z_dy = _mm512_mul_ps(_mm512_sub_ps(_mm512_mul_ps(d2, e1x), _mm512_mul_ps(d1, e2x)), inv_area);
    // Both slopes 0 where either is not finite (PlaneBasis::zero_if_not_finite).
    const __m512 infinity = _mm512_set1_ps(__builtin_inff());
    const __mmask16 finite = _mm512_mask_cmp_ps_mask(_mm512_cmp_ps_mask(_mm512_abs_ps(z_dx), infinity, _CMP_LT_OQ),
                                                     _mm512_abs_ps(z_dy), infinity, _CMP_LT_OQ);
    z_dx = _mm512_maskz_mov_ps(finite, z_dx);
    z_dy = _mm512_maskz_mov_ps(finite, z_dy);

    const __m512i row_end = _mm512_add_epi32(row_hi, _mm512_set1_epi32(1));
    _mm512_store_si512(lanes.row_begin, row_lo);
    _mm512_store_si512(lanes.row_end, row_end);
    _mm512_store_si512(lanes.col_lo, col_lo);
    _mm512_store_si512(lanes.col_hi, col_hi);
    for (int k = 0; k < 3; ++k) {
        _mm512_store_si512(lanes.a[k], edges[k].a);
        _mm512_store_si512(lanes.b[k], edges[k].b);
        _mm512_store_si512(lanes.c[k], edges[k].c);
    }
    _mm512_store_ps(lanes.z_base, v[0].z);
    _mm512_store_ps(lanes.z_dx, z_dx);
    _mm512_store_ps(lanes.z_dy, z_dy);
    lanes.inside_unit = depths_inside_unit_lanes(small, row_lo, row_end, col_lo, col_hi, v[0].x, v[0].y, v[0].z,
                                                 z_dx, z_dy);
    store_kinds(lanes, empty, small);
}

#endif

}  // namespace

SmallSetupFn small_setup_batch(SimdKernels kernels) {
#if defined(GLIM_AVX512_INTRINSICS)
    return kernels == SimdKernels::avx512 ? &setup_small_triangles : nullptr;
#else
    (void)kernels;
    return nullptr;
#endif
}

}  // namespace glim::render
