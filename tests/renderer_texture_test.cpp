// The sampling module (renderer/texture_sample.hpp) against llvmpipe itself: textured
// squares drawn through OSMesa under an orthographic projection, where each pixel's texture
// coordinates and each quad's level of detail are known, compared with what
// sample_texture and texture_environment compute for the same pixel. Plus the arithmetic
// the module documents, checked by hand.
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "renderer/texture_sample.hpp"
#include "tests/renderer_mesa_reference.hpp"
#include "tests/skip.hpp"

using namespace glim::render;
using glim::render::test::MesaReference;

namespace {

constexpr int view = 64;  // the square's size in pixels

GLenum wrap_enum(TexWrap w) {
    return w == TexWrap::repeat ? GL_REPEAT : w == TexWrap::clamp ? GL_CLAMP : GL_CLAMP_TO_EDGE;
}
GLenum filter_enum(TexFilter f) {
    static constexpr GLenum e[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                   GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    return e[static_cast<int>(f)];
}

/// A texture of random texels, with every level down to 1x1 (each random too, so that
/// a wrong level shows).
Texture random_texture(std::mt19937& rng, int dims, int w, int h) {
    Texture t;
    t.dimensions = dims;
    std::uniform_int_distribution<std::uint32_t> texel(0, 0xFFFFFFFFu);
    for (;;) {
        TextureLevel l{w, h, {}};
        for (int i = 0; i < w * h; ++i) l.texels.push_back(texel(rng));
        t.levels.push_back(l);
        if (w == 1 && h == 1) break;
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
    }
    t.border_color = {0.25f, 0.5f, 1.0f, 0.75f};
    return t;
}

void upload(const Texture& t) {
    const GLenum target = t.dimensions == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (std::size_t l = 0; l < t.levels.size(); ++l) {
        const TextureLevel& lv = t.levels[l];
        if (t.dimensions == 1)
            glTexImage1D(target, static_cast<GLint>(l), GL_RGBA, lv.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, lv.texels.data());
        else
            glTexImage2D(target, static_cast<GLint>(l), GL_RGBA, lv.width, lv.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         lv.texels.data());
    }
    glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap_enum(t.wrap_s)));
    glTexParameteri(target, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap_enum(t.wrap_t)));
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filter_enum(t.min_filter)));
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(filter_enum(t.mag_filter)));
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, &t.border_color[0]);
    glEnable(target);
}

/// The square [0, view]^2 with s = s0 + ds x, t = t0 + dt y at window (x, y).
struct Mapping {
    float s0, ds, t0, dt;
    float s(float x) const { return s0 + ds * x; }
    float t(float y) const { return t0 + dt * y; }
};

RGBA8 to_rgba8(const glm::vec4& c) {
    return {unorm8_from_float(c.r), unorm8_from_float(c.g), unorm8_from_float(c.b), unorm8_from_float(c.a)};
}

struct Differences {
    int pixels = 0, over1 = 0, max = 0;
};

