/* minigl-test: osmesa EXACT bg=0,0,0 stdout=same */
/* Two interpenetrating triangles resolved by the depth test; prints the depth buffer
 * at three pixels through OSMesaGetDepthBuffer. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    GLint w, h, bpv;
    void *depth;
    example_begin(100, 80);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.5f, 0);
    glVertex3f(-0.9f, -0.9f, -0.5f); glVertex3f(0.9f, -0.9f, -0.5f); glVertex3f(0, 0.9f, 0.5f);
    glColor3f(0, 0.5f, 1);
    glVertex3f(-0.9f, 0.9f, -0.5f); glVertex3f(0.9f, 0.9f, -0.5f); glVertex3f(0, -0.9f, 0.5f);
    glEnd();
    glFinish();
    if (OSMesaGetDepthBuffer(example_ctx, &w, &h, &bpv, &depth) && bpv == 4) {
        const unsigned *d = depth;
        printf("depth %dx%d: %06x %06x %06x\n", w, h, d[0] & 0xffffff, d[40 * w + 50] & 0xffffff, d[70 * w + 50] & 0xffffff);
    }
    return example_end(argc, argv);
}
