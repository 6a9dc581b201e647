#include "renderer/raster_deferred.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "renderer/raster_lanes.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

namespace {

/// The exact spans of a small triangle, row after row: for_each_span's DDA
/// of each edge's bound q(j) = floor(n(j) / d) (see EdgeWalk), run for all
/// edges at once in the lanes [left, left, right, right]. A lane holds
/// u = -q: a left edge bounds the span below by -q and a right edge bounds
/// it above by q, so lo is the largest u of the left lanes and -hi the
/// largest u of the right lanes. A triangle has two or three edges that are
/// not horizontal, and since its edges' dy sum to zero, at most two on each
/// side; an unused lane holds the bounding box's column, which bounds nothing.
///
/// 32-bit lanes suffice for a small triangle: d = 256 |dy| <= 2^21, so r and
/// r + step_r stay below 2^22; over its at most 33 rows an edge's bound is
/// at most 33 * 2^13 columns from the column of one of its vertices, and
/// |X| / 256 < 2^23.
class SmallSpanWalk {
public:
    using I4 = simd::I<4>;

    /// Starts every edge's DDA exactly at `row`, as for_each_span does.
    SmallSpanWalk(const TriCoverage& t, int row) : col_lo_(t.col_lo), col_hi_(t.col_hi) {
        std::int32_t u[4] = {t.col_lo, t.col_lo, -t.col_hi, -t.col_hi};
        std::int32_t r[4] = {0, 0, 0, 0}, neg_step_q[4] = {0, 0, 0, 0}, step_r[4] = {0, 0, 0, 0};
        std::int32_t d[4] = {1, 1, 1, 1};
        int left = 0, right = 2;
        for (int k = 0; k < t.edge_count; ++k) {
            const EdgeWalk& e = t.edges[k];
            const int lane = e.left ? left++ : right++;
            const std::int64_t step_q = floor_div(e.b, e.d);
            const std::int64_t n = e.b * row + e.c;
            const std::int64_t q = floor_div(n, e.d);
            u[lane] = static_cast<std::int32_t>(-q);
            r[lane] = static_cast<std::int32_t>(n - q * e.d);
            neg_step_q[lane] = static_cast<std::int32_t>(-step_q);
            step_r[lane] = static_cast<std::int32_t>(e.b - step_q * e.d);
            d[lane] = static_cast<std::int32_t>(e.d);
        }
        std::memcpy(&u_, u, sizeof u_);
        std::memcpy(&r_, r, sizeof r_);
        std::memcpy(&neg_step_q_, neg_step_q, sizeof neg_step_q_);
        std::memcpy(&step_r_, step_r, sizeof step_r_);
        std::memcpy(&d_, d, sizeof d_);
        d_minus_1_ = d_ - 1;
    }

