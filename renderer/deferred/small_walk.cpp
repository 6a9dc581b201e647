#include "renderer/deferred/small_walk.hpp"

#include <algorithm>
#include <cmath>

#include "renderer/batch_plan.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

namespace {

#if defined(__x86_64__) || defined(__i386__)
#define GLIM_DEFERRED_WALK_AVX512 1

/// The walk: the three edge functions over the bounding box, a group of
/// lanes at a time, as raster_small_triangle evaluates them, with AVX-512
/// mask registers. A masked load or store touches only its lanes (the
/// others cannot fault), so a group needs no blend with what the buffers
/// held and no special case at a row's end. Evaluating edge functions over
/// the box needs no division per triangle, unlike a DDA of the exact spans,
/// and the walk needs mask registers to beat the general lane rasterizers,
/// so only AVX-512 has it.
///
/// Groups of 8 lanes (ymm) or 16 (zmm), one walk for both through the
/// lane types below, picked by cpu_prefers_512bit_vectors(). On CPUs that
/// execute 512-bit operations at full width, 16 lanes walk a 32-pixel box in
/// 2 groups a row instead of 4. Its own target
/// attribute, not GLIM_TARGET_AVX512: intrinsics need it even in builds
/// without flatten, and no vector crosses its boundary. Conversions, min
/// and max are written in their all-lanes masked forms: GCC 12's unmasked
/// ones pass an uninitialised vector as the masked-off source and warn.
#define GLIM_WALK_ISA GLIM_AVX512_INTRINSICS
#define GLIM_WALK_TARGET GLIM_WALK_ISA, gnu::always_inline

/// The operations of the walk on 8 lanes (AVX-512VL on ymm registers).
struct Lanes8 {
    static constexpr int width = 8;
    using F = __m256;
    using I = __m256i;
    using M = __mmask8;
    static constexpr M all = 0xff;

    [[GLIM_WALK_TARGET]] static I index() { return _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7); }
    [[GLIM_WALK_TARGET]] static I splat(std::int32_t v) { return _mm256_set1_epi32(v); }
    [[GLIM_WALK_TARGET]] static F splat(float v) { return _mm256_set1_ps(v); }
    [[GLIM_WALK_TARGET]] static I add(I a, I b) { return _mm256_add_epi32(a, b); }
    [[GLIM_WALK_TARGET]] static I mul(I a, I b) { return _mm256_mullo_epi32(a, b); }
    [[GLIM_WALK_TARGET]] static F add(F a, F b) { return _mm256_add_ps(a, b); }
    [[GLIM_WALK_TARGET]] static F sub(F a, F b) { return _mm256_sub_ps(a, b); }
    [[GLIM_WALK_TARGET]] static F mul(F a, F b) { return _mm256_mul_ps(a, b); }
    [[GLIM_WALK_TARGET]] static F to_float(I a) { return _mm256_maskz_cvtepi32_ps(all, a); }
    [[GLIM_WALK_TARGET]] static F max(F a, F b) { return _mm256_maskz_max_ps(all, a, b); }
    [[GLIM_WALK_TARGET]] static F min(F a, F b) { return _mm256_maskz_min_ps(all, a, b); }
    /// Bitwise a | b | c.
    [[GLIM_WALK_TARGET]] static I or3(I a, I b, I c) { return _mm256_ternarylogic_epi32(a, b, c, 0xfe); }
    [[GLIM_WALK_TARGET]] static M less_equal(I a, I b) { return _mm256_cmple_epi32_mask(a, b); }
    /// Whether every lane of a equals that of b.
    [[GLIM_WALK_TARGET]] static bool equal(I a, I b) { return _mm256_cmpneq_epi32_mask(a, b) == 0; }
    /// The lanes of m where a >= 0.
    [[GLIM_WALK_TARGET]] static M non_negative(M m, I a) {
        return _mm256_mask_cmpge_epi32_mask(m, a, _mm256_setzero_si256());
    }
    template <int Predicate>
    [[GLIM_WALK_TARGET]] static M compare(M m, F a, F b) {
        return _mm256_mask_cmp_ps_mask(m, a, b, Predicate);
    }
    [[GLIM_WALK_TARGET]] static F load(M m, const float* p) { return _mm256_maskz_loadu_ps(m, p); }
    [[GLIM_WALK_TARGET]] static void store(float* p, M m, F v) { _mm256_mask_storeu_ps(p, m, v); }
    [[GLIM_WALK_TARGET]] static void store_all(float* p, F v) { _mm256_store_ps(p, v); }
    [[GLIM_WALK_TARGET]] static void store(std::uint32_t* p, M m, I v) { _mm256_mask_storeu_epi32(p, m, v); }
    /// counts + 1 in the lanes of m.
    [[GLIM_WALK_TARGET]] static I count(I counts, M m) {
        return _mm256_mask_sub_epi32(counts, m, counts, _mm256_set1_epi32(-1));
    }
    /// The sum of the lanes (of counts, each at most a run of 16 triangles
    /// of 33 rows of 5 groups).
    [[GLIM_WALK_TARGET]] static std::uint64_t sum(I counts) {
        __m128i s = _mm_add_epi32(_mm256_maskz_extracti32x4_epi32(0xf, counts, 0),
                                  _mm256_maskz_extracti32x4_epi32(0xf, counts, 1));
        s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0x4e));
        s = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0xb1));
        return static_cast<std::uint32_t>(_mm_cvtsi128_si32(s));
    }
};

