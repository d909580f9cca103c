/* A test in the style of piglit's GLUT framework, built against the SYSTEM's freeglut and
 * Mesa headers (tests/harness.rs links it to libsoftgl directly, and to the system's
 * libraries run through softgl's drop-in folder and through LD_PRELOAD):
 *   - every GL function, glBegin included, is looked up through glXGetProcAddressARB
 *     (as piglit-dispatch does), and called through the pointer;
 *   - glutInitErrorFunc, glutInitContextVersion/Profile, GLUT_ACTION_GLUTMAINLOOP_RETURNS;
 *   - the display callback draws, swaps, reads pixels AFTER the swap, destroys its window
 *     and leaves the main loop;
 *   - after glutMainLoop returns, the result is printed and is the exit status.
 * Every step prints a line, so the test sees that each one ran. */
#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* As GL/glx.h declares it (not included: it needs the X11 headers). */
typedef void (*proc_t)(void);
extern proc_t glXGetProcAddressARB(const GLubyte *name);

typedef void (APIENTRY *clear_color_t)(GLclampf, GLclampf, GLclampf, GLclampf);
typedef void (APIENTRY *enum_t)(GLenum);
typedef void (APIENTRY *void_t)(void);
typedef void (APIENTRY *viewport_t)(GLint, GLint, GLsizei, GLsizei);
typedef void (APIENTRY *ortho_t)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
typedef void (APIENTRY *color3f_t)(GLfloat, GLfloat, GLfloat);
typedef void (APIENTRY *vertex2f_t)(GLfloat, GLfloat);
typedef void (APIENTRY *read_pixels_t)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, GLvoid *);
typedef const GLubyte *(APIENTRY *get_string_t)(GLenum);
typedef GLenum (APIENTRY *get_error_t)(void);
typedef void (APIENTRY *rectf_t)(GLfloat, GLfloat, GLfloat, GLfloat);

static clear_color_t p_glClearColor;
static enum_t p_glClear, p_glMatrixMode, p_glBegin, p_glEnable, p_glDisable;
static void_t p_glLoadIdentity, p_glEnd, p_glFinish;
static viewport_t p_glViewport;
static ortho_t p_glOrtho;
static color3f_t p_glColor3f;
static vertex2f_t p_glVertex2f;
static read_pixels_t p_glReadPixels;
static get_string_t p_glGetString;
static get_error_t p_glGetError;
static rectf_t p_glRectf;

static int window;
static int result = 2; /* not run */

static proc_t lookup(const char *name)
{
    proc_t f = glXGetProcAddressARB((const GLubyte *)name);
    if (!f) {
        printf("lookup %s: NULL\n", name);
        exit(3);
    }
    return f;
}

#define LOOKUP(name, type) p_##name = (type)lookup(#name)

static void dispatch_init(void)
{
    LOOKUP(glClearColor, clear_color_t);
    LOOKUP(glClear, enum_t);
    LOOKUP(glMatrixMode, enum_t);
    LOOKUP(glBegin, enum_t);
    LOOKUP(glEnable, enum_t);
    LOOKUP(glDisable, enum_t);
    LOOKUP(glLoadIdentity, void_t);
    LOOKUP(glEnd, void_t);
    LOOKUP(glFinish, void_t);
    LOOKUP(glViewport, viewport_t);
    LOOKUP(glOrtho, ortho_t);
    LOOKUP(glColor3f, color3f_t);
    LOOKUP(glVertex2f, vertex2f_t);
    LOOKUP(glReadPixels, read_pixels_t);
    LOOKUP(glGetString, get_string_t);
    LOOKUP(glGetError, get_error_t);
    LOOKUP(glRectf, rectf_t);
    printf("dispatch: 17 functions looked up\n");
    /* Mesa gives a stub for any gl* name; softgl NULL. */
    printf("dispatch: an unknown name gives %s\n",
           glXGetProcAddressARB((const GLubyte *)"glNoSuchFunctionARB") ? "a function" : "NULL");
}

static void error_func(const char *fmt, va_list ap)
{
    printf("GLUT error: ");
    vprintf(fmt, ap);
    printf("\nPIGLIT: {\"result\": \"skip\" }\n");
    exit(4);
}

static int probe(int x, int y, const float *expected)
{
    unsigned char p[4];
    int i;
    p_glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    for (i = 0; i < 3; i++) {
        if (abs(p[i] - (int)(expected[i] * 255.0f + 0.5f)) > 2) {
            printf("probe at (%d, %d): expected %g %g %g, observed %d %d %d\n", x, y,
                   expected[0], expected[1], expected[2], p[0], p[1], p[2]);
            return 0;
        }
    }
    return 1;
}

static void display(void)
{
    static const float red[3] = {1, 0, 0}, green[3] = {0, 1, 0}, blue[3] = {0, 0, 1};
    int pass = 1;
    printf("display: drawing\n");
    p_glViewport(0, 0, 160, 160);
    p_glMatrixMode(GL_PROJECTION);
    p_glLoadIdentity();
    p_glOrtho(0, 160, 0, 160, -1, 1);
    p_glMatrixMode(GL_MODELVIEW);
    p_glLoadIdentity();
    p_glClearColor(0, 0, 1, 1);
    p_glClear(GL_COLOR_BUFFER_BIT);
    p_glColor3f(1, 0, 0);
    p_glRectf(0, 0, 80, 160);
    p_glColor3f(0, 1, 0);
    p_glBegin(GL_TRIANGLES);
    p_glVertex2f(90, 10);
    p_glVertex2f(150, 10);
    p_glVertex2f(150, 70);
    p_glEnd();
    glutSwapBuffers();
    printf("display: swapped; probing after the swap\n");
    pass &= probe(40, 80, red);
    pass &= probe(140, 20, green);
    pass &= probe(100, 140, blue);
    pass &= p_glGetError() == GL_NO_ERROR;
    result = pass ? 0 : 1;
    printf("display: probes %s\n", pass ? "pass" : "fail");
    glutDestroyWindow(window);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutLeaveMainLoop();
    printf("display: left the main loop\n");
    fflush(stdout);
}

int main(int argc, char **argv)
{
    glutInitErrorFunc(error_func);
    glutInit(&argc, argv);
    glutInitContextVersion(1, 0);
    glutInitContextProfile(GLUT_COMPATIBILITY_PROFILE);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_ALPHA | GLUT_DEPTH);
    glutInitWindowSize(160, 160);
    window = glutCreateWindow("piglit_style");
    glutDisplayFunc(display);
    dispatch_init();
    printf("GL_VERSION %s\n", (const char *)p_glGetString(GL_VERSION));
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    fflush(stdout);
    glutMainLoop();
    printf("main loop returned\nPIGLIT: {\"result\": \"%s\" }\n", result == 0 ? "pass" : "fail");
    return result;
}
