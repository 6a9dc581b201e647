/* Mesa's glPopAttrib(GL_ENABLE_BIT) and the light enables: the specification puts each
 * GL_LIGHTi enable in the enable group (GL 1.5 table 6.11, "lighting/enable"), so popping
 * GL_ENABLE_BIT restores it (glim does). Mesa 22.3 keeps the enable as it is, while
 * GL_LIGHTING_BIT restores it. This program exits 0 while Mesa still deviates (the
 * deviation documented in docs/accuracy.md) and 1 once Mesa follows the specification,
 * so that the documentation is revisited. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

static int after_pop(GLbitfield mask, int before, int inside) {
    if (before) glEnable(GL_LIGHT3); else glDisable(GL_LIGHT3);
    glPushAttrib(mask);
    if (inside) glEnable(GL_LIGHT3); else glDisable(GL_LIGHT3);
    glPopAttrib();
    return glIsEnabled(GL_LIGHT3) ? 1 : 0;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    unsigned char *buf = malloc(16 * 16 * 4);
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16)) return 77;
    const int enable_on = after_pop(GL_ENABLE_BIT, 0, 1), enable_off = after_pop(GL_ENABLE_BIT, 1, 0);
    const int lighting_on = after_pop(GL_LIGHTING_BIT, 0, 1), lighting_off = after_pop(GL_LIGHTING_BIT, 1, 0);
    printf("GL_ENABLE_BIT: enabled inside -> %d, disabled inside -> %d (the specification gives 0, 1)\n", enable_on,
           enable_off);
    printf("GL_LIGHTING_BIT: enabled inside -> %d, disabled inside -> %d\n", lighting_on, lighting_off);
    if (lighting_on != 0 || lighting_off != 1) {
        printf("unexpected: GL_LIGHTING_BIT does not restore the enable either\n");
        return 1;
    }
    const int deviates = enable_on == 1 && enable_off == 0;
    printf(deviates ? "Mesa still keeps the light enables at glPopAttrib(GL_ENABLE_BIT)\n"
                    : "Mesa now follows the specification: update docs/accuracy.md and remove this test\n");
    OSMesaDestroyContext(ctx);
    free(buf);
    return deviates ? 0 : 1;
}
