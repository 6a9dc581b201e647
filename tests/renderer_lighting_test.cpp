// The lighting equation (renderer/lighting.hpp) against values computed by
// hand from the GL 1.x equation, one term at a time, then through render().
#include <catch2/catch.hpp>

#include <cmath>

#include "renderer/lighting.hpp"
#include "renderer_test_util.hpp"

using namespace glim::render;
using namespace glim::render::test;

namespace {

/// A state with no ambient anywhere, black material except what a test sets,
/// and LIGHT0 enabled as a white directional light along +z.
RenderState dark_state() {
    RenderState st;
    st.lighting = true;
    st.light_model.ambient = glm::vec4(0, 0, 0, 1);
    st.front = Material{};
    st.front.ambient = glm::vec4(0, 0, 0, 1);
    st.front.diffuse = glm::vec4(0, 0, 0, 1);
    st.back = st.front;
    st.lights[0].enabled = true;
    st.lights[0].diffuse = glm::vec4(1);
    st.lights[0].specular = glm::vec4(1);
    return st;
}

glm::vec4 shade(const RenderState& st, glm::vec3 p, glm::vec3 n, int face = 0, glm::vec4 color = glm::vec4(1)) {
    const LightingContext lc = prepare_lighting(st);
    return light_face<lf_all>(lc, face, p, n, color);
}

void check_rgb(glm::vec4 got, glm::vec3 want, float eps = 1e-5f) {
    INFO("got (" << got.r << ", " << got.g << ", " << got.b << "), want (" << want.r << ", " << want.g << ", "
                 << want.b << ")");
    CHECK(std::fabs(got.r - want.r) <= eps);
    CHECK(std::fabs(got.g - want.g) <= eps);
    CHECK(std::fabs(got.b - want.b) <= eps);
}

}  // namespace

TEST_CASE("emission and global ambient", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.lights[0].enabled = false;
    st.front.emission = glm::vec4(0.1f, 0.2f, 0.3f, 1);
    st.front.ambient = glm::vec4(0.5f, 0.25f, 1.0f, 1);
    st.light_model.ambient = glm::vec4(0.2f, 0.4f, 0.1f, 1);
    // e + a_cm * a_cs = (0.1 + 0.1, 0.2 + 0.1, 0.3 + 0.1)
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), {0.2f, 0.3f, 0.4f});
}

TEST_CASE("directional diffuse follows Lambert and alpha is the diffuse alpha", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.diffuse = glm::vec4(0.8f, 0.4f, 0.2f, 0.6f);
    st.lights[0].specular = glm::vec4(0, 0, 0, 1);
    // Light from 60 degrees off the normal: n.L = 0.5.
    st.lights[0].position_eye = glm::vec4(std::sqrt(3.0f), 0, 1, 0);  // unnormalized on purpose
    const glm::vec4 c = shade(st, {0, 0, -1}, {0, 0, 1});
    check_rgb(c, {0.4f, 0.2f, 0.1f});
    CHECK(c.a == Approx(0.6f));
    // The lecture's componentwise product: white light x red object.
    st.front.diffuse = glm::vec4(1, 0, 0, 1);
    st.lights[0].position_eye = glm::vec4(0, 0, 1, 0);
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), {1, 0, 0});
}

TEST_CASE("light behind the surface: ambient only, no specular", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.ambient = glm::vec4(1);
    st.front.diffuse = glm::vec4(1);
    st.front.specular = glm::vec4(1);
    st.front.shininess = 0;  // would give specular 1 if n.L > 0
    st.lights[0].ambient = glm::vec4(0.25f, 0.25f, 0.25f, 1);
    st.lights[0].position_eye = glm::vec4(0, 0, -1, 0);
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), {0.25f, 0.25f, 0.25f});
}

