/* minigl-test: osmesa EXACT bg=0,0,0 */
/* One smooth-shaded triangle into an OSMesa RGBA buffer. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdlib.h>
#include "ppm.h"

int main(int argc, char **argv)
{
    const int w = 128, h = 96;
    unsigned char *buf = malloc(w * h * 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 1;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.8f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.6f);
    glColor3f(0, 0, 1); glVertex2f(-0.1f, 0.9f);
    glEnd();
    glFinish();
    if (write_ppm(argc > 1 ? argv[1] : "out.ppm", buf, w, h))
        return 1;
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
