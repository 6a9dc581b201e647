// GlContext's user clip planes (GL 1.x section 2.11). glClipPlane stores the plane in
// eye space, multiplied by the inverse of the modelview current at the call, as Mesa
// does (main/clip.c); the renderer carries it on to clip space with the projection of
// each batch (renderer/clip.hpp user_clip_planes) and clips there.
#include <cmath>

#include <glm/matrix.hpp>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

int plane_number(GLenum plane) {
    if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + render::max_clip_planes) return -1;
    return static_cast<int>(plane - GL_CLIP_PLANE0);
}

}  // namespace

GlStatus GlContext::clip_plane(GLenum plane, const double* equation) {
    if (GlStatus s; compiled_only(s, ListOp::clip_plane, plane, equation[0], equation[1], equation[2], equation[3]))
        return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, "not allowed between glBegin and glEnd");
    const int p = plane_number(plane);
    if (p < 0) return fail(GlError::invalid_enum, "glClipPlane takes GL_CLIP_PLANE0 ... GL_CLIP_PLANE5");
    float e[4];
    for (int i = 0; i < 4; ++i) {
        e[i] = static_cast<float>(equation[i]);
        if (!std::isfinite(e[i])) return fail(GlError::invalid_value, "glim rejects NaN and infinite values in GL calls");
    }
    // The plane as a row vector times the inverse modelview, summed in index order.
    const glm::mat4 inv = glm::inverse(eye_from_object());
    glm::vec4 eye;
    for (int c = 0; c < 4; ++c) eye[c] = e[0] * inv[c][0] + e[1] * inv[c][1] + e[2] * inv[c][2] + e[3] * inv[c][3];
    for (int c = 0; c < 4; ++c)
        if (!std::isfinite(eye[c])) eye = glm::vec4(0.0f);  // singular modelview: Mesa's inverse is then 0 too
    state_.clip_plane_eye[p] = eye;
    state_changed();
    return gl_ok;
}

GlStatus GlContext::get_clip_plane(GLenum plane, double* out) const {
    const int p = plane_number(plane);
    if (p < 0) return fail(GlError::invalid_enum, "glGetClipPlane takes GL_CLIP_PLANE0 ... GL_CLIP_PLANE5");
    for (int i = 0; i < 4; ++i) out[i] = static_cast<double>(state_.clip_plane_eye[p][i]);
    return gl_ok;
}

}  // namespace glim::gl
