/*
 * offscreen.c -- softgl's offscreen API (softgl.h) from C, without GLUT: two contexts of
 * different sizes drawing different things alternately, exact pixels read back, state
 * kept per context, no current context, destroy and recreate, bad input, resize, image
 * files, and the threading rules. tests/offscreen.rs compiles and runs it in a scratch
 * folder; it prints "offscreen: N checks passed" and exits 0, or exits 1 naming each
 * failed check's line.
 */
#define _POSIX_C_SOURCE 200809L
#include <softgl.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int passed, failed;

#define CHECK(cond)                                                        \
    do {                                                                   \
        if (cond) {                                                        \
            passed++;                                                      \
        } else {                                                           \
            failed++;                                                      \
            printf("FAIL %s:%d: %s\n", __FILE__, __LINE__, #cond);         \
        }                                                                  \
    } while (0)

/* The pixel (x, y) of a top-row-first RGBA image w pixels wide, y counted from the
 * bottom as in GL, must be (r, g, b, a). */
#define CHECK_PIXEL(img, w, h, x, y, r, g, b, a)                                  \
    do {                                                                          \
        const unsigned char *p_ = (img) + (((h) - 1 - (y)) * (w) + (x)) * 4;      \
        if (p_[0] == (r) && p_[1] == (g) && p_[2] == (b) && p_[3] == (a)) {       \
            passed++;                                                             \
        } else {                                                                  \
            failed++;                                                             \
            printf("FAIL %s:%d: pixel (%d, %d) is %d %d %d %d, want %d %d %d %d\n", \
                   __FILE__, __LINE__, (x), (y), p_[0], p_[1], p_[2], p_[3],      \
                   (r), (g), (b), (a));                                           \
        }                                                                         \
    } while (0)

#define AW 64
#define AH 48
#define BW 32
#define BH 32

static unsigned char img_a[AW * AH * 4], img_b[BW * BH * 4];

static void check_viewport(int x, int y, int w, int h, int line)
{
    GLint v[4] = { -7, -7, -7, -7 };
    glGetIntegerv(GL_VIEWPORT, v);
    if (v[0] == x && v[1] == y && v[2] == w && v[3] == h) {
        passed++;
    } else {
        failed++;
        printf("FAIL %s:%d: viewport %d %d %d %d, want %d %d %d %d\n", __FILE__, line,
               v[0], v[1], v[2], v[3], x, y, w, h);
    }
}
#define CHECK_VIEWPORT(x, y, w, h) check_viewport(x, y, w, h, __LINE__)

static GLint get_int(GLenum pname)
{
    GLint v = -7;
    glGetIntegerv(pname, &v);
    return v;
}

/* Context A's frame `i`: a clear color depending on i, a green square at pixels 8..23,
 * and a blue quad in front of a yellow one (depth test). A's projection (pixel units) is
 * set once, at the start: it must survive the switches to B. */
static void draw_a(int i)
{
    glClearColor(i % 2 ? 1.0f : 0.0f, 0.0f, i % 2 ? 0.0f : 1.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.0f, 1.0f, 0.0f);
    glRectf(8.0f, 8.0f, 24.0f, 24.0f);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.0f, 0.0f, 1.0f); /* near: z_eye -0.5 */
    glBegin(GL_QUADS);
    glVertex3f(40.0f, 8.0f, -0.5f);
    glVertex3f(56.0f, 8.0f, -0.5f);
    glVertex3f(56.0f, 24.0f, -0.5f);
    glVertex3f(40.0f, 24.0f, -0.5f);
    glEnd();
    glColor3f(1.0f, 1.0f, 0.0f); /* far: z_eye -0.8, half hidden behind the blue */
    glBegin(GL_QUADS);
    glVertex3f(48.0f, 16.0f, -0.8f);
    glVertex3f(62.0f, 16.0f, -0.8f);
    glVertex3f(62.0f, 40.0f, -0.8f);
    glVertex3f(48.0f, 40.0f, -0.8f);
    glEnd();
}

