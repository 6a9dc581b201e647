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
inline constexpr int max_clip_planes = 6;  // GL_MAX_CLIP_PLANES

enum class ShadeModel : std::uint8_t { flat, smooth, phong };
enum class DepthFunc : std::uint8_t { never, less, equal, lequal, greater, notequal, gequal, always };
enum class CullMode : std::uint8_t { front, back, front_and_back };
enum class FrontFace : std::uint8_t { ccw, cw };
enum class PolygonMode : std::uint8_t { point, line, fill };  // glPolygonMode, per face
enum class SpecularModel : std::uint8_t { halfway, reflection };  // GL's Blinn H, or Phong's R.V

/// The per-fragment operations beyond the depth test (GL 1.x section 4.1).
/// The comparison functions of the alpha and stencil tests are DepthFunc's.
enum class BlendFactor : std::uint8_t {
    zero, one, src_color, one_minus_src_color, dst_color, one_minus_dst_color, src_alpha, one_minus_src_alpha,
    dst_alpha, one_minus_dst_alpha, constant_color, one_minus_constant_color, constant_alpha,
    one_minus_constant_alpha, src_alpha_saturate
};
enum class BlendEquation : std::uint8_t { add, subtract, reverse_subtract, min, max };
enum class StencilOp : std::uint8_t { keep, zero, replace, incr, decr, invert, incr_wrap, decr_wrap };
enum class FogMode : std::uint8_t { linear, exp, exp2 };
/// glLogicOp's sixteen functions, in the order of their GL values (GL_CLEAR 0x1500 ... GL_SET 0x150F).
enum class LogicOp : std::uint8_t {
    clear, and_, and_reverse, copy, and_inverted, noop, xor_, or_, nor, equiv, invert, or_reverse, copy_inverted,
    or_inverted, nand, set
};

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

/// The fragment state of a batch, as set; the renderer applies it in the
/// specification's order (renderer/fragment_ops.hpp).
struct FragmentState {
    bool scissor_test = false;
    Viewport scissor_box;  // glScissor (x, y, width, height)
    bool alpha_test = false;
    DepthFunc alpha_func = DepthFunc::always;
    float alpha_ref = 0;  // clamped to [0, 1] by glAlphaFunc
    bool stencil_test = false;
    DepthFunc stencil_func = DepthFunc::always;
    std::int32_t stencil_ref = 0;
    std::uint32_t stencil_value_mask = ~0u, stencil_write_mask = ~0u;
    StencilOp stencil_fail = StencilOp::keep, stencil_depth_fail = StencilOp::keep,
              stencil_depth_pass = StencilOp::keep;
    bool blend = false;
    BlendFactor blend_src_rgb = BlendFactor::one, blend_dst_rgb = BlendFactor::zero;
    BlendFactor blend_src_alpha = BlendFactor::one, blend_dst_alpha = BlendFactor::zero;
    BlendEquation blend_equation_rgb = BlendEquation::add, blend_equation_alpha = BlendEquation::add;
    glm::vec4 blend_color{0, 0, 0, 0};
    bool fog = false;
    FogMode fog_mode = FogMode::exp;
    float fog_density = 1, fog_start = 0, fog_end = 1;
    glm::vec4 fog_color{0, 0, 0, 0};
    bool logic_op = false;
    LogicOp logic_op_mode = LogicOp::copy;
    std::uint8_t color_mask = 0xF;  // bit 0 red ... bit 3 alpha (glColorMask)
    // glPolygonOffset for filled polygons (GL_POLYGON_OFFSET_FILL).
    bool offset_fill = false;
    float offset_factor = 0, offset_units = 0;

    /// Whether some operation besides the scissor and depth tests is on.
    bool any_per_fragment() const {
        return alpha_test || stencil_test || blend || fog || logic_op || color_mask != 0xF;
    }
    /// Whether the colour written depends on the colour already there.
    bool reads_color() const { return blend || logic_op || color_mask != 0xF; }
};

// Texturing (GL 1.x section 3.8): what a texture object holds as the renderer samples it.
enum class TexWrap : std::uint8_t { repeat, clamp, clamp_to_edge };
enum class TexFilter : std::uint8_t {
    nearest, linear, nearest_mipmap_nearest, linear_mipmap_nearest, nearest_mipmap_linear, linear_mipmap_linear
};
enum class TexEnvMode : std::uint8_t { modulate, decal, replace, blend, add };
/// The base internal format, which the environment functions depend on (GL 1.x table 3.22).
enum class TexFormat : std::uint8_t { alpha, luminance, luminance_alpha, intensity, rgb, rgba };

