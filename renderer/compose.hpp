// Side-by-side images with labels (glim render --compare), text drawn with
// stb_easy_font.
#pragma once

#include <string>
#include <vector>

#include "renderer/framebuffer.hpp"

namespace glim::render {

/// The panels left to right on one image, each with its label centred in a
/// strip above it. Panels may differ in size (each is bottom-aligned); the
/// background is dark grey, the text white, opaque.
Framebuffer compose_side_by_side(const std::vector<Framebuffer>& panels, const std::vector<std::string>& labels);

/// Writes `text` with its top-left corner at (x, y) in image coordinates
/// (row 0 at the TOP, as the PNG), each font pixel `scale` pixels wide.
void draw_text(Framebuffer& fb, int x, int y, const std::string& text, int scale, RGBA8 color);

/// Width and height in pixels of `text` at `scale`.
int text_width(const std::string& text, int scale);
int text_height(const std::string& text, int scale);

}  // namespace glim::render
