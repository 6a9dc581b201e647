// glim's GLUT solids against freeglut 3.4 itself (Debian's libglut.so.3.12).
// freeglut draws its solids from client arrays; this executable defines the
// array entry points it calls (glEnableClientState, glVertexPointer,
// glNormalPointer, glTexCoordPointer, glDrawArrays, glDrawElements), which
// win over libGL's when the dynamic linker binds libglut, and expands every
// draw into the immediate-mode stream glim emits (begin; per element
// tex_coord, normal, vertex; end). No window or display is needed: the
// solids only check freeglut's "initialised" flag, which the test sets.
#include <GL/freeglut.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "geometry/glut_shapes.hpp"
#include "tests/gl_call_log.hpp"

using glim::test::GlCall;
using glim::test::GlCallLog;

namespace {

GlCallLog reference_log;
int unexpected_calls = 0;

struct ClientArray {
    bool enabled = false;
    int size = 0;
    const GLfloat* data = nullptr;
};
ClientArray vertex_array, normal_array, tex_coord_array;

ClientArray* array_for(GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: return &vertex_array;
    case GL_NORMAL_ARRAY: return &normal_array;
    case GL_TEXTURE_COORD_ARRAY: return &tex_coord_array;
    default: return nullptr;
    }
}

void set_pointer(ClientArray& a, GLint size, GLenum type, GLsizei stride, const void* p)
{
    // freeglut's arrays are tightly packed floats; anything else would need
    // a different expansion, so it fails the comparison.
    if (type != GL_FLOAT || stride != 0) ++unexpected_calls;
    a.size = size;
    a.data = static_cast<const GLfloat*>(p);
}

void emit_element(GLint i)
{
    if (tex_coord_array.enabled) {
        const GLfloat* t = tex_coord_array.data + 2 * i;
        reference_log.floats(GlCall::Kind::tex_coord, {t[0], t[1]});
    }
    if (normal_array.enabled) {
        const GLfloat* n = normal_array.data + 3 * i;
        reference_log.floats(GlCall::Kind::normal, {n[0], n[1], n[2]});
    }
    if (!vertex_array.enabled) {
        ++unexpected_calls;
        return;
    }
    const GLfloat* v = vertex_array.data + 3 * i;
    reference_log.floats(GlCall::Kind::vertex, {v[0], v[1], v[2]});
}

} // namespace

extern "C" {
// freeglut's global state (fg_internal.h, SFG_State): `Initialised` is the
// GLboolean at byte offset 0x1c in freeglut 3.4 on x86-64 (four ints and two
// GLboolean-padded XYUse pairs before it); glutSolidSphere tests exactly that
// byte (see `objdump -d libglut.so.3.12`, glutSolidSphere).
extern unsigned char fgState[];

void glEnableClientState(GLenum cap)
{
    if (ClientArray* a = array_for(cap)) a->enabled = true;
    else ++unexpected_calls;
}
void glDisableClientState(GLenum cap)
{
    if (ClientArray* a = array_for(cap)) a->enabled = false;
    else ++unexpected_calls;
}
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* p)
{
    if (size != 3) ++unexpected_calls;
    set_pointer(vertex_array, size, type, stride, p);
}
void glNormalPointer(GLenum type, GLsizei stride, const void* p) { set_pointer(normal_array, 3, type, stride, p); }
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p)
{
    if (size != 2) ++unexpected_calls;
    set_pointer(tex_coord_array, size, type, stride, p);
}
void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    reference_log.begin(mode);
    for (GLint i = first; i < first + count; ++i) emit_element(i);
    reference_log.end();
}
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices)
{
    if (type != GL_UNSIGNED_SHORT) {
        ++unexpected_calls;
        return;
    }
    const auto* idx = static_cast<const GLushort*>(indices);
    reference_log.begin(mode);
    for (GLsizei k = 0; k < count; ++k) emit_element(idx[k]);
    reference_log.end();
}
// Immediate-mode entry points libglut imports: its solids must not use them.
void glBegin(GLenum) { ++unexpected_calls; }
void glEnd(void) { ++unexpected_calls; }
}

