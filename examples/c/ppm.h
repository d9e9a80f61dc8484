/* Writes an RGBA buffer (bottom row first, as OSMesa and glReadPixels give it) as a
 * binary PPM (top row first), the frame format of minigl's C examples. */
#ifndef MINIGL_EXAMPLE_PPM_H
#define MINIGL_EXAMPLE_PPM_H
#include <stdio.h>

static int write_ppm(const char *path, const unsigned char *rgba, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int x, y;
    if (!f) {
        perror(path);
        return 1;
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--)
        for (x = 0; x < w; x++)
            fwrite(rgba + 4 * (y * w + x), 1, 3, f);
    return fclose(f) != 0;
}
#endif
