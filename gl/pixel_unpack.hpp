// Reading client pixel images as GL 1.x section 3.6 does: the unpack modes of
// glPixelStore, the formats and types of glTexImage, and the conversion of each
// component to 8 bits as Mesa's texture upload converts it (format_utils.h).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace glim {
using GLenum = std::uint32_t;
}

namespace glim::gl {

struct GlStatus;  // gl_context.hpp

/// glPixelStore's unpack (or pack) modes. Only the unpack ones read pixels; the pack
/// ones are stored for glGet, as glim has no call that writes pixels to the client.
struct PixelStore {
    int alignment = 4;
    int row_length = 0;
    int skip_pixels = 0;
    int skip_rows = 0;
    bool swap_bytes = false;
    bool lsb_first = false;
};

/// An image as RGBA8 (r, g, b, a), rows from the first one GL reads; components the
/// format lacks are GL's defaults (0 for colour, 1 for alpha; luminance fills r, g, b).
using Rgba8 = std::array<std::uint8_t, 4>;

/// Whether GL accepts `format` and `type` for a texture image: GL_INVALID_ENUM for an
/// unknown one, unsupported for valid GL glim does not read (colour index, packed types).
GlStatus check_pixel_format(GLenum format, GLenum type);

/// The bytes GL reads for a width x height image (both > 0) under `store`
/// (check_pixel_format must have passed).
std::uint64_t pixel_bytes(const PixelStore& store, int width, int height, GLenum format, GLenum type);

/// Reads the image from `bytes` (at least pixel_bytes long).
std::vector<Rgba8> unpack_pixels(const PixelStore& store, int width, int height, GLenum format, GLenum type,
                                 std::span<const std::uint8_t> bytes);

}  // namespace glim::gl
