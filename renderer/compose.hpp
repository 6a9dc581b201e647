// Side-by-side images with labels (glim render --compare), text drawn with
// stb_easy_font.
#pragma once

#include <string>
#include <vector>

#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

/// Where compose_side_by_side puts the labels.
enum class LabelPlace { above, below };

/// The panels left to right on one image, each with its label centred in a
/// strip above (or below) it. Panels may differ in size (each is aligned to
/// the label strip); the background is dark grey, the text white, opaque.
/// The text is larger on larger panels: 6, 12 or 18 pixels per character for
/// panels narrower than 256, narrower than 384, and wider.
Framebuffer compose_side_by_side(const std::vector<Framebuffer>& panels, const std::vector<std::string>& labels,
                                 LabelPlace place = LabelPlace::above);

/// The text scale compose_side_by_side uses for panels of this width.
inline int label_scale_for(int panel_width) { return panel_width >= 384 ? 3 : panel_width >= 256 ? 2 : 1; }

/// Images stacked top to bottom (the first on top), left-aligned, with the
/// panels' gap between them, on the same background.
Framebuffer compose_rows(const std::vector<Framebuffer>& rows);

/// The panels of a scene drawn in several viewports (glViewport per panel, as
/// the lecture examples do): the distinct viewports its draws use, clipped to
/// the image, in reading order (rows from the top, each left to right); the
/// whole image when nothing is drawn.
std::vector<Viewport> scene_panels(const Scene& scene);

/// `fb` (a render of a scene with those panels) cut into its panels, each
/// with its label in a strip under it, in rows as they were laid out.
/// `labels` holds one label per panel.
Framebuffer label_panels(const Framebuffer& fb, const std::vector<Viewport>& panels,
                         const std::vector<std::string>& labels);

/// Writes `text` with its top-left corner at (x, y) in image coordinates
/// (row 0 at the TOP, as the PNG), each font pixel `scale` pixels wide.
void draw_text(Framebuffer& fb, int x, int y, const std::string& text, int scale, RGBA8 color);

/// Width and height in pixels of `text` at `scale`.
int text_width(const std::string& text, int scale);
int text_height(const std::string& text, int scale);

}  // namespace glim::render
