// The Scene: everything the renderer needs, as plain data. The interpreter
// fills it in; tests may build one by hand. Nothing here knows the language.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/huge_pages.hpp"

namespace glim::render {

inline constexpr int max_lights = 8;

enum class ShadeModel : std::uint8_t { flat, smooth, phong };
enum class DepthFunc : std::uint8_t { never, less, equal, lequal, greater, notequal, gequal, always };
enum class CullMode : std::uint8_t { front, back, front_and_back };
enum class FrontFace : std::uint8_t { ccw, cw };
enum class PolygonMode : std::uint8_t { point, line, fill };  // glPolygonMode, per face
enum class SpecularModel : std::uint8_t { halfway, reflection };  // GL's Blinn H, or Phong's R.V

/// Which material parameters follow the vertex colour (glColorMaterial mode).
enum class ColorMaterialMode : std::uint8_t { ambient, diffuse, specular, emission, ambient_and_diffuse };

/// One light, already in eye space as GL stores it at glLight time.
struct Light {
    bool enabled = false;
    glm::vec4 ambient{0, 0, 0, 1};
    glm::vec4 diffuse{0, 0, 0, 1};
    glm::vec4 specular{0, 0, 0, 1};
    glm::vec4 position_eye{0, 0, 1, 0};  // w == 0: directional
    glm::vec3 spot_direction_eye{0, 0, -1};
    float spot_exponent = 0;
    float spot_cutoff = 180;  // degrees; 180 means no spot
    float constant_attenuation = 1;
    float linear_attenuation = 0;
    float quadratic_attenuation = 0;
};

struct Material {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
    glm::vec4 specular{0, 0, 0, 1};
    glm::vec4 emission{0, 0, 0, 1};
    float shininess = 0;
};

struct LightModel {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    bool local_viewer = false;
    bool two_side = false;
    bool separate_specular = false;
    SpecularModel specular_model = SpecularModel::halfway;
};

struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
};

/// State snapshot shared by every batch drawn while it did not change.
struct RenderState {
    glm::mat4 clip_from_eye{1.0f};  // the projection matrix
    Viewport viewport;
    float depth_near = 0, depth_far = 1;  // glDepthRange
    bool depth_test = false;
    bool depth_write = true;
    DepthFunc depth_func = DepthFunc::less;
    bool cull = false;
    CullMode cull_mode = CullMode::back;
    FrontFace front_face = FrontFace::ccw;
    ShadeModel shade_model = ShadeModel::smooth;

    bool lighting = false;
    LightModel light_model;
    Light lights[max_lights];
    Material front, back;
    bool color_material = false;
    bool color_material_front = true, color_material_back = true;
    ColorMaterialMode color_material_mode = ColorMaterialMode::ambient_and_diffuse;

    PolygonMode polygon_mode_front = PolygonMode::fill, polygon_mode_back = PolygonMode::fill;

    // Points and lines (GL 1.x sections 3.3 and 3.4), as set; the rasterizers round them.
    float point_size = 1;
    float line_width = 1;
    bool line_stipple = false;
    std::int32_t line_stipple_factor = 1;   // clamped to [1, 256] by glLineStipple
    std::uint16_t line_stipple_pattern = 0xFFFF;
};

/// Vertex data as structure of arrays, in eye space. Normals are final eye
/// normals: the builder has applied the inverse transpose and GL_NORMALIZE or
/// GL_RESCALE_NORMAL. Colours are the current colour at glVertex time, not clamped.
struct VertexArrays {
    HugeVector<glm::vec4> position_eye;
    HugeVector<glm::vec3> normal_eye;
    HugeVector<glm::vec4> color;

    std::size_t size() const { return position_eye.size(); }
};

/// A run of triangles sharing one RenderState. Indices are into the scene's
/// VertexArrays; each triangle keeps GL's winding, and its provoking vertex
/// (the one flat shading takes) is always the third.
struct DrawBatch {
    std::uint32_t state = 0;        // index into Scene::states
    std::uint32_t first_index = 0;  // into Scene::indices, 3 per triangle
    std::uint32_t index_count = 0;
    std::uint32_t source_line = 0;  // the glBegin/glut/glu call that made it, for explanations
    std::uint32_t source_column = 0;
};

/// Points and line segments: a run of them sharing one RenderState, like a
/// DrawBatch of triangles. A line's indices are (start, end) in
/// Scene::line_indices, its end provokes (GL 1.x table 2.2 for every line
/// primitive); a point is one index in Scene::point_indices.
struct PrimitiveBatch {
    std::uint32_t state = 0;
    std::uint32_t first = 0;  // first line or point
    std::uint32_t count = 0;  // lines or points
    std::uint32_t source_line = 0;
    std::uint32_t source_column = 0;
};

/// Per line: whether the stipple counter restarts at it (each GL_LINES
/// segment, and the first segment of a strip or loop; GL 1.x section 3.4.2).
enum LineFlag : std::uint8_t { line_restarts_stipple = 1 };

struct ClearOp {
    bool color = false, depth = false;
    glm::vec4 clear_color{0, 0, 0, 0};
    float clear_depth = 1;
};

/// Clears and draws in the order the script issued them.
struct Command {
    enum class Kind : std::uint8_t { clear, draw, lines, points } kind;
    std::uint32_t index;  // into Scene::clears, batches, line_batches or point_batches
};

struct Scene {
    int width = 512, height = 512;
    std::vector<RenderState> states;
    VertexArrays vertices;
    HugeVector<std::uint32_t> indices;
    /// Optional, one entry per triangle (indices.size() / 3): the vertex whose
    /// colour flat shading takes when it is not the triangle's third. llvmpipe
    /// splits a quad (v0 v1 v2 v3) into (v0 v1 v2) (v0 v2 v3), both provoked
    /// by v3; this keeps that split exact under smooth shading. Empty: the
    /// provoking vertex is always the third.
    HugeVector<std::uint32_t> provoking;
    /// Optional, one entry per triangle: which of its edges (bit k: from its
    /// vertex k to vertex k + 1 mod 3) are edges of the polygon it came from,
    /// for glPolygonMode GL_LINE and GL_POINT (GL 1.x section 2.6.2: quads'
    /// and polygons' inner diagonals are not, nor edges after glEdgeFlag(0)).
    /// Empty: every edge is.
    HugeVector<std::uint8_t> edge_flags;
    std::vector<DrawBatch> batches;
    std::vector<ClearOp> clears;
    std::vector<Command> commands;

    HugeVector<std::uint32_t> line_indices;  // 2 per line
    HugeVector<std::uint8_t> line_flags;     // 1 per line (LineFlag bits)
    std::vector<PrimitiveBatch> line_batches;
    HugeVector<std::uint32_t> point_indices;  // 1 per point
    std::vector<PrimitiveBatch> point_batches;

    std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace glim::render
