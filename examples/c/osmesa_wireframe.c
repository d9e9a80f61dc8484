/* minigl-test: osmesa LOOSE bg=255,255,255 */
/* A culled cube in glPolygonMode(GL_LINE), the lecture's wireframe view. */
#include "osmesa_setup.h"

static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}};
static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

int main(int argc, char **argv)
{
    int i, j;
    example_begin(160, 120);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1.33, 1.33, -1, 1, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0, 0, -5);
    glRotatef(30, 1, 0, 0);
    glRotatef(-40, 0, 1, 0);
    glEnable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(0, 0, 0);
    for (i = 0; i < 6; i++) {
        glBegin(GL_QUADS);
        for (j = 0; j < 4; j++)
            glVertex3fv(v[f[i][j]]);
        glEnd();
    }
    return example_end(argc, argv);
}