    /// The current row's span [lo, hi] (empty when lo > hi); then steps to
    /// the next row.
    void next(int& lo, int& hi) {
        const I4 swapped = __builtin_shuffle(u_, I4{1, 0, 3, 2});
        const I4 largest = u_ > swapped ? u_ : swapped;
        lo = std::max<int>(largest[0], col_lo_);
        hi = std::min<int>(-largest[2], col_hi_);
        // q += step_q, r += step_r, and one carry where r reached d, with
        // no branch: over is -1 there (r < 2d, so d - 1 - r < 0), else 0.
        r_ += step_r_;
        const I4 over = (d_minus_1_ - r_) >> 31;
        u_ += neg_step_q_ + over;
        r_ -= over & d_;
    }

private:
    I4 u_, r_, neg_step_q_, step_r_, d_, d_minus_1_;
    int col_lo_, col_hi_;
};

/// z_dx (x - x0) for the columns of a small triangle's box and the lanes of
/// one group past it: at most 33 + 2 (16 - 1) values.
constexpr int depth_offsets_size = 64;
static_assert(small_triangle_pixels + 1 + 2 * (16 - 1) <= depth_offsets_size);

/// The depth test and id store of W pixels of a row at `depth` and `ids`
/// for the lanes set in `in_span`; returns the lanes that passed. With
/// `Fits`, all W pixels lie in the row and the lanes outside the span get
/// back what they held (rows belong to one worker); without, only the
/// lanes in the span are read or written (a group past the row's end).
template <int W, DepthFunc Func, bool Write, bool Fits>
inline simd::I<W> id_group(float* depth, std::uint32_t* ids, simd::F<W> z_row, const float* z_offsets,
                           simd::U<W> id, simd::I<W> in_span) {
    using F = simd::F<W>;
    using U = simd::U<W>;
    simd::I<W> pass = in_span;
    if constexpr (Func != DepthFunc::always || Write) {
        F offsets;
        std::memcpy(&offsets, z_offsets, sizeof offsets);
        const F stored = load_lanes<F>(depth, Fits, in_span);
        // raster_triangle's depth: (z at the row) + z_dx (x - x0).
        const F z = clamp_depth<W>(z_row + offsets);
        pass &= depth_passes_lanes<Func, W>(z, stored);
        if constexpr (Write) store_lanes<F>(depth, simd::select<W>(pass, z, stored), Fits, in_span);
    }
    store_lanes<U>(ids, simd::select<W>(pass, id, load_lanes<U>(ids, Fits, in_span)), Fits, in_span);
    return pass;
}

/// Rows [row, row_end) of the triangle; returns how many fragments passed
/// and adds the covered ones to `fragments`.
template <int W, DepthFunc Func, bool Write>
std::uint64_t walk_rows(const TriCoverage& t, const RasterTarget& target, int row, int row_end, std::uint32_t id,
                        std::uint64_t& fragments) {
    using F = simd::F<W>;
    using I = simd::I<W>;
    const I lane = simd::lane_index<W>();
    SmallSpanWalk walk(t, row);

    // A span's depths are then one addition per group.
    alignas(64) float z_offsets[depth_offsets_size];
    const int columns = t.col_hi - t.col_lo + 1;
    for (int i = 0; i < columns + W - 1; i += W) {
        const F v = t.z.dx * (simd::to_float<W>(lane + (t.col_lo + i)) - t.x0);
        std::memcpy(z_offsets + i, &v, sizeof v);
    }

    const std::size_t pitch = static_cast<std::size_t>(target.pitch);
    float* depth = target.depth + static_cast<std::size_t>(row) * pitch;
    std::uint32_t* ids = target.deferred_ids + static_cast<std::size_t>(row) * pitch;
    const simd::U<W> id_lanes = simd::U<W>{} + id;
    const I all = lane >= 0;
    I passed{};
    std::uint64_t covered = 0;
    for (; row < row_end; ++row, depth += pitch, ids += pitch) {
        int lo, hi;
        walk.next(lo, hi);
        if (lo > hi) continue;
        covered += static_cast<std::uint64_t>(hi - lo + 1);
        const F z_row = simd::splat<W>(t.z.base + t.z.dy * (static_cast<float>(row) - t.y0));
        int gx = lo;
        for (; gx + (W - 1) <= hi; gx += W)
            passed += id_group<W, Func, Write, true>(depth + gx, ids + gx, z_row, z_offsets + (gx - t.col_lo),
                                                     id_lanes, all);
        if (gx <= hi) {
            const I in_span = lane <= hi - gx;
            const float* offsets = z_offsets + (gx - t.col_lo);
            if (gx + W <= target.width)
                passed += id_group<W, Func, Write, true>(depth + gx, ids + gx, z_row, offsets, id_lanes, in_span);
            else
                passed += id_group<W, Func, Write, false>(depth + gx, ids + gx, z_row, offsets, id_lanes, in_span);
        }
    }
    fragments += covered;
    std::uint64_t shaded = 0;
    for (int k = 0; k < W; ++k) shaded += static_cast<std::uint64_t>(-static_cast<std::int64_t>(passed[k]));
    return shaded;
}

/// The row walk in W lanes of GCC vectors, for raster_deferred_small().
template <int W>
struct LaneRows {
    template <DepthFunc Func, bool Write>
    static std::uint64_t rows(const TriCoverage& t, const RasterTarget& target, int row, int row_end,
                              std::uint32_t id, std::uint64_t& fragments) {
        return walk_rows<W, Func, Write>(t, target, row, row_end, id, fragments);
    }
};

#if defined(__x86_64__) || defined(__i386__)
#define GLIM_HAVE_AVX512_ROWS 1

/// The AVX-512 walk: the three edge functions over the bounding box, 8
/// lanes at a time, as raster_small_triangle evaluates them, with AVX-512VL
/// mask registers. A masked load or store touches only its lanes (the
/// others cannot fault), so a group needs no blend with what the buffers
/// held and no special case at a row's end. Unlike the spans' DDA it needs
/// no division per triangle, which for the few-pixel triangles of a
/// tessellated surface cost more than their rows; on the 32-pixel triangles
/// of the overdraw benchmark both ran as fast. 8 lanes, not 16: 512-bit
/// groups ran slower. Its own target attribute, not GLIM_TARGET_AVX512:
/// intrinsics need it even in builds without flatten, and no vector crosses
/// its boundary. Conversions, min and max are written in their all-lanes
/// masked forms: GCC 12's unmasked ones pass an uninitialised vector as the
/// masked-off source and warn about it.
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
    // E_k(i, j) = a_k i + b_k j + c_k >= 0 for every edge (see setup_triangle
    // and raster_small_triangle); a missing edge is E = 0.
    std::int64_t a[3] = {0, 0, 0}, b[3] = {0, 0, 0}, c[3] = {0, 0, 0};
    for (int k = 0; k < t.edge_count; ++k) {
        const EdgeWalk& e = t.edges[k];
        a[k] = e.left ? e.d : -e.d;
        b[k] = e.b;
        c[k] = e.c;
    }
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

struct Avx512Rows {
    template <DepthFunc Func, bool Write>
    static std::uint64_t rows(const TriCoverage& t, const RasterTarget& target, int row, int row_end,
                              std::uint32_t id, std::uint64_t& fragments) {
        return walk_box_avx512<Func, Write>(t, target, row, row_end, id, fragments);
    }
};
#endif

/// The rows of `t` in `band` through Rows::rows for the batch's depth state.
template <class Rows>
std::uint64_t raster_deferred_small(const TriCoverage& t, const RasterTarget& target, const RowBand& band,
                                    std::uint32_t id, bool depth_test, RasterCounters& counters) {
    const int row = std::max(t.row_begin, band.begin), row_end = std::min(t.row_end, band.end);
    if (row >= row_end) return 0;
    std::uint64_t fragments = 0, shaded = 0;
    auto walk = [&](auto func) {
        constexpr DepthFunc f = decltype(func)::value;
        shaded = target.depth_write ? Rows::template rows<f, true>(t, target, row, row_end, id, fragments)
                                    : Rows::template rows<f, false>(t, target, row, row_end, id, fragments);
    };
    using F = DepthFunc;
    if (!depth_test) {
        shaded = Rows::template rows<F::always, false>(t, target, row, row_end, id, fragments);
    } else {
        switch (target.depth_func) {
            case F::never: walk(std::integral_constant<F, F::never>{}); break;
            case F::less: walk(std::integral_constant<F, F::less>{}); break;
            case F::equal: walk(std::integral_constant<F, F::equal>{}); break;
            case F::lequal: walk(std::integral_constant<F, F::lequal>{}); break;
            case F::greater: walk(std::integral_constant<F, F::greater>{}); break;
            case F::notequal: walk(std::integral_constant<F, F::notequal>{}); break;
            case F::gequal: walk(std::integral_constant<F, F::gequal>{}); break;
            case F::always: walk(std::integral_constant<F, F::always>{}); break;
        }
    }
    counters.fragments += fragments;
    counters.shaded += shaded;
    return shaded;
}

}  // namespace

[[GLIM_FLATTEN]] std::uint64_t raster_deferred_small_baseline(const TriCoverage& t, const RasterTarget& target,
                                                              const RowBand& band, std::uint32_t id, bool depth_test,
                                                              RasterCounters& counters) {
    return raster_deferred_small<LaneRows<4>>(t, target, band, id, depth_test, counters);
}

[[GLIM_TARGET_AVX2, GLIM_FLATTEN]] std::uint64_t raster_deferred_small_avx2(const TriCoverage& t,
                                                                            const RasterTarget& target,
                                                                            const RowBand& band, std::uint32_t id,
                                                                            bool depth_test,
                                                                            RasterCounters& counters) {
    return raster_deferred_small<LaneRows<8>>(t, target, band, id, depth_test, counters);
}

std::uint64_t raster_deferred_small_avx512(const TriCoverage& t, const RasterTarget& target, const RowBand& band,
                                           std::uint32_t id, bool depth_test, RasterCounters& counters) {
#if defined(GLIM_HAVE_AVX512_ROWS)
    return raster_deferred_small<Avx512Rows>(t, target, band, id, depth_test, counters);
#else
    return raster_deferred_small_baseline(t, target, band, id, depth_test, counters);
#endif
}

}  // namespace glim::render
