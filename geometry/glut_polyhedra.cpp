// freeglut's Platonic solids and cube. Vertex positions and face normals are
// computed here from their closed forms in double and rounded to float; for
// every solid they round to exactly the float constants freeglut tabulates
// (tests/glut_test.cpp checks this). The face lists (vertex order, face
// order) follow freeglut, so winding and primitive order match too.
// Triangular solids are drawn like glDrawArrays(GL_TRIANGLES); quads and
// pentagons are split like freeglut's index arrays: quad (0,1,2)(0,2,3),
// pentagon (0,1,2)(0,2,4)(4,2,3). The wire shapes draw one GL_LINE_LOOP per
// face through its corners in face order, each with the face's normal. The
// Sierpinski sponge is freeglut's: 4^levels tetrahedra, each face's corners
// offset in float, drawn like the tetrahedron.
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "geometry/glut_arrays.hpp"
#include "geometry/glut_shapes.hpp"

namespace glim::geometry {
namespace {

using glut_detail::VertexArrays;
using Vec3 = std::array<double, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

Vec3 cross(const Vec3& a, const Vec3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 normalized(const Vec3& v)
{
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len == 0.0) return v;
    return {v[0] / len, v[1] / len, v[2] / len};
}

// The outward unit normal of a face of a solid centred at the origin whose
// faces are regular polygons: the direction of the face's centroid.
template <std::size_t N>
Vec3 centroid_direction(std::span<const Vec3> v, const std::array<int, N>& face)
{
    Vec3 sum{0, 0, 0};
    for (int i : face)
        for (int k = 0; k < 3; ++k) sum[k] += v[i][k];
    return normalized(sum);
}

/// A solid as freeglut tabulates it: vertices, faces of N corners (flat),
/// one normal per face.
struct Polyhedron {
    std::span<const Vec3> vertices;
    std::span<const int> corners;
    std::size_t per_face;
    std::span<const Vec3> normals;

    std::size_t faces() const { return corners.size() / per_face; }
    const Vec3& corner(std::size_t face, std::size_t k) const { return vertices[corners[face * per_face + k]]; }
};

template <std::size_t N, std::size_t F>
std::span<const int> flat(const std::array<std::array<int, N>, F>& faces)
{
    return {faces.front().data(), N * F};
}

void emit_corner(GlSink& gl, const Vec3& n, const Vec3& p, float scale)
{
    gl.normal(static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]));
    // freeglut scales its float table by a float size (the cube only).
    gl.vertex(scale * static_cast<float>(p[0]), scale * static_cast<float>(p[1]), scale * static_cast<float>(p[2]));
}

void emit_solid(GlSink& gl, const Polyhedron& s, float scale)
{
    // Corner order of the triangles each face is split into.
    static constexpr std::array<int, 3> tri{0, 1, 2};
    static constexpr std::array<int, 6> quad{0, 1, 2, 0, 2, 3};
    static constexpr std::array<int, 9> pentagon{0, 1, 2, 0, 2, 4, 4, 2, 3};
    const std::span<const int> split = s.per_face == 3   ? std::span<const int>(tri)
                                       : s.per_face == 4 ? std::span<const int>(quad)
                                                         : std::span<const int>(pentagon);
    gl.begin(gl_triangles);
    for (std::size_t f = 0; f < s.faces(); ++f)
        for (int c : split) emit_corner(gl, s.normals[f], s.corner(f, static_cast<std::size_t>(c)), scale);
    gl.end();
}

void emit_wire(GlSink& gl, const Polyhedron& s, float scale)
{
    for (std::size_t f = 0; f < s.faces(); ++f) {
        gl.begin(gl_line_loop);
        for (std::size_t k = 0; k < s.per_face; ++k) emit_corner(gl, s.normals[f], s.corner(f, k), scale);
        gl.end();
    }
}

template <std::size_t N, std::size_t F>
std::array<Vec3, F> centroid_normals(std::span<const Vec3> v, const std::array<std::array<int, N>, F>& faces)
{
    std::array<Vec3, F> n{};
    for (std::size_t f = 0; f < F; ++f) n[f] = centroid_direction<N>(v, faces[f]);
    return n;
}

