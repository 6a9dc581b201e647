#include "renderer/accumulation.hpp"

#include <algorithm>
#include <cmath>

namespace glim::render {

PixelRect scissored_rect(const Framebuffer& fb, bool scissor_test, const Viewport& box) {
    PixelRect r{0, 0, fb.width, fb.height};
    if (!scissor_test) return r;
    const long long x1 = static_cast<long long>(box.x) + std::max(box.width, 0);
    const long long y1 = static_cast<long long>(box.y) + std::max(box.height, 0);
    r.x0 = std::clamp(box.x, 0, fb.width);
    r.y0 = std::clamp(box.y, 0, fb.height);
    r.x1 = static_cast<int>(std::clamp<long long>(x1, r.x0, fb.width));
    r.y1 = static_cast<int>(std::clamp<long long>(y1, r.y0, fb.height));
    return r;
}

namespace {

/// C's (short) conversion of a float as Mesa applies it, made total: the
/// value truncated toward zero, then wrapped to 16 bits as the GLshort
/// store of an int wraps.
std::int16_t to_short(float v) {
    if (!(std::fabs(v) < 2147483520.0f)) v = 0.0f;  // NaN or beyond int: never a value Mesa defines
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<std::int32_t>(v) & 0xFFFF));
}
std::int16_t wrap_add(std::int16_t a, std::int16_t b) {
    return static_cast<std::int16_t>(static_cast<std::uint16_t>((static_cast<std::int32_t>(a) + b) & 0xFFFF));
}

float channel_float(const RGBA8& c, int k) {
    const std::uint8_t v = k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a;
    return static_cast<float>(v) * (1.0f / 255.0f);
}

}  // namespace

std::int16_t accum_clear_value(float v) {
    const float c = std::clamp(v, -1.0f, 1.0f);
    return static_cast<std::int16_t>((static_cast<std::int32_t>(65535.0f * c) - 1) / 2);
}

void accumulate_rows(Framebuffer& fb, const AccumCommand& op, int row_begin, int row_end) {
    const PixelRect r = scissored_rect(fb, op.scissor_test, op.scissor_box);
    const int y0 = std::max(r.y0, row_begin), y1 = std::min(r.y1, row_end);
    const float load_scale = op.value * 32767.0f;
    const std::int16_t bias = to_short(op.value * 32767.0f);
    const float return_scale = op.value / 32767.0f;
    for (int y = y0; y < y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            const std::size_t i = fb.index(x, y);
            std::int16_t* acc = fb.accum.data() + 4 * i;
            RGBA8& c = fb.color[i];
            switch (op.op) {
                case AccumOp::load:
                    for (int k = 0; k < 4; ++k) acc[k] = to_short(channel_float(c, k) * load_scale);
                    break;
                case AccumOp::accum:
                    for (int k = 0; k < 4; ++k) acc[k] = wrap_add(acc[k], to_short(channel_float(c, k) * load_scale));
                    break;
                case AccumOp::add:
                    for (int k = 0; k < 4; ++k) acc[k] = wrap_add(acc[k], bias);
                    break;
                case AccumOp::mult:
                    for (int k = 0; k < 4; ++k) acc[k] = to_short(static_cast<float>(acc[k]) * op.value);
                    break;
                case AccumOp::return_: {
                    std::uint8_t out[4];
                    for (int k = 0; k < 4; ++k) out[k] = unorm8_from_float(static_cast<float>(acc[k]) * return_scale);
                    if (op.color_mask & 1) c.r = out[0];
                    if (op.color_mask & 2) c.g = out[1];
                    if (op.color_mask & 4) c.b = out[2];
                    if (op.color_mask & 8) c.a = out[3];
                    break;
                }
            }
        }
    }
}

}  // namespace glim::render
