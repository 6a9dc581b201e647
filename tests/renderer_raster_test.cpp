// Rasterization, depth, culling, clipping, viewports and threads on small
// hand-built scenes. Expected values are analytic (pixel centres inside a
// shape, counts) or properties (exactly-once coverage, thread independence).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "renderer/setup.hpp"
#include "renderer_test_util.hpp"

using namespace glim::render;
using namespace glim::render::test;

namespace {

int covered(const Framebuffer& fb) {
    int n = 0;
    for (const RGBA8& p : fb.color) n += p.a != 0;
    return n;
}

/// Renders and returns (covered pixels, fragments the renderer generated):
/// equal counts mean no pixel was hit twice.
std::pair<int, std::uint64_t> coverage_and_fragments(const Scene& s) {
    RenderStats st;
    const Framebuffer fb = render(s, single_thread(), &st);
    return {covered(fb), st.fragments};
}

bool inside_convex(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
    // Strictly inside a counter-clockwise convex polygon.
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) <= 0) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("a full-screen quad covers every pixel exactly once", "[renderer][raster]") {
    for (int size : {1, 7, 16, 33}) {
        Scene s = window_scene(size, size + 3);
        const float w = static_cast<float>(size), h = static_cast<float>(size + 3);
        add_window_triangle(s, {0, 0}, {w, 0}, {w, h});
        add_window_triangle(s, {0, 0}, {w, h}, {0, h});
        const auto [cov, frags] = coverage_and_fragments(s);
        CHECK(cov == size * (size + 3));
        CHECK(frags == static_cast<std::uint64_t>(size * (size + 3)));
    }
}

TEST_CASE("two triangles sharing an edge: no gap, no pixel twice", "[renderer][raster]") {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> coord(0.0f, 24.0f);
    std::uniform_int_distribution<int> grid(0, 24 * 4);
    int checked = 0;
    for (int iter = 0; iter < 400; ++iter) {
        // A convex quad a b c d (counter-clockwise), split along a-c.
        auto pick = [&] {
            return iter % 2 ? glm::vec2(coord(rng), coord(rng))
                            : glm::vec2(static_cast<float>(grid(rng)) / 4.0f, static_cast<float>(grid(rng)) / 4.0f);
        };
        glm::vec2 p[4] = {pick(), pick(), pick(), pick()};
        // Sort by angle around the centroid to get a (possibly concave-free) order.
        glm::vec2 c = (p[0] + p[1] + p[2] + p[3]) * 0.25f;
        std::sort(p, p + 4, [&](glm::vec2 u, glm::vec2 v) {
            return std::atan2(u.y - c.y, u.x - c.x) < std::atan2(v.y - c.y, v.x - c.x);
        });
        std::vector<glm::dvec2> quad(p, p + 4);
        bool convex = true;
        for (int i = 0; i < 4; ++i) {
            const glm::dvec2 a = quad[i], b = quad[(i + 1) % 4], d = quad[(i + 2) % 4];
            if ((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x) <= 1e-3) convex = false;
        }
        if (!convex) continue;
        Scene s = window_scene(24, 24);
        add_window_triangle(s, p[0], p[1], p[2], glm::vec4(1, 0, 0, 1));
        add_window_triangle(s, p[0], p[2], p[3], glm::vec4(0, 1, 0, 1));
        RenderStats st;
        const Framebuffer fb = render(s, single_thread(), &st);
        CHECK(static_cast<std::uint64_t>(covered(fb)) == st.fragments);  // nothing drawn twice
        // Every pixel centre strictly inside the quad is drawn (no crack along a-c).
        // The vertices are snapped to 1/256 pixel, so allow centres within
        // 1/128 pixel of the boundary either way.
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                const glm::dvec2 centre(x + 0.5, y + 0.5);
                bool deep = inside_convex(quad, centre);
                for (int i = 0; i < 4 && deep; ++i) {
                    const glm::dvec2 a = quad[i], b = quad[(i + 1) % 4];
                    const double dist = ((b.x - a.x) * (centre.y - a.y) - (b.y - a.y) * (centre.x - a.x)) /
                                        glm::length(b - a);
                    if (dist < 1.0 / 128) deep = false;
                }
                if (deep) CHECK(fb.at(x, y).a != 0);
            }
        ++checked;
    }
    CHECK(checked > 100);
}

