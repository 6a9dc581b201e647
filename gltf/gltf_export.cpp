#include "gltf/gltf_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <unordered_map>

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf/gltf_materials.hpp"

namespace glim::gltf {

namespace {

using tinygltf::Value;

Value number(double d) { return Value(d); }

template <int N>
Value numbers(const glm::vec<N, float>& v) {
    Value::Array a;
    for (int i = 0; i < N; ++i) a.push_back(number(v[i]));
    return Value(std::move(a));
}

template <int N>
std::vector<double> doubles(const glm::vec<N, float>& v) {
    std::vector<double> d;
    for (int i = 0; i < N; ++i) d.push_back(v[i]);
    return d;
}

bool same(const render::Material& a, const render::Material& b) {
    return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular && a.emission == b.emission &&
           a.shininess == b.shininess;
}

/// The unit quaternion (x, y, z, w) turning -Z into the unit vector d.
std::vector<double> rotation_from_minus_z(const glm::vec3& d) {
    const glm::dvec3 a(0, 0, -1), b(d);
    const double c = glm::dot(a, b);
    if (c < -1.0 + 1e-9) return {1, 0, 0, 0};  // d = +Z: half a turn about X
    // q = (a x b, 1 + a.b) normalized is the rotation by the angle between them.
    glm::dvec3 axis = glm::cross(a, b);
    double w = 1.0 + c;
    const double len = std::sqrt(glm::dot(axis, axis) + w * w);
    axis /= len;
    w /= len;
    return {axis.x, axis.y, axis.z, w};
}

/// The material GL lit this batch with: glColorMaterial replaces the tracked
/// parameters by the vertex colour (taken from the batch's first vertex).
render::Material effective_material(const render::RenderState& st, const glm::vec4& first_color) {
    render::Material m = st.front;
    if (!st.color_material || !st.color_material_front) return m;
    switch (st.color_material_mode) {
        case render::ColorMaterialMode::ambient: m.ambient = first_color; break;
        case render::ColorMaterialMode::diffuse: m.diffuse = first_color; break;
        case render::ColorMaterialMode::specular: m.specular = first_color; break;
        case render::ColorMaterialMode::emission: m.emission = first_color; break;
        case render::ColorMaterialMode::ambient_and_diffuse: m.ambient = m.diffuse = first_color; break;
    }
    return m;
}

/// The draw commands of one viewport, and the state it was last drawn with.
struct ViewportGroup {
    render::Viewport viewport;
    std::vector<const render::Command*> commands;
    const render::RenderState* last = nullptr;
};

bool same_viewport(const render::Viewport& a, const render::Viewport& b) {
    return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}

/// Winds each triangle counter-clockwise as seen from where the sum of its
/// vertex normals points; a triangle whose normals do not say (zero area, or
/// normals across its plane) keeps GL's front (`cw`: GL_CW was the front).
/// Turning a triangle swaps its first two corners, so that the third, whose
/// colour flat shading takes, stays third.
void wind_by_normals(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                     std::vector<std::uint32_t>& indices, bool cw) {
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
        const glm::vec3 face = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
        const float along = glm::dot(face, normals[a] + normals[b] + normals[c]);
        const bool flip = std::isfinite(along) && along != 0.0f ? along < 0.0f : cw;
        if (flip) std::swap(indices[t], indices[t + 1]);
    }
}

class Builder {
  public:
    Builder(const render::Scene& scene, const ExportOptions& options, std::vector<std::string>& notes)
        : scene_(scene), options_(options), notes_(notes) {
        model_.asset.version = "2.0";
        model_.asset.generator = "glim export";
        model_.buffers.emplace_back();
    }

    tinygltf::Model build() {
        std::vector<ViewportGroup> groups = viewport_groups();
        for (const render::Command& c : scene_.commands)
            if (c.kind == render::Command::Kind::accum) note("the accumulation buffer is not exported");
        if (groups.size() > 1)
            note("the script drew in " + std::to_string(groups.size()) +
                 " viewports: each is its own glTF scene with its own camera and lights; the default scene is the first");
        for (std::size_t g = 0; g < groups.size(); ++g) add_scene(groups[g], g, groups.size());
        if (model_.scenes.empty()) {
            // A valid file that draws nothing: tinygltf writes a scene without members as null.
            tinygltf::Scene empty;
            empty.name = "nothing drawn";
            model_.scenes.push_back(std::move(empty));
        }
        model_.defaultScene = 0;
        return std::move(model_);
    }

