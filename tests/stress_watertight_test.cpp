// Watertight meshes: triangles sharing edges must cover every pixel of their
// union exactly once (no gaps along shared edges, no pixel drawn twice).
// RenderStats::fragments counts every rasterized fragment before the depth
// test, so "fragments == covered pixels == expected area" proves both.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>
#include <vector>

#include "tests/renderer_mesa_reference.hpp"
#include "tests/renderer_test_util.hpp"
#include "tests/stress/stress_support.hpp"

using namespace glim::render;
using namespace glim::render::test;

namespace {

struct Grid {
    int cells;
    float x0, y0, x1, y1;
    float jitter;     // of interior vertices, in cell units
    bool snap;        // round interior vertices to pixel centres (ties everywhere)
    unsigned seed;
};

/// A randomly triangulated rectangle drawn as GL_TRIANGLES with shared
/// vertices: interior vertices jittered, each cell split along a random
/// diagonal, random vertex colours. z is 0 in window units (ortho).
Scene grid_scene(int w, int h, const Grid& g, bool perspective = false) {
    Scene s = window_scene(w, h);
    if (perspective) {
        // The same rectangle tilted away from a perspective camera.
        s.states[0].clip_from_eye = frustum(-1, 1, -1, 1, 1, 10);
    }
    std::mt19937 rng(g.seed);
    std::uniform_real_distribution<float> u(-g.jitter, g.jitter), col(0.0f, 1.0f);
    std::bernoulli_distribution flip(0.5);
    const int n = g.cells;
    std::vector<std::uint32_t> id((n + 1) * (n + 1));
    std::vector<glm::vec2> win(id.size());  // window positions before the optional tilt
    begin_batch(s, 0);
    const float cw = (g.x1 - g.x0) / n, ch = (g.y1 - g.y0) / n;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            float x = g.x0 + cw * i, y = g.y0 + ch * j;
            if (i > 0 && i < n) x += u(rng) * cw;
            if (j > 0 && j < n) y += u(rng) * ch;
            if (g.snap && i > 0 && i < n) x = std::floor(x) + 0.5f;
            if (g.snap && j > 0 && j < n) y = std::floor(y) + 0.5f;
            win[j * (n + 1) + i] = {x, y};
            glm::vec4 p{x, y, 0, 1};
            if (perspective) {
                // Map the window rectangle onto a plane at z from -2 to -6.
                const float sx = (x / w) * 2 - 1, sy = (y / h) * 2 - 1;
                const float z = -2.0f - 4.0f * (sy + 1) / 2;
                p = {sx * -z * 0.9f, sy * -z * 0.3f - 0.5f, z, 1};
            }
            id[j * (n + 1) + i] = add_vertex(s, p, {col(rng), col(rng), col(rng), 1});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = id[j * (n + 1) + i], b = id[j * (n + 1) + i + 1], c = id[(j + 1) * (n + 1) + i + 1],
                                d = id[(j + 1) * (n + 1) + i];
            // A random diagonal, unless it would fold the mesh: a jittered
            // quad may be non-convex, and then only one diagonal keeps both
            // halves counter-clockwise (a fold would overlap by construction).
            // (The tilt preserves orientation: window x depends on x alone,
            // window y grows with y.)
            auto ccw = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
                const glm::vec2 &P = win[p - id[0]], &Q = win[q - id[0]], &R = win[r - id[0]];
                return (Q.x - P.x) * (R.y - P.y) - (R.x - P.x) * (Q.y - P.y) > 0.0f;
            };
            const bool ac_ok = ccw(a, b, c) && ccw(a, c, d), bd_ok = ccw(a, b, d) && ccw(b, c, d);
            REQUIRE((ac_ok || bd_ok));
            const bool use_ac = ac_ok && (flip(rng) || !bd_ok);
            if (use_ac) {
                add_triangle(s, a, b, c);
                add_triangle(s, a, c, d);
            } else {
                add_triangle(s, a, b, d);
                add_triangle(s, b, c, d);
            }
        }
    return s;
}

// Covered pixels of each row (and column) form one run: the projection of a
// convex region has no holes.
bool rows_and_columns_contiguous(const Framebuffer& fb, RGBA8 bg) {
    for (int pass = 0; pass < 2; ++pass) {
        const int outer = pass ? fb.width : fb.height, inner = pass ? fb.height : fb.width;
        for (int o = 0; o < outer; ++o) {
            int runs = 0;
            bool prev = false;
            for (int i = 0; i < inner; ++i) {
                const bool on = !(pass ? fb.at(o, i) == bg : fb.at(i, o) == bg);
                if (on && !prev) ++runs;
                prev = on;
            }
            if (runs > 1) return false;
        }
    }
    return true;
}

}  // namespace

