// setup_small_triangle for sixteen triangles at once, in AVX-512 lanes, for
// deferred (Phong) shading's walk. A layer of overdraw costs the walk of its
// pixels and the set-up of its triangles, and small triangles have few
// pixels, so their set-up dominates unless it runs in lanes. The lanes
// compute exactly what setup_small_triangle
// computes: the same integer arithmetic, and the same IEEE float operations
// in the same order (nothing fused).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "renderer/raster.hpp"
#include "renderer/render.hpp"
#include "renderer/setup.hpp"

namespace glim::render {

struct PostVertex;
struct BinnedTriangle;

/// The most triangles one call of a SmallSetupFn sets up.
inline constexpr int small_setup_lanes = 16;

/// Up to small_setup_lanes binned triangles of a batch, set up lane by
/// lane: what decides their path, and for the small ones the fields of
/// their SmallTriangle and the vertices their records keep.
struct SmallLanes {
    static constexpr int n = small_setup_lanes;
    /// empty: no pixel of the scissor can be covered; small: set up here;
    /// large: to be set up one by one, through setup_triangle (a large
    /// triangle, one to clip, or one whose coordinates the lanes do not
    /// hold exactly).
    SmallSetup kind[n];
    std::uint32_t back;            // bit k: lane k is back-facing
    std::uint32_t inside_unit;     // bit k: every depth the walk computes over the box lies in (0, 1)
    alignas(64) std::int32_t row_begin[n], row_end[n], col_lo[n], col_hi[n];
    alignas(64) std::int32_t a[3][n], b[3][n], c[3][n];
    alignas(64) float z_base[n], z_dx[n], z_dy[n];
    alignas(64) std::uint32_t index[3][n];  // the vertices in the triangle's order
    alignas(64) float x[3][n], y[3][n], oow[3][n];

    /// The SmallTriangle of lane k (a small one).
    SmallTriangle triangle(int k) const {
        SmallTriangle t;
        t.row_begin = row_begin[k];
        t.row_end = row_end[k];
        t.col_lo = col_lo[k];
        t.col_hi = col_hi[k];
        for (int e = 0; e < 3; ++e) {
            t.a[e] = a[e][k];
            t.b[e] = b[e][k];
            t.c[e] = c[e][k];
        }
        t.x0 = x[0][k];
        t.y0 = y[0][k];
        t.z = Plane{z_base[k], z_dx[k], z_dy[k]};
        return t;
    }
    /// What the record of lane k keeps until resolve, a DeferredVertices,
    /// stored field by field at `out` (see write_vertices_header).
    void write_vertices(int k, std::byte* out) const {
        for (int j = 0; j < 3; ++j) {
            std::memcpy(out + offsetof(DeferredVertices, index) + 4 * j, &index[j][k], 4);
            std::memcpy(out + offsetof(DeferredVertices, x) + 4 * j, &x[j][k], 4);
            std::memcpy(out + offsetof(DeferredVertices, y) + 4 * j, &y[j][k], 4);
            std::memcpy(out + offsetof(DeferredVertices, oow) + 4 * j, &oow[j][k], 4);
        }
    }
};

/// Sets up binned[0..count) (count <= small_setup_lanes), triangles of a
/// batch whose vertices are indices[3 t .. 3 t + 2] (below the vertex
/// count, as bin_stage binned them). A lane's kind, and for a small lane
/// its fields, are those setup_small_triangle(post[i0], post[i1],
/// post[i2], area, scissor, t) returns and sets, except that a lane may be
/// `large` where it gives another kind; inside_unit is
/// depths_inside_unit(t, t.row_begin, t.row_end).
using SmallSetupFn = void (*)(const PostVertex* post, const std::uint32_t* indices, const BinnedTriangle* binned,
                              int count, const Scissor& scissor, SmallLanes& lanes);

/// The lanes' set-up for a render's kernels (usable_kernels()), or null
/// where they have none.
SmallSetupFn small_setup_batch(SimdKernels kernels);

}  // namespace glim::render