/// The same on 16 lanes (AVX-512F on zmm registers).
struct Lanes16 {
    static constexpr int width = 16;
    using F = __m512;
    using I = __m512i;
    using M = __mmask16;
    static constexpr M all = 0xffff;

    [[GLIM_WALK_TARGET]] static I index() {
        return _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    }
    [[GLIM_WALK_TARGET]] static I splat(std::int32_t v) { return _mm512_set1_epi32(v); }
    [[GLIM_WALK_TARGET]] static F splat(float v) { return _mm512_set1_ps(v); }
    [[GLIM_WALK_TARGET]] static I add(I a, I b) { return _mm512_add_epi32(a, b); }
    [[GLIM_WALK_TARGET]] static I mul(I a, I b) { return _mm512_mullo_epi32(a, b); }
    [[GLIM_WALK_TARGET]] static F add(F a, F b) { return _mm512_add_ps(a, b); }
    [[GLIM_WALK_TARGET]] static F sub(F a, F b) { return _mm512_sub_ps(a, b); }
    [[GLIM_WALK_TARGET]] static F mul(F a, F b) { return _mm512_mul_ps(a, b); }
    [[GLIM_WALK_TARGET]] static F to_float(I a) { return _mm512_maskz_cvtepi32_ps(all, a); }
    [[GLIM_WALK_TARGET]] static F max(F a, F b) { return _mm512_maskz_max_ps(all, a, b); }
    [[GLIM_WALK_TARGET]] static F min(F a, F b) { return _mm512_maskz_min_ps(all, a, b); }
    [[GLIM_WALK_TARGET]] static I or3(I a, I b, I c) { return _mm512_ternarylogic_epi32(a, b, c, 0xfe); }
    [[GLIM_WALK_TARGET]] static M less_equal(I a, I b) { return _mm512_cmple_epi32_mask(a, b); }
    [[GLIM_WALK_TARGET]] static bool equal(I a, I b) { return _mm512_cmpneq_epi32_mask(a, b) == 0; }
    [[GLIM_WALK_TARGET]] static M non_negative(M m, I a) {
        return _mm512_mask_cmpge_epi32_mask(m, a, _mm512_setzero_si512());
    }
    template <int Predicate>
    [[GLIM_WALK_TARGET]] static M compare(M m, F a, F b) {
        return _mm512_mask_cmp_ps_mask(m, a, b, Predicate);
    }
    [[GLIM_WALK_TARGET]] static F load(M m, const float* p) { return _mm512_maskz_loadu_ps(m, p); }
    [[GLIM_WALK_TARGET]] static void store(float* p, M m, F v) { _mm512_mask_storeu_ps(p, m, v); }
    [[GLIM_WALK_TARGET]] static void store_all(float* p, F v) { _mm512_store_ps(p, v); }
    [[GLIM_WALK_TARGET]] static void store(std::uint32_t* p, M m, I v) { _mm512_mask_storeu_epi32(p, m, v); }
    [[GLIM_WALK_TARGET]] static I count(I counts, M m) {
        return _mm512_mask_sub_epi32(counts, m, counts, _mm512_set1_epi32(-1));
    }
    [[GLIM_WALK_TARGET]] static std::uint64_t sum(I counts) {
        return Lanes8::sum(_mm256_add_epi32(_mm512_maskz_extracti32x8_epi32(0xff, counts, 0),
                                            _mm512_maskz_extracti32x8_epi32(0xff, counts, 1)));
    }
};

