// The display-list entry points (GL 1.x section 5.4). gl::GlContext records and executes the
// lists; here glCallLists' names are read from the script's array as GL reads them, list
// execution is charged to the step budget, and an error raised inside a list is reported at
// the call, with where the failing command was compiled.
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "interpreter/builtins.hpp"
#include "gl/gl_constants.hpp"

namespace glim::interp {

namespace {

using namespace thunk;


Value gen_lists(Machine& m, Args a, Call c) {
    at(m, c);
    std::uint32_t first = 0;
    check(m, c, m.gl.gen_lists(a[0].i, first));
    Value v{};
    v.u = first;
    return v;
}
Value new_list(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.new_list(a[0].u, a[1].u)); return {}; }
Value end_list(Machine& m, Args, Call c) { at(m, c); check(m, c, m.gl.end_list()); return {}; }
Value list_base(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.list_base(a[0].u)); return {}; }
Value delete_lists(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.delete_lists(a[0].u, a[1].i)); return {}; }
Value is_list(Machine& m, Args a, Call c) {
    at(m, c);
    bool on = false;
    check(m, c, m.gl.is_list(a[0].u, on));
    return make_int(on ? 1 : 0);
}

/// Runs a glCallList/glCallLists: the lists may execute as many commands as the step budget
/// has left, each counted as a step. Reports the nesting limit (GL skips deeper calls
/// silently) as a warning, and an error from inside a list with where it was compiled.
template <class F>
void run_calls(Machine& m, Call c, F call) {
    const std::uint64_t budget = m.steps < m.max_steps ? m.max_steps - m.steps : 0;
    m.gl.set_list_budget(budget);
    const gl::GlStatus s = call();
    const gl::DisplayLists& lists = m.gl.display_lists();
    m.steps += budget - lists.budget();
    if (lists.budget_exhausted()) m.tick(c.range);  // past the budget: reports it here
    if (lists.nesting_overflowed())
        m.sink.warning(c.range, std::string(c.name) + ": display lists nested deeper than GL_MAX_LIST_NESTING (64); "
                                                      "GL skips the deeper calls, and so does glim",
                       "a list that calls itself repeats only 64 times");
    if (s) return;
    const gl::ListFault& f = lists.fault();
    if (f.list == 0) {
        m.gl_failed(s, c.name, c.range);
        return;
    }
    // Named after the failing command (list_op_name's names are string literals).
    m.gl_failed(s, gl::list_op_name(f.op).data(), c.range,
                "compiled at line " + std::to_string(f.line) + ", column " + std::to_string(f.column) +
                    " into display list " + std::to_string(f.list) + ", run from this " + c.name);
}

Value call_list(Machine& m, Args a, Call c) {
    at(m, c);
    run_calls(m, c, [&] { return m.gl.call_list(a[0].u); });
    return {};
}

/// Bytes per list name of each glCallLists type, or 0 for a type GL does not accept.
int name_bytes(GLenum type) {
    switch (type) {
        case gl::GL_BYTE: case gl::GL_UNSIGNED_BYTE: return 1;
        case gl::GL_SHORT: case gl::GL_UNSIGNED_SHORT: case gl::GL_2_BYTES: return 2;
        case gl::GL_3_BYTES: return 3;
        case gl::GL_INT: case gl::GL_UNSIGNED_INT: case gl::GL_FLOAT: case gl::GL_4_BYTES: return 4;
        default: return 0;
    }
}

/// The list name GL reads from bytes b[0..] as `type` (GL 1.x table 5.1): integers in
/// the machine's byte order, GL_n_BYTES most significant byte first, floats truncated.
/// False for a float glim refuses (NaN, infinity).
bool name_of(GLenum type, const std::uint8_t* b, std::int32_t& id) {
    // Only the bytes of the type are read: the last name may end the buffer.
    const auto le16 = [b] { return b[0] | std::uint32_t{b[1]} << 8; };
    const auto le32 = [b, le16] { return le16() | std::uint32_t{b[2]} << 16 | std::uint32_t{b[3]} << 24; };
    switch (type) {
        case gl::GL_BYTE: id = static_cast<std::int8_t>(b[0]); return true;
        case gl::GL_UNSIGNED_BYTE: id = b[0]; return true;
        case gl::GL_SHORT: id = static_cast<std::int16_t>(le16()); return true;
        case gl::GL_UNSIGNED_SHORT: id = static_cast<std::int32_t>(le16()); return true;
        case gl::GL_INT: case gl::GL_UNSIGNED_INT: id = static_cast<std::int32_t>(le32()); return true;
        case gl::GL_2_BYTES: id = static_cast<std::int32_t>(b[0] << 8 | b[1]); return true;
        case gl::GL_3_BYTES: id = static_cast<std::int32_t>(b[0] << 16 | b[1] << 8 | b[2]); return true;
        case gl::GL_4_BYTES:
            id = static_cast<std::int32_t>(std::uint32_t{b[0]} << 24 | std::uint32_t{b[1]} << 16 | b[2] << 8 | b[3]);
            return true;
        case gl::GL_FLOAT: {
            const float f = std::bit_cast<float>(le32());
            if (!std::isfinite(f)) return false;
            // C's conversion; out of range, the x86 conversion's answer (INT_MIN) rather than UB.
            id = f > -2147483649.0f && f < 2147483648.0f ? static_cast<std::int32_t>(f) : INT32_MIN;
            return true;
        }
        default: return false;
    }
}

/// Reads glCallLists' n names of `type` from argument 2, whatever its element type: C passes
/// the array's bytes, so they are read as its object representation, as GL reads them.
bool read_names(Machine& m, Call c, Ptr p, int n, GLenum type, std::vector<std::int32_t>& ids) {
    const std::vector<std::uint8_t> raw = read_bytes(m, c, 2, p, static_cast<std::uint64_t>(n) * name_bytes(type),
                                                   std::to_string(n) + " names");
    ids.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        if (!name_of(type, &raw[static_cast<std::size_t>(i) * name_bytes(type)], ids[i])) {
            m.gl_failed(gl::GlStatus{gl::GlError::invalid_value, "glim rejects NaN and infinite values in GL calls"},
                        c.name, c.range);
            return false;
        }
    return true;
}

Value call_lists(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = a[0].i;
    const GLenum type = a[1].u;
    std::vector<std::int32_t> ids;
    // An invalid type or count reads nothing; the error comes when the call executes.
    if (n > 0 && name_bytes(type) > 0 && !read_names(m, c, a[2].p, n, type, ids)) return {};
    run_calls(m, c, [&] { return m.gl.call_lists(n, type, ids); });
    return {};
}

const BuiltinInfo table[] = {
    {"glGenLists", 'u', "i", &gen_lists},
    {"glNewList", 'v', "ue", &new_list},
    {"glEndList", 'v', "", &end_list},
    {"glCallList", 'v', "u", &call_list},
    {"glCallLists", 'v', "ieV", &call_lists},
    {"glListBase", 'v', "u", &list_base},
    {"glDeleteLists", 'v', "ui", &delete_lists},
    {"glIsList", 'b', "u", &is_list},
};

}  // namespace

std::span<const BuiltinInfo> gl_list_builtins() { return table; }

}  // namespace glim::interp
