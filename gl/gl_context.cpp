#include "gl/gl_context.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include "gl/gl_constants.hpp"

namespace glim::gl {


namespace {

constexpr std::uint32_t GL_COLOR_BUFFER_BIT_ = 0x00004000;
constexpr std::uint32_t GL_DEPTH_BUFFER_BIT_ = 0x00000100;
constexpr std::uint32_t GL_ACCUM_BUFFER_BIT_ = 0x00000200;
constexpr std::uint32_t GL_STENCIL_BUFFER_BIT_ = 0x00000400;

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

bool finite(float v) { return std::isfinite(v); }
bool all_finite(const float* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!finite(v[i])) return false;
    return true;
}
constexpr std::string_view non_finite_reason = "glim rejects NaN and infinite values in GL calls";

int light_number(GLenum light) {
    if (light < GL_LIGHT0 || light >= GL_LIGHT0 + render::max_lights) return -1;
    return static_cast<int>(light - GL_LIGHT0);
}

glm::vec4 vec4_of(const float* v) { return {v[0], v[1], v[2], v[3]}; }

}  // namespace

std::string_view gl_error_name(GlError e) {
    switch (e) {
        case GlError::none: return "GL_NO_ERROR";
        case GlError::invalid_enum: return "GL_INVALID_ENUM";
        case GlError::invalid_value: return "GL_INVALID_VALUE";
        case GlError::invalid_operation: return "GL_INVALID_OPERATION";
        case GlError::stack_overflow: return "GL_STACK_OVERFLOW";
        case GlError::stack_underflow: return "GL_STACK_UNDERFLOW";
        case GlError::out_of_memory: return "GL_OUT_OF_MEMORY";
        case GlError::unsupported: return "unsupported";
    }
    return "GL_UNKNOWN_ERROR";
}

GlContext::GlContext(render::Scene& scene, GlLimits limits)
    : scene_(scene),
      limits_(limits),
      matrix_mode_(GL_MODELVIEW),
      modelview_{glm::mat4(1.0f)},
      projection_{glm::mat4(1.0f)},
      texture_{glm::mat4(1.0f)},
      color_material_face_(GL_FRONT_AND_BACK),
      color_material_mode_(GL_AMBIENT_AND_DIFFUSE),
      lists_(limits.max_list_words) {
    // GL's defaults that differ from the zero-initialised render::Light.
    state_.lights[0].diffuse = {1, 1, 1, 1};
    state_.lights[0].specular = {1, 1, 1, 1};
    state_.viewport = {0, 0, scene_.width, scene_.height};
}

void GlContext::latch_error(GlError e) {
    if (latched_ == GlError::none && e != GlError::unsupported) latched_ = e;
}

GlError GlContext::get_error() {
    GlError e = latched_;
    latched_ = GlError::none;
    return e;
}

GlStatus GlContext::outside_begin_end(const char* what) const {
    if (primitive_mode_ != no_primitive)
        return fail(GlError::invalid_operation, "only glVertex, glColor and glNormal are allowed between glBegin and glEnd");
    return gl_ok;
}

// ---------------------------------------------------------------- enables

namespace {

/// The evaluator enables (GL 1.x section 5.1): GL_AUTO_NORMAL and each map's, as bit numbers.
/// They affect only the evaluator commands, so enabling one changes no image by itself.
int evaluator_enable_bit(GLenum cap) {
    if (cap == GL_AUTO_NORMAL) return 0;
    if (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4) return 1 + static_cast<int>(cap - GL_MAP1_COLOR_4);
    if (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4) return 10 + static_cast<int>(cap - GL_MAP2_COLOR_4);
    return -1;
}

}  // namespace

GlStatus GlContext::enable(GLenum cap, bool on) {
    if (GlStatus s; compiled_only(s, on ? ListOp::enable : ListOp::disable, cap)) return s;
    if (auto s = outside_begin_end("glEnable"); !s) return s;
    if (int bit = evaluator_enable_bit(cap); bit >= 0) {
        evaluator_enables_ = on ? evaluator_enables_ | (1u << bit) : evaluator_enables_ & ~(1u << bit);
        return gl_ok;
    }
    if (int i = light_number(cap); i >= 0) {
        state_.lights[i].enabled = on;
        state_changed();
        return gl_ok;
    }
    if (bool* flag = fragment_capability(state_.fragment, cap)) {
        *flag = on;
        state_changed();
        return gl_ok;
    }
    if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + render::max_clip_planes) {
        const auto bit = static_cast<std::uint8_t>(1u << (cap - GL_CLIP_PLANE0));
        state_.clip_plane_mask = on ? state_.clip_plane_mask | bit : state_.clip_plane_mask & ~bit;
        state_changed();
        return gl_ok;
    }
    switch (cap) {
        case GL_LIGHTING: state_.lighting = on; break;
        case GL_DEPTH_TEST: state_.depth_test = on; break;
        case GL_CULL_FACE: state_.cull = on; break;
        case GL_LINE_STIPPLE: state_.line_stipple = on; break;
        case GL_NORMALIZE: normalize_ = on; n_eye_valid_ = false; return gl_ok;
        case GL_RESCALE_NORMAL: rescale_normal_ = on; n_eye_valid_ = false; return gl_ok;
        case GL_COLOR_MATERIAL:
            state_.color_material = on;
            // Mesa applies the current colour as soon as tracking starts.
            if (on) apply_color_material();
            break;
        case GL_DITHER:
            // Enabled by default in GL; llvmpipe does not dither 8-bit colour, nor do we.
            return gl_ok;
        case GL_TEXTURE_1D: textures_.enabled_1d = on; return gl_ok;  // takes effect at the next glBegin
        case GL_TEXTURE_2D: textures_.enabled_2d = on; return gl_ok;
        case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
            textures_.gen[cap - GL_TEXTURE_GEN_S].enabled = on;
            return gl_ok;
        case GL_POLYGON_SMOOTH: case GL_LINE_SMOOTH:
        case GL_POINT_SMOOTH: case GL_POLYGON_STIPPLE:
        case GL_POLYGON_OFFSET_LINE: case GL_POLYGON_OFFSET_POINT:
            if (!on) return gl_ok;  // disabling what glim never does is exact
            return fail(GlError::unsupported, "this capability is valid GL but glim does not implement it");
        default: return fail(GlError::invalid_enum, "not a capability glEnable/glDisable accepts");
    }
    state_changed();
    return gl_ok;
}

GlStatus GlContext::is_enabled(GLenum cap, bool& out) const {
    if (int bit = evaluator_enable_bit(cap); bit >= 0) {
        out = (evaluator_enables_ >> bit) & 1u;
        return gl_ok;
    }
    if (int i = light_number(cap); i >= 0) {
        out = state_.lights[i].enabled;
        return gl_ok;
    }
    if (render::FragmentState f = state_.fragment; const bool* flag = fragment_capability(f, cap)) {
        out = *flag;
        return gl_ok;
    }
    if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + render::max_clip_planes) {
        out = (state_.clip_plane_mask >> (cap - GL_CLIP_PLANE0)) & 1u;
        return gl_ok;
    }
    switch (cap) {
        case GL_VERTEX_ARRAY: out = arrays_.vertex.enabled; return gl_ok;
        case GL_NORMAL_ARRAY: out = arrays_.normal.enabled; return gl_ok;
        case GL_COLOR_ARRAY: out = arrays_.color.enabled; return gl_ok;
        case GL_INDEX_ARRAY: out = arrays_.index.enabled; return gl_ok;
        case GL_TEXTURE_COORD_ARRAY: out = arrays_.texcoord.enabled; return gl_ok;
        case GL_EDGE_FLAG_ARRAY: out = arrays_.edge_flag.enabled; return gl_ok;
        default: break;
    }
    switch (cap) {
        case GL_LIGHTING: out = state_.lighting; return gl_ok;
        case GL_DEPTH_TEST: out = state_.depth_test; return gl_ok;
        case GL_CULL_FACE: out = state_.cull; return gl_ok;
        case GL_LINE_STIPPLE: out = state_.line_stipple; return gl_ok;
        case GL_NORMALIZE: out = normalize_; return gl_ok;
        case GL_RESCALE_NORMAL: out = rescale_normal_; return gl_ok;
        case GL_COLOR_MATERIAL: out = state_.color_material; return gl_ok;
        case GL_DITHER: out = true; return gl_ok;
        case GL_TEXTURE_1D: out = textures_.enabled_1d; return gl_ok;
        case GL_TEXTURE_2D: out = textures_.enabled_2d; return gl_ok;
        case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T: case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
            out = textures_.gen[cap - GL_TEXTURE_GEN_S].enabled;
            return gl_ok;
        case GL_POLYGON_SMOOTH: case GL_LINE_SMOOTH:
        case GL_POINT_SMOOTH: case GL_POLYGON_STIPPLE:
        case GL_POLYGON_OFFSET_LINE: case GL_POLYGON_OFFSET_POINT:
            out = false;
            return gl_ok;
        default: return fail(GlError::invalid_enum, "not a capability glIsEnabled accepts");
    }
}

