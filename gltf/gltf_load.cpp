#include "gltf/gltf_load.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <span>
#include <string_view>

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf/gltf_json.hpp"
#include "gltf/gltf_materials.hpp"

namespace glim::gltf {

namespace {

/// Thrown inside the loader only; load_gltf turns it into its error message.
struct Invalid {
    std::string reason;
};

[[noreturn]] void invalid(std::string reason) { throw Invalid{std::move(reason)}; }

std::string item(const char* kind, std::size_t i) { return std::string(kind) + " " + std::to_string(i); }

/// A JSON path's array element: json_index("meshes", 2) is "meshes[2]".
std::string json_index(const std::string& base, std::size_t i) { return base + "[" + std::to_string(i) + "]"; }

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
    // A device or pipe has no size to check against the limit, and /dev/zero never ends.
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = "is not a regular file (a device, pipe or socket)";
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
// Only the buffers the preflight checked are seen: tinygltf would otherwise
// read every image file from disk, which glim never uses.
struct FsContext {
    std::size_t max_bytes;
    std::vector<std::string> buffer_paths;  // as tinygltf joins them: base_dir + "/" + decoded uri
};

bool is_buffer_path(const std::string& path, const FsContext& ctx) {
    return std::find(ctx.buffer_paths.begin(), ctx.buffer_paths.end(), path) != ctx.buffer_paths.end();
}

bool fs_exists(const std::string& path, void* user) {
    if (!is_buffer_path(path, *static_cast<const FsContext*>(user))) return false;
    std::error_code ec;
    return std::filesystem::is_regular_file(path, ec);
}
std::string fs_expand(const std::string& path, void*) { return path; }
bool fs_read(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const auto* ctx = static_cast<const FsContext*>(user);
    if (!is_buffer_path(path, *ctx)) {
        if (err) *err += "'" + path + "' is not a buffer of the file\n";
        return false;
    }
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

const char* component_name(int component_type) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE";
        default: return "unknown";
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
    bool normalized = false;  // integer components map to [0, 1] or [-1, 1]
};

ElementView checked_view(const tinygltf::Model& m, int accessor_index, const char* what, int want_type,
                         const std::vector<int>& allowed_components, std::size_t max_count) {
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
    v.normalized = a.normalized;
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

/// One component as glTF defines it: floats as stored, integers as their
/// value, or normalized as glTF 2.0's accessor section says (signed types
/// clamp at -1 since their minimum has no positive partner).
float read_component(const unsigned char* p, int component_type, bool normalized) {
    switch (component_type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto c = static_cast<std::int8_t>(p[0]);
            return normalized ? std::max(static_cast<float>(c) / 127.0f, -1.0f) : static_cast<float>(c);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? static_cast<float>(p[0]) / 255.0f : static_cast<float>(p[0]);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t c;
            std::memcpy(&c, p, 2);
            return normalized ? std::max(static_cast<float>(c) / 32767.0f, -1.0f) : static_cast<float>(c);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t c;
            std::memcpy(&c, p, 2);
            return normalized ? static_cast<float>(c) / 65535.0f : static_cast<float>(c);
        }
        default: return read_float(p);
    }
}

template <int N>
std::vector<glm::vec<N, float>> read_vectors(const ElementView& v, const std::string& what) {
    std::vector<glm::vec<N, float>> out(v.count, glm::vec<N, float>(0.0f));
    if (!v.data) return out;
    const std::size_t size = component_size(v.component_type);
    for (std::size_t i = 0; i < v.count; ++i) {
        const unsigned char* p = v.data + i * v.stride;
        for (int c = 0; c < N; ++c) {
            out[i][c] = read_component(p + static_cast<std::size_t>(c) * size, v.component_type, v.normalized);
            if (!std::isfinite(out[i][c])) invalid(what + " element " + std::to_string(i) + " is not a finite number");
        }
    }
    return out;
}

std::vector<glm::vec3> read_vec3(const ElementView& v, const std::string& what) { return read_vectors<3>(v, what); }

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

/// Content glim does not draw, gathered so that each kind is named in one
/// warning per file rather than once per primitive or node.
struct Omission {
    std::vector<std::string> places;  // JSON paths, each once
    void add(const std::string& place) {
        if (std::find(places.begin(), places.end(), place) == places.end()) places.push_back(place);
    }
    /// "<first place> <singular>" or "<first place> and N more <noun> <plural>".
    std::string subject(const char* noun, const char* singular, const char* plural) const {
        if (places.size() == 1) return places[0] + " " + singular;
        return places[0] + " and " + std::to_string(places.size() - 1) + " more " + noun + " " + plural;
    }
};

struct Omissions {
    Omission lines, skins;

    void report(Model& out) const {
        if (!lines.places.empty())
            out.warnings.push_back(lines.subject("primitives", "draws", "draw") +
                                   " points or lines, which glim's glTF reader does not draw yet; skipped");
        if (!skins.places.empty())
            out.warnings.push_back(skins.subject("nodes", "is", "are") +
                                   " skinned; glim draws the mesh in its bind pose under the node's transform, "
                                   "without the joints");
    }
};

/// What the meshes are read with: the file's extensions, the vertex budget
/// shared by every mesh, and the omissions found so far.
struct MeshReader {
    const tinygltf::Model& m;
    const LoadLimits& limits;
    bool quantization;  // KHR_mesh_quantization: integer POSITION and NORMAL components
    std::size_t budget;
    Omissions& omissions;

    static constexpr int float_only[] = {TINYGLTF_COMPONENT_TYPE_FLOAT};
    static constexpr int any_small[] = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT,
                                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT};
    static constexpr int signed_small[] = {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                           TINYGLTF_COMPONENT_TYPE_SHORT};

