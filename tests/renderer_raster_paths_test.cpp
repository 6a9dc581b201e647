// The rasterizers of renderer/ against each other: the scalar edge walk
// (raster_triangle, the reference explanations probe), the bounding-box
// lanes for small triangles, the span lanes for larger ones and deferred
// shading's walk of small triangles (raster_deferred) must produce the same
// pixels, depths and deferred ids, bit for bit, for any triangle, depth
// function and band.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "renderer/batch_plan.hpp"
#include "renderer/deferred/small_walk.hpp"
#include "renderer/raster_small.hpp"

using namespace glim::render;

namespace {

/// Packs the low bits of two perspective-corrected varyings into a colour,
/// so that any difference in their arithmetic shows.
struct BitsShader {
    static constexpr int varyings = 2;
    static constexpr bool deferred = false;
    static std::uint32_t bits(float v) {
        std::uint32_t u;
        std::memcpy(&u, &v, sizeof u);
        return u;
    }
    RGBA8 shade(const float* v) const {
        const std::uint32_t a = bits(v[0]), b = bits(v[1]);
        return RGBA8{static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(a >> 8), static_cast<std::uint8_t>(b),
                     static_cast<std::uint8_t>(b >> 8)};
    }
    template <int W>
    simd::U<W> shade_lanes(const simd::F<W>* v) const {
        simd::U<W> out{};
        for (int k = 0; k < W; ++k) {
            const float lane[2] = {v[0][k], v[1][k]};
            const RGBA8 c = shade(lane);
            out[k] = static_cast<std::uint32_t>(c.r) | c.g << 8 | c.b << 16 | static_cast<std::uint32_t>(c.a) << 24;
        }
        return out;
    }
};

/// Deferred shading: the rasterizers only record the triangle per pixel.
struct DeferredBitsShader : BitsShader {
    static constexpr bool deferred = true;
    using Record = DeferredRecord<2>;
    void defer(const TriSetup<2>& t, DeferredRecord<2>& d) const {
        d.header.x0 = t.x0;
        d.header.y0 = t.y0;
        d.header.oow = t.oow;
        d.var[0] = t.var[0];
        d.var[1] = t.var[1];
    }
};

struct Buffers {
    std::vector<RGBA8> color;
    std::vector<float> depth;
    std::vector<std::uint32_t> ids;
    std::vector<float> records;  // x0 and y0 of each deferred record
    std::uint64_t fragments = 0, shaded = 0;
    bool operator==(const Buffers& o) const {
        return std::memcmp(color.data(), o.color.data(), color.size() * sizeof(RGBA8)) == 0 &&
               std::memcmp(depth.data(), o.depth.data(), depth.size() * sizeof(float)) == 0 && ids == o.ids &&
               records == o.records && fragments == o.fragments && shaded == o.shaded;
    }
};

// deferred_small: raster_deferred_small_triangle through `deferred_walk`.
enum class Path { scalar, small_lanes, span_lanes, deferred_small };

constexpr int width = 83, height = 70;  // rows end mid-group for 4, 8 and 16 lanes

template <class Shader, int W>
Buffers draw(Path path, const std::vector<TriSetup<2>>& tris, DepthFunc func, bool write, const RowBand& band,
             const std::vector<float>& initial_depth, DeferredSmallFn deferred_walk = nullptr) {
    Buffers b;
    b.color.assign(static_cast<std::size_t>(width) * height, RGBA8{1, 2, 3, 4});
    b.depth = initial_depth;
    b.ids.assign(b.color.size(), 7);
    RasterTarget target;
    target.color = b.color.data();
    target.depth = b.depth.data();
    target.width = width;
    target.pitch = width;
    target.ops.depth_func = func;
    target.ops.depth_write = write;
    target.deferred_ids = b.ids.data();  // a colour store clears the pixel's id
    DeferredArena deferred;
    target.deferred = &deferred;
    RasterCounters counters;
    const Shader shader;
    auto raster = [&](auto depth_test) {
        constexpr bool test = decltype(depth_test)::value;
        for (const TriSetup<2>& t : tris) {
            if (path == Path::scalar) raster_triangle<Shader, test>(t, shader, target, band, counters);
            else if (path == Path::deferred_small) {
                if constexpr (Shader::deferred) {
                    if (t.small) {
                        const std::uint32_t id = push_deferred(deferred, shader, t);
                        raster_deferred_small_triangle(deferred_walk, small_triangle_from(t), id, target, band, test,
                                                       counters);
                    }
                }
            }
            else if (path == Path::span_lanes) raster_span_triangle<Shader, test, W>(t, shader, target, band, counters);
            else if (t.small) raster_small_triangle<Shader, test, W>(t, shader, target, band, counters);
        }
    };
    // Depth function `never` stands for GL_DEPTH_TEST disabled as well.
    if (func == DepthFunc::never && !write) raster(std::false_type{});
    else raster(std::true_type{});
    // The records in order: every record of the arena is a DeferredRecord<2>.
    for (std::uint32_t id = 0; id * DeferredArena::unit < deferred.bytes();
         id += sizeof(DeferredRecord<2>) / DeferredArena::unit) {
        const DeferredHeader& h = deferred_record<DeferredHeader>(deferred.data(), id);
        b.records.push_back(h.x0);
        b.records.push_back(h.y0);
    }
    b.fragments = counters.fragments;
    b.shaded = counters.shaded;
    return b;
}

template <class Shader>
void compare_paths(const std::vector<TriSetup<2>>& tris, DepthFunc func, bool write, const RowBand& band,
                   const std::vector<float>& initial_depth) {
    const Buffers ref = draw<Shader, 1>(Path::scalar, tris, func, write, band, initial_depth);
    CHECK(draw<Shader, 4>(Path::span_lanes, tris, func, write, band, initial_depth) == ref);
    CHECK(draw<Shader, 8>(Path::span_lanes, tris, func, write, band, initial_depth) == ref);
    // The bounding-box lanes take small triangles only: compare on those.
    std::vector<TriSetup<2>> only_small;
    for (const TriSetup<2>& t : tris)
        if (t.small) only_small.push_back(t);
    const Buffers small_ref = draw<Shader, 1>(Path::scalar, only_small, func, write, band, initial_depth);
    CHECK(draw<Shader, 4>(Path::small_lanes, only_small, func, write, band, initial_depth) == small_ref);
    CHECK(draw<Shader, 8>(Path::small_lanes, only_small, func, write, band, initial_depth) == small_ref);
    // Deferred shading's own walks of small triangles, where this CPU has them.
    if constexpr (Shader::deferred) {
        for (const DeferredWalkLanes lanes : {DeferredWalkLanes::eight, DeferredWalkLanes::sixteen})
            if (const DeferredSmallFn walk = deferred_small_walk(usable_kernels(SimdKernels::best), lanes))
                CHECK(draw<Shader, 1>(Path::deferred_small, only_small, func, write, band, initial_depth, walk) ==
                      small_ref);
    }
}

/// A depth buffer of uniform random depths in [0, 1).
std::vector<float> uniform_depths(std::mt19937& rng) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<float> depth(static_cast<std::size_t>(width) * height);
    for (float& d : depth) d = unit(rng);
    return depth;
}

