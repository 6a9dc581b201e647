// GlContext's texturing (GL 1.x sections 3.6.1, 3.8, 2.10.4 and 1.1's texture objects):
// names and bindings, images and their levels, parameters, the texture environment, texture
// coordinates and their generation. A batch draws with a copy of its texture in the Scene,
// made when a draw first uses that version of the texture object. Errors follow Mesa's.
#include <algorithm>
#include <bit>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

constexpr std::string_view in_begin_end = "not allowed between glBegin and glEnd";
constexpr std::string_view non_finite = "glim rejects NaN and infinite values in GL calls";

bool all_finite(const float* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

bool is_texture_target(GLenum target) { return target == GL_TEXTURE_1D || target == GL_TEXTURE_2D; }

/// The base format of a GL 1.x internal format (1-4 are GL 1.0's component counts), or false.
bool base_format_of(std::int32_t internal, render::TexFormat& out) {
    using F = render::TexFormat;
    switch (static_cast<GLenum>(internal)) {
        case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16: out = F::alpha; return true;
        case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
            out = F::luminance;
            return true;
        case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2:
        case GL_LUMINANCE8_ALPHA8: case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12:
        case GL_LUMINANCE16_ALPHA16:
            out = F::luminance_alpha;
            return true;
        case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
            out = F::intensity;
            return true;
        case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
        case GL_RGB16:
            out = F::rgb;
            return true;
        case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
        case GL_RGBA12: case GL_RGBA16:
            out = F::rgba;
            return true;
        default: return false;
    }
}

/// A client pixel as the base format keeps it (GL 1.x table 3.15), expanded to RGBA
/// as table 3.21 reads it back, packed r | g << 8 | b << 16 | a << 24.
std::uint32_t texel_of(std::uint32_t rgba, render::TexFormat f) {
    const std::uint32_t r = rgba & 0xFFu, g = rgba >> 8 & 0xFFu, b = rgba >> 16 & 0xFFu, a = rgba >> 24;
    using F = render::TexFormat;
    switch (f) {
        case F::alpha: return a << 24;
        case F::luminance: return r | r << 8 | r << 16 | 0xFF000000u;
        case F::luminance_alpha: return r | r << 8 | r << 16 | a << 24;
        case F::intensity: return r | r << 8 | r << 16 | r << 24;
        case F::rgb: return r | g << 8 | b << 16 | 0xFF000000u;
        case F::rgba: return rgba;
    }
    return rgba;
}

/// floor(log2(size)) for size >= 1.
int log2_floor(int size) { return std::bit_width(static_cast<unsigned>(size)) - 1; }

bool wrap_of(float v, render::TexWrap& out) {
    const auto e = static_cast<GLenum>(v);
    if (static_cast<float>(e) != v) return false;
    switch (e) {
        case GL_REPEAT: out = render::TexWrap::repeat; return true;
        case GL_CLAMP: out = render::TexWrap::clamp; return true;
        case GL_CLAMP_TO_EDGE: out = render::TexWrap::clamp_to_edge; return true;
        default: return false;
    }
}

bool filter_of(float v, render::TexFilter& out) {
    using F = render::TexFilter;
    const auto e = static_cast<GLenum>(v);
    if (static_cast<float>(e) != v) return false;
    switch (e) {
        case GL_NEAREST: out = F::nearest; return true;
        case GL_LINEAR: out = F::linear; return true;
        case GL_NEAREST_MIPMAP_NEAREST: out = F::nearest_mipmap_nearest; return true;
        case GL_LINEAR_MIPMAP_NEAREST: out = F::linear_mipmap_nearest; return true;
        case GL_NEAREST_MIPMAP_LINEAR: out = F::nearest_mipmap_linear; return true;
        case GL_LINEAR_MIPMAP_LINEAR: out = F::linear_mipmap_linear; return true;
        default: return false;
    }
}

GLenum wrap_enum(render::TexWrap w) {
    return w == render::TexWrap::repeat ? GL_REPEAT : w == render::TexWrap::clamp ? GL_CLAMP : GL_CLAMP_TO_EDGE;
}
GLenum filter_enum(render::TexFilter f) {
    static constexpr GLenum e[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                   GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    return e[static_cast<int>(f)];
}
GLenum env_enum(render::TexEnvMode m) {
    static constexpr GLenum e[] = {GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND, GL_ADD};
    return e[static_cast<int>(m)];
}

bool uses_mipmaps(render::TexFilter f) { return f != render::TexFilter::nearest && f != render::TexFilter::linear; }

/// GL 1.x section 3.8.10 (with GL 1.2's base and maximum level): the levels a texture
/// samples, each half the one before, all of one internal format; false if incomplete.
bool complete_levels(const TextureObject& t, int& first, int& last) {
    first = t.base_level;
    if (first >= static_cast<int>(t.levels.size()) || !t.levels[first].defined()) return false;
    const TextureImage& base = t.levels[first];
    if (!uses_mipmaps(t.min_filter)) {
        last = first;
        return true;
    }
    const int q = first + log2_floor(std::max(base.width, base.height));
    last = std::min(q, t.max_level);
    if (last < first) return false;
    int w = base.width, h = base.height;
    for (int l = first + 1; l <= last; ++l) {
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
        if (l >= static_cast<int>(t.levels.size())) return false;
        const TextureImage& im = t.levels[l];
        if (im.width != w || im.height != h || im.internal_format != base.internal_format) return false;
    }
    return true;
}

}  // namespace

// ---------------------------------------------------------------- names and binding

GlStatus GlContext::gen_textures(int n, std::span<std::uint32_t> names) {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (n < 0) return fail(GlError::invalid_value, "glGenTextures takes a count >= 0");
    for (int i = 0; i < n && i < static_cast<int>(names.size()); ++i) {
        const std::uint32_t name = textures_.next_name++;
        names[static_cast<std::size_t>(i)] = name;
        textures_.objects.emplace(name, TextureObject{});
    }
    return gl_ok;
}

GlStatus GlContext::delete_textures(std::span<const std::uint32_t> names) {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    for (std::uint32_t name : names) {
        if (name == 0) continue;
        auto it = textures_.objects.find(name);
        if (it == textures_.objects.end()) continue;
        for (const TextureImage& im : it->second.levels) textures_.stored_texels -= im.texels.size();
        textures_.objects.erase(it);
        // A deleted texture that was bound leaves the default texture bound (GL 1.1 section 3.8.12).
        if (textures_.bound_1d == name) textures_.bound_1d = 0;
        if (textures_.bound_2d == name) textures_.bound_2d = 0;
    }
    return gl_ok;
}

GlStatus GlContext::bind_texture(GLenum target, std::uint32_t name) {
    if (GlStatus s; compiled_only(s, ListOp::bind_texture, target, name)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (!is_texture_target(target)) return fail(GlError::invalid_enum, "glBindTexture takes GL_TEXTURE_1D or GL_TEXTURE_2D");
    if (name != 0) {
        // Binding an unused name creates the object (GL 1.1), whose dimensionality it fixes.
        TextureObject& t = textures_.objects[name];
        if (t.target != 0 && t.target != target)
            return fail(GlError::invalid_operation, "this texture was first bound to the other target (1D against 2D)");
        t.target = target;
        textures_.next_name = std::max(textures_.next_name, name + 1);
    }
    (target == GL_TEXTURE_1D ? textures_.bound_1d : textures_.bound_2d) = name;
    return gl_ok;
}

GlStatus GlContext::is_texture(std::uint32_t name, bool& out) const {
    out = false;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    // glGenTextures reserves a name; it becomes a texture when first bound.
    const auto it = textures_.objects.find(name);
    out = name != 0 && it != textures_.objects.end() && it->second.target != 0;
    return gl_ok;
}

TextureObject* GlContext::bound_texture(GLenum target) {
    const std::uint32_t name = target == GL_TEXTURE_1D ? textures_.bound_1d : textures_.bound_2d;
    if (name == 0) return target == GL_TEXTURE_1D ? &textures_.default_1d : &textures_.default_2d;
    return &textures_.objects[name];
}
const TextureObject* GlContext::bound_texture(GLenum target) const {
    const std::uint32_t name = target == GL_TEXTURE_1D ? textures_.bound_1d : textures_.bound_2d;
    if (name == 0) return target == GL_TEXTURE_1D ? &textures_.default_1d : &textures_.default_2d;
    const auto it = textures_.objects.find(name);
    return it == textures_.objects.end() ? nullptr : &it->second;
}

// ---------------------------------------------------------------- pixel store

GlStatus GlContext::pixel_store(GLenum pname, float value) {
    // Client state: executed at once, never compiled (GL 1.x section 5.4).
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (!std::isfinite(value)) return fail(GlError::invalid_value, non_finite);
    PixelStore& u = textures_.unpack;
    PixelStore& p = textures_.pack;
    const bool unpack = pname == GL_UNPACK_ALIGNMENT || pname == GL_UNPACK_ROW_LENGTH || pname == GL_UNPACK_SKIP_PIXELS ||
                        pname == GL_UNPACK_SKIP_ROWS || pname == GL_UNPACK_SWAP_BYTES || pname == GL_UNPACK_LSB_FIRST;
    PixelStore& s = unpack ? u : p;
    // GL rounds a float parameter to the nearest integer (section 3.6.1).
    const double rounded = std::nearbyint(static_cast<double>(value));
    const int iv = rounded > 2147483647.0 ? INT32_MAX : rounded < -2147483648.0 ? INT32_MIN : static_cast<int>(rounded);
    switch (pname) {
        case GL_UNPACK_ALIGNMENT: case GL_PACK_ALIGNMENT:
            if (iv != 1 && iv != 2 && iv != 4 && iv != 8)
                return fail(GlError::invalid_value, "the alignment must be 1, 2, 4 or 8");
            s.alignment = iv;
            return gl_ok;
        case GL_UNPACK_ROW_LENGTH: case GL_PACK_ROW_LENGTH:
        case GL_UNPACK_SKIP_PIXELS: case GL_PACK_SKIP_PIXELS:
        case GL_UNPACK_SKIP_ROWS: case GL_PACK_SKIP_ROWS:
            if (iv < 0) return fail(GlError::invalid_value, "row length and skips must be >= 0");
            if (pname == GL_UNPACK_ROW_LENGTH || pname == GL_PACK_ROW_LENGTH) s.row_length = iv;
            else if (pname == GL_UNPACK_SKIP_PIXELS || pname == GL_PACK_SKIP_PIXELS) s.skip_pixels = iv;
            else s.skip_rows = iv;
            return gl_ok;
        case GL_UNPACK_SWAP_BYTES: case GL_PACK_SWAP_BYTES: s.swap_bytes = value != 0; return gl_ok;
        case GL_UNPACK_LSB_FIRST: case GL_PACK_LSB_FIRST: s.lsb_first = value != 0; return gl_ok;
        case GL_UNPACK_IMAGE_HEIGHT: case GL_UNPACK_SKIP_IMAGES: case GL_PACK_IMAGE_HEIGHT: case GL_PACK_SKIP_IMAGES:
            if (iv < 0) return fail(GlError::invalid_value, "image height and skips must be >= 0");
            if (iv == 0) return gl_ok;  // 3D images only; glim has none
            return fail(GlError::unsupported, "3D pixel store modes are valid GL but glim has no 3D textures");
        default: return fail(GlError::invalid_enum, "not a glPixelStore parameter");
    }
}

// ---------------------------------------------------------------- images

GlStatus GlContext::tex_image(GLenum target, int level, std::int32_t internal_format, int width, int height,
                              int border, GLenum format, GLenum type, std::span<const std::uint32_t> pixels) {
    if (GlStatus s; compiled_only(s, ListOp::tex_image, target, level, internal_format, width, height, border, format,
                                  type,
                                  std::span<const std::int32_t>(reinterpret_cast<const std::int32_t*>(pixels.data()),
                                                                pixels.size())))
        return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D)
        return fail(GlError::unsupported, "proxy textures are valid GL but glim does not implement them yet");
    if (!is_texture_target(target)) return fail(GlError::invalid_enum, "the target must be GL_TEXTURE_1D or GL_TEXTURE_2D");
    if (GlStatus s = check_pixel_format(format, type); !s) return s;
    render::TexFormat base;
    if (!base_format_of(internal_format, base))
        return fail(GlError::invalid_value, "not a GL 1.x internal format (1-4, GL_RGB, GL_RGBA8, GL_LUMINANCE, ...)");
    if (level < 0 || level > log2_floor(max_texture_size))
        return fail(GlError::invalid_value, "the level must be between 0 and 14 (log2 of GL_MAX_TEXTURE_SIZE)");
    if (border != 0 && border != 1) return fail(GlError::invalid_value, "the border must be 0 or 1");
    const int limit = (max_texture_size >> level) + 2 * border;
    if (width < 2 * border || width > limit || height < 2 * border || height > limit)
        return fail(GlError::invalid_value, "the size is negative or beyond GL_MAX_TEXTURE_SIZE (16384) at this level");
    const int w = width - 2 * border, h = height - 2 * border;
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (!pixels.empty() && pixels.size() != count)
        return fail(GlError::invalid_value, "internal: the image holds a different number of pixels than its size");
    TextureObject& t = *bound_texture(target);
    if (level >= static_cast<int>(t.levels.size())) t.levels.resize(static_cast<std::size_t>(level) + 1);
    TextureImage& im = t.levels[static_cast<std::size_t>(level)];
    const std::size_t stored = textures_.stored_texels - im.texels.size() + static_cast<std::size_t>(w) * h;
    if (stored > limits_.max_texels)
        return fail(GlError::out_of_memory, "the textures exceed glim's limit on texture memory (64 Mtexels in all)");
    im.width = w;
    im.height = h;
    im.internal_format = static_cast<GLenum>(internal_format);
    im.format = base;
    // Mesa's state tracker strips the border (gallium has no texture borders); an image
    // without pixels is defined, and undefined texels read as 0.
    im.texels.assign(static_cast<std::size_t>(w) * h, 0);
    if (!pixels.empty())
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                im.texels[static_cast<std::size_t>(y) * w + x] =
                    texel_of(pixels[static_cast<std::size_t>(y + border) * width + x + border], base);
    textures_.stored_texels = stored;
    t.scene_texture = -1;
    return gl_ok;
}

GlStatus GlContext::tex_sub_image(GLenum target, int level, int xoffset, int yoffset, int width, int height,
                                  GLenum format, GLenum type, std::span<const std::uint32_t> pixels) {
    if (GlStatus s;
        compiled_only(s, ListOp::tex_sub_image, target, level, xoffset, yoffset, width, height, format, type,
                      std::span<const std::int32_t>(reinterpret_cast<const std::int32_t*>(pixels.data()), pixels.size())))
        return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (!is_texture_target(target)) return fail(GlError::invalid_enum, "the target must be GL_TEXTURE_1D or GL_TEXTURE_2D");
    if (GlStatus s = check_pixel_format(format, type); !s) return s;
    if (level < 0 || level > log2_floor(max_texture_size))
        return fail(GlError::invalid_value, "the level must be between 0 and 14 (log2 of GL_MAX_TEXTURE_SIZE)");
    TextureObject& t = *bound_texture(target);
    if (level >= static_cast<int>(t.levels.size()) || !t.levels[static_cast<std::size_t>(level)].defined())
        return fail(GlError::invalid_operation, "this level has no image yet (glTexImage defines it)");
    TextureImage& im = t.levels[static_cast<std::size_t>(level)];
    if (width < 0 || height < 0 || xoffset < 0 || yoffset < 0 || xoffset > im.width - width ||
        yoffset > im.height - height)
        return fail(GlError::invalid_value, "the rectangle is not inside the level's image");
    if (pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        return width == 0 || height == 0 ? gl_ok : fail(GlError::invalid_value, "internal: the pixels do not match the size");
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            im.texels[static_cast<std::size_t>(y + yoffset) * im.width + x + xoffset] =
                texel_of(pixels[static_cast<std::size_t>(y) * width + x], im.format);
    t.scene_texture = -1;
    return gl_ok;
}

// ---------------------------------------------------------------- parameters

int GlContext::tex_parameter_value_count(GLenum pname) {
    switch (pname) {
        case GL_TEXTURE_BORDER_COLOR: return 4;
        case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R: case GL_TEXTURE_MIN_FILTER:
        case GL_TEXTURE_MAG_FILTER: case GL_TEXTURE_PRIORITY: case GL_TEXTURE_BASE_LEVEL: case GL_TEXTURE_MAX_LEVEL:
        case GL_TEXTURE_MIN_LOD: case GL_TEXTURE_MAX_LOD: case GL_GENERATE_MIPMAP: case GL_TEXTURE_LOD_BIAS:
            return 1;
        default: return 0;
    }
}

GlStatus GlContext::tex_parameter(GLenum target, GLenum pname, const float* v, int count) {
    if (GlStatus s; compiled_only(s, ListOp::tex_parameter, target, pname, ListFloats{v, count})) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (!is_texture_target(target)) return fail(GlError::invalid_enum, "the target must be GL_TEXTURE_1D or GL_TEXTURE_2D");
    const int needed = tex_parameter_value_count(pname);
    if (needed == 0) return fail(GlError::invalid_enum, "not a glTexParameter parameter");
    if (count < needed) return fail(GlError::invalid_enum, "GL_TEXTURE_BORDER_COLOR takes a vector: use glTexParameterfv");
    if (!all_finite(v, needed)) return fail(GlError::invalid_value, non_finite);
    TextureObject& t = *bound_texture(target);
    switch (pname) {
        case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R: {
            render::TexWrap w;
            if (!wrap_of(v[0], w)) {
                const auto e = static_cast<GLenum>(v[0]);
                if (e == GL_CLAMP_TO_BORDER || e == GL_MIRRORED_REPEAT)
                    return fail(GlError::unsupported, "GL_CLAMP_TO_BORDER and GL_MIRRORED_REPEAT are valid GL but glim does not implement them yet");
                return fail(GlError::invalid_enum, "the wrap mode must be GL_REPEAT, GL_CLAMP or GL_CLAMP_TO_EDGE");
            }
            if (pname == GL_TEXTURE_WRAP_S) t.wrap_s = w;
            else if (pname == GL_TEXTURE_WRAP_T) t.wrap_t = w;
            break;
        }
        case GL_TEXTURE_MIN_FILTER: {
            if (!filter_of(v[0], t.min_filter))
                return fail(GlError::invalid_enum, "GL_TEXTURE_MIN_FILTER takes GL_NEAREST, GL_LINEAR or a mipmap filter");
            break;
        }
        case GL_TEXTURE_MAG_FILTER: {
            render::TexFilter f;
            if (!filter_of(v[0], f) || uses_mipmaps(f))
                return fail(GlError::invalid_enum, "GL_TEXTURE_MAG_FILTER takes GL_NEAREST or GL_LINEAR");
            t.mag_filter = f;
            break;
        }
        case GL_TEXTURE_BORDER_COLOR:
            for (int k = 0; k < 4; ++k) t.border_color[k] = std::clamp(v[k], 0.0f, 1.0f);
            break;
        case GL_TEXTURE_PRIORITY: t.priority = std::clamp(v[0], 0.0f, 1.0f); return gl_ok;
        case GL_TEXTURE_BASE_LEVEL: case GL_TEXTURE_MAX_LEVEL:
            if (v[0] < 0) return fail(GlError::invalid_value, "the base and maximum levels must be >= 0");
            (pname == GL_TEXTURE_BASE_LEVEL ? t.base_level : t.max_level) =
                static_cast<int>(std::min(v[0], 1000.0f));
            break;
        case GL_TEXTURE_MIN_LOD: case GL_TEXTURE_MAX_LOD: case GL_TEXTURE_LOD_BIAS: case GL_GENERATE_MIPMAP: {
            const float fallback = pname == GL_TEXTURE_MIN_LOD ? -1000.0f : pname == GL_TEXTURE_MAX_LOD ? 1000.0f : 0.0f;
            if (v[0] == fallback) return gl_ok;
            return fail(GlError::unsupported, "LOD clamps, LOD bias and GL_GENERATE_MIPMAP are valid GL but glim does not implement them yet");
        }
    }
    t.scene_texture = -1;
    return gl_ok;
}

int GlContext::tex_env_value_count(GLenum pname) {
    return pname == GL_TEXTURE_ENV_COLOR ? 4 : pname == GL_TEXTURE_ENV_MODE ? 1 : 0;
}

GlStatus GlContext::tex_env(GLenum target, GLenum pname, const float* v, int count) {
    if (GlStatus s; compiled_only(s, ListOp::tex_env, target, pname, ListFloats{v, count})) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (target != GL_TEXTURE_ENV) return fail(GlError::invalid_enum, "glTexEnv's target must be GL_TEXTURE_ENV");
    const int needed = tex_env_value_count(pname);
    if (needed == 0) return fail(GlError::invalid_enum, "glTexEnv takes GL_TEXTURE_ENV_MODE or GL_TEXTURE_ENV_COLOR");
    if (count < needed) return fail(GlError::invalid_enum, "GL_TEXTURE_ENV_COLOR takes a vector: use glTexEnvfv");
    if (!all_finite(v, needed)) return fail(GlError::invalid_value, non_finite);
    render::TextureUnit& u = state_.texture_unit;
    if (pname == GL_TEXTURE_ENV_COLOR) {
        for (int k = 0; k < 4; ++k) u.env_color[k] = std::clamp(v[k], 0.0f, 1.0f);
    } else {
        using M = render::TexEnvMode;
        switch (static_cast<GLenum>(v[0])) {
            case GL_MODULATE: u.env_mode = M::modulate; break;
            case GL_DECAL: u.env_mode = M::decal; break;
            case GL_REPLACE: u.env_mode = M::replace; break;
            case GL_BLEND: u.env_mode = M::blend; break;
            case GL_ADD: u.env_mode = M::add; break;
            case GL_COMBINE:
                return fail(GlError::unsupported, "GL_COMBINE is valid GL but glim does not implement it yet");
            default: return fail(GlError::invalid_enum, "the mode must be GL_MODULATE, GL_DECAL, GL_REPLACE, GL_BLEND or GL_ADD");
        }
    }
    state_changed();
    return gl_ok;
}

// ---------------------------------------------------------------- texture coordinates

int GlContext::tex_gen_value_count(GLenum pname) {
    return pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE ? 4 : pname == GL_TEXTURE_GEN_MODE ? 1 : 0;
}

GlStatus GlContext::tex_gen(GLenum coord, GLenum pname, const float* v, int count) {
    if (GlStatus s; compiled_only(s, ListOp::tex_gen, coord, pname, ListFloats{v, count})) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (coord < GL_S || coord > GL_Q) return fail(GlError::invalid_enum, "the coordinate must be GL_S, GL_T, GL_R or GL_Q");
    const int needed = tex_gen_value_count(pname);
    if (needed == 0) return fail(GlError::invalid_enum, "glTexGen takes GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE or GL_EYE_PLANE");
    if (count < needed) return fail(GlError::invalid_enum, "the planes take a vector: use glTexGenfv");
    if (!all_finite(v, needed)) return fail(GlError::invalid_value, non_finite);
    TexGenCoord& g = textures_.gen[coord - GL_S];
    if (pname == GL_TEXTURE_GEN_MODE) {
        const auto mode = static_cast<GLenum>(v[0]);
        if (mode != GL_OBJECT_LINEAR && mode != GL_EYE_LINEAR && mode != GL_SPHERE_MAP)
            return fail(mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP ? GlError::unsupported : GlError::invalid_enum,
                        "the mode must be GL_OBJECT_LINEAR, GL_EYE_LINEAR or GL_SPHERE_MAP");
        if (mode == GL_SPHERE_MAP && coord >= GL_R)
            return fail(GlError::invalid_enum, "GL_SPHERE_MAP generates only s and t");
        g.mode = mode;
    } else if (pname == GL_OBJECT_PLANE) {
        g.object_plane = {v[0], v[1], v[2], v[3]};
    } else {
        // Stored in eye space: the plane times the inverse of the modelview current now.
        const glm::mat4 inv = glm::inverse(eye_from_object());
        g.eye_plane = glm::vec4(v[0], v[1], v[2], v[3]) * inv;
    }
    return gl_ok;
}

GlStatus GlContext::tex_coord(float s, float t, float r, float q) {
    if (GlStatus st; compiled_only(st, ListOp::tex_coord, s, t, r, q)) return st;
    const float v[4] = {s, t, r, q};
    if (!all_finite(v, 4)) return fail(GlError::invalid_value, non_finite);
    textures_.current_texcoord = {s, t, r, q};
    return gl_ok;
}

glm::vec4 GlContext::vertex_texcoord(const glm::vec4& object, const glm::vec4& eye) const {
    glm::vec4 tc = textures_.current_texcoord;
    bool sphere = false;
    for (int c = 0; c < 4; ++c) {
        const TexGenCoord& g = textures_.gen[c];
        if (!g.enabled) continue;
        if (g.mode == GL_OBJECT_LINEAR) tc[c] = glm::dot(g.object_plane, object);
        else if (g.mode == GL_EYE_LINEAR) tc[c] = glm::dot(g.eye_plane, eye);
        else sphere = true;
    }
    if (sphere) {
        // Mesa's build_sphere_texgen: u the unit eye direction, n the eye normal as lighting
        // sees it, r = u - 2 (n.u) n, m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2).
        glm::vec3 u(eye);
        const float len2 = glm::dot(u, u);
        if (len2 > 0) u *= 1.0f / std::sqrt(len2);
        const glm::vec3 n = n_eye_;
        const glm::vec3 r = u - 2.0f * glm::dot(n, u) * n;
        const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
        const float inv = m > 0 ? 1.0f / m : 0.0f;
        for (int c = 0; c < 2; ++c)
            if (textures_.gen[c].enabled && textures_.gen[c].mode == GL_SPHERE_MAP) tc[c] = r[c] * inv + 0.5f;
    }
    return texture_.back() * tc;
}

// ---------------------------------------------------------------- drawing

void GlContext::update_texture_unit() {
    std::int32_t index = -1;
    const GLenum target = textures_.enabled_2d ? GL_TEXTURE_2D : textures_.enabled_1d ? GL_TEXTURE_1D : 0;
    if (target != 0) {
        TextureObject& t = *bound_texture(target);
        int first = 0, last = 0;
        // An incomplete texture disables texturing for the unit, as Mesa's fixed function does.
        if (complete_levels(t, first, last)) {
            if (t.scene_texture < 0) {
                render::Texture copy;
                copy.dimensions = target == GL_TEXTURE_1D ? 1 : 2;
                copy.format = t.levels[static_cast<std::size_t>(first)].format;
                for (int l = first; l <= last; ++l) {
                    const TextureImage& im = t.levels[static_cast<std::size_t>(l)];
                    copy.levels.push_back({im.width, copy.dimensions == 1 ? 1 : im.height, im.texels});
                }
                copy.wrap_s = t.wrap_s;
                copy.wrap_t = t.wrap_t;
                copy.min_filter = t.min_filter;
                copy.mag_filter = t.mag_filter;
                copy.border_color = t.border_color;
                scene_.textures.push_back(std::move(copy));
                t.scene_texture = static_cast<std::int32_t>(scene_.textures.size() - 1);
            }
            index = t.scene_texture;
        }
    }
    if (index != state_.texture_unit.texture) {
        state_.texture_unit.texture = index;
        state_changed();
    }
    if (index >= 0 && !textures_.store_texcoords) {
        render::VertexArrays& va = scene_.vertices;
        textures_.store_texcoords = true;
        va.texcoord.reserve(va.position_eye.capacity());
        va.texcoord.resize(va.size(), glm::vec4(0, 0, 0, 1));
    }
}

// ---------------------------------------------------------------- queries

GlStatus GlContext::get_tex_parameter(GLenum target, GLenum pname, float* out, int& count) const {
    if (!is_texture_target(target)) return fail(GlError::invalid_enum, "the target must be GL_TEXTURE_1D or GL_TEXTURE_2D");
    const TextureObject* t = bound_texture(target);
    if (!t) return fail(GlError::invalid_operation, "no texture is bound");
    count = 1;
    switch (pname) {
        case GL_TEXTURE_WRAP_S: out[0] = float(wrap_enum(t->wrap_s)); break;
        case GL_TEXTURE_WRAP_T: out[0] = float(wrap_enum(t->wrap_t)); break;
        case GL_TEXTURE_MIN_FILTER: out[0] = float(filter_enum(t->min_filter)); break;
        case GL_TEXTURE_MAG_FILTER: out[0] = float(filter_enum(t->mag_filter)); break;
        case GL_TEXTURE_PRIORITY: out[0] = t->priority; break;
        case GL_TEXTURE_RESIDENT: out[0] = 1; break;
        case GL_TEXTURE_BASE_LEVEL: out[0] = float(t->base_level); break;
        case GL_TEXTURE_MAX_LEVEL: out[0] = float(t->max_level); break;
        case GL_TEXTURE_BORDER_COLOR:
            for (int k = 0; k < 4; ++k) out[k] = t->border_color[k];
            count = 4;
            break;
        default: return fail(GlError::invalid_enum, "not a glGetTexParameter parameter");
    }
    return gl_ok;
}

GlStatus GlContext::get_tex_level_parameter(GLenum target, int level, GLenum pname, float* out, int& count) const {
    if (!is_texture_target(target)) return fail(GlError::invalid_enum, "the target must be GL_TEXTURE_1D or GL_TEXTURE_2D");
    if (level < 0 || level > log2_floor(max_texture_size)) return fail(GlError::invalid_value, "the level must be between 0 and 14");
    const TextureObject* t = bound_texture(target);
    static const TextureImage none;
    const TextureImage& im = t && level < static_cast<int>(t->levels.size()) ? t->levels[static_cast<std::size_t>(level)] : none;
    count = 1;
    switch (pname) {
        case GL_TEXTURE_WIDTH: out[0] = float(im.width); break;
        case GL_TEXTURE_HEIGHT: out[0] = float(im.defined() && target == GL_TEXTURE_1D ? 1 : im.height); break;
        case GL_TEXTURE_BORDER: out[0] = 0; break;
        case GL_TEXTURE_INTERNAL_FORMAT: out[0] = float(im.defined() ? im.internal_format : 1); break;
        case GL_TEXTURE_RED_SIZE: case GL_TEXTURE_GREEN_SIZE: case GL_TEXTURE_BLUE_SIZE: case GL_TEXTURE_ALPHA_SIZE:
        case GL_TEXTURE_LUMINANCE_SIZE: case GL_TEXTURE_INTENSITY_SIZE: {
            using F = render::TexFormat;
            const F f = im.format;
            bool has = false;
            if (pname == GL_TEXTURE_ALPHA_SIZE) has = f == F::alpha || f == F::luminance_alpha || f == F::rgba;
            else if (pname == GL_TEXTURE_LUMINANCE_SIZE) has = f == F::luminance || f == F::luminance_alpha;
            else if (pname == GL_TEXTURE_INTENSITY_SIZE) has = f == F::intensity;
            else has = f == F::rgb || f == F::rgba;
            out[0] = im.defined() && has ? 8.0f : 0.0f;
            break;
        }
        default: return fail(GlError::invalid_enum, "not a glGetTexLevelParameter parameter");
    }
    return gl_ok;
}

GlStatus GlContext::get_tex_env(GLenum target, GLenum pname, float* out, int& count) const {
    if (target != GL_TEXTURE_ENV) return fail(GlError::invalid_enum, "glGetTexEnv's target must be GL_TEXTURE_ENV");
    if (pname == GL_TEXTURE_ENV_MODE) {
        out[0] = float(env_enum(state_.texture_unit.env_mode));
        count = 1;
    } else if (pname == GL_TEXTURE_ENV_COLOR) {
        for (int k = 0; k < 4; ++k) out[k] = state_.texture_unit.env_color[k];
        count = 4;
    } else {
        return fail(GlError::invalid_enum, "glGetTexEnv takes GL_TEXTURE_ENV_MODE or GL_TEXTURE_ENV_COLOR");
    }
    return gl_ok;
}

GlStatus GlContext::get_tex_gen(GLenum coord, GLenum pname, float* out, int& count) const {
    if (coord < GL_S || coord > GL_Q) return fail(GlError::invalid_enum, "the coordinate must be GL_S, GL_T, GL_R or GL_Q");
    const TexGenCoord& g = textures_.gen[coord - GL_S];
    const auto put4 = [&](const glm::vec4& p) {
        for (int k = 0; k < 4; ++k) out[k] = p[k];
        count = 4;
    };
    switch (pname) {
        case GL_TEXTURE_GEN_MODE: out[0] = float(g.mode); count = 1; break;
        case GL_OBJECT_PLANE: put4(g.object_plane); break;
        case GL_EYE_PLANE: put4(g.eye_plane); break;
        default: return fail(GlError::invalid_enum, "glGetTexGen takes GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE or GL_EYE_PLANE");
    }
    return gl_ok;
}

/// The glGet names of texture state (false for other names).
bool GlContext::get_texture_state(GLenum pname, float* out, int& count) const {
    const auto put = [&](std::initializer_list<float> v) {
        count = 0;
        for (float f : v) out[count++] = f;
    };
    const PixelStore& u = textures_.unpack;
    const PixelStore& p = textures_.pack;
    const glm::vec4& tc = textures_.current_texcoord;
    switch (pname) {
        case GL_TEXTURE_BINDING_1D: put({float(textures_.bound_1d)}); return true;
        case GL_TEXTURE_BINDING_2D: put({float(textures_.bound_2d)}); return true;
        case GL_MAX_TEXTURE_SIZE: put({float(max_texture_size)}); return true;
        case GL_MAX_TEXTURE_STACK_DEPTH: put({float(texture_stack_depth)}); return true;
        case GL_TEXTURE_STACK_DEPTH: put({float(texture_.size())}); return true;
        case GL_CURRENT_TEXTURE_COORDS: put({tc[0], tc[1], tc[2], tc[3]}); return true;
        case GL_UNPACK_ALIGNMENT: put({float(u.alignment)}); return true;
        case GL_UNPACK_ROW_LENGTH: put({float(u.row_length)}); return true;
        case GL_UNPACK_SKIP_PIXELS: put({float(u.skip_pixels)}); return true;
        case GL_UNPACK_SKIP_ROWS: put({float(u.skip_rows)}); return true;
        case GL_UNPACK_SWAP_BYTES: put({u.swap_bytes ? 1.0f : 0.0f}); return true;
        case GL_UNPACK_LSB_FIRST: put({u.lsb_first ? 1.0f : 0.0f}); return true;
        case GL_PACK_ALIGNMENT: put({float(p.alignment)}); return true;
        case GL_PACK_ROW_LENGTH: put({float(p.row_length)}); return true;
        case GL_PACK_SKIP_PIXELS: put({float(p.skip_pixels)}); return true;
        case GL_PACK_SKIP_ROWS: put({float(p.skip_rows)}); return true;
        case GL_PACK_SWAP_BYTES: put({p.swap_bytes ? 1.0f : 0.0f}); return true;
        case GL_PACK_LSB_FIRST: put({p.lsb_first ? 1.0f : 0.0f}); return true;
        case GL_TEXTURE_ENV_MODE: put({float(env_enum(state_.texture_unit.env_mode))}); return true;
        default: return false;
    }
}

}  // namespace glim::gl
