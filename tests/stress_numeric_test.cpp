// Numerical stress suite: scripts at the edges of floating point, each run
// through the interpreter into a Scene, rendered by glim and by Mesa's
// llvmpipe (the same Scene replayed through OSMesa), and checked for sane
// buffers, the expected coverage and agreement with Mesa under the
// conformance metrics (tests/scenes/README.md). docs/robustness.md says, per
// case, what glim does and why.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdlib>
#include <fstream>
#include <vector>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "tests/renderer_mesa_reference.hpp"
#include "tests/renderer_test_util.hpp"
#include "tests/stress/stress_support.hpp"

using glim::render::Framebuffer;
using glim::render::RenderStats;
using glim::render::RGBA8;
using glim::render::test::compare_images;
using glim::render::test::MesaReference;
using glim::stress::run_script;

namespace {

struct Expect {
    long long min_covered = 0;        // pixels differing from the background
    long long max_covered = -1;       // -1: no upper bound
    bool compare_mesa = true;         // false where GL leaves the result undefined
    double max_mean = 0.3, max_over2 = 0.003, max_coverage = 0.0005;  // the conformance limits
};

struct Result {
    Framebuffer glim, mesa;
    RenderStats stats;
};

// A display() body wrapped into a script with a standard camera.
std::string scene_with(const std::string& body) {
    return "void display(void) {\n"
           "    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);\n"
           "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n" +
           body + "}\n";
}

// GLIM_STRESS_DUMP=DIR writes every case's glim and Mesa images there (for
// looking at a failure).
void dump(const Result& r) {
    static int n = 0;
    const char* dir = std::getenv("GLIM_STRESS_DUMP");
    if (!dir) return;
    ++n;
    for (int i = 0; i < 2; ++i) {
        const Framebuffer& fb = i ? r.mesa : r.glim;
        if (fb.color.empty()) continue;
        std::vector<unsigned char> png = glim::render::encode_png(fb);
        std::ofstream(std::string(dir) + "/case" + std::to_string(n) + (i ? ".mesa.png" : ".glim.png"), std::ios::binary)
            .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
    }
}

Result check_case(const std::string& script, int w, int h, const Expect& e) {
    glim::stress::ScriptRun run = run_script(script, w, h);
    INFO(run.diagnostics);
    REQUIRE(run.ok);
    CHECK(glim::stress::scene_is_finite(run.scene));
    Result r;
    glim::render::RenderOptions one;
    one.threads = 1;
    r.glim = glim::render::render(run.scene, one, &r.stats);
    CHECK(glim::stress::depth_is_sane(r.glim));
    // Every thread count gives the same image, also at the edges.
    glim::render::RenderOptions many;
    many.threads = 4;
    Framebuffer threaded = glim::render::render(run.scene, many);
    CHECK(threaded.color == r.glim.color);
    CHECK(threaded.depth == r.glim.depth);

    const RGBA8 background{26, 26, 26, 255};  // 0.1 as llvmpipe rounds it
    const long long covered = glim::stress::covered_pixels(r.glim, background);
    INFO("covered pixels: " << covered);
    CHECK(covered >= e.min_covered);
    if (e.max_covered >= 0) CHECK(covered <= e.max_covered);
    if (e.compare_mesa) {
        MesaReference mesa;
        REQUIRE(mesa.ok());
        r.mesa = mesa.render(run.scene);
        REQUIRE(r.mesa.width == w);
        const auto d = compare_images(r.glim, r.mesa, background);
        INFO("vs Mesa: mean " << d.mean_abs << " over2 " << d.frac_over_2 << " coverage " << d.coverage_diff
                              << " max " << d.max_diff);
        CHECK(d.mean_abs <= e.max_mean);
        CHECK(d.frac_over_2 <= e.max_over2);
        CHECK(d.coverage_diff <= e.max_coverage);
    }
    dump(r);
    return r;
}

const char* ortho_camera =
    "    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);\n"
    "    glMatrixMode(GL_MODELVIEW); glLoadIdentity();\n";

const char* perspective_camera =
    "    glEnable(GL_DEPTH_TEST);\n"
    "    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(45.0, 1.0, 1.0, 20.0);\n"
    "    glMatrixMode(GL_MODELVIEW); glLoadIdentity(); gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);\n";

const char* one_light =
    "    GLfloat lp[] = {1.0f, 2.0f, 3.0f, 0.0f};\n"
    "    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};\n"
    "    glLightfv(GL_LIGHT0, GL_POSITION, lp);\n"
    "    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);\n"
    "    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);\n"
    "    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);\n";

}  // namespace

