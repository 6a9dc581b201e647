// An analytic reference image: a lit sphere ray-cast in double precision with
// exact normals, evaluated with the GL 1.x lighting equation. glim's renders
// of gluSphere converge to it as the tessellation grows; the rate and the gap
// between flat, Gouraud and Phong show what each shading model costs in error.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glim::tools {

/// The scene both the reference and the glim script draw. Eye space: the eye
/// at the origin looking down -z, a symmetric frustum, one directional light.
struct SphereScene {
    int width = 256, height = 256;
    double frustum_half = 0.3, near = 1, far = 10;  // glFrustum(-h, h, -h, h, near, far)
    double center_z = -4, radius = 1;
    double light_dir[3] = {1, 1, 1};  // GL_POSITION w = 0, identity modelview
    double mat_ambient[3] = {0.2, 0.2, 0.2};
    double mat_diffuse[3] = {0.8, 0.3, 0.2};
    double mat_specular[3] = {0.6, 0.6, 0.6};
    double shininess = 30;
    double global_ambient[3] = {0.2, 0.2, 0.2};
};

/// RGBA8, top row first (as a PNG), alpha 0 where the ray misses.
struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

/// The exact image: per pixel centre, a ray from the eye, the nearest hit, and
/// the lighting equation with the true normal, rounded to 8 bits.
Image render_sphere_reference(const SphereScene& s);

/// The C-compatible glim script that draws the same scene with
/// gluSphere(q, radius, slices, stacks) under glShadeModel(shade_model).
std::string sphere_script(const SphereScene& s, int slices, int stacks, const std::string& shade_model);

struct ImageError {
    double mean = 0;  // mean absolute RGB channel difference over pixels both images cover, 0-255
    int max = 0;      // largest channel difference there
    std::uint64_t compared = 0;       // pixels both cover
    std::uint64_t coverage_diff = 0;  // pixels exactly one covers
};

/// Compares RGB where both images cover (alpha != 0).
ImageError compare_to_reference(const Image& reference, const Image& render);

}  // namespace glim::tools
