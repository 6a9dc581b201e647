#include "renderer/texture_sample.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace glim::render {

namespace {

struct Rgba {
    int c[4];
};

Rgba unpack(std::uint32_t t) {
    return {{static_cast<int>(t & 0xFFu), static_cast<int>(t >> 8 & 0xFFu), static_cast<int>(t >> 16 & 0xFFu),
             static_cast<int>(t >> 24)}};
}

/// llvmpipe's 8-bit lerp: a + ((w (b - a) + 128) >> 8), w in [0, 255] (256 for a whole step).
int lerp8(int a, int b, int w) { return a + ((w * (b - a) + 128) >> 8); }

Rgba lerp8(const Rgba& a, const Rgba& b, int w) {
    Rgba r;
    for (int k = 0; k < 4; ++k) r.c[k] = lerp8(a.c[k], b.c[k], w);
    return r;
}

glm::vec4 to_float(const Rgba& r) {
    return {static_cast<float>(r.c[0]) / 255.0f, static_cast<float>(r.c[1]) / 255.0f,
            static_cast<float>(r.c[2]) / 255.0f, static_cast<float>(r.c[3]) / 255.0f};
}

int wrap_index(int i, int size, TexWrap wrap) {
    if (wrap == TexWrap::repeat) {
        const int m = i % size;
        return m < 0 ? m + size : m;
    }
    return std::clamp(i, 0, size - 1);
}

/// floor(v) as an int, saturated far outside any texture.
int floor_int(float v) {
    if (!(v > -1.0e9f)) return -1000000000;
    if (v > 1.0e9f) return 1000000000;
    return static_cast<int>(std::floor(v));
}

std::uint32_t texel(const TextureLevel& l, int x, int y) {
    return l.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(l.width) + static_cast<std::size_t>(x)];
}

// ---- the 8-bit path (REPEAT and CLAMP_TO_EDGE) ----

Rgba nearest8(const Texture& tex, const TextureLevel& l, float s, float t) {
    const int x = wrap_index(floor_int(s * static_cast<float>(l.width)), l.width, tex.wrap_s);
    const int y = tex.dimensions == 1 ? 0 : wrap_index(floor_int(t * static_cast<float>(l.height)), l.height, tex.wrap_t);
    return unpack(texel(l, x, y));
}

/// c = round(256 s W) - 128: the first texel c >> 8 and the weight c & 255.
void linear_coord8(float s, int size, TexWrap wrap, int& i0, int& i1, int& w) {
    const float scaled = s * 256.0f * static_cast<float>(size);
    const long c = (scaled > -1.0e9f && scaled < 1.0e9f ? std::lrint(scaled) : 0) - 128;
    i0 = wrap_index(static_cast<int>(c >> 8), size, wrap);
    i1 = wrap_index(static_cast<int>((c >> 8) + 1), size, wrap);
    w = static_cast<int>(c & 255);
}

Rgba linear8(const Texture& tex, const TextureLevel& l, float s, float t) {
    int x0, x1, ws;
    linear_coord8(s, l.width, tex.wrap_s, x0, x1, ws);
    if (tex.dimensions == 1) return lerp8(unpack(texel(l, x0, 0)), unpack(texel(l, x1, 0)), ws);
    int y0, y1, wt;
    linear_coord8(t, l.height, tex.wrap_t, y0, y1, wt);
    const Rgba row0 = lerp8(unpack(texel(l, x0, y0)), unpack(texel(l, x1, y0)), ws);
    const Rgba row1 = lerp8(unpack(texel(l, x0, y1)), unpack(texel(l, x1, y1)), ws);
    return lerp8(row0, row1, wt);
}

Rgba level8(const Texture& tex, int level, bool linear, float s, float t) {
    const TextureLevel& l = tex.levels[static_cast<std::size_t>(level)];
    return linear ? linear8(tex, l, s, t) : nearest8(tex, l, s, t);
}

// ---- the float path (a GL_CLAMP wrap) ----

/// The texel at (x, y), or the border colour outside the level (GL_CLAMP's linear filter).
glm::vec4 texel_or_border(const Texture& tex, const TextureLevel& l, int x, int y) {
    if (x < 0 || x >= l.width || y < 0 || y >= l.height) return tex.border_color;
    return to_float(unpack(texel(l, x, y)));
}

