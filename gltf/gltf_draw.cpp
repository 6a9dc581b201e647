#include "gltf/gltf_draw.hpp"

#include <glm/matrix.hpp>

#include "gltf/gltf_materials.hpp"
#include "gl/gl_constants.hpp"
#include "geometry/vertex_normals.hpp"

namespace glim::gltf {

using gl::GlContext;
using gl::GlStatus;
using namespace gl;

namespace {

/// The GL state draw_model changes, read at the start and put back at the end.
struct SavedState {
    float matrix_mode[16] = {};
    float normal[16] = {};
    float color[16] = {};
    float material[2][5][16] = {};  // face, parameter
    bool lighting = false, color_material = false;
    float color_material_face[16] = {}, color_material_mode[16] = {};

    static constexpr GLenum faces[2] = {GL_FRONT, GL_BACK};
    static constexpr GLenum params[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};

    void save(const gl::GlContext& gl) {
        int n = 0;
        gl.get_floats(GL_MATRIX_MODE, matrix_mode, n);
        gl.get_floats(GL_CURRENT_NORMAL, normal, n);
        gl.get_floats(GL_CURRENT_COLOR, color, n);
        gl.get_floats(GL_COLOR_MATERIAL_FACE, color_material_face, n);
        gl.get_floats(GL_COLOR_MATERIAL_PARAMETER, color_material_mode, n);
        gl.is_enabled(GL_LIGHTING, lighting);
        gl.is_enabled(GL_COLOR_MATERIAL, color_material);
        for (int f = 0; f < 2; ++f)
            for (int p = 0; p < 5; ++p) gl.get_material(faces[f], params[p], material[f][p], n);
    }
    gl::GlStatus restore_material(gl::GlContext& gl) const {
        for (int f = 0; f < 2; ++f)
            for (int p = 0; p < 5; ++p)
                if (gl::GlStatus s = gl.material(faces[f], params[p], material[f][p], p == 4 ? 1 : 4); !s) return s;
        return gl::gl_ok;
    }
    /// Vertex colours and unlit materials change the colour state: put back in
    /// the order that leaves a tracking glColorMaterial as it was.
    gl::GlStatus restore_color(gl::GlContext& gl) const {
        if (gl::GlStatus s = gl.color_material(static_cast<GLenum>(color_material_face[0]),
                                               static_cast<GLenum>(color_material_mode[0]));
            !s)
            return s;
        if (gl::GlStatus s = gl.enable(GL_COLOR_MATERIAL, color_material); !s) return s;
        if (gl::GlStatus s = gl.color(color[0], color[1], color[2], color[3]); !s) return s;
        return gl.enable(GL_LIGHTING, lighting);
    }
    gl::GlStatus restore(gl::GlContext& gl, bool materials, bool colors) const {
        if (colors)
            if (gl::GlStatus s = restore_color(gl); !s) return s;
        if (materials)
            if (gl::GlStatus s = restore_material(gl); !s) return s;
        if (gl::GlStatus s = gl.normal(normal[0], normal[1], normal[2]); !s) return s;
        return gl.matrix_mode(static_cast<GLenum>(matrix_mode[0]));
    }
};

gl::GlStatus set_material(gl::GlContext& gl, const render::Material& m) {
    const float* colors[4] = {&m.ambient.x, &m.diffuse.x, &m.specular.x, &m.emission.x};
    const GLenum params[4] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION};
    for (int i = 0; i < 4; ++i)
        if (gl::GlStatus s = gl.material(GL_FRONT_AND_BACK, params[i], colors[i], 4); !s) return s;
    return gl.material(GL_FRONT_AND_BACK, GL_SHININESS, &m.shininess, 1);
}

/// How a primitive's colour reaches GL: with the file's materials, COLOR_0
/// times the base colour tracks the ambient and diffuse (glColorMaterial), as
/// glTF multiplies them; an unlit material is drawn with lighting off in that
/// colour. Without the file's materials COLOR_0 is the current colour alone.
struct ColorPlan {
    bool per_vertex = false;      // glColor at each vertex
    glm::vec4 tint{1, 1, 1, 1};   // multiplies COLOR_0, or is the colour
    bool set_once = false;        // one glColor before glBegin
};

gl::GlStatus prepare_color(gl::GlContext& gl, const Model& model, const Primitive& p, bool materials,
                           const SavedState& saved, ColorPlan& plan) {
    plan = ColorPlan{};
    plan.per_vertex = !p.colors.empty();
    if (!materials) return gl_ok;
    const PbrMaterial* mat = p.material >= 0 ? &model.materials[static_cast<std::size_t>(p.material)] : nullptr;
    const bool unlit = mat && mat->unlit;
    if (mat) plan.tint = mat->gl ? mat->gl->diffuse : mat->base_color;
    plan.set_once = !plan.per_vertex && unlit;
    const bool lighting = saved.lighting && !unlit;
    if (gl::GlStatus s = gl.enable(GL_LIGHTING, lighting); !s) return s;
    const bool track = plan.per_vertex && lighting;
    if (track)
        if (gl::GlStatus s = gl.color_material(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE); !s) return s;
    return gl.enable(GL_COLOR_MATERIAL, track || (saved.color_material && !plan.per_vertex && !unlit));
}

/// `mirrored`: the instance's transform has a negative determinant, so by glTF's
/// rule its triangles wind clockwise and the normals computed from their
/// winding point inwards; they are turned around. (The winding itself needs no
/// change: the mirror makes it counter-clockwise on screen again.)
gl::GlStatus draw_primitive(gl::GlContext& gl, const Primitive& p, const std::vector<glm::vec3>& corner_normals,
                            bool mirrored, const ColorPlan& plan) {
    if (plan.set_once)
        if (gl::GlStatus s = gl.color(plan.tint.r, plan.tint.g, plan.tint.b, plan.tint.a); !s) return s;
    if (gl::GlStatus s = gl.begin(GL_TRIANGLES); !s) return s;
    const float computed_sign = mirrored ? -1.0f : 1.0f;
    for (std::size_t c = 0; c < p.triangles.size(); ++c) {
        const std::uint32_t v = p.triangles[c];
        const glm::vec3 n = p.normals.empty() ? computed_sign * corner_normals[c] : p.normals[v];
        const glm::vec3& x = p.positions[v];
        gl::GlStatus s = gl.normal(n.x, n.y, n.z);
        if (s && plan.per_vertex) {
            const glm::vec4 col = plan.tint * p.colors[v];
            s = gl.color(col.r, col.g, col.b, col.a);
        }
        if (s) s = gl.vertex(x.x, x.y, x.z, 1.0f);
        if (!s) {
            (void)gl.end();
            return s;
        }
    }
    return gl.end();
}

/// Whether drawing `model` changes the colour state (see ColorPlan).
bool changes_color(const Model& model, bool materials) {
    for (const Mesh& mesh : model.meshes)
        for (const Primitive& p : mesh.primitives)
            if (!p.colors.empty() || (materials && p.material >= 0 && model.materials[p.material].unlit)) return true;
    return false;
}

gl::GlStatus draw_instances(gl::GlContext& gl, const Model& model, bool materials, bool colors,
                            const SavedState& saved) {
    // Normals of primitives without them: once per primitive, shared by its instances.
    geometry::VertexNormalOptions options;
    options.weight = geometry::NormalWeight::area;
    options.crease_angle_degrees = gl.normal_options().crease_angle_degrees;
    std::vector<std::vector<std::vector<glm::vec3>>> computed(model.meshes.size());
    for (std::size_t m = 0; m < model.meshes.size(); ++m)
        for (const Primitive& p : model.meshes[m].primitives)
            computed[m].push_back(p.normals.empty() ? geometry::compute_corner_normals(p.positions, p.triangles, options)
                                                    : std::vector<glm::vec3>{});

    if (gl::GlStatus s = gl.matrix_mode(GL_MODELVIEW); !s) return s;
    for (const Instance& inst : model.instances) {
        if (gl::GlStatus s = gl.push_matrix(); !s) return s;
        gl::GlStatus status = gl.mult_matrix(inst.scene_from_mesh);
        const bool mirrored = glm::determinant(glm::mat3(inst.scene_from_mesh)) < 0;
        const Mesh& mesh = model.meshes[inst.mesh];
        for (std::size_t k = 0; status && k < mesh.primitives.size(); ++k) {
            const Primitive& p = mesh.primitives[k];
            if (materials)
                status = p.material >= 0 ? set_material(gl, gl_material_from_gltf(model.materials[p.material]))
                                         : saved.restore_material(gl);
            ColorPlan plan;
            if (status && colors) status = prepare_color(gl, model, p, materials, saved, plan);
            if (status) status = draw_primitive(gl, p, computed[inst.mesh][k], mirrored, plan);
        }
        gl::GlStatus popped = gl.pop_matrix();
        if (!status) return status;
        if (!popped) return popped;
    }
    return gl::gl_ok;
}

}  // namespace

gl::GlStatus draw_model(gl::GlContext& gl, const Model& model, bool materials) {
    if (gl.inside_begin_end())
        return gl::GlStatus{gl::GlError::invalid_operation, "glimDrawGLTF inside glBegin/glEnd"};
    SavedState saved;
    saved.save(gl);
    const bool colors = changes_color(model, materials);
    gl::GlStatus drawn = draw_instances(gl, model, materials, colors, saved);
    gl::GlStatus restored = saved.restore(gl, materials, colors);
    return drawn ? restored : drawn;
}

}  // namespace glim::gltf
