/*
 * extreme.c -- legal but extreme numbers: NaN and infinite vertices, attributes and
 * matrices, huge coordinates (1e30), huge viewports, points and lines of enormous size,
 * degenerate GLU and GLUT arguments. The spec leaves the picture undefined for NaN and
 * infinity; softgl must not crash or hang, must raise no error for these legal calls,
 * and must still render correctly afterwards.
 *
 * argv[1] names one section (tests/bad_input.rs runs each in its own process, with a
 * timeout, so a hang is pinned to its section). "display" runs them all inside a GLUT
 * display callback and then draws a red triangle, for the headless capture to write.
 */
#include <limits.h>
#include "check.h"
#include <GL/freeglut.h>

#define W 64
#define H 64

static const float inf = INFINITY;

/* Back to sane state, then a red triangle over the center must come out red. */
static void sane_picture(void)
{
    unsigned char px[4] = {0, 0, 0, 0};
    int i;
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_NORMALIZE);
    glDisable(GL_COLOR_MATERIAL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1);
    glLineWidth(1);
    glViewport(0, 0, W, H);
    glDepthRange(0, 1);
    for (i = 0; i < 3; i++) {
        glMatrixMode(i == 0 ? GL_MODELVIEW : i == 1 ? GL_PROJECTION : GL_TEXTURE);
        glLoadIdentity();
    }
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.8f, -0.8f);
    glVertex2f(0.8f, -0.8f);
    glVertex2f(0.0f, 0.8f);
    glEnd();
    EXPECT_ERR(GL_NO_ERROR);
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 255 && px[1] == 0 && px[2] == 0);
    glReadPixels(1, H - 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(px[0] == 0 && px[1] == 0 && px[2] == 0);
}

static const GLenum k_prims[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP,
                                 GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                                 GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};

/* Every primitive type through vertices mixing `bad` with sane ones, in x, y, z and w. */
static void all_prims_with(float bad)
{
    unsigned p;
    for (p = 0; p < sizeof k_prims / sizeof k_prims[0]; p++) {
        glBegin(k_prims[p]);
        glVertex4f(bad, 0, 0, 1);
        glVertex4f(0.5f, -0.5f, 0, 1);
        glVertex4f(0, bad, 0, 1);
        glVertex4f(-0.5f, 0.5f, bad, 1);
        glVertex4f(0.5f, 0.5f, 0, bad);
        glVertex4f(-0.5f, -0.5f, 0, 1);
        glVertex4f(bad, bad, bad, bad);
        glVertex4f(0.9f, 0.1f, 0, 1);
        glVertex4f(0.1f, 0.9f, 0, 1);
        glVertex4f(bad, -bad, 0, 1);
        glVertex4f(-0.2f, 0.3f, 0, 1);
        glVertex4f(0.3f, -0.2f, 0, 1);
        glEnd();
    }
}

static void section_vertices(void)
{
    static const float bads[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 3.4e38f, 1e-30f, 0.0f};
    unsigned i, pass;
    for (pass = 0; pass < 4; pass++) {
        /* Plain; depth-tested and culled; lit with two-sided lighting; wireframe. */
        glEnable(GL_DEPTH_TEST);
        if (pass == 1) glEnable(GL_CULL_FACE);
        if (pass == 2) {
            glEnable(GL_LIGHTING);
            glEnable(GL_LIGHT0);
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        }
        if (pass == 3) glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glShadeModel(pass % 2 ? GL_FLAT : GL_SMOOTH);
        for (i = 0; i < sizeof bads / sizeof bads[0]; i++) all_prims_with(bads[i]);
        /* w == 0 everywhere: points at infinity. */
        glBegin(GL_TRIANGLES);
        glVertex4f(1, 0, 0, 0);
        glVertex4f(0, 1, 0, 0);
        glVertex4f(0, 0, 1, 0);
        glEnd();
        /* A huge triangle covering everything (clipping must cope). */
        glBegin(GL_TRIANGLES);
        glVertex3f(-1e30f, -1e30f, 0);
        glVertex3f(1e30f, -1e30f, 0);
        glVertex3f(0, 1e30f, 0);
        glEnd();
        glRectf(-1e30f, -1e30f, 1e30f, 1e30f);
        glRectf(NAN, 0, 1, inf);
        glRectd(-1e300, -1e300, 1e300, 1e300);
        glRecti(INT_MIN, INT_MIN, INT_MAX, INT_MAX);
        glVertex2d(1e300, 1e300); /* outside glBegin/glEnd: ignored */
        EXPECT_ERR(GL_NO_ERROR);
        glDisable(GL_CULL_FACE);
        glDisable(GL_LIGHTING);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    /* Many vertices in one primitive (past any batch size). */
    {
        int k;
        glBegin(GL_TRIANGLE_STRIP);
        for (k = 0; k < 100000; k++) glVertex2f((k % 2) ? NAN : 0.5f, (float)k * 1e-5f);
        glEnd();
        glBegin(GL_POLYGON);
        for (k = 0; k < 20000; k++) glVertex2f(cosf(k * 0.001f), sinf(k * 0.001f));
        glEnd();
        EXPECT_ERR(GL_NO_ERROR);
    }
}

static void draw_scene(void)
{
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0, 0.5f, -2);
    glEnd();
    glBegin(GL_LINES);
    glVertex3f(-1, 0, -3);
    glVertex3f(1, 0, -3);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(0, 0, -1);
    glEnd();
    glutSolidSphere(0.5, 8, 6);
}

