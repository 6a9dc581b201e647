// glim export round trip: run a scene, export it as glTF, draw the export with
// glimDrawGLTF in a replay script with the same camera and lights, render both
// and compare with the conformance metrics and tolerances. Also what the
// export contains (camera, lights, materials) and the glim* builtins' errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/wait.h>
#include <filesystem>
#include <fstream>

#include <tiny_gltf.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"
#include "gltf/gltf_draw.hpp"
#include "gltf/gltf_export.hpp"
#include "gltf/gltf_framing.hpp"
#include "gltf/gltf_load.hpp"
#include "geometry/vertex_normals.hpp"
#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "tests/conformance/compare/image_compare.hpp"
#include "tests/script_runner.hpp"
#include "tests/skip.hpp"

using namespace glim;

namespace {

const std::string models = std::string(GLIM_SOURCE_DIR) + "/tests/gltf/";

std::filesystem::path scratch_dir() {
    auto dir = std::filesystem::path(GLIM_BINARY_DIR) / "gltf_roundtrip_test";
    std::filesystem::create_directories(dir);
    return dir;
}

/// Runs a script (text under the name `path`, which sets its directory) into a Scene.
render::Scene run(const std::string& path, const std::string& text) {
    SourceFile file(path, text);
    test::ScriptResult r;
    test::run_script(file, r);
    INFO(format_diagnostics(r.sink, file));
    REQUIRE(r.parsed);
    REQUIRE(r.status == interp::RunStatus::ok);
    return std::move(r.scene);
}

conformance::Image image_of(const render::Scene& scene) {
    render::RenderOptions ro;
    ro.threads = 1;
    const render::Framebuffer fb = render::render(scene, ro);
    conformance::Image img{fb.width, fb.height, {}};
    for (const render::RGBA8& c : fb.color) img.rgba.insert(img.rgba.end(), {c.r, c.g, c.b, c.a});
    return img;
}

conformance::Rgba8 background_of(const render::Scene& scene) {
    const glm::vec4 c = scene.clears.empty() ? glm::vec4(0) : scene.clears.back().clear_color;
    return {render::unorm8_from_float(c.r), render::unorm8_from_float(c.g), render::unorm8_from_float(c.b),
            render::unorm8_from_float(c.a)};
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
    return s;
}

struct RoundTrip {
    render::Scene original;
    gltf::ExportResult exported;
    conformance::Metrics metrics;
};

/// Exports `scene_name`.glim to `export_name`, replays it with `scene_name`_replay.glim.
/// `rule_only` renames the exact GL materials away, leaving the glTF factors.
RoundTrip round_trip(const std::string& scene_name, const std::string& export_name, bool rule_only) {
    RoundTrip rt;
    const std::string scene_path = models + scene_name + ".glim";
    rt.original = run(scene_path, test::read_text(scene_path));
    std::string error;
    const bool binary = export_name.size() > 4 && export_name.substr(export_name.size() - 4) == ".glb";
    std::optional<gltf::ExportResult> ex = gltf::export_gltf(rt.original, binary, error);
    INFO(error);
    REQUIRE(ex);
    rt.exported = *ex;
    std::string bytes(ex->bytes.begin(), ex->bytes.end());
    if (rule_only) {
        REQUIRE(bytes.find("glim_gl_material") != std::string::npos);
        bytes = replace_all(bytes, "glim_gl_material", "glim_gl_materiaX");
    }
    const std::string export_path = (scratch_dir() / export_name).string();
    std::ofstream(export_path, std::ios::binary) << bytes;

    const std::string replay_path = models + scene_name + "_replay.glim";
    const std::string replay_text = replace_all(test::read_text(replay_path), "@EXPORT@", export_path);
    const render::Scene replay = run(replay_path, replay_text);

    const conformance::Image a = image_of(rt.original), b = image_of(replay);
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    rt.metrics = conformance::compare(a, b, background_of(rt.original));
    std::printf("round trip %s -> %s%s: mean abs %.4f, over 2: %.4f%%, coverage: %.4f%%, max %d, %zu triangles\n",
                scene_name.c_str(), export_name.c_str(), rule_only ? " (material rule only)" : "",
                rt.metrics.mean_abs_diff, 100 * rt.metrics.fraction_over_2, 100 * rt.metrics.coverage_diff,
                rt.metrics.max_channel_diff, rt.original.triangle_count());
    return rt;
}

tinygltf::Model parse_export(const gltf::ExportResult& ex) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model m;
    std::string err, warn;
    const std::string s(ex.bytes.begin(), ex.bytes.end());
    const bool ok = s.compare(0, 4, "glTF") == 0
                        ? loader.LoadBinaryFromMemory(&m, &err, &warn, ex.bytes.data(), static_cast<unsigned>(ex.bytes.size()))
                        : loader.LoadASCIIFromString(&m, &err, &warn, s.data(), static_cast<unsigned>(s.size()), "");
    INFO(err);
    REQUIRE(ok);
    return m;
}

/// The direction a node's -Z points to after its rotation.
glm::vec3 minus_z_of(const tinygltf::Node& n) {
    REQUIRE(n.rotation.size() == 4);
    const glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    return glm::vec3(q * glm::dvec3(0, 0, -1));
}

bool near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) { return glm::length(a - b) <= eps; }

}  // namespace

TEST_CASE("round trip: lit GLUT/GLU solids through .gltf and .glb match within the conformance tolerances") {
    for (const char* name : {"roundtrip_lit.gltf", "roundtrip_lit.glb"}) {
        RoundTrip rt = round_trip("roundtrip_lit", name, false);
        CHECK(conformance::passes(rt.metrics));
        CHECK(rt.metrics.mean_abs_diff <= 0.3);
        CHECK(rt.metrics.fraction_over_2 <= 0.003);
        CHECK(rt.metrics.coverage_diff <= 0.0005);
    }
}

TEST_CASE("round trip: orthographic scene with glimVertexNormals and a glTF model, materials by the rule alone") {
    RoundTrip rt = round_trip("roundtrip_ortho", "roundtrip_ortho.gltf", true);
    CHECK(conformance::passes(rt.metrics));
}

