// The gallery (docs/gallery.md) against what the examples render: the one
// documented command, tools/render_gallery.sh, run into a temporary folder,
// makes every committed image pixel for pixel and no image that is not
// committed; every lecture example has its labels, its image and its entry
// in the gallery and in the lecture notes; every line of script the gallery
// quotes is in its example; --labels cuts a render into its panels.
#include <catch2/catch.hpp>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "renderer/compose.hpp"
#include "renderer/render.hpp"
#include "teaching_scenes.hpp"
#include "tools/png_io.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

const fs::path source = GLIM_SOURCE_DIR;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string trim(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<std::string> lecture_examples() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(source / "examples/lecture"))
        if (e.path().extension() == ".glim") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace

TEST_CASE("tools/render_gallery.sh makes exactly the committed gallery images") {
    const fs::path out = fs::temp_directory_path() / ("glim_gallery_" + std::to_string(::getpid()));
    fs::remove_all(out);
    fs::create_directories(out);
    const std::string cmd = "sh " + (source / "tools/render_gallery.sh").string() + " " + GLIM_BINARY_DIR +
                            "/glim " + out.string() + " >" + (out / "log.txt").string() + " 2>&1";
    const int st = std::system(cmd.c_str());
    INFO(slurp(out / "log.txt"));
    REQUIRE(WIFEXITED(st));
    REQUIRE(WEXITSTATUS(st) == 0);

    std::set<std::string> made, committed;
    for (const auto& e : fs::directory_iterator(out))
        if (e.path().extension() == ".png") made.insert(e.path().filename().string());
    for (const auto& e : fs::directory_iterator(source / "docs/images"))
        if (e.path().extension() == ".png") committed.insert(e.path().filename().string());
    CHECK(made == committed);  // no image missing, none left over from an old gallery
    long compared = 0;
    std::uintmax_t bytes = 0;
    for (const std::string& name : made) {
        if (!committed.count(name)) continue;
        INFO(name << ": regenerate the gallery with tools/render_gallery.sh");
        std::optional<tools::Image> a = tools::read_png((out / name).string());
        std::optional<tools::Image> b = tools::read_png((source / "docs/images" / name).string());
        REQUIRE(a);
        REQUIRE(b);
        CHECK(a->width == b->width);
        CHECK(a->height == b->height);
        CHECK(bool(a->rgba == b->rgba));
        compared += static_cast<long>(a->rgba.size() / 4);
        bytes += fs::file_size(source / "docs/images" / name);
    }
    std::printf("gallery: %zu images, %ld pixels compared, %ju bytes committed\n", made.size(), compared, bytes);
    CHECK(made.size() >= lecture_examples().size() + 5);
    CHECK(bytes < 2'500'000);  // committed images stay small
    fs::remove_all(out);
}

TEST_CASE("every lecture example has labels, 320-pixel panels, and its place in the gallery and the lecture notes") {
    const std::string gallery = slurp(source / "docs/gallery.md");
    const std::string lecture = slurp(source / "docs/lecture.md");
    for (const std::string& name : lecture_examples()) {
        INFO(name);
        const fs::path path = source / "examples/lecture" / (name + ".glim");
        const std::string text = slurp(path);
        const bool labelled = text.find("\n// labels: ") != std::string::npos || text.rfind("// labels: ", 0) == 0;
        CHECK(labelled);
        CHECK(gallery.find("### `" + name + ".glim`") != std::string::npos);
        CHECK(gallery.find("](images/" + name + ".png)") != std::string::npos);
        CHECK(lecture.find("examples/lecture/" + name + ".glim") != std::string::npos);
        // At its own size (its glutInitWindowSize), every panel is at least 320 pixels square.
        SourceFile file(path.string(), text);
        DiagnosticSink sink;
        interp::SceneOptions options;
        std::ostringstream printed;
        options.run.output = &printed;
        interp::SceneBuild built = interp::build_scene(file, options, sink);
        REQUIRE(built.ok());
        for (const render::Viewport& v : render::scene_panels(built.scene)) {
            CHECK(v.width >= 320);
            CHECK(v.height >= 320);
        }
    }
    // And every scene the lecture notes name exists.
    std::size_t at = 0;
    int named = 0;
    const std::string prefix = "examples/lecture/";
    while ((at = lecture.find(prefix, at)) != std::string::npos) {
        std::size_t end = at + prefix.size();
        while (end < lecture.size() && (std::isalnum(static_cast<unsigned char>(lecture[end])) || lecture[end] == '_'))
            ++end;
        if (lecture.compare(end, 5, ".glim") == 0) {
            const std::string rel = lecture.substr(at, end + 5 - at);
            INFO(rel);
            CHECK(fs::exists(source / rel));
            ++named;
        }
        at = end;
    }
    CHECK(named >= 14);
}

