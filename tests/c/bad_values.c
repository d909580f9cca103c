/*
 * bad_values.c -- numeric arguments out of range: GL_INVALID_VALUE with the call ignored
 * (GL 1.5 section 2.5), and the matrix stacks' GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW with
 * the stack and its top matrix unchanged. Values the spec clamps rather than rejects
 * (glDepthRange, glClearColor, glClearDepth, viewport sizes) are clamped with no error.
 */
/* glPointParameter* is GL 1.4: declared by glext.h with GL_GLEXT_PROTOTYPES (Mesa headers). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

static void check_viewport_scissor(void)
{
    GLint v[4];
    glViewport(1, 2, 30, 40);
    EXPECT_ERR(GL_NO_ERROR);
    glViewport(0, 0, -1, 10);
    EXPECT_ERR(GL_INVALID_VALUE);
    glViewport(0, 0, 10, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glViewport(5, 5, -2147483647 - 1, -5);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK_INT(v[0], 1);
    CHECK_INT(v[1], 2);
    CHECK_INT(v[2], 30);
    CHECK_INT(v[3], 40);

    glScissor(3, 4, 20, 10);
    EXPECT_ERR(GL_NO_ERROR);
    glScissor(0, 0, -1, 1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glScissor(0, 0, 1, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetIntegerv(GL_SCISSOR_BOX, v);
    CHECK_INT(v[0], 3);
    CHECK_INT(v[1], 4);
    CHECK_INT(v[2], 20);
    CHECK_INT(v[3], 10);
    /* A zero size is legal. */
    glScissor(0, 0, 0, 0);
    glViewport(0, 0, 0, 0);
    EXPECT_ERR(GL_NO_ERROR);
    glViewport(0, 0, 64, 64);
    glScissor(0, 0, 64, 64);
}