/// One mipmap level: texels as RGBA8, row by row from t = 0, r in the low byte. Each format's
/// components are expanded as GL 1.x table 3.21 converts them to RGBA (L to (L, L, L, 1),
/// A to (0, 0, 0, A), I to (I, I, I, I)), and the environment reads the format to tell them apart.
struct TextureLevel {
    int width = 0, height = 0;  // a 1D texture's levels have height 1
    std::vector<std::uint32_t> texels;
};

/// A complete texture as drawn: its levels from the base level on, and its parameters.
struct Texture {
    int dimensions = 2;  // 1 or 2
    TexFormat format = TexFormat::rgba;
    std::vector<TextureLevel> levels;
    TexWrap wrap_s = TexWrap::repeat, wrap_t = TexWrap::repeat;
    TexFilter min_filter = TexFilter::nearest_mipmap_linear;
    TexFilter mag_filter = TexFilter::linear;
    glm::vec4 border_color{0, 0, 0, 0};
};

/// The texture unit's state a batch draws with.
struct TextureUnit {
    std::int32_t texture = -1;  // index into Scene::textures; -1: texturing is off
    TexEnvMode env_mode = TexEnvMode::modulate;
    glm::vec4 env_color{0, 0, 0, 0};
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

    FragmentState fragment;

    // User clip planes (GL 1.x section 2.11) in eye space, as glClipPlane stored them;
    // bit i of clip_plane_mask enables plane i. A point is inside where dot(plane, eye) >= 0.
    std::uint8_t clip_plane_mask = 0;
    glm::vec4 clip_plane_eye[max_clip_planes] = {};

    TextureUnit texture_unit;
};

/// Vertex data as structure of arrays, in eye space. Normals are final eye
/// normals: the builder has applied the inverse transpose and GL_NORMALIZE or
/// GL_RESCALE_NORMAL. Colours are the current colour at glVertex time, not clamped.
struct VertexArrays {
    HugeVector<glm::vec4> position_eye;
    HugeVector<glm::vec3> normal_eye;
    HugeVector<glm::vec4> color;
    /// (s, t, r, q) after texture generation and the texture matrix. Empty until the scene
    /// first draws with texturing on; from then on one per vertex (zeros before that draw).
    HugeVector<glm::vec4> texcoord;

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

/// glClear: the buffers named, their clear values, and the pixel-ownership,
/// scissor and mask state it obeys (GL 1.x section 4.2.3).
struct ClearOp {
    bool color = false, depth = false, stencil = false, accum = false;
    glm::vec4 clear_color{0, 0, 0, 0};
    float clear_depth = 1;
    std::int32_t clear_stencil = 0;
    glm::vec4 clear_accum{0, 0, 0, 0};
    bool scissor_test = false;
    Viewport scissor_box;
    std::uint8_t color_mask = 0xF;
    bool depth_write = true;
    std::uint32_t stencil_write_mask = ~0u;
};

/// glAccum (GL 1.x section 4.2.4): one operation on the accumulation buffer.
enum class AccumOp : std::uint8_t { accum, load, return_, mult, add };
struct AccumCommand {
    AccumOp op = AccumOp::accum;
    float value = 0;
    bool scissor_test = false;  // RETURN writes only inside the scissor box, under the colour mask
    Viewport scissor_box;
    std::uint8_t color_mask = 0xF;
};

/// The buffers of the drawing surface (what glutInitDisplayMode or the
/// OSMesa context asked for): 0 bits means the buffer does not exist.
struct SurfaceBuffers {
    int depth_bits = 24, stencil_bits = 8, accum_bits = 16;
    bool alpha = true;
};

/// Clears and draws in the order the script issued them.
struct Command {
    enum class Kind : std::uint8_t { clear, draw, lines, points, accum } kind;
    std::uint32_t index;  // into Scene::clears, batches, line_batches, point_batches or accum_ops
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

    std::vector<AccumCommand> accum_ops;
    SurfaceBuffers buffers;
    /// The textures batches draw with (RenderState::texture_unit), one per version of a
    /// texture object's images and parameters that was drawn.
    std::vector<Texture> textures;

    std::size_t triangle_count() const { return indices.size() / 3; }
};

}  // namespace glim::render