TEST_CASE("Blinn half vector, infinite and local viewer; Phong reflection model", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.specular = glm::vec4(1);
    st.front.shininess = 8;
    st.lights[0].diffuse = glm::vec4(0, 0, 0, 1);
    const float s = 1.0f / std::sqrt(2.0f);
    st.lights[0].position_eye = glm::vec4(1, 0, 1, 0);  // L at 45 degrees
    // Infinite viewer: h = normalize(L + (0,0,1)) at 22.5 degrees from n.
    const float nh = std::cos(3.14159265f / 8);
    check_rgb(shade(st, {5, 5, -3}, {0, 0, 1}), glm::vec3(std::pow(nh, 8.0f)));

    // Local viewer at p = (1, 0, -1): V = (-1, 0, 1)/sqrt2, L = (1, 0, 1)/sqrt2,
    // h = (0, 0, 1): n.h = 1.
    st.light_model.local_viewer = true;
    check_rgb(shade(st, {1, 0, -1}, {0, 0, 1}), glm::vec3(1.0f));
    // Same point, Phong's R.V: R = (-1, 0, 1)/sqrt2 == V, so R.V = 1 too;
    // move the point to (0, 0, -1): V = (0,0,1), R.V = s.
    st.light_model.specular_model = SpecularModel::reflection;
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), glm::vec3(std::pow(s, 8.0f)));
    // Infinite viewer with R.V: same as V = (0,0,1).
    st.light_model.local_viewer = false;
    check_rgb(shade(st, {3, 3, -1}, {0, 0, 1}), glm::vec3(std::pow(s, 8.0f)));
}

TEST_CASE("shininess 0 gives specular 1 wherever n.L > 0", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.specular = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    st.front.shininess = 0;
    st.lights[0].diffuse = glm::vec4(0, 0, 0, 1);
    st.lights[0].position_eye = glm::vec4(0, 1, 0.01f, 0);  // grazing, n.L > 0
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), glm::vec3(0.5f));
}

TEST_CASE("positional light with attenuation 1/(kc + kl d + kq d^2)", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.diffuse = glm::vec4(1);
    st.front.ambient = glm::vec4(1);
    Light& l = st.lights[0];
    l.specular = glm::vec4(0, 0, 0, 1);
    l.ambient = glm::vec4(0.3f, 0.3f, 0.3f, 1);
    l.position_eye = glm::vec4(0, 0, 2, 2);  // w = 2: the point (0, 0, 1)
    l.constant_attenuation = 1;
    l.linear_attenuation = 0.5f;
    l.quadratic_attenuation = 0.25f;
    // Vertex at (0,0,-1): d = 2, att = 1/(1 + 1 + 1) = 1/3; n.L = 1.
    // Ambient is attenuated too: (0.3 + 1) / 3.
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), glm::vec3(1.3f / 3.0f));
    // Vertex position with w != 1 is divided: (0,0,-2,2) is the same point.
    const LightingContext lc = prepare_lighting(st);
    check_rgb(light_face<lf_all>(lc, 0, glm::vec3(0, 0, -2) / 2.0f, {0, 0, 1}, glm::vec4(1)), glm::vec3(1.3f / 3.0f));
    // Non-attenuated point light at a slant: n.L = cos(45).
    l.linear_attenuation = l.quadratic_attenuation = 0;
    l.ambient = glm::vec4(0, 0, 0, 1);
    l.position_eye = glm::vec4(1, 0, 0, 1);
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), glm::vec3(1.0f / std::sqrt(2.0f)));
}

TEST_CASE("spotlight: exponent inside the cone, nothing (not even ambient) outside", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.diffuse = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    st.front.ambient = glm::vec4(1);
    Light& l = st.lights[0];
    l.specular = glm::vec4(0, 0, 0, 1);
    l.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1);
    l.position_eye = glm::vec4(0, 0, 0, 1);
    l.spot_direction_eye = glm::vec3(0, 0, -2);  // normalized internally
    l.spot_cutoff = 30;
    l.spot_exponent = 2;
    // Point 20 degrees off the axis at distance 1, normal facing the light.
    const float a = 20.0f * 3.14159265f / 180.0f;
    const glm::vec3 p(std::sin(a), 0, -std::cos(a));
    const glm::vec3 n = -p;
    const float spot = std::pow(std::cos(a), 2.0f);
    check_rgb(shade(st, p, n), glm::vec3(spot * (0.2f + 0.5f)));
    // 40 degrees: outside the 30-degree cone, the light contributes nothing.
    const float b = 40.0f * 3.14159265f / 180.0f;
    const glm::vec3 q(std::sin(b), 0, -std::cos(b));
    check_rgb(shade(st, q, -q), glm::vec3(0.0f));
    // Cutoff 180 is no spot at all.
    l.spot_cutoff = 180;
    check_rgb(shade(st, q, -q), glm::vec3(0.2f + 0.5f));
}

