/* Mesa reference renderer for one glim scene (linked with that scene's
 * translation unit, ref_scene_<name>.c). Runs the scene as glim does and
 * writes the frame Mesa's llvmpipe (through OSMesa) renders:
 *
 *   glim_ref_<scene> -o OUT.png [--size WxH] [--repeat N] [--threads N]
 *                    [--shading flat|smooth|phong] [--glsl-lighting]
 *
 * The scene runs through main() if it has one (GLUT calls are handled by
 * ref_hooks.c: glutMainLoop draws one frame), else init() if present and then
 * display(). --size overrides glutInitWindowSize; without either the image is
 * 256x256. --repeat N draws the display callback N more times after the
 * written frame and prints the median time of those frames (the first frame
 * includes llvmpipe's shader JIT and is never timed). --threads N sets
 * llvmpipe's LP_NUM_THREADS. --shading overrides every glShadeModel, as
 * glim's option does. --glsl-lighting replaces Mesa's fixed-function
 * lighting by the harness's per-vertex GLSL program (a self-check of the
 * lighting code the GL_PHONG_WIN program shares). Prints one line of key=value facts on stdout:
 * renderer, size, background (the cleared colour as RGBA8), median_ms.
 * Exit status: 0 written, 1 error, 2 usage, 77 the scene uses something the
 * reference cannot reproduce (named on stderr). */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE 1
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include "ref_harness.h"

/* Entry points the scene may define (weak: each is optional here). */
extern void display(void) __attribute__((weak));
extern void init(void) __attribute__((weak));
extern int glim_ref_scene_main(int argc, char **argv) __attribute__((weak));

GlimRefWindow glim_ref_window = {.display_mode = 0x10 /* GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH */};
const char *glim_ref_unsupported_feature = NULL;
int glim_ref_force_glsl = 0;
GLenum glim_ref_forced_shade_model = 0;

static const int default_size = 256;

static OSMesaContext context;
static unsigned char *color_buffer;
/* 0: a GLUT window without GLUT_ALPHA, whose alpha reads back as 1. OSMesa's
 * RGB surfaces do not render correctly here, so the context keeps alpha bits
 * and only the image written says 1; blending with destination alpha still
 * sees them (docs/accuracy.md). */
static int alpha_bits = 1;
static int width, height;
static const char *output_path;
static int repeat_count;
static int frames_drawn;

void glim_ref_unsupported(const char *what)
{
    if (!glim_ref_unsupported_feature) glim_ref_unsupported_feature = what;
}

/* freeglut's geometry (glutSolidSphere, ...) refuses to run before glutInit,
 * which would open an X display. The geometry itself needs nothing from the
 * window system, so mark freeglut initialised directly: SFG_State starts
 * with two SFG_XYUse {GLint X, Y; GLboolean Use;} and the display mode, so
 * `Initialised` is the byte at offset 28 in freeglut 3.x (checked against the
 * disassembly of glutSolidSphere in Debian's libglut 3.4: cmpb $0,0x1c(fgState)). */
static void mark_freeglut_initialised(void)
{
    unsigned char *state = (unsigned char *)dlsym(RTLD_DEFAULT, "fgState");
    if (state) state[28] = 1;
}

int glim_ref_create_context(void)
{
    if (glim_ref_window.forced_width > 0) {
        width = glim_ref_window.forced_width;
        height = glim_ref_window.forced_height;
    } else if (glim_ref_window.requested_width > 0 && glim_ref_window.requested_height > 0) {
        width = glim_ref_window.requested_width;
        height = glim_ref_window.requested_height;
    } else {
        width = height = default_size;
    }
    /* A scene gets 24 depth, 8 stencil and 16 accumulation bits; a GLUT
     * program the buffers freeglut's window would get under Mesa: exactly
     * those its display mode names, 32 depth bits for GLUT_DEPTH alone. */
    int depth = 24, stencil = 8, accum = 16;
    alpha_bits = 1;
    if (glim_ref_window.glut_window) {
        const unsigned int mode = glim_ref_window.display_mode;
        stencil = (mode & 0x20) ? 8 : 0;
        depth = (mode & 0x10) ? (stencil ? 24 : 32) : 0;
        accum = (mode & 0x04) ? 16 : 0;
        alpha_bits = (mode & 0x08) != 0; /* GLUT_ALPHA */
    }
    context = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!context) {
        fprintf(stderr, "glim_ref: OSMesaCreateContextExt failed\n");
        return 0;
    }
    color_buffer = calloc((size_t)width * (size_t)height, 4);
    if (!color_buffer || !OSMesaMakeCurrent(context, color_buffer, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "glim_ref: OSMesaMakeCurrent failed for %dx%d\n", width, height);
        return 0;
    }
    glim_ref_window.created = 1;
    if (!glim_ref_shaders_init()) return 0;
    glim_ref_sync_program();
    /* The forced model also replaces the initial GL_SMOOTH. */
    if (glim_ref_forced_shade_model) glim_ref_shade_model(glim_ref_forced_shade_model);
    return 1;
}