TEST_CASE("a jittered mesh is watertight: every pixel once", "[renderer][raster]") {
    // A grid of shared vertices with sub-pixel jitter covering more than the
    // framebuffer: the union is everything, and fragments == pixels.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-0.2f, 0.2f);  // small enough that no triangle folds over
    const int n = 12, size = 40;
    const float step = 5.0f;
    Scene s = window_scene(size, size);
    std::vector<std::uint32_t> ids;
    begin_batch(s, 0);
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const bool border = i == 0 || j == 0 || i == n || j == n;
            const float x = -10.0f + i * step + (border ? 0 : jitter(rng) * step);
            const float y = -10.0f + j * step + (border ? 0 : jitter(rng) * step);
            ids.push_back(add_vertex(s, {x, y, 0, 1}));
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const auto a = ids[j * (n + 1) + i], b = ids[j * (n + 1) + i + 1], c = ids[(j + 1) * (n + 1) + i + 1],
                       d = ids[(j + 1) * (n + 1) + i];
            if ((i + j) % 2) {
                add_triangle(s, a, b, c);
                add_triangle(s, a, c, d);
            } else {
                add_triangle(s, a, b, d);
                add_triangle(s, b, c, d);
            }
        }
    const auto [cov, frags] = coverage_and_fragments(s);
    CHECK(cov == size * size);
    CHECK(frags == static_cast<std::uint64_t>(size * size));
}

TEST_CASE("fill rule: left and bottom edges in, right and top edges out", "[renderer][raster]") {
    // Edges through pixel centres, as probed on llvmpipe: the square of centres
    // (1.5..5.5)^2 as two triangles gives columns 1..4 and rows 1..4.
    Scene s = window_scene(8, 8);
    add_window_triangle(s, {1.5f, 1.5f}, {5.5f, 1.5f}, {5.5f, 5.5f});
    add_window_triangle(s, {1.5f, 1.5f}, {5.5f, 5.5f}, {1.5f, 5.5f});
    const Framebuffer fb = render(s, single_thread());
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) CHECK((fb.at(x, y).a != 0) == (x >= 1 && x <= 4 && y >= 1 && y <= 4));
}

TEST_CASE("every depth function and the depth mask", "[renderer][raster]") {
    struct Expect {
        DepthFunc f;
        bool second_wins_nearer, second_wins_equal, second_wins_farther;
    };
    const Expect table[] = {
        {DepthFunc::never, false, false, false},  {DepthFunc::less, true, false, false},
        {DepthFunc::equal, false, true, false},   {DepthFunc::lequal, true, true, false},
        {DepthFunc::greater, false, false, true}, {DepthFunc::notequal, true, false, true},
        {DepthFunc::gequal, false, true, true},   {DepthFunc::always, true, true, true},
    };
    for (const Expect& e : table) {
        for (int which = 0; which < 3; ++which) {
            // First quad at eye z = 0 (window depth 0.5); second nearer, equal, farther.
            const float z2 = which == 0 ? 0.5f : which == 1 ? 0.0f : -0.5f;
            Scene s = window_scene(4, 4);
            RenderState second = s.states[0];
            s.states[0].depth_test = true;
            second.depth_test = true;
            second.depth_func = e.f;
            s.states.push_back(second);
            add_clear(s, glm::vec4(0), 1.0f);
            begin_batch(s, 0);
            auto quad = [&](float z, glm::vec4 color) {
                const auto a = add_vertex(s, {0, 0, z, 1}, color), b = add_vertex(s, {4, 0, z, 1}, color),
                           c = add_vertex(s, {4, 4, z, 1}, color), d = add_vertex(s, {0, 4, z, 1}, color);
                add_triangle(s, a, b, c);
                add_triangle(s, a, c, d);
            };
            quad(0.0f, glm::vec4(1, 0, 0, 1));
            begin_batch(s, 1);
            quad(z2, glm::vec4(0, 1, 0, 1));
            const Framebuffer fb = render(s, single_thread());
            const bool wins = which == 0 ? e.second_wins_nearer : which == 1 ? e.second_wins_equal : e.second_wins_farther;
            INFO("func " << static_cast<int>(e.f) << " case " << which);
            CHECK(fb.at(2, 2).g == (wins ? 255 : 0));
            // glOrtho(-1, 1) maps eye z to window depth 0.5 - z / 2.
            CHECK(fb.depth_at(2, 2) == Approx(wins ? 0.5f - z2 * 0.5f : 0.5f));
        }
    }

    // depth_write = false: the colour is written, the depth is not.
    Scene s = window_scene(2, 2);
    s.states[0].depth_test = true;
    s.states[0].depth_write = false;
    add_window_triangle(s, {0, 0}, {2, 0}, {2, 2});
    Framebuffer fb = render(s, single_thread());
    CHECK(fb.at(1, 0).a == 255);
    CHECK(fb.depth_at(1, 0) == 1.0f);
    // Depth test disabled: no depth writes either (GL).
    s.states[0].depth_test = false;
    s.states[0].depth_write = true;
    fb = render(s, single_thread());
    CHECK(fb.at(1, 0).a == 255);
    CHECK(fb.depth_at(1, 0) == 1.0f);
}