const Polyhedron& cube()
{
    static const std::array<Vec3, 8> v = {{{.5, .5, .5},
                                           {-.5, .5, .5},
                                           {-.5, -.5, .5},
                                           {.5, -.5, .5},
                                           {.5, -.5, -.5},
                                           {.5, .5, -.5},
                                           {-.5, .5, -.5},
                                           {-.5, -.5, -.5}}};
    // +z, +x, +y, -x, -y, -z
    static const std::array<std::array<int, 4>, 6> faces = {
        {{0, 1, 2, 3}, {0, 3, 4, 5}, {0, 5, 6, 1}, {1, 6, 7, 2}, {7, 4, 3, 2}, {4, 7, 6, 5}}};
    static const auto normals = centroid_normals<4>(v, faces);
    static const Polyhedron solid{v, flat(faces), 4, normals};
    return solid;
}

const Polyhedron& tetrahedron()
{
    // Unit circumradius, one vertex on +x; each face's normal is minus the
    // opposite vertex, and face i is the one opposite vertex i.
    const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0);
    static const std::array<Vec3, 4> v = {
        {{1, 0, 0}, {-1.0 / 3, 2 * s2 / 3, 0}, {-1.0 / 3, -s2 / 3, s6 / 3}, {-1.0 / 3, -s2 / 3, -s6 / 3}}};
    static const std::array<std::array<int, 3>, 4> faces = {{{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}}};
    // 0 - x rather than -x: freeglut's zero components are +0, not -0.
    static const std::array<Vec3, 4> normals = [] {
        std::array<Vec3, 4> n{};
        for (int f = 0; f < 4; ++f)
            for (int k = 0; k < 3; ++k) n[f][k] = 0.0 - v[f][k];
        return n;
    }();
    static const Polyhedron solid{v, flat(faces), 3, normals};
    return solid;
}

const Polyhedron& octahedron()
{
    static const std::array<Vec3, 6> v = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};
    static const std::array<std::array<int, 3>, 8> faces = {
        {{0, 1, 2}, {0, 5, 1}, {0, 2, 4}, {0, 4, 5}, {3, 2, 1}, {3, 1, 5}, {3, 4, 2}, {3, 5, 4}}};
    static const auto normals = centroid_normals<3>(v, faces);
    static const Polyhedron solid{v, flat(faces), 3, normals};
    return solid;
}

const Polyhedron& dodecahedron()
{
    // The cube (+-1, +-1, +-1) plus (0, +-phi, +-1/phi) and its cyclic
    // permutations: circumradius sqrt(3).
    const double phi = (1 + std::sqrt(5.0)) / 2;
    const double x = phi - 1; // 1/phi
    const double z = phi;
    static const std::array<Vec3, 20> v = {{{0, z, x},   {-1, 1, 1},  {-x, 0, z},  {x, 0, z},    {1, 1, 1},
                                            {0, z, -x},  {1, 1, -1},  {x, 0, -z},  {-x, 0, -z},  {-1, 1, -1},
                                            {0, -z, x},  {1, -1, 1},  {-1, -1, 1}, {0, -z, -x},  {-1, -1, -1},
                                            {1, -1, -1}, {z, -x, 0},  {z, x, 0},   {-z, x, 0},   {-z, -x, 0}}};
    static const std::array<std::array<int, 5>, 12> faces = {{{0, 1, 2, 3, 4},
                                                               {5, 6, 7, 8, 9},
                                                               {10, 11, 3, 2, 12},
                                                               {13, 14, 8, 7, 15},
                                                               {3, 11, 16, 17, 4},
                                                               {2, 1, 18, 19, 12},
                                                               {7, 6, 17, 16, 15},
                                                               {8, 14, 19, 18, 9},
                                                               {17, 6, 5, 0, 4},
                                                               {16, 11, 10, 13, 15},
                                                               {18, 1, 0, 5, 9},
                                                               {19, 14, 13, 10, 12}}};
    static const auto normals = centroid_normals<5>(v, faces);
    static const Polyhedron solid{v, flat(faces), 5, normals};
    return solid;
}