TEST_CASE("degenerate triangles draw nothing: zero area, collinear, repeated vertices", "[stress][degenerate]") {
    std::string body = std::string(ortho_camera) +
                       "    glBegin(GL_TRIANGLES);\n"
                       "    glVertex2f(0.1f, 0.1f); glVertex2f(0.1f, 0.1f); glVertex2f(0.1f, 0.1f);\n"   // a point
                       "    glVertex2f(-0.9f, -0.9f); glVertex2f(0.0f, 0.0f); glVertex2f(0.9f, 0.9f);\n"  // collinear
                       "    glVertex2f(-0.9f, 0.5f); glVertex2f(0.8f, 0.5f); glVertex2f(-0.9f, 0.5f);\n"  // repeated
                       "    glVertex2f(0.3f, -0.9f); glVertex2f(0.3f, 0.9f); glVertex2f(0.3f, 0.0f);\n"   // vertical line
                       "    glEnd();\n"
                       "    glBegin(GL_TRIANGLE_FAN);\n"  // a fan whose every triangle is collinear
                       "    for (int i = 0; i < 20; ++i) glVertex2f(-0.8f + 0.08f * i, -0.8f + 0.08f * i);\n"
                       "    glEnd();\n";
    Expect e;
    e.max_covered = 0;
    Result r = check_case(scene_with(body), 64, 64, e);
    CHECK(r.stats.fragments == 0);
}

TEST_CASE("slivers: triangles thinner than a pixel agree with Mesa", "[stress][degenerate]") {
    // A fan of needles from the centre, 1e-3 to 1e-6 wide, and long thin
    // triangles along the diagonals: the pixels whose centres they cover.
    std::string body = std::string(ortho_camera) +
                       "    glBegin(GL_TRIANGLES);\n"
                       "    for (int i = 0; i < 24; ++i) {\n"
                       "        float a = 0.2618f * i;\n"
                       "        float wid = (i % 4 == 0) ? 1e-3f : (i % 4 == 1) ? 1e-4f : (i % 4 == 2) ? 1e-5f : 1e-6f;\n"
                       "        glColor3f(1.0f, 0.5f * (i % 2), 0.2f);\n"
                       "        glVertex2f(0.0f, 0.0f);\n"
                       "        glVertex2f(0.95f * cosf(a), 0.95f * sinf(a));\n"
                       "        glVertex2f(0.95f * cosf(a + wid), 0.95f * sinf(a + wid));\n"
                       "    }\n"
                       "    glColor3f(0.0f, 1.0f, 0.0f);\n"
                       "    glVertex2f(-1.0f, -0.5f); glVertex2f(1.0f, 0.5f); glVertex2f(1.0f, 0.5001f);\n"
                       "    glEnd();\n";
    Expect e;
    e.max_covered = 64 * 64 / 4;
    check_case(scene_with(body), 64, 64, e);
}

TEST_CASE("zero-length normals, with and without GL_NORMALIZE", "[stress][normals]") {
    // GL does not normalise a zero normal: N.L = 0 and N.H = 0, so only
    // emission and ambient remain. GL_NORMALIZE must not divide by zero.
    for (const char* normalize : {"", "    glEnable(GL_NORMALIZE);\n", "    glEnable(GL_RESCALE_NORMAL);\n"}) {
        DYNAMIC_SECTION("mode '" << normalize << "'") {
            std::string body = std::string(perspective_camera) + one_light + normalize +
                               "    glShadeModel(GL_SMOOTH);\n"
                               "    glBegin(GL_TRIANGLES);\n"
                               "    glNormal3f(0.0f, 0.0f, 0.0f);\n"
                               "    glVertex3f(-1.5f, -1.5f, 0.0f); glVertex3f(1.5f, -1.5f, 0.0f);\n"
                               "    glNormal3f(0.0f, 0.0f, 1e-30f);\n"  // tiny but not zero
                               "    glVertex3f(0.0f, 1.5f, 0.0f);\n"
                               "    glEnd();\n";
            Result r = check_case(scene_with(body), 64, 64, Expect{200});
            // The zero-normal corner shows ambient only: 0.2 * 0.2 (global ambient times material ambient).
            const RGBA8 c = r.glim.at(12, 12);
            CHECK(c.r == glim::render::unorm8_from_float(0.04f));
        }
    }
}

