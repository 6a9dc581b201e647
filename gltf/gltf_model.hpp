// A glTF 2.0 file as glim draws it: validated, flattened plain data. The loader
// (gltf_load.hpp) checks every index, accessor and buffer range before it copies
// anything out of the file, so whatever is here is safe to draw.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene.hpp"

namespace glim::gltf {

/// One triangle primitive: strips and fans are already unrolled into
/// triangles in GL's winding (glTF's strip and fan orders are GL's).
struct Primitive {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;        // empty when the file has none
    std::vector<std::uint32_t> triangles;  // 3 indices into positions per triangle
    int material = -1;                     // into Model::materials, -1: none
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

/// glTF's metallic-roughness material (the factors; glim does not texture).
struct PbrMaterial {
    std::string name;
    glm::vec4 base_color{1, 1, 1, 1};
    float metallic = 1, roughness = 1;  // glTF's defaults
    glm::vec3 emissive{0, 0, 0};
    /// The exact GL material, when the file was written by `glim export`
    /// (its "extras": {"glim_gl_material": ...}) or the material is
    /// KHR_materials_unlit (emission only); it wins over the factors.
    std::optional<render::Material> gl;
};

/// A mesh placed by the node hierarchy of the scene: parent transforms applied.
struct Instance {
    glm::mat4 scene_from_mesh{1.0f};
    std::uint32_t mesh = 0;
};

struct Model {
    std::vector<Mesh> meshes;
    std::vector<PbrMaterial> materials;
    std::vector<Instance> instances;
    std::vector<std::string> warnings;  // what was valid glTF but is not drawn
};

}  // namespace glim::gltf
