// Decoding PNG and JPEG files into RGBA8 images (stb_image, Debian's libstb), for
// glimTexImageFile. Rows come first-row-first as in the file; GL's t = 0 is the first
// row GL reads, so the caller decides whether to flip.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gl/pixel_unpack.hpp"

namespace glim::gl {

struct DecodedImage {
    int width = 0, height = 0;
    int channels = 0;  // in the file: 1 grey, 2 grey and alpha, 3 RGB, 4 RGBA
    std::vector<Rgba8> pixels;
};

/// Reads `path`; false with `error` set for a missing, unreadable, corrupt or
/// unsupported file, or one larger than max_dimension on a side.
bool load_image_file(const std::string& path, int max_dimension, DecodedImage& out, std::string& error);

}  // namespace glim::gl
