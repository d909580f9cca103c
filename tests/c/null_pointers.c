/*
 * null_pointers.c -- NULL for every pointer argument of the declared GL, GLU and GLUT
 * functions. The spec does not define what a NULL array does (Mesa crashes on most);
 * softgl must not crash, must leave the state unchanged and may record at most one error
 * (GL_INVALID_VALUE); a query given NULL writes nothing and still returns normally.
 * glutCreateWindow(NULL) makes a window with an empty title.
 */
/* glPointParameter* is GL 1.4: declared by glext.h with GL_GLEXT_PROTOTYPES (Mesa headers). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

/* After a call given NULL: no error, or GL_INVALID_VALUE (nothing else). */
static void null_ok(int line, const char *what)
{
    GLenum e = glGetError();
    char buf[200];
    snprintf(buf, sizeof buf, "%s gave %s (0x%04X)", what, err_name(e), e);
    check_result(e == GL_NO_ERROR || e == GL_INVALID_VALUE, line, buf);
}
#define NULL_OK(stmt) \
    do {              \
        stmt;         \
        null_ok(__LINE__, #stmt); \
    } while (0)

static void vertex_attribs(void)
{
    unsigned char px[4] = {0, 0, 0, 0};
    float f[4];
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glTexCoord2f(0.5f, 0.5f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.5f, -0.5f);
    /* None of these adds a vertex or changes the current attributes. */
    glVertex2dv(NULL); glVertex2fv(NULL); glVertex2iv(NULL); glVertex2sv(NULL);
    glVertex3dv(NULL); glVertex3fv(NULL); glVertex3iv(NULL); glVertex3sv(NULL);
    glVertex4dv(NULL); glVertex4fv(NULL); glVertex4iv(NULL); glVertex4sv(NULL);
    glColor3bv(NULL); glColor3dv(NULL); glColor3fv(NULL); glColor3iv(NULL);
    glColor3sv(NULL); glColor3ubv(NULL); glColor3uiv(NULL); glColor3usv(NULL);
    glColor4bv(NULL); glColor4dv(NULL); glColor4fv(NULL); glColor4iv(NULL);
    glColor4sv(NULL); glColor4ubv(NULL); glColor4uiv(NULL); glColor4usv(NULL);
    glNormal3bv(NULL); glNormal3dv(NULL); glNormal3fv(NULL); glNormal3iv(NULL);
    glNormal3sv(NULL);
    glTexCoord1dv(NULL); glTexCoord1fv(NULL); glTexCoord1iv(NULL); glTexCoord1sv(NULL);
    glTexCoord2dv(NULL); glTexCoord2fv(NULL); glTexCoord2iv(NULL); glTexCoord2sv(NULL);
    glTexCoord3dv(NULL); glTexCoord3fv(NULL); glTexCoord3iv(NULL); glTexCoord3sv(NULL);
    glTexCoord4dv(NULL); glTexCoord4fv(NULL); glTexCoord4iv(NULL); glTexCoord4sv(NULL);
    glEdgeFlagv(NULL);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, NULL);
    glMaterialiv(GL_FRONT, GL_DIFFUSE, NULL);
    glVertex2f(0.5f, -0.5f);
    glVertex2f(0.0f, 0.5f);
    glEnd();
    null_ok(__LINE__, "vertex attributes given NULL");
    /* The triangle is the three real vertices, in the current (yellow) color. */
    glReadPixels(32, 28, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 255 && px[1] == 255 && px[2] == 0);
    glGetFloatv(GL_CURRENT_COLOR, f);
    CHECK_FLOAT(f[0], 1.0);
    CHECK_FLOAT(f[2], 0.0);
    glGetFloatv(GL_CURRENT_NORMAL, f);
    CHECK_FLOAT(f[2], 1.0);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, f);
    CHECK_FLOAT(f[0], 0.5);
    CHECK_INT(geti(GL_EDGE_FLAG), GL_TRUE);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    CHECK_FLOAT(f[0], 0.8); /* the initial diffuse material */
    EXPECT_ERR(GL_NO_ERROR);

    /* glVertex*v(NULL) outside glBegin/glEnd. */
    NULL_OK(glVertex3fv(NULL));
    NULL_OK(glColor4fv(NULL));
}

static void rects(void)
{
    static const float a[2] = {-1, -1};
    static const double ad[2] = {-1, -1};
    static const GLint ai[2] = {-1, -1};
    static const GLshort as[2] = {-1, -1};
    unsigned char px[4] = {9, 9, 9, 9};
    glClear(GL_COLOR_BUFFER_BIT);
    NULL_OK(glRectfv(NULL, a));
    NULL_OK(glRectfv(a, NULL));
    NULL_OK(glRectfv(NULL, NULL));
    NULL_OK(glRectdv(NULL, ad));
    NULL_OK(glRectdv(ad, NULL));
    NULL_OK(glRectiv(NULL, ai));
    NULL_OK(glRectiv(ai, NULL));
    NULL_OK(glRectsv(NULL, as));
    NULL_OK(glRectsv(as, NULL));
    glReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[1] == 0 && px[2] == 0);
}

