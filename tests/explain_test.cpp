// glim explain: the explanation's 8-bit answer must be the rendered pixel,
// exactly, for every scene of examples/, tests/scenes/ and tests/stress/ under flat,
// Gouraud and Phong shading, on a grid of pixels; its term-by-term sum must
// add up to the equation's result where nothing is clamped.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "renderer/explain.hpp"
#include "renderer/render.hpp"
#include "teaching_scenes.hpp"

using namespace glim;

namespace {

struct Counts {
    long pixels = 0, drawn = 0, matched = 0, clipped = 0, back = 0, sums_checked = 0, textured = 0;
};

/// Where the colour is not clamped, the terms must sum to it (float rounding only).
void check_sum(const render::LightingExplanation& l, Counts& c) {
    if (!l.lit) return;
    for (int k = 0; k < 3; ++k) {
        if (!(l.color[k] > 1e-6f && l.color[k] < 1.0f - 1e-6f) || l.separate_specular) continue;
        INFO("channel " << k << ": sum " << l.sum[k] << " vs the equation " << l.color[k]);
        CHECK(std::fabs(l.sum[k] - l.color[k]) <= 1e-5f * (1.0f + std::fabs(l.sum[k])));
        ++c.sums_checked;
    }
}

void explain_grid(const render::Scene& scene, render::ShadeModel mode, int stride, Counts& c) {
    render::RenderOptions ro;
    ro.threads = 1;
    ro.shading_override = mode;
    const render::PixelSources sources = render::find_pixel_sources(scene, ro);
    const render::Framebuffer fb = render::render(scene, ro);
    for (int y = stride / 2; y < scene.height; y += stride) {
        for (int x = stride / 2; x < scene.width; x += stride) {
            const render::PixelExplanation e = render::explain_pixel(scene, ro, sources, fb, x, y);
            ++c.pixels;
            c.drawn += e.source.drawn;
            c.clipped += e.clipped;
            c.back += e.back_facing;
            INFO("pixel (" << x << ", " << y << "): explained " << int(e.rgba8.r) << "," << int(e.rgba8.g) << ","
                           << int(e.rgba8.b) << "," << int(e.rgba8.a) << " rendered " << int(e.rendered.r) << ","
                           << int(e.rendered.g) << "," << int(e.rendered.b) << "," << int(e.rendered.a));
            if (e.textured) {
                ++c.textured;  // texturing is not explained yet (said in the report)
                continue;
            }
            CHECK(e.rgba8 == e.rendered);
            c.matched += e.rgba8 == e.rendered;
            if (!e.source.drawn) continue;
            if (e.shading == render::ShadeModel::phong) check_sum(e.fragment, c);
            else
                for (const render::VertexExplanation& v : e.vertices) check_sum(v.lighting, c);
            if (e.shading == render::ShadeModel::smooth && !e.clipped) {
                // The barycentric weights reproduce the interpolated colour.
                glm::vec4 mix(0.0f);
                for (int k = 0; k < 3; ++k) mix += e.barycentric[k] * e.vertices[k].lighting.color;
                for (int k = 0; k < 4; ++k) CHECK(std::fabs(mix[k] - e.interpolated[k]) <= 1e-4f);
            }
        }
    }
}

}  // namespace

TEST_CASE("explain matches the rendered pixel in every scene and shading mode") {
    Counts total;
    int scenes = 0;
    for (const std::string& path : test::teaching_scene_paths()) {
        std::optional<render::Scene> scene = test::load_scene(path, 96, 96);
        if (!scene) continue;  // bad scripts belong to the diagnostics tests
        ++scenes;
        for (render::ShadeModel mode : {render::ShadeModel::flat, render::ShadeModel::smooth, render::ShadeModel::phong}) {
            INFO(test::short_name(path) << " shading " << static_cast<int>(mode));
            Counts c;
            explain_grid(*scene, mode, 5, c);
            total.pixels += c.pixels;
            total.drawn += c.drawn;
            total.matched += c.matched;
            total.clipped += c.clipped;
            total.back += c.back;
            total.sums_checked += c.sums_checked;
            total.textured += c.textured;
        }
    }
    std::printf("explain: %d scenes x 3 shading modes, %ld pixels explained (%ld drawn by a triangle, %ld of them "
                "clipped, %ld back-facing), %ld match the render exactly, %ld textured (not explained yet); %ld "
                "term sums checked\n",
                scenes, total.pixels, total.drawn, total.clipped, total.back, total.matched, total.textured,
                total.sums_checked);
    CHECK(scenes >= 40);
    CHECK(total.drawn > total.pixels / 4);
    CHECK(total.clipped > 0);
    CHECK(total.back > 0);
    CHECK(total.matched + total.textured == total.pixels);
}

TEST_CASE("explain reports the lecture sphere's light term by term") {
    std::optional<render::Scene> scene =
        test::load_scene(std::string(GLIM_SOURCE_DIR) + "/examples/lecture/lecture_sphere.glim", 128, 128);
    REQUIRE(scene);
    std::optional<render::PixelExplanation> e = render::explain_pixel(*scene, {}, 64, 64);
    REQUIRE(e);
    REQUIRE(e->source.drawn);
    CHECK(e->shading == render::ShadeModel::phong);
    REQUIRE(e->fragment.lights.size() == 1);
    const render::LightExplanation& l = e->fragment.lights[0];
    CHECK(l.gl_light == 0);
    CHECK_FALSE(l.positional);
    // The lecture's light from (3, 3, 3): L = (1, 1, 1)/sqrt(3) in eye space.
    CHECK(l.to_light.x == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-6));
    CHECK(l.to_light.y == Approx(1.0 / std::sqrt(3.0)).epsilon(1e-6));
    // At the image centre the normal points at the viewer: N.L = N.z / sqrt(3).
    CHECK(e->fragment.normal_eye.z > 0.99f);
    CHECK(l.n_dot_l == Approx(glm::dot(e->fragment.normal_eye, l.to_light)).epsilon(1e-6));
    // Diffuse = N.L * d_cm * d_cl with the red material (0.8, 0.1, 0.1) and a white light.
    CHECK(l.diffuse.r == Approx(0.8 * l.n_dot_l).epsilon(1e-5));
    CHECK(e->fragment.global_ambient.r == Approx(0.2 * 0.2).epsilon(1e-6));
    CHECK(e->rgba8 == e->rendered);

    // Outside the sphere: the clear colour.
    std::optional<render::PixelExplanation> bg = render::explain_pixel(*scene, {}, 1, 1);
    REQUIRE(bg);
    CHECK_FALSE(bg->source.drawn);
    CHECK(bg->cleared);
    CHECK(bg->rgba8 == bg->rendered);
    CHECK_FALSE(render::explain_pixel(*scene, {}, 128, 0).has_value());
}
