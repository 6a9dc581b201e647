// GlContext's display-list commands (GL 1.x section 5.4), over gl::DisplayLists. glGenLists,
// glDeleteLists and glIsList execute at once, as GL lists them; glCallList, glCallLists and
// glListBase are compiled like any other command. Errors follow Mesa's order of checks.
#include <cmath>
#include <limits>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

constexpr std::string_view in_begin_end = "not allowed between glBegin and glEnd";

bool is_call_lists_type(GLenum type) {
    return type == GL_BYTE || type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_UNSIGNED_SHORT ||
           type == GL_INT || type == GL_UNSIGNED_INT || type == GL_FLOAT || type == GL_2_BYTES ||
           type == GL_3_BYTES || type == GL_4_BYTES;
}

}  // namespace

GlStatus GlContext::gen_lists(int range, std::uint32_t& first) {
    first = 0;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    return lists_.gen_lists(range, first);
}

GlStatus GlContext::new_list(std::uint32_t name, GLenum mode) {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    return lists_.new_list(name, mode);
}

GlStatus GlContext::end_list() {
    // Mesa ends the list even then, after raising the error.
    const bool executed_begin = inside_begin_end() && lists_.execute_while_compiling();
    GlStatus s = lists_.end_list();
    if (s && executed_begin) return fail(GlError::invalid_operation, "glEndList between glBegin and glEnd");
    return s;
}

GlStatus GlContext::delete_lists(std::uint32_t first, int range) {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    return lists_.delete_lists(first, range);
}

GlStatus GlContext::is_list(std::uint32_t name, bool& out) const {
    out = false;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    out = lists_.is_list(name);
    return gl_ok;
}

GlStatus GlContext::list_base(std::uint32_t base) {
    if (GlStatus s; compiled_only(s, ListOp::list_base, base)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    lists_.set_base(base);
    return gl_ok;
}

GlStatus GlContext::call_list(std::uint32_t name) {
    if (GlStatus s; compiled_only(s, ListOp::call_list, name)) return s;
    const bool top_level = lists_.depth() == 0;
    // Called by the program (or compiled and executed), list 0 is an error; from
    // inside a list Mesa skips it silently.
    if (name == 0) return top_level ? fail(GlError::invalid_value, "display list 0 is not a list name") : gl_ok;
    if (top_level) lists_.begin_top_level_call();
    const std::uint32_t line = line_, column = column_;
    GlStatus s = lists_.execute(*this, name);
    if (top_level) set_source_position(line, column);
    return s;
}

GlStatus GlContext::call_lists(int n, GLenum type, std::span<const std::int32_t> ids) {
    if (GlStatus s; compiled_only(s, ListOp::call_lists, n, type, ids)) return s;
    if (!is_call_lists_type(type))
        return fail(GlError::invalid_enum, "glCallLists takes GL_BYTE ... GL_FLOAT, GL_2_BYTES, GL_3_BYTES or GL_4_BYTES");
    if (n < 0) return fail(GlError::invalid_value, "glCallLists takes a count >= 0");
    const bool top_level = lists_.depth() == 0;
    if (top_level) lists_.begin_top_level_call();
    const std::uint32_t line = line_, column = column_;
    // The base is read once: a glListBase inside a called list affects the next glCallLists.
    const std::uint32_t base = lists_.base();
    GlStatus first = gl_ok;
    for (std::int32_t id : ids) {
        GlStatus s = lists_.execute(*this, base + static_cast<std::uint32_t>(id));
        if (!s && first) first = s;
        if (lists_.budget_exhausted()) break;
    }
    if (top_level) set_source_position(line, column);
    return first;
}

GlStatus GlContext::hint(GLenum target, GLenum mode) {
    if (GlStatus s; compiled_only(s, ListOp::hint, target, mode)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
        return fail(GlError::invalid_enum, "mode must be GL_FASTEST, GL_NICEST or GL_DONT_CARE");
    return gl_ok;
}

GlStatus GlContext::begin_vertex_array_draw() {
    if (GlStatus s; compiled_only(s, ListOp::vertex_array_draw_begin)) return s;
    vertex_array_normal_ = current_normal_;
    return gl_ok;
}

GlStatus GlContext::end_vertex_array_draw() {
    if (GlStatus s; compiled_only(s, ListOp::vertex_array_draw_end)) return s;
    ListQuiet quiet(lists_);
    return normal(vertex_array_normal_.x, vertex_array_normal_.y, vertex_array_normal_.z);
}

}  // namespace glim::gl
