#include "renderer/line_raster.hpp"

#include <algorithm>
#include <cmath>

namespace glim::render {

namespace {

/// Offset of a coordinate from the centre of its pixel, in [-0.5, 0.5).
float centre_offset(float c) { return c - std::floor(c) - 0.5f; }
float fraction(float c) { return c - std::floor(c); }
bool non_negative(float v) { return v >= 0.0f; }

/// The diamond-exit rule of GL 1.x section 3.4.1 as llvmpipe decides it for
/// a segment's two end pixels, in the rasterizer's own frame (rows counted
/// from the top). `minor_step` is the minor axis' change per unit of the major
/// one; (maj, min) are an end's offsets from its pixel centre along the two
/// axes and (d_maj, d_min) are start minus end. The start pixel is drawn when
/// the segment starts inside its diamond or enters it; the end pixel only
/// when the segment leaves the end's diamond before it stops.
struct EndOffsets {
    float maj, min, frac_min;
};

bool draws_start(EndOffsets s, float d_maj, float d_min, float minor_step, bool major_is_x) {
    if (std::fabs(s.maj) + std::fabs(s.min) < 0.5f) return true;
    if (major_is_x) {
        if (non_negative(s.maj) == non_negative(-d_maj)) return false;
        if (non_negative(-s.min) != non_negative(d_min)) return true;
    } else {
        if (non_negative(-s.maj) == non_negative(d_maj)) return false;
        if (non_negative(s.min) != non_negative(-d_min)) return true;
    }
    const float crossing = s.frac_min + s.maj * minor_step;
    return crossing > 0.0f && crossing < 1.0f;
}

bool draws_end(EndOffsets e, float d_maj, float d_min, float minor_step, bool major_is_x) {
    if (std::fabs(e.maj) + std::fabs(e.min) < 0.5f) return false;
    float crossing = 0;
    if (major_is_x) {
        if (non_negative(e.maj) != non_negative(-d_maj)) return false;
        if (non_negative(-e.min) == non_negative(d_min)) return true;
        crossing = e.frac_min + e.maj * minor_step;
        return crossing > 0.0f && crossing < 1.0f;
    }
    if (non_negative(-e.maj) != non_negative(d_maj)) return false;
    if (non_negative(e.min) == non_negative(-d_min)) return true;
    crossing = e.frac_min + e.maj * minor_step;
    return crossing >= 0.0f && crossing < 1.0f;
}

/// The ramp of attribute values a1 (at major coordinate m1) and a2 (at m2).
float ramp_slope(float a1, float a2, float m1, float m2) { return (a1 - a2) / (m1 - m2); }

glm::vec3 ramp_slope(const glm::vec3& a1, const glm::vec3& a2, float m1, float m2) { return (a1 - a2) / (m1 - m2); }

void set_ramps(const PrimitiveVertex& v1, const PrimitiveVertex& v2, bool x_major, bool flat, bool per_pixel,
               LineSetup& s) {
    const float m1 = x_major ? v1.x : v1.y, m2 = x_major ? v2.x : v2.y;
    s.x_major = x_major;
    s.origin = m1;
    s.z = v1.z;
    s.dz = ramp_slope(v1.z, v2.z, m1, m2);
    s.oow = v1.oow;
    s.doow = ramp_slope(v1.oow, v2.oow, m1, m2);
    for (int c = 0; c < 4; ++c) {
        s.color_w[c] = v1.color[c] * v1.oow;
        s.dcolor_w[c] = ramp_slope(s.color_w[c], v2.color[c] * v2.oow, m1, m2);
    }
    s.fog_w = v1.fog * v1.oow;
    s.dfog_w = ramp_slope(s.fog_w, v2.fog * v2.oow, m1, m2);
    s.flat = flat;
    s.flat_color = v2.color;
    s.per_pixel = per_pixel;
    if (!per_pixel) return;
    s.eye_w = v1.eye * v1.oow;
    s.deye_w = ramp_slope(s.eye_w, v2.eye * v2.oow, m1, m2);
    s.normal_w = v1.normal * v1.oow;
    s.dnormal_w = ramp_slope(s.normal_w, v2.normal * v2.oow, m1, m2);
}

}  // namespace

// Half-way widths round up (2.5 -> 3), as Mesa measures.
int line_pixel_width(float width) {
    const float w = std::clamp(width, 1.0f, 255.0f);
    return std::isfinite(w) ? static_cast<int>(std::floor(w + 0.5f)) : 1;
}

int point_pixel_size(float size) {
    const float s = std::clamp(size, 1.0f, 255.0f);
    // Half-way sizes round down (2.5 -> 2).
    return std::isfinite(s) ? std::max(1, static_cast<int>(std::ceil(s - 0.5f))) : 1;
}

float LineSetup::depth_at(int m) const {
    const float z_m = z + dz * (static_cast<float>(m) + 0.5f - origin);
    return std::clamp(z_m, 0.0f, 1.0f);
}

namespace {

/// 1 / (1/w) along the segment; 1/w stays positive between two clipped ends.
float w_at(const LineSetup& s, float t) {
    const float oow = s.oow + s.doow * t;
    return oow > 0.0f ? 1.0f / oow : 0.0f;
}

}  // namespace

glm::vec4 LineSetup::color_at(int m) const {
    if (flat) return flat_color;
    const float t = static_cast<float>(m) + 0.5f - origin;
    return (color_w + dcolor_w * t) * w_at(*this, t);
}

float LineSetup::fog_at(int m) const {
    const float t = static_cast<float>(m) + 0.5f - origin;
    return (fog_w + dfog_w * t) * w_at(*this, t);
}

void LineSetup::surface_at(int m, glm::vec3& eye, glm::vec3& normal) const {
    const float t = static_cast<float>(m) + 0.5f - origin;
    const float w = w_at(*this, t);
    eye = (eye_w + deye_w * t) * w;
    normal = (normal_w + dnormal_w * t) * w;
}

// llvmpipe rasterizes with rows counted from the top of the framebuffer, and
// its end-pixel tests are not symmetric in y, so the corners are found in
// that frame (y' = fb_height - y) and mapped back to GL's rows.
bool setup_line(const PrimitiveVertex& v1, const PrimitiveVertex& v2, int width, bool flat, bool per_pixel,
                int fb_height, const Scissor& scissor, LineSetup& s) {
    const float h = static_cast<float>(fb_height);
    const float x1 = v1.x, y1 = h - v1.y, x2 = v2.x, y2 = h - v2.y;
    const float dx = x1 - x2, dy = y1 - y2;
    if (!(dx * dx + dy * dy > 0.0f)) return false;  // also rejects NaN
    const bool x_major = std::fabs(dx) >= std::fabs(dy);
    const std::int32_t half = width * (static_cast<std::int32_t>(subpixel_one) / 2);

    // Offsets of each end from its pixel centre, and the diamond decisions.
    float x1d = centre_offset(x1), y1d = centre_offset(y1), x2d = centre_offset(x2), y2d = centre_offset(y2);
    float off1 = 0, off2 = 0;  // shifts of end 1 and end 2 along the major axis
    std::int32_t X[4], Y[4];
    if (x_major) {
        const float step = dy / dx;
        if (y2d == -0.5f && dy < 0.0f) y2d = 0.5f;
        const bool start = draws_start({x1d, y1d, fraction(y1)}, dx, dy, step, true);
        const bool end = draws_end({x2d, y2d, fraction(y2)}, dx, dy, step, true);
        // Without a shift the parallelogram's ends cut the major axis at the
        // end points; move an end by half a pixel where that disagrees.
        if (dx < 0.0f) {  // end 1 on the left
            if ((x1d <= 0.0f) != start) off1 = -x1d - 0.5f;
            if ((x2d > 0.0f) != end) off2 = -x2d - 0.5f;
        } else {
            if ((x1d > 0.0f) != start) off1 = -x1d + 0.5f;
            if ((x2d <= 0.0f) != end) off2 = -x2d + 0.5f;
        }
        // Corners, clockwise in the top-down frame: right end low, left end low, left high, right high.
        const bool one_right = dx >= 0.0f;
        const float rx = one_right ? x1 + off1 : x2 + off2, ry = one_right ? y1 + off1 * step : y2 + off2 * step;
        const float lx = one_right ? x2 + off2 : x1 + off1, ly = one_right ? y2 + off2 * step : y1 + off1 * step;
        const std::int32_t RX = snap(rx - 0.5f), LX = snap(lx - 0.5f), RY = snap(ry - 0.5f), LY = snap(ly - 0.5f);
        X[0] = RX; Y[0] = RY - half;
        X[1] = LX; Y[1] = LY - half;
        X[2] = LX; Y[2] = LY + half;
        X[3] = RX; Y[3] = RY + half;
    } else {
        const float step = dx / dy;
        if (x2d == -0.5f && dx < 0.0f) x2d = 0.5f;
        const bool start = draws_start({y1d, x1d, fraction(x1)}, dy, dx, step, false);
        const bool end = draws_end({y2d, x2d, fraction(x2)}, dy, dx, step, false);
        if (dy > 0.0f) {  // end 1 lower on screen (larger y')
            if ((y1d >= 0.0f) != start) off1 = -y1d + 0.5f;
            if ((y2d < 0.0f) != end) off2 = -y2d + 0.5f;
        } else {
            if ((y1d < 0.0f) != start) off1 = -y1d - 0.5f;
            if ((y2d >= 0.0f) != end) off2 = -y2d - 0.5f;
        }
        // Corners: the end with the smaller y' first, left then right of the axis.
        const bool one_first = dy <= 0.0f;
        const float ax = one_first ? x1 + off1 * step : x2 + off2 * step, ay = one_first ? y1 + off1 : y2 + off2;
        const float bx = one_first ? x2 + off2 * step : x1 + off1 * step, by = one_first ? y2 + off2 : y1 + off1;
        const std::int32_t AX = snap(ax - 0.5f), BX = snap(bx - 0.5f), AY = snap(ay - 0.5f), BY = snap(by - 0.5f);
        X[0] = AX - half; Y[0] = AY;
        X[1] = BX - half; Y[1] = BY;
        X[2] = BX + half; Y[2] = BY;
        X[3] = AX + half; Y[3] = AY;
    }
    // Back to GL rows: the top-down frame's clockwise order is counter-clockwise there.
    const std::int64_t flip = static_cast<std::int64_t>(fb_height - 1) * subpixel_one;
    for (int k = 0; k < 4; ++k) {
        s.X[k] = X[k];
        s.Y[k] = static_cast<std::int32_t>(flip - Y[k]);
    }
    const auto [xlo, xhi] = std::minmax({s.X[0], s.X[1], s.X[2], s.X[3]});
    const auto [ylo, yhi] = std::minmax({s.Y[0], s.Y[1], s.Y[2], s.Y[3]});
    s.col_lo = static_cast<int>(std::max<std::int64_t>(ceil_subpixel(xlo), scissor.x0));
    s.col_hi = static_cast<int>(std::min<std::int64_t>(floor_subpixel(xhi), scissor.x1));
    s.row_lo = static_cast<int>(std::max<std::int64_t>(ceil_subpixel(ylo), scissor.y0));
    s.row_hi = static_cast<int>(std::min<std::int64_t>(floor_subpixel(yhi), scissor.y1));
    if (s.col_lo > s.col_hi || s.row_lo > s.row_hi) return false;
    set_ramps(v1, v2, x_major, flat, per_pixel, s);
    return true;
}

// Pixel (i, j) is inside when every edge function E = DX (256 j - Y0) -
// DY (256 i - X0) of the counter-clockwise corners is > 0, or == 0 on a left
// (DY < 0) or bottom (DY == 0, DX > 0) edge: the rule of setup_triangle. Each
// sloped edge bounds the row's columns from one side; horizontal ones keep or
// drop the whole row.
void line_row_span(const LineSetup& s, int j, int& lo, int& hi) {
    lo = s.col_lo;
    hi = s.col_hi;
    const std::int64_t py = static_cast<std::int64_t>(j) * subpixel_one;
    for (int k = 0; k < 4 && lo <= hi; ++k) {
        const std::int64_t x0 = s.X[k], y0 = s.Y[k];
        const std::int64_t dx = s.X[(k + 1) % 4] - x0, dy = s.Y[(k + 1) % 4] - y0;
        const std::int64_t n = dx * (py - y0);  // E = n - dy (256 i - x0)
        if (dy == 0) {
            if (dx > 0 ? n < 0 : n <= 0) hi = lo - 1;
        } else if (dy > 0) {
            // Exclusive: dy (256 i - x0) <= n - 1.
            hi = static_cast<int>(std::min<std::int64_t>(hi, floor_div(n - 1 + dy * x0, dy * subpixel_one)));
        } else {
            // Inclusive: -dy (256 i - x0) >= -n.
            const std::int64_t d = -dy * subpixel_one;
            lo = static_cast<int>(std::max<std::int64_t>(lo, -floor_div(n - (-dy) * x0, d)));
        }
    }
}

// An odd size s covers floor(x) - (s-1)/2 onwards, an even one floor(x + 1/2) - s/2,
// and the same in y (GL 1.x section 3.3 for aliased points).
bool setup_point(const PrimitiveVertex& v, int size, const Scissor& scissor, PointSetup& p) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || std::fabs(v.x) > 1e8f || std::fabs(v.y) > 1e8f) return false;
    const auto first = [size](float c) {
        return size % 2 == 1 ? static_cast<int>(std::floor(c)) - (size - 1) / 2
                             : static_cast<int>(std::floor(c + 0.5f)) - size / 2;
    };
    const int x0 = first(v.x), y0 = first(v.y);
    p.col_lo = std::max(x0, scissor.x0);
    p.col_hi = std::min(x0 + size - 1, scissor.x1);
    p.row_lo = std::max(y0, scissor.y0);
    p.row_hi = std::min(y0 + size - 1, scissor.y1);
    p.z = std::clamp(v.z, 0.0f, 1.0f);
    p.color = v.color;
    p.fog = v.fog;
    return p.col_lo <= p.col_hi && p.row_lo <= p.row_hi;
}

}  // namespace glim::render
