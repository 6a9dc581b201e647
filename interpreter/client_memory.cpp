#include "interpreter/client_memory.hpp"

#include <string>

#include "gl/gl_constants.hpp"
#include "interpreter/builtins.hpp"

namespace glim::interp {

namespace {

std::string array_name(std::uint32_t array) {
    switch (array) {
        case gl::GL_VERTEX_ARRAY: return "the vertex array (glVertexPointer)";
        case gl::GL_NORMAL_ARRAY: return "the normal array (glNormalPointer)";
        case gl::GL_COLOR_ARRAY: return "the color array (glColorPointer)";
        case gl::GL_EDGE_FLAG_ARRAY: return "the edge flag array (glEdgeFlagPointer)";
        case gl::GL_TEXTURE_COORD_ARRAY: return "the texture coordinate array (glTexCoordPointer)";
        default: return "the index array";
    }
}

}  // namespace

gl::ArrayRef MachineMemory::make_ref(Ptr p, ScalarKind kind, SourceLoc loc) const {
    gl::ArrayRef r;
    if (is_null(p)) return r;
    r.addr = p.addr;
    r.cells = p.len;
    r.cell_bytes = static_cast<std::uint8_t>(scalar_bytes(kind));
    r.cell_kind = static_cast<std::uint8_t>(kind);
    r.line = loc.line;
    r.column = loc.column;
    // A local object lives as long as its frame: remember which one, to tell at a draw.
    if (p.addr >= m_.globals_end) {
        std::size_t i = m_.frames.size();
        while (i > 0 && m_.frames[i - 1] > p.addr) --i;
        r.owner = static_cast<std::uint32_t>(i);
        r.owner_base = i > 0 ? m_.frame_serials[i - 1] : 0;
    }
    return r;
}

void MachineMemory::fail(const gl::ArrayUse& use, const gl::ArrayRef& ref, const std::string& what) const {
    const std::string name = call_ ? call_->name : "a vertex array draw";
    const SourceRange where = call_ ? call_->range : SourceRange{};
    throw_error(where, name + " reads element " + std::to_string(use.element) + " of " + array_name(use.array) + ", " + what,
                ref.line ? "the pointer was given at line " + std::to_string(ref.line) + ", column " + std::to_string(ref.column)
                         : std::string());
}

bool MachineMemory::covers(const gl::ArrayRef& ref, std::uint64_t end, const gl::ArrayUse& use) {
    if (ref.null()) fail(use, ref, "but its pointer is NULL");
    if (ref.owner > 0 && (ref.owner > m_.frame_serials.size() || m_.frame_serials[ref.owner - 1] != ref.owner_base))
        fail(use, ref, "but the array it points to was a local of a function that has returned");
    if (end > ref.bytes())
        fail(use, ref, "so it needs " + std::to_string(end) + " bytes of the array it points to, which has only " +
                           std::to_string(ref.bytes()));
    if (std::uint64_t{ref.addr} + ref.cells > m_.memory.size()) fail(use, ref, "outside the program's memory");
    return true;
}

bool MachineMemory::read(const gl::ArrayRef& ref, std::uint64_t offset, std::uint32_t n, std::uint8_t* out,
                         const gl::ArrayUse& use) {
    if (offset + n > ref.bytes() || std::uint64_t{ref.addr} + ref.cells > m_.memory.size())
        fail(use, ref, "past the end of the array it points to");
    const auto kind = static_cast<ScalarKind>(ref.cell_kind);
    const std::uint32_t cb = ref.cell_bytes;
    std::uint64_t cell = offset / cb;
    std::uint32_t byte = static_cast<std::uint32_t>(offset % cb);
    for (std::uint32_t k = 0; k < n; ++cell, byte = 0) {
        const Cell& c = m_.mem[ref.addr + cell];
        if (!c.init) fail(use, ref, "but element " + std::to_string(cell) + " of the array it points to was never written");
        const std::uint64_t bits = cell_object_bits(c, kind);
        for (; byte < cb && k < n; ++byte, ++k) out[k] = static_cast<std::uint8_t>(bits >> (8 * byte));
    }
    return true;
}

}  // namespace glim::interp
