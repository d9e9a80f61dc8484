/*
 * A recording GL for the system's libGLU and freeglut: this program defines the
 * GL entry points the two libraries call, so that their calls bind to these
 * definitions instead of the driver's (the executable comes first in the dynamic
 * linker's lookup order; it is linked with -rdynamic). Each call is printed on
 * stdout, one line, with every float and double as its bit pattern in hex; each
 * draw from client arrays is followed by the vertices it reads. The test links a
 * stub beside this file for every other GL function the libraries import, which
 * prints `unexpected NAME`, so no call reaches the driver unseen.
 *
 * The program reads commands on stdin, one per line: a GLU or GLUT function name
 * and its arguments (doubles as 16 hex digits of their bits, integers in decimal),
 * or `quadric NORMALS ORIENTATION STYLE TEXTURE` to set up the quadric the GLU
 * drawing calls use. Before each command it prints `== LINE` and zeroes the stack
 * below it, so that the values libGLU reads from its uninitialized tables are
 * zeros, run after run.
 */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/freeglut.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void f32(float v)
{
    uint32_t b;
    memcpy(&b, &v, 4);
    printf(" f:%08x", b);
}

static void f64(double v)
{
    uint64_t b;
    memcpy(&b, &v, 8);
    printf(" d:%016llx", (unsigned long long)b);
}

/* -- Immediate mode and matrices (libGLU) -------------------------------- */

void glBegin(GLenum mode) { printf("glBegin %u\n", mode); }
void glEnd(void) { printf("glEnd\n"); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z)
{
    printf("glVertex3f"); f32(x); f32(y); f32(z); printf("\n");
}
void glNormal3f(GLfloat x, GLfloat y, GLfloat z)
{
    printf("glNormal3f"); f32(x); f32(y); f32(z); printf("\n");
}
void glTexCoord2f(GLfloat s, GLfloat t)
{
    printf("glTexCoord2f"); f32(s); f32(t); printf("\n");
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z)
{
    printf("glTranslatef"); f32(x); f32(y); f32(z); printf("\n");
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z)
{
    printf("glTranslated"); f64(x); f64(y); f64(z); printf("\n");
}
void glScalef(GLfloat x, GLfloat y, GLfloat z)
{
    printf("glScalef"); f32(x); f32(y); f32(z); printf("\n");
}
void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f)
{
    printf("glOrtho"); f64(l); f64(r); f64(b); f64(t); f64(n); f64(f); printf("\n");
}
void glMultMatrixd(const GLdouble *m)
{
    int i;
    printf("glMultMatrixd");
    for (i = 0; i < 16; i++) f64(m[i]);
    printf("\n");
}
void glMultMatrixf(const GLfloat *m)
{
    int i;
    printf("glMultMatrixf");
    for (i = 0; i < 16; i++) f32(m[i]);
    printf("\n");
}

/* -- Client arrays (freeglut) -------------------------------------------- */

struct array { int enabled, size; GLenum type; GLsizei stride; const void *ptr; };
static struct array vertex_array, normal_array, texcoord_array;

static struct array *array_of(GLenum cap)
{
    switch (cap) {
    case GL_VERTEX_ARRAY: return &vertex_array;
    case GL_NORMAL_ARRAY: return &normal_array;
    case GL_TEXTURE_COORD_ARRAY: return &texcoord_array;
    default: printf("unexpected client state %u\n", cap); exit(3);
    }
}

void glEnableClientState(GLenum cap) { printf("glEnableClientState %u\n", cap); array_of(cap)->enabled = 1; }
void glDisableClientState(GLenum cap) { printf("glDisableClientState %u\n", cap); array_of(cap)->enabled = 0; }

static void set_pointer(struct array *a, int size, GLenum type, GLsizei stride, const void *ptr)
{
    a->size = size; a->type = type; a->stride = stride; a->ptr = ptr;
}
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    printf("glVertexPointer %d %u %d\n", size, type, stride);
    set_pointer(&vertex_array, size, type, stride, ptr);
}
void glNormalPointer(GLenum type, GLsizei stride, const void *ptr)
{
    printf("glNormalPointer %u %d\n", type, stride);
    set_pointer(&normal_array, 3, type, stride, ptr);
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void *ptr)
{
    printf("glTexCoordPointer %d %u %d\n", size, type, stride);
    set_pointer(&texcoord_array, size, type, stride, ptr);
}

/* One element of an enabled float array (the only kind freeglut sends). */
static void element(const char *tag, const struct array *a, unsigned i)
{
    const char *base;
    int k;
    if (!a->enabled) return;
    if (a->type != GL_FLOAT) { printf("unexpected array type %u\n", a->type); exit(3); }
    base = (const char *)a->ptr + (size_t)i * (a->stride ? (size_t)a->stride : a->size * sizeof(float));
    printf(" %s", tag);
    for (k = 0; k < a->size; k++) f32(((const float *)base)[k]);
}

