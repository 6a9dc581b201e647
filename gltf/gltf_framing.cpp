#include "gltf/gltf_framing.hpp"

#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>

#include "gl/gl_constants.hpp"

namespace glim::gltf {

using namespace gl;

std::optional<Bounds> model_bounds(const Model& model) {
    std::optional<Bounds> box;
    for (const Instance& inst : model.instances)
        for (const Primitive& p : model.meshes[inst.mesh].primitives)
            for (std::uint32_t v : p.triangles) {
                const glm::vec4 x = inst.scene_from_mesh * glm::vec4(p.positions[v], 1.0f);
                const glm::vec3 at(x);
                if (!box) box = Bounds{at, at};
                box->min = glm::min(box->min, at);
                box->max = glm::max(box->max, at);
            }
    return box;
}

namespace {

/// glTF 2.0's projection matrices (its "Projection Matrices" section), which
/// are gluPerspective's and glOrtho's for a centred volume.
glm::mat4 projection_of(const Camera& c, float aspect) {
    glm::mat4 p(0.0f);
    if (c.perspective) {
        const float f = 1.0f / std::tan(0.5f * c.yfov);
        p[0][0] = f / aspect;
        p[1][1] = f;
        p[2][3] = -1.0f;
        if (c.zfar > 0) {
            p[2][2] = (c.zfar + c.znear) / (c.znear - c.zfar);
            p[3][2] = 2.0f * c.zfar * c.znear / (c.znear - c.zfar);
        } else {  // infinite far plane
            p[2][2] = -1.0f;
            p[3][2] = -2.0f * c.znear;
        }
        return p;
    }
    p[0][0] = 1.0f / c.xmag;
    p[1][1] = 1.0f / c.ymag;
    p[2][2] = 2.0f / (c.znear - c.zfar);
    p[3][2] = (c.zfar + c.znear) / (c.znear - c.zfar);
    p[3][3] = 1.0f;
    return p;
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

/// GL's spot exponent whose cos^e halves at the angle where glTF's falloff halves.
float spot_exponent(float inner, float outer) {
    const double co = std::cos(static_cast<double>(outer)), ci = std::cos(static_cast<double>(inner));
    const double cos_half = co + std::sqrt(0.5) * (ci - co);
    if (!(cos_half < 1.0 - 1e-9)) return 128.0f;
    if (!(cos_half > 0.0)) return 0.0f;
    const double e = std::log(0.5) / std::log(cos_half);
    return static_cast<float>(std::clamp(e, 0.0, 128.0));
}

}  // namespace

std::optional<CameraMatrices> camera_matrices(const Model& model, int index, float viewport_aspect,
                                              std::string& error) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.cameras.size()) {
        error = "camera " + std::to_string(index) + " does not exist: the file has " +
                std::to_string(model.cameras.size()) + (model.cameras.size() == 1 ? " camera" : " cameras");
        return std::nullopt;
    }
    const Camera& c = model.cameras[static_cast<std::size_t>(index)];
    if (!c.scene_from_camera) {
        error = "cameras[" + std::to_string(index) + "] is placed by no node of the scene, so it has no view";
        return std::nullopt;
    }
    const float aspect = c.aspect > 0 ? c.aspect : viewport_aspect;
    if (!(aspect > 0 && std::isfinite(aspect))) {
        error = "cameras[" + std::to_string(index) + "] has no aspectRatio and the viewport is empty";
        return std::nullopt;
    }
    CameraMatrices out;
    if (c.clip_from_scene) {  // glim's own export: the script's projection, exactly
        out.clip_from_eye = *c.clip_from_scene;
        out.eye_from_scene = glm::mat4(1.0f);
        return out;
    }
    out.clip_from_eye = projection_of(c, aspect);
    const float det = glm::determinant(*c.scene_from_camera);
    out.eye_from_scene = glm::inverse(*c.scene_from_camera);
    if (!(std::fabs(det) > 1e-12f) || !finite(out.eye_from_scene) || !finite(out.clip_from_eye)) {
        error = "cameras[" + std::to_string(index) + "]'s node transform cannot be inverted into a view";
        return std::nullopt;
    }
    return out;
}

