// The OpenGL 1.x fixed-function lighting equation (GL 2.1 spec 2.14.1, with
// Mesa's choices where the spec leaves room), written once and used for
// vertex lighting (flat, Gouraud) and per-fragment lighting (Phong).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

/// Parts of the equation a state may need. Shaders are instantiated on a set
/// of these bits: a clear bit compiles the term out; a set bit means "may be
/// needed", and the per-light flags decide at run time.
enum LightFeature : unsigned {
    lf_specular = 1u << 0,       // some light can produce a specular term
    lf_positional = 1u << 1,     // some light has w != 0 (distance, attenuation)
    lf_spot = 1u << 2,           // some positional light has cutoff != 180
    lf_local_viewer = 1u << 3,   // GL_LIGHT_MODEL_LOCAL_VIEWER may be on
    lf_all = (1u << 4) - 1,
};

/// A light as the equation consumes it, with per-state constants folded in.
struct PreparedLight {
    glm::vec3 ambient{0}, diffuse{0}, specular{0};  // the light's colours (rgb)
    glm::vec3 position{0};       // positional: eye position / w; directional: unit direction to the light
    glm::vec3 half_infinite{0};  // directional + infinite viewer: normalize(dir + (0,0,1)), as Mesa precomputes
    glm::vec3 spot_direction{0, 0, -1};  // unit
    float spot_exponent = 0;
    float cos_cutoff = -1;
    float kc = 1, kl = 0, kq = 0;
    bool positional = false;
    bool spot = false;        // positional and cutoff != 180 (directional spots are folded into the colours)
    bool attenuated = false;  // positional and (kc, kl, kq) != (1, 0, 0)
    bool has_specular = false;
};

/// Material parameters of one face (front 0, back 1).
struct FaceMaterial {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1}, diffuse{0.8f, 0.8f, 0.8f, 1};
    glm::vec4 specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
    float shininess = 0;
};

/// Everything the equation needs from a RenderState, computed once per batch.
struct LightingContext {
    int light_count = 0;  // enabled lights only, in GL order
    PreparedLight lights[max_lights];
    FaceMaterial face[2];
    glm::vec3 global_ambient{0.2f};
    bool color_material = false;
    bool color_material_face[2] = {true, true};
    ColorMaterialMode color_material_mode = ColorMaterialMode::ambient_and_diffuse;
    bool separate_specular = false;
    bool reflection_model = false;  // Phong's R.V instead of Blinn's N.H
    bool two_side = false;
    bool local_viewer = false;
    unsigned features = 0;  // LightFeature bits this state needs
};

/// Builds the context from a state snapshot (lights already in eye space).
LightingContext prepare_lighting(const RenderState& state);

/// Clamps to [0,1]; NaN becomes 0.
inline float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }
inline glm::vec4 clamp01(const glm::vec4& c) { return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(c.a)}; }

/// lo < v <= hi for 0 <= lo < hi finite, false for negative v and NaN, as a
/// single unsigned comparison of the bits (non-negative floats order as
/// their bits). Why not (v > lo) & (v <= hi): GCC lowers a template compiled
/// outside the AVX-512 entry points before inlining it there, and then
/// splits an AND of two 16-lane comparisons into 16 scalar ones (AVX-512
/// compares into mask registers); one comparison feeding selects stays one
/// instruction.
template <int W>
inline simd::I<W> in_bits_range(simd::F<W> v, float lo, float hi) {
    std::uint32_t lo_bits, hi_bits;
    std::memcpy(&lo_bits, &lo, sizeof lo_bits);
    std::memcpy(&hi_bits, &hi, sizeof hi_bits);
    return reinterpret_cast<simd::U<W>>(v) - (lo_bits + 1u) < hi_bits - lo_bits;
}

