// Texturing of triangle batches: a shader of shaders.hpp (flat, Gouraud or Phong) with the
// texture coordinates (s, t, q) as three more varyings, whose fragment colour is the texture
// environment (texture_sample.hpp) applied to the base shader's colour. llvmpipe's level
// of detail comes from the coordinates at three pixels of the fragment's 2x2 quad, which
// the shader evaluates from the triangle's planes: it needs the fragment's position, so
// textured batches take the fragment path (fragment_raster.hpp), which provides it.
#pragma once

#include "renderer/batch_plan.hpp"
#include "renderer/frame_arrays.hpp"
#include "renderer/lighting.hpp"
#include "renderer/setup.hpp"
#include "renderer/shaders.hpp"
#include "renderer/texture_sample.hpp"

namespace glim::render {

template <class Base>
struct TexturedShader {
    static constexpr int base_varyings = Base::varyings;
    static constexpr int varyings = Base::varyings + 3;  // then s, t, q
    static constexpr bool deferred = false;
    static constexpr bool needs_position = true;
    Base base;
    const Texture* texture;
    TextureUnit unit;
    const glm::vec4* texcoord;
    std::size_t texcoord_count;
    int height;  // of the framebuffer: llvmpipe pairs rows into quads from the image's top

    TexturedShader(const BatchPlan& p, const Scene& scene, const FrameArrays& a)
        : base(p, scene, a),
          texture(&scene.textures[static_cast<std::size_t>(p.state->texture_unit.texture)]),
          unit(p.state->texture_unit),
          texcoord(scene.vertices.texcoord.data()),
          texcoord_count(scene.vertices.texcoord.size()),
          height(scene.height) {}

    void begin_triangle(std::uint32_t provoking, int face) { base.begin_triangle(provoking, face); }
    void load(std::uint32_t v, float* out) const {
        if constexpr (base_varyings > 0) base.load(v, out);
        const glm::vec4 tc = v < texcoord_count ? texcoord[v] : glm::vec4(0, 0, 0, 1);
        out[base_varyings] = tc.s;
        out[base_varyings + 1] = tc.t;
        out[base_varyings + 2] = tc.q;
    }

    /// (s/q, t/q) at pixel (x, y) from the triangle's planes of s, t and q over w.
    template <int N>
    static void coords_at(const TriSetup<N>& t, int x, int y, float& s, float& tt) {
        const float xr = static_cast<float>(x) - t.x0, yr = static_cast<float>(y) - t.y0;
        const auto at = [&](const Plane& p) { return (p.base + p.dy * yr) + p.dx * xr; };
        const float q = at(t.var[base_varyings + 2]);
        const float inv = q != 0.0f ? 1.0f / q : 0.0f;
        s = at(t.var[base_varyings]) * inv;
        tt = at(t.var[base_varyings + 1]) * inv;
    }

    /// The fragment's colour at (x, y) of triangle `t`, with the perspective-corrected varyings v.
    template <int N>
    glm::vec4 fragment_color_at(const TriSetup<N>& t, int x, int y, const float* v) const {
        // The quad's top-left pixel, rows counted from the top of the image.
        const int top = height - 1 - ((height - 1 - y) & ~1);
        const int left = x & ~1;
        float s_tl, t_tl, s_tr, t_tr, s_bl, t_bl;
        coords_at(t, left, top, s_tl, t_tl);
        coords_at(t, left + 1, top, s_tr, t_tr);
        coords_at(t, left, top - 1, s_bl, t_bl);
        const TexLod lod = texture_lod(*texture, s_tr - s_tl, t_tr - t_tl, s_bl - s_tl, t_bl - t_tl);
        const float q = v[base_varyings + 2];
        const float inv_q = q != 0.0f ? 1.0f / q : 0.0f;
        const glm::vec4 texel =
            sample_texture(*texture, v[base_varyings] * inv_q, v[base_varyings + 1] * inv_q, lod);
        return texture_environment(unit, texture->format, clamp01(base.fragment_color(v)), texel);
    }
};

}  // namespace glim::render
