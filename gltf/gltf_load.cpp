#include "gltf/gltf_load.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf/gltf_materials.hpp"

namespace glim::gltf {

namespace {

/// Thrown inside the loader only; load_gltf turns it into its error message.
struct Invalid {
    std::string reason;
};

[[noreturn]] void invalid(std::string reason) { throw Invalid{std::move(reason)}; }

std::string item(const char* kind, std::size_t i) { return std::string(kind) + " " + std::to_string(i); }

// ------------------------------------------------------------------ files

/// Reads a whole file, refusing files above `max_bytes` before allocating.
bool read_file(const std::string& path, std::size_t max_bytes, std::string& out, std::string& error) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        error = "the file does not exist";
        return false;
    }
    if (std::filesystem::is_directory(path, ec)) {
        error = "is a directory, not a file";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = std::string("cannot open it: ") + std::strerror(errno);
        return false;
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) {
        error = "cannot determine its size";
        return false;
    }
    if (static_cast<std::uint64_t>(size) > max_bytes) {
        error = "the file is " + std::to_string(size) + " bytes, more than glim's limit of " + std::to_string(max_bytes);
        return false;
    }
    out.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    if (size > 0 && !in.read(out.data(), size)) {
        error = "cannot read it";
        return false;
    }
    return true;
}

// tinygltf's file-system hooks, so that external buffers obey the same size
// limit and paths are taken literally (the default expands them like a shell).
struct FsContext {
    std::size_t max_bytes;
};

bool fs_exists(const std::string& path, void*) {
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}
std::string fs_expand(const std::string& path, void*) { return path; }
bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const auto* ctx = static_cast<const FsContext*>(user);
    std::string bytes, error;
    if (!read_file(path, ctx->max_bytes, bytes, error)) {
        if (err) *err += "'" + path + "': " + error + "\n";
        return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
}
bool fs_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "glim does not write files while loading\n";
    return false;
}

// glim does not texture: images are neither decoded nor checked.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// ------------------------------------------------------------------ accessors

std::size_t component_size(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "an unknown type";
    }
}

/// A checked view of an accessor's elements: element i starts at
/// data + i * stride and `element_size` bytes of it lie inside the buffer.
struct ElementView {
    const unsigned char* data = nullptr;  // null: no buffer view, every element is zero
    std::size_t stride = 0;
    std::size_t count = 0;
    int component_type = 0;
};

ElementView checked_view(const tinygltf::Model& m, int accessor_index, const char* what, int want_type,
                         std::initializer_list<int> allowed_components, std::size_t max_count) {
    if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= m.accessors.size())
        invalid(std::string(what) + " refers to accessor " + std::to_string(accessor_index) + ", but the file has " +
                std::to_string(m.accessors.size()));
    const tinygltf::Accessor& a = m.accessors[accessor_index];
    const std::string name = item("accessor", accessor_index) + " (" + what + ")";
    if (a.type != want_type)
        invalid(name + " has type " + type_name(a.type) + ", but " + what + " must be " + type_name(want_type));
    bool ok_component = false;
    for (int c : allowed_components) ok_component = ok_component || a.componentType == c;
    if (!ok_component)
        invalid(name + " has component type " + std::to_string(a.componentType) + ", which " + what +
                " does not allow");
    if (a.sparse.isSparse) invalid(name + " is sparse; glim does not read sparse accessors");
    if (a.count == 0) invalid(name + " has count 0 (glTF requires at least 1)");
    if (a.count > max_count)
        invalid(name + " has count " + std::to_string(a.count) + ", more than glim's limit of " +
                std::to_string(max_count));

    const std::size_t components = want_type == TINYGLTF_TYPE_SCALAR ? 1 : static_cast<std::size_t>(want_type);
    const std::size_t element_size = components * component_size(a.componentType);
    ElementView v;
    v.count = a.count;
    v.component_type = a.componentType;
    v.stride = element_size;
    if (a.bufferView < 0) return v;  // glTF: no buffer view means all zeros
    if (static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size())
        invalid(name + " refers to buffer view " + std::to_string(a.bufferView) + ", but the file has " +
                std::to_string(m.bufferViews.size()));
    const tinygltf::BufferView& bv = m.bufferViews[a.bufferView];
    const std::string bv_name = item("buffer view", a.bufferView);
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m.buffers.size())
        invalid(bv_name + " refers to buffer " + std::to_string(bv.buffer) + ", but the file has " +
                std::to_string(m.buffers.size()));
    const std::vector<unsigned char>& data = m.buffers[bv.buffer].data;
    // Every sum below is of values already bounded by the buffer size (or by
    // max_count and 255), so none can overflow 64 bits.
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
        invalid(bv_name + " spans bytes " + std::to_string(bv.byteOffset) + " to " +
                std::to_string(static_cast<std::uint64_t>(bv.byteOffset) + bv.byteLength) + " of buffer " +
                std::to_string(bv.buffer) + ", which has only " + std::to_string(data.size()));
    if (bv.byteStride != 0) {
        if (bv.byteStride < element_size || bv.byteStride > 252)
            invalid(bv_name + " has byteStride " + std::to_string(bv.byteStride) + ", but " + name + " needs " +
                    std::to_string(element_size) + " to 252 bytes per element");
        v.stride = bv.byteStride;
    }
    if (a.byteOffset > bv.byteLength)
        invalid(name + " starts at byte " + std::to_string(a.byteOffset) + " of " + bv_name + ", which has only " +
                std::to_string(bv.byteLength));
    const std::uint64_t needed = static_cast<std::uint64_t>(v.stride) * (a.count - 1) + element_size;
    if (needed > bv.byteLength - a.byteOffset)
        invalid(name + " needs " + std::to_string(needed) + " bytes from byte " + std::to_string(a.byteOffset) +
                " of " + bv_name + ", which has only " + std::to_string(bv.byteLength - a.byteOffset));
    v.data = data.data() + bv.byteOffset + a.byteOffset;
    return v;
}

