/* minigl-test: osmesa EXACT bg=0,0,0 */
/* glFrontFace(GL_CW) with front faces culled: only the counter-clockwise triangle stays. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    example_begin(96, 96);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFrontFace(GL_CW);
    glCullFace(GL_FRONT);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex2f(-0.9f, -0.9f); glVertex2f(-0.1f, -0.9f); glVertex2f(-0.5f, 0.5f);
    glColor3f(0, 1, 1);
    glVertex2f(0.1f, -0.9f); glVertex2f(0.5f, 0.5f); glVertex2f(0.9f, -0.9f);
    glEnd();
    return example_end(argc, argv);
}
