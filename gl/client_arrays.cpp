#include "gl/client_arrays.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "gl/gl_constants.hpp"

namespace glim::gl {

int gl_type_bytes(GLenumValue type) {
    switch (type) {
        case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
        case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
        case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
        case GL_DOUBLE: return 8;
        default: return 0;
    }
}

int ClientArray::element_bytes() const { return size * gl_type_bytes(type); }

int ClientArray::effective_stride() const { return stride != 0 ? stride : element_bytes(); }

ClientArrays::ClientArrays() {
    normal.size = 3;
    index.size = 1;
    edge_flag.size = 1;
    edge_flag.type = GL_UNSIGNED_BYTE;  // GLboolean
}

namespace {

template <class T>
T load(const std::uint8_t* b) {
    T v;
    std::memcpy(&v, b, sizeof v);  // the machines glim runs on are little-endian, as the program's bytes
    return v;
}

}  // namespace

// Normalized integers convert as llvmpipe's vertex fetch does (gallium's UNORM and
// SNORM formats): c / (2^b - 1) unsigned, and max(c / (2^(b-1) - 1), -1) signed.
float component_to_float(GLenumValue type, const std::uint8_t* b, bool normalized) {
    switch (type) {
        case GL_BYTE: {
            const auto c = load<std::int8_t>(b);
            return normalized ? std::max(static_cast<float>(c) / 127.0f, -1.0f) : static_cast<float>(c);
        }
        case GL_UNSIGNED_BYTE: {
            const auto c = load<std::uint8_t>(b);
            return normalized ? static_cast<float>(c) / 255.0f : static_cast<float>(c);
        }
        case GL_SHORT: {
            const auto c = load<std::int16_t>(b);
            return normalized ? std::max(static_cast<float>(c) / 32767.0f, -1.0f) : static_cast<float>(c);
        }
        case GL_UNSIGNED_SHORT: {
            const auto c = load<std::uint16_t>(b);
            return normalized ? static_cast<float>(c) / 65535.0f : static_cast<float>(c);
        }
        case GL_INT: {
            const auto c = load<std::int32_t>(b);
            return normalized ? static_cast<float>(std::max(static_cast<double>(c) / 2147483647.0, -1.0))
                              : static_cast<float>(c);
        }
        case GL_UNSIGNED_INT: {
            const auto c = load<std::uint32_t>(b);
            return normalized ? static_cast<float>(static_cast<double>(c) / 4294967295.0) : static_cast<float>(c);
        }
        case GL_FLOAT: return load<float>(b);
        case GL_DOUBLE: return static_cast<float>(load<double>(b));
        default: return 0.0f;
    }
}

}  // namespace glim::gl
