// The texturing entry points (GL 1.x sections 3.6, 3.8, 2.10.4), GLU's image scaling and
// mipmap building, and glimTexImageFile. Pixel data is read from the script's array as
// its bytes, by the unpack modes of glPixelStore, and handed to gl::GlContext as RGBA8.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "interpreter/builtins.hpp"
#include "gl/gl_constants.hpp"
#include "gl/glu_mipmap.hpp"
#include "gl/image_file.hpp"
#include "gl/pixel_unpack.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

std::vector<std::uint32_t> packed(const std::vector<gl::Rgba8>& px) {
    std::vector<std::uint32_t> out(px.size());
    for (std::size_t i = 0; i < px.size(); ++i)
        out[i] = px[i][0] | std::uint32_t{px[i][1]} << 8 | std::uint32_t{px[i][2]} << 16 | std::uint32_t{px[i][3]} << 24;
    return out;
}

/// The image argument `arg` of a glTexImage/glTexSubImage call read as GL reads it, or
/// nothing when GL would read nothing (a bad format, type or size, which the context then
/// reports, or an empty image).
std::vector<std::uint32_t> read_image(Machine& m, Call c, int arg, Ptr p, int width, int height, GLenum format,
                                      GLenum type) {
    if (width <= 0 || height <= 0 || width > gl::GlContext::max_texture_size + 2 ||
        height > gl::GlContext::max_texture_size + 2 || !gl::check_pixel_format(format, type))
        return {};
    if (p.addr == 0 && p.len == 0) return {};  // NULL: an image without pixels
    const gl::PixelStore& store = m.gl.unpack_store();
    const std::uint64_t bytes = gl::pixel_bytes(store, width, height, format, type);
    const std::vector<std::uint8_t> raw =
        read_bytes(m, c, arg, p, bytes, std::to_string(width) + "x" + std::to_string(height) + " pixels");
    return packed(gl::unpack_pixels(store, width, height, format, type, raw));
}

Value tex_image_1d(Machine& m, Args a, Call c) {
    at(m, c);
    const auto px = read_image(m, c, 7, a[7].p, a[3].i, 1, a[5].u, a[6].u);
    check(m, c, m.gl.tex_image(a[0].u, a[1].i, a[2].i, a[3].i, 1, a[4].i, a[5].u, a[6].u, px));
    return {};
}
Value tex_image_2d(Machine& m, Args a, Call c) {
    at(m, c);
    const auto px = read_image(m, c, 8, a[8].p, a[3].i, a[4].i, a[6].u, a[7].u);
    check(m, c, m.gl.tex_image(a[0].u, a[1].i, a[2].i, a[3].i, a[4].i, a[5].i, a[6].u, a[7].u, px));
    return {};
}
Value tex_sub_image_1d(Machine& m, Args a, Call c) {
    at(m, c);
    const auto px = read_image(m, c, 6, a[6].p, a[3].i, 1, a[4].u, a[5].u);
    check(m, c, m.gl.tex_sub_image(a[0].u, a[1].i, a[2].i, 0, a[3].i, 1, a[4].u, a[5].u, px));
    return {};
}
Value tex_sub_image_2d(Machine& m, Args a, Call c) {
    at(m, c);
    const auto px = read_image(m, c, 8, a[8].p, a[4].i, a[5].i, a[6].u, a[7].u);
    check(m, c, m.gl.tex_sub_image(a[0].u, a[1].i, a[2].i, a[3].i, a[4].i, a[5].i, a[6].u, a[7].u, px));
    return {};
}
Value copy_tex(Machine& m, Args, Call c) {
    at(m, c);
    check(m, c, gl::GlStatus{gl::GlError::unsupported,
                             "copying from the framebuffer is valid GL but glim cannot read its framebuffer while the "
                             "script runs (it renders after the script)"});
    return {};
}