TEST_CASE("round trip: the comparison notices a wrong replay") {
    // The lit export drawn without its materials (the current GL material instead).
    RoundTrip rt;
    const std::string scene_path = models + "roundtrip_lit.glim";
    rt.original = run(scene_path, test::read_text(scene_path));
    std::string error;
    auto ex = gltf::export_gltf(rt.original, false, error);
    REQUIRE(ex);
    const std::string export_path = (scratch_dir() / "roundtrip_lit_wrong.gltf").string();
    std::ofstream(export_path, std::ios::binary).write(reinterpret_cast<const char*>(ex->bytes.data()),
                                                        static_cast<std::streamsize>(ex->bytes.size()));
    const std::string replay_path = models + "roundtrip_lit_replay.glim";
    std::string text = replace_all(test::read_text(replay_path), "@EXPORT@", export_path);
    text = replace_all(text, "glimGLTFMaterials(GL_TRUE);", "glimGLTFMaterials(GL_FALSE);");
    const render::Scene replay = run(replay_path, text);
    const auto m = conformance::compare(image_of(rt.original), image_of(replay), background_of(rt.original));
    CHECK_FALSE(conformance::passes(m));
    CHECK(m.coverage_diff == 0);  // same geometry, other colours
}

TEST_CASE("export: camera, KHR_lights_punctual lights and materials") {
    const std::string scene_path = models + "roundtrip_lit.glim";
    const render::Scene scene = run(scene_path, test::read_text(scene_path));
    std::string error;
    auto ex = gltf::export_gltf(scene, false, error);
    REQUIRE(ex);
    const tinygltf::Model m = parse_export(*ex);
    CHECK(m.asset.version == "2.0");
    CHECK(std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_lights_punctual") != m.extensionsUsed.end());
    CHECK(m.meshes.size() == scene.batches.size());

    // gluPerspective(35, 4/3, 1, 30).
    REQUIRE(m.cameras.size() == 1);
    const tinygltf::Camera& cam = m.cameras[0];
    CHECK(cam.type == "perspective");
    CHECK(cam.perspective.yfov == Approx(35.0 * M_PI / 180.0).epsilon(1e-6));
    CHECK(cam.perspective.aspectRatio == Approx(4.0 / 3.0).epsilon(1e-6));
    CHECK(cam.perspective.znear == Approx(1.0).epsilon(1e-5));
    CHECK(cam.perspective.zfar == Approx(30.0).epsilon(1e-4));

    // The three lights, in eye space as GL stored them.
    REQUIRE(m.lights.size() == 3);
    const render::RenderState& st = scene.states[scene.batches.back().state];
    auto node_of_light = [&](int light) -> const tinygltf::Node& {
        for (const tinygltf::Node& n : m.nodes) {
            auto it = n.extensions.find("KHR_lights_punctual");
            if (it != n.extensions.end() && it->second.Get("light").GetNumberAsInt() == light) return n;
        }
        FAIL("no node for light " << light);
        return m.nodes[0];
    };
    CHECK(m.lights[0].type == "directional");
    // The light shines from its position towards the origin: -Z along -position.
    CHECK(near(minus_z_of(node_of_light(0)), -glm::normalize(glm::vec3(st.lights[0].position_eye))));
    CHECK(m.lights[1].type == "point");
    const tinygltf::Node& bulb = node_of_light(1);
    REQUIRE(bulb.translation.size() == 3);
    CHECK(near(glm::vec3(bulb.translation[0], bulb.translation[1], bulb.translation[2]),
               glm::vec3(st.lights[1].position_eye)));
    // Directional: pi lux per unit of GL diffuse (GL's default white light 0 gives pi).
    CHECK(m.lights[0].intensity == Approx(M_PI));
    CHECK(m.lights[1].intensity > 0.9 * M_PI);  // candela: the fall-off from the light to the solids
    CHECK(m.lights[1].color[1] == Approx(0.6 / 0.9));
    CHECK(m.lights[2].type == "spot");
    CHECK(m.lights[2].spot.outerConeAngle == Approx(30.0 * M_PI / 180.0));
    CHECK(m.lights[2].spot.innerConeAngle == 0.0);
    CHECK(near(minus_z_of(node_of_light(2)), glm::normalize(st.lights[2].spot_direction_eye)));
    CHECK(m.lights[1].extras.Get("glim_gl_light").Get("quadratic_attenuation").GetNumberAsDouble() == Approx(0.05));
    bool noted = false;
    for (const std::string& n : ex->notes) noted = noted || n.find("attenuation") != std::string::npos;
    CHECK(noted);

    // The teapot's material by the inverse rule, the exact one in extras.
    const tinygltf::Material& teapot = m.materials[m.meshes[0].primitives[0].material];
    CHECK(teapot.pbrMetallicRoughness.baseColorFactor == std::vector<double>{0.7f, 0.1f, 0.1f, 1.0f});
    CHECK(teapot.pbrMetallicRoughness.roughnessFactor == Approx(std::pow(2.0 / 42.0, 0.25)));
    CHECK(teapot.extras.Get("glim_gl_material").Get("shininess").GetNumberAsDouble() == 40.0);
}

TEST_CASE("export: orthographic camera with an off-centre box and a negative near plane") {
    const std::string scene_path = models + "roundtrip_ortho.glim";
    const render::Scene scene = run(scene_path, test::read_text(scene_path));
    std::string error;
    auto ex = gltf::export_gltf(scene, true, error);
    REQUIRE(ex);
    const tinygltf::Model m = parse_export(*ex);
    REQUIRE(m.cameras.size() == 1);
    // glOrtho(-2.5, 1.5, -2, 2, -3, 10): half sizes 2 and 2, centre (-0.5, 0),
    // near -3 moved to 0 by putting the camera 3 units back.
    const tinygltf::Camera& cam = m.cameras[0];
    CHECK(cam.type == "orthographic");
    CHECK(cam.orthographic.xmag == Approx(2.0));
    CHECK(cam.orthographic.ymag == Approx(2.0));
    CHECK(cam.orthographic.znear == Approx(0.0).margin(1e-5));
    CHECK(cam.orthographic.zfar == Approx(13.0).epsilon(1e-5));
    for (const tinygltf::Node& n : m.nodes)
        if (n.camera == 0) {
            REQUIRE(n.translation.size() == 3);
            CHECK(n.translation[0] == Approx(-0.5));
            CHECK(n.translation[1] == Approx(0.0).margin(1e-6));
            CHECK(n.translation[2] == Approx(3.0).epsilon(1e-5));
        }
}

TEST_CASE("export: a script that draws nothing gives a valid glTF without meshes") {
    const render::Scene scene = run("empty.glim", "glClear(GL_COLOR_BUFFER_BIT);");
    std::string error;
    auto ex = gltf::export_gltf(scene, false, error);
    REQUIRE(ex);
    const tinygltf::Model m = parse_export(*ex);
    CHECK(m.meshes.empty());
    CHECK(m.buffers.empty());
}

TEST_CASE("export: points and lines become glTF POINTS and LINES primitives with their vertices") {
    const render::Scene scene = run("lines.glim",
                                    "glBegin(GL_LINE_LOOP); glVertex2f(0, 0); glVertex2f(1, 0); glVertex2f(1, 1); glEnd();"
                                    "glBegin(GL_POINTS); glVertex2f(0.5f, 0.5f); glVertex2f(0.25f, 0.75f); glEnd();");
    std::string error;
    auto ex = gltf::export_gltf(scene, false, error);
    REQUIRE(ex);
    const tinygltf::Model m = parse_export(*ex);
    REQUIRE(m.meshes.size() == 2);
    const tinygltf::Primitive& lines = m.meshes[0].primitives.at(0);
    const tinygltf::Primitive& points = m.meshes[1].primitives.at(0);
    CHECK(lines.mode == TINYGLTF_MODE_LINE);
    CHECK(points.mode == TINYGLTF_MODE_POINTS);
    // The loop's three segments, closing back to the first vertex; the vertices shared.
    CHECK(m.accessors.at(static_cast<std::size_t>(lines.indices)).count == 6);
    CHECK(m.accessors.at(static_cast<std::size_t>(lines.attributes.at("POSITION"))).count == 3);
    CHECK(m.accessors.at(static_cast<std::size_t>(points.indices)).count == 2);
}

// ------------------------------------------------------------------ builtins

namespace {

std::string run_errors(const std::string& path, const std::string& text) {
    SourceFile file(path, text);
    test::ScriptResult r;
    test::run_script(file, r);
    REQUIRE(r.parsed);
    return format_diagnostics(r.sink, file);
}

}  // namespace

TEST_CASE("glimDrawGLTF reports a bad file at the call, naming the file and the reason") {
    const std::string script = models + "probe.glim";
    const std::string d = run_errors(script, "glLoadIdentity();\n  glimDrawGLTF(\"no_such.gltf\");\n");
    INFO(d);
    CHECK(d.find("probe.glim:2:3") != std::string::npos);
    // Relative to the script's directory.
    CHECK(d.find("glimDrawGLTF: " + models + "no_such.gltf: the file does not exist") != std::string::npos);
    const std::string bad = (scratch_dir() / "bad.gltf").string();
    std::ofstream(bad) << "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [{\"primitives\": [{\"attributes\": "
                          "{\"POSITION\": 3}}]}], \"nodes\": [{\"mesh\": 0}]}";
    const std::string d2 = run_errors(script, "glimDrawGLTF(\"" + bad + "\");\n");
    INFO(d2);
    CHECK(d2.find("refers to accessor 3, but the file has 0") != std::string::npos);
}

TEST_CASE("glimGLTFCamera, glimGLTFBounds and glimGLTFLights report bad requests at the call") {
    const std::string script = models + "probe.glim";
    const std::string d = run_errors(script, "glimGLTFCamera(\"khronos/Cameras.gltf\", 2);\n");
    INFO(d);
    CHECK(d.find("probe.glim:1:40: error: glimGLTFCamera: " + models +
                 "khronos/Cameras.gltf: camera 2 does not exist: the file has 2 cameras") != std::string::npos);
    // A camera no node places has no view.
    const std::string unplaced = (scratch_dir() / "unplaced_camera.gltf").string();
    std::string cams = test::read_text(models + "khronos/Cameras.gltf");
    cams.replace(cams.find("\"camera\" : 1"), 12, "\"camera\" : 0");
    std::ofstream(unplaced) << cams;
    const std::string d1 = run_errors(script, "glimGLTFCamera(\"" + unplaced + "\", 1);\n");
    INFO(d1);
    CHECK(d1.find("cameras[1] is placed by no node of the scene, so it has no view") != std::string::npos);
    // Nothing drawn: no bounds, an error rather than a box of zeros.
    const std::string d2 = run_errors(script, "GLfloat lo[3], hi[3];\nglimGLTFBounds(\"empty_scene.gltf\", lo, hi);\n");
    INFO(d2);
    CHECK(d2.find("probe.glim:2:1: warning: glimGLTFBounds: " + models +
                  "empty_scene.gltf: the default scene, scenes[0], has no nodes; nothing is drawn") != std::string::npos);
    CHECK(d2.find("probe.glim:2:1: error: glimGLTFBounds: " + models +
                  "empty_scene.gltf: the default scene draws no triangles, so it has no bounds") != std::string::npos);
    // Too small an output array: an error at the argument.
    const std::string d3 = run_errors(script, "GLfloat lo[2], hi[3];\nglimGLTFBounds(\"lights.gltf\", lo, hi);\n");
    INFO(d3);
    CHECK(d3.find("glimGLTFBounds writes 3 elements to argument 2, but it has only 2") != std::string::npos);
    // Inside a display list, where the viewport would be read at compile time.
    const std::string d4 = run_errors(script, "glNewList(1, GL_COMPILE);\nglimGLTFCamera(\"lights.gltf\", 0);\n");
    INFO(d4);
    CHECK(d4.find("glimGLTFCamera inside glNewList/glEndList is not supported") != std::string::npos);
    // glimGLTFScene picks a scene the file must have.
    const std::string d5 = run_errors(script, "glimGLTFScene(1);\nglimDrawGLTF(\"lights.gltf\");\n");
    INFO(d5);
    CHECK(d5.find("lights.gltf: there is no scene 1: the file has 1") != std::string::npos);
    const std::string d6 = run_errors(script, "glimGLTFScene(-2);\n");
    INFO(d6);
    CHECK(d6.find("glimGLTFScene takes a scene index of 0 or more, or -1 for each file's default") != std::string::npos);
}

TEST_CASE("glimGLTFLights: more lights than GL's 8 light the first 8 and warn once") {
    // lights.gltf and nine more nodes placing its point light: 12 lights.
    const std::string text = test::read_text(models + "lights.gltf");
    const std::string path = (scratch_dir() / "nine_lights.gltf").string();
    tinygltf::TinyGLTF io;
    tinygltf::Model m;
    std::string err, warn;
    REQUIRE(io.LoadASCIIFromString(&m, &err, &warn, text.data(), static_cast<unsigned>(text.size()), models));
    for (int i = 0; i < 9; ++i) {
        tinygltf::Node n;
        tinygltf::Value::Object light;
        light["light"] = tinygltf::Value(1);
        n.extensions["KHR_lights_punctual"] = tinygltf::Value(light);
        m.nodes.push_back(n);
        m.scenes[0].nodes.push_back(static_cast<int>(m.nodes.size() - 1));
    }
    REQUIRE(io.WriteGltfSceneToFile(&m, path, true, true, true, false));
    const std::string d = run_errors(models + "probe.glim", "glimGLTFLights(GL_TRUE);\nglimDrawGLTF(\"" + path + "\");\n");
    INFO(d);
    // Nodes 1 to 8 hold the first 8 lights.
    CHECK(d.find("the file places 12 lights; GL has 8, so 4 (from nodes[9] on) are not lit") != std::string::npos);
}

TEST_CASE("glimVertexNormals and glimCreaseAngle validate like GL calls") {
    const std::string script = models + "probe.glim";
    CHECK(run_errors(script, "glimVertexNormals(GL_LIGHTING);\n").find("GL_INVALID_ENUM") != std::string::npos);
    CHECK(run_errors(script, "glimCreaseAngle(200.0f);\n").find("GL_INVALID_VALUE") != std::string::npos);
    CHECK(run_errors(script, "glBegin(GL_TRIANGLES);\nglimVertexNormals(GLIM_WEIGHT_AREA);\nglEnd();\n")
              .find("GL_INVALID_OPERATION") != std::string::npos);
    // Left on at the end of the script: the group ends there, normals computed.
    SourceFile file(script, "glimVertexNormals(GLIM_WEIGHT_UNIFORM);\nglBegin(GL_TRIANGLES);\nglNormal3f(1, 0, 0);\n"
                            "glVertex3f(0, 0, 0); glVertex3f(1, 0, 0); glVertex3f(0, 1, 0);\nglEnd();\n");
    test::ScriptResult r;
    test::run_script(file, r);
    REQUIRE(r.status == interp::RunStatus::ok);
    for (const glm::vec3& n : r.scene.vertices.normal_eye) CHECK(n == glm::vec3(0, 0, 1));
}

TEST_CASE("examples/gltf/lit_model.glim draws its three models") {
    const std::string path = std::string(GLIM_SOURCE_DIR) + "/examples/gltf/lit_model.glim";
    const render::Scene scene = run(path, test::read_text(path));
    // hierarchy: 4 cubes; icosphere: 320; cube_shared: 12 triangles.
    CHECK(scene.triangle_count() == 4 * 12 + 320 + 12);
    const conformance::Image img = image_of(scene);
    const conformance::Rgba8 bg = background_of(scene);
    std::size_t drawn = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) drawn += std::memcmp(img.pixel(x, y), bg.data(), 4) != 0;
    CHECK(drawn > 20000);
}

