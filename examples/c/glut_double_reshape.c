/* minigl-test: glut SHADED bg=25,25,51 */
/* A double-buffered window whose reshape callback sets an orthographic projection with
 * the window's aspect; display draws a smooth hexagon and checks glutGet's window size. */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        float a = (float)i * 3.14159265f / 3.0f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.6f);
        glVertex2f(cosf(a), sinf(a));
    }
    glEnd();
    if (glutGet(GLUT_WINDOW_WIDTH) != 200 || glutGet(GLUT_WINDOW_HEIGHT) != 120)
        printf("unexpected window size\n");
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    double aspect = (double)w / (double)h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2 * aspect, 1.2 * aspect, -1.2, 1.2, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
    glutInitWindowSize(200, 120);
    glutCreateWindow("reshape");
    glClearColor(0.1f, 0.1f, 0.2f, 1);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
