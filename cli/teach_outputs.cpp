#include "cli/teach_outputs.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/file_io.hpp"
#include "renderer/compose.hpp"
#include "renderer/explain.hpp"
#include "renderer/normals_overlay.hpp"
#include "renderer/wireframe.hpp"

namespace glim::cli {

namespace {

const char* shading_label(render::ShadeModel m) {
    switch (m) {
        case render::ShadeModel::flat: return "flat (GL_FLAT)";
        case render::ShadeModel::smooth: return "Gouraud (GL_SMOOTH)";
        case render::ShadeModel::phong: return "Phong (GL_PHONG_WIN)";
    }
    return "";
}

/// The edges first, then the normals, so that a normal is never hidden by an edge it starts on.
void overlay(const Options& o, const render::Scene& scene, const render::RenderOptions& ro, render::Framebuffer& fb) {
    if (o.wireframe) {
        render::WireframeOptions wire;
        wire.honour_depth = !o.wireframe_all;
        render::draw_wireframe(scene, ro, fb, wire);
    }
    if (o.normals != 0) {
        render::NormalsOptions normals;
        normals.kinds = o.normals;
        normals.length = o.normal_length;
        render::draw_normals(scene, ro, fb, normals);
    }
}

}  // namespace

std::string term_output_path(const std::string& output, const char* term) {
    const std::string ext = ".png";
    if (output.size() > ext.size() && output.compare(output.size() - ext.size(), ext.size(), ext) == 0)
        return output.substr(0, output.size() - ext.size()) + "-" + term + ext;
    return output + "-" + term + ext;
}

int apply_teaching_outputs(const Options& o, const render::Scene& scene, const render::RenderOptions& ro,
                           render::Framebuffer& fb) {
    for (render::Term t : {render::term_ambient, render::term_diffuse, render::term_specular, render::term_emission}) {
        if (!(o.terms & t)) continue;
        render::Framebuffer term_fb = render::render(render::scene_with_terms(scene, t), ro);
        const std::string path = term_output_path(o.output_path, render::term_name(t));
        std::vector<unsigned char> png = render::encode_png(term_fb);
        std::string error;
        if (png.empty() || !write_atomically(path, png, o.scene_path, error)) {
            std::fprintf(stderr, "glim: error: %s\n", png.empty() ? "cannot encode the PNG" : error.c_str());
            return exit_io;
        }
    }

    if (!o.compare.empty()) {
        std::vector<render::Framebuffer> panels;
        std::vector<std::string> labels;
        for (render::ShadeModel m : o.compare) {
            render::RenderOptions panel_options = ro;
            panel_options.shading_override = m;
            panels.push_back(render::render(scene, panel_options));
            overlay(o, scene, panel_options, panels.back());
            labels.push_back(shading_label(m));
        }
        fb = render::compose_side_by_side(panels, labels);
        return exit_ok;
    }
    overlay(o, scene, ro, fb);
    if (!o.labels.empty()) {
        const std::vector<render::Viewport> panels = render::scene_panels(scene);
        if (panels.size() != o.labels.size()) {
            std::fprintf(stderr, "glim: error: --labels gives %zu label%s, but the scene draws %zu panel%s (viewports):",
                         o.labels.size(), o.labels.size() == 1 ? "" : "s", panels.size(), panels.size() == 1 ? "" : "s");
            for (const render::Viewport& v : panels) std::fprintf(stderr, " %dx%d at (%d, %d)", v.width, v.height, v.x, v.y);
            std::fprintf(stderr, "\n");
            return exit_usage;
        }
        for (std::size_t i = 0; i < panels.size(); ++i) {
            const int width = render::text_width(o.labels[i], render::label_scale_for(panels[i].width));
            if (width > panels[i].width) {
                std::fprintf(stderr, "glim: error: --labels: '%s' is %d pixels wide, wider than its %d-pixel panel\n",
                             o.labels[i].c_str(), width, panels[i].width);
                return exit_usage;
            }
        }
        fb = render::label_panels(fb, panels, o.labels);
    }
    return exit_ok;
}

}  // namespace glim::cli
