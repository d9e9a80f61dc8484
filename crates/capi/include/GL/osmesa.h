/* GL/osmesa.h for minigl's C library: off-screen rendering into memory the program
 * owns, with the names, values and behaviour of Mesa's OSMesa interface.
 *
 * A context renders into the buffer given to OSMesaMakeCurrent (bottom row first unless
 * OSMESA_Y_UP is set to 0). The buffer holds the picture after glFlush or glFinish, as
 * with Mesa. Formats: OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB and OSMESA_RGB with
 * GL_UNSIGNED_BYTE; OSMESA_RGB_565 with GL_UNSIGNED_SHORT_5_6_5; OSMESA_RGBA, OSMESA_BGRA,
 * OSMESA_ARGB (all stored R, G, B, A) and OSMESA_RGB with GL_UNSIGNED_SHORT or GL_FLOAT.
 * OSMESA_BGR and OSMESA_COLOR_INDEX create a context that cannot be made current.
 * One context is current per thread. */
#ifndef MINIGL_OSMESA_H
#define MINIGL_OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Buffer formats. */
#define OSMESA_COLOR_INDEX GL_COLOR_INDEX
#define OSMESA_RGBA        GL_RGBA
#define OSMESA_BGRA        0x1
#define OSMESA_ARGB        0x2
#define OSMESA_RGB         GL_RGB
#define OSMESA_BGR         0x4
#define OSMESA_RGB_565     0x5

/* OSMesaPixelStore names. */
#define OSMESA_ROW_LENGTH 0x10
#define OSMESA_Y_UP       0x11

/* OSMesaGetIntegerv names. */
#define OSMESA_WIDTH      0x20
#define OSMESA_HEIGHT     0x21
#define OSMESA_FORMAT     0x22
#define OSMESA_TYPE       0x23
#define OSMESA_MAX_WIDTH  0x24
#define OSMESA_MAX_HEIGHT 0x25

/* OSMesaCreateContextAttribs attributes (OSMESA_FORMAT too). */
#define OSMESA_DEPTH_BITS            0x30
#define OSMESA_STENCIL_BITS          0x31
#define OSMESA_ACCUM_BITS            0x32
#define OSMESA_PROFILE               0x33
#define OSMESA_CORE_PROFILE          0x34
#define OSMESA_COMPAT_PROFILE        0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

typedef struct osmesa_context *OSMesaContext;
typedef void (*OSMESAproc)(void);

/* A context of a format, with 24 depth bits and 8 stencil bits. */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist);
/* A context with the given buffer sizes (depth 0: no depth buffer). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits, OSMesaContext sharelist);
/* A context from attribute/value pairs ending with 0; NULL for an unknown attribute or
 * a core profile (minigl models the compatibility profile). */
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist);
GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx);
/* Binds ctx to this thread and to buffer (width x height pixels of type). NULL, NULL
 * releases the current context. False for a format/type pair that does not render. */
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height);
GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void);
GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value);
GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint *value);
/* The depth buffer: 24-bit values in 4 bytes each, bottom row first. */
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *bytesPerValue, void **buffer);
/* The colour buffer given to OSMesaMakeCurrent, brought up to date. */
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height, GLint *format, void **buffer);
/* Any function the library exports, by name; NULL for others. */
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char *funcName);
GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean enable);
GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext osmesa, const char *filter, unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif
