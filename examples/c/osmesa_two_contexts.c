/* minigl-test: osmesa EXACT bg=0,0,0 */
/* Two contexts with their own state and buffers, made current in turn; the frame puts
 * their pictures side by side. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    enum { W = 40, H = 40 };
    static unsigned char a[W * H * 4], b[W * H * 4], out[2 * W * H * 4];
    OSMesaContext ca = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    OSMesaContext cb = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int x, y, round;
    for (round = 0; round < 3; round++) {
        if (!OSMesaMakeCurrent(ca, a, GL_UNSIGNED_BYTE, W, H)) return 1;
        if (round == 0) {
            glClearColor(0, 0, 0, 1);
            glShadeModel(GL_FLAT);
        }
        glClear(GL_COLOR_BUFFER_BIT);
        glRotatef(15, 0, 0, 1);
        glBegin(GL_TRIANGLES);
        glColor3f(1, 0.5f, 0); glVertex2f(-0.7f, -0.7f); glVertex2f(0.7f, -0.7f); glVertex2f(0, 0.7f);
        glEnd();
        glFlush();
        if (!OSMesaMakeCurrent(cb, b, GL_UNSIGNED_BYTE, W, H)) return 1;
        if (round == 0)
            glClearColor(0, 0, 0.5f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glTranslatef(0.1f, 0, 0);
        glBegin(GL_TRIANGLES);
        glColor3f(0, 1, 0); glVertex2f(-0.7f, -0.7f);
        glColor3f(0, 0, 1); glVertex2f(0.7f, -0.7f);
        glColor3f(1, 0, 0); glVertex2f(0, 0.7f);
        glEnd();
        glFinish();
    }
    for (y = 0; y < H; y++)
        for (x = 0; x < W * 4; x++) {
            out[y * 2 * W * 4 + x] = a[y * W * 4 + x];
            out[y * 2 * W * 4 + W * 4 + x] = b[y * W * 4 + x];
        }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ca);
    OSMesaDestroyContext(cb);
    return write_ppm(argc > 1 ? argv[1] : "out.ppm", out, 2 * W, H);
}