static void check_read_pixels(void)
{
    unsigned char buf[64];
    int i, untouched = 1;
    memset(buf, 0x5A, sizeof buf);
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    EXPECT_ERR(GL_INVALID_VALUE);
    glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    EXPECT_ERR(GL_INVALID_VALUE);
    glReadPixels(0, 0, -2147483647 - 1, -1, GL_RGB, GL_FLOAT, buf);
    EXPECT_ERR(GL_INVALID_VALUE);
    for (i = 0; i < (int)sizeof buf; i++) untouched &= buf[i] == 0x5A;
    CHECK(untouched);
    glReadPixels(0, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_pixel_path(void)
{
    static const GLubyte img[64] = {0};
    GLfloat f[300] = {0};
    GLfloat pos[4];
    glRasterPos2i(3, 4);
    glBitmap(-1, 1, 0, 0, 5, 5, img);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
    CHECK(pos[0] != 8.0f); /* not moved */
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    EXPECT_ERR(GL_INVALID_VALUE);
    glDrawPixels(1, -1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    EXPECT_ERR(GL_INVALID_VALUE);
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    EXPECT_ERR(GL_INVALID_VALUE);
    /* Map sizes: 1..GL_MAX_PIXEL_MAP_TABLE, powers of two for the maps looked up by index. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 0, f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, geti(GL_MAX_PIXEL_MAP_TABLE) + 1, f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -1, f);
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_INT(geti(GL_PIXEL_MAP_I_TO_R_SIZE), 1);
    CHECK_INT(geti(GL_PIXEL_MAP_R_TO_R_SIZE), 1);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, f);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(GL_PIXEL_MAP_R_TO_R_SIZE), 3);
    f[0] = 1.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, f);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_point_line(void)
{
    glPointSize(3.0f);
    glLineWidth(2.0f);
    EXPECT_ERR(GL_NO_ERROR);
    glPointSize(0.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPointSize(-1.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPointSize(NAN);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPointSize(-INFINITY);
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_FLOAT(getf(GL_POINT_SIZE), 3.0f);
    glLineWidth(-1.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLineWidth(0.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLineWidth(NAN);
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_FLOAT(getf(GL_LINE_WIDTH), 2.0f);
    glPointSize(1.0f);
    glLineWidth(1.0f);
    EXPECT_ERR(GL_NO_ERROR);
}

/* Stipples and point parameters (GL 1.5 sections 3.3, 3.4.2, 3.5.2). */
static void check_stipple_point_parameters(void)
{
    GLfloat v[3] = {-1.0f, -1.0f, -1.0f};
    GLubyte mask[128];
    int i;
    /* The stipple repeat factor is clamped to [1, 256]. */
    glLineStipple(0, 0x00FF);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(GL_LINE_STIPPLE_REPEAT), 1);
    glLineStipple(1000, 0xF0F0);
    CHECK_INT(geti(GL_LINE_STIPPLE_REPEAT), 256);
    CHECK_INT(geti(GL_LINE_STIPPLE_PATTERN), 0xF0F0);
    glLineStipple(1, 0xFFFF);
    /* Negative sizes and thresholds: GL_INVALID_VALUE, nothing changes. */
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 20.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 3.0f);
    EXPECT_ERR(GL_NO_ERROR);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPointParameteri(GL_POINT_SIZE_MAX, -5);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPointParameterfv(GL_POINT_FADE_THRESHOLD_SIZE, v);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPointParameterf(GL_POINT_SIZE_MIN, NAN);
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_FLOAT(getf(GL_POINT_SIZE_MIN), 2.0f);
    CHECK_FLOAT(getf(GL_POINT_SIZE_MAX), 20.0f);
    CHECK_FLOAT(getf(GL_POINT_FADE_THRESHOLD_SIZE), 3.0f);
    /* Any attenuation is accepted. */
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, v);
    EXPECT_ERR(GL_NO_ERROR);
    {
        GLfloat got[3] = {0, 0, 0};
        glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, got);
        CHECK_FV(got, v, 3);
    }
    v[0] = 1.0f;
    v[1] = v[2] = 0.0f;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, v);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 64.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1.0f);
    EXPECT_ERR(GL_NO_ERROR);
    /* The polygon stipple reads and writes 32 rows of 4 bytes by default. */
    for (i = 0; i < 128; i++)
        mask[i] = (GLubyte)(i * 37);
    glPolygonStipple(mask);
    for (i = 0; i < 128; i++)
        mask[i] = 0;
    glGetPolygonStipple(mask);
    EXPECT_ERR(GL_NO_ERROR);
    for (i = 0; i < 128; i++)
        if (mask[i] != (GLubyte)(i * 37))
            break;
    CHECK_INT(i, 128);
    for (i = 0; i < 128; i++)
        mask[i] = 0xFF;
    glPolygonStipple(mask);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_light_values(void)
{
    float got[4];
    float bad;
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 45.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 10.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 2.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.25f);
    EXPECT_ERR(GL_NO_ERROR);

    /* Spot cutoff: [0, 90] or 180. */
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 91.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 179.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 181.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 91);
    EXPECT_ERR(GL_INVALID_VALUE);
    bad = 90.5f;
    glLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, &bad);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, NAN);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, got);
    CHECK_FLOAT(got[0], 45.0f);

    /* Spot exponent: [0, 128]. */
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 129.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -0.5f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 129);
    EXPECT_ERR(GL_INVALID_VALUE);
    {
        GLint ib = -1;
        glLightiv(GL_LIGHT1, GL_SPOT_EXPONENT, &ib);
        EXPECT_ERR(GL_INVALID_VALUE);
    }
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, INFINITY);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetLightfv(GL_LIGHT1, GL_SPOT_EXPONENT, got);
    CHECK_FLOAT(got[0], 10.0f);

    /* Attenuation: >= 0. */
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, -0.001f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLighti(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, -3);
    EXPECT_ERR(GL_INVALID_VALUE);
    bad = -2.0f;
    glLightfv(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, &bad);
    EXPECT_ERR(GL_INVALID_VALUE);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, NAN);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetLightfv(GL_LIGHT1, GL_CONSTANT_ATTENUATION, got);
    CHECK_FLOAT(got[0], 2.0f);
    glGetLightfv(GL_LIGHT1, GL_LINEAR_ATTENUATION, got);
    CHECK_FLOAT(got[0], 0.5f);
    glGetLightfv(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, got);
    CHECK_FLOAT(got[0], 0.25f);

    /* The limits themselves are legal. */
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 90.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 0.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 0.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.0f);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_material_values(void)
{
    float got[4];
    float bad = 129.0f;
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 30.0f);
    EXPECT_ERR(GL_NO_ERROR);
    glMaterialf(GL_FRONT, GL_SHININESS, 129.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, -1.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glMateriali(GL_BACK, GL_SHININESS, 200);
    EXPECT_ERR(GL_INVALID_VALUE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, &bad);
    EXPECT_ERR(GL_INVALID_VALUE);
    glMaterialf(GL_FRONT, GL_SHININESS, NAN);
    EXPECT_ERR(GL_INVALID_VALUE);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, got);
    CHECK_FLOAT(got[0], 20.0f);
    glGetMaterialfv(GL_BACK, GL_SHININESS, got);
    CHECK_FLOAT(got[0], 30.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128.0f);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_frustum_ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(k_marker);
    EXPECT_ERR(GL_NO_ERROR);
    glFrustum(-1, 1, -1, 1, 0, 10); /* near == 0 */
    EXPECT_ERR(GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, -1, 10); /* near < 0 */
    EXPECT_ERR(GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, 1, 0); /* far == 0 */
    EXPECT_ERR(GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, 1, -5); /* far < 0 */
    EXPECT_ERR(GL_INVALID_VALUE);
    glFrustum(1, 1, -1, 1, 1, 10); /* left == right */
    EXPECT_ERR(GL_INVALID_VALUE);
    glFrustum(-1, 1, 2, 2, 1, 10); /* bottom == top */
    EXPECT_ERR(GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, 3, 3); /* near == far */
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_MATRIX(GL_PROJECTION_MATRIX, k_marker);

    glOrtho(2, 2, -1, 1, -1, 1); /* left == right */
    EXPECT_ERR(GL_INVALID_VALUE);
    glOrtho(-1, 1, 0, 0, -1, 1); /* bottom == top */
    EXPECT_ERR(GL_INVALID_VALUE);
    glOrtho(-1, 1, -1, 1, 4, 4); /* near == far */
    EXPECT_ERR(GL_INVALID_VALUE);
    gluOrtho2D(1, 1, 0, 1); /* glOrtho's error */
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_MATRIX(GL_PROJECTION_MATRIX, k_marker);
    /* Legal: near < 0 for glOrtho, left > right. */
    glOrtho(1, -1, -1, 1, -1, 1);
    EXPECT_ERR(GL_NO_ERROR);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
}

