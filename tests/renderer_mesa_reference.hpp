// Replays a render::Scene through Mesa's OSMesa (llvmpipe) with the same GL
// calls a script would make, so renderer tests can compare against the
// reference implementation pixel by pixel. Lights and vertices are given in
// eye space, so the modelview stays the identity.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"

namespace glim::render::test {

class MesaReference {
  public:
    MesaReference() { ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr); }
    ~MesaReference() {
        if (ctx_) OSMesaDestroyContext(ctx_);
    }
    bool ok() const { return ctx_ != nullptr; }

    /// The scene rendered by llvmpipe; returns an empty framebuffer on failure.
    /// ShadeModel::phong is not GL: those batches are drawn smooth.
    Framebuffer render(const Scene& scene) {
        Framebuffer fb(scene.width, scene.height);
        buffer_.assign(static_cast<std::size_t>(scene.width) * scene.height * 4, 0);
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, scene.width, scene.height)) return {};
        // Initial contents as glim's framebuffer: colour 0, depth 1.
        glClearColor(0, 0, 0, 0);
        glClearDepth(1);
        glDepthMask(GL_TRUE);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        for (const Command& cmd : scene.commands) {
            if (cmd.kind == Command::Kind::clear) {
                const ClearOp& c = scene.clears[cmd.index];
                glClearColor(c.clear_color.r, c.clear_color.g, c.clear_color.b, c.clear_color.a);
                glClearDepth(c.clear_depth);
                glDepthMask(GL_TRUE);
                glClear((c.color ? GL_COLOR_BUFFER_BIT : 0) | (c.depth ? GL_DEPTH_BUFFER_BIT : 0));
            } else {
                draw(scene, scene.batches[cmd.index]);
            }
        }
        glFinish();
        read_back(fb);
        return fb;
    }

    /// Raw GL: a w x h context in GL's initial state (identity matrices),
    /// drawn by `draw`, read back.
    template <class Draw>
    Framebuffer render_gl(int w, int h, Draw draw) {
        Framebuffer fb(w, h);
        buffer_.assign(static_cast<std::size_t>(w) * h * 4, 0);
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h)) return {};
        glViewport(0, 0, w, h);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glDisable(GL_COLOR_MATERIAL);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        draw();
        glFinish();
        read_back(fb);
        return fb;
    }

  private:
    /// OSMesa's rows are `width` pixels apart, the framebuffer's `pitch`.
    void read_back(Framebuffer& fb) const {
        for (int y = 0; y < fb.height; ++y)
            for (int x = 0; x < fb.width; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * fb.width + x;
                fb.at(x, y) = RGBA8{buffer_[4 * i], buffer_[4 * i + 1], buffer_[4 * i + 2], buffer_[4 * i + 3]};
            }
    }

    static GLenum depth_func(DepthFunc f) {
        switch (f) {
            case DepthFunc::never: return GL_NEVER;
            case DepthFunc::less: return GL_LESS;
            case DepthFunc::equal: return GL_EQUAL;
            case DepthFunc::lequal: return GL_LEQUAL;
            case DepthFunc::greater: return GL_GREATER;
            case DepthFunc::notequal: return GL_NOTEQUAL;
            case DepthFunc::gequal: return GL_GEQUAL;
            case DepthFunc::always: return GL_ALWAYS;
        }
        return GL_LESS;
    }
    static void enable(GLenum cap, bool on) { on ? glEnable(cap) : glDisable(cap); }
    static void material(GLenum face, const Material& m) {
        glMaterialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
        glMaterialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
        glMaterialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
        glMaterialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
        glMaterialf(face, GL_SHININESS, m.shininess);
    }

    void draw(const Scene& scene, const DrawBatch& b) {
        const RenderState& st = scene.states[b.state];
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(glm::value_ptr(st.clip_from_eye));
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glViewport(st.viewport.x, st.viewport.y, st.viewport.width, st.viewport.height);
        glDepthRange(st.depth_near, st.depth_far);
        enable(GL_DEPTH_TEST, st.depth_test);
        glDepthMask(st.depth_write ? GL_TRUE : GL_FALSE);
        glDepthFunc(depth_func(st.depth_func));
        enable(GL_CULL_FACE, st.cull);
        glCullFace(st.cull_mode == CullMode::front ? GL_FRONT : st.cull_mode == CullMode::back ? GL_BACK
                                                                                               : GL_FRONT_AND_BACK);
        glFrontFace(st.front_face == FrontFace::ccw ? GL_CCW : GL_CW);
        glShadeModel(st.shade_model == ShadeModel::flat ? GL_FLAT : GL_SMOOTH);
        enable(GL_LIGHTING, st.lighting);
        glDisable(GL_COLOR_MATERIAL);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(st.light_model.ambient));
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, st.light_model.local_viewer);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, st.light_model.two_side);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                      st.light_model.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        for (int i = 0; i < max_lights; ++i) {
            const Light& l = st.lights[i];
            const GLenum id = GL_LIGHT0 + i;
            enable(id, l.enabled);
            glLightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient));
            glLightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse));
            glLightfv(id, GL_SPECULAR, glm::value_ptr(l.specular));
            glLightfv(id, GL_POSITION, glm::value_ptr(l.position_eye));
            glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(l.spot_direction_eye));
            glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
            glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
            glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
            glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
            glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
        }
        material(GL_FRONT, st.front);
        material(GL_BACK, st.back);
        if (st.color_material) {
            const GLenum face = st.color_material_front && st.color_material_back ? GL_FRONT_AND_BACK
                                : st.color_material_front                     ? GL_FRONT
                                                                              : GL_BACK;
            GLenum mode = GL_AMBIENT_AND_DIFFUSE;
            switch (st.color_material_mode) {
                case ColorMaterialMode::ambient: mode = GL_AMBIENT; break;
                case ColorMaterialMode::diffuse: mode = GL_DIFFUSE; break;
                case ColorMaterialMode::specular: mode = GL_SPECULAR; break;
                case ColorMaterialMode::emission: mode = GL_EMISSION; break;
                case ColorMaterialMode::ambient_and_diffuse: mode = GL_AMBIENT_AND_DIFFUSE; break;
            }
            glColorMaterial(face, mode);
            glEnable(GL_COLOR_MATERIAL);
        }
        glBegin(GL_TRIANGLES);
        for (std::uint32_t i = 0; i < b.index_count; ++i) {
            const std::uint32_t v = scene.indices[b.first_index + i];
            glColor4fv(glm::value_ptr(scene.vertices.color[v]));
            glNormal3fv(glm::value_ptr(scene.vertices.normal_eye[v]));
            glVertex4fv(glm::value_ptr(scene.vertices.position_eye[v]));
        }
        glEnd();
    }

    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_;
};

