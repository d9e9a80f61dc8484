/* minigl-test: osmesa EXACT bg=255,255,255 stdout=same */
/* glReadPixels of a rendered frame (RGBA bytes), printed at a few pixels and written
 * as the frame instead of the OSMesa buffer. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    static unsigned char px[64 * 64 * 4];
    int i;
    example_begin(64, 64);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3ub(200, 30, 90);
    glVertex2f(0, 0);
    for (i = 0; i <= 6; i++) {
        glColor3ub(30 * i, 200 - 20 * i, 90);
        glVertex2f(0.9f * (i % 2 ? 0.5f : 1.0f) * (float)(i - 3) / 3.0f, i % 3 == 0 ? 0.8f : -0.8f);
    }
    glEnd();
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("error %x\n", glGetError());
    for (i = 0; i < 64 * 64; i += 517)
        printf("%d: %d %d %d %d\n", i, px[4 * i], px[4 * i + 1], px[4 * i + 2], px[4 * i + 3]);
    glFinish();
    for (i = 0; i < 64 * 64 * 4; i++)
        example_buf[i] = px[i];
    if (write_ppm(argc > 1 ? argv[1] : "out.ppm", px, 64, 64))
        return 1;
    OSMesaDestroyContext(example_ctx);
    return 0;
}