    /// A VEC3 attribute of POSITION or NORMAL, of a primitive (`target` false)
    /// or a morph target, with the component types KHR_mesh_quantization's
    /// tables allow when the file lists it, and only FLOAT otherwise.
    std::vector<glm::vec3> attribute(int accessor, const std::string& what, const std::string& path, bool normal,
                                     bool target) {
        const std::span<const int> allowed = normal ? std::span<const int>(signed_small)
                                             : target ? std::span<const int>(signed_small)
                                                      : std::span<const int>(any_small);
        if (accessor >= 0 && static_cast<std::size_t>(accessor) < m.accessors.size()) {
            const tinygltf::Accessor& a = m.accessors[accessor];
            const bool quantized_type = std::find(allowed.begin(), allowed.end(), a.componentType) != allowed.end() &&
                                        a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
            const std::string named = json_index("accessors", static_cast<std::size_t>(accessor)) + " (" + path + ")";
            const char* attribute_name = normal ? "NORMAL" : "POSITION";
            if (quantized_type && !quantization)
                invalid(named + " has component type " + std::to_string(a.componentType) + " (" +
                        component_name(a.componentType) + "), which " + attribute_name +
                        " may have only with KHR_mesh_quantization; the file does not list it in extensionsUsed");
            if (quantized_type && normal && !a.normalized)
                invalid(named + " has integer components that are not normalized; KHR_mesh_quantization allows "
                        "normals only as normalized BYTE or SHORT");
        }
        const std::span<const int> usable = quantization ? allowed : std::span<const int>(float_only);
        const std::vector<int> components(usable.begin(), usable.end());
        const ElementView v = checked_view(m, accessor, what.c_str(), TINYGLTF_TYPE_VEC3, components, limits.max_vertices);
        return read_vec3(v, what);
    }

