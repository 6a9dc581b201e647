// Writing what a script drew (a render::Scene) as glTF 2.0, .gltf with the
// buffer embedded as a data URI, or .glb.
//
// The Scene is in eye space, so the glTF scene is too: the camera node sits at
// the origin looking down -Z (glTF's camera convention is GL's), and mesh and
// light nodes carry no transform beyond their own placement. Drawing the export
// under an identity modelview with the same projection reproduces the image.
//   meshes: one per draw batch, positions (x/w) and normals (normalized: glTF
//     requires unit normals), materials by gltf_material_from_gl; when the batch
//     tracks glColorMaterial, the tracked parameters take its first vertex colour.
//   lights: the enabled lights of the last drawn state, as KHR_lights_punctual:
//     w == 0 directional (its node's -Z along the light's travel), otherwise point,
//     or spot when the cutoff is not 180 (outerConeAngle = cutoff, innerConeAngle
//     = 0: GL's falloff is cos^exponent, not a cone blend). color * intensity is
//     the GL diffuse. GL's attenuation 1 / (kc + kl d + kq d^2) has no glTF
//     equivalent (glTF's is inverse-square with a range): it, the ambient and
//     specular colours and the spot exponent are kept in the light's
//     extras.glim_gl_light.
//   camera: from the last drawn state's projection: perspective (yfov, aspect,
//     znear, zfar; an off-centre glFrustum loses its offset) or orthographic
//     (xmag, ymag, znear, zfar, its off-centre shift as the camera node's translation).
//   the scene's extras.glim keep the global ambient and the clear colour.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/scene.hpp"

namespace glim::gltf {

struct ExportResult {
    std::vector<unsigned char> bytes;
    std::vector<std::string> notes;  // what the export could not represent exactly
};

/// Empty on failure, with `error` set.
std::optional<ExportResult> export_gltf(const render::Scene& scene, bool binary, std::string& error);

}  // namespace glim::gltf