namespace {

namespace gi = glim::geometry;

void initialise_freeglut_flag()
{
    static bool done = false;
    if (done) return;
    REQUIRE(fgState[0x1c] == 0); // not initialised: the offset points at a false flag
    fgState[0x1c] = 1;
    done = true;
}

struct Totals {
    std::size_t runs = 0;
    std::size_t calls = 0;
    std::size_t values = 0;
    std::uint64_t max_ulp = 0;
};

template <class Ref, class Ours>
void check_same(const char* what, Ref reference, Ours ours, Totals& totals)
{
    initialise_freeglut_flag();
    reference_log.clear();
    unexpected_calls = 0;
    reference();
    static GlCallLog our_log;
    our_log.clear();
    glim::test::RecordingSink sink(our_log);
    ours(sink);

    INFO(what);
    CHECK(unexpected_calls == 0);
    const auto cmp = glim::test::compare_logs(reference_log, our_log);
    INFO(cmp.first_difference);
    CHECK(cmp.structure_equal);
    CHECK(cmp.values_differing == 0);
    ++totals.runs;
    totals.calls += cmp.calls_compared;
    totals.values += cmp.values_compared;
    totals.max_ulp = std::max(totals.max_ulp, cmp.max_ulp);
}

void report(const char* name, const Totals& t)
{
    std::printf("%-20s %5zu runs, %9zu calls, %10zu values compared, max difference %llu ulp\n", name, t.runs,
                t.calls, t.values, static_cast<unsigned long long>(t.max_ulp));
}

bool has_nan(const GlCallLog& log)
{
    for (const auto& c : log.calls)
        for (int k = 0; k < c.count; ++k)
            if (std::isnan(c.values[k])) return true;
    return false;
}

const int counts[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 15, 16, 17, 24, 31, 32, 48, 64, 100};

} // namespace

TEST_CASE("the interposed array entry points receive freeglut's draws")
{
    initialise_freeglut_flag();
    reference_log.clear();
    glutSolidCube(1.0);
    // 6 quads as 12 triangles in one glDrawElements call.
    REQUIRE(reference_log.calls.size() == 2 + 36 * 2);
}

TEST_CASE("glutSolidSphere matches freeglut bit for bit")
{
    Totals totals;
    const double radii[] = {1.0, 0.5, 2.75, 1e-3, 0.0, -1.0, 1.0 / 3.0};
    int r = 0;
    for (int slices : counts)
        for (int stacks : {0, 1, 2, 3, 4, 5, 7, 8, 16, 17, 32, 64}) {
            const double radius = radii[r++ % std::size(radii)];
            char what[96];
            std::snprintf(what, sizeof what, "glutSolidSphere(%g, %d, %d)", radius, slices, stacks);
            check_same(
                what, [&] { glutSolidSphere(radius, slices, stacks); },
                [&](glim::test::RecordingSink& s) { CHECK(gi::glut_solid_sphere(s, radius, slices, stacks) == gi::GlutStatus::ok); },
                totals);
        }
    // Over 65535 vertices: freeglut's 16-bit indices wrap, and glim's with them.
    check_same(
        "glutSolidSphere(1, 300, 300)", [&] { glutSolidSphere(1, 300, 300); },
        [&](glim::test::RecordingSink& s) { gi::glut_solid_sphere(s, 1, 300, 300); }, totals);
    report("glutSolidSphere", totals);
}

TEST_CASE("glutSolidCone and glutSolidCylinder match freeglut bit for bit")
{
    Totals cone_totals, cylinder_totals;
    // (0, 0) is left out: freeglut's cone normal is then 0/0 (NaN), see below.
    const double shapes[][2] = {{1, 2}, {0.5, 0.5}, {2, 0.25}, {1, 0}, {0, 1}, {1.7, 3.3}, {-1, 1}};
    for (const auto& sh : shapes)
        for (int slices : counts)
            for (int stacks : {0, 1, 2, 3, 5, 8, 16, 33}) {
                char what[96];
                std::snprintf(what, sizeof what, "glutSolidCone(%g, %g, %d, %d)", sh[0], sh[1], slices, stacks);
                check_same(
                    what, [&] { glutSolidCone(sh[0], sh[1], slices, stacks); },
                    [&](glim::test::RecordingSink& s) { gi::glut_solid_cone(s, sh[0], sh[1], slices, stacks); },
                    cone_totals);
                std::snprintf(what, sizeof what, "glutSolidCylinder(%g, %g, %d, %d)", sh[0], sh[1], slices, stacks);
                check_same(
                    what, [&] { glutSolidCylinder(sh[0], sh[1], slices, stacks); },
                    [&](glim::test::RecordingSink& s) { gi::glut_solid_cylinder(s, sh[0], sh[1], slices, stacks); },
                    cylinder_totals);
            }
    report("glutSolidCone", cone_totals);
    report("glutSolidCylinder", cylinder_totals);
}

