// freeglut's round solids: sphere, cone, cylinder and torus. Each is a set of
// rings of vertices from a float sine/cosine table, drawn as triangle strips
// that go once around (see glut_shapes.hpp). All arithmetic is float like
// freeglut's, except the sines (libm double, stored in float) and the cone's
// slope (double); compiled with -ffp-contract=off.
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "geometry/glut_arrays.hpp"
#include "geometry/glut_shapes.hpp"

namespace glim::geometry {
namespace {

using glut_detail::draw_elements;
using glut_detail::index16;
using glut_detail::VertexArrays;

// More vertices than this would be a script exhausting memory, not a shape.
constexpr long long max_vertices = 1LL << 22;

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

/// Draws `parts` triangle strips of `per_part` indices each.
void draw_strips(GlSink& gl, const VertexArrays& a, const std::vector<std::uint16_t>& strips, int parts,
                 int per_part)
{
    for (int p = 0; p < parts; ++p)
        draw_elements(gl, gl_triangle_strip, a, strips.data() + static_cast<std::size_t>(p) * per_part,
                      static_cast<std::size_t>(per_part));
}

} // namespace

GlutStatus glut_solid_sphere(GlSink& gl, double radius_d, int slices, int stacks)
{
    if (slices == 0 || stacks < 2) return GlutStatus::ok; // freeglut draws nothing
    if (slices < 0 || static_cast<long long>(slices) * stacks > max_vertices) return GlutStatus::invalid_value;
    const float radius = static_cast<float>(radius_d);
    const long long n_vert = static_cast<long long>(slices) * (stacks - 1) + 2;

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

GlutStatus glut_solid_cone(GlSink& gl, double base_d, double height_d, int slices, int stacks)
{
    if (slices == 0 || stacks < 1) return GlutStatus::ok;
    if (slices < 0 || static_cast<long long>(slices) * (stacks + 2) > max_vertices) return GlutStatus::invalid_value;
    const float base = static_cast<float>(base_d);
    const float height = static_cast<float>(height_d);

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

    std::vector<std::uint16_t> strips;
    auto pair = [&](long long first, long long second) {
        strips.push_back(index16(first));
        strips.push_back(index16(second));
    };
    for (int j = 0; j < slices; ++j) pair(0, j + 1);
    pair(0, 1);
    for (int i = 0; i < stacks; ++i) {
        const long long offset = 1 + static_cast<long long>(i + 1) * slices;
        for (int j = 0; j < slices; ++j) pair(offset + j, offset + j + slices);
        pair(offset, offset + slices);
    }
    draw_strips(gl, a, strips, stacks + 1, (slices + 1) * 2);
    return GlutStatus::ok;
}

GlutStatus glut_solid_cylinder(GlSink& gl, double radius_d, double height_d, int slices, int stacks)
{
    if (slices == 0 || stacks < 1) return GlutStatus::ok;
    if (slices < 0 || static_cast<long long>(slices) * (stacks + 3) > max_vertices) return GlutStatus::invalid_value;
    const float radius = static_cast<float>(radius_d);
    const float height = static_cast<float>(height_d);
    const float z_step = height / static_cast<float>(stacks);
    const long long n_vert = static_cast<long long>(slices) * (stacks + 3) + 2;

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

    std::vector<std::uint16_t> strips;
    auto pair = [&](long long first, long long second) {
        strips.push_back(index16(first));
        strips.push_back(index16(second));
    };
    for (int j = 0; j < slices; ++j) pair(0, j + 1);
    pair(0, 1);
    for (int i = 0; i < stacks; ++i) {
        const long long offset = 1 + static_cast<long long>(i + 1) * slices;
        for (int j = 0; j < slices; ++j) pair(offset + j, offset + j + slices);
        pair(offset, offset + slices);
    }
    const long long top_ring = 1 + static_cast<long long>(stacks + 2) * slices;
    for (int j = 0; j < slices; ++j) pair(top_ring + j, n_vert - 1);
    pair(top_ring, n_vert - 1);
    draw_strips(gl, a, strips, stacks + 2, (slices + 1) * 2);
    return GlutStatus::ok;
}

GlutStatus glut_solid_torus(GlSink& gl, double inner_radius_d, double outer_radius_d, int sides, int rings)
{
    if (sides < 2 || rings < 2) return GlutStatus::ok;
    if (static_cast<long long>(sides) * rings > max_vertices) return GlutStatus::invalid_value;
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

} // namespace glim::geometry
