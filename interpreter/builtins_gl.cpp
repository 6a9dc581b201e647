// The GL 1.x entry points: each converts its arguments as GL specifies for its
// type suffix and forwards to gl::GlContext, reporting GL errors at the call.
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "interpreter/builtins.hpp"
#include "gl/gl_constants.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

inline bool finite(Machine& m, Call c, std::initializer_list<double> v) {
    return check_finite(m, c, v.begin(), static_cast<int>(v.size()));
}

inline float ubyte_to_float(std::uint32_t u) { return static_cast<float>(u & 0xFFu) / 255.0f; }

bool is_light_color(GLenum pname) {
    return pname == gl::GL_AMBIENT || pname == gl::GL_DIFFUSE || pname == gl::GL_SPECULAR;
}
bool is_material_color(GLenum pname) {
    return is_light_color(pname) || pname == gl::GL_EMISSION || pname == gl::GL_AMBIENT_AND_DIFFUSE;
}

/// Values for a glLight/glMaterial/glLightModel vector form: `count` from GL's table, or
/// one dummy value for a name GL does not know (gl::GlContext then raises GL_INVALID_ENUM).
int vector_count(int count) { return count > 0 ? count : 1; }

Value enable(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.enable(a[0].u, true)); return {}; }
Value disable(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.enable(a[0].u, false)); return {}; }
Value is_enabled(Machine& m, Args a, Call c) {
    at(m, c);
    bool on = false;
    check(m, c, m.gl.is_enabled(a[0].u, on));
    return make_int(on ? 1 : 0);
}
Value shade_model(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.shade_model(a[0].u)); return {}; }

// The integer vector forms of glLight and glMaterial (thunk::param_f, param_i and
// param_fv are the others): colour parameters map their integers onto [-1, 1].
template <ParamSetter set, int (*value_count)(GLenum), bool (*is_color)(GLenum)>
Value param_iv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = vector_count(value_count(a[1].u));
    std::int32_t iv[4];
    read_ints(m, c, 2, a[2].p, n, iv);
    float v[4];
    const bool color = is_color(a[1].u);
    for (int i = 0; i < n; ++i) v[i] = color ? int_to_float(iv[i]) : static_cast<float>(iv[i]);
    check(m, c, (m.gl.*set)(a[0].u, a[1].u, v, n));
    return {};
}

Value light_f(Machine& m, Args a, Call c) { return param_f<&gl::GlContext::light>(m, a, c); }
Value light_i(Machine& m, Args a, Call c) { return param_i<&gl::GlContext::light>(m, a, c); }
Value light_fv(Machine& m, Args a, Call c) { return param_fv<&gl::GlContext::light, gl::GlContext::light_value_count>(m, a, c); }
Value light_iv(Machine& m, Args a, Call c) {
    return param_iv<&gl::GlContext::light, gl::GlContext::light_value_count, is_light_color>(m, a, c);
}

Value light_model_f(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.light_model(a[0].u, &a[1].f, 1));
    return {};
}
Value light_model_i(Machine& m, Args a, Call c) {
    at(m, c);
    const float v = static_cast<float>(a[1].i);
    check(m, c, m.gl.light_model(a[0].u, &v, 1));
    return {};
}
Value light_model_fv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = vector_count(gl::GlContext::light_model_value_count(a[0].u));
    float v[4];
    read_floats(m, c, 1, a[1].p, n, v);
    check(m, c, m.gl.light_model(a[0].u, v, n));
    return {};
}
Value light_model_iv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = vector_count(gl::GlContext::light_model_value_count(a[0].u));
    std::int32_t iv[4];
    read_ints(m, c, 1, a[1].p, n, iv);
    float v[4];
    const bool color = a[0].u == gl::GL_LIGHT_MODEL_AMBIENT;
    for (int i = 0; i < n; ++i) v[i] = color ? int_to_float(iv[i]) : static_cast<float>(iv[i]);
    check(m, c, m.gl.light_model(a[0].u, v, n));
    return {};
}

Value material_f(Machine& m, Args a, Call c) { return param_f<&gl::GlContext::material>(m, a, c); }
Value material_i(Machine& m, Args a, Call c) { return param_i<&gl::GlContext::material>(m, a, c); }
Value material_fv(Machine& m, Args a, Call c) {
    return param_fv<&gl::GlContext::material, gl::GlContext::material_value_count>(m, a, c);
}
Value material_iv(Machine& m, Args a, Call c) {
    return param_iv<&gl::GlContext::material, gl::GlContext::material_value_count, is_material_color>(m, a, c);
}
Value color_material(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.color_material(a[0].u, a[1].u)); return {}; }