TEST_CASE("a zero-size cone gets zero normals where freeglut computes 0/0")
{
    reference_log.clear();
    initialise_freeglut_flag();
    glutSolidCone(0, 0, 8, 2);
    CHECK(has_nan(reference_log));
    GlCallLog ours;
    glim::test::RecordingSink sink(ours);
    gi::glut_solid_cone(sink, 0, 0, 8, 2);
    CHECK_FALSE(has_nan(ours));
    CHECK(ours.calls.size() == reference_log.calls.size());
}

TEST_CASE("glutSolidTorus matches freeglut bit for bit")
{
    Totals totals;
    const double radii[][2] = {{0.25, 1}, {0.5, 0.5}, {1, 0.25}, {0.1, 3}, {0, 1}};
    for (const auto& rr : radii)
        for (int sides : {0, 1, 2, 3, 4, 5, 8, 12, 16, 31, 64})
            for (int rings : {1, 2, 3, 4, 7, 8, 16, 30, 64}) {
                char what[96];
                std::snprintf(what, sizeof what, "glutSolidTorus(%g, %g, %d, %d)", rr[0], rr[1], sides, rings);
                check_same(
                    what, [&] { glutSolidTorus(rr[0], rr[1], sides, rings); },
                    [&](glim::test::RecordingSink& s) { gi::glut_solid_torus(s, rr[0], rr[1], sides, rings); },
                    totals);
            }
    report("glutSolidTorus", totals);
}

TEST_CASE("glutSolidCube and the Platonic solids match freeglut bit for bit")
{
    Totals totals;
    for (double size : {1.0, 0.5, 2.25, 1.0 / 3.0, 0.0, -1.5})
        check_same(
            "glutSolidCube", [&] { glutSolidCube(size); },
            [&](glim::test::RecordingSink& s) { gi::glut_solid_cube(s, size); }, totals);
    check_same("glutSolidTetrahedron", [] { glutSolidTetrahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_solid_tetrahedron(s); }, totals);
    check_same("glutSolidOctahedron", [] { glutSolidOctahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_solid_octahedron(s); }, totals);
    check_same("glutSolidDodecahedron", [] { glutSolidDodecahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_solid_dodecahedron(s); }, totals);
    check_same("glutSolidIcosahedron", [] { glutSolidIcosahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_solid_icosahedron(s); }, totals);
    report("cube and polyhedra", totals);
}

TEST_CASE("glutSolidTeapot matches freeglut bit for bit, including its normal cache")
{
    // freeglut computes the teapot normals at the process's first call, from
    // that call's size; this test case is the only one drawing teapots, and
    // one glim cache follows the same history.
    Totals totals;
    gi::GlutTeapotCache cache;
    for (double size : {1.0, 0.5, 2.0, 1.0, 0.75, 3.3, 1e-2}) {
        char what[64];
        std::snprintf(what, sizeof what, "glutSolidTeapot(%g)", size);
        check_same(
            what, [&] { glutSolidTeapot(size); },
            [&](glim::test::RecordingSink& s) { gi::glut_solid_teapot(s, cache, size); }, totals);
        CHECK_FALSE(has_nan(reference_log));
    }
    // 32 patches x 7 x 7 cells x 2 triangles, each vertex with texture
    // coordinate, normal and position.
    CHECK(reference_log.calls.size() == 2 + 32 * 7 * 7 * 2 * 3 * 3);
    report("glutSolidTeapot", totals);
}

