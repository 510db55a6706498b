/* Display lists, vertex arrays and the attribute stacks: errors and glGet values, as Mesa
 * 22.3 gives them. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdlib.h>
#include "check.h"

static GLint geti(GLenum pname)
{
    GLint v = -12345;
    glGetIntegerv(pname, &v);
    return v;
}

int main(void)
{
    static unsigned char buf[16 * 16 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    GLuint l;
    GLint i;
    void *p = (void *)1;
    CHECK(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16));

    /* glGet defaults */
    CHECK(geti(GL_LIST_INDEX) == 0);
    CHECK(geti(GL_LIST_BASE) == 0);
    CHECK(geti(GL_MAX_LIST_NESTING) == 64);
    CHECK(geti(GL_MAX_ATTRIB_STACK_DEPTH) == 16);
    CHECK(geti(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH) == 16);
    CHECK(geti(GL_ATTRIB_STACK_DEPTH) == 0);
    CHECK(geti(GL_VERTEX_ARRAY_SIZE) == 4);
    CHECK(geti(GL_VERTEX_ARRAY_TYPE) == GL_FLOAT);
    CHECK(geti(GL_COLOR_ARRAY_SIZE) == 4);
    CHECK(!glIsEnabled(GL_VERTEX_ARRAY));
    CHECK_ERROR(GL_NO_ERROR);

    /* names */
    CHECK(glGenLists(0) == 0);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(glGenLists(-1) == 0);
    CHECK_ERROR(GL_INVALID_VALUE);
    l = glGenLists(3);
    CHECK(l != 0);
    CHECK(glIsList(l) && glIsList(l + 2));
    CHECK(!glIsList(0));
    glDeleteLists(l, -1);
    CHECK_ERROR(GL_INVALID_VALUE);

    /* glNewList / glEndList errors */
    glNewList(0, GL_COMPILE);
    CHECK_ERROR(GL_INVALID_VALUE);
    glNewList(l, GL_RENDER);
    CHECK_ERROR(GL_INVALID_ENUM);
    glEndList();
    CHECK_ERROR(GL_INVALID_OPERATION);
    glNewList(l, GL_COMPILE);
    CHECK(geti(GL_LIST_INDEX) == (GLint)l);
    CHECK(geti(GL_LIST_MODE) == GL_COMPILE);
    glNewList(l + 1, GL_COMPILE);
    CHECK_ERROR(GL_INVALID_OPERATION);
    /* compiled, not executed: the error appears when the list runs */
    glMatrixMode(GL_RENDER);
    glShadeModel(GL_FLAT);
    glListBase(7);
    CHECK(geti(GL_SHADE_MODEL) == GL_SMOOTH);
    CHECK(geti(GL_LIST_BASE) == 0);
    glBegin(GL_TRIANGLES);
    glEnd();
    glEndList();
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(geti(GL_LIST_INDEX) == 0);
    glCallList(l);
    CHECK_ERROR(GL_INVALID_ENUM);
    CHECK(geti(GL_SHADE_MODEL) == GL_FLAT);
    CHECK(geti(GL_LIST_BASE) == 7);
    glListBase(0);
    glShadeModel(GL_SMOOTH);
    glCallList(12345);
    CHECK_ERROR(GL_NO_ERROR);
    glCallLists(1, GL_DOUBLE, &l);
    CHECK_ERROR(GL_INVALID_ENUM);
    glCallLists(-1, GL_UNSIGNED_INT, &l);
    CHECK_ERROR(GL_INVALID_VALUE);
    glCallLists(3, GL_UNSIGNED_INT, NULL);
    CHECK_ERROR(GL_NO_ERROR);
    glNewList(l + 1, GL_COMPILE_AND_EXECUTE);
    CHECK(geti(GL_LIST_MODE) == GL_COMPILE_AND_EXECUTE);
    glShadeModel(GL_FLAT);
    CHECK(geti(GL_SHADE_MODEL) == GL_FLAT);
    glEndList();
    glShadeModel(GL_SMOOTH);
    /* a list calling itself stops at the nesting limit */
    glNewList(l + 2, GL_COMPILE);
    glCallList(l + 2);
    glEndList();
    glCallList(l + 2);
    CHECK_ERROR(GL_NO_ERROR);
    glDeleteLists(l, 3);
    CHECK(!glIsList(l));
    glBegin(GL_POINTS);
    glNewList(l, GL_COMPILE);
    glEnd();
    CHECK_ERROR(GL_INVALID_OPERATION);

    /* attribute stacks */
    glPopAttrib();
    CHECK_ERROR(GL_STACK_UNDERFLOW);
    for (i = 0; i < 16; i++)
        glPushAttrib(GL_ALL_ATTRIB_BITS);
    CHECK_ERROR(GL_NO_ERROR);
    CHECK(geti(GL_ATTRIB_STACK_DEPTH) == 16);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    CHECK_ERROR(GL_STACK_OVERFLOW);
    for (i = 0; i < 16; i++)
        glPopAttrib();
    glPushAttrib(GL_ENABLE_BIT | GL_POLYGON_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glCullFace(GL_FRONT);
    glLineWidth(3.0f);
    glPopAttrib();
    CHECK(!glIsEnabled(GL_DEPTH_TEST) && !glIsEnabled(GL_LIGHTING));
    CHECK(geti(GL_CULL_FACE_MODE) == GL_BACK);
    CHECK(geti(GL_LINE_WIDTH) == 3);
    glLineWidth(1.0f);
    glPopClientAttrib();
    CHECK_ERROR(GL_STACK_UNDERFLOW);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    glEnableClientState(GL_COLOR_ARRAY);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPopClientAttrib();
    CHECK(!glIsEnabled(GL_COLOR_ARRAY));
    CHECK(geti(GL_UNPACK_ALIGNMENT) == 4);

    /* vertex arrays */
    glVertexPointer(1, GL_FLOAT, 0, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, buf);
    CHECK_ERROR(GL_INVALID_ENUM);
    glVertexPointer(3, GL_FLOAT, -4, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    glColorPointer(2, GL_FLOAT, 0, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    glNormalPointer(GL_UNSIGNED_BYTE, 0, buf);
    CHECK_ERROR(GL_INVALID_ENUM);
    glEnableClientState(GL_FOG);
    CHECK_ERROR(GL_INVALID_ENUM);
    glVertexPointer(3, GL_SHORT, 12, buf);
    CHECK(geti(GL_VERTEX_ARRAY_SIZE) == 3 && geti(GL_VERTEX_ARRAY_TYPE) == GL_SHORT);
    CHECK(geti(GL_VERTEX_ARRAY_STRIDE) == 12);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (void *)buf);
    glGetPointerv(GL_FOG, &p);
    CHECK_ERROR(GL_INVALID_ENUM);
    /* glCallList(0) is GL_INVALID_VALUE where it runs (also inside glBegin/glEnd), not when
     * compiled nor when a list runs it; glCallLists of name 0 and an undefined list do nothing */
    {
        GLuint zero = 0, z = glGenLists(1);
        glCallList(0);
        CHECK_ERROR(GL_INVALID_VALUE);
        glCallLists(1, GL_UNSIGNED_INT, &zero);
        CHECK_ERROR(GL_NO_ERROR);
        glNewList(z, GL_COMPILE);
        glCallList(0);
        glEndList();
        CHECK_ERROR(GL_NO_ERROR);
        glCallList(z);
        CHECK_ERROR(GL_NO_ERROR);
        glBegin(GL_POINTS);
        glCallList(0);
        glEnd();
        CHECK_ERROR(GL_INVALID_VALUE);
        glNewList(z, GL_COMPILE_AND_EXECUTE);
        glCallList(0);
        glEndList();
        CHECK_ERROR(GL_INVALID_VALUE);
        glDeleteLists(z, 1);
    }
    /* null arrays with elements to read: an error, never a read (Mesa crashes here) */
    if (getenv("ON_MESA"))
        goto done;
    glVertexPointer(3, GL_FLOAT, 0, NULL);
    glEnableClientState(GL_VERTEX_ARRAY);
    CHECK(glIsEnabled(GL_VERTEX_ARRAY));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDrawArrays(GL_TRIANGLES, 0, 0);
    CHECK_ERROR(GL_NO_ERROR);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    glDrawArrays(GL_TRIANGLES, -1, 3);
    CHECK_ERROR(GL_INVALID_VALUE);
    glDrawArrays(0x1234, 0, 3);
    CHECK_ERROR(GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, buf);
    CHECK_ERROR(GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_INT, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, NULL);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_INT, buf);
    CHECK_ERROR(GL_INVALID_VALUE);
    glArrayElement(-1);
    CHECK_ERROR(GL_INVALID_VALUE);
    glArrayElement(0);
    CHECK_ERROR(GL_INVALID_OPERATION);
    glMultiDrawArrays(GL_TRIANGLES, NULL, NULL, -1);
    CHECK_ERROR(GL_INVALID_VALUE);
    glInterleavedArrays(0x1234, 0, buf);
    CHECK_ERROR(GL_INVALID_ENUM);
    glInterleavedArrays(GL_C3F_V3F, 0, buf);
    CHECK(glIsEnabled(GL_COLOR_ARRAY) && glIsEnabled(GL_VERTEX_ARRAY) && !glIsEnabled(GL_NORMAL_ARRAY));
    CHECK(geti(GL_VERTEX_ARRAY_STRIDE) == 24);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (void *)(buf + 12));
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    CHECK_ERROR(GL_NO_ERROR);

done:
    OSMesaDestroyContext(ctx);
    return check_summary();
}