static void vertex(unsigned i)
{
    printf("  %u", i);
    element("v", &vertex_array, i);
    element("n", &normal_array, i);
    element("t", &texcoord_array, i);
    printf("\n");
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    GLsizei i;
    printf("glDrawArrays %u %d %d\n", mode, first, count);
    for (i = 0; i < count; i++) vertex((unsigned)(first + i));
}
void glDrawElements(GLenum mode, GLsizei count, GLenum type, const void *indices)
{
    GLsizei i;
    printf("glDrawElements %u %d %u\n", mode, count, type);
    if (type != GL_UNSIGNED_SHORT) { printf("unexpected index type %u\n", type); exit(3); }
    for (i = 0; i < count; i++) vertex(((const GLushort *)indices)[i]);
}

/* -- Commands ------------------------------------------------------------ */

static char *next_word(char **s)
{
    char *w = strtok(*s, " \t\n");
    *s = NULL;
    if (!w) { printf("missing argument\n"); exit(2); }
    return w;
}
static double D(char **s)
{
    uint64_t b = strtoull(next_word(s), NULL, 16);
    double v;
    memcpy(&v, &b, 8);
    return v;
}
static int I(char **s) { return (int)strtol(next_word(s), NULL, 10); }

/* Zeroes the stack the next call's frame will use. */
static void __attribute__((noinline)) scrub(void)
{
    volatile char buf[1 << 16];
    size_t i;
    for (i = 0; i < sizeof buf; i++) buf[i] = 0;
}

static GLUquadric *quad;

