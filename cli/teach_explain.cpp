#include "cli/teach_explain.hpp"

#include <cstdarg>
#include <cstdio>
#include <optional>
#include <string_view>

#include "cli/commands.hpp"
#include "cli/file_io.hpp"
#include "renderer/explain_draw.hpp"

namespace glim::cli {

namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

std::string v3(const glm::vec3& v) { return format("(%.6g, %.6g, %.6g)", v.x, v.y, v.z); }
std::string v4(const glm::vec4& v) { return format("(%.6g, %.6g, %.6g, %.6g)", v.x, v.y, v.z, v.w); }
std::string rgba(const render::RGBA8& c) { return format("(%d, %d, %d, %d)", c.r, c.g, c.b, c.a); }

/// Line `line` (1-based) of `text`, without its terminator.
std::string_view line_of(std::string_view text, std::uint32_t line) {
    std::size_t start = 0;
    for (std::uint32_t l = 1; l < line; ++l) {
        const std::size_t nl = text.find('\n', start);
        if (nl == std::string_view::npos) return {};
        start = nl + 1;
    }
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (end > start && text[end - 1] == '\r') --end;
    return text.substr(start, end - start);
}

const char* shading_name(render::ShadeModel m) {
    switch (m) {
        case render::ShadeModel::flat: return "flat (GL_FLAT): the provoking vertex's colour";
        case render::ShadeModel::smooth: return "Gouraud (GL_SMOOTH): vertex colours interpolated";
        case render::ShadeModel::phong: return "Phong (GL_PHONG_WIN): the equation evaluated at the pixel";
    }
    return "";
}

void append_lighting(std::string& out, const render::LightingExplanation& l, const char* indent) {
    if (!l.lit) {
        out += format("%slighting off: the vertex colour %s, clamped to %s\n", indent, v4(l.input_color).c_str(),
                      v4(l.color).c_str());
        return;
    }
    out += format("%seye position %s, normal N = %s (%s face)\n", indent, v3(l.position_eye).c_str(),
                  v3(l.normal_eye).c_str(), l.face == 0 ? "front" : "back");
    out += format("%smaterial: ambient %s, diffuse %s, specular %s, emission %s, shininess %g\n", indent,
                  v3(glm::vec3(l.ambient_cm)).c_str(), v3(glm::vec3(l.diffuse_cm)).c_str(),
                  v3(glm::vec3(l.specular_cm)).c_str(), v3(glm::vec3(l.emission_cm)).c_str(), l.shininess);
    out += format("%semission e_cm                 = %s\n", indent, v3(glm::vec3(l.emission_cm)).c_str());
    out += format("%sglobal ambient a_cm * a_cs    = %s * %s = %s\n", indent, v3(glm::vec3(l.ambient_cm)).c_str(),
                  v3(l.global_ambient_light).c_str(), v3(l.global_ambient).c_str());
    const char* spec_name = l.reflection_model ? "R" : "H";
    const char* spec_dot = l.reflection_model ? "R.V" : "N.H";
    for (const render::LightExplanation& le : l.lights) {
        out += format("%sGL_LIGHT%d (%s%s):", indent, le.gl_light, le.positional ? "point" : "directional",
                      le.spot ? ", spot" : "");
        if (le.positional) out += format(" distance %.6g,", le.distance);
        out += format(" L = %s\n", v3(le.to_light).c_str());
        if (le.outside_cone) {
            out += format("%s    outside the spot cone (cos %.6g < cos cutoff %.6g): contributes nothing, ambient "
                          "included\n",
                          indent, le.spot_cos, le.spot_cos_cutoff);
            continue;
        }
        out += format("%s    %s = %s, N.L = %.6g, %s = %.6g, attenuation %.6g", indent, spec_name,
                      v3(le.half_or_reflect).c_str(), le.n_dot_l, spec_dot, le.n_dot_h, le.attenuation);
        if (le.spot)
            out += format(", spot cos %.6g (cutoff cos %.6g), spot factor %.6g", le.spot_cos, le.spot_cos_cutoff,
                          le.spot_factor);
        out += "\n";
        out += format("%s    ambient  att*spot * a_cm*a_cl                 = %s\n", indent, v3(le.ambient).c_str());
        if (le.n_dot_l > 0.0f) {
            out += format("%s    diffuse  att*spot * (N.L) d_cm*d_cl           = %s\n", indent, v3(le.diffuse).c_str());
            out += format("%s    specular att*spot * (%s)^%g = %.6g * s_cm*s_cl = %s\n", indent, spec_dot, l.shininess,
                          le.specular_factor, v3(le.specular).c_str());
        } else {
            out += format("%s    N.L <= 0: the light is behind the surface, no diffuse or specular\n", indent);
        }
    }
    out += format("%ssum before clamping           = %s\n", indent, v3(l.sum).c_str());
    out += format("%sclamped to [0, 1]%s       = %s (alpha: the diffuse alpha)\n", indent,
                  l.separate_specular ? " (specular apart)" : "", v4(l.color).c_str());
}

/// A pixel drawn by a point or line (or, under glPolygonMode, a triangle's
/// edge or vertex): where it comes from, its vertices' colours and the fragment.
void append_primitive(std::string& out, const render::Scene& scene, const render::PixelExplanation& e,
                      const std::string& scene_name, const std::string& source) {
    const bool line = e.vertex_count == 2;
    std::uint32_t call_line = 0, call_column = 0;
    if (e.source.kind == render::SourceKind::triangle) {
        const render::DrawBatch& b = scene.batches[e.source.batch];
        call_line = b.source_line;
        call_column = b.source_column;
        out += format("drawn by batch %u (%u triangles), triangle %u, as %s (glPolygonMode, %s face): ", e.source.batch,
                      b.index_count / 3, e.source.element, line ? "an outline" : "points", e.back_facing ? "back" : "front");
        if (line) out += format("its edge from vertex %d to vertex %d", e.unfilled_edge, (e.unfilled_edge + 1) % 3);
        else out += format("its vertex %d", e.unfilled_edge);
        out += format(", made by the call at %s:%u:%u:\n", scene_name.c_str(), call_line, call_column);
    } else {
        const bool is_line = e.source.kind == render::SourceKind::line;
        const render::PrimitiveBatch& b = is_line ? scene.line_batches[e.source.batch] : scene.point_batches[e.source.batch];
        call_line = b.source_line;
        call_column = b.source_column;
        out += format("drawn by %s batch %u (%u %s), %s %u, made by the call at %s:%u:%u:\n", is_line ? "line" : "point",
                      e.source.batch, b.count, is_line ? "lines" : "points", is_line ? "line" : "point",
                      e.source.element, scene_name.c_str(), call_line, call_column);
    }
    out += format("    %.*s\n", static_cast<int>(line_of(source, call_line).size()), line_of(source, call_line).data());
    out += format("shading: %s (points and lines take the %s colour); depth %.7g\n", shading_name(e.shading),
                  e.back_facing ? "back face's" : "front", e.depth);
    for (int k = 0; k < e.vertex_count; ++k) {
        const render::VertexExplanation& v = e.vertices[k];
        out += format("  v%d #%u eye %s -> window %s%s\n", k, v.index, v4(v.position_eye).c_str(), v3(v.window).c_str(),
                      line && k == 1 && e.source.kind == render::SourceKind::line ? "  (provoking vertex)" : "");
        if (e.shading != render::ShadeModel::phong || !line) append_lighting(out, v.lighting, "    ");
    }
    if (line && e.shading == render::ShadeModel::phong) {
        out += "the lighting equation at the pixel (interpolated position, renormalized normal):\n";
        append_lighting(out, e.fragment, "  ");
    } else if (line && e.shading == render::ShadeModel::flat) {
        out += format("flat shading: the whole %s has the provoking vertex's colour %s\n",
                      e.source.kind == render::SourceKind::line ? "line" : "outline", v4(e.interpolated).c_str());
    } else if (line) {
        out += format("interpolated along the line's major axis (perspective-correct, weights %.6g and %.6g): %s\n",
                      e.barycentric[0], e.barycentric[1], v4(e.interpolated).c_str());
    }
}

const char* fog_mode_name(render::FogMode m) {
    return m == render::FogMode::linear ? "GL_LINEAR" : m == render::FogMode::exp ? "GL_EXP" : "GL_EXP2";
}

std::string factors(const std::uint32_t* f) { return format("(%u, %u, %u, %u)/255", f[0], f[1], f[2], f[3]); }

/// What clears under a colour mask and glAccum(GL_RETURN) did to the pixel afterwards.
void append_later_writes(std::string& out, const render::PixelExplanation& e) {
    if (e.masked_clears > 0)
        out += format("then %d colour clear(s) under a colour mask wrote some of its channels\n", e.masked_clears);
    if (!e.accum_steps.empty()) {
        out += "then the accumulation buffer at this pixel (values x 32767), as glAccum replayed it:\n";
        static const char* const names[] = {"GL_ACCUM", "GL_LOAD", "GL_RETURN", "GL_MULT", "GL_ADD"};
        for (const render::AccumStep& a : e.accum_steps)
            out += format("  command %u: glAccum(%s, %.6g) with the colour %s -> (%d, %d, %d, %d)\n", a.command,
                          names[static_cast<int>(a.op)], a.value, rgba(a.color).c_str(), a.accum[0], a.accum[1],
                          a.accum[2], a.accum[3]);
        out += format("the last GL_RETURN wrote %s\n", rgba(e.rgba8).c_str());
    }
}

/// The fragment's colour through fog, blending, logic op and colour mask, to the pixel.
void append_fragment(std::string& out, const render::PixelExplanation& e) {
    const render::FragmentOpsExplanation& x = e.ops;
    if (e.textured)
        out += "the fragment is textured: glim explain does not show the texture lookup yet, so the colour below "
               "leaves the texture out\n";
    if (!x.fog && !x.reads_destination) {
        out += format("fragment colour %s -> 8 bits (x 255, rounded to nearest even) %s\n", v4(e.final_color).c_str(),
                      rgba(e.rgba8).c_str());
    } else {
        out += format("fragment colour %s\n", v4(e.final_color).c_str());
        if (x.fog)
            out += format("fog %s at fog coordinate %.6g: f = %.6g; f C + (1 - f) fog colour %s = %s\n",
                          fog_mode_name(x.fog_mode), x.fog_coordinate, x.fog_factor, v4(x.fog_color).c_str(),
                          v4(x.after_fog).c_str());
        out += format("-> 8 bits (x 255, rounded to nearest even) %s\n", rgba(x.source).c_str());
        if (x.logic_op)
            out += format("logic op with the destination %s\n", rgba(x.destination).c_str());
        else if (x.blend)
            out += format("blending: source %s x %s + destination %s x %s (8-bit products, saturating)\n",
                          rgba(x.source).c_str(), factors(x.source_factor).c_str(), rgba(x.destination).c_str(),
                          factors(x.destination_factor).c_str());
        if (x.color_mask != 0xF)
            out += format("colour mask %c%c%c%c keeps the destination's other channels %s\n", (x.color_mask & 1) ? 'R' : '-',
                          (x.color_mask & 2) ? 'G' : '-', (x.color_mask & 4) ? 'B' : '-', (x.color_mask & 8) ? 'A' : '-',
                          rgba(x.destination).c_str());
        out += format("written: %s\n", rgba(e.rgba8).c_str());
    }
    append_later_writes(out, e);
    out += format("rendered pixel: %s%s\n", rgba(e.rendered).c_str(), e.rgba8 == e.rendered ? " (match)" : " (MISMATCH)");
}

/// explain --draw: the vector figure to o.draw_path, and what it drew at the end of the report.
int write_vector_figure(const Options& o, const render::Scene& scene, const render::RenderOptions& ro,
                        const render::PixelExplanation& e, std::string& report) {
    const render::VectorFigure fig = render::draw_vector_figure(scene, ro, e, o.vector_length);
    if (!fig.ok) {
        std::fprintf(stderr, "glim: error: --draw: pixel (%d, %d) shows no lit surface (the background, or lighting "
                             "off): there are no vectors to draw\n", *o.explain_x, *o.explain_y);
        return exit_usage;
    }
    std::vector<unsigned char> png = render::encode_png(fig.image);
    std::string error;
    if (png.empty() || !write_atomically(o.draw_path, png, o.scene_path, error)) {
        std::fprintf(stderr, "glim: error: %s\n", png.empty() ? "cannot encode the PNG" : error.c_str());
        return exit_io;
    }
    report += format("vectors drawn at eye %s, %.6g eye units long, into %s (beside a side view):\n",
                     v3(fig.point).c_str(), fig.length, o.draw_path.c_str());
    for (const render::FigureVector& v : fig.vectors)
        report += format("  %-3s %s\n", v.label.c_str(), v3(v.direction).c_str());
    return exit_ok;
}

}  // namespace

