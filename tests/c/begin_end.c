/*
 * begin_end.c -- GL 1.5 section 2.6.3: between glBegin and glEnd only glVertex, glColor,
 * glNormal, glTexCoord, glEdgeFlag and glMaterial (of the functions softgl has) may be
 * called. Every other declared GL (and matrix-changing GLU) function gives
 * GL_INVALID_OPERATION there and is ignored; glGetError itself returns 0 inside and
 * records GL_INVALID_OPERATION; the first error recorded sticks until it is read.
 */
/* glPointParameter* is GL 1.4: declared by glext.h with GL_GLEXT_PROTOTYPES (Mesa headers). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

/* Runs `stmt` inside glBegin/glEnd: afterwards the error must be GL_INVALID_OPERATION. */
#define INSIDE(stmt)                                              \
    do {                                                          \
        glBegin(GL_POINTS);                                       \
        stmt;                                                     \
        glEnd();                                                  \
        expect_err(GL_INVALID_OPERATION, __LINE__, "inside: " #stmt); \
    } while (0)

static const float m16f[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};
static const double m16d[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1};

static void forbidden_calls(void)
{
    GLfloat fv[16];
    GLint iv[16];
    GLdouble dv[16];
    GLboolean bv[16];
    static const float v4[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    static const GLint i4[4] = {1, 1, 1, 1};
    static GLubyte stipple[128];
    static const float r1[2] = {-0.5f, -0.5f}, r2[2] = {0.5f, 0.5f};
    static const double d1[2] = {-0.5, -0.5}, d2[2] = {0.5, 0.5};
    static const GLint ri1[2] = {0, 0}, ri2[2] = {1, 1};
    static const GLshort s1[2] = {0, 0}, s2[2] = {1, 1};
    unsigned char px[16];

    /* The baseline: an empty glBegin/glEnd is no error. */
    glBegin(GL_POINTS);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR);

    INSIDE(glBegin(GL_TRIANGLES));
    INSIDE(glRectf(0, 0, 1, 1));
    INSIDE(glRectfv(r1, r2));
    INSIDE(glRectd(0, 0, 1, 1));
    INSIDE(glRectdv(d1, d2));
    INSIDE(glRecti(0, 0, 1, 1));
    INSIDE(glRectiv(ri1, ri2));
    INSIDE(glRects(0, 0, 1, 1));
    INSIDE(glRectsv(s1, s2));

    INSIDE(glMatrixMode(GL_PROJECTION));
    INSIDE(glLoadIdentity());
    INSIDE(glLoadMatrixf(m16f));
    INSIDE(glLoadMatrixd(m16d));
    INSIDE(glMultMatrixf(m16f));
    INSIDE(glMultMatrixd(m16d));
    INSIDE(glTranslatef(1, 2, 3));
    INSIDE(glTranslated(1, 2, 3));
    INSIDE(glRotatef(30, 0, 0, 1));
    INSIDE(glRotated(30, 0, 0, 1));
    INSIDE(glRotatef(30, 0, 0, 0)); /* a zero axis: a no-op, but still not allowed here */
    INSIDE(glScalef(2, 2, 2));
    INSIDE(glScaled(2, 2, 2));
    INSIDE(glFrustum(-1, 1, -1, 1, 1, 10));
    INSIDE(glOrtho(-1, 1, -1, 1, -1, 1));
    INSIDE(glPushMatrix());
    INSIDE(glPopMatrix());
    INSIDE(glViewport(0, 0, 10, 10));
    INSIDE(glDepthRange(0.2, 0.8));
    INSIDE(gluOrtho2D(-2, 2, -2, 2));
    INSIDE(gluPerspective(60, 1, 1, 10));
    INSIDE(gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0));

    INSIDE(glClear(GL_COLOR_BUFFER_BIT));
    INSIDE(glClearColor(1, 0, 0, 1));
    INSIDE(glClearDepth(0.5));
    INSIDE(glEnable(GL_DEPTH_TEST));
    INSIDE(glDisable(GL_DITHER));
    INSIDE(glIsEnabled(GL_DITHER));
    INSIDE(glDepthFunc(GL_ALWAYS));
    INSIDE(glDepthMask(GL_FALSE));
    INSIDE(glShadeModel(GL_FLAT));
    INSIDE(glCullFace(GL_FRONT));
    INSIDE(glFrontFace(GL_CW));
    INSIDE(glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE));
    INSIDE(glScissor(1, 1, 5, 5));
    INSIDE(glPointSize(4));
    INSIDE(glLineWidth(4));
    INSIDE(glPolygonMode(GL_FRONT_AND_BACK, GL_LINE));
    INSIDE(glHint(GL_FOG_HINT, GL_NICEST));
    INSIDE(glLineStipple(3, 0x0F0F));
    INSIDE(glPolygonStipple(stipple));
    INSIDE(glGetPolygonStipple(stipple));
    INSIDE(glPointParameterf(GL_POINT_SIZE_MIN, 2));
    INSIDE(glPointParameteri(GL_POINT_SIZE_MAX, 9));
    INSIDE(glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, v4));
    INSIDE(glPointParameteriv(GL_POINT_FADE_THRESHOLD_SIZE, i4));
    INSIDE(glDrawBuffer(GL_FRONT));
    INSIDE(glReadBuffer(GL_FRONT));

    INSIDE(glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 5));
    INSIDE(glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, 5));
    INSIDE(glLightfv(GL_LIGHT0, GL_DIFFUSE, v4));
    INSIDE(glLightiv(GL_LIGHT0, GL_DIFFUSE, i4));
    INSIDE(glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1));
    INSIDE(glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1));
    INSIDE(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v4));
    INSIDE(glLightModeliv(GL_LIGHT_MODEL_AMBIENT, i4));
    INSIDE(glColorMaterial(GL_FRONT, GL_EMISSION));
    INSIDE(glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fv));
    INSIDE(glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv));
    INSIDE(glGetMaterialfv(GL_FRONT, GL_DIFFUSE, fv));
    INSIDE(glGetMaterialiv(GL_FRONT, GL_DIFFUSE, iv));

    INSIDE(glGetBooleanv(GL_DEPTH_TEST, bv));
    INSIDE(glGetIntegerv(GL_VIEWPORT, iv));
    INSIDE(glGetFloatv(GL_MODELVIEW_MATRIX, fv));
    INSIDE(glGetDoublev(GL_PROJECTION_MATRIX, dv));
    INSIDE(glGetString(GL_VERSION));
    INSIDE(glFlush());
    INSIDE(glFinish());
    INSIDE(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    INSIDE(glPixelStorei(GL_PACK_ALIGNMENT, 1));
    INSIDE(glPixelStoref(GL_UNPACK_ALIGNMENT, 1));
    INSIDE(glRasterPos2f(1, 1));
    INSIDE(glRasterPos3iv(i4));
    INSIDE(glRasterPos4d(0, 0, 0, 1));
    INSIDE(glWindowPos2i(5, 5));
    INSIDE(glWindowPos3fv(v4));
    INSIDE(glBitmap(1, 1, 0, 0, 7, 7, px));
    INSIDE(glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    INSIDE(glCopyPixels(0, 0, 1, 1, GL_COLOR));
    INSIDE(glPixelZoom(2, 2));
    INSIDE(glPixelTransferf(GL_RED_SCALE, 2));
    INSIDE(glPixelTransferi(GL_MAP_COLOR, 1));
    INSIDE(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, v4));
    INSIDE(glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 1, (const GLuint *)i4));
    INSIDE(glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 1, (const GLushort *)i4));
    INSIDE(glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, fv));
    INSIDE(glGetPixelMapuiv(GL_PIXEL_MAP_R_TO_R, (GLuint *)iv));
    INSIDE(glGetPixelMapusv(GL_PIXEL_MAP_R_TO_R, (GLushort *)iv));
}

