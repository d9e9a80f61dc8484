/* minigl-test: osmesa LOOSE bg=0,0,0 */
/* Lines, a line loop and wide points. */
#include "osmesa_setup.h"
#include <math.h>

int main(int argc, char **argv)
{
    int i;
    example_begin(128, 128);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        float a = (float)i * 3.14159265f / 6.0f;
        glColor3f(1, (float)i / 12.0f, 0);
        glVertex2f(0, 0);
        glVertex2f(0.9f * cosf(a), 0.9f * sinf(a));
    }
    glEnd();
    glColor3f(0, 1, 1);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-0.7f, -0.7f); glVertex2f(0.6f, -0.75f); glVertex2f(0.1f, 0.8f);
    glEnd();
    glPointSize(4);
    glColor3f(1, 1, 1);
    glBegin(GL_POINTS);
    for (i = 0; i < 5; i++)
        glVertex2f(-0.8f + 0.4f * (float)i, -0.9f);
    glEnd();
    return example_end(argc, argv);
}
