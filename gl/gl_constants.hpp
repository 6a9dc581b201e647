// Every GL, GLU, GLUT and GLIM enum as a C++ constant, e.g. gl::GL_LIGHTING.
// Generated from the X-macro lists, so the interpreter's name table and the
// C++ code share one source of values. Never include <GL/gl.h> in the same TU.
#pragma once

#include <cstdint>

namespace glim::gl {

#define GLIM_ENUM(name, value) inline constexpr std::uint32_t name = value;
#include "gl/gl_enum_list.def"
#include "gl/glim_enum_list.def"
#undef GLIM_ENUM

}  // namespace glim::gl