    /// COLOR_0: VEC3 or VEC4 of FLOAT, or of normalized UNSIGNED_BYTE or
    /// UNSIGNED_SHORT (glTF 2.0's attribute table); VEC3 has alpha 1.
    std::vector<glm::vec4> colors(int accessor, const std::string& what, const std::string& path) {
        int type = TINYGLTF_TYPE_VEC4;
        if (accessor >= 0 && static_cast<std::size_t>(accessor) < m.accessors.size()) {
            const tinygltf::Accessor& a = m.accessors[accessor];
            if (a.type == TINYGLTF_TYPE_VEC3) type = TINYGLTF_TYPE_VEC3;
            if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
                invalid(json_index("accessors", static_cast<std::size_t>(accessor)) + " (" + path +
                        ") has integer components that are not normalized; COLOR_0 must be FLOAT or normalized "
                        "UNSIGNED_BYTE or UNSIGNED_SHORT");
        }
        const ElementView v = checked_view(m, accessor, what.c_str(), type,
                                           {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                            TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                                           limits.max_vertices);
        if (type == TINYGLTF_TYPE_VEC4) return read_vectors<4>(v, what);
        std::vector<glm::vec4> out;
        out.reserve(v.count);
        for (const glm::vec3& c : read_vectors<3>(v, what)) out.emplace_back(c, 1.0f);
        return out;
    }

    Primitive primitive(const tinygltf::Primitive& p, const std::string& where, const std::string& path,
                        const std::vector<double>& weights) {
        Primitive out;
        auto pos = p.attributes.find("POSITION");
        if (pos == p.attributes.end()) invalid(where + " has no POSITION attribute");
        out.positions = attribute(pos->second, where + " POSITION", path + ".attributes.POSITION", false, false);

        if (auto nor = p.attributes.find("NORMAL"); nor != p.attributes.end()) {
            out.normals = attribute(nor->second, where + " NORMAL", path + ".attributes.NORMAL", true, false);
            if (out.normals.size() != out.positions.size())
                invalid(where + " has " + std::to_string(out.normals.size()) + " normals for " +
                        std::to_string(out.positions.size()) + " positions");
        }
        if (auto col = p.attributes.find("COLOR_0"); col != p.attributes.end()) {
            out.colors = colors(col->second, where + " COLOR_0", path + ".attributes.COLOR_0");
            if (out.colors.size() != out.positions.size())
                invalid(where + " has " + std::to_string(out.colors.size()) + " colours for " +
                        std::to_string(out.positions.size()) + " positions");
        }
        morph(p, where, path, weights, out);

        std::vector<std::uint32_t> order;
        if (p.indices >= 0) {
            const ElementView iv = checked_view(m, p.indices, (where + " indices").c_str(), TINYGLTF_TYPE_SCALAR,
                                                {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                 TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                                limits.max_vertices);
            order = read_indices(iv, out.positions.size(), where + " indices");
        } else {
            order.resize(out.positions.size());
            for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
        }
        const std::size_t used = std::max(order.size(), out.positions.size());
        if (used > budget)
            invalid("the meshes have more than glim's limit of " + std::to_string(limits.max_vertices) + " vertices");
        budget -= used;
        out.triangles = unroll(p.mode, order);

        if (p.material >= 0 && static_cast<std::size_t>(p.material) >= m.materials.size())
            invalid(where + " refers to material " + std::to_string(p.material) + ", but the file has " +
                    std::to_string(m.materials.size()));
        out.material = p.material < 0 ? -1 : p.material;
        return out;
    }

    /// glTF's morph: each target's POSITION and NORMAL displacements, times
    /// its weight, added to the base in the targets' order; the sums of unit
    /// normals are normalized again, as renderers do after morphing.
    void morph(const tinygltf::Primitive& p, const std::string& where, const std::string& path,
               const std::vector<double>& weights, Primitive& out) {
        bool normals_moved = false;
        for (std::size_t t = 0; t < p.targets.size(); ++t) {
            const float w = t < weights.size() ? static_cast<float>(weights[t]) : 0.0f;
            const std::string target = where + " target " + std::to_string(t);
            for (const auto& [name, accessor] : p.targets[t]) {
                const bool normal = name == "NORMAL";
                if (name != "POSITION" && !normal) continue;  // TANGENT, TEXCOORD_n, COLOR_n: glim draws neither
                const std::vector<glm::vec3> d = attribute(accessor, target + " " + name,
                                                           json_index(path + ".targets", t) + "." + name, normal, true);
                std::vector<glm::vec3>& base = normal ? out.normals : out.positions;
                if (normal && base.empty()) continue;  // normals are computed from the morphed positions
                if (d.size() != base.size())
                    invalid(target + " " + name + " has " + std::to_string(d.size()) + " elements for " +
                            std::to_string(base.size()) + " vertices");
                if (w == 0.0f) continue;
                for (std::size_t i = 0; i < base.size(); ++i) base[i] += w * d[i];
                normals_moved = normals_moved || normal;
            }
        }
        if (normals_moved)
            for (glm::vec3& n : out.normals) {
                const float len = glm::length(n);
                if (len > 0.0f && std::isfinite(len)) n /= len;
            }
        for (const glm::vec3& x : out.positions)
            if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
                invalid(where + " has a position that is not finite after its morph targets are applied");
    }

    /// The number of morph targets of mesh `i` (glTF requires every primitive to have as many).
    std::size_t target_count(std::size_t i) {
        const tinygltf::Mesh& mesh = m.meshes[i];
        std::size_t n = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
        for (std::size_t k = 1; k < mesh.primitives.size(); ++k)
            if (mesh.primitives[k].targets.size() != n)
                invalid(json_index(json_index("meshes", i) + ".primitives", k) + " has " +
                        std::to_string(mesh.primitives[k].targets.size()) + " morph targets, but primitive 0 has " +
                        std::to_string(n) + " (glTF requires the same number)");
        return n;
    }

    /// Checks morph weights given at `path` (a mesh's defaults or a node's own) against mesh `i`.
    void check_weights(std::size_t i, const std::vector<double>& weights, const std::string& path) {
        const std::size_t n = target_count(i);
        if (weights.empty()) return;
        if (weights.size() != n)
            invalid(path + " has " + std::to_string(weights.size()) + " values, but meshes[" + std::to_string(i) +
                    "] has " + std::to_string(n) + " morph targets");
        for (std::size_t t = 0; t < weights.size(); ++t)
            if (!std::isfinite(weights[t])) invalid(json_index(path, t) + " is not a finite number");
    }

    /// Mesh `i` with the morph `weights` applied.
    Mesh mesh(std::size_t i, const std::vector<double>& weights) {
        Mesh mesh;
        mesh.name = m.meshes[i].name;
        for (std::size_t k = 0; k < m.meshes[i].primitives.size(); ++k) {
            const tinygltf::Primitive& p = m.meshes[i].primitives[k];
            const std::string where = item("mesh", i) + " primitive " + std::to_string(k);
            const std::string path = json_index(json_index("meshes", i) + ".primitives", k);
            const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
            if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
                omissions.lines.add(path);
                continue;
            }
            if (mode > TINYGLTF_MODE_TRIANGLE_FAN) invalid(where + " has the unknown mode " + std::to_string(p.mode));
            tinygltf::Primitive copy = p;
            copy.mode = mode;
            mesh.primitives.push_back(primitive(copy, where, path, weights));
        }
        return mesh;
    }
};

void convert_meshes(MeshReader& reader, Model& out) {
    for (std::size_t i = 0; i < reader.m.meshes.size(); ++i) {
        const std::vector<double>& weights = reader.m.meshes[i].weights;
        reader.check_weights(i, weights, json_index("meshes", i) + ".weights");
        out.meshes.push_back(reader.mesh(i, weights));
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

/// extras.glim_gl_light as `glim export` writes it; anything malformed is an error.
std::optional<render::Light> exact_gl_light(const tinygltf::Value& extras, const std::string& where) {
    if (!extras.IsObject() || !extras.Has("glim_gl_light")) return std::nullopt;
    const tinygltf::Value& g = extras.Get("glim_gl_light");
    if (!g.IsObject()) invalid(where + ".extras.glim_gl_light is not an object");
    render::Light l;
    auto color = [&](const char* key, glm::vec4& dst) {
        if (!g.Has(key)) return;
        auto v = number_array(g.Get(key), 4);
        if (!v) invalid(where + ".extras.glim_gl_light." + key + " is not 4 finite numbers");
        dst = *v;
    };
    auto scalar = [&](const char* key, float& dst, double lo, double hi) {
        if (!g.Has(key)) return;
        const tinygltf::Value& v = g.Get(key);
        if (!v.IsNumber() || !(v.GetNumberAsDouble() >= lo && v.GetNumberAsDouble() <= hi))
            invalid(where + ".extras.glim_gl_light." + key + " is not a number in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
        dst = static_cast<float>(v.GetNumberAsDouble());
    };
    color("ambient", l.ambient);
    color("diffuse", l.diffuse);
    color("specular", l.specular);
    color("position_eye", l.position_eye);
    if (g.Has("spot_direction_eye")) {
        auto v = number_array(g.Get("spot_direction_eye"), 3);
        if (!v) invalid(where + ".extras.glim_gl_light.spot_direction_eye is not 3 finite numbers");
        l.spot_direction_eye = glm::vec3(*v);
    }
    scalar("spot_exponent", l.spot_exponent, 0, 128);
    scalar("spot_cutoff", l.spot_cutoff, 0, 180);
    if (l.spot_cutoff > 90 && l.spot_cutoff != 180)
        invalid(where + ".extras.glim_gl_light.spot_cutoff must be in [0, 90] or 180");
    scalar("constant_attenuation", l.constant_attenuation, 0, 1e30);
    scalar("linear_attenuation", l.linear_attenuation, 0, 1e30);
    scalar("quadratic_attenuation", l.quadratic_attenuation, 0, 1e30);
    return l;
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
        mat.unlit = src.extensions.count("KHR_materials_unlit") > 0;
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

glm::mat4 trs(const glm::vec3& t, glm::vec4 q_xyzw, const glm::vec3& s, const std::string& where) {
    glm::quat q(q_xyzw.w, q_xyzw.x, q_xyzw.y, q_xyzw.z);
    const float len = glm::length(q);
    if (!(len > 1e-12f)) invalid(where + " is the zero quaternion");
    glm::mat4 m = glm::mat4_cast(q / len);
    m[0] *= s.x;
    m[1] *= s.y;
    m[2] *= s.z;
    m[3] = glm::vec4(t, 1.0f);
    return m;
}

/// EXT_mesh_gpu_instancing: the node's mesh drawn once per element of its
/// TRANSLATION, ROTATION and SCALE accessors, each in the node's space.
std::vector<glm::mat4> gpu_instances(const tinygltf::Model& m, const tinygltf::Value& ext, const std::string& path,
                                     std::size_t max_count) {
    if (!ext.IsObject() || !ext.Has("attributes") || !ext.Get("attributes").IsObject())
        invalid(path + ".attributes is missing or not an object");
    const tinygltf::Value& attributes = ext.Get("attributes");
    std::size_t count = 0;
    bool any = false;
    auto read = [&](const char* key, int type, const std::vector<int>& components) -> std::vector<glm::vec4> {
        if (!attributes.Has(key)) return {};
        const tinygltf::Value& v = attributes.Get(key);
        const std::string what = path + ".attributes." + key;
        if (!v.IsInt() || v.GetNumberAsInt() < 0) invalid(what + " is not an accessor index");
        const ElementView view = checked_view(m, v.GetNumberAsInt(), what.c_str(), type, components, max_count);
        if (view.component_type != TINYGLTF_COMPONENT_TYPE_FLOAT && !view.normalized)
            invalid(what + " has integer components that are not normalized; rotations may be only normalized "
                           "BYTE or SHORT");
        if (any && view.count != count)
            invalid(what + " has " + std::to_string(view.count) + " elements, but the other attributes have " +
                    std::to_string(count));
        any = true;
        count = view.count;
        std::vector<glm::vec4> out;
        if (type == TINYGLTF_TYPE_VEC4) {
            out = read_vectors<4>(view, what);
        } else {
            for (const glm::vec3& x : read_vectors<3>(view, what)) out.emplace_back(x, 0.0f);
        }
        return out;
    };
    const std::vector<glm::vec4> t = read("TRANSLATION", TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT});
    const std::vector<glm::vec4> r = read("ROTATION", TINYGLTF_TYPE_VEC4,
                                          {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE,
                                           TINYGLTF_COMPONENT_TYPE_SHORT});
    const std::vector<glm::vec4> s = read("SCALE", TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT});
    if (!any) invalid(path + ".attributes has none of TRANSLATION, ROTATION and SCALE");
    std::vector<glm::mat4> out;
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i)
        out.push_back(trs(t.empty() ? glm::vec3(0.0f) : glm::vec3(t[i]), r.empty() ? glm::vec4(0, 0, 0, 1) : r[i],
                          s.empty() ? glm::vec3(1.0f) : glm::vec3(s[i]),
                          json_index(path + ".attributes.ROTATION", i)));
    return out;
}

// ------------------------------------------------------------------ cameras and lights

void convert_cameras(const tinygltf::Model& m, Model& out) {
    for (std::size_t i = 0; i < m.cameras.size(); ++i) {
        const tinygltf::Camera& c = m.cameras[i];
        const std::string path = json_index("cameras", i);
        Camera cam;
        auto positive = [&](double v, const std::string& key) {
            if (!(std::isfinite(v) && v > 0 && v < 1e30)) invalid(path + "." + key + " must be a positive number");
            return static_cast<float>(v);
        };
        if (c.type == "perspective") {
            const tinygltf::PerspectiveCamera& p = c.perspective;
            cam.yfov = positive(p.yfov, "perspective.yfov");
            if (!(cam.yfov < 3.14159f)) invalid(path + ".perspective.yfov must be less than pi");
            cam.znear = positive(p.znear, "perspective.znear");
            if (p.aspectRatio != 0) cam.aspect = positive(p.aspectRatio, "perspective.aspectRatio");
            if (p.zfar != 0) {
                cam.zfar = positive(p.zfar, "perspective.zfar");
                if (!(cam.zfar > cam.znear)) invalid(path + ".perspective.zfar must be greater than znear");
            }
        } else if (c.type == "orthographic") {
            const tinygltf::OrthographicCamera& o = c.orthographic;
            cam.perspective = false;
            auto nonzero = [&](double v, const std::string& key) {
                if (!(std::isfinite(v) && v != 0 && std::fabs(v) < 1e30)) invalid(path + "." + key + " must be a non-zero number");
                return static_cast<float>(v);
            };
            cam.xmag = nonzero(o.xmag, "orthographic.xmag");
            cam.ymag = nonzero(o.ymag, "orthographic.ymag");
            if (!(std::isfinite(o.znear) && o.znear >= 0)) invalid(path + ".orthographic.znear must be 0 or more");
            cam.znear = static_cast<float>(o.znear);
            cam.zfar = positive(o.zfar, "orthographic.zfar");
            if (!(cam.zfar > cam.znear)) invalid(path + ".orthographic.zfar must be greater than znear");
        } else {
            invalid(path + ".type is \"" + c.type + "\"; glTF cameras are \"perspective\" or \"orthographic\"");
        }
        if (c.extras.IsObject() && c.extras.Has("glim_clip_from_scene")) {
            const tinygltf::Value& v = c.extras.Get("glim_clip_from_scene");
            if (!v.IsArray() || v.ArrayLen() != 16) invalid(path + ".extras.glim_clip_from_scene is not 16 numbers");
            glm::mat4 p;
            for (int k = 0; k < 16; ++k) {
                const tinygltf::Value& e = v.Get(k);
                if (!e.IsNumber() || !std::isfinite(e.GetNumberAsDouble()))
                    invalid(path + ".extras.glim_clip_from_scene is not 16 finite numbers");
                glm::value_ptr(p)[k] = static_cast<float>(e.GetNumberAsDouble());
            }
            cam.clip_from_scene = p;
        }
        out.cameras.push_back(cam);
    }
}

/// The KHR_lights_punctual light node `n` places, if any.
std::optional<PunctualLight> node_light(const tinygltf::Model& m, const tinygltf::Node& n, int index) {
    auto ext = n.extensions.find("KHR_lights_punctual");
    if (ext == n.extensions.end()) return std::nullopt;
    const std::string path = json_index("nodes", static_cast<std::size_t>(index)) + ".extensions.KHR_lights_punctual";
    if (!ext->second.IsObject() || !ext->second.Has("light") || !ext->second.Get("light").IsInt())
        invalid(path + ".light is missing or not an integer");
    const int li = ext->second.Get("light").GetNumberAsInt();
    if (li < 0 || static_cast<std::size_t>(li) >= m.lights.size())
        invalid(path + ".light is " + std::to_string(li) + ", but the file has " + std::to_string(m.lights.size()) +
                " lights");
    const tinygltf::Light& src = m.lights[static_cast<std::size_t>(li)];
    const std::string lpath = "extensions.KHR_lights_punctual.lights[" + std::to_string(li) + "]";
    PunctualLight l;
    l.path = json_index("nodes", static_cast<std::size_t>(index));
    if (src.type == "directional") l.kind = PunctualLight::Kind::directional;
    else if (src.type == "point") l.kind = PunctualLight::Kind::point;
    else if (src.type == "spot") l.kind = PunctualLight::Kind::spot;
    else invalid(lpath + ".type is \"" + src.type + "\"; it must be directional, point or spot");
    if (!src.color.empty()) {
        if (src.color.size() != 3) invalid(lpath + ".color is not 3 numbers");
        for (int c = 0; c < 3; ++c) {
            if (!(std::isfinite(src.color[c]) && src.color[c] >= 0)) invalid(lpath + ".color is not 3 numbers of 0 or more");
            l.color[c] = static_cast<float>(src.color[c]);
        }
    }
    auto finite_nonneg = [&](double v, const char* key) {
        if (!(std::isfinite(v) && v >= 0 && v < 1e30)) invalid(lpath + "." + key + " must be a number of 0 or more");
        return static_cast<float>(v);
    };
    l.intensity = finite_nonneg(src.intensity, "intensity");
    l.range = finite_nonneg(src.range, "range");
    if (l.kind == PunctualLight::Kind::spot) {
        l.inner_cone = finite_nonneg(src.spot.innerConeAngle, "spot.innerConeAngle");
        l.outer_cone = finite_nonneg(src.spot.outerConeAngle, "spot.outerConeAngle");
        if (!(l.outer_cone > 0 && l.outer_cone <= 1.5707964f && l.inner_cone < l.outer_cone))
            invalid(lpath + ".spot needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
    }
    l.gl = exact_gl_light(src.extras, lpath);
    return l;
}

struct Walker {
    const tinygltf::Model& m;
    Model& out;
    const LoadLimits& limits;
    MeshReader& reader;
    std::vector<std::uint8_t> on_path;  // cycle detection
    std::map<std::pair<int, std::vector<double>>, std::uint32_t> morphed;  // meshes under a node's own weights

    /// The mesh to draw for node `n`: the mesh itself, or a copy under the node's own morph weights.
    std::uint32_t mesh_for(const tinygltf::Node& n, int index) {
        if (n.weights.empty() || n.weights == m.meshes[n.mesh].weights) return static_cast<std::uint32_t>(n.mesh);
        reader.check_weights(static_cast<std::size_t>(n.mesh), n.weights, json_index("nodes", index) + ".weights");
        const auto key = std::make_pair(n.mesh, n.weights);
        if (auto it = morphed.find(key); it != morphed.end()) return it->second;
        out.meshes.push_back(reader.mesh(static_cast<std::size_t>(n.mesh), n.weights));
        const auto added = static_cast<std::uint32_t>(out.meshes.size() - 1);
        morphed.emplace(key, added);
        return added;
    }

    void place(const glm::mat4& scene_from_mesh, std::uint32_t mesh) {
        if (out.instances.size() >= limits.max_instances)
            invalid("the node hierarchy places more than glim's limit of " + std::to_string(limits.max_instances) +
                    " meshes");
        out.instances.push_back({scene_from_mesh, mesh});
    }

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
        if (n.camera >= 0) {
            if (static_cast<std::size_t>(n.camera) >= out.cameras.size())
                invalid(where + " refers to camera " + std::to_string(n.camera) + ", but the file has " +
                        std::to_string(out.cameras.size()));
            Camera& cam = out.cameras[static_cast<std::size_t>(n.camera)];
            if (!cam.scene_from_camera) cam.scene_from_camera = scene_from_node;
        }
        if (std::optional<PunctualLight> light = node_light(m, n, index)) {
            light->scene_from_light = scene_from_node;
            out.lights.push_back(*light);
        }
        if (n.mesh >= 0) {
            if (static_cast<std::size_t>(n.mesh) >= m.meshes.size())
                invalid(where + " refers to mesh " + std::to_string(n.mesh) + ", but the file has " +
                        std::to_string(m.meshes.size()));
            if (n.skin >= 0) reader.omissions.skins.add(json_index("nodes", index));
            const std::uint32_t mesh = mesh_for(n, index);
            if (auto ext = n.extensions.find("EXT_mesh_gpu_instancing"); ext != n.extensions.end()) {
                const std::string path = json_index("nodes", index) + ".extensions.EXT_mesh_gpu_instancing";
                for (const glm::mat4& node_from_instance : gpu_instances(m, ext->second, path, limits.max_instances))
                    place(scene_from_node * node_from_instance, mesh);
            } else {
                place(scene_from_node, mesh);
            }
        }
        on_path[index] = 1;
        for (int child : n.children) visit(child, scene_from_node, depth + 1);
        on_path[index] = 0;
    }
};

void convert_scene(const tinygltf::Model& m, Model& out, const LoadLimits& limits, MeshReader& reader, int chosen) {
    std::vector<int> roots;
    std::string scene_name = "the file";
    if (chosen >= 0 && static_cast<std::size_t>(chosen) >= m.scenes.size())
        invalid("there is no scene " + std::to_string(chosen) + ": the file has " + std::to_string(m.scenes.size()));
    if (!m.scenes.empty()) {
        const int s = chosen >= 0 ? chosen : m.defaultScene < 0 ? 0 : m.defaultScene;
        if (static_cast<std::size_t>(s) >= m.scenes.size())
            invalid("the default scene is scene " + std::to_string(s) + ", but the file has " +
                    std::to_string(m.scenes.size()));
        roots = m.scenes[s].nodes;
        scene_name = std::string(chosen >= 0 ? "" : "the default scene, ") +
                     json_index("scenes", static_cast<std::size_t>(s)) + (chosen >= 0 ? "" : ",");
    } else {
        // No scene: draw every node that is no other node's child.
        std::vector<std::uint8_t> is_child(m.nodes.size(), 0);
        for (const tinygltf::Node& n : m.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size()) is_child[c] = 1;
        for (std::size_t i = 0; i < m.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
    }
    Walker w{m, out, limits, reader, std::vector<std::uint8_t>(m.nodes.size(), 0), {}};
    for (int r : roots) w.visit(r, glm::mat4(1.0f), 0);
    if (roots.empty()) out.warnings.push_back(scene_name + " has no nodes; nothing is drawn");
    else if (out.instances.empty()) out.warnings.push_back(scene_name + " places no meshes; nothing is drawn");
}

// ------------------------------------------------------------------ preflight

/// The extensions glim implements. Any other is refused when the file requires
/// it and named in a warning when the file only uses it.
constexpr std::string_view supported_extensions[] = {"KHR_mesh_quantization", "KHR_materials_unlit",
                                                      "EXT_mesh_gpu_instancing", "KHR_lights_punctual"};

constexpr std::string_view unsupported_version = "glTF 1.0 is not supported; convert to 2.0";

bool is_supported_extension(std::string_view name) {
    return std::find(std::begin(supported_extensions), std::end(supported_extensions), name) !=
           std::end(supported_extensions);
}

/// What the raw JSON says that tinygltf would drop or take on trust.
struct Preflight {
    bool quantization = false;  // KHR_mesh_quantization is listed
    std::vector<std::string> buffer_paths;
    std::vector<std::string> warnings;
};

const JsonValue* member(const JsonValue* o, std::string_view key) {
    return o && o->is_object() ? o->find(key) : nullptr;
}

std::string describe(const JsonValue& v) {
    switch (v.kind) {
        case JsonValue::Kind::number: return std::string(v.raw);
        case JsonValue::Kind::string: {
            const std::string text = v.string();
            return "\"" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) + "\"";
        }
        case JsonValue::Kind::boolean: return v.boolean ? "true" : "false";
        case JsonValue::Kind::null: return "null";
        case JsonValue::Kind::array: return "an array";
        case JsonValue::Kind::object: return "an object";
    }
    return "a value";
}

/// tinygltf silently reads a negative or fractional offset, length or index as
/// absent, which draws the wrong bytes; glim refuses it instead.
void check_whole(const JsonValue* v, const std::string& path) {
    if (!v || (v->is_number() && v->integer && v->number >= 0)) return;
    invalid(path + " is " + describe(*v) + ", but it must be an integer of 0 or more");
}

void check_whole_items(const JsonValue* array, const std::string& path) {
    if (!array || !array->is_array()) return;
    for (std::size_t i = 0; i < array->items.size(); ++i) check_whole(&array->items[i], json_index(path, i));
}

void check_whole_members(const JsonValue* object, const std::string& path) {
    if (!object || !object->is_object()) return;
    for (const auto& [key, v] : object->members) check_whole(&v, path + "." + key);
}

/// `keys` of every element of the top-level array `name`.
void check_wholes(const JsonValue& root, const char* name, std::initializer_list<const char*> keys) {
    const JsonValue* array = member(&root, name);
    if (!array || !array->is_array()) return;
    for (std::size_t i = 0; i < array->items.size(); ++i)
        for (const char* key : keys) check_whole(member(&array->items[i], key), json_index(name, i) + "." + key);
}

void check_indices_and_sizes(const JsonValue& root) {
    check_whole(member(&root, "scene"), "scene");
    check_wholes(root, "accessors", {"bufferView", "byteOffset", "componentType", "count"});
    check_wholes(root, "bufferViews", {"buffer", "byteOffset", "byteLength", "byteStride"});
    check_wholes(root, "buffers", {"byteLength"});
    check_wholes(root, "nodes", {"camera", "mesh", "skin"});
    if (const JsonValue* nodes = member(&root, "nodes"); nodes && nodes->is_array())
        for (std::size_t i = 0; i < nodes->items.size(); ++i)
            check_whole_items(member(&nodes->items[i], "children"), json_index("nodes", i) + ".children");
    if (const JsonValue* scenes = member(&root, "scenes"); scenes && scenes->is_array())
        for (std::size_t i = 0; i < scenes->items.size(); ++i)
            check_whole_items(member(&scenes->items[i], "nodes"), json_index("scenes", i) + ".nodes");
    const JsonValue* meshes = member(&root, "meshes");
    if (!meshes || !meshes->is_array()) return;
    for (std::size_t i = 0; i < meshes->items.size(); ++i) {
        const JsonValue* prims = member(&meshes->items[i], "primitives");
        if (!prims || !prims->is_array()) continue;
        for (std::size_t k = 0; k < prims->items.size(); ++k) {
            const JsonValue& p = prims->items[k];
            const std::string path = json_index(json_index("meshes", i) + ".primitives", k);
            for (const char* key : {"indices", "material", "mode"}) check_whole(member(&p, key), path + "." + key);
            check_whole_members(member(&p, "attributes"), path + ".attributes");
            if (const JsonValue* targets = member(&p, "targets"); targets && targets->is_array())
                for (std::size_t t = 0; t < targets->items.size(); ++t)
                    check_whole_members(&targets->items[t], json_index(path + ".targets", t));
        }
    }
}

void check_version(const JsonValue& root) {
    const JsonValue* version = member(member(&root, "asset"), "version");
    if (!version)
        invalid(std::string(unsupported_version) + " (the file has no asset.version, which every glTF 2.0 file has)");
    if (!version->is_string()) invalid("asset.version is " + describe(*version) + ", but it must be a string such as \"2.0\"");
    const std::string text = version->string();
    const std::string major = text.substr(0, text.find('.'));
    if (major == "1" || major == "0") invalid(std::string(unsupported_version) + " (asset.version is \"" + text + "\")");
    if (major != "2") invalid("asset.version is \"" + text + "\"; glim reads glTF 2.0");
}

std::vector<std::string> string_items(const JsonValue* array) {
    std::vector<std::string> out;
    if (array && array->is_array())
        for (const JsonValue& v : array->items)
            if (v.is_string()) out.push_back(v.string());
    return out;
}

/// "A", "A and B", "A, B and C".
std::string join_names(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
        out += names[i];
    }
    return out;
}

void check_extensions(const JsonValue& root, Preflight& pre) {
    const std::vector<std::string> required = string_items(member(&root, "extensionsRequired"));
    const std::vector<std::string> used = string_items(member(&root, "extensionsUsed"));
    auto add_unique = [](std::vector<std::string>& list, const std::string& name) {
        if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
    };
    std::vector<std::string> missing, ignored;
    for (const std::string& name : required)
        if (!is_supported_extension(name)) add_unique(missing, name);
    if (!missing.empty())
        invalid(std::string(missing.size() == 1 ? "requires extension " : "requires extensions ") + join_names(missing) +
                ", which glim does not support");
    for (const std::string& name : used)
        if (!is_supported_extension(name)) add_unique(ignored, name);
    if (!ignored.empty())
        pre.warnings.push_back(std::string(ignored.size() == 1 ? "uses extension " : "uses extensions ") +
                               join_names(ignored) + ", which glim does not support; drawn without " +
                               (ignored.size() == 1 ? "it" : "them"));
    for (const std::vector<std::string>* list : {&required, &used})
        for (const std::string& name : *list) pre.quantization = pre.quantization || name == "KHR_mesh_quantization";
}

/// tinygltf's reading of a buffer URI: '+' is a space and %XX a byte, then
/// joined to the base directory with one '/'.
std::string buffer_file_path(const std::string& base_dir, const std::string& uri) {
    std::string decoded;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            decoded += ' ';
        } else if (uri[i] == '%' && i + 2 < uri.size()) {
            auto hex = [](char c) {
                if (c >= '0' && c <= '9') return c - '0';
                if (c >= 'a' && c <= 'f') return c - 'a' + 10;
                if (c >= 'A' && c <= 'F') return c - 'A' + 10;
                return 0;
            };
            decoded += static_cast<char>((hex(uri[i + 1]) << 4) | hex(uri[i + 2]));
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    if (base_dir.empty()) return decoded;
    return base_dir.back() == '/' ? base_dir + decoded : base_dir + "/" + decoded;
}

void check_buffers(const JsonValue& root, const std::string& base_dir, Preflight& pre) {
    const JsonValue* buffers = member(&root, "buffers");
    if (!buffers || !buffers->is_array()) return;
    for (std::size_t i = 0; i < buffers->items.size(); ++i) {
        const std::string path = json_index("buffers", i);
        const JsonValue* uri = member(&buffers->items[i], "uri");
        if (!uri) continue;  // the .glb's own binary chunk
        if (!uri->is_string()) invalid(path + ".uri is " + describe(*uri) + ", but it must be a string");
        const std::string text = uri->string();
        if (text.empty()) continue;  // tinygltf says what is missing
        if (text.rfind("data:", 0) == 0) {
            if (!tinygltf::IsDataURI(text))
                invalid(path + ".uri is a data URI glim cannot decode: it must start with "
                               "data:application/octet-stream;base64, or data:application/gltf-buffer;base64,");
            continue;
        }
        const std::string file = buffer_file_path(base_dir, text);
        const std::string names =
            path + ".uri \"" + text + "\" names " + std::filesystem::path(file).lexically_normal().string();
        std::error_code ec;
        const std::filesystem::file_status st = std::filesystem::status(file, ec);
        if (!std::filesystem::exists(st)) invalid(names + ", which does not exist");
        if (std::filesystem::is_directory(st)) invalid(names + ", which is a directory, not a file");
        if (!std::filesystem::is_regular_file(st))
            invalid(names + ", which is not a regular file (a device, pipe or socket)");
        const JsonValue* length = member(&buffers->items[i], "byteLength");
        const std::uintmax_t size = std::filesystem::file_size(file, ec);
        if (length && length->is_number() && !ec && static_cast<double>(size) != length->number)
            invalid(names + ", which has " + std::to_string(size) + " bytes, but " + path + ".byteLength is " +
                    std::string(length->raw));
        pre.buffer_paths.push_back(file);
    }
}

std::uint32_t read_u32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(k)]);
    return v;
}