float read_float(const unsigned char* p) {
    float f;
    std::memcpy(&f, p, sizeof f);
    return f;
}

std::vector<glm::vec3> read_vec3(const ElementView& v, const std::string& what) {
    std::vector<glm::vec3> out(v.count, glm::vec3(0.0f));
    if (!v.data) return out;
    for (std::size_t i = 0; i < v.count; ++i) {
        const unsigned char* p = v.data + i * v.stride;
        out[i] = {read_float(p), read_float(p + 4), read_float(p + 8)};
        if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
            invalid(what + " element " + std::to_string(i) + " is not a finite number");
    }
    return out;
}

std::vector<std::uint32_t> read_indices(const ElementView& v, std::size_t vertex_count, const std::string& what) {
    std::vector<std::uint32_t> out(v.count, 0);
    if (!v.data) return out;
    for (std::size_t i = 0; i < v.count; ++i) {
        const unsigned char* p = v.data + i * v.stride;
        std::uint32_t index = 0;
        switch (v.component_type) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: index = p[0]; break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t s;
                std::memcpy(&s, p, 2);
                index = s;
                break;
            }
            default: std::memcpy(&index, p, 4); break;
        }
        if (index >= vertex_count)
            invalid(what + " element " + std::to_string(i) + " is index " + std::to_string(index) +
                    ", but the primitive has only " + std::to_string(vertex_count) + " vertices");
        out[i] = index;
    }
    return out;
}

/// glTF's triangle orders are GL's: strips alternate their first two vertices
/// to keep the winding, fans share the first vertex. Extra vertices that make
/// no whole triangle are ignored, as GL ignores them.
std::vector<std::uint32_t> unroll(int mode, const std::vector<std::uint32_t>& order) {
    std::vector<std::uint32_t> tri;
    const std::size_t n = order.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        tri.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n - n % 3));
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 2; i < n; ++i) {
            if (i % 2 == 0) tri.insert(tri.end(), {order[i - 2], order[i - 1], order[i]});
            else tri.insert(tri.end(), {order[i - 1], order[i - 2], order[i]});
        }
    } else {
        for (std::size_t i = 2; i < n; ++i) tri.insert(tri.end(), {order[0], order[i - 1], order[i]});
    }
    return tri;
}

// ------------------------------------------------------------------ meshes

