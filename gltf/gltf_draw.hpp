// Drawing a loaded glTF model into the GL state machine: every placed mesh under
// the current modelview times its node transform, one GL_TRIANGLES primitive per
// glTF primitive, with the file's normals or, for primitives without normals,
// vertex normals computed in mesh space with area weights and the context's crease
// angle (glimCreaseAngle). COLOR_0 is the vertices' GL colour; with the file's
// materials it multiplies the base colour and tracks the ambient and diffuse
// (glColorMaterial), and a KHR_materials_unlit primitive is drawn with lighting
// off in its base colour. The matrix mode, modelview, current normal, colour,
// material, lighting and colour-material state are as before afterwards.
#pragma once

#include "gltf/gltf_model.hpp"
#include "gl/gl_context.hpp"

namespace glim::gltf {

/// With `materials`, each primitive's glTF material is set as the GL front and
/// back material by gl_material_from_gltf (gltf_materials.hpp); primitives
/// without one, and all primitives otherwise, use the current GL material.
gl::GlStatus draw_model(gl::GlContext& gl, const Model& model, bool materials);

}  // namespace glim::gltf