Differences compare(MesaReference& mesa, const Texture& tex, const Mapping& m, const TextureUnit& unit,
                    const glm::vec4& color) {
    const Framebuffer fb = mesa.render_gl(view, view, [&] {
        glMatrixMode(GL_PROJECTION);
        glOrtho(0, view, 0, view, -1, 1);
        upload(tex);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
                  unit.env_mode == TexEnvMode::replace    ? GL_REPLACE
                  : unit.env_mode == TexEnvMode::modulate ? GL_MODULATE
                  : unit.env_mode == TexEnvMode::decal    ? GL_DECAL
                  : unit.env_mode == TexEnvMode::blend    ? GL_BLEND
                                                          : GL_ADD);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, &unit.env_color[0]);
        glColor4fv(&color[0]);
        glBegin(GL_QUADS);
        const float v = static_cast<float>(view);
        glTexCoord2f(m.s(0), m.t(0)); glVertex2f(0, 0);
        glTexCoord2f(m.s(v), m.t(0)); glVertex2f(v, 0);
        glTexCoord2f(m.s(v), m.t(v)); glVertex2f(v, v);
        glTexCoord2f(m.s(0), m.t(v)); glVertex2f(0, v);
        glEnd();
        glDisable(tex.dimensions == 1 ? GL_TEXTURE_1D : GL_TEXTURE_2D);
    });
    REQUIRE(fb.width == view);
    const TexLod lod = texture_lod(tex, m.ds, 0.0f, 0.0f, m.dt);
    Differences d;
    for (int y = 0; y < view; ++y)
        for (int x = 0; x < view; ++x) {
            const float s = m.s(static_cast<float>(x) + 0.5f), t = m.t(static_cast<float>(y) + 0.5f);
            const glm::vec4 c = texture_environment(unit, tex.format, color, sample_texture(tex, s, t, lod));
            const RGBA8 want = to_rgba8(c);
            const RGBA8 got = fb.at(x, y);
            const int diff = std::max({std::abs(want.r - got.r), std::abs(want.g - got.g), std::abs(want.b - got.b),
                                       std::abs(want.a - got.a)});
            ++d.pixels;
            d.over1 += diff > 1;
            d.max = std::max(d.max, diff);
            if (diff > 1 && std::getenv("GLIM_TEX_DEBUG") && d.over1 < 4)
                std::printf("  (%d, %d) s %.9g t %.9g: want %d %d %d %d got %d %d %d %d\n", x, y, s, t, want.r, want.g,
                            want.b, want.a, got.r, got.g, got.b, got.a);
        }
    return d;
}

}  // namespace

TEST_CASE("texture sampling equals llvmpipe's: wraps, filters, mipmap levels, 1D and 2D", "[renderer][mesa][texture]") {
    MesaReference mesa;
    if (!mesa.ok()) GLIM_SKIP("OSMesa cannot create a context here");
    std::mt19937 rng(2525);
    const TexWrap wraps[] = {TexWrap::repeat, TexWrap::clamp_to_edge, TexWrap::clamp};
    const TexFilter mins[] = {TexFilter::nearest, TexFilter::linear, TexFilter::nearest_mipmap_nearest,
                              TexFilter::linear_mipmap_nearest, TexFilter::nearest_mipmap_linear,
                              TexFilter::linear_mipmap_linear};
    // Texel steps per pixel from magnified (0.3) to minified by 2^3.3 (and s running backwards).
    const float scales[] = {0.3f, 0.75f, 1.0f, 1.6f, 2.9f, -5.0f, 10.0f};
    TextureUnit replace;
    replace.env_mode = TexEnvMode::replace;
    int cases = 0, over1 = 0, pixels = 0, worst = 0;
    for (int dims : {1, 2})
        for (TexWrap wrap : wraps)
            for (TexFilter min : mins)
                for (TexFilter mag : {TexFilter::nearest, TexFilter::linear})
                    for (float scale : scales) {
                        Texture tex = random_texture(rng, dims, 16, dims == 1 ? 1 : 8);
                        tex.wrap_s = tex.wrap_t = wrap;
                        tex.min_filter = min;
                        tex.mag_filter = mag;
                        const float w = 16.0f, h = dims == 1 ? 1.0f : 8.0f;
                        // From a little before the texture's start, to see the wrap; no pixel centre
                        // falls on a texel edge, where llvmpipe's interpolation rounding would decide.
                        const Mapping m{-0.1537f, 1.0123f * scale / w, -0.2113f, 0.8037f * scale / h};
                        const Differences d = compare(mesa, tex, m, replace, {1, 1, 1, 1});
                        INFO("dims " << dims << " wrap " << int(wrap) << " min " << int(min) << " mag " << int(mag)
                                     << " scale " << scale << ": " << d.over1 << " of " << d.pixels
                                     << " pixels differ by more than 1, max " << d.max);
                        CHECK(d.over1 * 1000 <= d.pixels);  // at most 0.1 % of a square
                        ++cases;
                        over1 += d.over1;
                        pixels += d.pixels;
                        worst = std::max(worst, d.max);
                    }
    std::printf("texture sampling vs llvmpipe: %d squares, %d of %d pixels differ by more than 1, max %d\n", cases,
                over1, pixels, worst);
}

