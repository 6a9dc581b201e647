// glim's renderer against Mesa's llvmpipe (OSMesa) on the same scenes, built
// by hand: exact coverage and colour conversion, then lighting within the
// conformance tolerances. Figures are printed for the report.
#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

#include "renderer_mesa_reference.hpp"
#include "renderer_test_util.hpp"

using namespace glim::render;
using namespace glim::render::test;

namespace {

MesaReference& mesa() {
    static MesaReference ref;
    return ref;
}

bool same_coverage(const Framebuffer& a, const Framebuffer& b) {
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            if ((a.at(x, y).a != 0) != (b.at(x, y).a != 0)) return false;
    return true;
}

}  // namespace

TEST_CASE("coverage equals llvmpipe's on random sub-pixel triangles", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    std::mt19937 rng(1234);
    // Coordinates on a grid of 1/4 and 1/512 pixel: many pixel centres lie
    // exactly on edges and vertices, and many values sit on snapping ties.
    std::uniform_int_distribution<int> quarter(0, 16 * 4);
    std::uniform_int_distribution<int> fine(0, 16 * 512);
    int mismatched = 0, total = 0;
    long long pixels = 0;
    for (int iter = 0; iter < 600; ++iter) {
        Scene s = window_scene(16, 16);
        auto coord = [&](bool use_fine) {
            return use_fine ? static_cast<float>(fine(rng)) / 512.0f : static_cast<float>(quarter(rng)) / 4.0f;
        };
        const bool use_fine = iter % 2 == 1;
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 a(coord(use_fine), coord(use_fine)), b(coord(use_fine), coord(use_fine)),
                c(coord(use_fine), coord(use_fine));
            add_window_triangle(s, a, b, c);
        }
        const Framebuffer ours = render(s, single_thread());
        const Framebuffer ref = mesa().render(s);
        for (const RGBA8& p : ours.color) pixels += p.a != 0;
        ++total;
        if (!same_coverage(ours, ref)) ++mismatched;
    }
    std::printf("[renderer_mesa] random triangles: %d/%d scenes with coverage identical to llvmpipe (%lld pixels)\n",
                total - mismatched, total, pixels);
    CHECK(mismatched == 0);
}

TEST_CASE("a fan of triangles around shared vertices matches llvmpipe", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    // A fan around a centre on a pixel centre, spokes through pixel centres.
    Scene s = window_scene(32, 32);
    const int spokes = 24;
    for (int i = 0; i < spokes; ++i) {
        const float a0 = 6.2831853f * i / spokes, a1 = 6.2831853f * (i + 1) / spokes;
        const glm::vec2 c(16.5f, 15.5f);
        const glm::vec2 p0 = c + 14.0f * glm::vec2(std::cos(a0), std::sin(a0));
        const glm::vec2 p1 = c + 14.0f * glm::vec2(std::cos(a1), std::sin(a1));
        const float g = static_cast<float>(i) / spokes;
        add_window_triangle(s, c, p0, p1, glm::vec4(g, 1 - g, 0.5f, 1));
    }
    const Framebuffer ours = render(s, single_thread());
    const Framebuffer ref = mesa().render(s);
    const ImageDiff d = compare_images(ours, ref, RGBA8{0, 0, 0, 0});
    std::printf("[renderer_mesa] fan: coverage mismatches %lld, max channel diff %d\n", d.coverage_mismatches,
                d.max_diff);
    CHECK(d.coverage_mismatches == 0);
    CHECK(d.max_diff == 0);
}

