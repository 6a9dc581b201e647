// Texture sampling and the texture environment (GL 1.x sections 3.8.8-3.8.13), with
// llvmpipe's arithmetic (gallivm lp_bld_sample*.c, ff_fragment_shader.cpp):
//  - RGBA8 textures whose wraps are REPEAT or CLAMP_TO_EDGE take its 8-bit path: linear
//    weights of 8 bits, texel = i0 + ((w (i1 - i0) + 128) >> 8) per axis, and the same
//    step between two mipmap levels with the weight truncated to 8 bits;
//  - a GL_CLAMP wrap takes its float path, whose linear filter mixes in the border colour;
//  - one level of detail per 2x2 quad, from the derivatives across its top-left, top-right
//    and bottom-left pixels, with Mesa's fast log2 (piecewise linear in the mantissa).
// The rasterizers pass the texture coordinates already divided by q.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "renderer/scene.hpp"

namespace glim::render {

/// The mipmap levels a fragment samples and how (from texture_lod).
struct TexLod {
    bool magnify = true;  // lambda <= 0: the magnification filter on the first level
    int level0 = 0, level1 = 0;
    float weight = 0;  // of level1, in [0, 1)
};

/// The level of detail of a quad whose texture coordinates change by (ds/dx, dt/dx) to the
/// right and (ds/dy, dt/dy) down (texel units are applied here: the first level's size).
TexLod texture_lod(const Texture& tex, float dsdx, float dtdx, float dsdy, float dtdy);

/// The filtered texel at (s, t) (t is ignored for 1D textures), RGBA in [0, 1].
glm::vec4 sample_texture(const Texture& tex, float s, float t, const TexLod& lod);

/// The texture environment (GL 1.x table 3.22, GL_ADD of GL 1.3) applied to a fragment
/// colour `f` (clamped) with the texel `t` of a texture of `format`.
glm::vec4 texture_environment(const TextureUnit& unit, TexFormat format, const glm::vec4& f, const glm::vec4& t);

/// Mesa's lp_build_fast_log2: the exponent plus the mantissa minus one.
float fast_log2(float x);

}  // namespace glim::render
