// The per-fragment state of GL 1.x (sections 3.10 and 4.1) and the buffer
// commands beyond colour and depth (4.2): glScissor, glAlphaFunc, glStencil*,
// glBlend*, glLogicOp, glColorMask, glFog, glPolygonOffset, glAccum,
// glClearStencil and glClearAccum. Each validates as GL does (Mesa's
// compatibility context), is compiled into display lists, and lands in the
// RenderState's FragmentState or, for glAccum, in a Scene command.
#include <algorithm>
#include <cmath>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

constexpr GLenum blend_factor_enums[] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
    GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};
constexpr GLenum blend_equation_enums[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
constexpr GLenum stencil_op_enums[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
constexpr GLenum compare_enums[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

/// The enum at the position of `e` in `table` (the order of the enum class), if it is there.
template <class T, std::size_t N>
bool enum_at(const GLenum (&table)[N], GLenum e, T& out) {
    for (std::size_t k = 0; k < N; ++k)
        if (table[k] == e) {
            out = static_cast<T>(k);
            return true;
        }
    return false;
}

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

}  // namespace

GlStatus GlContext::scissor(int x, int y, int width, int height) {
    if (GlStatus s; compiled_only(s, ListOp::scissor, x, y, width, height)) return s;
    if (auto s = outside_begin_end("glScissor"); !s) return s;
    if (width < 0 || height < 0) return fail(GlError::invalid_value, "the scissor box's width and height must not be negative");
    state_.fragment.scissor_box = {x, y, width, height};
    state_changed();
    return gl_ok;
}

GlStatus GlContext::color_mask(bool r, bool g, bool b, bool a) {
    if (GlStatus s; compiled_only(s, ListOp::color_mask, r, g, b, a)) return s;
    if (auto s = outside_begin_end("glColorMask"); !s) return s;
    state_.fragment.color_mask = static_cast<std::uint8_t>((r ? 1 : 0) | (g ? 2 : 0) | (b ? 4 : 0) | (a ? 8 : 0));
    state_changed();
    return gl_ok;
}

GlStatus GlContext::alpha_func(GLenum func, float ref) {
    if (GlStatus s; compiled_only(s, ListOp::alpha_func, func, ref)) return s;
    if (auto s = outside_begin_end("glAlphaFunc"); !s) return s;
    if (!compare_func_of(func, state_.fragment.alpha_func))
        return fail(GlError::invalid_enum, "not a comparison function (GL_NEVER ... GL_ALWAYS)");
    state_.fragment.alpha_ref = clamp01(ref);
    state_changed();
    return gl_ok;
}

GlStatus GlContext::stencil_func(GLenum func, std::int32_t ref, std::uint32_t mask) {
    if (GlStatus s; compiled_only(s, ListOp::stencil_func, func, ref, mask)) return s;
    if (auto s = outside_begin_end("glStencilFunc"); !s) return s;
    if (!compare_func_of(func, state_.fragment.stencil_func))
        return fail(GlError::invalid_enum, "not a comparison function (GL_NEVER ... GL_ALWAYS)");
    state_.fragment.stencil_ref = ref;
    state_.fragment.stencil_value_mask = mask;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::stencil_op(GLenum sfail, GLenum dpfail, GLenum dppass) {
    if (GlStatus s; compiled_only(s, ListOp::stencil_op, sfail, dpfail, dppass)) return s;
    if (auto s = outside_begin_end("glStencilOp"); !s) return s;
    render::StencilOp a, b, c;
    if (!enum_at(stencil_op_enums, sfail, a) || !enum_at(stencil_op_enums, dpfail, b) || !enum_at(stencil_op_enums, dppass, c))
        return fail(GlError::invalid_enum, "not a stencil operation (GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP)");
    state_.fragment.stencil_fail = a;
    state_.fragment.stencil_depth_fail = b;
    state_.fragment.stencil_depth_pass = c;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::stencil_mask(std::uint32_t mask) {
    if (GlStatus s; compiled_only(s, ListOp::stencil_mask, mask)) return s;
    if (auto s = outside_begin_end("glStencilMask"); !s) return s;
    state_.fragment.stencil_write_mask = mask;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::clear_stencil(std::int32_t value) {
    if (GlStatus s; compiled_only(s, ListOp::clear_stencil, value)) return s;
    if (auto s = outside_begin_end("glClearStencil"); !s) return s;
    clear_stencil_ = value;
    return gl_ok;
}

GlStatus GlContext::blend_func(GLenum src, GLenum dst) { return blend_func_separate(src, dst, src, dst); }

GlStatus GlContext::blend_func_separate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha) {
    if (GlStatus s; compiled_only(s, ListOp::blend_func, src_rgb, dst_rgb, src_alpha, dst_alpha)) return s;
    if (auto s = outside_begin_end("glBlendFunc"); !s) return s;
    render::BlendFactor f[4];
    const GLenum e[4] = {src_rgb, dst_rgb, src_alpha, dst_alpha};
    for (int k = 0; k < 4; ++k)
        if (!enum_at(blend_factor_enums, e[k], f[k]))
            return fail(GlError::invalid_enum, "not a blend factor (GL_ZERO, GL_ONE, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, ...)");
    render::FragmentState& fs = state_.fragment;
    fs.blend_src_rgb = f[0];
    fs.blend_dst_rgb = f[1];
    fs.blend_src_alpha = f[2];
    fs.blend_dst_alpha = f[3];
    state_changed();
    return gl_ok;
}

GlStatus GlContext::blend_equation(GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::blend_equation, mode)) return s;
    if (auto s = outside_begin_end("glBlendEquation"); !s) return s;
    render::BlendEquation eq;
    if (!enum_at(blend_equation_enums, mode, eq))
        return fail(GlError::invalid_enum, "not a blend equation (GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX)");
    state_.fragment.blend_equation_rgb = state_.fragment.blend_equation_alpha = eq;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::blend_color(float r, float g, float b, float a) {
    if (GlStatus s; compiled_only(s, ListOp::blend_color, r, g, b, a)) return s;
    if (auto s = outside_begin_end("glBlendColor"); !s) return s;
    state_.fragment.blend_color = glm::vec4(clamp01(r), clamp01(g), clamp01(b), clamp01(a));
    state_changed();
    return gl_ok;
}

GlStatus GlContext::logic_op(GLenum op) {
    if (GlStatus s; compiled_only(s, ListOp::logic_op, op)) return s;
    if (auto s = outside_begin_end("glLogicOp"); !s) return s;
    if (op < GL_CLEAR || op > GL_SET) return fail(GlError::invalid_enum, "not a logic operation (GL_CLEAR ... GL_SET)");
    state_.fragment.logic_op_mode = static_cast<render::LogicOp>(op - GL_CLEAR);
    state_changed();
    return gl_ok;
}

int GlContext::fog_value_count(GLenum pname) {
    switch (pname) {
        case GL_FOG_MODE: case GL_FOG_DENSITY: case GL_FOG_START: case GL_FOG_END: case GL_FOG_INDEX:
        case GL_FOG_COORD_SRC:
            return 1;
        case GL_FOG_COLOR: return 4;
        default: return 0;
    }
}

GlStatus GlContext::fog(GLenum pname, const float* v, int count) {
    if (GlStatus s; compiled_only(s, ListOp::fog, pname, ListFloats{v, count})) return s;
    if (auto s = outside_begin_end("glFog"); !s) return s;
    const int need = fog_value_count(pname);
    if (need == 0) return fail(GlError::invalid_enum, "not a fog parameter (GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_COLOR)");
    if (count < need) return fail(GlError::invalid_enum, "GL_FOG_COLOR takes four values: use glFogfv");
    render::FragmentState& f = state_.fragment;
    switch (pname) {
        case GL_FOG_MODE: {
            const GLenum mode = static_cast<GLenum>(v[0]);
            if (mode == GL_LINEAR) f.fog_mode = render::FogMode::linear;
            else if (mode == GL_EXP) f.fog_mode = render::FogMode::exp;
            else if (mode == GL_EXP2) f.fog_mode = render::FogMode::exp2;
            else return fail(GlError::invalid_enum, "not a fog mode (GL_LINEAR, GL_EXP, GL_EXP2)");
            break;
        }
        case GL_FOG_DENSITY:
            if (v[0] < 0.0f) return fail(GlError::invalid_value, "the fog density must not be negative");
            f.fog_density = v[0];
            break;
        case GL_FOG_START: f.fog_start = v[0]; break;
        case GL_FOG_END: f.fog_end = v[0]; break;
        case GL_FOG_COLOR: f.fog_color = glm::vec4(clamp01(v[0]), clamp01(v[1]), clamp01(v[2]), clamp01(v[3])); break;
        case GL_FOG_INDEX: break;  // colour-index fog: no effect on an RGBA surface
        case GL_FOG_COORD_SRC:
            if (static_cast<GLenum>(v[0]) != GL_FRAGMENT_DEPTH)
                return fail(GlError::unsupported, "glim fogs by fragment depth only (GL_FOG_COORD is not implemented)");
            break;
    }
    state_changed();
    return gl_ok;
}

GlStatus GlContext::polygon_offset(float factor, float units) {
    if (GlStatus s; compiled_only(s, ListOp::polygon_offset, factor, units)) return s;
    if (auto s = outside_begin_end("glPolygonOffset"); !s) return s;
    state_.fragment.offset_factor = factor;
    state_.fragment.offset_units = units;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::clear_accum(float r, float g, float b, float a) {
    if (GlStatus s; compiled_only(s, ListOp::clear_accum, r, g, b, a)) return s;
    if (auto s = outside_begin_end("glClearAccum"); !s) return s;
    const auto c = [](float v) { return std::isnan(v) ? 0.0f : std::clamp(v, -1.0f, 1.0f); };
    clear_accum_ = glm::vec4(c(r), c(g), c(b), c(a));
    return gl_ok;
}

GlStatus GlContext::accum(GLenum op, float value) {
    if (GlStatus s; compiled_only(s, ListOp::accum, op, value)) return s;
    if (auto s = outside_begin_end("glAccum"); !s) return s;
    render::AccumCommand cmd;
    switch (op) {
        case GL_ACCUM: cmd.op = render::AccumOp::accum; break;
        case GL_LOAD: cmd.op = render::AccumOp::load; break;
        case GL_RETURN: cmd.op = render::AccumOp::return_; break;
        case GL_MULT: cmd.op = render::AccumOp::mult; break;
        case GL_ADD: cmd.op = render::AccumOp::add; break;
        default: return fail(GlError::invalid_enum, "not an accumulation operation (GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD)");
    }
    if (scene_.buffers.accum_bits == 0)
        return fail(GlError::invalid_operation, "the surface has no accumulation buffer (glutInitDisplayMode without GLUT_ACCUM)");
    if (!std::isfinite(value)) return fail(GlError::invalid_value, "the glAccum value must be finite");
    cmd.value = value;
    cmd.scissor_test = state_.fragment.scissor_test;
    cmd.scissor_box = state_.fragment.scissor_box;
    cmd.color_mask = state_.fragment.color_mask;
    scene_.accum_ops.push_back(cmd);
    scene_.commands.push_back({render::Command::Kind::accum, static_cast<std::uint32_t>(scene_.accum_ops.size() - 1)});
    return gl_ok;
}

void GlContext::set_surface_buffers(const render::SurfaceBuffers& b) { scene_.buffers = b; }

bool* GlContext::fragment_capability(render::FragmentState& f, GLenum cap) {
    switch (cap) {
        case GL_SCISSOR_TEST: return &f.scissor_test;
        case GL_ALPHA_TEST: return &f.alpha_test;
        case GL_STENCIL_TEST: return &f.stencil_test;
        case GL_BLEND: return &f.blend;
        case GL_FOG: return &f.fog;
        case GL_COLOR_LOGIC_OP: return &f.logic_op;
        case GL_POLYGON_OFFSET_FILL: return &f.offset_fill;
        default: return nullptr;
    }
}

bool GlContext::get_fragment(GLenum pname, float* out, int& count) const {
    const render::FragmentState& f = state_.fragment;
    const render::SurfaceBuffers& b = scene_.buffers;
    auto put = [&](std::initializer_list<float> v) {
        count = 0;
        for (float x : v) out[count++] = x;
        return true;
    };
    const auto e = [](GLenum v) { return static_cast<float>(v); };
    switch (pname) {
        case GL_SCISSOR_BOX:
            return put({float(f.scissor_box.x), float(f.scissor_box.y), float(f.scissor_box.width), float(f.scissor_box.height)});
        case GL_COLOR_WRITEMASK:
            return put({float(f.color_mask & 1), float((f.color_mask >> 1) & 1), float((f.color_mask >> 2) & 1),
                        float((f.color_mask >> 3) & 1)});
        case GL_ALPHA_TEST_FUNC: return put({e(compare_enums[static_cast<int>(f.alpha_func)])});
        case GL_ALPHA_TEST_REF: return put({f.alpha_ref});
        case GL_STENCIL_FUNC: return put({e(compare_enums[static_cast<int>(f.stencil_func)])});
        case GL_STENCIL_REF: return put({float(f.stencil_ref)});
        case GL_STENCIL_VALUE_MASK: return put({float(f.stencil_value_mask)});
        case GL_STENCIL_WRITEMASK: return put({float(f.stencil_write_mask)});
        case GL_STENCIL_FAIL: return put({e(stencil_op_enums[static_cast<int>(f.stencil_fail)])});
        case GL_STENCIL_PASS_DEPTH_FAIL: return put({e(stencil_op_enums[static_cast<int>(f.stencil_depth_fail)])});
        case GL_STENCIL_PASS_DEPTH_PASS: return put({e(stencil_op_enums[static_cast<int>(f.stencil_depth_pass)])});
        case GL_STENCIL_CLEAR_VALUE: return put({float(clear_stencil_)});
        case GL_BLEND_SRC: case GL_BLEND_SRC_RGB: return put({e(blend_factor_enums[static_cast<int>(f.blend_src_rgb)])});
        case GL_BLEND_DST: case GL_BLEND_DST_RGB: return put({e(blend_factor_enums[static_cast<int>(f.blend_dst_rgb)])});
        case GL_BLEND_SRC_ALPHA: return put({e(blend_factor_enums[static_cast<int>(f.blend_src_alpha)])});
        case GL_BLEND_DST_ALPHA: return put({e(blend_factor_enums[static_cast<int>(f.blend_dst_alpha)])});
        case GL_BLEND_EQUATION: return put({e(blend_equation_enums[static_cast<int>(f.blend_equation_rgb)])});
        case GL_BLEND_EQUATION_ALPHA: return put({e(blend_equation_enums[static_cast<int>(f.blend_equation_alpha)])});
        case GL_BLEND_COLOR: return put({f.blend_color.r, f.blend_color.g, f.blend_color.b, f.blend_color.a});
        case GL_LOGIC_OP_MODE: return put({float(GL_CLEAR + static_cast<unsigned>(f.logic_op_mode))});
        case GL_FOG_MODE:
            return put({e(f.fog_mode == render::FogMode::linear ? GL_LINEAR : f.fog_mode == render::FogMode::exp ? GL_EXP : GL_EXP2)});
        case GL_FOG_DENSITY: return put({f.fog_density});
        case GL_FOG_START: return put({f.fog_start});
        case GL_FOG_END: return put({f.fog_end});
        case GL_FOG_COLOR: return put({f.fog_color.r, f.fog_color.g, f.fog_color.b, f.fog_color.a});
        case GL_FOG_INDEX: return put({0.0f});
        case GL_POLYGON_OFFSET_FACTOR: return put({f.offset_factor});
        case GL_POLYGON_OFFSET_UNITS: return put({f.offset_units});
        case GL_ACCUM_CLEAR_VALUE: return put({clear_accum_.r, clear_accum_.g, clear_accum_.b, clear_accum_.a});
        case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: return put({8.0f});
        case GL_ALPHA_BITS: return put({b.alpha ? 8.0f : 0.0f});
        case GL_DEPTH_BITS: return put({float(b.depth_bits)});
        case GL_STENCIL_BITS: return put({float(b.stencil_bits)});
        case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
            return put({float(b.accum_bits)});
        default: return false;
    }
}

}  // namespace glim::gl
