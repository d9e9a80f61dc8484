/* Test fixture: preloaded into a GLUT program running on freeglut and Mesa under Xvfb,
 * it writes the frames minigl's headless GLUT would write (after each glutSwapBuffers
 * of a double-buffered window, after the display callback of a single-buffered one)
 * as binary PPM files, CAPTURE_OUTPUT (a printf pattern with one %d) numbered from 1,
 * and exits with status 0 after CAPTURE_FRAMES (default 1) frames. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

#define MAX_WINDOWS 16

static unsigned int display_mode;
static int window_mode[MAX_WINDOWS];
static void (*user_display[MAX_WINDOWS])(void);
static int frames;

static void *next(const char *name)
{
    void *f = dlsym(RTLD_NEXT, name);
    if (!f) {
        fprintf(stderr, "capture: no %s\n", name);
        exit(2);
    }
    return f;
}

static void capture(void)
{
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT), y, align;
    const char *pattern = getenv("CAPTURE_OUTPUT");
    const char *want = getenv("CAPTURE_FRAMES");
    char path[4096];
    unsigned char *rgb = malloc((size_t)w * h * 3);
    FILE *f;
    glGetIntegerv(GL_PACK_ALIGNMENT, &align);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    snprintf(path, sizeof path, pattern ? pattern : "capture-%04d.ppm", ++frames);
    f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(2);
    }
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(rgb + (size_t)y * w * 3, 1, (size_t)w * 3, f);
    fclose(f);
    free(rgb);
    if (frames >= (want ? atoi(want) : 1))
        exit(0);
}

void glutInitDisplayMode(unsigned int mode)
{
    void (*real)(unsigned int) = next("glutInitDisplayMode");
    display_mode = mode;
    real(mode);
}

int glutCreateWindow(const char *title)
{
    int (*real)(const char *) = next("glutCreateWindow");
    int id = real(title);
    if (id > 0 && id < MAX_WINDOWS)
        window_mode[id] = (int)display_mode;
    return id;
}

static void display_then_capture(void)
{
    int id = glutGetWindow();
    if (id <= 0 || id >= MAX_WINDOWS || !user_display[id])
        return;
    user_display[id]();
    if (!(window_mode[id] & GLUT_DOUBLE)) {
        glFinish();
        capture();
    }
}

void glutDisplayFunc(void (*f)(void))
{
    void (*real)(void (*)(void)) = next("glutDisplayFunc");
    int id = glutGetWindow();
    if (id > 0 && id < MAX_WINDOWS)
        user_display[id] = f;
    real(display_then_capture);
}

void glutSwapBuffers(void)
{
    void (*real)(void) = next("glutSwapBuffers");
    int id = glutGetWindow();
    if (id > 0 && id < MAX_WINDOWS && (window_mode[id] & GLUT_DOUBLE))
        capture();
    real();
}