TEST_CASE("glim export on the command line") {
    const std::filesystem::path glim = std::filesystem::path(GLIM_BINARY_DIR) / "glim";
    REQUIRE(std::filesystem::exists(glim));
    const std::string scene = std::string(GLIM_SOURCE_DIR) + "/tests/gltf/roundtrip_lit.glim";
    const std::string out = (scratch_dir() / "cli_export.glb").string();
    std::filesystem::remove(out);
    const std::string cmd = "'" + glim.string() + "' export '" + scene + "' -o '" + out + "' 2>/dev/null";
    CHECK(std::system(cmd.c_str()) == 0);
    gltf::ExportResult read_back;
    const std::string bytes = test::read_text(out);
    read_back.bytes.assign(bytes.begin(), bytes.end());
    const tinygltf::Model m = parse_export(read_back);
    CHECK(m.meshes.size() == 3);
    CHECK(m.lights.size() == 3);
    // A usage error (exit status 2) for an output that is neither .gltf nor .glb.
    const std::string bad = "'" + glim.string() + "' export '" + scene + "' -o x.obj 2>/dev/null";
    const int status = std::system(bad.c_str());
    CHECK(WEXITSTATUS(status) == 2);
}

TEST_CASE("vertex normals agree with examples/lecture/vertex_normals.glim's own C implementation") {
    // That example computes the three weightings in plain C (uniform, area,
    // angle; one viewport each) and passes them to glNormal: an independent
    // reference for compute_corner_normals on the same eye-space triangles.
    const std::string path = std::string(GLIM_SOURCE_DIR) + "/examples/lecture/vertex_normals.glim";
    REQUIRE(std::filesystem::exists(path));
    const render::Scene scene = run(path, test::read_text(path));
    REQUIRE(scene.batches.size() == 3);
    const geometry::NormalWeight weights[3] = {geometry::NormalWeight::uniform, geometry::NormalWeight::area,
                                             geometry::NormalWeight::angle};
    float apex_x[3] = {};
    for (int mode = 0; mode < 3; ++mode) {
        const render::DrawBatch& b = scene.batches[mode];
        std::vector<glm::vec3> positions;
        std::vector<std::uint32_t> triangles;
        for (std::uint32_t i = b.first_index; i < b.first_index + b.index_count; ++i) {
            positions.push_back(glm::vec3(scene.vertices.position_eye[scene.indices[i]]));
            triangles.push_back(static_cast<std::uint32_t>(triangles.size()));
        }
        geometry::VertexNormalOptions options;
        options.weight = weights[mode];
        const std::vector<glm::vec3> ours = geometry::compute_corner_normals(positions, triangles, options);
        for (std::size_t c = 0; c < triangles.size(); ++c) {
            const glm::vec3 theirs = scene.vertices.normal_eye[scene.indices[b.first_index + c]];
            INFO("mode " << mode << " corner " << c);
            CHECK(glm::length(ours[c] - theirs) < 2e-6f);
        }
        // The apex (corner 0 of every triangle): its x, the same in eye and object
        // space under this gluLookAt, as a double-precision script computes it.
        apex_x[mode] = ours[0].x;
    }
    // Eye space differs from object space by the gluLookAt rotation, whose x axis is object x.
    CHECK(apex_x[0] == Approx(0.3685).margin(1e-4));
    CHECK(apex_x[1] == Approx(0.0).margin(1e-5));
    CHECK(apex_x[2] == Approx(-0.1998).margin(1e-4));
}

