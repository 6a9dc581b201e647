#include "gl/glu_mipmap.hpp"

#include <cmath>

#include "gl/gl_constants.hpp"

namespace glim::gl {

namespace {

bool has(unsigned channels, int k) { return (channels >> k) & 1u; }

/// The element at byte offset `at` of a packed RGBA8 image seen as libGLU sees its buffer
/// (rows of width * 4 bytes, one after the other), or 0 past its end: libGLU's box
/// filter may touch the pixel just past a row's end with a weight of 0.
std::uint8_t byte_at(const GluImage& im, std::int64_t at) {
    const std::int64_t size = static_cast<std::int64_t>(im.pixels.size()) * 4;
    if (at < 0 || at >= size) return 0;
    return im.pixels[static_cast<std::size_t>(at / 4)][static_cast<std::size_t>(at % 4)];
}

/// halveImage_ubyte (and halve1Dimage_ubyte for one-pixel-wide images): the rounded 2x2
/// average, or the truncated average of two.
GluImage halve_ubyte(const GluImage& in, unsigned channels) {
    GluImage out;
    out.width = std::max(1, in.width / 2);
    out.height = std::max(1, in.height / 2);
    out.pixels.resize(static_cast<std::size_t>(out.width) * out.height);
    const auto px = [&](int x, int y) -> const Rgba8& { return in.pixels[static_cast<std::size_t>(y) * in.width + x]; };
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            Rgba8 p = px(0, 0);
            for (int k = 0; k < 4; ++k) {
                if (!has(channels, k)) continue;
                if (in.width == 1) {
                    p[k] = static_cast<std::uint8_t>((px(0, 2 * y)[k] + px(0, 2 * y + 1)[k]) / 2);
                } else if (in.height == 1) {
                    p[k] = static_cast<std::uint8_t>((px(2 * x, 0)[k] + px(2 * x + 1, 0)[k]) / 2);
                } else {
                    p[k] = static_cast<std::uint8_t>((px(2 * x, 2 * y)[k] + px(2 * x + 1, 2 * y)[k] +
                                                      px(2 * x, 2 * y + 1)[k] + px(2 * x + 1, 2 * y + 1)[k] + 2) / 4);
                }
            }
            out.pixels[static_cast<std::size_t>(y) * out.width + x] = p;
        }
    return out;
}

/// scale_internal_ubyte: an area-weighted box whose edges advance by the float ratio
/// in/out, carried into the integer part only when the fraction exceeds 1; float sums,
/// truncated. The middle rows' left and right columns advance by one pixel's bytes per row
/// as libGLU's pointers do.
GluImage scale_ubyte(const GluImage& in, unsigned channels, int wout, int hout) {
    if (in.width == wout * 2 && in.height == hout * 2) return halve_ubyte(in, channels);
    GluImage out;
    out.width = wout;
    out.height = hout;
    out.pixels.assign(static_cast<std::size_t>(wout) * hout, in.pixels.empty() ? Rgba8{} : in.pixels[0]);
    const std::int64_t ysize = static_cast<std::int64_t>(in.width) * 4, group = 4;
    const float convy = static_cast<float>(in.height) / static_cast<float>(hout);
    const float convx = static_cast<float>(in.width) / static_cast<float>(wout);
    const int convy_int = static_cast<int>(std::floor(convy));
    const float convy_float = convy - static_cast<float>(convy_int);
    const int convx_int = static_cast<int>(std::floor(convx));
    const float convx_float = convx - static_cast<float>(convx_int);
    const float area = convx * convy;
    int lowy_int = 0, highy_int = convy_int;
    float lowy_float = 0, highy_float = convy_float;
    for (int i = 0; i < hout; ++i) {
        if (highy_int >= in.height) highy_int = in.height - 1;
        int lowx_int = 0, highx_int = convx_int;
        float lowx_float = 0, highx_float = convx_float;
        for (int j = 0; j < wout; ++j) {
            float totals[4] = {0, 0, 0, 0};
            const std::int64_t xindex = lowx_int * group;
            // Adds the pixel at byte offset `at` times `percent` to every channel.
            const auto add = [&](std::int64_t at, float percent) {
                for (int k = 0; k < 4; ++k) totals[k] += static_cast<float>(byte_at(in, at + k)) * percent;
            };
            if (highy_int > lowy_int && highx_int > lowx_int) {
                float y_percent = 1 - lowy_float;
                std::int64_t temp = xindex + lowy_int * ysize;
                add(temp, y_percent * (1 - lowx_float));
                std::int64_t left = temp;
                for (int l = lowx_int + 1; l < highx_int; ++l) {
                    temp += group;
                    add(temp, y_percent);
                }
                temp += group;
                std::int64_t right = temp;
                add(temp, y_percent * highx_float);
                y_percent = highy_float;
                temp = xindex + highy_int * ysize;
                add(temp, y_percent * (1 - lowx_float));
                for (int l = lowx_int + 1; l < highx_int; ++l) {
                    temp += group;
                    add(temp, y_percent);
                }
                temp += group;
                add(temp, y_percent * highx_float);
                for (int m = lowy_int + 1; m < highy_int; ++m) {
                    left += ysize;
                    right += ysize;
                    for (int k = 0; k < 4; ++k)
                        totals[k] += static_cast<float>(byte_at(in, left + k)) * (1 - lowx_float) +
                                     static_cast<float>(byte_at(in, right + k)) * highx_float;
                    left += group;
                    right += group;
                }
            } else if (highy_int > lowy_int) {
                const float x_percent = highx_float - lowx_float;
                std::int64_t temp = xindex + lowy_int * ysize;
                add(temp, (1 - lowy_float) * x_percent);
                for (int m = lowy_int + 1; m < highy_int; ++m) {
                    temp += ysize;
                    add(temp, x_percent);
                }
                temp += ysize;
                add(temp, x_percent * highy_float);
            } else if (highx_int > lowx_int) {
                const float y_percent = highy_float - lowy_float;
                std::int64_t temp = xindex + lowy_int * ysize;
                add(temp, (1 - lowx_float) * y_percent);
                for (int l = lowx_int + 1; l < highx_int; ++l) {
                    temp += group;
                    add(temp, y_percent);
                }
                temp += group;
                add(temp, y_percent * highx_float);
            } else {
                add(xindex + lowy_int * ysize, (highy_float - lowy_float) * (highx_float - lowx_float));
            }
            std::int64_t temp0 = xindex + group + (lowy_int + 1) * ysize;
            for (int m = lowy_int + 1; m < highy_int; ++m) {
                std::int64_t temp = temp0;
                for (int l = lowx_int + 1; l < highx_int; ++l) {
                    add(temp, 1.0f);
                    temp += group;
                }
                temp0 += ysize;
            }
            Rgba8& p = out.pixels[static_cast<std::size_t>(i) * wout + j];
            for (int k = 0; k < 4; ++k) {
                if (!has(channels, k)) continue;
                // libGLU's float-to-GLubyte conversion: truncation (the quotient is in [0, 255]).
                const float v = totals[k] / area;
                p[k] = v <= 0.0f ? 0 : v >= 255.0f ? 255 : static_cast<std::uint8_t>(v);
            }
            lowx_int = highx_int;
            lowx_float = highx_float;
            highx_int += convx_int;
            highx_float += convx_float;
            if (highx_float > 1) {
                highx_float -= 1.0f;
                ++highx_int;
            }
        }
        lowy_int = highy_int;
        lowy_float = highy_float;
        highy_int += convy_int;
        highy_float += convy_float;
        if (highy_float > 1) {
            highy_float -= 1.0f;
            ++highy_int;
        }
    }
    return out;
}

/// A 16-bit image (one value per channel) as libGLU's generic path holds it.
struct Image16 {
    int width = 0, height = 0;
    std::vector<std::array<std::uint16_t, 4>> pixels;
};

Image16 widen(const GluImage& in) {
    Image16 out{in.width, in.height, {}};
    out.pixels.resize(in.pixels.size());
    for (std::size_t i = 0; i < in.pixels.size(); ++i)
        for (int k = 0; k < 4; ++k) out.pixels[i][k] = static_cast<std::uint16_t>(in.pixels[i][k] * 257);
    return out;
}

/// scale_internal: a box of the output pixel's extent centred on it (at least one input
/// pixel wide), wrapping around the image's edges, in float; (sum + 0.5) / area truncated.
Image16 scale_internal(const Image16& in, unsigned channels, int wout, int hout) {
    Image16 out{wout, hout, {}};
    out.pixels.assign(static_cast<std::size_t>(wout) * hout, in.pixels.empty() ? std::array<std::uint16_t, 4>{} : in.pixels[0]);
    const auto px = [&](int x, int y) -> const std::array<std::uint16_t, 4>& {
        return in.pixels[static_cast<std::size_t>(y) * in.width + x];
    };
    if (in.width == wout * 2 && in.height == hout * 2) {
        for (int y = 0; y < hout; ++y)
            for (int x = 0; x < wout; ++x)
                for (int k = 0; k < 4; ++k)
                    if (has(channels, k))
                        out.pixels[static_cast<std::size_t>(y) * wout + x][k] = static_cast<std::uint16_t>(
                            (px(2 * x, 2 * y)[k] + px(2 * x + 1, 2 * y)[k] + px(2 * x, 2 * y + 1)[k] +
                             px(2 * x + 1, 2 * y + 1)[k] + 2) / 4);
        return out;
    }
    const float convy = static_cast<float>(in.height) / static_cast<float>(hout);
    const float convx = static_cast<float>(in.width) / static_cast<float>(wout);
    const float halfconvx = convx / 2, halfconvy = convy / 2;
    for (int i = 0; i < hout; ++i) {
        float y = static_cast<float>(convy * (i + 0.5));
        float lowy, highy;
        if (in.height > hout) {
            highy = y + halfconvy;
            lowy = y - halfconvy;
        } else {
            highy = static_cast<float>(y + 0.5);
            lowy = static_cast<float>(y - 0.5);
        }
        for (int j = 0; j < wout; ++j) {
            float x = static_cast<float>(convx * (j + 0.5));
            float lowx, highx;
            if (in.width > wout) {
                highx = x + halfconvx;
                lowx = x - halfconvx;
            } else {
                highx = static_cast<float>(x + 0.5);
                lowx = static_cast<float>(x - 0.5);
            }
            float totals[4] = {0, 0, 0, 0};
            float area = 0;
            y = lowy;
            int yint = static_cast<int>(std::floor(y));
            while (y < highy) {
                const int yindex = ((yint + in.height) % in.height + in.height) % in.height;
                const float ypercent = highy < static_cast<float>(yint + 1) ? highy - y : static_cast<float>(yint + 1) - y;
                x = lowx;
                int xint = static_cast<int>(std::floor(x));
                while (x < highx) {
                    const int xindex = ((xint + in.width) % in.width + in.width) % in.width;
                    const float xpercent =
                        highx < static_cast<float>(xint + 1) ? highx - x : static_cast<float>(xint + 1) - x;
                    const float percent = xpercent * ypercent;
                    area += percent;
                    for (int k = 0; k < 4; ++k) totals[k] += static_cast<float>(px(xindex, yindex)[k]) * percent;
                    ++xint;
                    x = static_cast<float>(xint);
                }
                ++yint;
                y = static_cast<float>(yint);
            }
            auto& p = out.pixels[static_cast<std::size_t>(i) * wout + j];
            for (int k = 0; k < 4; ++k) {
                if (!has(channels, k) || !(area > 0)) continue;
                const double v = (totals[k] + 0.5) / area;
                p[k] = v <= 0 ? 0 : v >= 65535.0 ? 65535 : static_cast<std::uint16_t>(v);
            }
        }
    }
    return out;
}

/// The 8-bit texels GL stores for a 16-bit image: the channels GLU filtered rounded as
/// Mesa's _mesa_unorm_to_unorm(x, 16, 8); the others as they were.
GluImage narrow_rounded(const Image16& in, const GluImage& like, unsigned channels) {
    GluImage out{in.width, in.height, {}};
    out.pixels.resize(in.pixels.size());
    const Rgba8 fill = like.pixels.empty() ? Rgba8{} : like.pixels[0];
    for (std::size_t i = 0; i < in.pixels.size(); ++i)
        for (int k = 0; k < 4; ++k)
            out.pixels[i][k] = has(channels, k) ? static_cast<std::uint8_t>((in.pixels[i][k] * 255u + 32767u) / 65535u)
                                                : fill[k];
    return out;
}

/// proxy-texture loop of closestFit: halve until level 1 fits GL_MAX_TEXTURE_SIZE.
void closest_fit(int width, int height, int max_size, int& w, int& h) {
    w = glu_nearest_power(width);
    h = glu_nearest_power(height);
    while ((w > 1 ? w >> 1 : w) > max_size || (h > 1 ? h >> 1 : h) > max_size) {
        w = w > 1 ? w >> 1 : w;
        h = h > 1 ? h >> 1 : h;
    }
}

int log2_of(int v) {
    int l = 0;
    while ((1 << (l + 1)) <= v) ++l;
    return l;
}

/// The components of a pixel in the order `format` stores them, as indices into RGBA.
int format_layout(GLenum format, int* order) {
    switch (format) {
        case GL_RED: case GL_LUMINANCE: order[0] = 0; return 1;
        case GL_GREEN: order[0] = 1; return 1;
        case GL_BLUE: order[0] = 2; return 1;
        case GL_ALPHA: order[0] = 3; return 1;
        case GL_LUMINANCE_ALPHA: order[0] = 0; order[1] = 3; return 2;
        case GL_RGB: order[0] = 0; order[1] = 1; order[2] = 2; return 3;
        case GL_BGR: order[0] = 2; order[1] = 1; order[2] = 0; return 3;
        case GL_BGRA: order[0] = 2; order[1] = 1; order[2] = 0; order[3] = 3; return 4;
        default: order[0] = 0; order[1] = 1; order[2] = 2; order[3] = 3; return 4;
    }
}

/// `im` packed tightly in `format` and read back by GL with rows aligned to `alignment`.
GluImage as_gl_reads(const GluImage& im, GLenum format, int alignment) {
    int order[4];
    const int n = format_layout(format, order);
    const std::size_t row = static_cast<std::size_t>(im.width) * n;
    if (row % static_cast<std::size_t>(alignment) == 0) return im;
    std::vector<std::uint8_t> bytes(row * im.height);
    for (std::size_t i = 0; i < im.pixels.size(); ++i)
        for (int k = 0; k < n; ++k) bytes[i * n + k] = im.pixels[i][static_cast<std::size_t>(order[k])];
    PixelStore store;
    store.alignment = alignment;
    bytes.resize(static_cast<std::size_t>(pixel_bytes(store, im.width, im.height, format, GL_UNSIGNED_BYTE)), 0);
    return {im.width, im.height, unpack_pixels(store, im.width, im.height, format, GL_UNSIGNED_BYTE, bytes)};
}

}  // namespace

