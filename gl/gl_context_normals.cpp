// GlContext's glimVertexNormals groups: the triangles of a group are collected
// as they are drawn (they are the Scene's indices from the group's first one),
// and its end replaces their eye-space normals by computed vertex normals.
#include <cmath>

#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

/// The point a homogeneous eye position stands for; w == 0 (a point at
/// infinity) keeps its direction, which only matters for degenerate input.
glm::vec3 affine(const glm::vec4& p) {
    if (p.w != 0.0f && std::isfinite(p.w)) return glm::vec3(p) / p.w;
    return glm::vec3(p);
}

bool same_normal(const glm::vec3& a, const glm::vec3& b) {
    return std::fabs(a.x - b.x) <= 1e-6f && std::fabs(a.y - b.y) <= 1e-6f && std::fabs(a.z - b.z) <= 1e-6f;
}

}  // namespace

GlStatus GlContext::begin_normal_group(geometry::NormalWeight weight) {
    if (GlStatus s; compiled_only(s, ListOp::normal_group_begin, static_cast<std::uint32_t>(weight))) return s;
    ListQuiet quiet(lists_);
    if (inside_begin_end())
        return GlStatus{GlError::invalid_operation, "glimVertexNormals inside glBegin/glEnd"};
    if (GlStatus s = end_normal_group(); !s) return s;
    normal_options_.weight = weight;
    normal_group_open_ = true;
    normal_group_first_vertex_ = static_cast<std::uint32_t>(scene_.vertices.size());
    normal_group_first_index_ = static_cast<std::uint32_t>(scene_.indices.size());
    return gl_ok;
}

GlStatus GlContext::set_crease_angle(float degrees) {
    if (GlStatus s; compiled_only(s, ListOp::crease_angle, degrees)) return s;
    if (inside_begin_end()) return GlStatus{GlError::invalid_operation, "glimCreaseAngle inside glBegin/glEnd"};
    if (!std::isfinite(degrees) || degrees < 0 || degrees > 180)
        return GlStatus{GlError::invalid_value, "the crease angle must be in [0, 180] degrees"};
    normal_options_.crease_angle_degrees = degrees;
    return gl_ok;
}

GlStatus GlContext::end_normal_group() {
    if (GlStatus s; compiled_only(s, ListOp::normal_group_end)) return s;
    if (!normal_group_open_) return gl_ok;
    if (inside_begin_end()) return GlStatus{GlError::invalid_operation, "glimVertexNormals inside glBegin/glEnd"};
    normal_group_open_ = false;

    render::VertexArrays& va = scene_.vertices;
    const std::uint32_t v0 = normal_group_first_vertex_;
    const std::size_t vertex_count = va.size() - v0;
    std::vector<glm::vec3> positions(vertex_count);
    for (std::size_t i = 0; i < vertex_count; ++i) positions[i] = affine(va.position_eye[v0 + i]);

    // Every index drawn inside the group refers to a vertex drawn inside it.
    std::vector<std::uint32_t> local(scene_.indices.begin() + normal_group_first_index_, scene_.indices.end());
    for (std::uint32_t& i : local) i -= v0;
    const std::vector<glm::vec3> corner = geometry::compute_corner_normals(positions, local, normal_options_);

    // The first corner of a vertex sets its normal; a corner that needs another
    // normal (across a crease) gets its own copy of the vertex.
    std::vector<bool> assigned(vertex_count, false);
    for (std::size_t c = 0; c < local.size(); ++c) {
        const std::uint32_t v = local[c];
        if (v >= vertex_count) continue;  // cannot happen: groups never start inside glBegin
        if (!assigned[v]) {
            va.normal_eye[v0 + v] = corner[c];
            assigned[v] = true;
        } else if (!same_normal(va.normal_eye[v0 + v], corner[c])) {
            va.position_eye.push_back(va.position_eye[v0 + v]);
            va.color.push_back(va.color[v0 + v]);
            va.normal_eye.push_back(corner[c]);
            if (textures_.store_texcoords) va.texcoord.push_back(va.texcoord[v0 + v]);
            scene_.indices[normal_group_first_index_ + c] = static_cast<std::uint32_t>(va.size() - 1);
        }
    }
    return gl_ok;
}

}  // namespace glim::gl
