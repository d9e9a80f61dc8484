/* minigl-test: glut SHADED bg=255,255,255 */
/* The lecture's lit cube as a GLUT program: double-buffered, depth-tested, flat-shaded,
 * one directional light; the reshape callback sets the viewport and the frustum. */
#include <GL/glut.h>

static const float faces[6][5][3] = {
    {{0, 0, 1}, {-0.5f, 0.5f, 0.5f}, {-0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}},
    {{0, 0, -1}, {0.5f, 0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {-0.5f, -0.5f, -0.5f}, {-0.5f, 0.5f, -0.5f}},
    {{-1, 0, 0}, {-0.5f, 0.5f, -0.5f}, {-0.5f, -0.5f, -0.5f}, {-0.5f, -0.5f, 0.5f}, {-0.5f, 0.5f, 0.5f}},
    {{1, 0, 0}, {0.5f, 0.5f, 0.5f}, {0.5f, -0.5f, 0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, -0.5f}},
    {{0, 1, 0}, {-0.5f, 0.5f, -0.5f}, {-0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, -0.5f}},
    {{0, -1, 0}, {-0.5f, -0.5f, 0.5f}, {-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, 0.5f}},
};

static void display(void)
{
    static const float green[4] = {0, 0.7f, 0, 1}, amb[4] = {0.3f, 0.3f, 0.3f, 1};
    static const float dif[4] = {0.5f, 0.5f, 0.5f, 1}, pos[4] = {1, 1, 1, 0};
    int f, v;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glTranslatef(0, 0, -3);
    glRotatef(20, 1, 0, 0);
    glRotatef(20, 0, 1, 0);
    for (f = 0; f < 6; f++) {
        glBegin(GL_POLYGON);
        glNormal3fv(faces[f][0]);
        for (v = 1; v < 5; v++)
            glVertex3fv(faces[f][v]);
        glEnd();
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 7);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("lecture cube");
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glClearColor(1, 1, 1, 1);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