void glim_ref_run_display(void)
{
    /* GLUT reshapes the window once before its first display. */
    if (frames_drawn == 0 && glim_ref_window.reshape) glim_ref_window.reshape(width, height);
    if (glim_ref_window.display) glim_ref_window.display();
    glim_ref_end_normal_group(); /* the end of the script ends an open group */
    glFinish();
    ++frames_drawn;
}

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* The median of `repeat_count` further frames, or -1 without --repeat. */
static double time_repeats(void)
{
    if (repeat_count <= 0) return -1;
    double *times = malloc(sizeof(double) * (size_t)repeat_count);
    if (!times) return -1;
    for (int i = 0; i < repeat_count; ++i) {
        double start = now_ms();
        glim_ref_run_display();
        times[i] = now_ms() - start;
    }
    qsort(times, (size_t)repeat_count, sizeof(double), compare_doubles);
    double median = (repeat_count % 2) ? times[repeat_count / 2]
                                       : 0.5 * (times[repeat_count / 2 - 1] + times[repeat_count / 2]);
    free(times);
    return median;
}

/* The clear colour as the framebuffer stores it (Mesa's own float to RGBA8
 * conversion), read back after everything else. */
static void background_bytes(unsigned char out[4])
{
    glClearColor(glim_ref_background[0], glim_ref_background[1], glim_ref_background[2],
                 glim_ref_background[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

int glim_ref_finish(void)
{
    if (!glim_ref_window.created && !glim_ref_create_context()) return 1;
    glFinish();
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) fprintf(stderr, "glim_ref: the scene raised GL error 0x%04X\n", error);
    if (glim_ref_unsupported_feature) {
        fprintf(stderr, "glim_ref: the reference cannot reproduce %s\n", glim_ref_unsupported_feature);
        return 77;
    }
    /* OSMesa's row 0 is the bottom of the image; PNG starts at the top. */
    stbi_flip_vertically_on_write(1);
    if (!alpha_bits)
        for (size_t i = 0; i < (size_t)width * (size_t)height; ++i) color_buffer[4 * i + 3] = 255;
    if (!stbi_write_png(output_path, width, height, 4, color_buffer, width * 4)) {
        fprintf(stderr, "glim_ref: cannot write %s\n", output_path);
        return 1;
    }
    double median = time_repeats();
    unsigned char bg[4];
    background_bytes(bg);
    if (!alpha_bits) bg[3] = 255;
    printf("renderer=\"%s\" size=%dx%d background=%u,%u,%u,%u", (const char *)glGetString(GL_RENDERER), width,
           height, bg[0], bg[1], bg[2], bg[3]);
    if (median >= 0) printf(" repeat=%d median_ms=%.3f", repeat_count, median);
    printf("\n");
    fflush(stdout);
    return error == GL_NO_ERROR ? 0 : 1;
}

static int usage(void)
{
    fprintf(stderr, "usage: glim_ref_<scene> -o OUT.png [--size WxH] [--repeat N] [--threads N] [--shading flat|smooth|phong] [--glsl-lighting]\n");
    return 2;
}

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i) {
        const char *arg = argv[i];
        const char *value = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(arg, "--glsl-lighting")) {
            glim_ref_force_glsl = 1;
            continue;
        }
        if (!strcmp(arg, "-o") && value) {
            output_path = value;
        } else if (!strcmp(arg, "--size") && value) {
            if (sscanf(value, "%dx%d", &glim_ref_window.forced_width, &glim_ref_window.forced_height) != 2 ||
                glim_ref_window.forced_width <= 0 || glim_ref_window.forced_height <= 0 ||
                glim_ref_window.forced_width > 16384 || glim_ref_window.forced_height > 16384)
                return usage();
        } else if (!strcmp(arg, "--repeat") && value) {
            repeat_count = atoi(value);
            if (repeat_count < 0) return usage();
        } else if (!strcmp(arg, "--shading") && value) {
            if (!strcmp(value, "flat")) glim_ref_forced_shade_model = GL_FLAT;
            else if (!strcmp(value, "smooth")) glim_ref_forced_shade_model = GL_SMOOTH;
            else if (!strcmp(value, "phong")) glim_ref_forced_shade_model = GLIM_REF_PHONG_WIN;
            else return usage();
        } else if (!strcmp(arg, "--threads") && value) {
            /* llvmpipe reads it when the first context creates its screen. */
            setenv("LP_NUM_THREADS", value, 1);
        } else {
            return usage();
        }
        ++i;
    }
    if (!output_path) return usage();

    mark_freeglut_initialised();
    if (glim_ref_scene_main) {
        char name[] = "scene";
        char *scene_argv[] = {name, NULL};
        glim_ref_scene_main(1, scene_argv);
        /* main() returned without glutMainLoop: nothing more is drawn. */
        return glim_ref_finish();
    }
    if (!display) {
        fprintf(stderr, "glim_ref: the scene defines neither main() nor display()\n");
        return 1;
    }
    if (!glim_ref_create_context()) return 1;
    if (init) init();
    glim_ref_window.display = display;
    glim_ref_run_display();
    return glim_ref_finish();
}