static void check_clear(void)
{
    unsigned char px[4] = {0, 0, 0, 0};
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_ERR(GL_NO_ERROR);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(0x1); /* no such buffer bit */
    EXPECT_ERR(GL_INVALID_VALUE);
    glClear(GL_COLOR_BUFFER_BIT | 0x80000000u); /* a good bit with a bad one: no clear */
    EXPECT_ERR(GL_INVALID_VALUE);
    glClear(0xFFFFFFFFu);
    EXPECT_ERR(GL_INVALID_VALUE);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_INT(px[0], 0);
    CHECK_INT(px[1], 255);
    glClear(0); /* nothing to clear: legal */
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_pixel_store(void)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    EXPECT_ERR(GL_NO_ERROR);
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ALIGNMENT, 0);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ALIGNMENT, 16);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ALIGNMENT, -4);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStoref(GL_PACK_ALIGNMENT, 3.0f);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 5);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_SKIP_ROWS, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, -1);
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_INT(geti(GL_PACK_ALIGNMENT), 2);
    CHECK_INT(geti(GL_UNPACK_ALIGNMENT), 8);
    CHECK_INT(geti(GL_PACK_ROW_LENGTH), 0);
    CHECK_INT(geti(GL_PACK_SKIP_ROWS), 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_clamped(void)
{
    float f[4];
    glDepthRange(-1.0, 2.0);
    EXPECT_ERR(GL_NO_ERROR);
    glGetFloatv(GL_DEPTH_RANGE, f);
    CHECK_FLOAT(f[0], 0.0);
    CHECK_FLOAT(f[1], 1.0);
    glDepthRange(0.0, 1.0);
    glClearColor(2.0f, -1.0f, 0.5f, 7.0f);
    EXPECT_ERR(GL_NO_ERROR);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
    CHECK_FLOAT(f[0], 1.0);
    CHECK_FLOAT(f[1], 0.0);
    CHECK_FLOAT(f[2], 0.5);
    CHECK_FLOAT(f[3], 1.0);
    glClearDepth(-3.0);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_FLOAT(getf(GL_DEPTH_CLEAR_VALUE), 0.0);
    glClearDepth(1.0);
    {
        GLint v[4], max[2];
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max);
        glViewport(0, 0, 100000, 100000);
        EXPECT_ERR(GL_NO_ERROR);
        glGetIntegerv(GL_VIEWPORT, v);
        CHECK_INT(v[2], max[0]);
        CHECK_INT(v[3], max[1]);
        glViewport(0, 0, 64, 64);
    }
}