/* After all of the above, the state is what it was: each forbidden call was ignored. */
static void state_unchanged(void)
{
    GLint v[4];
    float f[4];
    GLboolean b[4];
    CHECK_INT(geti(GL_MATRIX_MODE), GL_MODELVIEW);
    CHECK_MATRIX(GL_MODELVIEW_MATRIX, k_identity);
    CHECK_MATRIX(GL_PROJECTION_MATRIX, k_identity);
    CHECK_INT(geti(GL_MODELVIEW_STACK_DEPTH), 1);
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK_INT(v[2], 64);
    CHECK_INT(v[3], 64);
    glGetFloatv(GL_DEPTH_RANGE, f);
    CHECK_FLOAT(f[0], 0.0);
    CHECK_FLOAT(f[1], 1.0);
    CHECK_FLOAT(getf(GL_ZOOM_X), 1.0);
    CHECK_FLOAT(getf(GL_RED_SCALE), 1.0);
    CHECK_INT(geti(GL_MAP_COLOR), 0);
    CHECK_INT(geti(GL_PIXEL_MAP_R_TO_R_SIZE), 1);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, f);
    CHECK_FLOAT(f[0], 0.0);
    CHECK_FLOAT(f[1], 0.0);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
    CHECK_FLOAT(f[0], 0.0);
    CHECK_FLOAT(getf(GL_DEPTH_CLEAR_VALUE), 1.0);
    CHECK(!glIsEnabled(GL_DEPTH_TEST));
    CHECK(glIsEnabled(GL_DITHER));
    CHECK_INT(geti(GL_DEPTH_FUNC), GL_LESS);
    CHECK_INT(geti(GL_DEPTH_WRITEMASK), GL_TRUE);
    CHECK_INT(geti(GL_SHADE_MODEL), GL_SMOOTH);
    CHECK_INT(geti(GL_CULL_FACE_MODE), GL_BACK);
    CHECK_INT(geti(GL_FRONT_FACE), GL_CCW);
    glGetBooleanv(GL_COLOR_WRITEMASK, b);
    CHECK(b[0] && b[1] && b[2] && b[3]);
    glGetIntegerv(GL_SCISSOR_BOX, v);
    CHECK_INT(v[2], 64);
    CHECK_FLOAT(getf(GL_POINT_SIZE), 1.0);
    CHECK_FLOAT(getf(GL_LINE_WIDTH), 1.0);
    glGetIntegerv(GL_POLYGON_MODE, v);
    CHECK_INT(v[0], GL_FILL);
    CHECK_INT(geti(GL_FOG_HINT), GL_DONT_CARE);
    CHECK_INT(geti(GL_DRAW_BUFFER), GL_BACK);
    CHECK_INT(geti(GL_READ_BUFFER), GL_BACK);
    glGetLightfv(GL_LIGHT0, GL_SPOT_EXPONENT, f);
    CHECK_FLOAT(f[0], 0.0);
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
    CHECK_FLOAT(f[0], 1.0); /* GL_LIGHT0's initial diffuse is white */
    CHECK_INT(geti(GL_LIGHT_MODEL_TWO_SIDE), GL_FALSE);
    CHECK_INT(geti(GL_LIGHT_MODEL_LOCAL_VIEWER), GL_FALSE);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
    CHECK_FLOAT(f[0], 0.2);
    CHECK_INT(geti(GL_COLOR_MATERIAL_PARAMETER), GL_AMBIENT_AND_DIFFUSE);
    CHECK_INT(geti(GL_PACK_ALIGNMENT), 4);
    CHECK_INT(geti(GL_UNPACK_ALIGNMENT), 4);
    EXPECT_ERR(GL_NO_ERROR);
    /* Nothing was drawn or cleared. */
    {
        unsigned char px[4] = {9, 9, 9, 9};
        glReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 0 && px[1] == 0 && px[2] == 0);
    }
}