// --- current attributes and vertices (the hot path) ---
Value color4(Machine& m, Call c, float r, float g, float b, float al) {
    at(m, c);
    check(m, c, m.gl.color(r, g, b, al));
    return {};
}
Value color3f(Machine& m, Args a, Call c) { return color4(m, c, a[0].f, a[1].f, a[2].f, 1.0f); }
Value color4f(Machine& m, Args a, Call c) { return color4(m, c, a[0].f, a[1].f, a[2].f, a[3].f); }
Value color3d(Machine& m, Args a, Call c) {
    return color4(m, c, static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d), 1.0f);
}
Value color4d(Machine& m, Args a, Call c) {
    return color4(m, c, static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d),
                  static_cast<float>(a[3].d));
}
Value color3ub(Machine& m, Args a, Call c) {
    return color4(m, c, ubyte_to_float(a[0].u), ubyte_to_float(a[1].u), ubyte_to_float(a[2].u), 1.0f);
}
Value color4ub(Machine& m, Args a, Call c) {
    return color4(m, c, ubyte_to_float(a[0].u), ubyte_to_float(a[1].u), ubyte_to_float(a[2].u), ubyte_to_float(a[3].u));
}
Value color3i(Machine& m, Args a, Call c) {
    return color4(m, c, int_to_float(a[0].i), int_to_float(a[1].i), int_to_float(a[2].i), 1.0f);
}
Value color4i(Machine& m, Args a, Call c) {
    return color4(m, c, int_to_float(a[0].i), int_to_float(a[1].i), int_to_float(a[2].i), int_to_float(a[3].i));
}
template <int N>
Value color_fv(Machine& m, Args a, Call c) {
    float v[4] = {0, 0, 0, 1};
    read_floats(m, c, 0, a[0].p, N, v);
    return color4(m, c, v[0], v[1], v[2], v[3]);
}
template <int N>
Value color_dv(Machine& m, Args a, Call c) {
    double v[4] = {0, 0, 0, 1};
    read_doubles(m, c, 0, a[0].p, N, v);
    return color4(m, c, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                  static_cast<float>(v[3]));
}
template <int N>
Value color_ubv(Machine& m, Args a, Call c) {
    std::uint8_t v[4] = {0, 0, 0, 255};
    read_ubytes(m, c, 0, a[0].p, N, v);
    return color4(m, c, ubyte_to_float(v[0]), ubyte_to_float(v[1]), ubyte_to_float(v[2]), ubyte_to_float(v[3]));
}

Value normal3(Machine& m, Call c, float x, float y, float z) {
    at(m, c);
    check(m, c, m.gl.normal(x, y, z));
    return {};
}
Value normal3f(Machine& m, Args a, Call c) { return normal3(m, c, a[0].f, a[1].f, a[2].f); }
Value normal3d(Machine& m, Args a, Call c) {
    return normal3(m, c, static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d));
}
Value normal3i(Machine& m, Args a, Call c) {
    return normal3(m, c, int_to_float(a[0].i), int_to_float(a[1].i), int_to_float(a[2].i));
}
Value normal3fv(Machine& m, Args a, Call c) {
    float v[3];
    read_floats(m, c, 0, a[0].p, 3, v);
    return normal3(m, c, v[0], v[1], v[2]);
}
Value normal3dv(Machine& m, Args a, Call c) {
    double v[3];
    read_doubles(m, c, 0, a[0].p, 3, v);
    return normal3(m, c, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

Value vertex4(Machine& m, Call c, float x, float y, float z, float w) {
    at(m, c);
    check(m, c, m.gl.vertex(x, y, z, w));
    return {};
}
Value vertex2f(Machine& m, Args a, Call c) { return vertex4(m, c, a[0].f, a[1].f, 0.0f, 1.0f); }
Value vertex3f(Machine& m, Args a, Call c) { return vertex4(m, c, a[0].f, a[1].f, a[2].f, 1.0f); }
Value vertex4f(Machine& m, Args a, Call c) { return vertex4(m, c, a[0].f, a[1].f, a[2].f, a[3].f); }
Value vertex2d(Machine& m, Args a, Call c) {
    return vertex4(m, c, static_cast<float>(a[0].d), static_cast<float>(a[1].d), 0.0f, 1.0f);
}
Value vertex3d(Machine& m, Args a, Call c) {
    return vertex4(m, c, static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d), 1.0f);
}
Value vertex4d(Machine& m, Args a, Call c) {
    return vertex4(m, c, static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d),
                   static_cast<float>(a[3].d));
}
Value vertex2i(Machine& m, Args a, Call c) {
    return vertex4(m, c, static_cast<float>(a[0].i), static_cast<float>(a[1].i), 0.0f, 1.0f);
}
Value vertex3i(Machine& m, Args a, Call c) {
    return vertex4(m, c, static_cast<float>(a[0].i), static_cast<float>(a[1].i), static_cast<float>(a[2].i), 1.0f);
}
template <int N>
Value vertex_fv(Machine& m, Args a, Call c) {
    float v[4] = {0, 0, 0, 1};
    read_floats(m, c, 0, a[0].p, N, v);
    return vertex4(m, c, v[0], v[1], v[2], v[3]);
}
template <int N>
Value vertex_dv(Machine& m, Args a, Call c) {
    double v[4] = {0, 0, 0, 1};
    read_doubles(m, c, 0, a[0].p, N, v);
    return vertex4(m, c, static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                   static_cast<float>(v[3]));
}

