/* minigl-test: glut SHADED bg=0,0,0 frames=3 needs=shapes */
/* GLUT's solid and wire shapes under two lights, turned by an idle callback: three
 * frames. */
#include <GL/glut.h>

static float angle;

static void display(void)
{
    static const float pos0[4] = {2, 3, 4, 0}, pos1[4] = {-3, -1, 2, 0};
    static const float warm[4] = {1, 0.8f, 0.6f, 1}, cool[4] = {0.3f, 0.4f, 0.9f, 1};
    static const float mat[4] = {0.7f, 0.7f, 0.7f, 1}, spec[4] = {1, 1, 1, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -8);
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, cool);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    glRotatef(angle, 0.3f, 1, 0);
    glPushMatrix(); glTranslatef(-2, 1, 0); glutSolidSphere(0.8, 24, 16); glPopMatrix();
    glPushMatrix(); glTranslatef(0, 1, 0); glutSolidCube(1.2); glPopMatrix();
    glPushMatrix(); glTranslatef(2, 1, 0); glutSolidTorus(0.25, 0.6, 16, 24); glPopMatrix();
    glPushMatrix(); glTranslatef(-2, -1.2f, 0); glRotatef(-90, 1, 0, 0); glutSolidCone(0.7, 1.4, 20, 4); glPopMatrix();
    glPushMatrix(); glTranslatef(0, -1.2f, 0); glutSolidTeapot(0.6); glPopMatrix();
    glPushMatrix(); glTranslatef(2, -1.2f, 0); glScalef(0.7f, 0.7f, 0.7f); glutSolidIcosahedron(); glPopMatrix();
    glDisable(GL_LIGHTING);
    glColor3f(1, 1, 0);
    glutWireCube(4.5);
    glEnable(GL_LIGHTING);
    glutSwapBuffers();
}

static void idle(void)
{
    angle += 15;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 180);
    glutCreateWindow("shapes");
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