TEST_CASE("face culling with cull mode and front face", "[renderer][raster]") {
    for (int cull = 0; cull < 4; ++cull)
        for (FrontFace ff : {FrontFace::ccw, FrontFace::cw}) {
            Scene s = window_scene(8, 4);
            s.states[0].cull = cull != 3;
            s.states[0].cull_mode = cull == 0 ? CullMode::front : cull == 1 ? CullMode::back : CullMode::front_and_back;
            s.states[0].front_face = ff;
            add_window_triangle(s, {0, 0}, {4, 0}, {0, 4});  // counter-clockwise on screen
            add_window_triangle(s, {4, 0}, {4, 4}, {8, 0});  // clockwise
            const Framebuffer fb = render(s, single_thread());
            const bool ccw_is_front = ff == FrontFace::ccw;
            const bool front_drawn = cull == 3 || cull == 1;
            const bool back_drawn = cull == 3 || cull == 0;
            INFO("cull " << cull << " front face " << static_cast<int>(ff));
            CHECK((fb.at(1, 1).a != 0) == (ccw_is_front ? front_drawn : back_drawn));
            CHECK((fb.at(5, 1).a != 0) == (ccw_is_front ? back_drawn : front_drawn));
        }
}

namespace {

/// A floor quad y = -1 from z = +far_behind (behind the eye) to z = -100,
/// seen by a 90-degree frustum: everything below the horizon row is floor.
Scene floor_scene(int size, ShadeModel shading, float behind) {
    Scene s;
    s.width = s.height = size;
    RenderState st;
    st.clip_from_eye = frustum(-0.1f, 0.1f, -0.1f, 0.1f, 0.1f, 1000.0f);
    st.viewport = Viewport{0, 0, size, size};
    st.shade_model = shading;
    st.depth_test = true;
    s.states.push_back(st);
    add_clear(s, glm::vec4(0));
    begin_batch(s, 0);
    const auto a = add_vertex(s, {-50, -1, behind, 1}, {1, 0, 0, 1});
    const auto b = add_vertex(s, {50, -1, behind, 1}, {0, 1, 0, 1});
    const auto c = add_vertex(s, {50, -1, -100, 1}, {0, 0, 1, 1});
    const auto d = add_vertex(s, {-50, -1, -100, 1}, {1, 1, 0, 1});
    add_triangle(s, a, b, c);
    add_triangle(s, a, c, d);
    return s;
}

}  // namespace

TEST_CASE("geometry crossing the near plane and behind the eye is clipped", "[renderer][clip]") {
    const int size = 64;
    for (float behind : {5.0f, 1e6f}) {
        const Scene s = floor_scene(size, ShadeModel::smooth, behind);
        RenderStats st;
        const Framebuffer fb = render(s, single_thread(), &st);
        CHECK(st.clipped_triangles == 2);
        // The floor at eye z < 0 projects to y_ndc = -1 / |z|: every row below
        // the far edge (z = -100, y_ndc = -0.01) is covered across the whole
        // width (the quad is 100 wide), every row above it is empty.
        for (int y = 0; y < size; ++y) {
            const double y_ndc = (y + 0.5) / size * 2 - 1;
            int row = 0;
            for (int x = 0; x < size; ++x) row += fb.at(x, y).a != 0;
            if (y_ndc < -0.01 - 0.04) CHECK(row == size);
            if (y_ndc > -0.01 + 0.04) CHECK(row == 0);
        }
        for (float d : fb.depth) REQUIRE(std::isfinite(d));
    }
}

