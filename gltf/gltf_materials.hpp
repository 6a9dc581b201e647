// glTF's metallic-roughness material <-> GL's fixed-function material.
//
// glTF -> GL (glimGLTFMaterials(GL_TRUE)), for a material without glim's extras:
//   diffuse  = ambient = baseColor.rgb * (1 - metallic), alpha baseColor.a:
//              metals have no diffuse term, their colour is all in the highlight
//   specular = mix(0.04, baseColor.rgb, metallic) * (1 - roughness), alpha 1:
//              the Fresnel reflectance at normal incidence of the metal/dielectric
//              model (4% for dielectrics, the base colour for metals), dimmed as
//              the surface gets rougher, since GL's highlight does not spread energy
//   shininess = 2 / roughness^4 - 2 (the Blinn-Phong exponent whose lobe matches
//              GGX's with alpha = roughness^2 near its peak) where that is at most
//              100 (roughness >= 0.374); below, where it would pass GL's 128, a
//              straight line from 100 to 128 at roughness 0, so that each
//              roughness has its own shininess
//   emission = (emissiveFactor, 1)
// GL -> glTF (glim export), the inverse: roughness from the shininess curve;
//   metallic and the base colour solve the diffuse and specular rules for the
//   means of their RGB channels (a quadratic in 1 - metallic); a fully rough
//   surface (no specular left) is a dielectric with base = diffuse, and so is
//   a material the model cannot hold (GL's plastic: a coloured diffuse under a
//   bright white highlight solves to a base colour above 1).
//   emissiveFactor = emission.rgb. glTF -> GL -> glTF gives the factors back
//   (up to float rounding) for roughness < 1. The GL ambient, which the rule
//   cannot carry, and the exact values travel in extras.glim_gl_material,
//   which gl_material_from_gltf prefers when present.
#pragma once

#include "gltf/gltf_model.hpp"
#include "renderer/scene.hpp"

namespace glim::gltf {

render::Material gl_material_from_gltf(const PbrMaterial& m);

/// The PBR factors by the inverse rule, with `gl` set to the exact material.
PbrMaterial gltf_material_from_gl(const render::Material& m);

}  // namespace glim::gltf