GlStatus GlContext::shade_model(GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::shade_model, mode)) return s;
    if (auto s = outside_begin_end("glShadeModel"); !s) return s;
    switch (mode) {
        case GL_FLAT: state_.shade_model = render::ShadeModel::flat; break;
        case GL_SMOOTH: state_.shade_model = render::ShadeModel::smooth; break;
        case GL_PHONG_WIN: state_.shade_model = render::ShadeModel::phong; break;
        default: return fail(GlError::invalid_enum, "glShadeModel takes GL_FLAT, GL_SMOOTH or GL_PHONG_WIN");
    }
    state_changed();
    return gl_ok;
}

// ---------------------------------------------------------------- lights

int GlContext::light_value_count(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
        case GL_SPOT_DIRECTION: return 3;
        case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION: return 1;
        default: return 0;
    }
}

GlStatus GlContext::light(GLenum light, GLenum pname, const float* v, int count) {
    if (GlStatus s; compiled_only(s, ListOp::light, light, pname, ListFloats{v, count})) return s;
    if (auto s = outside_begin_end("glLight"); !s) return s;
    int i = light_number(light);
    if (i < 0) return fail(GlError::invalid_enum, "the light must be GL_LIGHT0 ... GL_LIGHT7");
    int needed = light_value_count(pname);
    if (needed == 0) return fail(GlError::invalid_enum, "not a glLight parameter");
    if (count < needed)
        return fail(GlError::invalid_enum, "this parameter takes a vector: use the glLight*v form");
    if (!all_finite(v, needed)) return fail(GlError::invalid_value, non_finite_reason);
    render::Light& l = state_.lights[i];
    switch (pname) {
        case GL_AMBIENT: l.ambient = vec4_of(v); break;
        case GL_DIFFUSE: l.diffuse = vec4_of(v); break;
        case GL_SPECULAR: l.specular = vec4_of(v); break;
        case GL_POSITION:
            // Stored in eye space under the modelview current now (GL 1.x 2.13.1).
            l.position_eye = eye_from_object() * vec4_of(v);
            break;
        case GL_SPOT_DIRECTION:
            // A direction: the upper 3x3 of the modelview, not its inverse transpose.
            l.spot_direction_eye = glm::mat3(eye_from_object()) * glm::vec3(v[0], v[1], v[2]);
            break;
        case GL_SPOT_EXPONENT:
            if (v[0] < 0 || v[0] > 128) return fail(GlError::invalid_value, "GL_SPOT_EXPONENT must be in [0, 128]");
            l.spot_exponent = v[0];
            break;
        case GL_SPOT_CUTOFF:
            if ((v[0] < 0 || v[0] > 90) && v[0] != 180)
                return fail(GlError::invalid_value, "GL_SPOT_CUTOFF must be in [0, 90] or exactly 180");
            l.spot_cutoff = v[0];
            break;
        case GL_CONSTANT_ATTENUATION:
        case GL_LINEAR_ATTENUATION:
        case GL_QUADRATIC_ATTENUATION:
            if (v[0] < 0) return fail(GlError::invalid_value, "attenuation factors must be >= 0");
            (pname == GL_CONSTANT_ATTENUATION ? l.constant_attenuation
             : pname == GL_LINEAR_ATTENUATION ? l.linear_attenuation
                                              : l.quadratic_attenuation) = v[0];
            break;
    }
    state_changed();
    return gl_ok;
}

GlStatus GlContext::get_light(GLenum light, GLenum pname, float* out, int& count) const {
    int i = light_number(light);
    if (i < 0) return fail(GlError::invalid_enum, "the light must be GL_LIGHT0 ... GL_LIGHT7");
    const render::Light& l = state_.lights[i];
    auto put4 = [&](glm::vec4 c) { for (int k = 0; k < 4; ++k) out[k] = c[k]; count = 4; };
    switch (pname) {
        case GL_AMBIENT: put4(l.ambient); break;
        case GL_DIFFUSE: put4(l.diffuse); break;
        case GL_SPECULAR: put4(l.specular); break;
        case GL_POSITION: put4(l.position_eye); break;
        case GL_SPOT_DIRECTION:
            for (int k = 0; k < 3; ++k) out[k] = l.spot_direction_eye[k];
            count = 3;
            break;
        case GL_SPOT_EXPONENT: out[0] = l.spot_exponent; count = 1; break;
        case GL_SPOT_CUTOFF: out[0] = l.spot_cutoff; count = 1; break;
        case GL_CONSTANT_ATTENUATION: out[0] = l.constant_attenuation; count = 1; break;
        case GL_LINEAR_ATTENUATION: out[0] = l.linear_attenuation; count = 1; break;
        case GL_QUADRATIC_ATTENUATION: out[0] = l.quadratic_attenuation; count = 1; break;
        default: return fail(GlError::invalid_enum, "not a glLight parameter");
    }
    return gl_ok;
}

int GlContext::light_model_value_count(GLenum pname) {
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT: return 4;
        case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_LIGHT_MODEL_TWO_SIDE:
        case GL_LIGHT_MODEL_COLOR_CONTROL: case GLIM_SPECULAR_MODEL: return 1;
        default: return 0;
    }
}

GlStatus GlContext::light_model(GLenum pname, const float* v, int count) {
    if (GlStatus s; compiled_only(s, ListOp::light_model, pname, ListFloats{v, count})) return s;
    if (auto s = outside_begin_end("glLightModel"); !s) return s;
    int needed = light_model_value_count(pname);
    if (needed == 0) return fail(GlError::invalid_enum, "not a glLightModel parameter");
    if (count < needed) return fail(GlError::invalid_enum, "GL_LIGHT_MODEL_AMBIENT takes a vector: use glLightModelfv");
    if (!all_finite(v, needed)) return fail(GlError::invalid_value, non_finite_reason);
    render::LightModel& m = state_.light_model;
    switch (pname) {
        case GL_LIGHT_MODEL_AMBIENT: m.ambient = vec4_of(v); break;
        case GL_LIGHT_MODEL_LOCAL_VIEWER: m.local_viewer = v[0] != 0; break;
        case GL_LIGHT_MODEL_TWO_SIDE: m.two_side = v[0] != 0; break;
        case GL_LIGHT_MODEL_COLOR_CONTROL:
            if (v[0] == float(GL_SINGLE_COLOR)) m.separate_specular = false;
            else if (v[0] == float(GL_SEPARATE_SPECULAR_COLOR)) m.separate_specular = true;
            else return fail(GlError::invalid_enum, "GL_LIGHT_MODEL_COLOR_CONTROL takes GL_SINGLE_COLOR or GL_SEPARATE_SPECULAR_COLOR");
            break;
        case GLIM_SPECULAR_MODEL:
            if (v[0] == float(GLIM_HALFWAY)) m.specular_model = render::SpecularModel::halfway;
            else if (v[0] == float(GLIM_REFLECTION)) m.specular_model = render::SpecularModel::reflection;
            else return fail(GlError::invalid_enum, "GLIM_SPECULAR_MODEL takes GLIM_HALFWAY or GLIM_REFLECTION");
            break;
    }
    state_changed();
    return gl_ok;
}

// ---------------------------------------------------------------- materials

int GlContext::material_value_count(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION:
        case GL_AMBIENT_AND_DIFFUSE: return 4;
        case GL_COLOR_INDEXES: return 3;
        case GL_SHININESS: return 1;
        default: return 0;
    }
}

