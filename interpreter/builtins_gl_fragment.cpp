// The per-fragment operations and the stencil and accumulation buffers:
// glScissor, glColorMask, glAlphaFunc, glStencil*, glBlend*, glLogicOp, glFog*,
// glPolygonOffset, glAccum, glClearStencil, glClearAccum. Each converts its
// arguments as GL specifies and forwards to gl::GlContext.
#include "interpreter/builtins.hpp"
#include "gl/gl_constants.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

bool finite(Machine& m, Call c, std::initializer_list<double> v) {
    return check_finite(m, c, v.begin(), static_cast<int>(v.size()));
}

Value scissor(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.scissor(a[0].i, a[1].i, a[2].i, a[3].i)); return {}; }
Value color_mask(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.color_mask(a[0].i != 0, a[1].i != 0, a[2].i != 0, a[3].i != 0));
    return {};
}
Value alpha_func(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[1].f})) return {};
    check(m, c, m.gl.alpha_func(a[0].u, a[1].f));
    return {};
}
Value stencil_func(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.stencil_func(a[0].u, a[1].i, a[2].u)); return {}; }
Value stencil_op(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.stencil_op(a[0].u, a[1].u, a[2].u)); return {}; }
Value stencil_mask(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.stencil_mask(a[0].u)); return {}; }
Value clear_stencil(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.clear_stencil(a[0].i)); return {}; }
Value blend_func(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.blend_func(a[0].u, a[1].u)); return {}; }
Value blend_func_separate(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.blend_func_separate(a[0].u, a[1].u, a[2].u, a[3].u));
    return {};
}
Value blend_equation(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.blend_equation(a[0].u)); return {}; }
Value blend_color(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].f, a[1].f, a[2].f, a[3].f})) return {};
    check(m, c, m.gl.blend_color(a[0].f, a[1].f, a[2].f, a[3].f));
    return {};
}
Value logic_op(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.logic_op(a[0].u)); return {}; }

Value fog_f(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[1].f})) return {};
    check(m, c, m.gl.fog(a[0].u, &a[1].f, 1));
    return {};
}
Value fog_i(Machine& m, Args a, Call c) {
    at(m, c);
    const float v = static_cast<float>(a[1].i);
    check(m, c, m.gl.fog(a[0].u, &v, 1));
    return {};
}
Value fog_fv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = std::max(gl::GlContext::fog_value_count(a[0].u), 1);
    float v[4];
    read_floats(m, c, 1, a[1].p, n, v);
    if (!finite(m, c, {v[0], n > 1 ? v[1] : 0.0f, n > 2 ? v[2] : 0.0f, n > 3 ? v[3] : 0.0f})) return {};
    check(m, c, m.gl.fog(a[0].u, v, n));
    return {};
}
// glFogiv: the colour's integers map onto [-1, 1] as colours do; the others convert as numbers.
Value fog_iv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = std::max(gl::GlContext::fog_value_count(a[0].u), 1);
    std::int32_t iv[4];
    read_ints(m, c, 1, a[1].p, n, iv);
    float v[4];
    for (int k = 0; k < n; ++k) v[k] = a[0].u == gl::GL_FOG_COLOR ? int_to_float(iv[k]) : static_cast<float>(iv[k]);
    check(m, c, m.gl.fog(a[0].u, v, n));
    return {};
}

Value polygon_offset(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].f, a[1].f})) return {};
    check(m, c, m.gl.polygon_offset(a[0].f, a[1].f));
    return {};
}
Value accum(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.accum(a[0].u, a[1].f)); return {}; }
Value clear_accum(Machine& m, Args a, Call c) {
    at(m, c);
    if (!finite(m, c, {a[0].f, a[1].f, a[2].f, a[3].f})) return {};
    check(m, c, m.gl.clear_accum(a[0].f, a[1].f, a[2].f, a[3].f));
    return {};
}

const BuiltinInfo table[] = {
    {"glScissor", 'v', "iiii", &scissor},
    {"glColorMask", 'v', "bbbb", &color_mask},
    {"glAlphaFunc", 'v', "ef", &alpha_func},
    {"glStencilFunc", 'v', "eiu", &stencil_func},
    {"glStencilOp", 'v', "eee", &stencil_op},
    {"glStencilMask", 'v', "u", &stencil_mask},
    {"glClearStencil", 'v', "i", &clear_stencil},
    {"glBlendFunc", 'v', "ee", &blend_func},
    {"glBlendFuncSeparate", 'v', "eeee", &blend_func_separate},
    {"glBlendEquation", 'v', "e", &blend_equation},
    {"glBlendColor", 'v', "ffff", &blend_color},
    {"glLogicOp", 'v', "e", &logic_op},
    {"glFogf", 'v', "ef", &fog_f},
    {"glFogi", 'v', "ei", &fog_i},
    {"glFogfv", 'v', "eF", &fog_fv},
    {"glFogiv", 'v', "eI", &fog_iv},
    {"glPolygonOffset", 'v', "ff", &polygon_offset},
    {"glAccum", 'v', "ef", &accum},
    {"glClearAccum", 'v', "ffff", &clear_accum},
};

}  // namespace

std::span<const BuiltinInfo> gl_fragment_builtins() { return table; }

}  // namespace glim::interp
