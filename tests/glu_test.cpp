// glim's GLU against Debian's libGLU itself. This executable defines the GL
// entry points libGLU calls (glBegin, glNormal3f, glMultMatrixd, ...): the
// dynamic linker binds libGLU's references to the executable's definitions
// first, so every call gluSphere & co. make lands in a log, without any GL
// context. glim's implementation runs into a recording GlSink and the two
// logs must agree call for call and bit for bit.
#include <GL/glu.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "geometry/glu_enums.hpp"
#include "geometry/glu_matrix.hpp"
#include "geometry/glu_quadric.hpp"
#include "tests/gl_call_log.hpp"

using glim::test::GlCall;
using glim::test::GlCallLog;

namespace {

GlCallLog reference_log;
GlCallLog our_log; // glim's calls of the last comparison (reused: keeps its capacity)
int unexpected_calls = 0;
GLenum last_glu_error = 0;

} // namespace

extern "C" {
void glBegin(GLenum mode) { reference_log.begin(mode); }
void glEnd(void) { reference_log.end(); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { reference_log.floats(GlCall::Kind::normal, {x, y, z}); }
void glNormal3fv(const GLfloat* v) { reference_log.floats(GlCall::Kind::normal, {v[0], v[1], v[2]}); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) { reference_log.floats(GlCall::Kind::vertex, {x, y, z}); }
void glVertex3fv(const GLfloat* v) { reference_log.floats(GlCall::Kind::vertex, {v[0], v[1], v[2]}); }
void glTexCoord2f(GLfloat s, GLfloat t) { reference_log.floats(GlCall::Kind::tex_coord, {s, t}); }
void glMultMatrixd(const GLdouble* m) { reference_log.doubles(GlCall::Kind::mult_matrix_d, m, 16); }
void glMultMatrixf(const GLfloat* m) { reference_log.floats_n(GlCall::Kind::mult_matrix_f, m, 16); }
void glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    const double v[3] = {x, y, z};
    reference_log.doubles(GlCall::Kind::translate_d, v, 3);
}
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    const double v[6] = {l, r, b, t, n, f};
    reference_log.doubles(GlCall::Kind::ortho, v, 6);
}
// Entry points libGLU imports that glim's geometry never emits: if libGLU's
// quadric or matrix code called one, the comparison must fail.
void glVertex2f(GLfloat, GLfloat) { ++unexpected_calls; }
void glVertex2fv(const GLfloat*) { ++unexpected_calls; }
void glTranslatef(GLfloat, GLfloat, GLfloat) { ++unexpected_calls; }
void glScalef(GLfloat, GLfloat, GLfloat) { ++unexpected_calls; }
}

namespace {

void GLAPIENTRY record_glu_error(GLenum code) { last_glu_error = code; }

namespace gi = glim::geometry;

struct Totals {
    std::size_t runs = 0;
    std::size_t calls = 0;
    std::size_t values = 0;
    std::uint64_t max_ulp = 0;
};

// One quadric configuration on both sides.
struct QuadricPair {
    GLUquadric* glu = nullptr;
    gi::QuadricState glim;

    QuadricPair(GLenum normals, GLenum orientation, bool texture)
    {
        glu = gluNewQuadric();
        gluQuadricCallback(glu, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&record_glu_error));
        gluQuadricNormals(glu, normals);
        gluQuadricOrientation(glu, orientation);
        gluQuadricTexture(glu, texture ? GL_TRUE : GL_FALSE);
        REQUIRE(gi::glu_quadric_normals(glim, normals) == gi::GluStatus::ok);
        REQUIRE(gi::glu_quadric_orientation(glim, orientation) == gi::GluStatus::ok);
        glim.texture = texture;
    }
    ~QuadricPair() { gluDeleteQuadric(glu); }
    QuadricPair(const QuadricPair&) = delete;
    QuadricPair& operator=(const QuadricPair&) = delete;
};

// Runs `reference` (libGLU) and `ours` (glim), compares the logs and the
// error status, and accumulates the figures.
template <class Ref, class Ours, class Skip>
void check_same(const char* what, Ref reference, Ours ours, Skip skip, Totals& totals)
{
    reference_log.clear();
    last_glu_error = 0;
    unexpected_calls = 0;
    reference();
    our_log.clear();
    glim::test::RecordingSink sink(our_log);
    const gi::GluStatus status = ours(sink);

    INFO(what);
    CHECK(unexpected_calls == 0);
    CHECK(static_cast<GLenum>(status) == last_glu_error);
    const auto cmp = glim::test::compare_logs(reference_log, our_log, skip);
    INFO(cmp.first_difference);
    CHECK(cmp.structure_equal);
    CHECK(cmp.values_differing == 0);
    ++totals.runs;
    totals.calls += cmp.calls_compared;
    totals.values += cmp.values_compared;
    totals.max_ulp = std::max(totals.max_ulp, cmp.max_ulp);
}