namespace {
// Which of front/back a face enum selects.
bool face_flags(GLenum face, bool& front, bool& back) {
    front = face == GL_FRONT || face == GL_FRONT_AND_BACK;
    back = face == GL_BACK || face == GL_FRONT_AND_BACK;
    return front || back;
}

// The bit of each material parameter, to know what colour material tracks.
enum : unsigned { bit_ambient = 1, bit_diffuse = 2, bit_specular = 4, bit_emission = 8 };
unsigned material_bits(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT: return bit_ambient;
        case GL_DIFFUSE: return bit_diffuse;
        case GL_SPECULAR: return bit_specular;
        case GL_EMISSION: return bit_emission;
        case GL_AMBIENT_AND_DIFFUSE: return bit_ambient | bit_diffuse;
        default: return 0;
    }
}

void set_material_color(render::Material& m, unsigned bits, glm::vec4 c) {
    if (bits & bit_ambient) m.ambient = c;
    if (bits & bit_diffuse) m.diffuse = c;
    if (bits & bit_specular) m.specular = c;
    if (bits & bit_emission) m.emission = c;
}
}  // namespace

GlStatus GlContext::material(GLenum face, GLenum pname, const float* v, int count) {
    if (GlStatus s; compiled_only(s, ListOp::material, face, pname, ListFloats{v, count})) return s;
    if (primitive_mode_ != no_primitive)
        return fail(GlError::unsupported,
                    "glim does not support glMaterial between glBegin and glEnd; use GL_COLOR_MATERIAL for per-vertex colour");
    bool front, back;
    if (!face_flags(face, front, back)) return fail(GlError::invalid_enum, "the face must be GL_FRONT, GL_BACK or GL_FRONT_AND_BACK");
    int needed = material_value_count(pname);
    if (needed == 0) return fail(GlError::invalid_enum, "not a glMaterial parameter");
    if (count < needed) return fail(GlError::invalid_enum, "this parameter takes a vector: use the glMaterial*v form");
    if (!all_finite(v, needed)) return fail(GlError::invalid_value, non_finite_reason);
    if (pname == GL_SHININESS) {
        if (v[0] < 0 || v[0] > 128) return fail(GlError::invalid_value, "GL_SHININESS must be in [0, 128]");
        if (front) state_.front.shininess = v[0];
        if (back) state_.back.shininess = v[0];
    } else if (pname != GL_COLOR_INDEXES) {
        unsigned bits = material_bits(pname);
        // Parameters that colour material tracks follow the colour, not glMaterial (as Mesa).
        auto tracked = [&](bool for_front) {
            if (!state_.color_material) return 0u;
            bool f, b;
            face_flags(color_material_face_, f, b);
            return (for_front ? f : b) ? material_bits(color_material_mode_) : 0u;
        };
        if (front) set_material_color(state_.front, bits & ~tracked(true), vec4_of(v));
        if (back) set_material_color(state_.back, bits & ~tracked(false), vec4_of(v));
    }
    state_changed();
    return gl_ok;
}

GlStatus GlContext::get_material(GLenum face, GLenum pname, float* out, int& count) const {
    if (face != GL_FRONT && face != GL_BACK) return fail(GlError::invalid_enum, "glGetMaterial takes GL_FRONT or GL_BACK");
    const render::Material& m = face == GL_FRONT ? state_.front : state_.back;
    auto put4 = [&](glm::vec4 c) { for (int k = 0; k < 4; ++k) out[k] = c[k]; count = 4; };
    switch (pname) {
        case GL_AMBIENT: put4(m.ambient); break;
        case GL_DIFFUSE: put4(m.diffuse); break;
        case GL_SPECULAR: put4(m.specular); break;
        case GL_EMISSION: put4(m.emission); break;
        case GL_SHININESS: out[0] = m.shininess; count = 1; break;
        case GL_COLOR_INDEXES: out[0] = 0; out[1] = 1; out[2] = 1; count = 3; break;
        default: return fail(GlError::invalid_enum, "not a glGetMaterial parameter");
    }
    return gl_ok;
}

GlStatus GlContext::color_material(GLenum face, GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::color_material, face, mode)) return s;
    if (auto s = outside_begin_end("glColorMaterial"); !s) return s;
    bool front, back;
    if (!face_flags(face, front, back)) return fail(GlError::invalid_enum, "the face must be GL_FRONT, GL_BACK or GL_FRONT_AND_BACK");
    render::ColorMaterialMode m;
    switch (mode) {
        case GL_AMBIENT: m = render::ColorMaterialMode::ambient; break;
        case GL_DIFFUSE: m = render::ColorMaterialMode::diffuse; break;
        case GL_SPECULAR: m = render::ColorMaterialMode::specular; break;
        case GL_EMISSION: m = render::ColorMaterialMode::emission; break;
        case GL_AMBIENT_AND_DIFFUSE: m = render::ColorMaterialMode::ambient_and_diffuse; break;
        default: return fail(GlError::invalid_enum, "glColorMaterial takes GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION or GL_AMBIENT_AND_DIFFUSE");
    }
    color_material_face_ = face;
    color_material_mode_ = mode;
    state_.color_material_mode = m;
    state_.color_material_front = front;
    state_.color_material_back = back;
    if (state_.color_material) apply_color_material();
    state_changed();
    return gl_ok;
}

void GlContext::apply_color_material() {
    bool front, back;
    face_flags(color_material_face_, front, back);
    unsigned bits = material_bits(color_material_mode_);
    if (front) set_material_color(state_.front, bits, current_color_);
    if (back) set_material_color(state_.back, bits, current_color_);
}

// ---------------------------------------------------------------- vertices

GlStatus GlContext::color(float r, float g, float b, float a) {
    if (GlStatus s; compiled_only(s, ListOp::color, r, g, b, a)) return s;
    float v[4] = {r, g, b, a};
    if (!all_finite(v, 4)) return fail(GlError::invalid_value, non_finite_reason);
    current_color_ = {r, g, b, a};
    // Tracked material follows the colour at all times, so that it keeps the
    // last colour once tracking stops. While tracking, the renderer takes the
    // vertex colour, so the snapshot needs no refresh until tracking changes.
    if (state_.color_material) apply_color_material();
    return gl_ok;
}

GlStatus GlContext::normal(float x, float y, float z) {
    if (GlStatus s; compiled_only(s, ListOp::normal, x, y, z)) return s;
    float v[3] = {x, y, z};
    if (!all_finite(v, 3)) return fail(GlError::invalid_value, non_finite_reason);
    current_normal_ = {x, y, z};
    n_eye_valid_ = false;
    return gl_ok;
}

const glm::mat3& GlContext::normal_from_object() {
    if (normal_matrix_dirty_) {
        // n_eye = n_object * M^-1 as a row vector, i.e. the inverse transpose
        // of the modelview's upper 3x3 (GL 1.x 2.10.3).
        glm::mat3 m(eye_from_object());
        glm::mat3 inv = glm::inverse(m);
        bool ok = true;
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) ok = ok && std::isfinite(inv[c][r]);
        if (!ok) inv = glm::mat3(0.0f);  // singular modelview: normals collapse, as in Mesa
        normal_from_object_ = glm::transpose(inv);
        // GL_RESCALE_NORMAL divides by the length of the inverse's third row
        // (the z column of the transposed matrix).
        float len = std::sqrt(inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2]);
        rescale_factor_ = len > 0 ? 1.0f / len : 1.0f;
        normal_matrix_dirty_ = false;
    }
    return normal_from_object_;
}

