/* minigl-test: osmesa EXACT bg=0,0,0 */
/* Prints glGetString's four strings, as classic programs do at start-up, and checks
 * that GL_VERSION starts with a version number. */
#include "osmesa_setup.h"
#include <ctype.h>

int main(int argc, char **argv)
{
    const char *version;
    example_begin(32, 32);
    printf("GL_VENDOR     %s\n", (const char *)glGetString(GL_VENDOR));
    printf("GL_RENDERER   %s\n", (const char *)glGetString(GL_RENDERER));
    version = (const char *)glGetString(GL_VERSION);
    printf("GL_VERSION    %s\n", version);
    printf("GL_EXTENSIONS %s\n", (const char *)glGetString(GL_EXTENSIONS));
    if (!version || !isdigit((unsigned char)version[0]) || version[1] != '.')
        return 1;
    if (glGetString(0x1234) != NULL || glGetError() != GL_INVALID_ENUM)
        return 1;
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    return example_end(argc, argv);
}
