/* minigl-test: glut SHADED bg=0,0,0 frames=3 */
/* An idle-driven animation: each idle call turns the square by 10 degrees and posts a
 * redisplay; three frames are compared. */
#include <GL/glut.h>

static float angle;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    glRotatef(angle, 0, 0, 1);
    glBegin(GL_QUADS);
    glColor3f(1, 0.5f, 0); glVertex2f(-0.5f, -0.5f);
    glColor3f(0, 0.5f, 1); glVertex2f(0.5f, -0.5f);
    glColor3f(1, 1, 1); glVertex2f(0.5f, 0.5f);
    glColor3f(0.3f, 1, 0.3f); glVertex2f(-0.5f, 0.5f);
    glEnd();
    glPopMatrix();
    glutSwapBuffers();
}

static void idle(void)
{
    angle += 10;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(128, 128);
    glutCreateWindow("spin");
    glClearColor(0, 0, 0, 1);
    glutDisplayFunc(display);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
