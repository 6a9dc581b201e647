/* Mesa's raw behaviour when GL_COLOR_MATERIAL is enabled: the specification says the
 * selected material parameters "track the current color at all times" once it is enabled,
 * so enabling takes the current colour at once (glim does, and the conformance harness
 * flushes it for Mesa). Mesa keeps the material until the next glColor. This program draws
 * a lit triangle with diffuse 0.5 and current colour 1 and exits 0 while Mesa still keeps
 * 0.5 (the deviation documented in docs/accuracy.md), 1 once Mesa follows the
 * specification, so that the documentation is revisited. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

static int draw(unsigned char *buf, int color_first) {
    GLfloat half[] = {0.5f, 0.5f, 0.5f, 1.0f}, dir[] = {0.0f, 0.0f, 1.0f, 0.0f};
    GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glDisable(GL_COLOR_MATERIAL);
    if (color_first) {
        glColor3f(1.0f, 1.0f, 1.0f);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, half);
    } else {
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, half);
        glColor3f(1.0f, 1.0f, 1.0f);
    }
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLES);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(3.0f, -1.0f);
    glVertex2f(-1.0f, 3.0f);
    glEnd();
    glFinish();
    return buf[(32 * 64 + 32) * 4];
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    unsigned char *buf = malloc(64 * 64 * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64)) return 77;
    int deviates = 1;
    for (int color_first = 0; color_first < 2; color_first++) {
        const int red = draw(buf, color_first);
        printf("%s: red %d (the specification gives 255, keeping the material 128)\n",
               color_first ? "glColor, glMaterial, glEnable" : "glMaterial, glColor, glEnable", red);
        deviates = deviates && red == 128;
    }
    printf("%s: %s\n", (const char *)glGetString(GL_RENDERER),
           deviates ? "Mesa still keeps the material (documented deviation)" : "Mesa now follows the specification");
    free(buf);
    OSMesaDestroyContext(ctx);
    return deviates ? 0 : 1;
}