template <class Ref, class Ours>
void check_same(const char* what, Ref reference, Ours ours, Totals& totals)
{
    check_same(what, reference, ours, [](std::size_t, int) { return false; }, totals);
}

void report(const char* name, const Totals& t)
{
    std::printf("%-16s %6zu runs, %9zu calls, %10zu values compared, max difference %llu ulp\n", name,
                t.runs, t.calls, t.values, static_cast<unsigned long long>(t.max_ulp));
}

const GLenum all_normals[] = {GLU_NONE, GLU_FLAT, GLU_SMOOTH};
const GLenum all_orientations[] = {GLU_OUTSIDE, GLU_INSIDE};
// Slices/stacks/loops: small counts one by one, powers of two and odd
// neighbours, and the clamp at 239 (libGLU's table size is 240).
const int tessellations[] = {1, 2, 3, 4, 5, 6, 7, 8, 11, 16, 17, 24, 31, 32, 48, 64, 100, 239, 240, 400};
const int few_tessellations[] = {1, 2, 3, 4, 7, 16, 33, 64, 239, 400};
// libGLU's smooth south-pole normal (the call before the sphere's second
// fan) takes x and y from uninitialised memory when stacks > slices; those
// two values are exempt from the exact comparison and measured here.
struct Exemptions {
    std::size_t values = 0;
    std::size_t differing = 0;
    double max_abs_difference = 0;

    void measure(std::size_t call)
    {
        if (call >= reference_log.calls.size() || call >= our_log.calls.size()) return;
        for (int k = 0; k < 2; ++k) {
            const double d = std::fabs(reference_log.calls[call].values[k] - our_log.calls[call].values[k]);
            ++values;
            if (glim::test::ulp_distance(reference_log.calls[call].values[k], our_log.calls[call].values[k], true) != 0) ++differing;
            max_abs_difference = std::max(max_abs_difference, d);
        }
    }
    void report(const char* name) const
    {
        std::printf("%s: %zu normal components exempt (libGLU reads uninitialised memory), %zu differ, by at most %.3g\n",
                    name, values, differing, max_abs_difference);
    }
};

} // namespace

TEST_CASE("the interposed GL entry points receive libGLU's calls")
{
    reference_log.clear();
    GLUquadric* q = gluNewQuadric();
    gluSphere(q, 1.0, 8, 4);
    gluDeleteQuadric(q);
    // If libGLU's calls went to libOpenGL instead, the log would be empty and
    // every comparison below would compare nothing.
    REQUIRE(reference_log.calls.size() > 100);
}

TEST_CASE("GLU enum values match GL/glu.h")
{
    STATIC_REQUIRE(gi::glu_smooth == GLU_SMOOTH);
    STATIC_REQUIRE(gi::glu_flat == GLU_FLAT);
    STATIC_REQUIRE(gi::glu_none == GLU_NONE);
    STATIC_REQUIRE(gi::glu_point == GLU_POINT);
    STATIC_REQUIRE(gi::glu_line == GLU_LINE);
    STATIC_REQUIRE(gi::glu_fill == GLU_FILL);
    STATIC_REQUIRE(gi::glu_silhouette == GLU_SILHOUETTE);
    STATIC_REQUIRE(gi::glu_outside == GLU_OUTSIDE);
    STATIC_REQUIRE(gi::glu_inside == GLU_INSIDE);
    STATIC_REQUIRE(gi::glu_invalid_enum == GLU_INVALID_ENUM);
    STATIC_REQUIRE(gi::glu_invalid_value == GLU_INVALID_VALUE);
    STATIC_REQUIRE(gi::glu_out_of_memory == GLU_OUT_OF_MEMORY);
    STATIC_REQUIRE(gi::glu_invalid_operation == GLU_INVALID_OPERATION);
    STATIC_REQUIRE(gi::glu_error == GLU_ERROR);
    STATIC_REQUIRE(gi::gl_triangles == GL_TRIANGLES);
    STATIC_REQUIRE(gi::gl_triangle_strip == GL_TRIANGLE_STRIP);
    STATIC_REQUIRE(gi::gl_triangle_fan == GL_TRIANGLE_FAN);
    STATIC_REQUIRE(gi::gl_quad_strip == GL_QUAD_STRIP);
}

