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

#include <sys/inotify.h>
#include <unistd.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf/gltf_draw.hpp"
#include "gltf/gltf_json.hpp"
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
    CHECK(gl.diffuse == glm::vec4(0, 0, 0, 1));  // a metal: no diffuse
    CHECK(gl.specular.r == Approx(0.7f));  // base * (1 - 0.3)
    CHECK(gl.specular.g == Approx(0.539f));
    // 2 / 0.3^4 - 2 = 244.9 is past the knee (roughness (2 / 102)^(1/4) = 0.37421):
    // 128 - 28 * 0.3 / 0.37421 = 105.553.
    CHECK(gl.shininess == Approx(105.553f).epsilon(1e-4));
    CHECK(gl.emission == glm::vec4(0.1f, 0.2f, 0.3f, 1));

    PbrMaterial half;  // metallic 0.5: half the base colour as diffuse
    half.base_color = {0.6f, 0.4f, 0.2f, 0.5f};
    half.metallic = 0.5f;
    half.roughness = 0.5f;
    gl = gl_material_from_gltf(half);
    CHECK(gl.diffuse.r == Approx(0.3f));
    CHECK(gl.diffuse.a == 0.5f);
    CHECK(gl.ambient == gl.diffuse);
    CHECK(gl.specular.r == Approx((0.02f + 0.3f) * 0.5f));
    CHECK(gl.shininess == Approx(30.0f));  // 2 / 0.0625 - 2

    PbrMaterial rough;  // glTF's defaults: white, metallic 1, roughness 1
    gl = gl_material_from_gltf(rough);
    CHECK(gl.specular == glm::vec4(0, 0, 0, 1));
    CHECK(gl.shininess == 0.0f);
}

TEST_CASE("material rule: GL -> glTF inverts glTF -> GL") {
    for (float metallic : {0.0f, 0.3f, 0.4f, 1.0f})
        for (float roughness : {0.0f, 0.2f, 0.35f, 0.4f, 0.6f, 0.9f}) {
            PbrMaterial p;
            p.base_color = {0.2f, 0.5f, 0.7f, 0.75f};
            p.metallic = metallic;
            p.roughness = roughness;
            p.emissive = {0.3f, 0, 0};
            INFO("metallic " << metallic << ", roughness " << roughness);
            const PbrMaterial back = gltf_material_from_gl(gl_material_from_gltf(p));
            for (int c = 0; c < 4; ++c) CHECK(back.base_color[c] == Approx(p.base_color[c]).margin(1e-5));
            CHECK(back.roughness == Approx(roughness).margin(1e-5));
            CHECK(back.metallic == Approx(metallic).margin(1e-5));
            CHECK(back.emissive == p.emissive);
            REQUIRE(back.gl);
            CHECK(back.gl->shininess == gl_material_from_gltf(p).shininess);
        }
    // Every shininess GL allows has its own roughness, and back.
    for (float s = 0; s <= 128; s += 0.5f) {
        render::Material m;
        m.shininess = s;
        PbrMaterial q = gltf_material_from_gl(m);
        q.gl.reset();
        CHECK(gl_material_from_gltf(q).shininess == Approx(s).margin(1e-3));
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
    bool found_gold = false;  // metallic: no diffuse, the base colour * (1 - 0.3) as specular
    for (const render::RenderState& st : scene.states)
        found_gold = found_gold || (st.front.diffuse == glm::vec4(0, 0, 0, 1) && st.front.specular.r == Approx(0.7f) &&
                                    st.front.specular.g == Approx(0.539f));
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

// ------------------------------------------------------------------ loading cases (tests/gltf/, make_load_cases.py)

namespace {

const std::string cases = std::string(GLIM_SOURCE_DIR) + "/tests/gltf/";

std::string case_error(const std::string& name) {
    std::string error;
    std::optional<Model> m = load_gltf(cases + name, error);
    if (m) return {};
    CHECK(error.rfind(cases + name + ": ", 0) == 0);  // every message starts with the file
    return error;
}

bool near3(glm::vec3 a, glm::vec3 b, float eps = 1e-6f) { return glm::length(a - b) <= eps; }

}  // namespace

TEST_CASE("extensions: a required one glim lacks is an error, a used one a warning") {
    CHECK(case_error("requires_draco.gltf") == cases + "requires_draco.gltf: requires extension "
                                                       "KHR_draco_mesh_compression, which glim does not support");
    Model m = load_ok(cases + "uses_unsupported.gltf");
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0] == "uses extensions KHR_texture_transform and KHR_materials_clearcoat, which glim does not "
                           "support; drawn without them");
    CHECK(m.instances.size() == 1);
    // Required twice, and two of them: named once each.
    const std::string two = triangle_gltf({{"SCENE", R"(0, "extensionsRequired": ["EXT_meshopt_compression", "KHR_draco_mesh_compression", "EXT_meshopt_compression"])"}});
    CHECK_ERROR("two_required.gltf", two,
                "requires extensions EXT_meshopt_compression and KHR_draco_mesh_compression, which glim does not support");
}