static void check_a(int i)
{
    int bg_r = i % 2 ? 255 : 0, bg_b = i % 2 ? 0 : 255;
    CHECK_PIXEL(img_a, AW, AH, 2, 2, bg_r, 0, bg_b, 0); /* alpha kept: SOFTGL_ALPHA */
    CHECK_PIXEL(img_a, AW, AH, 8, 8, 0, 255, 0, 255);
    CHECK_PIXEL(img_a, AW, AH, 23, 23, 0, 255, 0, 255);
    CHECK_PIXEL(img_a, AW, AH, 24, 23, bg_r, 0, bg_b, 0);
    CHECK_PIXEL(img_a, AW, AH, 23, 24, bg_r, 0, bg_b, 0);
    CHECK_PIXEL(img_a, AW, AH, 50, 20, 0, 0, 255, 255);   /* both quads: blue is nearer */
    CHECK_PIXEL(img_a, AW, AH, 50, 30, 255, 255, 0, 255); /* yellow only */
    CHECK_PIXEL(img_a, AW, AH, 45, 12, 0, 0, 255, 255);   /* blue only */
    CHECK_PIXEL(img_a, AW, AH, 63, 47, bg_r, 0, bg_b, 0);
}

/* Context B's frame `i`: gray or black background, a white bottom-left quadrant (identity
 * matrices, NDC units), and a red line of pixels at row i. */
