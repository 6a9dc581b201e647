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
    std::vector<glm::vec4> colors;         // COLOR_0 as RGBA (alpha 1 for VEC3); empty when none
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
    /// (its "extras": {"glim_gl_material": ...}); it wins over the factors.
    std::optional<render::Material> gl;
    /// KHR_materials_unlit: drawn with GL lighting off, in the base colour.
    bool unlit = false;
};

/// A mesh placed by the node hierarchy of the scene: parent transforms applied.
struct Instance {
    glm::mat4 scene_from_mesh{1.0f};
    std::uint32_t mesh = 0;
};

/// A camera of the file's `cameras`, with the first node of the scene that places it.
struct Camera {
    bool perspective = true;
    float yfov = 0, aspect = 0;  // aspect 0: the viewport's (glTF's rule when the file gives none)
    float xmag = 0, ymag = 0;
    float znear = 0, zfar = 0;   // perspective zfar 0: infinite
    std::optional<glm::mat4> scene_from_camera;  // none when no node of the scene places it
    /// The script's exact projection from the file's scene space, when `glim
    /// export` wrote the file (extras.glim_clip_from_scene); it wins over the
    /// camera's parameters and its node.
    std::optional<glm::mat4> clip_from_scene;
};

/// A KHR_lights_punctual light placed by a node of the scene.
struct PunctualLight {
    enum class Kind { directional, point, spot } kind = Kind::point;
    glm::vec3 color{1, 1, 1};
    float intensity = 1;
    float range = 0;  // 0: none
    float inner_cone = 0, outer_cone = 0.7853982f;  // radians
    glm::mat4 scene_from_light{1.0f};  // the light shines down its node's -Z
    std::string path;                  // "nodes[3]", for messages
    /// The exact GL light, when the file was written by `glim export`
    /// (extras.glim_gl_light): its colours, attenuation and spot shape win,
    /// and its position and spot direction, which are in the file's scene
    /// space, win over the node's transform.
    std::optional<render::Light> gl;
};

struct Model {
    std::vector<Mesh> meshes;
    std::vector<PbrMaterial> materials;
    std::vector<Instance> instances;
    std::vector<Camera> cameras;        // as the file's `cameras`
    std::vector<PunctualLight> lights;  // in the order the scene's nodes place them
    std::vector<std::string> warnings;  // what was valid glTF but is not drawn
};

}  // namespace glim::gltf