TEST_CASE("texture environments equal llvmpipe's for every base format", "[renderer][mesa][texture]") {
    MesaReference mesa;
    if (!mesa.ok()) GLIM_SKIP("OSMesa cannot create a context here");
    std::mt19937 rng(2526);
    const TexEnvMode modes[] = {TexEnvMode::modulate, TexEnvMode::decal, TexEnvMode::replace, TexEnvMode::blend,
                                TexEnvMode::add};
    const TexFormat formats[] = {TexFormat::alpha, TexFormat::luminance, TexFormat::luminance_alpha,
                                 TexFormat::intensity, TexFormat::rgb, TexFormat::rgba};
    for (TexEnvMode mode : modes)
        for (TexFormat format : formats) {
            Texture tex = random_texture(rng, 2, 8, 8);
            tex.levels.resize(1);
            tex.format = format;
            tex.min_filter = tex.mag_filter = TexFilter::nearest;
            // The texels as the format keeps them (gl/ expands each base format so).
            for (std::uint32_t& t : tex.levels[0].texels) {
                const std::uint32_t r = t & 0xFFu, a = t >> 24;
                switch (format) {
                    case TexFormat::alpha: t = a << 24; break;
                    case TexFormat::luminance: t = r | r << 8 | r << 16 | 0xFF000000u; break;
                    case TexFormat::luminance_alpha: t = r | r << 8 | r << 16 | a << 24; break;
                    case TexFormat::intensity: t = r | r << 8 | r << 16 | r << 24; break;
                    case TexFormat::rgb: t |= 0xFF000000u; break;
                    case TexFormat::rgba: break;
                }
            }
            TextureUnit unit;
            unit.env_mode = mode;
            unit.env_color = {0.2f, 0.9f, 0.4f, 0.6f};
            static constexpr GLenum internal[] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
            const Differences result = [&] {
                // Uploaded in its own internal format: the reference must see the base format.
                const Framebuffer fb = mesa.render_gl(view, view, [&] {
                    glMatrixMode(GL_PROJECTION);
                    glOrtho(0, view, 0, view, -1, 1);
                    std::vector<std::uint32_t> rgba(tex.levels[0].texels.begin(), tex.levels[0].texels.end());
                    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
                    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal[static_cast<int>(format)]), 8, 8, 0,
                                 GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
                    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
                    glEnable(GL_TEXTURE_2D);
                    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE,
                              mode == TexEnvMode::replace    ? GL_REPLACE
                              : mode == TexEnvMode::modulate ? GL_MODULATE
                              : mode == TexEnvMode::decal    ? GL_DECAL
                              : mode == TexEnvMode::blend    ? GL_BLEND
                                                             : GL_ADD);
                    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, &unit.env_color[0]);
                    glBegin(GL_QUADS);
                    // One colour per vertex row: the fragment colour varies across the square.
                    glColor4f(0.9f, 0.3f, 0.6f, 0.8f); glTexCoord2f(0, 0); glVertex2f(0, 0);
                    glTexCoord2f(1, 0); glVertex2f(view, 0);
                    glColor4f(0.9f, 0.3f, 0.6f, 0.8f); glTexCoord2f(1, 1); glVertex2f(view, view);
                    glTexCoord2f(0, 1); glVertex2f(0, view);
                    glEnd();
                    glDisable(GL_TEXTURE_2D);
                });
                Differences d;
                const TexLod lod = texture_lod(tex, 1.0f / view, 0, 0, 1.0f / view);
                for (int y = 0; y < view; ++y)
                    for (int x = 0; x < view; ++x) {
                        const float s = (static_cast<float>(x) + 0.5f) / view, t = (static_cast<float>(y) + 0.5f) / view;
                        const glm::vec4 c = texture_environment(unit, format, {0.9f, 0.3f, 0.6f, 0.8f},
                                                                sample_texture(tex, s, t, lod));
                        const RGBA8 want = to_rgba8(c), got = fb.at(x, y);
                        const int diff = std::max({std::abs(want.r - got.r), std::abs(want.g - got.g),
                                                   std::abs(want.b - got.b), std::abs(want.a - got.a)});
                        ++d.pixels;
                        d.over1 += diff > 1;
                        d.max = std::max(d.max, diff);
                    }
                return d;
            }();
            INFO("mode " << int(mode) << " format " << int(format) << ": max difference " << result.max);
            CHECK(result.max <= 1);
        }
}

