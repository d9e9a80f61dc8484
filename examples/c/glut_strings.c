/* minigl-test: glut EXACT bg=0,0,0 */
/* A classic start-up: print glGetString's strings from the new window's context. */
#include <GL/glut.h>
#include <stdio.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.2f, 0.8f, 0.2f);
    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("strings");
    printf("GL_VENDOR   = %s\n", (const char *)glGetString(GL_VENDOR));
    printf("GL_RENDERER = %s\n", (const char *)glGetString(GL_RENDERER));
    printf("GL_VERSION  = %s\n", (const char *)glGetString(GL_VERSION));
    glClearColor(0, 0, 0, 1);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
