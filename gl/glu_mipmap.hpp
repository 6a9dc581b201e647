// libGLU's image scaling and mipmap building (SGI GLU mipmap.c, as Debian's libGLU 9.0
// ships it), for GL_UNSIGNED_BYTE images: the same arithmetic in the same float and
// integer types, so gluBuild2DMipmaps, gluBuild1DMipmaps and gluScaleImage hand GL the
// very texels libGLU would. Images here are RGBA8 with a mask of the channels the
// client's format has: GLU filters only those; the others keep GL's defaults.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/pixel_unpack.hpp"

namespace glim::gl {

/// An image being filtered: width x height pixels, rows packed.
struct GluImage {
    int width = 0, height = 0;
    std::vector<Rgba8> pixels;
};

/// Which of r, g, b, a the client format carries (GL_RGB: r, g, b; GL_LUMINANCE: r, g, b, as GL
/// replicates L; GL_ALPHA: a), as bits 1, 2, 4, 8.
unsigned glu_channels_of_format(GLenum format);

/// libGLU's nearestPower: the power of two nearest to `value` > 0, where 1.5 times a power rounds up.
int glu_nearest_power(int value);

/// gluBuild2DMipmaps' levels, as GL receives them, for an image of `format` already unpacked:
/// level 0 scaled to the nearest powers of two (scale_internal_ubyte), then each level the
/// 2x2 (or 2x1) average of the one before (halveImage_ubyte), down to 1x1. libGLU hands its
/// first computed level to GL with rows packed tightly while GL reads them by the client's
/// GL_UNPACK_ALIGNMENT (`alignment`), which skews rows whose size is not a multiple of it;
/// GL's reads past libGLU's buffer give 0 here. `max_size` is GL_MAX_TEXTURE_SIZE.
std::vector<GluImage> glu_build_2d_mipmaps(const GluImage& image, GLenum format, int alignment, int max_size);

/// gluBuild1DMipmaps' levels: libGLU's 16-bit path (values times 257, scale_internal per
/// level, uploaded as GL_UNSIGNED_SHORT and converted to 8 bits by GL as Mesa converts them).
std::vector<GluImage> glu_build_1d_mipmaps(const GluImage& image, unsigned channels, int max_size);

/// gluScaleImage: the 16-bit box filter with wrap-around (scale_internal), then the top 8 bits.
GluImage glu_scale_image(const GluImage& image, unsigned channels, int width_out, int height_out);

}  // namespace glim::gl
