// The teaching options end to end through the glim binary: --compare,
// --wireframe, --terms files, explain's report and exit statuses, --watch
// (bounded by the hidden --watch-iterations), and their usage errors.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "cli/options.hpp"
#include "tools/png_io.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

const std::string glim_exe = std::string(GLIM_BINARY_DIR) + "/glim";
const std::string sphere = std::string(GLIM_SOURCE_DIR) + "/examples/lecture/lecture_sphere.glim";

fs::path temp_dir() {
    fs::path d = fs::temp_directory_path() / ("glim_teaching_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

int run(const std::string& args, const fs::path& out_file = {}) {
    std::string cmd = glim_exe + " " + args;
    if (!out_file.empty()) cmd += " >" + out_file.string() + " 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

std::string clear_scene(const char* clear_color) {
    return std::string("void display(void) {\n    glClearColor(") + clear_color +
           ");\n    glClear(GL_COLOR_BUFFER_BIT);\n}\n";
}

bool parses(std::vector<std::string> args, std::string* error = nullptr) {
    cli::ParseResult r = cli::parse_options(args);
    if (error) *error = r.error;
    return r.options.has_value();
}

}  // namespace

TEST_CASE("glim render --compare puts labelled panels side by side") {
    const fs::path dir = temp_dir();
    const fs::path out = dir / "compare.png";
    REQUIRE(run("render " + sphere + " --size 200x150 --compare flat,smooth,phong -o " + out.string()) == 0);
    std::optional<tools::Image> img = tools::read_png(out.string());
    REQUIRE(img);
    // Three 200-pixel panels, 4-pixel gaps, and a label strip above them.
    CHECK(img->width == 3 * 200 + 2 * 4);
    CHECK(img->height > 150);
    const int strip = img->height - 150;
    // White label pixels in each panel's strip.
    for (int panel = 0; panel < 3; ++panel) {
        int white = 0;
        for (int y = 0; y < strip; ++y)
            for (int x = panel * 204; x < panel * 204 + 200; ++x)
                if (img->rgba[(static_cast<std::size_t>(y) * img->width + x) * 4] == 255) ++white;
        CHECK(white > 20);
    }
    // The Phong panel equals a plain --shading phong render.
    const fs::path phong = dir / "phong.png";
    REQUIRE(run("render " + sphere + " --size 200x150 --shading phong -o " + phong.string()) == 0);
    std::optional<tools::Image> ref = tools::read_png(phong.string());
    REQUIRE(ref);
    long differ = 0;
    for (int y = 0; y < 150; ++y)
        for (int x = 0; x < 200; ++x)
            for (int k = 0; k < 4; ++k)
                differ += img->rgba[(static_cast<std::size_t>(y + strip) * img->width + 408 + x) * 4 + k] !=
                          ref->rgba[(static_cast<std::size_t>(y) * 200 + x) * 4 + k];
    CHECK(differ == 0);
}

TEST_CASE("glim render --wireframe draws edges in its colour only, and hides hidden ones") {
    const fs::path dir = temp_dir();
    const fs::path plain = dir / "plain.png", wire = dir / "wire.png", all = dir / "all.png";
    const std::string scene = std::string(GLIM_SOURCE_DIR) + "/examples/lecture/flat_gouraud_phong.glim ";
    REQUIRE(run("render " + scene + "-o " + plain.string()) == 0);
    REQUIRE(run("render " + scene + "--wireframe -o " + wire.string()) == 0);
    REQUIRE(run("render " + scene + "--wireframe=all -o " + all.string()) == 0);
    auto a = tools::read_png(plain.string()), b = tools::read_png(wire.string()), c = tools::read_png(all.string());
    REQUIRE((a && b && c));
    long changed = 0, changed_all = 0, foreign = 0;
    for (std::size_t i = 0; i < a->rgba.size(); i += 4) {
        const bool db = std::equal(&a->rgba[i], &a->rgba[i] + 4, &b->rgba[i]) == false;
        const bool dc = std::equal(&a->rgba[i], &a->rgba[i] + 4, &c->rgba[i]) == false;
        changed += db;
        changed_all += dc;
        if (db && !(b->rgba[i] == 255 && b->rgba[i + 1] == 220 && b->rgba[i + 2] == 0)) ++foreign;
    }
    std::printf("wireframe: %ld edge pixels with depth, %ld without\n", changed, changed_all);
    CHECK(changed > 500);
    CHECK(foreign == 0);
    CHECK(changed_all > changed);  // the back of the spheres shows through
}

TEST_CASE("glim render --terms writes one image per term next to the output") {
    const fs::path dir = temp_dir();
    const fs::path out = dir / "t.png";
    for (const char* t : {"ambient", "diffuse", "specular", "emission"}) fs::remove(dir / ("t-" + std::string(t) + ".png"));
    REQUIRE(run("render " + sphere + " --size 64x64 --terms diffuse,specular -o " + out.string()) == 0);
    CHECK(fs::exists(out));
    CHECK(fs::exists(dir / "t-diffuse.png"));
    CHECK(fs::exists(dir / "t-specular.png"));
    CHECK_FALSE(fs::exists(dir / "t-ambient.png"));
    CHECK_FALSE(fs::exists(dir / "t-emission.png"));
}

TEST_CASE("explain prints the report and checks its own answer") {
    const fs::path dir = temp_dir();
    const fs::path out = dir / "explain.txt";
    REQUIRE(run("explain " + sphere + " 128 128 --size 256x256", out) == 0);
    const std::string text = slurp(out);
    CHECK(text.find("gluSphere(sphere, 1.5, 48, 24);") != std::string::npos);  // the drawing call's line
    CHECK(text.find("lecture_sphere.glim:56:") != std::string::npos);
    CHECK(text.find("GL_LIGHT0 (directional)") != std::string::npos);
    CHECK(text.find("N.L = ") != std::string::npos);
    CHECK(text.find("(match)") != std::string::npos);
    CHECK(text.find("MISMATCH") == std::string::npos);

    // --y-down: image row 0 is GL row 255.
    REQUIRE(run("explain " + sphere + " 3 0 --y-down --size 256x256", out) == 0);
    CHECK(slurp(out).find("pixel (3, 255)") != std::string::npos);
    REQUIRE(run("explain " + sphere + " 100 100 --shading smooth --size 256x256", out) == 0);
    CHECK(slurp(out).find("interpolated: w0 c0 + w1 c1 + w2 c2") != std::string::npos);
    CHECK(run("explain " + sphere + " 256 0 --size 256x256", out) == 2);  // outside the image
    CHECK(slurp(out).find("outside the 256x256 image") != std::string::npos);
}

TEST_CASE("glim render --watch renders again when the scene changes and survives errors") {
    const fs::path dir = temp_dir();
    const fs::path scene = dir / "watched.glim", out = dir / "watched.png", log = dir / "watch.log";
    fs::remove(out);
    write_file(scene, clear_scene("1.0f, 0.0f, 0.0f, 1.0f"));
    std::atomic<int> status{-1};
    // Three renders: the red original, a broken edit, a blue fix. `timeout`
    // bounds the test if the watcher never sees a change.
    std::thread watcher([&] {
        const std::string cmd = "timeout 60 " + glim_exe + " render " + scene.string() + " -o " + out.string() +
                                " --size 8x8 --watch --watch-iterations 3 >" + log.string() + " 2>&1";
        const int st = std::system(cmd.c_str());
        status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    });
    auto wait_for = [&](auto done) {
        for (int i = 0; i < 300 && !done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
        return done();
    };
    auto count = [&](const char* what) {
        const std::string text = slurp(log);
        int n = 0;
        for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
        return n;
    };
    REQUIRE(wait_for([&] { return count("glim: rendered") == 1; }));
    std::optional<tools::Image> red = tools::read_png(out.string());
    REQUIRE(red);
    CHECK(red->rgba[0] == 255);
    CHECK(red->rgba[2] == 0);

    write_file(scene, "void display(void) {\n    glClear(GL_COLOR_BUFFER_BIT)\n}\n");  // missing ';'
    REQUIRE(wait_for([&] { return count("the render failed") == 1; }));
    CHECK(slurp(log).find("error") != std::string::npos);  // the diagnostic itself
    std::optional<tools::Image> kept = tools::read_png(out.string());
    REQUIRE(kept);
    CHECK(kept->rgba == red->rgba);  // the previous image stays

    write_file(scene, clear_scene("0.0f, 0.0f, 1.0f, 1.0f"));
    watcher.join();
    CHECK(status == 0);
    CHECK(count("glim: rendered") == 2);
    std::optional<tools::Image> blue = tools::read_png(out.string());
    REQUIRE(blue);
    CHECK(blue->rgba[0] == 0);
    CHECK(blue->rgba[2] == 255);
}

TEST_CASE("teaching options: usage errors") {
    std::string err;
    CHECK(parses({"render", "s.glim", "-o", "o.png", "--terms", "ambient,diffuse,specular,emission"}));
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--terms", "ambient,glow"}, &err));
    CHECK(err.find("'glow'") != std::string::npos);
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--terms", "diffuse,diffuse"}, &err));
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--terms"}, &err));
    CHECK(err.find("needs a value") != std::string::npos);
    CHECK(parses({"render", "s.glim", "-o", "o.png", "--compare", "flat,gouraud,phong"}));
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--compare", "flat,"}, &err));
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--compare", "flat", "--shading", "phong"}, &err));
    CHECK(err.find("--shading") != std::string::npos);
    CHECK(parses({"render", "--wireframe", "s.glim", "-o", "o.png"}));  // no value: the scene may follow
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--wireframe=yes"}, &err));
    CHECK_FALSE(parses({"render", "-", "-o", "o.png", "--watch"}, &err));
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--watch-iterations", "2"}, &err));
    CHECK_FALSE(parses({"check", "s.glim", "--terms", "diffuse"}, &err));
    CHECK(err.find("glim render only") != std::string::npos);
    CHECK(parses({"explain", "s.glim", "10", "20", "--size", "64x64", "--shading", "flat", "--y-down"}));
    CHECK_FALSE(parses({"explain", "s.glim", "10"}, &err));
    CHECK(err.find("SCENE X Y") != std::string::npos);
    CHECK_FALSE(parses({"explain", "s.glim", "10", "x"}, &err));
    CHECK_FALSE(parses({"explain", "s.glim", "1", "2", "3"}, &err));
    CHECK_FALSE(parses({"explain", "s.glim", "1", "2", "-o", "x.png"}, &err));
    CHECK_FALSE(parses({"render", "s.glim", "-o", "o.png", "--y-down"}, &err));
}
