// --normals against hand-computed normals on the lecture's irregular tent
// (examples/lecture/vertex_normals.glim): its face normals by the lecture's
// computeNormal, its vertex normals by weights 1, area and angle, all
// computed here in double from the script's own numbers (independently of
// geometry/vertex_normals.cpp and of the renderer), projected here with
// gluLookAt and gluPerspective written out, and checked pixel by pixel: the
// segments' visible ends land on the expected pixels, and parts of segments
// behind the tent (seen from below) are not drawn. Also the CLI end to end.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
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
#include "renderer/normals_overlay.hpp"
#include "renderer/render.hpp"
#include "tools/png_io.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

const std::string tent_script = std::string(GLIM_SOURCE_DIR) + "/examples/lecture/vertex_normals.glim";

struct D3 {
    double x = 0, y = 0, z = 0;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(double s, D3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 cross(D3 a, D3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(D3 a) { return std::sqrt(dot(a, a)); }
D3 normalized(D3 a) { return (1.0 / norm(a)) * a; }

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

/// The tent as the script builds it: apex 0 and eight rim points (in float,
/// as the script computes them), and the fan of eight triangles.
struct Tent {
    std::array<D3, 9> p;
    std::array<std::array<int, 3>, 8> t;
    Tent() {
        const float deg[8] = {-60.0f, -40.0f, -20.0f, 0.0f, 20.0f, 40.0f, 60.0f, 180.0f};
        const float rad[8] = {1.0f, 0.9f, 1.1f, 1.0f, 0.9f, 1.1f, 1.0f, 1.2f};
        p[0] = {-0.2f, 0.0f, 0.9f};
        for (int i = 0; i < 8; ++i) {
            const float a = deg[i] * static_cast<float>(M_PI) / 180.0f;
            p[i + 1] = {rad[i] * std::cos(a), rad[i] * std::sin(a), 0.0};
            t[i] = {0, 1 + i, 1 + (i + 1) % 8};
        }
    }
};

/// The lecture's computeNormal: normalize((p2 - p1) x (p3 - p1)).
D3 compute_normal(D3 p1, D3 p2, D3 p3) { return normalized(cross(p2 - p1, p3 - p1)); }

/// Vertex normals with weight 1 (mode 0), the face's area (1) or its angle at the vertex (2).
std::array<D3, 9> vertex_normals(const Tent& m, int mode) {
    std::array<D3, 9> n{};
    for (const auto& tri : m.t) {
        const D3 c = cross(m.p[tri[1]] - m.p[tri[0]], m.p[tri[2]] - m.p[tri[0]]);
        const D3 face = normalized(c);
        for (int j = 0; j < 3; ++j) {
            const D3 u = m.p[tri[(j + 1) % 3]] - m.p[tri[j]], q = m.p[tri[(j + 2) % 3]] - m.p[tri[j]];
            const double w = mode == 0 ? 1.0 : mode == 1 ? 0.5 * norm(c) : std::atan2(norm(cross(u, q)), dot(u, q));
            n[tri[j]] = n[tri[j]] + w * face;
        }
    }
    for (D3& v : n) v = normalized(v);
    return n;
}

/// gluLookAt's rotation and translation, written out.
struct LookAt {
    D3 s, u, f, eye;
    LookAt(D3 e, D3 center, D3 up) : eye(e) {
        f = normalized(center - e);
        s = normalized(cross(f, up));
        u = cross(s, f);
    }
    D3 point(D3 p) const { return direction(p - eye); }
    D3 direction(D3 d) const { return {dot(s, d), dot(u, d), -dot(f, d)}; }
};

/// gluPerspective(40, 1, 1, 10) and the panel's viewport: eye point to window (x, y, depth).
struct Projector {
    double vx, vy, vw, vh;
    D3 window(D3 e) const {
        const double fy = 1.0 / std::tan(20.0 * M_PI / 180.0), n = 1.0, f = 10.0;
        const double cx = fy * e.x, cy = fy * e.y, cz = (f + n) / (n - f) * e.z + 2.0 * f * n / (n - f), cw = -e.z;
        return {vx + (cx / cw + 1.0) * 0.5 * vw, vy + (cy / cw + 1.0) * 0.5 * vh, (cz / cw + 1.0) * 0.5};
    }
};

/// Distance along the ray from the eye (the origin) through q to the nearest
/// tent triangle, or infinity (Moller-Trumbore in double).
double nearest_hit(const std::vector<std::array<D3, 3>>& tris, D3 q) {
    const D3 dir = normalized(q);
    double best = INFINITY;
    for (const auto& tri : tris) {
        const D3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0], pv = cross(dir, e2);
        const double det = dot(e1, pv);
        if (std::fabs(det) < 1e-12) continue;
        const D3 tv = D3{} - tri[0];
        const double u = dot(tv, pv) / det;
        const D3 qv = cross(tv, e1);
        const double v = dot(dir, qv) / det;
        const double t = dot(e2, qv) / det;
        if (u >= 0 && v >= 0 && u + v <= 1 && t > 0) best = std::min(best, t);
    }
    return best;
}

struct Segment {
    D3 foot, tip;  // eye space
};

struct Panel {
    int mode = 0;
    Projector proj;
    std::vector<std::array<D3, 3>> tris;  // eye space, for the ray casts
    std::vector<Segment> face, vertex;
};

/// The expected panels of a scene drawn by the tent script (or its variant
/// with the eye below), checked against what the scene recorded.
std::vector<Panel> expected_panels(const render::Scene& scene, D3 eye, double length) {
    const Tent m;
    const LookAt look(eye, {0.0, 0.0, 0.2}, {0.0, 0.0, 1.0});
    std::vector<Panel> panels;
    for (const render::Command& cmd : scene.commands) {
        if (cmd.kind != render::Command::Kind::draw) continue;
        const render::DrawBatch& batch = scene.batches[cmd.index];
        const render::RenderState& st = scene.states[batch.state];
        Panel panel;
        panel.mode = st.viewport.width > 0 ? st.viewport.x / st.viewport.width : -1;
        REQUIRE(panel.mode >= 0);
        REQUIRE(panel.mode < 3);
        panel.proj = {double(st.viewport.x), double(st.viewport.y), double(st.viewport.width),
                      double(st.viewport.height)};
        REQUIRE(batch.index_count == 24);
        // The projection is gluPerspective(40, 1, 1, 10), as written out in Projector.
        const double fy = 1.0 / std::tan(20.0 * M_PI / 180.0);
        CHECK(st.clip_from_eye[0][0] == Approx(fy).margin(1e-5));
        CHECK(st.clip_from_eye[1][1] == Approx(fy).margin(1e-5));
        CHECK(st.clip_from_eye[2][2] == Approx(11.0 / -9.0).margin(1e-5));
        CHECK(st.clip_from_eye[3][2] == Approx(20.0 / -9.0).margin(1e-5));
        CHECK(st.clip_from_eye[2][3] == Approx(-1.0).margin(1e-6));
        const std::array<D3, 9> vn = vertex_normals(m, panel.mode);
        for (int t = 0; t < 8; ++t) {
            std::array<D3, 3> tri;
            for (int j = 0; j < 3; ++j) {
                const std::uint32_t v = scene.indices[batch.first_index + 3 * t + j];
                const D3 e = look.point(m.p[m.t[t][j]]);
                const glm::vec4 got = scene.vertices.position_eye[v];
                CHECK(got.x == Approx(e.x).margin(1e-5));
                CHECK(got.y == Approx(e.y).margin(1e-5));
                CHECK(got.z == Approx(e.z).margin(1e-5));
                const D3 n = look.direction(vn[m.t[t][j]]);
                const glm::vec3 gn = scene.vertices.normal_eye[v];
                CHECK(gn.x == Approx(n.x).margin(1e-4));
                CHECK(gn.y == Approx(n.y).margin(1e-4));
                CHECK(gn.z == Approx(n.z).margin(1e-4));
                tri[j] = e;
            }
            panel.tris.push_back(tri);
            const D3 fn = look.direction(compute_normal(m.p[m.t[t][0]], m.p[m.t[t][1]], m.p[m.t[t][2]]));
            const D3 centroid = (1.0 / 3.0) * (tri[0] + tri[1] + tri[2]);
            panel.face.push_back({centroid, centroid + length * fn});
        }
        for (int v = 0; v < 9; ++v) {
            const D3 foot = look.point(m.p[v]);
            panel.vertex.push_back({foot, foot + length * look.direction(vn[v])});
        }
        panels.push_back(std::move(panel));
    }
    return panels;
}

bool has_color(const render::Framebuffer& fb, int x, int y, render::RGBA8 c) {
    return x >= 0 && y >= 0 && x < fb.width && y < fb.height && fb.at(x, y) == c;
}

/// Pixels within 0.01 px of a window point: one, or its neighbours across a pixel edge.
bool drawn_at(const render::Framebuffer& fb, D3 w, render::RGBA8 c) {
    for (double dx : {-0.01, 0.01})
        for (double dy : {-0.01, 0.01})
            if (has_color(fb, int(std::floor(w.x + dx)), int(std::floor(w.y + dy)), c)) return true;
    return false;
}

/// Whether the eye ray through pixel (x, y)'s centre meets the tent.
bool pixel_on_tent(const Panel& p, int x, int y) {
    // The eye point at depth -1 seen at that pixel centre: invert the projection by hand.
    const double fy = 1.0 / std::tan(20.0 * M_PI / 180.0);
    const double ndc_x = (x + 0.5 - p.proj.vx) / (0.5 * p.proj.vw) - 1.0;
    const double ndc_y = (y + 0.5 - p.proj.vy) / (0.5 * p.proj.vh) - 1.0;
    return std::isfinite(nearest_hit(p.tris, {ndc_x / fy, ndc_y / fy, -1.0}));
}

struct Figures {
    int ends_checked = 0, hidden_samples_checked = 0, hidden_ends = 0;
};

/// Checks one overlay image (one kind of normal) against the expected segments.
void check_overlay(const render::Framebuffer& plain, const render::Framebuffer& fb, const std::vector<Panel>& panels,
                   bool face, render::RGBA8 color, Figures& fig) {
    // Only the overlay's colour changes the image.
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            if (!(fb.at(x, y) == plain.at(x, y))) REQUIRE(fb.at(x, y) == color);
    const double margin = 0.05;  // eye units: closer calls than this are left to the tolerance
    for (const Panel& p : panels) {
        const std::vector<Segment>& segs = face ? p.face : p.vertex;
        for (const Segment& s : segs) {
            for (int k = 0; k < 2; ++k) {
                const D3 end = k == 0 ? s.foot : s.tip;
                const D3 w = p.proj.window(end);
                const bool inside = w.x > p.proj.vx + 0.5 && w.x < p.proj.vx + p.proj.vw - 0.5 && w.y > p.proj.vy + 0.5 &&
                                    w.y < p.proj.vy + p.proj.vh - 0.5;
                if (!inside) continue;
                const double hit = nearest_hit(p.tris, end);
                if (hit < norm(end) - margin) {
                    ++fig.hidden_ends;
                    continue;
                }
                if (k == 1 && hit < norm(end)) continue;  // a tip just behind a surface: the tolerance decides
                INFO("panel " << p.mode << (face ? " face" : " vertex") << " normal end at window (" << w.x << ", "
                              << w.y << ")");
                CHECK(drawn_at(fb, w, color));
                ++fig.ends_checked;
            }
            // Samples clearly behind the tent, a pixel inside its silhouette and 4 px from every foot.
            for (int i = 1; i <= 64; ++i) {
                const D3 q = s.foot + (i / 64.0) * (s.tip - s.foot);
                if (!(nearest_hit(p.tris, q) < norm(q) - margin)) continue;
                const D3 w = p.proj.window(q);
                const int x = int(std::floor(w.x)), y = int(std::floor(w.y));
                bool interior = true;
                for (int dy = -1; dy <= 1 && interior; ++dy)
                    for (int dx = -1; dx <= 1 && interior; ++dx) interior = pixel_on_tent(p, x + dx, y + dy);
                for (const Segment& other : segs) {
                    const D3 wf = p.proj.window(other.foot);
                    if (std::hypot(wf.x - w.x, wf.y - w.y) < 4.0) interior = false;
                }
                if (!interior) continue;
                INFO("panel " << p.mode << (face ? " face" : " vertex") << " hidden sample at (" << w.x << ", " << w.y
                              << ")");
                CHECK_FALSE(has_color(fb, x, y, color));
                ++fig.hidden_samples_checked;
            }
        }
    }
}

void check_view(const std::string& name, const std::string& text, D3 eye, Figures& fig) {
    std::optional<render::Scene> scene = scene_of(name, text);
    REQUIRE(scene);
    const double length = 0.3;
    const std::vector<Panel> panels = expected_panels(*scene, eye, length);
    REQUIRE(panels.size() == 3);
    const render::RenderOptions ro;
    const render::Framebuffer plain = render::render(*scene, ro);
    for (bool face : {true, false}) {
        render::Framebuffer fb = render::render(*scene, ro);
        render::NormalsOptions opt;
        opt.kinds = face ? render::face_normals : render::vertex_normals;
        opt.length = static_cast<float>(length);
        const render::NormalsCounts counts = render::draw_normals(*scene, ro, fb, opt);
        // Eight triangles and nine vertices per panel (the context welds the script's 24 corners
        // into 9 vertices; the overlay draws each vertex once per batch).
        if (face) CHECK(counts.face_segments == 3 * 8);
        else CHECK(counts.vertex_segments == 3 * 9);
        check_overlay(plain, fb, panels, face, face ? opt.face_color : opt.vertex_color, fig);
    }
}

}  // namespace

TEST_CASE("The normal overlay draws the tent's hand-computed normals where they project and hides hidden parts") {
    const std::string text = slurp(tent_script);
    const std::string look = "gluLookAt(0.0, -1.2, 4.0,";
    REQUIRE(text.find(look) != std::string::npos);
    Figures above, below;
    check_view(tent_script, text, {0.0, -1.2, 4.0}, above);
    // The same tent seen from below: every normal points away, into the tent.
    std::string under = text;
    under.replace(under.find(look), look.size(), "gluLookAt(0.0, -1.2, -4.0,");
    check_view("vertex_normals_below.glim", under, {0.0, -1.2, -4.0}, below);
    std::printf("normals: from above %d visible ends on their pixels; from below %d visible ends, %d hidden ends, "
                "%d hidden samples undrawn\n",
                above.ends_checked, below.ends_checked, below.hidden_ends, below.hidden_samples_checked);
    CHECK(above.ends_checked >= 2 * 3 * (8 + 9) - 4);  // nearly every end is inside its panel and visible
    CHECK(above.hidden_samples_checked == 0);
    CHECK(below.hidden_ends >= 3 * 8);  // at least every face normal's tip is behind the tent
    CHECK(below.hidden_samples_checked > 100);
}

TEST_CASE("The normal overlay's default length is 0.2 x the eye-space bounding radius and zero normals draw nothing") {
    std::optional<render::Scene> scene = scene_of(tent_script, slurp(tent_script));
    REQUIRE(scene);
    const Tent m;
    const LookAt look({0.0, -1.2, 4.0}, {0.0, 0.0, 0.2}, {0.0, 0.0, 1.0});
    D3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
    for (const D3& p : m.p) {
        const D3 e = look.point(p);
        lo = {std::min(lo.x, e.x), std::min(lo.y, e.y), std::min(lo.z, e.z)};
        hi = {std::max(hi.x, e.x), std::max(hi.y, e.y), std::max(hi.z, e.z)};
    }
    CHECK(render::default_normal_length(*scene) == Approx(0.2 * 0.5 * norm(hi - lo)).epsilon(1e-5));

    // Zero normals and a degenerate triangle: nothing drawn, no NaN anywhere.
    render::Scene s = *scene;
    for (auto& n : s.vertices.normal_eye) n = glm::vec3(0.0f);
    const std::uint32_t first = s.indices[0];
    s.vertices.position_eye[s.indices[1]] = s.vertices.position_eye[first];
    const render::Framebuffer plain = render::render(s);
    render::Framebuffer fb = render::render(s);
    const render::NormalsCounts counts = render::draw_normals(s, {}, fb);
    CHECK(counts.vertex_segments == 0);
    CHECK(counts.face_segments == 24 - 2);  // rim vertex 1 moved onto the apex: triangles 0 and 7 collapse
    render::Framebuffer none = render::render(s);
    render::NormalsOptions vertex_only;
    vertex_only.kinds = render::vertex_normals;
    render::draw_normals(s, {}, none, vertex_only);
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) REQUIRE(none.at(x, y) == plain.at(x, y));
}