TEST_CASE("gluSphere matches libGLU bit for bit")
{
    Totals totals;
    Exemptions exemptions;
    const double radii[] = {1.0, 0.5, 1.7, 3.25e-3, 123.456, 0.0, 2.0 / 3.0};
    int r = 0;
    for (GLenum normals : all_normals)
        for (GLenum orientation : all_orientations)
            for (bool texture : {false, true}) {
                QuadricPair q(normals, orientation, texture);
                for (int slices : tessellations)
                    for (int stacks : tessellations) {
                        // Big counts on both axes only on the diagonal, to bound the run time.
                        if (slices > 64 && stacks > 64 && slices != stacks) continue;
                        const double radius = radii[r++ % std::size(radii)];
                        // libGLU's smooth south-pole normal reads its longitude
                        // table at index `stacks`, which is uninitialised when
                        // stacks > min(slices, 239): exempt that normal's x and y.
                        const int clamped_slices = std::min(slices, 239);
                        const int clamped_stacks = std::min(stacks, 239);
                        const bool undefined_normal = normals == GLU_SMOOTH && !texture &&
                                                      clamped_stacks > clamped_slices && slices >= 2;
                        std::size_t second_fan_normal = SIZE_MAX;
                        auto skip = [&](std::size_t call, int value) {
                            if (!undefined_normal) return false;
                            if (second_fan_normal == SIZE_MAX) {
                                int fans = 0;
                                for (std::size_t k = 0; k < reference_log.calls.size(); ++k) {
                                    const auto& c = reference_log.calls[k];
                                    if (c.kind == GlCall::Kind::begin && c.mode == GL_TRIANGLE_FAN && ++fans == 2) {
                                        second_fan_normal = k - 1;
                                        break;
                                    }
                                }
                            }
                            return call == second_fan_normal && value < 2;
                        };
                        char what[160];
                        std::snprintf(what, sizeof what, "gluSphere(%g, %d, %d) normals %u orientation %u texture %d",
                                      radius, slices, stacks, normals, orientation, int(texture));
                        check_same(
                            what, [&] { gluSphere(q.glu, radius, slices, stacks); },
                            [&](glim::test::RecordingSink& s) { return gi::glu_sphere(s, q.glim, radius, slices, stacks); },
                            skip, totals);
                        if (second_fan_normal != SIZE_MAX) exemptions.measure(second_fan_normal);
                    }
            }
    report("gluSphere", totals);
    exemptions.report("gluSphere");
}

TEST_CASE("gluCylinder matches libGLU bit for bit")
{
    Totals totals;
    struct Shape {
        double base, top, height;
    };
    const Shape shapes[] = {{1, 1, 1}, {1, 0, 2}, {0, 1, 2}, {0.5, 0.25, 3}, {2, 3, 0}, {1.3, 0.7, 0.1}, {1e-3, 5, 7.5}};
    for (GLenum normals : all_normals)
        for (GLenum orientation : all_orientations)
            for (bool texture : {false, true}) {
                QuadricPair q(normals, orientation, texture);
                for (const Shape& sh : shapes)
                    for (int slices : tessellations)
                        for (int stacks : {1, 2, 3, 5, 13, 64}) {
                            char what[160];
                            std::snprintf(what, sizeof what, "gluCylinder(%g, %g, %g, %d, %d) normals %u orientation %u texture %d",
                                          sh.base, sh.top, sh.height, slices, stacks, normals, orientation, int(texture));
                            check_same(
                                what, [&] { gluCylinder(q.glu, sh.base, sh.top, sh.height, slices, stacks); },
                                [&](glim::test::RecordingSink& s) {
                                    return gi::glu_cylinder(s, q.glim, sh.base, sh.top, sh.height, slices, stacks);
                                },
                                totals);
                        }
            }
    report("gluCylinder", totals);
}

