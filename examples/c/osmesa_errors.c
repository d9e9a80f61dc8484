/* minigl-test: osmesa EXACT bg=0,0,0 stdout=same */
/* GL errors as glGetError reports them: bad enums, bad values, calls between glBegin and
 * glEnd, matrix stack limits; the output must equal Mesa's. */
#include "osmesa_setup.h"

static void report(const char *what)
{
    printf("%-36s 0x%04x\n", what, glGetError());
}

int main(int argc, char **argv)
{
    int i;
    example_begin(16, 16);
    report("initial");
    glBegin(0x1234);
    report("glBegin(bad mode)");
    glMatrixMode(GL_TEXTURE + 100);
    report("glMatrixMode(bad)");
    glViewport(0, 0, -1, 4);
    report("glViewport(negative width)");
    glBegin(GL_TRIANGLES);
    glMatrixMode(GL_PROJECTION);
    glEnd();
    report("glMatrixMode inside glBegin");
    glEnd();
    report("glEnd without glBegin");
    glPopMatrix();
    report("glPopMatrix on an empty stack");
    for (i = 0; i < 40; i++)
        glPushMatrix();
    report("40 glPushMatrix");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 120);
    report("glLightf(GL_SPOT_CUTOFF, 120)");
    glLightfv(GL_LIGHT0 + 9, GL_DIFFUSE, (const float[]){1, 1, 1, 1});
    report("glLightfv(GL_LIGHT9)");
    glDepthFunc(GL_ONE);
    report("glDepthFunc(GL_ONE)");
    glClear(0x80000000u);
    report("glClear(bad bit)");
    glEnable(0xFFFF);
    report("glEnable(bad cap)");
    glLineWidth(-1);
    report("glLineWidth(-1)");
    report("after reading");
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    return example_end(argc, argv);
}
