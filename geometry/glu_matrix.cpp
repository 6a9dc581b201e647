// libGLU's project.c arithmetic, reproduced operation by operation (see
// glu_matrix.hpp); compiled with -ffp-contract=off like the quadrics.
#include "geometry/glu_matrix.hpp"

#include <array>
#include <cmath>

namespace glim::geometry {
namespace {

constexpr double pi = 3.14159265358979323846;

using Vec3f = std::array<float, 3>;

// Normalises in float; the length is a correctly rounded float square root.
void normalize_f(Vec3f& v)
{
    const float r = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (r == 0.0f) return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}

Vec3f cross_f(const Vec3f& a, const Vec3f& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

} // namespace

void glu_perspective(GlSink& gl, double fovy_degrees, double aspect, double z_near, double z_far)
{
    const double radians = fovy_degrees / 2 * pi / 180;
    const double delta_z = z_far - z_near;
    const double sine = std::sin(radians);
    if (delta_z == 0 || sine == 0 || aspect == 0) return;
    const double cotangent = std::cos(radians) / sine;

    // clip_from_eye, column-major.
    double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(z_far + z_near) / delta_z;
    m[11] = -1;
    m[14] = -2 * z_near * z_far / delta_z;
    m[15] = 0;
    gl.mult_matrix(m);
}

void glu_look_at(GlSink& gl, double eye_x, double eye_y, double eye_z, double center_x,
                 double center_y, double center_z, double up_x, double up_y, double up_z)
{
    // The differences are taken in double and stored in float.
    Vec3f forward = {static_cast<float>(center_x - eye_x), static_cast<float>(center_y - eye_y),
                     static_cast<float>(center_z - eye_z)};
    Vec3f up = {static_cast<float>(up_x), static_cast<float>(up_y), static_cast<float>(up_z)};
    normalize_f(forward);
    Vec3f side = cross_f(forward, up);
    normalize_f(side);
    up = cross_f(side, forward);

    // The rows of the rotation are side, up and -forward (column-major storage).
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (int k = 0; k < 3; ++k) {
        m[4 * k + 0] = side[k];
        m[4 * k + 1] = up[k];
        m[4 * k + 2] = -forward[k];
    }
    gl.mult_matrix_f(m);
    gl.translate(-eye_x, -eye_y, -eye_z);
}

void glu_ortho_2d(GlSink& gl, double left, double right, double bottom, double top)
{
    gl.ortho(left, right, bottom, top, -1, 1);
}

} // namespace glim::geometry