template <class L, DepthFunc Func>
[[GLIM_WALK_TARGET]] inline typename L::M depth_passes(typename L::M covered, typename L::F z,
                                                       typename L::F stored) {
    switch (Func) {
        case DepthFunc::never: return 0;
        case DepthFunc::less: return L::template compare<_CMP_LT_OQ>(covered, z, stored);
        case DepthFunc::equal: return L::template compare<_CMP_EQ_OQ>(covered, z, stored);
        case DepthFunc::lequal: return L::template compare<_CMP_LE_OQ>(covered, z, stored);
        case DepthFunc::greater: return L::template compare<_CMP_GT_OQ>(covered, z, stored);
        case DepthFunc::notequal: return L::template compare<_CMP_NEQ_UQ>(covered, z, stored);
        case DepthFunc::gequal: return L::template compare<_CMP_GE_OQ>(covered, z, stored);
        case DepthFunc::always: return covered;
    }
    return 0;
}

/// The most rows a small triangle covers (its extent is at most
/// small_triangle_pixels).
constexpr int max_walk_rows = small_triangle_pixels + 1;

/// The walk of a box `Groups` groups wide, over at most max_walk_rows
/// rows. With the group count known, the per-group constants and the edge
/// functions stay in registers, and a row costs only its groups, an add
/// per edge and group, and its depth. Adds one per covered pixel to the
/// lanes of `covered` and one per pixel that passed to those of `passed`:
/// the sums across lanes wait for the caller's last triangle.
template <class L, DepthFunc Func, bool Write, int Groups, bool Clamp>
[[GLIM_WALK_ISA]] void walk_box(const SmallTriangle& t, const RasterTarget& target, int row, int row_end,
                                std::uint32_t id, typename L::I& covered_lanes, typename L::I& passed_lanes) {
    using F = typename L::F;
    using I = typename L::I;
    using M = typename L::M;
    constexpr int W = L::width;
    // Per group of W columns from col_lo: the edge functions at the row,
    // the lanes inside the box, and z_dx (x - x0), so that a row adds only
    // its own terms. |E| < 2^28 over the box and the lanes beyond it
    // (SmallTriangle).
    I e[3][Groups], e_step[3];
    F z_offsets[Groups];
    M in_box[Groups];
    I at_row[3], a[3];
    for (int k = 0; k < 3; ++k) {
        e_step[k] = L::splat(t.b[k]);
        at_row[k] = L::splat(t.c[k] + t.b[k] * (row - t.row_begin));
        a[k] = L::splat(t.a[k]);
    }
    for (int g = 0; g < Groups; ++g) {
        const I offset = L::add(L::index(), L::splat(W * g));
        for (int k = 0; k < 3; ++k) e[k][g] = L::add(at_row[k], L::mul(offset, a[k]));
        in_box[g] = L::less_equal(offset, L::splat(t.col_hi - t.col_lo));
        const F x = L::to_float(L::add(offset, L::splat(t.col_lo)));
        z_offsets[g] = L::mul(L::splat(t.z.dx), L::sub(x, L::splat(t.x0)));
    }

    // Each row's depth at x0, z.base + z.dy (row - y0), computed W rows at
    // a time into a table the rows broadcast from: one load a row instead
    // of a conversion, three operations and a broadcast. The caller passes
    // at most max_walk_rows rows, so the last store ends before
    // max_walk_rows + W.
    alignas(64) float z_rows[max_walk_rows + W];
    for (int r = 0; r < row_end - row; r += W) {
        const F y = L::to_float(L::add(L::index(), L::splat(row + r)));
        L::store_all(z_rows + r, L::add(L::splat(t.z.base), L::mul(L::splat(t.z.dy), L::sub(y, L::splat(t.y0)))));
    }

    // One pointer walks the rows; the id plane is at a fixed distance from it.
    const std::size_t pitch = static_cast<std::size_t>(target.pitch);
    float* depth = target.depth + static_cast<std::size_t>(row) * pitch + t.col_lo;
    const std::ptrdiff_t to_ids = reinterpret_cast<char*>(target.deferred_ids) - reinterpret_cast<char*>(target.depth);
    const I id_lanes = L::splat(static_cast<std::int32_t>(id));
    const F zero = L::splat(0.0f), one = L::splat(1.0f);
    I passed = passed_lanes, covered = covered_lanes;
    const float* z_row_at = z_rows;
    for (const float* z_end = z_rows + (row_end - row); z_row_at < z_end; ++z_row_at, depth += pitch) {
        const F z_row = L::splat(*z_row_at);
        std::uint32_t* ids = reinterpret_cast<std::uint32_t*>(reinterpret_cast<char*>(depth) + to_ids);
        for (int g = 0; g < Groups; ++g) {
            // Covered where no edge function is negative: the OR of the three has no sign bit.
            const M cover = L::non_negative(in_box[g], L::or3(e[0][g], e[1][g], e[2][g]));
            for (int k = 0; k < 3; ++k) e[k][g] = L::add(e[k][g], e_step[k]);
            covered = L::count(covered, cover);
            M pass = cover;
            if constexpr (Func != DepthFunc::always || Write) {
                F z = L::add(z_row, z_offsets[g]);
                // raster_triangle's depth, clamped to [0, 1] (NaN to 0):
                // max(z, 0) is z > 0 ? z : 0, min(., 1) is . < 1 ? . : 1.
                if constexpr (Clamp) z = L::min(L::max(z, zero), one);
                pass = depth_passes<L, Func>(cover, z, L::load(cover, depth + W * g));
                if constexpr (Write) L::store(depth + W * g, pass, z);
            }
            L::store(ids + W * g, pass, id_lanes);
            passed = L::count(passed, pass);
        }
    }
    covered_lanes = covered;
    passed_lanes = passed;
}

