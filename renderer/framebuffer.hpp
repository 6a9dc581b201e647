// The render target: RGBA8 colour, float depth and, when the scene uses them,
// an 8-bit stencil plane and a 16-bit signed accumulation buffer, in GL window coordinates
// (row 0 is the BOTTOM row, as glReadPixels and OSMesa return it).
#pragma once

#include <algorithm>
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

/// Pixels from one row to the next in a plane of `width` pixels: the width
/// rounded up to whole groups of 16 pixels (64 bytes), then to the first
/// group count g for which each of the next 8 rows starts more than two
/// groups away modulo 4 KB (k g mod 64 outside [-2, 2] for k = 1..8). A
/// load whose address agrees below 4 KB with a store still in flight looks
/// to the CPU as if it depended on that store (it compares those bits
/// first), so rasterization would wait on its own stores. The clearance is
/// two groups because the small-triangle walk is two groups wide: the row it
/// just stored must not alias the start of the next (bench/walk_bench
/// measures the pitches).
inline int plane_pitch(int width) {
    const auto near_4k = [](int groups) {
        for (int k = 1; k <= 8; ++k) {
            const int r = k * groups % 64;
            if (r <= 2 || r >= 62) return true;
        }
        return false;
    };
    int groups = (std::max(width, 0) + 15) / 16;
    while (near_4k(groups)) ++groups;
    return groups * 16;
}

/// Colour and depth planes, row-major, row 0 at the bottom; row y starts at
/// element y * pitch (the pixels between width and pitch are padding).
/// The stencil and accumulation planes are empty unless the scene uses them.
struct Framebuffer {
    int width = 0, height = 0, pitch = 0;
    HugeVector<RGBA8> color;
    HugeVector<float> depth;
    HugeVector<std::uint8_t> stencil;
    HugeVector<std::int16_t> accum;  // 4 per pixel: r, g, b, a, scaled by 32767 (Mesa's RGBA_SNORM16)

    Framebuffer() = default;
    /// GL's initial contents: colour (0,0,0,0), depth 1.
    Framebuffer(int w, int h);

    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * pitch + x; }
    RGBA8& at(int x, int y) { return color[index(x, y)]; }
    const RGBA8& at(int x, int y) const { return color[index(x, y)]; }
    float& depth_at(int x, int y) { return depth[index(x, y)]; }
    float depth_at(int x, int y) const { return depth[index(x, y)]; }
};

/// PNG bytes of the colour plane, top row first (stb_image_write).
std::vector<unsigned char> encode_png(const Framebuffer& fb);

}  // namespace glim::render
