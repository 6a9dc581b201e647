// GLU (matrix helpers and quadrics) and GLUT (window set-up, callbacks, solids).
// The geometry comes from glu_*/glut_* through a geometry::GlSink onto the gl::GlContext; GL
// errors raised inside it are reported at the GLU/GLUT call.
#include <string>

#include "interpreter/builtins.hpp"
#include "gl/gl_constants.hpp"
#include "gl/gl_sink_adapter.hpp"
#include "interpreter/run.hpp"
#include "geometry/glu_matrix.hpp"
#include "geometry/glu_quadric.hpp"
#include "geometry/glut_shapes.hpp"

namespace glim::interp {

namespace {

using Args = const Value*;
using Call = const BuiltinCall&;

constexpr std::size_t max_quadrics = 100'000;

void finish(Machine& m, Call c, const gl::GlContextSink& sink) {
    if (!sink.status()) m.gl_failed(sink.status(), c.name, c.range);
}

QuadricSlot& quadric(Machine& m, Call c, Value h) {
    if (h.u == 0 || h.u > m.quadrics.size())
        throw_error(c.args[0]->range, std::string(c.name) + ": not a GLUquadric made by gluNewQuadric");
    QuadricSlot& q = m.quadrics[h.u - 1];
    if (!q.alive) throw_error(c.args[0]->range, std::string(c.name) + ": the GLUquadric was deleted by gluDeleteQuadric");
    return q;
}

const char* glu_error_name(geometry::GluStatus s) {
    switch (s) {
        case geometry::GluStatus::invalid_enum: return "GLU_INVALID_ENUM";
        case geometry::GluStatus::invalid_value: return "GLU_INVALID_VALUE";
        default: return "GLU error";
    }
}

void check_glu(Machine& m, Call c, geometry::GluStatus s, const char* what) {
    if (s == geometry::GluStatus::ok) return;
    if (s == geometry::GluStatus::unsupported_draw_style) {
        m.glu_failed(std::string(c.name) + ": glim draws only filled quadrics (GLU_FILL); GLU_POINT, GLU_LINE and "
                                           "GLU_SILHOUETTE are not supported",
                     c.range);
        return;
    }
    m.glu_failed(std::string(glu_error_name(s)) + " in " + c.name + ": " + what, c.range);
}

// --- GLU matrices ---
Value perspective(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    double v[4] = {a[0].d, a[1].d, a[2].d, a[3].d};
    if (!check_finite(m, c, v, 4)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::glu_perspective(sink, a[0].d, a[1].d, a[2].d, a[3].d);
    finish(m, c, sink);
    return {};
}
Value look_at(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    double v[9];
    for (int i = 0; i < 9; ++i) v[i] = a[i].d;
    if (!check_finite(m, c, v, 9)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::glu_look_at(sink, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    finish(m, c, sink);
    return {};
}
Value ortho_2d(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    double v[4] = {a[0].d, a[1].d, a[2].d, a[3].d};
    if (!check_finite(m, c, v, 4)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::glu_ortho_2d(sink, v[0], v[1], v[2], v[3]);
    finish(m, c, sink);
    return {};
}

// --- GLU quadrics ---
Value new_quadric(Machine& m, Args, Call c) {
    if (m.quadrics.size() >= max_quadrics)
        throw_error(c.range, "too many GLUquadric objects (the limit is " + std::to_string(max_quadrics) + ")");
    m.quadrics.emplace_back();
    Value v{};
    v.u = static_cast<std::uint32_t>(m.quadrics.size());
    return v;
}
Value delete_quadric(Machine& m, Args a, Call c) {
    quadric(m, c, a[0]).alive = false;
    return {};
}
Value quadric_normals(Machine& m, Args a, Call c) {
    check_glu(m, c, geometry::glu_quadric_normals(quadric(m, c, a[0]).state, a[1].u), "normals must be GLU_NONE, GLU_FLAT or GLU_SMOOTH");
    return {};
}
Value quadric_orientation(Machine& m, Args a, Call c) {
    check_glu(m, c, geometry::glu_quadric_orientation(quadric(m, c, a[0]).state, a[1].u),
              "orientation must be GLU_OUTSIDE or GLU_INSIDE");
    return {};
}
Value quadric_draw_style(Machine& m, Args a, Call c) {
    check_glu(m, c, geometry::glu_quadric_draw_style(quadric(m, c, a[0]).state, a[1].u),
              "draw style must be GLU_FILL, GLU_LINE, GLU_POINT or GLU_SILHOUETTE");
    return {};
}
Value quadric_texture(Machine& m, Args a, Call c) {
    quadric(m, c, a[0]).state.texture = a[1].i != 0;
    return {};
}
Value sphere(Machine& m, Args a, Call c) {
    const geometry::QuadricState q = quadric(m, c, a[0]).state;
    m.set_call_position(c.loc);
    if (!check_finite(m, c, &a[1].d, 1)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_sphere(sink, q, a[1].d, a[2].i, a[3].i);
    finish(m, c, sink);
    check_glu(m, c, s, "radius must be >= 0 and slices >= 2, stacks >= 1");
    return {};
}
Value cylinder(Machine& m, Args a, Call c) {
    const geometry::QuadricState q = quadric(m, c, a[0]).state;
    m.set_call_position(c.loc);
    double v[3] = {a[1].d, a[2].d, a[3].d};
    if (!check_finite(m, c, v, 3)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_cylinder(sink, q, v[0], v[1], v[2], a[4].i, a[5].i);
    finish(m, c, sink);
    check_glu(m, c, s, "radii and height must be >= 0, slices >= 2 and stacks >= 1");
    return {};
}
Value disk(Machine& m, Args a, Call c) {
    const geometry::QuadricState q = quadric(m, c, a[0]).state;
    m.set_call_position(c.loc);
    double v[2] = {a[1].d, a[2].d};
    if (!check_finite(m, c, v, 2)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_disk(sink, q, v[0], v[1], a[3].i, a[4].i);
    finish(m, c, sink);
    check_glu(m, c, s, "radii must be >= 0 with inner <= outer, slices >= 2 and loops >= 1");
    return {};
}
Value partial_disk(Machine& m, Args a, Call c) {
    const geometry::QuadricState q = quadric(m, c, a[0]).state;
    m.set_call_position(c.loc);
    double v[4] = {a[1].d, a[2].d, a[5].d, a[6].d};
    if (!check_finite(m, c, v, 4)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_partial_disk(sink, q, v[0], v[1], a[3].i, a[4].i, v[2], v[3]);
    finish(m, c, sink);
    check_glu(m, c, s, "radii must be >= 0 with inner <= outer, slices >= 2 and loops >= 1");
    return {};
}

// --- GLUT program functions: accepted; only the window size and callbacks matter ---
Value nothing(Machine&, Args, Call) { return {}; }
Value init_window_size(Machine& m, Args a, Call c) {
    if (m.options.ignore_window_size) return {};
    m.set_call_position(c.loc);
    gl::GlStatus s = m.gl.set_window_size(a[0].i, a[1].i);
    if (!s) m.gl_failed(s, c.name, c.range);
    return {};
}
Value create_window(Machine&, Args, Call) { return make_int(1); }
Value display_func(Machine& m, Args, Call c) {
    m.display_callback = (*m.functions)[c.function_arg].get();
    return {};
}
Value reshape_func(Machine& m, Args, Call c) {
    m.reshape_callback = (*m.functions)[c.function_arg].get();
    return {};
}
Value main_loop(Machine& m, Args, Call c) {
    if (m.in_main_loop) throw_error(c.range, "glutMainLoop called again from inside its own callbacks");
    m.in_main_loop = true;
    // One frame: the reshape callback with the window size, then the display callback.
    if (m.reshape_callback) {
        Value args[2] = {make_int(m.gl.scene().width), make_int(m.gl.scene().height)};
        call_function(m, *m.reshape_callback, args, 2, c.range);
    }
    if (!m.display_callback)
        throw_error(c.range, "glutMainLoop without a display callback", "register one with glutDisplayFunc(display)");
    call_function(m, *m.display_callback, nullptr, 0, c.range);
    m.in_main_loop = false;
    // glutMainLoop never returns: whatever follows it in main() does not run.
    throw ProgramExit{};
}
Value exit_program(Machine&, Args, Call) { throw ProgramExit{}; }

// --- GLUT solids ---
/// freeglut draws from vertex arrays, which leave GL's current normal unchanged;
/// the immediate-mode stream sets it, so it is put back afterwards.
class SolidScope {
  public:
    SolidScope(Machine& m, Call c) : m_(m), c_(c), sink_(m.gl) {
        m.set_call_position(c.loc);
        int n = 0;
        m.gl.get_floats(gl::GL_CURRENT_NORMAL, normal_, n);
    }
    geometry::GlSink& sink() { return sink_; }
    void done() {
        finish(m_, c_, sink_);
        m_.gl.normal(normal_[0], normal_[1], normal_[2]);
    }

  private:
    Machine& m_;
    Call c_;
    gl::GlContextSink sink_;
    float normal_[16] = {0, 0, 1};
};

void check_glut(Machine& m, Call c, geometry::GlutStatus s) {
    if (s != geometry::GlutStatus::ok) m.glu_failed(std::string("invalid value in ") + c.name +
                                               ": counts must be positive and the shape at most 4194304 vertices",
                                           c.range);
}

Value solid_sphere(Machine& m, Args a, Call c) {
    SolidScope s(m, c);
    geometry::GlutStatus st = geometry::glut_solid_sphere(s.sink(), a[0].d, a[1].i, a[2].i);
    s.done();
    check_glut(m, c, st);
    return {};
}
Value solid_cone(Machine& m, Args a, Call c) {
    SolidScope s(m, c);
    geometry::GlutStatus st = geometry::glut_solid_cone(s.sink(), a[0].d, a[1].d, a[2].i, a[3].i);
    s.done();
    check_glut(m, c, st);
    return {};
}
Value solid_cylinder(Machine& m, Args a, Call c) {
    SolidScope s(m, c);
    geometry::GlutStatus st = geometry::glut_solid_cylinder(s.sink(), a[0].d, a[1].d, a[2].i, a[3].i);
    s.done();
    check_glut(m, c, st);
    return {};
}
Value solid_torus(Machine& m, Args a, Call c) {
    SolidScope s(m, c);
    geometry::GlutStatus st = geometry::glut_solid_torus(s.sink(), a[0].d, a[1].d, a[2].i, a[3].i);
    s.done();
    check_glut(m, c, st);
    return {};
}
Value solid_cube(Machine& m, Args a, Call c) {
    SolidScope s(m, c);
    geometry::glut_solid_cube(s.sink(), a[0].d);
    s.done();
    return {};
}
Value solid_teapot(Machine& m, Args a, Call c) {
    SolidScope s(m, c);
    geometry::glut_solid_teapot(s.sink(), m.teapot, a[0].d);
    s.done();
    return {};
}
template <void (*F)(geometry::GlSink&)>
Value solid_platonic(Machine& m, Args, Call c) {
    SolidScope s(m, c);
    F(s.sink());
    s.done();
    return {};
}

const BuiltinInfo table[] = {
    {"gluPerspective", 'v', "dddd", &perspective},
    {"gluLookAt", 'v', "ddddddddd", &look_at},
    {"gluOrtho2D", 'v', "dddd", &ortho_2d},
    {"gluNewQuadric", 'q', "", &new_quadric},
    {"gluDeleteQuadric", 'v', "q", &delete_quadric},
    {"gluQuadricNormals", 'v', "qe", &quadric_normals},
    {"gluQuadricOrientation", 'v', "qe", &quadric_orientation},
    {"gluQuadricDrawStyle", 'v', "qe", &quadric_draw_style},
    {"gluQuadricTexture", 'v', "qb", &quadric_texture},
    {"gluSphere", 'v', "qdii", &sphere},
    {"gluCylinder", 'v', "qdddii", &cylinder},
    {"gluDisk", 'v', "qddii", &disk},
    {"gluPartialDisk", 'v', "qddiidd", &partial_disk},
    {"glutInit", 'v', "Iv", &nothing},
    {"glutInitDisplayMode", 'v', "u", &nothing},
    {"glutInitWindowSize", 'v', "ii", &init_window_size},
    {"glutInitWindowPosition", 'v', "ii", &nothing},
    {"glutCreateWindow", 'i', "s", &create_window},
    {"glutDisplayFunc", 'v', "0", &display_func},
    {"glutReshapeFunc", 'v', "2", &reshape_func},
    {"glutIdleFunc", 'v', "0", &nothing},
    {"glutKeyboardFunc", 'v', "3", &nothing},
    {"glutMainLoop", 'v', "", &main_loop},
    {"glutSwapBuffers", 'v', "", &nothing},
    {"glutPostRedisplay", 'v', "", &nothing},
    {"exit", 'v', "i", &exit_program},
    {"glutSolidSphere", 'v', "dii", &solid_sphere},
    {"glutSolidCone", 'v', "ddii", &solid_cone},
    {"glutSolidCylinder", 'v', "ddii", &solid_cylinder},
    {"glutSolidTorus", 'v', "ddii", &solid_torus},
    {"glutSolidCube", 'v', "d", &solid_cube},
    {"glutSolidTeapot", 'v', "d", &solid_teapot},
    {"glutSolidTetrahedron", 'v', "", &solid_platonic<geometry::glut_solid_tetrahedron>},
    {"glutSolidOctahedron", 'v', "", &solid_platonic<geometry::glut_solid_octahedron>},
    {"glutSolidDodecahedron", 'v', "", &solid_platonic<geometry::glut_solid_dodecahedron>},
    {"glutSolidIcosahedron", 'v', "", &solid_platonic<geometry::glut_solid_icosahedron>},
};

}  // namespace

std::span<const BuiltinInfo> glu_glut_builtins() { return table; }

}  // namespace glim::interp