Primitive convert_primitive(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& where,
                            std::size_t& vertex_budget, const LoadLimits& limits) {
    const std::size_t max_count = limits.max_vertices;
    Primitive out;
    auto pos = p.attributes.find("POSITION");
    if (pos == p.attributes.end()) invalid(where + " has no POSITION attribute");
    const ElementView pv = checked_view(m, pos->second, (where + " POSITION").c_str(), TINYGLTF_TYPE_VEC3,
                                        {TINYGLTF_COMPONENT_TYPE_FLOAT}, max_count);
    out.positions = read_vec3(pv, where + " POSITION");

    if (auto nor = p.attributes.find("NORMAL"); nor != p.attributes.end()) {
        const ElementView nv = checked_view(m, nor->second, (where + " NORMAL").c_str(), TINYGLTF_TYPE_VEC3,
                                            {TINYGLTF_COMPONENT_TYPE_FLOAT}, max_count);
        if (nv.count != pv.count)
            invalid(where + " has " + std::to_string(nv.count) + " normals for " + std::to_string(pv.count) +
                    " positions");
        out.normals = read_vec3(nv, where + " NORMAL");
    }

    std::vector<std::uint32_t> order;
    if (p.indices >= 0) {
        const ElementView iv = checked_view(m, p.indices, (where + " indices").c_str(), TINYGLTF_TYPE_SCALAR,
                                            {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                            max_count);
        order = read_indices(iv, out.positions.size(), where + " indices");
    } else {
        order.resize(out.positions.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    }
    const std::size_t used = std::max(order.size(), out.positions.size());
    if (used > vertex_budget)
        invalid("the meshes have more than glim's limit of " + std::to_string(limits.max_vertices) + " vertices");
    vertex_budget -= used;
    out.triangles = unroll(p.mode, order);

    if (p.material >= 0 && static_cast<std::size_t>(p.material) >= m.materials.size())
        invalid(where + " refers to material " + std::to_string(p.material) + ", but the file has " +
                std::to_string(m.materials.size()));
    out.material = p.material < 0 ? -1 : p.material;
    return out;
}

void convert_meshes(const tinygltf::Model& m, Model& out, const LoadLimits& limits) {
    std::size_t budget = limits.max_vertices;
    for (std::size_t i = 0; i < m.meshes.size(); ++i) {
        Mesh mesh;
        mesh.name = m.meshes[i].name;
        for (std::size_t k = 0; k < m.meshes[i].primitives.size(); ++k) {
            const tinygltf::Primitive& p = m.meshes[i].primitives[k];
            const std::string where = item("mesh", i) + " primitive " + std::to_string(k);
            const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
            if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
                out.warnings.push_back(where + " draws points or lines, which glim does not rasterize; skipped");
                continue;
            }
            if (mode > TINYGLTF_MODE_TRIANGLE_FAN) invalid(where + " has the unknown mode " + std::to_string(p.mode));
            tinygltf::Primitive copy = p;
            copy.mode = mode;
            mesh.primitives.push_back(convert_primitive(m, copy, where, budget, limits));
        }
        out.meshes.push_back(std::move(mesh));
    }
}

// ------------------------------------------------------------------ materials

std::optional<glm::vec4> number_array(const tinygltf::Value& v, std::size_t n) {
    if (!v.IsArray() || v.ArrayLen() != n) return std::nullopt;
    glm::vec4 out(0.0f, 0.0f, 0.0f, 1.0f);
    for (std::size_t i = 0; i < n; ++i) {
        const tinygltf::Value& e = v.Get(static_cast<int>(i));
        if (!e.IsNumber() || !std::isfinite(e.GetNumberAsDouble())) return std::nullopt;
        out[static_cast<int>(i)] = static_cast<float>(e.GetNumberAsDouble());
    }
    return out;
}

/// extras.glim_gl_material as `glim export` writes it; anything malformed is an error.
std::optional<render::Material> exact_gl_material(const tinygltf::Value& extras, const std::string& where) {
    if (!extras.IsObject() || !extras.Has("glim_gl_material")) return std::nullopt;
    const tinygltf::Value& g = extras.Get("glim_gl_material");
    if (!g.IsObject()) invalid(where + " extras.glim_gl_material is not an object");
    render::Material mat;
    auto color = [&](const char* key, glm::vec4& dst) {
        if (!g.Has(key)) return;
        auto v = number_array(g.Get(key), 4);
        if (!v) invalid(where + " extras.glim_gl_material." + key + " is not 4 finite numbers");
        dst = *v;
    };
    color("ambient", mat.ambient);
    color("diffuse", mat.diffuse);
    color("specular", mat.specular);
    color("emission", mat.emission);
    if (g.Has("shininess")) {
        const tinygltf::Value& s = g.Get("shininess");
        if (!s.IsNumber() || !(s.GetNumberAsDouble() >= 0 && s.GetNumberAsDouble() <= 128))
            invalid(where + " extras.glim_gl_material.shininess is not a number in [0, 128]");
        mat.shininess = static_cast<float>(s.GetNumberAsDouble());
    }
    return mat;
}

void convert_materials(const tinygltf::Model& m, Model& out) {
    for (std::size_t i = 0; i < m.materials.size(); ++i) {
        const tinygltf::Material& src = m.materials[i];
        const std::string where = item("material", i);
        const auto& pbr = src.pbrMetallicRoughness;
        PbrMaterial mat;
        mat.name = src.name;
        auto finite_all = [](const std::vector<double>& v) {
            for (double d : v)
                if (!std::isfinite(d)) return false;
            return true;
        };
        if (pbr.baseColorFactor.size() != 4 || !finite_all(pbr.baseColorFactor))
            invalid(where + " baseColorFactor is not 4 finite numbers");
        if (src.emissiveFactor.size() != 3 || !finite_all(src.emissiveFactor))
            invalid(where + " emissiveFactor is not 3 finite numbers");
        if (!std::isfinite(pbr.metallicFactor) || !std::isfinite(pbr.roughnessFactor))
            invalid(where + " metallicFactor or roughnessFactor is not a finite number");
        for (int c = 0; c < 4; ++c) mat.base_color[c] = static_cast<float>(pbr.baseColorFactor[c]);
        for (int c = 0; c < 3; ++c) mat.emissive[c] = static_cast<float>(src.emissiveFactor[c]);
        mat.metallic = static_cast<float>(std::clamp(pbr.metallicFactor, 0.0, 1.0));
        mat.roughness = static_cast<float>(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
        mat.gl = exact_gl_material(src.extras, where);
        out.materials.push_back(mat);
    }
}

// ------------------------------------------------------------------ nodes

glm::mat4 local_transform(const tinygltf::Node& n, const std::string& where) {
    auto finite_all = [](const std::vector<double>& v) {
        for (double d : v)
            if (!std::isfinite(d)) return false;
        return true;
    };
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16 || !finite_all(n.matrix)) invalid(where + " matrix is not 16 finite numbers");
        glm::mat4 m;
        for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(n.matrix[i]);  // column-major, as GL
        return m;
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (!n.translation.empty()) {
        if (n.translation.size() != 3 || !finite_all(n.translation))
            invalid(where + " translation is not 3 finite numbers");
        t[3] = glm::vec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
    }
    if (!n.rotation.empty()) {
        if (n.rotation.size() != 4 || !finite_all(n.rotation)) invalid(where + " rotation is not 4 finite numbers");
        // glTF stores the unit quaternion as (x, y, z, w); normalize against rounding in the file.
        glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
        const double len = glm::length(q);
        if (!(len > 1e-12)) invalid(where + " rotation is the zero quaternion");
        r = glm::mat4(glm::mat4_cast(q / len));
    }
    if (!n.scale.empty()) {
        if (n.scale.size() != 3 || !finite_all(n.scale)) invalid(where + " scale is not 3 finite numbers");
        s[0][0] = static_cast<float>(n.scale[0]);
        s[1][1] = static_cast<float>(n.scale[1]);
        s[2][2] = static_cast<float>(n.scale[2]);
    }
    return t * r * s;  // glTF: T * R * S
}

struct Walker {
    const tinygltf::Model& m;
    Model& out;
    const LoadLimits& limits;
    std::vector<std::uint8_t> on_path;  // cycle detection

    void visit(int index, const glm::mat4& scene_from_parent, int depth) {
        if (index < 0 || static_cast<std::size_t>(index) >= m.nodes.size())
            invalid("the scene refers to node " + std::to_string(index) + ", but the file has " +
                    std::to_string(m.nodes.size()));
        const std::string where = item("node", index);
        if (on_path[index]) invalid(where + " is its own ancestor (the node hierarchy has a cycle)");
        if (depth > limits.max_node_depth)
            invalid("the node hierarchy is deeper than glim's limit of " + std::to_string(limits.max_node_depth));
        const tinygltf::Node& n = m.nodes[index];
        const glm::mat4 scene_from_node = scene_from_parent * local_transform(n, where);
        if (n.mesh >= 0) {
            if (static_cast<std::size_t>(n.mesh) >= m.meshes.size())
                invalid(where + " refers to mesh " + std::to_string(n.mesh) + ", but the file has " +
                        std::to_string(m.meshes.size()));
            if (out.instances.size() >= limits.max_instances)
                invalid("the node hierarchy places more than glim's limit of " + std::to_string(limits.max_instances) +
                        " meshes");
            out.instances.push_back({scene_from_node, static_cast<std::uint32_t>(n.mesh)});
        }
        on_path[index] = 1;
        for (int child : n.children) visit(child, scene_from_node, depth + 1);
        on_path[index] = 0;
    }
};

void convert_scene(const tinygltf::Model& m, Model& out, const LoadLimits& limits) {
    std::vector<int> roots;
    if (!m.scenes.empty()) {
        const int s = m.defaultScene < 0 ? 0 : m.defaultScene;
        if (static_cast<std::size_t>(s) >= m.scenes.size())
            invalid("the default scene is scene " + std::to_string(s) + ", but the file has " +
                    std::to_string(m.scenes.size()));
        roots = m.scenes[s].nodes;
    } else {
        // No scene: draw every node that is no other node's child.
        std::vector<std::uint8_t> is_child(m.nodes.size(), 0);
        for (const tinygltf::Node& n : m.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size()) is_child[c] = 1;
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    Walker w{m, out, limits, std::vector<std::uint8_t>(m.nodes.size(), 0)};
    for (int r : roots) w.visit(r, glm::mat4(1.0f), 0);
}

/// The first line of tinygltf's message, trimmed, said in glim's words where
/// tinygltf's are cryptic.
std::string first_line(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '.')) line.pop_back();
    if (line.empty()) return "not a valid glTF file";
    if (line.rfind("[json.exception", 0) == 0) {
        const std::size_t close = line.find("] ");
        return "invalid JSON: " + (close == std::string::npos ? line : line.substr(close + 2));
    }
    if (line.rfind("Invalid glTF binary", 0) == 0) return "not a valid .glb (a truncated or corrupt binary glTF)";
    return line;
}

}  // namespace

