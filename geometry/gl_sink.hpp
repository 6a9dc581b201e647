// The GL entry points that GLU and GLUT geometry calls, as an interface.
// glim's GLU quadrics, GLU matrix helpers and GLUT solids emit through a
// GlSink exactly the calls libGLU 9.0.2 and freeglut 3.4 make (same entry
// point, same precision, same order), so a sink that forwards to the GL state
// machine sees what Mesa sees. The precision of each method is that of the GL
// call it stands for: glNormal3f/glVertex3f/glTexCoord2f take floats,
// glMultMatrixd/glTranslated/glOrtho take doubles, glMultMatrixf floats.
#pragma once

#include <cstdint>

namespace glim {
/// GL's enum type, as <GL/gl.h> declares it (every stage spells GL's enums with it).
using GLenum = std::uint32_t;
}  // namespace glim

namespace glim::geometry {


struct GlSink {
    virtual ~GlSink() = default;

    virtual void begin(GLenum mode) = 0;                      // glBegin
    virtual void end() = 0;                                   // glEnd
    virtual void normal(float x, float y, float z) = 0;       // glNormal3f
    virtual void vertex(float x, float y, float z) = 0;       // glVertex3f
    virtual void tex_coord(float s, float t) {}               // glTexCoord2f
    // Matrices are column-major as in GL.
    virtual void mult_matrix(const double m[16]) = 0;         // glMultMatrixd
    virtual void mult_matrix_f(const float m[16]) = 0;        // glMultMatrixf
    virtual void translate(double x, double y, double z) = 0; // glTranslated
    virtual void ortho(double l, double r, double b, double t, double n, double f) = 0; // glOrtho
};

// Primitive modes the geometry emits (values as in GL/gl.h).
inline constexpr GLenum gl_lines = 0x0001;
inline constexpr GLenum gl_line_loop = 0x0002;
inline constexpr GLenum gl_line_strip = 0x0003;
inline constexpr GLenum gl_triangles = 0x0004;
inline constexpr GLenum gl_triangle_strip = 0x0005;
inline constexpr GLenum gl_triangle_fan = 0x0006;
inline constexpr GLenum gl_quad_strip = 0x0008;

} // namespace glim::geometry