// ------------------------------------------------------------------ export as other tools read it

namespace {

const std::filesystem::path glim_binary = std::filesystem::path(GLIM_BINARY_DIR) / "glim";

/// `glim export SCRIPT -o OUT`; true when it exits 0.
bool cli_export(const std::string& script, const std::string& out) {
    std::filesystem::remove(out);
    const std::string cmd = "'" + glim_binary.string() + "' export '" + script + "' -o '" + out + "' 2>/dev/null";
    return std::system(cmd.c_str()) == 0 && std::filesystem::exists(out);
}

tinygltf::Model read_export(const std::string& path) {
    gltf::ExportResult r;
    const std::string bytes = test::read_text(path);
    r.bytes.assign(bytes.begin(), bytes.end());
    return parse_export(r);
}

/// The 1-based line of the first occurrence of `what` in `text`.
std::uint32_t line_of(const std::string& text, const std::string& what) {
    const std::size_t at = text.find(what);
    REQUIRE(at != std::string::npos);
    return static_cast<std::uint32_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n') + 1);
}

/// For each triangle of a TRIANGLES primitive: +1 when its counter-clockwise
/// normal points along the sum of its vertex normals, -1 against, 0 undecided.
std::vector<int> facing_of(const tinygltf::Model& m, const tinygltf::Primitive& p) {
    auto floats = [&](int accessor, int n) {
        const tinygltf::Accessor& a = m.accessors.at(static_cast<std::size_t>(accessor));
        const tinygltf::BufferView& v = m.bufferViews.at(static_cast<std::size_t>(a.bufferView));
        const unsigned char* d = m.buffers.at(static_cast<std::size_t>(v.buffer)).data.data() + v.byteOffset + a.byteOffset;
        std::vector<float> out(a.count * static_cast<std::size_t>(n));
        std::memcpy(out.data(), d, out.size() * 4);
        return out;
    };
    const std::vector<float> pos = floats(p.attributes.at("POSITION"), 3), nor = floats(p.attributes.at("NORMAL"), 3);
    const tinygltf::Accessor& ia = m.accessors.at(static_cast<std::size_t>(p.indices));
    REQUIRE(ia.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
    const tinygltf::BufferView& iv = m.bufferViews.at(static_cast<std::size_t>(ia.bufferView));
    std::vector<std::uint32_t> idx(ia.count);
    std::memcpy(idx.data(), m.buffers[static_cast<std::size_t>(iv.buffer)].data.data() + iv.byteOffset + ia.byteOffset,
                idx.size() * 4);
    auto at = [](const std::vector<float>& v, std::uint32_t i) { return glm::vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
    std::vector<int> out;
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        const glm::vec3 a = at(pos, idx[t]), b = at(pos, idx[t + 1]), c = at(pos, idx[t + 2]);
        const float d = glm::dot(glm::cross(b - a, c - a), at(nor, idx[t]) + at(nor, idx[t + 1]) + at(nor, idx[t + 2]));
        out.push_back(d > 0 ? 1 : d < 0 ? -1 : 0);
    }
    return out;
}

std::vector<std::string> exportable_scripts() {
    std::vector<std::string> v;
    for (const char* dir : {"tests/scenes", "examples/lecture", "examples/gltf", "tests/gltf"})
        for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(GLIM_SOURCE_DIR) / dir))
            if (e.path().extension() == ".glim" && e.path().stem().string().find("_replay") == std::string::npos)
                v.push_back(e.path().string());
    std::sort(v.begin(), v.end());
    return v;
}