/// A random triangle of vertices within r of (cx, cy), with depths from
/// `depth()`, set up into `t`; false when it has no area or no pixel row.
template <class Depth>
bool random_triangle(std::mt19937& rng, float cx, float cy, float r, Depth&& depth, TriSetup<2>& t) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    SetupVertex<2> v[3];
    for (SetupVertex<2>& sv : v) {
        const float wx = cx + (unit(rng) - 0.5f) * 2.0f * r, wy = cy + (unit(rng) - 0.5f) * 2.0f * r;
        sv.X = snap(wx);
        sv.Y = snap(wy);
        sv.x = wx - 0.5f;
        sv.y = wy - 0.5f;
        sv.z = depth();
        sv.oow = 0.2f + unit(rng);
        sv.var[0] = unit(rng) * sv.oow;
        sv.var[1] = (unit(rng) - 0.5f) * 100.0f * sv.oow;
    }
    const std::int64_t area = fixed_area(v[0], v[1], v[2]);
    const Scissor scissor{0, 0, width - 1, height - 1};
    return area != 0 && setup_triangle(v[0], v[1], v[2], area, scissor, t);
}

}  // namespace

TEST_CASE("scalar, bounding-box and span rasterizers agree bit for bit", "[renderer][raster]") {
    std::mt19937 rng(20261214);
    std::uniform_real_distribution<float> pos(-8.0f, static_cast<float>(width) + 8.0f);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_real_distribution<float> size(1.0f, 40.0f);
    const std::vector<float> initial_depth = uniform_depths(rng);

    int small = 0, large = 0;
    for (int round = 0; round < 40; ++round) {
        std::vector<TriSetup<2>> tris;
        while (tris.size() < 60) {
            // Mostly triangles near a random centre, some of them small.
            const float cx = pos(rng), cy = pos(rng), r = size(rng);
            TriSetup<2> t;
            // Some depths outside [0, 1]: clamped.
            if (!random_triangle(rng, cx, cy, r, [&] { return unit(rng) * 1.2f - 0.1f; }, t)) continue;
            (t.small ? small : large) += 1;
            tris.push_back(t);
        }
        const auto func = static_cast<DepthFunc>(round % 8);
        const bool write = round % 3 != 0;
        // Every row, and bands that start and end inside triangles.
        const RowBand bands[] = {RowBand{}, RowBand::of(0), RowBand::of(1), RowBand{17, 50}};
        for (const RowBand& band : bands) {
            compare_paths<BitsShader>(tris, func, write, band, initial_depth);
            compare_paths<DeferredBitsShader>(tris, func, write, band, initial_depth);
        }
    }
    // Both kinds were exercised.
    CHECK(small > 200);
    CHECK(large > 200);
    std::printf("[raster_paths] deferred small-triangle walk: %s\n",
                deferred_small_walk(usable_kernels(SimdKernels::best)) ? "compared (AVX-512, 8 and 16 lanes)"
                                                                       : "none on this CPU");
}