TEST_CASE("the wire sphere, cone, cylinder and torus match freeglut bit for bit")
{
    Totals sphere_totals, cone_totals, cylinder_totals, torus_totals;
    const double radii[] = {1.0, 0.5, 2.75, 1e-3, 0.0, -1.0, 1.0 / 3.0};
    int r = 0;
    for (int slices : counts)
        for (int stacks : {0, 1, 2, 3, 4, 5, 7, 8, 16, 17, 32, 64}) {
            const double radius = radii[r++ % std::size(radii)];
            char what[96];
            std::snprintf(what, sizeof what, "glutWireSphere(%g, %d, %d)", radius, slices, stacks);
            check_same(
                what, [&] { glutWireSphere(radius, slices, stacks); },
                [&](glim::test::RecordingSink& s) { CHECK(gi::glut_wire_sphere(s, radius, slices, stacks) == gi::GlutStatus::ok); },
                sphere_totals);
        }
    const double shapes[][2] = {{1, 2}, {0.5, 0.5}, {2, 0.25}, {1, 0}, {0, 1}, {1.7, 3.3}, {-1, 1}};
    for (const auto& sh : shapes)
        for (int slices : counts)
            for (int stacks : {0, 1, 2, 3, 5, 8, 16, 33}) {
                char what[96];
                std::snprintf(what, sizeof what, "glutWireCone(%g, %g, %d, %d)", sh[0], sh[1], slices, stacks);
                check_same(
                    what, [&] { glutWireCone(sh[0], sh[1], slices, stacks); },
                    [&](glim::test::RecordingSink& s) { gi::glut_wire_cone(s, sh[0], sh[1], slices, stacks); },
                    cone_totals);
                std::snprintf(what, sizeof what, "glutWireCylinder(%g, %g, %d, %d)", sh[0], sh[1], slices, stacks);
                check_same(
                    what, [&] { glutWireCylinder(sh[0], sh[1], slices, stacks); },
                    [&](glim::test::RecordingSink& s) { gi::glut_wire_cylinder(s, sh[0], sh[1], slices, stacks); },
                    cylinder_totals);
            }
    const double tori[][2] = {{0.25, 1}, {0.5, 0.5}, {1, 0.25}, {0.1, 3}, {0, 1}};
    for (const auto& rr : tori)
        for (int sides : {0, 1, 2, 3, 4, 5, 8, 12, 16, 31, 64})
            for (int rings : {1, 2, 3, 4, 7, 8, 16, 30, 64}) {
                char what[96];
                std::snprintf(what, sizeof what, "glutWireTorus(%g, %g, %d, %d)", rr[0], rr[1], sides, rings);
                check_same(
                    what, [&] { glutWireTorus(rr[0], rr[1], sides, rings); },
                    [&](glim::test::RecordingSink& s) { gi::glut_wire_torus(s, rr[0], rr[1], sides, rings); },
                    torus_totals);
            }
    // Over 65535 vertices: the 16-bit indices wrap in the wire shapes too.
    check_same(
        "glutWireSphere(1, 300, 300)", [&] { glutWireSphere(1, 300, 300); },
        [&](glim::test::RecordingSink& s) { gi::glut_wire_sphere(s, 1, 300, 300); }, sphere_totals);
    check_same(
        "glutWireTorus(0.2, 1, 300, 300)", [&] { glutWireTorus(0.2, 1, 300, 300); },
        [&](glim::test::RecordingSink& s) { gi::glut_wire_torus(s, 0.2, 1, 300, 300); }, torus_totals);
    // A sphere of 4 slices and 3 stacks: 4 meridian strips of 4 vertices, then
    // 2 ring loops of 4 (begin and end around each).
    check_same(
        "glutWireSphere(1, 4, 3)", [] { glutWireSphere(1, 4, 3); },
        [](glim::test::RecordingSink& s) { gi::glut_wire_sphere(s, 1, 4, 3); }, sphere_totals);
    CHECK(reference_log.calls.size() == 4 * (2 + 4 * 2) + 2 * (2 + 4 * 2));
    REQUIRE_FALSE(reference_log.calls.empty());
    CHECK(reference_log.calls.front().kind == GlCall::Kind::begin);
    report("glutWireSphere", sphere_totals);
    report("glutWireCone", cone_totals);
    report("glutWireCylinder", cylinder_totals);
    report("glutWireTorus", torus_totals);
}

