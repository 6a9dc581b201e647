#include "gltf/gltf_materials.hpp"

#include <algorithm>
#include <cmath>

namespace glim::gltf {

namespace {

constexpr float dielectric_f0 = 0.04f;

// The shininess curve: 2 / roughness^4 - 2 (the Blinn-Phong exponent of the
// GGX lobe) down to the knee at shininess 100; below the knee's roughness,
// where that exponent passes GL's limit of 128, a line from the knee to 128 at
// roughness 0, so that every roughness keeps its own shininess.
constexpr float knee_shininess = 100.0f;
const float knee_roughness = std::pow(2.0f / (knee_shininess + 2.0f), 0.25f);

float mean3(const glm::vec4& v) { return (v.r + v.g + v.b) / 3.0f; }

float shininess_of(float roughness) {
    if (roughness < knee_roughness) return 128.0f - (128.0f - knee_shininess) * roughness / knee_roughness;
    const float x = roughness * roughness * roughness * roughness;
    return std::clamp(2.0f / x - 2.0f, 0.0f, knee_shininess);
}

float roughness_of(float shininess) {
    const float s = std::clamp(shininess, 0.0f, 128.0f);
    if (s > knee_shininess) return knee_roughness * (128.0f - s) / (128.0f - knee_shininess);
    return std::pow(2.0f / (s + 2.0f), 0.25f);
}

/// 1 - metallic from the diffuse mean d and the specular mean over the gloss, k:
/// d = base (1 - m) and k = 0.04 (1 - m) + base m give, for u = 1 - m,
/// 0.04 u^2 - (k + d) u + d = 0, whose smaller root is the one in [0, 1].
float dielectric_share(float d, float k) {
    if (!(d > 1e-7f)) return 0.0f;
    const float b = k + d;
    const float disc = std::max(b * b - 4.0f * dielectric_f0 * d, 0.0f);
    const float u = 2.0f * d / (b + std::sqrt(disc));
    return std::isfinite(u) ? std::clamp(u, 0.0f, 1.0f) : 1.0f;
}

}  // namespace

render::Material gl_material_from_gltf(const PbrMaterial& m) {
    if (m.gl) return *m.gl;
    render::Material gl;
    const float metallic = std::clamp(m.metallic, 0.0f, 1.0f);
    const float roughness = std::clamp(m.roughness, 0.0f, 1.0f);
    const glm::vec3 base(m.base_color);
    gl.diffuse = glm::vec4(base * (1.0f - metallic), m.base_color.a);
    gl.ambient = gl.diffuse;
    const glm::vec3 f0 = glm::vec3(dielectric_f0) * (1.0f - metallic) + base * metallic;
    gl.specular = glm::vec4(f0 * (1.0f - roughness), 1.0f);
    gl.shininess = shininess_of(roughness);
    gl.emission = glm::vec4(m.emissive, 1.0f);
    return gl;
}

PbrMaterial gltf_material_from_gl(const render::Material& m) {
    PbrMaterial p;
    p.roughness = std::clamp(roughness_of(m.shininess), 0.0f, 1.0f);
    const float gloss = 1.0f - p.roughness;
    const glm::vec3 diffuse = glm::clamp(glm::vec3(m.diffuse), glm::vec3(0.0f), glm::vec3(1.0f));
    // A fully rough surface has no specular to tell the metal by: a dielectric.
    const float u = gloss > 1e-6f ? dielectric_share(mean3(glm::vec4(diffuse, 0)), mean3(m.specular) / gloss) : 1.0f;
    p.metallic = 1.0f - u;
    glm::vec3 base = u > 1e-6f ? diffuse / u : glm::vec3(m.specular) / gloss;
    // GL's classic plastic (a coloured diffuse under a bright white highlight)
    // solves to a base colour above 1, outside what the metal/dielectric model
    // can say: it is written as the dielectric of its diffuse colour.
    const bool outside = !std::isfinite(base.r + base.g + base.b) || base.r > 1.0001f || base.g > 1.0001f ||
                         base.b > 1.0001f;
    if (outside) {
        p.metallic = 0.0f;
        base = diffuse;
    }
    base = glm::clamp(base, glm::vec3(0.0f), glm::vec3(1.0f));
    p.base_color = glm::vec4(base, std::clamp(m.diffuse.a, 0.0f, 1.0f));
    p.emissive = glm::clamp(glm::vec3(m.emission), glm::vec3(0.0f), glm::vec3(1.0f));
    p.gl = m;
    return p;
}

}  // namespace glim::gltf
