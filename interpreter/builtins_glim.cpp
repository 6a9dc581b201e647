// glim's own builtins (GL extension style): computed vertex normals for
// glBegin/glEnd geometry, and glTF models drawn into the scene, with the
// file's bounds, cameras and lights to frame them.
#include <filesystem>
#include <string>

#include "gltf/gltf_draw.hpp"
#include "gltf/gltf_framing.hpp"
#include "gltf/gltf_load.hpp"
#include "interpreter/builtins.hpp"
#include "gl/gl_constants.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

// glimVertexNormals(GLIM_WEIGHT_UNIFORM | GLIM_WEIGHT_AREA | GLIM_WEIGHT_ANGLE), or 0 (GL_NONE) to stop.
Value vertex_normals(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    gl::GlStatus s;
    switch (a[0].u) {
        case 0: s = m.gl.end_normal_group(); break;
        case gl::GLIM_WEIGHT_UNIFORM: s = m.gl.begin_normal_group(geometry::NormalWeight::uniform); break;
        case gl::GLIM_WEIGHT_AREA: s = m.gl.begin_normal_group(geometry::NormalWeight::area); break;
        case gl::GLIM_WEIGHT_ANGLE: s = m.gl.begin_normal_group(geometry::NormalWeight::angle); break;
        default:
            s = gl::GlStatus{gl::GlError::invalid_enum,
                         "glimVertexNormals takes GLIM_WEIGHT_UNIFORM, GLIM_WEIGHT_AREA, GLIM_WEIGHT_ANGLE or 0"};
    }
    m.check_gl(s, c.name, c.range);
    return {};
}

Value crease_angle(Machine& m, Args a, Call c) {
    double v = a[0].f;
    if (!check_finite(m, c, &v, 1)) return {};
    m.check_gl(m.gl.set_crease_angle(a[0].f), c.name, c.range);
    return {};
}

Value gltf_materials(Machine& m, Args a, Call c) {
    m.gl.set_gltf_materials(a[0].i != 0);
    return {};
}

/// A relative path names a file in the script's folder (as #include "..."
/// does in C: SourceFile::folder), or in the working directory when the script
/// comes from standard input.
std::string resolve_path(const Machine& m, const std::string& path) {
    const std::filesystem::path p(path);
    const std::string dir = m.file.folder();
    if (p.is_absolute() || dir == ".") return path;
    return (std::filesystem::path(dir) / p).string();
}

/// The model at the call's path argument, with its warnings reported at the call.
gltf::Model load_model(Machine& m, Args a, Call c, const char* who) {
    const std::string path = resolve_path(m, c.text(m, a, 0));
    std::string error;
    std::optional<gltf::Model> model = gltf::load_gltf(path, error, {}, m.gl.gltf_scene());
    if (!model) throw_error(c.range, std::string(who) + ": " + error);
    for (const std::string& w : model->warnings) m.sink.warning(c.range, std::string(who) + ": " + path + ": " + w);
    return std::move(*model);
}

/// These read state (the material, normal and matrix mode, the viewport) at
/// the call; in a list that would be the state at compile time, not at each call.
void refuse_in_list(Machine& m, Call c, const char* hint) {
    if (m.gl.display_lists().compiling())
        throw_error(c.range, std::string(c.name) + " inside glNewList/glEndList is not supported", hint);
}

Value draw_gltf(Machine& m, Args a, Call c) {
    refuse_in_list(m, c, "draw the model outside the display list");
    const gltf::Model model = load_model(m, a, c, "glimDrawGLTF");
    m.set_call_position(c.loc);
    if (m.gl.gltf_lights()) {
        std::size_t applied = 0;
        m.check_gl(gltf::apply_lights(m.gl, model, applied), c.name, c.range);
        if (applied < model.lights.size())
            m.sink.warning(c.range, "glimDrawGLTF: " + resolve_path(m, c.text(m, a, 0)) + ": the file places " +
                                        std::to_string(model.lights.size()) + " lights; GL has 8, so " +
                                        std::to_string(model.lights.size() - applied) + " (from " +
                                        model.lights[applied].path + " on) are not lit");
    }
    m.check_gl(gltf::draw_model(m.gl, model, m.gl.gltf_materials()), c.name, c.range);
    return {};
}