TEST_CASE("KHR_mesh_quantization: normalized and integer positions and normals dequantized as the spec says") {
    Model m = load_ok(cases + "quantized.gltf");
    CHECK(m.warnings.empty());
    REQUIRE(m.meshes[0].primitives.size() == 2);
    const Primitive& a = m.meshes[0].primitives[0];
    REQUIRE(a.positions.size() == 3);
    CHECK(a.positions[0] == glm::vec3(0, 0, 0));
    CHECK(a.positions[1] == glm::vec3(1, 0, 0));                      // 65535 / 65535
    CHECK(a.positions[2] == glm::vec3(0, 32768.0f / 65535.0f, 1));    // c / 65535
    REQUIRE(a.normals.size() == 3);
    CHECK(a.normals[0] == glm::vec3(0, 0, 1));                        // 127 / 127
    CHECK(a.normals[1] == glm::vec3(0, 0, -1));                       // max(-128 / 127, -1)
    CHECK(a.normals[2] == glm::vec3(1, 0, 0));
    const Primitive& b = m.meshes[0].primitives[1];
    CHECK(b.positions[0] == glm::vec3(-3, 0, 0));                     // SHORT, not normalized: the value
    CHECK(b.positions[2] == glm::vec3(0, -32768, 2));
    CHECK(m.instances[0].scene_from_mesh == glm::scale(glm::mat4(1), {2, 2, 2}));

    // The same types without the extension listed: an error that names it.
    CHECK(contains(case_error("quantized_unlisted.gltf"),
                   "quantized_unlisted.gltf: accessors[0] (meshes[0].primitives[0].attributes.POSITION) has "
                   "component type 5123 (UNSIGNED_SHORT), which POSITION may have only with KHR_mesh_quantization; "
                   "the file does not list it in extensionsUsed"));
    // Normals must be normalized integers.
    std::string text = read_file(cases + "quantized.gltf");
    const std::string normalized_byte = "\"componentType\": 5120,\n   \"normalized\": true";
    REQUIRE(contains(text, normalized_byte));
    text.replace(text.find(normalized_byte), normalized_byte.size(), "\"componentType\": 5120");
    CHECK_ERROR("quantized_plain_normals.gltf", text, "KHR_mesh_quantization allows normals only as normalized BYTE or SHORT");
}

TEST_CASE("morph targets: the mesh's default weights, and a node's own, applied to POSITION and NORMAL") {
    Model m = load_ok(cases + "morph.gltf");
    CHECK(m.warnings.empty());
    REQUIRE(m.instances.size() == 2);
    REQUIRE(m.meshes.size() == 2);  // the mesh, and a copy under node 1's weights
    CHECK(m.instances[0].mesh == 0);
    CHECK(m.instances[1].mesh == 1);
    const Primitive& d = m.meshes[0].primitives[0];  // 0.5 * (0, 0, 1) + 0.25 * (2, 0, 0)
    CHECK(near3(d.positions[0], {0.5f, 0, 0.5f}));
    CHECK(near3(d.positions[1], {1.5f, 0, 0.5f}));
    CHECK(near3(d.positions[2], {0.5f, 1, 0.5f}));
    CHECK(near3(d.normals[0], glm::normalize(glm::vec3(0.5f, 0, 0.5f))));
    const Primitive& n = m.meshes[1].primitives[0];  // weights [1, 0]
    CHECK(near3(n.positions[1], {1, 0, 1}));
    CHECK(near3(n.normals[2], {1, 0, 0}));

    // Weights that do not match the targets: errors with the JSON path.
    std::string text = read_file(cases + "morph.gltf");
    std::string bad = text;
    const std::string node_weights = "[\n    1,\n    0\n   ]";
    REQUIRE(contains(bad, node_weights));
    bad.replace(bad.find(node_weights), node_weights.size(), "[1]");
    CHECK_ERROR("morph_node_weights.gltf", bad, "nodes[1].weights has 1 values, but meshes[0] has 2 morph targets");
}