Value gen_textures(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = a[0].i;
    std::vector<std::uint32_t> names(n > 0 ? static_cast<std::size_t>(n) : 0);
    const gl::GlStatus s = m.gl.gen_textures(n, names);
    if (!s) {
        check(m, c, s);
        return {};
    }
    std::vector<std::uint8_t> bytes(names.size() * 4);
    for (std::size_t i = 0; i < names.size(); ++i)
        for (int k = 0; k < 4; ++k) bytes[i * 4 + k] = static_cast<std::uint8_t>(names[i] >> (8 * k));
    write_bytes(m, c, 1, a[1].p, bytes);
    return {};
}
Value delete_textures(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = a[0].i;
    if (n < 0) {
        check(m, c, gl::GlStatus{gl::GlError::invalid_value, "glDeleteTextures takes a count >= 0"});
        return {};
    }
    const std::vector<std::uint8_t> raw = read_bytes(m, c, 1, a[1].p, static_cast<std::uint64_t>(n) * 4,
                                                     std::to_string(n) + " names");
    std::vector<std::uint32_t> names(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < names.size(); ++i)
        names[i] = raw[4 * i] | std::uint32_t{raw[4 * i + 1]} << 8 | std::uint32_t{raw[4 * i + 2]} << 16 |
                   std::uint32_t{raw[4 * i + 3]} << 24;
    check(m, c, m.gl.delete_textures(names));
    return {};
}
Value bind_texture(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.bind_texture(a[0].u, a[1].u)); return {}; }
Value is_texture(Machine& m, Args a, Call c) {
    at(m, c);
    bool on = false;
    check(m, c, m.gl.is_texture(a[0].u, on));
    return make_int(on ? 1 : 0);
}
Value pixel_storei(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.pixel_store(a[0].u, static_cast<float>(a[1].i))); return {}; }
Value pixel_storef(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.pixel_store(a[0].u, a[1].f)); return {}; }

// glTexParameter, glTexEnv and glTexGen share glLight's shape (thunk::param_f, param_i,
// param_fv); their double and integer vector forms follow.
using ValueCount = int (*)(GLenum);

/// Colours passed as integers map [-2^31, 2^31 - 1] onto [-1, 1] (GL 1.x table 2.9).
bool is_color_param(GLenum pname) { return pname == gl::GL_TEXTURE_BORDER_COLOR || pname == gl::GL_TEXTURE_ENV_COLOR; }

template <ParamSetter set>
Value param_d(Machine& m, Args a, Call c) {
    at(m, c);
    const float v = static_cast<float>(a[2].d);
    check(m, c, (m.gl.*set)(a[0].u, a[1].u, &v, 1));
    return {};
}
template <ParamSetter set, ValueCount count>
Value param_dv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = std::max(1, count(a[1].u));
    double d[4];
    read_doubles(m, c, 2, a[2].p, n, d);
    float v[4];
    for (int i = 0; i < n; ++i) v[i] = static_cast<float>(d[i]);
    check(m, c, (m.gl.*set)(a[0].u, a[1].u, v, n));
    return {};
}
template <ParamSetter set, ValueCount count>
Value param_iv(Machine& m, Args a, Call c) {
    at(m, c);
    const int n = std::max(1, count(a[1].u));
    std::int32_t iv[4];
    read_ints(m, c, 2, a[2].p, n, iv);
    float v[4];
    const bool color = is_color_param(a[1].u);
    for (int i = 0; i < n; ++i)
        v[i] = color ? static_cast<float>((2.0 * iv[i] + 1.0) / 4294967295.0) : static_cast<float>(iv[i]);
    check(m, c, (m.gl.*set)(a[0].u, a[1].u, v, n));
    return {};
}

// The queries: (target, parameter, out) or, for levels, (target, level, parameter, out).
template <class Get>
Value get_values(Machine& m, Args a, Call c, int out_arg, bool ints, Get get) {
    at(m, c);
    float v[16];
    int n = 0;
    const gl::GlStatus s = get(v, n);
    if (!s) {
        check(m, c, s);
        return {};
    }
    check_room(c, out_arg, a[out_arg].p, n);
    const bool color = n == 4 && is_color_param(a[out_arg - 1].u);
    for (int i = 0; i < n; ++i) {
        Value x{};
        if (!ints) x.f = v[i];
        else if (color) x.i = static_cast<std::int32_t>(std::clamp(std::nearbyint(2147483647.0 * v[i]), -2147483648.0, 2147483647.0));
        else x.i = static_cast<std::int32_t>(std::nearbyint(v[i]));
        m.mem[a[out_arg].p.addr + i] = {x, true};
    }
    return {};
}
template <bool Ints>
Value get_tex_parameter(Machine& m, Args a, Call c) {
    return get_values(m, a, c, 2, Ints, [&](float* v, int& n) { return m.gl.get_tex_parameter(a[0].u, a[1].u, v, n); });
}
template <bool Ints>
Value get_tex_level_parameter(Machine& m, Args a, Call c) {
    return get_values(m, a, c, 3, Ints,
                      [&](float* v, int& n) { return m.gl.get_tex_level_parameter(a[0].u, a[1].i, a[2].u, v, n); });
}
template <bool Ints>
Value get_tex_env(Machine& m, Args a, Call c) {
    return get_values(m, a, c, 2, Ints, [&](float* v, int& n) { return m.gl.get_tex_env(a[0].u, a[1].u, v, n); });
}
template <bool Ints>
Value get_tex_gen(Machine& m, Args a, Call c) {
    return get_values(m, a, c, 2, Ints, [&](float* v, int& n) { return m.gl.get_tex_gen(a[0].u, a[1].u, v, n); });
}