GlStatus GlContext::vertex(float x, float y, float z, float w) {
    if (GlStatus s; compiled_only(s, ListOp::vertex, x, y, z, w)) return s;
    float v[4] = {x, y, z, w};
    if (!all_finite(v, 4)) return fail(GlError::invalid_value, non_finite_reason);
    if (primitive_mode_ == no_primitive)
        return fail(GlError::unsupported, "glVertex outside glBegin/glEnd has no effect in GL; glim reports it as a mistake");
    render::VertexArrays& va = scene_.vertices;
    // Counted as submitted: shared vertices still cost an index each.
    if (submitted_vertices_ >= limits_.max_vertices)
        return fail(GlError::out_of_memory, "the scene exceeds glim's vertex limit (glVertex calls per scene, 20 million by default)");
    ++submitted_vertices_;

    // Scripts set one normal for many vertices (and the lecture's flat
    // triangles one per face), so the eye normal is kept until the normal,
    // the modelview or the normalization mode changes.
    if (!n_eye_valid_) {
        n_eye_ = normal_from_object() * current_normal_;
        if (normalize_) {
            float len2 = n_eye_.x * n_eye_.x + n_eye_.y * n_eye_.y + n_eye_.z * n_eye_.z;
            if (len2 > 0) n_eye_ *= 1.0f / std::sqrt(len2);
        } else if (rescale_normal_) {
            n_eye_ *= rescale_factor_;
        }
        n_eye_valid_ = true;
    }
    const glm::vec4 position = eye_from_object() * glm::vec4(x, y, z, w);
    // Texture coordinates are stored once a draw has textured (VertexArrays::texcoord).
    const bool texcoords = textures_.store_texcoords;
    glm::vec4 texcoord{0, 0, 0, 1};
    if (texcoords && state_.texture_unit.texture >= 0) texcoord = vertex_texcoord(glm::vec4(x, y, z, w), position);
    std::uint32_t cur = normal_group_open_ ? VertexCache::none
                                           : vertex_cache_.find(va, position, n_eye_, current_color_,
                                                                texcoords ? &texcoord : nullptr);
    if (cur == VertexCache::none) {
        // Normal groups rewrite their vertices' normals afterwards, so they never share.
        cur = static_cast<std::uint32_t>(va.size());
        if (va.position_eye.size() == va.position_eye.capacity()) reserve_vertex_storage();
        va.position_eye.push_back(position);
        va.normal_eye.push_back(n_eye_);
        va.color.push_back(current_color_);
        if (texcoords) va.texcoord.push_back(texcoord);
        if (!normal_group_open_) vertex_cache_.remember(cur);
    }

    // Assemble triangles as the vertices arrive; the provoking vertex is put
    // last in each triangle (rotations keep the winding). back(j) is the
    // Scene index of the primitive's vertex k - j.
    const std::uint32_t k = primitive_count_++;
    recent_[k & 3u] = cur;
    recent_edge_[k & 3u] = current_edge_flag_;
    if (k == 0) {
        primitive_first_ = cur;
        first_edge_ = current_edge_flag_;
    }
    const std::uint32_t f = primitive_first_;
    auto back = [&](std::uint32_t j) { return recent_[(k - j) & 3u]; };
    // Edge flags (GL 1.x section 2.6.2): an edge of an independent triangle,
    // a quad or a polygon is a boundary edge when the flag of the vertex it
    // starts from was set; strips and fans have only boundary edges. Bit j of
    // a triangle's flags is its edge from vertex j to vertex j + 1.
    auto flag = [&](std::uint32_t j, std::uint8_t bit) { return recent_edge_[(k - j) & 3u] ? bit : std::uint8_t{0}; };
    constexpr std::uint8_t e0 = 1, e1 = 2, e2 = 4, all = 7;
    switch (primitive_mode_) {
        case GL_TRIANGLES:
            if (k % 3 == 2) emit_triangle(back(2), back(1), cur, flag(2, e0) | flag(1, e1) | flag(0, e2));
            break;
        case GL_TRIANGLE_STRIP:
            if (k >= 2) {
                // Odd triangles swap their first two vertices to keep the winding.
                if ((k - 2) % 2 == 0) emit_triangle(back(2), back(1), cur, all);
                else emit_triangle(back(1), back(2), cur, all);
            }
            break;
        case GL_TRIANGLE_FAN:
            if (k >= 2) emit_triangle(f, back(1), cur, all);
            break;
        case GL_QUADS:
            // Quad (v0 v1 v2 v3) -> (v0 v1 v2) (v0 v2 v3), the diagonal llvmpipe
            // interpolates along; both are provoked by v3 (Scene::provoking).
            if (k % 4 == 3) {
                emit_triangle(back(3), back(2), back(1), flag(3, e0) | flag(2, e1));
                scene_.provoking.back() = cur;
                emit_triangle(back(3), back(1), cur, flag(1, e1) | flag(0, e2));
            }
            break;
        case GL_QUAD_STRIP:
            // Quad i is (2i, 2i+1, 2i+3, 2i+2) in polygon order; provoking 2i+3.
            if (k >= 3 && k % 2 == 1) {
                emit_triangle(back(3), back(2), cur, e0 | e1);
                emit_triangle(back(1), back(3), cur, e0 | e2);
            }
            break;
        case GL_POLYGON:
            // Fan from v0; v0 provokes, so it goes last: (v_i, v_i+1, v0). The
            // edge back to v0 is the polygon's only on its last triangle (end()).
            if (k >= 2) emit_triangle(back(1), cur, f, flag(1, e0) | (k == 2 && first_edge_ ? e2 : 0));
            break;
        case GL_POINTS: emit_point(cur); break;
        case GL_LINES:
            if (k % 2 == 1) emit_line(back(1), cur, true);
            break;
        case GL_LINE_STRIP:
        case GL_LINE_LOOP:
            if (k >= 1) emit_line(back(1), cur, k == 1);
            break;
        default: break;
    }
    return gl_ok;
}

void GlContext::emit_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint8_t edges) {
    if (scene_.indices.capacity() - scene_.indices.size() < 3) reserve_vertex_storage();
    scene_.indices.push_back(a);
    scene_.indices.push_back(b);
    scene_.indices.push_back(c);
    scene_.provoking.push_back(c);
    scene_.edge_flags.push_back(edges);
    scene_.batches[batch_index_].index_count += 3;
}

std::uint32_t GlContext::current_state_index() {
    if (state_dirty_ || scene_.states.empty()) {
        scene_.states.push_back(state_);
        state_dirty_ = false;
    }
    return static_cast<std::uint32_t>(scene_.states.size() - 1);
}

GlStatus GlContext::begin(GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::begin, mode)) return s;
    if (primitive_mode_ != no_primitive) return fail(GlError::invalid_operation, "glBegin inside glBegin/glEnd");
    switch (mode) {
        case GL_TRIANGLES: case GL_TRIANGLE_STRIP: case GL_TRIANGLE_FAN: case GL_QUADS:
        case GL_QUAD_STRIP: case GL_POLYGON:
            // Mesa stipples outlines with a count that restarts per polygon; glim does not yet.
            if (state_.line_stipple && (state_.polygon_mode_front == render::PolygonMode::line ||
                                        state_.polygon_mode_back == render::PolygonMode::line))
                return fail(GlError::unsupported, "stippled polygon outlines (glPolygonMode GL_LINE with "
                                                  "GL_LINE_STIPPLE enabled) are not implemented yet");
            update_texture_unit();
            if (state_.texture_unit.texture >= 0) {
                if (state_.polygon_mode_front != render::PolygonMode::fill ||
                    state_.polygon_mode_back != render::PolygonMode::fill)
                    return fail(GlError::unsupported, "textured polygon outlines and points (glPolygonMode GL_LINE or "
                                                      "GL_POINT with texturing on) are not implemented yet");
                if (state_.lighting && state_.light_model.separate_specular)
                    return fail(GlError::unsupported, "GL_SEPARATE_SPECULAR_COLOR with texturing is not implemented "
                                                      "yet (the specular colour would be added after the texture)");
            }
            begin_triangle_batch();
            break;
        case GL_LINES: case GL_LINE_STRIP: case GL_LINE_LOOP: case GL_POINTS:
            update_texture_unit();
            if (state_.texture_unit.texture >= 0)
                return fail(GlError::unsupported, "textured points and lines are not implemented yet: "
                                                  "disable GL_TEXTURE_1D/GL_TEXTURE_2D around them");
            begin_primitive_batch(mode == GL_POINTS ? render::Command::Kind::points : render::Command::Kind::lines);
            break;
        default: return fail(GlError::invalid_enum, "not a glBegin primitive mode");
    }
    reserve_vertex_storage();
    primitive_mode_ = mode;
    primitive_count_ = 0;
    return gl_ok;
}

