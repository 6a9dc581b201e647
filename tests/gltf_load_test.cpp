// The glTF loader (gltf/gltf_load.hpp) on the models of tests/gltf/ and on
// bad files of every kind, the material rule (gltf/gltf_materials.hpp), and
// drawing into GlContext (gltf/gltf_draw.hpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf/gltf_draw.hpp"
#include "gltf/gltf_load.hpp"
#include "gltf/gltf_materials.hpp"
#include "gl/gl_constants.hpp"

using namespace glim;
using namespace glim::gltf;

namespace {

const std::string models = std::string(GLIM_SOURCE_DIR) + "/examples/gltf/";

std::filesystem::path scratch_dir() {
    auto dir = std::filesystem::path(GLIM_BINARY_DIR) / "gltf_load_test";
    std::filesystem::create_directories(dir);
    return dir;
}

std::string write_file(const std::string& name, const std::string& bytes) {
    const auto path = (scratch_dir() / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

Model load_ok(const std::string& path) {
    std::string error;
    std::optional<Model> m = load_gltf(path, error);
    INFO(error);
    REQUIRE(m);
    return *m;
}

glm::vec3 face_normal(const Primitive& p, std::size_t t) {
    const glm::vec3 a = p.positions[p.triangles[3 * t]], b = p.positions[p.triangles[3 * t + 1]],
                    c = p.positions[p.triangles[3 * t + 2]];
    return glm::cross(b - a, c - a);
}

bool near(const glm::mat4& a, const glm::mat4& b, float eps = 1e-6f) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::fabs(a[c][r] - b[c][r]) > eps) return false;
    return true;
}

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = std::uint8_t(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= std::uint8_t(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= std::uint8_t(bytes[i + 2]);
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[v & 63] : '=';
    }
    return out;
}

// A valid file with one triangle: positions (36 bytes), normals (36), three
// UNSIGNED_SHORT indices (6, padded to 8): 80 bytes. Each field of the JSON is
// a token (@NAME@) that a bad-file case may override.
std::string triangle_buffer(float nan_at = 0) {
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, nan_at};
    const float nor[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::uint16_t idx[4] = {0, 1, 2, 0};
    std::string b(80, '\0');
    std::memcpy(b.data(), pos, 36);
    std::memcpy(b.data() + 36, nor, 36);
    std::memcpy(b.data() + 72, idx, 8);
    return b;
}

const char* triangle_template = R"({
  "asset": {"version": "2.0"},
  "scene": @SCENE@,
  "scenes": [{"nodes": [0]}],
  "nodes": @NODES@,
  "meshes": [{"primitives": [{"attributes": {"POSITION": @POS@, "NORMAL": 1}, "indices": 2, "mode": @MODE@ @MATERIAL@}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": @BASE@}}],
  "accessors": [
    {"bufferView": 0, "componentType": @POS_COMPONENT@, "count": @POS_COUNT@, "type": "@POS_TYPE@", "byteOffset": @POS_OFFSET@},
    {"bufferView": 1, "componentType": 5126, "count": @NOR_COUNT@, "type": "VEC3"},
    {"bufferView": 2, "componentType": 5123, "count": @IDX_COUNT@, "type": "SCALAR"}
  ],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": @VIEW0_LENGTH@ @VIEW0_STRIDE@},
    {"buffer": @VIEW1_BUFFER@, "byteOffset": @VIEW1_OFFSET@, "byteLength": 36},
    {"buffer": 0, "byteOffset": 72, "byteLength": 6}
  ],
  "buffers": [{"byteLength": @BUFFER_LENGTH@, "uri": "@URI@"}]
})";

std::string triangle_gltf(std::map<std::string, std::string> overrides = {}, const std::string& buffer = triangle_buffer()) {
    std::map<std::string, std::string> v = {
        {"SCENE", "0"}, {"NODES", R"([{"mesh": 0}])"}, {"POS", "0"}, {"MODE", "4"}, {"MATERIAL", R"(, "material": 0)"},
        {"BASE", "[1, 0.5, 0.25, 1]"}, {"POS_COMPONENT", "5126"}, {"POS_COUNT", "3"}, {"POS_TYPE", "VEC3"},
        {"POS_OFFSET", "0"}, {"NOR_COUNT", "3"}, {"IDX_COUNT", "3"}, {"VIEW0_LENGTH", "36"}, {"VIEW0_STRIDE", ""},
        {"VIEW1_BUFFER", "0"}, {"VIEW1_OFFSET", "36"}, {"BUFFER_LENGTH", std::to_string(buffer.size())},
        {"URI", "data:application/octet-stream;base64," + base64(buffer)}};
    for (auto& [k, val] : overrides) v[k] = val;
    std::string s = triangle_template;
    for (auto& [k, val] : v) {
        const std::string token = "@" + k + "@";
        for (std::size_t at; (at = s.find(token)) != std::string::npos;) s.replace(at, token.size(), val);
    }
    return s;
}

/// Loads `text` as a file named `name` and returns the error (empty if it loaded).
std::string load_error(const std::string& name, const std::string& text) {
    const std::string path = write_file(name, text);
    std::string error;
    std::optional<Model> m = load_gltf(path, error);
    if (m) return {};
    CHECK(error.find(path) == 0);  // every message starts with the file
    return error;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

#define CHECK_ERROR(name, text, reason)                    \
    do {                                                   \
        const std::string e_ = load_error(name, text);     \
        INFO("error: " << e_);                             \
        CHECK(contains(e_, reason));                       \
    } while (0)

#define CHECK_FAILS(name, text)                            \
    do {                                                   \
        const std::string e_ = load_error(name, text);     \
        INFO("error: " << e_);                             \
        CHECK_FALSE(e_.empty());                           \
    } while (0)

}  // namespace

// ------------------------------------------------------------------ good files

TEST_CASE("cube.gltf: 24 vertices with normals, 12 outward triangles, one material") {
    Model m = load_ok(models + "cube.gltf");
    REQUIRE(m.meshes.size() == 1);
    REQUIRE(m.meshes[0].primitives.size() == 1);
    const Primitive& p = m.meshes[0].primitives[0];
    CHECK(p.positions.size() == 24);
    CHECK(p.normals.size() == 24);
    REQUIRE(p.triangles.size() == 36);
    for (std::size_t t = 0; t < 12; ++t) {
        const glm::vec3 centre = (p.positions[p.triangles[3 * t]] + p.positions[p.triangles[3 * t + 1]] +
                                  p.positions[p.triangles[3 * t + 2]]) / 3.0f;
        CHECK(glm::dot(face_normal(p, t), centre) > 0);  // outward, counter-clockwise
        CHECK(glm::dot(p.normals[p.triangles[3 * t]], glm::normalize(face_normal(p, t))) == Approx(1.0f));
    }
    REQUIRE(m.materials.size() == 1);
    CHECK(m.materials[0].name == "red plastic");
    CHECK(m.materials[0].base_color == glm::vec4(0.8f, 0.1f, 0.1f, 1));
    CHECK(m.materials[0].metallic == 0.0f);
    CHECK(m.materials[0].roughness == 0.4f);
    CHECK_FALSE(m.materials[0].gl);
    REQUIRE(m.instances.size() == 1);
    CHECK(m.instances[0].scene_from_mesh == glm::mat4(1.0f));
}

TEST_CASE("cube_shared.glb: binary glTF, 8 shared vertices, no normals, UNSIGNED_BYTE indices") {
    Model m = load_ok(models + "cube_shared.glb");
    const Primitive& p = m.meshes[0].primitives[0];
    CHECK(p.positions.size() == 8);
    CHECK(p.normals.empty());
    CHECK(p.triangles.size() == 36);
    CHECK(p.material == -1);
    CHECK(m.materials.empty());
}

TEST_CASE("icosphere.gltf: 162 vertices on the unit sphere, 320 outward triangles") {
    Model m = load_ok(models + "icosphere.gltf");
    const Primitive& p = m.meshes[0].primitives[0];
    CHECK(p.positions.size() == 162);
    REQUIRE(p.triangles.size() == 960);
    for (const glm::vec3& v : p.positions) CHECK(glm::length(v) == Approx(1.0f).epsilon(1e-6));
    for (std::size_t t = 0; t < 320; ++t) CHECK(glm::dot(face_normal(p, t), p.positions[p.triangles[3 * t]]) > 0);
}

TEST_CASE("hierarchy.gltf: TRS and matrix nodes compose parent * child") {
    Model m = load_ok(models + "hierarchy.gltf");
    REQUIRE(m.instances.size() == 4);
    REQUIRE(m.materials.size() == 3);
    // Hand-built from make_models.py: the robot root, its two arms, the lamp on the right arm.
    auto rot = [](float deg, glm::vec3 axis) { return glm::mat4_cast(glm::angleAxis(glm::radians(deg), axis)); };
    const glm::mat4 root = glm::translate(glm::mat4(1), {0, -0.3f, 0}) * rot(-15, {0, 1, 0});
    const glm::mat4 left = glm::translate(glm::mat4(1), {-0.8f, 0.5f, 0}) * glm::scale(glm::mat4(1), {0.3f, 1.5f, 0.3f});
    const glm::mat4 right = glm::translate(glm::mat4(1), {0.8f, 0.5f, 0}) * rot(15, {0, 0, 1}) *
                            glm::scale(glm::mat4(1), {0.3f, 1.5f, 0.3f});
    const glm::mat4 lamp = glm::translate(glm::mat4(1), {0, 0.6f, 0}) * glm::scale(glm::mat4(1), {1.3f, 0.25f, 1.3f});
    // Depth-first order: root, left arm, right arm, lamp.
    CHECK(m.instances[0].mesh == 0);
    CHECK(near(m.instances[0].scene_from_mesh, root));
    CHECK(m.instances[1].mesh == 1);
    CHECK(near(m.instances[1].scene_from_mesh, root * left));
    CHECK(m.instances[2].mesh == 1);
    CHECK(near(m.instances[2].scene_from_mesh, root * right));
    CHECK(m.instances[3].mesh == 2);
    CHECK(near(m.instances[3].scene_from_mesh, root * right * lamp));
    CHECK(m.materials[1].metallic == 1.0f);
    CHECK(m.materials[2].emissive == glm::vec3(0.9f, 0.6f, 0.1f));
}

TEST_CASE("strip_fan.gltf: non-indexed, interleaved strip and fan unroll in GL's winding") {
    Model m = load_ok(models + "strip_fan.gltf");
    REQUIRE(m.meshes[0].primitives.size() == 2);
    const Primitive& strip = m.meshes[0].primitives[0];
    const Primitive& fan = m.meshes[0].primitives[1];
    CHECK(strip.positions.size() == 12);
    REQUIRE(strip.triangles.size() == 30);  // 10 triangles
    CHECK(fan.positions.size() == 8);
    REQUIRE(fan.triangles.size() == 18);  // 6 triangles
    // GL's orders: strip (0 1 2) (2 1 3) (2 3 4) ...; fan (0 1 2) (0 2 3) ...
    CHECK(std::vector<std::uint32_t>(strip.triangles.begin(), strip.triangles.begin() + 9) ==
          std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4});
    CHECK(std::vector<std::uint32_t>(fan.triangles.begin(), fan.triangles.begin() + 6) ==
          std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    for (const Primitive* p : {&strip, &fan}) {
        for (std::size_t t = 0; t < p->triangles.size() / 3; ++t) CHECK(face_normal(*p, t).z > 0);
        for (const glm::vec3& n : p->normals) CHECK(n == glm::vec3(0, 0, 1));  // read through byteStride 24
    }
}

TEST_CASE("the triangle template loads, and its variants that are still valid glTF") {
    CHECK(load_error("ok.gltf", triangle_gltf()).empty());
    // Points and lines: skipped with a warning.
    {
        std::string error;
        auto m = load_gltf(write_file("lines.gltf", triangle_gltf({{"MODE", "1"}})), error);
        REQUIRE(m);
        REQUIRE(m->warnings.size() == 1);
        CHECK(contains(m->warnings[0], "points or lines"));
        CHECK(m->meshes[0].primitives.empty());
    }
    // A position stride of 12 given explicitly equals the packed layout.
    CHECK(load_error("stride.gltf", triangle_gltf({{"VIEW0_STRIDE", R"(, "byteStride": 12)"}})).empty());
}

// ------------------------------------------------------------------ bad files

TEST_CASE("bad files: missing, empty, truncated, not JSON") {
    std::string error;
    const std::string missing = (scratch_dir() / "no_such_model.gltf").string();
    CHECK_FALSE(load_gltf(missing, error));
    CHECK(error == missing + ": the file does not exist");
    CHECK_FALSE(load_gltf(scratch_dir().string(), error));
    CHECK(contains(error, "is a directory"));

    CHECK_ERROR("empty.gltf", "", "the file is empty");
    CHECK_ERROR("not_json.gltf", "{ this is not json", "invalid JSON: parse error at line 1, column 4");
    CHECK_FAILS("array.gltf", "[1, 2, 3]");
    CHECK_FAILS("no_asset.gltf", R"({"meshes": []})");

    // Every truncation of a valid .gltf and .glb fails cleanly (or, for a few
    // cuts in trailing whitespace, still loads): never a crash or an overread.
    const std::string gltf = triangle_gltf();
    for (std::size_t n = 0; n < gltf.size(); n += 7) (void)load_error("cut.gltf", gltf.substr(0, n));
    const std::string glb = read_file(models + "cube_shared.glb");
    REQUIRE(glb.size() > 100);
    std::size_t failures = 0;
    for (std::size_t n = 0; n < glb.size(); ++n) failures += !load_error("cut.glb", glb.substr(0, n)).empty();
    CHECK(failures == glb.size());
    CHECK_ERROR("cut.glb", glb.substr(0, 200), "not a valid .glb (a truncated or corrupt binary glTF)");
}

TEST_CASE("bad files: accessor types, component types and counts") {
    CHECK_ERROR("vec2.gltf", triangle_gltf({{"POS_TYPE", "VEC2"}}), "has type VEC2, but mesh 0 primitive 0 POSITION must be VEC3");
    CHECK_ERROR("ushort_pos.gltf", triangle_gltf({{"POS_COMPONENT", "5123"}}), "component type 5123");
    CHECK_ERROR("normals.gltf", triangle_gltf({{"NOR_COUNT", "2"}}), "has 2 normals for 3 positions");
    CHECK_ERROR("zero.gltf", triangle_gltf({{"POS_COUNT", "0"}}), "count 0");
    CHECK_ERROR("too_many.gltf", triangle_gltf({{"POS_COUNT", "4"}}), "needs 48 bytes");
    CHECK_ERROR("offset.gltf", triangle_gltf({{"POS_OFFSET", "4"}}), "needs 36 bytes from byte 4");
    CHECK_ERROR("huge.gltf", triangle_gltf({{"POS_COUNT", "4000000000"}}), "more than glim's limit");
    CHECK_FAILS("huge_offset.gltf", triangle_gltf({{"POS_OFFSET", "18446744073709551615"}}));
    CHECK_ERROR("stride.gltf", triangle_gltf({{"VIEW0_STRIDE", R"(, "byteStride": 8)"}}), "byteStride 8");
    CHECK_ERROR("nan.gltf", triangle_gltf({}, triangle_buffer(NAN)), "element 2 is not a finite number");
}

TEST_CASE("bad files: indices and references out of range") {
    std::string buf = triangle_buffer();
    const std::uint16_t bad_index = 99;
    std::memcpy(buf.data() + 74, &bad_index, 2);
    CHECK_ERROR("index.gltf", triangle_gltf({}, buf), "indices element 1 is index 99, but the primitive has only 3 vertices");
    CHECK_ERROR("accessor.gltf", triangle_gltf({{"POS", "42"}}), "refers to accessor 42, but the file has 3");
    CHECK_ERROR("view_range.gltf", triangle_gltf({{"VIEW0_LENGTH", "200"}}), "buffer view 0 spans bytes 0 to 200");
    CHECK_ERROR("view_offset.gltf", triangle_gltf({{"VIEW1_OFFSET", "60"}}), "spans bytes 60 to 96");
    CHECK_ERROR("buffer.gltf", triangle_gltf({{"VIEW1_BUFFER", "3"}}), "refers to buffer 3, but the file has 1");
    CHECK_ERROR("material.gltf", triangle_gltf({{"MATERIAL", R"(, "material": 5)"}}), "refers to material 5");
    CHECK_ERROR("mesh.gltf", triangle_gltf({{"NODES", R"([{"mesh": 7}])"}}), "node 0 refers to mesh 7");
    CHECK_ERROR("node.gltf", triangle_gltf({{"NODES", R"([{"mesh": 0, "children": [9]}])"}}), "refers to node 9");
    CHECK_ERROR("cycle.gltf", triangle_gltf({{"NODES", R"([{"mesh": 0, "children": [1]}, {"children": [0]}])"}}),
                "node 0 is its own ancestor");
    CHECK_FAILS("scene.gltf", triangle_gltf({{"SCENE", "4"}}));
    CHECK_FAILS("matrix.gltf", triangle_gltf({{"NODES", R"([{"mesh": 0, "matrix": [1, 0, 0]}])"}}));
    CHECK_ERROR("quat.gltf", triangle_gltf({{"NODES", R"([{"mesh": 0, "rotation": [0, 0, 0, 0]}])"}}), "zero quaternion");
    {
        // tinygltf drops a baseColorFactor of the wrong length: glTF's default applies.
        std::string err;
        auto m = load_gltf(write_file("base.gltf", triangle_gltf({{"BASE", "[1, 0]"}})), err);
        REQUIRE(m);
        CHECK(m->materials[0].base_color == glm::vec4(1, 1, 1, 1));
    }
    // A DAG (one node reached twice) is not a cycle: two instances.
    std::string error;
    auto m = load_gltf(write_file("dag.gltf", triangle_gltf({{"NODES", R"([{"children": [1, 1]}, {"mesh": 0}])"}})), error);
    REQUIRE(m);
    CHECK(m->instances.size() == 2);
}

TEST_CASE("bad files: external buffers") {
    CHECK_FAILS("external.gltf", triangle_gltf({{"URI", "missing.bin"}}));
    write_file("short.bin", triangle_buffer().substr(0, 40));
    CHECK_FAILS("short_external.gltf", triangle_gltf({{"URI", "short.bin"}}));
    write_file("good.bin", triangle_buffer());
    CHECK(load_error("external_ok.gltf", triangle_gltf({{"URI", "good.bin"}})).empty());
    // A path is taken literally, never expanded like a shell would.
    CHECK_FAILS("expand.gltf", triangle_gltf({{"URI", "$(echo good.bin)"}}));
}

TEST_CASE("bad files: random corruption of a .glb never crashes") {
    const std::string glb = read_file(models + "cube_shared.glb");
    std::mt19937 rng(3);
    std::size_t loaded = 0;
    for (int round = 0; round < 400; ++round) {
        std::string bytes = glb;
        const int flips = 1 + round % 4;
        for (int f = 0; f < flips; ++f) bytes[rng() % bytes.size()] = static_cast<char>(rng() & 0xff);
        std::string error;
        auto m = load_gltf_bytes("fuzz.glb", bytes, scratch_dir().string(), error);
        if (m) {
            ++loaded;
            // Whatever loads is safe: every index is in range.
            for (const Mesh& mesh : m->meshes)
                for (const Primitive& p : mesh.primitives)
                    for (std::uint32_t i : p.triangles) REQUIRE(i < p.positions.size());
        } else {
            CHECK(error.rfind("fuzz.glb: ", 0) == 0);
        }
    }
    CHECK(loaded < 400);
}

// ------------------------------------------------------------------ materials

TEST_CASE("material rule: glTF -> GL, hand-computed") {
    PbrMaterial red;
    red.base_color = {0.8f, 0.1f, 0.1f, 1};
    red.metallic = 0;
    red.roughness = 0.4f;
    render::Material gl = gl_material_from_gltf(red);
    CHECK(gl.ambient == red.base_color);
    CHECK(gl.diffuse == red.base_color);
    // specular = 0.04 * (1 - 0.4); shininess = 2 / 0.4^4 - 2 = 76.125.
    CHECK(gl.specular.r == Approx(0.024f));
    CHECK(gl.specular.g == Approx(0.024f));
    CHECK(gl.specular.a == 1.0f);
    CHECK(gl.shininess == Approx(76.125f));
    CHECK(gl.emission == glm::vec4(0, 0, 0, 1));

    PbrMaterial gold;
    gold.base_color = {1.0f, 0.77f, 0.34f, 1};
    gold.metallic = 1;
    gold.roughness = 0.3f;
    gold.emissive = {0.1f, 0.2f, 0.3f};
    gl = gl_material_from_gltf(gold);
    CHECK(gl.specular.r == Approx(0.7f));  // base * (1 - 0.3)
    CHECK(gl.specular.g == Approx(0.539f));
    CHECK(gl.shininess == 128.0f);  // 2 / 0.3^4 - 2 = 244.9, clamped
    CHECK(gl.emission == glm::vec4(0.1f, 0.2f, 0.3f, 1));

    PbrMaterial rough;  // glTF's defaults: white, metallic 1, roughness 1
    gl = gl_material_from_gltf(rough);
    CHECK(gl.specular == glm::vec4(0, 0, 0, 1));
    CHECK(gl.shininess == 0.0f);
}

TEST_CASE("material rule: GL -> glTF inverts glTF -> GL") {
    for (float metallic : {0.0f, 0.3f, 1.0f})
        for (float roughness : {0.4f, 0.6f, 0.9f}) {
            PbrMaterial p;
            p.base_color = {0.2f, 0.5f, 0.7f, 1};
            p.metallic = metallic;
            p.roughness = roughness;
            p.emissive = {0.3f, 0, 0};
            const PbrMaterial back = gltf_material_from_gl(gl_material_from_gltf(p));
            CHECK(back.base_color == p.base_color);
            CHECK(back.roughness == Approx(roughness).epsilon(1e-5));
            CHECK(back.metallic == Approx(metallic).margin(1e-5));
            CHECK(back.emissive == p.emissive);
            REQUIRE(back.gl);
            CHECK(back.gl->shininess == gl_material_from_gltf(p).shininess);
        }
    // The exact GL material rides along and wins over the factors.
    render::Material m;
    m.ambient = {0.1f, 0.2f, 0.3f, 1};
    m.shininess = 17;
    const PbrMaterial p = gltf_material_from_gl(m);
    const render::Material back = gl_material_from_gltf(p);
    CHECK(back.ambient == m.ambient);
    CHECK(back.shininess == 17.0f);
}

// ------------------------------------------------------------------ drawing

TEST_CASE("draw_model: instances under the modelview, computed normals, state restored") {
    using namespace glim::gl;
    render::Scene scene;
    GlContext gl(scene);
    REQUIRE(gl.translate(0, 0, -5));
    const float shininess = 7;
    REQUIRE(gl.material(gl::GL_FRONT_AND_BACK, gl::GL_SHININESS, &shininess, 1));
    REQUIRE(gl.normal(0.25f, 0.5f, 0.75f));
    REQUIRE(gl.matrix_mode(gl::GL_PROJECTION));

    Model cube = load_ok(models + "cube_shared.glb");
    REQUIRE(gl.set_crease_angle(45));  // shared corners, but hard edges
    REQUIRE(draw_model(gl, cube, false));
    REQUIRE(scene.triangle_count() == 12);
    for (std::size_t t = 0; t < 12; ++t) {
        auto p = [&](int k) { return glm::vec3(scene.vertices.position_eye[scene.indices[3 * t + k]]); };
        const glm::vec3 n = glm::normalize(glm::cross(p(1) - p(0), p(2) - p(0)));
        for (int k = 0; k < 3; ++k) CHECK(glm::dot(scene.vertices.normal_eye[scene.indices[3 * t + k]], n) == Approx(1.0f));
        CHECK(glm::dot(n, (p(0) + p(1) + p(2)) / 3.0f - glm::vec3(0, 0, -5)) > 0);  // outward, in eye space
    }
    // Back as before: matrix mode, modelview, current normal.
    float v[16];
    int n = 0;
    REQUIRE(gl.get_floats(gl::GL_MATRIX_MODE, v, n));
    CHECK(static_cast<std::uint32_t>(v[0]) == gl::GL_PROJECTION);
    CHECK(gl.eye_from_object() == glm::translate(glm::mat4(1), {0, 0, -5}));
    REQUIRE(gl.get_floats(gl::GL_CURRENT_NORMAL, v, n));
    CHECK(glm::vec3(v[0], v[1], v[2]) == glm::vec3(0.25f, 0.5f, 0.75f));

    // With materials: each primitive's material, then the previous one again.
    Model hier = load_ok(models + "hierarchy.gltf");
    REQUIRE(draw_model(gl, hier, true));
    REQUIRE(gl.get_material(gl::GL_FRONT, gl::GL_SHININESS, v, n));
    CHECK(v[0] == 7.0f);
    bool found_gold = false;
    for (const render::RenderState& st : scene.states)
        found_gold = found_gold || st.front.diffuse == glm::vec4(1.0f, 0.77f, 0.34f, 1);
    CHECK(found_gold);
    // Inside glBegin: GL_INVALID_OPERATION and nothing drawn.
    REQUIRE(gl.begin(gl::GL_TRIANGLES));
    CHECK(draw_model(gl, cube, false).error == GlError::invalid_operation);
}

TEST_CASE("bad files: glim's limits on size, vertices, instances and depth") {
    const std::string path = models + "hierarchy.gltf";
    std::string error;
    LoadLimits small_file;
    small_file.max_file_bytes = 100;
    CHECK_FALSE(load_gltf(path, error, small_file));
    CHECK(contains(error, "more than glim's limit of 100"));
    LoadLimits few_vertices;
    few_vertices.max_vertices = 60;  // the three meshes use 36 indices each
    CHECK_FALSE(load_gltf(path, error, few_vertices));
    CHECK(contains(error, "the meshes have more than glim's limit of 60 vertices"));
    LoadLimits few_instances;
    few_instances.max_instances = 3;
    CHECK_FALSE(load_gltf(path, error, few_instances));
    CHECK(contains(error, "places more than glim's limit of 3 meshes"));
    LoadLimits shallow;
    shallow.max_node_depth = 1;
    CHECK_FALSE(load_gltf(path, error, shallow));
    CHECK(contains(error, "deeper than glim's limit of 1"));
    LoadLimits enough;
    enough.max_vertices = 108;
    enough.max_instances = 4;
    enough.max_node_depth = 2;
    CHECK(load_gltf(path, error, enough));
}

TEST_CASE("draw_model: a mirrored instance keeps computed normals outward") {
    using namespace glim::gl;
    render::Scene scene;
    GlContext gl(scene);
    Model cube = load_ok(models + "cube_shared.glb");
    // glTF: under a negative determinant the file's triangles wind clockwise. Make
    // such a file from the cube by reversing every triangle, placed by a mirror.
    for (std::size_t t = 0; t < 12; ++t)
        std::swap(cube.meshes[0].primitives[0].triangles[3 * t + 1], cube.meshes[0].primitives[0].triangles[3 * t + 2]);
    cube.instances[0].scene_from_mesh = glm::scale(glm::mat4(1), {-1, 1, 1});
    REQUIRE(gl.set_crease_angle(45));
    REQUIRE(draw_model(gl, cube, false));
    REQUIRE(scene.triangle_count() == 12);
    for (std::size_t t = 0; t < 12; ++t) {
        auto p = [&](int k) { return glm::vec3(scene.vertices.position_eye[scene.indices[3 * t + k]]); };
        const glm::vec3 centre = (p(0) + p(1) + p(2)) / 3.0f;
        // Counter-clockwise on screen again, and the normal points out of the cube.
        CHECK(glm::dot(glm::cross(p(1) - p(0), p(2) - p(0)), centre) > 0);
        CHECK(glm::dot(scene.vertices.normal_eye[scene.indices[3 * t]], centre) > 0);
    }
}