// The deferred walk leaves out the depth clamp where every depth of a box
// provably lies inside (0, 1) (depths_inside_unit): depths at and near the
// ends of the interval, and steep ones, must still give the clamped bits.
TEST_CASE("the deferred walk's depths near 0 and 1 match the clamped rasterizer", "[renderer][raster]") {
    std::mt19937 rng(20261218);
    std::uniform_real_distribution<float> pos(0.0f, static_cast<float>(width));
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_real_distribution<float> size(1.0f, 16.0f);
    constexpr float margin = 1.0f / 1024.0f;
    const float edges[] = {0.0f,   margin - 1e-6f, margin, margin + 1e-6f, 0.5f, 1.0f - margin - 1e-6f,
                           1.0f - margin, 1.0f - margin + 1e-6f, 1.0f, -1e-7f, 1.0f + 1e-7f};
    auto near_edge = [&] { return edges[static_cast<std::size_t>(unit(rng) * 10.999f)]; };
    std::vector<float> initial_depth(static_cast<std::size_t>(width) * height);
    for (float& d : initial_depth) d = unit(rng) < 0.5f ? near_edge() : unit(rng);
    int small = 0;
    for (int round = 0; round < 24; ++round) {
        std::vector<TriSetup<2>> tris;
        while (tris.size() < 60) {
            const float cx = pos(rng), cy = pos(rng), r = size(rng);
            TriSetup<2> t;
            if (!random_triangle(rng, cx, cy, r, near_edge, t) || !t.small) continue;
            ++small;
            tris.push_back(t);
        }
        // Less and lequal with writes take the unclamped walk; the others
        // compare the clamped one on the same triangles.
        const DepthFunc funcs[] = {DepthFunc::less, DepthFunc::lequal, DepthFunc::greater, DepthFunc::always};
        const DepthFunc func = funcs[round % 4];
        const bool write = round % 5 != 4;
        compare_paths<DeferredBitsShader>(tris, func, write, RowBand{}, initial_depth);
    }
    CHECK(small == 24 * 60);
}