// --- glTexCoord ---
Value tex_coord4(Machine& m, Call c, float s, float t, float r, float q) {
    at(m, c);
    check(m, c, m.gl.tex_coord(s, t, r, q));
    return {};
}
template <int N>
Value tex_coord_f(Machine& m, Args a, Call c) {
    float v[4] = {0, 0, 0, 1};
    for (int i = 0; i < N; ++i) v[i] = a[i].f;
    return tex_coord4(m, c, v[0], v[1], v[2], v[3]);
}
template <int N>
Value tex_coord_d(Machine& m, Args a, Call c) {
    float v[4] = {0, 0, 0, 1};
    for (int i = 0; i < N; ++i) v[i] = static_cast<float>(a[i].d);
    return tex_coord4(m, c, v[0], v[1], v[2], v[3]);
}
template <int N>
Value tex_coord_i(Machine& m, Args a, Call c) {
    float v[4] = {0, 0, 0, 1};
    for (int i = 0; i < N; ++i) v[i] = static_cast<float>(a[i].i);
    return tex_coord4(m, c, v[0], v[1], v[2], v[3]);
}
template <int N>
Value tex_coord_fv(Machine& m, Args a, Call c) {
    float v[4] = {0, 0, 0, 1};
    read_floats(m, c, 0, a[0].p, N, v);
    return tex_coord4(m, c, v[0], v[1], v[2], v[3]);
}
template <int N>
Value tex_coord_dv(Machine& m, Args a, Call c) {
    double d[4] = {0, 0, 0, 1};
    read_doubles(m, c, 0, a[0].p, N, d);
    return tex_coord4(m, c, static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2]),
                      static_cast<float>(d[3]));
}
template <int N>
Value tex_coord_iv(Machine& m, Args a, Call c) {
    std::int32_t iv[4] = {0, 0, 0, 1};
    read_ints(m, c, 0, a[0].p, N, iv);
    return tex_coord4(m, c, static_cast<float>(iv[0]), static_cast<float>(iv[1]), static_cast<float>(iv[2]),
                      static_cast<float>(iv[3]));
}

// --- GLU ---
constexpr std::int32_t glu_invalid_enum = 100900, glu_invalid_value = 100901;

/// The checks libGLU makes before touching GL (checkMipmapArgs, sizes), as its return value;
/// 0 when the image may be built. glim builds only GL_UNSIGNED_BYTE images.
std::int32_t glu_image_args(Machine& m, Call c, GLenum format, GLenum type, int width, int height) {
    const gl::GlStatus s = gl::check_pixel_format(format, type);
    if (!s && s.error == gl::GlError::invalid_enum) return glu_invalid_enum;
    if (!s) {
        m.glu_failed(std::string(c.name) + ": " + std::string(s.reason), c.range);
        return glu_invalid_enum;
    }
    if (width < 1 || height < 1) return glu_invalid_value;
    if (type != gl::GL_UNSIGNED_BYTE) {
        m.glu_failed(std::string(c.name) + ": glim builds images of type GL_UNSIGNED_BYTE only (libGLU filters each "
                                           "type in its own arithmetic)",
                     c.range);
        return glu_invalid_enum;
    }
    return 0;
}

gl::GluImage read_glu_image(Machine& m, Call c, int arg, Ptr p, int width, int height, GLenum format, GLenum type) {
    const gl::PixelStore& store = m.gl.unpack_store();
    const std::vector<std::uint8_t> raw = read_bytes(m, c, arg, p, gl::pixel_bytes(store, width, height, format, type),
                                                     std::to_string(width) + "x" + std::to_string(height) + " pixels");
    return {width, height, gl::unpack_pixels(store, width, height, format, type, raw)};
}