// Consecutive glBegin/glEnd pairs from one call site under one state share
// a batch, so helper functions that draw one triangle (or line) each stay cheap.
void GlContext::begin_triangle_batch() {
    const std::uint32_t state = current_state_index();
    bool extend = false;
    if (!scene_.commands.empty() && scene_.commands.back().kind == render::Command::Kind::draw) {
        const render::DrawBatch& last = scene_.batches[scene_.commands.back().index];
        extend = last.state == state && last.source_line == line_ && last.source_column == column_ &&
                 last.first_index + last.index_count == scene_.indices.size();
    }
    if (!extend) {
        render::DrawBatch b;
        b.state = state;
        b.first_index = static_cast<std::uint32_t>(scene_.indices.size());
        b.source_line = line_;
        b.source_column = column_;
        scene_.batches.push_back(b);
        scene_.commands.push_back({render::Command::Kind::draw, static_cast<std::uint32_t>(scene_.batches.size() - 1)});
        vertex_cache_.clear();
    }
    batch_index_ = scene_.commands.back().index;
}

void GlContext::begin_primitive_batch(render::Command::Kind kind) {
    const bool lines = kind == render::Command::Kind::lines;
    std::vector<render::PrimitiveBatch>& batches = lines ? scene_.line_batches : scene_.point_batches;
    const std::size_t used = lines ? scene_.line_flags.size() : scene_.point_indices.size();
    const std::uint32_t state = current_state_index();
    bool extend = false;
    if (!scene_.commands.empty() && scene_.commands.back().kind == kind) {
        const render::PrimitiveBatch& last = batches[scene_.commands.back().index];
        extend = last.state == state && last.source_line == line_ && last.source_column == column_ &&
                 last.first + last.count == used;
    }
    if (!extend) {
        render::PrimitiveBatch b;
        b.state = state;
        b.first = static_cast<std::uint32_t>(used);
        b.source_line = line_;
        b.source_column = column_;
        batches.push_back(b);
        scene_.commands.push_back({kind, static_cast<std::uint32_t>(batches.size() - 1)});
        vertex_cache_.clear();
    }
    batch_index_ = scene_.commands.back().index;
}

void GlContext::emit_line(std::uint32_t a, std::uint32_t b, bool restarts_stipple) {
    scene_.line_indices.push_back(a);
    scene_.line_indices.push_back(b);
    scene_.line_flags.push_back(restarts_stipple ? render::line_restarts_stipple : 0);
    ++scene_.line_batches[batch_index_].count;
}

void GlContext::emit_point(std::uint32_t a) {
    scene_.point_indices.push_back(a);
    ++scene_.point_batches[batch_index_].count;
}

// Room for vertices is reserved in two steps, because arrays of 1 MB and more
// go to huge pages that the kernel zeroes whole on their first write: the
// first draw reserves 8k vertices, so a small scene touches only small pages,
// and a draw that finds an array more than half full (or a vertex or triangle
// that finds it full) reserves a million at once, which costs one copy of at
// most 8k entries instead of the repeated copies of doubling. Beyond a
// million the vectors grow as usual.
void GlContext::reserve_vertex_storage() {
    constexpr std::size_t first = std::size_t(1) << 13, second = std::size_t(1) << 20;
    render::VertexArrays& va = scene_.vertices;
    const auto half_full = [](const auto& v) { return v.size() > v.capacity() / 2; };
    std::size_t n = 0;
    if (va.position_eye.capacity() < first)
        n = first;
    else if (va.position_eye.capacity() < second &&
             (half_full(va.position_eye) || half_full(scene_.indices) || half_full(scene_.provoking)))
        n = second;
    if (n == 0) return;
    n = std::min(n, limits_.max_vertices);
    va.position_eye.reserve(n);
    va.normal_eye.reserve(n);
    va.color.reserve(n);
    if (textures_.store_texcoords) va.texcoord.reserve(n);
    scene_.indices.reserve(3 * n);
    scene_.provoking.reserve(n);
    scene_.edge_flags.reserve(n);
}

// GL 1.x section 2.10: glRect is exactly Begin(POLYGON), the four corners counterclockwise
// from (x1, y1) when x1 < x2 and y1 < y2, then End; inside Begin/End it is an error.
GlStatus GlContext::rect(float x1, float y1, float x2, float y2) {
    if (GlStatus s; compiled_only(s, ListOp::rect, x1, y1, x2, y2)) return s;
    ListQuiet quiet(lists_);
    if (inside_begin_end()) return fail(GlError::invalid_operation, "glRect inside glBegin/glEnd");
    if (GlStatus s = begin(GL_POLYGON); !s) return s;
    const float corners[4][2] = {{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}};
    for (const auto& c : corners)
        if (GlStatus s = vertex(c[0], c[1], 0.0f, 1.0f); !s) return s;
    return end();
}

GlStatus GlContext::end() {
    if (GlStatus s; compiled_only(s, ListOp::end)) return s;
    if (primitive_mode_ == no_primitive) return fail(GlError::invalid_operation, "glEnd without glBegin");
    if (primitive_mode_ == GL_QUADS) resplit_clipped_quads();
    if (primitive_mode_ == GL_POLYGON && primitive_count_ >= 3 && recent_edge_[(primitive_count_ - 1) & 3u])
        scene_.edge_flags.back() |= 2;  // the last triangle's (v_n-1, v0) edge closes the polygon
    // The loop's closing segment runs from the last vertex back to the first.
    if (primitive_mode_ == GL_LINE_LOOP && primitive_count_ >= 2)
        emit_line(recent_[(primitive_count_ - 1) & 3u], primitive_first_, false);
    primitive_mode_ = no_primitive;
    return gl_ok;
}

// llvmpipe splits quads along v0-v2 when it can rasterize the draw directly,
// but when any vertex of the glBegin/glEnd lies outside the near or far plane
// (or a user clip plane) the whole draw goes through Mesa's clipping pipeline,
// which splits along v1-v3: (v0 v1 v3) (v1 v2 v3), as do all glDrawElements
// quads (measured on llvmpipe). Match that (renderer engineer, for the
// conformance scenes prim_smooth, lighting_mix and clip_near).
void GlContext::resplit_clipped_quads() {
    const std::uint32_t quads = primitive_count_ / 4;
    if (quads == 0) return;
    const glm::mat4& clip_from_eye = state_.clip_from_eye;
    // The quads' triangles are the last 6 * quads indices: (v0 v1 v2) (v0 v2 v3).
    std::uint32_t* tri = scene_.indices.data() + scene_.indices.size() - 6 * static_cast<std::size_t>(quads);
    // Indexed draws of quads go through the draw module's decomposition whether clipped or not.
    bool clipped = indexed_draw_;
    for (std::size_t i = 0; i < 6 * static_cast<std::size_t>(quads) && !clipped; ++i) {
        const glm::vec4& e = scene_.vertices.position_eye[tri[i]];
        const glm::vec4 c = clip_from_eye * e;
        clipped = !(c.z >= -c.w && c.z <= c.w);
        // A vertex outside a user clip plane sends the draw through the clipper too.
        for (int p = 0; p < render::max_clip_planes && !clipped; ++p)
            clipped = (state_.clip_plane_mask >> p & 1u) && !(glm::dot(state_.clip_plane_eye[p], e) >= 0.0f);
    }
    if (!clipped) return;
    std::uint8_t* edges = scene_.edge_flags.data() + scene_.edge_flags.size() - 2 * static_cast<std::size_t>(quads);
    for (std::uint32_t q = 0; q < quads; ++q, tri += 6, edges += 2) {
        const std::uint32_t v0 = tri[0], v1 = tri[1], v2 = tri[2], v3 = tri[5];
        tri[0] = v0; tri[1] = v1; tri[2] = v3;
        tri[3] = v1; tri[4] = v2; tri[5] = v3;
        // The quad's edges 0-1, 1-2, 2-3, 3-0, now in (v0 v1 v3) and (v1 v2 v3).
        const std::uint8_t e01 = edges[0] & 1, e12 = (edges[0] >> 1) & 1, e23 = (edges[1] >> 1) & 1,
                           e30 = (edges[1] >> 2) & 1;
        edges[0] = static_cast<std::uint8_t>(e01 | e30 << 2);
        edges[1] = static_cast<std::uint8_t>(e12 | e23 << 1);
    }
    for (std::size_t t = scene_.provoking.size() - 2 * static_cast<std::size_t>(quads); t < scene_.provoking.size(); ++t)
        scene_.provoking[t] = scene_.indices[3 * t + 2];
}

// ---------------------------------------------------------------- matrices

std::vector<glm::mat4>& GlContext::current_stack() {
    if (matrix_mode_ == GL_PROJECTION) return projection_;
    if (matrix_mode_ == GL_TEXTURE) return texture_;
    return modelview_;
}