TEST_CASE("the wire cube and polyhedra, the rhombic dodecahedron and the sponge match freeglut bit for bit")
{
    Totals totals;
    for (double size : {1.0, 0.5, 2.25, 1.0 / 3.0, 0.0, -1.5})
        check_same(
            "glutWireCube", [&] { glutWireCube(size); },
            [&](glim::test::RecordingSink& s) { gi::glut_wire_cube(s, size); }, totals);
    // One loop per face: 6 x (begin, 4 x (normal, vertex), end).
    CHECK(reference_log.calls.size() == 6 * (2 + 4 * 2));
    check_same("glutWireTetrahedron", [] { glutWireTetrahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_wire_tetrahedron(s); }, totals);
    check_same("glutWireOctahedron", [] { glutWireOctahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_wire_octahedron(s); }, totals);
    check_same("glutWireDodecahedron", [] { glutWireDodecahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_wire_dodecahedron(s); }, totals);
    check_same("glutWireIcosahedron", [] { glutWireIcosahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_wire_icosahedron(s); }, totals);
    check_same("glutSolidRhombicDodecahedron", [] { glutSolidRhombicDodecahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_solid_rhombic_dodecahedron(s); }, totals);
    check_same("glutWireRhombicDodecahedron", [] { glutWireRhombicDodecahedron(); },
               [](glim::test::RecordingSink& s) { gi::glut_wire_rhombic_dodecahedron(s); }, totals);
    double offsets[][3] = {{0, 0, 0}, {0.25, -1.5, 3.0}, {1.0 / 3.0, 0.1, -0.7}};
    for (auto& offset : offsets)
        for (int levels : {-1, 0, 1, 2, 3, 5})
            for (double scale : {1.0, 0.3, 2.5}) {
                char what[96];
                std::snprintf(what, sizeof what, "Sierpinski sponge (%d, {%g, %g, %g}, %g)", levels, offset[0],
                              offset[1], offset[2], scale);
                check_same(
                    what, [&] { glutSolidSierpinskiSponge(levels, offset, scale); },
                    [&](glim::test::RecordingSink& s) {
                        CHECK(gi::glut_solid_sierpinski_sponge(s, levels, offset, scale) == gi::GlutStatus::ok);
                    },
                    totals);
                check_same(
                    what, [&] { glutWireSierpinskiSponge(levels, offset, scale); },
                    [&](glim::test::RecordingSink& s) {
                        CHECK(gi::glut_wire_sierpinski_sponge(s, levels, offset, scale) == gi::GlutStatus::ok);
                    },
                    totals);
            }
    // 4^5 tetrahedra x 4 faces, each a loop of 3.
    CHECK(reference_log.calls.size() == 1024 * 4 * (2 + 3 * 2));
    report("wire polyhedra", totals);
}

TEST_CASE("glutWireTeapot matches freeglut bit for bit, including its own normal cache")
{
    // freeglut's wire teapot keeps normals apart from the solid one's, from
    // its first call's size; only this test case draws wire teapots.
    Totals totals;
    gi::GlutTeapotCache cache;
    for (double size : {0.75, 1.0, 0.5, 2.0, 0.75, 3.3, 1e-2}) {
        char what[64];
        std::snprintf(what, sizeof what, "glutWireTeapot(%g)", size);
        check_same(
            what, [&] { glutWireTeapot(size); },
            [&](glim::test::RecordingSink& s) { gi::glut_wire_teapot(s, cache, size); }, totals);
        CHECK_FALSE(has_nan(reference_log));
    }
    CHECK_FALSE(cache.has_normals);
    // 32 patches x 2 directions x 10 strips of 10 vertices (normal, vertex).
    CHECK(reference_log.calls.size() == 32 * 2 * 10 * (2 + 10 * 2));
    report("glutWireTeapot", totals);
}

TEST_CASE("counts freeglut cannot handle are refused")
{
    GlCallLog log;
    glim::test::RecordingSink sink(log);
    CHECK(gi::glut_solid_sphere(sink, 1, -4, 8) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_solid_cone(sink, 1, 1, -4, 8) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_solid_cylinder(sink, 1, 1, -4, 8) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_solid_sphere(sink, 1, 1 << 20, 1 << 20) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_solid_torus(sink, 1, 2, 1 << 16, 1 << 16) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_wire_sphere(sink, 1, -4, 8) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_wire_cone(sink, 1, 1, -4, 8) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_wire_cylinder(sink, 1, 1, -4, 8) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_wire_torus(sink, 1, 2, 1 << 16, 1 << 16) == gi::GlutStatus::invalid_value);
    const double origin[3] = {0, 0, 0};
    CHECK(gi::glut_wire_sierpinski_sponge(sink, 10, origin, 1) == gi::GlutStatus::invalid_value);
    CHECK(gi::glut_solid_sierpinski_sponge(sink, 1000, origin, 1) == gi::GlutStatus::invalid_value);
    CHECK(log.calls.empty());
    // Counts freeglut ignores draw nothing and are not errors.
    CHECK(gi::glut_solid_sphere(sink, 1, 8, 1) == gi::GlutStatus::ok);
    CHECK(gi::glut_solid_torus(sink, 1, 2, -3, 8) == gi::GlutStatus::ok);
    CHECK(log.calls.empty());
}

