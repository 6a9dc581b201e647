// The only translation unit with STB_IMAGE_WRITE_IMPLEMENTATION.
#include <cstddef>

#include "renderer/framebuffer.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

namespace glim::render {

namespace {
void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}
}  // namespace

std::vector<unsigned char> encode_png(const Framebuffer& fb) {
    std::vector<unsigned char> out;
    if (fb.width <= 0 || fb.height <= 0) return out;
    const int stride = fb.width * 4;
    // The framebuffer's row 0 is the bottom; PNG starts at the top. Start at
    // the last row and walk upwards with a negative stride.
    const auto* last_row = reinterpret_cast<const unsigned char*>(
        fb.color.data() + static_cast<std::size_t>(fb.height - 1) * fb.width);
    stbi_write_png_to_func(append_bytes, &out, fb.width, fb.height, 4, last_row, -stride);
    return out;
}

}  // namespace glim::render
