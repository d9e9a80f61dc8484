/* minigl-test: osmesa EXACT bg=25,25,25 stdout=same glu=system */
/* gluPerspective and gluLookAt, checked by the matrices glGetFloatv returns and by a
 * floor grid. Built against Mesa with the system's libGLU, whose functions minigl's
 * replace when preloaded; linked with minigl first and the system's libGLU after it,
 * whose GL calls then resolve to minigl's. */
#include "osmesa_setup.h"
#include <GL/glu.h>

int main(int argc, char **argv)
{
    float m[16];
    int i, j;
    example_begin(160, 120);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(50, 160.0 / 120.0, 0.5, 20);
    glGetFloatv(GL_PROJECTION_MATRIX, m);
    printf("projection %.6f %.6f %.6f %.6f\n", m[0], m[5], m[10], m[14]);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(3, 2, 4, 0, 0, 0, 0, 1, 0);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    for (i = 0; i < 16; i++)
        printf("%.6f%c", m[i], i % 4 == 3 ? '\n' : ' ');
    glShadeModel(GL_FLAT);
    for (i = -4; i < 4; i++)
        for (j = -4; j < 4; j++) {
            glColor3f((i + j) & 1 ? 0.9f : 0.3f, 0.4f, (float)(i + 4) / 8.0f);
            glBegin(GL_TRIANGLES);
            glVertex3f((float)i * 0.5f, 0, (float)j * 0.5f);
            glVertex3f((float)i * 0.5f, 0, (float)(j + 1) * 0.5f);
            glVertex3f((float)(i + 1) * 0.5f, 0, (float)(j + 1) * 0.5f);
            glEnd();
        }
    return example_end(argc, argv);
}