// Deferred shading sets up unclipped small triangles straight for its walk
// (setup_small_triangle), with horizontal edges as edge functions rather
// than bounds on rows: it must cover exactly setup_triangle's pixels, with
// the same depth plane. Vertices on a quarter-pixel grid put edges
// through pixel centres, make horizontal and vertical edges common, and a
// scissor smaller than the frame cuts boxes.
TEST_CASE("setup_small_triangle covers setup_triangle's pixels", "[renderer][raster]") {
    std::mt19937 rng(20261218);
    std::uniform_int_distribution<int> quarter(-8, 4 * 40);
    std::uniform_int_distribution<int> offset(-4 * 20, 4 * 20);
    std::uniform_int_distribution<int> pick(0, 3);
    const Scissor scissor{3, 2, 35, 30};
    int small = 0, large = 0, empty = 0, horizontal = 0;
    for (int n = 0; n < 20000; ++n) {
        SetupVertex<0> v[3];
        const int cx = quarter(rng), cy = quarter(rng);
        for (SetupVertex<0>& sv : v) {
            const float wx = static_cast<float>(cx + offset(rng)) * 0.25f;
            float wy = static_cast<float>(cy + offset(rng)) * 0.25f;
            if (&sv != v && pick(rng) == 0) wy = (&sv)[-1].y + 0.5f;  // a horizontal edge
            sv.X = snap(wx);
            sv.Y = snap(wy);
            sv.x = wx - 0.5f;
            sv.y = wy - 0.5f;
            sv.z = static_cast<float>(pick(rng)) * 0.3f + static_cast<float>(offset(rng)) * 0.001f;
            sv.oow = 1.0f;
        }
        const std::int64_t area = fixed_area(v[0], v[1], v[2]);
        if (area == 0) continue;
        horizontal += v[0].Y == v[1].Y || v[1].Y == v[2].Y || v[2].Y == v[0].Y;
        TriSetup<0> ref;
        const bool any_row = setup_triangle(v[0], v[1], v[2], area, scissor, ref);
        SmallTriangle t;
        const SmallSetup kind = setup_small_triangle(v[0], v[1], v[2], area, scissor, t);
        if (kind == SmallSetup::empty) {
            ++empty;
            CHECK_FALSE(any_row);
            continue;
        }
        if (kind == SmallSetup::large) {
            ++large;
            CHECK((!any_row || !ref.small));
            continue;
        }
        ++small;
        if (any_row) {
            REQUIRE(ref.small);
            CHECK(std::memcmp(&ref.z, &t.z, sizeof t.z) == 0);
            CHECK(ref.x0 == t.x0);
            CHECK(ref.y0 == t.y0);
        }
        // Every pixel of the scissor, covered by both or by neither.
        const EdgeFunctions e = edge_functions(ref);
        int mismatches = 0;
        for (int j = scissor.y0; j <= scissor.y1; ++j) {
            for (int i = scissor.x0; i <= scissor.x1; ++i) {
                bool by_ref = any_row && j >= ref.row_begin && j < ref.row_end && i >= ref.col_lo && i <= ref.col_hi;
                for (int k = 0; k < 3 && by_ref; ++k) by_ref = e.a[k] * i + e.b[k] * j + e.c[k] >= 0;
                bool by_small = j >= t.row_begin && j < t.row_end && i >= t.col_lo && i <= t.col_hi;
                for (int k = 0; k < 3 && by_small; ++k)
                    by_small = std::int64_t{t.a[k]} * (i - t.col_lo) + std::int64_t{t.b[k]} * (j - t.row_begin) +
                                   t.c[k] >= 0;
                mismatches += by_ref != by_small;
            }
        }
        CHECK(mismatches == 0);
    }
    std::printf("[raster_paths] setup_small_triangle: %d small, %d large, %d empty, %d with a horizontal edge\n",
                small, large, empty, horizontal);
    CHECK(small > 5000);
    CHECK(large > 1000);
    CHECK(empty > 500);
    CHECK(horizontal > 3000);
}