TEST_CASE("vertices at w = 0 and w < 0 never produce NaN or stray pixels", "[renderer][clip]") {
    Scene s;
    s.width = s.height = 16;
    RenderState st;
    st.clip_from_eye = glm::mat4(1.0f);  // clip = eye: w comes straight from the vertex
    st.viewport = Viewport{0, 0, 16, 16};
    st.depth_test = true;
    s.states.push_back(st);
    begin_batch(s, 0);
    const float ws[] = {0.0f, -0.0f, 1e-30f, -1e-30f, -1.0f, 1.0f};
    for (float w0 : ws)
        for (float w1 : ws) {
            const auto a = add_vertex(s, {-0.5f, -0.5f, 0, w0}), b = add_vertex(s, {0.5f, -0.5f, 0, w1}),
                       c = add_vertex(s, {0, 0.5f, 0, 1});
            add_triangle(s, a, b, c);
        }
    const Framebuffer fb = render(s, single_thread());
    for (float d : fb.depth) CHECK(std::isfinite(d));
    CHECK(covered(fb) > 0);
}

TEST_CASE("flat shading takes the provoking vertex, also after clipping", "[renderer][clip]") {
    // The provoking (third) vertex c lies behind the eye and is clipped away;
    // every visible pixel still has its colour.
    Scene s = floor_scene(32, ShadeModel::flat, 5.0f);
    const Framebuffer fb = render(s, single_thread());
    int drawn = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            const RGBA8 p = fb.at(x, y);
            if (p.a == 0) continue;
            ++drawn;
            // Triangle (a, b, c) is blue (c), triangle (a, c, d) is yellow (d).
            const bool blue = p == RGBA8{0, 0, 255, 255}, yellow = p == RGBA8{255, 255, 0, 255};
            CHECK((blue || yellow));
        }
    CHECK(drawn > 0);

    // And a triangle whose provoking vertex is off screen to the side (guard band clipped).
    Scene t = window_scene(16, 16);
    t.states[0].shade_model = ShadeModel::flat;
    begin_batch(t, 0);
    const auto a = add_vertex(t, {1, 1, 0, 1}, {1, 0, 0, 1}), b = add_vertex(t, {15, 1, 0, 1}, {0, 1, 0, 1}),
               c = add_vertex(t, {8, 1e5f, 0, 1}, {0.2f, 0.4f, 0.6f, 1});
    add_triangle(t, a, b, c);
    RenderStats st;
    const Framebuffer fb2 = render(t, single_thread(), &st);
    CHECK(st.clipped_triangles == 1);
    CHECK(fb2.at(8, 8) == (RGBA8{51, 102, 153, 255}));
}

TEST_CASE("viewports: several in one image, clipped to their rectangle; clears ignore them", "[renderer][raster]") {
    Scene s = window_scene(16, 8);
    // Left viewport 8x8 and right viewport 8x8, each with glOrtho(0,1,0,1).
    s.states[0].viewport = Viewport{0, 0, 8, 8};
    s.states[0].clip_from_eye = ortho(0, 1, 0, 1, -1, 1);
    RenderState right = s.states[0];
    right.viewport = Viewport{8, 0, 8, 8};
    s.states.push_back(right);
    add_clear(s, glm::vec4(0, 0, 1, 1));
    // A triangle far larger than the viewport: must stay inside it.
    add_window_triangle(s, {-3, -3}, {5, -3}, {-3, 5}, glm::vec4(1, 0, 0, 1), 0);
    add_window_triangle(s, {0.5f, 0}, {1, 0}, {1, 1}, glm::vec4(0, 1, 0, 1), 1);
    const Framebuffer fb = render(s, single_thread());
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) CHECK(fb.at(x, y) == (RGBA8{255, 0, 0, 255}));
    CHECK(fb.at(15, 1) == (RGBA8{0, 255, 0, 255}));
    CHECK(fb.at(9, 6) == (RGBA8{0, 0, 255, 255}));

    // A clear after drawing covers the whole framebuffer whatever the viewport.
    add_clear(s, glm::vec4(0.5f, 0.5f, 0.5f, 1), 0.25f);
    const Framebuffer cleared = render(s, single_thread());
    for (std::size_t i = 0; i < cleared.color.size(); ++i) {
        CHECK(cleared.color[i] == (RGBA8{128, 128, 128, 255}));
        CHECK(cleared.depth[i] == 0.25f);
    }
}