static void section_matrices(void)
{
    float m[16];
    double md[16];
    static const float vals[] = {NAN, INFINITY, -INFINITY, 1e30f, 0.0f};
    unsigned v;
    int i;

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    for (v = 0; v < sizeof vals / sizeof vals[0]; v++) {
        for (i = 0; i < 16; i++) m[i] = vals[v];
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(m);
        draw_scene();
        glLoadIdentity();
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(m);
        draw_scene();
        glLoadIdentity();
        /* One bad entry in an otherwise sane matrix. */
        for (i = 0; i < 16; i++) m[i] = k_identity[i];
        m[15] = vals[v];
        glLoadMatrixf(m);
        draw_scene();
        m[15] = 1;
        m[3] = vals[v];
        glLoadMatrixf(m);
        draw_scene();
        glLoadIdentity();
        glMatrixMode(GL_MODELVIEW);
        m[3] = 0;
        m[12] = vals[v];
        glMultMatrixf(m);
        draw_scene();
        glLoadIdentity();
    }
    EXPECT_ERR(GL_NO_ERROR);
    /* Doubles beyond float range. */
    for (i = 0; i < 16; i++) md[i] = (i % 5 == 0) ? 1e300 : -1e300;
    glLoadMatrixd(md);
    glMultMatrixd(md);
    draw_scene();
    glLoadIdentity();
    /* Transforms with extreme arguments. */
    glScalef(0, 0, 0);
    draw_scene();
    glLoadIdentity();
    glScaled(1e300, -1e300, 1e-300);
    draw_scene();
    glLoadIdentity();
    glRotatef(NAN, 1, 0, 0);
    draw_scene();
    glLoadIdentity();
    glRotatef(inf, 0, 1, 0);
    glRotatef(1e30f, 0, 0, 1);
    glRotatef(45, NAN, 0, 0);
    glRotatef(45, inf, inf, 0);
    glRotated(45, 1e300, 1e300, 1e300);
    glRotatef(45, 1e-30f, 0, 0);
    draw_scene();
    glLoadIdentity();
    glTranslatef(inf, -inf, NAN);
    draw_scene();
    glLoadIdentity();
    glTranslated(1e300, 0, 0);
    draw_scene();
    glLoadIdentity();
    EXPECT_ERR(GL_NO_ERROR);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1e-300, 1e-300, -1e-300, 1e-300, 1e-300, 1e300);
    draw_scene();
    glLoadIdentity();
    glFrustum(-1e30, 1e30, -1, 1, 1e-30, 1e30);
    draw_scene();
    glLoadIdentity();
    glOrtho(-1e-300, 1e-300, -1, 1, -1e300, 1e300);
    draw_scene();
    glLoadIdentity();
    glFrustum(NAN, 1, -1, 1, 1, 10);
    glOrtho(-1, inf, -1, 1, -1, 1);
    draw_scene();
    glLoadIdentity();
    DRAIN(); /* NaN and infinite frusta: the spec says nothing; either is fine */
    gluPerspective(0, 1, 1, 10);     /* degenerate: GLU ignores it */
    gluPerspective(180, 1, 1, 10);
    gluPerspective(60, 0, 1, 10);
    gluPerspective(60, 1, 0, 10);
    gluPerspective(60, 1, 5, 5);
    gluPerspective(NAN, NAN, NAN, NAN);
    gluPerspective(1e-300, 1e300, 1e-300, 1e300);
    draw_scene();
    glLoadIdentity();
    gluOrtho2D(-1e300, 1e300, -1e-300, 1e-300);
    draw_scene();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0, 0, 0, 0, 0, 0, 0, 1, 0); /* eye == center */
    draw_scene();
    glLoadIdentity();
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 1); /* up along the view direction */
    draw_scene();
    glLoadIdentity();
    gluLookAt(NAN, 0, 5, 0, inf, 0, 0, 1, 0);
    draw_scene();
    glLoadIdentity();
    gluLookAt(1e300, 1e300, 1e300, -1e300, 0, 0, 0, 1e-300, 0);
    draw_scene();
    glLoadIdentity();
    DRAIN();
    /* Texture matrix too (texture coordinates are transformed even if unused). */
    glMatrixMode(GL_TEXTURE);
    for (i = 0; i < 16; i++) m[i] = NAN;
    glLoadMatrixf(m);
    glTexCoord4f(inf, NAN, 1e30f, 0);
    draw_scene();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    /* Matrices read back with NaN in them: no crash, the NaN comes back. */
    for (i = 0; i < 16; i++) m[i] = NAN;
    glLoadMatrixf(m);
    {
        GLint iv[16];
        GLboolean bv[16];
        GLdouble dv[16];
        glGetIntegerv(GL_MODELVIEW_MATRIX, iv);
        glGetBooleanv(GL_MODELVIEW_MATRIX, bv);
        glGetDoublev(GL_MODELVIEW_MATRIX, dv);
        CHECK(isnan(dv[0]));
        for (i = 0; i < 16; i++) m[i] = (i % 2) ? inf : -inf;
        glLoadMatrixf(m);
        glGetIntegerv(GL_MODELVIEW_MATRIX, iv);
        CHECK(iv[0] == INT_MIN && iv[1] == INT_MAX);
    }
    glLoadIdentity();
    EXPECT_ERR(GL_NO_ERROR);
}

