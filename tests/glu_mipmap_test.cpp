// glim's gluBuild2DMipmaps, gluBuild1DMipmaps and gluScaleImage against Debian's libGLU
// itself: this executable defines the GL entry points libGLU's mipmap code calls
// (glTexImage*, glPixelStorei, glGet*), so libGLU's texels land here without a GL
// context, and glim's levels must equal them texel for texel.
#include <GL/gl.h>
#include <GL/glu.h>

#include <catch2/catch.hpp>

#include <cstring>
#include <map>
#include <random>
#include <vector>

#include "gl/glu_mipmap.hpp"
#include "gl/pixel_unpack.hpp"

namespace {

struct Level {
    int width = 0, height = 0;
    std::vector<glim::gl::Rgba8> pixels;  // what GL would store from the call's data
    // Per pixel: whether GL's read of it stays inside a tightly packed image of this size.
    // libGLU hands one level over tightly packed while GL reads it by the unpack alignment,
    // so the last pixels come from past libGLU's buffer: undefined, not compared.
    std::vector<bool> defined;
};

std::map<GLenum, GLint> store;  // the pixel store as libGLU set it
std::vector<Level> uploaded;
GLenum upload_format = 0;

GLint store_value(GLenum pname) {
    const auto it = store.find(pname);
    if (it != store.end()) return it->second;
    return pname == GL_UNPACK_ALIGNMENT || pname == GL_PACK_ALIGNMENT ? 4 : 0;
}

/// The data of a glTexImage call read as GL reads it under the current unpack modes, with
/// 16-bit components converted to 8 bits as Mesa converts them.
void record(GLint level, GLsizei w, GLsizei h, GLenum format, GLenum type, const void* data) {
    glim::gl::PixelStore s;
    s.alignment = store_value(GL_UNPACK_ALIGNMENT);
    s.row_length = store_value(GL_UNPACK_ROW_LENGTH);
    s.skip_pixels = store_value(GL_UNPACK_SKIP_PIXELS);
    s.skip_rows = store_value(GL_UNPACK_SKIP_ROWS);
    const std::uint64_t bytes = glim::gl::pixel_bytes(s, w, h, format, type);
    const std::span<const std::uint8_t> raw(static_cast<const std::uint8_t*>(data), bytes);
    if (static_cast<std::size_t>(level) >= uploaded.size()) uploaded.resize(static_cast<std::size_t>(level) + 1);
    Level& l = uploaded[static_cast<std::size_t>(level)];
    l = {w, h, glim::gl::unpack_pixels(s, w, h, format, type, raw), {}};
    const std::uint64_t n = glim::gl::pixel_bytes(glim::gl::PixelStore{}, 1, 1, format, type);
    const std::uint64_t stride = h > 1 ? glim::gl::pixel_bytes(s, w, 2, format, type) - n * w : 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) l.defined.push_back(y * stride + (x + 1) * n <= n * w * h);
    upload_format = format;
}

}  // namespace

extern "C" {
void glPixelStorei(GLenum pname, GLint param) { store[pname] = param; }
void glGetIntegerv(GLenum pname, GLint* out) {
    *out = pname == GL_MAX_TEXTURE_SIZE ? 16384 : store_value(pname);
}
const GLubyte* glGetString(GLenum) { return reinterpret_cast<const GLubyte*>("2.1 Mesa 22.3.6"); }
void glTexImage2D(GLenum target, GLint level, GLint, GLsizei w, GLsizei h, GLint, GLenum format, GLenum type,
                  const void* data) {
    if (target == GL_PROXY_TEXTURE_2D) return;
    record(level, w, h, format, type, data);
}
void glTexImage1D(GLenum target, GLint level, GLint, GLsizei w, GLint, GLenum format, GLenum type, const void* data) {
    if (target == GL_PROXY_TEXTURE_1D) return;
    record(level, w, 1, format, type, data);
}
void glGetTexLevelParameteriv(GLenum, GLint, GLenum, GLint* out) { *out = 1; }  // every proxy fits
}

namespace {

using glim::gl::GluImage;

int components(GLenum format) {
    switch (format) {
        case GL_LUMINANCE: case GL_ALPHA: return 1;
        case GL_LUMINANCE_ALPHA: return 2;
        case GL_RGB: return 3;
        default: return 4;
    }
}

/// A random image in the client's layout (alignment 4) and glim's unpacked view of it.
std::vector<std::uint8_t> random_image(std::mt19937& rng, int w, int h, GLenum format, GluImage& unpacked) {
    const int n = components(format);
    const int row = (w * n + 3) / 4 * 4;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(row) * h);
    std::uniform_int_distribution<int> byte(0, 255);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(rng));
    glim::gl::PixelStore s;
    unpacked = {w, h, glim::gl::unpack_pixels(s, w, h, format, GL_UNSIGNED_BYTE, bytes)};
    return bytes;
}

