/* minigl-test: glut SHADED bg=0,0,0 needs=quadrics glu=system */
/* GLU quadrics in a GLUT window: a smooth sphere, a flat-shaded cylinder, a partial disk,
 * lit by one light. */
#include <GL/glut.h>

static GLUquadric *q;

static void display(void)
{
    static const float pos[4] = {1, 2, 3, 0}, mat[4] = {0.3f, 0.8f, 0.5f, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -6);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat);
    glPushMatrix(); glTranslatef(-1.5f, 0, 0); gluQuadricNormals(q, GLU_SMOOTH); gluSphere(q, 0.9, 20, 14); glPopMatrix();
    glPushMatrix(); glRotatef(-70, 1, 0, 0); gluQuadricNormals(q, GLU_FLAT); gluCylinder(q, 0.5, 0.3, 1.2, 12, 3); glPopMatrix();
    glPushMatrix(); glTranslatef(1.6f, 0, 0); gluPartialDisk(q, 0.2, 0.8, 16, 3, 30, 270); glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40, (double)w / h, 1, 20);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 120);
    glutCreateWindow("quadrics");
    q = gluNewQuadric();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
