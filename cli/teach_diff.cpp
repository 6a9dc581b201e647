#include "cli/teach_diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <optional>

#include "cli/commands.hpp"
#include "cli/file_io.hpp"
#include "renderer/render.hpp"

namespace glim::cli {

namespace {

using render::DiffQuantity;

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

std::string v3(const glm::vec4& v) { return format("(%.6g, %.6g, %.6g)", v.x, v.y, v.z); }
std::string v4(const glm::vec4& v) { return format("(%.6g, %.6g, %.6g, %.6g)", v.x, v.y, v.z, v.w); }

std::string light_name(int light) { return format("GL_LIGHT%d", light); }

const char* shading_text(float v) {
    switch (static_cast<int>(v)) {
        case 0: return "flat (GL_FLAT)";
        case 1: return "Gouraud (GL_SMOOTH)";
        default: return "Phong (GL_PHONG_WIN)";
    }
}

const char* coverage_text(float v) {
    switch (static_cast<int>(v)) {
        case 0: return "the background";
        case 1: return "a triangle";
        case 2: return "a line";
        default: return "a point";
    }
}

const char* shading_option(render::ShadeModel m) {
    switch (m) {
        case render::ShadeModel::flat: return "flat";
        case render::ShadeModel::smooth: return "smooth";
        case render::ShadeModel::phong: return "phong";
    }
    return "";
}

std::string on_off(float v) { return v != 0.0f ? "on" : "off"; }

/// One value of a quantity, in the report's words.
std::string value_text(DiffQuantity q, const glm::vec4& v) {
    switch (q) {
        case DiffQuantity::coverage: return coverage_text(v.x);
        case DiffQuantity::shading: return shading_text(v.x);
        case DiffQuantity::lighting:
        case DiffQuantity::local_viewer:
        case DiffQuantity::two_side:
        case DiffQuantity::separate_specular: return on_off(v.x);
        case DiffQuantity::light_enabled: return v.x != 0.0f ? "enabled" : "disabled";
        case DiffQuantity::face: return v.x != 0.0f ? "back face" : "front face";
        case DiffQuantity::specular_model:
            return v.x != 0.0f ? "Phong's (R.V)^m (GLIM_REFLECTION)" : "Blinn's (N.H)^m (GL's GLIM_HALFWAY)";
        case DiffQuantity::light_position:
            return v.w == 0.0f ? "directional, from " + v3(v) : "positional, at " + v3(v);
        case DiffQuantity::normal: return format("direction (%.6g, %.6g, %.6g), length %.6g", v.x, v.y, v.z, v.w);
        case DiffQuantity::material_shininess: return format("%.6g", v.x);
        case DiffQuantity::light_attenuation: return format("k_c %.6g, k_l %.6g, k_q %.6g", v.x, v.y, v.z);
        case DiffQuantity::light_spot: return format("exponent %.6g, cutoff %.6g", v.x, v.y);
        case DiffQuantity::clear_color:
        case DiffQuantity::light_ambient:
        case DiffQuantity::light_diffuse:
        case DiffQuantity::light_specular:
        case DiffQuantity::unlit_color:
        case DiffQuantity::material_ambient:
        case DiffQuantity::material_diffuse:
        case DiffQuantity::material_specular:
        case DiffQuantity::material_emission: return v4(v);
        case DiffQuantity::color: return format("(%d, %d, %d, %d)", int(v.x), int(v.y), int(v.z), int(v.w));
        default: return v3(v);
    }
}

}  // namespace

std::string quantity_name(const render::PixelDifference& d) {
    const std::string light = light_name(d.light);
    switch (d.quantity) {
        case DiffQuantity::coverage: return "what the pixel shows";
        case DiffQuantity::clear_color: return "the clear colour (glClearColor)";
        case DiffQuantity::shading: return "the shading model (glShadeModel)";
        case DiffQuantity::lighting: return "GL_LIGHTING";
        case DiffQuantity::light_enabled: return light;
        case DiffQuantity::light_position: return light + "'s eye position (GL_POSITION)";
        case DiffQuantity::light_spot_direction: return light + "'s eye-space spot direction (GL_SPOT_DIRECTION)";
        case DiffQuantity::light_ambient: return light + "'s ambient colour (GL_AMBIENT)";
        case DiffQuantity::light_diffuse: return light + "'s diffuse colour (GL_DIFFUSE)";
        case DiffQuantity::light_specular: return light + "'s specular colour (GL_SPECULAR)";
        case DiffQuantity::light_attenuation: return light + "'s attenuation";
        case DiffQuantity::light_spot: return light + "'s spot exponent and cutoff";
        case DiffQuantity::point: return "the surface point (eye space)";
        case DiffQuantity::face: return "the face lit (two-sided lighting)";
        case DiffQuantity::normal: return "the normal N";
        case DiffQuantity::unlit_color: return "the colour (lighting off: glColor)";
        case DiffQuantity::material_ambient: return "the material's ambient colour";
        case DiffQuantity::material_diffuse: return "the material's diffuse colour";
        case DiffQuantity::material_specular: return "the material's specular colour";
        case DiffQuantity::material_emission: return "the material's emission";
        case DiffQuantity::material_shininess: return "the material's shininess (GL_SHININESS)";
        case DiffQuantity::global_ambient: return "the global ambient light (GL_LIGHT_MODEL_AMBIENT)";
        case DiffQuantity::local_viewer: return "GL_LIGHT_MODEL_LOCAL_VIEWER";
        case DiffQuantity::two_side: return "GL_LIGHT_MODEL_TWO_SIDE";
        case DiffQuantity::separate_specular: return "GL_SEPARATE_SPECULAR_COLOR";
        case DiffQuantity::specular_model: return "the specular model (GLIM_SPECULAR_MODEL)";
        case DiffQuantity::term_emission: return "the emission term e_cm";
        case DiffQuantity::term_global_ambient: return "the global ambient term a_cm * a_cs";
        case DiffQuantity::term_ambient: return light + "'s ambient term";
        case DiffQuantity::term_diffuse: return light + "'s diffuse term";
        case DiffQuantity::term_specular: return light + "'s specular term";
        case DiffQuantity::color: return "the pixel's colour";
    }
    return "";
}

std::string quantity_values(const render::PixelDifference& d) {
    return "A " + value_text(d.quantity, d.a) + ", B " + value_text(d.quantity, d.b);
}

std::string quantity_hint(const render::PixelDifference& d) {
    switch (d.quantity) {
        case DiffQuantity::coverage:
        case DiffQuantity::point:
            return "the geometry or the camera differs: compare the drawing calls, gluLookAt and the projection";
        case DiffQuantity::light_position:
            return "GL transforms GL_POSITION by the modelview matrix current at the glLightfv call: given after "
                   "gluLookAt a light stays fixed in the world, given before it the light moves with the eye";
        case DiffQuantity::normal: {
            // Gouraud's interpolated normals are a little shorter than 1 even when the vertices' are unit.
            if (std::fabs(d.a.w - d.b.w) > 0.01f * std::max(d.a.w, d.b.w))
                return "a normal that is not of length 1 scales the diffuse and specular terms: normalize it "
                       "(the lecture's normalize), or glEnable(GL_NORMALIZE) under a scaled modelview";
            return "the normals point differently: check the vertex order given to computeNormal (the winding) "
                   "and how vertex normals are averaged (weights 1, area or angle)";
        }
        case DiffQuantity::material_shininess:
            return "the exponent m of the specular term: a larger m gives a smaller, sharper highlight";
        case DiffQuantity::specular_model:
            return "Blinn's half vector H = (L + V) / |L + V| gives a larger highlight than Phong's R for the same m";
        case DiffQuantity::shading:
            return "flat shading lights once per triangle, Gouraud per vertex, Phong per pixel";
        case DiffQuantity::light_enabled: return "glEnable(GL_LIGHTi) for every light the scene uses";
        default: return "";
    }
}

namespace {

/// Builds one scene; a script error or an unreadable file is an error of glim diff.
bool build(const Options& o, const std::string& path, render::Scene& scene) {
    Options one = o;
    one.scene_path = path;
    Timings t;
    if (build_scene(one, scene, t) == exit_ok) return true;
    std::fprintf(stderr, "glim: error: %s does not run (see above): nothing compared\n",
                 path == "-" ? "<stdin>" : path.c_str());
    return false;
}

std::string report(const Options& o, const render::Scene& a, const render::Scene& b, const render::ImageDifference& d,
                   const render::RenderOptions& ro, const render::Framebuffer& fa, const render::Framebuffer& fb) {
    const bool pass = d.share() * 100.0 <= o.diff_max_share;
    std::string out;
    out += format("%s: %.3f%% of the pixels differ by more than %d (allowed: %g%%)\n", pass ? "SAME" : "DIFFERENT",
                  d.share() * 100.0, d.tolerance, o.diff_max_share);
    out += format("A %s, B %s, both at %dx%d, shading %s\n", o.scene_path.c_str(), o.other_scene_path.c_str(),
                  d.width, d.height, o.shading ? shading_text(static_cast<float>(*o.shading)) : "as written");
    out += format("differing pixels: %llu of %llu, largest channel difference %d\n",
                  static_cast<unsigned long long>(d.differing),
                  static_cast<unsigned long long>(static_cast<std::uint64_t>(d.width) * d.height), d.largest);
    if (!o.output_path.empty()) out += "heat map: " + o.output_path + "\n";
    if (!d.has_worst) return out;
    const render::RGBA8 pa = fa.at(d.worst_x, d.worst_y), pb = fb.at(d.worst_x, d.worst_y);
    out += format("worst region: x %d..%d, y %d..%d (GL window coordinates, row 0 at the bottom), %llu pixels "
                  "differ; its worst pixel (%d, %d): A (%d, %d, %d), B (%d, %d, %d)\n",
                  d.region_x, d.region_x + d.region_w - 1, d.region_y, d.region_y + d.region_h - 1,
                  static_cast<unsigned long long>(d.region_differing), d.worst_x, d.worst_y, pa.r, pa.g, pa.b, pb.r,
                  pb.g, pb.b);
    const render::PixelExplanation ea =
        render::explain_pixel(a, ro, render::find_pixel_sources(a, ro), fa, d.worst_x, d.worst_y);
    const render::PixelExplanation eb =
        render::explain_pixel(b, ro, render::find_pixel_sources(b, ro), fb, d.worst_x, d.worst_y);
    const std::vector<render::PixelDifference> diffs = render::compare_pixels(a, ea, b, eb);
    if (diffs.empty()) {
        out += "no quantity of the lighting equation differs there\n";
    } else {
        out += "first difference there: " + quantity_name(diffs[0]) + ": " + quantity_values(diffs[0]) + "\n";
        if (const std::string hint = quantity_hint(diffs[0]); !hint.empty()) out += "  hint: " + hint + "\n";
        if (diffs.size() > 1) {
            out += "  and so:";
            for (std::size_t i = 1; i < diffs.size(); ++i)
                out += (i > 1 ? ", " : " ") + quantity_name(diffs[i]);
            out += "\n";
        }
    }
    // B was run at A's size: its explain needs --size unless B asks for that size itself.
    const std::string size = format(" --size %dx%d", d.width, d.height);
    const std::string shading = o.shading ? std::string(" --shading ") + shading_option(*o.shading) : "";
    if (o.scene_path != "-")
        out += format("explain it: glim explain %s %d %d%s%s\n", o.scene_path.c_str(), d.worst_x, d.worst_y,
                      o.width ? size.c_str() : "", shading.c_str());
    if (o.other_scene_path != "-")
        out += format("explain it: glim explain %s %d %d%s%s\n", o.other_scene_path.c_str(), d.worst_x, d.worst_y,
                      size.c_str(), shading.c_str());
    return out;
}

}  // namespace

int run_diff(const Options& o) {
    render::Scene a, b;
    if (!build(o, o.scene_path, a)) return diff_error;
    // B at A's size (or --size), so that the two images line up pixel for pixel.
    Options ob = o;
    ob.width = a.width;
    ob.height = a.height;
    if (!build(ob, o.other_scene_path, b)) return diff_error;

    render::RenderOptions ro;
    ro.threads = o.threads;
    ro.shading_override = o.shading;
    const render::Framebuffer fa = render::render(a, ro), fb = render::render(b, ro);
    const render::ImageDifference d = render::compare_images(fa, fb, o.diff_tolerance);
    if (d.width != fa.width || d.height != fa.height) {
        std::fprintf(stderr, "glim: error: the two renders differ in size (%dx%d and %dx%d)\n", fa.width, fa.height,
                     fb.width, fb.height);
        return diff_error;
    }
    if (!o.output_path.empty()) {
        std::vector<unsigned char> png = render::encode_png(render::heat_map(fa, d));
        std::string error;
        if (o.output_path == o.other_scene_path) error = "the heat map may not overwrite scene B";
        if (png.empty()) error = "cannot encode the PNG";
        if (!error.empty() || !write_atomically(o.output_path, png, o.scene_path, error)) {
            std::fprintf(stderr, "glim: error: %s\n", error.c_str());
            return diff_error;
        }
    }
    const std::string text = report(o, a, b, d, ro, fa, fb);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return d.share() * 100.0 <= o.diff_max_share ? diff_same : diff_different;
}

}  // namespace glim::cli
