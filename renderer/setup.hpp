// Triangle setup (llvmpipe's "setup"): from three window-space vertices to
// exact fixed-point edge walkers and float attribute planes. The rasterizer
// only walks what this computes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glim::render {

/// Sub-pixel bits of window coordinates, as llvmpipe (FIXED_ORDER 8).
inline constexpr int subpixel_bits = 8;
inline constexpr std::int64_t subpixel_one = 1 << subpixel_bits;

/// A window coordinate in llvmpipe's snapped form, iround(x * 256) of the
/// coordinate already shifted by -0.5 (to_window), which puts pixel (i, j)'s
/// centre at (256 i, 256 j). Rounds half to even, as the SSE conversion Mesa
/// uses; position_lanes does the same 16 lanes at a time.
inline std::int32_t snap(float shifted_window_coord) {
    return static_cast<std::int32_t>(std::lrintf(shifted_window_coord * static_cast<float>(subpixel_one)));
}

/// floor(n / d) for d > 0, exact. The quotient comes from a double division
/// truncated toward zero (|n|, d < 2^53: the double is monotonically rounded,
/// so the result is off by at most one either way) and is corrected with
/// integer arithmetic: several times faster than a 64-bit idiv, and no
/// floor() call on targets without SSE4.1.
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) {
    auto q = static_cast<std::int64_t>(static_cast<double>(n) / static_cast<double>(d));
    const std::int64_t r = n - q * d;
    if (r < 0) --q;
    else if (r >= d) ++q;
    return q;
}

/// A window-space vertex ready for setup; x and y are shifted by -0.5 like
/// the snapped values, so pixel centres are at integers. var holds
/// varying / w and oow = 1 / w (perspective-correct interpolation).
template <int N>
struct SetupVertex {
    float x, y, z, oow;
    std::int32_t X, Y;  // snapped
    float var[N > 0 ? N : 1];
};

/// f(i, j) = base + dx * (i - x0) + dy * (j - y0), linear in window space.
/// No default member initializers here and below: setup fills every field it
/// uses, and zero-filling a TriSetup per triangle showed up in profiles.
struct Plane {
    float base, dx, dy;
};

/// One non-horizontal edge as an exact DDA over scanlines: the bound for row j
/// is floor(n(j) / d) (right edges) or -floor(n(j) / d) (left edges) with
/// n(j) = b j + c, derived from the edge function of pixel centres and the
/// fill rule (see setup_triangle).
struct EdgeWalk {
    std::int64_t b, c, d;
    std::int64_t step_q, step_r;  // b = step_q * d + step_r, 0 <= step_r < d (large triangles only)
    bool left;
};

/// Triangles whose snapped extent is at most this many pixels each way are
/// rasterized by evaluating their edge functions over the bounding box in
/// lanes (raster_small_triangle): there |E| < 2^28 fits 32-bit lanes.
inline constexpr std::int32_t small_triangle_pixels = 32;

/// What rasterization needs of a set-up triangle besides its varyings:
/// coverage, depth and 1/w. Plain data, no allocation.
struct TriCoverage {
    int row_begin, row_end;  // rows [begin, end), already clipped to the scissor
    int x_min, x_max;        // scissor columns, inclusive
    int col_lo, col_hi;      // columns of the bounding box within the scissor, inclusive
    bool small;              // extent <= small_triangle_pixels: step_q and step_r are not set
    int edge_count;
    EdgeWalk edges[3];  // edges[edge_count..2] are E = 0 (no pixel excluded)
    float x0, y0;  // plane reference (vertex 0, shifted)
    Plane z, oow;
};

/// Everything rasterization needs.
template <int N>
struct TriSetup : TriCoverage {
    Plane var[N > 0 ? N : 1];
};

/// A triangle's edge functions over pixel centres, E_k(i, j) = a_k i + b_k j
/// + c_k, with pixel (i, j) covered where every E_k >= 0 (the EdgeWalk bounds,
/// unrolled: d x <= n(j) for a right edge, d x >= -n(j) for a left one). A
/// missing edge (horizontal ones) is E = 0, which never excludes a pixel; the
/// row range carries their constraint.
struct EdgeFunctions {
    std::int64_t a[3], b[3], c[3];
};