TEST_CASE("glDepthRange maps window depth", "[renderer][raster]") {
    Scene s = window_scene(2, 2);
    s.states[0].depth_test = true;
    s.states[0].depth_func = DepthFunc::always;
    s.states[0].depth_near = 0.25f;
    s.states[0].depth_far = 0.75f;
    begin_batch(s, 0);
    // eye z = 1 is the near plane of glOrtho(..., -1, 1): ndc z = -1.
    const auto a = add_vertex(s, {0, 0, 1, 1}), b = add_vertex(s, {2, 0, 1, 1}), c = add_vertex(s, {2, 2, 1, 1});
    add_triangle(s, a, b, c);
    const Framebuffer fb = render(s, single_thread());
    CHECK(fb.depth_at(1, 0) == Approx(0.25f));
}

TEST_CASE("output is bit-identical for any thread count", "[renderer][threads]") {
    // Many overlapping lit triangles, depth tested, smooth and Phong.
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> u(-1, 1);
    for (ShadeModel shading : {ShadeModel::smooth, ShadeModel::phong, ShadeModel::flat}) {
        Scene s;
        s.width = 203;
        s.height = 151;
        RenderState st;
        st.clip_from_eye = frustum(-0.1f, 0.1f, -0.075f, 0.075f, 0.1f, 100.0f);
        st.viewport = Viewport{0, 0, 203, 151};
        st.depth_test = true;
        st.lighting = true;
        st.shade_model = shading;
        st.lights[0].enabled = true;
        st.lights[0].diffuse = glm::vec4(1);
        st.lights[0].specular = glm::vec4(1);
        st.lights[1].enabled = true;
        st.lights[1].position_eye = glm::vec4(1, 1, -2, 1);
        st.lights[1].diffuse = glm::vec4(0.5f, 0.2f, 0.1f, 1);
        st.lights[1].linear_attenuation = 0.3f;
        st.front.specular = glm::vec4(0.8f);
        st.front.shininess = 20;
        s.states.push_back(st);
        add_clear(s, glm::vec4(0.1f, 0.2f, 0.3f, 1));
        begin_batch(s, 0);
        for (int t = 0; t < 600; ++t) {
            const glm::vec3 c(u(rng) * 3, u(rng) * 2, -4 + u(rng) * 3.5f);
            std::uint32_t id[3];
            for (auto& i : id)
                i = add_vertex(s, glm::vec4(c + glm::vec3(u(rng), u(rng), u(rng)) * 0.8f, 1),
                               glm::vec4(1), glm::normalize(glm::vec3(u(rng), u(rng), 1.5f)));
            add_triangle(s, id[0], id[1], id[2]);
        }
        // A depth-only clear mid-frame (deferred Phong pixels must be shaded
        // before it) and the same triangles again, unlit, over half the image.
        add_clear(s, glm::vec4(0), 1.0f, false, true);
        RenderState half = s.states[0];
        half.lighting = false;
        half.viewport = Viewport{0, 0, 101, 151};
        s.states.push_back(half);
        const DrawBatch again = s.batches[0];
        s.batches.push_back(again);
        s.batches.back().state = 1;
        s.commands.push_back(Command{Command::Kind::draw, 1});
        RenderOptions one;
        one.threads = 1;
        const Framebuffer ref = render(s, one);
        for (int threads : {2, 3, 4, 7, 16}) {
            RenderOptions o;
            o.threads = threads;
            RenderStats stats;
            const Framebuffer fb = render(s, o, &stats);
            CHECK(stats.threads == threads);
            CHECK(fb.color == ref.color);
            CHECK(fb.depth == ref.depth);
        }
    }
}