TEST_CASE("every line of script the gallery quotes is in its example") {
    const std::vector<std::string> doc = lines_of(slurp(source / "docs/gallery.md"));
    int quoted = 0, entries = 0;
    for (std::size_t i = 0; i < doc.size(); ++i) {
        if (doc[i].rfind("### `", 0) != 0) continue;
        const std::string name = doc[i].substr(5, doc[i].find('`', 5) - 5);
        ++entries;
        std::set<std::string> script;
        for (const std::string& l : lines_of(slurp(source / "examples/lecture" / name))) script.insert(trim(l));
        REQUIRE_FALSE(script.empty());
        std::size_t k = i + 1;
        while (k < doc.size() && doc[k] != "```c") ++k;
        REQUIRE(k < doc.size());
        for (++k; k < doc.size() && doc[k] != "```"; ++k) {
            INFO(name << ": " << doc[k]);
            CHECK(script.count(trim(doc[k])) == 1);
            ++quoted;
        }
    }
    std::printf("gallery: %d entries, %d quoted lines found in their examples\n", entries, quoted);
    CHECK(entries == static_cast<int>(lecture_examples().size()));
    CHECK(quoted >= 2 * entries);
}

TEST_CASE("Labelled panels are the scene's viewports in reading order, each labelled underneath") {
    std::optional<render::Scene> scene =
        test::load_scene((source / "examples/lecture/phong_vs_blinn.glim").string(), 640, 640);
    REQUIRE(scene);
    const std::vector<render::Viewport> panels = render::scene_panels(*scene);
    REQUIRE(panels.size() == 4);
    // Top row first (y = 320), left to right; then the bottom row.
    CHECK((panels[0].x == 0 && panels[0].y == 320));
    CHECK((panels[1].x == 320 && panels[1].y == 320));
    CHECK((panels[2].x == 0 && panels[2].y == 0));
    CHECK((panels[3].x == 320 && panels[3].y == 0));
    const render::Framebuffer fb = render::render(*scene);
    const render::Framebuffer out = render::label_panels(fb, panels, {"a", "b", "c", "d"});
    const int strip = (out.height - 4 - 640) / 2;
    REQUIRE(strip > 0);
    CHECK(out.width == 640 + 4);
    // The top-left panel is the render's top-left quarter, moved up by nothing and placed
    // above its label strip; the bottom-right one sits above the last strip.
    long differ = 0;
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x) {
            differ += !(out.at(x, out.height - 320 + y) == fb.at(x, 320 + y));
            differ += !(out.at(324 + x, strip + y) == fb.at(320 + x, y));
        }
    CHECK(differ == 0);
    // A scene that draws in one viewport is one panel: the whole image.
    std::optional<render::Scene> one = test::load_scene((source / "examples/lecture/lecture_sphere.glim").string(), 64, 64);
    REQUIRE(one);
    const std::vector<render::Viewport> whole = render::scene_panels(*one);
    REQUIRE(whole.size() == 1);
    CHECK((whole[0].width == 64 && whole[0].height == 64));
}
