// Vertex normals (geometry/vertex_normals.hpp) against hand-computed normals,
// and GlContext's glimVertexNormals groups driven directly.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"
#include "geometry/vertex_normals.hpp"

using namespace glim;
using namespace glim::gl;
using namespace glim::geometry;
using glm::vec3;

namespace {

bool near(const vec3& a, const vec3& b, float eps = 1e-6f) {
    return std::fabs(a.x - b.x) <= eps && std::fabs(a.y - b.y) <= eps && std::fabs(a.z - b.z) <= eps;
}

std::string str(const vec3& v) {
    return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

#define CHECK_VEC(a, b)                                   \
    do {                                                  \
        INFO(str(a) + " vs expected " + str(b));          \
        CHECK(near(a, b));                                \
    } while (0)

bool finite(const vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

VertexNormalOptions with(NormalWeight w, float crease = 180.0f) {
    VertexNormalOptions o;
    o.weight = w;
    o.crease_angle_degrees = crease;
    return o;
}

// The corner at the origin of the unit cube's three faces x = 0, y = 0, z = 0
// (outward normals -x, -y, -z). The x = 0 face is split by the diagonal through
// the origin, so the origin has two 45-degree triangles there and one
// 90-degree triangle on each other face; every triangle has area 1/2.
struct CubeCorner {
    std::vector<vec3> p{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {1, 0, 0}};
    // Winding counter-clockwise seen from outside (from -x, -y, -z respectively).
    std::vector<std::uint32_t> t{0, 2, 1,  0, 3, 2,   // x = 0: normal -x
                                 0, 4, 3,             // y = 0: (1,0,0) x (0,0,1) = -y
                                 0, 1, 4};            // z = 0: (0,1,0) x (1,0,0) = -z
};

}  // namespace

TEST_CASE("cube corner: uniform and area weights count the split face twice, angle weights do not") {
    CubeCorner c;
    // Uniform: 2(-x) + (-y) + (-z). Area: the same, every triangle has area 1/2.
    // Angle: (pi/4)(-x) * 2 + (pi/2)(-y) + (pi/2)(-z) = (pi/2)(-1, -1, -1).
    const vec3 unequal = glm::normalize(vec3(-2, -1, -1));
    const vec3 equal = glm::normalize(vec3(-1, -1, -1));
    auto uniform = compute_corner_normals(c.p, c.t, with(NormalWeight::uniform));
    auto area = compute_corner_normals(c.p, c.t, with(NormalWeight::area));
    auto angle = compute_corner_normals(c.p, c.t, with(NormalWeight::angle));
    for (int corner : {0, 3, 6, 9}) {  // the origin in every triangle
        CHECK_VEC(uniform[corner], unequal);
        CHECK_VEC(area[corner], unequal);
        CHECK_VEC(angle[corner], equal);
    }
    // Vertex (0,1,1) belongs to the two x = 0 triangles only: -x in every mode.
    CHECK_VEC(uniform[1], vec3(-1, 0, 0));
    CHECK_VEC(angle[5], vec3(-1, 0, 0));
    // Vertex (0,1,0) is in one x = 0 triangle and one z = 0 triangle.
    CHECK_VEC(uniform[2], glm::normalize(vec3(-1, 0, -1)));
}

TEST_CASE("regular tetrahedron: every mode points from the centre to the vertex") {
    std::vector<vec3> p{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    // Outward windings: each face omits one vertex; checked below against the centre.
    std::vector<std::uint32_t> t{0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
    for (std::size_t f = 0; f < 4; ++f) {
        const vec3 a = p[t[3 * f]], b = p[t[3 * f + 1]], c = p[t[3 * f + 2]];
        REQUIRE(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f) > 0);
    }
    for (NormalWeight w : {NormalWeight::uniform, NormalWeight::area, NormalWeight::angle}) {
        auto n = compute_corner_normals(p, t, with(w));
        for (std::size_t corner = 0; corner < t.size(); ++corner)
            CHECK_VEC(n[corner], glm::normalize(p[t[corner]]));
    }
}

TEST_CASE("irregular fan: the three weights give three different normals") {
    // Centre 0 = origin with three triangles:
    //   +z: legs (2,0,0), (0,1,0): area 1,   angle 90 deg
    //   +y: legs (0,0,1), (3,0,3): area 1.5, angle 45 deg
    //   +x: legs (0,2,0), (0,0,1): area 1,   angle 90 deg
    std::vector<vec3> p{{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {0, 0, 1}, {3, 0, 3}, {0, 2, 0}, {0, 0, 1}};
    std::vector<std::uint32_t> t{0, 1, 2, 0, 3, 4, 0, 5, 6};
    auto uniform = compute_corner_normals(p, t, with(NormalWeight::uniform));
    auto area = compute_corner_normals(p, t, with(NormalWeight::area));
    auto angle = compute_corner_normals(p, t, with(NormalWeight::angle));
    // uniform: x + y + z; area: 1 x + 1.5 y + 1 z; angle: (pi/2) x + (pi/4) y + (pi/2) z.
    CHECK_VEC(uniform[0], glm::normalize(vec3(1, 1, 1)));
    CHECK_VEC(area[0], glm::normalize(vec3(2, 3, 2)));
    CHECK_VEC(angle[0], glm::normalize(vec3(2, 1, 2)));
    CHECK_VEC(angle[3], angle[0]);
    CHECK_VEC(angle[6], angle[0]);
    // (0,0,1) appears twice (indices 3 and 6) and is welded: +y and +x faces,
    // angles atan2(|cross|, dot): 45 deg at (0,0,1) in the +y triangle? Its
    // edges are (0,0,-1) and (3,0,2): angle = atan2(3, -2); in the +x triangle
    // edges (0,0,-1), (0,2,-1): angle = atan2(2, 1).
    const float a_y = std::atan2(3.0f, -2.0f), a_x = std::atan2(2.0f, 1.0f);
    CHECK_VEC(angle[4], glm::normalize(vec3(a_x, a_y, 0)));
    CHECK_VEC(angle[8], angle[4]);
}

TEST_CASE("welding: separate copies within the tolerance weld, farther ones do not") {
    CubeCorner c;
    // Every triangle gets its own copies of its corners, as drawTriangle draws them.
    std::vector<vec3> soup;
    std::vector<std::uint32_t> t;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> jitter(-1e-7f, 1e-7f);
    for (std::uint32_t i : c.t) {
        soup.push_back(c.p[i] + vec3(jitter(rng), jitter(rng), jitter(rng)));
        t.push_back(static_cast<std::uint32_t>(soup.size() - 1));
    }
    auto welded = compute_corner_normals(soup, t, with(NormalWeight::angle));
    for (int corner : {0, 3, 6, 9}) CHECK(near(welded[corner], glm::normalize(vec3(-1, -1, -1)), 1e-5f));

    // Moved apart by 1% of the diagonal (the default tolerance is 1e-5 of it): no welding.
    std::vector<vec3> apart = soup;
    for (std::size_t i = 0; i < apart.size(); i += 3) apart[i] += vec3(0.01f * static_cast<float>(i), 0, 0);
    auto face = compute_corner_normals(apart, t, with(NormalWeight::angle));
    CHECK_VEC(face[0], vec3(-1, 0, 0));
    CHECK_VEC(face[6], vec3(0, -1, 0));
    CHECK_VEC(face[9], vec3(0, 0, -1));

    // Tolerance 0 welds exactly equal positions only; -0 equals +0.
    std::vector<vec3> signed_zero = c.p;
    signed_zero.push_back(vec3(-0.0f, 0.0f, -0.0f));
    std::vector<std::uint32_t> t2 = c.t;
    t2[9] = 5;  // the z = 0 triangle uses the -0 copy of the origin
    VertexNormalOptions exact = with(NormalWeight::angle);
    exact.weld_tolerance = 0;
    auto n = compute_corner_normals(signed_zero, t2, exact);
    CHECK_VEC(n[9], glm::normalize(vec3(-1, -1, -1)));
}

TEST_CASE("weld_positions agrees with the brute-force pairing") {
    // Clusters of points within 1e-4 of a centre, centres at least 0.1 apart:
    // every point must join exactly its own cluster.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> offset(-3e-5f, 3e-5f);
    std::vector<vec3> p;
    std::vector<std::uint32_t> cluster;
    for (int x = 0; x < 20; ++x)
        for (int y = 0; y < 20; ++y)
            for (int copies = 0; copies < 1 + (x + y) % 4; ++copies) {
                p.push_back(vec3(0.1f * x, 0.1f * y, 0.05f * ((x * y) % 3)) + vec3(offset(rng), offset(rng), offset(rng)));
                cluster.push_back(static_cast<std::uint32_t>(20 * x + y));
            }
    auto group = weld_positions(p, 1e-3f);
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j) REQUIRE((group[i] == group[j]) == (cluster[i] == cluster[j]));
    // Groups are numbered in order of first appearance.
    CHECK(group[0] == 0);
    std::uint32_t max_seen = 0;
    for (std::uint32_t g : group) {
        CHECK(g <= max_seen + 1);
        max_seen = std::max(max_seen, g);
    }
    // Founders closer than a cell (2 tol) but farther than tol share a cell and
    // stay apart; a point within tol of the second one joins it, not the first.
    std::vector<vec3> line;
    for (int i = 0; i < 1000; ++i) line.push_back(vec3(1.5e-3f * i, 0, 0));
    line.push_back(vec3(1.5e-3f * 7 + 0.9e-3f, 0, 0));  // 0.9 tol from founder 7, 0.6 tol from 8
    auto g_line = weld_positions(line, 1e-3f);
    for (int i = 0; i < 1000; ++i) REQUIRE(g_line[i] == static_cast<std::uint32_t>(i));
    CHECK((g_line[1000] == 7 || g_line[1000] == 8));
    // Non-finite positions stay alone.
    std::vector<vec3> bad{{0, 0, 0}, {NAN, 0, 0}, {NAN, 0, 0}, {0, 0, 0}};
    auto g2 = weld_positions(bad, 1e-3f);
    CHECK(g2[0] == g2[3]);
    CHECK(g2[1] != g2[2]);
}

TEST_CASE("crease angle keeps a cube's edges hard and smooths shallow folds") {
    // The cube with 8 shared corners and 12 triangles.
    std::vector<vec3> p;
    for (int i = 0; i < 8; ++i) p.push_back(vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    // Faces as quads (counter-clockwise from outside), split into two triangles.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    std::vector<std::uint32_t> t;
    for (const auto& q : quads) t.insert(t.end(), {std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2]),
                                                   std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
    auto face_normal = [&](std::size_t tri) {
        const vec3 a = p[t[3 * tri]], b = p[t[3 * tri + 1]], c = p[t[3 * tri + 2]];
        return glm::normalize(glm::cross(b - a, c - a));
    };
    auto hard = compute_corner_normals(p, t, with(NormalWeight::angle, 89.9f));
    for (std::size_t corner = 0; corner < t.size(); ++corner) CHECK_VEC(hard[corner], face_normal(corner / 3));
    // At 90 degrees (inclusive) and above, the three faces at a corner blend:
    // with angle weights, towards the cube's centre-to-corner diagonal.
    auto smooth = compute_corner_normals(p, t, with(NormalWeight::angle, 90.0f));
    for (std::size_t corner = 0; corner < t.size(); ++corner)
        CHECK_VEC(smooth[corner], glm::normalize(p[t[corner]] - vec3(0.5f)));

    // A fold of 30 degrees next to a 90-degree edge: three triangles around the
    // origin, normals +z, +z tilted by 30 deg about x, and +x.
    const float s = std::sin(glm::radians(30.0f)), c = std::cos(glm::radians(30.0f));
    std::vector<vec3> q{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -c, -s}, {0, 0, -1}};
    std::vector<std::uint32_t> tq{0, 1, 2,   // +z
                                  0, 3, 1,   // (0, -c, -s) x (1, 0, 0) = (0, -s, c): 30 deg from +z
                                  0, 2, 4};  // (0, 1, 0) x (0, 0, -1) = (-1, 0, 0)
    auto folded = compute_corner_normals(q, tq, with(NormalWeight::uniform, 45.0f));
    const vec3 n0(0, 0, 1), n1(0, -s, c), n2(-1, 0, 0);
    CHECK_VEC(folded[0], glm::normalize(n0 + n1));  // the fold smooths
    CHECK_VEC(folded[3], glm::normalize(n0 + n1));
    CHECK_VEC(folded[6], n2);                       // the 90-degree edge stays hard
    // Within 45 degrees of n1 is n0 (30); n2 is 90 away from n0 and n1.
}

TEST_CASE("degenerate faces contribute nothing and never make NaN") {
    CubeCorner c;
    std::vector<vec3> p = c.p;
    p.push_back({0, 0, 0});      // 5: the origin again (welds with 0)
    p.push_back({2, 0, 0});      // 6: collinear with 0 and 4
    p.push_back({NAN, 1, 1});    // 7: not finite
    std::vector<std::uint32_t> t = c.t;
    t.insert(t.end(), {0, 4, 6,    // zero area: collinear
                       0, 5, 4,    // two corners weld to one vertex
                       0, 0, 4,    // repeated index
                       0, 7, 4});  // non-finite corner
    for (NormalWeight w : {NormalWeight::uniform, NormalWeight::area, NormalWeight::angle}) {
        auto with_degenerate = compute_corner_normals(p, t, with(w));
        auto without = compute_corner_normals(c.p, c.t, with(w));
        for (std::size_t corner = 0; corner < without.size(); ++corner)
            CHECK_VEC(with_degenerate[corner], without[corner]);
        for (const vec3& n : with_degenerate) {
            CHECK(finite(n));
            CHECK(std::fabs(glm::length(n) - 1.0f) < 1e-6f);
        }
        // A degenerate face's corners take the vertex's smooth normal when it has one.
        CHECK_VEC(with_degenerate[12], without[0]);
    }
    // Only degenerate faces: the documented fallback (0, 0, 1) everywhere.
    std::vector<vec3> line{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    std::vector<std::uint32_t> lt{0, 1, 2, 2, 1, 0};
    for (const vec3& n : compute_corner_normals(line, lt, with(NormalWeight::angle))) CHECK_VEC(n, vec3(0, 0, 1));
    // Cancelling faces (the two sides of a sheet): each corner falls back to its own face.
    std::vector<vec3> sheet{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<std::uint32_t> st{0, 1, 2, 0, 2, 1};
    auto n = compute_corner_normals(sheet, st, with(NormalWeight::area));
    CHECK_VEC(n[0], vec3(0, 0, 1));
    CHECK_VEC(n[3], vec3(0, 0, -1));
    // No triangles, a partial triangle: nothing to compute, nothing read out of range.
    CHECK(compute_corner_normals(sheet, std::vector<std::uint32_t>{0, 1}, {}).empty());
}

// ------------------------------------------------------------------ GlContext groups

namespace {

void check_ok(GlStatus s) { REQUIRE(s.error == GlError::none); }

// The lecture's drawTriangle: one glBegin/glEnd per triangle, the face normal via glNormal.
void draw_triangle(GlContext& gl, vec3 a, vec3 b, vec3 c) {
    const vec3 n = glm::normalize(glm::cross(b - a, c - a));
    check_ok(gl.begin(gl::GL_TRIANGLES));
    check_ok(gl.normal(n.x, n.y, n.z));
    for (const vec3& v : {a, b, c}) check_ok(gl.vertex(v.x, v.y, v.z, 1));
    check_ok(gl.end());
}

}  // namespace

TEST_CASE("glimVertexNormals group: drawTriangle meshes get smooth eye-space normals") {
    render::Scene scene;
    GlContext gl(scene);
    // A modelview that rotates and translates: normals must come out in eye space.
    check_ok(gl.translate(0.5f, -1, -5));
    check_ok(gl.rotate(30, 0, 1, 0));
    const glm::mat4 eye_from_object = gl.eye_from_object();
    const vec3 p[4] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    const int faces[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    check_ok(gl.begin_normal_group(NormalWeight::angle));
    CHECK(gl.normal_group_open());
    for (const auto& f : faces) draw_triangle(gl, p[f[0]], p[f[1]], p[f[2]]);
    check_ok(gl.end_normal_group());
    CHECK_FALSE(gl.normal_group_open());
    REQUIRE(scene.vertices.size() == 12);
    for (std::size_t i = 0; i < 12; ++i) {
        const vec3 object = p[faces[i / 3][i % 3]];
        const vec3 expected = glm::normalize(glm::mat3(eye_from_object) * object);
        CHECK(near(scene.vertices.normal_eye[i], expected, 2e-6f));
    }

    // After the group, glNormal counts again.
    draw_triangle(gl, p[0], p[1], p[2]);
    const vec3 face = glm::normalize(glm::mat3(eye_from_object) * glm::cross(p[1] - p[0], p[2] - p[0]));
    CHECK(near(scene.vertices.normal_eye[12], face, 2e-6f));
}

TEST_CASE("glimVertexNormals group: a crease duplicates a vertex shared across a hard edge") {
    render::Scene scene;
    GlContext gl(scene);
    check_ok(gl.set_crease_angle(45));
    check_ok(gl.begin_normal_group(NormalWeight::uniform));
    // One strip folded over a 90-degree edge: x = 0..1 in the plane z = 0, then
    // up the plane x = 1. Strip vertices 2 and 3 lie on the edge and are shared
    // by triangles of both planes.
    check_ok(gl.begin(gl::GL_TRIANGLE_STRIP));
    const vec3 v[6] = {{0, 1, 0}, {0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {1, 1, 1}, {1, 0, 1}};
    for (const vec3& x : v) check_ok(gl.vertex(x.x, x.y, x.z, 1));
    check_ok(gl.end());
    check_ok(gl.finish_scene());  // ends the group
    CHECK_FALSE(gl.normal_group_open());
    REQUIRE(scene.indices.size() == 12);
    CHECK(scene.vertices.size() > 6);  // copies for the edge vertices
    for (std::size_t t = 0; t < 4; ++t) {
        auto pos = [&](std::size_t k) { return vec3(scene.vertices.position_eye[scene.indices[3 * t + k]]); };
        const vec3 n = glm::normalize(glm::cross(pos(1) - pos(0), pos(2) - pos(0)));
        for (std::size_t k = 0; k < 3; ++k) CHECK(near(scene.vertices.normal_eye[scene.indices[3 * t + k]], n, 1e-6f));
    }
    // The copies keep position and colour.
    for (std::size_t i = 6; i < scene.vertices.size(); ++i) {
        bool found = false;
        for (std::size_t j = 0; j < 6; ++j)
            found = found || (scene.vertices.position_eye[i] == scene.vertices.position_eye[j] &&
                              scene.vertices.color[i] == scene.vertices.color[j]);
        CHECK(found);
    }
}

TEST_CASE("glimVertexNormals group: errors as GL reports them") {
    render::Scene scene;
    GlContext gl(scene);
    check_ok(gl.begin(gl::GL_TRIANGLES));
    CHECK(gl.begin_normal_group(NormalWeight::area).error == GlError::invalid_operation);
    CHECK(gl.set_crease_angle(30).error == GlError::invalid_operation);
    check_ok(gl.end());
    CHECK(gl.set_crease_angle(-1).error == GlError::invalid_value);
    CHECK(gl.set_crease_angle(181).error == GlError::invalid_value);
    CHECK(gl.set_crease_angle(NAN).error == GlError::invalid_value);
    check_ok(gl.begin_normal_group(NormalWeight::area));
    check_ok(gl.begin(gl::GL_TRIANGLES));
    CHECK(gl.end_normal_group().error == GlError::invalid_operation);
    check_ok(gl.end());
    // Ending without a group, or twice, is harmless; an empty group changes nothing.
    check_ok(gl.end_normal_group());
    check_ok(gl.end_normal_group());
    CHECK(scene.vertices.size() == 0);
}