// Under Phong, a batch that reuses an earlier batch's vertices starts a new
// run, and the first run's deferred pixels wait, unresolved, for the next
// run's resolve. Each band of that run drops its own records once resolved
// (the next band reuses the memory); the first run's records, below them,
// must survive for the bands that still show them. The reference draws
// the second batch from copies of the vertices: one run, the same image.
TEST_CASE("deferred pixels of an unresolved run keep their records through the next run", "[renderer][threads]") {
    auto scene = [](bool reuse_vertices) {
        Scene s;
        s.width = 96;
        s.height = 160;  // 5 bands of 32 rows
        RenderState st;
        st.clip_from_eye = ortho(0, 96, 0, 160, -1, 1);
        st.viewport = Viewport{0, 0, 96, 160};
        st.depth_test = true;
        st.depth_func = DepthFunc::lequal;
        st.lighting = true;
        st.shade_model = ShadeModel::phong;
        st.lights[0].enabled = true;
        st.lights[0].position_eye = glm::vec4(30, 70, 60, 1);
        st.lights[0].diffuse = glm::vec4(1);
        st.front.diffuse = glm::vec4(1, 0.1f, 0.1f, 1);
        s.states.push_back(st);
        st.front.diffuse = glm::vec4(0.1f, 1, 0.1f, 1);
        s.states.push_back(st);
        add_clear(s, glm::vec4(0, 0, 0, 1));
        // A grid of 8 x 10 quads of 12 x 16 pixels, normals tilted per vertex.
        std::uint32_t grid[11][9];
        for (int j = 0; j <= 10; ++j)
            for (int i = 0; i <= 8; ++i)
                grid[j][i] = add_vertex(s, glm::vec4(12.0f * i, 16.0f * j, 0, 1), glm::vec4(1),
                                        glm::normalize(glm::vec3(0.1f * (i - 4), 0.1f * (j - 5), 1)));
        auto quads = [&](int j0, int j1, const std::uint32_t (*v)[9]) {
            for (int j = j0; j < j1; ++j)
                for (int i = 0; i < 8; ++i) {
                    add_triangle(s, v[j][i], v[j][i + 1], v[j + 1][i + 1]);
                    add_triangle(s, v[j][i], v[j + 1][i + 1], v[j + 1][i]);
                }
        };
        begin_batch(s, 0);
        quads(0, 10, grid);
        // The second material over rows 32 to 95 (bands 1 and 2) only.
        std::uint32_t copies[11][9];
        for (int j = 0; j <= 10; ++j)
            for (int i = 0; i <= 8; ++i) {
                const std::uint32_t v = grid[j][i];
                copies[j][i] = reuse_vertices ? v
                                              : add_vertex(s, s.vertices.position_eye[v], s.vertices.color[v],
                                                           s.vertices.normal_eye[v]);
            }
        begin_batch(s, 1);
        quads(2, 6, copies);
        return s;
    };
    const Scene reused = scene(true), copied = scene(false);
    const Framebuffer ref = render(copied, single_thread());
    // The test means something: both materials show, in their rows.
    CHECK(ref.at(40, 10).r > 3 * ref.at(40, 10).g);
    CHECK(ref.at(40, 60).g > 3 * ref.at(40, 60).r);
    CHECK(ref.at(40, 150).r > 3 * ref.at(40, 150).g);
    for (int threads : {1, 2, 3}) {
        RenderOptions o;
        o.threads = threads;
        const Framebuffer fb = render(reused, o);
        CHECK(fb.color == ref.color);
        CHECK(fb.depth == ref.depth);
    }
}

