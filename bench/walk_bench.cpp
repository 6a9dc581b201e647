// The walk of deferred (Phong) shading's small triangles, on its own: what a
// layer of overdraw costs per row and per triangle, without the frame around
// it (vertex stage, binning, set-up, threads, resolve). A layer of the
// overdraw benchmark is about 0.12 ms of a 4 ms frame, and the host's noise
// moves whole frames by more than a change to the walk does; here the
// minimum of many repetitions over data in the core's cache resolves a few
// per cent.
//
// The triangles are those of the overdraw benchmark: quads 32 pixels wide,
// split along a diagonal, in 8 layers drawn far to near (every fragment
// passes). Walked at two heights, the difference gives the cost of a row
// (two 16-pixel groups) and the rest the cost of a triangle. Each case runs
// at the framebuffer's own row pitch (plane_pitch) and at others, since a
// pitch under which a row's address agrees modulo 4 KB with one just stored
// makes the CPU wait on its own stores.
//
//   build/bench/walk_bench [--rounds N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "renderer/framebuffer.hpp"
#include "renderer/deferred/small_walk.hpp"
#include "renderer/setup.hpp"

namespace {

using namespace glim::render;

constexpr int width = 1024;  // the overdraw benchmark's
constexpr int quads = 32;    // across the row
constexpr int layers = 8;

struct Planes {
    std::vector<float> depth;
    std::vector<std::uint32_t> ids;
    DeferredArena arena;
    RasterTarget target;

    explicit Planes(int row_pitch)
        : depth(static_cast<std::size_t>(row_pitch) * 32, 1.0f),
          ids(depth.size(), no_deferred) {
        target.depth = depth.data();
        target.width = width;
        target.pitch = row_pitch;
        target.deferred_ids = ids.data();
        target.deferred = &arena;
    }
};

SetupVertex<0> window_vertex(float x, float y, float z) {
    SetupVertex<0> v;
    v.X = snap(x);
    v.Y = snap(y);
    v.x = x - 0.5f;
    v.y = y - 0.5f;
    v.z = z;
    v.oow = 1.0f;
    return v;
}

/// The layers' triangles `height` rows tall, in drawing order.
std::vector<SmallTriangle> overdraw_triangles(float height) {
    const Scissor scissor{0, 0, width - 1, 31};
    std::vector<SmallTriangle> tris;
    for (int layer = 0; layer < layers; ++layer) {
        const float z = 0.9f - 0.1f * static_cast<float>(layer);
        for (int j = 0; j < quads; ++j) {
            const float x0 = 32.0f * static_cast<float>(j), x1 = x0 + 32.0f;
            const SetupVertex<0> a = window_vertex(x0, 0, z), b = window_vertex(x0, height, z),
                                 c = window_vertex(x1, 0, z), d = window_vertex(x1, height, z);
            SmallTriangle t;
            if (setup_small_triangle(a, b, c, fixed_area(a, b, c), scissor, t) == SmallSetup::small) tris.push_back(t);
            if (setup_small_triangle(c, b, d, fixed_area(c, b, d), scissor, t) == SmallSetup::small) tris.push_back(t);
        }
    }
    return tris;
}

/// Nanoseconds per triangle of one pass over `tris` (records pushed as
/// draw_batch pushes them), the minimum over `rounds` passes.
double walk_ns(DeferredSmallFn walk, Planes& planes, const std::vector<SmallTriangle>& tris, int rounds,
               std::uint64_t& fragments) {
    const RowBand band{0, 32};
    double best = 1e30;
    for (int round = 0; round < rounds; ++round) {
        std::fill(planes.depth.begin(), planes.depth.end(), 1.0f);
        planes.arena.clear();
        RasterCounters counters{};
        const auto start = std::chrono::steady_clock::now();
        for (const SmallTriangle& t : tris) {
            std::uint32_t id;
            planes.arena.push_bytes(DeferredArena::unit * 4, id);
            raster_deferred_small_triangle(walk, t, id, planes.target, band, true, counters);
        }
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        best = std::min(best, s);
        fragments = counters.fragments;
    }
    return best * 1e9 / static_cast<double>(tris.size());
}

}  // namespace

int main(int argc, char** argv) {
    int rounds = 300;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) {
            rounds = std::max(1, std::atoi(argv[++i]));
        } else {
            std::fprintf(stderr, "usage: walk_bench [--rounds N]\n");
            return 2;
        }
    }
    const DeferredSmallFn walk = deferred_small_walk(usable_kernels(SimdKernels::best));
    if (walk == nullptr) {
        std::printf("walk_bench: this CPU has no AVX-512, so small Phong triangles take the general rasterizers\n");
        return 0;
    }
    constexpr float short_rows = 8.0f, tall_rows = 32.0f;
    const std::vector<SmallTriangle> short_tris = overdraw_triangles(short_rows);
    const std::vector<SmallTriangle> tall_tris = overdraw_triangles(tall_rows);

    std::printf("deferred small-triangle walk, %d triangles of 8 layers, 32 pixels wide; minimum of %d passes\n\n",
                static_cast<int>(tall_tris.size()), rounds);
    std::printf("%-28s %14s %14s %12s %12s\n", "row pitch (pixels)", "8-row tri ns", "32-row tri ns", "ns / row",
                "ns / tri");
    const int own = plane_pitch(width);
    struct Case {
        int pitch;
        const char* why;
    };
    const Case cases[] = {
        {own, "plane_pitch(1024)"},
        {1024, "4 KB: rows alias"},
        {1040, "4 KB + 1 group"},
        {1056, "4 KB + 2 groups"},
        {1072, "4 KB + 3 groups"},
    };
    for (const Case& c : cases) {
        if (c.pitch == own && &c != cases) continue;  // measured in the first row already
        Planes planes(c.pitch);
        std::uint64_t short_fragments = 0, tall_fragments = 0;
        const double short_ns = walk_ns(walk, planes, short_tris, rounds, short_fragments);
        const double tall_ns = walk_ns(walk, planes, tall_tris, rounds, tall_fragments);
        // Per row from the two heights; the rest of a triangle's time is its own.
        const double per_row = (tall_ns - short_ns) / (tall_rows - short_rows);
        const double per_triangle = short_ns - per_row * short_rows;
        char label[64];
        std::snprintf(label, sizeof label, "%d (%s)", c.pitch, c.why);
        // Rows that wait on each other's stores cost more the more rows
        // there are: then the two heights fit no line.
        if (per_triangle < 0)
            std::printf("%-28s %14.1f %14.1f %12.2f %12s\n", label, short_ns, tall_ns, per_row, "(no fit)");
        else
            std::printf("%-28s %14.1f %14.1f %12.2f %12.1f\n", label, short_ns, tall_ns, per_row, per_triangle);
        // Every layer covers the same pixels: a check that the walk ran.
        if (tall_fragments != static_cast<std::uint64_t>(layers) * 32 * width) {
            std::fprintf(stderr, "walk_bench: %llu fragments, expected %d\n",
                         static_cast<unsigned long long>(tall_fragments), layers * 32 * width);
            return 1;
        }
    }
    return 0;
}
