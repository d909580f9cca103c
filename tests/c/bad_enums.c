/*
 * bad_enums.c -- every enum-taking GL function given an enum it does not accept:
 * GL_INVALID_ENUM (GL 1.5 section 2.5), the call ignored, the state as before (read back
 * with glGet). Each state is first set to a non-default value, so "unchanged" cannot be
 * confused with "reset".
 */
/* glPointParameter* is GL 1.4: declared by glext.h with GL_GLEXT_PROTOTYPES (Mesa headers). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#define BAD 0xDEADu /* no GL enum has this value */

/* Every GL 1.5 capability glEnable takes. */
static const GLenum k_caps[] = {
    GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2,
    GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5, GL_COLOR_LOGIC_OP, GL_COLOR_MATERIAL,
    GL_CULL_FACE, GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_INDEX_LOGIC_OP, GL_LIGHT0, GL_LIGHT1,
    GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_LIGHTING,
    GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4,
    GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4,
    GL_NORMALIZE, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE,
    GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_SCISSOR_TEST,
    GL_STENCIL_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP,
    GL_TEXTURE_GEN_Q, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_RESCALE_NORMAL,
    GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE,
};
#define N_CAPS (sizeof k_caps / sizeof k_caps[0])

/* Every capability, read with glIsEnabled and with glGetBooleanv and glGetIntegerv (the
   glGet reference page lists each capability as a pname), which must agree. */
static void snapshot_caps(GLboolean *out, int line)
{
    unsigned i;
    for (i = 0; i < N_CAPS; i++) {
        GLboolean b = 99;
        GLint n = 99;
        char what[96];
        out[i] = glIsEnabled(k_caps[i]);
        glGetBooleanv(k_caps[i], &b);
        glGetIntegerv(k_caps[i], &n);
        snprintf(what, sizeof what, "capability 0x%04X: glIsEnabled %d, glGetBooleanv %d, "
                 "glGetIntegerv %d, error 0x%04X", k_caps[i], out[i], b, n, glGetError());
        check_result(b == out[i] && n == out[i] && strstr(what, "error 0x0000") != NULL,
                     line, what);
    }
}

