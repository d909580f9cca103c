/*
 * vertex_arrays.c -- vertex arrays, buffer objects and the client attribute stack through
 * the C ABI (GL 1.5 sections 2.8, 2.9, 6.1.14): the pointer commands' errors, every array
 * query, glGetPointerv (the selection and feedback buffers' too), glInterleavedArrays'
 * state, buffer objects (data, sub data, map and unmap, parameters, deletion), drawing
 * errors, drawings read back (client arrays, buffer objects, element buffers,
 * glArrayElement, display lists of arrays), glPushClientAttrib.
 * Every expectation is the spec's; the same program gives the same results on Mesa.
 */
#define GL_GLEXT_PROTOTYPES 1
#include "check.h"

static void pixel(int x, int y, GLubyte *p)
{
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
}

#define CHECK_RGB(x, y, r, g, b)                                      \
    do {                                                              \
        GLubyte p_[4];                                                \
        pixel((x), (y), p_);                                          \
        CHECK_INT(p_[0], (r));                                        \
        CHECK_INT(p_[1], (g));                                        \
        CHECK_INT(p_[2], (b));                                        \
    } while (0)

static void pointer_errors_and_queries(void)
{
    static GLfloat v[16];
    GLvoid *p = NULL;

    /* The initial state. (After a failed call the state is unchanged on softgl, as the
     * spec says; Mesa 22 keeps some of a rejected negative stride, so that is unit-tested
     * in src/context/arrays_tests.rs instead.) */
    CHECK_INT(geti(GL_VERTEX_ARRAY_SIZE), 4);
    CHECK_INT(geti(GL_VERTEX_ARRAY_TYPE), GL_FLOAT);
    CHECK_INT(geti(GL_VERTEX_ARRAY_STRIDE), 0);
    CHECK_INT(geti(GL_COLOR_ARRAY_SIZE), 4);
    CHECK_INT(geti(GL_NORMAL_ARRAY_TYPE), GL_FLOAT);
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_SIZE), 4);
    CHECK_INT(geti(GL_INDEX_ARRAY_TYPE), GL_FLOAT);
    CHECK_INT(geti(GL_FOG_COORD_ARRAY_TYPE), GL_FLOAT);
    CHECK_INT(geti(GL_SECONDARY_COLOR_ARRAY_SIZE), 3);
    CHECK_INT(geti(GL_EDGE_FLAG_ARRAY_STRIDE), 0);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == NULL);
    EXPECT_ERR(GL_NO_ERROR);
    glVertexPointer(1, GL_FLOAT, 0, v);
    EXPECT_ERR(GL_INVALID_VALUE);
    glVertexPointer(5, GL_FLOAT, 0, v);
    EXPECT_ERR(GL_INVALID_VALUE);
    glVertexPointer(3, GL_FLOAT, -4, v);
    EXPECT_ERR(GL_INVALID_VALUE);
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glNormalPointer(GL_UNSIGNED_SHORT, 0, v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glNormalPointer(GL_FLOAT, -1, v);
    EXPECT_ERR(GL_INVALID_VALUE);
    glColorPointer(2, GL_FLOAT, 0, v);
    EXPECT_ERR(GL_INVALID_VALUE);
    glColorPointer(4, GL_BITMAP, 0, v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glTexCoordPointer(0, GL_FLOAT, 0, v);
    EXPECT_ERR(GL_INVALID_VALUE);
    glTexCoordPointer(2, GL_UNSIGNED_INT, 0, v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glIndexPointer(GL_BYTE, 0, v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glFogCoordPointer(GL_INT, 0, v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glSecondaryColorPointer(3, GL_BITMAP, 0, v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glEdgeFlagPointer(-1, v);
    EXPECT_ERR(GL_INVALID_VALUE);

    glVertexPointer(2, GL_SHORT, 12, v);
    glNormalPointer(GL_BYTE, 5, v + 1);
    glColorPointer(3, GL_UNSIGNED_INT, 16, v + 2);
    glTexCoordPointer(1, GL_DOUBLE, 24, v + 3);
    glIndexPointer(GL_UNSIGNED_BYTE, 3, v + 4);
    glFogCoordPointer(GL_DOUBLE, 8, v + 5);
    glSecondaryColorPointer(3, GL_UNSIGNED_SHORT, 6, v + 6);
    glEdgeFlagPointer(7, v + 7);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(GL_VERTEX_ARRAY_SIZE), 2);
    CHECK_INT(geti(GL_VERTEX_ARRAY_TYPE), GL_SHORT);
    CHECK_INT(geti(GL_VERTEX_ARRAY_STRIDE), 12);
    CHECK_INT(geti(GL_NORMAL_ARRAY_TYPE), GL_BYTE);
    CHECK_INT(geti(GL_NORMAL_ARRAY_STRIDE), 5);
    CHECK_INT(geti(GL_COLOR_ARRAY_SIZE), 3);
    CHECK_INT(geti(GL_COLOR_ARRAY_TYPE), GL_UNSIGNED_INT);
    CHECK_INT(geti(GL_COLOR_ARRAY_STRIDE), 16);
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_SIZE), 1);
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_TYPE), GL_DOUBLE);
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_STRIDE), 24);
    CHECK_INT(geti(GL_INDEX_ARRAY_TYPE), GL_UNSIGNED_BYTE);
    CHECK_INT(geti(GL_INDEX_ARRAY_STRIDE), 3);
    CHECK_INT(geti(GL_FOG_COORD_ARRAY_TYPE), GL_DOUBLE);
    CHECK_INT(geti(GL_FOG_COORD_ARRAY_STRIDE), 8);
    CHECK_INT(geti(GL_SECONDARY_COLOR_ARRAY_TYPE), GL_UNSIGNED_SHORT);
    CHECK_INT(geti(GL_SECONDARY_COLOR_ARRAY_STRIDE), 6);
    CHECK_INT(geti(GL_EDGE_FLAG_ARRAY_STRIDE), 7);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)v);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(v + 1));
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(v + 2));
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(v + 3));
    glGetPointerv(GL_INDEX_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(v + 4));
    glGetPointerv(GL_FOG_COORD_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(v + 5));
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(v + 6));
    glGetPointerv(GL_EDGE_FLAG_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(v + 7));
    glGetPointerv(GL_TEXTURE_2D, &p);
    EXPECT_ERR(GL_INVALID_ENUM);
    {
        static GLuint sel[8];
        static GLfloat fb[8];
        glSelectBuffer(8, sel);
        glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
        CHECK(p == (GLvoid *)sel);
        glFeedbackBuffer(8, GL_2D, fb);
        glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
        CHECK(p == (GLvoid *)fb);
        EXPECT_ERR(GL_NO_ERROR);
    }

    /* Texture coordinate arrays are per client active unit. */
    glClientActiveTexture(GL_TEXTURE1);
    CHECK_INT(geti(GL_CLIENT_ACTIVE_TEXTURE), GL_TEXTURE1);
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_SIZE), 4);
    glTexCoordPointer(3, GL_SHORT, 0, v);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    CHECK(glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    glClientActiveTexture(GL_TEXTURE0);
    CHECK(!glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_SIZE), 1);
    glClientActiveTexture(GL_TEXTURE1);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    EXPECT_ERR(GL_NO_ERROR);

    {
        static const GLenum caps[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY,
                                      GL_INDEX_ARRAY, GL_TEXTURE_COORD_ARRAY,
                                      GL_EDGE_FLAG_ARRAY, GL_FOG_COORD_ARRAY,
                                      GL_SECONDARY_COLOR_ARRAY};
        unsigned i;
        for (i = 0; i < sizeof caps / sizeof caps[0]; i++) {
            GLboolean b = 7;
            CHECK(!glIsEnabled(caps[i]));
            glEnableClientState(caps[i]);
            CHECK(glIsEnabled(caps[i]));
            glGetBooleanv(caps[i], &b);
            CHECK_INT(b, GL_TRUE);
            glDisableClientState(caps[i]);
            CHECK(!glIsEnabled(caps[i]));
        }
    }
    glEnableClientState(GL_LIGHTING);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDisableClientState(0xDEAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK(geti(GL_MAX_ELEMENTS_VERTICES) > 0);
    CHECK(geti(GL_MAX_ELEMENTS_INDICES) > 0);
    EXPECT_ERR(GL_NO_ERROR);
}

