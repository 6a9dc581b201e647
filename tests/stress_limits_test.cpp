// Limits and failure behaviour: every resource a script can drive stops at a
// limit with an error and its location, no script can make the interpreter
// touch memory outside its own (each attempt below is an error, never UB;
// the sanitizer build proves the "never"), and the real binary never lies
// about its output (atomic PNG, I/O errors, a failed run keeps the old image).
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/stress/stress_support.hpp"
#include "tests/skip.hpp"
#include "interpreter/build_scene.hpp"

namespace fs = std::filesystem;

namespace {

struct Outcome {
    bool ok = false;
    std::string diagnostics;
    glim::render::Scene scene;
};

// Runs `script` as limits.glim with the given interpreter options and GL limits.
Outcome run(const std::string& script, glim::interp::RunOptions options = {}, glim::gl::GlLimits limits = {}) {
    Outcome o;
    glim::SourceFile file("limits.glim", script);
    glim::DiagnosticSink sink;
    glim::interp::SceneOptions scene_options;
    scene_options.gl_limits = limits;
    scene_options.run = options;
    glim::interp::SceneBuild built = glim::interp::build_scene(file, scene_options, sink);
    o.ok = built.ok();
    o.scene = std::move(built.scene);
    o.diagnostics = glim::format_diagnostics(sink, file);
    return o;
}

// The script fails with an error at `line` whose message contains `what`.
void expect_error(const std::string& script, int line, const std::string& what, glim::interp::RunOptions options = {},
                  glim::gl::GlLimits limits = {}) {
    Outcome o = run(script, options, limits);
    INFO(script << "\n---\n" << o.diagnostics);
    CHECK_FALSE(o.ok);
    CHECK(o.diagnostics.find("limits.glim:" + std::to_string(line) + ":") != std::string::npos);
    CHECK(o.diagnostics.find(what) != std::string::npos);
    CHECK(o.diagnostics.find("error") != std::string::npos);
}

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

struct Exec {
    int status = -1;
    std::string err;
};

// Runs a shell command line, stderr captured to a file.
Exec shell(const std::string& cmd, const fs::path& dir) {
    const fs::path err = dir / "stderr.txt";
    const std::string full = cmd + " 2> '" + err.string() + "'";
    const int raw = std::system(full.c_str());
    Exec e;
    e.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    e.err = read_file(err);
    return e;
}

const std::string glim_bin = std::string(GLIM_BINARY_DIR) + "/glim";

fs::path fresh_dir(const std::string& name) {
    fs::path d = fs::path(GLIM_BINARY_DIR) / "stress_tmp" / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

const char* good_scene =
    "glClearColor(0.2f, 0.3f, 0.4f, 1.0f);\nglClear(GL_COLOR_BUFFER_BIT);\n"
    "glBegin(GL_TRIANGLES); glVertex2f(-1.0f, -1.0f); glVertex2f(1.0f, -1.0f); glVertex2f(0.0f, 1.0f); glEnd();\n";

// Files in `dir` other than the ones named.
int stray_files(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string f = e.path().filename().string();
        if (f.find(".tmp-") != std::string::npos) ++n;
    }
    return n;
}

}  // namespace

// ------------------------------------------------------------------ limits

TEST_CASE("the step budget stops an endless loop at the loop", "[stress][limits]") {
    glim::interp::RunOptions o;
    o.max_steps = 100000;
    expect_error("int i = 0;\nwhile (1) { i = i + 1; }\n", 2, "step", o);
    expect_error("void f(void) {\n    for (;;) {}\n}\nf();\n", 2, "step", o);
}

TEST_CASE("recursion depth is limited, also without a base case", "[stress][limits]") {
    expect_error("int f(int n) {\n    return f(n + 1) + 1;\n}\nf(0);\n", 2, "depth limit");
    // Mutual recursion through a deep expression in each frame.
    expect_error("int g(int n);\nint h(int n) { return ((((((g(n) + 1) + 1) + 1) + 1) + 1) + 1); }\n"
                 "int g(int n) {\n    return h(n) * 2;\n}\nh(1);\n",
                 4, "depth limit");
}

