/* minigl-test: osmesa SHADED bg=0,0,0 */
/* A smooth quad cut by two user clip planes (GL 1.5 section 2.12). */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    static const double p0[4] = {1, 1, 0, 0.2}, p1[4] = {-1, 0.3, 0, 0.6};
    example_begin(128, 128);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glClipPlane(GL_CLIP_PLANE0, p0);
    glClipPlane(GL_CLIP_PLANE1, p1);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE1);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.9f);
    glColor3f(0, 0, 1); glVertex2f(-0.9f, 0.9f);
    glColor3f(1, 1, 1); glVertex2f(0.9f, 0.9f);
    glEnd();
    return example_end(argc, argv);
}
