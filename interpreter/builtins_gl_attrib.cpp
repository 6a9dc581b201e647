// glPushAttrib/glPopAttrib and the client variants: they forward to gl::GlContext,
// which saves and restores the attribute groups.
#include "interpreter/builtins.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

inline void run(Machine& m, Call c, const gl::GlStatus& s) {
    if (!s) m.gl_failed(s, c.name, c.range);
}

Value push_attrib(Machine& m, Args a, Call c) { m.set_call_position(c.loc); run(m, c, m.gl.push_attrib(a[0].u)); return {}; }
Value pop_attrib(Machine& m, Args, Call c) { m.set_call_position(c.loc); run(m, c, m.gl.pop_attrib()); return {}; }
Value push_client_attrib(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    run(m, c, m.gl.push_client_attrib(a[0].u));
    return {};
}
Value pop_client_attrib(Machine& m, Args, Call c) { m.set_call_position(c.loc); run(m, c, m.gl.pop_client_attrib()); return {}; }

const BuiltinInfo table[] = {
    {"glPushAttrib", 'v', "u", &push_attrib},
    {"glPopAttrib", 'v', "", &pop_attrib},
    {"glPushClientAttrib", 'v', "u", &push_client_attrib},
    {"glPopClientAttrib", 'v', "", &pop_client_attrib},
};

}  // namespace

std::span<const BuiltinInfo> gl_attrib_builtins() { return table; }

}  // namespace glim::interp