static void matrices(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(k_marker);
    NULL_OK(glLoadMatrixf(NULL));
    NULL_OK(glLoadMatrixd(NULL));
    NULL_OK(glMultMatrixf(NULL));
    NULL_OK(glMultMatrixd(NULL));
    CHECK_MATRIX(GL_MODELVIEW_MATRIX, k_marker);
    glLoadIdentity();
}

static void lighting(void)
{
    float f[4];
    static const float diffuse[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    glLightfv(GL_LIGHT3, GL_DIFFUSE, diffuse);
    glLightf(GL_LIGHT3, GL_SPOT_CUTOFF, 30.0f);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 9.0f);
    EXPECT_ERR(GL_NO_ERROR);
    NULL_OK(glLightfv(GL_LIGHT3, GL_DIFFUSE, NULL));
    NULL_OK(glLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, NULL));
    NULL_OK(glLightiv(GL_LIGHT3, GL_POSITION, NULL));
    NULL_OK(glLightiv(GL_LIGHT3, GL_SPOT_CUTOFF, NULL));
    NULL_OK(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, NULL));
    NULL_OK(glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE, NULL));
    NULL_OK(glLightModeliv(GL_LIGHT_MODEL_LOCAL_VIEWER, NULL));
    NULL_OK(glMaterialfv(GL_BACK, GL_SHININESS, NULL));
    NULL_OK(glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, NULL));
    NULL_OK(glMaterialiv(GL_BACK, GL_SHININESS, NULL));
    glGetLightfv(GL_LIGHT3, GL_DIFFUSE, f);
    CHECK_FV(f, diffuse, 4);
    glGetLightfv(GL_LIGHT3, GL_SPOT_CUTOFF, f);
    CHECK_FLOAT(f[0], 30.0);
    CHECK_INT(geti(GL_LIGHT_MODEL_TWO_SIDE), GL_TRUE);
    CHECK_INT(geti(GL_LIGHT_MODEL_LOCAL_VIEWER), GL_FALSE);
    glGetMaterialfv(GL_BACK, GL_SHININESS, f);
    CHECK_FLOAT(f[0], 9.0);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);

    /* Queries into NULL. */
    NULL_OK(glGetLightfv(GL_LIGHT3, GL_DIFFUSE, NULL));
    NULL_OK(glGetLightiv(GL_LIGHT3, GL_POSITION, NULL));
    NULL_OK(glGetMaterialfv(GL_FRONT, GL_AMBIENT, NULL));
    NULL_OK(glGetMaterialiv(GL_BACK, GL_SHININESS, NULL));
    /* NULL with a bad enum: the enum error. */
    glGetLightfv(0xDEAD, GL_DIFFUSE, NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
}