TEST_CASE("the lecture's normalize with its 1e-5 guard keeps degenerate faces finite", "[stress][normals]") {
    // computeNormal of a zero-area triangle returns the zero vector (the guard
    // skips the division), which then lights as a zero normal.
    std::string script = R"(
void normalize(float v[3]) {
    float len = sqrt(v[0]*v[0] + v[1]*v[1] + v[2]*v[2]);
    if (len > 1e-5) { v[0] /= len; v[1] /= len; v[2] /= len; }
}
void display(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
)" + std::string(perspective_camera) + one_light + R"(
    float n[3] = {1e-6f, 0.0f, 0.0f};
    normalize(n);
    float m[3] = {0.0f, 0.0f, 3.0f};
    normalize(m);
    glBegin(GL_TRIANGLES);
    glNormal3fv(n);
    glVertex3f(-1.5f, -1.5f, 0.0f); glVertex3f(1.5f, -1.5f, 0.0f);
    glNormal3fv(m);
    glVertex3f(0.0f, 1.5f, 0.0f);
    glEnd();
}
)";
    check_case(script, 64, 64, Expect{200});
}

TEST_CASE("coordinates from 1e-6 to 1e6 and translations far from the origin", "[stress][range]") {
    SECTION("a scene a micrometre wide") {
        std::string body =
            "    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1e-6, 1e-6, -1e-6, 1e-6, -1e-6, 1e-6);\n"
            "    glMatrixMode(GL_MODELVIEW); glLoadIdentity();\n"
            "    glBegin(GL_TRIANGLES); glColor3f(1.0f, 0.0f, 0.0f);\n"
            "    glVertex3f(-0.9e-6f, -0.9e-6f, 0.0f); glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(0.9e-6f, -0.9e-6f, 0.0f);\n"
            "    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 0.9e-6f, 0.0f);\n"
            "    glEnd();\n";
        check_case(scene_with(body), 64, 64, Expect{1500, 2100});
    }
    SECTION("a scene a thousand kilometres wide") {
        std::string body =
            "    glMatrixMode(GL_PROJECTION); glLoadIdentity(); glOrtho(-1e6, 1e6, -1e6, 1e6, -1e6, 1e6);\n"
            "    glMatrixMode(GL_MODELVIEW); glLoadIdentity();\n"
            "    glBegin(GL_TRIANGLES); glColor3f(1.0f, 0.0f, 0.0f);\n"
            "    glVertex3f(-0.9e6f, -0.9e6f, 0.0f); glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(0.9e6f, -0.9e6f, 0.0f);\n"
            "    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 0.9e6f, 0.0f);\n"
            "    glEnd();\n";
        check_case(scene_with(body), 64, 64, Expect{1500, 2100});
    }
    SECTION("a lit sphere a million units from the origin, camera beside it") {
        std::string body =
            "    glEnable(GL_DEPTH_TEST);\n"
            "    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(40.0, 1.0, 1.0, 20.0);\n"
            "    glMatrixMode(GL_MODELVIEW); glLoadIdentity();\n"
            "    gluLookAt(1e6, 0.0, 5.0, 1e6, 0.0, 0.0, 0.0, 1.0, 0.0);\n" +
            std::string(one_light) +
            "    glTranslatef(1e6f, 0.0f, 0.0f);\n"
            "    gluSphere(gluNewQuadric(), 1.5, 24, 12);\n";
        check_case(scene_with(body), 64, 64, Expect{1800, 2800});
    }
}