render::Light gl_light_from_gltf(const PunctualLight& l) {
    render::Light g;
    g.enabled = true;
    // glTF viewers light a diffuse surface with albedo * E / pi (E in lux, or
    // candela / d^2); GL with diffuse * diffuse_light: so GL's light is E / pi.
    const glm::vec4 color(l.color * (l.intensity / 3.14159265358979f), 1.0f);
    g.ambient = glm::vec4(0, 0, 0, 1);
    g.diffuse = g.specular = color;
    if (l.kind == PunctualLight::Kind::directional) {
        g.position_eye = glm::vec4(0, 0, 1, 0);
    } else {
        g.position_eye = glm::vec4(0, 0, 0, 1);
        g.constant_attenuation = 0;
        g.linear_attenuation = 0;
        g.quadratic_attenuation = 1;
        if (l.kind == PunctualLight::Kind::spot) {
            g.spot_direction_eye = glm::vec3(0, 0, -1);
            g.spot_cutoff = std::min(90.0f, l.outer_cone * (180.0f / 3.14159265f));
            g.spot_exponent = spot_exponent(l.inner_cone, l.outer_cone);
        }
    }
    if (l.gl) {
        g.ambient = l.gl->ambient;
        g.diffuse = l.gl->diffuse;
        g.specular = l.gl->specular;
        g.constant_attenuation = l.gl->constant_attenuation;
        g.linear_attenuation = l.gl->linear_attenuation;
        g.quadratic_attenuation = l.gl->quadratic_attenuation;
        if (l.kind == PunctualLight::Kind::spot) {
            g.spot_cutoff = l.gl->spot_cutoff;
            g.spot_exponent = l.gl->spot_exponent;
        }
    }
    return g;
}

namespace {

GlStatus set_light(GlContext& gl, GLenum id, const render::Light& l) {
    struct Param {
        GLenum pname;
        const float* v;
        int n;
    };
    const Param params[] = {
        {GL_AMBIENT, &l.ambient.x, 4},
        {GL_DIFFUSE, &l.diffuse.x, 4},
        {GL_SPECULAR, &l.specular.x, 4},
        {GL_POSITION, &l.position_eye.x, 4},
        {GL_SPOT_DIRECTION, &l.spot_direction_eye.x, 3},
        {GL_SPOT_EXPONENT, &l.spot_exponent, 1},
        {GL_SPOT_CUTOFF, &l.spot_cutoff, 1},
        {GL_CONSTANT_ATTENUATION, &l.constant_attenuation, 1},
        {GL_LINEAR_ATTENUATION, &l.linear_attenuation, 1},
        {GL_QUADRATIC_ATTENUATION, &l.quadratic_attenuation, 1},
    };
    for (const Param& p : params)
        if (GlStatus s = gl.light(id, p.pname, p.v, p.n); !s) return s;
    return gl.enable(id, true);
}

}  // namespace

GlStatus apply_lights(GlContext& gl, const Model& model, std::size_t& applied) {
    applied = 0;
    if (model.lights.empty()) return gl_ok;
    float mode[16] = {};
    int n = 0;
    if (GlStatus s = gl.get_floats(GL_MATRIX_MODE, mode, n); !s) return s;
    if (GlStatus s = gl.matrix_mode(GL_MODELVIEW); !s) return s;
    GlStatus status = gl_ok;
    for (std::size_t i = 0; status && i < model.lights.size() && i < static_cast<std::size_t>(render::max_lights); ++i) {
        const PunctualLight& light = model.lights[i];
        render::Light g = gl_light_from_gltf(light);
        if (status = gl.push_matrix(); !status) break;
        // glim's own export gives the place in the file's scene space exactly; others have only the node.
        if (light.gl) {
            g.position_eye = light.gl->position_eye;
            g.spot_direction_eye = light.gl->spot_direction_eye;
        } else {
            status = gl.mult_matrix(light.scene_from_light);
        }
        if (status) status = set_light(gl, GL_LIGHT0 + static_cast<GLenum>(i), g);
        const GlStatus popped = gl.pop_matrix();
        if (status) status = popped;
        if (status) ++applied;
    }
    if (status) status = gl.enable(GL_LIGHTING, true);
    const GlStatus back = gl.matrix_mode(static_cast<GLenum>(mode[0]));
    return status ? back : status;
}

}  // namespace glim::gltf
