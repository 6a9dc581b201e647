/* Included before every scene compiled against Mesa (see ref_scene.c).
 *
 * It provides what a C-compatible glim scene may assume (GL, GLU, GLUT, math
 * and glim's own enums), and routes the few calls the reference harness must
 * observe or emulate to the harness (ref_hooks.c):
 *   - glShadeModel: GL_PHONG_WIN switches to the per-fragment GLSL program;
 *   - glEnable/glDisable, glLightModel*, glColorMaterial: state the GLSL
 *     programs receive as uniforms (GLSL 1.20 cannot query glIsEnabled);
 *   - glMaterial*: flushed at once, so the GLSL built-ins see the change;
 *   - glClear: records the clear colour, which defines "background" pixels;
 *   - glut*: window management is done by the harness, GLUT geometry comes
 *     from freeglut itself;
 *   - glim* extensions: emulated or reported as unsupported.
 * Only the scene's translation unit sees these macros; the harness calls the
 * real GL entry points. */
#ifndef GLIM_REF_PRELUDE_H
#define GLIM_REF_PRELUDE_H

#ifndef _DEFAULT_SOURCE
#define _DEFAULT_SOURCE 1 /* M_PI under -std=c99 */
#endif

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA /* GL_WIN_phong_shading */
#endif

/* glim's own enums, with the values the interpreter uses. */
enum {
#define GLIM_ENUM(name, value) name = value,
#include "interpreter/glim_enum_list.def"
#undef GLIM_ENUM
    glim_ref_enum_end_
};

/* ---- hooks implemented in ref_hooks.c ---- */
void glim_ref_shade_model(GLenum mode);
void glim_ref_enable(GLenum cap);
void glim_ref_disable(GLenum cap);
void glim_ref_light_modeli(GLenum pname, GLint param);
void glim_ref_light_modelf(GLenum pname, GLfloat param);
void glim_ref_light_modeliv(GLenum pname, const GLint *params);
void glim_ref_light_modelfv(GLenum pname, const GLfloat *params);
void glim_ref_color_material(GLenum face, GLenum mode);
void glim_ref_materialf(GLenum face, GLenum pname, GLfloat param);
void glim_ref_materiali(GLenum face, GLenum pname, GLint param);
void glim_ref_materialfv(GLenum face, GLenum pname, const GLfloat *params);
void glim_ref_materialiv(GLenum face, GLenum pname, const GLint *params);
void glim_ref_clear(GLbitfield mask);

void glim_ref_glut_init(int *argc, char **argv);
void glim_ref_glut_init_display_mode(unsigned int mode);
void glim_ref_glut_init_window_size(int width, int height);
void glim_ref_glut_init_window_position(int x, int y);
int glim_ref_glut_create_window(const char *title);
void glim_ref_glut_display_func(void (*callback)(void));
void glim_ref_glut_reshape_func(void (*callback)(int, int));
void glim_ref_glut_idle_func(void (*callback)(void));
void glim_ref_glut_keyboard_func(void (*callback)(unsigned char, int, int));
void glim_ref_glut_main_loop(void);
void glim_ref_glut_swap_buffers(void);
void glim_ref_glut_post_redisplay(void);

/* glim extensions (documented in glim's README). */
void glimVertexNormals(GLenum weighting);
void glimDrawGLTF(const char *path);
void glimGLTFMaterials(GLboolean on);

#ifndef GLIM_REF_NO_WRAP
#define glShadeModel(mode) glim_ref_shade_model(mode)
#define glEnable(cap) glim_ref_enable(cap)
#define glDisable(cap) glim_ref_disable(cap)
#define glLightModeli(pname, param) glim_ref_light_modeli(pname, param)
#define glLightModelf(pname, param) glim_ref_light_modelf(pname, param)
#define glLightModeliv(pname, params) glim_ref_light_modeliv(pname, params)
#define glLightModelfv(pname, params) glim_ref_light_modelfv(pname, params)
#define glColorMaterial(face, mode) glim_ref_color_material(face, mode)
#define glMaterialf(face, pname, param) glim_ref_materialf(face, pname, param)
#define glMateriali(face, pname, param) glim_ref_materiali(face, pname, param)
#define glMaterialfv(face, pname, params) glim_ref_materialfv(face, pname, params)
#define glMaterialiv(face, pname, params) glim_ref_materialiv(face, pname, params)
#define glClear(mask) glim_ref_clear(mask)

#define glutInit(argc, argv) glim_ref_glut_init(argc, argv)
#define glutInitDisplayMode(mode) glim_ref_glut_init_display_mode(mode)
#define glutInitWindowSize(w, h) glim_ref_glut_init_window_size(w, h)
#define glutInitWindowPosition(x, y) glim_ref_glut_init_window_position(x, y)
#define glutCreateWindow(title) glim_ref_glut_create_window(title)
#define glutDisplayFunc(f) glim_ref_glut_display_func(f)
#define glutReshapeFunc(f) glim_ref_glut_reshape_func(f)
#define glutIdleFunc(f) glim_ref_glut_idle_func(f)
#define glutKeyboardFunc(f) glim_ref_glut_keyboard_func(f)
#define glutMainLoop() glim_ref_glut_main_loop()
#define glutSwapBuffers() glim_ref_glut_swap_buffers()
#define glutPostRedisplay() glim_ref_glut_post_redisplay()

/* The scene's main() is run by the harness's main(). */
#define main glim_ref_scene_main
#endif

#endif