TEST_CASE("gluDisk and gluPartialDisk match libGLU bit for bit")
{
    Totals disk_totals, partial_totals;
    struct Ring {
        double inner, outer;
    };
    const Ring rings[] = {{0, 1}, {0.5, 1}, {0.25, 2.5}, {1, 1}, {0, 1e-3}, {3, 7.25}};
    const double sweeps[][2] = {{0, 360}, {0, 90}, {45, 180}, {-30, 270}, {10, -90}, {0, -360}, {90, -400},
                                {0, 400}, {-720, 45}, {30, 359.5}, {0, 0}, {12.5, 1}};
    for (GLenum normals : all_normals)
        for (GLenum orientation : all_orientations)
            for (bool texture : {false, true}) {
                QuadricPair q(normals, orientation, texture);
                for (const Ring& ring : rings)
                    for (int slices : few_tessellations)
                        for (int loops : {1, 2, 3, 5, 16}) {
                            char what[160];
                            std::snprintf(what, sizeof what, "gluDisk(%g, %g, %d, %d) normals %u orientation %u texture %d",
                                          ring.inner, ring.outer, slices, loops, normals, orientation, int(texture));
                            check_same(
                                what, [&] { gluDisk(q.glu, ring.inner, ring.outer, slices, loops); },
                                [&](glim::test::RecordingSink& s) {
                                    return gi::glu_disk(s, q.glim, ring.inner, ring.outer, slices, loops);
                                },
                                disk_totals);
                            for (const auto& sw : sweeps) {
                                std::snprintf(what, sizeof what,
                                              "gluPartialDisk(%g, %g, %d, %d, %g, %g) normals %u orientation %u texture %d",
                                              ring.inner, ring.outer, slices, loops, sw[0], sw[1], normals, orientation,
                                              int(texture));
                                check_same(
                                    what,
                                    [&] { gluPartialDisk(q.glu, ring.inner, ring.outer, slices, loops, sw[0], sw[1]); },
                                    [&](glim::test::RecordingSink& s) {
                                        return gi::glu_partial_disk(s, q.glim, ring.inner, ring.outer, slices, loops,
                                                                    sw[0], sw[1]);
                                    },
                                    partial_totals);
                            }
                        }
            }
    report("gluDisk", disk_totals);
    report("gluPartialDisk", partial_totals);
}

TEST_CASE("invalid quadric parameters raise GLU_INVALID_VALUE and draw nothing, as libGLU")
{
    Totals totals;
    QuadricPair q(GLU_SMOOTH, GLU_OUTSIDE, false);
    auto sphere = [&](double radius, int slices, int stacks) {
        check_same(
            "invalid gluSphere", [&] { gluSphere(q.glu, radius, slices, stacks); },
            [&](glim::test::RecordingSink& s) { return gi::glu_sphere(s, q.glim, radius, slices, stacks); }, totals);
    };
    sphere(-1, 8, 8);
    sphere(1, 1, 8);
    sphere(1, 8, 0);
    sphere(1, -3, 8);
    auto cylinder = [&](double base, double top, double height, int slices, int stacks) {
        check_same(
            "invalid gluCylinder", [&] { gluCylinder(q.glu, base, top, height, slices, stacks); },
            [&](glim::test::RecordingSink& s) { return gi::glu_cylinder(s, q.glim, base, top, height, slices, stacks); },
            totals);
    };
    cylinder(-1, 1, 1, 8, 1);
    cylinder(1, -1, 1, 8, 1);
    cylinder(1, 1, -1, 8, 1);
    cylinder(1, 1, 1, 1, 1);
    cylinder(1, 1, 1, 8, 0);
    cylinder(1, 1, 0, 8, 1); // zero slope length
    cylinder(0, 0, 0, 8, 1);
    auto disk = [&](double inner, double outer, int slices, int loops) {
        check_same(
            "invalid gluPartialDisk", [&] { gluPartialDisk(q.glu, inner, outer, slices, loops, 0, 90); },
            [&](glim::test::RecordingSink& s) { return gi::glu_partial_disk(s, q.glim, inner, outer, slices, loops, 0, 90); },
            totals);
    };
    disk(0, 0, 8, 1);
    disk(-0.5, 1, 8, 1);
    disk(2, 1, 8, 1);
    disk(0, 1, 1, 1);
    disk(0, 1, 8, 0);
    CHECK(totals.runs == 16);
    CHECK(totals.calls == 0);
}

