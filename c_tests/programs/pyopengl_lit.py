"""A lit scene drawn through PyOpenGL's OSMesa platform (PYOPENGL_PLATFORM=osmesa): a smooth
sphere and a flat-shaded floor under two lights. Writes the user buffer as PAM, top row
first (the protocol of ../scene.h), and prints `renderer ...` and `gl_error 0x....`.

    PYOPENGL_PLATFORM=osmesa python3 pyopengl_lit.py --out FILE
"""
import ctypes
import math
import os
import sys

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

from OpenGL import GL, arrays  # noqa: E402
from OpenGL import osmesa  # noqa: E402

WIDTH, HEIGHT = 256, 256


def sphere(radius, stacks, slices):
    for i in range(stacks):
        GL.glBegin(GL.GL_QUAD_STRIP)
        for j in range(slices + 1):
            for k in (i + 1, i):
                phi = math.pi * k / stacks - math.pi / 2
                theta = 2 * math.pi * j / slices
                n = (math.cos(phi) * math.cos(theta), math.sin(phi), math.cos(phi) * math.sin(theta))
                GL.glNormal3f(*n)
                GL.glVertex3f(*(radius * c for c in n))
        GL.glEnd()


def draw():
    GL.glClearColor(0.1, 0.1, 0.15, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, -0.3, -4.0)
    GL.glRotatef(20.0, 1.0, 0.0, 0.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glEnable(GL.GL_LIGHT1)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 4.0, 3.0, 0.0))
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, (-2.0, 1.0, 1.0, 1.0))
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, (0.2, 0.3, 0.8, 1.0))
    GL.glLightf(GL.GL_LIGHT1, GL.GL_QUADRATIC_ATTENUATION, 0.05)

    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.8, 0.3, 0.2, 1.0))
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (0.9, 0.9, 0.9, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 60.0)
    sphere(1.0, 24, 32)

    GL.glShadeModel(GL.GL_FLAT)
    GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, (0.3, 0.7, 0.4, 1.0))
    GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 5.0)
    GL.glNormal3f(0.0, 1.0, 0.0)
    GL.glBegin(GL.GL_QUADS)
    for i in range(-4, 4):
        for j in range(-4, 4):
            if (i + j) % 2 == 0:
                GL.glVertex3f(i * 0.5, -1.0, j * 0.5)
                GL.glVertex3f(i * 0.5, -1.0, j * 0.5 + 0.5)
                GL.glVertex3f(i * 0.5 + 0.5, -1.0, j * 0.5 + 0.5)
                GL.glVertex3f(i * 0.5 + 0.5, -1.0, j * 0.5)
    GL.glEnd()
    GL.glFinish()


def main():
    out = None
    if len(sys.argv) == 3 and sys.argv[1] == "--out":
        out = sys.argv[2]
    elif len(sys.argv) != 1:
        sys.exit("usage: pyopengl_lit.py [--out FILE]")
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 0, None)
    if not ctx:
        sys.exit("OSMesaCreateContextExt failed")
    buf = arrays.GLubyteArray.zeros((HEIGHT, WIDTH, 4))
    if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, WIDTH, HEIGHT):
        sys.exit("OSMesaMakeCurrent failed")
    if not osmesa.OSMesaGetCurrentContext():
        sys.exit("OSMesaGetCurrentContext gave no context")
    renderer = GL.glGetString(GL.GL_RENDERER).decode()
    draw()
    print("renderer", renderer)
    print("gl_error 0x%04x" % GL.glGetError())
    if out:
        with open(out, "wb") as f:
            f.write(b"P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n" % (WIDTH, HEIGHT))
            rows = ctypes.string_at(ctypes.addressof(buf), WIDTH * HEIGHT * 4)
            stride = WIDTH * 4
            for y in range(HEIGHT - 1, -1, -1):
                f.write(rows[y * stride:(y + 1) * stride])
    osmesa.OSMesaDestroyContext(ctx)


if __name__ == "__main__":
    main()