namespace {

/// Lane k of `lanes` set to the small triangle t, as small_setup_batch
/// sets a small lane up (vertices made up: the walk only copies them).
void set_lane(SmallLanes& lanes, int k, const SmallTriangle& t, bool back) {
    lanes.kind[k] = SmallSetup::small;
    lanes.row_begin[k] = t.row_begin;
    lanes.row_end[k] = t.row_end;
    lanes.col_lo[k] = t.col_lo;
    lanes.col_hi[k] = t.col_hi;
    for (int e = 0; e < 3; ++e) {
        lanes.a[e][k] = t.a[e];
        lanes.b[e][k] = t.b[e];
        lanes.c[e][k] = t.c[e];
        lanes.index[e][k] = static_cast<std::uint32_t>(100 * k + e);
        lanes.x[e][k] = e == 0 ? t.x0 : static_cast<float>(k + e);
        lanes.y[e][k] = e == 0 ? t.y0 : static_cast<float>(k - e);
        lanes.oow[e][k] = 0.5f + static_cast<float>(e);
    }
    lanes.z_base[k] = t.z.base;
    lanes.z_dx[k] = t.z.dx;
    lanes.z_dy[k] = t.z.dy;
    const std::uint32_t bit = 1u << k;
    lanes.back = back ? lanes.back | bit : lanes.back & ~bit;
    lanes.inside_unit = depths_inside_unit(t, t.row_begin, t.row_end) ? lanes.inside_unit | bit
                                                                      : lanes.inside_unit & ~bit;
}

struct WalkResult {
    std::vector<float> depth;
    std::vector<std::uint32_t> ids;
    std::vector<std::byte> records;
    std::uint64_t fragments = 0, shaded = 0;
};

using RunRecord = DeferredRecord<10>;  // room for DeferredVertices

/// Every lane of `chunks` (all small) walked one by one (`walk`) or a run of
/// consecutive lanes at a time (`run`, in runs of `run_length`).
WalkResult walk_lanes(const std::vector<SmallLanes>& chunks, DeferredSmallFn walk, DeferredRunFn run, int run_length,
                      DepthFunc func, bool write, bool depth_test, const RowBand& band,
                      const std::vector<float>& initial_depth) {
    WalkResult r;
    r.depth = initial_depth;
    r.ids.assign(initial_depth.size(), 7);
    RasterTarget target;
    target.depth = r.depth.data();
    target.width = width;
    target.pitch = width;
    target.ops.depth_func = func;
    target.ops.depth_write = write;
    target.deferred_ids = r.ids.data();
    DeferredArena arena;
    target.deferred = &arena;
    RasterCounters counters;
    DeferredHeader faces[2]{};
    faces[0].face = 0;
    faces[1].face = 1;
    for (const SmallLanes& lanes : chunks) {
        if (run) {
            for (int first = 0; first < SmallLanes::n; first += run_length)
                run(lanes, first, std::min(SmallLanes::n, first + run_length), faces, sizeof(RunRecord), target,
                    band, depth_test, counters);
            continue;
        }
        for (int k = 0; k < SmallLanes::n; ++k) {
            const SmallTriangle t = lanes.triangle(k);
            // The records of triangles without a row in the band are pushed and dropped again.
            std::uint32_t id;
            std::byte* record = arena.push_bytes(sizeof(RunRecord), id);
            write_vertices_header(record, faces[(lanes.back >> k) & 1u], t.x0, t.y0);
            lanes.write_vertices(k, record + sizeof(DeferredHeader));
            raster_deferred_small_triangle(walk, t, id, target, band, depth_test, counters);
        }
    }
    // What the walks wrote of each record: its header and vertices (the
    // rest of a RunRecord is never set).
    for (std::size_t at = 0; at < arena.bytes(); at += sizeof(RunRecord))
        r.records.insert(r.records.end(), arena.data() + at,
                         arena.data() + at + sizeof(DeferredHeader) + sizeof(DeferredVertices));
    r.fragments = counters.fragments;
    r.shaded = counters.shaded;
    return r;
}

}  // namespace

// The deferred walk of a run of small triangles (deferred_run_walk) must
// leave exactly what walking each triangle with its own record does: the
// same depths, ids, records (those that no fragment passed dropped again)
// and counts, for any depth state, band and run length.
TEST_CASE("the deferred run walk matches the walk of each small triangle", "[renderer][raster]") {
    const SimdKernels kernels = usable_kernels(SimdKernels::best);
    if (!deferred_run_walk(kernels)) {
        std::printf("[raster_paths] deferred run walk: none on this CPU\n");
        return;
    }
    std::mt19937 rng(20261219);
    std::uniform_real_distribution<float> pos(-4.0f, static_cast<float>(width) + 4.0f);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::uniform_real_distribution<float> size(1.0f, 16.0f);
    const std::vector<float> initial_depth = uniform_depths(rng);
    std::uint64_t dropped = 0, kept = 0;
    for (int round = 0; round < 32; ++round) {
        std::vector<SmallLanes> chunks(4);
        for (SmallLanes& lanes : chunks) {
            lanes.back = lanes.inside_unit = 0;
            for (int k = 0; k < SmallLanes::n;) {
                TriSetup<2> t;
                const float cx = pos(rng), cy = pos(rng), r = size(rng);
                if (!random_triangle(rng, cx, cy, r, [&] { return unit(rng) * 1.2f - 0.1f; }, t) || !t.small) continue;
                set_lane(lanes, k++, small_triangle_from(t), unit(rng) < 0.3f);
            }
        }
        const auto func = static_cast<DepthFunc>(round % 8);
        const bool write = round % 3 != 0, depth_test = round % 5 != 4;
        const RowBand band = round % 2 == 0 ? RowBand{} : RowBand{17, 50};
        for (const DeferredWalkLanes lanes : {DeferredWalkLanes::eight, DeferredWalkLanes::sixteen}) {
            const WalkResult ref = walk_lanes(chunks, deferred_small_walk(kernels, lanes), nullptr, 0, func, write,
                                              depth_test, band, initial_depth);
            for (const int run_length : {1, 5, 16}) {
                const WalkResult run = walk_lanes(chunks, nullptr, deferred_run_walk(kernels, lanes), run_length,
                                                  func, write, depth_test, band, initial_depth);
                CHECK(std::memcmp(run.depth.data(), ref.depth.data(), ref.depth.size() * sizeof(float)) == 0);
                CHECK(run.ids == ref.ids);
                CHECK(run.records == ref.records);
                CHECK(run.fragments == ref.fragments);
                CHECK(run.shaded == ref.shaded);
            }
            const std::size_t records = ref.records.size() / (sizeof(DeferredHeader) + sizeof(DeferredVertices));
            kept += records;
            dropped += chunks.size() * SmallLanes::n - records;
        }
    }
    std::printf("[raster_paths] deferred run walk: %llu records kept, %llu dropped\n",
                static_cast<unsigned long long>(kept), static_cast<unsigned long long>(dropped));
    CHECK(kept > 1000);
    CHECK(dropped > 1000);
}