static void section_viewport(void)
{
    GLint v[4];
    glViewport(0, 0, 100000, 100000);
    EXPECT_ERR(GL_NO_ERROR);
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK(v[2] > 0 && v[2] <= 100000);
    draw_scene();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(INT_MIN, INT_MIN, INT_MAX, INT_MAX);
    draw_scene();
    glViewport(INT_MAX, INT_MAX, INT_MAX, INT_MAX);
    draw_scene();
    glViewport(INT_MAX - 10, -10, 100000, 100000);
    draw_scene();
    glViewport(-50000, -50000, 100000, 100000);
    draw_scene();
    glViewport(0, 0, 0, 0);
    draw_scene();
    glViewport(10, 10, 1, 1);
    draw_scene();
    EXPECT_ERR(GL_NO_ERROR);
    glEnable(GL_SCISSOR_TEST);
    glScissor(INT_MIN, INT_MIN, INT_MAX, INT_MAX);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_scene();
    glScissor(INT_MAX, INT_MAX, INT_MAX, INT_MAX);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_scene();
    glScissor(-10, -10, 100000, 100000);
    glClear(GL_COLOR_BUFFER_BIT);
    draw_scene();
    glDisable(GL_SCISSOR_TEST);
    glDepthRange(NAN, inf);
    draw_scene();
    glDepthRange(1, 0);
    draw_scene();
    EXPECT_ERR(GL_NO_ERROR);
    /* Reads far outside the window leave the destination alone. */
    {
        unsigned char px[16];
        memset(px, 7, sizeof px);
        glReadPixels(INT_MAX, INT_MAX, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glReadPixels(INT_MIN, INT_MIN, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glReadPixels(INT_MAX - 1, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 7 && px[15] == 7);
        EXPECT_ERR(GL_NO_ERROR);
    }
}

static void section_wide(void)
{
    static const float sizes[] = {64.0f, 1000.0f, 1e30f, INFINITY, 1e-30f};
    unsigned i;
    for (i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
        glPointSize(sizes[i]);
        glLineWidth(sizes[i]);
        EXPECT_ERR(GL_NO_ERROR);
        glBegin(GL_POINTS);
        glVertex2f(0, 0);
        glVertex2f(1e30f, 0);
        glVertex2f(NAN, 0);
        glEnd();
        glBegin(GL_LINES);
        glVertex2f(-1, -1);
        glVertex2f(1, 1);
        glVertex2f(-1e30f, 0);
        glVertex2f(1e30f, 0.1f);
        glVertex2f(NAN, 0);
        glVertex2f(0, 0);
        glEnd();
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glutWireCube(1.5);
        EXPECT_ERR(GL_NO_ERROR);
    }
}

static void section_attributes(void)
{
    static const float nan4[4] = {NAN, NAN, NAN, NAN};
    static const float inf4[4] = {INFINITY, -INFINITY, INFINITY, 1};
    static const float huge4[4] = {1e30f, 1e30f, 1e30f, 1e30f};
    static const float zero3[4] = {0, 0, 0, 0};
    static const float local[4] = {0, 0, 1, 1};
    int pass;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    for (pass = 0; pass < 4; pass++) {
        const float *bad = pass == 0 ? nan4 : pass == 1 ? inf4 : pass == 2 ? huge4 : zero3;
        if (pass == 1) glEnable(GL_NORMALIZE);
        if (pass == 2) glEnable(GL_COLOR_MATERIAL);
        glLightfv(GL_LIGHT0, GL_POSITION, bad);
        glLightfv(GL_LIGHT0, GL_AMBIENT, bad);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, bad);
        glLightfv(GL_LIGHT0, GL_SPECULAR, bad);
        glLightfv(GL_LIGHT1, GL_POSITION, local);
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, bad);
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30);
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128);
        glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0);
        glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, pass == 2 ? 1e30f : 0);
        glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, pass == 1 ? INFINITY : 0);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, bad);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, bad);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, bad);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128);
        EXPECT_ERR(GL_NO_ERROR);
        glColor4fv(bad);
        glNormal3fv(bad);
        glTexCoord4fv(bad);
        draw_scene();
        glBegin(GL_TRIANGLES);
        glColor4f(NAN, inf, -inf, 1e30f);
        glNormal3f(0, 0, 0);
        glVertex2f(-0.5f, -0.5f);
        glColor4d(1e300, -1e300, 0, 1);
        glNormal3f(NAN, 1, 0);
        glVertex2f(0.5f, -0.5f);
        glColor4i(INT_MIN, INT_MAX, 0, -1);
        glNormal3d(1e300, 1e300, 1e300);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, bad);
        glVertex2f(0, 0.5f);
        glEnd();
        EXPECT_ERR(GL_NO_ERROR);
    }
    glClearColor(NAN, inf, -inf, 1e30f);
    glClearDepth(NAN);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    EXPECT_ERR(GL_NO_ERROR);
    /* Queries of NaN and infinite state convert without trouble. */
    {
        GLint iv[4];
        glColor4f(NAN, inf, -inf, 0);
        glGetIntegerv(GL_CURRENT_COLOR, iv);
        glLightfv(GL_LIGHT0, GL_AMBIENT, inf4);
        glGetLightiv(GL_LIGHT0, GL_AMBIENT, iv);
        glLightfv(GL_LIGHT0, GL_POSITION, nan4);
        glGetLightiv(GL_LIGHT0, GL_POSITION, iv);
        glMaterialfv(GL_FRONT, GL_SPECULAR, huge4);
        glGetMaterialiv(GL_FRONT, GL_SPECULAR, iv);
        EXPECT_ERR(GL_NO_ERROR);
    }
    /* Restore the lights so the sane picture (unlit) is unaffected anyway. */
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHT1);
    glDisable(GL_COLOR_MATERIAL);
}