/// Exports every example and test scene, plus a script that draws nothing, into
/// `folder` (one per test case: ctest runs them at once); returns the files.
std::vector<std::string> export_everything(const std::string& folder) {
    std::vector<std::string> files;
    const std::filesystem::path dir = scratch_dir() / folder;
    std::filesystem::create_directories(dir);
    for (const std::string& script : exportable_scripts()) {
        const std::string out = (dir / (std::filesystem::path(script).stem().string() + ".gltf")).string();
        INFO(script);
        CHECK(cli_export(script, out));
        files.push_back(out);
    }
    const std::string empty_script = (dir / "draws_nothing.glim").string();
    std::ofstream(empty_script) << "int main(void) { return 0; }\n";
    const std::string empty_out = (dir / "draws_nothing.gltf").string();
    CHECK(cli_export(empty_script, empty_out));
    files.push_back(empty_out);
    return files;
}

bool have_command(const std::string& name) {
    return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace

TEST_CASE("export: nodes and meshes are named after the call and line that drew them") {
    const std::string script = std::string(GLIM_SOURCE_DIR) + "/tests/scenes/glut_solids.glim";
    const std::string out = (scratch_dir() / "named.gltf").string();
    REQUIRE(cli_export(script, out));
    const tinygltf::Model m = read_export(out);
    const std::string text = test::read_text(script);
    const std::string teapot = "glutSolidTeapot (line " + std::to_string(line_of(text, "glutSolidTeapot(")) + ")";
    const std::string cube = "glutSolidCube (line " + std::to_string(line_of(text, "glutSolidCube(")) + ")";
    bool found_teapot = false, found_cube = false;
    for (const tinygltf::Node& n : m.nodes) {
        found_teapot = found_teapot || n.name == teapot;
        found_cube = found_cube || n.name == cube;
        if (n.mesh >= 0) CHECK(m.meshes[static_cast<std::size_t>(n.mesh)].name == n.name);
    }
    CHECK(found_teapot);
    CHECK(found_cube);
}

TEST_CASE("export: triangles wind as glTF expects, doubleSided where GL culled nothing") {
    // The GLUT teapot's patches wind clockwise; GL lit both sides by the normals.
    const std::string teapot = std::string(GLIM_SOURCE_DIR) + "/tests/scenes/phong_glut_teapot.glim";
    const render::Scene scene = run(teapot, test::read_text(teapot));
    std::size_t against_in_gl = 0, triangles = 0;
    for (std::size_t t = 0; t < scene.triangle_count(); ++t) {
        auto p = [&](int k) { return glm::vec3(scene.vertices.position_eye[scene.indices[3 * t + k]]); };
        glm::vec3 n(0.0f);
        for (int k = 0; k < 3; ++k) n += scene.vertices.normal_eye[scene.indices[3 * t + k]];
        const float d = glm::dot(glm::cross(p(1) - p(0), p(2) - p(0)), n);
        triangles += d != 0;
        against_in_gl += d < 0;
    }
    CHECK(against_in_gl > triangles * 9 / 10);  // what the issue saw: wound against their normals
    std::string error;
    auto ex = gltf::export_gltf(scene, false, error);
    REQUIRE(ex);
    const tinygltf::Model m = parse_export(*ex);
    std::size_t with = 0, against = 0;
    for (const tinygltf::Mesh& mesh : m.meshes)
        for (const tinygltf::Primitive& p : mesh.primitives) {
            CHECK(m.materials[static_cast<std::size_t>(p.material)].doubleSided);
            for (int f : facing_of(m, p)) (f > 0 ? with : against) += f != 0;
        }
    CHECK(against == 0);
    CHECK(with > 3000);

    // Culled, with glFrontFace(GL_CW): GL's front (the cylinder's inside) is glTF's, single-sided;
    // not culled under two-sided lighting: GL's facing too, double-sided.
    const std::string cyl = std::string(GLIM_SOURCE_DIR) + "/tests/scenes/cull_front_face_lit.glim";
    const render::Scene cs = run(cyl, test::read_text(cyl));
    auto cex = gltf::export_gltf(cs, false, error);
    REQUIRE(cex);
    const tinygltf::Model cm = parse_export(*cex);
    REQUIRE(cm.meshes.size() == 2);
    for (std::size_t k = 0; k < 2; ++k) {
        const tinygltf::Primitive& p = cm.meshes[k].primitives.at(0);
        CHECK(cm.materials[static_cast<std::size_t>(p.material)].doubleSided == (k == 1));
        for (int f : facing_of(cm, p)) CHECK(f == -1);  // outward normals, inside is the front
    }
}

TEST_CASE("export: unlit geometry as KHR_materials_unlit with COLOR_0, drawn back unlit in its colours") {
    const std::string script = std::string(GLIM_SOURCE_DIR) + "/tests/scenes/prim_smooth.glim";
    const render::Scene scene = run(script, test::read_text(script));
    std::string error;
    auto ex = gltf::export_gltf(scene, false, error);
    REQUIRE(ex);
    const tinygltf::Model m = parse_export(*ex);
    CHECK(std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_materials_unlit") != m.extensionsUsed.end());
    for (const tinygltf::Mesh& mesh : m.meshes)
        for (const tinygltf::Primitive& p : mesh.primitives) {
            CHECK(p.attributes.count("COLOR_0") == 1);
            CHECK(m.materials[static_cast<std::size_t>(p.material)].extensions.count("KHR_materials_unlit") == 1);
        }
    // Read back and drawn with the file's materials: lighting off, each vertex in its GL colour.
    const std::string bytes(ex->bytes.begin(), ex->bytes.end());
    std::optional<gltf::Model> model = gltf::load_gltf_bytes("prim_smooth.gltf", bytes, ".", error);
    INFO(error);
    REQUIRE(model);
    CHECK(model->warnings.empty());
    render::Scene replay;
    gl::GlContext gl(replay);
    REQUIRE(gl.enable(gl::GL_LIGHTING, true));
    REQUIRE(gltf::draw_model(gl, *model, true));
    REQUIRE(gl.finish_scene());
    REQUIRE(replay.triangle_count() == scene.triangle_count());
    // Triangle by triangle (the export may start a triangle at another corner to wind it).
    auto corners = [](const render::Scene& sc, std::size_t t) {
        std::vector<std::array<float, 7>> v;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = sc.indices[3 * t + static_cast<std::size_t>(k)];
            const glm::vec4 c = glm::clamp(sc.vertices.color[i], glm::vec4(0.0f), glm::vec4(1.0f));
            const glm::vec4& p = sc.vertices.position_eye[i];
            v.push_back({p.x, p.y, p.z, c.r, c.g, c.b, c.a});
        }
        std::sort(v.begin(), v.end());
        return v;
    };
    for (std::size_t t = 0; t < scene.triangle_count(); ++t) CHECK(corners(replay, t) == corners(scene, t));
    for (const render::DrawBatch& b : replay.batches) CHECK(!replay.states[b.state].lighting);
}

TEST_CASE("export: each viewport its own scene, with its own camera and lights") {
    const std::string script = std::string(GLIM_SOURCE_DIR) + "/examples/lecture/phong_terms.glim";
    const render::Scene scene = run(script, test::read_text(script));
    std::vector<render::Viewport> viewports;
    for (const render::DrawBatch& b : scene.batches) {
        const render::Viewport& v = scene.states[b.state].viewport;
        if (std::none_of(viewports.begin(), viewports.end(), [&](const render::Viewport& w) {
                return w.x == v.x && w.y == v.y && w.width == v.width && w.height == v.height;
            }))
            viewports.push_back(v);
    }
    REQUIRE(viewports.size() == 4);
    std::string error;
    auto ex = gltf::export_gltf(scene, false, error);
    REQUIRE(ex);
    const tinygltf::Model m = parse_export(*ex);
    REQUIRE(m.scenes.size() == 4);
    CHECK(m.defaultScene == 0);
    std::vector<int> owner(m.nodes.size(), -1);
    for (std::size_t s = 0; s < m.scenes.size(); ++s) {
        const render::Viewport& v = viewports[s];
        CHECK(m.scenes[s].name == "viewport " + std::to_string(s) + " (" + std::to_string(v.x) + ", " +
                                      std::to_string(v.y) + ", " + std::to_string(v.width) + "x" +
                                      std::to_string(v.height) + ")");
        int cameras = 0, lights = 0, meshes = 0;
        for (int n : m.scenes[s].nodes) {
            CHECK(owner[static_cast<std::size_t>(n)] == -1);  // no node in two scenes
            owner[static_cast<std::size_t>(n)] = static_cast<int>(s);
            const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(n)];
            cameras += node.camera >= 0;
            lights += node.extensions.count("KHR_lights_punctual") > 0;
            meshes += node.mesh >= 0;
        }
        CHECK(cameras == 1);
        CHECK(lights >= 1);
        CHECK(meshes >= 1);
        const tinygltf::Value& vp = m.scenes[s].extras.Get("glim").Get("viewport");
        REQUIRE(vp.ArrayLen() == 4);
        CHECK(vp.Get(2).GetNumberAsInt() == v.width);
    }
    bool noted = false;
    for (const std::string& n : ex->notes) noted = noted || n.find("4 viewports") != std::string::npos;
    CHECK(noted);
}