int GlContext::current_stack_limit() const {
    if (matrix_mode_ == GL_PROJECTION) return projection_stack_depth;
    if (matrix_mode_ == GL_TEXTURE) return texture_stack_depth;
    return modelview_stack_depth;
}

void GlContext::matrix_changed() {
    if (matrix_mode_ == GL_MODELVIEW) {
        normal_matrix_dirty_ = true;
        n_eye_valid_ = false;
    }
    else if (matrix_mode_ == GL_PROJECTION) {
        state_.clip_from_eye = projection_.back();
        state_changed();
    }
}

GlStatus GlContext::matrix_mode(GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::matrix_mode, mode)) return s;
    if (auto s = outside_begin_end("glMatrixMode"); !s) return s;
    if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
        return fail(GlError::invalid_enum, "glMatrixMode takes GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE");
    matrix_mode_ = mode;
    return gl_ok;
}

GlStatus GlContext::load_identity() {
    if (GlStatus s; compiled_only(s, ListOp::load_identity)) return s;
    ListQuiet quiet(lists_);
    return load_matrix(glm::mat4(1.0f));
}

GlStatus GlContext::push_matrix() {
    if (GlStatus s; compiled_only(s, ListOp::push_matrix)) return s;
    if (auto s = outside_begin_end("glPushMatrix"); !s) return s;
    auto& stack = current_stack();
    if (static_cast<int>(stack.size()) >= current_stack_limit())
        return fail(GlError::stack_overflow, "the matrix stack is full (modelview 32, projection 4, texture 10)");
    stack.push_back(stack.back());
    return gl_ok;
}

GlStatus GlContext::pop_matrix() {
    if (GlStatus s; compiled_only(s, ListOp::pop_matrix)) return s;
    if (auto s = outside_begin_end("glPopMatrix"); !s) return s;
    auto& stack = current_stack();
    if (stack.size() <= 1) return fail(GlError::stack_underflow, "glPopMatrix without a matching glPushMatrix");
    stack.pop_back();
    matrix_changed();
    return gl_ok;
}

GlStatus GlContext::load_matrix(const glm::mat4& m) {
    if (GlStatus s; compiled_only(s, ListOp::load_matrix, m)) return s;
    if (auto s = outside_begin_end("glLoadMatrix"); !s) return s;
    if (!all_finite(&m[0][0], 16)) return fail(GlError::invalid_value, non_finite_reason);
    current_stack().back() = m;
    matrix_changed();
    return gl_ok;
}

GlStatus GlContext::mult_matrix(const glm::mat4& m) {
    if (GlStatus s; compiled_only(s, ListOp::mult_matrix, m)) return s;
    if (auto s = outside_begin_end("glMultMatrix"); !s) return s;
    if (!all_finite(&m[0][0], 16)) return fail(GlError::invalid_value, non_finite_reason);
    glm::mat4& top = current_stack().back();
    top = top * m;
    matrix_changed();
    return gl_ok;
}

GlStatus GlContext::translate(float x, float y, float z) {
    if (GlStatus s; compiled_only(s, ListOp::translate, x, y, z)) return s;
    if (auto s = outside_begin_end("glTranslate"); !s) return s;
    float v[3] = {x, y, z};
    if (!all_finite(v, 3)) return fail(GlError::invalid_value, non_finite_reason);
    // Only the last column changes: m3 += m0 x + m1 y + m2 z (as Mesa's
    // _math_matrix_translate, which keeps the other columns bit-exact).
    glm::mat4& m = current_stack().back();
    m[3] = m[0] * x + m[1] * y + m[2] * z + m[3];
    matrix_changed();
    return gl_ok;
}

GlStatus GlContext::scale(float x, float y, float z) {
    if (GlStatus s; compiled_only(s, ListOp::scale, x, y, z)) return s;
    if (auto s = outside_begin_end("glScale"); !s) return s;
    float v[3] = {x, y, z};
    if (!all_finite(v, 3)) return fail(GlError::invalid_value, non_finite_reason);
    glm::mat4& m = current_stack().back();
    m[0] *= x;
    m[1] *= y;
    m[2] *= z;
    matrix_changed();
    return gl_ok;
}

GlStatus GlContext::rotate(float angle, float x, float y, float z) {
    if (GlStatus s; compiled_only(s, ListOp::rotate, angle, x, y, z)) return s;
    if (auto s = outside_begin_end("glRotate"); !s) return s;
    float v[4] = {angle, x, y, z};
    if (!all_finite(v, 4)) return fail(GlError::invalid_value, non_finite_reason);
    float mag = std::sqrt(x * x + y * y + z * z);
    // Mesa leaves the matrix unchanged for a (near) zero axis instead of dividing by it.
    if (mag <= 1.0e-4f) return gl_ok;
    x /= mag;
    y /= mag;
    z /= mag;
    float rad = static_cast<float>(static_cast<double>(angle) * (M_PI / 180.0));
    float s = std::sin(rad), c = std::cos(rad), one_c = 1.0f - c;
    // The rotation matrix of GL 1.x 2.10.2 (column-major).
    glm::mat4 r(1.0f);
    r[0][0] = x * x * one_c + c;
    r[0][1] = y * x * one_c + z * s;
    r[0][2] = x * z * one_c - y * s;
    r[1][0] = x * y * one_c - z * s;
    r[1][1] = y * y * one_c + c;
    r[1][2] = y * z * one_c + x * s;
    r[2][0] = x * z * one_c + y * s;
    r[2][1] = y * z * one_c - x * s;
    r[2][2] = z * z * one_c + c;
    glm::mat4& top = current_stack().back();
    top = top * r;
    matrix_changed();
    return gl_ok;
}

GlStatus GlContext::frustum(double l, double r, double b, double t, double n, double f) {
    if (GlStatus s; compiled_only(s, ListOp::frustum, l, r, b, t, n, f)) return s;
    ListQuiet quiet(lists_);
    if (auto s = outside_begin_end("glFrustum"); !s) return s;
    if (n <= 0 || f <= 0 || l == r || b == t || n == f)
        return fail(GlError::invalid_value, "glFrustum needs near > 0, far > 0, left != right, bottom != top, near != far");
    // Mesa builds the matrix in float from the float-converted arguments.
    float L = float(l), R = float(r), B = float(b), T = float(t), N = float(n), F = float(f);
    glm::mat4 m(0.0f);
    m[0][0] = 2 * N / (R - L);
    m[1][1] = 2 * N / (T - B);
    m[2][0] = (R + L) / (R - L);
    m[2][1] = (T + B) / (T - B);
    m[2][2] = -(F + N) / (F - N);
    m[2][3] = -1;
    m[3][2] = -(2 * F * N) / (F - N);
    return mult_matrix(m);
}

GlStatus GlContext::ortho(double l, double r, double b, double t, double n, double f) {
    if (GlStatus s; compiled_only(s, ListOp::ortho, l, r, b, t, n, f)) return s;
    ListQuiet quiet(lists_);
    if (auto s = outside_begin_end("glOrtho"); !s) return s;
    if (l == r || b == t || n == f)
        return fail(GlError::invalid_value, "glOrtho needs left != right, bottom != top, near != far");
    float L = float(l), R = float(r), B = float(b), T = float(t), N = float(n), F = float(f);
    glm::mat4 m(1.0f);
    m[0][0] = 2 / (R - L);
    m[1][1] = 2 / (T - B);
    m[2][2] = -2 / (F - N);
    m[3][0] = -(R + L) / (R - L);
    m[3][1] = -(T + B) / (T - B);
    m[3][2] = -(F + N) / (F - N);
    return mult_matrix(m);
}

// ---------------------------------------------------------------- framebuffer state

