// The GL 1.x state machine. It owns matrix stacks, current vertex attributes,
// lights, materials and enables, and appends what glBegin/glEnd draws to a
// render::Scene. Every entry point validates like GL and reports the GL error
// it would raise; the caller (the builtin layer) attaches the source location.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gl/client_arrays.hpp"
#include "gl/display_list.hpp"
#include "gl/evaluator.hpp"
#include "gl/texture_object.hpp"
#include "gl/vertex_cache.hpp"
#include "geometry/vertex_normals.hpp"
#include "renderer/scene.hpp"

namespace glim {
/// GL's enum type, as <GL/gl.h> declares it (every stage spells GL's enums with it).
using GLenum = std::uint32_t;
}  // namespace glim

namespace glim::gl {


enum class GlError : std::uint32_t {
    none = 0,
    invalid_enum = 0x0500,
    invalid_value = 0x0501,
    invalid_operation = 0x0502,
    stack_overflow = 0x0503,
    stack_underflow = 0x0504,
    out_of_memory = 0x0505,
    // Not a GL error: valid GL that glim does not implement (e.g. glEnable(GL_BLEND)).
    // Always reported as an error, so no image silently differs from GL's.
    unsupported = 0x1A0FF,
};

/// "GL_INVALID_ENUM" etc.
std::string_view gl_error_name(GlError e);

/// What a GL call did: success, or the error GL raises and why (a static string).
struct GlStatus {
    GlError error = GlError::none;
    std::string_view reason;

    explicit operator bool() const { return error == GlError::none; }
};
inline constexpr GlStatus gl_ok{};

/// Limits a script cannot exceed (issue: robustness); exceeding one raises
/// GL_OUT_OF_MEMORY with a reason.
struct GlLimits {
    std::size_t max_vertices = 20'000'000;  // glVertex calls (and GLU/GLUT vertices) per scene
    int max_image_dimension = 16384;
    std::size_t max_list_words = 32'000'000;  // display-list storage, in 32-bit words (display_list.hpp)
    std::size_t max_texels = std::size_t(1) << 26;  // texture images of every object together (256 MB)
};

/// GL's comparison functions (glDepthFunc, glAlphaFunc, glStencilFunc); false for other enums.
bool compare_func_of(GLenum f, render::DepthFunc& out);

class GlContext {
  public:
    static constexpr int modelview_stack_depth = 32;
    static constexpr int projection_stack_depth = 4;

    explicit GlContext(render::Scene& scene, GlLimits limits = {});

    // The error GL latches for glGetError (first one sticks until read).
    void latch_error(GlError e);
    GlError get_error();

    GlStatus enable(GLenum cap, bool on);
    GlStatus is_enabled(GLenum cap, bool& out) const;

    GlStatus shade_model(GLenum mode);
    // `values` holds `count` floats: 1 for the scalar forms, 3 or 4 for the vector forms.
    GlStatus light(GLenum light, GLenum pname, const float* values, int count);
    GlStatus light_model(GLenum pname, const float* values, int count);
    GlStatus material(GLenum face, GLenum pname, const float* values, int count);
    GlStatus color_material(GLenum face, GLenum mode);

    GlStatus color(float r, float g, float b, float a);
    GlStatus normal(float x, float y, float z);
    GlStatus vertex(float x, float y, float z, float w);
    GlStatus begin(GLenum mode);
    GlStatus end();
    /// glRect: the polygon (x1, y1), (x2, y1), (x2, y2), (x1, y2) at z = 0.
    GlStatus rect(float x1, float y1, float x2, float y2);
    bool inside_begin_end() const { return primitive_mode_ != no_primitive; }

