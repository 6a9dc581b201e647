// glim's own builtins (GL extension style): computed vertex normals for
// glBegin/glEnd geometry, and glTF models drawn into the scene.
#include <filesystem>
#include <string>

#include "gltf/gltf_draw.hpp"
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

/// A relative path names a file beside the script (as #include "..." does in
/// C), or in the working directory when the script comes from standard input.
std::string resolve_path(const Machine& m, const std::string& path) {
    const std::filesystem::path p(path);
    if (p.is_absolute() || m.file.name() == "<stdin>") return path;
    const std::filesystem::path dir = std::filesystem::path(m.file.name()).parent_path();
    return dir.empty() ? path : (dir / p).string();
}

Value draw_gltf(Machine& m, Args a, Call c) {
    // The model draws around state it reads first (material, normal, matrix mode); in a
    // list that would be the state at compile time, not at each call.
    if (m.gl.display_lists().compiling())
        throw_error(c.range, "glimDrawGLTF inside glNewList/glEndList is not supported",
                    "draw the model outside the display list");
    const std::string path = resolve_path(m, c.text(m, a, 0));
    std::string error;
    std::optional<gltf::Model> model = gltf::load_gltf(path, error);
    if (!model) throw_error(c.range, "glimDrawGLTF: " + error);
    for (const std::string& w : model->warnings) m.sink.warning(c.range, "glimDrawGLTF: " + path + ": " + w);
    m.set_call_position(c.loc);
    m.check_gl(gltf::draw_model(m.gl, *model, m.gl.gltf_materials()), c.name, c.range);
    return {};
}

const BuiltinInfo table[] = {
    {"glimVertexNormals", 'v', "e", &vertex_normals},
    {"glimCreaseAngle", 'v', "f", &crease_angle},
    {"glimGLTFMaterials", 'v', "b", &gltf_materials},
    {"glimDrawGLTF", 'v', "s", &draw_gltf},
};

}  // namespace

std::span<const BuiltinInfo> glim_builtins() { return table; }

}  // namespace glim::interp