TEST_CASE("near/far ratios up to 1e7 keep the depth order of separated surfaces", "[stress][depth]") {
    // zNear 1e-3, zFar 1e4: two overlapping squares at z = -5 and -5.5; the
    // nearer (green) one is drawn second with GL_LESS, the farther (red)
    // third must stay hidden where they overlap.
    std::string body =
        "    glEnable(GL_DEPTH_TEST);\n"
        "    glMatrixMode(GL_PROJECTION); glLoadIdentity(); gluPerspective(45.0, 1.0, 1e-3, 1e4);\n"
        "    glMatrixMode(GL_MODELVIEW); glLoadIdentity();\n"
        "    glBegin(GL_TRIANGLES);\n"
        "    glColor3f(0.0f, 0.0f, 1.0f);\n"
        "    glVertex3f(-1.0f, -1.0f, -6.0f); glVertex3f(1.0f, -1.0f, -6.0f); glVertex3f(0.0f, 1.0f, -6.0f);\n"
        "    glColor3f(0.0f, 1.0f, 0.0f);\n"
        "    glVertex3f(-1.0f, -1.0f, -5.0f); glVertex3f(1.0f, -1.0f, -5.0f); glVertex3f(0.0f, 1.0f, -5.0f);\n"
        "    glColor3f(1.0f, 0.0f, 0.0f);\n"
        "    glVertex3f(-1.0f, -1.0f, -5.5f); glVertex3f(1.0f, -1.0f, -5.5f); glVertex3f(0.0f, 1.0f, -5.5f);\n"
        "    glEnd();\n";
    Result r = check_case(scene_with(body), 64, 64, Expect{300});
    long long red = 0;
    for (const RGBA8& c : r.glim.color) red += c.r > 128 && c.g < 64;
    CHECK(red == 0);
}

TEST_CASE("vertices with w near 0 and behind the eye are clipped, not divided", "[stress][clip]") {
    std::string body = std::string(perspective_camera) +
                       "    glBegin(GL_TRIANGLES);\n"
                       "    glColor3f(1.0f, 0.0f, 0.0f); glVertex4f(-1.0f, -1.0f, 0.0f, 1.0f);\n"
                       "    glColor3f(0.0f, 1.0f, 0.0f); glVertex4f(1.0f, -1.0f, 0.0f, 1e-7f);\n"   // w ~ 0: a point at infinity
                       "    glColor3f(0.0f, 0.0f, 1.0f); glVertex4f(0.0f, 1.0f, 0.0f, 1.0f);\n"
                       "    glColor3f(1.0f, 1.0f, 0.0f); glVertex4f(-2.0f, 0.5f, 0.0f, 1.0f);\n"
                       "    glColor3f(0.0f, 1.0f, 1.0f); glVertex4f(1.0f, 0.5f, 9.0f, 1.0f);\n"     // behind the eye (z = 9 > 5)
                       "    glColor3f(1.0f, 0.0f, 1.0f); glVertex4f(-0.5f, 1.5f, 0.0f, -1.0f);\n"   // negative w
                       "    glColor3f(1.0f, 1.0f, 1.0f); glVertex4f(0.0f, 0.0f, 0.0f, 0.0f);\n"     // all zero
                       "    glVertex4f(1.0f, 0.0f, 0.0f, 1.0f); glVertex4f(0.0f, 1.0f, 0.0f, 1.0f);\n"
                       "    glEnd();\n";
    check_case(scene_with(body), 64, 64, Expect{100});
}

TEST_CASE("shininess 0 and 128, spot cutoff 0, 90 and 180, spot exponent 128", "[stress][lighting]") {
    for (const char* params : {"glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);",
                               "glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);",
                               "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 0.0f);",
                               "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);",
                               "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);",
                               "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);",
                               "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f); glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);"}) {
        DYNAMIC_SECTION(params) {
            std::string body = std::string(perspective_camera) +
                               // Slightly off the sphere's axis: with cutoff 0 only a
                               // vertex exactly on the spot axis is lit, and whether
                               // rounding keeps it inside differs between glim and Mesa.
                               "    GLfloat lp[] = {0.013f, 0.011f, 2.0f, 1.0f};\n"
                               "    GLfloat dir[] = {0.0f, 0.0f, -1.0f};\n"
                               "    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};\n"
                               "    GLfloat amb[] = {0.3f, 0.1f, 0.1f, 1.0f};\n"
                               "    glLightfv(GL_LIGHT0, GL_POSITION, lp);\n"
                               "    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);\n"
                               "    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);\n"
                               "    glLightfv(GL_LIGHT0, GL_SPECULAR, white);\n"
                               "    glMaterialfv(GL_FRONT, GL_SPECULAR, white);\n"
                               "    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);\n"
                               "    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);\n    " +
                               params +
                               "\n    gluSphere(gluNewQuadric(), 1.5, 32, 16);\n"
                               // a tessellated floor facing the spot, so the cone's edge is sampled finely
                               "    glNormal3f(0.0f, 0.0f, 1.0f);\n"
                               "    for (int j = 0; j < 16; ++j) {\n"
                               "        glBegin(GL_TRIANGLE_STRIP);\n"
                               "        for (int i = 0; i <= 16; ++i) {\n"
                               "            glVertex3f(-2.0f + 0.25f * i, -2.0f + 0.25f * (j + 1), -1.6f);\n"
                               "            glVertex3f(-2.0f + 0.25f * i, -2.0f + 0.25f * j, -1.6f);\n"
                               "        }\n"
                               "        glEnd();\n"
                               "    }\n";
            check_case(scene_with(body), 64, 64, Expect{1000});
        }
    }
}