static void section_shapes(void)
{
    static const double radii[] = {NAN, INFINITY, -INFINITY, 1e30, -1, 0, 1e-30};
    static const int counts[] = {INT_MIN, -1, 0, 1, 2, 3, 100000, INT_MAX};
    unsigned r, a, b;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    for (r = 0; r < sizeof radii / sizeof radii[0]; r++) {
        glutSolidCube(radii[r]);
        glutWireCube(radii[r]);
        glutSolidSphere(radii[r], 8, 8);
        glutWireSphere(radii[r], 8, 8);
        glutSolidCone(radii[r], radii[r], 8, 8);
        glutWireCone(1, radii[r], 8, 8);
        glutSolidTorus(radii[r], 1, 8, 8);
        glutWireTorus(0.5, radii[r], 8, 8);
        glutSolidCylinder(radii[r], radii[r], 8, 8);
        glutWireCylinder(1, radii[r], 8, 8);
        glutSolidTeapot(radii[r]);
        glutWireTeapot(radii[r]);
        glutSolidTeacup(radii[r]);
        glutWireTeacup(radii[r]);
        glutSolidTeaspoon(radii[r]);
        glutWireTeaspoon(radii[r]);
        {
            double offset[3];
            offset[0] = radii[r]; offset[1] = 0; offset[2] = -radii[r];
            glutSolidSierpinskiSponge(2, offset, radii[r]);
            glutWireSierpinskiSponge(2, offset, 1);
        }
    }
    {
        /* Levels freeglut draws nothing for (negative, its 4^16 wrapping to 0), past the
           deepest softgl draws (8), and a NULL offset (freeglut crashes). */
        static const int levels[] = {INT_MIN, -1, 0, 1, 9, 16, INT_MAX};
        double offset[3] = {0, 0, 0};
        for (a = 0; a < sizeof levels / sizeof levels[0]; a++) {
            glutSolidSierpinskiSponge(levels[a], offset, 0.5);
            glutWireSierpinskiSponge(levels[a], levels[a] == 1 ? NULL : offset, 0.5);
        }
        glutSolidSierpinskiSponge(3, NULL, 1);
    }
    glutSolidTetrahedron(); glutWireTetrahedron();
    glutSolidOctahedron(); glutWireOctahedron();
    glutSolidDodecahedron(); glutWireDodecahedron();
    glutSolidIcosahedron(); glutWireIcosahedron();
    glutSolidRhombicDodecahedron(); glutWireRhombicDodecahedron();
    for (a = 0; a < sizeof counts / sizeof counts[0]; a++) {
        for (b = 0; b < sizeof counts / sizeof counts[0]; b++) {
            glutSolidSphere(0.5, counts[a], counts[b]);
            glutWireSphere(0.5, counts[a], counts[b]);
            glutSolidCone(0.5, 1, counts[a], counts[b]);
            glutWireCone(0.5, 1, counts[a], counts[b]);
            glutSolidTorus(0.2, 0.5, counts[a], counts[b]);
            glutWireTorus(0.2, 0.5, counts[a], counts[b]);
            /* The cylinder's meshes are the cone's (100000 slices make a million
               vertices): its counts without the huge-but-drawn ones keep this short. */
            if (counts[a] != 100000 && counts[b] != 100000) {
                glutSolidCylinder(0.5, 1, counts[a], counts[b]);
                glutWireCylinder(0.5, 1, counts[a], counts[b]);
            }
        }
    }
    EXPECT_ERR(GL_NO_ERROR);
    /* GLUT shapes between glBegin and glEnd: their glBegin is the error. */
    glBegin(GL_TRIANGLES);
    glutSolidSphere(1, 8, 8);
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);
    glDisable(GL_LIGHT0);
}