TEST_CASE("dropped content: skins named in one warning per file; vertex colours read") {
    Model m = load_ok(cases + "dropped_content.gltf");
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0] == "nodes[0] is skinned; glim draws the mesh in its bind pose under the node's transform, "
                           "without the joints");
    REQUIRE(m.meshes[0].primitives.size() == 2);
    for (const Primitive& p : m.meshes[0].primitives) {
        REQUIRE(p.colors.size() == 3);
        CHECK(p.colors[0] == glm::vec4(1, 0, 0, 1));
        CHECK(p.colors[2] == glm::vec4(0, 0, 1, 1));
    }
    CHECK(m.instances.size() == 1);
    // Points and lines in several primitives: one warning too.
    std::string error;
    auto lines = load_gltf(write_file("lines2.gltf", triangle_gltf({{"MODE", R"(1}, {"attributes": {"POSITION": 0}, "mode": 3)"}})), error);
    INFO(error);
    REQUIRE(lines);
    REQUIRE(lines->warnings.size() == 1);
    CHECK(lines->warnings[0] == "meshes[0].primitives[0] and 1 more primitives draw points or lines, which glim's glTF "
                                "reader does not draw yet; skipped");
}

TEST_CASE("EXT_mesh_gpu_instancing: one instance per element, in the node's space") {
    Model m = load_ok(cases + "gpu_instancing.gltf");
    CHECK(m.warnings.empty());
    REQUIRE(m.instances.size() == 3);
    const glm::mat4 node = glm::translate(glm::mat4(1), {0, 0, -1});
    CHECK(near(m.instances[0].scene_from_mesh, node));
    CHECK(near(m.instances[1].scene_from_mesh, node * glm::translate(glm::mat4(1), {10, 0, 0}) *
                                                   glm::scale(glm::mat4(1), {2, 2, 2})));
    CHECK(near(m.instances[2].scene_from_mesh, node * glm::translate(glm::mat4(1), {0, 10, 0}) *
                                                   glm::scale(glm::mat4(1), {1, 1, 3})));
    for (const Instance& i : m.instances) CHECK(i.mesh == 0);
}

TEST_CASE("KHR_materials_unlit: the material says unlit, its factors as the file has them") {
    Model m = load_ok(cases + "unlit.gltf");
    CHECK(m.warnings.empty());
    REQUIRE(m.materials.size() == 1);
    CHECK(m.materials[0].unlit);
    CHECK(m.materials[0].base_color == glm::vec4(0.2f, 0.4f, 0.6f, 0.5f));
}

TEST_CASE("glTF 1.0: .gltf with asset.version 1.0 or no asset, and a version 1 .glb") {
    CHECK(case_error("gltf1.gltf") ==
          cases + "gltf1.gltf: glTF 1.0 is not supported; convert to 2.0 (asset.version is \"1.0\")");
    CHECK(case_error("gltf1_no_asset.gltf") == cases + "gltf1_no_asset.gltf: glTF 1.0 is not supported; convert to "
                                                       "2.0 (the file has no asset.version, which every glTF 2.0 file has)");
    CHECK(case_error("gltf1.glb") ==
          cases + "gltf1.glb: glTF 1.0 is not supported; convert to 2.0 (the .glb header says version 1)");
    CHECK_ERROR("v3.gltf", R"({"asset": {"version": "3.0"}})", "asset.version is \"3.0\"; glim reads glTF 2.0");
}

TEST_CASE("deep JSON nesting is an error before tinygltf parses it, never a stack overflow") {
    // 30,000 nested arrays in extras, as in a 60 KB file that crashed render, check and export.
    const std::string deep = std::string(30000, '[') + std::string(30000, ']');
    const std::string text = triangle_gltf({{"SCENE", "0, \"extras\": " + deep}});
    CHECK_ERROR("deep_extras.gltf", text,
                "the JSON nests arrays and objects deeper than glim's limit of 128 (at line 3, column 152); no glTF "
                "file needs that many");
    // In a .glb: the JSON chunk is checked too.
    std::string json = triangle_gltf({{"SCENE", "0, \"extras\": " + deep}});
    json += std::string((4 - json.size() % 4) % 4, ' ');
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::string glb = "glTF" + u32(2) + u32(static_cast<std::uint32_t>(20 + json.size())) +
                            u32(static_cast<std::uint32_t>(json.size())) + u32(0x4E4F534Au) + json;
    CHECK_ERROR("deep_extras.glb", glb, "the JSON nests arrays and objects deeper than glim's limit of 128");
    // Brackets inside strings, after an escaped quote too, are not nesting.
    const std::string quoted = "\"\\\"" + deep + "\"";
    CHECK(load_error("deep_string.gltf", triangle_gltf({{"SCENE", "0, \"extras\": " + quoted}})).empty());
    // Deep but within the limit loads.
    CHECK(load_error("nested.gltf", triangle_gltf({{"SCENE", "0, \"extras\": " + std::string(100, '[') +
                                                                 std::string(100, ']')}}))
              .empty());
    CHECK(json_too_deep("[[]]", 2) == std::nullopt);
    CHECK(json_too_deep("[[[]]]", 2) == std::size_t{2});
    CHECK(json_too_deep(R"(["\\", [[]]])", 2) == std::size_t{8});  // the escaped backslash ends, the string ends
    CHECK(json_too_deep(R"({"a\"[[[": 1})", 1) == std::nullopt);
    CHECK_FALSE(parse_json("[[[]]]", 2));
    REQUIRE(parse_json(R"({"k\u0041": [1, -2.5e3, "x"], "t": true})", 4));
    const JsonValue doc = *parse_json(R"({"k\u0041": [1, -2.5e3, "x"], "t": true})", 4);
    REQUIRE(doc.find("kA"));
    CHECK(doc.find("kA")->items[1].number == -2500);
    CHECK_FALSE(doc.find("kA")->items[1].integer);
    CHECK(doc.find("kA")->items[0].integer);
}

