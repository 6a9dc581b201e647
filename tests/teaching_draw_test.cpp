// glim explain --draw: the vectors at a pixel are those of the lighting
// equation explain reports (N, L) and the lecture's formulas for the others
// (V, R = 2 (N.L) N - L, H = (L + V) / |L + V|), recomputed here; their
// arrows end where the tips project (by hand, with the scene's projection and
// viewport) in the camera panel, and N stands straight up in the side view;
// several lights get numbered labels; the CLI writes the figure and refuses
// a background pixel.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>

#include "renderer/explain_draw.hpp"
#include "renderer/render.hpp"
#include "teaching_scenes.hpp"
#include "tools/png_io.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

const std::string lecture = std::string(GLIM_SOURCE_DIR) + "/examples/lecture/";

const render::FigureVector* find(const std::vector<render::FigureVector>& vs, const std::string& label) {
    for (const render::FigureVector& v : vs)
        if (v.label == label) return &v;
    return nullptr;
}

void check_vec(const glm::vec3& got, const glm::vec3& want) {
    CHECK(got.x == Approx(want.x).margin(1e-5));
    CHECK(got.y == Approx(want.y).margin(1e-5));
    CHECK(got.z == Approx(want.z).margin(1e-5));
}

/// Some pixel within `r` of window (x, y) (row 0 at the bottom) of `fb` has colour `c`.
bool near_color(const render::Framebuffer& fb, double x, double y, int r, render::RGBA8 c) {
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int px = static_cast<int>(std::floor(x)) + dx, py = static_cast<int>(std::floor(y)) + dy;
            if (px >= 0 && py >= 0 && px < fb.width && py < fb.height && fb.at(px, py) == c) return true;
        }
    return false;
}

}  // namespace

TEST_CASE("explain --draw: the vectors are the equation's, and their arrows end where they project") {
    std::optional<render::Scene> scene = test::load_scene(lecture + "lecture_sphere.glim", 256, 256);
    REQUIRE(scene);
    const render::PixelExplanation e = render::explain_pixel(*scene, {}, 150, 160).value();
    REQUIRE(e.source.drawn);
    REQUIRE(e.shading == render::ShadeModel::phong);
    const std::vector<render::FigureVector> vs = render::figure_vectors(*scene, e);
    REQUIRE(vs.size() == 5);  // N, V, and L, R, H of the one light
    const glm::vec3 n = e.fragment.normal_eye, l = glm::normalize(glm::vec3(3.0f, 3.0f, 3.0f)), v(0, 0, 1);
    check_vec(find(vs, "N")->direction, n);
    check_vec(find(vs, "V")->direction, v);
    check_vec(find(vs, "L")->direction, l);
    check_vec(find(vs, "R")->direction, 2.0f * glm::dot(n, l) * n - l);
    check_vec(find(vs, "H")->direction, glm::normalize(l + v));
    check_vec(find(vs, "H")->direction, e.fragment.lights.at(0).half_or_reflect);  // explain's own H

    const float length = 0.8f;
    const render::VectorFigure fig = render::draw_vector_figure(*scene, {}, e, length);
    REQUIRE(fig.ok);
    // Two 256-pixel panels, a 4-pixel gap, a label strip above.
    REQUIRE(fig.image.width == 2 * 256 + 4);
    REQUIRE(fig.image.height > 256);
    // Each tip, projected by hand with gluPerspective(40, 1, 1, 20) and the 256x256 viewport.
    const double fy = 1.0 / std::tan(20.0 * M_PI / 180.0);
    for (const render::FigureVector& fv : vs) {
        const glm::vec3 tip = fig.point + length * fv.direction;
        const double wx = (fy * tip.x / -tip.z + 1.0) * 128.0, wy = (fy * tip.y / -tip.z + 1.0) * 128.0;
        INFO(fv.label << " tip at window (" << wx << ", " << wy << ")");
        CHECK(near_color(fig.image, wx, wy, 1, fv.color));
    }
    // The side view looks at the point, so it sits at the panel's centre, and N points straight up from it.
    const render::RGBA8 n_color = find(vs, "N")->color;
    const int cx = 256 + 4 + 128, cy = 128;
    int above = 0, elsewhere = 0;
    for (int y = cy + 4; y < 256; ++y) above += fig.image.at(cx, y) == n_color;
    for (int y = 0; y < cy - 4; ++y) elsewhere += fig.image.at(cx, y) == n_color;
    std::printf("explain --draw: side view: %d pixels of N's colour above the point, %d below\n", above, elsewhere);
    CHECK(above > 40);
    CHECK(elsewhere == 0);
}

TEST_CASE("explain --draw numbers the vectors of each light when several are on") {
    std::optional<render::Scene> scene = test::load_scene(lecture + "total_lighting.glim", 256, 256);
    REQUIRE(scene);
    const render::PixelExplanation e = render::explain_pixel(*scene, {}, 128, 128).value();
    REQUIRE(e.source.drawn);
    const std::vector<render::FigureVector> vs = render::figure_vectors(*scene, e);
    int lights = 0;
    for (int i = 0; i < 8; ++i) lights += find(vs, "L" + std::to_string(i)) != nullptr;
    CHECK(lights == 3);
    CHECK(find(vs, "L") == nullptr);
    CHECK(vs.size() == 2 + 3 * 3);
}

TEST_CASE("glim explain --draw writes the figure and refuses a pixel without a lit surface") {
    const fs::path dir = fs::temp_directory_path() / ("glim_draw_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string exe = std::string(GLIM_BINARY_DIR) + "/glim explain " + lecture + "lecture_sphere.glim ";
    const fs::path out = dir / "vectors.png", log = dir / "log.txt";
    int st = std::system((exe + "70 70 --size 128x128 --draw " + out.string() + " >" + log.string()).c_str());
    REQUIRE(WIFEXITED(st));
    CHECK(WEXITSTATUS(st) == 0);
    std::optional<tools::Image> img = tools::read_png(out.string());
    REQUIRE(img);
    CHECK(img->width == 2 * 128 + 4);
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    CHECK(text.str().find("vectors drawn at eye") != std::string::npos);
    // The corner shows the background: no vectors, exit 2, no file.
    const fs::path none = dir / "none.png";
    st = std::system((exe + "0 0 --size 128x128 --draw " + none.string() + " >" + log.string() + " 2>&1").c_str());
    REQUIRE(WIFEXITED(st));
    CHECK(WEXITSTATUS(st) == 2);
    CHECK_FALSE(fs::exists(none));
    fs::remove_all(dir);
}
