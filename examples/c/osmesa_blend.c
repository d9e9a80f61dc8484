/* minigl-test: osmesa SHADED bg=51,51,51 */
/* Overlapping translucent quads with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA blending. */
#include "osmesa_setup.h"

static void quad(float x, float y, float s, float r, float g, float b, float a)
{
    glColor4f(r, g, b, a);
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + s, y);
    glVertex2f(x + s, y + s);
    glVertex2f(x, y + s);
    glEnd();
}

int main(int argc, char **argv)
{
    example_begin(120, 120);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    quad(-0.8f, -0.8f, 1.0f, 1, 0, 0, 0.6f);
    quad(-0.4f, -0.4f, 1.0f, 0, 1, 0, 0.5f);
    quad(0.0f, -0.7f, 0.7f, 0, 0, 1, 0.3f);
    return example_end(argc, argv);
}