TEST_CASE("glim render --normals parses its options, rejects bad ones and writes the image the library draws") {
    auto parse = [](std::vector<std::string> args) { return cli::parse_options(args); };
    cli::ParseResult r = parse({"render", "--normals", "s.glim", "-o", "o.png"});  // a scene may follow
    REQUIRE(r.options);
    CHECK(r.options->normals == (render::face_normals | render::vertex_normals));
    CHECK(r.options->normal_length == 0.0f);
    r = parse({"render", "s.glim", "-o", "o.png", "--normals=face", "--normal-length", "0.25"});
    REQUIRE(r.options);
    CHECK(r.options->normals == render::face_normals);
    CHECK(r.options->normal_length == 0.25f);
    r = parse({"render", "s.glim", "-o", "o.png", "--normals=vertex", "--normal-length=1e-1"});
    REQUIRE(r.options);
    CHECK(r.options->normals == render::vertex_normals);
    CHECK(r.options->normal_length == 0.1f);
    CHECK(parse({"render", "s.glim", "-o", "o.png", "--normals=both"}).options->normals == 3u);
    CHECK_FALSE(parse({"render", "s.glim", "-o", "o.png", "--normals=edges"}).options);
    CHECK_FALSE(parse({"render", "s.glim", "-o", "o.png", "--normal-length", "0.2"}).options);  // needs --normals
    for (const char* bad : {"0", "-1", "nan", "inf", "0.2x", "", "1e7"})
        CHECK_FALSE(parse({"render", "s.glim", "-o", "o.png", "--normals", "--normal-length", bad}).options);
    CHECK_FALSE(parse({"check", "s.glim", "--normals"}).options);

    // End to end: the binary's image is the library's.
    const fs::path dir = fs::temp_directory_path() / ("glim_normals_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path out = dir / "normals.png";
    const std::string cmd = std::string(GLIM_BINARY_DIR) + "/glim render " + tent_script +
                            " --normals --normal-length 0.3 -o " + out.string();
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::optional<tools::Image> img = tools::read_png(out.string());
    REQUIRE(img);
    std::optional<render::Scene> scene = scene_of(tent_script, slurp(tent_script));
    REQUIRE(scene);
    render::Framebuffer fb = render::render(*scene);
    render::NormalsOptions opt;
    opt.length = 0.3f;
    render::draw_normals(*scene, {}, fb, opt);
    REQUIRE(img->width == fb.width);
    REQUIRE(img->height == fb.height);
    long differ = 0;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            const unsigned char* px = &img->rgba[(static_cast<std::size_t>(fb.height - 1 - y) * fb.width + x) * 4];
            const render::RGBA8 c = fb.at(x, y);
            if (px[0] != c.r || px[1] != c.g || px[2] != c.b) ++differ;
        }
    CHECK(differ == 0);
    fs::remove_all(dir);
}
