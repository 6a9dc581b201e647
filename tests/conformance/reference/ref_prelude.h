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
 *   - glPopAttrib: refreshes the uniforms from the restored state;
 *   - glut*: window management is done by the harness, GLUT geometry comes
 *     from freeglut itself;
 *   - glBegin, glVertex (every form), glEnd: recorded inside glimVertexNormals groups
 *     (ref_normals.c), where glLight*, GLU and GLUT geometry are reported
 *     as unsupported;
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
#include "gl/glim_enum_list.def"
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
void glim_ref_pop_attrib(void);

void glim_ref_glut_init(int *argc, char **argv);
void glim_ref_glut_init_display_mode(unsigned int mode);
void glim_ref_fog_changed(void);
void glim_ref_glut_init_window_size(int width, int height);
void glim_ref_glut_init_window_position(int x, int y);
int glim_ref_glut_create_window(const char *title);
void glim_ref_glut_display_func(void (*callback)(void));
void glim_ref_glut_reshape_func(void (*callback)(int, int));
void glim_ref_glut_idle_func(void (*callback)(void));
void glim_ref_glut_keyboard_func(void (*callback)(unsigned char, int, int));
/* Menus: freeglut's need a real window; the first frame never shows one. */
int glim_ref_glut_create_menu(void (*callback)(int));
void glim_ref_glut_menu_item(const char* label, int value);
void glim_ref_glut_attach_menu(int button);
void glim_ref_glut_main_loop(void);
void glim_ref_glut_swap_buffers(void);
void glim_ref_glut_post_redisplay(void);

/* glimVertexNormals groups (ref_normals.c). */
void glim_ref_begin(GLenum mode);
void glim_ref_end(void);
void glim_ref_vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w);
int glim_ref_normal_group_open(void);
/* Reports `call` as unsupported if it changes state inside an open group. */
void glim_ref_state_change(const char *call);
/* Names something the reference cannot reproduce (the run exits with 77). */
void glim_ref_unsupported(const char *what);

/* glim extensions (documented in glim's README). */
void glimVertexNormals(GLenum weighting);
void glimCreaseAngle(GLfloat degrees);
void glimDrawGLTF(const char *path);
void glimGLTFMaterials(GLboolean on);
/* ref_image.c; the scene's own path locates a relative file, as glim resolves it. */
void glim_ref_tex_image_file(GLenum target, const char *path, const char *scene_file);
#define glimTexImageFile(target, path) glim_ref_tex_image_file((target), (path), __FILE__)


/* Every glVertex form funnels into one recorder (doubles and integers
 * become floats, as in Mesa). */
