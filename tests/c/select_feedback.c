/*
 * select_feedback.c -- glRenderMode(GL_SELECT) and (GL_FEEDBACK) against Mesa's:
 * tests/select_feedback.rs builds this against Mesa's OSMesa and against softgl's and
 * compares the printed lines (`key value...`): hit records (names and depth ranges),
 * glRenderMode's counts (-1 on overflow), feedback buffers of every type with every
 * token, and the errors of the selection and feedback commands.
 *
 * Where Mesa departs from the spec the program stays clear of it, and the Rust unit tests
 * (src/context/select_tests.rs) check the spec's values instead: Mesa feeds flat-shaded
 * polygons back with their unflattened colors; its hit depth 1.0 overflows to 0 instead of
 * 2^32 - 1; a glWindowPos hit has depth 0. Line tokens: Mesa gives GL_LINE_TOKEN where
 * the stipple restarts (each GL_LINES segment, a strip's first), the spec
 * GL_LINE_RESET_TOKEN; tests/select_feedback.rs accepts either there.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

static GLuint sel[256];
static GLfloat fb[4096];

static void print_hits(const char *key, GLint n)
{
    GLint i, k = 0;
    printf("%s count %d\n", key, n);
    for (i = 0; i < (n < 0 ? 0 : n); i++) {
        GLuint names = sel[k], j;
        printf("%s hit %u %u %u", key, names, sel[k + 1], sel[k + 2]);
        for (j = 0; j < names; j++)
            printf(" %u", sel[k + 3 + j]);
        printf("\n");
        k += 3 + names;
    }
}

static void print_feedback(const char *key, GLint n)
{
    GLint i;
    printf("%s count %d\n", key, n);
    printf("%s values", key);
    for (i = 0; i < (n < 0 ? 0 : n); i++)
        printf(" %.4f", fb[i]);
    printf("\n");
}

static void err(const char *what)
{
    printf("error %s 0x%04x\n", what, glGetError());
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void scene(void)
{
    glBegin(GL_TRIANGLES); /* z 0: window depth 0.5 */
    glColor3f(1, 0, 0);
    glTexCoord2f(0, 0);
    glVertex3f(4, 4, 0);
    glColor3f(0, 1, 0);
    glTexCoord2f(1, 0);
    glVertex3f(20, 4, 0);
    glColor3f(0, 0, 1);
    glTexCoord2f(0, 1);
    glVertex3f(4, 20, 0);
    glEnd();
}

