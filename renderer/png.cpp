// The only translation unit with STB_IMAGE_WRITE_IMPLEMENTATION.
//
// Encoding speed matters because the PNG is most of a small scene's run
// time: the "up" filter on every row with libdeflate (or zlib) at level 1
// costs a fraction of stb's defaults and compresses better; without either,
// stb's deflate at level 1 with the "none" filter is the fastest of stb's
// settings.
#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "renderer/framebuffer.hpp"
#include "renderer/huge_pages.hpp"

// stb's and zlib's working buffers (the filtered image, the deflate window
// and output) in huge pages when large, since their first touches otherwise
// cost page faults (see huge_pages.hpp).
namespace {
[[maybe_unused]] void* png_realloc(void* p, std::size_t old_size, std::size_t new_size) {
    void* q = glim::render::allocate_block(new_size);
    if (q != nullptr && p != nullptr) std::memcpy(q, p, std::min(old_size, new_size));
    std::free(p);
    return q;
}
}  // namespace
#define STBIW_MALLOC(size) glim::render::allocate_block(size)
#define STBIW_REALLOC_SIZED(p, old_size, new_size) png_realloc(p, old_size, new_size)
#define STBIW_FREE(p) std::free(p)

#if defined(GLIM_HAVE_LIBDEFLATE)
#include <libdeflate.h>

namespace {
/// stb's zlib hook: one whole-buffer zlib stream from libdeflate, result
/// from STBIW_MALLOC (stb frees it).
unsigned char* deflate_compress(unsigned char* data, int data_len, int* out_len, int /*quality*/) {
    *out_len = 0;
    libdeflate_compressor* c = libdeflate_alloc_compressor(1);
    if (c == nullptr) return nullptr;
    const std::size_t bound = libdeflate_zlib_compress_bound(c, static_cast<std::size_t>(data_len));
    auto* out = static_cast<unsigned char*>(glim::render::allocate_block(bound));
    const std::size_t n = out ? libdeflate_zlib_compress(c, data, static_cast<std::size_t>(data_len), out, bound) : 0;
    libdeflate_free_compressor(c);
    if (n == 0) {
        std::free(out);
        return nullptr;
    }
    *out_len = static_cast<int>(n);
    return out;
}
}  // namespace

#define STBIW_ZLIB_COMPRESS deflate_compress
#elif defined(GLIM_HAVE_ZLIB)
#include <zlib.h>

namespace {
/// stb's zlib hook: one whole-buffer deflate, result from STBIW_MALLOC (stb frees it).
unsigned char* zlib_compress(unsigned char* data, int data_len, int* out_len, int /*quality*/) {
    *out_len = 0;
    z_stream s{};
    s.zalloc = [](voidpf, uInt items, uInt size) -> voidpf {
        return glim::render::allocate_block(static_cast<std::size_t>(items) * size);
    };
    s.zfree = [](voidpf, voidpf p) { std::free(p); };
    if (deflateInit2(&s, 1, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return nullptr;
    const uLong bound = deflateBound(&s, static_cast<uLong>(data_len));
    auto* out = static_cast<unsigned char*>(glim::render::allocate_block(bound));
    if (out == nullptr) {
        deflateEnd(&s);
        return nullptr;
    }
    s.next_in = data;
    s.avail_in = static_cast<uInt>(data_len);
    s.next_out = out;
    s.avail_out = static_cast<uInt>(bound);
    const int status = deflate(&s, Z_FINISH);
    deflateEnd(&s);
    if (status != Z_STREAM_END) {
        std::free(out);
        return nullptr;
    }
    *out_len = static_cast<int>(s.total_out);
    return out;
}
}  // namespace

#define STBIW_ZLIB_COMPRESS zlib_compress
#endif

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

namespace glim::render {

namespace {

#if defined(GLIM_HAVE_LIBDEFLATE) || defined(GLIM_HAVE_ZLIB)
constexpr int png_level = 1, png_filter = 2;  // filter 2 = up
#else
constexpr int png_level = 1, png_filter = 0;  // filter 0 = none
#endif

// stb reads these globals on every call; set once, before any encoding.
const bool png_settings_applied = [] {
    stbi_write_png_compression_level = png_level;
    stbi_write_force_png_filter = png_filter;
    return true;
}();

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
}
}  // namespace

std::vector<unsigned char> encode_png(const Framebuffer& fb) {
    std::vector<unsigned char> out;
    if (fb.width <= 0 || fb.height <= 0 || !png_settings_applied) return out;
    const int stride = fb.pitch * 4;
    // The framebuffer's row 0 is the bottom; PNG starts at the top. Start at
    // the last row and walk upwards with a negative stride.
    const auto* last_row = reinterpret_cast<const unsigned char*>(
        fb.color.data() + fb.index(0, fb.height - 1));
    stbi_write_png_to_func(append_bytes, &out, fb.width, fb.height, 4, last_row, -stride);
    return out;
}

}  // namespace glim::render