TEST_CASE("two-sided lighting: back material and the negated normal", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.light_model.two_side = true;
    st.front.diffuse = glm::vec4(1, 0, 0, 1);
    st.back.diffuse = glm::vec4(0, 0, 1, 0.5f);
    st.lights[0].specular = glm::vec4(0, 0, 0, 1);
    // Normal away from the light: the front gets nothing; the back face (-n) is lit.
    check_rgb(shade(st, {0, 0, -1}, {0, 0, -1}, 0), {0, 0, 0});
    const glm::vec4 back = shade(st, {0, 0, -1}, {0, 0, 1}, 1);  // caller passes -n for the back
    check_rgb(back, {0, 0, 1});
    CHECK(back.a == Approx(0.5f));
}

TEST_CASE("separate specular colour is added after clamping", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.emission = glm::vec4(-0.5f, -0.5f, -0.5f, 1);  // material colours are not clamped
    st.front.specular = glm::vec4(0.8f, 0.8f, 0.8f, 1);
    st.front.shininess = 0;
    st.lights[0].diffuse = glm::vec4(0, 0, 0, 1);
    // Single colour: clamp(-0.5 + 0.8) = 0.3.
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), glm::vec3(0.3f));
    // Separate: clamp(-0.5) + clamp(0.8) = 0.8.
    st.light_model.separate_specular = true;
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}), glm::vec3(0.8f));
}

TEST_CASE("colour material: each mode takes the vertex colour, for the chosen faces", "[renderer][lighting]") {
    const glm::vec4 vc(0.5f, 0.25f, 1.0f, 0.75f);
    RenderState st = dark_state();
    st.light_model.ambient = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    st.front.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1);
    st.front.diffuse = glm::vec4(0.4f, 0.4f, 0.4f, 1);
    st.front.specular = glm::vec4(0.1f, 0.1f, 0.1f, 1);
    st.front.emission = glm::vec4(0.05f, 0.05f, 0.05f, 1);
    st.front.shininess = 0;
    st.back = st.front;
    st.color_material = true;
    // n.L = 1, specular factor 1, global ambient 0.5, white light:
    // colour = e + 0.5 a + d + s.
    auto expect = [](glm::vec3 e, glm::vec3 a, glm::vec3 d, glm::vec3 s) { return e + 0.5f * a + d + s; };
    const glm::vec3 e(0.05f), a(0.2f), d(0.4f), s(0.1f), v(vc);
    struct Case {
        ColorMaterialMode mode;
        glm::vec3 want;
        float alpha;
    };
    const Case cases[] = {
        {ColorMaterialMode::ambient, expect(e, v, d, s), 1},
        {ColorMaterialMode::diffuse, expect(e, a, v, s), 0.75f},
        {ColorMaterialMode::specular, expect(e, a, d, v), 1},
        {ColorMaterialMode::emission, expect(v, a, d, s), 1},
        {ColorMaterialMode::ambient_and_diffuse, expect(e, v, v, s), 0.75f},
    };
    for (const Case& c : cases) {
        st.color_material_mode = c.mode;
        INFO("mode " << static_cast<int>(c.mode));
        const glm::vec4 got = shade(st, {0, 0, -1}, {0, 0, 1}, 0, vc);
        check_rgb(got, glm::min(c.want, glm::vec3(1)));
        CHECK(got.a == Approx(c.alpha));
    }
    // Back only (glColorMaterial(GL_BACK, GL_DIFFUSE)): the front keeps its material.
    st.color_material_mode = ColorMaterialMode::diffuse;
    st.color_material_front = false;
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}, 0, vc), expect(e, a, d, s));
    check_rgb(shade(st, {0, 0, -1}, {0, 0, 1}, 1, vc), glm::min(expect(e, a, v, s), glm::vec3(1)));
}

