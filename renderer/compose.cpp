#include "renderer/compose.hpp"

#include <algorithm>
#include <cmath>

// stb_easy_font is header-only with static functions; its quads are in
// font pixels, y down.
#include <stb/stb_easy_font.h>

namespace glim::render {

namespace {

constexpr int label_margin = 6;   // pixels around the text in the label strip
constexpr int panel_gap = 4;      // between panels
const RGBA8 background{40, 40, 40, 255};
const RGBA8 text_color{255, 255, 255, 255};

struct FontVertex {
    float x, y, z;
    unsigned char color[4];
};

}  // namespace

int text_width(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_width(copy.data()) * scale;
}

int text_height(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_height(copy.data()) * scale;
}

void draw_text(Framebuffer& fb, int x, int y, const std::string& text, int scale, RGBA8 color) {
    // About 270 bytes per character suffice (stb_easy_font's guidance).
    std::vector<FontVertex> quads(text.size() * 70 + 4);
    std::string copy = text;
    unsigned char c[4] = {color.r, color.g, color.b, color.a};
    const int count = stb_easy_font_print(0, 0, copy.data(), c, quads.data(),
                                          static_cast<int>(quads.size() * sizeof(FontVertex)));
    for (int q = 0; q < count; ++q) {
        const FontVertex* v = &quads[static_cast<std::size_t>(q) * 4];
        const float x0 = std::min({v[0].x, v[1].x, v[2].x, v[3].x}), x1 = std::max({v[0].x, v[1].x, v[2].x, v[3].x});
        const float y0 = std::min({v[0].y, v[1].y, v[2].y, v[3].y}), y1 = std::max({v[0].y, v[1].y, v[2].y, v[3].y});
        for (int py = static_cast<int>(std::lround(y0 * scale)); py < static_cast<int>(std::lround(y1 * scale)); ++py) {
            for (int px = static_cast<int>(std::lround(x0 * scale)); px < static_cast<int>(std::lround(x1 * scale));
                 ++px) {
                const int ix = x + px, iy_top = y + py;
                if (ix < 0 || ix >= fb.width || iy_top < 0 || iy_top >= fb.height) continue;
                fb.at(ix, fb.height - 1 - iy_top) = color;  // the framebuffer's row 0 is the bottom
            }
        }
    }
}

Framebuffer compose_side_by_side(const std::vector<Framebuffer>& panels, const std::vector<std::string>& labels) {
    int width = 0, panel_height = 0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        width += panels[i].width + (i > 0 ? panel_gap : 0);
        panel_height = std::max(panel_height, panels[i].height);
    }
    // Larger text on larger panels; scale 1 is 6 pixels per character.
    int scale = 1;
    for (const Framebuffer& p : panels) scale = std::max(scale, std::min(3, p.width / 128));
    int label_height = 0;
    for (const std::string& l : labels) label_height = std::max(label_height, text_height(l, scale));
    const int strip = label_height + 2 * label_margin;
    Framebuffer out(width, panel_height + strip);
    std::fill(out.color.begin(), out.color.end(), background);

    int x = 0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const Framebuffer& p = panels[i];
        for (int row = 0; row < p.height; ++row)
            for (int col = 0; col < p.width; ++col) out.at(x + col, row) = p.at(col, row);
        if (i < labels.size()) {
            const int tw = text_width(labels[i], scale);
            draw_text(out, x + std::max(0, (p.width - tw) / 2), label_margin, labels[i], scale, text_color);
        }
        x += p.width + panel_gap;
    }
    return out;
}

}  // namespace glim::render