Value begin(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.begin(a[0].u));
    if (m.gl.inside_begin_end()) m.last_begin = c.range;
    return {};
}
Value end(Machine& m, Args, Call c) { at(m, c); check(m, c, m.gl.end()); return {}; }
Value rect(Machine& m, Call c, float x1, float y1, float x2, float y2) {
    at(m, c);
    check(m, c, m.gl.rect(x1, y1, x2, y2));
    return {};
}
Value rectf(Machine& m, Args a, Call c) { return rect(m, c, a[0].f, a[1].f, a[2].f, a[3].f); }
Value rectd(Machine& m, Args a, Call c) {
    return rect(m, c, static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d),
                static_cast<float>(a[3].d));
}
Value recti(Machine& m, Args a, Call c) {
    return rect(m, c, static_cast<float>(a[0].i), static_cast<float>(a[1].i), static_cast<float>(a[2].i),
                static_cast<float>(a[3].i));
}
Value rectfv(Machine& m, Args a, Call c) {
    float v1[2], v2[2];
    read_floats(m, c, 0, a[0].p, 2, v1);
    read_floats(m, c, 1, a[1].p, 2, v2);
    return rect(m, c, v1[0], v1[1], v2[0], v2[1]);
}
Value rectdv(Machine& m, Args a, Call c) {
    double v1[2], v2[2];
    read_doubles(m, c, 0, a[0].p, 2, v1);
    read_doubles(m, c, 1, a[1].p, 2, v2);
    return rect(m, c, static_cast<float>(v1[0]), static_cast<float>(v1[1]), static_cast<float>(v2[0]),
                static_cast<float>(v2[1]));
}

// --- matrices ---
Value matrix_mode(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.matrix_mode(a[0].u)); return {}; }
Value load_identity(Machine& m, Args, Call c) { at(m, c); check(m, c, m.gl.load_identity()); return {}; }
Value push_matrix(Machine& m, Args, Call c) { at(m, c); check(m, c, m.gl.push_matrix()); return {}; }
Value pop_matrix(Machine& m, Args, Call c) { at(m, c); check(m, c, m.gl.pop_matrix()); return {}; }
template <bool Mult>
Value matrix_f(Machine& m, Args a, Call c) {
    at(m, c);
    float v[16];
    read_floats(m, c, 0, a[0].p, 16, v);
    const glm::mat4 mat = glm::make_mat4(v);  // column-major, as GL
    check(m, c, Mult ? m.gl.mult_matrix(mat) : m.gl.load_matrix(mat));
    return {};
}
template <bool Mult>
Value matrix_d(Machine& m, Args a, Call c) {
    at(m, c);
    double d[16];
    read_doubles(m, c, 0, a[0].p, 16, d);
    if (!check_finite(m, c, d, 16)) return {};
    float v[16];
    for (int i = 0; i < 16; ++i) v[i] = static_cast<float>(d[i]);  // GL keeps float matrices, as Mesa
    const glm::mat4 mat = glm::make_mat4(v);
    check(m, c, Mult ? m.gl.mult_matrix(mat) : m.gl.load_matrix(mat));
    return {};
}
Value translatef(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.translate(a[0].f, a[1].f, a[2].f));
    return {};
}
Value translated(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].d, a[1].d, a[2].d})) return {};
    check(m, c, m.gl.translate(static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d)));
    return {};
}
Value rotatef(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.rotate(a[0].f, a[1].f, a[2].f, a[3].f));
    return {};
}
Value rotated(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].d, a[1].d, a[2].d, a[3].d})) return {};
    check(m, c, m.gl.rotate(static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d),
                            static_cast<float>(a[3].d)));
    return {};
}
Value scalef(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.scale(a[0].f, a[1].f, a[2].f));
    return {};
}
Value scaled(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].d, a[1].d, a[2].d})) return {};
    check(m, c, m.gl.scale(static_cast<float>(a[0].d), static_cast<float>(a[1].d), static_cast<float>(a[2].d)));
    return {};
}
Value frustum(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d})) return {};
    check(m, c, m.gl.frustum(a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d));
    return {};
}
Value ortho(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d})) return {};
    check(m, c, m.gl.ortho(a[0].d, a[1].d, a[2].d, a[3].d, a[4].d, a[5].d));
    return {};
}

