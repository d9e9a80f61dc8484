"""A small lit scene through PyOpenGL with PYOPENGL_PLATFORM=osmesa: two lights, a GLU
sphere, quads, glReadPixels. Writes the pixels as raw RGBA bytes to argv[1] and prints
the renderer. Run once on Mesa's libOSMesa and once with minigl's library as
libOSMesa.so first on LD_LIBRARY_PATH; the bytes must be equal."""
import sys
from OpenGL import GL, GLU, arrays, osmesa

W, H = 96, 72
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
buf = arrays.GLubyteArray.zeros((H, W, 4))
assert osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H)
print(GL.glGetString(GL.GL_RENDERER).decode())
GL.glClearColor(0.1, 0.1, 0.2, 1)
GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
GL.glEnable(GL.GL_DEPTH_TEST)
GL.glMatrixMode(GL.GL_PROJECTION)
GLU.gluPerspective(45, W / H, 1, 20)
GL.glMatrixMode(GL.GL_MODELVIEW)
GL.glTranslatef(0, 0, -5)
GL.glEnable(GL.GL_LIGHTING)
GL.glEnable(GL.GL_LIGHT0)
GL.glEnable(GL.GL_LIGHT1)
GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1, 1, 2, 0))
GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (-2, 0, 1, 0))
GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.2, 0.3, 0.8, 1))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.3, 0.2, 1))
quadric = GLU.gluNewQuadric()
GLU.gluSphere(quadric, 1.0, 24, 16)
GLU.gluDeleteQuadric(quadric)
GL.glNormal3f(0, 0, 1)
GL.glBegin(GL.GL_QUADS)
for x, y in ((-2, -1.5), (-1.2, -1.5), (-1.2, -0.7), (-2, -0.7)):
    GL.glVertex3f(x, y, 0)
GL.glEnd()
GL.glDisable(GL.GL_LIGHTING)
GL.glBegin(GL.GL_QUADS)
GL.glColor3f(0.2, 0.8, 0.3)
for x, y in ((1.2, 0.7), (2, 0.7), (2, 1.5), (1.2, 1.5)):
    GL.glVertex3f(x, y, 0)
GL.glEnd()
GL.glFinish()
pixels = bytes(GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE))
assert len(pixels) == W * H * 4
with open(sys.argv[1], "wb") as f:
    f.write(pixels)
osmesa.OSMesaDestroyContext(ctx)
