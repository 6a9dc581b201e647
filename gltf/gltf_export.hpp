// Writing what a script drew (a render::Scene) as glTF 2.0, .gltf with the
// buffer embedded as a data URI, or .glb.
//
// The Scene is in eye space, so the glTF scene is too: the camera node sits at
// the origin looking down -Z (glTF's camera convention is GL's), and mesh and
// light nodes carry no transform beyond their own placement. Drawing the export
// under an identity modelview with the same projection reproduces the image.
//   scenes: one per viewport the script drew in, in the order of their first
//     drawing, each with its own camera and lights (the default scene is the
//     first); a script that drew nothing gives one empty scene.
//   nodes: one per draw batch, named after the call that drew it and its line
//     ("glutSolidTeapot (line 42)"), with a mesh of the same name.
//   winding: glTF's front faces wind counter-clockwise, so the triangles of a
//     batch GL drew with glFrontFace(GL_CW) are written reversed, and so are
//     those of a batch that culled only front faces (what GL showed were back
//     faces); a batch that culled both is not written. A material is
//     doubleSided where GL culled nothing or lit both sides (two-sided lighting).
//   meshes: positions (x/w) and normals (normalized: glTF
//     requires unit normals), materials by gltf_material_from_gl; when the batch
//     tracks glColorMaterial, the tracked parameters take its first vertex colour.
//   lights: the enabled lights of the last drawn state, as KHR_lights_punctual:
//     w == 0 directional (its node's -Z along the light's travel), otherwise point,
//     or spot when the cutoff is not 180 (outerConeAngle = cutoff, innerConeAngle
//     = 0: GL's falloff is cos^exponent, not a cone blend). color is the GL
//     diffuse over its strongest channel. light_units: glTF viewers (three.js,
//     the Khronos sample viewer) light a diffuse surface with albedo * E / pi,
//     GL with diffuse * diffuse_light, so a directional light's intensity is
//     pi * that channel in lux; a positional light's is the candela I with
//     I / d^2 = pi * channel / (kc + kl d + kq d^2) at d = the distance from the
//     light to the middle of what its viewport drew (at least half that box's
//     diagonal). glimGLTFLights reads intensities the same way back. GL's
//     attenuation 1 / (kc + kl d + kq d^2) has no glTF
//     equivalent (glTF's is inverse-square with a range): it, the ambient and
//     specular colours and the spot exponent are kept in the light's
//     extras.glim_gl_light.
//   camera: from the viewport's last drawn state's projection: perspective (yfov, aspect,
//     znear, zfar; an off-centre glFrustum loses its offset) or orthographic
//     (xmag, ymag, znear, zfar, its off-centre shift as the camera node's translation).
//     Its extras keep the viewport's size and the exact projection
//     (glim_clip_from_scene), which glimGLTFCamera prefers.
//   the scene's extras.glim keep the global ambient and the clear colour.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "renderer/scene.hpp"

namespace glim::gltf {

struct ExportResult {
    std::vector<unsigned char> bytes;
    std::vector<std::string> notes;  // what the export could not represent exactly
};

struct ExportOptions {
    /// The name of the call at a batch's source line and column (e.g.
    /// "glutSolidTeapot"), for node and mesh names; empty or unset: "draw".
    std::function<std::string(std::uint32_t line, std::uint32_t column)> call_name;
};

/// Empty on failure, with `error` set.
std::optional<ExportResult> export_gltf(const render::Scene& scene, bool binary, std::string& error,
                                        const ExportOptions& options = {});

}  // namespace glim::gltf