// --- framebuffer state ---
Value viewport(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.viewport(a[0].i, a[1].i, a[2].i, a[3].i)); return {}; }
Value clear_color(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.clear_color(a[0].f, a[1].f, a[2].f, a[3].f));
    return {};
}
Value clear_depth(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].d})) return {};
    check(m, c, m.gl.clear_depth(a[0].d));
    return {};
}
Value clear(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.clear(a[0].u)); return {}; }
Value depth_func(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.depth_func(a[0].u)); return {}; }
Value depth_mask(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.depth_mask(a[0].i != 0)); return {}; }
Value depth_range(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].d, a[1].d})) return {};
    check(m, c, m.gl.depth_range(a[0].d, a[1].d));
    return {};
}
Value polygon_mode(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.polygon_mode(a[0].u, a[1].u)); return {}; }
Value edge_flag(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.edge_flag(a[0].i != 0)); return {}; }
Value point_size(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.point_size(a[0].f)); return {}; }
Value line_width(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.line_width(a[0].f)); return {}; }
// The pattern is a GLushort: C converts the argument modulo 2^16.
Value line_stipple(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.line_stipple(a[0].i, static_cast<std::uint16_t>(a[1].u & 0xFFFFu)));
    return {};
}
Value cull_face(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.cull_face(a[0].u)); return {}; }
Value front_face(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.front_face(a[0].u)); return {}; }
Value flush(Machine& m, Args, Call c) {
    at(m, c);
    // glFlush/glFinish are commands too: GL rejects them between glBegin and glEnd.
    if (m.gl.inside_begin_end())
        check(m, c, gl::GlStatus{gl::GlError::invalid_operation, "not allowed between glBegin and glEnd"});
    return {};
}
Value get_error(Machine& m, Args, Call c) {
    at(m, c);
    Value v{};
    v.u = static_cast<std::uint32_t>(m.gl.get_error());
    return v;
}
Value hint(Machine& m, Args a, Call c) {
    at(m, c);
    // Hints do not change what glim draws; GL still validates (and compiles) them.
    check(m, c, m.gl.hint(a[0].u, a[1].u));
    return {};
}