GlStatus GlContext::viewport(int x, int y, int width, int height) {
    if (GlStatus s; compiled_only(s, ListOp::viewport, x, y, width, height)) return s;
    if (auto s = outside_begin_end("glViewport"); !s) return s;
    if (width < 0 || height < 0) return fail(GlError::invalid_value, "glViewport width and height must be >= 0");
    // GL clamps to the implementation's maximum viewport size.
    width = std::min(width, limits_.max_image_dimension);
    height = std::min(height, limits_.max_image_dimension);
    state_.viewport = {x, y, width, height};
    viewport_explicit_ = true;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::set_window_size(int width, int height) {
    if (window_size_locked_) return gl_ok;
    if (width <= 0 || height <= 0 || width > limits_.max_image_dimension || height > limits_.max_image_dimension)
        return fail(GlError::invalid_value, "the window size must be between 1 and 16384 pixels on each side");
    scene_.width = width;
    scene_.height = height;
    if (!viewport_explicit_) {
        state_.viewport = {0, 0, width, height};
        state_changed();
    }
    return gl_ok;
}

GlStatus GlContext::clear_color(float r, float g, float b, float a) {
    if (GlStatus s; compiled_only(s, ListOp::clear_color, r, g, b, a)) return s;
    if (auto s = outside_begin_end("glClearColor"); !s) return s;
    float v[4] = {r, g, b, a};
    if (!all_finite(v, 4)) return fail(GlError::invalid_value, non_finite_reason);
    // GLclampf: clamped to [0, 1] when specified.
    for (int i = 0; i < 4; ++i) clear_color_[i] = std::clamp(v[i], 0.0f, 1.0f);
    return gl_ok;
}

GlStatus GlContext::clear_depth(double d) {
    if (GlStatus s; compiled_only(s, ListOp::clear_depth, d)) return s;
    if (auto s = outside_begin_end("glClearDepth"); !s) return s;
    if (!std::isfinite(d)) return fail(GlError::invalid_value, non_finite_reason);
    clear_depth_ = static_cast<float>(std::clamp(d, 0.0, 1.0));
    return gl_ok;
}

GlStatus GlContext::clear(std::uint32_t mask) {
    if (GlStatus s; compiled_only(s, ListOp::clear, mask)) return s;
    if (auto s = outside_begin_end("glClear"); !s) return s;
    constexpr std::uint32_t known = GL_COLOR_BUFFER_BIT_ | GL_DEPTH_BUFFER_BIT_ | GL_ACCUM_BUFFER_BIT_ | GL_STENCIL_BUFFER_BIT_;
    if (mask & ~known) return fail(GlError::invalid_value, "glClear takes GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT (| stencil, accum)");
    // A buffer the surface lacks is not cleared (GL 1.x section 4.2.3).
    const render::SurfaceBuffers& b = scene_.buffers;
    render::ClearOp op;
    op.color = (mask & GL_COLOR_BUFFER_BIT_) != 0;
    op.depth = (mask & GL_DEPTH_BUFFER_BIT_) != 0 && b.depth_bits > 0;
    op.stencil = (mask & GL_STENCIL_BUFFER_BIT_) != 0 && b.stencil_bits > 0;
    op.accum = (mask & GL_ACCUM_BUFFER_BIT_) != 0 && b.accum_bits > 0;
    op.clear_color = vec4_of(clear_color_);
    op.clear_depth = clear_depth_;
    op.clear_stencil = clear_stencil_;
    op.clear_accum = clear_accum_;
    op.scissor_test = state_.fragment.scissor_test;
    op.scissor_box = state_.fragment.scissor_box;
    op.color_mask = state_.fragment.color_mask;
    op.depth_write = state_.depth_write;
    op.stencil_write_mask = state_.fragment.stencil_write_mask;
    if (!op.color && !op.depth && !op.stencil && !op.accum) return gl_ok;
    scene_.clears.push_back(op);
    scene_.commands.push_back({render::Command::Kind::clear, static_cast<std::uint32_t>(scene_.clears.size() - 1)});
    return gl_ok;
}

bool compare_func_of(GLenum f, render::DepthFunc& out) {
    using D = render::DepthFunc;
    switch (f) {
        case GL_NEVER: out = D::never; return true;
        case GL_LESS: out = D::less; return true;
        case GL_EQUAL: out = D::equal; return true;
        case GL_LEQUAL: out = D::lequal; return true;
        case GL_GREATER: out = D::greater; return true;
        case GL_NOTEQUAL: out = D::notequal; return true;
        case GL_GEQUAL: out = D::gequal; return true;
        case GL_ALWAYS: out = D::always; return true;
        default: return false;
    }
}

GlStatus GlContext::depth_func(GLenum func) {
    if (GlStatus s; compiled_only(s, ListOp::depth_func, func)) return s;
    if (auto s = outside_begin_end("glDepthFunc"); !s) return s;
    if (!compare_func_of(func, state_.depth_func)) return fail(GlError::invalid_enum, "not a depth function (GL_NEVER ... GL_ALWAYS)");
    state_changed();
    return gl_ok;
}

GlStatus GlContext::depth_mask(bool on) {
    if (GlStatus s; compiled_only(s, ListOp::depth_mask, on)) return s;
    if (auto s = outside_begin_end("glDepthMask"); !s) return s;
    state_.depth_write = on;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::depth_range(double n, double f) {
    if (GlStatus s; compiled_only(s, ListOp::depth_range, n, f)) return s;
    if (auto s = outside_begin_end("glDepthRange"); !s) return s;
    if (!std::isfinite(n) || !std::isfinite(f)) return fail(GlError::invalid_value, non_finite_reason);
    state_.depth_near = static_cast<float>(std::clamp(n, 0.0, 1.0));
    state_.depth_far = static_cast<float>(std::clamp(f, 0.0, 1.0));
    state_changed();
    return gl_ok;
}

// GL 1.x sections 3.3 and 3.4: sizes are kept as set (glGet returns them);
// the rasterizers round and clamp them as llvmpipe does.
GlStatus GlContext::point_size(float size) {
    if (GlStatus s; compiled_only(s, ListOp::point_size, size)) return s;
    if (auto s = outside_begin_end("glPointSize"); !s) return s;
    if (!std::isfinite(size)) return fail(GlError::invalid_value, non_finite_reason);
    if (size <= 0) return fail(GlError::invalid_value, "glPointSize takes a size greater than 0");
    state_.point_size = size;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::line_width(float width) {
    if (GlStatus s; compiled_only(s, ListOp::line_width, width)) return s;
    if (auto s = outside_begin_end("glLineWidth"); !s) return s;
    if (!std::isfinite(width)) return fail(GlError::invalid_value, non_finite_reason);
    if (width <= 0) return fail(GlError::invalid_value, "glLineWidth takes a width greater than 0");
    state_.line_width = width;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::line_stipple(std::int32_t factor, std::uint16_t pattern) {
    if (GlStatus s; compiled_only(s, ListOp::line_stipple, factor, static_cast<std::uint32_t>(pattern))) return s;
    if (auto s = outside_begin_end("glLineStipple"); !s) return s;
    state_.line_stipple_factor = std::clamp(factor, 1, 256);
    state_.line_stipple_pattern = pattern;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::polygon_mode(GLenum face, GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::polygon_mode, face, mode)) return s;
    if (auto s = outside_begin_end("glPolygonMode"); !s) return s;
    render::PolygonMode m;
    switch (mode) {
        case GL_POINT: m = render::PolygonMode::point; break;
        case GL_LINE: m = render::PolygonMode::line; break;
        case GL_FILL: m = render::PolygonMode::fill; break;
        default: return fail(GlError::invalid_enum, "glPolygonMode takes GL_POINT, GL_LINE or GL_FILL");
    }
    if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
        return fail(GlError::invalid_enum, "glPolygonMode takes GL_FRONT, GL_BACK or GL_FRONT_AND_BACK");
    if (face != GL_BACK) state_.polygon_mode_front = m;
    if (face != GL_FRONT) state_.polygon_mode_back = m;
    state_changed();
    return gl_ok;
}

// Allowed between glBegin and glEnd: it is a vertex attribute.
GlStatus GlContext::edge_flag(bool on) {
    if (GlStatus s; compiled_only(s, ListOp::edge_flag, on)) return s;
    current_edge_flag_ = on;
    return gl_ok;
}

GlStatus GlContext::cull_face(GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::cull_face, mode)) return s;
    if (auto s = outside_begin_end("glCullFace"); !s) return s;
    switch (mode) {
        case GL_FRONT: state_.cull_mode = render::CullMode::front; break;
        case GL_BACK: state_.cull_mode = render::CullMode::back; break;
        case GL_FRONT_AND_BACK: state_.cull_mode = render::CullMode::front_and_back; break;
        default: return fail(GlError::invalid_enum, "glCullFace takes GL_FRONT, GL_BACK or GL_FRONT_AND_BACK");
    }
    state_changed();
    return gl_ok;
}

GlStatus GlContext::front_face(GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::front_face, mode)) return s;
    if (auto s = outside_begin_end("glFrontFace"); !s) return s;
    if (mode == GL_CCW) state_.front_face = render::FrontFace::ccw;
    else if (mode == GL_CW) state_.front_face = render::FrontFace::cw;
    else return fail(GlError::invalid_enum, "glFrontFace takes GL_CCW or GL_CW");
    state_changed();
    return gl_ok;
}