TEST_CASE("array sizes and total memory are limited", "[stress][limits]") {
    expect_error("float a[2000000000];\n", 1, "limit");
    expect_error("int n = 5;\nfloat b[1000][1000][1000];\n", 2, "");
    glim::interp::RunOptions o;
    o.max_memory_cells = 100000;
    expect_error("void f(int d) {\n    float a[60000];\n    a[0] = 1.0f;\n    if (d < 10) f(d + 1);\n}\nf(0);\n", 4,
                 "memory", o);
}

TEST_CASE("vertices in total and per batch are limited", "[stress][limits]") {
    glim::gl::GlLimits l;
    l.max_vertices = 1000;
    expect_error("glBegin(GL_TRIANGLES);\nfor (int i = 0; i < 100000; ++i)\n    glVertex3f(0.0f, 0.0f, 0.0f);\nglEnd();\n",
                 3, "vertex limit", {}, l);
    // One huge primitive, a GL_POLYGON fan, and GLU geometry hit the same limit.
    expect_error("glBegin(GL_POLYGON);\nfor (int i = 0; i < 5000; ++i) glVertex2f(i, 1.0f);\nglEnd();\n", 2,
                 "vertex limit", {}, l);
    expect_error("GLUquadric* q = gluNewQuadric();\ngluSphere(q, 1.0, 100, 100);\n", 2, "", {}, l);
    // glutSolidSphere's own size check (slices * stacks).
    expect_error("glutSolidSphere(1.0, 100000, 100000);\n", 1, "glutSolidSphere");
}

TEST_CASE("matrix stacks overflow and underflow as GL errors", "[stress][limits]") {
    expect_error("for (int i = 0; i < 40; ++i)\n    glPushMatrix();\n", 2, "GL_STACK_OVERFLOW");
    expect_error("glMatrixMode(GL_PROJECTION);\nfor (int i = 0; i < 10; ++i)\n    glPushMatrix();\n", 3,
                 "GL_STACK_OVERFLOW");
    expect_error("glPopMatrix();\n", 1, "GL_STACK_UNDERFLOW");
    // In warn mode the calls are ignored and the run goes on, as GL does.
    glim::interp::RunOptions warn;
    warn.gl_errors = glim::interp::GlErrorMode::warn;
    Outcome o = run("for (int i = 0; i < 40; ++i) glPushMatrix();\nif (glGetError() != GL_STACK_OVERFLOW) return;\n"
                    "for (int i = 0; i < 40; ++i) glPopMatrix();\n",
                    warn);
    CHECK(o.ok);
}

TEST_CASE("the image size is limited", "[stress][limits]") {
    expect_error("glutInitWindowSize(100000, 100);\n", 1, "window size");
    expect_error("glutInitWindowSize(0, 100);\n", 1, "window size");
    expect_error("glutInitWindowSize(-5, -5);\n", 1, "window size");
    // Viewports beyond the maximum are clamped (GL_MAX_VIEWPORT_DIMS), not allocated.
    Outcome o = run("glViewport(0, 0, 2000000000, 2000000000);\nglBegin(GL_TRIANGLES); glVertex2f(0.0f, 0.0f); "
                    "glVertex2f(1.0f, 0.0f); glVertex2f(0.0f, 1.0f); glEnd();\n");
    REQUIRE(o.ok);
    REQUIRE_FALSE(o.scene.states.empty());
    CHECK(o.scene.states.back().viewport.width <= 16384);
}

TEST_CASE("printf output is limited", "[stress][limits]") {
    glim::interp::RunOptions o;
    o.max_output_bytes = 1000;
    std::ostringstream out;
    o.output = &out;
    expect_error("for (int i = 0; i < 100000; ++i)\n    printf(\"%d\\n\", i);\n", 2, "", o);
    CHECK(out.str().size() <= 1000);
}

// ------------------------------------------------------- memory safety

