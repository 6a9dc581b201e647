// The three shading models as rasterizer shaders. Each is copied per worker:
// begin_triangle() picks the face, load() gives a vertex's varyings (before
// the divide by w), shade() turns interpolated varyings into a pixel.
#pragma once

#include <glm/geometric.hpp>

#include "renderer/framebuffer.hpp"
#include "renderer/lighting.hpp"
#include "renderer/pipeline.hpp"

namespace glim::render {

inline RGBA8 to_rgba8(const glm::vec4& c) {
    return RGBA8{unorm8_from_float(c.r), unorm8_from_float(c.g), unorm8_from_float(c.b), unorm8_from_float(c.a)};
}

/// Eye position divided by w, as the lighting equation wants it.
inline glm::vec3 eye_point(const glm::vec4& p) {
    return p.w != 0.0f && p.w != 1.0f ? glm::vec3(p) / p.w : glm::vec3(p);
}

/// GL_FLAT: the provoking vertex's lit colour for the whole triangle (and for
/// every piece clipping makes of it).
struct FlatShader {
    static constexpr int varyings = 0;
    static constexpr bool deferred = false;
    const glm::vec4* lit[2];
    RGBA8 color;

    FlatShader(const BatchPlan&, const Scene&, const FrameArrays& a) : lit{a.lit[0].data(), a.lit[1].data()} {}
    void begin_triangle(std::uint32_t provoking, int face) { color = to_rgba8(lit[face][provoking]); }
    void load(std::uint32_t, float*) const {}
    RGBA8 shade(const float*) const { return color; }
};

/// GL_SMOOTH: per-vertex lit colours, interpolated perspective-correctly.
struct GouraudShader {
    static constexpr int varyings = 4;
    static constexpr bool deferred = false;
    const glm::vec4* lit[2];
    const glm::vec4* face_lit = nullptr;

    GouraudShader(const BatchPlan&, const Scene&, const FrameArrays& a) : lit{a.lit[0].data(), a.lit[1].data()} {}
    void begin_triangle(std::uint32_t, int face) { face_lit = lit[face]; }
    void load(std::uint32_t v, float* out) const {
        const glm::vec4& c = face_lit[v];
        out[0] = c.r;
        out[1] = c.g;
        out[2] = c.b;
        out[3] = c.a;
    }
    RGBA8 shade(const float* v) const {
        return RGBA8{unorm8_from_float(v[0]), unorm8_from_float(v[1]), unorm8_from_float(v[2]),
                     unorm8_from_float(v[3])};
    }
};

/// GL_PHONG_WIN: eye position and normal (and the vertex colour when colour
/// material needs it) interpolated perspective-correctly; the normal is
/// renormalized and the same lighting equation runs per fragment. Shading is
/// deferred to the end of the frame (or the next clear), so it runs once per
/// visible pixel however much overdraw there is.
template <unsigned F, bool HasColor>
struct PhongShader {
    static constexpr int varyings = HasColor ? 10 : 6;
    static constexpr bool deferred = true;
    static_assert(varyings <= max_deferred_varyings);
    const LightingContext* lc;
    const glm::vec4* position;
    const glm::vec3* normal;
    const glm::vec4* color;
    int face = 0;

    PhongShader(const BatchPlan& plan, const Scene& scene, const FrameArrays&)
        : lc(&plan.lighting_context),
          position(scene.vertices.position_eye.data()),
          normal(scene.vertices.normal_eye.data()),
          color(scene.vertices.color.data()) {}
    void begin_triangle(std::uint32_t, int f) {
        // One-sided lighting lights back faces with the front material and
        // the normal as given; two-sided uses the back material and -n.
        face = lc->two_side ? f : 0;
    }
    void load(std::uint32_t v, float* out) const {
        const glm::vec3 p = eye_point(position[v]);
        const glm::vec3& n = normal[v];
        out[0] = p.x;
        out[1] = p.y;
        out[2] = p.z;
        out[3] = n.x;
        out[4] = n.y;
        out[5] = n.z;
        if constexpr (HasColor) {
            const glm::vec4& c = color[v];
            out[6] = c.r;
            out[7] = c.g;
            out[8] = c.b;
            out[9] = c.a;
        }
    }
    static RGBA8 shade_face(const LightingContext& lc, int face, const float* v) {
        const glm::vec3 p(v[0], v[1], v[2]);
        const glm::vec3 n = safe_normalize(glm::vec3(v[3], v[4], v[5])) * (face == 1 ? -1.0f : 1.0f);
        glm::vec4 c(1.0f);
        if constexpr (HasColor) c = glm::vec4(v[6], v[7], v[8], v[9]);
        return to_rgba8(light_face<F>(lc, face, p, n, c));
    }
    RGBA8 shade(const float* v) const { return shade_face(*lc, face, v); }

    DeferredTriangle defer(const TriSetup<varyings>& t) const {
        DeferredTriangle d{};
        d.x0 = t.x0;
        d.y0 = t.y0;
        d.oow = t.oow;
        for (int k = 0; k < varyings; ++k) d.var[k] = t.var[k];
        d.shader_data = lc;
        d.face = face;
        d.shade = &resolve;
        return d;
    }
    static RGBA8 resolve(const DeferredTriangle& d, int x, int y) {
        float v[varyings];
        interpolate_varyings<varyings>(d.x0, d.y0, d.oow, d.var, x, y, v);
        return shade_face(*static_cast<const LightingContext*>(d.shader_data), d.face, v);
    }
};

}  // namespace glim::render