/// Hands each level to glTexImage as libGLU does: GL_UNSIGNED_BYTE, tightly packed.
Value upload_levels(Machine& m, Call c, GLenum target, std::int32_t internal, GLenum format,
                    const std::vector<gl::GluImage>& levels) {
    for (std::size_t level = 0; level < levels.size(); ++level) {
        const gl::GluImage& im = levels[level];
        const gl::GlStatus s = m.gl.tex_image(target, static_cast<int>(level), internal, im.width, im.height, 0, format,
                                              gl::GL_UNSIGNED_BYTE, packed(im.pixels));
        if (!s) {
            check(m, c, s);
            break;
        }
    }
    return make_int(0);
}

Value build_2d_mipmaps(Machine& m, Args a, Call c) {
    at(m, c);
    const GLenum target = a[0].u, format = a[4].u, type = a[5].u;
    if (const std::int32_t e = glu_image_args(m, c, format, type, a[2].i, a[3].i); e != 0) return make_int(e);
    const gl::GluImage image = read_glu_image(m, c, 6, a[6].p, a[2].i, a[3].i, format, type);
    const auto levels =
        gl::glu_build_2d_mipmaps(image, format, m.gl.unpack_store().alignment, gl::GlContext::max_texture_size);
    return upload_levels(m, c, target, a[1].i, format, levels);
}
Value build_1d_mipmaps(Machine& m, Args a, Call c) {
    at(m, c);
    const GLenum target = a[0].u, format = a[3].u, type = a[4].u;
    if (const std::int32_t e = glu_image_args(m, c, format, type, a[2].i, 1); e != 0) return make_int(e);
    const gl::GluImage image = read_glu_image(m, c, 5, a[5].p, a[2].i, 1, format, type);
    const auto levels = gl::glu_build_1d_mipmaps(image, gl::glu_channels_of_format(format), gl::GlContext::max_texture_size);
    return upload_levels(m, c, target, a[1].i, format, levels);
}
Value scale_image(Machine& m, Args a, Call c) {
    at(m, c);
    const GLenum format = a[0].u, type_in = a[3].u, type_out = a[7].u;
    const int win = a[1].i, hin = a[2].i, wout = a[5].i, hout = a[6].i;
    if (const std::int32_t e = glu_image_args(m, c, format, type_in, win, hin); e != 0) return make_int(e);
    if (const std::int32_t e = glu_image_args(m, c, format, type_out, wout, hout); e != 0) return make_int(e);
    const gl::GluImage image = read_glu_image(m, c, 4, a[4].p, win, hin, format, type_in);
    const gl::GluImage out = gl::glu_scale_image(image, gl::glu_channels_of_format(format), wout, hout);
    // Written tightly packed but for rows padded to GL_PACK_ALIGNMENT, the pack mode libGLU honours
    // (glim keeps the other pack modes at their defaults when writing).
    float align_f[16];
    int n = 0;
    int align = 4;
    if (m.gl.get_floats(gl::GL_PACK_ALIGNMENT, align_f, n)) align = static_cast<int>(align_f[0]);
    const unsigned channels = gl::glu_channels_of_format(format);
    const int comps = format == gl::GL_LUMINANCE || format == gl::GL_ALPHA || format == gl::GL_RED ||
                              format == gl::GL_GREEN || format == gl::GL_BLUE
                          ? 1
                      : format == gl::GL_LUMINANCE_ALPHA ? 2
                      : channels == 7                    ? 3
                                                         : 4;
    const std::size_t row = (static_cast<std::size_t>(wout) * comps + align - 1) / align * align;
    std::vector<std::uint8_t> bytes(row * static_cast<std::size_t>(hout - 1) + static_cast<std::size_t>(wout) * comps);
    for (int y = 0; y < hout; ++y)
        for (int x = 0; x < wout; ++x) {
            const gl::Rgba8& p = out.pixels[static_cast<std::size_t>(y) * wout + x];
            std::uint8_t* d = bytes.data() + row * y + static_cast<std::size_t>(x) * comps;
            switch (format) {
                case gl::GL_RED: case gl::GL_LUMINANCE: d[0] = p[0]; break;
                case gl::GL_GREEN: d[0] = p[1]; break;
                case gl::GL_BLUE: d[0] = p[2]; break;
                case gl::GL_ALPHA: d[0] = p[3]; break;
                case gl::GL_LUMINANCE_ALPHA: d[0] = p[0]; d[1] = p[3]; break;
                case gl::GL_BGR: d[0] = p[2]; d[1] = p[1]; d[2] = p[0]; break;
                case gl::GL_BGRA: d[0] = p[2]; d[1] = p[1]; d[2] = p[0]; d[3] = p[3]; break;
                default:
                    for (int k = 0; k < comps; ++k) d[k] = p[k];
            }
        }
    write_bytes(m, c, 8, a[8].p, bytes);
    return make_int(0);
}