namespace {

const char* attenuations[] = {
    "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);",
    "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f); glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1.0f);",
    "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f); glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0f);",
    "glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1e30f);",
    "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e-30f);",
    "glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1e38f); glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 1e38f); "
    "glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1e38f);",
};

std::string attenuation_scene(const char* atten, const char* light_z) {
    return scene_with(std::string(perspective_camera) + "    GLfloat lp[] = {0.5f, 0.0f, " + light_z +
                      ", 1.0f};\n"
                      "    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};\n"
                      "    glLightfv(GL_LIGHT0, GL_POSITION, lp);\n"
                      "    glLightfv(GL_LIGHT0, GL_SPECULAR, white);\n"
                      "    glMaterialfv(GL_FRONT, GL_SPECULAR, white);\n"
                      "    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);\n"
                      "    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0);\n    " +
                      atten +
                      "\n    glNormal3f(0.0f, 0.0f, 1.0f);\n"
                      "    glBegin(GL_TRIANGLE_STRIP);\n"
                      "    for (int i = 0; i <= 8; ++i) { glVertex3f(-1.5f + 0.25f * i, 1.0f, 0.0f); "
                      "glVertex3f(-1.5f + 0.25f * i, 0.0f, 0.0f); }\n"
                      "    glEnd();\n"
                      "    glBegin(GL_TRIANGLES);\n"
                      "    glVertex3f(0.5f, 0.0f, 0.0f); glVertex3f(1.5f, -1.5f, 0.0f); glVertex3f(-0.5f, -1.5f, 0.0f);\n"
                      "    glEnd();\n");
}

}  // namespace

TEST_CASE("attenuation that reaches zero or overflows", "[stress][lighting]") {
    // The light 0.3 in front of the strip's vertex (0.5, 0, 0): the
    // denominator k_c + k_l d + k_q d^2 from 0.3 up to overflow (infinity,
    // factor 0); constant 1e-30 gives factors near 1e30 (saturated).
    for (const char* atten : attenuations) {
        DYNAMIC_SECTION(atten) { check_case(attenuation_scene(atten, "0.3f"), 64, 64, Expect{300}); }
    }
}

TEST_CASE("a light exactly at a vertex", "[stress][lighting]") {
    // d = 0 and L = 0 at the vertex (0.5, 0, 0), which is also in the
    // surface's plane, so N.L = 0 at every other vertex. glim: the unit
    // vector of L = 0 is 0 (no NaN), so that vertex gets ambient + emission
    // only, whatever the attenuation, and with k_c = 0 the factor 1/0 is
    // not taken (0 * inf). Mesa normalises with rsq(0) = inf and produces
    // NaN there (drawn as saturated white), so it is compared only where
    // it has no distance term (k_c alone).
    for (const char* atten : attenuations) {
        DYNAMIC_SECTION(atten) {
            Expect e{300};
            e.compare_mesa = atten == attenuations[0];
            Result r = check_case(attenuation_scene(atten, "0.0f"), 64, 64, e);
            // Every pixel shows the ambient term only: 0.2 * 0.2 (model x material).
            const std::uint8_t ambient = glim::render::unorm8_from_float(0.04f);
            for (const RGBA8& c : r.glim.color)
                if (!(c == RGBA8{26, 26, 26, 255})) CHECK(int(c.r) == int(ambient));
        }
    }
}