// --- queries ---
// glGetIntegerv maps colours and depth values back with Mesa's FLOAT_TO_INT and
// rounds everything else to the nearest integer, as GL 1.x section 6.1.2 says.
bool is_normalized_query(GLenum pname) {
    return pname == gl::GL_CURRENT_COLOR || pname == gl::GL_COLOR_CLEAR_VALUE || pname == gl::GL_LIGHT_MODEL_AMBIENT ||
           pname == gl::GL_DEPTH_RANGE || pname == gl::GL_DEPTH_CLEAR_VALUE;
}
// glGetFloatv and glGetDoublev differ only in how each float is stored.
template <typename Store>
Value get_values(Machine& m, Args a, Call c, Store store) {
    at(m, c);
    float v[16];
    int n = 0;
    gl::GlStatus s = m.gl.get_floats(a[0].u, v, n);
    if (!s) {
        check(m, c, s);
        return {};
    }
    check_room(c, 1, a[1].p, n);
    for (int i = 0; i < n; ++i) {
        Value x{};
        store(x, v[i]);
        m.mem[a[1].p.addr + i] = {x, true};
    }
    return {};
}
Value get_floatv(Machine& m, Args a, Call c) {
    return get_values(m, a, c, [](Value& x, float f) { x.f = f; });
}
Value get_doublev(Machine& m, Args a, Call c) {
    return get_values(m, a, c, [](Value& x, float f) { x.d = f; });
}
std::int32_t float_to_int_query(float f, bool normalized) {
    double x = normalized ? 2147483647.0 * f : std::nearbyint(static_cast<double>(f));
    if (!(x > -2147483649.0)) return INT32_MIN;
    if (!(x < 2147483648.0)) return INT32_MAX;
    return static_cast<std::int32_t>(x);
}
Value get_integerv(Machine& m, Args a, Call c) {
    at(m, c);
    float v[16];
    int n = 0;
    gl::GlStatus s = m.gl.get_floats(a[0].u, v, n);
    if (!s) {
        check(m, c, s);
        return {};
    }
    check_room(c, 1, a[1].p, n);
    const bool normalized = is_normalized_query(a[0].u);
    for (int i = 0; i < n; ++i) m.mem[a[1].p.addr + i] = {make_int(float_to_int_query(v[i], normalized)), true};
    return {};
}
Value get_booleanv(Machine& m, Args a, Call c) {
    at(m, c);
    float v[16];
    int n = 0;
    gl::GlStatus s = m.gl.get_floats(a[0].u, v, n);
    if (!s) {
        check(m, c, s);
        return {};
    }
    check_room(c, 1, a[1].p, n);
    for (int i = 0; i < n; ++i) m.mem[a[1].p.addr + i] = {make_int(v[i] != 0.0f ? 1 : 0), true};
    return {};
}
template <bool Light>
Value get_lmv(Machine& m, Args a, Call c) {
    at(m, c);
    float v[16];
    int n = 0;
    gl::GlStatus s = Light ? m.gl.get_light(a[0].u, a[1].u, v, n) : m.gl.get_material(a[0].u, a[1].u, v, n);
    if (!s) {
        check(m, c, s);
        return {};
    }
    check_room(c, 2, a[2].p, n);
    for (int i = 0; i < n; ++i) {
        Value x{};
        x.f = v[i];
        m.mem[a[2].p.addr + i] = {x, true};
    }
    return {};
}