TEST_CASE("degenerate input never produces NaN", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.diffuse = glm::vec4(1);
    st.front.specular = glm::vec4(1);
    st.front.shininess = 128;
    st.light_model.local_viewer = true;
    st.lights[1].enabled = true;
    st.lights[1].position_eye = glm::vec4(0, 0, -1, 1);  // exactly at the vertex
    st.lights[1].diffuse = glm::vec4(1);
    st.lights[1].spot_cutoff = 10;
    st.lights[2].enabled = true;
    st.lights[2].position_eye = glm::vec4(0, 0, 0, 0);  // zero direction
    st.lights[2].diffuse = glm::vec4(1);
    st.lights[3].enabled = true;
    st.lights[3].position_eye = glm::vec4(1, 1, 1, 1);
    st.lights[3].constant_attenuation = 0;  // zero denominator at d = 0 only
    st.lights[3].diffuse = glm::vec4(1);
    for (glm::vec3 p : {glm::vec3(0, 0, -1), glm::vec3(0), glm::vec3(1, 1, 1)})
        for (glm::vec3 n : {glm::vec3(0), glm::vec3(0, 0, 1), glm::vec3(1e-30f)}) {
            const glm::vec4 c = shade(st, p, n);
            for (int i = 0; i < 4; ++i) CHECK(std::isfinite(c[i]));
        }
}

TEST_CASE("render(): lighting off gives the clamped vertex colour; flat uses the third vertex", "[renderer][lighting]") {
    Scene s = window_scene(4, 4);
    begin_batch(s, 0);
    const auto a = add_vertex(s, {0, 0, 0, 1}, {2, -1, 0.5f, 1}), b = add_vertex(s, {4, 0, 0, 1}, {2, -1, 0.5f, 1}),
               c = add_vertex(s, {4, 4, 0, 1}, {2, -1, 0.5f, 1});
    add_triangle(s, a, b, c);
    Framebuffer fb = render(s, single_thread());
    CHECK(fb.at(3, 1) == (RGBA8{255, 0, 128, 255}));
    s.states[0].shade_model = ShadeModel::flat;
    s.vertices.color[a] = glm::vec4(1, 0, 0, 1);
    s.vertices.color[b] = glm::vec4(0, 1, 0, 1);
    s.vertices.color[c] = glm::vec4(0, 0, 1, 1);
    fb = render(s, single_thread());
    CHECK(fb.at(3, 1) == (RGBA8{0, 0, 255, 255}));
}

TEST_CASE("Phong equals Gouraud when the lighting is constant over the triangle", "[renderer][lighting]") {
    // Equal vertex normals, directional light, infinite viewer: both models
    // evaluate the same equation with the same inputs at every pixel.
    Scene s;
    s.width = s.height = 32;
    RenderState st = dark_state();
    st.clip_from_eye = frustum(-0.1f, 0.1f, -0.1f, 0.1f, 0.1f, 10.0f);
    st.viewport = Viewport{0, 0, 32, 32};
    st.front.diffuse = glm::vec4(0.7f, 0.5f, 0.3f, 1);
    st.front.ambient = glm::vec4(0.3f, 0.2f, 0.1f, 1);
    st.light_model.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1);
    st.front.specular = glm::vec4(0.4f, 0.4f, 0.4f, 1);
    st.front.shininess = 10;
    st.lights[0].position_eye = glm::vec4(0.3f, 0.4f, 1, 0);
    s.states.push_back(st);
    begin_batch(s, 0);
    const glm::vec3 n = glm::normalize(glm::vec3(0.2f, 0.1f, 1));
    const auto a = add_vertex(s, {-1.5f, -1.5f, -2, 1}, glm::vec4(1), n), b = add_vertex(s, {1.5f, -1.5f, -2.5f, 1}, glm::vec4(1), n),
               c = add_vertex(s, {0, 2, -3, 1}, glm::vec4(1), n);
    add_triangle(s, a, b, c);
    RenderOptions gouraud = single_thread(), phong = single_thread();
    gouraud.shading_override = ShadeModel::smooth;
    phong.shading_override = ShadeModel::phong;
    RenderStats st_g;
    const Framebuffer g = render(s, gouraud, &st_g);
    const Framebuffer p = render(s, phong);
    CHECK(st_g.fragments > 100);
    CHECK(g.color == p.color);
    CHECK(g.depth == p.depth);
}