    GlStatus matrix_mode(GLenum mode);
    GlStatus load_identity();
    GlStatus push_matrix();
    GlStatus pop_matrix();
    GlStatus load_matrix(const glm::mat4& m);
    GlStatus mult_matrix(const glm::mat4& m);
    GlStatus translate(float x, float y, float z);
    GlStatus rotate(float angle_degrees, float x, float y, float z);
    GlStatus scale(float x, float y, float z);
    GlStatus frustum(double l, double r, double b, double t, double n, double f);
    GlStatus ortho(double l, double r, double b, double t, double n, double f);

    GlStatus viewport(int x, int y, int width, int height);
    GlStatus clear_color(float r, float g, float b, float a);
    GlStatus clear_depth(double d);
    GlStatus clear(std::uint32_t mask);
    GlStatus depth_func(GLenum func);
    GlStatus depth_mask(bool on);
    GlStatus depth_range(double n, double f);
    GlStatus polygon_mode(GLenum face, GLenum mode);
    GlStatus edge_flag(bool on);
    GlStatus point_size(float size);
    GlStatus line_width(float width);
    GlStatus line_stipple(std::int32_t factor, std::uint16_t pattern);
    GlStatus cull_face(GLenum mode);
    GlStatus front_face(GLenum mode);

    // Per-fragment operations and the stencil and accumulation buffers
    // (gl_context_fragment.cpp): GL 1.x sections 3.10, 4.1 and 4.2.
    GlStatus scissor(int x, int y, int width, int height);
    GlStatus color_mask(bool r, bool g, bool b, bool a);
    GlStatus alpha_func(GLenum func, float ref);
    GlStatus stencil_func(GLenum func, std::int32_t ref, std::uint32_t mask);
    GlStatus stencil_op(GLenum sfail, GLenum dpfail, GLenum dppass);
    GlStatus stencil_mask(std::uint32_t mask);
    GlStatus clear_stencil(std::int32_t value);
    GlStatus blend_func(GLenum src, GLenum dst);
    GlStatus blend_func_separate(GLenum src_rgb, GLenum dst_rgb, GLenum src_alpha, GLenum dst_alpha);
    GlStatus blend_equation(GLenum mode);
    GlStatus blend_color(float r, float g, float b, float a);
    GlStatus logic_op(GLenum op);
    /// glFog*: `values` holds `count` floats (enums as their values).
    GlStatus fog(GLenum pname, const float* values, int count);
    static int fog_value_count(GLenum pname);
    GlStatus polygon_offset(float factor, float units);
    GlStatus accum(GLenum op, float value);
    GlStatus clear_accum(float r, float g, float b, float a);
    /// The buffers of the drawing surface (glutInitDisplayMode); without a
    /// call, OSMesa's RGBA with 24 depth, 8 stencil and 16 accumulation bits.
    void set_surface_buffers(const render::SurfaceBuffers& buffers);

    // glGetFloatv / glGetIntegerv: writes up to 16 values and sets `count`.
    GlStatus get_floats(GLenum pname, float* out, int& count) const;
    GlStatus get_light(GLenum light, GLenum pname, float* out, int& count) const;
    GlStatus get_material(GLenum face, GLenum pname, float* out, int& count) const;

    // How many values glLight*v / glMaterial*v / glLightModel*v read for
    // `pname`, or 0 if GL does not know the name (the builtin layer checks
    // array lengths with these before calling).
    static int light_value_count(GLenum pname);
    static int material_value_count(GLenum pname);
    static int light_model_value_count(GLenum pname);