TEST_CASE("no script reaches outside the interpreter's memory", "[stress][memory]") {
    struct Attempt {
        const char* script;
        int line;
        const char* what;
    };
    const Attempt attempts[] = {
        {"float a[4];\na[4] = 1.0f;\n", 2, "out of bounds"},
        {"float a[4];\nint i = -1;\na[i] = 1.0f;\n", 3, "out of bounds"},
        {"float a[4] = {1, 2, 3, 4};\nint i = 1000000;\nfloat x = a[i];\n", 3, "out of bounds"},
        {"float m[2][3];\nint i = 3;\nm[1][i] = 0.0f;\n", 3, "out of bounds"},
        {"float m[2][3];\nint i = 2;\nm[i][0] = 0.0f;\n", 3, "out of bounds"},
        {"void f(float* p) {\n    p[3] = 1.0f;\n}\nfloat a[3];\nf(a);\n", 2, "out of bounds"},
        {"void f(float* p) {\n    p[0] = 1.0f;\n}\nfloat m[2][2];\nf(m[1]);\nf(m[2]);\n", 6, "out of bounds"},
        {"void f(float* p) {\n    float* q = p + 5;\n    q[0] = 1.0f;\n}\nfloat a[3];\nf(a);\n", 2, ""},
        {"void f(float* p) {\n    p[-1] = 1.0f;\n}\nfloat a[3];\nf(a);\n", 2, "out of bounds"},
        {"GLfloat v[2] = {1, 2};\nglLightfv(GL_LIGHT0, GL_POSITION, v);\n", 2, ""},
        {"GLfloat v[3] = {1, 2, 3};\nglMaterialfv(GL_FRONT, GL_AMBIENT, v);\n", 2, ""},
        {"GLfloat m[15];\nglLoadMatrixf(m);\n", 2, ""},
        {"GLfloat out[2];\nglGetFloatv(GL_MODELVIEW_MATRIX, out);\n", 2, ""},
        {"GLfloat v[2] = {1, 2};\nglVertex3fv(v);\n", 2, ""},
        {"glVertex3f(1.0f, 2.0f);\n", 1, ""},
        {"glVertex3f(1.0f, 2.0f, 3.0f, 4.0f, 5.0f);\n", 1, ""},
        {"glVertex3f(\"abc\", 2.0f, 3.0f);\n", 1, ""},
        {"float x = 1.0f;\nglLightfv(GL_LIGHT0, GL_POSITION, x);\n", 2, ""},
        {"int f(int a, int b) { return a + b; }\nint x = f(1);\n", 2, ""},
        {"void f(void) {\n    int x;\n    int y = x + 1;\n}\nf();\n", 3, ""},
        {"void f(void) {\n    int a[3];\n    int y = a[1] + 1;\n}\nf();\n", 3, ""},
        {"int z = 0;\nint y = 5 / z;\n", 2, "division by zero"},
        {"int z = 0;\nint y = 5 % z;\n", 2, ""},
        {"int m = -2147483647 - 1;\nint y = m / -1;\n", 2, ""},
        {"int big = 2147483647;\nint y = big + 1;\n", 2, ""},
        {"int s = 40;\nint y = 1 << s;\n", 2, ""},
        {"GLUquadric* q = gluNewQuadric();\ngluDeleteQuadric(q);\ngluSphere(q, 1.0, 8, 8);\n", 3, ""},
        {"int f(void) { }\nint y = f() + 1;\n", 1, "without a return"},
    };
    for (const Attempt& a : attempts) {
        DYNAMIC_SECTION(a.script) { expect_error(a.script, a.line, a.what); }
    }
}

TEST_CASE("deep nesting in the source is an error, not a stack overflow", "[stress][memory]") {
    std::string parens = "int x = " + std::string(5000, '(') + "1" + std::string(5000, ')') + ";\n";
    Outcome o = run(parens);
    CHECK_FALSE(o.ok);
    CHECK(o.diagnostics.find("limits.glim:1:") != std::string::npos);
    std::string blocks = "void f(void) " + std::string(3000, '{') + std::string(3000, '}') + "\n";
    o = run(blocks);
    CHECK_FALSE(o.ok);
    std::string unary = "int x = " + std::string(10000, '-') + "1;\n";
    o = run(unary);
    CHECK_FALSE(o.ok);
}

