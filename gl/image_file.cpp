#include "gl/image_file.hpp"

#include <cstdio>
#include <cstring>
#include <memory>

// stb_image compiled here for glim alone: static, so it cannot clash with the copy
// inside libtinygltf, and only the two formats glimTexImageFile documents.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wcast-qual"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#endif
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace glim::gl {

namespace {

/// The whole file, or false (errno-style reason in `error`).
bool read_file(const std::string& path, std::vector<unsigned char>& bytes, std::string& error) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!f) {
        error = "cannot open '" + path + "': " + std::strerror(errno);
        return false;
    }
    unsigned char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) {
        bytes.insert(bytes.end(), buf, buf + n);
        // A file far larger than any image of the allowed size is refused before decoding.
        if (bytes.size() > (std::size_t(1) << 30)) {
            error = "'" + path + "' is larger than 1 GB";
            return false;
        }
    }
    if (std::ferror(f.get())) {
        error = "cannot read '" + path + "'";
        return false;
    }
    return true;
}

}  // namespace

bool load_image_file(const std::string& path, int max_dimension, DecodedImage& out, std::string& error) {
    std::vector<unsigned char> bytes;
    if (!read_file(path, bytes, error)) return false;
    if (bytes.empty() || bytes.size() > static_cast<std::size_t>(INT32_MAX)) {
        error = "'" + path + "' is empty";
        return false;
    }
    int w = 0, h = 0, channels = 0;
    const int len = static_cast<int>(bytes.size());
    if (!stbi_info_from_memory(bytes.data(), len, &w, &h, &channels)) {
        error = "'" + path + "' is not a PNG or JPEG image glim can read (" + stbi_failure_reason() + ")";
        return false;
    }
    if (w <= 0 || h <= 0 || w > max_dimension || h > max_dimension) {
        error = "'" + path + "' is " + std::to_string(w) + "x" + std::to_string(h) +
                " pixels, beyond GL_MAX_TEXTURE_SIZE (" + std::to_string(max_dimension) + ") on a side";
        return false;
    }
    std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_memory(bytes.data(), len, &w, &h, &channels, 4),
                                                   &stbi_image_free);
    if (!data) {
        error = "'" + path + "' is corrupt (" + std::string(stbi_failure_reason()) + ")";
        return false;
    }
    out.width = w;
    out.height = h;
    out.channels = channels;
    out.pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    std::memcpy(out.pixels.data(), data.get(), out.pixels.size() * 4);
    return true;
}

}  // namespace glim::gl