static void interleaved_state(void)
{
    static GLfloat buf[64];
    GLvoid *p = NULL;
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glEnableClientState(GL_INDEX_ARRAY);
    glInterleavedArrays(GL_T2F_C4UB_V3F, 0, buf);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK(glIsEnabled(GL_VERTEX_ARRAY));
    CHECK(glIsEnabled(GL_COLOR_ARRAY));
    CHECK(glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    CHECK(!glIsEnabled(GL_NORMAL_ARRAY));
    CHECK(!glIsEnabled(GL_EDGE_FLAG_ARRAY));
    CHECK(!glIsEnabled(GL_INDEX_ARRAY));
    CHECK_INT(geti(GL_VERTEX_ARRAY_STRIDE), 24);
    CHECK_INT(geti(GL_COLOR_ARRAY_STRIDE), 24);
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_STRIDE), 24);
    CHECK_INT(geti(GL_COLOR_ARRAY_TYPE), GL_UNSIGNED_BYTE);
    CHECK_INT(geti(GL_COLOR_ARRAY_SIZE), 4);
    CHECK_INT(geti(GL_TEXTURE_COORD_ARRAY_SIZE), 2);
    CHECK_INT(geti(GL_VERTEX_ARRAY_SIZE), 3);
    glGetPointerv(GL_COLOR_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)((char *)buf + 8));
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)((char *)buf + 12));

    glInterleavedArrays(GL_T4F_C4F_N3F_V4F, 100, buf);
    CHECK(glIsEnabled(GL_NORMAL_ARRAY));
    CHECK_INT(geti(GL_NORMAL_ARRAY_STRIDE), 100);
    CHECK_INT(geti(GL_VERTEX_ARRAY_SIZE), 4);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(buf + 8));
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)(buf + 11));

    glInterleavedArrays(GL_V2F, 0, buf);
    CHECK(!glIsEnabled(GL_COLOR_ARRAY));
    CHECK(!glIsEnabled(GL_TEXTURE_COORD_ARRAY));
    CHECK(!glIsEnabled(GL_NORMAL_ARRAY));
    CHECK_INT(geti(GL_VERTEX_ARRAY_STRIDE), 8);
    EXPECT_ERR(GL_NO_ERROR);
    glInterleavedArrays(GL_FLOAT, 0, buf);
    EXPECT_ERR(GL_INVALID_ENUM);
    glInterleavedArrays(GL_V3F, -1, buf);
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_INT(geti(GL_VERTEX_ARRAY_SIZE), 2);
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void buffer_objects(void)
{
    GLuint b[3] = {0, 0, 0};
    GLint v = -1;
    GLubyte data[8] = {1, 2, 3, 4, 5, 6, 7, 8}, out[8];
    GLubyte *m;
    GLvoid *p = (GLvoid *)1;

    glGenBuffers(-1, b);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGenBuffers(3, b);
    CHECK(b[0] != 0 && b[1] != 0 && b[2] != 0 && b[0] != b[1] && b[1] != b[2]);
    CHECK(!glIsBuffer(b[0]));
    CHECK(!glIsBuffer(0));
    glBufferData(GL_ARRAY_BUFFER, 8, data, GL_STATIC_DRAW);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glBindBuffer(GL_TEXTURE_2D, b[0]);
    EXPECT_ERR(GL_INVALID_ENUM);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    CHECK(glIsBuffer(b[0]));
    CHECK_INT(geti(GL_ARRAY_BUFFER_BINDING), b[0]);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    CHECK_INT(v, 0);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
    CHECK_INT(v, GL_STATIC_DRAW);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    CHECK_INT(v, GL_READ_WRITE);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    CHECK_INT(v, GL_FALSE);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_TEXTURE_2D, &v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glBufferData(GL_ARRAY_BUFFER, -1, data, GL_STATIC_DRAW);
    EXPECT_ERR(GL_INVALID_VALUE);
    glBufferData(GL_ARRAY_BUFFER, 8, data, GL_FLOAT);
    EXPECT_ERR(GL_INVALID_ENUM);
    glBufferData(GL_ARRAY_BUFFER, 8, data, GL_DYNAMIC_DRAW);
    EXPECT_ERR(GL_NO_ERROR);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    CHECK_INT(v, 8);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
    CHECK_INT(v, GL_DYNAMIC_DRAW);
    data[0] = 99; /* the buffer has its own copy */
    glBufferSubData(GL_ARRAY_BUFFER, 6, 2, data + 4);
    EXPECT_ERR(GL_NO_ERROR);
    glBufferSubData(GL_ARRAY_BUFFER, 7, 2, data);
    EXPECT_ERR(GL_INVALID_VALUE);
    glBufferSubData(GL_ARRAY_BUFFER, -1, 1, data);
    EXPECT_ERR(GL_INVALID_VALUE);
    glBufferSubData(GL_ARRAY_BUFFER, 0, -1, data);
    EXPECT_ERR(GL_INVALID_VALUE);
    memset(out, 0, sizeof out);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, out);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(out[0], 1);
    CHECK_INT(out[5], 6);
    CHECK_INT(out[6], 5);
    CHECK_INT(out[7], 6);
    glGetBufferSubData(GL_ARRAY_BUFFER, 4, 5, out);
    EXPECT_ERR(GL_INVALID_VALUE);

    /* Mapping. */
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    CHECK(p == NULL);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_FLOAT) == NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK(!glUnmapBuffer(GL_ARRAY_BUFFER));
    EXPECT_ERR(GL_INVALID_OPERATION);
    m = (GLubyte *)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK(m != NULL);
    if (m) {
        CHECK_INT(m[0], 1);
        CHECK_INT(m[7], 6);
        m[0] = 42;
        m[1] = 43;
    }
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    CHECK(p == (GLvoid *)m);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &v);
    CHECK_INT(v, GL_TRUE);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
    CHECK_INT(v, GL_READ_WRITE);
    CHECK(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY) == NULL);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 1, data);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, out);
    EXPECT_ERR(GL_INVALID_OPERATION);
    /* Drawing from a mapped buffer. */
    glVertexPointer(2, GL_FLOAT, 0, (GLvoid *)0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArrays(GL_POINTS, 0, 1);
#ifdef SOFTGL_GL_H
    /* GL 1.5 section 2.9: drawing from a mapped buffer is GL_INVALID_OPERATION (Mesa draws
     * anyway; this check is softgl's only). */
    EXPECT_ERR(GL_INVALID_OPERATION);
#else
    DRAIN();
#endif
    CHECK(glUnmapBuffer(GL_ARRAY_BUFFER));
    EXPECT_ERR(GL_NO_ERROR);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    CHECK(p == NULL);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 2, out);
    CHECK_INT(out[0], 42);
    CHECK_INT(out[1], 43);
    glDrawArrays(GL_POINTS, 0, 1);
    EXPECT_ERR(GL_NO_ERROR);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* A pointer set with a buffer bound is an offset into it, and keeps the binding. */
    glNormalPointer(GL_FLOAT, 0, (GLvoid *)4);
    glGetPointerv(GL_NORMAL_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)4);
    CHECK_INT(geti(GL_NORMAL_ARRAY_BUFFER_BINDING), b[0]);
    CHECK_INT(geti(GL_VERTEX_ARRAY_BUFFER_BINDING), b[0]);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    CHECK_INT(geti(GL_NORMAL_ARRAY_BUFFER_BINDING), b[0]);
    CHECK_INT(geti(GL_COLOR_ARRAY_BUFFER_BINDING), 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
    CHECK_INT(geti(GL_ELEMENT_ARRAY_BUFFER_BINDING), b[1]);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    /* Deleting a buffer resets every binding to it. */
    glDeleteBuffers(-1, b);
    EXPECT_ERR(GL_INVALID_VALUE);
    glDeleteBuffers(2, b);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK(!glIsBuffer(b[0]));
    CHECK(!glIsBuffer(b[1]));
    CHECK_INT(geti(GL_ARRAY_BUFFER_BINDING), 0);
    CHECK_INT(geti(GL_ELEMENT_ARRAY_BUFFER_BINDING), 0);
    CHECK_INT(geti(GL_NORMAL_ARRAY_BUFFER_BINDING), 0);
    CHECK_INT(geti(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glDeleteBuffers(1, &b[2]);
    glVertexPointer(4, GL_FLOAT, 0, NULL);
    glNormalPointer(GL_FLOAT, 0, NULL);
    EXPECT_ERR(GL_NO_ERROR);
}

static void client_attrib_stack(void)
{
    static GLfloat v[4];
    GLvoid *p = NULL;
    int i;
    CHECK_INT(geti(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), 16);
    CHECK_INT(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
    glPopClientAttrib();
    EXPECT_ERR(GL_STACK_UNDERFLOW);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 3);
    glVertexPointer(3, GL_SHORT, 6, v);
    glEnableClientState(GL_COLOR_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
    CHECK_INT(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glVertexPointer(2, GL_FLOAT, 0, NULL);
    glDisableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_VERTEX_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glPopClientAttrib();
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
    CHECK_INT(geti(GL_UNPACK_ALIGNMENT), 1);
    CHECK_INT(geti(GL_PACK_ROW_LENGTH), 3);
    CHECK_INT(geti(GL_VERTEX_ARRAY_SIZE), 3);
    CHECK_INT(geti(GL_VERTEX_ARRAY_TYPE), GL_SHORT);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    CHECK(p == (GLvoid *)v);
    CHECK(glIsEnabled(GL_COLOR_ARRAY));
    CHECK(!glIsEnabled(GL_VERTEX_ARRAY));
    CHECK_INT(geti(GL_CLIENT_ACTIVE_TEXTURE), GL_TEXTURE1);
    glClientActiveTexture(GL_TEXTURE0);

    /* One group only. */
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glDisableClientState(GL_COLOR_ARRAY);
    glPopClientAttrib();
    CHECK_INT(geti(GL_UNPACK_ALIGNMENT), 1);
    CHECK(!glIsEnabled(GL_COLOR_ARRAY));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glEnableClientState(GL_COLOR_ARRAY);
    glPopClientAttrib();
    CHECK_INT(geti(GL_UNPACK_ALIGNMENT), 2);
    CHECK(!glIsEnabled(GL_COLOR_ARRAY));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);

    for (i = 0; i < 16; i++)
        glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    EXPECT_ERR(GL_STACK_OVERFLOW);
    CHECK_INT(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
    for (i = 0; i < 16; i++)
        glPopClientAttrib();
    EXPECT_ERR(GL_NO_ERROR);
    glPopClientAttrib();
    EXPECT_ERR(GL_STACK_UNDERFLOW);
    /* Client state commands are not compiled: they run at once. */
    {
        GLuint l = glGenLists(1);
        glNewList(l, GL_COMPILE);
        glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
        CHECK_INT(geti(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
        glPopClientAttrib();
        glEnableClientState(GL_VERTEX_ARRAY);
        glEndList();
        CHECK(glIsEnabled(GL_VERTEX_ARRAY));
        glDisableClientState(GL_VERTEX_ARRAY);
        glCallList(l);
        CHECK(!glIsEnabled(GL_VERTEX_ARRAY));
        glDeleteLists(l, 1);
    }
    glVertexPointer(4, GL_FLOAT, 0, NULL);
    EXPECT_ERR(GL_NO_ERROR);
}

static void drawing_errors(void)
{
    static const GLuint idx[3] = {0, 1, 2};
    static const GLint first[2] = {0, 0};
    static const GLsizei count[2] = {1, -1};
    glDrawArrays(GL_TRIANGLES, 0, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glDrawArrays(0x20, 0, 3);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_INT, idx);
    EXPECT_ERR(GL_INVALID_VALUE);
    glDrawElements(0x20, 3, GL_UNSIGNED_INT, idx);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, 3, GL_INT, idx);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_INT, idx);
    EXPECT_ERR(GL_INVALID_VALUE);
    glDrawRangeElements(GL_TRIANGLES, 0, 2, 3, GL_UNSIGNED_INT, idx);
    EXPECT_ERR(GL_NO_ERROR);
    glMultiDrawArrays(GL_POINTS, first, count, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glMultiDrawArrays(GL_POINTS, first, count, 2);
    EXPECT_ERR(GL_INVALID_VALUE);
    glBegin(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, 1);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);
    /* Nothing enabled: drawing draws nothing, without error. */
    glDrawArrays(GL_TRIANGLES, 0, 300);
    EXPECT_ERR(GL_NO_ERROR);
}

/* Two 1x1-pixel-aligned quads read back: client arrays, buffers, element buffers,
 * glArrayElement, and a display list that keeps the arrays of compile time. */
static void drawings(void)
{
    static GLfloat pos[8] = {-1, -1, 0, -1, 0, 1, -1, 1};
    static GLfloat pos2[8] = {0, -1, 1, -1, 1, 1, 0, 1};
    static GLubyte col[16] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
    static const GLubyte idx[6] = {0, 1, 2, 0, 2, 3};
    static const GLushort idx_s[4] = {0, 1, 2, 3};
    GLuint buf[2], l;
    GLubyte green[16];
    int i;

    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_RGB(16, 32, 255, 0, 0);
    CHECK_RGB(48, 32, 0, 0, 0);

    /* glDrawElements with unsigned bytes, glArrayElement inside glBegin/glEnd. */
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointer(2, GL_FLOAT, 0, pos2);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
    CHECK_RGB(48, 32, 255, 0, 0);
    CHECK_RGB(16, 32, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++)
        glArrayElement(i);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_RGB(16, 32, 255, 0, 0);

    /* Buffer objects: the vertices in one, the indices in another, both as offsets. */
    for (i = 0; i < 4; i++) {
        green[4 * i] = 0;
        green[4 * i + 1] = 255;
        green[4 * i + 2] = 0;
        green[4 * i + 3] = 255;
    }
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof pos2 + sizeof green, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof pos2, pos2);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof pos2, sizeof green, green);
    glVertexPointer(2, GL_FLOAT, 0, (GLvoid *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (GLvoid *)sizeof pos2);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx_s, idx_s, GL_STATIC_DRAW);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, (GLvoid *)0);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_RGB(48, 32, 0, 255, 0);
    CHECK_RGB(16, 32, 0, 0, 0);
    /* Mapped element buffer: an error, nothing drawn. */
    glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, (GLvoid *)0);
#ifdef SOFTGL_GL_H
    EXPECT_ERR(GL_INVALID_OPERATION);
    CHECK_RGB(48, 32, 0, 0, 0);
#else
    DRAIN();
#endif
    glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

    /* A display list dereferences the arrays when compiled. */
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    EXPECT_ERR(GL_NO_ERROR);
    for (i = 0; i < 4; i++)
        col[4 * i] = 0, col[4 * i + 2] = 255;
    pos[0] = pos[6] = 0.5f;
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0, 1, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(l);
    CHECK_RGB(16, 32, 255, 0, 0);
    CHECK_RGB(48, 32, 0, 0, 0);
    /* And the arrays now draw what they hold now. */
    glEnableClientState(GL_COLOR_ARRAY);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_QUADS, 0, 4);
    CHECK_RGB(16, 32, 0, 0, 0);
    CHECK_RGB(40, 32, 0, 0, 255);
    glDeleteLists(l, 1);
    glDeleteBuffers(2, buf);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glVertexPointer(4, GL_FLOAT, 0, NULL);
    glColorPointer(4, GL_FLOAT, 0, NULL);
    EXPECT_ERR(GL_NO_ERROR);
}

