/* minigl-test: glut SHADED bg=0,0,0 frames=3 */
/* A timer-driven animation: a 100 ms timer grows the bar by a step once the last step
 * was shown and posts a redisplay, so each frame shows one more step whatever the clock
 * (freeglut's first frame comes after window mapping, minigl's at virtual time 0). */
#include <GL/glut.h>

static int steps, shown;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.6f, 0.2f);
    glRectf(-0.9f, -0.2f, -0.9f + 0.3f * (float)(steps + 1), 0.2f);
    glutSwapBuffers();
    shown = 1;
}

static void tick(int value)
{
    if (shown) {
        steps++;
        shown = 0;
        glutPostRedisplay();
    }
    glutTimerFunc(100, tick, value + 1);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(120, 40);
    glutCreateWindow("timer");
    glClearColor(0, 0, 0, 1);
    glutDisplayFunc(display);
    glutTimerFunc(100, tick, 1);
    glutMainLoop();
    return 0;
}
