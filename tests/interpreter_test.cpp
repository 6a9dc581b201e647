// Runs every tests/scripts/**/*.glim and checks its inline expectations, clox style:
//   // expect: <line>              a line printf writes, in order
//   // expect error: L:C: <msg>    an error diagnostic at line L, column C, in order
//   // expect warning: L:C: <msg>  a warning diagnostic, in order
//   // run: gl-errors=warn          run with GL errors as warnings (RunOptions::gl_errors)
//   // run: max-steps=N             run with a step budget of N
// A script with no expectation at all is a test defect and fails.
#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "geometry/gl_sink.hpp"
#include "geometry/glu_quadric.hpp"
#include "geometry/glut_shapes.hpp"
#include "tests/script_runner.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

struct Expectations {
    interp::RunOptions options;
    std::vector<std::string> output;
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
};

Expectations parse_expectations(const std::string& text) {
    Expectations e;
    std::istringstream in(text);
    std::string line;
    auto take = [&](const std::string& marker, std::vector<std::string>& into) {
        auto p = line.find(marker);
        if (p == std::string::npos) return false;
        into.push_back(line.substr(p + marker.size()));
        return true;
    };
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (take("// expect error: ", e.errors)) continue;
        if (take("// expect warning: ", e.warnings)) continue;
        if (line.find("// run: gl-errors=warn") != std::string::npos) e.options.gl_errors = interp::GlErrorMode::warn;
        if (auto p = line.find("// run: max-steps="); p != std::string::npos)
            e.options.max_steps = std::stoull(line.substr(p + 18));
        if (auto p = line.find("// run: max-call-depth="); p != std::string::npos)
            e.options.max_call_depth = std::stoi(line.substr(p + 23));
        take("// expect: ", e.output);
    }
    return e;
}

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> v;
    std::istringstream in(s);
    std::string line;
    while (std::getline(in, line)) v.push_back(line);
    return v;
}

std::vector<fs::path> scripts() {
    std::vector<fs::path> v;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(GLIM_SOURCE_DIR) / "tests" / "scripts"))
        if (e.is_regular_file() && e.path().extension() == ".glim") v.push_back(e.path());
    std::sort(v.begin(), v.end());
    return v;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += "  " + x + "\n";
    return s;
}

}  // namespace

TEST_CASE("every script meets its inline expectations", "[interpreter]") {
    const auto files = scripts();
    REQUIRE(files.size() >= 40);
    for (const fs::path& path : files) {
        const std::string rel = fs::relative(path, fs::path(GLIM_SOURCE_DIR) / "tests" / "scripts").string();
        SourceFile file(rel, test::read_text(path.string()));
        file.set_folder(path.parent_path().string());
        const Expectations want = parse_expectations(std::string(file.text()));
        test::ScriptResult r;
        test::run_script(file, r, want.options);
        std::vector<std::string> errors, warnings;
        for (const Diagnostic& d : r.sink.diagnostics()) {
            if (d.severity == Severity::note) continue;
            SourceLoc loc = file.loc_of(d.range.begin);
            std::string s = std::to_string(loc.line) + ":" + std::to_string(loc.column) + ": " + d.message;
            (d.severity == Severity::error ? errors : warnings).push_back(s);
        }
        const auto got = lines_of(r.output);
        INFO("script " << rel << "\n--- diagnostics ---\n" << format_diagnostics(r.sink, file) << "--- output ---\n"
                       << r.output);
        CHECK((!want.output.empty() || !want.errors.empty() || !want.warnings.empty()));
        CHECK(join(got) == join(want.output));
        CHECK(join(errors) == join(want.errors));
        CHECK(join(warnings) == join(want.warnings));
        CHECK((r.status == interp::RunStatus::ok) == want.errors.empty());
    }
}

namespace {

/// Records the vertices and normals the geometry emits, for comparison with the Scene.
struct RecordingSink final : geometry::GlSink {
    struct Vertex {
        float p[3], n[3];
    };
    std::vector<Vertex> vertices;
    std::vector<std::array<Vertex, 3>> triangles;  // assembled as glim documents it (provoking vertex last)
    GLenum mode = 0;
    std::size_t first = 0;
    float n[3] = {0, 0, 1};
    void begin(GLenum m) override {
        mode = m;
        first = vertices.size();
    }
    void end() override {}
    void normal(float x, float y, float z) override { n[0] = x, n[1] = y, n[2] = z; }
    void vertex(float x, float y, float z) override {
        vertices.push_back({{x, y, z}, {n[0], n[1], n[2]}});
        const std::size_t k = vertices.size() - 1 - first, cur = vertices.size() - 1;
        auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
            triangles.push_back({vertices[a], vertices[b], vertices[c]});
        };
        if (mode == geometry::gl_triangles && k % 3 == 2) tri(cur - 2, cur - 1, cur);
        if (mode == geometry::gl_triangle_strip && k >= 2) {
            if (k % 2 == 0) tri(cur - 2, cur - 1, cur);
            else tri(cur - 1, cur - 2, cur);
        }
        if (mode == geometry::gl_triangle_fan && k >= 2) tri(first, cur - 1, cur);
        if (mode == geometry::gl_quad_strip && k >= 3 && k % 2 == 1) {
            tri(cur - 3, cur - 2, cur);
            tri(cur - 1, cur - 3, cur);
        }
    }
    void mult_matrix(const double*) override {}
    void mult_matrix_f(const float*) override {}
    void translate(double, double, double) override {}
    void ortho(double, double, double, double, double, double) override {}
};

