// Properties the lecture examples are there to show, checked on their
// renders (the conformance suite already checks them against Mesa).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "renderer/render.hpp"
#include "teaching_scenes.hpp"

using namespace glim;

namespace {

render::Framebuffer render_example(const char* name, int w, int h) {
    std::optional<render::Scene> scene =
        test::load_scene(std::string(GLIM_SOURCE_DIR) + "/examples/lecture/" + name, w, h);
    REQUIRE(scene);
    return render::render(*scene);
}

/// Pixels whose colour differs between two 320x320 panels of one image.
long panel_difference(const render::Framebuffer& fb, int a, int b) {
    long n = 0;
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x) {
            const render::RGBA8 p = fb.at(320 * a + x, y), q = fb.at(320 * b + x, y);
            n += std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b) > 6;
        }
    return n;
}

}  // namespace

TEST_CASE("glimVertexNormals computes what the lecture's plain C computes") {
    const render::Framebuffer c_version = render_example("vertex_normals.glim", 960, 320);
    const render::Framebuffer extension = render_example("vertex_normals_glim.glim", 960, 320);
    // The same normals up to float rounding (the script's C and glim's C++ sum in different
    // orders), which moves a rare pixel by one unit.
    long differ = 0, beyond_one = 0;
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 960; ++x) {
            const render::RGBA8 p = c_version.at(x, y), q = extension.at(x, y);
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)});
            differ += d > 0;
            beyond_one += d > 1;
        }
    std::printf("vertex normals: plain C and glimVertexNormals differ in %ld of 307200 pixels, %ld by more than 1\n",
                differ, beyond_one);
    CHECK(beyond_one == 0);
    CHECK(differ <= 10);
    // The three weightings give visibly different shading of the same mesh.
    const long d01 = panel_difference(c_version, 0, 1), d12 = panel_difference(c_version, 1, 2),
               d02 = panel_difference(c_version, 0, 2);
    std::printf("vertex normals: pixels differing by more than 6 units: uniform/area %ld, area/angle %ld, "
                "uniform/angle %ld\n", d01, d12, d02);
    CHECK(d01 > 5000);
    CHECK(d12 > 5000);
    CHECK(d02 > 5000);
}

TEST_CASE("phong_terms: the fourth sphere is the sum of the first three") {
    // Ambient-only, diffuse-only and specular-only materials under the same
    // light add up to the full material, up to 8-bit rounding, where
    // nothing clamps.
    const render::Framebuffer fb = render_example("phong_terms.glim", 1280, 320);
    long checked = 0;
    int worst = 0;
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x) {
            const render::RGBA8 a = fb.at(x, y), d = fb.at(320 + x, y), s = fb.at(640 + x, y), all = fb.at(960 + x, y);
            const int sum[3] = {a.r + d.r + s.r, a.g + d.g + s.g, a.b + d.b + s.b};
            const int full[3] = {all.r, all.g, all.b};
            if (a.r == 0) continue;  // the background: the sphere's ambient is never 0
            for (int k = 0; k < 3; ++k) {
                if (full[k] == 255) continue;
                worst = std::max(worst, std::abs(sum[k] - full[k]));
                ++checked;
            }
        }
    std::printf("phong_terms: %ld channels, largest |a + d + s - full| = %d\n", checked, worst);
    CHECK(checked > 60000);
    CHECK(worst <= 2);
}

TEST_CASE("light_times_object: red light on a green object leaves only the ambient") {
    const render::Framebuffer fb = render_example("light_times_object.glim", 960, 320);
    const render::RGBA8 white_red = fb.at(160, 160), red_white = fb.at(480, 160), red_green = fb.at(800, 160);
    CHECK(int(white_red.r) > 150);
    CHECK(white_red.g == 0);
    CHECK(red_white == white_red);  // [1,1,1] x [1,0,0] == [1,0,0] x [1,1,1]
    CHECK(red_green.r == 0);
    CHECK(red_green.g == 0);
    CHECK(int(red_green.b) == 64);  // the dim blue ambient 0.25 x white ambient material: 0.25 * 255 = 63.75
}
