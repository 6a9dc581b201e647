// freeglut's round solids: sphere, cone, cylinder and torus. Each is a set of
// rings of vertices from a float sine/cosine table. The solid is drawn as
// triangle strips that go once around (see glut_shapes.hpp); the wire shape
// from the same vertex arrays as lines along one axis (strips, loops or
// separate segments, as freeglut chooses per shape) followed by loops around
// the other, one draw call each. All arithmetic is float like
// freeglut's, except the sines (libm double, stored in float) and the cone's
// slope (double); compiled with -ffp-contract=off.
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>

#include "geometry/glut_arrays.hpp"
#include "geometry/glut_shapes.hpp"

namespace glim::geometry {
namespace {

using glut_detail::draw_elements;
using glut_detail::index16;
using glut_detail::VertexArrays;

using glut_detail::max_vertices;

/// sin/cos at n equal steps around the circle (half the circle if `half`),
/// n + 1 entries with the last closing the loop; a negative n runs clockwise.
struct CircleTable {
    std::vector<float> sin, cos;
};

CircleTable circle_table(int n, bool half)
{
    const int size = std::abs(n);
    // float step, as freeglut: (1 or 2) * (float)pi / (float)n.
    const float step = static_cast<float>(half ? 1 : 2) * static_cast<float>(std::numbers::pi) /
                       static_cast<float>(n == 0 ? 1 : n);
    CircleTable t;
    t.sin.resize(static_cast<std::size_t>(size) + 1);
    t.cos.resize(static_cast<std::size_t>(size) + 1);
    t.sin[0] = 0.0f;
    t.cos[0] = 1.0f;
    for (int i = 1; i < size; ++i) {
        const float angle = step * static_cast<float>(i);
        t.sin[i] = static_cast<float>(std::sin(static_cast<double>(angle)));
        t.cos[i] = static_cast<float>(std::cos(static_cast<double>(angle)));
    }
    if (half) {
        t.sin[size] = 0.0f;
        t.cos[size] = -1.0f;
    } else {
        t.sin[size] = t.sin[0];
        t.cos[size] = t.cos[0];
    }
    return t;
}

/// Draws `parts` primitives of `mode` with `per_part` indices each.
void draw_parts(GlSink& gl, GLenum mode, const VertexArrays& a, const std::vector<std::uint16_t>& indices,
                int parts, int per_part)
{
    for (int p = 0; p < parts; ++p)
        draw_elements(gl, mode, a, indices.data() + static_cast<std::size_t>(p) * per_part,
                      static_cast<std::size_t>(per_part));
}

void draw_strips(GlSink& gl, const VertexArrays& a, const std::vector<std::uint16_t>& strips, int parts,
                 int per_part)
{
    draw_parts(gl, gl_triangle_strip, a, strips, parts, per_part);
}

/// Index lists of freeglut's wire shapes, in 16 bits as freeglut keeps them.
struct IndexList {
    std::vector<std::uint16_t> indices;
    void add(long long i) { indices.push_back(index16(i)); }
};

/// One ring: `per_ring` consecutive vertices from `first`.
void add_ring(IndexList& list, long long first, int per_ring)
{
    for (int j = 0; j < per_ring; ++j) list.add(first + j);
}

/// The pole-to-pole, base-to-tip or around-the-tube lines of a wire shape
/// (`mode`, `parts` x `per_part`), then its rings as closed loops
/// (`loops` x `per_loop`).
void draw_wire(GlSink& gl, const VertexArrays& a, GLenum mode, const IndexList& lines, int parts, int per_part,
               const IndexList& rings, int loops, int per_loop)
{
    draw_parts(gl, mode, a, lines.indices, parts, per_part);
    draw_parts(gl, gl_line_loop, a, rings.indices, loops, per_loop);
}

// The vertex arrays, shared by the solid and the wire shape. Each generator
// expects counts its caller has validated.

/// North pole, stacks - 1 rings of `slices` from the top down, south pole.
VertexArrays sphere_arrays(float radius, int slices, int stacks)
{
    // Longitude clockwise (seen from +z), latitude from the north pole down.
    const CircleTable lon = circle_table(-slices, false);
    const CircleTable lat = circle_table(stacks, true);

    VertexArrays a;
    a.add(0.0f, 0.0f, radius, 0.0f, 0.0f, 1.0f);
    for (int i = 1; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const float x = lon.cos[j] * lat.sin[i];
            const float y = lon.sin[j] * lat.sin[i];
            const float z = lat.cos[i];
            a.add(x * radius, y * radius, z * radius, x, y, z);
        }
    a.add(0.0f, 0.0f, -radius, 0.0f, 0.0f, -1.0f);
    return a;
}

/// Base centre, base rim, then stacks + 1 side rings from the base to the tip.
VertexArrays cone_arrays(float base, float height, int slices, int stacks)
{
    const float z_step = height / static_cast<float>(stacks);
    const float r_step = base / static_cast<float>(stacks);
    // The side normal's components along the axis and outwards: float
    // squares, a double square root and a double quotient, then float.
    // A zero-size cone makes freeglut divide 0 by 0; glim uses a zero normal.
    const double slant = std::sqrt(static_cast<double>(height * height + base * base));
    const float cos_n = slant != 0.0 ? static_cast<float>(static_cast<double>(height) / slant) : 0.0f;
    const float sin_n = slant != 0.0 ? static_cast<float>(static_cast<double>(base) / slant) : 0.0f;

    const CircleTable t = circle_table(-slices, false);
    VertexArrays a;
    float z = 0.0f;
    float r = base;
    // The base disk: centre and rim with the downward normal.
    a.add(0.0f, 0.0f, z, 0.0f, 0.0f, -1.0f);
    for (int j = 0; j < slices; ++j) a.add(t.cos[j] * r, t.sin[j] * r, z, 0.0f, 0.0f, -1.0f);
    // The side: stacks + 1 rings, radius and height stepped by accumulation.
    for (int i = 0; i < stacks + 1; ++i) {
        for (int j = 0; j < slices; ++j)
            a.add(t.cos[j] * r, t.sin[j] * r, z, t.cos[j] * cos_n, t.sin[j] * cos_n, sin_n);
        z += z_step;
        r -= r_step;
    }
    return a;
}

/// Bottom centre and rim, stacks + 1 side rings, top rim and centre.
VertexArrays cylinder_arrays(float radius, float height, int slices, int stacks)
{
    const float z_step = height / static_cast<float>(stacks);
    const CircleTable t = circle_table(-slices, false);
    VertexArrays a;
    float z = 0.0f;
    // Bottom disk (normal -z), the side rings, then the top disk (normal +z).
    a.add(0.0f, 0.0f, 0.0f, 0.0f, 0.0f, -1.0f);
    for (int j = 0; j < slices; ++j) a.add(t.cos[j] * radius, t.sin[j] * radius, z, 0.0f, 0.0f, -1.0f);
    for (int i = 0; i < stacks + 1; ++i) {
        for (int j = 0; j < slices; ++j) a.add(t.cos[j] * radius, t.sin[j] * radius, z, t.cos[j], t.sin[j], 0.0f);
        z += z_step;
    }
    z -= z_step;
    for (int j = 0; j < slices; ++j) a.add(t.cos[j] * radius, t.sin[j] * radius, z, 0.0f, 0.0f, 1.0f);
    a.add(0.0f, 0.0f, height, 0.0f, 0.0f, 1.0f);
    return a;
}

/// `rings` rings around the z axis of `sides` vertices around the tube.
VertexArrays torus_arrays(double inner_radius_d, double outer_radius_d, int sides, int rings)
{
    // freeglut narrows the radii to float twice (double -> float -> double -> float).
    const float inner = static_cast<float>(inner_radius_d);
    const float outer = static_cast<float>(outer_radius_d);

    const CircleTable psi = circle_table(rings, false); // around the z axis
    const CircleTable phi = circle_table(-sides, false); // around the tube
    VertexArrays a;
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < sides; ++i) {
            const float ring_radius = outer + phi.cos[i] * inner;
            a.add(psi.cos[j] * ring_radius, psi.sin[j] * ring_radius, phi.sin[i] * inner, psi.cos[j] * phi.cos[i],
                  psi.sin[j] * phi.cos[i], phi.sin[i]);
        }
    return a;
}

// Which counts draw, which are refused (see GlutStatus).
std::optional<GlutStatus> check_sphere(int slices, int stacks)
{
    if (slices == 0 || stacks < 2) return GlutStatus::ok; // freeglut draws nothing
    if (slices < 0 || static_cast<long long>(slices) * stacks > max_vertices) return GlutStatus::invalid_value;
    return std::nullopt;
}

/// Cone (`extra_rings` 2) and cylinder (3).
std::optional<GlutStatus> check_tube(int slices, int stacks, int extra_rings)
{
    if (slices == 0 || stacks < 1) return GlutStatus::ok;
    if (slices < 0 || static_cast<long long>(slices) * (stacks + extra_rings) > max_vertices)
        return GlutStatus::invalid_value;
    return std::nullopt;
}

std::optional<GlutStatus> check_torus(int sides, int rings)
{
    if (sides < 2 || rings < 2) return GlutStatus::ok;
    if (static_cast<long long>(sides) * rings > max_vertices) return GlutStatus::invalid_value;
    return std::nullopt;
}

} // namespace

