// What a script needs to look at a model it does not know: the box around what
// glimDrawGLTF draws, the file's own cameras as GL projection and view
// matrices, and its KHR_lights_punctual lights as GL lights.
//
// Lights, glTF -> GL (a light without glim's extras):
//   diffuse = specular = color * intensity / pi, alpha 1; ambient black. glTF
//     viewers (three.js, the Khronos sample viewer) light a diffuse surface with
//     albedo * E / pi, GL with diffuse * diffuse_light, so E lux is GL's E / pi:
//     a model looks as bright in glim as in those viewers (pi lux of white
//     light takes a white surface facing it to white).
//   directional: position (0, 0, 1, 0) in its node's space (it shines down -Z).
//   point and spot: position (0, 0, 0, 1) in the node's space, attenuation
//     1 / d^2 (constant 0, linear 0, quadratic 1): glTF's inverse-square law
//     for intensities in candela. glTF's range (a
//     window down to zero at that distance) has no GL form and is not applied.
//   spot: direction (0, 0, -1) in the node's space, cutoff = outerConeAngle
//     in degrees, and the exponent e for which GL's cos^e falls to half at the
//     angle where glTF's recommended falloff (the square of the ramp from
//     cos(outer) to cos(inner)) does; clamped to [0, 128].
// A light that `glim export` wrote keeps its exact GL colours, attenuation,
// spot shape, position and spot direction from extras.glim_gl_light (glim
// exports are in eye space, so these are in the file's scene space), and a
// camera it wrote its exact projection from extras.glim_clip_from_scene.
#pragma once

#include <optional>
#include <string>

#include "gltf/gltf_model.hpp"
#include "gl/gl_context.hpp"

namespace glim::gltf {

struct Bounds {
    glm::vec3 min{0.0f}, max{0.0f};
};

/// The axis-aligned box around every vertex glimDrawGLTF draws, in the space
/// it draws them in (node transforms applied, before the modelview). Nothing
/// when the model draws no triangle.
std::optional<Bounds> model_bounds(const Model& model);

struct CameraMatrices {
    glm::mat4 clip_from_eye{1.0f};    // the projection
    glm::mat4 eye_from_scene{1.0f};   // the view: the inverse of the camera node's transform
};

/// Camera `index` of the file's `cameras`, placed by the first node of the
/// scene that refers to it. `viewport_aspect` is used when the file gives no
/// aspectRatio. On failure returns nothing and sets `error`.
std::optional<CameraMatrices> camera_matrices(const Model& model, int index, float viewport_aspect,
                                              std::string& error);

/// The GL light for `light`, in its node's space (see the rule above); `enabled` is set.
render::Light gl_light_from_gltf(const PunctualLight& light);

/// Sets GL_LIGHT0, GL_LIGHT1, ... to the model's lights, each placed by the
/// current modelview times its node's transform, and enables them and
/// GL_LIGHTING. `applied` is how many were set (at most GL's 8). The matrix
/// mode and modelview are as before.
gl::GlStatus apply_lights(gl::GlContext& gl, const Model& model, std::size_t& applied);

}  // namespace glim::gltf