const BuiltinInfo table[] = {
    {"glEnable", 'v', "e", &enable},
    {"glDisable", 'v', "e", &disable},
    {"glIsEnabled", 'b', "e", &is_enabled},
    {"glShadeModel", 'v', "e", &shade_model},
    {"glLightf", 'v', "eef", &light_f},
    {"glLighti", 'v', "eei", &light_i},
    {"glLightfv", 'v', "eeF", &light_fv},
    {"glLightiv", 'v', "eeI", &light_iv},
    {"glLightModelf", 'v', "ef", &light_model_f},
    {"glLightModeli", 'v', "ei", &light_model_i},
    {"glLightModelfv", 'v', "eF", &light_model_fv},
    {"glLightModeliv", 'v', "eI", &light_model_iv},
    {"glMaterialf", 'v', "eef", &material_f},
    {"glMateriali", 'v', "eei", &material_i},
    {"glMaterialfv", 'v', "eeF", &material_fv},
    {"glMaterialiv", 'v', "eeI", &material_iv},
    {"glColorMaterial", 'v', "ee", &color_material},
    {"glColor3f", 'v', "fff", &color3f},
    {"glColor4f", 'v', "ffff", &color4f},
    {"glColor3d", 'v', "ddd", &color3d},
    {"glColor4d", 'v', "dddd", &color4d},
    {"glColor3ub", 'v', "bbb", &color3ub},
    {"glColor4ub", 'v', "bbbb", &color4ub},
    {"glColor3i", 'v', "iii", &color3i},
    {"glColor4i", 'v', "iiii", &color4i},
    {"glColor3fv", 'v', "F", &color_fv<3>},
    {"glColor4fv", 'v', "F", &color_fv<4>},
    {"glColor3dv", 'v', "D", &color_dv<3>},
    {"glColor4dv", 'v', "D", &color_dv<4>},
    {"glColor3ubv", 'v', "B", &color_ubv<3>},
    {"glColor4ubv", 'v', "B", &color_ubv<4>},
    {"glNormal3f", 'v', "fff", &normal3f},
    {"glNormal3d", 'v', "ddd", &normal3d},
    {"glNormal3i", 'v', "iii", &normal3i},
    {"glNormal3fv", 'v', "F", &normal3fv},
    {"glNormal3dv", 'v', "D", &normal3dv},
    {"glVertex2f", 'v', "ff", &vertex2f},
    {"glVertex3f", 'v', "fff", &vertex3f},
    {"glVertex4f", 'v', "ffff", &vertex4f},
    {"glVertex2d", 'v', "dd", &vertex2d},
    {"glVertex3d", 'v', "ddd", &vertex3d},
    {"glVertex4d", 'v', "dddd", &vertex4d},
    {"glVertex2i", 'v', "ii", &vertex2i},
    {"glVertex3i", 'v', "iii", &vertex3i},
    {"glVertex2fv", 'v', "F", &vertex_fv<2>},
    {"glVertex3fv", 'v', "F", &vertex_fv<3>},
    {"glVertex4fv", 'v', "F", &vertex_fv<4>},
    {"glVertex2dv", 'v', "D", &vertex_dv<2>},
    {"glVertex3dv", 'v', "D", &vertex_dv<3>},
    {"glVertex4dv", 'v', "D", &vertex_dv<4>},
    {"glBegin", 'v', "e", &begin},
    {"glEnd", 'v', "", &end},
    {"glRectf", 'v', "ffff", &rectf},
    {"glRectd", 'v', "dddd", &rectd},
    {"glRecti", 'v', "iiii", &recti},
    {"glRectfv", 'v', "FF", &rectfv},
    {"glRectdv", 'v', "DD", &rectdv},
    {"glMatrixMode", 'v', "e", &matrix_mode},
    {"glLoadIdentity", 'v', "", &load_identity},
    {"glPushMatrix", 'v', "", &push_matrix},
    {"glPopMatrix", 'v', "", &pop_matrix},
    {"glLoadMatrixf", 'v', "F", &matrix_f<false>},
    {"glMultMatrixf", 'v', "F", &matrix_f<true>},
    {"glLoadMatrixd", 'v', "D", &matrix_d<false>},
    {"glMultMatrixd", 'v', "D", &matrix_d<true>},
    {"glTranslatef", 'v', "fff", &translatef},
    {"glTranslated", 'v', "ddd", &translated},
    {"glRotatef", 'v', "ffff", &rotatef},
    {"glRotated", 'v', "dddd", &rotated},
    {"glScalef", 'v', "fff", &scalef},
    {"glScaled", 'v', "ddd", &scaled},
    {"glFrustum", 'v', "dddddd", &frustum},
    {"glOrtho", 'v', "dddddd", &ortho},
    {"glViewport", 'v', "iiii", &viewport},
    {"glClearColor", 'v', "ffff", &clear_color},
    {"glClearDepth", 'v', "d", &clear_depth},
    {"glClear", 'v', "u", &clear},
    {"glDepthFunc", 'v', "e", &depth_func},
    {"glDepthMask", 'v', "b", &depth_mask},
    {"glDepthRange", 'v', "dd", &depth_range},
    {"glCullFace", 'v', "e", &cull_face},
    {"glPolygonMode", 'v', "ee", &polygon_mode},
    {"glEdgeFlag", 'v', "b", &edge_flag},
    {"glPointSize", 'v', "f", &point_size},
    {"glLineWidth", 'v', "f", &line_width},
    {"glLineStipple", 'v', "iu", &line_stipple},
    {"glFrontFace", 'v', "e", &front_face},
    {"glFlush", 'v', "", &flush},
    {"glFinish", 'v', "", &flush},
    {"glHint", 'v', "ee", &hint},
    {"glGetError", 'e', "", &get_error},
    {"glGetFloatv", 'v', "eG", &get_floatv},
    {"glGetDoublev", 'v', "eW", &get_doublev},
    {"glGetIntegerv", 'v', "eH", &get_integerv},
    {"glGetBooleanv", 'v', "eK", &get_booleanv},
    {"glGetLightfv", 'v', "eeG", &get_lmv<true>},
    {"glGetMaterialfv", 'v', "eeG", &get_lmv<false>},
};

}  // namespace

std::span<const BuiltinInfo> gl_builtins() { return table; }

}  // namespace glim::interp