GlutStatus glut_solid_sphere(GlSink& gl, double radius, int slices, int stacks)
{
    if (auto st = check_sphere(slices, stacks)) return *st;
    const long long n_vert = static_cast<long long>(slices) * (stacks - 1) + 2;
    const VertexArrays a = sphere_arrays(static_cast<float>(radius), slices, stacks);

    // One strip per stack, each closing the ring by repeating its first pair.
    std::vector<std::uint16_t> strips;
    strips.reserve(static_cast<std::size_t>(slices + 1) * 2 * stacks);
    auto pair = [&](long long first, long long second) {
        strips.push_back(index16(first));
        strips.push_back(index16(second));
    };
    for (int j = 0; j < slices; ++j) pair(j + 1, 0);
    pair(1, 0);
    for (int i = 0; i < stacks - 2; ++i) {
        const long long offset = 1 + static_cast<long long>(i) * slices;
        for (int j = 0; j < slices; ++j) pair(offset + j + slices, offset + j);
        pair(offset + slices, offset);
    }
    const long long last_ring = 1 + static_cast<long long>(stacks - 2) * slices;
    for (int j = 0; j < slices; ++j) pair(n_vert - 1, last_ring + j);
    pair(n_vert - 1, last_ring);

    draw_strips(gl, a, strips, stacks, (slices + 1) * 2);
    return GlutStatus::ok;
}

