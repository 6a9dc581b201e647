// glTF's metallic-roughness material <-> GL's fixed-function material.
//
// glTF -> GL (glimGLTFMaterials(GL_TRUE)), for a material without glim's extras:
//   ambient  = diffuse = baseColorFactor (RGBA)
//   specular = mix(0.04, baseColor.rgb, metallic) * (1 - roughness), alpha 1:
//              the Fresnel reflectance at normal incidence of the metal/dielectric
//              model (4% for dielectrics, the base colour for metals), dimmed as
//              the surface gets rougher, since GL's highlight does not spread energy
//   shininess = 2 / alpha^2 - 2 with alpha = roughness^2, clamped to [0, 128]:
//              the Blinn-Phong exponent whose lobe matches the GGX lobe of that
//              roughness near its peak (the usual conversion); roughness 1 gives 0
//   emission = (emissiveFactor, 1)
// GL -> glTF (glim export), the inverse where the rule has one:
//   baseColorFactor = diffuse; roughness = (2 / (shininess + 2))^(1/4);
//   metallic solves the specular rule for the mean of the RGB channels, clamped
//   to [0, 1]; emissiveFactor = emission.rgb. The GL ambient, which the rule
//   cannot carry, and the exact values travel in extras.glim_gl_material, which
//   gl_material_from_gltf prefers when present.
#pragma once

#include "gltf/gltf_model.hpp"
#include "renderer/scene.hpp"

namespace glim::gltf {

render::Material gl_material_from_gltf(const PbrMaterial& m);

/// The PBR factors by the inverse rule, with `gl` set to the exact material.
PbrMaterial gltf_material_from_gl(const render::Material& m);

}  // namespace glim::gltf
