/* minigl-test: osmesa SHADED bg=0,0,0 needs=lists,arrays,quadrics */
/* An OSMesa program with the three features of classic offscreen tools: a display list
 * holding a lit GLU sphere, a cylinder and a disk, and a strip of quads drawn from
 * client vertex and colour arrays with glDrawArrays and glDrawElements. */
#include "osmesa_setup.h"
#include <GL/glu.h>

int main(int argc, char **argv)
{
    static const float pos[4] = {1, 1, 2, 0}, red[4] = {0.9f, 0.2f, 0.1f, 1};
    static float verts[10][3], colours[10][3];
    static const GLubyte order[] = {0, 1, 3, 2, 2, 3, 5, 4};
    GLUquadric *q = gluNewQuadric();
    GLuint list;
    int i;
    example_begin(160, 120);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(45, 160.0 / 120.0, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -6);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    gluSphere(q, 0.8, 24, 16);
    glTranslatef(1.6f, 0, 0);
    gluCylinder(q, 0.4, 0.2, 1.0, 16, 4);
    glTranslatef(-3.2f, 0, 0);
    gluDisk(q, 0.1, 0.5, 16, 2);
    glDisable(GL_LIGHTING);
    glEndList();
    glCallList(list);
    glLoadIdentity();
    glTranslatef(0, -1.5f, -6);
    for (i = 0; i < 10; i++) {
        verts[i][0] = -2.0f + 0.45f * (float)(i / 2);
        verts[i][1] = (i % 2) ? 0.4f : 0.0f;
        verts[i][2] = 0;
        colours[i][0] = (float)i / 9.0f;
        colours[i][1] = 1.0f - (float)i / 9.0f;
        colours[i][2] = 0.5f;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, verts);
    glColorPointer(3, GL_FLOAT, 0, colours);
    glDrawArrays(GL_QUAD_STRIP, 4, 6);
    glTranslatef(0, 0.6f, 0);
    glDrawElements(GL_QUADS, 8, GL_UNSIGNED_BYTE, order);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDeleteLists(list, 1);
    gluDeleteQuadric(q);
    return example_end(argc, argv);
}
