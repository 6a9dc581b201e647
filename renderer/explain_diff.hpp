// glim diff: two renders compared pixel by pixel (the share of pixels that
// differ, a heat map, the worst region), and, at the worst pixel, the first
// quantity of the lighting equation that differs, found with the code of
// glim explain (renderer/explain.hpp), so that a course can grade a student's
// script against the reference and tell the student what to look at.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/explain.hpp"
#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

// ---- the images -------------------------------------------------------------

/// Side of the square regions the worst region is chosen among, in pixels.
inline constexpr int diff_region_size = 16;

struct ImageDifference {
    int width = 0, height = 0;
    int tolerance = 0;                 // a pixel differs when a channel differs by more
    std::vector<std::uint8_t> delta;   // per pixel (row 0 at the bottom): largest |a - b| over R, G, B
    std::uint64_t differing = 0;       // pixels whose delta exceeds the tolerance
    int largest = 0;                   // the largest delta
    bool has_worst = false;            // some pixel differs
    int region_x = 0, region_y = 0;    // the worst region's lower-left pixel (window coordinates)
    int region_w = 0, region_h = 0;    // its size (smaller at the image's top and right edges)
    std::uint64_t region_differing = 0;
    int worst_x = 0, worst_y = 0;      // its pixel of largest delta (the first in row order)
    double share() const;              // differing / pixels, 0 for an empty image
};

/// Compares two renders of the same size channel by channel (R, G and B;
/// alpha is not compared: what a viewer shows is the colour). The worst
/// region is the diff_region_size square (on a grid from the lower-left
/// corner) with the largest sum of the deltas above the tolerance.
ImageDifference compare_images(const Framebuffer& a, const Framebuffer& b, int tolerance);

/// The heat map: pixels within the tolerance show `a` as dim grey; the others
/// a colour from dark red (just above the tolerance) through orange to pale
/// yellow (255 units), on a square-root scale so that small differences
/// show; the worst region is outlined in cyan.
Framebuffer heat_map(const Framebuffer& a, const ImageDifference& d);

// ---- the quantities at one pixel ---------------------------------------------

/// The lighting equation where a pixel's surface lies: for Phong shading the
/// equation the renderer evaluated there; for Gouraud and flat shading the
/// same equation evaluated at the perspective-correct interpolated eye
/// position with the normal GL has there (interpolated and not renormalized
/// under Gouraud, the provoking vertex's under flat), from the vertices'
/// attributes. `valid` is false for a pixel no filled triangle drew, whose
/// report is explain's alone.
struct SurfaceSample {
    bool valid = false;
    const RenderState* state = nullptr;
    ShadeModel shading = ShadeModel::smooth;
    glm::vec3 position{0};       // eye space
    glm::vec3 normal{0};         // as lit (negated for a two-sided back face)
    LightingExplanation lighting;
};

SurfaceSample surface_sample(const Scene& scene, const PixelExplanation& e);

/// What can differ between two pixels, in the order the report looks for the
/// first difference: what drew the pixel and where the surface is, how it is
/// shaded, the lights, the normal, the material, the light model, then the
/// terms of the equation.
enum class DiffQuantity : std::uint8_t {
    coverage,              // one pixel shows geometry, the other the background (or another kind of primitive)
    clear_color,           // both show the background, cleared to different colours
    point,                 // the surface point, eye space (the geometry or the camera)
    shading,               // flat, Gouraud or Phong
    lighting,              // GL_LIGHTING on in one only
    light_enabled,         // GL_LIGHTi enabled in one only (a: 1 where enabled)
    light_position,        // GL_LIGHTi's eye position (a direction when w = 0)
    light_spot_direction,  // its eye-space spot direction
    light_ambient,
    light_diffuse,
    light_specular,
    light_attenuation,     // (k_c, k_l, k_q)
    light_spot,            // (exponent, cutoff)
    face,                  // front or back face (two-sided lighting): 0 front, 1 back
    normal,                // N: (x, y, z, length)
    unlit_color,           // lighting off: the vertex colour
    material_ambient,
    material_diffuse,
    material_specular,
    material_emission,
    material_shininess,
    global_ambient,        // GL_LIGHT_MODEL_AMBIENT
    local_viewer,
    two_side,
    separate_specular,
    specular_model,        // 0: Blinn's N.H (GL's), 1: Phong's R.V (GLIM_REFLECTION)
    term_emission,
    term_global_ambient,   // a_cm * a_cs
    term_ambient,          // light i's ambient term
    term_diffuse,
    term_specular,
    color,                 // only the colour: interpolation, clamping or the tessellation
};

struct PixelDifference {
    DiffQuantity quantity;
    int light = -1;        // GL_LIGHT0 + light for the light_* and term_* quantities of a light
    glm::vec4 a{0}, b{0};  // the values (unused components 0)
};

/// Every quantity that differs between pixel `ea` of scene `sa` and pixel
/// `eb` of scene `sb` (explained by explain_pixel at the same coordinates),
/// in DiffQuantity order, light by light in GL order; the first is the one
/// to look at. Floats are compared with a relative tolerance of 1e-4.
/// Once the pixels' kinds differ (coverage, or lighting on in one only),
/// nothing after them is compared.
std::vector<PixelDifference> compare_pixels(const Scene& sa, const PixelExplanation& ea, const Scene& sb,
                                            const PixelExplanation& eb);

}  // namespace glim::render
