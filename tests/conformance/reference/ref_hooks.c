/* The calls ref_prelude.h routes here from the scene: they forward to Mesa
 * and keep the GLSL programs' uniforms in step with the GL state, emulate
 * GL_PHONG_WIN and glim's extensions, and stand in for GLUT's window system. */
#define GLIM_REF_NO_WRAP 1
#include "ref_prelude.h"

#include "ref_harness.h"

/* The shade model the scene asked for (GL_PHONG_WIN included). */
static GLenum requested_shade_model = GL_SMOOTH;
/* glLightModeli(GLIM_SPECULAR_MODEL, GLIM_REFLECTION): Phong's R.V instead of N.H. */
static int reflection_specular = 0;
static GlimRefProgram bound_program = GLIM_REF_FIXED_FUNCTION;

GLfloat glim_ref_background[4] = {0, 0, 0, 0};

/* Fixed function is Mesa's own lighting, the reference wherever GL defines
 * the result; the GLSL programs only stand in for what GL lacks. */
static GlimRefProgram wanted_program(void)
{
    if (requested_shade_model == GLIM_REF_PHONG_WIN) return GLIM_REF_PER_FRAGMENT;
    if (reflection_specular || glim_ref_force_glsl) return GLIM_REF_PER_VERTEX;
    return GLIM_REF_FIXED_FUNCTION;
}

/* Called after every hooked state change: picks the program and refreshes
 * its uniforms, so they are current for the next draw, whoever issues it
 * (the scene, libGLU or freeglut). */
void glim_ref_sync_program(void)
{
    if (!glim_ref_window.created) return; /* no GL yet: nothing to bind */
    GlimRefProgram want = wanted_program();
    if (want != bound_program) {
        glim_ref_use_program(want);
        bound_program = want;
    }
    /* The GLSL programs light without texturing. */
    if (bound_program != GLIM_REF_FIXED_FUNCTION && (glIsEnabled(GL_TEXTURE_2D) || glIsEnabled(GL_TEXTURE_1D)))
        glim_ref_unsupported("texturing with the GLSL reference programs (Phong, GLIM_REFLECTION, self-checks)");
    if (bound_program != GLIM_REF_FIXED_FUNCTION) glim_ref_update_uniforms(reflection_specular);
}

/* Inside glNewList a hooked call is compiled, not executed: the uniforms it
 * would refresh now describe the state at compile time, not when the list
 * runs. Mesa's fixed function needs no uniforms, so only a scene lit by the
 * GLSL programs cannot be reproduced that way. glClear's background, taken
 * when the call is made, would be wrong for any program. */
static int compiling_list(void)
{
    GLint list = 0;
    if (!glim_ref_window.created) return 0;
    glGetIntegerv(GL_LIST_INDEX, &list);
    return list != 0;
}

static void check_compiled_uniforms(const char *call)
{
    if (compiling_list() && wanted_program() != GLIM_REF_FIXED_FUNCTION) glim_ref_unsupported(call);
}

void glim_ref_shade_model(GLenum mode)
{
    /* Only a switch to or from GL_PHONG_WIN picks another program (flat and smooth are
     * GL's own state); a forced shade model is the same at compile time and at the call. */
    if (compiling_list() && !glim_ref_forced_shade_model &&
        (mode == GLIM_REF_PHONG_WIN || requested_shade_model == GLIM_REF_PHONG_WIN))
        glim_ref_unsupported("glShadeModel(GL_PHONG_WIN) inside a display list");
    glim_ref_state_change("glShadeModel in a glimVertexNormals group");
    if (glim_ref_forced_shade_model) mode = glim_ref_forced_shade_model;
    if (mode == GLIM_REF_PHONG_WIN) {
        requested_shade_model = mode;
        /* Varyings interpolate smoothly; the program does the rest. */
        glShadeModel(GL_SMOOTH);
    } else {
        glShadeModel(mode);
        if (mode == GL_FLAT || mode == GL_SMOOTH) requested_shade_model = mode;
    }
    glim_ref_sync_program();
}

/* Enabling colour material (or changing its mode while enabled) must apply
 * the current colour at once (spec 2.14.3). Mesa 22.3 applies the colour it
 * has flushed to its context, which misses a glColor issued after glMaterial
 * and still pending in its vertex module (checked: glMaterialfv, glColor3f,
 * glEnable(GL_COLOR_MATERIAL) leaves the old diffuse). Querying the current
 * colour first flushes it, so the enable sees the right value. */
static void flush_current_color(void)
{
    GLfloat color[4];
    glGetFloatv(GL_CURRENT_COLOR, color);
}

void glim_ref_enable(GLenum cap)
{
    glim_ref_state_change("glEnable in a glimVertexNormals group");
    check_compiled_uniforms("glEnable inside a display list with the GLSL reference programs");
    if (cap == GL_COLOR_MATERIAL) flush_current_color();
    glEnable(cap);
    glim_ref_sync_program();
}

void glim_ref_disable(GLenum cap)
{
    glim_ref_state_change("glDisable in a glimVertexNormals group");
    check_compiled_uniforms("glDisable inside a display list with the GLSL reference programs");
    glDisable(cap);
    glim_ref_sync_program();
}

/* Returns 1 if pname is glim's and was handled here. */
static int glim_light_model(GLenum pname, GLint param)
{
    glim_ref_state_change("glLightModel in a glimVertexNormals group");
    check_compiled_uniforms("glLightModel inside a display list with the GLSL reference programs");
    if (pname != GLIM_SPECULAR_MODEL) return 0;
    if (param == GLIM_REFLECTION) reflection_specular = 1;
    else if (param == GLIM_HALFWAY) reflection_specular = 0;
    else glim_ref_unsupported("glLightModel(GLIM_SPECULAR_MODEL) with an unknown value");
    glim_ref_sync_program();
    return 1;
}

