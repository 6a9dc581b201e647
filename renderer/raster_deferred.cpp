#include "renderer/raster_deferred.hpp"

#include <algorithm>

#include "renderer/simd.hpp"

namespace glim::render {

namespace {

#if defined(__x86_64__) || defined(__i386__)
#define GLIM_DEFERRED_WALK_AVX512 1

/// The walk: the three edge functions over the bounding box, 8 lanes at a
/// time, as raster_small_triangle evaluates them, with AVX-512VL mask
/// registers. A masked load or store touches only its lanes (the others
/// cannot fault), so a group needs no blend with what the buffers held and
/// no special case at a row's end. The edge functions need no division per
/// triangle: a walk of the exact spans by a DDA of the edges (set up with
/// two divisions per edge) was as fast on the 32-pixel triangles of the
/// overdraw benchmark and 4% slower on heavy_grid's few-pixel ones, and the
/// same walk in AVX2 lanes without mask registers was slower than the
/// general lane rasterizers there (so only AVX-512 has this walk). 8 lanes,
/// not 16: 512-bit groups ran slower. Its own target attribute, not
/// GLIM_TARGET_AVX512: intrinsics need it even in builds without flatten,
/// and no vector crosses its boundary. Conversions, min and max are written
/// in their all-lanes masked forms: GCC 12's unmasked ones pass an
/// uninitialised vector as the masked-off source and warn about it.
constexpr __mmask8 all_lanes8 = 0xff;

template <DepthFunc Func>
[[gnu::target("avx512f,avx512dq,avx512bw,avx512vl"), gnu::always_inline]] inline __mmask8 depth_passes_avx512(
    __mmask8 covered, __m256 z, __m256 stored) {
    switch (Func) {
        case DepthFunc::never: return 0;
        case DepthFunc::less: return _mm256_mask_cmp_ps_mask(covered, z, stored, _CMP_LT_OQ);
        case DepthFunc::equal: return _mm256_mask_cmp_ps_mask(covered, z, stored, _CMP_EQ_OQ);
        case DepthFunc::lequal: return _mm256_mask_cmp_ps_mask(covered, z, stored, _CMP_LE_OQ);
        case DepthFunc::greater: return _mm256_mask_cmp_ps_mask(covered, z, stored, _CMP_GT_OQ);
        case DepthFunc::notequal: return _mm256_mask_cmp_ps_mask(covered, z, stored, _CMP_NEQ_UQ);
        case DepthFunc::gequal: return _mm256_mask_cmp_ps_mask(covered, z, stored, _CMP_GE_OQ);
        case DepthFunc::always: return covered;
    }
    return 0;
}

template <DepthFunc Func, bool Write>
[[gnu::target("avx512f,avx512dq,avx512bw,avx512vl")]] std::uint64_t walk_box_avx512(
    const TriCoverage& t, const RasterTarget& target, int row, int row_end, std::uint32_t id,
    std::uint64_t& fragments) {
    const EdgeFunctions edge = edge_functions(t);
    const std::int64_t* a = edge.a;
    const std::int64_t* b = edge.b;
    const std::int64_t* c = edge.c;
    // Per group of 8 columns from col_lo: a_k times the column offsets, the
    // lanes inside the box, and z_dx (x - x0), so that a row adds only its
    // own terms. |E| < 2^28 over the box and the lanes beyond it (setup).
    constexpr int max_groups = (small_triangle_pixels + 1 + 7) / 8;
    const int groups = (t.col_hi - t.col_lo) / 8 + 1;
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    __m256i column_e[3][max_groups];
    __m256 z_offsets[max_groups];
    __mmask8 in_box[max_groups];
    for (int g = 0; g < groups; ++g) {
        const __m256i offset = _mm256_add_epi32(lane, _mm256_set1_epi32(8 * g));
        for (int k = 0; k < 3; ++k)
            column_e[k][g] = _mm256_mullo_epi32(offset, _mm256_set1_epi32(static_cast<std::int32_t>(a[k])));
        in_box[g] = _mm256_cmple_epi32_mask(offset, _mm256_set1_epi32(t.col_hi - t.col_lo));
        const __m256 x = _mm256_maskz_cvtepi32_ps(all_lanes8, _mm256_add_epi32(offset, _mm256_set1_epi32(t.col_lo)));
        z_offsets[g] = _mm256_mul_ps(_mm256_set1_ps(t.z.dx), _mm256_sub_ps(x, _mm256_set1_ps(t.x0)));
    }
    std::int32_t e_row[3], e_step[3];
    for (int k = 0; k < 3; ++k) {
        e_row[k] = static_cast<std::int32_t>(a[k] * t.col_lo + b[k] * row + c[k]);
        e_step[k] = static_cast<std::int32_t>(b[k]);
    }

    const std::size_t pitch = static_cast<std::size_t>(target.pitch);
    float* depth = target.depth + static_cast<std::size_t>(row) * pitch + t.col_lo;
    std::uint32_t* ids = target.deferred_ids + static_cast<std::size_t>(row) * pitch + t.col_lo;
    const __m256i id_lanes = _mm256_set1_epi32(static_cast<int>(id));
    const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.0f);
    const __m256i minus_one = _mm256_set1_epi32(-1), izero = _mm256_setzero_si256();
    __m256i passed = izero, covered = izero;
    for (; row < row_end; ++row, depth += pitch, ids += pitch) {
        const __m256i r0 = _mm256_set1_epi32(e_row[0]), r1 = _mm256_set1_epi32(e_row[1]),
                      r2 = _mm256_set1_epi32(e_row[2]);
        for (int k = 0; k < 3; ++k) e_row[k] += e_step[k];
        const __m256 z_row = _mm256_set1_ps(t.z.base + t.z.dy * (static_cast<float>(row) - t.y0));
        for (int g = 0; g < groups; ++g) {
            // Covered where no edge function is negative: the OR of the three has no sign bit.
            const __m256i any_negative = _mm256_ternarylogic_epi32(_mm256_add_epi32(column_e[0][g], r0),
                                                                   _mm256_add_epi32(column_e[1][g], r1),
                                                                   _mm256_add_epi32(column_e[2][g], r2), 0xfe);
            const __mmask8 cover = _mm256_mask_cmpge_epi32_mask(in_box[g], any_negative, izero);
            covered = _mm256_mask_sub_epi32(covered, cover, covered, minus_one);
            __mmask8 pass = cover;
            if constexpr (Func != DepthFunc::always || Write) {
                // raster_triangle's depth, clamped to [0, 1] (NaN to 0):
                // max(z, 0) is z > 0 ? z : 0, min(., 1) is . < 1 ? . : 1.
                __m256 z = _mm256_add_ps(z_row, z_offsets[g]);
                z = _mm256_maskz_min_ps(all_lanes8, _mm256_maskz_max_ps(all_lanes8, z, zero), one);
                pass = depth_passes_avx512<Func>(cover, z, _mm256_maskz_loadu_ps(cover, depth + 8 * g));
                if constexpr (Write) _mm256_mask_storeu_ps(depth + 8 * g, pass, z);
            }
            _mm256_mask_storeu_epi32(ids + 8 * g, pass, id_lanes);
            passed = _mm256_mask_sub_epi32(passed, pass, passed, minus_one);
        }
    }
    alignas(32) std::int32_t counts[16];
    _mm256_store_si256(reinterpret_cast<__m256i*>(counts), passed);
    _mm256_store_si256(reinterpret_cast<__m256i*>(counts + 8), covered);
    std::uint64_t shaded = 0, fragments_here = 0;
    for (int k = 0; k < 8; ++k) {
        shaded += static_cast<std::uint64_t>(counts[k]);
        fragments_here += static_cast<std::uint64_t>(counts[8 + k]);
    }
    fragments += fragments_here;
    return shaded;
}

/// The rows of `t` in `band`, through the walk for the batch's depth state.
std::uint64_t raster_deferred_small_avx512(const TriCoverage& t, const RasterTarget& target, const RowBand& band,
                                           std::uint32_t id, bool depth_test, RasterCounters& counters) {
    const int row = std::max(t.row_begin, band.begin), row_end = std::min(t.row_end, band.end);
    if (row >= row_end) return 0;
    std::uint64_t fragments = 0;
    const std::uint64_t shaded =
        !depth_test ? walk_box_avx512<DepthFunc::always, false>(t, target, row, row_end, id, fragments)
                    : with_depth_func(target.depth_func, [&](auto func) {
                          constexpr DepthFunc f = decltype(func)::value;
                          return target.depth_write ? walk_box_avx512<f, true>(t, target, row, row_end, id, fragments)
                                                    : walk_box_avx512<f, false>(t, target, row, row_end, id, fragments);
                      });
    counters.fragments += fragments;
    counters.shaded += shaded;
    return shaded;
}

#endif

}  // namespace

DeferredSmallFn deferred_small_walk(SimdKernels kernels) {
#if defined(GLIM_DEFERRED_WALK_AVX512)
    if (kernels == SimdKernels::avx512) return &raster_deferred_small_avx512;
#endif
    return nullptr;
}

}  // namespace glim::render
