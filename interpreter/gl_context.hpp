// The GL 1.x state machine. It owns matrix stacks, current vertex attributes,
// lights, materials and enables, and appends what glBegin/glEnd draws to a
// render::Scene. Every entry point validates like GL and reports the GL error
// it would raise; the caller (the builtin layer) attaches the source location.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene.hpp"

namespace glim::interp {

using GLenum = std::uint32_t;

enum class GlError : std::uint32_t {
    none = 0,
    invalid_enum = 0x0500,
    invalid_value = 0x0501,
    invalid_operation = 0x0502,
    stack_overflow = 0x0503,
    stack_underflow = 0x0504,
    out_of_memory = 0x0505,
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
    std::size_t max_vertices = 50'000'000;
    int max_image_dimension = 16384;
};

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
    GlStatus cull_face(GLenum mode);
    GlStatus front_face(GLenum mode);

    // glGetFloatv / glGetIntegerv: writes up to 16 values and sets `count`.
    GlStatus get_floats(GLenum pname, float* out, int& count) const;

    /// The source position recorded in batches drawn from now on.
    void set_source_position(std::uint32_t line, std::uint32_t column) { line_ = line; column_ = column; }

    /// The image size (glutInitWindowSize or --size); also the default viewport.
    GlStatus set_window_size(int width, int height);

    /// Call when the script has finished: flushes pending state; errors if a
    /// glBegin is still open.
    GlStatus finish_scene();

    const glm::mat4& eye_from_object() const { return modelview_.back(); }
    const glm::mat4& clip_from_eye() const { return projection_.back(); }
    const render::Scene& scene() const { return scene_; }

  private:
    static constexpr GLenum no_primitive = 0xFFFFFFFF;

    render::Scene& scene_;
    GlLimits limits_;
    GlError latched_ = GlError::none;
    ...
};

}  // namespace glim::interp