/// log2(x) for finite x > 0: exponent from the bits, mantissa through
/// 2/ln2 atanh(t) with t = (m - 1) / (m + 1) on [sqrt(1/2), sqrt(2)); the
/// series error (< 1e-9) is far below float rounding.
template <int W>
inline simd::F<W> fast_log2(simd::F<W> x) {
    using namespace simd;
    U<W> bits = reinterpret_cast<U<W>>(x);
    I<W> e = reinterpret_cast<I<W>>((bits >> 23) & 0xffu) - 127;
    bits = (bits & 0x7fffffu) | 0x3f800000u;
    F<W> m = reinterpret_cast<F<W>>(bits);
    const I<W> upper = m > 1.41421356f;
    m = select<W>(upper, m * 0.5f, m);
    e -= upper;  // the mask is -1 where true
    const F<W> t = (m - 1.0f) / (m + 1.0f);
    const F<W> t2 = t * t;
    const F<W> series =
        2.88539008f + t2 * (0.961796694f + t2 * (0.577078016f + t2 * (0.412198583f + t2 * 0.320598898f)));
    return to_float<W>(e) + t * series;
}

/// 2^z for z <= 0: 2^round(z) through the exponent bits times e^(f ln 2),
/// |f| <= 1/2, by its Taylor series to degree 7 (error < 1e-8); 0 below -126.
template <int W>
inline simd::F<W> fast_exp2(simd::F<W> z) {
    using namespace simd;
    const I<W> in_range = z > -126.0f;
    z = select<W>(in_range, z, splat<W>(0.0f));
    // Round to nearest even without a libm call: adding 1.5 * 2^23 leaves no
    // fraction bits, and the default rounding mode rounds exactly as
    // nearbyint; exact for |z| < 2^22.
    const F<W> n = (z + 12582912.0f) - 12582912.0f;
    const F<W> u = (z - n) * 0.693147181f;
    const F<W> poly =
        1.0f +
        u * (1.0f + u * (0.5f + u * (0.166666667f + u * (0.0416666667f + u * (0.00833333333f +
                                                                             u * (0.00138888889f + u * 0.000198412698f))))));
    const U<W> scale_bits = reinterpret_cast<U<W>>(to_int<W>(n) + 127) << 23;
    return select<W>(in_range, poly * reinterpret_cast<F<W>>(scale_bits), splat<W>(0.0f));
}

/// x^y for x in (0, 1] and y in (0, 128], as llvmpipe evaluates pow: exp2(y
/// log2 x). Relative error below 2e-5 at y = 128 (0.005 in 8-bit units).
/// x <= 0 (or NaN) gives 0, x >= 1 gives 1.
template <int W>
inline simd::F<W> fast_pow(simd::F<W> x, float y) {
    using namespace simd;
    const I<W> positive = x > 0.0f, below_one = x < 1.0f;
    const F<W> safe_x = select<W>(in_bits_range<W>(x, 0.0f, 0.99999994f), x, splat<W>(0.5f));
    const F<W> r = fast_exp2<W>(y * fast_log2<W>(safe_x));
    return select<W>(positive, select<W>(below_one, r, splat<W>(1.0f)), splat<W>(0.0f));
}

inline float fast_log2(float x) { return fast_log2<1>(simd::F<1>{x})[0]; }
inline float fast_exp2(float z) { return fast_exp2<1>(simd::F<1>{z})[0]; }
inline float fast_pow(float x, float y) { return fast_pow<1>(simd::F<1>{x}, y)[0]; }

/// (n.h)^s for the specular factor. s = 0 gives 1 (also for n.h = 0), which
/// is GL's f_i rule: full specular wherever n.L > 0.
template <int W>
inline simd::F<W> specular_power(simd::F<W> n_dot_h, float shininess) {
    if (shininess == 0.0f) return simd::splat<W>(1.0f);
    return fast_pow<W>(n_dot_h, shininess);
}
inline float specular_power(float n_dot_h, float shininess) {
    return specular_power<1>(simd::F<1>{n_dot_h}, shininess)[0];
}

/// Unit vector, or zero for a (near) zero or non-finite vector: never NaN.
template <int W>
inline simd::Vec3<W> safe_normalize(const simd::Vec3<W>& v) {
    using namespace simd;
    const F<W> len2 = dot<W>(v, v);
    const I<W> ok = in_bits_range<W>(len2, 1e-30f, 3.40282347e38f);
    const F<W> scale = 1.0f / sqrt<W>(select<W>(ok, len2, splat<W>(1.0f)));
    return select<W>(ok, v * scale, Vec3<W>{splat<W>(0.0f), splat<W>(0.0f), splat<W>(0.0f)});
}
inline glm::vec3 safe_normalize(glm::vec3 v) {
    const float len2 = glm::dot(v, v);
    if (!(len2 > 1e-30f) || !std::isfinite(len2)) return glm::vec3(0);
    return v * (1.0f / std::sqrt(len2));
}

