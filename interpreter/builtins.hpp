// The builtin functions and constants (math.h, printf, GL, GLU, GLUT): their
// signatures, which the resolver checks calls against, and the thunks that run them.
#pragma once

#include <algorithm>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "interpreter/nodes.hpp"

namespace glim::interp {

/// A builtin's signature is one character per parameter:
///   f float   d double   i int   u unsigned (GLuint, GLbitfield)   e GLenum   b GLboolean/GLubyte
///   F const GLfloat *   D const GLdouble *   I const GLint *   B const GLubyte *
///   V const GLvoid * (any array; its element kind is in BuiltinCall::arg_kinds)
///   G GLfloat * (written)   H GLint * (written)   K GLboolean * (written)   W GLdouble * (written)
///   l long   z size_t (unsigned long)   q GLUquadric *   v char **argv (of main)
///   s const char *: a string (a literal, a char array or a pointer to char)
///   c char * (written: a char array or pointer, not a literal)
///   P void * (written: any array or pointer)   T time_t * that must be NULL   A va_list
///   S a stdio stream: the names stdout or stderr   n char ** that must be NULL (strtol's endptr)
///   a GLUT callback, which may also be NULL (see builtin_callback_type):
///     0 void(void)   1 void(int)   2 void(int, int)   3 void(unsigned char, int, int)
///     4 void(int, int, int, int)   5 void(int, int, int)   6 void(GLenum) (GLU's error callback)
///   . any number of further arguments (printf; the parameter before it is the format)
/// The return type is one of v (void) i l z u e b f d q, or C (char *: into an argument).
struct BuiltinInfo {
    const char* name;
    char ret;
    const char* params;
    BuiltinFn fn;
};

/// The C function type a callback parameter character stands for, which the resolver
/// checks the passed function against.
struct CallbackType {
    std::span<const ScalarKind> params;
    const char* params_spelling;  // "int, int" or "void"
};
/// Null when `c` is not a callback character.
const CallbackType* builtin_callback_type(char c);

const BuiltinInfo* find_builtin(std::string_view name);
/// Every builtin, for "did you mean".
std::span<const BuiltinInfo* const> all_builtins();

std::span<const BuiltinInfo> math_builtins();
std::span<const BuiltinInfo> printf_builtins();
std::span<const BuiltinInfo> gl_builtins();
std::span<const BuiltinInfo> gl_list_builtins();  // builtins_gl_lists.cpp (display lists)
std::span<const BuiltinInfo> gl_attrib_builtins();  // builtins_gl_attrib.cpp (glPushAttrib)
std::span<const BuiltinInfo> gl_fragment_builtins();  // builtins_gl_fragment.cpp (blending, fog, stencil, ...)
std::span<const BuiltinInfo> gl_array_builtins();  // builtins_gl_arrays.cpp (vertex arrays)
std::span<const BuiltinInfo> gl_eval_builtins();  // builtins_gl_eval.cpp (evaluators)
std::span<const BuiltinInfo> gl_clip_builtins();  // builtins_gl_clip.cpp (glClipPlane)
std::span<const BuiltinInfo> gl_texture_builtins();  // builtins_gl_texture.cpp (texturing, GLU mipmaps)
std::span<const BuiltinInfo> glu_glut_builtins();
std::span<const BuiltinInfo> glim_builtins();  // builtins_glim.cpp (glTF engineer)
std::span<const BuiltinInfo> string_builtins();  // builtins_string.cpp (string.h, ctype.h, sprintf)

/// A named constant: GL/GLU/GLUT/GLIM enums (type int, or unsigned above INT_MAX) and M_PI & co.
struct ConstantInfo {
    Value value;
    ScalarKind kind;
};
std::optional<ConstantInfo> find_constant(std::string_view name);
std::span<const std::string_view> all_constant_names();

/// The builtin's C prototype for messages: "void glVertex3f(GLfloat, GLfloat, GLfloat)".
std::string builtin_prototype(const BuiltinInfo& b);
/// A parameter character as a C type name ("const GLfloat *").
const char* builtin_param_type(char c);

// Helpers for the thunks. Each checks the array argument `arg` of `call` holds at
// least n written elements and copies them out; errors point at the argument.
void read_floats(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, float* out);
void read_doubles(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, double* out);
void read_ints(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, std::int32_t* out);
void read_ubytes(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, std::uint8_t* out);
/// The characters of the string at `p` up to its NUL: each cell must be written, and the NUL
/// must lie inside the object (else the C program would read past it). Errors point at
/// argument `arg` of `call`.
std::string read_c_string(Machine& m, const BuiltinCall& call, std::size_t arg, Ptr p);
/// The text of a printf-family call whose format (a string literal) is argument `format`.
std::string format_text(Machine& m, const Value* args, const BuiltinCall& call, std::size_t format);
/// The text of a vprintf-family call: the format (any string) is argument `format`, the
/// va_list argument `list`; the conversions are checked against the variable arguments.
std::string format_va_list(Machine& m, const Value* args, const BuiltinCall& call, std::size_t format, std::size_t list);
/// A cell's object representation as a scalar of kind k (little-endian, as on the
/// machines glim runs on): what C's bytes of the object hold.
std::uint64_t cell_object_bits(const Cell& cell, ScalarKind k);
/// The first `bytes` bytes of the object representation of array argument `arg` (a
/// `const GLvoid *`, 'V', whatever its element type: C passes the array's bytes), as GL reads
/// pixel and name data; an error at the argument if it is shorter or not written.
/// `what` names what the bytes hold in that message ("3 names"), if not empty.
std::vector<std::uint8_t> read_bytes(Machine& m, const BuiltinCall& call, int arg, Ptr p, std::uint64_t bytes,
                                     const std::string& what = {});
/// Stores `bytes` into array argument `arg` as its object representation (GL writing pixels).
void write_bytes(Machine& m, const BuiltinCall& call, int arg, Ptr p, std::span<const std::uint8_t> bytes);
/// Checks an output array argument has room for n elements.
void check_room(const BuiltinCall& call, int arg, Ptr p, int n);
/// GL accepts NaN and infinity, but glim rejects them at the call (they would poison
/// every pixel downstream), as gl::GlContext does for the float entry points: a
/// GL_INVALID_VALUE, reported like any GL error. False when the call must be skipped.
bool check_finite(Machine& m, const BuiltinCall& call, const double* v, int n);

/// What the files of builtin thunks share: their argument and call types,
/// and how a GL entry point tells the context where it is called and reports
/// the GL error it raises there.
namespace thunk {
using Args = const Value*;
using Call = const BuiltinCall&;
inline void at(Machine& m, Call c) { m.set_call_position(c.loc); }
inline void check(Machine& m, Call c, const gl::GlStatus& s) {
    if (!s) m.gl_failed(s, c.name, c.range);
}
// GL 1.x (table 2.9) maps signed integer colour components linearly onto [-1, 1]:
// c -> (2c + 1) / (2^32 - 1). The arithmetic is Mesa's INT_TO_FLOAT, so values match it.
inline float int_to_float(std::int32_t i) {
    const float t = 2.0f * static_cast<float>(i) + 1.0f;
    return static_cast<float>(static_cast<double>(t) * (1.0 / 4294967294.0));
}
// glLight, glMaterial, glTexParameter, glTexEnv and glTexGen share one shape:
// (which light, face or target; parameter; values). Only the setter and how many
// values the parameter takes differ; the integer vector forms differ in which
// parameters are colours and stay with their calls.
using ParamSetter = gl::GlStatus (gl::GlContext::*)(GLenum, GLenum, const float*, int);
template <ParamSetter set>
Value param_f(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, (m.gl.*set)(a[0].u, a[1].u, &a[2].f, 1));
    return {};
}
template <ParamSetter set>
Value param_i(Machine& m, Args a, Call c) {
    at(m, c);
    const float v = static_cast<float>(a[2].i);
    check(m, c, (m.gl.*set)(a[0].u, a[1].u, &v, 1));
    return {};
}
/// The vector form: reads as many floats as GL's table says (one for a name GL does not
/// know, which the context then rejects with GL_INVALID_ENUM).
template <ParamSetter set, int (*value_count)(GLenum)>
Value param_fv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = std::max(1, value_count(a[1].u));
    float v[4];
    read_floats(m, c, 2, a[2].p, n, v);
    check(m, c, (m.gl.*set)(a[0].u, a[1].u, v, n));
    return {};
}
}  // namespace thunk

}  // namespace glim::interp