TEST_CASE("quadric state setters reject unknown enums and keep the state, as libGLU")
{
    gi::QuadricState q;
    CHECK(gi::glu_quadric_normals(q, GLU_FILL) == gi::GluStatus::invalid_enum);
    CHECK(q.normals == GLU_SMOOTH);
    CHECK(gi::glu_quadric_orientation(q, GLU_SMOOTH) == gi::GluStatus::invalid_enum);
    CHECK(q.orientation == GLU_OUTSIDE);
    CHECK(gi::glu_quadric_draw_style(q, GLU_INSIDE) == gi::GluStatus::invalid_enum);
    CHECK(q.draw_style == GLU_FILL);

    // libGLU reports the same codes through its error callback.
    GLUquadric* glu = gluNewQuadric();
    gluQuadricCallback(glu, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&record_glu_error));
    last_glu_error = 0;
    gluQuadricNormals(glu, GLU_FILL);
    CHECK(last_glu_error == GLU_INVALID_ENUM);
    gluDeleteQuadric(glu);
}

TEST_CASE("draw styles other than GLU_FILL are reported unsupported after validation")
{
    for (GLenum style : {GLU_POINT, GLU_LINE, GLU_SILHOUETTE}) {
        gi::QuadricState q;
        REQUIRE(gi::glu_quadric_draw_style(q, style) == gi::GluStatus::ok);
        GlCallLog log;
        glim::test::RecordingSink sink(log);
        CHECK(gi::glu_sphere(sink, q, 1, 8, 8) == gi::GluStatus::unsupported_draw_style);
        CHECK(gi::glu_cylinder(sink, q, 1, 1, 1, 8, 1) == gi::GluStatus::unsupported_draw_style);
        CHECK(gi::glu_disk(sink, q, 0, 1, 8, 1) == gi::GluStatus::unsupported_draw_style);
        CHECK(gi::glu_sphere(sink, q, -1, 8, 8) == gi::GluStatus::invalid_value);
        CHECK(log.calls.empty());
    }
}

TEST_CASE("gluPerspective, gluLookAt and gluOrtho2D match libGLU bit for bit")
{
    Totals totals;
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> coord(-10.0, 10.0);
    std::uniform_real_distribution<double> fov(1.0, 179.0);
    std::uniform_real_distribution<double> positive(0.01, 100.0);
    for (int n = 0; n < 2000; ++n) {
        const double fovy = fov(rng), aspect = positive(rng), z_near = positive(rng) * 0.1, z_far = z_near + positive(rng);
        check_same(
            "gluPerspective", [&] { gluPerspective(fovy, aspect, z_near, z_far); },
            [&](glim::test::RecordingSink& s) {
                gi::glu_perspective(s, fovy, aspect, z_near, z_far);
                return gi::GluStatus::ok;
            },
            totals);
        double p[9];
        for (double& v : p) v = coord(rng);
        check_same(
            "gluLookAt", [&] { gluLookAt(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]); },
            [&](glim::test::RecordingSink& s) {
                gi::glu_look_at(s, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]);
                return gi::GluStatus::ok;
            },
            totals);
        check_same(
            "gluOrtho2D", [&] { gluOrtho2D(p[0], p[1], p[2], p[3]); },
            [&](glim::test::RecordingSink& s) {
                gi::glu_ortho_2d(s, p[0], p[1], p[2], p[3]);
                return gi::GluStatus::ok;
            },
            totals);
    }
    // Degenerate cases: libGLU emits nothing for these, or an unnormalised basis.
    const double degenerate[][4] = {{45, 1, 1, 1}, {0, 1, 1, 10}, {45, 0, 1, 10}, {360, 1, 1, 10}, {90, -1, -1, 1}};
    for (const auto& d : degenerate)
        check_same(
            "degenerate gluPerspective", [&] { gluPerspective(d[0], d[1], d[2], d[3]); },
            [&](glim::test::RecordingSink& s) {
                gi::glu_perspective(s, d[0], d[1], d[2], d[3]);
                return gi::GluStatus::ok;
            },
            totals);
    const double look[][9] = {{0, 0, 5, 0, 0, 5, 0, 1, 0}, {0, 0, 5, 0, 0, 0, 0, 0, 1}, {1, 2, 3, 4, 5, 6, 0, 0, 0}};
    for (const auto& p : look)
        check_same(
            "degenerate gluLookAt", [&] { gluLookAt(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]); },
            [&](glim::test::RecordingSink& s) {
                gi::glu_look_at(s, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]);
                return gi::GluStatus::ok;
            },
            totals);
    report("GLU matrices", totals);
}