/// Clamps to [0,1]; NaN becomes 0.
template <int W>
inline simd::F<W> clamp01(simd::F<W> v) {
    using namespace simd;
    return select<W>(v > 0.0f, select<W>(v < 1.0f, v, splat<W>(1.0f)), splat<W>(0.0f));
}

/// W points' colours as lanes (rgb and alpha).
template <int W>
struct Color4 {
    simd::Vec3<W> rgb;
    simd::F<W> a;
};

/// The colour of one face at W eye positions p with normals n (already
/// negated for the back face). `vertex_color` feeds GL_COLOR_MATERIAL.
/// Returns the fragment colour before the final clamp: rgb = clamp(primary) +
/// clamp(secondary) when the specular colour is separate (GL adds them after
/// clamping both, and the sum of interpolated colours is the interpolation of
/// the sum), else clamp(primary + specular); alpha = the diffuse alpha.
///
/// A lane computes exactly what the scalar equation computes: every branch
/// on a lane's value is a select of the same arithmetic, and branches on the
/// state (per light, per face) stay branches.
template <unsigned F, int W>
Color4<W> light_lanes(const LightingContext& lc, int face, const simd::Vec3<W>& p, const simd::Vec3<W>& n,
                      const Color4<W>& vertex_color) {
    using namespace simd;
    using V = simd::F<W>;
    const FaceMaterial& m = lc.face[face];
    auto uniform = [](const glm::vec4& c) { return Color4<W>{splat3<W>(c.r, c.g, c.b), splat<W>(c.a)}; };
    Color4<W> a_cm = uniform(m.ambient), d_cm = uniform(m.diffuse), s_cm = uniform(m.specular),
              e_cm = uniform(m.emission);
    if (lc.color_material && lc.color_material_face[face]) {
        switch (lc.color_material_mode) {
            case ColorMaterialMode::ambient: a_cm = vertex_color; break;
            case ColorMaterialMode::diffuse: d_cm = vertex_color; break;
            case ColorMaterialMode::specular: s_cm = vertex_color; break;
            case ColorMaterialMode::emission: e_cm = vertex_color; break;
            case ColorMaterialMode::ambient_and_diffuse: a_cm = d_cm = vertex_color; break;
        }
    }

    // Sum the lights' colours weighted by their factors, then multiply by the
    // material once: a_cm*sum(att*a_cl) == sum(att*a_cm*a_cl) componentwise.
    const Vec3<W> zero3 = splat3<W>(0.0f, 0.0f, 0.0f);
    Vec3<W> ambient_sum = zero3, diffuse_sum = zero3, specular_sum = zero3;
    Vec3<W> to_eye = splat3<W>(0.0f, 0.0f, 1.0f);  // VP_e for the infinite viewer
    bool local_viewer = false;
    if constexpr ((F & lf_local_viewer) != 0) {
        local_viewer = lc.local_viewer;
        if (local_viewer) to_eye = safe_normalize<W>(-p);
    }

    for (int i = 0; i < lc.light_count; ++i) {
        const PreparedLight& light = lc.lights[i];
        Vec3<W> to_light = splat3<W>(light.position.x, light.position.y, light.position.z);
        V att = splat<W>(1.0f);
        I<W> active = splat<W>(0.0f) == 0.0f;  // all lanes
        if constexpr ((F & lf_positional) != 0) {
            if (light.positional) {
                const Vec3<W> d = to_light - p;
                const V dist2 = dot<W>(d, d);
                const V dist = sqrt<W>(dist2);
                const I<W> apart = dist > 1e-30f;
                to_light = select<W>(apart, d * (1.0f / select<W>(apart, dist, splat<W>(1.0f))), zero3);
                if (light.attenuated) {
                    // Mesa's form of 1/(kc + kl d + kq d^2); a zero denominator
                    // (all factors 0) gives a huge finite factor, not inf.
                    const V denom = light.kc + dist * (light.kl + dist * light.kq);
                    att = 1.0f / select<W>(denom < 1e-30f, splat<W>(1e-30f), denom);
                }
                if constexpr ((F & lf_spot) != 0) {
                    if (light.spot) {
                        const Vec3<W> sd = splat3<W>(light.spot_direction.x, light.spot_direction.y,
                                                     light.spot_direction.z);
                        const V spot_dot = -dot<W>(to_light, sd);
                        // Outside the cone the light is gone, ambient included.
                        active = spot_dot >= light.cos_cutoff;
                        if (!any<W>(active)) continue;
                        if (light.spot_exponent != 0.0f) att = att * fast_pow<W>(spot_dot, light.spot_exponent);
                    }
                }
            }
        }
        const Vec3<W> amb = splat3<W>(light.ambient.x, light.ambient.y, light.ambient.z);
        ambient_sum = select<W>(active, ambient_sum + att * amb, ambient_sum);
        const V n_dot_l = dot<W>(n, to_light);
        // active & (n_dot_l > 0), as one comparison (see in_bits_range); else
        // ambient only on this side.
        const I<W> lit = select<W>(active, n_dot_l, splat<W>(0.0f)) > 0.0f;
        if (!any<W>(lit)) continue;
        const Vec3<W> dif = splat3<W>(light.diffuse.x, light.diffuse.y, light.diffuse.z);
        diffuse_sum = select<W>(lit, diffuse_sum + (att * n_dot_l) * dif, diffuse_sum);
        if constexpr ((F & lf_specular) != 0) {
            if (!light.has_specular) continue;
            V s;
            if (lc.reflection_model) {
                // Phong: R = 2(n.L)n - L, the mirror of L about n.
                const Vec3<W> r = (2.0f * n_dot_l) * n - to_light;
                s = dot<W>(r, to_eye);
            } else {
                Vec3<W> h = splat3<W>(light.half_infinite.x, light.half_infinite.y, light.half_infinite.z);
                if constexpr ((F & (lf_positional | lf_local_viewer)) != 0) {
                    if (light.positional || local_viewer) h = safe_normalize<W>(to_light + to_eye);
                }
                s = dot<W>(n, h);
            }
            const Vec3<W> spe = splat3<W>(light.specular.x, light.specular.y, light.specular.z);
            specular_sum =
                select<W>(lit, specular_sum + (att * specular_power<W>(s, m.shininess)) * spe, specular_sum);
        }
    }

    const Vec3<W> ga = splat3<W>(lc.global_ambient.x, lc.global_ambient.y, lc.global_ambient.z);
    const Vec3<W> primary = ((e_cm.rgb + a_cm.rgb * ga) + a_cm.rgb * ambient_sum) + d_cm.rgb * diffuse_sum;
    const Vec3<W> specular = s_cm.rgb * specular_sum;
    Color4<W> out;
    if (lc.separate_specular) {
        const Vec3<W> p3{clamp01<W>(primary.x), clamp01<W>(primary.y), clamp01<W>(primary.z)};
        const Vec3<W> s3{clamp01<W>(specular.x), clamp01<W>(specular.y), clamp01<W>(specular.z)};
        out.rgb = p3 + s3;
    } else {
        const Vec3<W> sum = primary + specular;
        out.rgb = {clamp01<W>(sum.x), clamp01<W>(sum.y), clamp01<W>(sum.z)};
    }
    out.a = clamp01<W>(d_cm.a);
    return out;
}

/// One point's colour (light_lanes on a single lane): for explanations, tests
/// and the scalar paths, bit-identical to every lane of the wide paths.
template <unsigned F>
glm::vec4 light_face(const LightingContext& lc, int face, glm::vec3 p, glm::vec3 n, const glm::vec4& vertex_color) {
    using L = simd::F<1>;
    const simd::Vec3<1> p1{L{p.x}, L{p.y}, L{p.z}};
    const simd::Vec3<1> n1{L{n.x}, L{n.y}, L{n.z}};
    const Color4<1> c1{{L{vertex_color.r}, L{vertex_color.g}, L{vertex_color.b}}, L{vertex_color.a}};
    const Color4<1> out = light_lanes<F, 1>(lc, face, p1, n1, c1);
    return {out.rgb.x[0], out.rgb.y[0], out.rgb.z[0], out.a[0]};
}

/// Lighting disabled: the vertex colour, clamped.
inline glm::vec4 unlit_color(const glm::vec4& vertex_color) { return clamp01(vertex_color); }

}  // namespace glim::render