static void gl13_state(void)
{
    float t[16];
    int i;
    glMatrixMode(GL_MODELVIEW);
    glLoadTransposeMatrixf(k_marker);
    for (i = 0; i < 16; i++)
        t[i] = k_marker[(i % 4) * 4 + i / 4];
    CHECK_MATRIX(GL_MODELVIEW_MATRIX, t);
    CHECK_MATRIX(GL_TRANSPOSE_MODELVIEW_MATRIX, k_marker);
    glLoadIdentity();
    glMultTransposeMatrixf(k_marker);
    CHECK_MATRIX(GL_MODELVIEW_MATRIX, t);
    glLoadIdentity();
    glSampleCoverage(2.0f, GL_TRUE);
    CHECK_FLOAT(getf(GL_SAMPLE_COVERAGE_VALUE), 1.0f);
    CHECK_INT(geti(GL_SAMPLE_COVERAGE_INVERT), GL_TRUE);
    glSampleCoverage(1.0f, GL_FALSE);
    EXPECT_ERR(GL_NO_ERROR);
}

int main(int argc, char **argv)
{
    open_window(argc, argv, 64, 64);
    EXPECT_ERR(GL_NO_ERROR);
    pointer_errors_and_queries();
    interleaved_state();
    buffer_objects();
    client_attrib_stack();
    drawing_errors();
    drawings();
    gl13_state();
    return finish();
}
