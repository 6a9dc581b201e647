// glutSolidTeapot and glutWireTeapot as freeglut 3.4 builds them: each
// bicubic Bezier patch is evaluated in float on an 8x8 grid of (u, v) in
// steps of 1/7 (10x10 in steps of 1/9 for the wire teapot), its normal is
// the normalised cross product of the two partial derivatives, and the
// evaluated grid is copied into the other quadrants (or mirrored) by
// swapping and negating coordinates. Newell's z-up data is turned to GLUT's
// y-up, centred teapot by folding the transform into the control points.
// Every sum and product keeps freeglut's order and float precision
// (compiled with -ffp-contract=off).
#include <cmath>

#include "geometry/glut_arrays.hpp"
#include "geometry/glut_shapes.hpp"
#include "geometry/glut_teapot_data.hpp"

namespace glim::geometry {
namespace {

using glut_detail::teapot_patches;
using glut_detail::VertexArrays;

// Samples per patch side (freeglut's GLUT_SOLID_N_SUBDIV, GLUT_WIRE_N_SUBDIV).
constexpr int solid_grid = 8;
constexpr int wire_grid = 10;
constexpr int patch_count = 6 * 4 + 4 * 2;
// freeglut lowers Newell's teapot by 1.575 (not 1.5) to centre it vertically.
constexpr float z_offset = 1.575f;

using Bern = std::vector<std::array<float, 4>>;

/// Cubic Bernstein polynomials B_i(x) and their derivatives at the grid
/// samples, with freeglut's float expressions.
void bernstein_tables(int grid, Bern& b0, Bern& b1)
{
    b0.assign(static_cast<std::size_t>(grid), {});
    b1.assign(static_cast<std::size_t>(grid), {});
    for (int s = 0; s < grid; ++s) {
        const float x = static_cast<float>(s) / (grid - 1.0f);
        const float inv = 1.0f - x;
        float t = inv * inv;
        b0[s][0] = inv * t;
        b1[s][0] = -3 * t;
        b0[s][1] = 3 * x * t;
        b1[s][1] = 3 * t - 6 * x * inv;
        t = x * x;
        b0[s][2] = 3 * t * inv;
        b1[s][2] = 6 * x * inv - 3 * t;
        b0[s][3] = x * t;
        b1[s][3] = 3 * t;
    }
}

using ControlPoints = std::array<std::array<std::array<float, 3>, 4>, 4>;

/// Evaluates one patch into `pos` (and `nrm` if not null), grid_points xyz each.
void evaluate_patch(const ControlPoints& cp, const Bern& b0, const Bern& b1, int grid, float* pos, float* nrm)
{
    for (int u = 0, o = 0; u < grid; ++u)
        for (int v = 0; v < grid; ++v, o += 3) {
            float p[3] = {0, 0, 0}, du[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
            for (int i = 0; i <= 3; ++i) {
                float row[3] = {0, 0, 0}, row_dv[3] = {0, 0, 0};
                for (int j = 0; j <= 3; ++j)
                    for (int k = 0; k < 3; ++k) {
                        row[k] += b0[v][j] * cp[i][j][k];
                        row_dv[k] += b1[v][j] * cp[i][j][k];
                    }
                for (int k = 0; k < 3; ++k) {
                    p[k] += b0[u][i] * row[k];
                    dv[k] += b0[u][i] * row_dv[k];
                    du[k] += b1[u][i] * row[k];
                }
            }
            for (int k = 0; k < 3; ++k) pos[o + k] += p[k];
            if (!nrm) continue;
            // n = d/dv x d/du, normalised in float.
            float n[3] = {dv[1] * du[2] - dv[2] * du[1], dv[2] * du[0] - dv[0] * du[2], dv[0] * du[1] - dv[1] * du[0]};
            const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (int k = 0; k < 3; ++k)
                // freeglut divides by zero at degenerate points (a zero-size
                // teapot); glim leaves the zero vector instead of a NaN.
                nrm[o + k] = len != 0.0f ? n[k] / len : 0.0f;
        }
}

/// Writes the copies of a just-evaluated patch that follow it in `vals`:
/// three quarter turns about y, or the mirror image across z = 0 with the
/// rows reversed (to keep the winding).
void replicate(int copies, int grid, float* vals)
{
    const int n = grid * grid * 3;
    if (copies == 4) {
        for (int o = 0; o < n; o += 3) {
            const float x = vals[o], y = vals[o + 1], z = vals[o + 2];
            float* q1 = vals + n + o;
            float* q2 = vals + 2 * n + o;
            float* q3 = vals + 3 * n + o;
            q1[0] = z, q1[1] = y, q1[2] = -x;
            q2[0] = -x, q2[1] = y, q2[2] = -z;
            q3[0] = -z, q3[1] = y, q3[2] = x;
        }
    } else {
        for (int u = 0; u < grid; ++u) {
            const float* src = vals + (grid - u - 1) * grid * 3;
            float* dst = vals + n + u * grid * 3;
            for (int i = 0; i < grid * 3; i += 3) {
                dst[i] = src[i];
                dst[i + 1] = src[i + 1];
                dst[i + 2] = -src[i + 2];
            }
        }
    }
}

/// Evaluates all patches on a grid x grid lattice into `a.positions` and,
/// at the first call for this grid (`has_normals` false), into `normals`,
/// which `a.normals` then copies.
void evaluate_teapot(int grid, float scale, bool& has_normals, std::vector<float>& normals, VertexArrays& a)
{
    const int grid_points = grid * grid;
    Bern b0, b1;
    bernstein_tables(grid, b0, b1);

    a.positions.assign(static_cast<std::size_t>(patch_count) * grid_points * 3, 0.0f);
    const bool need_normals = !has_normals;
    if (need_normals) normals.assign(a.positions.size(), 0.0f);

    std::size_t o = 0;
    for (std::size_t p = 0; p < teapot_patches.size(); ++p) {
        const auto& patch = teapot_patches[p];
        // Newell's (x, y, z) z-up becomes (x, z - 1.575, -y) * scale / 2.
        ControlPoints cp{};
        for (int i = 0; i < 16; ++i) {
            const auto& c = patch.points[i];
            cp[i / 4][i % 4] = {c[0] * scale / 2.0f, (c[2] - z_offset) * scale / 2.0f, -c[1] * scale / 2.0f};
        }
        float* nrm = need_normals ? normals.data() + o : nullptr;
        evaluate_patch(cp, b0, b1, grid, a.positions.data() + o, nrm);
        if (nrm && (p == 3 || p == 5)) {
            // The lid's knob top and the bottom's centre row collapse to one
            // point where the derivative cross product vanishes: freeglut sets
            // straight up (lid) or down (bottom) for the whole first row.
            for (int k = 0; k < grid * 3; k += 3) {
                nrm[k] = 0.0f;
                nrm[k + 1] = p == 3 ? 1.0f : -1.0f;
                nrm[k + 2] = 0.0f;
            }
        }
        replicate(patch.copies, grid, a.positions.data() + o);
        if (nrm) replicate(patch.copies, grid, nrm);
        o += static_cast<std::size_t>(patch.copies) * grid_points * 3;
    }
    has_normals = true;
    a.normals = normals;
}

} // namespace

void glut_solid_teapot(GlSink& gl, GlutTeapotCache& cache, double size)
{
    constexpr int grid = solid_grid;
    constexpr int grid_points = grid * grid;
    VertexArrays a;
    evaluate_teapot(grid, static_cast<float>(size), cache.has_normals, cache.normals, a);

    // Texture coordinates (u, v) = (row, column) / 7 on every patch.
    a.tex_coords.resize(static_cast<std::size_t>(patch_count) * grid_points * 2);
    for (int pc = 0, t = 0; pc < patch_count; ++pc)
        for (int r = 0; r < grid; ++r)
            for (int c = 0; c < grid; ++c, t += 2) {
                a.tex_coords[t] = static_cast<float>(r) / (grid - 1.0f);
                a.tex_coords[t + 1] = static_cast<float>(c) / (grid - 1.0f);
            }

    // Two triangles per grid cell: (A, C, D) and (A, D, B) with A, B on one
    // row and C, D below them.
    std::vector<std::uint16_t> indices;
    indices.reserve(static_cast<std::size_t>(patch_count) * (grid - 1) * (grid - 1) * 6);
    for (int pc = 0; pc < patch_count; ++pc)
        for (int r = 0; r < grid - 1; ++r)
            for (int c = 0; c < grid - 1; ++c) {
                const int row1 = pc * grid_points + r * grid + c;
                const int row2 = row1 + grid;
                for (int i : {row1, row2, row2 + 1, row1, row2 + 1, row1 + 1})
                    indices.push_back(static_cast<std::uint16_t>(i));
            }
    glut_detail::draw_elements(gl, gl_triangles, a, indices.data(), indices.size());
}

void glut_wire_teapot(GlSink& gl, GlutTeapotCache& cache, double size)
{
    constexpr int grid = wire_grid;
    constexpr int grid_points = grid * grid;
    VertexArrays a;
    evaluate_teapot(grid, static_cast<float>(size), cache.has_wire_normals, cache.wire_normals, a);

    // Every patch's columns (u varies), then every patch's rows (v varies).
    std::vector<std::uint16_t> indices;
    indices.reserve(static_cast<std::size_t>(patch_count) * grid_points * 2);
    for (int pc = 0; pc < patch_count; ++pc)
        for (int c = 0; c < grid; ++c)
            for (int r = 0; r < grid; ++r) indices.push_back(static_cast<std::uint16_t>(pc * grid_points + r * grid + c));
    for (int pc = 0; pc < patch_count; ++pc)
        for (int i = 0; i < grid_points; ++i) indices.push_back(static_cast<std::uint16_t>(pc * grid_points + i));
    for (std::size_t k = 0; k < indices.size(); k += grid)
        glut_detail::draw_elements(gl, gl_line_strip, a, indices.data() + k, grid);
}

} // namespace glim::geometry
