#!/usr/bin/env python3
"""Writes include/GL/gl.h, glu.h and glut.h from the API lists in api/ (functions:
`return|name|parameters`, enumerants: `NAME value`). Run from crates/capi after
changing a list; the headers are committed. osmesa.h is written by hand."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
API = os.path.join(HERE, '..', 'api')
OUT = os.path.join(HERE, '..', 'include', 'GL')


def functions(name):
    with open(os.path.join(API, name)) as f:
        return [l.rstrip('\n').split('|') for l in f if l.strip()]


def enums(name):
    with open(os.path.join(API, name)) as f:
        return [l.split() for l in f if l.strip()]


def protos(lst, api):
    return ''.join('%s %s %s(%s);\n' % (api, ret, name, params or 'void') for ret, name, params in lst)


def defs(lst):
    width = max(len(n) for n, _ in lst) + 1
    return ''.join('#define %s %s\n' % (n.ljust(width), v) for n, v in lst)


BEGIN_C = '#ifdef __cplusplus\nextern "C" {\n#endif\n\n'
END_C = '\n#ifdef __cplusplus\n}\n#endif\n'

gl = '''/* GL/gl.h for minigl's C library (libminigl_c): the OpenGL 1.0-1.5 API, its types,
 * enumerants and entry points, as the library exports them.
 *
 * minigl models a subset of OpenGL 1.x fixed function (see the README's "C programs").
 * Every function declared here is exported; one outside the modelled subset does
 * nothing, sets no GL error and reports itself once on stderr (MINIGL_QUIET=1 silences
 * the report, MINIGL_STRICT=1 makes it fatal).
 *
 * Written from the OpenGL 1.5 specification's function and token lists. */
#ifndef MINIGL_GL_H
#define MINIGL_GL_H
/* The guards of other gl.h files, so that headers written for them (glext.h) see this one. */
#define __gl_h_
#define __GL_H__

#include <stddef.h>

#ifndef GLAPI
#define GLAPI extern
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#ifndef APIENTRY
#define APIENTRY GLAPIENTRY
#endif
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif

''' + BEGIN_C + '''/* Scalar types (OpenGL 1.5, Table 2.2). */
typedef unsigned int GLenum;
typedef unsigned char GLboolean;
typedef unsigned int GLbitfield;
typedef void GLvoid;
typedef signed char GLbyte;
typedef short GLshort;
typedef int GLint;
typedef unsigned char GLubyte;
typedef unsigned short GLushort;
typedef unsigned int GLuint;
typedef int GLsizei;
typedef float GLfloat;
typedef float GLclampf;
typedef double GLdouble;
typedef double GLclampd;
typedef ptrdiff_t GLintptr;
typedef ptrdiff_t GLsizeiptr;

/* The versions whose entry points this header declares. */
#define GL_VERSION_1_1 1
#define GL_VERSION_1_2 1
#define GL_VERSION_1_3 1
#define GL_VERSION_1_4 1
#define GL_VERSION_1_5 1

/* Enumerants. */
''' + defs(enums('gl1_enums.txt')) + '''
/* Entry points. */
''' + protos(functions('gl1.txt'), 'GLAPI') + END_C + '#endif\n'

glu = '''/* GL/glu.h for minigl's C library: the OpenGL Utility Library 1.3 API.
 *
 * minigl provides GLU's quadrics, matrix helpers (gluPerspective, gluLookAt, gluOrtho2D,
 * gluPickMatrix), gluProject/gluUnProject and its strings, as libGLU 9.0.2 computes them;
 * the other functions (NURBS, tessellators, mipmaps) are exported and report themselves
 * as outside the modelled subset. A program may link the system's libGLU instead.
 *
 * Written from the GLU 1.3 specification's function and token lists. */
#ifndef MINIGL_GLU_H
#define MINIGL_GLU_H
#define __glu_h__

#include <GL/gl.h>

''' + BEGIN_C + '''/* Opaque objects. */
typedef struct GLUnurbs GLUnurbs;
typedef struct GLUquadric GLUquadric;
typedef struct GLUtesselator GLUtesselator;
typedef GLUnurbs GLUnurbsObj;
typedef GLUquadric GLUquadricObj;
typedef GLUtesselator GLUtesselatorObj;
typedef GLUtesselator GLUtriangulatorObj;

/* A callback of any type, as gluQuadricCallback and friends take it. */
typedef void (GLAPIENTRY *_GLUfuncptr)(void);

#define GLU_VERSION_1_1 1
#define GLU_VERSION_1_2 1
#define GLU_VERSION_1_3 1

''' + defs(enums('glu_enums.txt')) + '\n' + protos(functions('glu.txt'), 'GLAPI') + END_C + '#endif\n'

fonts = ['glutStrokeRoman', 'glutStrokeMonoRoman', 'glutBitmap9By15', 'glutBitmap8By13',
         'glutBitmapTimesRoman10', 'glutBitmapTimesRoman24', 'glutBitmapHelvetica10',
         'glutBitmapHelvetica12', 'glutBitmapHelvetica18']
macros = ['GLUT_STROKE_ROMAN', 'GLUT_STROKE_MONO_ROMAN', 'GLUT_BITMAP_9_BY_15', 'GLUT_BITMAP_8_BY_13',
          'GLUT_BITMAP_TIMES_ROMAN_10', 'GLUT_BITMAP_TIMES_ROMAN_24', 'GLUT_BITMAP_HELVETICA_10',
          'GLUT_BITMAP_HELVETICA_12', 'GLUT_BITMAP_HELVETICA_18']

glut = '''/* GL/glut.h for minigl's C library: the GLUT API (the functions, data and tokens of
 * freeglut's standard header), over minigl's headless GLUT.
 *
 * Windows are offscreen; glutMainLoop writes frames as PNG files and exits:
 *   MINIGLUT_FRAMES  frames to write (default 1)
 *   MINIGLUT_OUTPUT  file pattern, numbered from 1 (default frame-%04d.png)
 *   MINIGLUT_FPS     virtual frames per second for GLUT_ELAPSED_TIME and timers (60)
 * Input callbacks are accepted; no events arrive. Fonts and menus report themselves
 * as outside the modelled subset.
 *
 * Written from the GLUT 3 specification's function and token lists. */
#ifndef MINIGL_GLUT_H
#define MINIGL_GLUT_H
#define __GLUT_H__
#define __FREEGLUT_STD_H__

#include <GL/gl.h>
#include <GL/glu.h>

#define FGAPI GLAPI
#define FGAPIENTRY GLAPIENTRY
#define FREEGLUT 1

''' + BEGIN_C + defs(enums('glut_enums.txt')) + '''
/* Font handles: the addresses of these data symbols. */
''' + ''.join('extern void *%s;\n' % f for f in fonts) + '\n' + \
    ''.join('#define %s ((void *)&%s)\n' % (m, f) for m, f in zip(macros, fonts)) + '\n' + \
    protos(functions('glut.txt'), 'FGAPI') + '''
/* freeglut additions the headless loop models. */
FGAPI void glutLeaveMainLoop(void);
FGAPI void glutSetOption(GLenum what, int value);
#define GLUT_ACTION_EXIT 0
#define GLUT_ACTION_GLUTMAINLOOP_RETURNS 1
#define GLUT_ACTION_CONTINUE_EXECUTION 2
#define GLUT_ACTION_ON_WINDOW_CLOSE 0x01F9
''' + END_C + '#endif\n'

os.makedirs(OUT, exist_ok=True)
for name, text in [('gl.h', gl), ('glu.h', glu), ('glut.h', glut)]:
    with open(os.path.join(OUT, name), 'w') as f:
        f.write(text)