/// The comparison figures between two images.
struct ImageDiff {
    double mean_abs = 0;          // mean absolute channel difference (0-255 units)
    double frac_over_2 = 0;       // fraction of pixels with a channel differing by more than 2
    double coverage_diff = 0;     // fraction of pixels drawn in one image only
    int max_diff = 0;
    long long pixels_over_2 = 0, coverage_mismatches = 0;
};

/// `background` marks undrawn pixels (the clear colour) for the coverage figure.
inline ImageDiff compare_images(const Framebuffer& a, const Framebuffer& b, RGBA8 background) {
    ImageDiff d;
    if (a.width != b.width || a.height != b.height || a.color.empty()) {
        d.mean_abs = 255;
        d.frac_over_2 = d.coverage_diff = 1;
        return d;
    }
    long long sum = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const RGBA8 p = a.at(x, y), q = b.at(x, y);
            const int diffs[4] = {std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b), std::abs(p.a - q.a)};
            int m = 0;
            for (int c : diffs) {
                sum += c;
                m = std::max(m, c);
            }
            d.max_diff = std::max(d.max_diff, m);
            if (m > 2) ++d.pixels_over_2;
            if ((p == background) != (q == background)) ++d.coverage_mismatches;
        }
    const double n = static_cast<double>(a.width) * a.height;
    d.mean_abs = static_cast<double>(sum) / (4.0 * n);
    d.frac_over_2 = static_cast<double>(d.pixels_over_2) / n;
    d.coverage_diff = static_cast<double>(d.coverage_mismatches) / n;
    return d;
}

}  // namespace glim::render::test
