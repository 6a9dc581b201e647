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

Framebuffer compose_side_by_side(const std::vector<Framebuffer>& panels, const std::vector<std::string>& labels,
                                 LabelPlace place) {
    int width = 0, panel_height = 0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        width += panels[i].width + (i > 0 ? panel_gap : 0);
        panel_height = std::max(panel_height, panels[i].height);
    }
    // Larger text on larger panels; scale 1 is 6 pixels per character.
    int scale = 1;
    for (const Framebuffer& p : panels) scale = std::max(scale, label_scale_for(p.width));
    int label_height = 0;
    for (const std::string& l : labels) label_height = std::max(label_height, text_height(l, scale));
    const int strip = label_height + 2 * label_margin;
    Framebuffer out(width, panel_height + strip);
    std::fill(out.color.begin(), out.color.end(), background);

    // Rows from the bottom (the framebuffer's row 0); label rows from the top (draw_text's).
    const int panel_row = place == LabelPlace::above ? 0 : strip;
    const int label_top = place == LabelPlace::above ? label_margin : panel_height + label_margin;
    int x = 0;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const Framebuffer& p = panels[i];
        const int row0 = place == LabelPlace::above ? panel_row : panel_row + panel_height - p.height;
        for (int row = 0; row < p.height; ++row)
            for (int col = 0; col < p.width; ++col) out.at(x + col, row0 + row) = p.at(col, row);
        if (i < labels.size()) {
            const int tw = text_width(labels[i], scale);
            draw_text(out, x + std::max(0, (p.width - tw) / 2), label_top, labels[i], scale, text_color);
        }
        x += p.width + panel_gap;
    }
    return out;
}

Framebuffer compose_rows(const std::vector<Framebuffer>& rows) {
    int width = 0, height = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        width = std::max(width, rows[i].width);
        height += rows[i].height + (i > 0 ? panel_gap : 0);
    }
    Framebuffer out(width, height);
    std::fill(out.color.begin(), out.color.end(), background);
    int top = height;  // the framebuffer's row just above the next image
    for (const Framebuffer& r : rows) {
        top -= r.height;
        for (int row = 0; row < r.height; ++row)
            for (int col = 0; col < r.width; ++col) out.at(col, top + row) = r.at(col, row);
        top -= panel_gap;
    }
    return out;
}

std::vector<Viewport> scene_panels(const Scene& scene) {
    std::vector<Viewport> out;
    auto add = [&](std::uint32_t state) {
        if (state >= scene.states.size()) return;
        const Viewport& v = scene.states[state].viewport;
        const int x0 = std::max(v.x, 0), y0 = std::max(v.y, 0);
        const int x1 = static_cast<int>(std::min<long long>(static_cast<long long>(v.x) + v.width, scene.width));
        const int y1 = static_cast<int>(std::min<long long>(static_cast<long long>(v.y) + v.height, scene.height));
        if (x1 <= x0 || y1 <= y0) return;
        const Viewport clipped{x0, y0, x1 - x0, y1 - y0};
        for (const Viewport& o : out)
            if (o.x == clipped.x && o.y == clipped.y && o.width == clipped.width && o.height == clipped.height) return;
        out.push_back(clipped);
    };
    for (const Command& c : scene.commands) {
        if (c.kind == Command::Kind::draw && c.index < scene.batches.size()) add(scene.batches[c.index].state);
        if (c.kind == Command::Kind::lines && c.index < scene.line_batches.size()) add(scene.line_batches[c.index].state);
        if (c.kind == Command::Kind::points && c.index < scene.point_batches.size())
            add(scene.point_batches[c.index].state);
    }
    if (out.empty() && scene.width > 0 && scene.height > 0) out.push_back({0, 0, scene.width, scene.height});
    std::stable_sort(out.begin(), out.end(), [](const Viewport& a, const Viewport& b) {
        return a.y + a.height != b.y + b.height ? a.y + a.height > b.y + b.height : a.x < b.x;
    });
    return out;
}

Framebuffer label_panels(const Framebuffer& fb, const std::vector<Viewport>& panels,
                         const std::vector<std::string>& labels) {
    std::vector<Framebuffer> rows, row;
    std::vector<std::string> row_labels;
    auto flush = [&] {
        if (row.empty()) return;
        rows.push_back(compose_side_by_side(row, row_labels, LabelPlace::below));
        row.clear();
        row_labels.clear();
    };
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const Viewport& v = panels[i];
        if (i > 0 && v.y + v.height != panels[i - 1].y + panels[i - 1].height) flush();
        Framebuffer p(v.width, v.height);
        for (int y = 0; y < v.height; ++y)
            for (int x = 0; x < v.width; ++x)
                p.at(x, y) = v.x + x < fb.width && v.y + y < fb.height ? fb.at(v.x + x, v.y + y) : background;
        row.push_back(std::move(p));
        row_labels.push_back(i < labels.size() ? labels[i] : std::string());
    }
    flush();
    return compose_rows(rows);
}

}  // namespace glim::render
