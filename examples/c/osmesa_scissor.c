/* minigl-test: osmesa EXACT bg=0,0,255 */
/* glScissor limits both glClear and drawing. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    example_begin(100, 100);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 20, 50, 40);
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(30, 30, 60, 60);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1);
    glEnd();
    return example_end(argc, argv);
}
