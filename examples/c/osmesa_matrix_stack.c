/* minigl-test: osmesa EXACT bg=0,0,0 stdout=same */
/* glPushMatrix/glPopMatrix around transformed copies of a triangle, glGetIntegerv of the
 * stack depths and glGetDoublev of the modelview matrix. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    GLint depth;
    GLdouble m[16];
    int i;
    example_begin(120, 120);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 6; i++) {
        glPushMatrix();
        glRotatef(60.0f * (float)i, 0, 0, 1);
        glTranslatef(0.5f, 0, 0);
        glScalef(0.3f, 0.2f, 1);
        glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
        glGetDoublev(GL_MODELVIEW_MATRIX, m);
        printf("%d: depth %d m %.5f %.5f %.5f %.5f\n", i, depth, m[0], m[1], m[12], m[13]);
        glBegin(GL_TRIANGLES);
        glColor3f((float)i / 5.0f, 1 - (float)i / 5.0f, 0.5f);
        glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1);
        glEnd();
        glPopMatrix();
    }
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    printf("final depth %d\n", depth);
    return example_end(argc, argv);
}
