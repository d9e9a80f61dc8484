/* The OSMesa boilerplate of minigl's C examples: an RGBA context with a depth buffer
 * bound to a malloc'd buffer, and writing that buffer as a PPM frame. */
#ifndef MINIGL_EXAMPLE_OSMESA_SETUP_H
#define MINIGL_EXAMPLE_OSMESA_SETUP_H
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include "ppm.h"

static OSMesaContext example_ctx;
static unsigned char *example_buf;
static int example_w, example_h;

static void example_begin(int w, int h)
{
    example_w = w;
    example_h = h;
    example_buf = malloc((size_t)w * h * 4);
    example_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!example_ctx || !OSMesaMakeCurrent(example_ctx, example_buf, GL_UNSIGNED_BYTE, w, h)) {
        fprintf(stderr, "no OSMesa context\n");
        exit(1);
    }
}

static int example_end(int argc, char **argv)
{
    int r;
    glFinish();
    r = write_ppm(argc > 1 ? argv[1] : "out.ppm", example_buf, example_w, example_h);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(example_ctx);
    free(example_buf);
    return r;
}
#endif
