// The accumulation buffer (GL 1.x section 4.2.4) as Mesa keeps it for
// llvmpipe: a software RGBA plane of signed 16-bit values, v * 32767.
#pragma once

#include <cstdint>

#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

/// The pixels [x0, x1) x [y0, y1) an operation obeying the scissor touches.
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
PixelRect scissored_rect(const Framebuffer& fb, bool scissor_test, const Viewport& box);

/// glClearAccum's value as Mesa stores it (FLOAT_TO_SHORT of the clamped value).
std::int16_t accum_clear_value(float v);

/// glAccum on rows [row_begin, row_end) of the operation's rectangle; the
/// accumulation plane must exist (Framebuffer::accum).
void accumulate_rows(Framebuffer& fb, const AccumCommand& op, int row_begin, int row_end);

}  // namespace glim::render