// glimGLTFScene(n): the glTF builtins read scene n of their files from now on; -1: each file's default.
Value gltf_scene(Machine& m, Args a, Call c) {
    if (a[0].i < -1)
        throw_error(c.args[0]->range, "glimGLTFScene takes a scene index of 0 or more, or -1 for each file's default");
    m.gl.set_gltf_scene(a[0].i);
    return {};
}

Value gltf_lights(Machine& m, Args a, Call) {
    m.gl.set_gltf_lights(a[0].i != 0);
    return {};
}

// glimGLTFBounds(path, min, max): the box around what glimDrawGLTF(path) draws.
Value gltf_bounds(Machine& m, Args a, Call c) {
    const gltf::Model model = load_model(m, a, c, "glimGLTFBounds");
    check_room(c, 1, a[1].p, 3);
    check_room(c, 2, a[2].p, 3);
    const std::optional<gltf::Bounds> box = gltf::model_bounds(model);
    if (!box)
        throw_error(c.range, "glimGLTFBounds: " + resolve_path(m, c.text(m, a, 0)) + ": " +
                                 (m.gl.gltf_scene() >= 0 ? "scenes[" + std::to_string(m.gl.gltf_scene()) + "]"
                                                         : std::string("the default scene")) +
                                 " draws no triangles, so it has no bounds");
    for (int i = 0; i < 3; ++i) {
        Value lo{}, hi{};
        lo.f = box->min[i];
        hi.f = box->max[i];
        m.mem[a[1].p.addr + static_cast<std::uint32_t>(i)] = {lo, true};
        m.mem[a[2].p.addr + static_cast<std::uint32_t>(i)] = {hi, true};
    }
    return {};
}

// glimGLTFCamera(path, index): the file's camera as the projection and the view.
Value gltf_camera(Machine& m, Args a, Call c) {
    refuse_in_list(m, c, "call it outside the display list: the viewport's aspect is read at the call");
    const gltf::Model model = load_model(m, a, c, "glimGLTFCamera");
    float viewport[16] = {};
    int n = 0;
    (void)m.gl.get_floats(gl::GL_VIEWPORT, viewport, n);
    const float aspect = viewport[3] > 0 ? viewport[2] / viewport[3] : 0.0f;
    std::string error;
    const std::optional<gltf::CameraMatrices> cam = gltf::camera_matrices(model, a[1].i, aspect, error);
    if (!cam) throw_error(c.args[1]->range, "glimGLTFCamera: " + resolve_path(m, c.text(m, a, 0)) + ": " + error);
    m.set_call_position(c.loc);
    m.check_gl(m.gl.matrix_mode(gl::GL_PROJECTION), c.name, c.range);
    m.check_gl(m.gl.load_matrix(cam->clip_from_eye), c.name, c.range);
    m.check_gl(m.gl.matrix_mode(gl::GL_MODELVIEW), c.name, c.range);
    m.check_gl(m.gl.load_matrix(cam->eye_from_scene), c.name, c.range);
    return {};
}

const BuiltinInfo table[] = {
    {"glimVertexNormals", 'v', "e", &vertex_normals},
    {"glimCreaseAngle", 'v', "f", &crease_angle},
    {"glimGLTFMaterials", 'v', "b", &gltf_materials},
    {"glimDrawGLTF", 'v', "s", &draw_gltf},
    {"glimGLTFLights", 'v', "b", &gltf_lights},
    {"glimGLTFScene", 'v', "i", &gltf_scene},
    {"glimGLTFBounds", 'v', "sGG", &gltf_bounds},
    {"glimGLTFCamera", 'v', "si", &gltf_camera},
};

}  // namespace

std::span<const BuiltinInfo> glim_builtins() { return table; }

}  // namespace glim::interp
