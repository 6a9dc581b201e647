// glClipPlane and glGetClipPlane (GL 1.x section 2.11): gl::GlContext stores the plane
// in eye space; the renderer clips triangles, lines and points by it.
#include "interpreter/builtins.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

Value clip_plane(Machine& m, Args a, Call c) {
    at(m, c);
    double eq[4];
    read_doubles(m, c, 1, a[1].p, 4, eq);
    if (!check_finite(m, c, eq, 4)) return {};
    check(m, c, m.gl.clip_plane(a[0].u, eq));
    return {};
}

Value get_clip_plane(Machine& m, Args a, Call c) {
    at(m, c);
    double eq[4];
    const gl::GlStatus s = m.gl.get_clip_plane(a[0].u, eq);
    if (!s) {
        check(m, c, s);
        return {};
    }
    check_room(c, 1, a[1].p, 4);
    for (int i = 0; i < 4; ++i) {
        Value v{};
        v.d = eq[i];
        m.mem[a[1].p.addr + i] = {v, true};
    }
    return {};
}

const BuiltinInfo table[] = {
    {"glClipPlane", 'v', "eD", &clip_plane},
    {"glGetClipPlane", 'v', "eW", &get_clip_plane},
};

}  // namespace

std::span<const BuiltinInfo> gl_clip_builtins() { return table; }

}  // namespace glim::interp
