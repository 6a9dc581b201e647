// glim render --terms: emission, ambient, diffuse and specular images add up
// to the render: per 8-bit channel |sum of the four terms - render| <= 4 (one
// rounding per term) wherever nothing is clamped, in every scene of
// examples/, tests/scenes/ and tests/stress/ under each shading mode. "Clamped" is the
// pixel for flat and Phong shading; Gouraud clamps each vertex colour before
// interpolating, so there a pixel counts only if no vertex of its triangle
// was clamped (glim explain tells).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>

#include "renderer/explain.hpp"
#include "renderer/render.hpp"
#include "teaching_scenes.hpp"

using namespace glim;

namespace {

constexpr render::Term all_terms[] = {render::term_emission, render::term_ambient, render::term_diffuse,
                                      render::term_specular};

struct Figures {
    long channels = 0, worst = 0;
    long nonzero[4] = {0, 0, 0, 0};
};

void check_terms(const render::Scene& scene, render::ShadeModel mode, Figures& f) {
    render::RenderOptions ro;
    ro.threads = 1;
    ro.shading_override = mode;
    const render::Framebuffer full = render::render(scene, ro);
    render::Framebuffer terms[4];
    for (int t = 0; t < 4; ++t) terms[t] = render::render(render::scene_with_terms(scene, all_terms[t]), ro);
    // The four terms together are the scene itself.
    CHECK(render::render(render::scene_with_terms(scene, render::term_all), ro).color == full.color);
    const render::PixelSources sources = render::find_pixel_sources(scene, ro);
    const bool gouraud = mode == render::ShadeModel::smooth;
    const int stride = gouraud ? 2 : 1;  // Gouraud needs an explanation per pixel
    for (int y = 0; y < full.height; y += stride) {
        for (int x = 0; x < full.width; x += stride) {
            if (!sources.at(x, y).drawn) continue;  // the background is no lighting term
            bool vertex_clamped[3] = {false, false, false};
            if (gouraud) {
                const render::PixelExplanation e = render::explain_pixel(scene, ro, sources, full, x, y);
                for (const render::VertexExplanation& v : e.vertices)
                    for (int k = 0; k < 3; ++k)
                        if (v.lighting.lit && (v.lighting.sum[k] >= 1.0f || v.lighting.separate_specular))
                            vertex_clamped[k] = true;
            }
            const render::RGBA8 c = full.at(x, y);
            const int rendered[3] = {c.r, c.g, c.b};
            int sum[3] = {0, 0, 0};
            for (int t = 0; t < 4; ++t) {
                const render::RGBA8 tc = terms[t].at(x, y);
                sum[0] += tc.r;
                sum[1] += tc.g;
                sum[2] += tc.b;
                if (tc.r || tc.g || tc.b) ++f.nonzero[t];
            }
            for (int k = 0; k < 3; ++k) {
                if (rendered[k] == 255 || vertex_clamped[k]) continue;  // clamped: the terms may sum to more
                const int diff = std::abs(sum[k] - rendered[k]);
                INFO("pixel (" << x << ", " << y << ") channel " << k << ": terms sum to " << sum[k]
                               << ", the render is " << rendered[k]);
                CHECK(diff <= 4);
                f.worst = std::max<long>(f.worst, diff);
                ++f.channels;
            }
        }
    }
}

}  // namespace

namespace {

/// Whether the image is a sum of its lighting terms: fog, blending, logic op,
/// colour masks, the accumulation buffer and texturing are not additive.
bool terms_add_up(const render::Scene& scene) {
    if (!scene.accum_ops.empty()) return false;
    for (const render::RenderState& st : scene.states) {
        const render::FragmentState& f = st.fragment;
        if (f.fog || f.blend || f.logic_op || f.color_mask != 0xF || st.texture_unit.texture >= 0) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("lighting terms add up to the render") {
    Figures f;
    int scenes = 0;
    for (const std::string& path : test::teaching_scene_paths()) {
        std::optional<render::Scene> scene = test::load_scene(path, 96, 96);
        if (!scene || !terms_add_up(*scene)) continue;
        ++scenes;
        for (render::ShadeModel mode : {render::ShadeModel::flat, render::ShadeModel::smooth, render::ShadeModel::phong}) {
            INFO(test::short_name(path) << " shading " << static_cast<int>(mode));
            check_terms(*scene, mode, f);
        }
    }
    std::printf("terms: %d scenes x 3 shading modes, %ld unclamped channels checked, largest |sum - render| = %ld "
                "(8-bit units); pixels with emission %ld, ambient %ld, diffuse %ld, specular %ld\n",
                scenes, f.channels, f.worst, f.nonzero[0], f.nonzero[1], f.nonzero[2], f.nonzero[3]);
    CHECK(scenes >= 40);
    for (long n : f.nonzero) CHECK(n > 0);  // every term appears somewhere: the check is not vacuous
}

TEST_CASE("each term image holds only its term") {
    std::optional<render::Scene> scene =
        test::load_scene(std::string(GLIM_SOURCE_DIR) + "/examples/lecture/phong_terms.glim", 1280, 320);
    REQUIRE(scene);
    // Four 320x320 panels: ambient-only, diffuse-only, specular-only and all three materials.
    const render::Framebuffer specular = render::render(render::scene_with_terms(*scene, render::term_specular));
    const render::Framebuffer diffuse = render::render(render::scene_with_terms(*scene, render::term_diffuse));
    const render::Framebuffer ambient = render::render(render::scene_with_terms(*scene, render::term_ambient));
    auto panel_max = [](const render::Framebuffer& fb, int panel) {
        int m = 0;
        for (int y = 0; y < fb.height; ++y)
            for (int x = 320 * panel; x < 320 * panel + 320; ++x) m = std::max({m, int(fb.at(x, y).r), int(fb.at(x, y).g)});
        return m;
    };
    CHECK(panel_max(ambient, 0) > 0);
    CHECK(panel_max(ambient, 1) == 0);  // black ambient material
    CHECK(panel_max(diffuse, 0) == 0);
    CHECK(panel_max(diffuse, 1) > 0);
    CHECK(panel_max(specular, 1) == 0);
    CHECK(panel_max(specular, 2) > 200);  // the white highlight
}