  private:
    const render::RenderState* command_state(const render::Command& c) const {
        switch (c.kind) {
            case render::Command::Kind::draw:
                return c.index < scene_.batches.size() ? &scene_.states[scene_.batches[c.index].state] : nullptr;
            case render::Command::Kind::lines:
                return c.index < scene_.line_batches.size() ? &scene_.states[scene_.line_batches[c.index].state]
                                                            : nullptr;
            case render::Command::Kind::points:
                return c.index < scene_.point_batches.size() ? &scene_.states[scene_.point_batches[c.index].state]
                                                             : nullptr;
            case render::Command::Kind::clear: return nullptr;
            case render::Command::Kind::accum: return nullptr;
        }
        return nullptr;
    }

    /// The drawing commands grouped by viewport, in the order each viewport was first drawn in.
    std::vector<ViewportGroup> viewport_groups() const {
        std::vector<ViewportGroup> groups;
        for (const render::Command& c : scene_.commands) {
            const render::RenderState* st = command_state(c);
            if (!st) continue;
            auto it = std::find_if(groups.begin(), groups.end(),
                                   [&](const ViewportGroup& g) { return same_viewport(g.viewport, st->viewport); });
            if (it == groups.end()) {
                groups.push_back({st->viewport, {}, nullptr});
                it = groups.end() - 1;
            }
            it->commands.push_back(&c);
            it->last = st;
        }
        if (groups.empty() && !scene_.states.empty()) groups.push_back({scene_.states.back().viewport, {}, &scene_.states.back()});
        return groups;
    }

    void add_scene(const ViewportGroup& group, std::size_t index, std::size_t count) {
        tinygltf::Scene s;
        const std::size_t first_node = model_.nodes.size();
        box_.reset();
        for (const render::Command* c : group.commands) add_command(*c);
        if (group.last) {
            add_camera(*group.last, group.viewport);
            add_lights(*group.last);
        }
        for (std::size_t i = first_node; i < model_.nodes.size(); ++i) s.nodes.push_back(static_cast<int>(i));
        if (count > 1) {
            const render::Viewport& v = group.viewport;
            s.name = "viewport " + std::to_string(index) + " (" + std::to_string(v.x) + ", " + std::to_string(v.y) +
                     ", " + std::to_string(v.width) + "x" + std::to_string(v.height) + ")";
        }
        if (group.last) s.extras = Value(scene_extras(*group.last, group.viewport));
        model_.scenes.push_back(std::move(s));
    }

    void add_command(const render::Command& c) {
        if (const render::RenderState* st = command_state(c)) {
            const render::FragmentState& f = st->fragment;
            if (f.any_per_fragment() || f.scissor_test || f.offset_fill)
                note("per-fragment operations (blending, fog, alpha and stencil tests, logic op, colour mask, "
                     "scissor, polygon offset) are not exported");
            if (st->texture_unit.texture >= 0) note("textures are not exported yet: textured geometry is written untextured");
        }
        if (c.kind == render::Command::Kind::lines) {
            const render::PrimitiveBatch& p = scene_.line_batches[c.index];
            if (p.count == 0 || scene_.line_indices.size() < 2 * (std::size_t{p.first} + p.count)) return;
            line_note();
            add_primitives(scene_.line_indices.data() + 2 * std::size_t{p.first}, 2 * std::size_t{p.count}, p.state,
                           p.source_line, p.source_column, TINYGLTF_MODE_LINE);
        } else if (c.kind == render::Command::Kind::points) {
            const render::PrimitiveBatch& p = scene_.point_batches[c.index];
            if (p.count == 0 || scene_.point_indices.size() < std::size_t{p.first} + p.count) return;
            line_note();
            add_primitives(scene_.point_indices.data() + p.first, p.count, p.state, p.source_line, p.source_column,
                           TINYGLTF_MODE_POINTS);
        } else if (c.kind == render::Command::Kind::draw) {
            const render::DrawBatch& b = scene_.batches[c.index];
            if (b.index_count == 0) return;
            add_primitives(scene_.indices.data() + b.first_index, b.index_count, b.state, b.source_line,
                           b.source_column, TINYGLTF_MODE_TRIANGLES);
        }
    }

    void line_note() {
        note("points and lines are exported as glTF POINTS and LINES: viewers draw them one pixel wide, "
             "without glLineWidth, glPointSize or stipple");
    }

    std::string node_name(std::uint32_t line, std::uint32_t column) const {
        std::string call = options_.call_name ? options_.call_name(line, column) : std::string();
        if (call.empty()) call = "draw";
        return call + " (line " + std::to_string(line) + ")";
    }