inline EdgeFunctions edge_functions(const TriCoverage& t) {
    // Every entry of t.edges is set (see setup_triangle): no zeroed
    // temporary to fill, which the callers' loops read back from memory.
    EdgeFunctions f;
    for (int k = 0; k < 3; ++k) {
        const EdgeWalk& e = t.edges[k];
        f.a[k] = e.left ? e.d : -e.d;
        f.b[k] = e.b;
        f.c[k] = e.c;
    }
    return f;
}

/// Scissor rectangle in pixels, inclusive bounds (the viewport clipped to the framebuffer).
struct Scissor {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};

/// Signed doubled area from snapped coordinates (exact).
template <int N>
std::int64_t fixed_area(const SetupVertex<N>& a, const SetupVertex<N>& b, const SetupVertex<N>& c) {
    const std::int64_t ax = a.X, ay = a.Y;  // differences in 64 bits: exact for any coordinates
    return (b.X - ax) * (c.Y - ay) - (c.X - ax) * (b.Y - ay);
}

template <int N>
float float_area(const SetupVertex<N>& a, const SetupVertex<N>& b, const SetupVertex<N>& c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

/// The plane through three vertices' values of an attribute, solved for its
/// window-space gradient (Cramer's rule on the edges from vertex 0). Made
/// once per triangle; every attribute's plane then costs three products
/// per derivative.
struct PlaneBasis {
    float e1x, e1y, e2x, e2y, inv_area;

    /// From the float (unsnapped) window positions, as llvmpipe.
    PlaneBasis(float x0, float y0, float x1, float y1, float x2, float y2)
        : e1x(x1 - x0), e1y(y1 - y0), e2x(x2 - x0), e2y(y2 - y0) {
        const float farea = e1x * e2y - e2x * e1y;
        inv_area = std::fabs(farea) > 1e-30f ? 1.0f / farea : 0.0f;
    }

    /// The plane through f0, f1, f2; a slope that is not finite (a
    /// degenerate triangle's) makes both slopes 0.
    Plane plane(float f0, float f1, float f2) const {
        float probe = 0.0f;
        Plane p = plane_unchecked(f0, f1, f2, probe);
        if (probe != 0.0f) zero_if_not_finite(p);
        return p;
    }

    /// plane() without its test of the slopes: `probe` gains (dx + dy) * 0,
    /// which stays 0 while both are finite (and their sum is) and is NaN
    /// otherwise. A triangle's planes then take one test of the probe, and
    /// zero_if_not_finite only when it fails, since a test per plane would be
    /// paid for every attribute of every triangle.
    Plane plane_unchecked(float f0, float f1, float f2, float& probe) const {
        const float d1 = f1 - f0, d2 = f2 - f0;
        Plane p;
        p.base = f0;
        p.dx = (d1 * e2y - d2 * e1y) * inv_area;
        p.dy = (d2 * e1x - d1 * e2x) * inv_area;
        probe += (p.dx + p.dy) * 0.0f;
        return p;
    }

    static void zero_if_not_finite(Plane& p) {
        if (!std::isfinite(p.dx) || !std::isfinite(p.dy)) p.dx = p.dy = 0.0f;
    }
};

/// The planes of 1/w and of the N varyings / w of three setup vertices.
template <int N>
void varying_planes(const PlaneBasis& basis, const SetupVertex<N>& v0, const SetupVertex<N>& v1,
                    const SetupVertex<N>& v2, Plane& oow, Plane* var) {
    float probe = 0.0f;
    oow = basis.plane_unchecked(v0.oow, v1.oow, v2.oow, probe);
    for (int k = 0; k < N; ++k) var[k] = basis.plane_unchecked(v0.var[k], v1.var[k], v2.var[k], probe);
    if (probe != 0.0f) {
        PlaneBasis::zero_if_not_finite(oow);
        for (int k = 0; k < N; ++k) PlaneBasis::zero_if_not_finite(var[k]);
    }
}

/// floor and ceil of n / 256 (arithmetic shift floors negative values too).
inline std::int64_t floor_subpixel(std::int64_t n) { return n >> subpixel_bits; }
inline std::int64_t ceil_subpixel(std::int64_t n) { return -((-n) >> subpixel_bits); }

/// Whether a pixel-centre column of [col_lo, col_hi] lies within the snapped
/// x extent of a triangle: those between two columns, or beside the scissor
/// rectangle, cover nothing.
inline bool has_column(std::int32_t x_a, std::int32_t x_b, std::int32_t x_c, int col_lo, int col_hi) {
    const std::int64_t x_min = std::min({x_a, x_b, x_c}), x_max = std::max({x_a, x_b, x_c});
    return std::max<std::int64_t>(ceil_subpixel(x_min), col_lo) <= std::min<std::int64_t>(floor_subpixel(x_max), col_hi);
}

/// Row range of a triangle from its snapped y extent (no scissor), used to
/// decide cheaply whether a band has work.
inline void snapped_row_range(std::int32_t y_a, std::int32_t y_b, std::int32_t y_c, int& lo, int& hi) {
    const std::int64_t y_min = std::min({y_a, y_b, y_c}), y_max = std::max({y_a, y_b, y_c});
    lo = static_cast<int>(ceil_subpixel(y_min));
    hi = static_cast<int>(floor_subpixel(y_max));
}

/// A triangle's snapped extent and the pixel-centre rows and columns it
/// spans within the scissor: the first step of both setups.
struct SnappedBox {
    std::int32_t x_lo, x_hi, y_lo, y_hi;
    int row_lo, row_hi, col_lo, col_hi;  // inclusive, clipped to the scissor

    bool empty() const { return row_lo > row_hi || col_lo > col_hi; }
    /// Whether the extent is at most small_triangle_pixels each way; in 64
    /// bits, since a window position that was not finite snaps to INT_MIN.
    bool small() const {
        constexpr std::int64_t small_extent = small_triangle_pixels * subpixel_one;
        return std::int64_t{x_hi} - x_lo <= small_extent && std::int64_t{y_hi} - y_lo <= small_extent;
    }
};

/// V is any vertex with the snapped X, Y of a SetupVertex.
template <class V>
SnappedBox snapped_box(const V& v0, const V& v1, const V& v2, const Scissor& scissor) {
    SnappedBox b;
    b.x_lo = std::min({v0.X, v1.X, v2.X});
    b.x_hi = std::max({v0.X, v1.X, v2.X});
    b.y_lo = std::min({v0.Y, v1.Y, v2.Y});
    b.y_hi = std::max({v0.Y, v1.Y, v2.Y});
    b.row_lo = static_cast<int>(std::max<std::int64_t>(ceil_subpixel(b.y_lo), scissor.y0));
    b.row_hi = static_cast<int>(std::min<std::int64_t>(floor_subpixel(b.y_hi), scissor.y1));
    b.col_lo = static_cast<int>(std::max<std::int64_t>(ceil_subpixel(b.x_lo), scissor.x0));
    b.col_hi = static_cast<int>(std::min<std::int64_t>(floor_subpixel(b.x_hi), scissor.x1));
    return b;
}

/// Sets up the triangle (any winding) for rasterization. `area` is its
/// fixed_area (non-zero). Returns false when no pixel row remains.
///
/// Coverage is exact: pixel (i, j) is inside when every edge function
/// E(p) = DX (p_y - Y0) - DY (p_x - X0) of the counter-clockwise triangle is
/// > 0 at the centre p = (256 i, 256 j), or == 0 on an edge the fill rule
/// includes. llvmpipe (probed through OSMesa) includes left edges (DY < 0)
/// and bottom horizontal edges (DY == 0, DX > 0) in GL window coordinates,
/// and excludes right and top ones, so shared edges are drawn exactly once.
template <int N>
bool setup_triangle(const SetupVertex<N>& v0, const SetupVertex<N>& v1, const SetupVertex<N>& v2,
                    std::int64_t area, const Scissor& scissor, TriSetup<N>& t) {
    const SetupVertex<N>* p[3] = {&v0, &v1, &v2};
    if (area < 0) std::swap(p[1], p[2]);  // walk the edges counter-clockwise

    const SnappedBox box = snapped_box(v0, v1, v2, scissor);
    if (box.empty()) return false;
    int row_lo = box.row_lo, row_hi = box.row_hi;
    t.col_lo = box.col_lo;
    t.col_hi = box.col_hi;
    t.small = box.small();

    t.edge_count = 0;
    for (int k = 0; k < 3; ++k) {
        const SetupVertex<N>& a = *p[k];
        const SetupVertex<N>& b = *p[(k + 1) % 3];
        const std::int64_t dx = static_cast<std::int64_t>(b.X) - a.X;
        const std::int64_t dy = static_cast<std::int64_t>(b.Y) - a.Y;
        if (dy == 0) {
            // Horizontal: only a row constraint. Bottom edges (dx > 0) keep
            // rows with 256 j >= Y0, top edges rows with 256 j < Y0.
            const std::int64_t ceil_row = ceil_subpixel(a.Y);
            if (dx > 0) row_lo = std::max<std::int64_t>(row_lo, ceil_row);
            else row_hi = std::min<std::int64_t>(row_hi, ceil_row - 1);
            continue;
        }
        // E(i, j) = a_i i + b j + c with a_i = -256 dy, b = 256 dx,
        // c = dy X0 - dx Y0. Inclusive edges need E >= 0, exclusive E >= 1.
        EdgeWalk& e = t.edges[t.edge_count++];
        e.left = dy < 0;
        const std::int64_t tie = e.left ? 0 : 1;
        e.b = subpixel_one * dx;
        e.c = dy * a.X - dx * a.Y - tie;
        e.d = subpixel_one * (dy < 0 ? -dy : dy);
        if (!t.small) {
            e.step_q = floor_div(e.b, e.d);
            e.step_r = e.b - e.step_q * e.d;
        }
    }
    if (row_lo > row_hi) return false;
    // The edges horizontal ones leave out: E = 0 everywhere, which excludes
    // no pixel (edge_functions reads all three).
    for (int k = t.edge_count; k < 3; ++k) t.edges[k] = EdgeWalk{0, 0, 0, 0, 0, true};
    t.row_begin = row_lo;
    t.row_end = row_hi + 1;
    t.x_min = scissor.x0;
    t.x_max = scissor.x1;

    const PlaneBasis basis(v0.x, v0.y, v1.x, v1.y, v2.x, v2.y);
    t.x0 = v0.x;
    t.y0 = v0.y;
    t.z = basis.plane(v0.z, v1.z, v2.z);
    if constexpr (N > 0) varying_planes(basis, v0, v1, v2, t.oow, t.var);
    return true;
}

/// A small triangle as deferred shading's walk takes it (raster_deferred):
/// its box and its edge functions in 32-bit integers relative to the box's
/// first column and row, E_k(col_lo + i, row_begin + j) = a_k i + b_k j +
/// c_k, covered where every E_k >= 0 as in EdgeFunctions. The box's first
/// pixel centre lies within the triangle's snapped extent, so relative to
/// it a small triangle's vertices, like its edges' deltas, are at most
/// 2^13 sub-pixel units (32 pixels) away: |c_k| <= 2^27 + 1, and over the
/// box and the up to 47 columns a walk's groups reach past col_lo,
/// |E_k| < 2^28.
struct SmallTriangle {
    int row_begin, row_end;  // rows [begin, end), clipped to the scissor
    int col_lo, col_hi;      // box columns within the scissor, inclusive
    std::int32_t a[3], b[3], c[3];
    float x0, y0;  // plane reference (vertex 0, shifted)
    Plane z;
};

/// Whether the walk's depths over the box of `t` (rows [row, row_end)) all
/// lie inside (0, 1), so that clamping them changes nothing. z is linear,
/// so its exact values over the box lie between those at the box's
/// corners. With each of the walk's terms (z.base, z.dy (row - y0), z.dx
/// (x - x0)) at most 4 in magnitude, so that its sums are at most 12, its
/// six roundings of 2^-24 relative put a computed depth (a corner's, as
/// computed here with the walk's arithmetic, or any other pixel's) within
/// 2^-18 of the exact one, and corners 2^-10 inside the unit interval
/// leave room for twice that many times over. Where this holds, the walk
/// leaves out the per-pixel clamp that every layer of overdraw would pay.
inline bool depths_inside_unit(const SmallTriangle& t, int row, int row_end) {
    const float dy_lo = t.z.dy * (static_cast<float>(row) - t.y0);
    const float dy_hi = t.z.dy * (static_cast<float>(row_end - 1) - t.y0);
    const float dx_lo = t.z.dx * (static_cast<float>(t.col_lo) - t.x0);
    const float dx_hi = t.z.dx * (static_cast<float>(t.col_hi) - t.x0);
    constexpr float bound = 4.0f, margin = 1.0f / 1024.0f;
    if (!(std::fabs(t.z.base) <= bound && std::fabs(dy_lo) <= bound && std::fabs(dy_hi) <= bound &&
          std::fabs(dx_lo) <= bound && std::fabs(dx_hi) <= bound))
        return false;
    const float corners[4] = {(t.z.base + dy_lo) + dx_lo, (t.z.base + dy_lo) + dx_hi, (t.z.base + dy_hi) + dx_lo,
                              (t.z.base + dy_hi) + dx_hi};
    for (const float z : corners)
        if (!(z >= margin && z <= 1.0f - margin)) return false;
    return true;
}

/// The SmallTriangle of a set-up small triangle (t.small), for its pieces
/// after clipping, which setup_triangle sets up: the same coverage.
inline SmallTriangle small_triangle_from(const TriCoverage& t) {
    const EdgeFunctions e = edge_functions(t);
    SmallTriangle s;
    s.row_begin = t.row_begin;
    s.row_end = t.row_end;
    s.col_lo = t.col_lo;
    s.col_hi = t.col_hi;
    for (int k = 0; k < 3; ++k) {
        s.a[k] = static_cast<std::int32_t>(e.a[k]);
        s.b[k] = static_cast<std::int32_t>(e.b[k]);
        s.c[k] = static_cast<std::int32_t>(e.a[k] * t.col_lo + e.b[k] * t.row_begin + e.c[k]);
    }
    s.x0 = t.x0;
    s.y0 = t.y0;
    s.z = t.z;
    return s;
}

/// What setup_small_triangle made of a triangle.
enum class SmallSetup { empty, small, large };

/// setup_triangle's coverage and depth for small triangles, straight into a
/// SmallTriangle: the definition that small_setup_batch computes sixteen
/// triangles at a time for deferred shading's walk (and is tested
/// against). V is any vertex with the window position x, y, z and the
/// snapped X, Y of a SetupVertex; `area` is the vertices' fixed_area (non-
/// zero). Returns `empty` when no pixel of the scissor can be covered and
/// `large` (t only partly set) when the triangle is not small.
///
/// The pixels are setup_triangle's. Its edge function of an edge with
/// dy != 0 is the same here, shifted to the box. A horizontal edge it
/// turns into a bound on rows (rows with 256 j >= Y0 under a bottom edge,
/// dx > 0; 256 j < Y0 under a top one); here it is an edge function like
/// the others, a = 0 and b j + c = dx (256 j - Y0) - tie, whose tie of 0
/// for bottom edges and 1 for top ones gives those rows exactly. So every
/// edge takes the same branch-free arithmetic, and the rows stay those of
/// the vertices' extent: a row a horizontal edge excludes (a vertex on a
/// pixel centre's row) is walked and covers nothing.
template <class V>
SmallSetup setup_small_triangle(const V& v0, const V& v1, const V& v2, std::int64_t area, const Scissor& scissor,
                                SmallTriangle& t) {
    const SnappedBox box = snapped_box(v0, v1, v2, scissor);
    if (box.empty()) return SmallSetup::empty;
    // Past this test every vertex, and the box's first pixel centre, lie
    // within small_triangle_pixels of each other, so 32 bits hold the rest.
    if (!box.small()) return SmallSetup::large;
    t.row_begin = box.row_lo;
    t.row_end = box.row_hi + 1;
    t.col_lo = box.col_lo;
    t.col_hi = box.col_hi;

    const V* p[3] = {&v0, &v1, &v2};
    if (area < 0) std::swap(p[1], p[2]);  // walk the edges counter-clockwise
    const std::int32_t origin_x = t.col_lo * static_cast<std::int32_t>(subpixel_one);
    const std::int32_t origin_y = t.row_begin * static_cast<std::int32_t>(subpixel_one);
    for (int k = 0; k < 3; ++k) {
        const V& a = *p[k];
        const V& b = *p[(k + 1) % 3];
        const std::int32_t dx = b.X - a.X, dy = b.Y - a.Y;
        // Inclusive (E >= 0) for left edges and bottom horizontal ones,
        // exclusive (E >= 1) for the rest (see setup_triangle).
        const std::int32_t tie = dy < 0 || (dy == 0 && dx > 0) ? 0 : 1;
        t.a[k] = -static_cast<std::int32_t>(subpixel_one) * dy;
        t.b[k] = static_cast<std::int32_t>(subpixel_one) * dx;
        t.c[k] = dy * (a.X - origin_x) - dx * (a.Y - origin_y) - tie;
    }
    const PlaneBasis basis(v0.x, v0.y, v1.x, v1.y, v2.x, v2.y);
    t.x0 = v0.x;
    t.y0 = v0.y;
    t.z = basis.plane(v0.z, v1.z, v2.z);
    return SmallSetup::small;
}

}  // namespace glim::render