/// One axis of the float linear filter: the two texels' indices (before any border test)
/// and the weight of the second.
void linear_coordf(float s, int size, TexWrap wrap, int& i0, int& i1, float& w) {
    float u = s * static_cast<float>(size);
    if (wrap == TexWrap::clamp) u = std::clamp(u, 0.0f, static_cast<float>(size));
    u -= 0.5f;
    if (wrap == TexWrap::clamp_to_edge) u = std::clamp(u, 0.0f, static_cast<float>(size - 1));
    const int f = floor_int(u);
    w = u - static_cast<float>(f);
    i0 = f;
    i1 = f + 1;
    if (wrap == TexWrap::repeat) {
        i0 = wrap_index(i0, size, wrap);
        i1 = wrap_index(i1, size, wrap);
    } else if (wrap == TexWrap::clamp_to_edge) {
        i0 = std::clamp(i0, 0, size - 1);
        i1 = std::clamp(i1, 0, size - 1);
    }
}

glm::vec4 lerpf(const glm::vec4& a, const glm::vec4& b, float w) { return a + w * (b - a); }

glm::vec4 levelf(const Texture& tex, int level, bool linear, float s, float t) {
    const TextureLevel& l = tex.levels[static_cast<std::size_t>(level)];
    if (!linear) {
        // GL_CLAMP's nearest texel is CLAMP_TO_EDGE's.
        const int x = wrap_index(floor_int(s * static_cast<float>(l.width)), l.width, tex.wrap_s);
        const int y =
            tex.dimensions == 1 ? 0 : wrap_index(floor_int(t * static_cast<float>(l.height)), l.height, tex.wrap_t);
        return to_float(unpack(texel(l, x, y)));
    }
    int x0, x1;
    float ws;
    linear_coordf(s, l.width, tex.wrap_s, x0, x1, ws);
    if (tex.dimensions == 1) return lerpf(texel_or_border(tex, l, x0, 0), texel_or_border(tex, l, x1, 0), ws);
    int y0, y1;
    float wt;
    linear_coordf(t, l.height, tex.wrap_t, y0, y1, wt);
    const glm::vec4 row0 = lerpf(texel_or_border(tex, l, x0, y0), texel_or_border(tex, l, x1, y0), ws);
    const glm::vec4 row1 = lerpf(texel_or_border(tex, l, x0, y1), texel_or_border(tex, l, x1, y1), ws);
    return lerpf(row0, row1, wt);
}

bool mip_nearest(TexFilter f) { return f == TexFilter::nearest_mipmap_nearest || f == TexFilter::linear_mipmap_nearest; }
bool mip_linear(TexFilter f) { return f == TexFilter::nearest_mipmap_linear || f == TexFilter::linear_mipmap_linear; }
bool image_linear(TexFilter f) {
    return f == TexFilter::linear || f == TexFilter::linear_mipmap_nearest || f == TexFilter::linear_mipmap_linear;
}

}  // namespace

float fast_log2(float x) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    const int exponent = static_cast<int>(bits >> 23 & 0xFFu) - 127;
    const float mantissa = std::bit_cast<float>((bits & 0x007FFFFFu) | 0x3F800000u);  // in [1, 2)
    return static_cast<float>(exponent) + (mantissa - 1.0f);
}