// ---------------------------------------------------------------- queries

GlStatus GlContext::get_floats(GLenum pname, float* out, int& count) const {
    auto put = [&](std::initializer_list<float> v) {
        count = 0;
        for (float f : v) out[count++] = f;
    };
    auto put_matrix = [&](const glm::mat4& m) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) out[c * 4 + r] = m[c][r];
        count = 16;
    };
    auto depth_func_enum = [&]() -> GLenum {
        static constexpr GLenum e[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
        return e[static_cast<int>(state_.depth_func)];
    };
    const auto& vp = state_.viewport;
    switch (pname) {
        case GL_MODELVIEW_MATRIX: put_matrix(modelview_.back()); break;
        case GL_PROJECTION_MATRIX: put_matrix(projection_.back()); break;
        case GL_TEXTURE_MATRIX: put_matrix(texture_.back()); break;
        case GL_MODELVIEW_STACK_DEPTH: put({float(modelview_.size())}); break;
        case GL_PROJECTION_STACK_DEPTH: put({float(projection_.size())}); break;
        case GL_MAX_MODELVIEW_STACK_DEPTH: put({float(modelview_stack_depth)}); break;
        case GL_MAX_PROJECTION_STACK_DEPTH: put({float(projection_stack_depth)}); break;
        case GL_MAX_LIGHTS: put({float(render::max_lights)}); break;
        case GL_MATRIX_MODE: put({float(matrix_mode_)}); break;
        case GL_CURRENT_COLOR: put({current_color_.r, current_color_.g, current_color_.b, current_color_.a}); break;
        case GL_CURRENT_NORMAL: put({current_normal_.x, current_normal_.y, current_normal_.z}); break;
        case GL_VIEWPORT: put({float(vp.x), float(vp.y), float(vp.width), float(vp.height)}); break;
        case GL_MAX_VIEWPORT_DIMS: put({float(limits_.max_image_dimension), float(limits_.max_image_dimension)}); break;
        case GL_DEPTH_RANGE: put({state_.depth_near, state_.depth_far}); break;
        case GL_POINT_SIZE: put({state_.point_size}); break;
        case GL_LINE_WIDTH: put({state_.line_width}); break;
        case GL_POLYGON_MODE: {
            const auto mode_enum = [](render::PolygonMode m) {
                return float(m == render::PolygonMode::point ? GL_POINT : m == render::PolygonMode::line ? GL_LINE : GL_FILL);
            };
            put({mode_enum(state_.polygon_mode_front), mode_enum(state_.polygon_mode_back)});
            break;
        }
        case GL_EDGE_FLAG: put({current_edge_flag_ ? 1.0f : 0.0f}); break;
        case GL_LINE_STIPPLE_PATTERN: put({float(state_.line_stipple_pattern)}); break;
        case GL_LINE_STIPPLE_REPEAT: put({float(state_.line_stipple_factor)}); break;
        case GL_COLOR_CLEAR_VALUE: put({clear_color_[0], clear_color_[1], clear_color_[2], clear_color_[3]}); break;
        case GL_DEPTH_CLEAR_VALUE: put({clear_depth_}); break;
        case GL_DEPTH_FUNC: put({float(depth_func_enum())}); break;
        case GL_DEPTH_WRITEMASK: put({state_.depth_write ? 1.0f : 0.0f}); break;
        case GL_SHADE_MODEL:
            put({float(state_.shade_model == render::ShadeModel::flat     ? GL_FLAT
                       : state_.shade_model == render::ShadeModel::smooth ? GL_SMOOTH
                                                                          : GL_PHONG_WIN)});
            break;
        case GL_CULL_FACE_MODE:
            put({float(state_.cull_mode == render::CullMode::front  ? GL_FRONT
                       : state_.cull_mode == render::CullMode::back ? GL_BACK
                                                                    : GL_FRONT_AND_BACK)});
            break;
        case GL_FRONT_FACE: put({float(state_.front_face == render::FrontFace::ccw ? GL_CCW : GL_CW)}); break;
        case GL_LIGHT_MODEL_AMBIENT: {
            const glm::vec4& a = state_.light_model.ambient;
            put({a.r, a.g, a.b, a.a});
            break;
        }
        case GL_LIGHT_MODEL_LOCAL_VIEWER: put({state_.light_model.local_viewer ? 1.0f : 0.0f}); break;
        case GL_LIGHT_MODEL_TWO_SIDE: put({state_.light_model.two_side ? 1.0f : 0.0f}); break;
        case GL_LIGHT_MODEL_COLOR_CONTROL:
            put({float(state_.light_model.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR)});
            break;
        case GL_COLOR_MATERIAL_FACE: put({float(color_material_face_)}); break;
        case GL_COLOR_MATERIAL_PARAMETER: put({float(color_material_mode_)}); break;
        case GL_MAX_CLIP_PLANES: put({float(render::max_clip_planes)}); break;
        case GL_MAX_EVAL_ORDER: put({float(max_eval_order)}); break;
        case GL_MAP1_GRID_DOMAIN: put({eval_.grids.u1, eval_.grids.u2}); break;
        case GL_MAP1_GRID_SEGMENTS: put({float(eval_.grids.un)}); break;
        case GL_MAP2_GRID_DOMAIN: put({eval_.grids.u21, eval_.grids.u22, eval_.grids.v21, eval_.grids.v22}); break;
        case GL_MAP2_GRID_SEGMENTS: put({float(eval_.grids.un2), float(eval_.grids.vn2)}); break;
        case GL_VERTEX_ARRAY_SIZE: put({float(arrays_.vertex.size)}); break;
        case GL_VERTEX_ARRAY_TYPE: put({float(arrays_.vertex.type)}); break;
        case GL_VERTEX_ARRAY_STRIDE: put({float(arrays_.vertex.stride)}); break;
        case GL_NORMAL_ARRAY_TYPE: put({float(arrays_.normal.type)}); break;
        case GL_NORMAL_ARRAY_STRIDE: put({float(arrays_.normal.stride)}); break;
        case GL_COLOR_ARRAY_SIZE: put({float(arrays_.color.size)}); break;
        case GL_COLOR_ARRAY_TYPE: put({float(arrays_.color.type)}); break;
        case GL_COLOR_ARRAY_STRIDE: put({float(arrays_.color.stride)}); break;
        case GL_INDEX_ARRAY_TYPE: put({float(arrays_.index.type)}); break;
        case GL_INDEX_ARRAY_STRIDE: put({float(arrays_.index.stride)}); break;
        case GL_TEXTURE_COORD_ARRAY_SIZE: put({float(arrays_.texcoord.size)}); break;
        case GL_TEXTURE_COORD_ARRAY_TYPE: put({float(arrays_.texcoord.type)}); break;
        case GL_TEXTURE_COORD_ARRAY_STRIDE: put({float(arrays_.texcoord.stride)}); break;
        case GL_EDGE_FLAG_ARRAY_STRIDE: put({float(arrays_.edge_flag.stride)}); break;
        default: {
            if (lists_.get(pname, out, count)) break;
            if (get_texture_state(pname, out, count)) break;
            if (get_attrib_stack(pname, out, count)) break;
            if (get_fragment(pname, out, count)) break;
            // Every capability is also a glGet name.
            bool on = false;
            if (is_enabled(pname, on)) {
                put({on ? 1.0f : 0.0f});
                break;
            }
            return fail(GlError::invalid_enum, "glim does not know this glGet name");
        }
    }
    return gl_ok;
}

GlStatus GlContext::finish_scene() {
    ListQuiet quiet(lists_);  // a list left open at the end records nothing more
    if (primitive_mode_ != no_primitive) return fail(GlError::invalid_operation, "the script ended inside glBegin/glEnd (missing glEnd)");
    return end_normal_group();
}

}  // namespace glim::gl