static void queries_and_pixels(void)
{
    NULL_OK(glGetBooleanv(GL_DEPTH_TEST, NULL));
    NULL_OK(glGetIntegerv(GL_VIEWPORT, NULL));
    NULL_OK(glGetFloatv(GL_MODELVIEW_MATRIX, NULL));
    NULL_OK(glGetDoublev(GL_PROJECTION_MATRIX, NULL));
    glGetFloatv(0xDEAD, NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
    NULL_OK(glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    NULL_OK(glReadPixels(0, 0, 64, 64, GL_DEPTH_COMPONENT, GL_FLOAT, NULL));
    NULL_OK(glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    glReadPixels(0, 0, 4, 4, 0xDEAD, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadPixels(0, 0, -4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    EXPECT_ERR(GL_INVALID_VALUE);
    NULL_OK(glPolygonStipple(NULL));
    NULL_OK(glGetPolygonStipple(NULL));
    NULL_OK(glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, NULL));
    NULL_OK(glPointParameteriv(GL_POINT_SIZE_MIN, NULL));
    glPointParameterfv(0xDEAD, NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
    {
        GLfloat pos[4];
        glRasterPos2i(3, 4);
        NULL_OK(glRasterPos2fv(NULL));
        NULL_OK(glRasterPos3dv(NULL));
        NULL_OK(glRasterPos4sv(NULL));
        NULL_OK(glWindowPos2iv(NULL));
        NULL_OK(glWindowPos3fv(NULL));
        /* A NULL bitmap is allowed: it only moves the raster position. */
        glBitmap(8, 8, 0, 0, 5, 0, NULL);
        EXPECT_ERR(GL_NO_ERROR);
        glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
        CHECK(pos[0] != 3.0f);
        NULL_OK(glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
        NULL_OK(glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
        NULL_OK(glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, NULL));
        NULL_OK(glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 2, NULL));
        NULL_OK(glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 1, NULL));
        NULL_OK(glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, NULL));
        NULL_OK(glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_G, NULL));
        NULL_OK(glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, NULL));
        CHECK_INT(geti(GL_PIXEL_MAP_R_TO_R_SIZE), 1);
    }
}

static void glu(void)
{
    double model[16], proj[16], x = -1, y = -1, z = -1;
    GLint view[4] = {0, 0, 64, 64};
    int i;
    for (i = 0; i < 16; i++) model[i] = proj[i] = (i % 5 == 0) ? 1.0 : 0.0;

    CHECK(gluProject(0, 0, 0, model, proj, view, &x, &y, &z) == GL_TRUE);
    CHECK_FLOAT(x, 32.0);
    CHECK_FLOAT(y, 32.0);
    CHECK_FLOAT(z, 0.5);
    /* NULL outputs: the others are still written. */
    x = y = z = -1;
    CHECK(gluProject(1, 1, 1, model, proj, view, NULL, &y, NULL) == GL_TRUE);
    CHECK_FLOAT(y, 64.0);
    CHECK(gluProject(1, 1, 1, model, proj, view, NULL, NULL, NULL) == GL_TRUE);
    CHECK(gluUnProject(32, 32, 0.5, model, proj, view, NULL, NULL, &z) == GL_TRUE);
    CHECK_FLOAT(z, 0.0);
    /* NULL inputs: GL_FALSE, outputs untouched. */
    x = y = z = -1;
    CHECK(gluProject(0, 0, 0, NULL, proj, view, &x, &y, &z) == GL_FALSE);
    CHECK(gluProject(0, 0, 0, model, NULL, view, &x, &y, &z) == GL_FALSE);
    CHECK(gluProject(0, 0, 0, model, proj, NULL, &x, &y, &z) == GL_FALSE);
    CHECK(gluUnProject(0, 0, 0, NULL, proj, view, &x, &y, &z) == GL_FALSE);
    CHECK(gluUnProject(0, 0, 0, model, NULL, view, &x, &y, &z) == GL_FALSE);
    CHECK(gluUnProject(0, 0, 0, model, proj, NULL, &x, &y, &z) == GL_FALSE);
    CHECK(gluUnProject(0, 0, 0, NULL, NULL, NULL, NULL, NULL, NULL) == GL_FALSE);
    CHECK_FLOAT(x, -1.0);
    CHECK_FLOAT(z, -1.0);
    /* Degenerate inputs: GL_FALSE. */
    for (i = 0; i < 16; i++) proj[i] = 0.0;
    CHECK(gluProject(0, 0, 0, model, proj, view, &x, &y, &z) == GL_FALSE);
    CHECK(gluUnProject(0, 0, 0, model, proj, view, &x, &y, &z) == GL_FALSE);
    CHECK_FLOAT(x, -1.0);
    /* Unknown names: NULL strings. */
    CHECK(gluErrorString(0xDEAD) == NULL);
    CHECK(gluGetString(0xDEAD) == NULL);
    CHECK(gluErrorString(GL_INVALID_ENUM) != NULL);
    CHECK(gluGetString(GLU_VERSION) != NULL);
    EXPECT_ERR(GL_NO_ERROR);
}

static void glut(void)
{
    int id;
    CHECK(glutGetWindow() == 1);
    glutInitWindowSize(32, 16);
    id = glutCreateWindow(NULL);
    CHECK(id == 2);
    CHECK(glutGetWindow() == 2);
    CHECK_INT(glutGet(GLUT_WINDOW_WIDTH), 32);
    CHECK_INT(glutGet(GLUT_WINDOW_HEIGHT), 16);
    /* The new window's context is current and works. */
    EXPECT_ERR(GL_NO_ERROR);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_ERR(GL_NO_ERROR);
    /* Callbacks may be removed with NULL (except the display callback). */
    glutReshapeFunc(NULL);
    glutKeyboardFunc(NULL);
    glutSpecialFunc(NULL);
    glutMouseFunc(NULL);
    glutMotionFunc(NULL);
    glutPassiveMotionFunc(NULL);
    glutIdleFunc(NULL);
    CHECK(1);
}

int main(int argc, char **argv)
{
    open_window(argc, argv, 64, 64);
    EXPECT_ERR(GL_NO_ERROR);
    vertex_attribs();
    rects();
    matrices();
    lighting();
    queries_and_pixels();
    glu();
    glut();
    return finish();
}