const Polyhedron& icosahedron()
{
    // Unit circumradius with two vertices on the x axis and two rings of five
    // at x = +-1/sqrt(5), radius 2/sqrt(5); ring angles in exact closed form.
    const double s5 = std::sqrt(5.0);
    const double r = 1 / s5, ring = 2 / s5;
    const double c72 = (s5 - 1) / 4, s72 = std::sqrt(10 + 2 * s5) / 4;
    const double c36 = (s5 + 1) / 4, s36 = std::sqrt(10 - 2 * s5) / 4;
    static const std::array<Vec3, 12> v = {{{1, 0, 0},
                                            {r, ring, 0},
                                            {r, ring * c72, ring * s72},
                                            {r, -ring * c36, ring * s36},
                                            {r, -ring * c36, -ring * s36},
                                            {r, ring * c72, -ring * s72},
                                            {-r, -ring, 0},
                                            {-r, -ring * c72, ring * s72},
                                            {-r, ring * c36, ring * s36},
                                            {-r, ring * c36, -ring * s36},
                                            {-r, -ring * c72, -ring * s72},
                                            {-1, 0, 0}}};
    static const std::array<std::array<int, 3>, 20> faces = {
        {{0, 1, 2},  {0, 2, 3},  {0, 3, 4},   {0, 4, 5},  {0, 5, 1},  {1, 8, 2},  {2, 7, 3},
         {3, 6, 4},  {4, 10, 5}, {5, 9, 1},   {1, 9, 8},  {2, 8, 7},  {3, 7, 6},  {4, 6, 10},
         {5, 10, 9}, {11, 9, 10}, {11, 8, 9}, {11, 7, 8}, {11, 6, 7}, {11, 10, 6}}};
    // freeglut's icosahedron normals are the edge cross products
    // (v1 - v0) x (v2 - v0), not unit vectors (length 0.9574): glim keeps
    // that, as it changes lighting without GL_NORMALIZE.
    static const auto normals = [] {
        std::array<Vec3, 20> n{};
        for (std::size_t f = 0; f < faces.size(); ++f) {
            const auto& t = faces[f];
            n[f] = cross(sub(v[t[1]], v[t[0]]), sub(v[t[2]], v[t[0]]));
        }
        return n;
    }();
    static const Polyhedron solid{v, flat(faces), 3, normals};
    return solid;
}

const Polyhedron& rhombic_dodecahedron()
{
    // The cube's face centres pushed out to (0, 0, +-1) and its edge
    // midpoints: a rhombus around each of the cube's 12 edges.
    const double s = std::sqrt(2.0) / 2, h = s / 2;
    static const std::array<Vec3, 14> v = {{{0, 0, 1},
                                            {s, 0, .5},
                                            {0, s, .5},
                                            {-s, 0, .5},
                                            {0, -s, .5},
                                            {s, s, 0},
                                            {-s, s, 0},
                                            {-s, -s, 0},
                                            {s, -s, 0},
                                            {s, 0, -.5},
                                            {0, s, -.5},
                                            {-s, 0, -.5},
                                            {0, -s, -.5},
                                            {0, 0, -1}}};
    static const std::array<std::array<int, 4>, 12> faces = {{{0, 1, 5, 2},
                                                               {0, 2, 6, 3},
                                                               {0, 3, 7, 4},
                                                               {0, 4, 8, 1},
                                                               {5, 10, 6, 2},
                                                               {6, 11, 7, 3},
                                                               {7, 12, 8, 4},
                                                               {8, 9, 5, 1},
                                                               {5, 9, 13, 10},
                                                               {6, 10, 13, 11},
                                                               {7, 11, 13, 12},
                                                               {8, 12, 13, 9}}};
    // freeglut's normals are not unit vectors: the slanted faces get their
    // centroid (length sqrt(1/2)), the upright ones the unit axis.
    static const std::array<Vec3, 12> normals = {{{h, h, .5},
                                                  {-h, h, .5},
                                                  {-h, -h, .5},
                                                  {h, -h, .5},
                                                  {0, 1, 0},
                                                  {-1, 0, 0},
                                                  {0, -1, 0},
                                                  {1, 0, 0},
                                                  {h, h, -.5},
                                                  {-h, h, -.5},
                                                  {-h, -h, -.5},
                                                  {h, -h, -.5}}};
    static const Polyhedron solid{v, flat(faces), 4, normals};
    return solid;
}