TEST_CASE("integers tinygltf would drop: a negative byteOffset is an error with its JSON path") {
    CHECK(case_error("negative_offset.gltf") == cases + "negative_offset.gltf: accessors[3].byteOffset is -12, but it "
                                                        "must be an integer of 0 or more");
    CHECK_ERROR("fraction.gltf", triangle_gltf({{"POS_OFFSET", "1.5"}}),
                "accessors[0].byteOffset is 1.5, but it must be an integer of 0 or more");
    CHECK_ERROR("string_stride.gltf", triangle_gltf({{"VIEW0_STRIDE", R"(, "byteStride": "12")"}}),
                "bufferViews[0].byteStride is \"12\", but it must be an integer of 0 or more");
    CHECK_ERROR("negative_index.gltf", triangle_gltf({{"POS", "-1"}}),
                "meshes[0].primitives[0].attributes.POSITION is -1, but it must be an integer of 0 or more");
    CHECK_ERROR("negative_child.gltf", triangle_gltf({{"NODES", R"([{"mesh": 0, "children": [-3]}])"}}),
                "nodes[0].children[0] is -3");
}

TEST_CASE("buffers naming a directory, a device or a missing file: errors naming the file") {
    CHECK(case_error("buffer_directory.gltf") == cases + "buffer_directory.gltf: buffers[0].uri \".\" names " + cases +
                                                         ", which is a directory, not a file");
    CHECK(contains(case_error("buffer_dev_zero.gltf"), "\" names /dev/zero, which is not a regular file (a device, pipe or socket)"));
    const std::string missing = load_error("missing_buffer.gltf", triangle_gltf({{"URI", "no%20such.bin"}}));
    CHECK(contains(missing, "buffers[0].uri \"no%20such.bin\" names " + scratch_dir().string() +
                                "/no such.bin, which does not exist"));
    write_file("short.bin", triangle_buffer().substr(0, 40));
    CHECK_ERROR("short_buffer.gltf", triangle_gltf({{"URI", "short.bin"}}), "short.bin, which has 40 bytes, but buffers[0].byteLength is 80");
    // The model itself as a device or a directory.
    std::string error;
    CHECK_FALSE(load_gltf("/dev/zero", error));
    CHECK(error == "/dev/zero: is not a regular file (a device, pipe or socket)");
}

TEST_CASE("an empty default scene loads with a warning") {
    Model m = load_ok(cases + "empty_scene.gltf");
    REQUIRE(m.warnings.size() == 1);
    CHECK(m.warnings[0] == "the default scene, scenes[0], has no nodes; nothing is drawn");
    CHECK(m.instances.empty());
    std::string error;
    auto no_mesh = load_gltf(write_file("no_mesh.gltf", triangle_gltf({{"NODES", "[{}]"}})), error);
    REQUIRE(no_mesh);
    REQUIRE(no_mesh->warnings.size() == 1);
    CHECK(no_mesh->warnings[0] == "the default scene, scenes[0], places no meshes; nothing is drawn");
}

TEST_CASE("images: only the file's buffers are read from disk, never its image files") {
    // inotify reports every open of the image file; a read by the test itself proves it would.
    const std::string image = write_file("image.png", std::string(4096, 'x'));
    write_file("good.bin", triangle_buffer());
    const std::string text = triangle_gltf(
        {{"URI", "good.bin"}, {"SCENE", R"(0, "images": [{"uri": "image.png"}], "textures": [{"source": 0}])"}});
    const std::string path = write_file("with_image.gltf", text);
    const int fd = inotify_init1(IN_NONBLOCK);
    REQUIRE(fd >= 0);
    REQUIRE(inotify_add_watch(fd, image.c_str(), IN_OPEN | IN_ACCESS) >= 0);
    char events[4096];
    std::string error;
    CHECK(load_gltf(path, error));
    CHECK(read(fd, events, sizeof events) < 0);  // no event: the image was never opened
    (void)read_file(image);
    CHECK(read(fd, events, sizeof events) > 0);
    close(fd);
}