TEST_CASE("export: every example and test scene passes the Khronos glTF validator with no error or warning") {
    if (!have_command("node")) GLIM_SKIP("node is not installed (Debian: nodejs), so the Khronos validator cannot run");
    const std::string modules = std::string(GLIM_BINARY_DIR) + "/node_modules";
    const std::string probe = "NODE_PATH='" + modules + "' node -e \"require('gltf-validator')\" >/dev/null 2>&1";
    if (std::system(probe.c_str()) != 0)
        GLIM_SKIP("the npm package gltf-validator is not installed: npm install --prefix build gltf-validator");
    const std::vector<std::string> files = export_everything("for_validator");
    REQUIRE(files.size() > 80);
    std::string cmd = "NODE_PATH='" + modules + "' node '" + std::string(GLIM_SOURCE_DIR) + "/tools/gltf_validate.cjs'";
    for (const std::string& f : files) cmd += " '" + f + "'";
    const std::string report = (scratch_dir() / "for_validator" / "report.txt").string();
    const int status = std::system((cmd + " > '" + report + "' 2>&1").c_str());
    const std::string text = test::read_text(report);
    INFO(text);
    CHECK(status == 0);
    CHECK(text.find(std::to_string(files.size()) + " passed, 0 failed") != std::string::npos);
    std::printf("Khronos validator: %zu exports, %s", files.size(), text.substr(text.rfind('\n', text.size() - 2) + 1).c_str());
}

