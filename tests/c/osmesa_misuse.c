/*
 * osmesa_misuse.c -- softgl's OSMesa where Mesa's crashes or has no counterpart: NULL,
 * made-up and destroyed contexts in every call, calls with no context current, NULL
 * output pointers; OSMesa contexts mixed with softgl_* contexts (softgl.h); a context
 * current on another thread. Every call must fail (or succeed) as src/ffi/osmesa.rs says,
 * without crashing. tests/osmesa.rs runs it against softgl alone; it prints
 * "osmesa_misuse: N checks passed" and exits 0, or exits 1 naming each failed check.
 */
#define _POSIX_C_SOURCE 200809L
#include <GL/osmesa.h>
#include <softgl.h>
#include <pthread.h>
#include <stdio.h>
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

static unsigned char buf[8 * 4 * 4], buf2[8 * 4 * 4];

/* The first pixel of an RGBA buffer is (r, g, b, a). */
static int first_pixel(const unsigned char *b, int r, int g, int bl, int a)
{
    return b[0] == r && b[1] == g && b[2] == bl && b[3] == a;
}

static void clear(float r, float g, float b)
{
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static OSMesaContext shared;
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t cond = PTHREAD_COND_INITIALIZER;
static int stage;

static void wait_stage(int s)
{
    pthread_mutex_lock(&lock);
    while (stage < s)
        pthread_cond_wait(&cond, &lock);
    pthread_mutex_unlock(&lock);
}

static void set_stage(int s)
{
    pthread_mutex_lock(&lock);
    stage = s;
    pthread_cond_broadcast(&cond);
    pthread_mutex_unlock(&lock);
}

static void *other_thread(void *arg)
{
    (void)arg;
    CHECK(OSMesaMakeCurrent(shared, buf2, GL_UNSIGNED_BYTE, 8, 4));
    clear(0, 0, 1);
    set_stage(1);
    wait_stage(2);
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    CHECK(first_pixel(buf2, 0, 0, 255, 255));
    set_stage(3);
    return NULL;
}

int main(void)
{
    OSMesaContext a, b, dead;
    SoftglContext *s;
    GLint w, h, f, v;
    void *p;
    unsigned char px[8 * 4 * 4];
    pthread_t thread;

    /* --- No context current. */
    CHECK(OSMesaGetCurrentContext() == NULL);
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 4);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    v = -7;
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    CHECK(v == -7);
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    CHECK(v == -7);
    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    CHECK(v == 0);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, NULL);
    OSMesaColorClamp(GL_TRUE);
    glFlush();
    glFinish();

    /* --- NULL and made-up contexts. */
    w = h = f = 5;
    p = &w;
    CHECK(!OSMesaGetDepthBuffer(NULL, &w, &h, &f, &p));
    CHECK(w == 0 && h == 0 && f == 0 && p == NULL);
    CHECK(!OSMesaGetDepthBuffer(NULL, NULL, NULL, NULL, NULL));
    w = h = f = 5;
    p = &w;
    CHECK(!OSMesaGetColorBuffer(NULL, &w, &h, &f, &p));
    CHECK(w == 0 && h == 0 && f == 0 && p == NULL);
    CHECK(!OSMesaGetColorBuffer((OSMesaContext)(size_t)0x12345, NULL, NULL, NULL, NULL));
    CHECK(!OSMesaMakeCurrent((OSMesaContext)(size_t)0x12345, buf, GL_UNSIGNED_BYTE, 8, 4));
    OSMesaDestroyContext((OSMesaContext)(size_t)0x12345);
    OSMesaPostprocess(NULL, "pp_celshade", 1);
    CHECK(OSMesaGetProcAddress(NULL) == NULL);
    CHECK(OSMesaCreateContext(OSMESA_RGBA, (OSMesaContext)(size_t)0x12345) == NULL);

    /* --- NULL attribute list: the defaults. A context as sharelist (nothing to share). */
    a = OSMesaCreateContextAttribs(NULL, NULL);
    CHECK(a != NULL);
    b = OSMesaCreateContext(OSMESA_RGBA, a);
    CHECK(b != NULL);
    OSMesaPostprocess(a, NULL, 1);
    OSMesaPostprocess(a, "pp_celshade", 0);

    /* --- Before the first OSMesaMakeCurrent. */
    w = 5;
    CHECK(!OSMesaGetDepthBuffer(b, &w, NULL, NULL, NULL));
    CHECK(w == 0);

    /* --- The depth copy after a size change: a new one, the old one still readable. */
    {
        static unsigned char big[16 * 8 * 4];
        void *old_copy = NULL, *new_copy = NULL;
        OSMesaContext d = OSMesaCreateContext(OSMESA_RGBA, NULL);
        CHECK(OSMesaMakeCurrent(d, buf, GL_UNSIGNED_BYTE, 8, 4));
        glClearDepth(0.5);
        glClear(GL_DEPTH_BUFFER_BIT);
        CHECK(OSMesaGetDepthBuffer(d, &w, &h, &f, &old_copy));
        CHECK(w == 8 && h == 4 && f == 4 && ((GLuint *)old_copy)[31] == 0x800000);
        CHECK(OSMesaMakeCurrent(d, big, GL_UNSIGNED_BYTE, 16, 8));
        glClearDepth(0.25);
        glClear(GL_DEPTH_BUFFER_BIT);
        glFinish();
        CHECK(OSMesaGetDepthBuffer(d, &w, &h, &f, &new_copy));
        CHECK(w == 16 && h == 8 && new_copy != old_copy);
        CHECK(((GLuint *)new_copy)[16 * 8 - 1] == 0x400000);
        CHECK(((GLuint *)old_copy)[31] == 0x800000);
        OSMesaDestroyContext(d);
    }

    /* --- Destroyed contexts. */
    dead = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(OSMesaMakeCurrent(dead, buf, GL_UNSIGNED_BYTE, 8, 4));
    OSMesaDestroyContext(dead);
    CHECK(OSMesaGetCurrentContext() == NULL);
    CHECK(!OSMesaMakeCurrent(dead, buf, GL_UNSIGNED_BYTE, 8, 4));
    CHECK(!OSMesaGetDepthBuffer(dead, &w, &h, &f, &p));
    CHECK(!OSMesaGetColorBuffer(dead, &w, &h, &f, &p));
    OSMesaDestroyContext(dead);
    OSMesaPostprocess(dead, "pp_celshade", 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* --- OSMesa and softgl_* contexts. */
    s = softgl_context_create(8, 4, SOFTGL_DEPTH);
    CHECK(s != NULL);
    CHECK(!OSMesaMakeCurrent((OSMesaContext)s, buf, GL_UNSIGNED_BYTE, 8, 4));
    memset(buf, 0xAA, sizeof buf);
    CHECK(OSMesaMakeCurrent(b, buf, GL_UNSIGNED_BYTE, 8, 4));
    clear(1, 0, 0);
    /* Making a softgl context current flushes the OSMesa context's frame out. */
    CHECK(softgl_make_current(s));
    CHECK(first_pixel(buf, 255, 0, 0, 255));
    CHECK(OSMesaGetCurrentContext() == NULL);
    CHECK(softgl_get_current() == s);
    clear(0, 1, 0);
    /* OSMesaMakeCurrent(NULL, NULL) leaves a softgl context alone. */
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    CHECK(softgl_get_current() == s);
    glFinish();
    CHECK(first_pixel(buf, 255, 0, 0, 255));
    CHECK(OSMesaMakeCurrent(b, buf, GL_UNSIGNED_BYTE, 8, 4));
    CHECK(OSMesaGetCurrentContext() == b);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(first_pixel(px, 255, 0, 0, 255));
    CHECK(softgl_read_rgba(s, px, sizeof px) == (int)sizeof px);
    CHECK(first_pixel(px, 0, 255, 0, 255));
    CHECK(OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    CHECK(softgl_get_current() == NULL);
    softgl_context_destroy(s);
    /* An OSMesa context is a softgl context: softgl_context_destroy destroys it too. */
    dead = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(OSMesaMakeCurrent(dead, buf, GL_UNSIGNED_BYTE, 8, 4));
    softgl_context_destroy((SoftglContext *)dead);
    CHECK(OSMesaGetCurrentContext() == NULL);
    CHECK(!OSMesaMakeCurrent(dead, buf, GL_UNSIGNED_BYTE, 8, 4));
    OSMesaDestroyContext(dead);
    CHECK(!OSMesaGetColorBuffer(dead, &w, &h, &f, &p));

    /* --- A context current on another thread cannot be made current here. */
    shared = OSMesaCreateContext(OSMESA_RGBA, NULL);
    CHECK(pthread_create(&thread, NULL, other_thread, NULL) == 0);
    wait_stage(1);
    CHECK(!OSMesaMakeCurrent(shared, buf, GL_UNSIGNED_BYTE, 8, 4));
    CHECK(!OSMesaGetDepthBuffer(shared, &w, &h, &f, &p));
    OSMesaDestroyContext(shared);
    set_stage(2);
    wait_stage(3);
    pthread_join(thread, NULL);
    CHECK(OSMesaMakeCurrent(shared, buf, GL_UNSIGNED_BYTE, 8, 4));
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    CHECK(first_pixel(px, 0, 0, 255, 255));
    OSMesaDestroyContext(shared);
    OSMesaDestroyContext(a);
    OSMesaDestroyContext(b);

    printf("osmesa_misuse: %d checks passed\n", passed);
    return failed ? 1 : 0;
}