TEST_CASE("fast_pow tracks powf over the specular and spot range", "[renderer][lighting]") {
    // Relative error bound 2e-5 at the largest exponent, i.e. below 0.005 in
    // 8-bit units; compared against double-precision pow.
    double worst = 0;
    for (float y : {0.5f, 1.0f, 2.0f, 7.3f, 10.0f, 32.0f, 64.0f, 100.0f, 128.0f})
        for (int i = 1; i <= 4000; ++i) {
            const float x = static_cast<float>(i) / 4000.0f;
            const double want = std::pow(static_cast<double>(x), static_cast<double>(y));
            const double got = fast_pow(x, y);
            if (want > 1e-30) worst = std::max(worst, std::fabs(got - want) / want);
            else CHECK(got <= 1e-30);
        }
    CHECK(worst < 2e-5);
    CHECK(fast_pow(0.0f, 5.0f) == 0.0f);
    CHECK(fast_pow(1.0f, 128.0f) == 1.0f);
    CHECK(specular_power(0.0f, 0.0f) == 1.0f);
}

namespace {

/// `layers` full-viewport Phong quads drawn back to front (each nearer one
/// passes the depth test), lit by a directional and a point light.
Scene overdraw_scene(int layers, bool depth_clear_between) {
    Scene s;
    s.width = s.height = 24;
    RenderState st = dark_state();
    st.clip_from_eye = frustum(-0.1f, 0.1f, -0.1f, 0.1f, 0.1f, 10.0f);
    st.viewport = Viewport{0, 0, 24, 24};
    st.depth_test = true;
    st.shade_model = ShadeModel::phong;
    st.front.diffuse = glm::vec4(0.6f, 0.5f, 0.4f, 1);
    st.front.specular = glm::vec4(0.5f);
    st.front.shininess = 30;
    st.lights[1].enabled = true;
    st.lights[1].position_eye = glm::vec4(0.5f, 0.5f, -1, 1);
    st.lights[1].diffuse = glm::vec4(0.3f, 0.6f, 0.2f, 1);
    s.states.push_back(st);
    add_clear(s, glm::vec4(0, 0, 0, 1));
    for (int l = 0; l < layers; ++l) {
        if (depth_clear_between && l > 0) add_clear(s, glm::vec4(0), 1.0f, false, true);
        begin_batch(s, 0);
        const float z = -3.0f - 0.2f * static_cast<float>(layers - 1 - l);
        const glm::vec3 n = glm::normalize(glm::vec3(0.1f * l, 0.2f, 1));
        const auto a = add_vertex(s, {-10, -10, z, 1}, glm::vec4(1), n), b = add_vertex(s, {10, -10, z, 1}, glm::vec4(1), n),
                   c = add_vertex(s, {10, 10, z, 1}, glm::vec4(1), glm::vec3(0, 0, 1)),
                   d = add_vertex(s, {-10, 10, z, 1}, glm::vec4(1), n);
        add_triangle(s, a, b, c);
        add_triangle(s, a, c, d);
    }
    return s;
}

}  // namespace

