/* minigl-test: glut EXACT bg=0,0,0 */
/* A window created without GLUT_DEPTH that still enables GL_DEPTH_TEST: with no depth
 * buffer the test passes everything, so the later (farther) triangle is drawn on top. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex3f(-0.8f, -0.8f, -0.5f); glVertex3f(0.8f, -0.8f, -0.5f); glVertex3f(0, 0.8f, -0.5f);
    glColor3f(0, 0, 1);
    glVertex3f(-0.8f, 0.8f, 0.5f); glVertex3f(0.8f, 0.8f, 0.5f); glVertex3f(0, -0.8f, 0.5f);
    glEnd();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(100, 100);
    glutCreateWindow("no depth");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