/// The JSON chunk of a .glb, or an empty view when the header is malformed
/// (tinygltf then says so).
std::string_view glb_json(const std::string& bytes) {
    if (bytes.size() < 20 || read_u32(bytes, 16) != 0x4E4F534Au) return {};
    const std::uint32_t length = read_u32(bytes, 12);
    if (length > bytes.size() - 20) return {};
    std::string_view json(bytes.data() + 20, length);
    while (!json.empty() && json.back() == '\0') json.remove_suffix(1);
    return json;
}

/// Checks the file's JSON before tinygltf parses it: nesting depth (tinygltf
/// recurses without a bound), the glTF version, extensions, integers tinygltf
/// would silently drop, and external buffer files.
Preflight preflight(const std::string& bytes, bool binary, const std::string& base_dir, const LoadLimits& limits) {
    if (binary && bytes.size() >= 8 && read_u32(bytes, 4) == 1)
        invalid(std::string(unsupported_version) + " (the .glb header says version 1)");
    const std::string_view text = binary ? glb_json(bytes) : std::string_view(bytes);
    if (const std::optional<std::size_t> at = json_too_deep(text, limits.max_json_depth))
        invalid("the JSON nests arrays and objects deeper than glim's limit of " +
                std::to_string(limits.max_json_depth) + " (at " + json_position(text, *at) +
                "); no glTF file needs that many");
    Preflight pre;
    const std::optional<JsonValue> root = parse_json(text, limits.max_json_depth);
    if (!root || !root->is_object()) return pre;  // tinygltf says what is wrong with it
    check_version(*root);
    check_extensions(*root, pre);
    check_indices_and_sizes(*root);
    check_buffers(*root, base_dir, pre);
    return pre;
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

/// Runs f; the loader's own errors (Invalid) and exhausted memory become `error`, named
/// after the file. Returns whether f completed.
template <class F>
bool reporting_invalid(const std::string& name, std::string& error, F&& f) {
    try {
        f();
        return true;
    } catch (const Invalid& e) {
        error = name + ": " + e.reason;
    } catch (const std::bad_alloc&) {
        error = name + ": out of memory";
    }
    return false;
}

}  // namespace

