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
    float material[2][5][16] = {};  // face, parameter

    static constexpr GLenum faces[2] = {GL_FRONT, GL_BACK};
    static constexpr GLenum params[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS};

    void save(const gl::GlContext& gl) {
        int n = 0;
        gl.get_floats(GL_MATRIX_MODE, matrix_mode, n);
        gl.get_floats(GL_CURRENT_NORMAL, normal, n);
        for (int f = 0; f < 2; ++f)
            for (int p = 0; p < 5; ++p) gl.get_material(faces[f], params[p], material[f][p], n);
    }
    gl::GlStatus restore_material(gl::GlContext& gl) const {
        for (int f = 0; f < 2; ++f)
            for (int p = 0; p < 5; ++p)
                if (gl::GlStatus s = gl.material(faces[f], params[p], material[f][p], p == 4 ? 1 : 4); !s) return s;
        return gl::gl_ok;
    }
    gl::GlStatus restore(gl::GlContext& gl, bool materials) const {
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

/// `mirrored`: the instance's transform has a negative determinant, so by glTF's
/// rule its triangles wind clockwise and the normals computed from their
/// winding point inwards; they are turned around. (The winding itself needs no
/// change: the mirror makes it counter-clockwise on screen again.)
gl::GlStatus draw_primitive(gl::GlContext& gl, const Primitive& p, const std::vector<glm::vec3>& corner_normals, bool mirrored) {
    if (gl::GlStatus s = gl.begin(GL_TRIANGLES); !s) return s;
    const float computed_sign = mirrored ? -1.0f : 1.0f;
    for (std::size_t c = 0; c < p.triangles.size(); ++c) {
        const std::uint32_t v = p.triangles[c];
        const glm::vec3 n = p.normals.empty() ? computed_sign * corner_normals[c] : p.normals[v];
        const glm::vec3& x = p.positions[v];
        if (gl::GlStatus s = gl.normal(n.x, n.y, n.z); !s) return s;
        if (gl::GlStatus s = gl.vertex(x.x, x.y, x.z, 1.0f); !s) {
            (void)gl.end();
            return s;
        }
    }
    return gl.end();
}

gl::GlStatus draw_instances(gl::GlContext& gl, const Model& model, bool materials, const SavedState& saved) {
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
            if (status) status = draw_primitive(gl, p, computed[inst.mesh][k], mirrored);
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
    gl::GlStatus drawn = draw_instances(gl, model, materials, saved);
    gl::GlStatus restored = saved.restore(gl, materials);
    return drawn ? restored : drawn;
}

}  // namespace glim::gltf
