// The vertex stage's output: clip position, outcode, window position and
// its snapped form, and the window transform that produces them.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

namespace glim::render {

/// A vertex after the vertex stage. When outcode == 0 the window position is
/// valid (x, y shifted by -0.5, see SetupVertex).
struct PostVertex {
    glm::vec4 clip;
    float x = 0, y = 0, z = 0, oow = 0;
    std::int32_t X = 0, Y = 0;
    std::uint32_t outcode = 0;
};

/// Window transform: glViewport and glDepthRange.
struct ViewportTransform {
    float sx = 0, tx = 0, sy = 0, ty = 0, sz = 0.5f, tz = 0.5f;
};

/// Clip space to window space as Mesa's draw module does it: divide, then
/// scale and translate. Returns false for w <= 0 (never drawn).
inline bool to_window(const glm::vec4& clip, const ViewportTransform& xf, float& x, float& y, float& z, float& oow) {
    if (!(clip.w > 0.0f)) return false;
    oow = 1.0f / clip.w;
    const float xw = clip.x * oow * xf.sx + xf.tx;
    const float yw = clip.y * oow * xf.sy + xf.ty;
    x = xw - 0.5f;
    y = yw - 0.5f;
    z = clip.z * oow * xf.sz + xf.tz;
    return true;
}

}  // namespace glim::render
