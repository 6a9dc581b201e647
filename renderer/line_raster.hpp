// Rasterization of points and aliased lines (GL 1.x sections 3.3 and 3.4) as
// llvmpipe does it: set-up turns a window-space segment into the
// parallelogram llvmpipe covers (its ends moved by the diamond-exit rule)
// and attribute ramps along the major axis; raster walks that parallelogram
// row by row with the fill rule triangles use. Points are squares.
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/setup.hpp"

namespace glim::render {

/// A point's or line end's vertex after clipping and the window transform:
/// window x, y (not shifted by -0.5), z, 1/w, and its colour.
struct PrimitiveVertex {
    float x = 0, y = 0, z = 0, oow = 1;
    glm::vec4 color{0};
    // For lighting per pixel (GL_PHONG_WIN): the eye position and normal.
    glm::vec3 eye{0}, normal{0};
    float fog = 0;  // the fog coordinate, interpolated like a colour
};

/// Widths and sizes as llvmpipe rasterizes them: at least 1, at most 255.
int line_pixel_width(float width);
int point_pixel_size(float size);

/// One segment ready for raster. The corners are counter-clockwise in the
/// snapped frame (pixel (i, j)'s centre at (256 i, 256 j)); a segment whose
/// diamond-exit shifts cross over covers no pixel, as in llvmpipe.
struct LineSetup {
    std::int32_t X[4], Y[4];
    int col_lo = 0, col_hi = -1, row_lo = 0, row_hi = -1;  // inclusive, within the scissor
    bool x_major = true;
    /// Ramps along the major axis m (x or y): value(m) = base + slope (m + 0.5 - origin)
    /// at the centre of pixel column (or row) m; colour and 1/w together give
    /// the perspective-correct colour, z is linear.
    float origin = 0;
    float z = 0, dz = 0;
    float oow = 1, doow = 0;
    glm::vec4 color_w{0}, dcolor_w{0};  // colour / w
    bool flat = false;
    glm::vec4 flat_color{0};
    bool per_pixel = false;  // with eye position and normal ramps (/ w)
    int face = 0;            // the material lit per pixel: 1 for a two-sided polygon's back
    glm::vec3 eye_w{0}, deye_w{0}, normal_w{0}, dnormal_w{0};
    float fog_w = 0, dfog_w = 0;  // fog coordinate / w

    /// The attributes at the centre of pixel column or row m (the major axis).
    float depth_at(int m) const;
    glm::vec4 color_at(int m) const;
    float fog_at(int m) const;
    /// With per_pixel: the eye position and normal there (not normalized).
    void surface_at(int m, glm::vec3& eye, glm::vec3& normal) const;
};

/// Sets up segment v1 -> v2 of `width` pixels in a framebuffer of
/// `fb_height` rows; `flat` gives it v2's colour (the end provokes) and
/// `per_pixel` adds the ramps lighting per pixel needs. False when it covers
/// no pixel of the scissor.
bool setup_line(const PrimitiveVertex& v1, const PrimitiveVertex& v2, int width, bool flat, bool per_pixel,
                int fb_height, const Scissor& scissor, LineSetup& out);

/// The columns [lo, hi] of row j inside the parallelogram (lo > hi: none).
void line_row_span(const LineSetup& s, int j, int& lo, int& hi);

/// A point: the square of `size` pixels llvmpipe covers around its centre.
struct PointSetup {
    int col_lo = 0, col_hi = -1, row_lo = 0, row_hi = -1;
    float z = 0;
    glm::vec4 color{0};  // every fragment's: a point's attributes are its vertex's
    float fog = 0;
    int face = 0;        // 1: a vertex of a two-sided polygon's back face (glPolygonMode)
};

bool setup_point(const PrimitiveVertex& v, int size, const Scissor& scissor, PointSetup& out);

}  // namespace glim::render