std::string format_explanation(const render::Scene& scene, const render::PixelExplanation& e,
                               const std::string& scene_name, const std::string& source, bool y_down) {
    std::string out;
    out += format("pixel (%d, %d) in GL window coordinates (row 0 at the bottom); image row %d from the top%s\n", e.x,
                  e.y, scene.height - 1 - e.y, y_down ? " (as given with --y-down)" : "");
    if (!e.source.drawn) {
        if (e.cleared)
            out += format("no triangle: the pixel shows glClearColor %s\n", v4(e.clear_color).c_str());
        else
            out += "no triangle and no colour glClear: GL's initial colour (0, 0, 0, 0)\n";
        append_later_writes(out, e);
        out += format("8-bit value: %s; rendered pixel: %s%s\n", rgba(e.rgba8).c_str(), rgba(e.rendered).c_str(),
                      e.rgba8 == e.rendered ? " (match)" : " (MISMATCH)");
        return out;
    }
    if (e.source.kind != render::SourceKind::triangle || e.unfilled_edge >= 0) {
        append_primitive(out, scene, e, scene_name, source);
        append_fragment(out, e);
        return out;
    }
    const render::DrawBatch& b = scene.batches[e.source.batch];
    out += format("drawn by batch %u (%u triangles), triangle %u, made by the call at %s:%u:%u:\n", e.source.batch,
                  b.index_count / 3, e.source.element, scene_name.c_str(), b.source_line, b.source_column);
    out += format("    %.*s\n", static_cast<int>(line_of(source, b.source_line).size()),
                  line_of(source, b.source_line).data());
    out += format("shading: %s; %s-facing%s; depth %.7g\n", shading_name(e.shading), e.back_facing ? "back" : "front",
                  e.clipped ? ", clipped" : "", e.depth);
    out += "vertices (eye space -> window x, y, depth) and the pixel's perspective-correct weights:\n";
    for (int k = 0; k < 3; ++k) {
        const render::VertexExplanation& v = e.vertices[k];
        out += format("  v%d #%u eye %s -> window %s, weight %.6g%s\n", k, v.index, v4(v.position_eye).c_str(),
                      v3(v.window).c_str(), e.barycentric[k], e.provoking == k ? "  (provoking vertex)" : "");
    }

    switch (e.shading) {
        case render::ShadeModel::phong:
            out += "the lighting equation at the pixel (interpolated position, renormalized normal):\n";
            append_lighting(out, e.fragment, "  ");
            break;
        case render::ShadeModel::flat:
            if (e.provoking >= 0) {
                out += format("flat shading takes v%d's lit colour for the whole triangle:\n", e.provoking);
                append_lighting(out, e.vertices[e.provoking].lighting, "  ");
            } else {
                out += format("flat shading takes vertex #%u's colour (the quad's provoking vertex):\n",
                              e.provoking_index);
                append_lighting(out, e.fragment, "  ");
            }
            break;
        case render::ShadeModel::smooth: {
            glm::vec4 mix(0.0f);
            for (int k = 0; k < 3; ++k) {
                out += format("v%d's lit colour (weight %.6g):\n", k, e.barycentric[k]);
                append_lighting(out, e.vertices[k].lighting, "  ");
                mix += e.barycentric[k] * e.vertices[k].lighting.color;
            }
            out += format("interpolated: w0 c0 + w1 c1 + w2 c2 = %s (the rasterizer's planes give %s)\n",
                          v4(mix).c_str(), v4(e.interpolated).c_str());
            break;
        }
    }
    append_fragment(out, e);
    return out;
}