test::ScriptResult run_text(const std::string& text, interp::RunOptions options = {}) {
    SourceFile file("inline.glim", text);
    test::ScriptResult r;
    test::run_script(file, r, options);
    INFO(format_diagnostics(r.sink, file));
    REQUIRE(r.status == interp::RunStatus::ok);
    return r;
}

}  // namespace

TEST_CASE("GLU and GLUT builtins put exactly the geometry's vertices into the Scene", "[interpreter]") {
    RecordingSink want;
    geometry::QuadricState q;
    glu_sphere(want, q, 1.5, 12, 6);
    geometry::glut_solid_torus(want, 0.25, 1.0, 6, 8);
    test::ScriptResult r = run_text(R"(
        void display(void) {
            GLUquadric *q = gluNewQuadric();
            gluSphere(q, 1.5, 12, 6);
            glNormal3f(0.0f, 1.0f, 0.0f);
            glutSolidTorus(0.25, 1.0, 6, 8);
            GLfloat n[3];
            glGetFloatv(GL_CURRENT_NORMAL, n);
            printf("%g %g %g\n", n[0], n[1], n[2]);
        })");
    // Every triangle, in order, has exactly the geometry's vertices (identity
    // modelview: eye space is object space, bit for bit), and bit-identical
    // vertices are stored once.
    const auto& va = r.scene.vertices;
    REQUIRE(r.scene.indices.size() == 3 * want.triangles.size());
    for (std::size_t t = 0; t < want.triangles.size(); ++t) {
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t i = r.scene.indices[3 * t + c];
            const RecordingSink::Vertex& w = want.triangles[t][c];
            const glm::vec4 p(w.p[0], w.p[1], w.p[2], 1.0f);
            CHECK(std::memcmp(&va.position_eye[i], &p, sizeof p) == 0);
            // The normal matrix product may turn -0 into +0: compare values.
            CHECK(va.normal_eye[i] == glm::vec3(w.n[0], w.n[1], w.n[2]));
        }
    }
    // No two stored vertices of a batch have the same bits (the sphere and
    // the torus are two batches).
    for (const render::DrawBatch& b : r.scene.batches) {
        std::vector<std::array<std::uint32_t, 11>> seen;
        std::vector<std::uint32_t> used(r.scene.indices.begin() + b.first_index,
                                        r.scene.indices.begin() + b.first_index + b.index_count);
        std::sort(used.begin(), used.end());
        used.erase(std::unique(used.begin(), used.end()), used.end());
        for (std::uint32_t i : used) {
            std::array<std::uint32_t, 11> bits;
            std::memcpy(bits.data(), &va.position_eye[i], 16);
            std::memcpy(bits.data() + 4, &va.normal_eye[i], 12);
            std::memcpy(bits.data() + 7, &va.color[i], 16);
            seen.push_back(bits);
        }
        std::sort(seen.begin(), seen.end());
        CHECK(std::adjacent_find(seen.begin(), seen.end()) == seen.end());
    }
    CHECK(va.size() < want.vertices.size());
    // freeglut draws from arrays: the current normal is the script's, not the solid's last.
    CHECK(r.output == "0 1 0\n");
}

TEST_CASE("printf with no output stream is discarded, and limits are options", "[interpreter]") {
    SourceFile file("inline.glim", "int main(void) { printf(\"x\\n\"); float big[1000]; big[0] = 1; return 0; }");
    DiagnosticSink sink;
    auto program = parse_program(file, sink);
    REQUIRE(program);
    render::Scene scene;
    gl::GlContext gl(scene);
    interp::RunOptions options;  // output == nullptr
    CHECK(interp::run_program(*program, file, gl, options, sink) == interp::RunStatus::ok);
    options.max_array_elements = 999;
    render::Scene scene2;
    gl::GlContext gl2(scene2);
    CHECK(interp::run_program(*program, file, gl2, options, sink) == interp::RunStatus::error);
    REQUIRE(sink.error_count() == 1);
    CHECK(sink.diagnostics().back().message == "array size 1000 exceeds the limit of 999 elements");
}

TEST_CASE("a million-cell frame is bounded by max_memory_cells", "[interpreter]") {
    SourceFile file("inline.glim", "void f(int n) { float a[100000]; a[0] = n; if (n > 0) f(n - 1); }\n"
                                   "int main(void) { f(100); return 0; }");
    DiagnosticSink sink;
    auto program = parse_program(file, sink);
    REQUIRE(program);
    render::Scene scene;
    gl::GlContext gl(scene);
    interp::RunOptions options;
    options.max_memory_cells = 5'000'000;
    CHECK(interp::run_program(*program, file, gl, options, sink) == interp::RunStatus::error);
    REQUIRE(sink.error_count() == 1);
    CHECK(sink.diagnostics().back().message.rfind("out of memory", 0) == 0);
}
