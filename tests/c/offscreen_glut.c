/*
 * offscreen_glut.c -- a softgl offscreen context and a GLUT window in one program: each
 * keeps its own context. The offscreen context is made current before glutInit, across
 * glutCreateWindow, before glutMainLoop and inside the display callback; its glFlush ends
 * no frame of the window; softgl_make_current(NULL) gives the window its context back, and
 * so does glutSwapBuffers (built with -DOFFSCREEN_DOUBLE for a double-buffered window).
 *
 * tests/offscreen.rs runs it with SOFTGL_CAPTURE=frame.ppm (and SOFTGL_CAPTURE_FRAME=2 when
 * double-buffered): the captured frame must be the window's (40 x 30, green, blue
 * bottom-left quadrant), never the offscreen red. A failed check prints "FAIL line" and
 * exits 1.
 */
#include <softgl.h>
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK(cond)                                                    \
    do {                                                               \
        if (!(cond)) {                                                 \
            printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);     \
            exit(1);                                                   \
        }                                                              \
    } while (0)

#define OW 16
#define OH 8

static SoftglContext *off;
static int win;
static unsigned char px[OW * OH * 4];

static void check_viewport(int w, int h, int line)
{
    GLint v[4] = { -7, -7, -7, -7 };
    glGetIntegerv(GL_VIEWPORT, v);
    if (v[0] != 0 || v[1] != 0 || v[2] != w || v[3] != h) {
        printf("FAIL %s:%d: viewport %d %d %d %d, want 0 0 %d %d\n", __FILE__, line, v[0],
               v[1], v[2], v[3], w, h);
        exit(1);
    }
}
#define CHECK_VIEWPORT(w, h) check_viewport(w, h, __LINE__)

/* The offscreen context becomes current (the window's context is set aside) and is
 * cleared to red. */
static void offscreen_red(void)
{
    CHECK(softgl_make_current(off) == 1);
    CHECK(softgl_get_current() == off);
    CHECK(glutGetWindow() == win);
    CHECK_VIEWPORT(OW, OH);
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush(); /* the offscreen context's: no frame of the window */
    glFinish();
    CHECK(softgl_read_rgba(off, px, sizeof px) == (int)sizeof px);
    CHECK(px[0] == 255 && px[1] == 0 && px[2] == 0 && px[3] == 255);
}

static int reshaped;

static void reshape(int w, int h)
{
    /* the main loop made the window's context current again, releasing `off` */
    CHECK(softgl_get_current() == NULL);
    CHECK(w == 40 && h == 30);
    CHECK_VIEWPORT(40, 30);
    glViewport(0, 0, w, h);
    reshaped = 1;
}

static void display(void)
{
    CHECK(reshaped);
    CHECK(softgl_get_current() == NULL);
    CHECK_VIEWPORT(40, 30);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    offscreen_red();
    CHECK(softgl_make_current(NULL) == 1); /* back to the window's context */
    CHECK(softgl_get_current() == NULL);
    CHECK(glutGetWindow() == win);
    CHECK_VIEWPORT(40, 30);
    glColor3f(0.0f, 0.0f, 1.0f);
    glRectf(-1.0f, -1.0f, 0.0f, 0.0f);

    offscreen_red();
#ifdef OFFSCREEN_DOUBLE
    glutSwapBuffers(); /* the window's buffers: gives `off` back; frame 2 is captured */
    CHECK(softgl_get_current() == NULL);
    CHECK_VIEWPORT(40, 30);
    glutPostRedisplay();
    return;
#else
    CHECK(softgl_make_current(NULL) == 1);
    glFlush(); /* the window's frame 1: captured; the run ends (exit 0) once this returns */
#endif
    /* (Were the frame not captured, no other frame would come: the run fails.) */
}

int main(int argc, char **argv)
{
    off = softgl_context_create(OW, OH, 0); /* before GLUT */
    CHECK(off != NULL);
    CHECK(softgl_make_current(off) == 1);
    glClearColor(1.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glutInit(&argc, argv);
#ifdef OFFSCREEN_DOUBLE
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
#else
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
#endif
    glutInitWindowSize(40, 30);
    win = glutCreateWindow("offscreen and GLUT");
    /* the new window's context is current; `off` went back to its handle, as drawn */
    CHECK(softgl_get_current() == NULL);
    CHECK_VIEWPORT(40, 30);
    CHECK(softgl_read_rgba(off, px, sizeof px) == (int)sizeof px);
    CHECK(px[0] == 255 && px[1] == 255 && px[2] == 0);

    /* the window's context set aside before the main loop: GLUT still knows its window */
    CHECK(softgl_make_current(off) == 1);
    CHECK(glutGetWindow() == win);
    CHECK_VIEWPORT(OW, OH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 1;
}