    // Display lists (gl_context_lists.cpp, display_list.hpp): GL 1.x section 5.4.
    GlStatus gen_lists(int range, std::uint32_t& first);
    GlStatus new_list(std::uint32_t name, GLenum mode);
    GlStatus end_list();
    GlStatus call_list(std::uint32_t name);
    /// glCallLists with its names already read as `type` says; `ids` is empty when the
    /// type or count is invalid, whose error is raised when the call executes.
    GlStatus call_lists(int n, GLenum type, std::span<const std::int32_t> ids);
    GlStatus list_base(std::uint32_t base);
    GlStatus delete_lists(std::uint32_t first, int range);
    GlStatus is_list(std::uint32_t name, bool& out) const;
    const DisplayLists& display_lists() const { return lists_; }
    /// How many compiled commands the calls from now on may execute (the caller's step budget).
    void set_list_budget(std::uint64_t commands) { lists_.set_budget(commands); }
    /// glHint: no effect on the image, but validated (and compiled) as GL does.
    GlStatus hint(GLenum target, GLenum mode);
    /// freeglut draws its solids from vertex arrays, which leave the current normal as it
    /// was; glim draws them in immediate mode between these two, which put it back, also
    /// when the solid is compiled into a list and the normal differs at each call.
    GlStatus begin_vertex_array_draw();
    GlStatus end_vertex_array_draw();

    // Vertex arrays (gl_context_arrays.cpp, client_arrays.hpp): GL 1.1 section 2.8. The
    // pointer and client-state commands execute at once, never compiled (GL 1.x section
    // 5.4); a draw reads the arrays when it is called, through `memory`, and sends each
    // element through glEdgeFlag, glColor, glNormal and glVertex between glBegin and glEnd,
    // so lighting, lists (which compile the values read) and export treat it as those calls.
    void set_client_memory(ClientMemory* memory) { client_memory_ = memory; }
    GlStatus enable_client_state(GLenum array, bool on);
    /// glVertexPointer, glNormalPointer (size 3), glColorPointer, glTexCoordPointer,
    /// glEdgeFlagPointer (size 1, GL_UNSIGNED_BYTE), glIndexPointer (size 1), by `array`.
    GlStatus array_pointer(GLenum array, int size, GLenum type, int stride, const ArrayRef& data);
    GlStatus interleaved_arrays(GLenum format, int stride, const ArrayRef& data);
    GlStatus array_element(std::int32_t i);
    GlStatus draw_arrays(GLenum mode, std::int32_t first, std::int32_t count);
    /// glDrawElements with its indices already read as `type` says; `indices` is empty
    /// when the type or count is invalid, whose error is raised here.
    GlStatus draw_elements(GLenum mode, std::int32_t count, GLenum type, std::span<const std::uint32_t> indices);
    static bool is_index_type(GLenum type);
    const ClientArrays& client_arrays() const { return arrays_; }

    // Evaluators (gl_context_eval.cpp, evaluator.hpp): GL 1.x section 5.1, as Mesa
    // evaluates them. Every command here is compiled into lists; glMap copies its points.
    /// glMap1 with its points already packed (order * components floats), or empty when
    /// the arguments are invalid (then the error is raised here).
    GlStatus map1(GLenum target, float u1, float u2, int stride, int order, std::span<const float> points);
    GlStatus map2(GLenum target, float u1, float u2, int ustride, int uorder, float v1, float v2, int vstride,
                  int vorder, std::span<const float> points);
    GlStatus map_grid1(int un, float u1, float u2);
    GlStatus map_grid2(int un, float u1, float u2, int vn, float v1, float v2);
    GlStatus eval_coord1(float u);
    GlStatus eval_coord2(float u, float v);
    GlStatus eval_point1(std::int32_t i);
    GlStatus eval_point2(std::int32_t i, std::int32_t j);
    GlStatus eval_mesh1(GLenum mode, std::int32_t i1, std::int32_t i2);
    GlStatus eval_mesh2(GLenum mode, std::int32_t i1, std::int32_t i2, std::int32_t j1, std::int32_t j2);
    /// glGetMap: GL_COEFF (the packed control points), GL_ORDER or GL_DOMAIN of `target`.
    GlStatus get_map(GLenum target, GLenum query, std::vector<float>& out) const;
    const Evaluators& evaluators() const { return eval_; }

    // User clip planes (gl_context_clip.cpp): GL 1.x section 2.11.
    GlStatus clip_plane(GLenum plane, const double* equation);
    GlStatus get_clip_plane(GLenum plane, double* out) const;