void require_same(const std::vector<GluImage>& ours, const std::vector<Level>& theirs) {
    REQUIRE(ours.size() == theirs.size());
    for (std::size_t l = 0; l < ours.size(); ++l) {
        INFO("level " << l);
        REQUIRE(ours[l].width == theirs[l].width);
        REQUIRE(ours[l].height == theirs[l].height);
        std::size_t differing = 0;
        for (std::size_t i = 0; i < ours[l].pixels.size(); ++i)
            differing += theirs[l].defined[i] && ours[l].pixels[i] != theirs[l].pixels[i];
        REQUIRE(differing == 0);
    }
}

const GLenum formats[] = {GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA};
const int sizes[][2] = {{1, 1}, {2, 2}, {8, 4}, {1, 16}, {16, 1}, {3, 5}, {5, 3}, {6, 7},
                        {12, 9}, {17, 33}, {64, 64}, {100, 60}, {47, 129}, {257, 3}};

}  // namespace

TEST_CASE("gluBuild2DMipmaps: glim's levels are libGLU's, texel for texel") {
    std::mt19937 rng(25);
    for (GLenum format : formats)
        for (const auto& size : sizes) {
            INFO("format " << format << ", " << size[0] << "x" << size[1]);
            GluImage image;
            const auto bytes = random_image(rng, size[0], size[1], format, image);
            store.clear();
            uploaded.clear();
            REQUIRE(gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, size[0], size[1], format, GL_UNSIGNED_BYTE,
                                      bytes.data()) == 0);
            const auto ours = glim::gl::glu_build_2d_mipmaps(image, format, 4, 16384);
            require_same(ours, uploaded);
        }
}

TEST_CASE("gluBuild1DMipmaps: glim's levels are libGLU's 16-bit path, texel for texel") {
    std::mt19937 rng(26);
    for (GLenum format : formats)
        for (int w : {1, 2, 3, 5, 6, 8, 13, 64, 100, 255}) {
            INFO("format " << format << ", width " << w);
            GluImage image;
            const auto bytes = random_image(rng, w, 1, format, image);
            store.clear();
            uploaded.clear();
            REQUIRE(gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGBA, w, format, GL_UNSIGNED_BYTE, bytes.data()) == 0);
            const auto ours = glim::gl::glu_build_1d_mipmaps(image, glim::gl::glu_channels_of_format(format), 16384);
            require_same(ours, uploaded);
        }
}

TEST_CASE("gluScaleImage: glim's image is libGLU's, byte for byte") {
    std::mt19937 rng(27);
    const int outs[][2] = {{1, 1}, {2, 2}, {4, 8}, {3, 3}, {7, 5}, {32, 32}, {64, 16}, {9, 40}};
    for (GLenum format : formats)
        for (const auto& in : sizes)
            for (const auto& out : outs) {
                INFO("format " << format << ", " << in[0] << "x" << in[1] << " -> " << out[0] << "x" << out[1]);
                GluImage image;
                const auto bytes = random_image(rng, in[0], in[1], format, image);
                store.clear();
                const int n = components(format);
                const int row = (out[0] * n + 3) / 4 * 4;
                std::vector<std::uint8_t> result(static_cast<std::size_t>(row) * out[1], 0);
                REQUIRE(gluScaleImage(format, in[0], in[1], GL_UNSIGNED_BYTE, bytes.data(), out[0], out[1],
                                      GL_UNSIGNED_BYTE, result.data()) == 0);
                glim::gl::PixelStore s;
                const GluImage theirs{out[0], out[1],
                                      glim::gl::unpack_pixels(s, out[0], out[1], format, GL_UNSIGNED_BYTE, result)};
                const GluImage ours =
                    glim::gl::glu_scale_image(image, glim::gl::glu_channels_of_format(format), out[0], out[1]);
                std::size_t differing = 0;
                for (std::size_t i = 0; i < ours.pixels.size(); ++i) differing += ours.pixels[i] != theirs.pixels[i];
                REQUIRE(differing == 0);
            }
}

TEST_CASE("gluBuild2DMipmaps' nearest power of two: 1.5 times a power rounds up") {
    CHECK(glim::gl::glu_nearest_power(1) == 1);
    CHECK(glim::gl::glu_nearest_power(5) == 4);
    CHECK(glim::gl::glu_nearest_power(6) == 8);
    CHECK(glim::gl::glu_nearest_power(7) == 8);
    CHECK(glim::gl::glu_nearest_power(11) == 8);
    CHECK(glim::gl::glu_nearest_power(12) == 16);
    CHECK(glim::gl::glu_nearest_power(100) == 128);
}