TEST_CASE("float to unorm8 conversion equals llvmpipe's", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    // Every 8-bit boundary (k + 0.5) / 255 and its float neighbours, as flat colours.
    int mismatches = 0, total = 0;
    for (int k = 0; k < 255; k += 1) {
        Scene s = window_scene(8, 1);
        s.states[0].shade_model = ShadeModel::flat;
        const float mid = (static_cast<float>(k) + 0.5f) / 255.0f;
        float values[8] = {mid, std::nextafter(mid, 0.0f), std::nextafter(mid, 1.0f),
                           std::nextafter(std::nextafter(mid, 1.0f), 1.0f), static_cast<float>(k) / 255.0f,
                           -0.25f, 1.5f, mid + 1e-4f};
        for (int x = 0; x < 8; ++x) {
            const float v = values[x];
            const float x0 = static_cast<float>(x);
            add_window_triangle(s, {x0, 0}, {x0 + 1, 0}, {x0 + 1, 1}, glm::vec4(v, v, v, 1));
            add_window_triangle(s, {x0, 0}, {x0 + 1, 1}, {x0, 1}, glm::vec4(v, v, v, 1));
        }
        const Framebuffer ours = render(s, single_thread());
        const Framebuffer ref = mesa().render(s);
        for (int y = 0; y < ours.height; ++y)
            for (int x = 0; x < ours.width; ++x) {
                ++total;
                if (!(ours.at(x, y) == ref.at(x, y))) ++mismatches;
            }
    }
    std::printf("[renderer_mesa] unorm8 rounding: %d/%d values identical to llvmpipe\n", total - mismatches, total);
    CHECK(mismatches == 0);
}

namespace {

std::mt19937& scene_rng() {
    static std::mt19937 rng(987);
    return rng;
}

float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(scene_rng()); }

glm::vec4 random_color(float lo = 0.0f, float hi = 1.0f) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), 1}; }

/// A lit scene of random triangles in front of a perspective camera, with
/// `light_kinds` choosing directional, point (attenuated) and spot lights.
Scene random_lit_scene(int size, ShadeModel shading, bool two_side, bool local_viewer, bool separate_specular,
                       bool color_material, int triangles) {
    Scene s;
    s.width = s.height = size;
    RenderState st;
    st.clip_from_eye = frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 20.0f);
    st.viewport = Viewport{0, 0, size, size};
    st.depth_test = true;
    st.shade_model = shading;
    st.lighting = true;
    st.light_model.two_side = two_side;
    st.light_model.local_viewer = local_viewer;
    st.light_model.separate_specular = separate_specular;
    st.light_model.ambient = random_color(0, 0.3f);
    st.front.ambient = random_color(0, 0.5f);
    st.front.diffuse = random_color(0.2f, 1);
    st.front.specular = random_color(0, 1);
    st.front.emission = random_color(0, 0.1f);
    st.front.shininess = uniform(1, 60);
    st.back.diffuse = random_color(0.2f, 1);
    st.back.specular = random_color(0, 1);
    st.back.shininess = uniform(1, 60);
    st.color_material = color_material;
    // Directional, attenuated point and spot.
    Light& d = st.lights[0];
    d.enabled = true;
    d.diffuse = random_color(0.3f, 1);
    d.specular = random_color(0.3f, 1);
    d.ambient = random_color(0, 0.2f);
    d.position_eye = glm::vec4(uniform(-1, 1), uniform(-1, 1), uniform(0.2f, 1), 0);
    Light& p = st.lights[2];
    p.enabled = true;
    p.diffuse = random_color(0.3f, 1);
    p.specular = random_color(0.3f, 1);
    p.ambient = random_color(0, 0.2f);
    p.position_eye = glm::vec4(uniform(-2, 2), uniform(-2, 2), uniform(-6, 0), 1);
    p.constant_attenuation = uniform(0.5f, 1.5f);
    p.linear_attenuation = uniform(0, 0.3f);
    p.quadratic_attenuation = uniform(0, 0.05f);
    Light& sp = st.lights[5];
    sp.enabled = true;
    sp.diffuse = random_color(0.3f, 1);
    sp.specular = random_color(0.3f, 1);
    sp.ambient = random_color(0, 0.3f);
    sp.position_eye = glm::vec4(uniform(-1, 1), uniform(-1, 1), uniform(-2, 0), 1);
    sp.spot_direction_eye = glm::vec3(uniform(-0.3f, 0.3f), uniform(-0.3f, 0.3f), -1);
    sp.spot_cutoff = uniform(15, 60);
    sp.spot_exponent = uniform(0, 20);
    s.states.push_back(st);

    add_clear(s, glm::vec4(0, 0, 0, 0));
    begin_batch(s, 0);
    for (int t = 0; t < triangles; ++t) {
        const glm::vec3 c(uniform(-2, 2), uniform(-2, 2), uniform(-8, -2));
        std::uint32_t ids[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 pos = c + glm::vec3(uniform(-1.5f, 1.5f), uniform(-1.5f, 1.5f), uniform(-1, 1));
            const glm::vec3 n = glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-0.2f, 1)));
            ids[k] = add_vertex(s, glm::vec4(pos, 1), random_color(0.1f, 1), n);
        }
        add_triangle(s, ids[0], ids[1], ids[2]);
    }
    return s;
}