static void run(char *line)
{
    char *s = line;
    char *name = next_word(&s);
    double vp[4];
    GLint ivp[4];
    double m[16], p[16], out[4];
    int i;

#define IS(n) (strcmp(name, n) == 0)
    if (IS("quadric")) {
        gluQuadricNormals(quad, (GLenum)I(&s));
        gluQuadricOrientation(quad, (GLenum)I(&s));
        gluQuadricDrawStyle(quad, (GLenum)I(&s));
        gluQuadricTexture(quad, (GLboolean)I(&s));
    } else if (IS("gluSphere")) {
        double r = D(&s); int a = I(&s), b = I(&s);
        scrub(); gluSphere(quad, r, a, b);
    } else if (IS("gluCylinder")) {
        double b0 = D(&s), t = D(&s), h = D(&s); int a = I(&s), b = I(&s);
        scrub(); gluCylinder(quad, b0, t, h, a, b);
    } else if (IS("gluDisk")) {
        double r0 = D(&s), r1 = D(&s); int a = I(&s), b = I(&s);
        scrub(); gluDisk(quad, r0, r1, a, b);
    } else if (IS("gluPartialDisk")) {
        double r0 = D(&s), r1 = D(&s); int a = I(&s), b = I(&s); double st = D(&s), sw = D(&s);
        scrub(); gluPartialDisk(quad, r0, r1, a, b, st, sw);
    } else if (IS("gluPerspective")) {
        double a = D(&s), b = D(&s), c = D(&s), d = D(&s);
        gluPerspective(a, b, c, d);
    } else if (IS("gluLookAt")) {
        double v[9];
        for (i = 0; i < 9; i++) v[i] = D(&s);
        gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    } else if (IS("gluOrtho2D")) {
        double a = D(&s), b = D(&s), c = D(&s), d = D(&s);
        gluOrtho2D(a, b, c, d);
    } else if (IS("gluPickMatrix")) {
        double x = D(&s), y = D(&s), w = D(&s), h = D(&s);
        for (i = 0; i < 4; i++) ivp[i] = I(&s);
        gluPickMatrix(x, y, w, h, ivp);
    } else if (IS("gluProject") || IS("gluUnProject")) {
        double x = D(&s), y = D(&s), z = D(&s);
        GLint ok;
        for (i = 0; i < 16; i++) m[i] = D(&s);
        for (i = 0; i < 16; i++) p[i] = D(&s);
        for (i = 0; i < 4; i++) ivp[i] = I(&s);
        out[0] = out[1] = out[2] = 0;
        ok = IS("gluProject") ? gluProject(x, y, z, m, p, ivp, &out[0], &out[1], &out[2])
                              : gluUnProject(x, y, z, m, p, ivp, &out[0], &out[1], &out[2]);
        printf("result %d", ok); f64(out[0]); f64(out[1]); f64(out[2]); printf("\n");
    } else if (IS("gluUnProject4")) {
        double x = D(&s), y = D(&s), z = D(&s), w = D(&s), n, f;
        GLint ok;
        for (i = 0; i < 16; i++) m[i] = D(&s);
        for (i = 0; i < 16; i++) p[i] = D(&s);
        for (i = 0; i < 4; i++) ivp[i] = I(&s);
        n = D(&s); f = D(&s);
        out[0] = out[1] = out[2] = out[3] = 0;
        ok = gluUnProject4(x, y, z, w, m, p, ivp, n, f, &out[0], &out[1], &out[2], &out[3]);
        printf("result %d", ok); for (i = 0; i < 4; i++) f64(out[i]); printf("\n");
    } else if (IS("gluErrorString") || IS("gluGetString")) {
        GLenum e = (GLenum)I(&s);
        const GLubyte *str = IS("gluErrorString") ? gluErrorString(e) : gluGetString(e);
        printf("string %s\n", str ? (const char *)str : "(null)");
    } else if (IS("glutSolidSphere") || IS("glutWireSphere")) {
        double r = D(&s); int a = I(&s), b = I(&s);
        (IS("glutSolidSphere") ? glutSolidSphere : glutWireSphere)(r, a, b);
    } else if (IS("glutSolidCone") || IS("glutWireCone")) {
        double b0 = D(&s), h = D(&s); int a = I(&s), b = I(&s);
        (IS("glutSolidCone") ? glutSolidCone : glutWireCone)(b0, h, a, b);
    } else if (IS("glutSolidCylinder") || IS("glutWireCylinder")) {
        double r = D(&s), h = D(&s); int a = I(&s), b = I(&s);
        (IS("glutSolidCylinder") ? glutSolidCylinder : glutWireCylinder)(r, h, a, b);
    } else if (IS("glutSolidTorus") || IS("glutWireTorus")) {
        double r0 = D(&s), r1 = D(&s); int a = I(&s), b = I(&s);
        (IS("glutSolidTorus") ? glutSolidTorus : glutWireTorus)(r0, r1, a, b);
    } else if (IS("glutSolidCube") || IS("glutWireCube")) {
        double size = D(&s);
        (IS("glutSolidCube") ? glutSolidCube : glutWireCube)(size);
    } else if (IS("glutSolidTeapot") || IS("glutWireTeapot")) {
        double size = D(&s);
        (IS("glutSolidTeapot") ? glutSolidTeapot : glutWireTeapot)(size);
    } else if (IS("glutSolidTeacup") || IS("glutWireTeacup")) {
        double size = D(&s);
        (IS("glutSolidTeacup") ? glutSolidTeacup : glutWireTeacup)(size);
    } else if (IS("glutSolidTeaspoon") || IS("glutWireTeaspoon")) {
        double size = D(&s);
        (IS("glutSolidTeaspoon") ? glutSolidTeaspoon : glutWireTeaspoon)(size);
    } else if (IS("glutSolidSierpinskiSponge") || IS("glutWireSierpinskiSponge")) {
        int levels = I(&s);
        for (i = 0; i < 3; i++) vp[i] = D(&s);
        double scale = D(&s);
        (IS("glutSolidSierpinskiSponge") ? glutSolidSierpinskiSponge : glutWireSierpinskiSponge)(levels, vp, scale);
    }
#define SHAPE(n) else if (IS("glutSolid" #n)) glutSolid##n(); else if (IS("glutWire" #n)) glutWire##n();
    SHAPE(Tetrahedron) SHAPE(Octahedron) SHAPE(Dodecahedron) SHAPE(Icosahedron) SHAPE(RhombicDodecahedron)
    else {
        printf("unknown command %s\n", name);
        exit(2);
    }
}

/* freeglut's shapes refuse to run before glutInit, which needs a display. Its
 * shapes are plain GL calls, so the test sets the flag glutInit sets instead:
 * the byte of the exported fgState that glutGet(GLUT_INIT_STATE) reads. */
extern unsigned char fgState[];

static void pretend_glut_init(void)
{
    size_t off;
    for (off = 0; off < 256; off++) {
        unsigned char old = fgState[off];
        fgState[off] = 1;
        if (glutGet(GLUT_INIT_STATE) == 1) return;
        fgState[off] = old;
    }
    printf("cannot find freeglut's initialised flag\n");
    exit(4);
}

int main(void)
{
    static char line[1 << 16];
    unsigned long n = 0;
    pretend_glut_init();
    quad = gluNewQuadric();
    while (fgets(line, sizeof line, stdin)) {
        n++;
        printf("== %lu\n", n);
        run(line);
    }
    gluDeleteQuadric(quad);
    return 0;
}
