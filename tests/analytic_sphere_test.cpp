// Beyond Mesa: glim's renders of gluSphere against an exact ray-cast sphere.
// Phong must converge as the tessellation grows, at about the O(h^2) rate of
// interpolating normals across facets, and Gouraud and flat must stay worse
// at every tessellation, as the lecture says.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "tools/png_io.hpp"
#include "tools/sphere_reference.hpp"

using namespace glim::tools;
namespace fs = std::filesystem;

namespace {

ImageError render_and_compare(const SphereScene& s, const Image& reference, int slices, const char* mode,
                              const fs::path& dir) {
    std::string stem = std::string(mode) + "_" + std::to_string(slices);
    fs::path script = dir / (stem + ".glim");
    fs::path png = dir / (stem + ".png");
    std::ofstream(script) << sphere_script(s, slices, slices / 2, mode);
    std::string cmd = std::string(GLIM_BINARY_DIR) + "/glim render " + script.string() + " -o " + png.string() +
                      " --size " + std::to_string(s.width) + "x" + std::to_string(s.height);
    INFO(cmd);
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::optional<Image> img = read_png(png.string());
    REQUIRE(img);
    return compare_to_reference(reference, *img);
}

}  // namespace

TEST_CASE("gluSphere converges to the analytic sphere, Phong fastest", "[analytic]") {
    SphereScene s;
    Image reference = render_sphere_reference(s);
    fs::path dir = fs::temp_directory_path() / ("glim_analytic_" + std::to_string(::getpid()));
    fs::create_directories(dir);

    const int tessellations[] = {8, 16, 32, 64, 128};
    const char* modes[] = {"GL_FLAT", "GL_SMOOTH", "GL_PHONG_WIN"};
    std::map<std::string, std::map<int, ImageError>> err;
    std::printf("analytic sphere %dx%d: mean |error| (max) over covered pixels, 0-255 units\n", s.width, s.height);
    std::printf("%-10s %-18s %-18s %-18s %s\n", "slices", "flat", "gouraud", "phong", "coverage diff (phong)");
    for (int n : tessellations) {
        for (const char* m : modes) err[m][n] = render_and_compare(s, reference, n, m, dir);
        auto cell = [&](const char* m) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.3f (%d)", err[m][n].mean, err[m][n].max);
            return std::string(buf);
        };
        std::printf("%3dx%-6d %-18s %-18s %-18s %llu\n", n, n / 2, cell("GL_FLAT").c_str(), cell("GL_SMOOTH").c_str(),
                    cell("GL_PHONG_WIN").c_str(), static_cast<unsigned long long>(err["GL_PHONG_WIN"][n].coverage_diff));
    }
    fs::remove_all(dir);

    for (int n : tessellations) {
        INFO("slices " << n);
        // At every tessellation, per-pixel normals beat interpolated colours,
        // which beat one colour per facet.
        CHECK(err["GL_PHONG_WIN"][n].mean < err["GL_SMOOTH"][n].mean);
        CHECK(err["GL_SMOOTH"][n].mean < err["GL_FLAT"][n].mean);
    }
    // Phong's error falls at every doubling, and by about 4: the interpolated
    // normal's error is O(h^2) in the facet size h. Below 0.05 units the
    // differences are single 8-bit rounding flips, which do not scale with h.
    for (std::size_t i = 0; i + 1 < std::size(tessellations); ++i) {
        double a = err["GL_PHONG_WIN"][tessellations[i]].mean, b = err["GL_PHONG_WIN"][tessellations[i + 1]].mean;
        INFO("slices " << tessellations[i] << " -> " << tessellations[i + 1] << ": " << a << " -> " << b);
        CHECK(b < a);
        if (a > 0.05) CHECK(a / b >= 3.0);
    }
    // At 128x64 Phong is within rounding of the exact sphere (measured 0.028
    // mean, max 3 on this machine).
    CHECK(err["GL_PHONG_WIN"][128].mean < 0.1);
    CHECK(err["GL_PHONG_WIN"][128].max <= 4);
}
