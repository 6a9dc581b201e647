// Display lists at the GlContext boundary: geometry emitted through the GLU/GLUT sink is
// recorded and replays to the same Scene as drawing it directly; a list is stored once;
// the storage limit and the execution budget stop a script, never the process.
#include <catch2/catch.hpp>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"
#include "gl/gl_sink_adapter.hpp"
#include "geometry/glut_shapes.hpp"

using namespace glim;
using namespace glim::gl;

namespace {

/// The teapot drawn under a rotation, once directly and once from a list compiled
/// under another modelview (which must not matter).
void teapot(GlContext& gl, bool from_list) {
    geometry::GlutTeapotCache cache;
    GlContextSink sink(gl);
    if (from_list) {
        REQUIRE(gl.new_list(7, GL_COMPILE));
        REQUIRE(gl.translate(5.0f, 0.0f, 0.0f));  // compiled: not applied now
        REQUIRE(gl.load_identity());
        geometry::glut_solid_teapot(sink, cache, 0.5);
        REQUIRE(gl.end_list());
        REQUIRE(sink.status());
        CHECK(gl.scene().vertices.size() == 0);  // compiling draws nothing
    }
    REQUIRE(gl.load_identity());
    REQUIRE(gl.rotate(30.0f, 1.0f, 1.0f, 0.0f));
    if (from_list) {
        REQUIRE(gl.call_list(7));
    } else {
        REQUIRE(gl.translate(5.0f, 0.0f, 0.0f));
        REQUIRE(gl.load_identity());
        geometry::glut_solid_teapot(sink, cache, 0.5);
        REQUIRE(sink.status());
    }
}

}  // namespace

TEST_CASE("a list recorded from GLUT geometry replays to the same Scene") {
    render::Scene direct_scene, list_scene;
    GlContext direct(direct_scene), listed(list_scene);
    teapot(direct, false);
    teapot(listed, true);
    REQUIRE(direct_scene.vertices.size() > 1000);
    CHECK(list_scene.vertices.position_eye == direct_scene.vertices.position_eye);
    CHECK(list_scene.vertices.normal_eye == direct_scene.vertices.normal_eye);
    CHECK(list_scene.indices == direct_scene.indices);
    CHECK(list_scene.provoking == direct_scene.provoking);
}

TEST_CASE("a list is stored once however often it is called") {
    render::Scene scene;
    GlContext gl(scene);
    REQUIRE(gl.new_list(1, GL_COMPILE));
    REQUIRE(gl.begin(GL_TRIANGLES));
    REQUIRE(gl.vertex(0, 0, 0, 1));
    REQUIRE(gl.vertex(1, 0, 0, 1));
    REQUIRE(gl.vertex(0, 1, 0, 1));
    REQUIRE(gl.end());
    REQUIRE(gl.end_list());
    const auto stored = gl.display_lists().find(1);
    REQUIRE(stored);
    for (int i = 0; i < 10; ++i) {
        REQUIRE(gl.translate(1.0f, 0.0f, 0.0f));
        REQUIRE(gl.call_list(1));
    }
    CHECK(gl.display_lists().find(1) == stored);
    CHECK(stored.use_count() == 2);  // the table and this test: no copy per call
    CHECK(scene.indices.size() == 30);
}

TEST_CASE("compiling past the storage limit raises GL_OUT_OF_MEMORY and drops the command") {
    render::Scene scene;
    GlLimits limits;
    limits.max_list_words = 200;
    GlContext gl(scene, limits);
    REQUIRE(gl.new_list(1, GL_COMPILE));
    GlStatus s = gl_ok;
    int recorded = 0;
    while (s && recorded < 1000) {
        s = gl.vertex(1, 2, 3, 1);
        if (s) ++recorded;
    }
    CHECK(s.error == GlError::out_of_memory);
    CHECK(recorded > 20);
    CHECK(recorded < 40);  // 5 words per glVertex, 16 for the name
    REQUIRE(gl.end_list());
    std::uint32_t first = 0;
    CHECK(gl.gen_lists(100, first).error == GlError::out_of_memory);
    CHECK(first == 0);
}

TEST_CASE("the execution budget stops an exponential list") {
    render::Scene scene;
    GlContext gl(scene);
    REQUIRE(gl.new_list(1, GL_COMPILE));
    REQUIRE(gl.translate(1.0f, 0.0f, 0.0f));
    REQUIRE(gl.call_list(1));
    REQUIRE(gl.call_list(1));
    REQUIRE(gl.end_list());
    gl.set_list_budget(10'000);
    CHECK(gl.call_list(1));
    CHECK(gl.display_lists().budget_exhausted());
    CHECK(gl.display_lists().budget() == 0);
    // A list that fits runs whole, and its depth is back to 0.
    REQUIRE(gl.new_list(2, GL_COMPILE));
    REQUIRE(gl.load_identity());
    REQUIRE(gl.call_list(1));
    REQUIRE(gl.end_list());
    CHECK(gl.display_lists().depth() == 0);
}

TEST_CASE("GL_COMPILE_AND_EXECUTE records glRect and glFrustum once, as themselves") {
    render::Scene scene;
    GlContext gl(scene);
    REQUIRE(gl.new_list(3, GL_COMPILE_AND_EXECUTE));
    REQUIRE(gl.frustum(-1, 1, -1, 1, 1, 10));
    REQUIRE(gl.rect(0, 0, 1, 1));
    REQUIRE(gl.end_list());
    const auto list = gl.display_lists().find(3);
    REQUIRE(list);
    // frustum: header + 6 doubles; rect: header + 4 floats. Nothing of what they call.
    CHECK(list->words.size() == (1 + 12) + (1 + 4));
    CHECK(scene.indices.size() == 6);  // the rectangle was drawn once, while compiling
}
