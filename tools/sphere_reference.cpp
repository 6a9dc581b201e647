#include "tools/sphere_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace glim::tools {

namespace {

struct D3 {
    double x, y, z;
};
D3 operator+(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
D3 operator-(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 operator*(D3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 normalized(D3 a) {
    double l = std::sqrt(dot(a, a));
    return l > 0 ? a * (1 / l) : a;
}

std::uint8_t to_unorm8(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

}  // namespace

Image render_sphere_reference(const SphereScene& s) {
    Image img;
    img.width = s.width;
    img.height = s.height;
    img.rgba.assign(static_cast<std::size_t>(s.width) * s.height * 4, 0);
    const D3 center{0, 0, s.center_z};
    const D3 l = normalized({s.light_dir[0], s.light_dir[1], s.light_dir[2]});
    // Infinite viewer (GL's default): h = normalize(L + (0, 0, 1)).
    const D3 h = normalized(l + D3{0, 0, 1});
    for (int row = 0; row < s.height; ++row) {
        // PNG row 0 is the top; window y counts from the bottom.
        double wy = (s.height - 1 - row) + 0.5;
        for (int col = 0; col < s.width; ++col) {
            double wx = col + 0.5;
            // The pixel centre on the near plane, then the ray from the eye through it.
            D3 dir{-s.frustum_half + 2 * s.frustum_half * wx / s.width,
                   -s.frustum_half + 2 * s.frustum_half * wy / s.height, -s.near};
            dir = normalized(dir);
            // |t dir - c|^2 = r^2  ->  t^2 - 2 t (dir.c) + |c|^2 - r^2 = 0
            double b = dot(dir, center);
            double disc = b * b - (dot(center, center) - s.radius * s.radius);
            if (disc < 0) continue;
            double t = b - std::sqrt(disc);
            D3 p = dir * t;
            if (-p.z < s.near || -p.z > s.far) continue;
            D3 n = normalized(p - center);
            double ndotl = std::max(dot(n, l), 0.0);
            double ndoth = std::max(dot(n, h), 0.0);
            double spec = ndotl > 0 ? std::pow(ndoth, s.shininess) : 0.0;
            std::uint8_t* px = &img.rgba[(static_cast<std::size_t>(row) * s.width + col) * 4];
            for (int c = 0; c < 3; ++c) {
                double v = s.mat_ambient[c] * s.global_ambient[c] + ndotl * s.mat_diffuse[c] + spec * s.mat_specular[c];
                px[c] = to_unorm8(v);
            }
            px[3] = 255;
        }
    }
    return img;
}

namespace {
// A C floating literal: "%.9g" is exact for float, and a '.' keeps it from
// reading as an integer ("1f" is not C).
std::string c_float(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    std::string t = buf;
    if (t.find_first_of(".e") == std::string::npos) t += ".0";
    return t;
}
}  // namespace

std::string sphere_script(const SphereScene& s, int slices, int stacks, const std::string& shade_model) {
    std::ostringstream o;
    auto f = [](double v) { return c_float(v) + "f"; };
    auto d = [](double v) { return c_float(v); };
    auto vec = [&](const double* v) { return "{" + f(v[0]) + ", " + f(v[1]) + ", " + f(v[2]) + ", 1.0f}"; };
    o << "// Generated: the analytic sphere scene, tessellated " << slices << "x" << stacks << ".\n"
      << "void display(void) {\n"
      << "    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);\n"
      << "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n"
      << "    glMatrixMode(GL_PROJECTION);\n"
      << "    glLoadIdentity();\n"
      << "    glFrustum(" << d(-s.frustum_half) << ", " << d(s.frustum_half) << ", " << d(-s.frustum_half) << ", "
      << d(s.frustum_half) << ", " << d(s.near) << ", " << d(s.far) << ");\n"
      << "    glMatrixMode(GL_MODELVIEW);\n"
      << "    glLoadIdentity();\n"
      << "    GLfloat light[] = {" << f(s.light_dir[0]) << ", " << f(s.light_dir[1]) << ", " << f(s.light_dir[2]) << ", 0.0f};\n"
      << "    glLightfv(GL_LIGHT0, GL_POSITION, light);\n"
      << "    GLfloat global_ambient[] = " << vec(s.global_ambient) << ";\n"
      << "    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);\n"
      << "    GLfloat ambient[] = " << vec(s.mat_ambient) << ";\n"
      << "    GLfloat diffuse[] = " << vec(s.mat_diffuse) << ";\n"
      << "    GLfloat specular[] = " << vec(s.mat_specular) << ";\n"
      << "    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);\n"
      << "    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);\n"
      << "    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);\n"
      << "    glMaterialf(GL_FRONT, GL_SHININESS, " << f(s.shininess) << ");\n"
      << "    glEnable(GL_LIGHTING);\n"
      << "    glEnable(GL_LIGHT0);\n"
      << "    glEnable(GL_DEPTH_TEST);\n"
      << "    glShadeModel(" << shade_model << ");\n"
      << "    glTranslatef(0.0f, 0.0f, " << f(s.center_z) << ");\n"
      << "    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);  // poles up and down, as a globe\n"
      << "    GLUquadric *q = gluNewQuadric();\n"
      << "    gluSphere(q, " << d(s.radius) << ", " << slices << ", " << stacks << ");\n"
      << "    gluDeleteQuadric(q);\n"
      << "}\n";
    return o.str();
}

ImageError compare_to_reference(const Image& reference, const Image& render) {
    ImageError e;
    if (reference.width != render.width || reference.height != render.height) {
        e.coverage_diff = static_cast<std::uint64_t>(std::max(reference.width * reference.height, render.width * render.height));
        return e;
    }
    double sum = 0;
    std::size_t n = static_cast<std::size_t>(reference.width) * reference.height;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* a = &reference.rgba[i * 4];
        const std::uint8_t* b = &render.rgba[i * 4];
        bool ca = a[3] != 0, cb = b[3] != 0;
        if (ca != cb) {
            ++e.coverage_diff;
            continue;
        }
        if (!ca) continue;
        ++e.compared;
        for (int c = 0; c < 3; ++c) {
            int d = std::abs(int(a[c]) - int(b[c]));
            sum += d;
            e.max = std::max(e.max, d);
        }
    }
    e.mean = e.compared ? sum / (3.0 * e.compared) : 0;
    return e;
}

}  // namespace glim::tools
