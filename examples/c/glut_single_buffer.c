/* minigl-test: glut EXACT bg=0,0,0 */
/* A single-buffered window (GLUT_SINGLE): the frame is what display leaves after glFlush.
 * No reshape callback: GLUT's default sets the viewport. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(-0.8f, -0.8f);
    glColor3f(0, 1, 0); glVertex2f(0.8f, -0.8f);
    glColor3f(0, 0, 1); glVertex2f(0.8f, 0.8f);
    glColor3f(1, 1, 0); glVertex2f(-0.8f, 0.8f);
    glEnd();
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(150, 100);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("single");
    glClearColor(0, 0, 0, 0);
    glShadeModel(GL_FLAT);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
