// PostVertex fields in AVX-512 lanes, sixteen triangles' vertices at a
// time: the gathers and the exact integer helpers that the 16-lane bin
// stage (bin_stage.cpp) and the 16-lane small set-up (deferred/small_setup.cpp)
// share. Only code compiled for GLIM_AVX512_INTRINSICS includes it.
#pragma once

#include <climits>
#include <cstddef>
#include <cstdint>

#include "renderer/batch_plan.hpp"
#include "renderer/simd.hpp"

#if defined(GLIM_AVX512_INTRINSICS)

namespace glim::render::post_lanes {

/// A PostVertex in 4-byte units, the gathers' scale, and the greatest
/// vertex index whose fields a 32-bit gather offset reaches.
inline constexpr int post_units = static_cast<int>(sizeof(PostVertex) / 4);
static_assert(sizeof(PostVertex) % 4 == 0);
inline constexpr std::uint32_t max_gathered_vertex = (INT_MAX - post_units) / post_units;

/// The lanes' snapped coordinates must lie within ±2^29 sub-pixel units,
/// so that their differences, negations and the box's shifts stay exact in
/// 32 bits. Others (a window position that was not finite snaps to
/// INT_MIN) are left to the one-at-a-time code; a vertex the clipper
/// passed lies within the guard band, far inside.
inline constexpr std::int32_t lane_coordinate_bound = 1 << 29;

/// Shifts, min and max in their all-lanes masked forms: GCC 12's unmasked
/// ones pass an uninitialised vector as the masked-off source and warn.
inline constexpr __mmask16 all_lanes = 0xffff;
[[GLIM_AVX512_INTRINSICS]] inline __m512i shift_left(__m512i a, unsigned n) {
    return _mm512_maskz_slli_epi32(all_lanes, a, n);
}
[[GLIM_AVX512_INTRINSICS]] inline __m512i shift_right(__m512i a, unsigned n) {
    return _mm512_maskz_srai_epi32(all_lanes, a, n);
}
[[GLIM_AVX512_INTRINSICS]] inline __m512i min3(__m512i a, __m512i b, __m512i c) {
    return _mm512_maskz_min_epi32(all_lanes, _mm512_maskz_min_epi32(all_lanes, a, b), c);
}
[[GLIM_AVX512_INTRINSICS]] inline __m512i max3(__m512i a, __m512i b, __m512i c) {
    return _mm512_maskz_max_epi32(all_lanes, _mm512_maskz_max_epi32(all_lanes, a, b), c);
}

/// The lanes of m whose value lies within ±lane_coordinate_bound.
[[GLIM_AVX512_INTRINSICS]] inline __mmask16 within_bound(__mmask16 m, __m512i v) {
    const __m512i shifted = _mm512_add_epi32(v, _mm512_set1_epi32(lane_coordinate_bound));
    return _mm512_mask_cmple_epu32_mask(m, shifted, _mm512_set1_epi32(2 * lane_coordinate_bound));
}

/// floor_subpixel and ceil_subpixel, exact for the bounded lanes.
[[GLIM_AVX512_INTRINSICS]] inline __m512i floor_lanes(__m512i n) { return shift_right(n, subpixel_bits); }
[[GLIM_AVX512_INTRINSICS]] inline __m512i ceil_lanes(__m512i n) {
    const __m512i zero = _mm512_setzero_si512();
    return _mm512_sub_epi32(zero, shift_right(_mm512_sub_epi32(zero, n), subpixel_bits));
}

/// snapped_box in lanes: the snapped extent of the lanes' triangles (X, Y
/// of their three vertices) and the pixel-centre rows and columns it spans
/// within the scissor, inclusive.
struct BoxLanes {
    __m512i x_lo, x_hi, y_lo, y_hi;
    __m512i row_lo, row_hi, col_lo, col_hi;
};
[[GLIM_AVX512_INTRINSICS]] inline BoxLanes snapped_box_lanes(const __m512i X[3], const __m512i Y[3],
                                                            const Scissor& scissor) {
    BoxLanes b;
    b.x_lo = min3(X[0], X[1], X[2]);
    b.x_hi = max3(X[0], X[1], X[2]);
    b.y_lo = min3(Y[0], Y[1], Y[2]);
    b.y_hi = max3(Y[0], Y[1], Y[2]);
    b.row_lo = _mm512_maskz_max_epi32(all_lanes, ceil_lanes(b.y_lo), _mm512_set1_epi32(scissor.y0));
    b.row_hi = _mm512_maskz_min_epi32(all_lanes, floor_lanes(b.y_hi), _mm512_set1_epi32(scissor.y1));
    b.col_lo = _mm512_maskz_max_epi32(all_lanes, ceil_lanes(b.x_lo), _mm512_set1_epi32(scissor.x0));
    b.col_hi = _mm512_maskz_min_epi32(all_lanes, floor_lanes(b.x_hi), _mm512_set1_epi32(scissor.x1));
    return b;
}

/// The pairs of 4-byte fields at `field` of the lanes' vertices (offsets in
/// 4-byte units), split into the first fields and the second ones: pairs of
/// adjacent fields take two 8-lane gathers of 8 bytes, not two 16-lane
/// gathers of 4 (AMD's Zen executes a gather element by element).
[[GLIM_AVX512_INTRINSICS]] inline void gather_pairs(__mmask16 m, __m512i offsets, const PostVertex* post,
                                                   std::size_t field, __m512i& first, __m512i& second) {
    const char* base = reinterpret_cast<const char*>(post) + field;
    const __mmask8 all8 = 0xff;
    const __m256i offsets_lo = _mm512_maskz_extracti32x8_epi32(all8, offsets, 0);
    const __m256i offsets_hi = _mm512_maskz_extracti32x8_epi32(all8, offsets, 1);
    const __m512i lo =
        _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), static_cast<__mmask8>(m), offsets_lo, base, 4);
    const __m512i hi =
        _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), static_cast<__mmask8>(m >> 8), offsets_hi, base, 4);
    const __m512i evens = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
    first = _mm512_permutex2var_epi32(lo, evens, hi);
    second = _mm512_permutex2var_epi32(lo, _mm512_add_epi32(evens, _mm512_set1_epi32(1)), hi);
}

/// The snapped and window positions of the lanes' vertices.
struct WindowLanes {
    __m512i X, Y;
    __m512 x, y;
};

/// WindowLanes of the lanes of m at gather offsets `offsets` (vertex_offsets).
[[GLIM_AVX512_INTRINSICS]] inline WindowLanes gather_window(__mmask16 m, __m512i offsets, const PostVertex* post) {
    static_assert(offsetof(PostVertex, Y) == offsetof(PostVertex, X) + 4 &&
                  offsetof(PostVertex, y) == offsetof(PostVertex, x) + 4);
    WindowLanes v;
    gather_pairs(m, offsets, post, offsetof(PostVertex, X), v.X, v.Y);
    __m512i x, y;
    gather_pairs(m, offsets, post, offsetof(PostVertex, x), x, y);
    v.x = _mm512_castsi512_ps(x);
    v.y = _mm512_castsi512_ps(y);
    return v;
}

/// The gather offsets (in 4-byte units) of the lanes' vertices, below
/// max_gathered_vertex + 1.
[[GLIM_AVX512_INTRINSICS]] inline __m512i vertex_offsets(__m512i vertex) {
    return _mm512_mullo_epi32(vertex, _mm512_set1_epi32(post_units));
}

}  // namespace glim::render::post_lanes

#endif