TEST_CASE("adversarial macros stop at a limit of the preprocessor, never hang", "[stress][limits][preprocessor]") {
    // Each macro doubles the one before: 2^40 tokens if nothing stopped it.
    std::string doubling = "#define D0 x x\n";
    for (int i = 1; i <= 40; ++i)
        doubling += "#define D" + std::to_string(i) + " D" + std::to_string(i - 1) + " D" + std::to_string(i - 1) + "\n";
    doubling += "int main(void) { D40; return 0; }\n";
    expect_error(doubling, 42, "tokens");
    // Macro calls nested 100000 deep in their arguments: each level re-reads the levels inside
    // it, so the token budget or the nesting limit stops it.
    std::string nested = "#define F(x) (x + 1)\nint y = ";
    for (int i = 0; i < 100000; ++i) nested += "F(";
    nested += "0" + std::string(100000, ')') + ";\n";
    expect_error(nested, 2, "glim's limit");
    std::string nested_short = "#define F(x) (x + 1)\nint y = ";
    for (int i = 0; i < 1000; ++i) nested_short += "F(";
    nested_short += "0" + std::string(1000, ')') + ";\n";
    expect_error(nested_short, 2, "nest deeper than glim's limit of 128");
    // 100000-deep parentheses in one argument: the preprocessor copies them, the grammar's
    // bracket limit reports them.
    std::string parens = "#define ID(x) x\nint z = ID(" + std::string(100000, '(') + "1" + std::string(100000, ')') + ");\n";
    expect_error(parens, 2, "nested too deeply");
    // Macros that name each other, or themselves, end (C99 6.10.3.4p2).
    Outcome o = run("int A = 0, B = 0;\nint f(int v) { return v; }\n#define A B + 1\n#define B A * 2\n"
                    "#define f(x) f(x) + x\nint main(void) { return A + B + f(1); }\n");
    INFO(o.diagnostics);
    CHECK(o.ok);
    // An unterminated call at the top of a long file reads to the end once.
    std::string open_call = "#define G(x) x\nint w = G(1";
    for (int i = 0; i < 200000; ++i) open_call += ", 2";
    expect_error(open_call + "\n", 2, "unterminated argument list");
    // A header that includes itself stops at the include depth.
    const fs::path dir = fs::temp_directory_path() / ("glim_pp_stress_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "self.h") << "#include \"self.h\"\n";
    glim::SourceFile file((dir / "main.glim").string(), "#include \"self.h\"\nint main(void) { return 0; }\n");
    glim::DiagnosticSink sink;
    glim::interp::SceneBuild built = glim::interp::build_scene(file, {}, sink);
    const std::string text = glim::format_diagnostics(sink, file);
    INFO(text);
    CHECK_FALSE(built.ok());
    CHECK(text.find("#include nested deeper than glim's limit") != std::string::npos);
    fs::remove_all(dir);
}

// ------------------------------------------------------ the real binary

TEST_CASE("glim render writes atomically and a failed run keeps the previous image", "[stress][io]") {
    REQUIRE(fs::exists(glim_bin));
    const fs::path dir = fresh_dir("atomic");
    write_file(dir / "good.glim", good_scene);
    write_file(dir / "bad.glim", std::string(good_scene) + "glVertex3f(1.0f, 2.0f);\n");
    write_file(dir / "glerror.glim", std::string(good_scene) + "glEnable(12345);\n");
    const std::string out = (dir / "out.png").string();

    Exec e = shell("'" + glim_bin + "' render '" + (dir / "good.glim").string() + "' -o '" + out + "' --size 32x32", dir);
    INFO(e.err);
    REQUIRE(e.status == 0);
    const std::string before = read_file(out);
    REQUIRE(before.size() > 8);
    CHECK(before.compare(1, 3, "PNG") == 0);

    for (const char* bad : {"bad.glim", "glerror.glim", "missing.glim"}) {
        DYNAMIC_SECTION(bad) {
            Exec f = shell("'" + glim_bin + "' render '" + (dir / bad).string() + "' -o '" + out + "' --size 64x64", dir);
            INFO(f.err);
            CHECK(f.status != 0);
            CHECK(read_file(out) == before);
            CHECK(stray_files(dir) == 0);
        }
    }
}

TEST_CASE("unwritable outputs and output == input are clear I/O errors", "[stress][io]") {
    REQUIRE(fs::exists(glim_bin));
    const fs::path dir = fresh_dir("io");
    const fs::path scene = dir / "scene.glim";
    write_file(scene, good_scene);
    fs::create_directories(dir / "subdir");
    auto render_to = [&](const std::string& target) {
        return shell("'" + glim_bin + "' render '" + scene.string() + "' -o '" + target + "' --size 16x16", dir);
    };
    SECTION("a missing directory") {
        Exec e = render_to((dir / "no" / "such" / "dir" / "x.png").string());
        CHECK(e.status == 3);
        CHECK(e.err.find("error") != std::string::npos);
    }
    SECTION("a directory as output") {
        Exec e = render_to((dir / "subdir").string());
        CHECK(e.status == 3);
        CHECK(fs::is_directory(dir / "subdir"));
        CHECK(stray_files(dir) == 0);
    }
    SECTION("a file under /proc") {
        Exec e = render_to("/proc/glim-cannot-write-here.png");
        CHECK(e.status == 3);
    }
    SECTION("the scene itself, by any spelling") {
        const std::string text = read_file(scene);
        for (const std::string& target : {scene.string(), (dir / "." / "scene.glim").string(),
                                          (dir / "subdir" / ".." / "scene.glim").string()}) {
            Exec e = render_to(target);
            INFO(target << ": " << e.err);
            CHECK(e.status == 3);
            CHECK(e.err.find("scene itself") != std::string::npos);
            CHECK(read_file(scene) == text);
        }
        fs::create_hard_link(scene, dir / "hard.glim");
        fs::create_symlink(scene, dir / "soft.glim");
        for (const char* alias : {"hard.glim", "soft.glim"}) {
            Exec e = render_to((dir / alias).string());
            INFO(alias << ": " << e.err);
            CHECK(e.status == 3);
            CHECK(read_file(scene) == text);
        }
    }
}

TEST_CASE("a full disk is a clear I/O error and leaves nothing behind", "[stress][io]") {
    REQUIRE(fs::exists(glim_bin));
    const fs::path dir = fresh_dir("full");
    const fs::path mnt = dir / "mnt";
    fs::create_directories(mnt);
    // Noise does not compress: a 256x256 PNG of it is ~200 KB, the tmpfs 16 KB.
    write_file(dir / "noise.glim",
               "unsigned s = 1;\nglBegin(GL_TRIANGLES);\nfor (int y = 0; y < 256; ++y) for (int x = 0; x < 256; ++x) {\n"
               "    s = s * 1103515245u + 12345u;\n"
               "    glColor3f((s & 255) / 255.0f, ((s >> 8) & 255) / 255.0f, ((s >> 16) & 255) / 255.0f);\n"
               "    float fx = x / 128.0f - 1.0f, fy = y / 128.0f - 1.0f, d = 1.0f / 128.0f;\n"
               "    glVertex2f(fx, fy); glVertex2f(fx + d, fy); glVertex2f(fx + d, fy + d);\n"
               "    glVertex2f(fx, fy); glVertex2f(fx + d, fy + d); glVertex2f(fx, fy + d);\n"
               "}\nglEnd();\n");
    // A private mount namespace, so nothing leaks if the test dies.
    Exec probe = shell("unshare -rm sh -c \"mount -t tmpfs -o size=16k tmpfs '" + mnt.string() + "'\"", dir);
    if (probe.status != 0) {
        GLIM_SKIP(("cannot mount a tmpfs here for the full-disk test: " + probe.err).c_str());
    }
    Exec e = shell("unshare -rm sh -c \"mount -t tmpfs -o size=16k tmpfs '" + mnt.string() + "' && echo old > '" +
                       (mnt / "out.png").string() + "' && '" + glim_bin + "' render '" + (dir / "noise.glim").string() +
                       "' -o '" + (mnt / "out.png").string() + "' --size 256x256; s=\\$?; cat '" +
                       (mnt / "out.png").string() + "' >&2; ls -a '" + mnt.string() + "' >&2; exit \\$s\"",
                   dir);
    INFO(e.err);
    CHECK(e.status == 3);
    CHECK(e.err.find("No space left") != std::string::npos);
    CHECK(e.err.find("old") != std::string::npos);       // the previous file survived
    CHECK(e.err.find(".tmp-") == std::string::npos);    // no temporary left
}