TEST_CASE("deferred Phong lights each visible pixel once, whatever the overdraw", "[renderer][lighting]") {
    // The front layer of 8 equals the same layer drawn alone, and the lighting
    // ran once per covered pixel.
    Scene eight = overdraw_scene(8, false);
    RenderStats st8;
    const Framebuffer f8 = render(eight, single_thread(), &st8);
    CHECK(st8.shaded_fragments == 8 * st8.phong_evaluations);
    CHECK(st8.phong_evaluations == 24u * 24u);

    // The same front layer alone: keep only the last batch.
    Scene one = eight;
    one.commands.erase(one.commands.begin() + 1, one.commands.end() - 1);
    const Framebuffer f1 = render(one, single_thread());
    CHECK(f8.color == f1.color);

    // A depth-only clear between layers keeps the colours: every layer then
    // passes, the last one drawn is what remains, lit once per pixel per
    // visible-at-clear generation.
    Scene cleared = overdraw_scene(3, true);
    RenderStats stc;
    const Framebuffer fc = render(cleared, single_thread(), &stc);
    CHECK(stc.phong_evaluations == 3u * 24u * 24u);
    Scene last = cleared;
    last.commands.erase(last.commands.begin() + 1, last.commands.end() - 1);
    CHECK(fc.color == render(last, single_thread()).color);
}

TEST_CASE("a directional spotlight: constant spot factor, or nothing outside the cone", "[renderer][lighting]") {
    RenderState st = dark_state();
    st.front.diffuse = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    st.front.ambient = glm::vec4(1);
    Light& l = st.lights[0];
    l.specular = glm::vec4(0, 0, 0, 1);
    l.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1);
    l.position_eye = glm::vec4(0, 0, 1, 0);  // light travels along -z
    l.spot_cutoff = 45;
    l.spot_exponent = 3;
    // Spot axis 30 degrees off the light's travel direction: factor cos^3(30).
    const float a = 30.0f * 3.14159265f / 180.0f;
    l.spot_direction_eye = glm::vec3(std::sin(a), 0, -std::cos(a));
    check_rgb(shade(st, {4, 2, -7}, {0, 0, 1}), glm::vec3(std::pow(std::cos(a), 3.0f) * 0.7f));
    // 60 degrees off: outside the 45-degree cone, ambient gone too.
    const float b = 60.0f * 3.14159265f / 180.0f;
    l.spot_direction_eye = glm::vec3(std::sin(b), 0, -std::cos(b));
    check_rgb(shade(st, {4, 2, -7}, {0, 0, 1}), glm::vec3(0.0f));
}

TEST_CASE("vertex lighting skips culled, off-screen and sub-pixel geometry", "[renderer][lighting]") {
    // Three lit triangles: one back-facing under GL_CULL_FACE, one entirely
    // off screen, one smaller than a pixel between pixel centres; only a
    // fourth, visible one needs its vertices lit.
    Scene s = window_scene(16, 16);
    RenderState& st = s.states[0];
    st.lighting = true;
    st.lights[0].enabled = true;
    st.lights[0].diffuse = glm::vec4(1);
    st.cull = true;
    begin_batch(s, 0);
    auto tri = [&](glm::vec2 a, glm::vec2 b, glm::vec2 c) {
        add_triangle(s, add_vertex(s, {a, 0, 1}), add_vertex(s, {b, 0, 1}), add_vertex(s, {c, 0, 1}));
    };
    tri({1, 1}, {1, 12}, {12, 1});              // clockwise: back, culled
    tri({40, 40}, {50, 40}, {40, 50});          // off screen (inside the guard band)
    tri({3.6f, 3.6f}, {3.9f, 3.6f}, {3.6f, 3.9f});  // covers no pixel centre
    tri({1, 1}, {12, 1}, {1, 12});              // visible
    RenderStats stats;
    const Framebuffer fb = render(s, single_thread(), &stats);
    CHECK(stats.lit_vertices == 3);
    CHECK(fb.at(2, 2).a == 255);
    // Without culling the back face is lit too.
    s.states[0].cull = false;
    render(s, single_thread(), &stats);
    CHECK(stats.lit_vertices == 6);
}
