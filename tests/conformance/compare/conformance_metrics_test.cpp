// The conformance metrics on small hand-made images whose figures are
// computed by hand.
#include <catch2/catch.hpp>

#include "tests/conformance/compare/image_compare.hpp"

using glim::conformance::compare;
using glim::conformance::Image;
using glim::conformance::passes;
using glim::conformance::Rgba8;

namespace {

Image filled(int w, int h, Rgba8 c)
{
    Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
    for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = c[i % 4];
    return img;
}

void set(Image& img, int x, int y, Rgba8 c)
{
    for (int k = 0; k < 4; ++k) img.rgba[(std::size_t(y) * img.width + x) * 4 + k] = c[k];
}

}  // namespace

TEST_CASE("identical images have zero figures and pass")
{
    Image a = filled(10, 10, {10, 20, 30, 255});
    auto m = compare(a, a, {0, 0, 0, 255});
    CHECK(m.mean_abs_diff == 0);
    CHECK(m.fraction_over_2 == 0);
    CHECK(m.coverage_diff == 0);
    CHECK(passes(m));
}

TEST_CASE("mean is over all four channels of every pixel")
{
    Image a = filled(10, 10, {100, 100, 100, 255});
    Image b = a;
    set(b, 3, 4, {110, 100, 100, 255});  // one channel off by 10
    auto m = compare(a, b, {0, 0, 0, 255});
    CHECK(m.mean_abs_diff == Approx(10.0 / 400.0));
    CHECK(m.pixels_over_2 == 1);
    CHECK(m.fraction_over_2 == Approx(0.01));
    CHECK(m.max_channel_diff == 10);
    CHECK(m.coverage_mismatches == 0);  // both drawn
    CHECK_FALSE(passes(m));             // 1% > 0.3%
}

TEST_CASE("differences of 2 do not count as over 2")
{
    Image a = filled(4, 4, {100, 100, 100, 255});
    Image b = filled(4, 4, {102, 98, 100, 253});
    auto m = compare(a, b, {0, 0, 0, 255});
    CHECK(m.pixels_over_2 == 0);
    CHECK(m.mean_abs_diff == Approx(1.5));
    CHECK_FALSE(passes(m));  // mean 1.5 > 0.3
}

TEST_CASE("coverage counts pixels drawn in one image only")
{
    const Rgba8 bg{0, 0, 255, 255};
    Image a = filled(100, 100, bg);
    Image b = a;
    set(b, 0, 0, {200, 0, 0, 255});   // drawn in b only
    set(a, 1, 0, {0, 0, 254, 255});   // drawn in a only, but within 2 of the background
    auto m = compare(a, b, bg);
    CHECK(m.coverage_mismatches == 1);
    CHECK(m.coverage_diff == Approx(1e-4));
    CHECK(passes(m));  // 0.01% coverage, 0.01% over 2, tiny mean

    set(b, 5, 5, {0, 255, 0, 255});
    auto m2 = compare(a, b, bg);
    CHECK(m2.coverage_mismatches == 2);
    CHECK(m2.coverage_diff == Approx(2e-4));
}

TEST_CASE("thresholds are inclusive")
{
    glim::conformance::Metrics m;
    m.mean_abs_diff = 0.3;
    m.fraction_over_2 = 0.003;
    m.coverage_diff = 0.0005;
    CHECK(passes(m));
    m.coverage_diff = 0.00051;
    CHECK_FALSE(passes(m));
}

TEST_CASE("the heatmap marks coverage, large and small differences")
{
    const Rgba8 bg{0, 0, 0, 255};
    Image a = filled(3, 1, bg);
    Image b = a;
    set(a, 0, 0, {255, 255, 255, 255});  // coverage mismatch
    set(a, 1, 0, {1, 0, 0, 255});        // small difference (also within 2 of bg)
    auto h = glim::conformance::diff_heatmap(a, b, bg);
    CHECK(h.pixel(0, 0)[0] == 255);
    CHECK(h.pixel(0, 0)[2] == 255);
    CHECK(h.pixel(1, 0)[2] == 255);
    CHECK(h.pixel(1, 0)[0] == 0);
    CHECK(h.pixel(2, 0)[0] == 0);
}