GlutStatus glut_wire_sphere(GlSink& gl, double radius, int slices, int stacks)
{
    if (auto st = check_sphere(slices, stacks)) return *st;
    const long long n_vert = static_cast<long long>(slices) * (stacks - 1) + 2;
    const VertexArrays a = sphere_arrays(static_cast<float>(radius), slices, stacks);

    // Each meridian as a strip from pole to pole, then each ring as a loop.
    IndexList meridians, rings;
    for (int i = 0; i < slices; ++i) {
        meridians.add(0);
        for (int j = 0; j < stacks - 1; ++j) meridians.add(1 + i + static_cast<long long>(j) * slices);
        meridians.add(n_vert - 1);
    }
    for (int i = 0; i < stacks - 1; ++i) add_ring(rings, 1 + static_cast<long long>(i) * slices, slices);
    draw_wire(gl, a, gl_line_strip, meridians, slices, stacks + 1, rings, stacks - 1, slices);
    return GlutStatus::ok;
}

namespace {

/// The side's triangle strips of the cone and cylinder: side ring i with ring i + 1.
void add_side_strips(std::vector<std::uint16_t>& strips, int slices, int stacks)
{
    for (int i = 0; i < stacks; ++i) {
        const long long offset = 1 + static_cast<long long>(i + 1) * slices;
        for (int j = 0; j < slices; ++j) {
            strips.push_back(index16(offset + j));
            strips.push_back(index16(offset + j + slices));
        }
        strips.push_back(index16(offset));
        strips.push_back(index16(offset + slices));
    }
}

/// The wire cone and cylinder: one segment per slice from the first side
/// ring to the last (one GL_LINES call), then `loops` side rings as loops.
void draw_wire_tube(GlSink& gl, const VertexArrays& a, int slices, int stacks, int loops)
{
    IndexList segments, rings;
    for (int i = 0; i < slices; ++i) {
        segments.add(1 + i + static_cast<long long>(slices));
        segments.add(1 + i + static_cast<long long>(stacks + 1) * slices);
    }
    for (int i = 0; i < loops; ++i) add_ring(rings, 1 + static_cast<long long>(i + 1) * slices, slices);
    draw_wire(gl, a, gl_lines, segments, 1, slices * 2, rings, loops, slices);
}

} // namespace