static void draw_b(int i)
{
    glClearColor(i % 2 ? 0.0f : 0.2f, i % 2 ? 0.0f : 0.2f, i % 2 ? 0.0f : 0.2f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(-1.0f, -1.0f, 0.0f, 0.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRectf(-1.0f, (2.0f * (20 + i)) / BH - 1.0f, 1.0f, (2.0f * (21 + i)) / BH - 1.0f);
}

static void check_b(int i)
{
    int bg = i % 2 ? 0 : 51;
    CHECK_PIXEL(img_b, BW, BH, 0, 0, 255, 255, 255, 255);
    CHECK_PIXEL(img_b, BW, BH, 15, 15, 255, 255, 255, 255);
    CHECK_PIXEL(img_b, BW, BH, 16, 15, bg, bg, bg, 255); /* alpha 255: no SOFTGL_ALPHA */
    CHECK_PIXEL(img_b, BW, BH, 31, 31, bg, bg, bg, 255);
    CHECK_PIXEL(img_b, BW, BH, 5, 20 + i, 255, 0, 0, 255);
    CHECK_PIXEL(img_b, BW, BH, 5, 19 + i, bg, bg, bg, 255);
    CHECK_PIXEL(img_b, BW, BH, 5, 21 + i, bg, bg, bg, 255);
}

/* ---- threads ---- */

static pthread_barrier_t barrier;
static SoftglContext *shared;

static void *holder(void *arg)
{
    (void)arg;
    CHECK(softgl_make_current(shared) == 1);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    pthread_barrier_wait(&barrier); /* 1: main tries to use `shared` */
    pthread_barrier_wait(&barrier); /* 2: main is done trying */
    CHECK(softgl_get_current() == shared);
    CHECK(softgl_make_current(NULL) == 1);
    return NULL;
}

static void *leaver(void *arg)
{
    (void)arg;
    CHECK(softgl_make_current(shared) == 1); /* and exits with it current */
    glClear(GL_COLOR_BUFFER_BIT);
    return NULL;
}

static void threads(void)
{
    pthread_t t;
    unsigned char px[8 * 8 * 4];
    SoftglContext *mine = softgl_context_create(4, 4, 0);
    CHECK(softgl_make_current(mine) == 1);

    shared = softgl_context_create(8, 8, 0);
    pthread_barrier_init(&barrier, NULL, 2);
    pthread_create(&t, NULL, holder, NULL);
    pthread_barrier_wait(&barrier);
    /* `shared` is current on the other thread: every use fails, nothing changes here */
    CHECK(softgl_make_current(shared) == 0);
    CHECK(softgl_get_current() == mine);
    CHECK(softgl_read_rgba(shared, px, sizeof px) == -1);
    CHECK(softgl_context_resize(shared, 2, 2) == 0);
    CHECK(softgl_write_image(shared, "thread.ppm") == 0);
    softgl_context_destroy(shared); /* refused */
    pthread_barrier_wait(&barrier);
    pthread_join(t, NULL);
    pthread_barrier_destroy(&barrier);
    /* released there: usable here, with what the other thread drew */
    CHECK(softgl_read_rgba(shared, px, sizeof px) == 8 * 8 * 4);
    CHECK_PIXEL(px, 8, 8, 3, 3, 0, 255, 0, 255);
    CHECK(softgl_make_current(shared) == 1);
    CHECK_VIEWPORT(0, 0, 8, 8);
    CHECK(softgl_make_current(mine) == 1);

    /* a thread that exits with a context current takes its contents along */
    pthread_create(&t, NULL, leaver, NULL);
    pthread_join(t, NULL);
    CHECK(softgl_make_current(shared) == 0);
    CHECK(softgl_read_rgba(shared, px, sizeof px) == -1);
    CHECK(softgl_get_current() == mine);
    softgl_context_destroy(shared); /* allowed: its thread is gone */
    CHECK(softgl_make_current(shared) == 0);
    softgl_context_destroy(mine);
    CHECK(softgl_get_current() == NULL);
}

int main(void)
{
    SoftglContext *a, *b, *c, *old_b;
    GLfloat cc[4];
    GLint v[4];
    int i;
    FILE *f;
    unsigned char head[32], small[16];

    CHECK(strncmp(softgl_version(), "softgl ", 7) == 0);
    CHECK(softgl_get_current() == NULL);

    /* bad input: NULL and a message, nothing else */
    CHECK(softgl_context_create(0, 10, 0) == NULL);
    CHECK(softgl_context_create(10, -1, 0) == NULL);
    CHECK(softgl_context_create(SOFTGL_MAX_SIZE + 1, 1, 0) == NULL);
    CHECK(softgl_context_create(4, 4, 0x80) == NULL);
    CHECK(softgl_make_current((SoftglContext *)&passed) == 0);
    softgl_context_destroy((SoftglContext *)&passed);
    softgl_context_destroy(NULL);

    a = softgl_context_create(AW, AH, SOFTGL_DEPTH | SOFTGL_ALPHA);
    b = softgl_context_create(BW, BH, 0);
    CHECK(a != NULL && b != NULL && a != b);
    CHECK(softgl_get_current() == NULL); /* creating makes nothing current */

    /* stencil and accumulation buffers on request, none otherwise */
    c = softgl_context_create(8, 8, SOFTGL_STENCIL | SOFTGL_ACCUM);
    CHECK(c != NULL && softgl_make_current(c) == 1);
    CHECK(get_int(GL_STENCIL_BITS) == 8);
    CHECK(get_int(GL_ACCUM_RED_BITS) == 16);
    CHECK(get_int(GL_DEPTH_BITS) == 0);
    CHECK(softgl_make_current(b) == 1);
    CHECK(get_int(GL_STENCIL_BITS) == 0);
    CHECK(get_int(GL_ACCUM_ALPHA_BITS) == 0);
    CHECK(softgl_make_current(NULL) == 1);
    softgl_context_destroy(c);

    CHECK(softgl_make_current(a) == 1);
    CHECK(softgl_get_current() == a);
    CHECK_VIEWPORT(0, 0, AW, AH);
    CHECK(get_int(GL_DEPTH_BITS) == 24);
    CHECK(get_int(GL_ALPHA_BITS) == 8);
    CHECK(get_int(GL_DOUBLEBUFFER) == GL_FALSE);
    CHECK(get_int(GL_DRAW_BUFFER) == GL_FRONT);
    CHECK(glGetString(GL_VERSION) != NULL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, AW, 0.0, AH);
    glMatrixMode(GL_MODELVIEW);
    glDepthFunc(GL_LESS);

    CHECK(softgl_make_current(b) == 1);
    CHECK(softgl_get_current() == b);
    CHECK_VIEWPORT(0, 0, BW, BH);
    CHECK(get_int(GL_DEPTH_BITS) == 0);
    CHECK(get_int(GL_ALPHA_BITS) == 0);
    CHECK(get_int(GL_MATRIX_MODE) == GL_MODELVIEW);

    /* alternate: each draws its own thing, into its own framebuffer, with its own state */
    for (i = 0; i < 4; i++) {
        CHECK(softgl_make_current(a) == 1);
        CHECK_VIEWPORT(0, 0, AW, AH);
        draw_a(i);
        CHECK(glGetError() == GL_NO_ERROR);
        CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == (int)sizeof img_a);
        check_a(i);

        CHECK(softgl_make_current(b) == 1);
        CHECK_VIEWPORT(0, 0, BW, BH);
        draw_b(i);
        CHECK(glGetError() == GL_NO_ERROR);
        CHECK(softgl_read_rgba(b, img_b, sizeof img_b) == (int)sizeof img_b);
        check_b(i);

        /* A, not current, still holds its frame */
        memset(img_a, 0x55, sizeof img_a);
        CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == (int)sizeof img_a);
        check_a(i);
    }

    /* GL errors belong to their context */
    glMatrixMode(GL_TRUE); /* an error in B */
    CHECK(softgl_make_current(a) == 1);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(softgl_make_current(b) == 1);
    CHECK(glGetError() == GL_INVALID_ENUM);

    /* no current context: GL calls do nothing, and crash nothing */
    CHECK(softgl_make_current(NULL) == 1);
    CHECK(softgl_get_current() == NULL);
    CHECK(softgl_make_current(NULL) == 1);
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(0.0f, 1.0f);
    glEnd();
    glRectf(-1.0f, -1.0f, 1.0f, 1.0f);
    glMatrixMode(GL_TRUE);
    gluPerspective(45.0, 1.0, 1.0, 10.0);
    glFlush();
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glGetString(GL_VERSION) == NULL);
    v[0] = v[1] = v[2] = v[3] = -7;
    glGetIntegerv(GL_VIEWPORT, v);
    CHECK(v[0] == -7 && v[3] == -7);
    glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, small);
    /* ... and touched neither context */
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == (int)sizeof img_a);
    check_a(3);
    CHECK(softgl_read_rgba(b, img_b, sizeof img_b) == (int)sizeof img_b);
    check_b(3);
    CHECK(softgl_make_current(a) == 1);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    CHECK(cc[0] == 1.0f && cc[1] == 0.0f && cc[2] == 0.0f && cc[3] == 0.0f);

    /* read_rgba's checks */
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a - 1) == -1);
    CHECK(softgl_read_rgba(a, NULL, sizeof img_a) == -1);
    CHECK(softgl_read_rgba(NULL, img_a, sizeof img_a) == -1);
    CHECK(softgl_read_rgba(b, img_a, sizeof img_a) == BW * BH * 4); /* room to spare */

    /* destroy B (not current): A stays current, untouched; B's handle is dead */
    old_b = b;
    softgl_context_destroy(b);
    CHECK(softgl_get_current() == a);
    CHECK_VIEWPORT(0, 0, AW, AH);
    CHECK(softgl_make_current(old_b) == 0);
    CHECK(softgl_get_current() == a);
    CHECK(softgl_read_rgba(old_b, img_b, sizeof img_b) == -1);
    softgl_context_destroy(old_b); /* twice: a message, nothing else */
    draw_a(5);
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == (int)sizeof img_a);
    check_a(5);

    /* recreate: a new handle, a fresh context in GL's initial state */
    b = softgl_context_create(BW, BH, SOFTGL_DOUBLE);
    CHECK(b != NULL && b != old_b);
    CHECK(softgl_read_rgba(b, img_b, sizeof img_b) == (int)sizeof img_b);
    CHECK_PIXEL(img_b, BW, BH, 7, 7, 0, 0, 0, 255);
    CHECK(softgl_make_current(b) == 1);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    CHECK(cc[0] == 0.0f && cc[1] == 0.0f && cc[2] == 0.0f && cc[3] == 0.0f);
    CHECK(get_int(GL_DOUBLEBUFFER) == GL_TRUE);
    CHECK(get_int(GL_DRAW_BUFFER) == GL_BACK);
    CHECK(get_int(GL_READ_BUFFER) == GL_BACK);
    draw_b(1);
    CHECK(softgl_read_rgba(b, img_b, sizeof img_b) == (int)sizeof img_b);
    check_b(1);
    {
        /* SOFTGL_DOUBLE: a separate front buffer; softgl_read_rgba reads the back. */
        unsigned char px[4] = {0, 0, 0, 0};
        glDrawBuffer(GL_FRONT);
        glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glReadBuffer(GL_FRONT);
        glReadPixels(7, 7, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        CHECK(px[0] == 0 && px[1] == 255 && px[2] == 0);
        CHECK(softgl_read_rgba(b, img_b, sizeof img_b) == (int)sizeof img_b);
        check_b(1);
        glDrawBuffer(GL_BACK);
        glReadBuffer(GL_BACK);
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
        CHECK(glGetError() == GL_NO_ERROR);
    }

    /* resize (A, not current): black, the viewport kept until glViewport */
    CHECK(softgl_context_resize(a, 0, 5) == 0);
    CHECK(softgl_context_resize(a, 5, SOFTGL_MAX_SIZE + 1) == 0);
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == (int)sizeof img_a); /* unchanged */
    CHECK(softgl_context_resize(a, 20, 10) == 1);
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == 20 * 10 * 4);
    CHECK_PIXEL(img_a, 20, 10, 9, 9, 0, 0, 0, 0);
    CHECK(softgl_make_current(a) == 1);
    CHECK_VIEWPORT(0, 0, AW, AH);
    glViewport(0, 0, 20, 10);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 20.0, 0.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1.0f, 0.0f, 0.0f);
    glRectf(0.0f, 0.0f, 1.0f, 1.0f); /* the bottom-left pixel */
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == 20 * 10 * 4);
    CHECK_PIXEL(img_a, 20, 10, 0, 0, 255, 0, 0, 255);
    CHECK_PIXEL(img_a, 20, 10, 1, 0, 0, 0, 255, 255);
    CHECK_PIXEL(img_a, 20, 10, 19, 9, 0, 0, 255, 255);
    /* resizing the current context works as well */
    CHECK(softgl_context_resize(a, 20, 10) == 1);

    /* image files: PPM by name, PNG otherwise, from any context, current or not */
    CHECK(softgl_write_image(a, "a.ppm") == 1);
    CHECK(softgl_write_image(b, "b.png") == 1);
    CHECK(softgl_write_image(b, "b.PPM") == 1);
    CHECK(softgl_write_image(a, "no-such-dir/a.png") == 0);
    CHECK(softgl_write_image(a, NULL) == 0);
    CHECK(softgl_write_image(a, "") == 0);
    CHECK(softgl_write_image(old_b, "dead.png") == 0);
    f = fopen("a.ppm", "rb");
    CHECK(f != NULL);
    if (f) {
        size_t n = fread(head, 1, 16, f);
        fclose(f);
        CHECK(n == 16);
        CHECK(memcmp(head, "P6\n20 10\n255\n", 13) == 0);
        /* the first pixel is the top-left one: blue */
        CHECK(head[13] == 0 && head[14] == 0 && head[15] == 255);
    }
    f = fopen("b.png", "rb");
    CHECK(f != NULL);
    if (f) {
        CHECK(fread(head, 1, 8, f) == 8 && memcmp(head, "\211PNG\r\n\032\n", 8) == 0);
        fclose(f);
    }

    /* destroying the current context releases it: GL calls go nowhere again */
    CHECK(softgl_make_current(b) == 1);
    softgl_context_destroy(b);
    CHECK(softgl_get_current() == NULL);
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glGetString(GL_VENDOR) == NULL);
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == 20 * 10 * 4);
    CHECK_PIXEL(img_a, 20, 10, 0, 0, 255, 0, 0, 255);
    softgl_context_destroy(a);
    CHECK(softgl_read_rgba(a, img_a, sizeof img_a) == -1);

    /* many short-lived contexts */
    for (i = 0; i < 50; i++) {
        c = softgl_context_create(16 + i, 16, i % 2 ? SOFTGL_DEPTH : 0);
        CHECK(softgl_make_current(c) == 1);
        glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        CHECK(softgl_read_rgba(c, img_a, sizeof img_a) == (16 + i) * 16 * 4);
        CHECK_PIXEL(img_a, 16 + i, 16, 15 + i, 15, 0, 255, 0, 255);
        softgl_context_destroy(c);
    }
    CHECK(softgl_get_current() == NULL);

    threads();

    printf("offscreen: %d checks passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