TexLod texture_lod(const Texture& tex, float dsdx, float dtdx, float dsdy, float dtdy) {
    TexLod lod;
    if (tex.levels.empty()) return lod;
    const float w = static_cast<float>(tex.levels[0].width), h = static_cast<float>(tex.levels[0].height);
    const float sx = dsdx * w, sy = dsdy * w;
    const float tx = tex.dimensions == 1 ? 0.0f : dtdx * h, ty = tex.dimensions == 1 ? 0.0f : dtdy * h;
    const float rho2 = std::max(sx * sx + tx * tx, sy * sy + ty * ty);
    const int last = static_cast<int>(tex.levels.size()) - 1;
    if (!(rho2 > 0.0f) || !std::isfinite(rho2)) {
        // No change across the quad (or an overflow): magnified, or the last level.
        lod.magnify = !(rho2 > 0.0f);
        lod.level0 = lod.level1 = lod.magnify ? 0 : last;
        return lod;
    }
    if (mip_nearest(tex.min_filter)) {
        // llvmpipe's integer path: floor(log2(rho) + 1/2) from the exponent of rho * sqrt(2).
        const float rho = std::sqrt(rho2);
        lod.magnify = !(rho > 1.0f);
        const int e = static_cast<int>(std::bit_cast<std::uint32_t>(rho * 1.41421356f) >> 23 & 0xFFu) - 127;
        lod.level0 = lod.level1 = std::clamp(e, 0, last);
        return lod;
    }
    const float lambda = 0.5f * fast_log2(rho2);
    lod.magnify = !(lambda > 0.0f);
    if (lod.magnify || !mip_linear(tex.min_filter)) return lod;
    const float clamped = std::min(lambda, static_cast<float>(last));
    const int level = static_cast<int>(std::floor(clamped));
    lod.level0 = level;
    lod.level1 = std::min(level + 1, last);
    lod.weight = level >= last ? 0.0f : clamped - static_cast<float>(level);
    return lod;
}

glm::vec4 sample_texture(const Texture& tex, float s, float t, const TexLod& lod) {
    if (tex.levels.empty()) return {1, 1, 1, 1};
    const TexFilter filter = lod.magnify ? tex.mag_filter : tex.min_filter;
    const bool linear = image_linear(filter);
    const bool two_levels = !lod.magnify && mip_linear(filter) && lod.level1 != lod.level0;
    const bool float_path = tex.wrap_s == TexWrap::clamp || (tex.dimensions == 2 && tex.wrap_t == TexWrap::clamp);
    if (float_path) {
        const glm::vec4 a = levelf(tex, lod.level0, linear, s, t);
        if (!two_levels) return a;
        return lerpf(a, levelf(tex, lod.level1, linear, s, t), lod.weight);
    }
    const Rgba a = level8(tex, lod.level0, linear, s, t);
    if (!two_levels) return to_float(a);
    const int w = static_cast<int>(lod.weight * 256.0f);  // truncated to 8 bits
    return to_float(lerp8(a, level8(tex, lod.level1, linear, s, t), w));
}

glm::vec4 texture_environment(const TextureUnit& unit, TexFormat format, const glm::vec4& f, const glm::vec4& t) {
    using F = TexFormat;
    const bool has_rgb = format != F::alpha;
    const bool has_alpha = format == F::alpha || format == F::luminance_alpha || format == F::intensity || format == F::rgba;
    const auto mix = [](float a, float b, float w) { return a + w * (b - a); };
    glm::vec4 out = f;
    switch (unit.env_mode) {
        case TexEnvMode::replace:
            if (has_rgb) out.r = t.r, out.g = t.g, out.b = t.b;
            if (has_alpha) out.a = t.a;
            break;
        case TexEnvMode::modulate:
            if (has_rgb) out.r = f.r * t.r, out.g = f.g * t.g, out.b = f.b * t.b;
            if (has_alpha) out.a = f.a * t.a;
            break;
        case TexEnvMode::decal:
            // Defined for RGB and RGBA only; Mesa leaves the fragment as it is for the others.
            if (format == F::rgb) out.r = t.r, out.g = t.g, out.b = t.b;
            if (format == F::rgba)
                for (int k = 0; k < 3; ++k) out[k] = mix(f[k], t[k], t.a);
            break;
        case TexEnvMode::blend:
            if (has_rgb)
                for (int k = 0; k < 3; ++k) out[k] = mix(f[k], unit.env_color[k], t[k]);
            if (format == F::intensity) out.a = mix(f.a, unit.env_color.a, t.a);
            else if (has_alpha) out.a = f.a * t.a;
            break;
        case TexEnvMode::add:
            if (has_rgb)
                for (int k = 0; k < 3; ++k) out[k] = std::min(f[k] + t[k], 1.0f);
            if (format == F::intensity) out.a = std::min(f.a + t.a, 1.0f);
            else if (has_alpha) out.a = f.a * t.a;
            break;
    }
    return out;
}

}  // namespace glim::render
