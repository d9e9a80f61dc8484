/* minigl-test: osmesa SHADED bg=0,0,0 */
/* A finely tessellated smooth plane under a spot light with attenuation and a second,
 * coloured directional light with specular highlights. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    static const float spot_pos[4] = {0, 0, 2, 1}, spot_dir[3] = {0.2f, 0, -1};
    static const float white[4] = {1, 1, 1, 1}, blue[4] = {0.2f, 0.3f, 1, 1};
    static const float dir[4] = {-1, 1, 1, 0}, mat[4] = {0.8f, 0.8f, 0.8f, 1};
    int i, j;
    const int n = 24;
    example_begin(128, 128);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -3);
    glRotatef(-30, 1, 0, 0);
    glLightfv(GL_LIGHT0, GL_POSITION, spot_pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 8);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT1, GL_POSITION, dir);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glNormal3f(0, 0, 1);
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -1.5f + 3.0f * (float)i / (float)n;
            glVertex3f(x, -1.5f + 3.0f * (float)(j + 1) / (float)n, 0);
            glVertex3f(x, -1.5f + 3.0f * (float)j / (float)n, 0);
        }
        glEnd();
    }
    return example_end(argc, argv);
}