TEST_CASE("sampling arithmetic: 8-bit weights, GL_CLAMP's border, fast log2, level selection", "[renderer][texture]") {
    Texture t;
    t.dimensions = 1;
    t.levels.push_back({2, 1, {0xFF000000u, 0xFF0000FFu}});  // r: 0, 255
    t.wrap_s = TexWrap::clamp_to_edge;
    t.min_filter = t.mag_filter = TexFilter::linear;
    const TexLod mag;
    // s = 0.5: between the texel centres 0.25 and 0.75, c = round(256) - 128 = 128: weight 128/256.
    CHECK(sample_texture(t, 0.5f, 0, mag).r == Approx(128.0f / 255.0f));
    // s = 0.3: c = round(153.6) - 128 = 26, (26 * 255 + 128) >> 8 = 26.
    CHECK(sample_texture(t, 0.3f, 0, mag).r == Approx(26.0f / 255.0f));
    // GL_CLAMP at the left edge mixes half of the border colour in.
    t.wrap_s = TexWrap::clamp;
    t.border_color = {1, 1, 1, 1};
    CHECK(sample_texture(t, 0.0f, 0, mag).r == Approx(0.5f));
    t.wrap_s = TexWrap::clamp_to_edge;
    CHECK(sample_texture(t, 0.0f, 0, mag).r == Approx(0.0f));

    CHECK(fast_log2(1.0f) == 0.0f);
    CHECK(fast_log2(8.0f) == 3.0f);
    CHECK(fast_log2(3.0f) == 1.5f);  // 2^1 * 1.5: 1 + 0.5, not log2(3) = 1.585

    Texture m;
    m.levels = {{8, 8, std::vector<std::uint32_t>(64)}, {4, 4, std::vector<std::uint32_t>(16)},
                {2, 2, std::vector<std::uint32_t>(4)}, {1, 1, std::vector<std::uint32_t>(1)}};
    m.min_filter = TexFilter::linear_mipmap_linear;
    // 3 texels per pixel: rho^2 = 9, lambda = fast_log2(9) / 2 = (3 + 0.125) / 2.
    TexLod lod = texture_lod(m, 3.0f / 8, 0, 0, 3.0f / 8);
    CHECK_FALSE(lod.magnify);
    CHECK(lod.level0 == 1);
    CHECK(lod.level1 == 2);
    CHECK(lod.weight == Approx(0.5625f));
    m.min_filter = TexFilter::nearest_mipmap_nearest;
    lod = texture_lod(m, 3.0f / 8, 0, 0, 3.0f / 8);
    CHECK(lod.level0 == 2);  // floor(log2(3) + 0.5) = 2
    lod = texture_lod(m, 0.5f / 8, 0, 0, 0.5f / 8);
    CHECK(lod.magnify);
    lod = texture_lod(m, 100.0f, 0, 0, 0);
    CHECK(lod.level0 == 3);  // clamped to the last level
}