    // glPushAttrib/glPopAttrib (gl_context_attrib.cpp): the server attribute groups glim
    // has state for; the client stack saves the vertex arrays (the pixel store has none).
    static constexpr int attrib_stack_depth = 16;  // GL_MAX_ATTRIB_STACK_DEPTH, Mesa's
    GlStatus push_attrib(std::uint32_t mask);
    GlStatus pop_attrib();
    GlStatus push_client_attrib(std::uint32_t mask);
    GlStatus pop_client_attrib();

    // Texturing (gl_context_texture.cpp): GL 1.x sections 3.6 (pixel store), 3.8 and 2.10.4.
    static constexpr int max_texture_size = 16384;  // GL_MAX_TEXTURE_SIZE, llvmpipe's
    static constexpr int texture_stack_depth = 10;  // GL_MAX_TEXTURE_STACK_DEPTH, Mesa's
    GlStatus gen_textures(int n, std::span<std::uint32_t> names);
    GlStatus delete_textures(std::span<const std::uint32_t> names);
    GlStatus bind_texture(GLenum target, std::uint32_t name);
    GlStatus is_texture(std::uint32_t name, bool& out) const;
    GlStatus pixel_store(GLenum pname, float value);
    const PixelStore& unpack_store() const { return textures_.unpack; }
    /// glTexImage1D (height 1) and glTexImage2D with the client's pixels already read by the
    /// unpack modes (unpack_pixels); `pixels` is empty for a NULL image, or when the format,
    /// type or size is invalid, which this call reports. Compiled into lists with the pixels.
    GlStatus tex_image(GLenum target, int level, std::int32_t internal_format, int width, int height, int border,
                       GLenum format, GLenum type, std::span<const std::uint32_t> pixels);
    GlStatus tex_sub_image(GLenum target, int level, int xoffset, int yoffset, int width, int height, GLenum format,
                           GLenum type, std::span<const std::uint32_t> pixels);
    GlStatus tex_parameter(GLenum target, GLenum pname, const float* v, int count);
    GlStatus tex_env(GLenum target, GLenum pname, const float* v, int count);
    GlStatus tex_gen(GLenum coord, GLenum pname, const float* v, int count);
    GlStatus tex_coord(float s, float t, float r, float q);
    GlStatus get_tex_parameter(GLenum target, GLenum pname, float* out, int& count) const;
    GlStatus get_tex_level_parameter(GLenum target, int level, GLenum pname, float* out, int& count) const;
    GlStatus get_tex_env(GLenum target, GLenum pname, float* out, int& count) const;
    GlStatus get_tex_gen(GLenum coord, GLenum pname, float* out, int& count) const;
    /// How many values glTexParameter*v / glTexEnv*v / glTexGen*v read for `pname` (0: unknown).
    static int tex_parameter_value_count(GLenum pname);
    static int tex_env_value_count(GLenum pname);
    static int tex_gen_value_count(GLenum pname);

    /// The source position recorded in batches drawn from now on.
    void set_source_position(std::uint32_t line, std::uint32_t column) { line_ = line; column_ = column; }

    /// The image size (glutInitWindowSize); also the viewport until glViewport
    /// is called. Ignored once lock_window_size() was called (--size wins).
    GlStatus set_window_size(int width, int height);
    void lock_window_size() { window_size_locked_ = true; }

    /// Call when the script has finished: flushes pending state (ends an open
    /// normal group); errors if a glBegin is still open.
    GlStatus finish_scene();