// ------------------------------------------------------------------ Khronos sample models (tests/gltf/khronos/)

namespace {

const std::string khronos = std::string(GLIM_SOURCE_DIR) + "/tests/gltf/khronos/";

}  // namespace

TEST_CASE("Khronos SimpleMorph: the mesh's default weights [0.5, 0.5] move the apex to (0.5, 1.5, 0)") {
    Model m = load_ok(khronos + "SimpleMorph.gltf");
    CHECK(m.warnings.empty());
    REQUIRE(m.instances.size() == 1);
    const Primitive& p = m.meshes[0].primitives[0];
    REQUIRE(p.positions.size() == 3);
    // Base (0.5, 0.5, 0) + 0.5 (-1, 1, 0) + 0.5 (1, 1, 0), as the buffer holds them.
    CHECK(p.positions[0] == glm::vec3(0, 0, 0));
    CHECK(p.positions[1] == glm::vec3(1, 0, 0));
    CHECK(p.positions[2] == glm::vec3(0.5f, 1.5f, 0));
}

TEST_CASE("Khronos BoxVertexColors: COLOR_0 drawn as GL colours, tracking ambient and diffuse when lit") {
    using namespace glim::gl;
    Model m = load_ok(khronos + "BoxVertexColors.gltf");
    CHECK(m.warnings.empty());
    const Primitive& p = m.meshes[0].primitives[0];
    REQUIRE(p.colors.size() == 24);
    REQUIRE(p.triangles.size() == 36);

    for (bool materials : {false, true}) {
        render::Scene scene;
        GlContext gl(scene);
        REQUIRE(gl.enable(GL_LIGHTING, true));
        REQUIRE(gl.color(0.25f, 0.5f, 0.75f, 1));
        REQUIRE(draw_model(gl, m, materials));
        REQUIRE(gl.finish_scene());
        REQUIRE(scene.triangle_count() == 12);
        for (std::size_t c = 0; c < 36; ++c)
            CHECK(scene.vertices.color[scene.indices[c]] == p.colors[p.triangles[c]]);
        const render::RenderState& st = scene.states[scene.batches[0].state];
        CHECK(st.lighting);
        // With the file's materials, COLOR_0 times the (default, white) base colour tracks ambient and diffuse.
        CHECK(st.color_material == materials);
        if (materials) CHECK(st.color_material_mode == render::ColorMaterialMode::ambient_and_diffuse);
        // The colour state is back as it was.
        float v[16];
        int n = 0;
        REQUIRE(gl.get_floats(GL_CURRENT_COLOR, v, n));
        CHECK(glm::vec4(v[0], v[1], v[2], v[3]) == glm::vec4(0.25f, 0.5f, 0.75f, 1));
        bool on = false;
        REQUIRE(gl.is_enabled(GL_COLOR_MATERIAL, on));
        CHECK(!on);
        REQUIRE(gl.is_enabled(GL_LIGHTING, on));
        CHECK(on);
    }
}

TEST_CASE("KHR_materials_unlit with the file's materials: lighting off, the base colour as the GL colour") {
    using namespace glim::gl;
    Model m = load_ok(cases + "unlit.gltf");
    render::Scene scene;
    GlContext gl(scene);
    REQUIRE(gl.enable(GL_LIGHTING, true));
    REQUIRE(draw_model(gl, m, true));
    REQUIRE(gl.finish_scene());
    REQUIRE(scene.triangle_count() >= 1);
    const render::RenderState& st = scene.states[scene.batches[0].state];
    CHECK(!st.lighting);
    CHECK(scene.vertices.color[scene.indices[0]] == glm::vec4(0.2f, 0.4f, 0.6f, 0.5f));
    bool on = false;
    REQUIRE(gl.is_enabled(GL_LIGHTING, on));
    CHECK(on);
    // Without them the script's GL state decides: lit, in the current material.
    render::Scene scene2;
    GlContext gl2(scene2);
    REQUIRE(gl2.enable(GL_LIGHTING, true));
    REQUIRE(draw_model(gl2, m, false));
    REQUIRE(gl2.finish_scene());
    CHECK(scene2.states[scene2.batches[0].state].lighting);
}