std::optional<Model> load_gltf_bytes(const std::string& name, const std::string& bytes, const std::string& base_dir,
                                     std::string& error, const LoadLimits& limits) {
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
        error = name + ": the file is too large";
        return std::nullopt;
    }
    tinygltf::TinyGLTF loader;
    FsContext fs_ctx{limits.max_file_bytes};
    loader.SetFsCallbacks({&fs_exists, &fs_expand, &fs_read, &fs_write, &fs_ctx});
    loader.SetImageLoader(&skip_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    bool ok = false;
    try {
        if (binary)
            ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                             static_cast<unsigned int>(bytes.size()), base_dir);
        else
            ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                            base_dir);
    } catch (const std::exception& e) {
        err = e.what();
        ok = false;
    }
    if (!ok) {
        error = name + ": " + (bytes.empty() ? std::string("the file is empty") : first_line(err));
        return std::nullopt;
    }
    Model out;
    try {
        convert_materials(model, out);
        convert_meshes(model, out, limits);
        convert_scene(model, out, limits);
    } catch (const Invalid& e) {
        error = name + ": " + e.reason;
        return std::nullopt;
    } catch (const std::bad_alloc&) {
        error = name + ": out of memory";
        return std::nullopt;
    }
    return out;
}

std::optional<Model> load_gltf(const std::string& path, std::string& error, const LoadLimits& limits) {
    std::string bytes, why;
    if (!read_file(path, limits.max_file_bytes, bytes, why)) {
        error = path + ": " + why;
        return std::nullopt;
    }
    std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return load_gltf_bytes(path, bytes, dir.empty() ? std::string(".") : dir.string(), error, limits);
}

}  // namespace glim::gltf