unsigned glu_channels_of_format(GLenum format) {
    switch (format) {
        case GL_RED: return 1;
        case GL_GREEN: return 2;
        case GL_BLUE: return 4;
        case GL_ALPHA: return 8;
        case GL_LUMINANCE: return 7;
        case GL_LUMINANCE_ALPHA: return 15;
        case GL_RGB: case GL_BGR: return 7;
        default: return 15;
    }
}

int glu_nearest_power(int value) {
    int i = 1;
    if (value <= 0) return -1;
    for (unsigned v = static_cast<unsigned>(value);; v >>= 1, i *= 2) {
        if (v == 1) return i;
        if (v == 3) return i * 4;
    }
}

std::vector<GluImage> glu_build_2d_mipmaps(const GluImage& image, GLenum format, int alignment, int max_size) {
    const unsigned channels = glu_channels_of_format(format);
    int w, h;
    closest_fit(image.width, image.height, max_size, w, h);
    const int levels = std::max(log2_of(w), log2_of(h));
    std::vector<GluImage> out;
    const bool scaled = w != image.width || h != image.height;
    out.push_back(scaled ? scale_ubyte(image, channels, w, h) : image);
    for (int level = 1; level <= levels; ++level) out.push_back(halve_ubyte(out.back(), channels));
    // The level libGLU uploads from its own tight buffer without padding its rows.
    const std::size_t tight = scaled ? 0 : 1;
    if (tight < out.size()) out[tight] = as_gl_reads(out[tight], format, alignment);
    return out;
}

std::vector<GluImage> glu_build_1d_mipmaps(const GluImage& image, unsigned channels, int max_size) {
    int w, h;
    closest_fit(image.width, 1, max_size, w, h);
    const int levels = log2_of(w);
    Image16 current = widen(image);
    std::vector<GluImage> out;
    for (int level = 0; level <= levels; ++level) {
        if (current.width != w) current = scale_internal(current, channels, w, 1);
        out.push_back(narrow_rounded(current, image, channels));
        if (w > 1) w /= 2;
    }
    return out;
}

GluImage glu_scale_image(const GluImage& image, unsigned channels, int width_out, int height_out) {
    const Image16 scaled = scale_internal(widen(image), channels, width_out, height_out);
    GluImage out{width_out, height_out, {}};
    out.pixels.resize(scaled.pixels.size());
    const Rgba8 fill = image.pixels.empty() ? Rgba8{} : image.pixels[0];
    for (std::size_t i = 0; i < scaled.pixels.size(); ++i)
        for (int k = 0; k < 4; ++k)
            out.pixels[i][k] = has(channels, k) ? static_cast<std::uint8_t>(scaled.pixels[i][k] >> 8) : fill[k];
    return out;
}

}  // namespace glim::gl