void check_against_mesa(const char* name, const Scene& s) {
    const Framebuffer ours = render(s);
    const Framebuffer ref = mesa().render(s);
    const ImageDiff d = compare_images(ours, ref, RGBA8{0, 0, 0, 0});
    std::printf("[renderer_mesa] %-34s mean |diff| %.4f, >2: %.4f%%, coverage diff %.4f%%, max %d\n", name,
                d.mean_abs, 100.0 * d.frac_over_2, 100.0 * d.coverage_diff, d.max_diff);
    CHECK(d.mean_abs <= 0.3);
    CHECK(d.frac_over_2 <= 0.003);
    CHECK(d.coverage_diff <= 0.0005);
}

}  // namespace

TEST_CASE("lit random scenes match llvmpipe within the conformance tolerances", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    struct Case {
        const char* name;
        ShadeModel shading;
        bool two_side, local_viewer, separate, color_material;
    };
    const Case cases[] = {
        {"smooth", ShadeModel::smooth, false, false, false, false},
        {"flat", ShadeModel::flat, false, false, false, false},
        {"smooth two-side", ShadeModel::smooth, true, false, false, false},
        {"flat two-side", ShadeModel::flat, true, false, false, false},
        {"smooth local viewer", ShadeModel::smooth, false, true, false, false},
        {"smooth separate specular", ShadeModel::smooth, false, false, true, false},
        {"smooth color material", ShadeModel::smooth, true, true, true, true},
    };
    for (const Case& c : cases) {
        for (int rep = 0; rep < 3; ++rep) {
            const Scene s = random_lit_scene(128, c.shading, c.two_side, c.local_viewer, c.separate,
                                             c.color_material, 40);
            check_against_mesa(c.name, s);
        }
    }
}

TEST_CASE("color material modes match llvmpipe", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    const ColorMaterialMode modes[] = {ColorMaterialMode::ambient, ColorMaterialMode::diffuse,
                                       ColorMaterialMode::specular, ColorMaterialMode::emission,
                                       ColorMaterialMode::ambient_and_diffuse};
    const char* names[] = {"cm ambient", "cm diffuse", "cm specular", "cm emission", "cm ambient_and_diffuse"};
    for (int m = 0; m < 5; ++m) {
        // GL_FRONT_AND_BACK and GL_FRONT only. glColorMaterial(GL_BACK, ...)
        // is wrong in Mesa 22.3's llvmpipe (a back face lit by a white light
        // with colour (1,0,0) comes out white; unlit it comes out (0,1,1)), so
        // the back-only case is checked against hand-computed values in
        // renderer_lighting_test instead.
        for (int faces = 0; faces < 2; ++faces) {
            Scene s = random_lit_scene(96, ShadeModel::smooth, true, false, false, true, 30);
            s.states[0].color_material_mode = modes[m];
            s.states[0].color_material_front = true;
            s.states[0].color_material_back = faces == 0;
            check_against_mesa(names[m], s);
        }
    }
}

