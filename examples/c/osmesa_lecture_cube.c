/* minigl-test: osmesa SHADED bg=255,255,255 */
/* The lecture's lit cube (flat shading, one directional light, z-buffer) on OSMesa. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdlib.h>
#include "ppm.h"

static const float faces[6][5][3] = {
    {{0, 0, 1}, {-0.5f, 0.5f, 0.5f}, {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}},
    {{0, 0, -1}, {0.5f, 0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {-0.5f, -0.5f, -0.5f}, {-0.5f, 0.5f, -0.5f}},
    {{-1, 0, 0}, {-0.5f, 0.5f, -0.5f}, {-0.5f, -0.5f, -0.5f}, {-0.5f, -0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f}},
    {{1, 0, 0}, {0.5f, 0.5f, 0.5f}, {0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}},
    {{0, 1, 0}, {-0.5f, 0.5f, -0.5f}, {-0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, -0.5f}},
    {{0, -1, 0}, {-0.5f, -0.5f, 0.5f}, {-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, 0.5f}},
};

int main(int argc, char **argv)
{
    const int w = 256, h = 256;
    static const float green[4] = {0, 0.7f, 0, 1}, amb[4] = {0.3f, 0.3f, 0.3f, 1};
    static const float dif[4] = {0.5f, 0.5f, 0.5f, 1}, pos[4] = {1, 1, 1, 0};
    unsigned char *buf = malloc(w * h * 4);
    int f, v;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h))
        return 1;
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 7);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glTranslatef(0, 0, -3);
    glRotatef(20, 1, 0, 0);
    glRotatef(20, 0, 1, 0);
    for (f = 0; f < 6; f++) {
        glBegin(GL_POLYGON);
        glNormal3fv(faces[f][0]);
        for (v = 1; v < 5; v++)
            glVertex3fv(faces[f][v]);
        glEnd();
    }
    glFlush();
    if (write_ppm(argc > 1 ? argv[1] : "out.ppm", buf, w, h))
        return 1;
    OSMesaDestroyContext(ctx);
    return 0;
}
