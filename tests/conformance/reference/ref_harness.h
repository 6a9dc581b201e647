/* Internal interface between the reference driver (ref_driver.c), the call
 * hooks (ref_hooks.c) and the GLSL lighting programs (ref_shaders.c). */
#ifndef GLIM_REF_HARNESS_H
#define GLIM_REF_HARNESS_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#define GLIM_REF_PHONG_WIN 0x80EA

/* What the scene asked for through GLUT, and what the driver decided. */
typedef struct GlimRefWindow {
    int requested_width, requested_height; /* glutInitWindowSize, 0 if never called */
    int forced_width, forced_height;       /* --size, 0 if not given */
    int created;                           /* the OSMesa context exists and is current */
    int glut_window;                       /* glutCreateWindow made it: buffers by display_mode */
    unsigned int display_mode;             /* glutInitDisplayMode, freeglut's default until called */
    void (*display)(void);                 /* glutDisplayFunc */
    void (*reshape)(int, int);             /* glutReshapeFunc */
} GlimRefWindow;

extern GlimRefWindow glim_ref_window;

/* Creates the OSMesa context at the size --size, glutInitWindowSize or the
 * default gives; returns 0 on failure (message already printed by main). */
int glim_ref_create_context(void);

/* Binds the program the requested state needs and refreshes its uniforms
 * (ref_hooks.c); called after each hooked call and at context creation. */
void glim_ref_sync_program(void);

/* Ends an open glimVertexNormals group: draws what it recorded (ref_normals.c). */
void glim_ref_end_normal_group(void);

/* Runs the display callback once (the frame glim renders). */
void glim_ref_run_display(void);

/* Writes the image (and runs --repeat); returns the exit status. */
int glim_ref_finish(void);

/* Set when the scene used something the reference cannot reproduce; the
 * driver then exits with status 77 ("skip") after naming it. */
void glim_ref_unsupported(const char *what);
extern const char *glim_ref_unsupported_feature;

/* --glsl-lighting: light per vertex with the harness's GLSL program instead
 * of Mesa's fixed function, to check that program (the same lighting code
 * serves GL_PHONG_WIN) against Mesa's own lighting on any scene. */
extern int glim_ref_force_glsl;

/* --shading flat|smooth|phong, as glim's option: replaces every
 * glShadeModel and the initial GL_SMOOTH; 0 when not given. */
extern GLenum glim_ref_forced_shade_model;
void glim_ref_shade_model(GLenum mode); /* the glShadeModel hook (ref_hooks.c) */

/* Clear colour of the last glClear with GL_COLOR_BUFFER_BIT; (0,0,0,0), the
 * default framebuffer's content, if the scene never cleared colour. */
extern GLfloat glim_ref_background[4];

/* ---- GLSL programs (ref_shaders.c) ---- */
typedef enum GlimRefProgram {
    GLIM_REF_FIXED_FUNCTION = 0,
    GLIM_REF_PER_FRAGMENT,  /* GL_PHONG_WIN */
    GLIM_REF_PER_VERTEX     /* Gouraud/flat with glim's reflection-vector specular */
} GlimRefProgram;

/* Compiles both programs; returns 0 and prints the log on failure. */
int glim_ref_shaders_init(void);
/* Binds the program (0 = fixed function). */
void glim_ref_use_program(GlimRefProgram which);
/* Uploads the enables and light-model flags the programs read as uniforms. */
void glim_ref_update_uniforms(int reflection_specular);

#endif
