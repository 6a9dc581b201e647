// The render target: RGBA8 colour and float depth, in GL window coordinates
// (row 0 is the BOTTOM row, as glReadPixels and OSMesa return it).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "renderer/huge_pages.hpp"

namespace glim::render {

struct RGBA8 {
    std::uint8_t r = 0, g = 0, b = 0, a = 0;
    friend bool operator==(const RGBA8&, const RGBA8&) = default;
};

/// float in [0,1] to unorm8 exactly as llvmpipe converts a fragment colour:
/// clamp, multiply by 255 in float, round half to even (cvtps2dq). NaN gives 0.
inline std::uint8_t unorm8_from_float(float v) {
    if (!(v > 0.0f)) return 0;  // also catches NaN
    if (v >= 1.0f) return 255;
    // Adding 1.5*2^23 leaves the rounded integer in the low mantissa bits;
    // float addition rounds half to even, like the SSE conversion Mesa uses.
    float shifted = v * 255.0f + 12582912.0f;
    std::uint32_t bits;
    std::memcpy(&bits, &shifted, sizeof bits);
    return static_cast<std::uint8_t>(bits & 0xffu);
}

/// Colour and depth planes, row-major, row 0 at the bottom.
struct Framebuffer {
    int width = 0, height = 0;
    HugeVector<RGBA8> color;
    HugeVector<float> depth;

    Framebuffer() = default;
    /// GL's initial contents: colour (0,0,0,0), depth 1.
    Framebuffer(int w, int h);

    RGBA8& at(int x, int y) { return color[static_cast<std::size_t>(y) * width + x]; }
    const RGBA8& at(int x, int y) const { return color[static_cast<std::size_t>(y) * width + x]; }
    float& depth_at(int x, int y) { return depth[static_cast<std::size_t>(y) * width + x]; }
    float depth_at(int x, int y) const { return depth[static_cast<std::size_t>(y) * width + x]; }
};

/// PNG bytes of the colour plane, top row first (stb_image_write).
std::vector<unsigned char> encode_png(const Framebuffer& fb);

}  // namespace glim::render
