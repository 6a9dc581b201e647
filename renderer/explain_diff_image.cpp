// glim diff's images: the per-pixel difference of two renders, its worst
// region and the heat map.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "renderer/explain_diff.hpp"

namespace glim::render {

double ImageDifference::share() const {
    const double pixels = static_cast<double>(width) * height;
    return pixels > 0 ? static_cast<double>(differing) / pixels : 0.0;
}

namespace {

int channel_delta(const RGBA8& p, const RGBA8& q) {
    return std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
}

/// The worst region: the grid square with the largest excess over the tolerance, and its worst pixel.
void find_worst_region(ImageDifference& d) {
    const int n = diff_region_size;
    const int cols = (d.width + n - 1) / n, rows = (d.height + n - 1) / n;
    std::vector<std::uint64_t> excess(static_cast<std::size_t>(cols) * rows, 0), count(excess.size(), 0);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const int v = d.delta[static_cast<std::size_t>(y) * d.width + x];
            if (v <= d.tolerance) continue;
            const std::size_t r = static_cast<std::size_t>(y / n) * cols + x / n;
            excess[r] += static_cast<std::uint64_t>(v - d.tolerance);
            ++count[r];
        }
    std::size_t best = 0;
    for (std::size_t r = 1; r < excess.size(); ++r)
        if (excess[r] > excess[best]) best = r;
    if (excess.empty() || excess[best] == 0) return;
    d.has_worst = true;
    d.region_x = static_cast<int>(best % cols) * n;
    d.region_y = static_cast<int>(best / cols) * n;
    d.region_w = std::min(n, d.width - d.region_x);
    d.region_h = std::min(n, d.height - d.region_y);
    d.region_differing = count[best];
    int worst = -1;
    for (int y = d.region_y; y < d.region_y + d.region_h; ++y)
        for (int x = d.region_x; x < d.region_x + d.region_w; ++x) {
            const int v = d.delta[static_cast<std::size_t>(y) * d.width + x];
            if (v > worst) {
                worst = v;
                d.worst_x = x;
                d.worst_y = y;
            }
        }
}

std::uint8_t mix(int a, int b, float t) {
    return static_cast<std::uint8_t>(std::lround(static_cast<float>(a) + (static_cast<float>(b - a)) * t));
}

/// Dark red, orange, pale yellow at t = 0, 0.5, 1.
RGBA8 heat_color(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    if (t < 0.5f) {
        const float u = 2.0f * t;
        return {mix(150, 255, u), mix(0, 140, u), mix(30, 0, u), 255};
    }
    const float u = 2.0f * t - 1.0f;
    return {255, mix(140, 255, u), mix(0, 170, u), 255};
}

}  // namespace

ImageDifference compare_images(const Framebuffer& a, const Framebuffer& b, int tolerance) {
    ImageDifference d;
    d.tolerance = std::clamp(tolerance, 0, 255);
    if (a.width != b.width || a.height != b.height) return d;
    d.width = a.width;
    d.height = a.height;
    d.delta.resize(static_cast<std::size_t>(d.width) * d.height);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const int v = channel_delta(a.at(x, y), b.at(x, y));
            d.delta[static_cast<std::size_t>(y) * d.width + x] = static_cast<std::uint8_t>(v);
            d.largest = std::max(d.largest, v);
            if (v > d.tolerance) ++d.differing;
        }
    find_worst_region(d);
    return d;
}

Framebuffer heat_map(const Framebuffer& a, const ImageDifference& d) {
    Framebuffer out(d.width, d.height);
    if (a.width != d.width || a.height != d.height) return out;
    const float range = static_cast<float>(std::max(1, 255 - d.tolerance));
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const int v = d.delta[static_cast<std::size_t>(y) * d.width + x];
            if (v > d.tolerance) {
                out.at(x, y) = heat_color(std::sqrt(static_cast<float>(v - d.tolerance) / range));
                continue;
            }
            // Rec. 601 luma, dimmed, so that the picture stays recognisable under the colours.
            const RGBA8 c = a.at(x, y);
            const auto grey = static_cast<std::uint8_t>((299 * c.r + 587 * c.g + 114 * c.b) / 1000 * 35 / 100);
            out.at(x, y) = {grey, grey, grey, 255};
        }
    if (!d.has_worst) return out;
    const RGBA8 cyan{0, 230, 255, 255};
    const int x0 = std::max(0, d.region_x - 1), y0 = std::max(0, d.region_y - 1);
    const int x1 = std::min(d.width - 1, d.region_x + d.region_w), y1 = std::min(d.height - 1, d.region_y + d.region_h);
    for (int x = x0; x <= x1; ++x) out.at(x, y0) = out.at(x, y1) = cyan;
    for (int y = y0; y <= y1; ++y) out.at(x0, y) = out.at(x1, y) = cyan;
    return out;
}

}  // namespace glim::render