/* Fills a stack to its maximum, overflows it, then empties it and underflows it. */
static void check_stack(GLenum mode, GLenum depth_name, GLenum max_name, GLenum matrix_name,
                        int min_max)
{
    GLint max = geti(max_name);
    int i;
    char what[64];
    snprintf(what, sizeof what, "stack 0x%04X", mode);
    glMatrixMode(mode);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK(max >= min_max);
    CHECK_INT(geti(depth_name), 1);
    for (i = 1; i < max; i++) {
        glPushMatrix();
    }
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(depth_name), max);
    glLoadMatrixf(k_marker);
    glPushMatrix();
    EXPECT_ERR(GL_STACK_OVERFLOW);
    glPushMatrix();
    EXPECT_ERR(GL_STACK_OVERFLOW);
    CHECK_INT(geti(depth_name), max);
    CHECK_MATRIX(matrix_name, k_marker);
    /* Still usable: a pop, a push. */
    glPopMatrix();
    glPushMatrix();
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(depth_name), max);
    for (i = 1; i < max; i++) {
        glPopMatrix();
    }
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(depth_name), 1);
    glLoadMatrixf(k_marker);
    glPopMatrix();
    EXPECT_ERR(GL_STACK_UNDERFLOW);
    glPopMatrix();
    EXPECT_ERR(GL_STACK_UNDERFLOW);
    CHECK_INT(geti(depth_name), 1);
    CHECK_MATRIX(matrix_name, k_marker);
    glLoadIdentity();
    CHECK_MATRIX(matrix_name, k_identity);
    glMatrixMode(GL_MODELVIEW);
    EXPECT_ERR(GL_NO_ERROR);
    (void)what;
}

/* Negative counts for the query name functions: GL_INVALID_VALUE, nothing written. */
static void check_queries(void)
{
    GLuint q[2] = {77, 77};
    glGenQueries(-1, q);
    EXPECT_ERR(GL_INVALID_VALUE);
    CHECK_INT(q[0], 77);
    glGenQueries(2, q);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK(q[0] != 0 && q[1] != 0 && q[0] != q[1]);
    glDeleteQueries(-1, q);
    EXPECT_ERR(GL_INVALID_VALUE);
    glBeginQuery(0x8914 /* GL_SAMPLES_PASSED */, 0); /* id 0 */
    EXPECT_ERR(GL_INVALID_OPERATION);
    glDeleteQueries(2, q);
    EXPECT_ERR(GL_NO_ERROR);
}

int main(int argc, char **argv)
{
    open_window(argc, argv, 64, 64);
    EXPECT_ERR(GL_NO_ERROR);
    check_viewport_scissor();
    check_read_pixels();
    check_pixel_path();
    check_point_line();
    check_stipple_point_parameters();
    check_light_values();
    check_material_values();
    check_frustum_ortho();
    check_clear();
    check_pixel_store();
    check_clamped();
    check_queries();
    /* GL 1.5 table 6.31: at least 32 modelview, 2 projection and 2 texture matrices. */
    check_stack(GL_MODELVIEW, GL_MODELVIEW_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH,
                GL_MODELVIEW_MATRIX, 32);
    check_stack(GL_PROJECTION, GL_PROJECTION_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                GL_PROJECTION_MATRIX, 2);
    check_stack(GL_TEXTURE, GL_TEXTURE_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH,
                GL_TEXTURE_MATRIX, 2);
    EXPECT_ERR(GL_NO_ERROR);
    return finish();
}
