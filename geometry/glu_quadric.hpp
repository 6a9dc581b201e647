// GLU quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk) emitting the
// same GL calls as the SGI reference GLU that Debian ships (libGLU 9.0.2):
// same primitives, vertex order, normals, texture coordinates and the same
// float/double arithmetic, so every emitted value is bit-identical
// (tests/glu_test.cpp compares against libGLU itself).
#pragma once

#include <cstdint>

#include "geometry/gl_sink.hpp"
#include "geometry/glu_enums.hpp"

namespace glim::geometry {

/// A GLUquadric's state, with gluNewQuadric's defaults.
struct QuadricState {
    GLenum normals = glu_smooth;      // GLU_NONE, GLU_FLAT, GLU_SMOOTH
    GLenum orientation = glu_outside; // GLU_OUTSIDE, GLU_INSIDE
    bool texture = false;             // gluQuadricTexture
    GLenum draw_style = glu_fill;     // GLU_FILL (others: see GluStatus)
};

/// What a GLU call did. libGLU reports invalid_enum / invalid_value through
/// the quadric's GLU_ERROR callback and then draws nothing (or leaves the
/// state unchanged); glim returns the same code instead.
enum class GluStatus : std::uint32_t {
    ok = 0,
    invalid_enum = glu_invalid_enum,
    invalid_value = glu_invalid_value,
    // A valid call with draw style GLU_POINT, GLU_LINE or GLU_SILHOUETTE:
    // glim does not draw points or lines, so nothing was emitted.
    unsupported_draw_style = 1,
};

// gluQuadricNormals / gluQuadricOrientation / gluQuadricDrawStyle: an unknown
// value leaves the state unchanged and returns invalid_enum, as libGLU.
GluStatus glu_quadric_normals(QuadricState& q, GLenum normals);
GluStatus glu_quadric_orientation(QuadricState& q, GLenum orientation);
GluStatus glu_quadric_draw_style(QuadricState& q, GLenum draw_style);

/// gluSphere: centred at the origin, poles on the z axis. slices and stacks
/// above 239 are clamped as libGLU does.
GluStatus glu_sphere(GlSink& gl, const QuadricState& q, double radius, int slices, int stacks);

/// gluCylinder: along +z from z = 0 (base_radius) to z = height (top_radius).
GluStatus glu_cylinder(GlSink& gl, const QuadricState& q, double base_radius, double top_radius,
                       double height, int slices, int stacks);

/// gluDisk: in the z = 0 plane.
GluStatus glu_disk(GlSink& gl, const QuadricState& q, double inner_radius, double outer_radius,
                   int slices, int loops);

/// gluPartialDisk: angles in degrees, clockwise from +y as in GLU.
GluStatus glu_partial_disk(GlSink& gl, const QuadricState& q, double inner_radius,
                           double outer_radius, int slices, int loops, double start_angle,
                           double sweep_angle);

} // namespace glim::geometry
