/* minigl-test: osmesa SHADED bg=0,0,0 */
/* glColorMaterial(GL_FRONT, GL_DIFFUSE) with per-vertex colours on a lit, smooth fan. */
#include "osmesa_setup.h"
#include <math.h>

int main(int argc, char **argv)
{
    static const float grey[4] = {0.5f, 0.5f, 0.5f, 1}, pos[4] = {0.5f, 1, 1, 0};
    int i;
    example_begin(128, 128);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0, 0, 1);
    glColor3f(1, 1, 1);
    glVertex2f(0, -0.2f);
    for (i = 0; i <= 16; i++) {
        float a = (float)i * 6.2831853f / 16.0f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.3f);
        glNormal3f(cosf(a) * 0.5f, sinf(a) * 0.5f, 1);
        glVertex2f(0.7f * cosf(a), -0.2f + 0.7f * sinf(a));
    }
    glEnd();
    return example_end(argc, argv);
}
