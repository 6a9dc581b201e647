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

/// log2(x) for finite x > 0: exponent from the bits, mantissa through
/// 2/ln2 atanh(t) with t = (m - 1) / (m + 1) on [sqrt(1/2), sqrt(2)); the
/// series error (< 1e-9) is far below float rounding.
inline float fast_log2(float x) {
    std::uint32_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    int e = static_cast<int>((bits >> 23) & 0xffu) - 127;
    bits = (bits & 0x7fffffu) | 0x3f800000u;
    float m;
    std::memcpy(&m, &bits, sizeof m);
    if (m > 1.41421356f) {
        m *= 0.5f;
        ++e;
    }
    const float t = (m - 1.0f) / (m + 1.0f);
    const float t2 = t * t;
    const float series =
        2.88539008f + t2 * (0.961796694f + t2 * (0.577078016f + t2 * (0.412198583f + t2 * 0.320598898f)));
    return static_cast<float>(e) + t * series;
}

/// 2^z for z <= 0: 2^round(z) through the exponent bits times e^(f ln 2),
/// |f| <= 1/2, by its Taylor series to degree 7 (error < 1e-8).
inline float fast_exp2(float z) {
    if (!(z > -126.0f)) return 0.0f;
    // round-to-nearest-even of z without a libm call (nearbyint is one on
    // baseline x86-64): adding 1.5 * 2^23 leaves no fraction bits, and the
    // default rounding mode rounds exactly as nearbyint; exact for |z| < 2^22.
    const float n = (z + 12582912.0f) - 12582912.0f;
    const float u = (z - n) * 0.693147181f;
    const float poly =
        1.0f +
        u * (1.0f + u * (0.5f + u * (0.166666667f + u * (0.0416666667f + u * (0.00833333333f +
                                                                             u * (0.00138888889f + u * 0.000198412698f))))));
    const std::uint32_t scale_bits = static_cast<std::uint32_t>(static_cast<int>(n) + 127) << 23;
    float scale;
    std::memcpy(&scale, &scale_bits, sizeof scale);
    return poly * scale;
}

/// x^y for x in (0, 1] and y in (0, 128], as llvmpipe evaluates pow: exp2(y
/// log2 x). Relative error below 2e-5 at y = 128 (0.005 in 8-bit units).
inline float fast_pow(float x, float y) {
    if (!(x > 0.0f)) return 0.0f;
    if (x >= 1.0f) return 1.0f;
    return fast_exp2(y * fast_log2(x));
}

/// (n.h)^s for the specular factor. s = 0 gives 1 (also for n.h = 0), which
/// is GL's f_i rule: full specular wherever n.L > 0.
inline float specular_power(float n_dot_h, float shininess) {
    if (shininess == 0.0f) return 1.0f;
    return fast_pow(n_dot_h, shininess);
}

/// Unit vector, or zero for a (near) zero vector: never NaN.
inline glm::vec3 safe_normalize(glm::vec3 v) {
    const float len2 = glm::dot(v, v);
    if (!(len2 > 1e-30f) || !std::isfinite(len2)) return glm::vec3(0);
    return v * (1.0f / std::sqrt(len2));
}

/// The colour of one face at eye position p with normal n (already negated
/// for the back face). `vertex_color` feeds GL_COLOR_MATERIAL. Returns the
/// fragment colour before the final clamp: rgb = clamp(primary) +
/// clamp(secondary) when the specular colour is separate (GL adds them after
/// clamping both, and the sum of interpolated colours is the interpolation of
/// the sum), else clamp(primary + specular); alpha = the diffuse alpha.
template <unsigned F>
glm::vec4 light_face(const LightingContext& lc, int face, glm::vec3 p, glm::vec3 n,
                     const glm::vec4& vertex_color) {
    const FaceMaterial& m = lc.face[face];
    glm::vec4 a_cm = m.ambient, d_cm = m.diffuse, s_cm = m.specular, e_cm = m.emission;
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
    glm::vec3 ambient_sum(0), diffuse_sum(0), specular_sum(0);
    glm::vec3 to_eye(0, 0, 1);  // VP_e for the infinite viewer
    bool local_viewer = false;
    if constexpr ((F & lf_local_viewer) != 0) {
        local_viewer = lc.local_viewer;
        if (local_viewer) to_eye = safe_normalize(-p);
    }

    for (int i = 0; i < lc.light_count; ++i) {
        const PreparedLight& light = lc.lights[i];
        glm::vec3 to_light = light.position;
        float att = 1.0f;
        if constexpr ((F & lf_positional) != 0) {
            if (light.positional) {
                const glm::vec3 d = light.position - p;
                const float dist2 = glm::dot(d, d);
                const float dist = std::sqrt(dist2);
                to_light = dist > 1e-30f ? d * (1.0f / dist) : glm::vec3(0);
                if (light.attenuated) {
                    // Mesa's form of 1/(kc + kl d + kq d^2); a zero denominator
                    // (all factors 0) gives a huge finite factor, not inf.
                    const float denom = light.kc + dist * (light.kl + dist * light.kq);
                    att = 1.0f / std::max(denom, 1e-30f);
                }
                if constexpr ((F & lf_spot) != 0) {
                    if (light.spot) {
                        const float spot_dot = -glm::dot(to_light, light.spot_direction);
                        // Outside the cone the light is gone, ambient included.
                        if (!(spot_dot >= light.cos_cutoff)) continue;
                        if (light.spot_exponent != 0.0f) att *= fast_pow(spot_dot, light.spot_exponent);
                    }
                }
            }
        }
        ambient_sum += att * light.ambient;
        const float n_dot_l = glm::dot(n, to_light);
        if (!(n_dot_l > 0.0f)) continue;  // ambient only on this side
        diffuse_sum += (att * n_dot_l) * light.diffuse;
        if constexpr ((F & lf_specular) != 0) {
            if (!light.has_specular) continue;
            float s;
            if (lc.reflection_model) {
                // Phong: R = 2(n.L)n - L, the mirror of L about n.
                const glm::vec3 r = (2.0f * n_dot_l) * n - to_light;
                s = glm::dot(r, to_eye);
            } else {
                glm::vec3 h;
                if constexpr ((F & (lf_positional | lf_local_viewer)) != 0) {
                    h = (light.positional || local_viewer) ? safe_normalize(to_light + to_eye)
                                                           : light.half_infinite;
                } else {
                    h = light.half_infinite;
                }
                s = glm::dot(n, h);
            }
            specular_sum += (att * specular_power(s, m.shininess)) * light.specular;
        }
    }

    glm::vec3 primary = glm::vec3(e_cm) + glm::vec3(a_cm) * lc.global_ambient + glm::vec3(a_cm) * ambient_sum +
                        glm::vec3(d_cm) * diffuse_sum;
    const glm::vec3 specular = glm::vec3(s_cm) * specular_sum;
    glm::vec4 out;
    if (lc.separate_specular) {
        const glm::vec4 p4 = clamp01(glm::vec4(primary, d_cm.a));
        const glm::vec4 s4 = clamp01(glm::vec4(specular, 0.0f));
        out = glm::vec4(glm::vec3(p4) + glm::vec3(s4), p4.a);
    } else {
        out = clamp01(glm::vec4(primary + specular, d_cm.a));
    }
    return out;
}

/// Lighting disabled: the vertex colour, clamped.
inline glm::vec4 unlit_color(const glm::vec4& vertex_color) { return clamp01(vertex_color); }

}  // namespace glim::render