    // glimVertexNormals (glim extension, gl_context_normals.cpp): the triangles
    // drawn from begin_normal_group to end_normal_group get computed normals,
    // welded by eye-space position across the whole group; ending the group
    // overwrites their Scene normals (duplicating a vertex where a crease gives
    // its corners different normals). Beginning a group ends the open one.
    GlStatus begin_normal_group(geometry::NormalWeight weight);
    GlStatus end_normal_group();
    /// glimCreaseAngle: for the open group and later ones; 180 turns creases off.
    GlStatus set_crease_angle(float degrees);
    const geometry::VertexNormalOptions& normal_options() const { return normal_options_; }
    bool normal_group_open() const { return normal_group_open_; }
    /// glimGLTFMaterials: whether glimDrawGLTF applies the file's materials.
    void set_gltf_materials(bool on) { gltf_materials_ = on; }
    bool gltf_materials() const { return gltf_materials_; }
    void set_gltf_lights(bool on) { gltf_lights_ = on; }
    bool gltf_lights() const { return gltf_lights_; }
    void set_gltf_scene(int scene) { gltf_scene_ = scene; }
    int gltf_scene() const { return gltf_scene_; }

    const glm::mat4& eye_from_object() const { return modelview_.back(); }
    const glm::mat4& clip_from_eye() const { return projection_.back(); }
    const render::Scene& scene() const { return scene_; }

  private:
    static constexpr GLenum no_primitive = 0xFFFFFFFF;

    /// The display-list hook at the top of every command GL compiles: while a list is
    /// compiled, records the command; true means it must not run now (GL_COMPILE, or the
    /// recording failed), and `out` is the call's result.
    template <typename... Args>
    bool compiled_only(GlStatus& out, ListOp op, const Args&... args) {
        if (!lists_.recording()) [[likely]] return false;
        lists_.begin_command(op, line_, column_);
        (lists_.put(args), ...);
        out = lists_.end_command();
        return !out || !lists_.execute_while_compiling();
    }

    std::vector<glm::mat4>& current_stack();
    int current_stack_limit() const;
    GlStatus outside_begin_end(const char* what) const;
    void matrix_changed();
    void state_changed() { state_dirty_ = true; }
    std::uint32_t current_state_index();
    void emit_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint8_t edges);
    void begin_triangle_batch();
    void begin_primitive_batch(render::Command::Kind kind);
    void emit_line(std::uint32_t a, std::uint32_t b, bool restarts_stipple);
    void emit_point(std::uint32_t a);
    void resplit_clipped_quads();
    void apply_color_material();
    const glm::mat3& normal_from_object();
    void reserve_vertex_storage();
    // Texturing (gl_context_texture.cpp).
    TextureObject* bound_texture(GLenum target);
    const TextureObject* bound_texture(GLenum target) const;
    void update_texture_unit();
    glm::vec4 vertex_texcoord(const glm::vec4& object, const glm::vec4& eye) const;
    bool get_texture_state(GLenum pname, float* out, int& count) const;

    render::Scene& scene_;
    GlLimits limits_;
    GlError latched_ = GlError::none;

    // Matrix stacks; the texture stack exists only so GL_TEXTURE programs run.
    GLenum matrix_mode_;
    std::vector<glm::mat4> modelview_, projection_, texture_;
    bool normal_matrix_dirty_ = true;
    glm::mat3 normal_from_object_{1.0f};
    float rescale_factor_ = 1.0f;

    glm::vec4 current_color_{1, 1, 1, 1};
    glm::vec3 current_normal_{0, 0, 1};
    glm::vec3 n_eye_{0, 0, 1};  // current_normal_ in eye space, while n_eye_valid_
    bool n_eye_valid_ = false;

    // The snapshot the next batch uses; pushed to scene_.states when dirty.
    render::RenderState state_;
    bool state_dirty_ = true;
    bool normalize_ = false, rescale_normal_ = false;
    std::uint32_t evaluator_enables_ = 0;  // GL_AUTO_NORMAL and the GL_MAP1_*/GL_MAP2_* enables
    GLenum color_material_face_, color_material_mode_;
    float clear_color_[4] = {0, 0, 0, 0};
    float clear_depth_ = 1;
    std::int32_t clear_stencil_ = 0;
    glm::vec4 clear_accum_{0, 0, 0, 0};
    bool viewport_explicit_ = false;
    bool window_size_locked_ = false;