static void allowed_calls(void)
{
    static const float emission[4] = {0.0f, 0.0f, 0.25f, 1.0f};
    float f[4];
    GLboolean b;
    unsigned char px[4];
    GLfloat v3[3] = {0.5f, -0.5f, 0.0f};
    GLdouble n3[3] = {0.0, 1.0, 0.0};
    GLubyte c3[3] = {255, 0, 0};
    GLboolean flag = GL_FALSE;

    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 1.0f, 0.0f);
    glNormal3f(1.0f, 0.0f, 0.0f);
    glTexCoord2f(0.25f, 0.75f);
    glEdgeFlag(GL_TRUE);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glMaterialf(GL_BACK, GL_SHININESS, 33.0f);
    glVertex2f(-0.5f, -0.5f);
    glColor4ub(0, 255, 0, 255);
    glVertex3fv(v3);
    glVertex4d(0.0, 0.5, 0.0, 1.0);
    /* The last values set stay current after glEnd. */
    glColor3ubv(c3);
    glNormal3dv(n3);
    glTexCoord4i(1, 2, 3, 4);
    glEdgeFlagv(&flag);
    CHECK_INT(glGetError(), GL_NO_ERROR); /* glGetError inside returns 0... */
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION); /* ... and was itself the error */
    EXPECT_ERR(GL_NO_ERROR);

    glReadPixels(32, 28, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[1] == 255 && px[2] == 0);
    glGetFloatv(GL_CURRENT_COLOR, f);
    CHECK_FLOAT(f[0], 1.0);
    CHECK_FLOAT(f[1], 0.0);
    glGetFloatv(GL_CURRENT_NORMAL, f);
    CHECK_FLOAT(f[1], 1.0);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    CHECK_FLOAT(f[0], 1.0);
    CHECK_FLOAT(f[3], 4.0);
    glGetBooleanv(GL_EDGE_FLAG, &b);
    CHECK(b == GL_FALSE);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, f);
    CHECK_FV(f, emission, 4);
    glGetMaterialfv(GL_BACK, GL_SHININESS, f);
    CHECK_FLOAT(f[0], 33.0);
    glEdgeFlag(GL_TRUE);
    EXPECT_ERR(GL_NO_ERROR);
}