TEST_CASE("export: assimp reads every example and test scene") {
    if (!have_command("assimp")) GLIM_SKIP("assimp is not installed (Debian: assimp-utils)");
    const std::vector<std::string> files = export_everything("for_assimp");
    std::size_t read = 0;
    for (const std::string& f : files) {
        // assimp's default validation refuses any file without meshes, whoever wrote it: read that one raw.
        const bool empty = f.find("draws_nothing") != std::string::npos;
        const std::string cmd = "assimp info '" + f + "'" + (empty ? " -r" : "") + " >/dev/null 2>&1";
        INFO(f);
        const bool ok = std::system(cmd.c_str()) == 0;
        CHECK(ok);
        read += ok;
    }
    std::printf("assimp: read %zu of %zu exports\n", read, files.size());
}

// ------------------------------------------------------------------ export -> import -> render, every scene

namespace {

bool same(const render::Material& a, const render::Material& b) {
    return a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular && a.emission == b.emission &&
           a.shininess == b.shininess;
}

bool same_light(const render::Light& a, const render::Light& b) {
    return a.enabled == b.enabled && a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
           a.position_eye == b.position_eye && a.spot_direction_eye == b.spot_direction_eye &&
           a.spot_exponent == b.spot_exponent && a.spot_cutoff == b.spot_cutoff &&
           a.constant_attenuation == b.constant_attenuation && a.linear_attenuation == b.linear_attenuation &&
           a.quadratic_attenuation == b.quadratic_attenuation;
}

/// The triangle batches of each viewport, in the order the viewports were first
/// drawn in: the export's scenes.
std::vector<std::vector<std::size_t>> viewport_batches(const render::Scene& scene) {
    std::vector<std::vector<std::size_t>> groups;
    std::vector<render::Viewport> seen;
    for (std::size_t i = 0; i < scene.batches.size(); ++i) {
        const render::Viewport& v = scene.states[scene.batches[i].state].viewport;
        std::size_t g = 0;
        while (g < seen.size() && !(seen[g].x == v.x && seen[g].y == v.y && seen[g].width == v.width &&
                                    seen[g].height == v.height))
            ++g;
        if (g == seen.size()) {
            seen.push_back(v);
            groups.emplace_back();
        }
        groups[g].push_back(i);
    }
    return groups;
}

/// Why glTF (one set of lights and one camera per scene, front materials,
/// unit normals, no per-triangle provoking vertex) cannot hold what the batches
/// of one viewport drew, or why one replay cannot set their other GL state
/// once; "" if neither.
std::string not_representable(const render::Scene& scene, const std::vector<std::size_t>& batches) {
    const render::RenderState& a = scene.states[scene.batches[batches[0]].state];
    for (std::size_t i : batches) {
        const render::DrawBatch& b = scene.batches[i];
        const render::RenderState& s = scene.states[b.state];
        if (s.depth_test != a.depth_test || s.depth_func != a.depth_func || s.depth_write != a.depth_write ||
            s.shade_model != a.shade_model || s.cull != a.cull || s.light_model.ambient != a.light_model.ambient ||
            s.light_model.two_side != a.light_model.two_side || s.light_model.local_viewer != a.light_model.local_viewer ||
            s.light_model.separate_specular != a.light_model.separate_specular ||
            s.light_model.specular_model != a.light_model.specular_model || s.polygon_mode_front != render::PolygonMode::fill ||
            s.polygon_mode_back != render::PolygonMode::fill || s.depth_near != a.depth_near ||
            s.depth_far != a.depth_far || s.lighting != a.lighting)
            return "GL state that glTF does not hold changes between batches";
        if (s.color_material) return "glColorMaterial (one colour per batch)";
        if (s.fragment.any_per_fragment() || s.fragment.scissor_test || s.fragment.offset_fill)
            return "per-fragment operations";
        if (s.texture_unit.texture >= 0) return "texturing (not exported yet)";
        if (s.light_model.two_side && !same(s.front, s.back)) return "a back material";
        for (int l = 0; l < render::max_lights; ++l)
            if (!same_light(s.lights[l], a.lights[l])) return "lights that change between batches";
        for (std::uint32_t k = b.first_index; k < b.first_index + b.index_count; ++k) {
            if (std::fabs(glm::length(scene.vertices.normal_eye[scene.indices[k]]) - 1.0f) > 1e-3f)
                return "normals that are not unit length";
            const std::size_t t = k / 3;
            if (s.shade_model == render::ShadeModel::flat && t < scene.provoking.size() &&
                scene.provoking[t] != scene.indices[3 * t + 2])
                return "flat quads or polygons (provoking vertices)";
        }
    }
    return "";
}

std::string not_representable(const render::Scene& scene) {
    if (scene.batches.empty() || !scene.line_batches.empty() || !scene.point_batches.empty())
        return "not triangles alone";
    if (scene.clears.size() != 1) return "clears more than once";
    for (const render::Command& c : scene.commands)
        if (c.kind == render::Command::Kind::accum) return "the accumulation buffer";
    for (const std::vector<std::size_t>& g : viewport_batches(scene))
        if (std::string why = not_representable(scene, g); !why.empty()) return why;
    return "";
}

/// Replays scene `index` of an export into `gl`: the GL state glTF cannot hold
/// set from the first batch of that viewport; the camera, lights, geometry and
/// materials from the file, as glimGLTFCamera, glimGLTFLights and glimDrawGLTF
/// with the file's materials do.
void replay_viewport(gl::GlContext& gl, const render::RenderState& st, const gltf::Model& model, int camera) {
    using namespace glim::gl;
    REQUIRE(gl.viewport(st.viewport.x, st.viewport.y, st.viewport.width, st.viewport.height));
    static constexpr GLenum depth_funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    REQUIRE(gl.enable(GL_DEPTH_TEST, st.depth_test));
    REQUIRE(gl.depth_func(depth_funcs[static_cast<int>(st.depth_func)]));
    REQUIRE(gl.depth_mask(st.depth_write));
    REQUIRE(gl.depth_range(st.depth_near, st.depth_far));
    REQUIRE(gl.shade_model(st.shade_model == render::ShadeModel::flat     ? GL_FLAT
                           : st.shade_model == render::ShadeModel::smooth ? GL_SMOOTH
                                                                          : GL_PHONG_WIN));
    // The export wrote what GL showed as glTF's counter-clockwise front.
    REQUIRE(gl.enable(GL_CULL_FACE, st.cull));
    REQUIRE(gl.cull_face(GL_BACK));
    REQUIRE(gl.front_face(GL_CCW));
    REQUIRE(gl.light_model(GL_LIGHT_MODEL_AMBIENT, &st.light_model.ambient.x, 4));
    const float two_side = st.light_model.two_side, local = st.light_model.local_viewer;
    REQUIRE(gl.light_model(GL_LIGHT_MODEL_TWO_SIDE, &two_side, 1));
    REQUIRE(gl.light_model(GL_LIGHT_MODEL_LOCAL_VIEWER, &local, 1));
    const float control = static_cast<float>(st.light_model.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    REQUIRE(gl.light_model(GL_LIGHT_MODEL_COLOR_CONTROL, &control, 1));
    const float model_kind =
        static_cast<float>(st.light_model.specular_model == render::SpecularModel::reflection ? GLIM_REFLECTION : GLIM_HALFWAY);
    REQUIRE(gl.light_model(GLIM_SPECULAR_MODEL, &model_kind, 1));
    for (int l = 0; l < render::max_lights; ++l) REQUIRE(gl.enable(GL_LIGHT0 + static_cast<GLenum>(l), false));
    std::string error;
    const std::optional<gltf::CameraMatrices> cam =
        gltf::camera_matrices(model, camera, float(st.viewport.width) / float(st.viewport.height), error);
    INFO(error);
    REQUIRE(cam);
    REQUIRE(gl.matrix_mode(GL_PROJECTION));
    REQUIRE(gl.load_matrix(cam->clip_from_eye));
    REQUIRE(gl.matrix_mode(GL_MODELVIEW));
    REQUIRE(gl.load_matrix(cam->eye_from_scene));
    std::size_t applied = 0;
    REQUIRE(gltf::apply_lights(gl, model, applied));
    REQUIRE(gl.enable(GL_LIGHTING, st.lighting));
    REQUIRE(gltf::draw_model(gl, model, true));
}

/// The whole replay: the original's one clear, then each viewport's scene of the export.
render::Scene replay_export(const render::Scene& original, const std::string& bytes) {
    using namespace glim::gl;
    render::Scene out;
    GlContext gl(out);
    REQUIRE(gl.set_window_size(original.width, original.height));
    const render::ClearOp& op = original.clears[0];
    REQUIRE(gl.clear_color(op.clear_color.r, op.clear_color.g, op.clear_color.b, op.clear_color.a));
    REQUIRE(gl.clear_depth(op.clear_depth));
    REQUIRE(gl.clear((op.color ? GL_COLOR_BUFFER_BIT : 0u) | (op.depth ? GL_DEPTH_BUFFER_BIT : 0u)));
    const std::vector<std::vector<std::size_t>> groups = viewport_batches(original);
    for (std::size_t g = 0; g < groups.size(); ++g) {
        std::string error;
        const std::optional<gltf::Model> model =
            gltf::load_gltf_bytes("export.gltf", bytes, ".", error, {}, groups.size() > 1 ? static_cast<int>(g) : -1);
        INFO(error);
        REQUIRE(model);
        replay_viewport(gl, original.states[original.batches[groups[g][0]].state], *model, static_cast<int>(g));
    }
    REQUIRE(gl.finish_scene());
    return out;
}

}  // namespace

TEST_CASE("round trip: every example and test scene glTF can hold, export -> glimDrawGLTF -> render") {
    std::size_t tried = 0, identical = 0, within = 0, skipped = 0;
    std::string differing, reasons;
    for (const std::string& script : exportable_scripts()) {
        const render::Scene original = run(script, test::read_text(script));
        const std::string name = std::filesystem::path(script).stem().string();
        if (const std::string why = not_representable(original); !why.empty()) {
            ++skipped;
            reasons += "  " + name + ": " + why + "\n";
            continue;
        }
        std::string error;
        auto ex = gltf::export_gltf(original, false, error);
        REQUIRE(ex);
        INFO(script);
        const render::Scene replay = replay_export(original, std::string(ex->bytes.begin(), ex->bytes.end()));
        const conformance::Image a = image_of(original), b = image_of(replay);
        ++tried;
        const conformance::Metrics m = conformance::compare(a, b, background_of(original));
        if (a.rgba == b.rgba) ++identical;
        else differing += " " + name + " (max " + std::to_string(m.max_channel_diff) + ")";
        INFO(name);
        CHECK(conformance::passes(m));
        within += conformance::passes(m);
    }
    std::printf("round trip of %zu scenes: %zu pixel-identical, %zu within the conformance tolerances; differing:%s\n"
                "not tried (%zu), because glTF cannot hold what they draw:\n%s",
                tried, identical, within, differing.c_str(), skipped, reasons.c_str());
    CHECK(tried >= 20);
}