TEST_CASE("GLUT solids: winding agrees with the normals, closed solids are watertight")
{
    enum class Expect { closed, open_apex, clockwise };
    struct Case {
        const char* name;
        void (*draw)(glim::geometry::GlSink&);
        Expect expect;
    };
    static gi::GlutTeapotCache teapot_cache;
    const Case cases[] = {
        {"sphere", [](gi::GlSink& s) { gi::glut_solid_sphere(s, 1.5, 24, 12); }, Expect::closed},
        {"cone", [](gi::GlSink& s) { gi::glut_solid_cone(s, 1, 2, 24, 5); }, Expect::open_apex},
        {"cylinder", [](gi::GlSink& s) { gi::glut_solid_cylinder(s, 1, 2, 24, 5); }, Expect::closed},
        {"torus", [](gi::GlSink& s) { gi::glut_solid_torus(s, 0.3, 1, 12, 24); }, Expect::closed},
        {"cube", [](gi::GlSink& s) { gi::glut_solid_cube(s, 2); }, Expect::closed},
        {"tetrahedron", [](gi::GlSink& s) { gi::glut_solid_tetrahedron(s); }, Expect::closed},
        {"octahedron", [](gi::GlSink& s) { gi::glut_solid_octahedron(s); }, Expect::closed},
        {"dodecahedron", [](gi::GlSink& s) { gi::glut_solid_dodecahedron(s); }, Expect::closed},
        {"icosahedron", [](gi::GlSink& s) { gi::glut_solid_icosahedron(s); }, Expect::closed},
        {"rhombic dodecahedron", [](gi::GlSink& s) { gi::glut_solid_rhombic_dodecahedron(s); }, Expect::closed},
        {"teapot", [](gi::GlSink& s) { gi::glut_solid_teapot(s, teapot_cache, 1); }, Expect::clockwise},
    };
    for (const Case& c : cases) {
        GlCallLog log;
        glim::test::RecordingSink sink(log);
        c.draw(sink);
        const auto facts = glim::test::mesh_facts(glim::test::assemble_triangles(log));
        std::printf("%-13s %5zu triangles, %4zu wound against their normal, %4zu unmatched edges (max %.3g from the axis)\n",
                    c.name, facts.triangles, facts.against_normals, facts.unmatched_edges,
                    facts.max_unmatched_axis_distance);
        INFO(c.name);
        CHECK(facts.triangles > 0);
        switch (c.expect) {
        case Expect::closed:
            CHECK(facts.against_normals == 0);
            CHECK(facts.unmatched_edges == 0);
            break;
        case Expect::open_apex:
            // freeglut steps the cone's radius down by accumulating a float
            // decrement, which leaves the top ring a few 1e-8 wide: a pinhole.
            CHECK(facts.against_normals == 0);
            CHECK(facts.max_unmatched_axis_distance < 1e-6f);
            break;
        case Expect::clockwise:
            // As in the original GLUT, the teapot's triangles wind clockwise
            // around its (outward) normals; programs that cull back faces draw
            // it with glFrontFace(GL_CW). Its patches do not close up exactly.
            CHECK(facts.against_normals > facts.triangles * 99 / 100);
            break;
        }
    }
}

TEST_CASE("glutSolidSphere and glutSolidTorus match freeglut for every count from 2 to 64")
{
    Totals sphere_totals, torus_totals;
    for (int a = 2; a <= 64; ++a)
        for (int b = 2; b <= 64; ++b) {
            check_same(
                "glutSolidSphere sweep", [&] { glutSolidSphere(1.0, a, b); },
                [&](glim::test::RecordingSink& s) { gi::glut_solid_sphere(s, 1.0, a, b); }, sphere_totals);
            check_same(
                "glutSolidTorus sweep", [&] { glutSolidTorus(0.25, 1.0, a, b); },
                [&](glim::test::RecordingSink& s) { gi::glut_solid_torus(s, 0.25, 1.0, a, b); }, torus_totals);
        }
    report("glutSolidSphere 2..64", sphere_totals);
    report("glutSolidTorus 2..64", torus_totals);
}
