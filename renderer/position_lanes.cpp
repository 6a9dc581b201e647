// position_stage's clip positions, outcodes and window positions for 16
// vertices at a time. One at a time, a vertex's matrix product, seven plane
// tests, division and two conversions cost about as much as binning its
// triangle, so this stage runs in lanes like the binning.
//
// The vertices are read and written as they lie (16-byte positions,
// 44-byte PostVertex): 4x4 transposes within each 128-bit block turn 16
// positions into lanes of x, y, z and w, in the lane order
// 0 4 8 12 1 5 9 13 2 6 10 14 3 7 11 15, and the same transposes turn the
// results back into whole vertices.
#include "renderer/position_lanes.hpp"

#include <algorithm>

#include "renderer/batch_plan.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

#if defined(GLIM_AVX512_INTRINSICS)

namespace {

/// Shuffles and conversions in their all-lanes masked forms: GCC 12's
/// unmasked ones pass an uninitialised vector as the masked-off source and warn.
constexpr __mmask16 all = 0xffff;

/// Rows r[0..3] (block b of r[q] holds the 4 fields of item 4 q + b) to
/// fields f[0..3] (lane 4 b + q of f[k] holds field k of item 4 q + b), and
/// back: the same shuffles invert themselves.
[[GLIM_AVX512_INTRINSICS]] inline void transpose_blocks(const __m512 r[4], __m512 f[4]) {
    const __m512 t0 = _mm512_maskz_unpacklo_ps(all, r[0], r[1]), t1 = _mm512_maskz_unpackhi_ps(all, r[0], r[1]);
    const __m512 t2 = _mm512_maskz_unpacklo_ps(all, r[2], r[3]), t3 = _mm512_maskz_unpackhi_ps(all, r[2], r[3]);
    f[0] = _mm512_maskz_shuffle_ps(all, t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
    f[1] = _mm512_maskz_shuffle_ps(all, t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
    f[2] = _mm512_maskz_shuffle_ps(all, t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
    f[3] = _mm512_maskz_shuffle_ps(all, t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
}

/// Block `block` (0-3) of v.
[[GLIM_AVX512_INTRINSICS]] inline __m128 block_of(__m512 v, int block) {
    switch (block) {
        case 0: return _mm512_maskz_extractf32x4_ps(0xf, v, 0);
        case 1: return _mm512_maskz_extractf32x4_ps(0xf, v, 1);
        case 2: return _mm512_maskz_extractf32x4_ps(0xf, v, 2);
        default: return _mm512_maskz_extractf32x4_ps(0xf, v, 3);
    }
}

/// static_cast<std::int32_t>(std::lrintf(v)) lane by lane: lrintf converts
/// to 64 bits in the current rounding mode (NaN and values beyond the range
/// give INT64_MIN, as cvtps2qq does), and the cast keeps the low 32 bits.
[[GLIM_AVX512_INTRINSICS]] inline __m512i lrint_low32(__m512 v) {
    const __m256 lo = _mm512_maskz_extractf32x8_ps(0xff, v, 0);
    const __m256 hi = _mm512_maskz_extractf32x8_ps(0xff, v, 1);
    const __m256i lo32 = _mm512_maskz_cvtepi64_epi32(0xff, _mm512_maskz_cvtps_epi64(0xff, lo));
    const __m256i hi32 = _mm512_maskz_cvtepi64_epi32(0xff, _mm512_maskz_cvtps_epi64(0xff, hi));
    return _mm512_maskz_inserti64x4(0xff, _mm512_maskz_inserti64x4(0xff, _mm512_setzero_si512(), lo32, 0), hi32, 1);
}

/// (a0 b0 + a1 b1) + (a2 b2 + a3 b3), GLM's order for a matrix product's
/// row and for a dot product (lambdas do not take the target attribute).
[[GLIM_AVX512_INTRINSICS]] inline __m512 sum_of_products(const float a[4], const __m512 b[4]) {
    const __m512 p0 = _mm512_mul_ps(_mm512_set1_ps(a[0]), b[0]), p1 = _mm512_mul_ps(_mm512_set1_ps(a[1]), b[1]);
    const __m512 p2 = _mm512_mul_ps(_mm512_set1_ps(a[2]), b[2]), p3 = _mm512_mul_ps(_mm512_set1_ps(a[3]), b[3]);
    return _mm512_add_ps(_mm512_add_ps(p0, p1), _mm512_add_ps(p2, p3));
}

/// (c oow) s + t, to_window's scale and translation.
[[GLIM_AVX512_INTRINSICS]] inline __m512 to_window_lanes(__m512 c, __m512 oow, float s, float t) {
    return _mm512_add_ps(_mm512_mul_ps(_mm512_mul_ps(c, oow), _mm512_set1_ps(s)), _mm512_set1_ps(t));
}

[[GLIM_AVX512_INTRINSICS]] void positions(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays,
                                          std::uint32_t begin, std::uint32_t end) {
    const glm::mat4& m = plan.state->clip_from_eye;
    const ViewportTransform& xf = plan.viewport;
    const glm::vec4* in = scene.vertices.position_eye.data();
    PostVertex* out = arrays.post.data();
    const __m512 zero = _mm512_setzero_ps();
    for (std::uint32_t first = begin; first < end; first += 16) {
        const int n = static_cast<int>(std::min<std::uint32_t>(16, end - first));
        // Positions first .. first + n - 1 as rows of 4 (zero past them).
        __m512 rows[4];
        for (int q = 0; q < 4; ++q) {
            const int left = std::clamp(n - 4 * q, 0, 4);
            rows[q] = _mm512_maskz_loadu_ps(static_cast<__mmask16>((1u << (4 * left)) - 1),
                                            reinterpret_cast<const float*>(in + first + 4 * q));
        }
        __m512 p[4];
        transpose_blocks(rows, p);
        // clip = m * p as GLM computes it: (m0 x + m1 y) + (m2 z + m3 w).
        __m512 clip[4];
        for (int r = 0; r < 4; ++r) {
            const float row[4] = {m[0][r], m[1][r], m[2][r], m[3][r]};
            clip[r] = sum_of_products(row, p);
        }
        // outcode(): bit i where !(dot(plane i, clip) >= 0), the dot as GLM's
        // (p.x c.x + p.y c.y) + (p.z c.z + p.w c.w).
        __m512i code = _mm512_setzero_si512();
        for (int i = 0; i < plan.planes.count; ++i) {
            const glm::vec4& pl = plan.planes.plane[i];
            const float plane[4] = {pl.x, pl.y, pl.z, pl.w};
            const __m512 dot = sum_of_products(plane, clip);
            code = _mm512_mask_or_epi32(code, _mm512_cmp_ps_mask(dot, zero, _CMP_NGE_UQ), code,
                                        _mm512_set1_epi32(1 << i));
        }
        // to_window() where the outcode is 0; w == 0 there gets bit 6 instead.
        const __mmask16 inside = _mm512_testn_epi32_mask(code, code);
        const __mmask16 in_front = _mm512_cmp_ps_mask(clip[3], zero, _CMP_GT_OQ);
        const __mmask16 windowed = inside & in_front;
        code = _mm512_mask_mov_epi32(code, inside & ~in_front, _mm512_set1_epi32(1 << 6));
        const __m512 oow = _mm512_maskz_div_ps(windowed, _mm512_set1_ps(1.0f), clip[3]);
        const __m512 half = _mm512_set1_ps(0.5f), one = _mm512_set1_ps(static_cast<float>(subpixel_one));
        const __m512 x = _mm512_sub_ps(to_window_lanes(clip[0], oow, xf.sx, xf.tx), half);
        const __m512 y = _mm512_sub_ps(to_window_lanes(clip[1], oow, xf.sy, xf.ty), half);
        const __m512 z = to_window_lanes(clip[2], oow, xf.sz, xf.tz);
        const __m512i X = lrint_low32(_mm512_mul_ps(x, one)), Y = lrint_low32(_mm512_mul_ps(y, one));

        // Back to whole vertices: clip, then (x, y, z, oow), then (X, Y, outcode).
        __m512 clip_rows[4], window_rows[4], snapped_rows[4];
        transpose_blocks(clip, clip_rows);
        const __m512 window_fields[4] = {x, y, z, oow};
        transpose_blocks(window_fields, window_rows);
        const __m512 snapped_fields[4] = {_mm512_castsi512_ps(X), _mm512_castsi512_ps(Y), _mm512_castsi512_ps(code),
                                          zero};
        transpose_blocks(snapped_fields, snapped_rows);
        // Lane l holds vertex 4 (l % 4) + l / 4: vertex v is bit 4 (v % 4) + v / 4 of the masks.
        for (int v = 0; v < n; ++v) {
            PostVertex& pv = out[first + static_cast<std::uint32_t>(v)];
            const bool writes_window = (windowed >> (4 * (v % 4) + v / 4)) & 1u;
            _mm_storeu_ps(&pv.clip.x, block_of(clip_rows[v / 4], v % 4));
            // Elsewhere the window fields keep what they held, as in position_stage.
            _mm_mask_storeu_ps(&pv.x, writes_window ? 0xf : 0, block_of(window_rows[v / 4], v % 4));
            _mm_mask_storeu_ps(reinterpret_cast<float*>(&pv.X), writes_window ? 0x7 : 0x4,
                               block_of(snapped_rows[v / 4], v % 4));
        }
    }
}

}  // namespace

bool position_lanes(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, std::uint32_t begin,
                    std::uint32_t end) {
    if (plan.kernels != SimdKernels::avx512) return false;
    positions(plan, scene, arrays, begin, end);
    return true;
}

#else

bool position_lanes(const BatchPlan&, const Scene&, FrameArrays&, std::uint32_t, std::uint32_t) { return false; }

#endif

}  // namespace glim::render