static void check_all_caps(void)
{
    GLboolean before[N_CAPS], after[N_CAPS];
    unsigned i;
    /* Turn every other capability on: a mix to keep. */
    for (i = 0; i < N_CAPS; i += 2) glEnable(k_caps[i]);
    EXPECT_ERR(GL_NO_ERROR);
    snapshot_caps(before, __LINE__);
    for (i = 0; i < N_CAPS; i += 2) CHECK(before[i] == GL_TRUE);
    glEnable(0xDEAD);
    glDisable(0xDEAD);
    glEnable(GL_LIGHT0 + 8);
    glDisable(GL_CLIP_PLANE0 + 6);
    glEnable(GL_VERTEX_ARRAY); /* client state: glEnableClientState's, not glEnable's */
    EXPECT_ERR(GL_INVALID_ENUM);
    snapshot_caps(after, __LINE__);
    CHECK(memcmp(before, after, sizeof before) == 0);
    for (i = 0; i < N_CAPS; i++) glDisable(k_caps[i]);
    glEnable(GL_DITHER); /* the initial state */
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_enable(void)
{
    GLboolean b;
    glEnable(GL_LIGHTING);
    EXPECT_ERR(GL_NO_ERROR);
    glEnable(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glEnable(GL_LIGHT0 + 8); /* GL_MAX_LIGHTS is 8 */
    EXPECT_ERR(GL_INVALID_ENUM);
    glEnable(GL_DEPTH_FUNC); /* an enum, but a state name, not a capability */
    EXPECT_ERR(GL_INVALID_ENUM);
    glEnable(0);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDisable(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDisable(GL_MATRIX_MODE);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDisable(0xFFFFFFFFu);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK(glIsEnabled(GL_LIGHTING) == GL_TRUE);
    CHECK(glIsEnabled(GL_DEPTH_TEST) == GL_FALSE);
    CHECK(glIsEnabled(GL_CULL_FACE) == GL_FALSE);
    EXPECT_ERR(GL_NO_ERROR);
    b = glIsEnabled(BAD);
    CHECK(b == GL_FALSE);
    EXPECT_ERR(GL_INVALID_ENUM);
    b = glIsEnabled(GL_LIGHT0 + 8);
    CHECK(b == GL_FALSE);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDisable(GL_LIGHTING);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_begin(void)
{
    glBegin(GL_POLYGON + 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glBegin(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glBegin(0xFFFFFFFFu);
    EXPECT_ERR(GL_INVALID_ENUM);
    /* The failed glBegin opened nothing: glEnd is an error, queries work. */
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);
    CHECK_INT(geti(GL_MATRIX_MODE), GL_MODELVIEW);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_matrix_mode(void)
{
    glMatrixMode(GL_PROJECTION);
    EXPECT_ERR(GL_NO_ERROR);
    glMatrixMode(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glMatrixMode(GL_COLOR); /* the ARB_imaging color matrix: not supported */
    EXPECT_ERR(GL_INVALID_ENUM);
    glMatrixMode(GL_MODELVIEW_MATRIX);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_MATRIX_MODE), GL_PROJECTION);
    glMatrixMode(GL_MODELVIEW);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_simple_state(void)
{
    glDepthFunc(GL_GEQUAL);
    EXPECT_ERR(GL_NO_ERROR);
    glDepthFunc(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDepthFunc(GL_NEVER - 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDepthFunc(GL_ALWAYS + 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_DEPTH_FUNC), GL_GEQUAL);

    glShadeModel(GL_FLAT);
    glShadeModel(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glShadeModel(GL_FLAT + 2);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_SHADE_MODEL), GL_FLAT);

    glCullFace(GL_FRONT);
    glCullFace(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glCullFace(GL_FRONT_LEFT);
    EXPECT_ERR(GL_INVALID_ENUM);
    glCullFace(GL_CW);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_CULL_FACE_MODE), GL_FRONT);

    glFrontFace(GL_CW);
    glFrontFace(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glFrontFace(GL_FRONT);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_FRONT_FACE), GL_CW);

    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    EXPECT_ERR(GL_NO_ERROR);
    glHint(BAD, GL_NICEST);
    EXPECT_ERR(GL_INVALID_ENUM);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FLAT);
    EXPECT_ERR(GL_INVALID_ENUM);
    glHint(GL_FOG, GL_FASTEST);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_PERSPECTIVE_CORRECTION_HINT), GL_NICEST);
    CHECK_INT(geti(GL_FOG_HINT), GL_DONT_CARE);

    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    EXPECT_ERR(GL_NO_ERROR);
    glPolygonMode(BAD, GL_FILL);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPolygonMode(GL_FRONT, BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPolygonMode(GL_FRONT, GL_LINES);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPolygonMode(GL_LEFT, GL_POINT);
    EXPECT_ERR(GL_INVALID_ENUM);
    {
        GLint pm[2] = {-1, -1};
        glGetIntegerv(GL_POLYGON_MODE, pm);
        CHECK_INT(pm[0], GL_LINE);
        CHECK_INT(pm[1], GL_LINE);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    EXPECT_ERR(GL_NO_ERROR);

    /* Point parameters: an unknown name, and the three-valued attenuation through the
       one-value forms. */
    glPointParameterf(GL_POINT_SIZE_MIN, 1.5f);
    EXPECT_ERR(GL_NO_ERROR);
    glPointParameterf(BAD, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPointParameteri(GL_POINT_SIZE, 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPointParameteri(GL_POINT_DISTANCE_ATTENUATION, 2);
    EXPECT_ERR(GL_INVALID_ENUM);
    {
        GLfloat f[3] = {3.0f, 3.0f, 3.0f};
        GLint n[3] = {3, 3, 3};
        glPointParameterfv(BAD, f);
        EXPECT_ERR(GL_INVALID_ENUM);
        glPointParameteriv(BAD, n);
        EXPECT_ERR(GL_INVALID_ENUM);
        glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, f);
        CHECK_FLOAT(f[0], 1.0f);
        CHECK_FLOAT(f[1], 0.0f);
        CHECK_FLOAT(f[2], 0.0f);
    }
    CHECK_FLOAT(getf(GL_POINT_SIZE_MIN), 1.5f);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_buffers(void)
{
    /* Double-buffered: the initial draw and read buffers are GL_BACK. */
    glDrawBuffer(GL_FRONT);
    glReadBuffer(GL_FRONT);
    EXPECT_ERR(GL_NO_ERROR);
    glDrawBuffer(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawBuffer(GL_CCW);
    EXPECT_ERR(GL_INVALID_ENUM);
    /* Valid names of buffers this window does not have: GL_INVALID_OPERATION. */
    glDrawBuffer(GL_RIGHT);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glDrawBuffer(GL_AUX0);
    EXPECT_ERR(GL_INVALID_OPERATION);
    CHECK_INT(geti(GL_DRAW_BUFFER), GL_FRONT);

    glReadBuffer(BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadBuffer(GL_NONE);
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadBuffer(GL_FRONT_AND_BACK);
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadBuffer(GL_BACK_RIGHT);
    EXPECT_ERR(GL_INVALID_OPERATION);
    CHECK_INT(geti(GL_READ_BUFFER), GL_FRONT);
    glDrawBuffer(GL_BACK);
    glReadBuffer(GL_BACK);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_lights(void)
{
    static const float amb[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    static const float v4[4] = {0.9f, 0.8f, 0.7f, 0.6f};
    static const GLint iv4[4] = {1, 2, 3, 4};
    float got[4];
    int i;

    glLightfv(GL_LIGHT2, GL_AMBIENT, amb);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 7.0f);
    EXPECT_ERR(GL_NO_ERROR);

    /* Bad light. */
    glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightf(GL_LIGHT0 - 1, GL_SPOT_EXPONENT, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightf(BAD, GL_SPOT_EXPONENT, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLighti(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightfv(GL_LIGHT0 + 8, GL_AMBIENT, v4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightiv(BAD, GL_AMBIENT, iv4);
    EXPECT_ERR(GL_INVALID_ENUM);

    /* Bad pname. */
    glLightf(GL_LIGHT2, BAD, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightf(GL_LIGHT2, GL_AMBIENT, 1.0f); /* a vector parameter through the scalar call */
    EXPECT_ERR(GL_INVALID_ENUM);
    glLighti(GL_LIGHT2, GL_POSITION, 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightf(GL_LIGHT2, GL_SHININESS, 1.0f); /* a material parameter */
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightfv(GL_LIGHT2, BAD, v4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightfv(GL_LIGHT2, GL_EMISSION, v4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightiv(GL_LIGHT2, BAD, iv4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightiv(GL_LIGHT2, GL_AMBIENT_AND_DIFFUSE, iv4);
    EXPECT_ERR(GL_INVALID_ENUM);

    glGetLightfv(GL_LIGHT2, GL_AMBIENT, got);
    CHECK_FV(got, amb, 4);
    glGetLightfv(GL_LIGHT2, GL_SPOT_EXPONENT, got);
    CHECK_FLOAT(got[0], 7.0f);
    EXPECT_ERR(GL_NO_ERROR);

    /* glGetLight: bad light, bad pname; the output is not written. */
    for (i = 0; i < 4; i++) got[i] = -3.0f;
    glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, got);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetLightfv(GL_LIGHT2, BAD, got);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetLightfv(GL_LIGHT2, GL_SHININESS, got);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_FLOAT(got[0], -3.0f);
    {
        GLint gi[4] = {-3, -3, -3, -3};
        glGetLightiv(BAD, GL_DIFFUSE, gi);
        EXPECT_ERR(GL_INVALID_ENUM);
        glGetLightiv(GL_LIGHT2, BAD, gi);
        EXPECT_ERR(GL_INVALID_ENUM);
        CHECK_INT(gi[0], -3);
    }
}

static void check_light_model(void)
{
    static const float amb[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    static const float v4[4] = {0.9f, 0.9f, 0.9f, 0.9f};
    static const GLint iv4[4] = {1, 1, 1, 1};
    float got[4];

    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    EXPECT_ERR(GL_NO_ERROR);

    glLightModelf(BAD, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightModeli(BAD, 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1.0f); /* a vector through the scalar call */
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightModelfv(BAD, v4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightModeliv(GL_AMBIENT, iv4);
    EXPECT_ERR(GL_INVALID_ENUM);
    /* A bad enum as the value of GL_LIGHT_MODEL_COLOR_CONTROL. */
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 0.0f);
    EXPECT_ERR(GL_INVALID_ENUM);

    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got);
    CHECK_FV(got, amb, 4);
    CHECK_INT(geti(GL_LIGHT_MODEL_TWO_SIDE), GL_TRUE);
    CHECK_INT(geti(GL_LIGHT_MODEL_COLOR_CONTROL), GL_SEPARATE_SPECULAR_COLOR);
    EXPECT_ERR(GL_NO_ERROR);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_material(void)
{
    static const float spec[4] = {0.3f, 0.4f, 0.5f, 1.0f};
    static const float v4[4] = {0.9f, 0.9f, 0.9f, 0.9f};
    static const GLint iv4[4] = {1, 1, 1, 1};
    float got[4];
    int i;

    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 17.0f);
    EXPECT_ERR(GL_NO_ERROR);

    /* Bad face. */
    glMaterialf(BAD, GL_SHININESS, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glMateriali(GL_LEFT, GL_SHININESS, 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glMaterialfv(BAD, GL_SPECULAR, v4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glMaterialiv(GL_FRONT_LEFT, GL_SPECULAR, iv4);
    EXPECT_ERR(GL_INVALID_ENUM);
    /* Bad pname. */
    glMaterialf(GL_FRONT, BAD, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glMaterialf(GL_FRONT, GL_SPECULAR, 1.0f); /* a vector through the scalar call */
    EXPECT_ERR(GL_INVALID_ENUM);
    glMateriali(GL_BACK, GL_SPOT_CUTOFF, 1); /* a light parameter */
    EXPECT_ERR(GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT, BAD, v4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT, GL_POSITION, v4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glMaterialiv(GL_BACK, BAD, iv4);
    EXPECT_ERR(GL_INVALID_ENUM);

    glGetMaterialfv(GL_FRONT, GL_SPECULAR, got);
    CHECK_FV(got, spec, 4);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, got);
    CHECK_FV(got, spec, 4);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, got);
    CHECK_FLOAT(got[0], 17.0f);
    glGetMaterialfv(GL_BACK, GL_SHININESS, got);
    CHECK_FLOAT(got[0], 17.0f);
    EXPECT_ERR(GL_NO_ERROR);

    /* glGetMaterial: bad face (GL_FRONT_AND_BACK is not a query face), bad pname. */
    for (i = 0; i < 4; i++) got[i] = -3.0f;
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, got);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetMaterialfv(BAD, GL_SPECULAR, got);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT, BAD, got);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, got); /* set-only */
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_FLOAT(got[0], -3.0f);
    {
        GLint gi[4] = {-3, -3, -3, -3};
        glGetMaterialiv(GL_FRONT_AND_BACK, GL_SHININESS, gi);
        EXPECT_ERR(GL_INVALID_ENUM);
        glGetMaterialiv(GL_BACK, GL_SPOT_EXPONENT, gi);
        EXPECT_ERR(GL_INVALID_ENUM);
        CHECK_INT(gi[0], -3);
    }

    /* glColorMaterial. */
    glColorMaterial(GL_BACK, GL_SPECULAR);
    EXPECT_ERR(GL_NO_ERROR);
    glColorMaterial(BAD, GL_DIFFUSE);
    EXPECT_ERR(GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, GL_SHININESS);
    EXPECT_ERR(GL_INVALID_ENUM);
    glColorMaterial(GL_FRONT, GL_POSITION);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_COLOR_MATERIAL_FACE), GL_BACK);
    CHECK_INT(geti(GL_COLOR_MATERIAL_PARAMETER), GL_SPECULAR);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_get(void)
{
    GLboolean bv[4] = {7, 7, 7, 7};
    GLint iv[4] = {-7, -7, -7, -7};
    GLfloat fv[4] = {-7, -7, -7, -7};
    GLdouble dv[4] = {-7, -7, -7, -7};
    const GLubyte *s;

    glGetBooleanv(BAD, bv);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetIntegerv(BAD, iv);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetFloatv(BAD, fv);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetDoublev(BAD, dv);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetIntegerv(GL_TRIANGLES, iv); /* 4: an enum, not a state name */
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetFloatv(GL_LIGHT0 + 8, fv);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetDoublev(0xFFFFFFFFu, dv);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK(bv[0] == 7);
    CHECK_INT(iv[0], -7);
    CHECK_FLOAT(fv[0], -7.0);
    CHECK_FLOAT(dv[0], -7.0);

    s = glGetString(BAD);
    CHECK(s == NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
    s = glGetString(GL_VENDOR + 4);
    CHECK(s == NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
    s = glGetString(GL_VENDOR);
    CHECK(s != NULL && strcmp((const char *)s, "softgl") == 0);
    EXPECT_ERR(GL_NO_ERROR);
}

static void check_pixels(void)
{
    unsigned char buf[64];
    int i, untouched;

    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);
    EXPECT_ERR(GL_NO_ERROR);
    glPixelStorei(BAD, 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPixelStoref(BAD, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPixelStorei(GL_PACK_ALIGNMENT + 1, 4);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPixelStorei(GL_ALPHA_BITS, 4);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_PACK_ALIGNMENT), 2);
    CHECK_INT(geti(GL_UNPACK_ROW_LENGTH), 5);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    EXPECT_ERR(GL_NO_ERROR);

    memset(buf, 0xA5, sizeof buf);
    glReadPixels(0, 0, 2, 2, BAD, GL_UNSIGNED_BYTE, buf);
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadPixels(0, 0, 2, 2, GL_TRIANGLES, GL_UNSIGNED_BYTE, buf);
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadPixels(0, 0, 2, 2, GL_RGBA, BAD, buf);
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_DOUBLE, buf); /* not a pixel type */
    EXPECT_ERR(GL_INVALID_ENUM);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_BITMAP, buf); /* bitmap needs an index format */
    EXPECT_ERR(GL_INVALID_ENUM);
    /* A valid format this window cannot read (no stencil buffer): GL_INVALID_OPERATION. */
    glReadPixels(0, 0, 2, 2, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
    EXPECT_ERR(GL_INVALID_OPERATION);
    untouched = 1;
    for (i = 0; i < (int)sizeof buf; i++) untouched &= buf[i] == 0xA5;
    CHECK(untouched);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, buf);
    EXPECT_ERR(GL_NO_ERROR);
}

static void pixel_path(void)
{
    static const GLubyte img[64] = {0};
    GLfloat f[4];
    glPixelTransferf(BAD, 1.0f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPixelTransferi(GL_ZOOM_X, 1);
    EXPECT_ERR(GL_INVALID_ENUM);
    glPixelMapfv(BAD, 1, f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetPixelMapfv(BAD, f);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetPixelMapuiv(GL_RED_SCALE, NULL);
    EXPECT_ERR(GL_INVALID_ENUM);
    glRasterPos2i(1, 1);
    glDrawPixels(1, 1, BAD, GL_UNSIGNED_BYTE, img);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawPixels(1, 1, GL_RGB, BAD, img);
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawPixels(1, 1, GL_RGB, GL_BITMAP, img); /* bitmap needs an index format */
    EXPECT_ERR(GL_INVALID_ENUM);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img); /* 5_6_5 needs RGB */
    EXPECT_ERR(GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 1, 1, BAD);
    EXPECT_ERR(GL_INVALID_ENUM);
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_FLOAT(getf(GL_ZOOM_X), 1.0);
    CHECK_INT(geti(GL_PIXEL_MAP_I_TO_I_SIZE), 1);
}

#ifndef GL_SAMPLES_PASSED
#define GL_SAMPLES_PASSED 0x8914
#endif

/* The stencil test, glAccum and occlusion queries (the window has neither a stencil nor
   an accumulation buffer: their state is still kept and checked). */
static void check_fragment_ops(void)
{
    GLuint q = 0;
    GLint v = -7;
    glStencilFunc(GL_GREATER, 3, 0x3F);
    glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
    EXPECT_ERR(GL_NO_ERROR);
    glStencilFunc(BAD, 5, 0xFF);
    EXPECT_ERR(GL_INVALID_ENUM);
    glStencilFunc(GL_KEEP, 5, 0xFF);
    EXPECT_ERR(GL_INVALID_ENUM);
    glStencilOp(BAD, GL_KEEP, GL_KEEP);
    EXPECT_ERR(GL_INVALID_ENUM);
    glStencilOp(GL_KEEP, GL_LESS, GL_KEEP);
    EXPECT_ERR(GL_INVALID_ENUM);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ADD);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(geti(GL_STENCIL_FUNC), GL_GREATER);
    CHECK_INT(geti(GL_STENCIL_REF), 0); /* clamped to the 0 bits there are */
    CHECK_INT(geti(GL_STENCIL_VALUE_MASK), 0x3F);
    CHECK_INT(geti(GL_STENCIL_FAIL), GL_INCR_WRAP);
    CHECK_INT(geti(GL_STENCIL_PASS_DEPTH_FAIL), GL_DECR_WRAP);
    CHECK_INT(geti(GL_STENCIL_PASS_DEPTH_PASS), GL_INVERT);
    glStencilFunc(GL_ALWAYS, 0, ~0u);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);

    glAccum(BAD, 1.0f); /* the op is checked first */
    EXPECT_ERR(GL_INVALID_ENUM);
    glAccum(GL_LOAD, 1.0f); /* no accumulation buffer */
    EXPECT_ERR(GL_INVALID_OPERATION);

    glGenQueries(1, &q);
    glBeginQuery(BAD, q);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK(!glIsQuery(q));
    glBeginQuery(GL_SAMPLES_PASSED, q);
    EXPECT_ERR(GL_NO_ERROR);
    glEndQuery(GL_TEXTURE_2D);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetQueryiv(GL_SAMPLES_PASSED, BAD, &v);
    EXPECT_ERR(GL_INVALID_ENUM);
    glGetQueryiv(BAD, GL_CURRENT_QUERY, &v);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(v, -7);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    CHECK_INT(v, (GLint)q);
    glEndQuery(GL_SAMPLES_PASSED);
    EXPECT_ERR(GL_NO_ERROR);
    v = -7;
    glGetQueryObjectiv(q, BAD, &v);
    EXPECT_ERR(GL_INVALID_ENUM);
    CHECK_INT(v, -7);
    glGetQueryObjectiv(q, GL_QUERY_RESULT, &v);
    CHECK_INT(v, 0);
    glDeleteQueries(1, &q);
    EXPECT_ERR(GL_NO_ERROR);
}

int main(int argc, char **argv)
{
    open_window(argc, argv, 64, 64);
    EXPECT_ERR(GL_NO_ERROR);
    check_enable();
    check_all_caps();
    check_begin();
    check_matrix_mode();
    check_simple_state();
    check_buffers();
    check_lights();
    check_light_model();
    check_material();
    check_get();
    check_pixels();
    pixel_path();
    check_fragment_ops();
    EXPECT_ERR(GL_NO_ERROR);
    return finish();
}