static void sticky_errors(void)
{
    /* glEnd without glBegin. */
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);
    EXPECT_ERR(GL_NO_ERROR);

    /* The first error sticks until read; later ones are dropped. */
    glEnable(0xDEAD);
    glViewport(0, 0, -1, -1);
    glPopMatrix();
    EXPECT_ERR(GL_INVALID_ENUM);
    EXPECT_ERR(GL_NO_ERROR);
    glPopMatrix();
    glEnable(0xDEAD);
    EXPECT_ERR(GL_STACK_UNDERFLOW);

    /* An error from before glBegin is not returned inside (glGetError there returns 0)
       and is still the one returned after glEnd. */
    glPointSize(-1.0f);
    glBegin(GL_LINES);
    CHECK_INT(glGetError(), GL_NO_ERROR);
    CHECK_INT(glGetError(), GL_NO_ERROR);
    glEnd();
    EXPECT_ERR(GL_INVALID_VALUE);
    EXPECT_ERR(GL_NO_ERROR);

    /* A nested glBegin is an error and leaves the first primitive open. */
    glBegin(GL_TRIANGLES);
    glBegin(GL_LINES);
    glVertex2f(0, 0);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);

    /* An error inside does not end the primitive: the triangle is drawn. */
    {
        unsigned char px[4] = {0, 0, 0, 0};
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_TRIANGLES);
        glColor3f(0, 0, 1);
        glVertex2f(-0.5f, -0.5f);
        glMatrixMode(GL_PROJECTION);
        glVertex2f(0.5f, -0.5f);
        glGetError();
        glVertex2f(0.0f, 0.5f);
        glEnd();
        EXPECT_ERR(GL_INVALID_OPERATION);
        glReadPixels(32, 28, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 0 && px[1] == 0 && px[2] == 255);
        CHECK_INT(geti(GL_MATRIX_MODE), GL_MODELVIEW);
    }
    EXPECT_ERR(GL_NO_ERROR);
}

int main(int argc, char **argv)
{
    open_window(argc, argv, 64, 64);
    EXPECT_ERR(GL_NO_ERROR);
    forbidden_calls();
    state_unchanged();
    allowed_calls();
    sticky_errors();
    return finish();
}