/* The GLSL programs read the fog mode from a uniform. */
void glim_ref_fog_changed(void) { glim_ref_sync_program(); }

void glim_ref_light_modeli(GLenum pname, GLint param)
{
    if (glim_light_model(pname, param)) return;
    glLightModeli(pname, param);
    glim_ref_sync_program();
}

void glim_ref_light_modelf(GLenum pname, GLfloat param)
{
    if (glim_light_model(pname, (GLint)param)) return;
    glLightModelf(pname, param);
    glim_ref_sync_program();
}

void glim_ref_light_modeliv(GLenum pname, const GLint *params)
{
    if (glim_light_model(pname, params[0])) return;
    glLightModeliv(pname, params);
    glim_ref_sync_program();
}

void glim_ref_light_modelfv(GLenum pname, const GLfloat *params)
{
    if (glim_light_model(pname, (GLint)params[0])) return;
    glLightModelfv(pname, params);
    glim_ref_sync_program();
}

void glim_ref_color_material(GLenum face, GLenum mode)
{
    glim_ref_state_change("glColorMaterial in a glimVertexNormals group");
    check_compiled_uniforms("glColorMaterial inside a display list with the GLSL reference programs");
    flush_current_color();
    glColorMaterial(face, mode);
    glim_ref_sync_program();
}

/* Mesa 22.3 keeps a glMaterial issued outside glBegin/glEnd pending in its
 * vertex module; fixed function picks it up, but the GLSL built-in
 * gl_FrontMaterial/gl_BackMaterial uniforms kept the old value in the next
 * draw (checked on lightmodel_ambient). Reading the material back flushes it. */
static void flush_material(void)
{
    GLfloat value[4];
    glim_ref_state_change("glMaterial in a glimVertexNormals group");
    if (!glim_ref_window.created) return;
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, value);
}

void glim_ref_materialf(GLenum face, GLenum pname, GLfloat param)
{
    glMaterialf(face, pname, param);
    flush_material();
}

void glim_ref_materiali(GLenum face, GLenum pname, GLint param)
{
    glMateriali(face, pname, param);
    flush_material();
}

void glim_ref_materialfv(GLenum face, GLenum pname, const GLfloat *params)
{
    glMaterialfv(face, pname, params);
    flush_material();
}

void glim_ref_materialiv(GLenum face, GLenum pname, const GLint *params)
{
    glMaterialiv(face, pname, params);
    flush_material();
}

void glim_ref_clear(GLbitfield mask)
{
    glim_ref_state_change("glClear in a glimVertexNormals group");
    if (compiling_list()) glim_ref_unsupported("glClear inside a display list");
    if (mask & GL_COLOR_BUFFER_BIT) glGetFloatv(GL_COLOR_CLEAR_VALUE, glim_ref_background);
    glClear(mask);
}

/* glPopAttrib restores enables and the light model behind the hooks' back: the
 * uniforms are refreshed from the restored state. */
void glim_ref_pop_attrib(void)
{
    glim_ref_state_change("glPopAttrib in a glimVertexNormals group");
    check_compiled_uniforms("glPopAttrib inside a display list with the GLSL reference programs");
    glPopAttrib();
    glim_ref_sync_program();
}

/* ---- glim extensions ---- */

void glimDrawGLTF(const char *path)
{
    (void)path;
    glim_ref_unsupported("glimDrawGLTF");
}

/* Only affects glimDrawGLTF, which is reported on its own. */
void glimGLTFMaterials(GLboolean on) { (void)on; }

/* ---- GLUT: one offscreen window, one frame ---- */

void glim_ref_glut_init(int *argc, char **argv)
{
    (void)argc;
    (void)argv;
}

void glim_ref_glut_init_display_mode(unsigned int mode) { glim_ref_window.display_mode = mode; }

void glim_ref_glut_init_window_size(int width, int height)
{
    glim_ref_window.requested_width = width;
    glim_ref_window.requested_height = height;
}

void glim_ref_glut_init_window_position(int x, int y)
{
    (void)x;
    (void)y;
}

int glim_ref_glut_create_window(const char *title)
{
    (void)title;
    glim_ref_window.glut_window = 1;
    if (!glim_ref_window.created && !glim_ref_create_context()) exit(1);
    return 1;
}

void glim_ref_glut_display_func(void (*callback)(void)) { glim_ref_window.display = callback; }

void glim_ref_glut_reshape_func(void (*callback)(int, int)) { glim_ref_window.reshape = callback; }

void glim_ref_glut_idle_func(void (*callback)(void)) { (void)callback; }

void glim_ref_glut_keyboard_func(void (*callback)(unsigned char, int, int)) { (void)callback; }

int glim_ref_glut_create_menu(void (*callback)(int))
{
    static int menus;
    (void)callback;
    return ++menus;
}

void glim_ref_glut_menu_item(const char* label, int value) { (void)label; (void)value; }

void glim_ref_glut_attach_menu(int button) { (void)button; }

/* GLUT's loop never returns: it draws the frame, then the driver writes the
 * image and exits, as closing the window would. */
void glim_ref_glut_main_loop(void)
{
    glim_ref_run_display();
    exit(glim_ref_finish());
}

void glim_ref_glut_swap_buffers(void) { glFinish(); }

void glim_ref_glut_post_redisplay(void) {}