int run_explain(const Options& o) {
    render::Scene scene;
    Timings t;
    if (int status = build_scene(o, scene, t); status != exit_ok) return status;
    std::string error;
    std::optional<std::string> source = read_text(o.scene_path, error);
    if (!source) {
        std::fprintf(stderr, "glim: error: %s\n", error.c_str());
        return exit_io;
    }
    const int x = *o.explain_x;
    const int y = o.y_down ? scene.height - 1 - *o.explain_y : *o.explain_y;
    render::RenderOptions ro;
    ro.threads = o.threads;
    ro.shading_override = o.shading;
    std::optional<render::PixelExplanation> e = render::explain_pixel(scene, ro, x, y);
    if (!e) {
        std::fprintf(stderr, "glim: error: pixel (%d, %d) is outside the %dx%d image\n", *o.explain_x, *o.explain_y,
                     scene.width, scene.height);
        return exit_usage;
    }
    std::string report = format_explanation(scene, *e, o.scene_path, *source, o.y_down);
    if (!o.draw_path.empty()) {
        const int status = write_vector_figure(o, scene, ro, *e, report);
        std::fwrite(report.data(), 1, report.size(), stdout);
        return status;
    }
    std::fwrite(report.data(), 1, report.size(), stdout);
    return exit_ok;
}

}  // namespace glim::cli
