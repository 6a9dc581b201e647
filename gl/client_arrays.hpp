// Vertex arrays (GL 1.1 section 2.8): the client state the pointer commands set, and
// the seam through which the context reads the program's memory at draw time. The
// context knows nothing of the language: a pointer is an ArrayRef the caller made,
// and the caller's ClientMemory reads its bytes (bounds-checked, and able to say
// which array and element a bad read came from).
#pragma once

#include <cstdint>

namespace glim::gl {

using GLenumValue = std::uint32_t;

/// A pointer given to a gl*Pointer command: `cells` cells of `cell_bytes` bytes each
/// from `addr`, in the caller's memory; byte offsets of reads count from `addr`. `cell_bytes == 0` is the null pointer. `owner`
/// and `owner_base` are the caller's (where the object lives, to tell when it is gone).
struct ArrayRef {
    std::uint32_t addr = 0, cells = 0;
    std::uint32_t owner = 0, owner_base = 0;
    std::uint8_t cell_bytes = 0;
    std::uint8_t cell_kind = 0;
    std::uint32_t byte_offset = 0;       // where the array starts within the object (glInterleavedArrays)
    std::uint32_t line = 0, column = 0;  // the pointer command, for messages

    bool null() const { return cell_bytes == 0; }
    std::uint64_t bytes() const { return std::uint64_t{cells} * cell_bytes; }
};

/// One client array's state (GL 1.x table 6.6).
struct ClientArray {
    bool enabled = false;
    int size = 4;
    GLenumValue type = 0x1406;  // GL_FLOAT
    int stride = 0;             // as given: 0 means tightly packed
    ArrayRef data;

    /// Bytes between consecutive elements.
    int effective_stride() const;
    /// Bytes of one element (size components of type).
    int element_bytes() const;
};

/// The six arrays of GL 1.1 (texture coordinates: one unit).
struct ClientArrays {
    ClientArray vertex, normal, color, index, texcoord, edge_flag;
    ClientArrays();
};

/// Which array a read is for (messages) and the element it reads.
struct ArrayUse {
    GLenumValue array = 0;  // GL_VERTEX_ARRAY, GL_COLOR_ARRAY, ... or GL_UNSIGNED_INT etc. for indices
    std::uint32_t element = 0;
};

/// The program's memory as the vertex arrays read it.
class ClientMemory {
  public:
    virtual ~ClientMemory() = default;
    /// Whether bytes [0, end) of `ref` may be read now (the object is alive and that long).
    /// May instead throw the caller's own error with a message naming `use`.
    virtual bool covers(const ArrayRef& ref, std::uint64_t end, const ArrayUse& use) = 0;
    /// Copies bytes [offset, offset + n) of `ref` to out; false when they cannot be read
    /// (never written). May instead throw the caller's own error.
    virtual bool read(const ArrayRef& ref, std::uint64_t offset, std::uint32_t n, std::uint8_t* out,
                      const ArrayUse& use) = 0;
};

/// Bytes of one component of a GL data type (GL_BYTE ... GL_DOUBLE), 0 for others.
int gl_type_bytes(GLenumValue type);

/// Component k of the little-endian bytes `b` of `type`, as GL converts it to float:
/// `normalized` maps integers onto [0, 1] (unsigned) or [-1, 1] (signed), as colours
/// and normals are; otherwise integers convert as values.
float component_to_float(GLenumValue type, const std::uint8_t* b, bool normalized);

}  // namespace glim::gl
