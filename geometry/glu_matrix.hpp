// GLU's matrix helpers, emitting the same GL matrix calls as libGLU 9.0.2
// with the same arithmetic: gluPerspective multiplies a double matrix,
// gluLookAt builds its rotation in float (glMultMatrixf) and then calls
// glTranslated, gluOrtho2D is glOrtho with near -1 and far 1.
#pragma once

#include "geometry/gl_sink.hpp"

namespace glim::geometry {

/// gluPerspective. Like libGLU it emits nothing (and reports no error) when
/// zFar == zNear, aspect == 0 or sin(fovy/2) == 0.
void glu_perspective(GlSink& gl, double fovy_degrees, double aspect, double z_near, double z_far);

/// gluLookAt. A zero-length view direction or side vector is left
/// unnormalised, as libGLU does.
void glu_look_at(GlSink& gl, double eye_x, double eye_y, double eye_z, double center_x,
                 double center_y, double center_z, double up_x, double up_y, double up_z);

/// gluOrtho2D.
void glu_ortho_2d(GlSink& gl, double left, double right, double bottom, double top);

} // namespace glim::geometry
