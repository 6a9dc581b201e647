// The fragment path: triangles of batches whose fragments need more than the
// depth test (fog, alpha and stencil tests, blending, logic op, colour mask,
// polygon offset) walk their spans one fragment at a time and send each
// through process_fragment (fragment_ops.hpp), the operations points and
// lines use. The fast paths (raster.hpp, raster_lanes.hpp, deferred/) stay as
// they are for every other batch.
#pragma once

#include <algorithm>
#include <cmath>

#include "renderer/fragment_ops.hpp"
#include "renderer/raster.hpp"
#include "renderer/shaders.hpp"

namespace glim::render {

/// A shader of shaders.hpp with the fog coordinate as one more varying,
/// shading each fragment immediately (also GL_PHONG_WIN, which is otherwise
/// deferred: blending needs the colour of every fragment in order).
template <class Base>
struct FragmentShader {
    static constexpr int base_varyings = Base::varyings;
    static constexpr int varyings = Base::varyings + 1;
    static constexpr bool deferred = false;
    static constexpr bool per_fragment = true;
    Base base;
    const VertexArrays* vertices;
    const FragmentProgram* program;

    FragmentShader(const BatchPlan& plan, const Scene& scene, const FrameArrays& arrays)
        : base(plan, scene, arrays), vertices(&scene.vertices), program(&plan.ops.program) {}
    void begin_triangle(std::uint32_t provoking, int face) { base.begin_triangle(provoking, face); }
    void load(std::uint32_t v, float* out) const {
        if constexpr (base_varyings > 0) base.load(v, out);
        out[base_varyings] = fog_coordinate(vertices->position_eye[v]);
    }
    /// W fragments' colours after fog, packed as RGBA8 (the lane walk's
    /// LaneShading::group_fragments does the operations after it).
    template <int W>
    simd::U<W> shade_lanes(const simd::F<W>* v) const {
        simd::F<W> c[4];
        base.template color_lanes<W>(v, c);
        if (program->fog) apply_fog_lanes<W>(*program, c, v[varyings - 1]);
        return pack_rgba_lanes<W>(c[0], c[1], c[2], c[3]);
    }
};

/// Whether the lane walk can do a batch's operations: all but the stencil
/// test and the logic op, which take raster_triangle_fragments.
inline bool lanes_serve(const FragmentProgram& p) { return !p.stencil_test && !p.logic_op; }

/// Rasterizes the rows of `t` in `band` through every fragment operation.
template <class Shader, bool DepthTest>
void raster_triangle_fragments(const TriSetup<Shader::varyings>& t, const Shader& shader, const RasterTarget& target,
                               const RowBand& band, RasterCounters& counters) {
    constexpr int N = Shader::varyings;
    for_each_span(t, band, [&](int row, int x_lo, int x_hi) {
        counters.fragments += static_cast<std::uint64_t>(x_hi - x_lo + 1);
        const RowStart<N> rs = start_row(t, target, row);
        std::uint8_t* stencil = target.stencil ? target.stencil + static_cast<std::size_t>(row) * target.pitch : nullptr;
        std::uint64_t shaded = 0;
        for (int x = x_lo; x <= x_hi; ++x) {
            const float xr = static_cast<float>(x) - t.x0;
            float z = rs.z + t.z.dx * xr;
            z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
            const float oow = rs.oow + t.oow.dx * xr;
            const float w = oow > 0.0f ? 1.0f / oow : 0.0f;
            float v[N];
            for (int k = 0; k < N; ++k) v[k] = (rs.var[k] + t.var[k].dx * xr) * w;
            const PixelRef px{rs.color + x, rs.depth + x, stencil ? stencil + x : nullptr};
            glm::vec4 color;
            // A textured shader's level of detail needs the triangle and the position.
            if constexpr (requires { decltype(shader.base)::needs_position; })
                color = shader.base.fragment_color_at(t, x, row, v);
            else
                color = shader.base.fragment_color(v);
            if (!process_fragment(target.ops, DepthTest, px, z, color, v[N - 1])) continue;
            ++shaded;
            if (rs.ids) rs.ids[x] = no_deferred;
        }
        counters.shaded += shaded;
    });
}

}  // namespace glim::render
