// Image comparison for the Mesa conformance suite: the metrics that decide
// whether glim's render matches the reference (tests/scenes/README.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace glim::conformance {

/// RGBA8, top row first (as PNG stores it).
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;

    const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

using Rgba8 = std::array<std::uint8_t, 4>;

struct Metrics {
    double mean_abs_diff = 0;          // mean |a-b| over every pixel and all four channels, 0-255 units
    double fraction_over_2 = 0;        // pixels with |a-b| > 2 in any channel / all pixels
    double coverage_diff = 0;          // pixels drawn in one image only / all pixels
    int max_channel_diff = 0;          // largest |a-b| anywhere
    std::size_t pixels_over_2 = 0;
    std::size_t coverage_mismatches = 0;
};

/// Pass thresholds (issue: renderer, "Conformance against the reference").
struct Thresholds {
    double max_mean_abs_diff = 0.3;
    double max_fraction_over_2 = 0.003;
    double max_coverage_diff = 0.0005;
};

/// A pixel is "drawn" when it differs from the background (the colour the
/// last glClear wrote). It counts as a coverage mismatch when it is exactly
/// the background in one image and differs from it by more than 2 in some
/// channel in the other, so shading differences near the background colour
/// are colour errors, not coverage errors. Images must have the same size.
Metrics compare(const Image& a, const Image& b, const Rgba8& background);

bool passes(const Metrics& m, const Thresholds& t = {});

/// Heatmap of where a and b differ: dimmed reference luminance where they
/// agree, blue for differences of 1-2, red (brighter with the difference)
/// above 2, magenta for coverage mismatches.
Image diff_heatmap(const Image& a, const Image& b, const Rgba8& background);

bool read_png(const std::string& path, Image& out, std::string& error);
bool write_png(const std::string& path, const Image& image);

}  // namespace glim::conformance
