/* glimTexImageFile in the reference: the file decoded by stb_image, as glim decodes it
 * (gl/image_file.cpp), and given to Mesa as glim gives it to its GL context: GL_RGBA
 * pixels, first row of the file at t = 1, internal format by the file's channels. */
#define GLIM_REF_NO_WRAP 1
#include "ref_prelude.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
/* stb's static declarations of what this file does not use are reported at its end. */
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_image.h>

#include "ref_harness.h"

void glim_ref_tex_image_file(GLenum target, const char *path, const char *scene_file)
{
    char full[4096];
    const char *slash = strrchr(scene_file, '/');
    int w = 0, h = 0, channels = 0, y;
    unsigned char *data, *flipped;
    GLint internal;
    if (path[0] == '/' || !slash) snprintf(full, sizeof full, "%s", path);
    else snprintf(full, sizeof full, "%.*s/%s", (int)(slash - scene_file), scene_file, path);
    data = stbi_load(full, &w, &h, &channels, 4);
    if (!data) {
        fprintf(stderr, "glim_ref: glimTexImageFile: cannot read %s\n", full);
        exit(1);
    }
    flipped = (unsigned char *)malloc((size_t)w * h * 4);
    for (y = 0; y < h; y++) memcpy(flipped + (size_t)y * w * 4, data + (size_t)(h - 1 - y) * w * 4, (size_t)w * 4);
    internal = channels == 1 ? GL_LUMINANCE : channels == 2 ? GL_LUMINANCE_ALPHA : channels == 3 ? GL_RGB : GL_RGBA;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    if (target == GL_TEXTURE_1D) glTexImage1D(target, 0, internal, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, flipped);
    else glTexImage2D(target, 0, internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, flipped);
    free(flipped);
    stbi_image_free(data);
}