// --- glim extension ---

/// glimTexImageFile(target, "file.png"): the file's pixels as level 0 of the bound texture,
/// GL_RGBA (GL_LUMINANCE(_ALPHA) for grey files), its first row at t = 1 as images are seen.
Value tex_image_file(Machine& m, Args a, Call c) {
    at(m, c);
    const GLenum target = a[0].u;
    if (target != gl::GL_TEXTURE_2D && target != gl::GL_TEXTURE_1D) {
        check(m, c, gl::GlStatus{gl::GlError::invalid_enum, "the target must be GL_TEXTURE_1D or GL_TEXTURE_2D"});
        return {};
    }
    std::filesystem::path p(*c.texts[1]);
    if (!p.is_absolute() && m.file.name() != "<stdin>") p = std::filesystem::path(m.file.name()).parent_path() / p;
    gl::DecodedImage image;
    std::string error;
    if (!gl::load_image_file(p.string(), gl::GlContext::max_texture_size, image, error))
        throw_error(c.args[1]->range, std::string(c.name) + ": " + error);
    if (target == gl::GL_TEXTURE_1D && image.height != 1)
        throw_error(c.args[1]->range, std::string(c.name) + ": a GL_TEXTURE_1D image must be one row high, '" +
                                          p.string() + "' has " + std::to_string(image.height));
    // GL's first row is t = 0, at the bottom of an image as it is viewed; files store the top first.
    std::vector<gl::Rgba8> flipped(image.pixels.size());
    const auto w = static_cast<std::size_t>(image.width);
    for (int y = 0; y < image.height; ++y)
        std::copy_n(image.pixels.begin() + static_cast<std::ptrdiff_t>(w * (image.height - 1 - y)), w,
                    flipped.begin() + static_cast<std::ptrdiff_t>(w * y));
    const std::int32_t internal = image.channels == 1   ? static_cast<std::int32_t>(gl::GL_LUMINANCE)
                                  : image.channels == 2 ? static_cast<std::int32_t>(gl::GL_LUMINANCE_ALPHA)
                                  : image.channels == 3 ? static_cast<std::int32_t>(gl::GL_RGB)
                                                        : static_cast<std::int32_t>(gl::GL_RGBA);
    check(m, c, m.gl.tex_image(target, 0, internal, image.width, image.height, 0, gl::GL_RGBA, gl::GL_UNSIGNED_BYTE,
                               packed(flipped)));
    return {};
}

