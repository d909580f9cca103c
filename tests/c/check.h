/*
 * check.h -- the little test harness the bad-input programs share (tests/bad_input.rs
 * compiles and runs them).
 *
 * Every check prints one line when it fails, naming the source line; finish() prints
 * "N passed, M failed" and returns the exit status (0 only if M == 0).
 *
 *   EXPECT_ERR(GL_INVALID_ENUM)   glGetError() must return exactly this now (GL_NO_ERROR
 *                                 for "no error"); reading it clears the flag.
 *   CHECK(cond)                   cond must hold.
 *   CHECK_INT(got, want), CHECK_FLOAT(got, want), CHECK_FV(got, want, n)
 *   CHECK_MATRIX(pname, m)        glGetFloatv(pname) must give the 16 floats of m.
 *   DRAIN()                       reads errors until GL_NO_ERROR (for calls whose error,
 *                                 if any, the spec leaves open, e.g. NULL pointers).
 *
 * A check that documents a known, reported deviation is written KNOWN_DEVIATION(...)
 * around it: it still fails (nothing is papered over), its line says so.
 */
#ifndef BAD_INPUT_CHECK_H
#define BAD_INPUT_CHECK_H

#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The program's own source file (not this header), for the failure lines. */
#ifdef __BASE_FILE__
#define CHECK_SOURCE __BASE_FILE__
#else
#define CHECK_SOURCE "tests/c"
#endif

static int g_passed, g_failed;
static const char *g_note = "";

static inline void check_result(int ok, int line, const char *what)
{
    if (ok) {
        g_passed++;
    } else {
        g_failed++;
        printf("%s:%d: FAILED%s: %s\n", CHECK_SOURCE, line, g_note, what);
        fflush(stdout);
    }
}

static inline const char *err_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "(unknown)";
    }
}

static inline void expect_err(GLenum want, int line, const char *what)
{
    GLenum got = glGetError();
    char buf[256];
    snprintf(buf, sizeof buf, "expected %s, got %s (0x%04X) [%s]", err_name(want),
             err_name(got), got, what);
    check_result(got == want, line, buf);
}

#define EXPECT_ERR(e) expect_err((e), __LINE__, #e)
#define CHECK(c) check_result(!!(c), __LINE__, #c)

static inline void check_int(long got, long want, int line, const char *what)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s: got %ld (0x%lX), want %ld (0x%lX)", what, got, got, want,
             want);
    check_result(got == want, line, buf);
}
#define CHECK_INT(got, want) check_int((long)(got), (long)(want), __LINE__, #got)

static inline int feq(double a, double b)
{
    if (isnan(a) || isnan(b)) return isnan(a) && isnan(b);
    return a == b || fabs(a - b) <= 1e-5 * (1.0 + fabs(b));
}

static inline void check_float(double got, double want, int line, const char *what)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s: got %g, want %g", what, got, want);
    check_result(feq(got, want), line, buf);
}
#define CHECK_FLOAT(got, want) check_float((got), (want), __LINE__, #got)

static inline void check_fv(const float *got, const float *want, int n, int line, const char *what)
{
    int i;
    for (i = 0; i < n; i++) {
        if (!feq(got[i], want[i])) {
            char buf[256];
            snprintf(buf, sizeof buf, "%s[%d]: got %g, want %g", what, i, got[i], want[i]);
            check_result(0, line, buf);
            return;
        }
    }
    check_result(1, line, what);
}
#define CHECK_FV(got, want, n) check_fv((got), (want), (n), __LINE__, #got)

static inline void check_matrix(GLenum pname, const float *want, int line, const char *what)
{
    float m[16];
    int i;
    for (i = 0; i < 16; i++) m[i] = -12345.0f;
    glGetFloatv(pname, m);
    check_fv(m, want, 16, line, what);
}
#define CHECK_MATRIX(pname, m) check_matrix((pname), (m), __LINE__, #pname " == " #m)

#define KNOWN_DEVIATION(stmt)                       \
    do {                                            \
        g_note = " (KNOWN DEVIATION, reported)";    \
        stmt;                                       \
        g_note = "";                                \
    } while (0)

static inline void drain(void)
{
    int i;
    for (i = 0; i < 16 && glGetError() != GL_NO_ERROR; i++) {
    }
}
#define DRAIN() drain()

static inline GLint geti(GLenum pname)
{
    GLint v[16];
    v[0] = -12345;
    glGetIntegerv(pname, v);
    return v[0];
}

static inline GLfloat getf(GLenum pname)
{
    GLfloat v[16];
    v[0] = -12345.0f;
    glGetFloatv(pname, v);
    return v[0];
}

/* A matrix with every entry distinct (not the identity). */
static const float k_marker[16] __attribute__((unused)) = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
static const float k_identity[16] __attribute__((unused)) = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

/* A headless GLUT window, as the brief says: double-buffered RGB with depth. */
static inline void open_window(int argc, char **argv, int w, int h)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(w, h);
    glutCreateWindow("bad input");
}

static inline int finish(void)
{
    printf("%d passed, %d failed\n", g_passed, g_failed);
    fflush(stdout);
    return g_failed == 0 ? 0 : 1;
}

#endif
