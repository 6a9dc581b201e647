// Texture objects (GL 1.1 section 3.8.12) and the texture state of the one texture
// unit GL 1.x has: the images of each level as specified, the parameters, and which
// version of them the Scene already holds, so a texture drawn many times is copied
// into the Scene once per change.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <glm/vec4.hpp>

#include "gl/pixel_unpack.hpp"
#include "renderer/scene.hpp"

namespace glim::gl {

/// One level's image as glTexImage specified it (its border already stripped, as Mesa
/// strips it), in the texture's base format.
struct TextureImage {
    int width = 0, height = 0;
    GLenum internal_format = 0;  // as given, for glGetTexLevelParameter
    render::TexFormat format = render::TexFormat::rgba;
    std::vector<std::uint32_t> texels;
    bool defined() const { return width > 0 && height > 0; }
};

struct TextureObject {
    GLenum target = 0;  // GL_TEXTURE_1D or GL_TEXTURE_2D once bound; 0 before
    std::vector<TextureImage> levels;
    render::TexWrap wrap_s = render::TexWrap::repeat, wrap_t = render::TexWrap::repeat;
    render::TexFilter min_filter = render::TexFilter::nearest_mipmap_linear;
    render::TexFilter mag_filter = render::TexFilter::linear;
    glm::vec4 border_color{0, 0, 0, 0};
    int base_level = 0, max_level = 1000;
    float priority = 1;
    /// Scene::textures index of this version, or -1 when it changed since (or never drawn).
    std::int32_t scene_texture = -1;
};

/// glTexGen's state for one coordinate (GL 1.x section 2.10.4).
struct TexGenCoord {
    bool enabled = false;
    GLenum mode = 0x2400;  // GL_EYE_LINEAR
    glm::vec4 object_plane{0, 0, 0, 0};
    glm::vec4 eye_plane{0, 0, 0, 0};
};

/// The texture state of the context (the server side of GL_TEXTURE_BIT and the texture
/// enables, and the pixel store of the client).
struct TextureState {
    std::map<std::uint32_t, TextureObject> objects;  // by name; names 0 are the defaults below
    TextureObject default_1d, default_2d;
    std::uint32_t bound_1d = 0, bound_2d = 0;
    std::uint32_t next_name = 1;  // glGenTextures continues after the highest name used
    bool enabled_1d = false, enabled_2d = false;
    TexGenCoord gen[4];  // s, t, r, q
    PixelStore unpack, pack;
    render::TexEnvMode env_mode = render::TexEnvMode::modulate;
    glm::vec4 env_color{0, 0, 0, 0};
    glm::vec4 current_texcoord{0, 0, 0, 1};
    std::size_t stored_texels = 0;  // over every object, against GlLimits::max_texels
    bool store_texcoords = false;   // the scene has drawn textured: every vertex gets texture coordinates

    TextureState() {
        gen[0].object_plane = gen[0].eye_plane = {1, 0, 0, 0};
        gen[1].object_plane = gen[1].eye_plane = {0, 1, 0, 0};
    }
};

}  // namespace glim::gl
