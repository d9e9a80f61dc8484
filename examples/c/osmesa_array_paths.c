/* minigl-test: osmesa SHADED bg=0,0,0 stdout=same */
/* Every way a C program hands GL client memory: interleaved arrays drawn from a later
 * first element, strided struct arrays, glDrawRangeElements, glMultiDrawArrays,
 * glArrayElement between glBegin and glEnd with unsigned-byte colours, a display list
 * compiled from arrays that change after (the list keeps what it read), arrays edited
 * between draws, glCallLists with a list base, the client attribute stack restoring a
 * pointer, glGetPointerv, and an enabled colour array with a NULL pointer (read as
 * zeros: black). Prints the pointers' identities and the GL errors. */
#define GL_GLEXT_PROTOTYPES /* glMultiDrawArrays (GL 1.4) in Mesa's headers */
#include "osmesa_setup.h"
#include <string.h>

struct vertex {
    float x, y;
    float pad;
    unsigned char rgba[4];
    float z;
};

static void quad_at(float *v, float x, float y, float s)
{
    float q[8] = {x, y, x + s, y, x + s, y + s, x, y + s};
    memcpy(v, q, sizeof q);
}

int main(int argc, char **argv)
{
    /* GL_C3F_V3F records: a strip of 6; the first 2 are off screen (never read). */
    static float strip[6][6];
    static struct vertex sv[4];
    static const GLushort range_idx[] = {5, 6, 7, 5, 7, 8};
    static float range_v[9][2];
    static float multi_v[8][2];
    static const GLint firsts[] = {0, 4};
    static const GLsizei counts[] = {4, 4};
    static float tri_v[3][2] = {{10, 70}, {40, 70}, {25, 95}};
    static const GLubyte tri_c[3][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
    static float list_v[4][2];
    static const GLubyte list_idx[] = {0, 1, 2, 0, 2, 3};
    static float edit_v[8];
    static const GLubyte names[] = {0, 1};
    static float a_v[8], b_v[8];
    static float null_v[8];
    void *p = NULL;
    GLuint base;
    int i;
    example_begin(160, 120);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 160, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    for (i = 0; i < 6; i++) {
        strip[i][0] = (float)i / 5.0f;
        strip[i][1] = 1.0f - (float)i / 5.0f;
        strip[i][2] = 0.5f;
        strip[i][3] = i < 2 ? -100.0f : 10.0f + 12.0f * (float)((i - 2) / 2);
        strip[i][4] = (i % 2) ? 30.0f : 5.0f;
        strip[i][5] = 0;
    }
    glInterleavedArrays(GL_C3F_V3F, 0, strip);
    glDrawArrays(GL_TRIANGLE_STRIP, 2, 4);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("interleaved vertex pointer at +12: %d\n", (char *)p == (char *)strip + 12);
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    printf("interleaved colour pointer at +0: %d\n", p == (void *)strip);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    printf("after interleaved: 0x%x\n", glGetError());

    /* A strided struct: positions and unsigned-byte colours share records. */
    for (i = 0; i < 4; i++) {
        sv[i].x = 50 + (i == 1 || i == 2 ? 25.0f : 0.0f);
        sv[i].y = 5 + (i >= 2 ? 25.0f : 0.0f);
        sv[i].rgba[0] = (unsigned char)(60 * i);
        sv[i].rgba[1] = 200;
        sv[i].rgba[2] = (unsigned char)(255 - 60 * i);
        sv[i].rgba[3] = 255;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(struct vertex), &sv[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vertex), sv[0].rgba);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);

    /* glDrawRangeElements from element 5 on. */
    for (i = 0; i < 9; i++) {
        range_v[i][0] = -50.0f;
        range_v[i][1] = -50.0f;
    }
    range_v[5][0] = 90; range_v[5][1] = 5;
    range_v[6][0] = 115; range_v[6][1] = 5;
    range_v[7][0] = 115; range_v[7][1] = 30;
    range_v[8][0] = 90; range_v[8][1] = 30;
    glColor3f(1, 1, 0);
    glVertexPointer(2, GL_FLOAT, 0, range_v);
    glDrawRangeElements(GL_TRIANGLES, 5, 8, 6, GL_UNSIGNED_SHORT, range_idx);
    printf("after range: 0x%x\n", glGetError());

    /* glMultiDrawArrays: two quads. */
    quad_at(multi_v[0], 125, 5, 12);
    quad_at(multi_v[4], 140, 18, 12);
    glColor3f(0, 1, 1);
    glVertexPointer(2, GL_FLOAT, 0, multi_v);
    glMultiDrawArrays(GL_QUADS, firsts, counts, 2);

    /* glArrayElement between glBegin and glEnd. */
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, tri_v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, tri_c);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3; i++)
        glArrayElement(i);
    glEnd();
    glDisableClientState(GL_COLOR_ARRAY);
    printf("after array element: 0x%x\n", glGetError());

    /* A list compiled from arrays, which change after: the list keeps what it read. */
    quad_at(list_v[0], 50, 70, 20);
    glVertexPointer(2, GL_FLOAT, 0, list_v);
    base = glGenLists(2);
    glNewList(base, GL_COMPILE);
    glColor3f(1, 0.5f, 0);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, list_idx);
    glEndList();
    quad_at(list_v[0], 0, 0, 2);
    glNewList(base + 1, GL_COMPILE);
    glTranslatef(30, 0, 0);
    glEndList();
    glListBase(base);
    glCallLists(2, GL_UNSIGNED_BYTE, names);
    glCallLists(1, GL_UNSIGNED_BYTE, names);
    glLoadIdentity();
    glCallLists(2, GL_UNSIGNED_BYTE, NULL); /* calls nothing */
    glLoadIdentity();
    printf("after lists: 0x%x\n", glGetError());

    /* Arrays edited between draws: each draw reads the memory as it is then. */
    quad_at(edit_v, 120, 70, 10);
    glVertexPointer(2, GL_FLOAT, 0, edit_v);
    glColor3f(1, 0, 1);
    glDrawArrays(GL_QUADS, 0, 4);
    quad_at(edit_v, 135, 85, 10);
    glDrawArrays(GL_QUADS, 0, 4);

    /* The client attribute stack restores the pointer; glGetPointerv answers it. */
    quad_at(a_v, 120, 100, 8);
    quad_at(b_v, 0, 0, 4);
    glVertexPointer(2, GL_FLOAT, 0, a_v);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glVertexPointer(2, GL_FLOAT, 0, b_v);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("pushed, pointer is b: %d\n", p == (void *)b_v);
    glPopClientAttrib();
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("popped, pointer is a: %d\n", p == (void *)a_v);
    glColor3f(1, 1, 1);
    glDrawArrays(GL_QUADS, 0, 4);

    /* An enabled colour array with a NULL pointer reads as zeros. */
    quad_at(null_v, 135, 100, 12);
    glVertexPointer(2, GL_FLOAT, 0, null_v);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, 0, NULL);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(130, 95, 25, 25);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    printf("NULL colour pointer: %d, errors 0x%x\n", p == NULL, glGetError());
    glGetPointerv(0x1234, &p);
    printf("bad pname: 0x%x\n", glGetError());
    return example_end(argc, argv);
}
