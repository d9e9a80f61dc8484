/* minigl-test: osmesa EXACT bg=0,0,0 stdout=same */
/* OSMesaPixelStore(OSMESA_Y_UP, 0): the buffer's first row is the top one. The program
 * flips it back for the frame and prints the OSMesa integers it reads. */
#include "osmesa_setup.h"

int main(int argc, char **argv)
{
    enum { W = 48, H = 32 };
    static unsigned char buf[W * H * 4], flipped[W * H * 4];
    GLint v;
    int y;
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1); glVertex2f(-1, -1);
    glColor3f(1, 0, 1); glVertex2f(1, -1);
    glColor3f(0, 1, 0); glVertex2f(-1, 0.5f);
    glEnd();
    glFinish();
    OSMesaGetIntegerv(OSMESA_Y_UP, &v); printf("Y_UP %d\n", v);
    OSMesaGetIntegerv(OSMESA_WIDTH, &v); printf("WIDTH %d\n", v);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v); printf("HEIGHT %d\n", v);
    OSMesaGetIntegerv(OSMESA_FORMAT, &v); printf("FORMAT 0x%x\n", v);
    OSMesaGetIntegerv(OSMESA_TYPE, &v); printf("TYPE 0x%x\n", v);
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v); printf("MAX_WIDTH %d\n", v);
    printf("current is c: %d\n", OSMesaGetCurrentContext() == c);
    for (y = 0; y < H; y++)
        for (v = 0; v < W * 4; v++)
            flipped[(H - 1 - y) * W * 4 + v] = buf[y * W * 4 + v];
    OSMesaDestroyContext(c);
    return write_ppm(argc > 1 ? argv[1] : "out.ppm", flipped, W, H);
}
