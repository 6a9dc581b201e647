// GLU constants, named in lower case so they never clash with the macros of
// <GL/glu.h>; the values are those of GL/glu.h (the GLU
// tests check them against the real header).
#pragma once

#include "geometry/gl_sink.hpp"

namespace glim::geometry {

// gluQuadricNormals
inline constexpr GLenum glu_smooth = 100000;
inline constexpr GLenum glu_flat = 100001;
inline constexpr GLenum glu_none = 100002;

// gluQuadricDrawStyle
inline constexpr GLenum glu_point = 100010;
inline constexpr GLenum glu_line = 100011;
inline constexpr GLenum glu_fill = 100012;
inline constexpr GLenum glu_silhouette = 100013;

// gluQuadricOrientation
inline constexpr GLenum glu_outside = 100020;
inline constexpr GLenum glu_inside = 100021;

// Errors (what a GLU_ERROR callback of gluQuadricCallback receives).
inline constexpr GLenum glu_invalid_enum = 100900;
inline constexpr GLenum glu_invalid_value = 100901;
inline constexpr GLenum glu_out_of_memory = 100902;
inline constexpr GLenum glu_invalid_operation = 100904;
inline constexpr GLenum glu_error = 100103;

inline constexpr GLenum glu_false = 0;
inline constexpr GLenum glu_true = 1;

} // namespace glim::geometry