// small_setup_batch's lanes against setup_small_triangle, on the triangles
// of a vertex array as bin_stage bins them: every field of a small lane bit
// for bit, the same kind for every lane whose coordinates the lanes hold
// (others may only be `large`), clipped entries `large`, and inside_unit as
// depths_inside_unit over the box.
TEST_CASE("the set-up of 16 small triangles at once matches setup_small_triangle", "[renderer][raster]") {
    const SmallSetupFn setup = small_setup_batch(usable_kernels(SimdKernels::best));
    if (!setup) {
        std::printf("[raster_paths] 16-lane small set-up: none on this CPU\n");
        return;
    }
    std::mt19937 rng(20261220);
    std::uniform_int_distribution<int> quarter(-8, 4 * 40);
    std::uniform_int_distribution<int> offset(-4 * 20, 4 * 20);
    std::uniform_int_distribution<int> pick(0, 15);
    const Scissor scissor{3, 2, 35, 30};
    // Window positions as position_stage makes them, some far or not finite.
    std::vector<PostVertex> post(3000);
    for (std::size_t v = 0; v < post.size(); ++v) {
        PostVertex& pv = post[v];
        const int cx = quarter(rng), cy = quarter(rng);
        float wx = static_cast<float>(cx + offset(rng)) * 0.25f, wy = static_cast<float>(cy + offset(rng)) * 0.25f;
        const int odd = pick(rng);
        if (odd == 0) wx = 3.0e6f;
        if (odd == 1) wy = -std::numeric_limits<float>::infinity();
        if (odd == 2) wx = std::numeric_limits<float>::quiet_NaN();
        pv.x = wx - 0.5f;
        pv.y = wy - 0.5f;
        if (v > 0 && (odd == 3 || odd == 4)) pv.y = post[v - 1].y;  // a horizontal edge between neighbours
        pv.z = static_cast<float>(pick(rng)) * 0.1f - 0.3f + static_cast<float>(offset(rng)) * 0.001f;
        pv.oow = 1.0f / static_cast<float>(1 + pick(rng));
        pv.X = static_cast<std::int32_t>(std::lrintf(pv.x * static_cast<float>(subpixel_one)));
        pv.Y = static_cast<std::int32_t>(std::lrintf(pv.y * static_cast<float>(subpixel_one)));
    }
    // Triangles mostly of nearby vertices (small ones), some of any three.
    std::uniform_int_distribution<std::uint32_t> any(0, static_cast<std::uint32_t>(post.size()) - 1);
    std::uniform_int_distribution<int> near(-6, 6);
    std::vector<std::uint32_t> indices;
    std::vector<BinnedTriangle> binned;
    for (std::uint32_t t = 0; binned.size() < 40000; ++t) {
        const std::uint32_t i0 = any(rng);
        auto around = [&] {
            if (pick(rng) == 0) return any(rng);
            const std::int64_t i = static_cast<std::int64_t>(i0) + near(rng);
            const std::int64_t last = static_cast<std::int64_t>(post.size()) - 1;
            return static_cast<std::uint32_t>(std::clamp<std::int64_t>(i, 0, last));
        };
        const std::uint32_t tri[3] = {i0, around(), around()};
        indices.insert(indices.end(), tri, tri + 3);
        const PostVertex &a = post[tri[0]], &b = post[tri[1]], &c = post[tri[2]];
        BinnedTriangle bt{};
        bt.triangle = t;
        const std::int64_t ax = a.X, ay = a.Y, bx = b.X, by = b.Y, cx = c.X, cy = c.Y;
        bt.area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
        if (bt.area == 0) continue;
        bt.flags = (pick(rng) < 4 ? BinnedTriangle::back : 0u) | (pick(rng) == 0 ? BinnedTriangle::clipped : 0u);
        binned.push_back(bt);
    }
    int counts[3] = {}, only_large = 0, clipped = 0, outside = 0, horizontal = 0;
    std::uniform_int_distribution<int> chunk(1, small_setup_lanes);
    for (std::size_t first = 0; first < binned.size();) {
        const std::size_t left = binned.size() - first;
        const int n = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(chunk(rng)), left));
        SmallLanes lanes;
        setup(post.data(), indices.data(), binned.data() + first, n, scissor, lanes);
        for (int k = 0; k < n; ++k) {
            const BinnedTriangle& bt = binned[first + static_cast<std::size_t>(k)];
            const std::uint32_t* idx = indices.data() + 3 * static_cast<std::size_t>(bt.triangle);
            if ((bt.flags & BinnedTriangle::clipped) != 0) {
                ++clipped;
                CHECK(lanes.kind[k] == SmallSetup::large);
                continue;
            }
            SmallTriangle ref;
            const SmallSetup kind =
                setup_small_triangle(post[idx[0]], post[idx[1]], post[idx[2]], bt.area, scissor, ref);
            bool held = true;
            for (int j = 0; j < 3; ++j)
                held = held && std::abs(std::int64_t{post[idx[j]].X}) <= (1 << 29) &&
                       std::abs(std::int64_t{post[idx[j]].Y}) <= (1 << 29);
            outside += !held;
            if (!held && lanes.kind[k] == SmallSetup::large) {
                ++only_large;
                continue;
            }
            REQUIRE(lanes.kind[k] == kind);
            ++counts[static_cast<int>(kind)];
            if (kind != SmallSetup::small) continue;
            const std::int32_t y0 = post[idx[0]].Y, y1 = post[idx[1]].Y, y2 = post[idx[2]].Y;
            horizontal += y0 == y1 || y1 == y2 || y2 == y0;
            const SmallTriangle t = lanes.triangle(k);
            CHECK(std::memcmp(&t, &ref, sizeof t) == 0);
            CHECK(((lanes.inside_unit >> k) & 1u) == (depths_inside_unit(ref, ref.row_begin, ref.row_end) ? 1u : 0u));
            CHECK(((lanes.back >> k) & 1u) == ((bt.flags & BinnedTriangle::back) != 0 ? 1u : 0u));
            DeferredVertices v;
            lanes.write_vertices(k, reinterpret_cast<std::byte*>(&v));
            for (int j = 0; j < 3; ++j) {
                CHECK(v.index[j] == idx[j]);
                CHECK(std::memcmp(&v.x[j], &post[idx[j]].x, sizeof(float)) == 0);
                CHECK(std::memcmp(&v.y[j], &post[idx[j]].y, sizeof(float)) == 0);
                CHECK(std::memcmp(&v.oow[j], &post[idx[j]].oow, sizeof(float)) == 0);
            }
        }
        first += static_cast<std::size_t>(n);
    }
    std::printf("[raster_paths] 16-lane small set-up: %d small (%d with a horizontal edge), %d large, %d empty, "
                "%d clipped, %d with a far vertex (%d of them left to setup_triangle)\n",
                counts[1], horizontal, counts[2], counts[0], clipped, outside, only_large);
    CHECK(counts[static_cast<int>(SmallSetup::small)] > 5000);
    CHECK(counts[static_cast<int>(SmallSetup::large)] > 1000);
    CHECK(counts[static_cast<int>(SmallSetup::empty)] > 1000);
    CHECK(outside > 1000);
    CHECK(horizontal > 500);
}