/// walk_box for the box's group count (at most 33 columns: 3 groups of 16
/// or 5 of 8), max_walk_rows rows at a time (a small triangle has no more:
/// one call).
template <class L, DepthFunc Func, bool Write, bool Clamp = true>
[[GLIM_WALK_ISA]] void walk_box(const SmallTriangle& t, const RasterTarget& target, int row, int row_end,
                                std::uint32_t id, typename L::I& covered, typename L::I& passed) {
    static_assert((small_triangle_pixels + 1 + L::width - 1) / L::width <= 5);
    const int groups = (t.col_hi - t.col_lo) / L::width + 1;
    for (; row < row_end; row += max_walk_rows) {
        const int end = std::min(row_end, row + max_walk_rows);
        switch (groups) {
            case 1: walk_box<L, Func, Write, 1, Clamp>(t, target, row, end, id, covered, passed); break;
            case 2: walk_box<L, Func, Write, 2, Clamp>(t, target, row, end, id, covered, passed); break;
            case 3: walk_box<L, Func, Write, 3, Clamp>(t, target, row, end, id, covered, passed); break;
            case 4: walk_box<L, Func, Write, 4, Clamp>(t, target, row, end, id, covered, passed); break;
            default: walk_box<L, Func, Write, 5, Clamp>(t, target, row, end, id, covered, passed); break;
        }
    }
}

/// The walk of the rows [row, row_end) of `t` for the batch's depth state
/// (Func: its depth function as a type, as with_depth_func passes it),
/// the clamp left out where it changes nothing (inside_unit: every depth
/// of the rows lies in (0, 1)).
template <class L, class Func>
[[GLIM_WALK_ISA]] void walk_rows(Func, const SmallTriangle& t, const RasterTarget& target, int row, int row_end,
                                 std::uint32_t id, bool inside_unit, typename L::I& covered, typename L::I& passed) {
    constexpr DepthFunc f = Func::value;
    if constexpr (f == DepthFunc::less || f == DepthFunc::lequal) {
        if (target.ops.depth_write && inside_unit)
            return walk_box<L, f, true, false>(t, target, row, row_end, id, covered, passed);
    }
    if (target.ops.depth_write) return walk_box<L, f, true>(t, target, row, row_end, id, covered, passed);
    walk_box<L, f, false>(t, target, row, row_end, id, covered, passed);
}