static void selection(void)
{
    GLint n;
    ortho();
    glSelectBuffer(256, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glLoadName(1);
    scene();
    glLoadName(2); /* nothing drawn: no hit */
    glLoadName(3);
    glBegin(GL_QUADS); /* partly outside, depths from -0.5 to 0.5 */
    glVertex3f(50, 50, -0.5f);
    glVertex3f(80, 50, -0.5f);
    glVertex3f(80, 80, 0.5f);
    glVertex3f(50, 80, 0.5f);
    glEnd();
    glPushName(4);
    glBegin(GL_LINES);
    glVertex3f(1, 1, 0.25f);
    glVertex3f(30, 30, -0.75f);
    glEnd();
    glPopName();
    glLoadName(5);
    glBegin(GL_POINTS);
    glVertex3f(10, 10, 0.9f);
    glEnd();
    glLoadName(6);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES); /* clockwise: culled */
    glVertex3f(4, 4, 0);
    glVertex3f(4, 20, 0);
    glVertex3f(20, 4, 0);
    glEnd();
    glDisable(GL_CULL_FACE);
    glLoadName(7);
    glBegin(GL_TRIANGLES); /* outside the view volume */
    glVertex3f(100, 100, 0);
    glVertex3f(120, 100, 0);
    glVertex3f(100, 120, 0);
    glEnd();
    glLoadName(8);
    glRasterPos3f(10, 10, -0.5f);
    glLoadName(9);
    glRasterPos3f(-10, 10, 0); /* invalid: no hit */
    glPushName(10);
    glPushName(11);
    glBegin(GL_POINTS);
    glVertex3f(32, 32, 0);
    glVertex3f(33, 33, 1.0f);
    glEnd();
    n = glRenderMode(GL_RENDER);
    print_hits("select", n);
    err("select");

    /* Overflow: room for one record only. */
    glSelectBuffer(6, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    scene();
    glLoadName(2);
    scene();
    n = glRenderMode(GL_RENDER);
    printf("overflow count %d first %u %u %u %u\n", n, sel[0], sel[1], sel[2], sel[3]);
    err("overflow");
}

static void feedback(GLenum type, const char *key)
{
    GLint n;
    GLubyte bits[2] = {0xff, 0xff};
    GLubyte pixel[4] = {1, 2, 3, 4};
    ortho();
    glFeedbackBuffer(4096, type, fb);
    glRenderMode(GL_FEEDBACK);
    glShadeModel(GL_SMOOTH);
    scene();
    glPassThrough(42.0f);
    glBegin(GL_QUADS);
    glColor4f(0.5f, 0.25f, 0.125f, 0.75f);
    glVertex2f(30, 30);
    glVertex2f(40, 30);
    glVertex2f(40, 40);
    glVertex2f(30, 40);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(1, 1);
    glVertex2f(10, 1);
    glVertex2f(10, 10);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(1, 50);
    glVertex2f(10, 50);
    glVertex2f(1, 55);
    glVertex2f(10, 55);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(5, 6, 0.5f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    scene();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    scene();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glRasterPos2f(3.5f, 7.25f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(8, 2, 0, 0, 5, 1, bits);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    /* Clipped by the right edge of the view volume. */
    glBegin(GL_TRIANGLES);
    glVertex2f(50, 10);
    glVertex2f(90, 10);
    glVertex2f(50, 30);
    glEnd();
    /* Through the texture matrix, with texturing on. */
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 3, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
    scene();
    glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    /* Perspective: w differs from 1. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex3f(-1, -1, -2);
    glVertex3f(1, -1, -3);
    glVertex3f(0, 1, -4);
    glEnd();
    n = glRenderMode(GL_RENDER);
    print_feedback(key, n);
    err(key);
}

static void errors(void)
{
    int i;
    glRenderMode(0xDEAD);
    err("bad mode");
    glLoadName(3); /* render mode: ignored */
    err("loadname render");
    glPopName();
    err("popname render");
    glSelectBuffer(-1, sel);
    err("negative size");
    glFeedbackBuffer(10, 0xDEAD, fb);
    err("bad type");
    glSelectBuffer(256, sel);
    glRenderMode(GL_SELECT);
    glSelectBuffer(256, sel);
    err("selectbuffer in select");
    glLoadName(1);
    err("loadname empty");
    glPopName();
    err("popname empty");
    for (i = 0; i < 64; i++)
        glPushName(i);
    err("64 pushes");
    glPushName(64);
    err("65th push");
    glBegin(GL_POINTS);
    glRenderMode(GL_RENDER);
    err("rendermode in begin");
    glEnd();
    printf("rendermode %d\n", glRenderMode(GL_RENDER));
    printf("render again %d\n", glRenderMode(GL_RENDER));
    err("end");
    glFeedbackBuffer(10, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    ortho();
    scene();
    printf("feedback overflow %d\n", glRenderMode(GL_RENDER));
    err("feedback overflow");
}

int main(void)
{
    static GLubyte buffer[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    glViewport(0, 0, 64, 64);
    selection();
    feedback(GL_2D, "2d");
    feedback(GL_3D, "3d");
    feedback(GL_3D_COLOR, "3dcolor");
    feedback(GL_3D_COLOR_TEXTURE, "3dcolortex");
    feedback(GL_4D_COLOR_TEXTURE, "4dcolortex");
    errors();
    OSMesaDestroyContext(ctx);
    return 0;
}