TEST_CASE("a random triangulated grid covers its rectangle exactly once", "[stress][watertight]") {
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
        for (bool snap : {false, true}) {
            DYNAMIC_SECTION("seed " << seed << (snap ? " vertices on pixel centres" : " jittered")) {
                // Edges at x = 3.3 and 60.7: pixel centres 3.5 .. 60.5 inside, 58 per row.
                Grid g{snap ? 14 : 23, 3.3f, 3.3f, 60.7f, 60.7f, 0.35f, snap, seed};
                Scene s = grid_scene(64, 64, g);
                RenderStats stats;
                Framebuffer fb = render(s, single_thread(), &stats);
                CHECK(stats.fragments == 58u * 58u);
                CHECK(glim::stress::covered_pixels(fb) == 58 * 58);
                MesaReference mesa;
                REQUIRE(mesa.ok());
                const ImageDiff d = compare_images(fb, mesa.render(s), RGBA8{});
                CHECK(d.coverage_mismatches == 0);
                CHECK(d.mean_abs <= 0.3);
            }
        }
    }
}

TEST_CASE("a grid whose boundary runs through pixel centres follows the top-left rule", "[stress][watertight]") {
    // Rectangle [3.5, 59.5]^2: the left and top edges own the centres on
    // them, the right and bottom ones do not, so 56 x 56 pixels.
    Grid g{16, 3.5f, 3.5f, 59.5f, 59.5f, 0.4f, true, 42};
    Scene s = grid_scene(64, 64, g);
    RenderStats stats;
    Framebuffer fb = render(s, single_thread(), &stats);
    CHECK(stats.fragments == 56u * 56u);
    CHECK(glim::stress::covered_pixels(fb) == 56 * 56);
    MesaReference mesa;
    REQUIRE(mesa.ok());
    CHECK(compare_images(fb, mesa.render(s), RGBA8{}).coverage_mismatches == 0);
}

TEST_CASE("a tilted grid in perspective has no gaps and no overlaps", "[stress][watertight]") {
    for (unsigned seed : {11u, 12u, 13u}) {
        DYNAMIC_SECTION("seed " << seed) {
            Grid g{40, 0.0f, 0.0f, 128.0f, 128.0f, 0.3f, false, seed};
            Scene s = grid_scene(128, 128, g, true);
            RenderStats stats;
            Framebuffer fb = render(s, single_thread(), &stats);
            const long long covered = glim::stress::covered_pixels(fb);
            CHECK(covered > 3000);
            CHECK(static_cast<long long>(stats.fragments) == covered);
            CHECK(rows_and_columns_contiguous(fb, RGBA8{}));
            MesaReference mesa;
            REQUIRE(mesa.ok());
            CHECK(compare_images(fb, mesa.render(s), RGBA8{}).coverage_mismatches == 0);
        }
    }
}

TEST_CASE("a finely tessellated gluSphere is watertight", "[stress][watertight]") {
    // Front faces only (GL_BACK culled): every silhouette pixel exactly once.
    // Without culling: exactly twice (a front and a back face), no more.
    for (const char* proj : {"glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);", "gluPerspective(30.0, 1.0, 1.0, 10.0);"}) {
        for (int slices : {64, 200}) {
            DYNAMIC_SECTION(proj << " slices " << slices) {
                const std::string head =
                    std::string("glMatrixMode(GL_PROJECTION);\nglLoadIdentity();\n") + proj +
                    "\nglMatrixMode(GL_MODELVIEW);\nglLoadIdentity();\n"
                    "glTranslatef(0.03f, -0.02f, 0.0f);\n" +
                    (proj[2] == 'u' ? "glTranslatef(0.0f, 0.0f, -4.0f);\n" : "") + "GLUquadric* q = gluNewQuadric();\n";
                const std::string sphere = "gluSphere(q, 0.9, " + std::to_string(slices) + ", " +
                                           std::to_string(slices / 2) + ");\n";
                glim::stress::ScriptRun culled =
                    glim::stress::run_script(head + "glEnable(GL_CULL_FACE);\n" + sphere, 160, 160);
                glim::stress::ScriptRun both = glim::stress::run_script(head + sphere, 160, 160);
                INFO(culled.diagnostics << both.diagnostics);
                REQUIRE(culled.ok);
                REQUIRE(both.ok);
                RenderStats sc, sb;
                Framebuffer fc = render(culled.scene, single_thread(), &sc);
                Framebuffer fbb = render(both.scene, single_thread(), &sb);
                const long long covered = glim::stress::covered_pixels(fc);
                CHECK(covered > 10000);
                CHECK(static_cast<long long>(sc.fragments) == covered);
                CHECK(static_cast<long long>(sb.fragments) == 2 * covered);
                CHECK(glim::stress::covered_pixels(fbb) == covered);
                CHECK(rows_and_columns_contiguous(fc, RGBA8{}));
                MesaReference mesa;
                REQUIRE(mesa.ok());
                CHECK(compare_images(fc, mesa.render(culled.scene), RGBA8{}).coverage_mismatches == 0);
            }
        }
    }
}