std::optional<Model> load_gltf_bytes(const std::string& name, const std::string& bytes, const std::string& base_dir,
                                     std::string& error, const LoadLimits& limits, int scene) {
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
        error = name + ": the file is too large";
        return std::nullopt;
    }
    const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    Preflight pre;
    if (!reporting_invalid(name, error, [&] { pre = preflight(bytes, binary, base_dir, limits); })) return std::nullopt;
    tinygltf::TinyGLTF loader;
    FsContext fs_ctx{limits.max_file_bytes, pre.buffer_paths};
    loader.SetFsCallbacks({&fs_exists, &fs_expand, &fs_read, &fs_write, &fs_ctx});
    loader.SetImageLoader(&skip_image, nullptr);
    tinygltf::Model model;
    std::string err, warn;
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
    out.warnings = pre.warnings;
    const bool converted = reporting_invalid(name, error, [&] {
        convert_materials(model, out);
        convert_cameras(model, out);
        Omissions omissions;
        MeshReader reader{model, limits, pre.quantization, limits.max_vertices, omissions};
        convert_meshes(reader, out);
        convert_scene(model, out, limits, reader, scene);
        omissions.report(out);
    });
    if (!converted) return std::nullopt;
    return out;
}

std::optional<Model> load_gltf(const std::string& path, std::string& error, const LoadLimits& limits, int scene) {
    std::string bytes, why;
    if (!read_file(path, limits.max_file_bytes, bytes, why)) {
        error = path + ": " + why;
        return std::nullopt;
    }
    std::filesystem::path dir = std::filesystem::path(path).parent_path();
    return load_gltf_bytes(path, bytes, dir.empty() ? std::string(".") : dir.string(), error, limits, scene);
}

}  // namespace glim::gltf
