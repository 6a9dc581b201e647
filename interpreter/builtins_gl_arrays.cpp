// The vertex array entry points (GL 1.1 section 2.8). A pointer argument is kept by
// gl::GlContext as a gl::ArrayRef to the script's object; the draws read it through
// the machine's checked memory (client_memory.hpp), which reports a read past the
// object, of a never-written cell or of a returned function's local at the draw.
#include <vector>

#include "interpreter/builtins.hpp"
#include "interpreter/client_memory.hpp"
#include "gl/gl_constants.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

/// Points the machine's memory reader at the current call, for its messages.
MachineMemory& memory_for(Machine& m, Call c) {
    m.client_memory->set_call(&c);
    return *m.client_memory;
}

gl::ArrayRef ref_of(Machine& m, Call c, int arg, Ptr p) {
    return m.client_memory->make_ref(p, c.arg_kinds[static_cast<std::size_t>(arg)], c.loc);
}

Value enable_client_state(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.enable_client_state(a[0].u, true)); return {}; }
Value disable_client_state(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.enable_client_state(a[0].u, false)); return {}; }

template <GLenum array>
Value sized_pointer(Machine& m, Args a, Call c) {  // (size, type, stride, pointer)
    at(m, c);
    check(m, c, m.gl.array_pointer(array, a[0].i, a[1].u, a[2].i, ref_of(m, c, 3, a[3].p)));
    return {};
}
Value normal_pointer(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.array_pointer(gl::GL_NORMAL_ARRAY, 3, a[0].u, a[1].i, ref_of(m, c, 2, a[2].p)));
    return {};
}
Value index_pointer(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.array_pointer(gl::GL_INDEX_ARRAY, 1, a[0].u, a[1].i, ref_of(m, c, 2, a[2].p)));
    return {};
}
Value edge_flag_pointer(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.array_pointer(gl::GL_EDGE_FLAG_ARRAY, 1, gl::GL_UNSIGNED_BYTE, a[0].i, ref_of(m, c, 1, a[1].p)));
    return {};
}
Value interleaved_arrays(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.interleaved_arrays(a[0].u, a[1].i, ref_of(m, c, 2, a[2].p)));
    return {};
}

Value array_element(Machine& m, Args a, Call c) {
    at(m, c);
    memory_for(m, c);
    check(m, c, m.gl.array_element(a[0].i));
    return {};
}

Value draw_arrays(Machine& m, Args a, Call c) {
    at(m, c);
    if (a[2].i > 0) m.charge(static_cast<std::uint64_t>(a[2].i), c.range);  // a step per 16 elements
    memory_for(m, c);
    check(m, c, m.gl.draw_arrays(a[0].u, a[1].i, a[2].i));
    return {};
}

/// glDrawElements reads its `count` indices of `type` from argument 4 by their bytes,
/// whatever the array's element type, as C passes them.
Value draw_elements(Machine& m, Args a, Call c) {
    at(m, c);
    const int count = a[1].i;
    const GLenum type = a[2].u;
    std::vector<std::uint32_t> indices;
    if (count > 0 && gl::GlContext::is_index_type(type)) {
        MachineMemory& mem = memory_for(m, c);
        const gl::ArrayRef ref = ref_of(m, c, 3, a[3].p);
        const int size = gl::gl_type_bytes(type);
        const gl::ArrayUse use{type, static_cast<std::uint32_t>(count - 1)};
        if (ref.null()) throw_error(c.args[3]->range, "glDrawElements reads its indices through a NULL pointer");
        if (std::uint64_t{static_cast<std::uint32_t>(count)} * size > ref.bytes())
            throw_error(c.args[3]->range, "glDrawElements reads " + std::to_string(count) + " indices (" +
                                              std::to_string(std::uint64_t{static_cast<std::uint32_t>(count)} * size) +
                                              " bytes) from argument 4, but it has only " + std::to_string(ref.bytes()) +
                                              " bytes");
        m.charge(static_cast<std::uint64_t>(count), c.range);
        std::vector<std::uint8_t> raw(static_cast<std::size_t>(count) * size);
        mem.read(ref, 0, static_cast<std::uint32_t>(raw.size()), raw.data(), use);
        indices.resize(static_cast<std::size_t>(count));
        for (std::size_t i = 0; i < indices.size(); ++i) {
            std::uint32_t v = 0;
            for (int k = 0; k < size; ++k) v |= std::uint32_t{raw[i * size + k]} << (8 * k);
            indices[i] = v;
        }
    }
    memory_for(m, c);
    check(m, c, m.gl.draw_elements(a[0].u, count, type, indices));
    return {};
}

const BuiltinInfo table[] = {
    {"glEnableClientState", 'v', "e", &enable_client_state},
    {"glDisableClientState", 'v', "e", &disable_client_state},
    {"glVertexPointer", 'v', "ieiV", &sized_pointer<gl::GL_VERTEX_ARRAY>},
    {"glColorPointer", 'v', "ieiV", &sized_pointer<gl::GL_COLOR_ARRAY>},
    {"glTexCoordPointer", 'v', "ieiV", &sized_pointer<gl::GL_TEXTURE_COORD_ARRAY>},
    {"glNormalPointer", 'v', "eiV", &normal_pointer},
    {"glIndexPointer", 'v', "eiV", &index_pointer},
    {"glEdgeFlagPointer", 'v', "iV", &edge_flag_pointer},
    {"glInterleavedArrays", 'v', "eiV", &interleaved_arrays},
    {"glArrayElement", 'v', "i", &array_element},
    {"glDrawArrays", 'v', "eii", &draw_arrays},
    {"glDrawElements", 'v', "eieV", &draw_elements},
};

}  // namespace

std::span<const BuiltinInfo> gl_array_builtins() { return table; }

}  // namespace glim::interp
