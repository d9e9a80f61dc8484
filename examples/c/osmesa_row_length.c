/* minigl-test: osmesa EXACT bg=0,77,0 stdout=same */
/* OSMesaPixelStore(OSMESA_ROW_LENGTH, 64): a 40x30 picture in a buffer whose rows are 64
 * pixels apart; the bytes past each row's 40 pixels stay as the program left them. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    enum { W = 40, H = 30, STRIDE = 64 };
    static unsigned char buf[STRIDE * H * 4], out[W * H * 4];
    GLint v;
    int x, y, untouched = 1;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    for (x = 0; x < (int)sizeof buf; x++)
        buf[x] = 0xA5;
    if (!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
    OSMesaPixelStore(OSMESA_ROW_LENGTH, STRIDE);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    printf("ROW_LENGTH %d\n", v);
    glClearColor(0, 0.3f, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0); glVertex2f(-1, -1); glVertex2f(1, -0.5f); glVertex2f(-0.5f, 1);
    glEnd();
    glFinish();
    for (y = 0; y < H; y++) {
        for (x = 0; x < W * 4; x++)
            out[y * W * 4 + x] = buf[y * STRIDE * 4 + x];
        for (x = W * 4; x < STRIDE * 4; x++)
            untouched &= buf[y * STRIDE * 4 + x] == 0xA5;
    }
    printf("padding untouched: %d\n", untouched);
    OSMesaDestroyContext(c);
    return write_ppm(argc > 1 ? argv[1] : "out.ppm", out, W, H);
}
