#include "tests/conformance/compare/image_compare.hpp"

#include <algorithm>
#include <cstdlib>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace glim::conformance {

namespace {

int max_diff(const std::uint8_t* p, const std::uint8_t* q)
{
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(p[c]) - int(q[c])));
    return d;
}

bool is_background(const std::uint8_t* p, const Rgba8& bg)
{
    return p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2] && p[3] == bg[3];
}

bool coverage_mismatch(const std::uint8_t* p, const std::uint8_t* q, const Rgba8& bg)
{
    bool p_bg = is_background(p, bg), q_bg = is_background(q, bg);
    if (p_bg == q_bg) return false;
    const std::uint8_t* drawn = p_bg ? q : p;
    return max_diff(drawn, bg.data()) > 2;
}

}  // namespace

Metrics compare(const Image& a, const Image& b, const Rgba8& background)
{
    Metrics m;
    const std::size_t pixels = std::size_t(a.width) * a.height;
    if (pixels == 0) return m;
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* p = &a.rgba[i * 4];
        const std::uint8_t* q = &b.rgba[i * 4];
        int d = 0;
        for (int c = 0; c < 4; ++c) {
            int e = std::abs(int(p[c]) - int(q[c]));
            sum += std::uint64_t(e);
            d = std::max(d, e);
        }
        m.max_channel_diff = std::max(m.max_channel_diff, d);
        if (d > 2) ++m.pixels_over_2;
        if (coverage_mismatch(p, q, background)) ++m.coverage_mismatches;
    }
    m.mean_abs_diff = double(sum) / double(pixels * 4);
    m.fraction_over_2 = double(m.pixels_over_2) / double(pixels);
    m.coverage_diff = double(m.coverage_mismatches) / double(pixels);
    return m;
}

bool passes(const Metrics& m, const Thresholds& t)
{
    return m.mean_abs_diff <= t.max_mean_abs_diff && m.fraction_over_2 <= t.max_fraction_over_2 &&
           m.coverage_diff <= t.max_coverage_diff;
}

Image diff_heatmap(const Image& a, const Image& b, const Rgba8& background)
{
    Image out{a.width, a.height, std::vector<std::uint8_t>(a.rgba.size())};
    const std::size_t pixels = std::size_t(a.width) * a.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* p = &a.rgba[i * 4];
        const std::uint8_t* q = &b.rgba[i * 4];
        std::uint8_t* o = &out.rgba[i * 4];
        int d = max_diff(p, q);
        if (coverage_mismatch(p, q, background)) {
            o[0] = 255, o[1] = 0, o[2] = 255;
        } else if (d > 2) {
            o[0] = std::uint8_t(std::min(255, 128 + 4 * d)), o[1] = 0, o[2] = 0;
        } else if (d > 0) {
            o[0] = 0, o[1] = 0, o[2] = 255;
        } else {
            // Luminance of the agreed image at a quarter, for orientation.
            int y = (p[0] * 77 + p[1] * 150 + p[2] * 29) >> 10;
            o[0] = o[1] = o[2] = std::uint8_t(y);
        }
        o[3] = 255;
    }
    return out;
}

bool read_png(const std::string& path, Image& out, std::string& error)
{
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) {
        error = path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "cannot read");
        return false;
    }
    out.width = w;
    out.height = h;
    out.rgba.assign(data, data + std::size_t(w) * h * 4);
    stbi_image_free(data);
    return true;
}

bool write_png(const std::string& path, const Image& image)
{
    return stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(), image.width * 4) != 0;
}

}  // namespace glim::conformance
