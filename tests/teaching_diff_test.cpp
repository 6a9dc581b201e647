// glim diff: on pairs of scripts that differ in exactly one thing (made from
// examples/grading/reference.glim by one textual edit, checked to apply), the
// first quantity the pixel comparison names is that thing; the image
// comparison's tolerance, worst region and heat map on hand-made images; the
// example class graded end to end through the binary (exit statuses, report,
// heat map); and the command line's usage errors.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "grammar/diagnostics.hpp"
#include "interpreter/build_scene.hpp"
#include "renderer/explain_diff.hpp"
#include "renderer/render.hpp"
#include "tools/png_io.hpp"

namespace fs = std::filesystem;
using namespace glim;
using render::DiffQuantity;

namespace {

const std::string grading = std::string(GLIM_SOURCE_DIR) + "/examples/grading/";
const std::string reference = grading + "reference.glim";
const std::string glim_exe = std::string(GLIM_BINARY_DIR) + "/glim";

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::optional<render::Scene> scene_of(const std::string& name, const std::string& text) {
    SourceFile file(name, text);
    DiagnosticSink sink;
    interp::SceneOptions options;
    std::ostringstream out;
    options.run.output = &out;
    interp::SceneBuild built = interp::build_scene(file, options, sink);
    if (!built.ok()) return std::nullopt;
    return std::move(built.scene);
}

/// The reference with `from` replaced by `to` (which must occur exactly once).
std::string edited(const std::string& from, const std::string& to) {
    std::string text = slurp(reference);
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    text.replace(at, from.size(), to);
    return text;
}

struct Outcome {
    render::ImageDifference image;
    std::vector<render::PixelDifference> pixel;
};

/// What glim diff computes for the reference against `text`.
Outcome diff_against_reference(const std::string& text) {
    std::optional<render::Scene> a = scene_of(reference, slurp(reference));
    std::optional<render::Scene> b = scene_of("variant.glim", text);
    REQUIRE(a);
    REQUIRE(b);
    const render::RenderOptions ro;
    const render::Framebuffer fa = render::render(*a, ro), fb = render::render(*b, ro);
    Outcome out;
    out.image = render::compare_images(fa, fb, 2);
    REQUIRE(out.image.has_worst);
    const int x = out.image.worst_x, y = out.image.worst_y;
    const render::PixelExplanation ea = render::explain_pixel(*a, ro, render::find_pixel_sources(*a, ro), fa, x, y);
    const render::PixelExplanation eb = render::explain_pixel(*b, ro, render::find_pixel_sources(*b, ro), fb, x, y);
    // explain's own check: each explanation reproduces its render's pixel.
    CHECK(ea.rgba8 == ea.rendered);
    CHECK(eb.rgba8 == eb.rendered);
    out.pixel = render::compare_pixels(*a, ea, *b, eb);
    REQUIRE_FALSE(out.pixel.empty());
    return out;
}

bool names(const std::vector<render::PixelDifference>& d, DiffQuantity q) {
    for (const render::PixelDifference& x : d)
        if (x.quantity == q) return true;
    return false;
}

int run(const std::string& args, const fs::path& out_file) {
    const std::string cmd = glim_exe + " " + args + " >" + out_file.string() + " 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

fs::path temp_dir() {
    fs::path d = fs::temp_directory_path() / ("glim_diff_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

}  // namespace

TEST_CASE("glim diff names the light position given before gluLookAt") {
    const std::string look = "    gluLookAt(0.0, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);\n";
    const std::string light = "    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);\n";
    const Outcome o = diff_against_reference(edited(look + "    // After gluLookAt: the light is fixed in the world.\n" + light,
                                                    light + look));
    CHECK(o.image.share() > 0.1);
    CHECK(o.pixel[0].quantity == DiffQuantity::light_position);
    CHECK(o.pixel[0].light == 0);
    // B's light stayed at the eye-space (3, 4, 2); A's is the world's (3, 4, 2) seen from (0, 2, 6).
    CHECK(o.pixel[0].b.x == Approx(3.0f));
    CHECK(o.pixel[0].b.y == Approx(4.0f));
    CHECK(o.pixel[0].b.z == Approx(2.0f));
    CHECK(o.pixel[0].a.w == 1.0f);
    CHECK_FALSE(names(o.pixel, DiffQuantity::normal));
    CHECK_FALSE(names(o.pixel, DiffQuantity::material_shininess));
}

TEST_CASE("glim diff names the normal when GL_NORMALIZE is missing under a scale") {
    const Outcome o = diff_against_reference(edited("    glEnable(GL_NORMALIZE);\n", ""));
    CHECK(o.pixel[0].quantity == DiffQuantity::normal);
    // Same direction; the scale by 1.5 left the normals 1/1.5 long.
    CHECK(o.pixel[0].a.x == Approx(o.pixel[0].b.x).margin(1e-5));
    CHECK(o.pixel[0].a.y == Approx(o.pixel[0].b.y).margin(1e-5));
    CHECK(o.pixel[0].a.z == Approx(o.pixel[0].b.z).margin(1e-5));
    CHECK(o.pixel[0].a.w == Approx(1.0f).margin(0.01));
    CHECK(o.pixel[0].b.w / o.pixel[0].a.w == Approx(1.0f / 1.5f).epsilon(1e-4));
    CHECK_FALSE(names(o.pixel, DiffQuantity::light_position));
}

TEST_CASE("glim diff names the normal when the lecture's normalize is left out of computeNormal") {
    // A tent of face-normal triangles with the lecture's helpers; the variant drops normalize().
    const std::string helpers = R"(#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>
void cross(float *u, float *v, float *w) {
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
}
void normalize(float *u) {
    float umag = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (fabs(umag) < 1e-5f) umag = 1.f;
    u[0] = u[0] / umag; u[1] = u[1] / umag; u[2] = u[2] / umag;
}
void sub(float *p1, float *p2, float *v21) {
    v21[0] = p1[0] - p2[0]; v21[1] = p1[1] - p2[1]; v21[2] = p1[2] - p2[2];
}
void computeNormal(float *p1, float *p2, float *p3, float *normal) {
    float v1[3]; sub(p2, p1, v1);
    float v2[3]; sub(p3, p1, v2);
    cross(v1, v2, normal); normalize(normal);
}
void display(void) {
    float p[4][3] = {{-1.0f, -0.8f, 0.0f}, {1.0f, -0.8f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 0.6f}};
    int t[3][3] = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(40.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0.0, -2.0, 3.0, 0.0, 0.0, 0.2, 0.0, 0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
        float n[3];
        computeNormal(p[t[i][0]], p[t[i][1]], p[t[i][2]], n);
        glBegin(GL_TRIANGLES);
        glNormal3fv(n);
        glVertex3fv(p[t[i][0]]); glVertex3fv(p[t[i][1]]); glVertex3fv(p[t[i][2]]);
        glEnd();
    }
}
)";
    const std::string call = "cross(v1, v2, normal); normalize(normal);";
    std::string variant = helpers;
    REQUIRE(variant.find(call) != std::string::npos);
    variant.replace(variant.find(call), call.size(), "cross(v1, v2, normal);");
    std::optional<render::Scene> a = scene_of("tent.glim", helpers), b = scene_of("tent_unnormalized.glim", variant);
    REQUIRE(a);
    REQUIRE(b);
    const render::Framebuffer fa = render::render(*a), fb = render::render(*b);
    const render::ImageDifference d = render::compare_images(fa, fb, 2);
    REQUIRE(d.has_worst);
    const render::PixelExplanation ea = render::explain_pixel(*a, {}, d.worst_x, d.worst_y).value();
    const render::PixelExplanation eb = render::explain_pixel(*b, {}, d.worst_x, d.worst_y).value();
    const std::vector<render::PixelDifference> diffs = render::compare_pixels(*a, ea, *b, eb);
    REQUIRE_FALSE(diffs.empty());
    CHECK(diffs[0].quantity == DiffQuantity::normal);
    CHECK(diffs[0].a.w == Approx(1.0f).margin(1e-5));
    CHECK(diffs[0].b.w > 1.5f);  // |v1 x v2| is twice the face's area, here well above 1
}

TEST_CASE("glim diff names the shininess") {
    const Outcome o = diff_against_reference(edited("GL_SHININESS, 40.0f", "GL_SHININESS, 10.0f"));
    CHECK(o.pixel[0].quantity == DiffQuantity::material_shininess);
    CHECK(o.pixel[0].a.x == 40.0f);
    CHECK(o.pixel[0].b.x == 10.0f);
    CHECK(names(o.pixel, DiffQuantity::term_specular));
    CHECK_FALSE(names(o.pixel, DiffQuantity::term_diffuse));  // only the highlight changes
}

TEST_CASE("glim diff names Phong's specular model against Blinn's") {
    const Outcome o = diff_against_reference(edited(
        "    glShadeModel(GL_SMOOTH);\n",
        "    glShadeModel(GL_SMOOTH);\n    glLightModeli(GLIM_SPECULAR_MODEL, GLIM_REFLECTION);\n"));
    CHECK(o.pixel[0].quantity == DiffQuantity::specular_model);
    CHECK(o.pixel[0].a.x == 0.0f);
    CHECK(o.pixel[0].b.x == 1.0f);
    CHECK(names(o.pixel, DiffQuantity::term_specular));
    CHECK_FALSE(names(o.pixel, DiffQuantity::term_diffuse));
}

TEST_CASE("glim diff names a missing light, the shading model and the geometry") {
    CHECK(diff_against_reference(edited("    glEnable(GL_LIGHT0);\n", "")).pixel[0].quantity == DiffQuantity::light_enabled);
    CHECK(diff_against_reference(edited("glShadeModel(GL_SMOOTH)", "glShadeModel(GL_FLAT)")).pixel[0].quantity ==
          DiffQuantity::shading);
    // A camera moved sideways moves the ball: the worst pixel shows the ball in one image only,
    // or a different point of it.
    const Outcome moved = diff_against_reference(edited("gluLookAt(0.0, 2.0, 6.0,", "gluLookAt(0.5, 2.0, 6.0,"));
    CHECK((moved.pixel[0].quantity == DiffQuantity::coverage || moved.pixel[0].quantity == DiffQuantity::point));
}

TEST_CASE("compare_images: the tolerance is exclusive, alpha is ignored and the worst region is the largest excess") {
    render::Framebuffer a(40, 20), b(40, 20);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 40; ++x) a.at(x, y) = b.at(x, y) = {100, 100, 100, 255};
    b.at(1, 1) = {102, 100, 100, 255};   // delta 2: within tolerance 2
    b.at(2, 1) = {100, 100, 97, 255};    // delta 3: differs
    b.at(3, 1) = {100, 100, 100, 0};     // alpha only: not compared
    for (int x = 20; x < 24; ++x) b.at(x, 18) = {100, 140, 100, 255};  // four pixels of 40, in region (16, 16)
    const render::ImageDifference d = render::compare_images(a, b, 2);
    CHECK(d.differing == 5);
    CHECK(d.largest == 40);
    CHECK(d.share() == Approx(5.0 / 800.0));
    REQUIRE(d.has_worst);
    CHECK(d.region_x == 16);
    CHECK(d.region_y == 16);
    CHECK(d.region_w == 16);
    CHECK(d.region_h == 4);  // cut at the image's top
    CHECK(d.region_differing == 4);
    CHECK(d.worst_x == 20);
    CHECK(d.worst_y == 18);

    const render::Framebuffer heat = render::heat_map(a, d);
    REQUIRE(heat.width == 40);
    const render::RGBA8 calm = heat.at(1, 1), hot = heat.at(2, 1);
    CHECK(calm.r == calm.g);  // grey
    CHECK(calm.r < 100);      // dimmed
    CHECK(hot.r >= 150);
    CHECK(hot.g < hot.r);
    CHECK(heat.at(15, 17) == (render::RGBA8{0, 230, 255, 255}));  // the region's outline
    CHECK(render::compare_images(a, a, 0).differing == 0);
    CHECK_FALSE(render::compare_images(a, a, 0).has_worst);
    CHECK(render::compare_images(a, render::Framebuffer(10, 10), 2).width == 0);  // sizes differ: nothing compared
}

TEST_CASE("glim diff grades the example class through the binary") {
    const fs::path dir = temp_dir();
    struct Student {
        const char* name;
        int status;
        const char* first;
    };
    for (const Student& s : {Student{"ada", 0, nullptr},
                             Student{"ben", 1, "first difference there: GL_LIGHT0's eye position"},
                             Student{"cy", 1, "first difference there: the material's shininess"}}) {
        INFO(s.name);
        const fs::path heat = dir / (std::string(s.name) + ".png"), log = dir / (std::string(s.name) + ".txt");
        CHECK(run("diff " + reference + " " + grading + "class/" + s.name + ".glim -o " + heat.string(), log) ==
              s.status);
        const std::string text = slurp(log.string());
        CHECK(text.rfind(s.status == 0 ? "SAME: " : "DIFFERENT: ", 0) == 0);
        if (s.first) CHECK(text.find(s.first) != std::string::npos);
        std::optional<tools::Image> img = tools::read_png(heat.string());
        REQUIRE(img);
        CHECK(img->width == 320);  // the reference's glutInitWindowSize
        CHECK(img->height == 320);
    }
    // The binary's heat map is the library's, pixel for pixel.
    {
        std::optional<render::Scene> a = scene_of(reference, slurp(reference));
        std::optional<render::Scene> b = scene_of(grading + "class/ben.glim", slurp(grading + "class/ben.glim"));
        REQUIRE(a);
        REQUIRE(b);
        const render::Framebuffer fa = render::render(*a), fb = render::render(*b);
        const render::Framebuffer heat = render::heat_map(fa, render::compare_images(fa, fb, 2));
        std::optional<tools::Image> img = tools::read_png((dir / "ben.png").string());
        REQUIRE(img);
        REQUIRE(img->width == heat.width);
        long differ = 0;
        for (int y = 0; y < heat.height; ++y)
            for (int x = 0; x < heat.width; ++x) {
                const unsigned char* px = &img->rgba[(static_cast<std::size_t>(heat.height - 1 - y) * heat.width + x) * 4];
                const render::RGBA8 c = heat.at(x, y);
                differ += px[0] != c.r || px[1] != c.g || px[2] != c.b || px[3] != c.a;
            }
        CHECK(differ == 0);
    }
    // --size renders both at that size; a generous --max-share passes ben.
    const fs::path log = dir / "log.txt";
    CHECK(run("diff " + reference + " " + grading + "class/ben.glim --size 64x64 --max-share 100", log) == 0);
    CHECK(slurp(log.string()).find("both at 64x64") != std::string::npos);
    // Errors are 2: a missing file, a script error, a usage error.
    CHECK(run("diff " + reference + " " + (dir / "missing.glim").string(), log) == 2);
    std::ofstream(dir / "broken.glim") << "void display(void) { glBegin(GL_TRIANGLES) }\n";
    CHECK(run("diff " + reference + " " + (dir / "broken.glim").string(), log) == 2);
    CHECK(slurp(log.string()).find("does not run") != std::string::npos);
    CHECK(run("diff " + reference, log) == 2);
    // The heat map may not overwrite either scene.
    CHECK(run("diff " + reference + " " + (dir / "broken.glim").string() + " -o " + reference, log) == 2);
    fs::remove_all(dir);
}

TEST_CASE("glim diff's options") {
    auto parse = [](std::vector<std::string> args) { return cli::parse_options(args); };
    cli::ParseResult r = parse({"diff", "a.glim", "b.glim"});
    REQUIRE(r.options);
    CHECK(r.options->command == cli::Command::diff);
    CHECK(r.options->scene_path == "a.glim");
    CHECK(r.options->other_scene_path == "b.glim");
    CHECK(r.options->diff_tolerance == 2);
    CHECK(r.options->diff_max_share == 0.1);
    CHECK(r.options->output_path.empty());
    r = parse({"diff", "a.glim", "-", "--tolerance", "0", "--max-share=2.5", "-o", "h.png", "--size", "64x32",
               "--shading", "phong"});
    REQUIRE(r.options);
    CHECK(r.options->other_scene_path == "-");
    CHECK(r.options->diff_tolerance == 0);
    CHECK(r.options->diff_max_share == 2.5);
    CHECK(r.options->output_path == "h.png");
    CHECK(*r.options->width == 64);
    CHECK_FALSE(parse({"diff", "a.glim"}).options);
    CHECK_FALSE(parse({"diff", "a.glim", "b.glim", "c.glim"}).options);
    CHECK_FALSE(parse({"diff", "-", "-"}).options);
    for (const char* bad : {"-1", "256", "x", ""}) CHECK_FALSE(parse({"diff", "a", "b", "--tolerance", bad}).options);
    for (const char* bad : {"-1", "101", "nan", "1%"}) CHECK_FALSE(parse({"diff", "a", "b", "--max-share", bad}).options);
    CHECK_FALSE(parse({"render", "a.glim", "-o", "o.png", "--tolerance", "3"}).options);
    CHECK_FALSE(parse({"diff", "a", "b", "--terms", "diffuse"}).options);
}

TEST_CASE("glim diff compares unlit colours, lines and the background") {
    const std::string base = R"(void display(void) {
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(5.0f);
    glColor3f(1.0f, 0.5f, 0.0f);
    glBegin(GL_LINES);
    glVertex2f(-0.8f, 0.0f); glVertex2f(0.8f, 0.0f);
    glEnd();
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, 0.2f); glVertex2f(0.5f, 0.2f); glVertex2f(0.0f, 0.9f);
    glEnd();
}
)";
    auto first = [&](const std::string& from, const std::string& to) {
        std::string text = base;
        REQUIRE(text.find(from) != std::string::npos);
        text.replace(text.find(from), from.size(), to);
        std::optional<render::Scene> a = scene_of("a.glim", base), b = scene_of("b.glim", text);
        REQUIRE(a);
        REQUIRE(b);
        const render::Framebuffer fa = render::render(*a), fb = render::render(*b);
        const render::ImageDifference d = render::compare_images(fa, fb, 2);
        REQUIRE(d.has_worst);
        const render::PixelExplanation ea = render::explain_pixel(*a, {}, d.worst_x, d.worst_y).value();
        const render::PixelExplanation eb = render::explain_pixel(*b, {}, d.worst_x, d.worst_y).value();
        const std::vector<render::PixelDifference> diffs = render::compare_pixels(*a, ea, *b, eb);
        REQUIRE_FALSE(diffs.empty());
        return diffs[0].quantity;
    };
    // A colour given with lighting off: on the line and the triangle alike.
    CHECK(first("glColor3f(1.0f, 0.5f, 0.0f);", "glColor3f(0.0f, 0.5f, 1.0f);") == DiffQuantity::unlit_color);
    CHECK(first("glClearColor(0.1f, 0.1f, 0.1f, 1.0f);", "glClearColor(0.5f, 0.1f, 0.1f, 1.0f);") ==
          DiffQuantity::clear_color);
    // A line moved: the pixel shows the line in one image and the background in the other.
    CHECK(first("glVertex2f(-0.8f, 0.0f); glVertex2f(0.8f, 0.0f);", "glVertex2f(-0.8f, -0.3f); glVertex2f(0.8f, -0.3f);") ==
          DiffQuantity::coverage);
}
