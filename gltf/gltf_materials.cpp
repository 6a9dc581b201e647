#include "gltf/gltf_materials.hpp"

#include <algorithm>
#include <cmath>

namespace glim::gltf {

namespace {

constexpr float dielectric_f0 = 0.04f;

float mean3(const glm::vec4& v) { return (v.r + v.g + v.b) / 3.0f; }

}  // namespace

render::Material gl_material_from_gltf(const PbrMaterial& m) {
    if (m.gl) return *m.gl;
    render::Material gl;
    gl.ambient = m.base_color;
    gl.diffuse = m.base_color;
    const float metallic = std::clamp(m.metallic, 0.0f, 1.0f);
    const float roughness = std::clamp(m.roughness, 0.0f, 1.0f);
    const glm::vec3 f0 = glm::vec3(dielectric_f0) * (1.0f - metallic) + glm::vec3(m.base_color) * metallic;
    gl.specular = glm::vec4(f0 * (1.0f - roughness), 1.0f);
    const float alpha = roughness * roughness;
    // alpha -> 0 makes the exponent unbounded: GL's limit is 128.
    gl.shininess = alpha * alpha > 2.0f / 130.0f ? std::clamp(2.0f / (alpha * alpha) - 2.0f, 0.0f, 128.0f) : 128.0f;
    gl.emission = glm::vec4(m.emissive, 1.0f);
    return gl;
}

PbrMaterial gltf_material_from_gl(const render::Material& m) {
    PbrMaterial p;
    p.base_color = glm::clamp(m.diffuse, glm::vec4(0.0f), glm::vec4(1.0f));
    const float shininess = std::clamp(m.shininess, 0.0f, 128.0f);
    p.roughness = std::pow(2.0f / (shininess + 2.0f), 0.25f);
    // specular = (0.04 (1 - m) + base m) (1 - r), per channel; solved for the
    // channel mean. A rough surface (r = 1) or a base colour at 0.04 leaves m free: 0.
    const float gloss = 1.0f - p.roughness;
    const float base = mean3(p.base_color);
    float metallic = 0.0f;
    if (gloss > 1e-6f && std::fabs(base - dielectric_f0) > 1e-6f)
        metallic = (mean3(m.specular) / gloss - dielectric_f0) / (base - dielectric_f0);
    p.metallic = std::isfinite(metallic) ? std::clamp(metallic, 0.0f, 1.0f) : 0.0f;
    p.emissive = glm::clamp(glm::vec3(m.emission), glm::vec3(0.0f), glm::vec3(1.0f));
    p.gl = m;
    return p;
}

}  // namespace glim::gltf