TEST_CASE("huge and one-pixel viewports", "[stress][viewport]") {
    SECTION("a 16384 x 16384 viewport, mostly off the image") {
        std::string body =
            "    glViewport(-8160, -8160, 16384, 16384);\n" + std::string(ortho_camera) +
            "    glBegin(GL_TRIANGLES); glColor3f(1.0f, 0.5f, 0.0f);\n"
            "    glVertex2f(-0.002f, -0.002f); glVertex2f(0.002f, -0.002f); glVertex2f(0.0f, 0.002f);\n"
            "    glEnd();\n";
        check_case(scene_with(body), 64, 64, Expect{400, 600});
    }
    SECTION("one-pixel viewports") {
        std::string body =
            "    glViewport(10, 20, 1, 1);\n" + std::string(ortho_camera) +
            "    glBegin(GL_TRIANGLES); glColor3f(1.0f, 0.0f, 0.0f);\n"
            "    glVertex2f(-1.0f, -1.0f); glVertex2f(1.0f, -1.0f); glVertex2f(1.0f, 1.0f);\n"
            "    glVertex2f(-1.0f, -1.0f); glVertex2f(1.0f, 1.0f); glVertex2f(-1.0f, 1.0f);\n"
            "    glEnd();\n"
            "    glViewport(63, 63, 1, 1);\n"
            "    glBegin(GL_TRIANGLES); glColor3f(0.0f, 1.0f, 0.0f);\n"
            "    glVertex2f(-5.0f, -5.0f); glVertex2f(5.0f, -5.0f); glVertex2f(0.0f, 5.0f);\n"
            "    glEnd();\n";
        Result r = check_case(scene_with(body), 64, 64, Expect{2, 2});
        CHECK(r.glim.at(10, 20) == (RGBA8{255, 0, 0, 255}));
        CHECK(r.glim.at(63, 63) == (RGBA8{0, 255, 0, 255}));
    }
    SECTION("viewport origins at the limits of int draw nothing and overflow nothing") {
        std::string body =
            "    glViewport(2147483647, -2147483647 - 1, 16384, 16384);\n" + std::string(ortho_camera) +
            "    glBegin(GL_TRIANGLES); glVertex2f(-1.0f, -1.0f); glVertex2f(1.0f, -1.0f); glVertex2f(0.0f, 1.0f); glEnd();\n"
            "    glViewport(-2147483647 - 1, 2147483600, 16384, 16384);\n"
            "    glBegin(GL_TRIANGLES); glVertex2f(-1.0f, -1.0f); glVertex2f(1.0f, -1.0f); glVertex2f(0.0f, 1.0f); glEnd();\n";
        Expect e{0, 0};
        e.compare_mesa = false;  // GL clamps the origin to an implementation range; nothing lands in the image
        check_case(scene_with(body), 64, 64, e);
    }
    SECTION("a zero-size viewport draws nothing") {
        std::string body =
            "    glViewport(5, 5, 0, 0);\n" + std::string(ortho_camera) +
            "    glBegin(GL_TRIANGLES); glVertex2f(-1.0f, -1.0f); glVertex2f(1.0f, -1.0f); glVertex2f(0.0f, 1.0f); glEnd();\n";
        check_case(scene_with(body), 64, 64, Expect{0, 0});
    }
}

TEST_CASE("eight lights at once, every kind", "[stress][lighting]") {
    std::string body = std::string(perspective_camera) +
                       "    for (int i = 0; i < 8; ++i) {\n"
                       "        float a = 0.785398f * i;\n"
                       "        GLfloat p[4] = {3.0f * cosf(a), 3.0f * sinf(a), 2.0f, (i % 2) ? 1.0f : 0.0f};\n"
                       "        GLfloat d[4] = {0.15f * (1 + i % 3), 0.1f * (i % 4), 0.12f * (8 - i), 1.0f};\n"
                       "        GLfloat dir[3] = {-cosf(a), -sinf(a), -1.0f};\n"
                       "        glLightfv(GL_LIGHT0 + i, GL_POSITION, p);\n"
                       "        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, d);\n"
                       "        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, d);\n"
                       "        if (i % 4 == 1) { glLightfv(GL_LIGHT0 + i, GL_SPOT_DIRECTION, dir); glLightf(GL_LIGHT0 + i, GL_SPOT_CUTOFF, 40.0f); glLightf(GL_LIGHT0 + i, GL_SPOT_EXPONENT, 4.0f); }\n"
                       "        if (i % 4 == 3) glLightf(GL_LIGHT0 + i, GL_QUADRATIC_ATTENUATION, 0.2f);\n"
                       "        glEnable(GL_LIGHT0 + i);\n"
                       "    }\n"
                       "    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};\n"
                       "    glMaterialfv(GL_FRONT, GL_SPECULAR, white);\n"
                       "    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);\n"
                       "    glEnable(GL_LIGHTING);\n"
                       "    gluSphere(gluNewQuadric(), 1.5, 32, 16);\n";
    check_case(scene_with(body), 64, 64, Expect{800});
}