static inline void glim_ref_vertex2fv(const GLfloat *v) { glim_ref_vertex4f(v[0], v[1], 0.0f, 1.0f); }
static inline void glim_ref_vertex3fv(const GLfloat *v) { glim_ref_vertex4f(v[0], v[1], v[2], 1.0f); }
static inline void glim_ref_vertex4fv(const GLfloat *v) { glim_ref_vertex4f(v[0], v[1], v[2], v[3]); }
static inline void glim_ref_vertex2dv(const GLdouble *v) { glim_ref_vertex4f((GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); }
static inline void glim_ref_vertex3dv(const GLdouble *v)
{
    glim_ref_vertex4f((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f);
}
static inline void glim_ref_vertex4dv(const GLdouble *v)
{
    glim_ref_vertex4f((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], (GLfloat)v[3]);
}
static inline void glim_ref_vertex2iv(const GLint *v) { glim_ref_vertex4f((GLfloat)v[0], (GLfloat)v[1], 0.0f, 1.0f); }
static inline void glim_ref_vertex3iv(const GLint *v)
{
    glim_ref_vertex4f((GLfloat)v[0], (GLfloat)v[1], (GLfloat)v[2], 1.0f);
}

/* GLU and GLUT draw through their own GL calls, which a normal group cannot
 * record: inside one they are reported as unsupported. */
#define GLIM_REF_GEOMETRY(call) \
    (glim_ref_normal_group_open() ? glim_ref_unsupported(#call " in a glimVertexNormals group") : (void)0, call)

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
#define glFogi(pname, param) (glFogi(pname, param), glim_ref_fog_changed())
#define glFogf(pname, param) (glFogf(pname, param), glim_ref_fog_changed())
#define glFogiv(pname, params) (glFogiv(pname, params), glim_ref_fog_changed())
#define glFogfv(pname, params) (glFogfv(pname, params), glim_ref_fog_changed())
#define glPopAttrib() glim_ref_pop_attrib()
#define glLightf(light, pname, param) (glim_ref_state_change("glLight in a glimVertexNormals group"), glLightf(light, pname, param))
#define glLighti(light, pname, param) (glim_ref_state_change("glLight in a glimVertexNormals group"), glLighti(light, pname, param))
#define glLightfv(light, pname, params) (glim_ref_state_change("glLight in a glimVertexNormals group"), glLightfv(light, pname, params))
#define glLightiv(light, pname, params) (glim_ref_state_change("glLight in a glimVertexNormals group"), glLightiv(light, pname, params))

#define glBegin(mode) glim_ref_begin(mode)
#define glEnd() glim_ref_end()
#define glVertex2f(x, y) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), 0.0f, 1.0f)
#define glVertex2d(x, y) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), 0.0f, 1.0f)
#define glVertex2i(x, y) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), 0.0f, 1.0f)
#define glVertex3f(x, y, z) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), (GLfloat)(z), 1.0f)
#define glVertex3d(x, y, z) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), (GLfloat)(z), 1.0f)
#define glVertex3i(x, y, z) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), (GLfloat)(z), 1.0f)
#define glVertex4f(x, y, z, w) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), (GLfloat)(z), (GLfloat)(w))
#define glVertex4d(x, y, z, w) glim_ref_vertex4f((GLfloat)(x), (GLfloat)(y), (GLfloat)(z), (GLfloat)(w))
#define glVertex2fv(v) glim_ref_vertex2fv(v)
#define glVertex3fv(v) glim_ref_vertex3fv(v)
#define glVertex4fv(v) glim_ref_vertex4fv(v)
#define glVertex2dv(v) glim_ref_vertex2dv(v)
#define glVertex3dv(v) glim_ref_vertex3dv(v)
#define glVertex4dv(v) glim_ref_vertex4dv(v)
#define glVertex2iv(v) glim_ref_vertex2iv(v)
#define glVertex3iv(v) glim_ref_vertex3iv(v)

#define gluSphere(q, r, sl, st) GLIM_REF_GEOMETRY(gluSphere(q, r, sl, st))
#define gluCylinder(q, b, t, h, sl, st) GLIM_REF_GEOMETRY(gluCylinder(q, b, t, h, sl, st))
#define gluDisk(q, i, o, sl, l) GLIM_REF_GEOMETRY(gluDisk(q, i, o, sl, l))
#define gluPartialDisk(q, i, o, sl, l, s, w) GLIM_REF_GEOMETRY(gluPartialDisk(q, i, o, sl, l, s, w))
#define glutSolidSphere(r, sl, st) GLIM_REF_GEOMETRY(glutSolidSphere(r, sl, st))
#define glutSolidCube(s) GLIM_REF_GEOMETRY(glutSolidCube(s))
#define glutSolidCone(b, h, sl, st) GLIM_REF_GEOMETRY(glutSolidCone(b, h, sl, st))
#define glutSolidTorus(i, o, s, r) GLIM_REF_GEOMETRY(glutSolidTorus(i, o, s, r))
#define glutSolidTeapot(s) GLIM_REF_GEOMETRY(glutSolidTeapot(s))
#define glutSolidTetrahedron() GLIM_REF_GEOMETRY(glutSolidTetrahedron())
#define glutSolidOctahedron() GLIM_REF_GEOMETRY(glutSolidOctahedron())
#define glutSolidDodecahedron() GLIM_REF_GEOMETRY(glutSolidDodecahedron())
#define glutSolidIcosahedron() GLIM_REF_GEOMETRY(glutSolidIcosahedron())

#define glutInit(argc, argv) glim_ref_glut_init(argc, argv)
#define glutInitDisplayMode(mode) glim_ref_glut_init_display_mode(mode)
#define glutInitWindowSize(w, h) glim_ref_glut_init_window_size(w, h)
#define glutInitWindowPosition(x, y) glim_ref_glut_init_window_position(x, y)
#define glutCreateWindow(title) glim_ref_glut_create_window(title)
#define glutDisplayFunc(f) glim_ref_glut_display_func(f)
#define glutReshapeFunc(f) glim_ref_glut_reshape_func(f)
#define glutIdleFunc(f) glim_ref_glut_idle_func(f)
#define glutKeyboardFunc(f) glim_ref_glut_keyboard_func(f)
#define glutCreateMenu(f) glim_ref_glut_create_menu(f)
#define glutAddMenuEntry(label, value) glim_ref_glut_menu_item(label, value)
#define glutAddSubMenu(label, menu) glim_ref_glut_menu_item(label, menu)
#define glutAttachMenu(button) glim_ref_glut_attach_menu(button)
#define glutMainLoop() glim_ref_glut_main_loop()
#define glutSwapBuffers() glim_ref_glut_swap_buffers()
#define glutPostRedisplay() glim_ref_glut_post_redisplay()

/* The scene's main() is run by the harness's main(). */
#define main glim_ref_scene_main
#endif

#endif