/// The sponge's tetrahedra, each face's three corners with the face normal,
/// in freeglut's order: at each level the four half-size copies sit at the
/// half-scaled vertices, offsets kept in double, corners computed in float.
void sponge_corners(int levels, const std::array<double, 3>& offset, float scale, std::vector<float>& positions,
                    std::vector<float>& normals)
{
    const Polyhedron& t = tetrahedron();
    if (levels == 0) {
        for (std::size_t f = 0; f < t.faces(); ++f)
            for (std::size_t k = 0; k < 3; ++k) {
                const Vec3& p = t.corner(f, k);
                for (int c = 0; c < 3; ++c) {
                    positions.push_back(static_cast<float>(offset[c]) + scale * static_cast<float>(p[c]));
                    normals.push_back(static_cast<float>(t.normals[f][c]));
                }
            }
        return;
    }
    const float half = static_cast<float>(scale / 2.0);
    for (const Vec3& p : t.vertices) {
        std::array<double, 3> local{};
        for (int c = 0; c < 3; ++c) local[c] = offset[c] + static_cast<double>(half * static_cast<float>(p[c]));
        sponge_corners(levels - 1, local, half, positions, normals);
    }
}

GlutStatus sierpinski_sponge(GlSink& gl, int levels, const double offset[3], double scale, bool wire)
{
    if (levels < 0) return GlutStatus::ok; // freeglut draws nothing
    constexpr long long corners_per_tetrahedron = 12;
    long long tetrahedra = 1;
    for (int l = 0; l < levels; ++l) {
        tetrahedra *= 4;
        if (tetrahedra * corners_per_tetrahedron > glut_detail::max_vertices) return GlutStatus::invalid_value;
    }
    std::vector<float> positions, normals;
    positions.reserve(static_cast<std::size_t>(tetrahedra * corners_per_tetrahedron * 3));
    normals.reserve(positions.capacity());
    sponge_corners(levels, {offset[0], offset[1], offset[2]}, static_cast<float>(scale), positions, normals);

    auto corner = [&](std::size_t i) {
        gl.normal(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        gl.vertex(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    };
    const std::size_t n = positions.size() / 3;
    if (!wire) {
        gl.begin(gl_triangles);
        for (std::size_t i = 0; i < n; ++i) corner(i);
        gl.end();
        return GlutStatus::ok;
    }
    for (std::size_t i = 0; i < n; i += 3) {
        gl.begin(gl_line_loop);
        for (std::size_t k = i; k < i + 3; ++k) corner(k);
        gl.end();
    }
    return GlutStatus::ok;
}

} // namespace

void glut_solid_cube(GlSink& gl, double size) { emit_solid(gl, cube(), static_cast<float>(size)); }
void glut_wire_cube(GlSink& gl, double size) { emit_wire(gl, cube(), static_cast<float>(size)); }
void glut_solid_tetrahedron(GlSink& gl) { emit_solid(gl, tetrahedron(), 1.0f); }
void glut_wire_tetrahedron(GlSink& gl) { emit_wire(gl, tetrahedron(), 1.0f); }
void glut_solid_octahedron(GlSink& gl) { emit_solid(gl, octahedron(), 1.0f); }
void glut_wire_octahedron(GlSink& gl) { emit_wire(gl, octahedron(), 1.0f); }
void glut_solid_dodecahedron(GlSink& gl) { emit_solid(gl, dodecahedron(), 1.0f); }
void glut_wire_dodecahedron(GlSink& gl) { emit_wire(gl, dodecahedron(), 1.0f); }
void glut_solid_icosahedron(GlSink& gl) { emit_solid(gl, icosahedron(), 1.0f); }
void glut_wire_icosahedron(GlSink& gl) { emit_wire(gl, icosahedron(), 1.0f); }
void glut_solid_rhombic_dodecahedron(GlSink& gl) { emit_solid(gl, rhombic_dodecahedron(), 1.0f); }
void glut_wire_rhombic_dodecahedron(GlSink& gl) { emit_wire(gl, rhombic_dodecahedron(), 1.0f); }

GlutStatus glut_solid_sierpinski_sponge(GlSink& gl, int levels, const double offset[3], double scale)
{
    return sierpinski_sponge(gl, levels, offset, scale, false);
}
GlutStatus glut_wire_sierpinski_sponge(GlSink& gl, int levels, const double offset[3], double scale)
{
    return sierpinski_sponge(gl, levels, offset, scale, true);
}

} // namespace glim::geometry
