// The GL state machine against hand-computed GLM results and the GL 1.x
// specification: matrix stacks, light transforms, normals, primitive assembly,
// validation and defaults.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"
#include "renderer/huge_pages.hpp"

using namespace glim;
using namespace glim::gl;
using namespace glim::gl;

namespace {

bool near(const glm::vec4& a, const glm::vec4& b, float eps = 1e-6f) {
    for (int i = 0; i < 4; ++i)
        if (std::fabs(a[i] - b[i]) > eps) return false;
    return true;
}
bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-6f) {
    for (int i = 0; i < 3; ++i)
        if (std::fabs(a[i] - b[i]) > eps) return false;
    return true;
}
bool near(const glm::mat4& a, const glm::mat4& b, float eps = 1e-6f) {
    for (int c = 0; c < 4; ++c)
        if (!near(a[c], b[c], eps)) return false;
    return true;
}

struct Fixture {
    render::Scene scene;
    GlContext gl{scene};
};

void draw(GlContext& gl, GLenum mode, int n) {
    REQUIRE(gl.begin(mode));
    for (int i = 0; i < n; ++i) REQUIRE(gl.vertex(float(i), float(i * i % 7), 0, 1));
    REQUIRE(gl.end());
}

}  // namespace

TEST_CASE("defaults follow the GL 1.x specification", "[gl_state]") {
    Fixture f;
    float v[16];
    int n = 0;
    REQUIRE(f.gl.get_light(GL_LIGHT0, GL_DIFFUSE, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(1, 1, 1, 1));
    REQUIRE(f.gl.get_light(GL_LIGHT1, GL_DIFFUSE, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0, 0, 0, 1));
    REQUIRE(f.gl.get_light(GL_LIGHT3, GL_SPECULAR, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0, 0, 0, 1));
    REQUIRE(f.gl.get_light(GL_LIGHT2, GL_POSITION, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0, 0, 1, 0));
    REQUIRE(f.gl.get_light(GL_LIGHT2, GL_SPOT_CUTOFF, v, n));
    CHECK(v[0] == 180);
    REQUIRE(f.gl.get_material(GL_FRONT, GL_AMBIENT, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0.2f, 0.2f, 0.2f, 1));
    REQUIRE(f.gl.get_material(GL_BACK, GL_DIFFUSE, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0.8f, 0.8f, 0.8f, 1));
    REQUIRE(f.gl.get_floats(GL_LIGHT_MODEL_AMBIENT, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0.2f, 0.2f, 0.2f, 1));
    REQUIRE(f.gl.get_floats(GL_CURRENT_NORMAL, v, n));
    CHECK(n == 3);
    CHECK(glm::make_vec3(v) == glm::vec3(0, 0, 1));
    REQUIRE(f.gl.get_floats(GL_CURRENT_COLOR, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(1, 1, 1, 1));
    REQUIRE(f.gl.get_floats(GL_SHADE_MODEL, v, n));
    CHECK(v[0] == float(GL_SMOOTH));
    REQUIRE(f.gl.get_floats(GL_DEPTH_FUNC, v, n));
    CHECK(v[0] == float(GL_LESS));
    REQUIRE(f.gl.get_floats(GL_FRONT_FACE, v, n));
    CHECK(v[0] == float(GL_CCW));
    for (GLenum cap : {GL_LIGHTING, GL_LIGHT0, GL_DEPTH_TEST, GL_CULL_FACE, GL_NORMALIZE, GL_COLOR_MATERIAL}) {
        bool on = true;
        REQUIRE(f.gl.is_enabled(cap, on));
        CHECK_FALSE(on);
    }
}

TEST_CASE("the evaluator enables are GL 1.0 state: accepted, queried, and no new batch", "[gl_state]") {
    // Mesa accepts them (bezmesh.c enables GL_MAP2_VERTEX_3 and GL_AUTO_NORMAL in init); they
    // change only what the evaluator commands draw.
    Fixture f;
    const std::size_t states = f.scene.states.size();
    for (GLenum cap : {GL_AUTO_NORMAL, GL_MAP1_COLOR_4, GL_MAP1_VERTEX_4, GL_MAP2_VERTEX_3, GL_MAP2_TEXTURE_COORD_2}) {
        bool on = true;
        REQUIRE(f.gl.is_enabled(cap, on));
        CHECK_FALSE(on);
        REQUIRE(f.gl.enable(cap, true));
        REQUIRE(f.gl.is_enabled(cap, on));
        CHECK(on);
    }
    REQUIRE(f.gl.enable(GL_MAP2_VERTEX_3, false));
    bool on = true;
    REQUIRE(f.gl.is_enabled(GL_MAP2_VERTEX_3, on));
    CHECK_FALSE(on);
    REQUIRE(f.gl.is_enabled(GL_AUTO_NORMAL, on));
    CHECK(on);
    CHECK(f.scene.states.size() == states);
    // Between them in the enum space lie query-only names, which stay errors.
    CHECK_FALSE(f.gl.enable(GL_MAP1_GRID_DOMAIN, true));
}

TEST_CASE("matrix operations compose like GL (post-multiplication)", "[gl_state]") {
    Fixture f;
    REQUIRE(f.gl.translate(1, 2, 3));
    REQUIRE(f.gl.rotate(30, 0, 1, 0));
    REQUIRE(f.gl.scale(2, 3, 4));
    glm::mat4 expected = glm::translate(glm::mat4(1), {1, 2, 3});
    expected = glm::rotate(expected, glm::radians(30.0f), {0, 1, 0});
    expected = glm::scale(expected, {2, 3, 4});
    CHECK(near(f.gl.eye_from_object(), expected, 1e-6f));

    // glRotate normalizes its axis.
    Fixture g;
    REQUIRE(g.gl.rotate(45, 1, 1, 0));
    CHECK(near(g.gl.eye_from_object(), glm::rotate(glm::mat4(1), glm::radians(45.0f), glm::normalize(glm::vec3(1, 1, 0))), 1e-6f));
    // A zero axis leaves the matrix alone instead of producing NaN.
    REQUIRE(g.gl.rotate(45, 0, 0, 0));
    CHECK(near(g.gl.eye_from_object(), glm::rotate(glm::mat4(1), glm::radians(45.0f), glm::normalize(glm::vec3(1, 1, 0))), 1e-6f));
}

TEST_CASE("glFrustum and glOrtho build the specification's matrices", "[gl_state]") {
    Fixture f;
    REQUIRE(f.gl.matrix_mode(GL_PROJECTION));
    REQUIRE(f.gl.frustum(-1, 1, -0.5, 0.5, 1, 10));
    CHECK(near(f.gl.clip_from_eye(), glm::frustum(-1.f, 1.f, -0.5f, 0.5f, 1.f, 10.f), 1e-6f));
    REQUIRE(f.gl.load_identity());
    REQUIRE(f.gl.ortho(-2, 2, -1, 3, -1, 5));
    CHECK(near(f.gl.clip_from_eye(), glm::ortho(-2.f, 2.f, -1.f, 3.f, -1.f, 5.f), 1e-6f));
    CHECK(f.gl.frustum(-1, 1, -1, 1, 0, 10).error == GlError::invalid_value);
    CHECK(f.gl.frustum(1, 1, -1, 1, 1, 10).error == GlError::invalid_value);
    CHECK(f.gl.ortho(0, 1, 0, 1, 2, 2).error == GlError::invalid_value);
}

TEST_CASE("matrix stacks overflow and underflow as GL", "[gl_state]") {
    Fixture f;
    for (int i = 1; i < GlContext::modelview_stack_depth; ++i) REQUIRE(f.gl.push_matrix());
    CHECK(f.gl.push_matrix().error == GlError::stack_overflow);
    for (int i = 1; i < GlContext::modelview_stack_depth; ++i) REQUIRE(f.gl.pop_matrix());
    CHECK(f.gl.pop_matrix().error == GlError::stack_underflow);

    // Push copies the top; pop restores it.
    REQUIRE(f.gl.translate(5, 0, 0));
    REQUIRE(f.gl.push_matrix());
    REQUIRE(f.gl.scale(2, 2, 2));
    REQUIRE(f.gl.pop_matrix());
    CHECK(near(f.gl.eye_from_object(), glm::translate(glm::mat4(1), {5, 0, 0})));

    // The projection stack is separate.
    REQUIRE(f.gl.matrix_mode(GL_PROJECTION));
    CHECK(f.gl.pop_matrix().error == GlError::stack_underflow);
    float v[16];
    int n;
    REQUIRE(f.gl.get_floats(GL_MODELVIEW_STACK_DEPTH, v, n));
    CHECK(v[0] == 1);
}

TEST_CASE("light positions and spot directions are stored in eye space at glLight time", "[gl_state]") {
    Fixture f;
    glm::mat4 view = glm::lookAt(glm::vec3(3, 4, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    REQUIRE(f.gl.load_matrix(view));
    float pos[4] = {1, 2, 3, 1};
    REQUIRE(f.gl.light(GL_LIGHT1, GL_POSITION, pos, 4));
    float dir[3] = {0, -1, 0};
    REQUIRE(f.gl.light(GL_LIGHT1, GL_SPOT_DIRECTION, dir, 3));
    // Changing the modelview afterwards does not move the light.
    REQUIRE(f.gl.translate(10, 10, 10));

    float v[4];
    int n;
    REQUIRE(f.gl.get_light(GL_LIGHT1, GL_POSITION, v, n));
    CHECK(near(glm::make_vec4(v), view * glm::vec4(1, 2, 3, 1), 1e-5f));
    REQUIRE(f.gl.get_light(GL_LIGHT1, GL_SPOT_DIRECTION, v, n));
    // Directions take the upper 3x3, not the inverse transpose.
    CHECK(near(glm::make_vec3(v), glm::mat3(view) * glm::vec3(0, -1, 0), 1e-6f));

    // The lecture's directional light from (3,3,3,0) under an identity modelview.
    Fixture g;
    float lecture[4] = {3, 3, 3, 0};
    REQUIRE(g.gl.light(GL_LIGHT0, GL_POSITION, lecture, 4));
    REQUIRE(g.gl.get_light(GL_LIGHT0, GL_POSITION, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(3, 3, 3, 0));
}

TEST_CASE("light and material parameters are validated as GL", "[gl_state]") {
    Fixture f;
    float bad_exp = 129, bad_cut = 91, ok_cut = 180, neg = -0.5f, big_shine = 128.5f;
    CHECK(f.gl.light(GL_LIGHT0, GL_SPOT_EXPONENT, &bad_exp, 1).error == GlError::invalid_value);
    CHECK(f.gl.light(GL_LIGHT0, GL_SPOT_CUTOFF, &bad_cut, 1).error == GlError::invalid_value);
    CHECK(f.gl.light(GL_LIGHT0, GL_SPOT_CUTOFF, &ok_cut, 1));
    CHECK(f.gl.light(GL_LIGHT0, GL_LINEAR_ATTENUATION, &neg, 1).error == GlError::invalid_value);
    CHECK(f.gl.light(GL_LIGHT0 + 8, GL_SPOT_CUTOFF, &ok_cut, 1).error == GlError::invalid_enum);
    CHECK(f.gl.light(GL_LIGHT0, GL_AMBIENT, &ok_cut, 1).error == GlError::invalid_enum);
    CHECK(f.gl.material(GL_FRONT, GL_SHININESS, &big_shine, 1).error == GlError::invalid_value);
    CHECK(f.gl.material(GL_LEFT, GL_SHININESS, &ok_cut, 1).error == GlError::invalid_enum);
    CHECK(f.gl.shade_model(GL_LINE).error == GlError::invalid_enum);
    CHECK(f.gl.enable(GL_POLYGON_STIPPLE, true).error == GlError::unsupported);
    CHECK(f.gl.enable(GL_BLEND, false));
    // Light and material colours are not clamped (TinyGL's mistake).
    float bright[4] = {2, -1, 0.5f, 1};
    REQUIRE(f.gl.material(GL_FRONT_AND_BACK, GL_EMISSION, bright, 4));
    float v[4];
    int n;
    REQUIRE(f.gl.get_material(GL_BACK, GL_EMISSION, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(2, -1, 0.5f, 1));
}

TEST_CASE("normals are transformed by the inverse transpose, then normalized or rescaled", "[gl_state]") {
    Fixture f;
    REQUIRE(f.gl.scale(2, 1, 1));
    REQUIRE(f.gl.normal(1, 1, 0));
    REQUIRE(f.gl.begin(GL_TRIANGLES));
    REQUIRE(f.gl.vertex(0, 0, 0, 1));
    REQUIRE(f.gl.enable(GL_NORMALIZE, true).error == GlError::invalid_operation);  // not inside glBegin
    REQUIRE(f.gl.end());
    REQUIRE(f.gl.enable(GL_NORMALIZE, true));
    REQUIRE(f.gl.begin(GL_TRIANGLES));
    REQUIRE(f.gl.vertex(0, 0, 0, 1));
    REQUIRE(f.gl.end());
    REQUIRE(f.gl.enable(GL_NORMALIZE, false));
    REQUIRE(f.gl.enable(GL_RESCALE_NORMAL, true));
    REQUIRE(f.gl.load_identity());
    REQUIRE(f.gl.scale(3, 3, 3));
    REQUIRE(f.gl.begin(GL_TRIANGLES));
    REQUIRE(f.gl.vertex(0, 0, 0, 1));
    REQUIRE(f.gl.end());

    const auto& n = f.scene.vertices.normal_eye;
    REQUIRE(n.size() == 3);
    CHECK(near(n[0], glm::vec3(0.5f, 1, 0)));                        // (1,1,0) * diag(1/2,1,1)
    CHECK(near(n[1], glm::normalize(glm::vec3(0.5f, 1, 0))));
    CHECK(near(n[2], glm::vec3(1, 1, 0)));                           // (1/3 each) * 3
    CHECK(near(f.scene.vertices.position_eye[2], glm::vec4(0, 0, 0, 1)));
}

TEST_CASE("primitive assembly puts the provoking vertex last and keeps the winding", "[gl_state]") {
    using Tri = std::array<std::uint32_t, 3>;
    auto triangles = [](const render::Scene& s) {
        std::vector<Tri> out;
        for (std::size_t i = 0; i + 2 < s.indices.size(); i += 3) out.push_back({s.indices[i], s.indices[i + 1], s.indices[i + 2]});
        return out;
    };
    SECTION("triangles") {
        Fixture f;
        draw(f.gl, GL_TRIANGLES, 7);  // the 7th vertex is an incomplete triangle: dropped
        CHECK(triangles(f.scene) == std::vector<Tri>{{0, 1, 2}, {3, 4, 5}});
    }
    SECTION("triangle strip alternates") {
        Fixture f;
        draw(f.gl, GL_TRIANGLE_STRIP, 5);
        CHECK(triangles(f.scene) == std::vector<Tri>{{0, 1, 2}, {2, 1, 3}, {2, 3, 4}});
    }
    SECTION("triangle fan") {
        Fixture f;
        draw(f.gl, GL_TRIANGLE_FAN, 5);
        CHECK(triangles(f.scene) == std::vector<Tri>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}});
    }
    SECTION("quads split as llvmpipe does: v0-v2, or v1-v3 when the draw needs clipping; v3 provokes") {
        Fixture f;
        draw(f.gl, GL_QUADS, 8);
        CHECK(triangles(f.scene) == std::vector<Tri>{{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}});
        CHECK(std::vector<std::uint32_t>(f.scene.provoking.begin(), f.scene.provoking.end()) == std::vector<std::uint32_t>{3, 3, 7, 7});
        Fixture g;  // one vertex beyond the near plane (clip z < -w): Mesa's clipping path
        REQUIRE(g.gl.begin(GL_QUADS));
        for (int i = 0; i < 4; ++i) REQUIRE(g.gl.vertex(float(i), float(i * i % 7), i == 2 ? -5.0f : 0.0f, 1));
        REQUIRE(g.gl.end());
        CHECK(triangles(g.scene) == std::vector<Tri>{{0, 1, 3}, {1, 2, 3}});
        CHECK(std::vector<std::uint32_t>(g.scene.provoking.begin(), g.scene.provoking.end()) == std::vector<std::uint32_t>{3, 3});
    }
    SECTION("quad strip") {
        Fixture f;
        draw(f.gl, GL_QUAD_STRIP, 6);
        CHECK(triangles(f.scene) == std::vector<Tri>{{0, 1, 3}, {2, 0, 3}, {2, 3, 5}, {4, 2, 5}});
    }
    SECTION("polygon provokes with its first vertex") {
        Fixture f;
        draw(f.gl, GL_POLYGON, 5);
        CHECK(triangles(f.scene) == std::vector<Tri>{{1, 2, 0}, {2, 3, 0}, {3, 4, 0}});
    }
}

TEST_CASE("batches share state and record clears in order", "[gl_state]") {
    Fixture f;
    REQUIRE(f.gl.clear_color(0.1f, 0.2f, 2.0f, 1));  // GLclampf: clamped
    REQUIRE(f.gl.clear(0x4000 | 0x100));
    f.gl.set_source_position(3, 5);
    draw(f.gl, GL_TRIANGLES, 3);
    draw(f.gl, GL_TRIANGLES, 3);  // same call site and state: one batch
    f.gl.set_source_position(4, 5);
    draw(f.gl, GL_TRIANGLES, 3);  // another call site: a new batch, same state
    REQUIRE(f.gl.enable(GL_LIGHTING, true));
    draw(f.gl, GL_TRIANGLES, 3);
    CHECK(f.gl.clear(0x1).error == GlError::invalid_value);

    REQUIRE(f.scene.commands.size() == 4);
    CHECK(f.scene.commands[0].kind == render::Command::Kind::clear);
    CHECK(f.scene.clears[0].clear_color == glm::vec4(0.1f, 0.2f, 1.0f, 1));
    REQUIRE(f.scene.batches.size() == 3);
    CHECK(f.scene.batches[0].index_count == 6);
    CHECK(f.scene.batches[0].source_line == 3);
    CHECK(f.scene.batches[1].state == f.scene.batches[0].state);
    CHECK(f.scene.batches[2].state != f.scene.batches[1].state);
    CHECK(f.scene.states[f.scene.batches[2].state].lighting);
    CHECK(f.scene.states.size() == 2);
}

TEST_CASE("glBegin/glEnd misuse and non-finite values are errors", "[gl_state]") {
    Fixture f;
    CHECK(f.gl.end().error == GlError::invalid_operation);
    REQUIRE(f.gl.begin(GL_TRIANGLES));
    CHECK(f.gl.begin(GL_TRIANGLES).error == GlError::invalid_operation);
    CHECK(f.gl.translate(1, 0, 0).error == GlError::invalid_operation);
    CHECK(f.gl.finish_scene().error == GlError::invalid_operation);
    CHECK(f.gl.vertex(NAN, 0, 0, 1).error == GlError::invalid_value);
    CHECK(f.gl.color(INFINITY, 0, 0, 1).error == GlError::invalid_value);
    REQUIRE(f.gl.end());
    CHECK(f.gl.begin(0x42).error == GlError::invalid_enum);
    CHECK(f.gl.finish_scene());
}

TEST_CASE("colour material tracks the current colour and keeps it after disabling", "[gl_state]") {
    Fixture f;
    REQUIRE(f.gl.color_material(GL_FRONT, GL_DIFFUSE));
    REQUIRE(f.gl.color(0.5f, 0.25f, 0, 1));
    REQUIRE(f.gl.enable(GL_COLOR_MATERIAL, true));  // applies the current colour now (Mesa)
    float v[4];
    int n;
    REQUIRE(f.gl.get_material(GL_FRONT, GL_DIFFUSE, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0.5f, 0.25f, 0, 1));
    REQUIRE(f.gl.get_material(GL_BACK, GL_DIFFUSE, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0.8f, 0.8f, 0.8f, 1));
    // glMaterial does not override a tracked parameter.
    float red[4] = {1, 0, 0, 1};
    REQUIRE(f.gl.material(GL_FRONT, GL_DIFFUSE, red, 4));
    REQUIRE(f.gl.get_material(GL_FRONT, GL_DIFFUSE, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0.5f, 0.25f, 0, 1));
    REQUIRE(f.gl.color(0, 1, 0, 1));
    REQUIRE(f.gl.enable(GL_COLOR_MATERIAL, false));
    REQUIRE(f.gl.get_material(GL_FRONT, GL_DIFFUSE, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0, 1, 0, 1));
}

TEST_CASE("the window size sets the default viewport until glViewport", "[gl_state]") {
    Fixture f;
    REQUIRE(f.gl.set_window_size(320, 200));
    float v[4];
    int n;
    REQUIRE(f.gl.get_floats(GL_VIEWPORT, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(0, 0, 320, 200));
    REQUIRE(f.gl.viewport(10, 20, 30, 40));
    REQUIRE(f.gl.set_window_size(640, 480));
    REQUIRE(f.gl.get_floats(GL_VIEWPORT, v, n));
    CHECK(glm::make_vec4(v) == glm::vec4(10, 20, 30, 40));
    CHECK(f.scene.width == 640);
    f.gl.lock_window_size();
    REQUIRE(f.gl.set_window_size(1, 1));
    CHECK(f.scene.width == 640);
    CHECK(f.gl.set_window_size(0, 10).error == GlError::none);  // locked: ignored
    Fixture g;
    CHECK(g.gl.set_window_size(0, 10).error == GlError::invalid_value);
    CHECK(g.gl.viewport(0, 0, -1, 10).error == GlError::invalid_value);
}

TEST_CASE("vertex storage stays in small pages for small scenes and is reserved once for large ones", "[gl_state]") {
    Fixture f;
    const auto draw_distinct = [&](int n, float base) {
        REQUIRE(f.gl.begin(GL_TRIANGLES));
        for (int i = 0; i < n; ++i) REQUIRE(f.gl.vertex(base + float(i), float(i % 7), 0, 1));
        REQUIRE(f.gl.end());
    };
    // About the lecture sphere's 1,225 vertices: every array below the size
    // from which HugeVector takes huge pages (each zeroed whole when touched).
    for (int k = 0; k < 3; ++k) draw_distinct(999, 1000.0f * float(k));
    const render::VertexArrays& va = f.scene.vertices;
    REQUIRE(va.size() == 3 * 999);
    CHECK(va.position_eye.capacity() * sizeof(glm::vec4) < render::huge_page_threshold);
    CHECK(va.normal_eye.capacity() * sizeof(glm::vec3) < render::huge_page_threshold);
    CHECK(va.color.capacity() * sizeof(glm::vec4) < render::huge_page_threshold);
    CHECK(f.scene.indices.capacity() * sizeof(std::uint32_t) < render::huge_page_threshold);
    CHECK(f.scene.provoking.capacity() * sizeof(std::uint32_t) < render::huge_page_threshold);
    // One draw that outgrows the first reservation: room for a million
    // vertices at once, not growth by doubling (each step a copy and fresh pages).
    draw_distinct(20000, 1e5f);
    REQUIRE(va.size() == 3 * 999 + 20000);
    CHECK(va.position_eye.capacity() >= std::size_t{1} << 20);
    CHECK(va.normal_eye.capacity() >= std::size_t{1} << 20);
    CHECK(f.scene.indices.capacity() >= 3 * (std::size_t{1} << 20));
    CHECK(f.scene.provoking.capacity() >= std::size_t{1} << 20);
}