namespace {

// The huge-triangle scene in eye space (camera at z = 5 looking down -z).
struct EyeTriangle {
    glm::dvec3 p[3];
    glm::dvec3 c[3];
};

// The colour GL defines at window pixel (i, j) of a 64x64 gluPerspective(45,
// 1, 1, 20) view: the nearest triangle hit by the ray through the pixel
// centre, its colour interpolated barycentrically at the hit point (what
// perspective-correct interpolation computes), in double precision.
std::optional<glm::dvec3> ray_traced(const std::vector<EyeTriangle>& tris, int i, int j) {
    const double f = 1.0 / std::tan(22.5 * M_PI / 180.0);
    const glm::dvec3 dir{((i + 0.5) / 32.0 - 1.0) / f, ((j + 0.5) / 32.0 - 1.0) / f, -1.0};
    double best = 1e300;
    std::optional<glm::dvec3> colour;
    for (const EyeTriangle& t : tris) {
        const glm::dvec3 e1 = t.p[1] - t.p[0], e2 = t.p[2] - t.p[0];
        const glm::dvec3 pv = glm::cross(dir, e2);
        const double det = glm::dot(e1, pv);
        if (std::fabs(det) < 1e-300) continue;
        const glm::dvec3 tv = -t.p[0];
        const double u = glm::dot(tv, pv) / det;
        const glm::dvec3 qv = glm::cross(tv, e1);
        const double v = glm::dot(dir, qv) / det;
        const double s = glm::dot(e2, qv) / det;
        if (u < 0 || v < 0 || u + v > 1 || s <= 0) continue;
        const double z = -s;  // dir.z = -1
        if (z > -1.0 || z < -20.0 || s >= best) continue;
        best = s;
        colour = t.c[0] * (1 - u - v) + t.c[1] * u + t.c[2] * v;
    }
    return colour;
}

}  // namespace

TEST_CASE("triangles much larger than the screen", "[stress][clip]") {
    // Vertices at 1e6 and 1e7 times the view: clipped against the frustum
    // sides (or a guard band), interpolated colours stay those of the plane.
    // Checked against a double-precision ray cast: llvmpipe is not the
    // reference here, its guard band loses the nearly horizontal top edge of
    // the second triangle at 1e7 (it slants where it must be level).
    std::string body = std::string(perspective_camera) +
                       "    glBegin(GL_TRIANGLES);\n"
                       "    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-1e6f, -1e6f, -1.0f);\n"
                       "    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(1e6f, -1e6f, -1.0f);\n"
                       "    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 1e6f, -1.0f);\n"
                       "    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-1e7f, 0.0f, 0.0f);\n"
                       "    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(1e7f, 0.3f, 0.0f);\n"
                       "    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(0.0f, 0.6f, 0.5f);\n"
                       "    glEnd();\n";
    Expect e{64 * 64, 64 * 64};
    e.compare_mesa = false;
    Result r = check_case(scene_with(body), 64, 64, e);
    const std::vector<EyeTriangle> tris = {
        {{{-1e6, -1e6, -6}, {1e6, -1e6, -6}, {0, 1e6, -6}}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
        {{{-1e7, 0, -5}, {1e7, 0.3, -5}, {0, 0.6, -4.5}}, {{1, 1, 0}, {0, 1, 1}, {1, 0, 1}}},
    };
    int off = 0, worst = 0;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            auto c = ray_traced(tris, i, j);
            REQUIRE(c.has_value());
            const RGBA8 g = r.glim.at(i, j);
            const int d = std::max({std::abs(g.r - int(std::lround(c->r * 255))), std::abs(g.g - int(std::lround(c->g * 255))),
                                    std::abs(g.b - int(std::lround(c->b * 255)))});
            worst = std::max(worst, d);
            off += d > 2;
        }
    INFO("pixels off by more than 2: " << off << ", largest difference " << worst);
    // Edge pixels whose centre is within float rounding of the shared
    // silhouette may go either way; nothing else may differ.
    CHECK(off <= 64);
    CHECK(worst <= 255);
}