TEST_CASE("encode_png writes the top row first", "[renderer][png]") {
    Framebuffer fb(3, 2);
    fb.at(0, 0) = RGBA8{255, 0, 0, 255};  // bottom-left
    fb.at(2, 1) = RGBA8{0, 255, 0, 128};  // top-right
    const std::vector<unsigned char> png = encode_png(fb);
    REQUIRE(!png.empty());
    int w = 0, h = 0, comp = 0;
    unsigned char* pixels = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &comp, 4);
    REQUIRE(pixels != nullptr);
    CHECK(w == 3);
    CHECK(h == 2);
    // Decoded row 0 is the top row.
    CHECK(pixels[(0 * 3 + 2) * 4 + 1] == 255);
    CHECK(pixels[(0 * 3 + 2) * 4 + 3] == 128);
    CHECK(pixels[(1 * 3 + 0) * 4 + 0] == 255);
    stbi_image_free(pixels);
}

TEST_CASE("row pitch: whole 64-byte groups, rows 1 to 8 apart never within two groups modulo 4 KB",
          "[renderer][raster]") {
    // The property plane_pitch is for, in bytes: a row k below another
    // (k = 1..8) starts more than 128 bytes (two groups of 16 floats) from
    // it modulo 4096, so a walk up to three groups wide never loads a row
    // at an address that agrees below 4 KB with one it has just stored.
    // The rule before this one gave 1040 for 1024, whose next row lies one
    // group away.
    int widths = 0, padded = 0;
    for (int width = 0; width <= 4200; ++width) {
        const int pitch = plane_pitch(width);
        const int rounded = (width + 15) / 16 * 16;
        REQUIRE(pitch % 16 == 0);
        REQUIRE(pitch >= rounded);
        REQUIRE(pitch - rounded <= 5 * 16);  // a few groups at most
        for (int k = 1; k <= 8; ++k) {
            const long bytes = static_cast<long>(k) * pitch * 4 % 4096;
            REQUIRE(std::min(bytes, 4096 - bytes) > 128);
        }
        ++widths;
        padded += pitch != rounded;
    }
    CHECK(plane_pitch(1024) == 1072);
    CHECK(plane_pitch(1920) == 1936);
    std::printf("[raster] plane_pitch: %d widths, %d of them padded past their 16-pixel rounding\n", widths,
                padded);
}

TEST_CASE("floor_div is exact near every integer boundary", "[renderer][raster]") {
    std::mt19937_64 rng(5);
    for (int i = 0; i < 200000; ++i) {
        const std::int64_t d = static_cast<std::int64_t>(rng() % (std::uint64_t{1} << (1 + rng() % 40))) + 1;
        std::int64_t n = static_cast<std::int64_t>(rng() % (std::uint64_t{1} << (1 + rng() % 52)));
        if (rng() & 1) n = -n;
        n += static_cast<std::int64_t>(rng() % 3) - 1;  // around multiples too
        std::int64_t want = n / d;
        if (n % d != 0 && n < 0) --want;
        REQUIRE(floor_div(n, d) == want);
        REQUIRE(floor_div(want * d, d) == want);
    }
}

TEST_CASE("huge and one-pixel viewports, triangles far larger than the screen", "[renderer][clip]") {
    // A viewport 100000 pixels wide centred on a 16x16 framebuffer: the guard
    // band keeps window coordinates small, and the full-screen quad still
    // covers every pixel exactly once.
    Scene s = window_scene(16, 16);
    s.states[0].viewport = Viewport{-50000, -50000, 100000, 100000};
    s.states[0].clip_from_eye = ortho(-1, 1, -1, 1, -1, 1);
    add_window_triangle(s, {-1e6f, -1e6f}, {1e6f, -1e6f}, {1e6f, 1e6f});
    add_window_triangle(s, {-1e6f, -1e6f}, {1e6f, 1e6f}, {-1e6f, 1e6f});
    RenderStats st;
    Framebuffer fb = render(s, single_thread(), &st);
    CHECK(covered(fb) == 256);
    CHECK(st.fragments == 256u);

    // One-pixel viewport: only that pixel is touched.
    Scene t = window_scene(8, 8);
    t.states[0].viewport = Viewport{3, 4, 1, 1};
    t.states[0].clip_from_eye = ortho(-1, 1, -1, 1, -1, 1);
    add_window_triangle(t, {-5, -5}, {5, -5}, {0, 5});
    fb = render(t, single_thread());
    CHECK(covered(fb) == 1);
    CHECK(fb.at(3, 4).a == 255);
}