TEST_CASE("clipping, culling, viewports and depth state match llvmpipe", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    // Near-plane crossing: a lit floor from behind the eye to the distance,
    // and random lit triangles straddling the near plane.
    for (ShadeModel shading : {ShadeModel::smooth, ShadeModel::flat}) {
        Scene s = random_lit_scene(128, shading, true, false, false, false, 0);
        s.states[0].clip_from_eye = frustum(-0.2f, 0.2f, -0.15f, 0.15f, 0.2f, 30.0f);
        const glm::vec4 c0(1, 0, 0, 1), c1(0, 1, 0, 1), c2(0, 0, 1, 1), c3(1, 1, 0, 1);
        const auto a = add_vertex(s, {-20, -1, 4, 1}, c0, {0, 1, 0}), b = add_vertex(s, {20, -1, 4, 1}, c1, {0, 1, 0}),
                   c = add_vertex(s, {20, -1, -25, 1}, c2, {0, 1, 0}), d = add_vertex(s, {-20, -1, -25, 1}, c3, {0, 1, 0});
        add_triangle(s, a, b, c);
        add_triangle(s, a, c, d);
        for (int t = 0; t < 30; ++t) {
            std::uint32_t ids[3];
            for (auto& id : ids)
                id = add_vertex(s, {uniform(-1.5f, 1.5f), uniform(-1, 1), uniform(-3, 1.5f), 1}, random_color(),
                                glm::normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), 1)));
            add_triangle(s, ids[0], ids[1], ids[2]);
        }
        check_against_mesa(shading == ShadeModel::flat ? "near plane, flat" : "near plane, smooth", s);
    }
    // Culling of each face with both front-face conventions.
    for (int mode = 0; mode < 3; ++mode)
        for (FrontFace ff : {FrontFace::ccw, FrontFace::cw}) {
            Scene s = random_lit_scene(96, ShadeModel::smooth, true, false, false, false, 60);
            s.states[0].cull = true;
            s.states[0].cull_mode = mode == 0 ? CullMode::front : mode == 1 ? CullMode::back : CullMode::front_and_back;
            s.states[0].front_face = ff;
            check_against_mesa("culling", s);
        }
    // Two viewports with different projections and glDepthRange, depth funcs.
    {
        Scene s = random_lit_scene(128, ShadeModel::smooth, false, false, false, false, 40);
        RenderState right = s.states[0];
        s.states[0].viewport = Viewport{0, 0, 64, 128};
        right.viewport = Viewport{64, 16, 64, 96};
        right.clip_from_eye = ortho(-3, 3, -3, 3, 1, 10);
        right.depth_near = 0.2f;
        right.depth_far = 0.6f;
        right.depth_func = DepthFunc::greater;
        s.states.push_back(right);
        const DrawBatch copy = s.batches[0];
        s.batches.push_back(copy);
        s.batches.back().state = 1;
        add_clear(s, glm::vec4(0), 0.0f, false, true);  // depth 0 so GREATER passes
        s.commands.push_back(Command{Command::Kind::draw, 1});
        check_against_mesa("two viewports, depth range, greater", s);
    }
    // Drawing the same triangles again with EQUAL and a different colour.
    {
        Scene s = random_lit_scene(96, ShadeModel::smooth, false, false, false, false, 30);
        RenderState again = s.states[0];
        again.depth_func = DepthFunc::equal;
        again.lighting = false;
        s.states.push_back(again);
        const DrawBatch copy = s.batches[0];
        s.batches.push_back(copy);
        s.batches.back().state = 1;
        s.commands.push_back(Command{Command::Kind::draw, 1});
        check_against_mesa("redraw with EQUAL", s);
    }
}

