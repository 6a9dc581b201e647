#include "renderer/fragment_ops.hpp"

#include <glm/common.hpp>

namespace glim::render {

FragmentProgram fragment_program_of(const FragmentState& f, const SurfaceBuffers& buffers) {
    FragmentProgram p;
    p.fog = f.fog;
    p.fog_mode = f.fog_mode;
    p.fog_color = glm::clamp(f.fog_color, glm::vec4(0.0f), glm::vec4(1.0f));
    switch (f.fog_mode) {
        case FogMode::linear: {
            // Mesa's STATE_FOG_PARAMS_OPTIMIZED: f = c (-1 / (e - s)) + e / (e - s).
            const float n = f.fog_end - f.fog_start;
            p.fog_scale = n == 0.0f ? 1.0f : -1.0f / n;
            p.fog_bias = f.fog_end * -p.fog_scale;
            break;
        }
        case FogMode::exp: p.fog_scale = f.fog_density * 1.44269504088896340736f; break;  // d log2(e)
        case FogMode::exp2: p.fog_scale = f.fog_density * 1.20112240878645110304f; break;  // d / sqrt(ln 2)
    }
    p.alpha_test = f.alpha_test;
    p.alpha_func = f.alpha_func;
    p.alpha_ref = unorm8_from_float(f.alpha_ref);
    p.stencil_test = f.stencil_test && buffers.stencil_bits > 0;
    p.stencil_func = f.stencil_func;
    p.stencil_ref = static_cast<std::uint8_t>(std::clamp(f.stencil_ref, 0, 255));
    p.stencil_value_mask = static_cast<std::uint8_t>(f.stencil_value_mask & 0xFFu);
    p.stencil_write_mask = static_cast<std::uint8_t>(f.stencil_write_mask & 0xFFu);
    p.stencil_fail = f.stencil_fail;
    p.stencil_depth_fail = f.stencil_depth_fail;
    p.stencil_depth_pass = f.stencil_depth_pass;
    p.blend = f.blend;
    p.src_rgb = f.blend_src_rgb;
    p.dst_rgb = f.blend_dst_rgb;
    p.src_alpha = f.blend_src_alpha;
    p.dst_alpha = f.blend_dst_alpha;
    p.equation_rgb = f.blend_equation_rgb;
    p.equation_alpha = f.blend_equation_alpha;
    p.blend_color = RGBA8{unorm8_from_float(f.blend_color.r), unorm8_from_float(f.blend_color.g),
                          unorm8_from_float(f.blend_color.b), unorm8_from_float(f.blend_color.a)};
    p.dst_has_alpha = buffers.alpha;
    p.logic_op = f.logic_op;
    p.logic_op_mode = f.logic_op_mode;
    p.color_mask = f.color_mask;
    return p;
}

namespace {

std::uint32_t channel(RGBA8 c, int k) { return k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a; }

std::uint32_t blend_equation8(BlendEquation e, std::uint32_t s, std::uint32_t d, std::uint32_t sf, std::uint32_t df) {
    switch (e) {
        case BlendEquation::add: return std::min<std::uint32_t>(mul_norm8(s, sf) + mul_norm8(d, df), 255);
        case BlendEquation::subtract: {
            const std::uint32_t a = mul_norm8(s, sf), b = mul_norm8(d, df);
            return a > b ? a - b : 0;
        }
        case BlendEquation::reverse_subtract: {
            const std::uint32_t a = mul_norm8(d, df), b = mul_norm8(s, sf);
            return a > b ? a - b : 0;
        }
        case BlendEquation::min: return std::min(s, d);
        case BlendEquation::max: return std::max(s, d);
    }
    return s;
}

}  // namespace

std::uint32_t blend_factor8(BlendFactor f, RGBA8 s, RGBA8 d, RGBA8 constant, int k) {
    using B = BlendFactor;
    switch (f) {
        case B::zero: return 0;
        case B::one: return 255;
        case B::src_color: return channel(s, k);
        case B::one_minus_src_color: return 255 - channel(s, k);
        case B::dst_color: return channel(d, k);
        case B::one_minus_dst_color: return 255 - channel(d, k);
        case B::src_alpha: return s.a;
        case B::one_minus_src_alpha: return 255u - s.a;
        case B::dst_alpha: return d.a;
        case B::one_minus_dst_alpha: return 255u - d.a;
        case B::constant_color: return channel(constant, k);
        case B::one_minus_constant_color: return 255 - channel(constant, k);
        case B::constant_alpha: return constant.a;
        case B::one_minus_constant_alpha: return 255u - constant.a;
        case B::src_alpha_saturate: return k == 3 ? 255u : std::min<std::uint32_t>(s.a, 255u - d.a);
    }
    return 255;
}

RGBA8 blend_rgba8(const FragmentProgram& p, RGBA8 s, RGBA8 d) {
    // A surface without alpha bits reads back destination alpha as 1.
    const RGBA8 dst = p.dst_has_alpha ? d : RGBA8{d.r, d.g, d.b, 255};
    std::uint8_t out[4];
    for (int k = 0; k < 4; ++k) {
        const bool alpha = k == 3;
        const std::uint32_t sf = blend_factor8(alpha ? p.src_alpha : p.src_rgb, s, dst, p.blend_color, k);
        const std::uint32_t df = blend_factor8(alpha ? p.dst_alpha : p.dst_rgb, s, dst, p.blend_color, k);
        out[k] = static_cast<std::uint8_t>(
            blend_equation8(alpha ? p.equation_alpha : p.equation_rgb, channel(s, k), channel(dst, k), sf, df));
    }
    return RGBA8{out[0], out[1], out[2], out[3]};
}

RGBA8 logic_op_rgba8(LogicOp op, RGBA8 s, RGBA8 d) {
    const auto f = [op](std::uint32_t a, std::uint32_t b) -> std::uint8_t {
        std::uint32_t r = 0;
        switch (op) {
            case LogicOp::clear: r = 0; break;
            case LogicOp::and_: r = a & b; break;
            case LogicOp::and_reverse: r = a & ~b; break;
            case LogicOp::copy: r = a; break;
            case LogicOp::and_inverted: r = ~a & b; break;
            case LogicOp::noop: r = b; break;
            case LogicOp::xor_: r = a ^ b; break;
            case LogicOp::or_: r = a | b; break;
            case LogicOp::nor: r = ~(a | b); break;
            case LogicOp::equiv: r = ~(a ^ b); break;
            case LogicOp::invert: r = ~b; break;
            case LogicOp::or_reverse: r = a | ~b; break;
            case LogicOp::copy_inverted: r = ~a; break;
            case LogicOp::or_inverted: r = ~a | b; break;
            case LogicOp::nand: r = ~(a & b); break;
            case LogicOp::set: r = 0xFF; break;
        }
        return static_cast<std::uint8_t>(r & 0xFFu);
    };
    return RGBA8{f(s.r, d.r), f(s.g, d.g), f(s.b, d.b), f(s.a, d.a)};
}

std::uint8_t stencil_after(StencilOp op, std::uint8_t s, std::uint8_t ref) {
    switch (op) {
        case StencilOp::keep: return s;
        case StencilOp::zero: return 0;
        case StencilOp::replace: return ref;
        case StencilOp::incr: return s == 255 ? s : static_cast<std::uint8_t>(s + 1);
        case StencilOp::decr: return s == 0 ? s : static_cast<std::uint8_t>(s - 1);
        case StencilOp::invert: return static_cast<std::uint8_t>(~s);
        case StencilOp::incr_wrap: return static_cast<std::uint8_t>(s + 1);
        case StencilOp::decr_wrap: return static_cast<std::uint8_t>(s - 1);
    }
    return s;
}

}  // namespace glim::render