  private:
    void note(std::string s) {
        if (std::find(notes_.begin(), notes_.end(), s) == notes_.end()) notes_.push_back(std::move(s));
    }

    int add_view(const void* data, std::size_t size, int target) {
        std::vector<unsigned char>& buf = model_.buffers[0].data;
        while (buf.size() % 4) buf.push_back(0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buf.size();
        v.byteLength = size;
        v.target = target;
        const auto* bytes = static_cast<const unsigned char*>(data);
        buf.insert(buf.end(), bytes, bytes + size);
        model_.bufferViews.push_back(v);
        return static_cast<int>(model_.bufferViews.size() - 1);
    }

    int add_accessor(int view, int component, int type, std::size_t count) {
        tinygltf::Accessor a;
        a.bufferView = view;
        a.componentType = component;
        a.type = type;
        a.count = count;
        model_.accessors.push_back(a);
        return static_cast<int>(model_.accessors.size() - 1);
    }

    int material_index(const render::Material& m, bool two_side) {
        for (std::size_t i = 0; i < materials_.size(); ++i)
            if (same(materials_[i], m) && model_.materials[i].doubleSided == two_side &&
                model_.materials[i].extensions.empty())
                return static_cast<int>(i);
        const PbrMaterial p = gltf_material_from_gl(m);
        tinygltf::Material t;
        t.name = "material" + std::to_string(materials_.size());
        t.pbrMetallicRoughness.baseColorFactor = doubles(p.base_color);
        t.pbrMetallicRoughness.metallicFactor = p.metallic;
        t.pbrMetallicRoughness.roughnessFactor = p.roughness;
        t.emissiveFactor = doubles(p.emissive);
        t.doubleSided = two_side;
        Value::Object gl;
        gl["ambient"] = numbers(m.ambient);
        gl["diffuse"] = numbers(m.diffuse);
        gl["specular"] = numbers(m.specular);
        gl["emission"] = numbers(m.emission);
        gl["shininess"] = number(m.shininess);
        Value::Object extras;
        extras["glim_gl_material"] = Value(std::move(gl));
        t.extras = Value(std::move(extras));
        model_.materials.push_back(std::move(t));
        materials_.push_back(m);
        return static_cast<int>(materials_.size() - 1);
    }

    /// Geometry GL drew without lighting: KHR_materials_unlit, white, so that
    /// viewers show the vertex colours (COLOR_0) as GL did.
    int unlit_material_index(bool two_side) {
        int& slot = unlit_[two_side ? 1 : 0];
        if (slot >= 0) return slot;
        tinygltf::Material t;
        t.name = two_side ? "unlit (double-sided)" : "unlit";
        t.pbrMetallicRoughness.baseColorFactor = {1, 1, 1, 1};
        t.pbrMetallicRoughness.metallicFactor = 0;
        t.pbrMetallicRoughness.roughnessFactor = 1;
        t.doubleSided = two_side;
        t.extensions["KHR_materials_unlit"] = Value(Value::Object{});
        model_.materials.push_back(std::move(t));
        materials_.emplace_back();  // keeps materials_ parallel to model_.materials
        if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), "KHR_materials_unlit") ==
            model_.extensionsUsed.end())
            model_.extensionsUsed.push_back("KHR_materials_unlit");
        slot = static_cast<int>(model_.materials.size() - 1);
        return slot;
    }

    /// One mesh of `count` scene indices drawn as `mode` (triangles, lines or points).
    void add_primitives(const std::uint32_t* scene_indices, std::size_t count, std::uint32_t state,
                        std::uint32_t source_line, std::uint32_t source_column, int mode) {
        const render::RenderState& st = scene_.states[state];
        const bool triangles = mode == TINYGLTF_MODE_TRIANGLES;
        if (triangles && st.cull && st.cull_mode == render::CullMode::front_and_back) {
            note("a batch drawn with glCullFace(GL_FRONT_AND_BACK) shows nothing and is not exported");
            return;
        }
        // glTF's front faces wind counter-clockwise. Where GL's facing decided
        // what was seen or how it was lit (culling, two-sided lighting), GL's
        // front becomes glTF's; elsewhere GL lit both sides by the normals
        // alone, so each triangle winds to face where its normals point.
        const bool shown_back = triangles && st.cull && st.cull_mode == render::CullMode::front;
        const bool facing_matters = st.cull || (st.lighting && st.light_model.two_side);
        const bool reverse = triangles && facing_matters && ((st.front_face == render::FrontFace::cw) != shown_back);
        // Unlit and double-sided, the winding shows nowhere: kept as drawn.
        const bool by_normals = triangles && !facing_matters && st.lighting;
        const bool double_sided = !st.cull;
        const render::VertexArrays& va = scene_.vertices;
        std::unordered_map<std::uint32_t, std::uint32_t> local;
        std::vector<glm::vec3> positions, normals;
        std::vector<glm::vec4> colors;  // unlit batches: GL's vertex colours, clamped as GL clamps them
        std::vector<std::uint32_t> indices;
        indices.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t v = scene_indices[i];
            auto [it, inserted] = local.try_emplace(v, static_cast<std::uint32_t>(positions.size()));
            if (inserted) {
                const glm::vec4& p = va.position_eye[v];
                if (p.w != 1.0f) note("vertices with w != 1 are exported as (x/w, y/w, z/w)");
                positions.push_back(p.w != 0.0f ? glm::vec3(p) / p.w : glm::vec3(p));
                const glm::vec3& n = va.normal_eye[v];
                const float len = glm::length(n);
                if (std::fabs(len - 1.0f) > 1e-3f)
                    note("normals that are not unit length are normalized (glTF requires unit normals)");
                // Unit already (to float rounding): kept as GL lit with it, bit for bit.
                const bool unit = std::fabs(len - 1.0f) <= 4e-7f;
                normals.push_back(unit ? n : len > 0 && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1));
                if (!st.lighting) colors.push_back(glm::clamp(va.color[v], glm::vec4(0.0f), glm::vec4(1.0f)));
            }
            indices.push_back(it->second);
        }
        if (reverse)
            for (std::size_t t = 0; t + 2 < indices.size(); t += 3) std::swap(indices[t], indices[t + 1]);
        if (by_normals) wind_by_normals(positions, normals, indices, st.front_face == render::FrontFace::cw);
        if (st.light_model.two_side && !same(st.front, st.back))
            note("the back material of two-sided lighting is not exported");

        glm::vec3 lo(positions[0]), hi(positions[0]);
        for (const glm::vec3& p : positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        if (!box_) box_ = std::make_pair(lo, hi);
        box_->first = glm::min(box_->first, lo);
        box_->second = glm::max(box_->second, hi);
        const int pos = add_accessor(add_view(positions.data(), positions.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
                                     TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, positions.size());
        model_.accessors[pos].minValues = {lo.x, lo.y, lo.z};
        model_.accessors[pos].maxValues = {hi.x, hi.y, hi.z};
        const int nor = add_accessor(add_view(normals.data(), normals.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
                                     TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, normals.size());
        const int idx = add_accessor(add_view(indices.data(), indices.size() * sizeof(std::uint32_t),
                                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());

        tinygltf::Primitive prim;
        prim.attributes["POSITION"] = pos;
        prim.attributes["NORMAL"] = nor;
        if (!colors.empty())
            prim.attributes["COLOR_0"] =
                add_accessor(add_view(colors.data(), colors.size() * sizeof(glm::vec4), TINYGLTF_TARGET_ARRAY_BUFFER),
                             TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, colors.size());
        prim.indices = idx;
        prim.mode = mode;
        const glm::vec4 first_color = va.color[scene_indices[0]];
        prim.material = st.lighting ? material_index(effective_material(st, first_color), double_sided)
                                    : unlit_material_index(double_sided);
        tinygltf::Mesh mesh;
        mesh.name = node_name(source_line, source_column);
        mesh.primitives.push_back(std::move(prim));
        model_.meshes.push_back(std::move(mesh));
        tinygltf::Node node;
        node.mesh = static_cast<int>(model_.meshes.size() - 1);
        node.name = model_.meshes.back().name;
        model_.nodes.push_back(std::move(node));
    }

    void add_camera(const render::RenderState& st, const render::Viewport& viewport) {
        const glm::mat4& p = st.clip_from_eye;
        tinygltf::Camera cam;
        tinygltf::Node node;
        node.name = "camera";
        if (p[2][3] == -1.0f && p[3][3] == 0.0f && p[0][0] != 0 && p[1][1] != 0) {
            // glFrustum: p[1][1] = 2n / (t - b) = cot(yfov / 2), p[0][0] = p[1][1] / aspect,
            // p[2][2] = -(f + n) / (f - n), p[3][2] = -2 f n / (f - n).
            cam.type = "perspective";
            cam.perspective.yfov = 2.0 * std::atan(1.0 / std::fabs(p[1][1]));
            cam.perspective.aspectRatio = std::fabs(p[1][1] / p[0][0]);
            cam.perspective.znear = p[3][2] / (p[2][2] - 1.0);
            cam.perspective.zfar = p[3][2] / (p[2][2] + 1.0);
            if (p[2][0] != 0 || p[2][1] != 0) note("an off-centre glFrustum is exported as a centred perspective camera");
        } else if (p[0][3] == 0 && p[1][3] == 0 && p[2][3] == 0 && p[3][3] == 1.0f && p[0][0] != 0 && p[1][1] != 0 &&
                   p[2][2] != 0) {
            // glOrtho: p[0][0] = 2 / (r - l), p[3][0] = -(r + l) / (r - l); likewise y;
            // p[2][2] = -2 / (f - n), p[3][2] = -(f + n) / (f - n).
            cam.type = "orthographic";
            cam.orthographic.xmag = 1.0 / std::fabs(p[0][0]);
            cam.orthographic.ymag = 1.0 / std::fabs(p[1][1]);
            double n = (p[3][2] + 1.0) / p[2][2], f = (p[3][2] - 1.0) / p[2][2];
            if (f < n) {
                // Far before near (the identity projection is glOrtho(-1, 1, -1, 1, 1, -1)):
                // the same box, but glTF needs zfar > znear, so depth runs the other way.
                std::swap(n, f);
                note("the projection puts the far plane before the near one (as the identity does): the camera "
                     "keeps the view volume, but glTF viewers order depth the other way");
            }
            // glTF needs 0 <= znear < zfar; GL allows a negative near plane. Moving
            // the camera back by -n keeps the same volume; so does shifting it to
            // the centre of an off-centre box.
            const double back = n < 0 ? -n : 0.0;
            cam.orthographic.znear = n + back;
            cam.orthographic.zfar = f + back;
            node.translation = {-p[3][0] / p[0][0], -p[3][1] / p[1][1], back};
        } else {
            note("the projection is neither glFrustum nor glOrtho: no camera exported");
            return;
        }
        Value::Object size;
        size["width"] = Value(viewport.width > 0 ? viewport.width : scene_.width);
        size["height"] = Value(viewport.height > 0 ? viewport.height : scene_.height);
        // The exact projection, which the camera's parameters only approximate (glimGLTFCamera uses it).
        Value::Array clip;
        for (int k = 0; k < 16; ++k) clip.push_back(number(glm::value_ptr(p)[k]));
        size["glim_clip_from_scene"] = Value(std::move(clip));
        cam.extras = Value(std::move(size));
        model_.cameras.push_back(cam);
        node.camera = static_cast<int>(model_.cameras.size() - 1);
        model_.nodes.push_back(std::move(node));
    }

    /// glTF's intensity for a GL light whose strongest diffuse channel is `peak`
    /// (see light_units in gltf_export.hpp): lux for a directional light, and
    /// for a positional one the candela whose inverse-square fall-off matches
    /// GL's attenuation at the distance to the middle of what the viewport drew.
    double light_intensity(const render::Light& l, float peak) const {
        const double lux = pi * peak;
        if (l.position_eye.w == 0.0f) return lux;
        const glm::vec3 at = glm::vec3(l.position_eye) / l.position_eye.w;
        double d = 1.0;
        if (box_) {
            const glm::vec3 centre = 0.5f * (box_->first + box_->second);
            d = std::max(static_cast<double>(glm::length(at - centre)),
                         0.5 * static_cast<double>(glm::length(box_->second - box_->first)));
            if (!(d > 0) || !std::isfinite(d)) d = 1.0;
        }
        const double attenuation = l.constant_attenuation + d * (l.linear_attenuation + d * l.quadratic_attenuation);
        if (!(attenuation > 0)) return lux * d * d;  // GL divides by zero here; glTF needs a number
        return lux * d * d / attenuation;
    }

    void add_lights(const render::RenderState& st) {
        for (int i = 0; i < render::max_lights; ++i) {
            const render::Light& l = st.lights[i];
            if (!l.enabled) continue;
            tinygltf::Light out;
            tinygltf::Node node;
            out.name = node.name = "GL_LIGHT" + std::to_string(i);
            const glm::vec3 pos(l.position_eye);
            if (l.position_eye.w == 0.0f) {
                if (glm::length(pos) == 0) {
                    note("a directional light with direction (0, 0, 0) is not exported");
                    continue;
                }
                out.type = "directional";
                node.rotation = rotation_from_minus_z(-glm::normalize(pos));
            } else {
                node.translation = doubles(pos / l.position_eye.w);
                if (l.spot_cutoff != 180.0f) {
                    if (glm::length(l.spot_direction_eye) == 0) {
                        note("a spot light with direction (0, 0, 0) is not exported");
                        continue;
                    }
                    out.type = "spot";
                    // glTF requires 0 <= inner < outer <= pi/2.
                    out.spot.outerConeAngle = std::max(1e-6, l.spot_cutoff * (3.14159265358979323846 / 180.0));
                    out.spot.innerConeAngle = 0.0;
                    node.rotation = rotation_from_minus_z(glm::normalize(l.spot_direction_eye));
                } else {
                    out.type = "point";
                }
                if (l.constant_attenuation != 1 || l.linear_attenuation != 0 || l.quadratic_attenuation != 0)
                    note("GL attenuation has no glTF equivalent: kept in extras.glim_gl_light");
            }
            const glm::vec3 diffuse(l.diffuse);
            const float peak = std::max({diffuse.r, diffuse.g, diffuse.b, 0.0f});
            out.intensity = light_intensity(l, peak);
            out.color = peak > 0 ? doubles(diffuse / peak) : std::vector<double>{1, 1, 1};
            Value::Object gl;
            gl["ambient"] = numbers(l.ambient);
            gl["diffuse"] = numbers(l.diffuse);
            gl["specular"] = numbers(l.specular);
            gl["position_eye"] = numbers(l.position_eye);
            gl["spot_direction_eye"] = numbers(l.spot_direction_eye);
            gl["spot_exponent"] = number(l.spot_exponent);
            gl["spot_cutoff"] = number(l.spot_cutoff);
            gl["constant_attenuation"] = number(l.constant_attenuation);
            gl["linear_attenuation"] = number(l.linear_attenuation);
            gl["quadratic_attenuation"] = number(l.quadratic_attenuation);
            Value::Object extras;
            extras["glim_gl_light"] = Value(std::move(gl));
            out.extras = Value(std::move(extras));
            model_.lights.push_back(std::move(out));
            Value::Object ext;
            ext["light"] = Value(static_cast<int>(model_.lights.size() - 1));
            node.extensions["KHR_lights_punctual"] = Value(std::move(ext));
            model_.nodes.push_back(std::move(node));
        }
    }

    Value::Object scene_extras(const render::RenderState& st, const render::Viewport& viewport) const {
        Value::Object g;
        g["light_model_ambient"] = numbers(st.light_model.ambient);
        g["local_viewer"] = Value(st.light_model.local_viewer);
        g["two_side"] = Value(st.light_model.two_side);
        Value::Array vp;
        for (int v : {viewport.x, viewport.y, viewport.width, viewport.height}) vp.push_back(Value(v));
        g["viewport"] = Value(std::move(vp));
        for (const render::Command& c : scene_.commands)
            if (c.kind == render::Command::Kind::clear && scene_.clears[c.index].color)
                g["clear_color"] = numbers(scene_.clears[c.index].clear_color);
        Value::Object extras;
        extras["glim"] = Value(std::move(g));
        return extras;
    }

    const render::Scene& scene_;
    const ExportOptions& options_;
    std::vector<std::string>& notes_;
    tinygltf::Model model_;
    std::vector<render::Material> materials_;
    int unlit_[2] = {-1, -1};  // the unlit material, one- and double-sided
    std::optional<std::pair<glm::vec3, glm::vec3>> box_;  // what the current scene drew, in eye space
    static constexpr double pi = 3.14159265358979323846;
};

}  // namespace

std::optional<ExportResult> export_gltf(const render::Scene& scene, bool binary, std::string& error,
                                        const ExportOptions& options) {
    ExportResult result;
    try {
        tinygltf::Model model = Builder(scene, options, result.notes).build();
        if (model.buffers[0].data.empty()) model.buffers.clear();
        if (model.meshes.empty()) result.notes.push_back("the script drew no triangles: the export has no meshes");
        std::ostringstream out;
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) {
            error = "tinygltf could not write the glTF";
            return std::nullopt;
        }
        const std::string s = out.str();
        result.bytes.assign(s.begin(), s.end());
    } catch (const std::exception& e) {
        error = std::string("cannot export: ") + e.what();
        return std::nullopt;
    }
    return result;
}

}  // namespace glim::gltf
