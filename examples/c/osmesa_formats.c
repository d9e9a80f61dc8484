/* minigl-test: osmesa SHADED bg=255,0,0 stdout=same */
/* The same picture into OSMESA_BGRA, OSMESA_ARGB and OSMESA_RGB buffers, each converted
 * back to RGB by the program; OSMESA_BGR and OSMESA_RGB_565 with GL_UNSIGNED_BYTE must
 * fail to become current. The frame is the BGRA picture. */
#include "osmesa_setup.h"

static void draw(void)
{
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3ub(10, 200, 90); glVertex2f(-1, -1);
    glColor3ub(250, 250, 0); glVertex2f(1, -1);
    glColor3ub(0, 60, 255); glVertex2f(-1, 1);
    glEnd();
    glFinish();
}

int main(int argc, char **argv)
{
    enum { W = 40, H = 30 };
    static unsigned char bgra[W * H * 4], argb[W * H * 4], rgb[W * H * 3], out[W * H * 4];
    OSMesaContext c1 = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, NULL);
    OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_ARGB, 0, 0, 0, NULL);
    OSMesaContext c3 = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, NULL);
    OSMesaContext c4 = OSMesaCreateContextExt(OSMESA_BGR, 0, 0, 0, NULL);
    OSMesaContext c5 = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, NULL);
    int i, same = 1;
    printf("created %d %d %d %d %d\n", !!c1, !!c2, !!c3, !!c4, !!c5);
    printf("BGR current: %d\n", OSMesaMakeCurrent(c4, rgb, GL_UNSIGNED_BYTE, W, H));
    printf("565/ubyte current: %d\n", OSMesaMakeCurrent(c5, rgb, GL_UNSIGNED_BYTE, W, H));
    if (!OSMesaMakeCurrent(c1, bgra, GL_UNSIGNED_BYTE, W, H)) return 1;
    draw();
    if (!OSMesaMakeCurrent(c2, argb, GL_UNSIGNED_BYTE, W, H)) return 1;
    draw();
    if (!OSMesaMakeCurrent(c3, rgb, GL_UNSIGNED_BYTE, W, H)) return 1;
    draw();
    for (i = 0; i < W * H; i++) {
        out[4 * i] = bgra[4 * i + 2];
        out[4 * i + 1] = bgra[4 * i + 1];
        out[4 * i + 2] = bgra[4 * i];
        out[4 * i + 3] = bgra[4 * i + 3];
        same &= argb[4 * i + 1] == out[4 * i] && argb[4 * i + 2] == out[4 * i + 1] && argb[4 * i + 3] == out[4 * i + 2];
    }
    printf("ARGB equals BGRA: %d\n", same);
    /* Mesa 22.3.6's llvmpipe writes some smooth-shaded pixels of a 3-byte OSMESA_RGB
     * buffer out of place (pixels 2-3 of each group of four, near edges): only the
     * first pixel is compared. */
    printf("RGB pixel 0 %d %d %d\n", rgb[0], rgb[1], rgb[2]);
    printf("pixel 0 BGRA %d %d %d %d\n", bgra[0], bgra[1], bgra[2], bgra[3]);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c1); OSMesaDestroyContext(c2); OSMesaDestroyContext(c3);
    OSMesaDestroyContext(c4); OSMesaDestroyContext(c5);
    return write_ppm(argc > 1 ? argv[1] : "out.ppm", out, W, H);
}