TEST_CASE("GLU quadrics: winding agrees with the normals in every orientation, the sphere is watertight")
{
    for (GLenum normals : {GLU_FLAT, GLU_SMOOTH})
        for (GLenum orientation : all_orientations)
            for (bool texture : {false, true}) {
                gi::QuadricState q;
                REQUIRE(gi::glu_quadric_normals(q, normals) == gi::GluStatus::ok);
                REQUIRE(gi::glu_quadric_orientation(q, orientation) == gi::GluStatus::ok);
                q.texture = texture;
                struct Shape {
                    const char* name;
                    GlCallLog log;
                    bool closed;
                } shapes[] = {{"sphere", {}, true}, {"cylinder", {}, false}, {"cone", {}, false},
                              {"disk", {}, false},  {"annulus", {}, false},  {"partial disk", {}, false}};
                {
                    glim::test::RecordingSink s0(shapes[0].log), s1(shapes[1].log), s2(shapes[2].log),
                        s3(shapes[3].log), s4(shapes[4].log), s5(shapes[5].log);
                    gi::glu_sphere(s0, q, 1.25, 24, 12);
                    gi::glu_cylinder(s1, q, 1, 0.5, 2, 24, 4);
                    gi::glu_cylinder(s2, q, 1, 0, 2, 24, 4);
                    gi::glu_disk(s3, q, 0, 1, 24, 3);
                    gi::glu_disk(s4, q, 0.5, 1, 24, 3);
                    gi::glu_partial_disk(s5, q, 0.25, 1, 24, 3, 30, -200);
                }
                for (auto& sh : shapes) {
                    const auto facts = glim::test::mesh_facts(glim::test::assemble_triangles(sh.log));
                    INFO(sh.name << " normals " << normals << " orientation " << orientation << " texture " << texture);
                    CHECK(facts.triangles > 0);
                    CHECK(facts.against_normals == 0);
                    if (sh.closed) CHECK(facts.unmatched_edges == 0);
                }
            }
}

TEST_CASE("default quadrics match libGLU for every slices/stacks count from 2 to 64")
{
    // gluNewQuadric's defaults (smooth normals, outside, no texture): what
    // nearly every script draws, swept exhaustively.
    Totals sphere_totals, cylinder_totals, disk_totals;
    Exemptions exemptions;
    QuadricPair q(GLU_SMOOTH, GLU_OUTSIDE, false);
    for (int slices = 2; slices <= 64; ++slices)
        for (int stacks = 1; stacks <= 64; ++stacks) {
            auto no_skip = [](std::size_t, int) { return false; };
            // See the gluSphere test: one normal is undefined in libGLU when stacks > slices.
            std::size_t undefined_call = SIZE_MAX;
            auto skip = [&](std::size_t call, int value) {
                if (stacks <= slices) return false;
                if (undefined_call == SIZE_MAX) {
                    int fans = 0;
                    for (std::size_t k = 0; k < reference_log.calls.size() && undefined_call == SIZE_MAX; ++k)
                        if (reference_log.calls[k].kind == GlCall::Kind::begin && ++fans == 2) undefined_call = k - 1;
                }
                return call == undefined_call && value < 2;
            };
            check_same(
                "gluSphere sweep", [&] { gluSphere(q.glu, 1.0, slices, stacks); },
                [&](glim::test::RecordingSink& s) { return gi::glu_sphere(s, q.glim, 1.0, slices, stacks); }, skip,
                sphere_totals);
            if (undefined_call != SIZE_MAX) exemptions.measure(undefined_call);
            check_same(
                "gluCylinder sweep", [&] { gluCylinder(q.glu, 1.0, 0.5, 2.0, slices, stacks); },
                [&](glim::test::RecordingSink& s) { return gi::glu_cylinder(s, q.glim, 1.0, 0.5, 2.0, slices, stacks); },
                no_skip, cylinder_totals);
            if (stacks <= 16)
                check_same(
                    "gluDisk sweep", [&] { gluDisk(q.glu, 0.0, 1.0, slices, stacks); },
                    [&](glim::test::RecordingSink& s) { return gi::glu_disk(s, q.glim, 0.0, 1.0, slices, stacks); },
                    no_skip, disk_totals);
        }
    report("gluSphere 2..64", sphere_totals);
    exemptions.report("gluSphere 2..64");
    report("gluCylinder 2..64", cylinder_totals);
    report("gluDisk 2..64", disk_totals);
}