TEST_CASE("light and material extremes match llvmpipe", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    for (int variant = 0; variant < 6; ++variant) {
        Scene s = random_lit_scene(96, ShadeModel::smooth, true, variant % 2 == 1, false, false, 40);
        RenderState& st = s.states[0];
        switch (variant) {
            case 0:
                // Shininess 0 under directional, unattenuated lights only: for
                // attenuated and spot lights Mesa's generated vertex program
                // evaluates LIT with n.L as the exponent, (n.L)^(n.L), where GL
                // (and glim) give 1.
                st.front.shininess = 0;
                st.back.shininess = 0;
                st.lights[2].enabled = st.lights[5].enabled = false;
                st.lights[3].enabled = true;
                st.lights[3].diffuse = random_color(0.2f, 0.6f);
                st.lights[3].specular = random_color(0.2f, 0.6f);
                st.lights[3].position_eye = glm::vec4(-0.5f, 0.3f, 0.4f, 0);
                break;
            case 1: st.front.shininess = 128; break;
            case 2: st.lights[5].spot_cutoff = 90; st.lights[5].spot_exponent = 128; break;
            case 3: st.lights[5].spot_cutoff = 0.5f; break;
            case 4: st.lights[2].constant_attenuation = 0; st.lights[2].quadratic_attenuation = 2; break;
            case 5:
                for (int i = 0; i < max_lights; ++i) {
                    st.lights[i].enabled = true;
                    st.lights[i].diffuse = random_color(0, 0.3f);
                    st.lights[i].specular = random_color(0, 0.3f);
                    st.lights[i].position_eye = glm::vec4(uniform(-3, 3), uniform(-3, 3), uniform(-5, 1), uniform(0, 1) < 0.5f ? 0.0f : 1.0f);
                }
                // A directional spotlight whose cone contains its direction.
                st.lights[5].position_eye = glm::vec4(0.2f, 0.1f, 1, 0);
                st.lights[5].spot_direction_eye = glm::vec3(-0.1f, -0.1f, -1);
                st.lights[5].spot_cutoff = 30;
                st.lights[5].spot_exponent = 5;
                st.lights[5].diffuse = glm::vec4(0.5f, 0.4f, 0.3f, 1);
                break;
        }
        check_against_mesa(variant == 5 ? "eight lights" : "extremes", s);
    }
}

TEST_CASE("GL_QUADS as llvmpipe splits them: (v0 v1 v2)(v0 v2 v3), provoked by v3", "[renderer][mesa]") {
    REQUIRE(mesa().ok());
    // llvmpipe interpolates a smooth quad along the v0-v2 diagonal (probed);
    // Scene::provoking lets flat shading still take v3 for both halves.
    const glm::vec2 p[4] = {{0.05f, 0.1f}, {0.9f, 0.05f}, {0.8f, 0.95f}, {0.1f, 0.8f}};
    const glm::vec4 c[4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}};
    for (ShadeModel shading : {ShadeModel::smooth, ShadeModel::flat}) {
        const Framebuffer ref = mesa().render_gl(48, 48, [&] {
            glShadeModel(shading == ShadeModel::flat ? GL_FLAT : GL_SMOOTH);
            glBegin(GL_QUADS);
            for (int i = 0; i < 4; ++i) {
                glColor4f(c[i].r, c[i].g, c[i].b, c[i].a);
                glVertex2f(p[i].x * 2 - 1, p[i].y * 2 - 1);
            }
            glEnd();
        });
        Scene s;
        s.width = s.height = 48;
        RenderState st;
        st.viewport = Viewport{0, 0, 48, 48};
        st.shade_model = shading;
        s.states.push_back(st);
        begin_batch(s, 0);
        std::uint32_t v[4];
        for (int i = 0; i < 4; ++i) v[i] = add_vertex(s, {p[i].x * 2 - 1, p[i].y * 2 - 1, 0, 1}, c[i]);
        add_triangle(s, v[0], v[1], v[2]);
        add_triangle(s, v[0], v[2], v[3]);
        s.provoking = {v[3], v[3]};
        const Framebuffer ours = render(s, single_thread());
        const ImageDiff d = compare_images(ours, ref, RGBA8{0, 0, 0, 0});
        std::printf("[renderer_mesa] GL_QUADS %s: coverage mismatches %lld, max channel diff %d\n",
                    shading == ShadeModel::flat ? "flat" : "smooth", d.coverage_mismatches, d.max_diff);
        CHECK(d.coverage_mismatches == 0);
        CHECK(d.max_diff <= 1);
    }
}