static void section_glu(void)
{
    double model[16], proj[16], x = 0, y = 0, z = 0;
    GLint view[4] = {0, 0, W, H};
    int i;
    for (i = 0; i < 16; i++) model[i] = proj[i] = (i % 5 == 0) ? 1.0 : 0.0;
    gluProject(NAN, inf, -inf, model, proj, view, &x, &y, &z);
    gluUnProject(NAN, inf, 1e300, model, proj, view, &x, &y, &z);
    view[2] = view[3] = 0;
    gluProject(1, 1, 1, model, proj, view, &x, &y, &z);
    /* As SGI's GLU: a zero viewport is not refused; it divides by 0 (x is NaN). */
    CHECK(gluUnProject(1, 1, 1, model, proj, view, &x, &y, &z) == GL_TRUE && isnan(x));
    view[2] = INT_MAX;
    view[3] = INT_MIN;
    gluProject(1, 1, 1, model, proj, view, &x, &y, &z);
    gluUnProject(1, 1, 1, model, proj, view, &x, &y, &z);
    for (i = 0; i < 16; i++) model[i] = NAN;
    gluProject(1, 1, 1, model, proj, view, &x, &y, &z);
    gluUnProject(1, 1, 1, model, proj, view, &x, &y, &z);
    for (i = 0; i < 16; i++) model[i] = 1e300;
    gluProject(1, 1, 1, model, proj, view, &x, &y, &z);
    gluUnProject(1, 1, 1, model, proj, view, &x, &y, &z);
    CHECK(gluErrorString(0xFFFFFFFFu) == NULL);
    EXPECT_ERR(GL_NO_ERROR);
}

