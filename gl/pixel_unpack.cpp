#include "gl/pixel_unpack.hpp"

#include <bit>
#include <cmath>
#include <cstring>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

/// Components per pixel of a format, 0 for a format glim does not know.
int format_components(GLenum format) {
    switch (format) {
        case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: return 1;
        case GL_LUMINANCE_ALPHA: return 2;
        case GL_RGB: case GL_BGR: return 3;
        case GL_RGBA: case GL_BGRA: return 4;
        default: return 0;
    }
}

int type_bytes(GLenum type) {
    switch (type) {
        case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
        case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
        case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
        default: return 0;
    }
}

bool is_packed_type(GLenum type) {
    return (type >= GL_UNSIGNED_BYTE_3_3_2 && type <= 0x8036) || (type >= GL_UNSIGNED_BYTE_2_3_3_REV && type <= 0x8368);
}

/// A float component to 8 bits: clamped, then rounded to nearest even (Mesa's _mesa_float_to_unorm).
std::uint8_t unorm8_of_float(float f) {
    if (!(f > 0.0f)) return 0;  // NaN too
    if (f >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::nearbyint(f * 255.0f));
}

/// An unsigned normalized value of `bits` bits to 8 bits, rounded (Mesa's _mesa_unorm_to_unorm).
std::uint8_t unorm8_of_unorm(std::uint64_t x, int bits) {
    const std::uint64_t max = (std::uint64_t{1} << bits) - 1;
    return static_cast<std::uint8_t>((x * 255 + (max >> 1)) / max);
}

/// One component of `type` at `p` (its bytes already in the machine's order) as 8 bits.
/// Signed values clamp at 0, positive ones scale by 2^(b-1) - 1 (Mesa's _mesa_snorm_to_unorm).
std::uint8_t component(GLenum type, const std::uint8_t* p) {
    switch (type) {
        case GL_UNSIGNED_BYTE: return p[0];
        case GL_BYTE: {
            const auto v = static_cast<std::int8_t>(p[0]);
            // Bit replication of 7 bits to 8, as EXTEND_NORMALIZED_INT.
            return v <= 0 ? 0 : static_cast<std::uint8_t>(v << 1 | v >> 6);
        }
        case GL_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return unorm8_of_unorm(v, 16);
        }
        case GL_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return v <= 0 ? 0 : unorm8_of_unorm(static_cast<std::uint64_t>(v), 15);
        }
        case GL_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return unorm8_of_unorm(v, 32);
        }
        case GL_INT: {
            std::int32_t v;
            std::memcpy(&v, p, 4);
            return v <= 0 ? 0 : unorm8_of_unorm(static_cast<std::uint64_t>(v), 31);
        }
        case GL_FLOAT: {
            float v;
            std::memcpy(&v, p, 4);
            return unorm8_of_float(v);
        }
        default: return 0;
    }
}

/// Elements (components) from one row of the image to the next (GL 1.x section 3.6.4).
std::uint64_t row_stride_elements(const PixelStore& s, int width, int n, int size) {
    const std::uint64_t l = static_cast<std::uint64_t>(s.row_length > 0 ? s.row_length : width);
    const auto a = static_cast<std::uint64_t>(s.alignment);
    if (static_cast<std::uint64_t>(size) >= a) return n * l;
    return a / size * ((size * n * l + a - 1) / a);
}

}  // namespace

GlStatus check_pixel_format(GLenum format, GLenum type) {
    if (format == GL_COLOR_INDEX)
        return fail(GlError::unsupported, "colour-index images (GL_COLOR_INDEX) are valid GL but glim does not read them");
    const bool known_format = format_components(format) > 0 || format == GL_STENCIL_INDEX || format == GL_DEPTH_COMPONENT;
    if (!known_format) return fail(GlError::invalid_enum, "not a pixel format (GL_RGB, GL_RGBA, GL_LUMINANCE, ...)");
    if (format_components(format) == 0)
        return fail(GlError::invalid_enum, "GL_STENCIL_INDEX and GL_DEPTH_COMPONENT are not texture image formats in GL 1.x");
    if (type == GL_BITMAP) return fail(GlError::invalid_enum, "GL_BITMAP is only for colour-index and stencil images");
    if (is_packed_type(type))
        return fail(GlError::unsupported, "packed pixel types (GL_UNSIGNED_BYTE_3_3_2 ...) are valid GL but glim does not read them");
    if (type_bytes(type) == 0) return fail(GlError::invalid_enum, "not a pixel type (GL_UNSIGNED_BYTE, GL_FLOAT, ...)");
    return gl_ok;
}

std::uint64_t pixel_bytes(const PixelStore& s, int width, int height, GLenum format, GLenum type) {
    const int n = format_components(format), size = type_bytes(type);
    const std::uint64_t k = row_stride_elements(s, width, n, size);
    const std::uint64_t start = static_cast<std::uint64_t>(s.skip_rows) * k + static_cast<std::uint64_t>(s.skip_pixels) * n;
    return size * (start + static_cast<std::uint64_t>(height - 1) * k + static_cast<std::uint64_t>(width) * n);
}

std::vector<Rgba8> unpack_pixels(const PixelStore& s, int width, int height, GLenum format, GLenum type,
                                 std::span<const std::uint8_t> bytes) {
    const int n = format_components(format), size = type_bytes(type);
    const std::uint64_t k = row_stride_elements(s, width, n, size);
    const std::uint64_t start = static_cast<std::uint64_t>(s.skip_rows) * k + static_cast<std::uint64_t>(s.skip_pixels) * n;
    std::vector<Rgba8> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    std::uint8_t c[4];
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = bytes.data() + size * (start + static_cast<std::uint64_t>(y) * k);
        for (int x = 0; x < width; ++x) {
            for (int j = 0; j < n; ++j) {
                std::uint8_t e[4];
                std::memcpy(e, row + size * (static_cast<std::size_t>(x) * n + j), static_cast<std::size_t>(size));
                if (s.swap_bytes)
                    for (int b = 0; b < size / 2; ++b) std::swap(e[b], e[size - 1 - b]);
                c[j] = component(type, e);
            }
            Rgba8& p = out[static_cast<std::size_t>(y) * width + x];
            switch (format) {
                case GL_RED: p = {c[0], 0, 0, 255}; break;
                case GL_GREEN: p = {0, c[0], 0, 255}; break;
                case GL_BLUE: p = {0, 0, c[0], 255}; break;
                case GL_ALPHA: p = {0, 0, 0, c[0]}; break;
                case GL_LUMINANCE: p = {c[0], c[0], c[0], 255}; break;
                case GL_LUMINANCE_ALPHA: p = {c[0], c[0], c[0], c[1]}; break;
                case GL_RGB: p = {c[0], c[1], c[2], 255}; break;
                case GL_BGR: p = {c[2], c[1], c[0], 255}; break;
                case GL_RGBA: p = {c[0], c[1], c[2], c[3]}; break;
                case GL_BGRA: p = {c[2], c[1], c[0], c[3]}; break;
                default: break;
            }
        }
    }
    return out;
}

}  // namespace glim::gl
