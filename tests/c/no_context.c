/*
 * no_context.c -- GL, GLU and GLUT calls made before there is any GL context: first
 * before glutInit, then after glutInit but before glutCreateWindow. None may crash or
 * end the program; glGetError returns 0 (GL_NO_ERROR), queries write nothing and return
 * 0 / GL_FALSE / NULL. Then a window is created: its context starts clean (no error
 * left over, no frames counted), and frame 1 of the main loop is the one captured
 * (tests/bad_input.rs runs this with SOFTGL_CAPTURE and checks the picture is green).
 */
#include <GL/freeglut.h> /* GLUT_INIT_STATE */
#include "check.h"

static void every_gl_call(void)
{
    GLfloat fv[16];
    GLint iv[16];
    GLdouble dv[16];
    GLboolean bv[16];
    unsigned char px[16];
    static const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const double md[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    static const float v4[4] = {1, 1, 1, 1};
    static const GLint i4[4] = {1, 1, 1, 1};
    int i;

    CHECK_INT(glGetError(), GL_NO_ERROR);
    glEnable(0xDEAD); /* would be an error with a context */
    glViewport(0, 0, -1, -1);
    CHECK_INT(glGetError(), GL_NO_ERROR);

    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glColor4ub(1, 2, 3, 4); glColor3dv(md); glColor4fv(v4);
    glNormal3f(0, 0, 1); glNormal3iv(i4);
    glTexCoord2f(0, 0); glTexCoord4dv(md);
    glEdgeFlag(GL_FALSE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, v4);
    glMaterialf(GL_FRONT, GL_SHININESS, 500.0f);
    glVertex2f(0, 0); glVertex3fv(v4); glVertex4i(1, 2, 3, 4); glVertex2sv(NULL);
    glEnd();
    glEnd();
    glRectf(0, 0, 1, 1);
    glRectiv(i4, i4);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glLoadMatrixf(m); glLoadMatrixd(md); glMultMatrixf(m); glMultMatrixd(md);
    glTranslatef(1, 2, 3); glRotated(45, 1, 0, 0); glScalef(2, 2, 2);
    glFrustum(-1, 1, -1, 1, 1, 10); glOrtho(-1, 1, -1, 1, -1, 1);
    glPushMatrix(); glPopMatrix(); glPopMatrix();
    glDepthRange(0, 1);
    gluOrtho2D(0, 1, 0, 1);
    gluPerspective(60, 1, 1, 10);
    gluLookAt(0, 0, 1, 0, 0, 0, 0, 1, 0);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearColor(1, 0, 0, 1); glClearDepth(0.5);
    glEnable(GL_LIGHTING); glDisable(GL_LIGHTING);
    CHECK(glIsEnabled(GL_DITHER) == GL_FALSE);
    glDepthFunc(GL_ALWAYS); glDepthMask(GL_FALSE); glShadeModel(GL_FLAT);
    glCullFace(GL_FRONT); glFrontFace(GL_CW);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glScissor(0, 0, 1, 1); glPointSize(5); glLineWidth(5);
    glPolygonMode(GL_FRONT, GL_LINE); glHint(GL_FOG_HINT, GL_NICEST);
    glDrawBuffer(GL_FRONT); glReadBuffer(GL_FRONT);

    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 10); glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, 2);
    glLightfv(GL_LIGHT0, GL_POSITION, v4); glLightiv(GL_LIGHT0, GL_AMBIENT, i4);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 1); glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v4); glLightModeliv(GL_LIGHT_MODEL_AMBIENT, i4);
    glMateriali(GL_BACK, GL_SHININESS, 5); glMaterialiv(GL_BACK, GL_AMBIENT, i4);
    glColorMaterial(GL_FRONT, GL_EMISSION);

    for (i = 0; i < 16; i++) { fv[i] = -1; iv[i] = -1; dv[i] = -1; bv[i] = 7; px[i] = 7; }
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, fv);
    glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, fv);
    glGetMaterialiv(GL_FRONT, GL_DIFFUSE, iv);
    glGetBooleanv(GL_DEPTH_TEST, bv);
    glGetIntegerv(GL_VIEWPORT, iv);
    glGetFloatv(GL_MODELVIEW_MATRIX, fv);
    glGetDoublev(GL_PROJECTION_MATRIX, dv);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK_FLOAT(fv[0], -1.0);
    CHECK_INT(iv[0], -1);
    CHECK_FLOAT(dv[0], -1.0);
    CHECK_INT(bv[0], 7);
    CHECK_INT(px[0], 7);
    CHECK(glGetString(GL_VERSION) == NULL);
    CHECK(glGetString(GL_VENDOR) == NULL);
    glPixelStorei(GL_PACK_ALIGNMENT, 1); glPixelStoref(GL_PACK_ALIGNMENT, 3);
    glFlush();
    glFinish();
    glFlush();

    /* GLUT drawing and buffer calls without a window. */
    glutSolidSphere(1, 8, 8); glutWireSphere(1, 8, 8);
    glutSolidCube(1); glutWireCube(1);
    glutSolidCone(1, 1, 8, 8); glutWireCone(1, 1, 8, 8);
    glutSolidTorus(0.2, 1, 8, 8); glutWireTorus(0.2, 1, 8, 8);
    glutSolidTeapot(1); glutWireTeapot(1);
    glutSolidTetrahedron(); glutWireIcosahedron();
    glutSwapBuffers();
    CHECK_INT(glutGetWindow(), 0);

    /* GLU needs no context. */
    {
        double model[16], x = 0, y = 0, z = 0;
        GLint view[4] = {0, 0, 10, 10};
        for (i = 0; i < 16; i++) model[i] = (i % 5 == 0) ? 1.0 : 0.0;
        CHECK(gluProject(0, 0, 0, model, model, view, &x, &y, &z) == GL_TRUE);
        CHECK_FLOAT(x, 5.0);
        CHECK(gluErrorString(GL_STACK_OVERFLOW) != NULL);
    }
    CHECK_INT(glGetError(), GL_NO_ERROR);
}

static void display(void)
{
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    int status;
    /* Before glutInit. */
    CHECK_INT(glutGet(GLUT_INIT_STATE), 0);
    every_gl_call();
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(40, 30);
    CHECK_INT(glutGet(GLUT_INIT_STATE), 1);
    /* After glutInit, before glutCreateWindow. */
    every_gl_call();
    CHECK_INT(glutGet(GLUT_WINDOW_WIDTH), 0);

    glutCreateWindow("no context yet");
    /* The context is fresh: no error left over, initial state. */
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(geti(GL_MATRIX_MODE), GL_MODELVIEW);
    CHECK(glIsEnabled(GL_DITHER) == GL_TRUE);
    CHECK_INT(geti(GL_DEPTH_FUNC), GL_LESS);
    CHECK_FLOAT(getf(GL_POINT_SIZE), 1.0);
    CHECK_MATRIX(GL_PROJECTION_MATRIX, k_identity);
    CHECK(glGetString(GL_VENDOR) != NULL);
    EXPECT_ERR(GL_NO_ERROR);

    status = finish();
    if (status != 0 || argc > 1) /* "nomainloop": stop here */
        return status;
    glutDisplayFunc(display);
    glutMainLoop();
    return 3; /* not reached: the capture ends the program */
}