/* Raster positions, zooms, pixel transfer values and bitmap moves at NaN, infinity and
 * 1e30: nothing crashes, hangs or allocates without bound. */
static void section_pixels(void)
{
    static const float bad[] = {NAN, INFINITY, -INFINITY, 1e30f, -1e30f, 1e-30f};
    static const GLubyte img[16 * 16 * 4] = {255};
    GLubyte px[4];
    unsigned i;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        float b = bad[i];
        glRasterPos2f(0, 0);
        glPixelZoom(b, b);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glCopyPixels(0, 0, W, H, GL_COLOR);
        glPixelZoom(b, 1);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glPixelZoom(1, 1);
        glBitmap(8, 8, b, b, b, b, img);
        glBitmap(8, 8, 0, 0, 0, 0, img);
        glRasterPos4f(b, 0, 0, 1);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glRasterPos4f(0, 0, 0, b);
        glBitmap(8, 8, 0, 0, 0, 0, img);
        glWindowPos3f(b, b, b);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glBitmap(8, 8, 0, 0, 0, 0, img);
        glCopyPixels(0, 0, W, H, GL_DEPTH);
        glPixelTransferf(GL_RED_SCALE, b);
        glPixelTransferf(GL_DEPTH_BIAS, b);
        glPixelTransferf(GL_INDEX_SHIFT, b);
        glPixelTransferf(GL_INDEX_OFFSET, b);
        glRasterPos2f(0, 0);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glDrawPixels(16, 16, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, img);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glPixelTransferf(GL_RED_SCALE, 1);
        glPixelTransferf(GL_DEPTH_BIAS, 0);
        glPixelTransferi(GL_INDEX_SHIFT, 0);
        glPixelTransferi(GL_INDEX_OFFSET, 0);
        EXPECT_ERR(GL_NO_ERROR);
    }
    glWindowPos2i(INT_MAX, INT_MIN);
    glBitmap(8, 8, 0, 0, 0, 0, img);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glCopyPixels(INT_MAX - 4, INT_MIN, 64, 64, GL_COLOR);
    glWindowPos2i(0, 0);
    EXPECT_ERR(GL_NO_ERROR);
}

struct section {
    const char *name;
    void (*run)(void);
};

static const struct section k_sections[] = {
    {"vertices", section_vertices}, {"matrices", section_matrices},
    {"viewport", section_viewport}, {"wide", section_wide},
    {"attributes", section_attributes}, {"shapes", section_shapes},
    {"glu", section_glu}, {"pixels", section_pixels},
};
#define N_SECTIONS (sizeof k_sections / sizeof k_sections[0])

static void display(void)
{
    unsigned i;
    for (i = 0; i < N_SECTIONS; i++) {
        k_sections[i].run();
    }
    sane_picture();
    printf("display: ");
    if (finish() != 0) exit(1); /* a failed check: no capture, exit 1 */
    glutSwapBuffers();          /* frame 1: the capture writes it and exits 0 */
}

int main(int argc, char **argv)
{
    const char *name = argc > 1 ? argv[1] : "";
    unsigned i;
    int one = 1;
    open_window(one, argv, W, H);
    if (!strcmp(name, "display")) {
        glutDisplayFunc(display);
        glutMainLoop();
        return 3;
    }
    for (i = 0; i < N_SECTIONS; i++) {
        if (!strcmp(name, k_sections[i].name)) {
            k_sections[i].run();
            sane_picture();
            return finish();
        }
    }
    fprintf(stderr, "extreme: unknown section '%s'\n", name);
    return 2;
}