GlutStatus glut_solid_cone(GlSink& gl, double base, double height, int slices, int stacks)
{
    if (auto st = check_tube(slices, stacks, 2)) return *st;
    const VertexArrays a = cone_arrays(static_cast<float>(base), static_cast<float>(height), slices, stacks);

    std::vector<std::uint16_t> strips;
    for (int j = 0; j < slices; ++j) strips.insert(strips.end(), {0, index16(j + 1)});
    strips.insert(strips.end(), {0, 1});
    add_side_strips(strips, slices, stacks);
    draw_strips(gl, a, strips, stacks + 1, (slices + 1) * 2);
    return GlutStatus::ok;
}

GlutStatus glut_wire_cone(GlSink& gl, double base, double height, int slices, int stacks)
{
    if (auto st = check_tube(slices, stacks, 2)) return *st;
    const VertexArrays a = cone_arrays(static_cast<float>(base), static_cast<float>(height), slices, stacks);
    // The rings from the base up; the tip's ring is not drawn.
    draw_wire_tube(gl, a, slices, stacks, stacks);
    return GlutStatus::ok;
}

GlutStatus glut_solid_cylinder(GlSink& gl, double radius, double height, int slices, int stacks)
{
    if (auto st = check_tube(slices, stacks, 3)) return *st;
    const long long n_vert = static_cast<long long>(slices) * (stacks + 3) + 2;
    const VertexArrays a = cylinder_arrays(static_cast<float>(radius), static_cast<float>(height), slices, stacks);

    std::vector<std::uint16_t> strips;
    for (int j = 0; j < slices; ++j) strips.insert(strips.end(), {0, index16(j + 1)});
    strips.insert(strips.end(), {0, 1});
    add_side_strips(strips, slices, stacks);
    const long long top_ring = 1 + static_cast<long long>(stacks + 2) * slices;
    for (int j = 0; j < slices; ++j) strips.insert(strips.end(), {index16(top_ring + j), index16(n_vert - 1)});
    strips.insert(strips.end(), {index16(top_ring), index16(n_vert - 1)});
    draw_strips(gl, a, strips, stacks + 2, (slices + 1) * 2);
    return GlutStatus::ok;
}

GlutStatus glut_wire_cylinder(GlSink& gl, double radius, double height, int slices, int stacks)
{
    if (auto st = check_tube(slices, stacks, 3)) return *st;
    const VertexArrays a = cylinder_arrays(static_cast<float>(radius), static_cast<float>(height), slices, stacks);
    // Every side ring, the top one included.
    draw_wire_tube(gl, a, slices, stacks, stacks + 1);
    return GlutStatus::ok;
}

GlutStatus glut_solid_torus(GlSink& gl, double inner_radius, double outer_radius, int sides, int rings)
{
    if (auto st = check_torus(sides, rings)) return *st;
    const VertexArrays a = torus_arrays(inner_radius, outer_radius, sides, rings);

    // One strip per side, running around all rings; the last side pairs with side 0.
    std::vector<std::uint16_t> strips;
    for (int i = 0; i < sides; ++i) {
        const int next = i == sides - 1 ? -i : 1;
        for (int j = 0; j < rings; ++j) {
            const long long offset = static_cast<long long>(j) * sides + i;
            strips.push_back(index16(offset));
            strips.push_back(index16(offset + next));
        }
        strips.push_back(index16(i));
        strips.push_back(index16(i + next));
    }
    draw_strips(gl, a, strips, sides, (rings + 1) * 2);
    return GlutStatus::ok;
}

GlutStatus glut_wire_torus(GlSink& gl, double inner_radius, double outer_radius, int sides, int rings)
{
    if (auto st = check_torus(sides, rings)) return *st;
    const VertexArrays a = torus_arrays(inner_radius, outer_radius, sides, rings);

    // Each ring around the tube as a loop, then each line along the tube.
    IndexList around_tube, along_tube;
    for (int j = 0; j < rings; ++j) add_ring(around_tube, static_cast<long long>(j) * sides, sides);
    for (int i = 0; i < sides; ++i)
        for (int j = 0; j < rings; ++j) along_tube.add(static_cast<long long>(j) * sides + i);
    draw_wire(gl, a, gl_line_loop, around_tube, rings, sides, along_tube, sides, rings);
    return GlutStatus::ok;
}

} // namespace glim::geometry