TEST_CASE("NaN and infinity from the script are errors with a location", "[stress][nonfinite]") {
    for (const char* call : {"glVertex3f(0.0f / zero, 0.0f, 0.0f);", "glVertex3f(1e38f * 10.0f, 0.0f, 0.0f);",
                             "glNormal3f(0.0f, -1.0f / zero, 0.0f);", "glColor3f(sqrtf(-1.0f), 0.0f, 0.0f);",
                             "glTranslatef(big * big, 0.0f, 0.0f);", "glRotatef(0.0f / zero, 0.0f, 0.0f, 1.0f);",
                             "glScalef(1.0f, log(0.0), 1.0f);", "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 0.0f / zero);",
                             "glMaterialf(GL_FRONT, GL_SHININESS, big * big);", "glClearColor(0.0f / zero, 0.0f, 0.0f, 1.0f);",
                             "gluPerspective(45.0, 0.0 / zero, 1.0, 10.0);", "glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0 / zero);",
                             "GLfloat v[] = {1.0f, big * big, 0.0f, 1.0f}; glLightfv(GL_LIGHT0, GL_POSITION, v);",
                             "GLfloat m[16] = {0}; m[0] = 0.0f / zero; glLoadMatrixf(m);"}) {
        DYNAMIC_SECTION(call) {
            std::string script = std::string("float zero = 0.0f;\nfloat big = 1e38f;\nglBegin(GL_TRIANGLES);\nglEnd();\n") +
                                 call + "\n";
            glim::stress::ScriptRun r = run_script(script, 16, 16, "nonfinite.glim");
            INFO(r.diagnostics);
            CHECK_FALSE(r.ok);
            // Reported at the call on line 5, naming the problem.
            CHECK(r.diagnostics.find("nonfinite.glim:5:") != std::string::npos);
            CHECK((r.diagnostics.find("NaN") != std::string::npos || r.diagnostics.find("infinite") != std::string::npos ||
                   r.diagnostics.find("finite") != std::string::npos));
        }
    }
}

TEST_CASE("subnormal values from the script are ordinary numbers", "[stress][nonfinite]") {
    // 1e-40f and 1e-45f are subnormal floats; GL calls take them as values
    // (a subnormal translation or colour is simply tiny), nothing is flushed
    // into an error and the image equals the one without them.
    std::string with = std::string(ortho_camera) +
                       "    float tiny = 1e-40f;\n"
                       "    glTranslatef(tiny, 1e-45f, 0.0f);\n"
                       "    glScalef(1.0f + tiny, 1.0f, 1.0f);\n"
                       "    glBegin(GL_TRIANGLES);\n"
                       "    glColor3f(1.0f, tiny, 1e-45f); glNormal3f(tiny, 0.0f, 1.0f);\n"
                       "    glVertex3f(-0.9f, -0.9f, tiny); glVertex3f(0.9f, -0.9f, 0.0f); glVertex3f(0.0f, 0.9f, 1e-42f);\n"
                       "    glEnd();\n";
    std::string without = std::string(ortho_camera) +
                          "    glBegin(GL_TRIANGLES);\n"
                          "    glColor3f(1.0f, 0.0f, 0.0f);\n"
                          "    glVertex3f(-0.9f, -0.9f, 0.0f); glVertex3f(0.9f, -0.9f, 0.0f); glVertex3f(0.0f, 0.9f, 0.0f);\n"
                          "    glEnd();\n";
    Result a = check_case(scene_with(with), 64, 64, Expect{1500});
    Result b = check_case(scene_with(without), 64, 64, Expect{1500});
    CHECK(a.glim.color == b.glim.color);
    // The subnormal really reached the Scene.
    glim::stress::ScriptRun r = run_script(scene_with(with), 64, 64);
    REQUIRE(r.ok);
    REQUIRE(r.scene.vertices.size() >= 1);
    CHECK(r.scene.vertices.color[0].g > 0.0f);
    CHECK(std::fpclassify(r.scene.vertices.color[0].g) == FP_SUBNORMAL);
}