    // The primitive being assembled between glBegin and glEnd.
    GLenum primitive_mode_ = no_primitive;
    std::uint32_t primitive_first_ = 0;  // Scene index of this glBegin's first vertex
    std::uint32_t primitive_count_ = 0;  // vertices so far
    std::uint32_t recent_[4] = {};       // Scene indices of its last four vertices
    bool recent_edge_[4] = {};           // and their edge flags
    bool first_edge_ = true;             // the first vertex's edge flag
    bool current_edge_flag_ = true;      // glEdgeFlag
    VertexCache vertex_cache_;           // shares equal vertices within the batch
    std::size_t submitted_vertices_ = 0; // glVertex calls so far, against GlLimits::max_vertices
    std::uint32_t batch_index_ = 0;      // the batch this glBegin appends to

    std::uint32_t line_ = 0, column_ = 0;

    // glim extensions.
    geometry::VertexNormalOptions normal_options_;
    bool normal_group_open_ = false;
    std::uint32_t normal_group_first_vertex_ = 0, normal_group_first_index_ = 0;
    bool gltf_materials_ = false;
    bool gltf_lights_ = false;  // glimGLTFLights: glimDrawGLTF sets the file's lights
    int gltf_scene_ = -1;       // glimGLTFScene: the scene glTF builtins read; -1: the file's default

    DisplayLists lists_;
    TextureState textures_;

    /// A glPushAttrib: the state of every group glim has, restored by the groups of `mask`.
    /// State added to the context belongs to its group here (gl_context_attrib.cpp).
    struct AttribFrame {
        std::uint32_t mask = 0;
        render::RenderState state;
        glm::vec4 color;
        glm::vec3 normal;
        bool edge_flag = true;
        bool normalize = false, rescale_normal = false, viewport_explicit = false;
        std::uint32_t evaluator_enables = 0;
        EvalGrids grids;
        GLenum color_material_face = 0, color_material_mode = 0, matrix_mode = 0;
        float clear_color[4] = {};
        float clear_depth = 1;
        std::int32_t clear_stencil = 0;
        glm::vec4 clear_accum{0};
        std::uint32_t list_base = 0;
        // Texturing: the enables, the current texture coordinates, and GL_TEXTURE_BIT's
        // bindings, environment and generation (not the bound objects' own parameters).
        bool texture_1d = false, texture_2d = false;
        std::uint32_t bound_1d = 0, bound_2d = 0;
        TexGenCoord tex_gen[4];
        glm::vec4 texcoord{0, 0, 0, 1};
    };
    std::vector<AttribFrame> attrib_stack_;
    struct ClientAttribFrame {
        std::uint32_t mask = 0;
        ClientArrays arrays;
    };
    std::vector<ClientAttribFrame> client_attrib_stack_;
    void restore_attrib(const AttribFrame& f);
    bool get_attrib_stack(GLenum pname, float* out, int& count) const;
    /// The flag of `f` that glEnable(cap) sets, or null when cap is not one of them.
    static bool* fragment_capability(render::FragmentState& f, GLenum cap);
    bool get_fragment(GLenum pname, float* out, int& count) const;
    glm::vec3 vertex_array_normal_{0, 0, 1};  // the current normal a GLUT solid puts back

    ClientArrays arrays_;
    ClientMemory* client_memory_ = nullptr;
    bool indexed_draw_ = false;  // a glDrawElements is assembling its primitive (quads split as Mesa's indexed draws)
    GlStatus check_arrays(std::uint32_t max_element);
    GlStatus emit_element(std::uint32_t i);
    GlStatus draw_indexed(GLenum mode, std::uint32_t count, const std::uint32_t* indices, std::uint32_t first);

    Evaluators eval_;
    GlStatus evaluate1(float u);
    GlStatus evaluate2(float u, float v);
    bool evaluator_enabled(GLenum cap) const;
};

}  // namespace glim::gl