/// The rows of `t` in `band`, through the walk for the batch's depth state.
template <class L>
[[GLIM_WALK_ISA]] std::uint64_t raster_deferred_small(const SmallTriangle& t, const RasterTarget& target,
                                                      const RowBand& band, std::uint32_t id, bool depth_test,
                                                      RasterCounters& counters) {
    const int row = std::max(t.row_begin, band.begin), row_end = std::min(t.row_end, band.end);
    if (row >= row_end) return 0;
    typename L::I covered = L::splat(0), passed = L::splat(0);
    if (!depth_test) {
        walk_box<L, DepthFunc::always, false>(t, target, row, row_end, id, covered, passed);
    } else {
        const bool inside_unit = depths_inside_unit(t, row, row_end);
        with_depth_func(target.ops.depth_func, [&](auto func) {
            walk_rows<L>(func, t, target, row, row_end, id, inside_unit, covered, passed);
        });
    }
    const std::uint64_t shaded = L::sum(passed);
    counters.fragments += L::sum(covered);
    counters.shaded += shaded;
    return shaded;
}

/// Lanes [first, last) of `lanes`, all small, in order: each one's record
/// and walk, and its record dropped again if no fragment passed.
template <class L, class Func>
[[GLIM_WALK_ISA]] void walk_small_run(Func func, const SmallLanes& lanes, int first, int last,
                                      const DeferredHeader* faces, std::size_t record_size,
                                      const RasterTarget& target, const RowBand& band, bool depth_test,
                                      RasterCounters& counters) {
    using I = typename L::I;
    I covered = L::splat(0), passed = L::splat(0);
    DeferredArena& arena = *target.deferred;
    for (int k = first; k < last; ++k) {
        const SmallTriangle t = lanes.triangle(k);
        const int row = std::max(t.row_begin, band.begin), row_end = std::min(t.row_end, band.end);
        if (row >= row_end) continue;
        std::uint32_t id;
        std::byte* record = arena.push_bytes(record_size, id);
        write_vertices_header(record, faces[(lanes.back >> k) & 1u], t.x0, t.y0);
        lanes.write_vertices(k, record + sizeof(DeferredHeader));
        const I before = passed;
        if (!depth_test)
            walk_box<L, DepthFunc::always, false>(t, target, row, row_end, id, covered, passed);
        else
            walk_rows<L>(func, t, target, row, row_end, id, ((lanes.inside_unit >> k) & 1u) != 0, covered, passed);
        if (L::equal(passed, before)) arena.truncate(id);
    }
    counters.fragments += L::sum(covered);
    counters.shaded += L::sum(passed);
}

template <class L>
void deferred_small_run(const SmallLanes& lanes, int first, int last, const DeferredHeader* faces,
                        std::size_t record_size, const RasterTarget& target, const RowBand& band, bool depth_test,
                        RasterCounters& counters) {
    with_depth_func(depth_test ? target.ops.depth_func : DepthFunc::always, [&](auto func) {
        walk_small_run<L>(func, lanes, first, last, faces, record_size, target, band, depth_test, counters);
    });
}

#endif

}  // namespace

#if defined(GLIM_DEFERRED_WALK_AVX512)
namespace {
bool walks_sixteen_lanes(DeferredWalkLanes lanes) {
    return lanes == DeferredWalkLanes::sixteen ||
           (lanes == DeferredWalkLanes::cpu_preference && cpu_prefers_512bit_vectors());
}
}  // namespace
#endif

DeferredSmallFn deferred_small_walk(SimdKernels kernels, DeferredWalkLanes lanes) {
#if defined(GLIM_DEFERRED_WALK_AVX512)
    if (kernels != SimdKernels::avx512) return nullptr;
    return walks_sixteen_lanes(lanes) ? &raster_deferred_small<Lanes16> : &raster_deferred_small<Lanes8>;
#else
    (void)kernels;
    (void)lanes;
    return nullptr;
#endif
}

DeferredRunFn deferred_run_walk(SimdKernels kernels, DeferredWalkLanes lanes) {
#if defined(GLIM_DEFERRED_WALK_AVX512)
    if (kernels != SimdKernels::avx512) return nullptr;
    return walks_sixteen_lanes(lanes) ? &deferred_small_run<Lanes16> : &deferred_small_run<Lanes8>;
#else
    (void)kernels;
    (void)lanes;
    return nullptr;
#endif
}

}  // namespace glim::render