using gl::GlContext;
const BuiltinInfo table[] = {
    {"glGenTextures", 'v', "iV", &gen_textures},
    {"glDeleteTextures", 'v', "iV", &delete_textures},
    {"glBindTexture", 'v', "eu", &bind_texture},
    {"glIsTexture", 'b', "u", &is_texture},
    {"glPixelStorei", 'v', "ei", &pixel_storei},
    {"glPixelStoref", 'v', "ef", &pixel_storef},
    {"glTexImage1D", 'v', "eiiiieeV", &tex_image_1d},
    {"glTexImage2D", 'v', "eiiiiieeV", &tex_image_2d},
    {"glTexSubImage1D", 'v', "eiiieeV", &tex_sub_image_1d},
    {"glTexSubImage2D", 'v', "eiiiiieeV", &tex_sub_image_2d},
    {"glCopyTexImage1D", 'v', "eieiiii", &copy_tex},
    {"glCopyTexImage2D", 'v', "eieiiiii", &copy_tex},
    {"glCopyTexSubImage1D", 'v', "eiiiii", &copy_tex},
    {"glCopyTexSubImage2D", 'v', "eiiiiiii", &copy_tex},
    {"glTexParameterf", 'v', "eef", &param_f<&GlContext::tex_parameter>},
    {"glTexParameteri", 'v', "eei", &param_i<&GlContext::tex_parameter>},
    {"glTexParameterfv", 'v', "eeF", &param_fv<&GlContext::tex_parameter, &GlContext::tex_parameter_value_count>},
    {"glTexParameteriv", 'v', "eeI", &param_iv<&GlContext::tex_parameter, &GlContext::tex_parameter_value_count>},
    {"glTexEnvf", 'v', "eef", &param_f<&GlContext::tex_env>},
    {"glTexEnvi", 'v', "eei", &param_i<&GlContext::tex_env>},
    {"glTexEnvfv", 'v', "eeF", &param_fv<&GlContext::tex_env, &GlContext::tex_env_value_count>},
    {"glTexEnviv", 'v', "eeI", &param_iv<&GlContext::tex_env, &GlContext::tex_env_value_count>},
    {"glTexGenf", 'v', "eef", &param_f<&GlContext::tex_gen>},
    {"glTexGend", 'v', "eed", &param_d<&GlContext::tex_gen>},
    {"glTexGeni", 'v', "eei", &param_i<&GlContext::tex_gen>},
    {"glTexGenfv", 'v', "eeF", &param_fv<&GlContext::tex_gen, &GlContext::tex_gen_value_count>},
    {"glTexGendv", 'v', "eeD", &param_dv<&GlContext::tex_gen, &GlContext::tex_gen_value_count>},
    {"glTexGeniv", 'v', "eeI", &param_iv<&GlContext::tex_gen, &GlContext::tex_gen_value_count>},
    {"glGetTexParameterfv", 'v', "eeG", &get_tex_parameter<false>},
    {"glGetTexParameteriv", 'v', "eeH", &get_tex_parameter<true>},
    {"glGetTexLevelParameterfv", 'v', "eieG", &get_tex_level_parameter<false>},
    {"glGetTexLevelParameteriv", 'v', "eieH", &get_tex_level_parameter<true>},
    {"glGetTexEnvfv", 'v', "eeG", &get_tex_env<false>},
    {"glGetTexEnviv", 'v', "eeH", &get_tex_env<true>},
    {"glGetTexGenfv", 'v', "eeG", &get_tex_gen<false>},
    {"glGetTexGeniv", 'v', "eeH", &get_tex_gen<true>},
    {"glTexCoord1f", 'v', "f", &tex_coord_f<1>},
    {"glTexCoord2f", 'v', "ff", &tex_coord_f<2>},
    {"glTexCoord3f", 'v', "fff", &tex_coord_f<3>},
    {"glTexCoord4f", 'v', "ffff", &tex_coord_f<4>},
    {"glTexCoord1d", 'v', "d", &tex_coord_d<1>},
    {"glTexCoord2d", 'v', "dd", &tex_coord_d<2>},
    {"glTexCoord3d", 'v', "ddd", &tex_coord_d<3>},
    {"glTexCoord4d", 'v', "dddd", &tex_coord_d<4>},
    {"glTexCoord1i", 'v', "i", &tex_coord_i<1>},
    {"glTexCoord2i", 'v', "ii", &tex_coord_i<2>},
    {"glTexCoord3i", 'v', "iii", &tex_coord_i<3>},
    {"glTexCoord4i", 'v', "iiii", &tex_coord_i<4>},
    {"glTexCoord1s", 'v', "i", &tex_coord_i<1>},
    {"glTexCoord2s", 'v', "ii", &tex_coord_i<2>},
    {"glTexCoord3s", 'v', "iii", &tex_coord_i<3>},
    {"glTexCoord4s", 'v', "iiii", &tex_coord_i<4>},
    {"glTexCoord1fv", 'v', "F", &tex_coord_fv<1>},
    {"glTexCoord2fv", 'v', "F", &tex_coord_fv<2>},
    {"glTexCoord3fv", 'v', "F", &tex_coord_fv<3>},
    {"glTexCoord4fv", 'v', "F", &tex_coord_fv<4>},
    {"glTexCoord1dv", 'v', "D", &tex_coord_dv<1>},
    {"glTexCoord2dv", 'v', "D", &tex_coord_dv<2>},
    {"glTexCoord3dv", 'v', "D", &tex_coord_dv<3>},
    {"glTexCoord4dv", 'v', "D", &tex_coord_dv<4>},
    {"glTexCoord1iv", 'v', "I", &tex_coord_iv<1>},
    {"glTexCoord2iv", 'v', "I", &tex_coord_iv<2>},
    {"glTexCoord3iv", 'v', "I", &tex_coord_iv<3>},
    {"glTexCoord4iv", 'v', "I", &tex_coord_iv<4>},
    {"gluBuild1DMipmaps", 'i', "eiieeV", &build_1d_mipmaps},
    {"gluBuild2DMipmaps", 'i', "eiiieeV", &build_2d_mipmaps},
    {"gluScaleImage", 'i', "eiieViieV", &scale_image},
    {"glimTexImageFile", 'v', "es", &tex_image_file},
};

}  // namespace

std::span<const BuiltinInfo> gl_texture_builtins() { return table; }

}  // namespace glim::interp
