/*
 * osmesa_api.c -- what a program written for Mesa's OSMesa can observe of the API, one
 * "key value" line each on stdout: creating contexts (attribute lists included), binding
 * buffers (bad ones too), when pixels reach the buffer, the viewport and scissor on the
 * first and later OSMesaMakeCurrent, OSMesaPixelStore / OSMesaGetIntegerv, the color and
 * depth buffers, OSMesaGetProcAddress, two contexts taking turns, destroying.
 *
 * tests/osmesa.rs builds it against Mesa and against softgl and compares the lines. It
 * avoids what crashes Mesa (NULL contexts in most calls, calls with no current context);
 * osmesa_misuse.c does those against softgl alone.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void out(const char *key, long v)
{
    printf("%s %ld\n", key, v);
}

/* The first pixel of an RGBA buffer, as 0xRRGGBBAA. */
static void px(const char *key, const unsigned char *b)
{
    printf("%s %02x%02x%02x%02x\n", key, b[0], b[1], b[2], b[3]);
}

static void ints(const char *key, GLenum pname)
{
    GLint v[4] = { -7, -7, -7, -7 };
    glGetIntegerv(pname, v);
    printf("%s %d %d %d %d\n", key, v[0], v[1], v[2], v[3]);
}

static void osmesa_int(const char *key, GLint pname)
{
    GLint v = -7;
    OSMesaGetIntegerv(pname, &v);
    out(key, v);
}

static void clear(float r, float g, float b, float a)
{
    glClearColor(r, g, b, a);
    glClear(GL_COLOR_BUFFER_BIT);
}

static OSMesaContext attribs(const char *key, const int *list)
{
    OSMesaContext c = OSMesaCreateContextAttribs(list, NULL);
    out(key, c != NULL);
    return c;
}

static unsigned char buf[16 * 8 * 4], buf2[16 * 8 * 4], buf3[16 * 8 * 4];

int main(void)
{
    OSMesaContext ctx, ctx2, c;
    GLint w, h, f, bpv;
    void *p, *p2;
    unsigned i;

    /* --- Creating. */
    {
        static const int defaults[] = { 0 };
        static const int full[] = { OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 24,
                                    OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS, 0,
                                    OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                                    OSMESA_CONTEXT_MAJOR_VERSION, 1,
                                    OSMESA_CONTEXT_MINOR_VERSION, 1, 0 };
        static const int unknown[] = { 0x99, 1, 0 };
        static const int bad_format[] = { OSMESA_FORMAT, 0x1234, 0 };
        static const int negative_depth[] = { OSMESA_DEPTH_BITS, -1, 0 };
        static const int negative_stencil[] = { OSMESA_STENCIL_BITS, -1, 0 };
        static const int negative_accum[] = { OSMESA_ACCUM_BITS, -1, 0 };
        static const int bad_profile[] = { OSMESA_PROFILE, 0x99, 0 };
        static const int major0[] = { OSMESA_CONTEXT_MAJOR_VERSION, 0, 0 };
        static const int minor_negative[] = { OSMESA_CONTEXT_MINOR_VERSION, -1, 0 };
        static const int core[] = { OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                    OSMESA_CONTEXT_MAJOR_VERSION, 3,
                                    OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
        static const int v21[] = { OSMESA_CONTEXT_MAJOR_VERSION, 2,
                                   OSMESA_CONTEXT_MINOR_VERSION, 1, 0 };
        static const int v9[] = { OSMESA_CONTEXT_MAJOR_VERSION, 9, 0 };
        const struct { const char *key; const int *list; } lists[] = {
            { "attribs_defaults", defaults }, { "attribs_full", full },
            { "attribs_unknown", unknown }, { "attribs_bad_format", bad_format },
            { "attribs_negative_depth", negative_depth },
            { "attribs_negative_stencil", negative_stencil },
            { "attribs_negative_accum", negative_accum },
            { "attribs_bad_profile", bad_profile }, { "attribs_major0", major0 },
            { "attribs_minor_negative", minor_negative }, { "attribs_core_3_2", core },
            { "attribs_2_1", v21 }, { "attribs_9_0", v9 },
        };
        for (i = 0; i < sizeof lists / sizeof lists[0]; i++) {
            c = attribs(lists[i].key, lists[i].list);
            if (c && i == 0) {
                /* The defaults: RGBA, no depth buffer. */
                out("defaults_make", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 2));
                ints("defaults_depth_bits", GL_DEPTH_BITS);
                ints("defaults_alpha_bits", GL_ALPHA_BITS);
                OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            }
            if (c)
                OSMesaDestroyContext(c);
        }
    }
    c = OSMesaCreateContext(0x1234, NULL);
    out("create_bad_format", c != NULL);
    c = OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, NULL);
    out("ext_negative_depth", c != NULL);
    c = OSMesaCreateContextExt(OSMESA_RGBA, 24, -1, 0, NULL);
    out("ext_negative_stencil", c != NULL);
    c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, -1, NULL);
    out("ext_negative_accum", c != NULL);
    c = OSMesaCreateContext(OSMESA_COLOR_INDEX, NULL);
    out("create_color_index", c != NULL);
    if (c) {
        out("make_color_index", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 2));
        OSMesaDestroyContext(c);
    }
    c = OSMesaCreateContext(OSMESA_BGR, NULL);
    out("make_bgr", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 2));
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    out("make_rgba_ushort", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT, 4, 2));
    out("make_rgba_float", OSMesaMakeCurrent(c, buf, GL_FLOAT, 4, 2));
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    c = OSMesaCreateContext(OSMESA_RGB_565, NULL);
    out("make_565_ubyte", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 2));
    out("make_565_565rev", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT_5_6_5_REV, 4, 2));
    out("make_565", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_SHORT_5_6_5, 4, 2));
    ints("565_alpha_bits", GL_ALPHA_BITS);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);

    /* Depth and stencil as asked for (GL_*_BITS and OSMesaGetDepthBuffer). */
    {
        static const int asks[][2] = { { 0, 0 }, { 8, 0 }, { 8, 8 }, { 15, 0 }, { 16, 0 },
                                       { 24, 0 }, { 24, 8 }, { 32, 0 }, { 0, 8 } };
        char key[64];
        for (i = 0; i < sizeof asks / sizeof asks[0]; i++) {
            GLint d = -7, s = -7;
            c = OSMesaCreateContextExt(OSMESA_RGBA, asks[i][0], asks[i][1], 0, NULL);
            OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 4, 2);
            glGetIntegerv(GL_DEPTH_BITS, &d);
            glGetIntegerv(GL_STENCIL_BITS, &s);
            sprintf(key, "ext_%d_%d_depth_bits", asks[i][0], asks[i][1]);
            out(key, d);
            sprintf(key, "ext_%d_%d_stencil_bits", asks[i][0], asks[i][1]);
            out(key, s);
            w = h = bpv = -7;
            p = &w;
            sprintf(key, "ext_%d_%d_get_depth", asks[i][0], asks[i][1]);
            out(key, OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p));
            printf("ext_%d_%d_depth_buffer %d %d %d %d\n", asks[i][0], asks[i][1], w, h,
                   bpv, p != NULL);
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            OSMesaDestroyContext(c);
        }
    }

    /* --- Before any OSMesaMakeCurrent. */
    ctx = OSMesaCreateContext(OSMESA_RGBA, NULL);
    ctx2 = OSMesaCreateContext(OSMESA_RGBA, NULL);
    out("current_none", OSMesaGetCurrentContext() == NULL);
    osmesa_int("none_width", OSMESA_WIDTH);
    osmesa_int("none_height", OSMESA_HEIGHT);
    osmesa_int("none_max_width", OSMESA_MAX_WIDTH);
    osmesa_int("none_max_height", OSMESA_MAX_HEIGHT);
    w = h = f = -7;
    p = &w;
    out("color_buffer_never_current", OSMesaGetColorBuffer(ctx, &w, &h, &f, &p));
    printf("color_buffer_never_current_values %d %d %d %d\n", w, h, f, p != NULL);
    OSMesaPostprocess(ctx, "no-such-filter", 1);

    /* --- Bad bindings change nothing. */
    out("make_null_buffer", OSMesaMakeCurrent(ctx, NULL, GL_UNSIGNED_BYTE, 8, 4));
    out("make_null_ctx", OSMesaMakeCurrent(NULL, buf, GL_UNSIGNED_BYTE, 8, 4));
    out("make_zero_width", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 0, 4));
    out("make_negative_height", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, -1));
    out("make_bad_type", OSMesaMakeCurrent(ctx, buf, 0x1234, 8, 4));
    out("make_565_type", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_SHORT_5_6_5, 8, 4));
    out("current_after_bad", OSMesaGetCurrentContext() == NULL);
    out("release_none", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));

    /* --- Binding. */
    memset(buf, 0xAA, sizeof buf);
    out("make", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 4));
    out("current_is_ctx", OSMesaGetCurrentContext() == ctx);
    ints("viewport", GL_VIEWPORT);
    ints("scissor_box", GL_SCISSOR_BOX);
    ints("draw_buffer", GL_DRAW_BUFFER);
    ints("doublebuffer", GL_DOUBLEBUFFER);
    ints("alpha_bits", GL_ALPHA_BITS);
    ints("depth_bits", GL_DEPTH_BITS);
    ints("stencil_bits", GL_STENCIL_BITS);
    ints("accum_bits", GL_ACCUM_RED_BITS);
    osmesa_int("width", OSMESA_WIDTH);
    osmesa_int("height", OSMESA_HEIGHT);
    osmesa_int("format", OSMESA_FORMAT);
    osmesa_int("type", OSMESA_TYPE);
    osmesa_int("row_length", OSMESA_ROW_LENGTH);
    osmesa_int("y_up", OSMESA_Y_UP);
    osmesa_int("max_width", OSMESA_MAX_WIDTH);
    osmesa_int("max_height", OSMESA_MAX_HEIGHT);
    osmesa_int("bad_pname", 0x99);
    OSMesaPixelStore(OSMESA_Y_UP, 5);
    osmesa_int("y_up_after_5", OSMESA_Y_UP);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    osmesa_int("y_up_after_0", OSMESA_Y_UP);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 10);
    osmesa_int("row_length_after_10", OSMESA_ROW_LENGTH);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -3);
    osmesa_int("row_length_after_negative", OSMESA_ROW_LENGTH);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
    OSMesaPixelStore(0x99, 1);
    osmesa_int("row_length_after_bad_pname", OSMESA_ROW_LENGTH);
    w = h = f = -7;
    p = NULL;
    out("color_buffer", OSMesaGetColorBuffer(ctx, &w, &h, &f, &p));
    printf("color_buffer_values %d %d %d %d\n", w, h, f, p == (void *)buf);
    OSMesaColorClamp(GL_TRUE);
    OSMesaColorClamp(GL_FALSE);
    out("error_after_color_clamp", (long)glGetError());

    /* --- When pixels reach the buffer. */
    px("after_make", buf);
    clear(1, 0, 0, 1);
    px("after_clear", buf);
    glFlush();
    px("after_flush", buf);
    clear(0, 1, 0, 1);
    glFinish();
    px("after_finish", buf);
    clear(0, 0, 1, 1);
    {
        unsigned char rp[4] = { 0, 0, 0, 0 };
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rp);
        px("read_pixels", rp);
    }
    px("after_read_pixels", buf);
    out("remake_same", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 4));
    px("after_remake_same", buf);
    clear(1, 0, 1, 1);
    memset(buf2, 0xBB, sizeof buf2);
    out("make_ctx2", OSMesaMakeCurrent(ctx2, buf2, GL_UNSIGNED_BYTE, 8, 4));
    out("current_is_ctx2", OSMesaGetCurrentContext() == ctx2);
    px("after_switch", buf);
    px("ctx2_after_make", buf2);
    clear(0, 1, 1, 1);
    out("make_ctx_again", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 4));
    px("ctx2_after_switch_back", buf2);
    {
        unsigned char rp[4] = { 0, 0, 0, 0 };
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rp);
        px("ctx_kept_its_frame", rp);
    }
    clear(1, 1, 0, 1);
    out("release", OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    out("current_after_release", OSMesaGetCurrentContext() == NULL);
    px("after_release", buf);
    osmesa_int("released_width", OSMESA_WIDTH);

    /* --- The same context with another buffer, then other sizes. */
    memset(buf3, 0xCC, sizeof buf3);
    out("make_other_buffer", OSMesaMakeCurrent(ctx, buf3, GL_UNSIGNED_BYTE, 8, 4));
    px("other_buffer_after_make", buf3);
    glFinish();
    px("other_buffer_after_finish", buf3);
    px("first_buffer_after_finish", buf);
    glViewport(1, 1, 2, 2);
    out("make_bigger", OSMesaMakeCurrent(ctx, buf3, GL_UNSIGNED_BYTE, 16, 8));
    ints("viewport_bigger", GL_VIEWPORT);
    ints("scissor_box_bigger", GL_SCISSOR_BOX);
    osmesa_int("width_bigger", OSMESA_WIDTH);
    osmesa_int("height_bigger", OSMESA_HEIGHT);
    clear(0.5f, 0.25f, 0.75f, 1);
    glFinish();
    px("bigger_last_pixel", buf3 + (16 * 8 - 1) * 4);
    out("make_smaller", OSMesaMakeCurrent(ctx, buf3, GL_UNSIGNED_BYTE, 2, 2));
    ints("viewport_smaller", GL_VIEWPORT);

    /* --- The depth buffer: a copy made at the first call, refreshed by glFlush/glFinish. */
    out("make_for_depth", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 4));
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    w = h = bpv = -7;
    p = NULL;
    out("get_depth", OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p));
    printf("depth_buffer %d %d %d\n", w, h, bpv);
    out("depth_first", (long)((GLuint *)p)[0]);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    out("depth_before_flush", (long)((GLuint *)p)[0]);
    out("get_depth_again", OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p2));
    out("depth_same_pointer", p2 == p);
    out("depth_after_get_again", (long)((GLuint *)p)[0]);
    glFinish();
    out("depth_after_finish", (long)((GLuint *)p)[0]);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFlush();
    out("depth_after_flush", (long)((GLuint *)p)[0]);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, -0.5f);
    glVertex3f(1, -1, -0.5f);
    glVertex3f(1, 1, 0.5f);
    glVertex3f(-1, 1, 0.5f);
    glEnd();
    glFinish();
    for (i = 0; i < 32; i += 8) {
        char key[32];
        sprintf(key, "depth_ramp_%u", i);
        out(key, (long)((GLuint *)p)[i]);
    }
    /* The context without a depth buffer. */
    c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    out("make_no_depth", OSMesaMakeCurrent(c, buf2, GL_UNSIGNED_BYTE, 8, 4));
    w = h = bpv = -7;
    p = &w;
    out("no_depth_get", OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p));
    printf("no_depth_values %d %d %d %d\n", w, h, bpv, p != NULL);
    OSMesaDestroyContext(c);
    out("current_after_destroying_current", OSMesaGetCurrentContext() == NULL);

    /* --- OSMesaGetProcAddress. */
    {
        /* void (*)(void) is the generic function type (no cast warning). */
        typedef void (*any_fn)(void);
        const struct { const char *name; any_fn f; } fns[] = {
            { "OSMesaCreateContext", (any_fn)OSMesaCreateContext },
            { "OSMesaCreateContextExt", (any_fn)OSMesaCreateContextExt },
            { "OSMesaCreateContextAttribs", (any_fn)OSMesaCreateContextAttribs },
            { "OSMesaDestroyContext", (any_fn)OSMesaDestroyContext },
            { "OSMesaMakeCurrent", (any_fn)OSMesaMakeCurrent },
            { "OSMesaGetCurrentContext", (any_fn)OSMesaGetCurrentContext },
            { "OSMesaPixelStore", (any_fn)OSMesaPixelStore },
            { "OSMesaGetIntegerv", (any_fn)OSMesaGetIntegerv },
            { "OSMesaGetDepthBuffer", (any_fn)OSMesaGetDepthBuffer },
            { "OSMesaGetColorBuffer", (any_fn)OSMesaGetColorBuffer },
            { "OSMesaGetProcAddress", (any_fn)OSMesaGetProcAddress },
            { "OSMesaColorClamp", (any_fn)OSMesaColorClamp },
            { "OSMesaPostprocess", (any_fn)OSMesaPostprocess },
        };
        for (i = 0; i < sizeof fns / sizeof fns[0]; i++) {
            char key[64];
            sprintf(key, "proc_%s", fns[i].name);
            out(key, (any_fn)OSMesaGetProcAddress(fns[i].name) == fns[i].f);
        }
        out("proc_unknown", OSMesaGetProcAddress("OSMesaNoSuchFunction") == NULL);
    }

    /* --- Destroying: the current context's frame is not copied out. */
    memset(buf, 0xAA, sizeof buf);
    out("make_before_destroy", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 4));
    clear(1, 1, 1, 1);
    OSMesaDestroyContext(ctx);
    px("after_destroy", buf);
    out("current_after_destroy", OSMesaGetCurrentContext() == NULL);
    OSMesaDestroyContext(ctx2);
    OSMesaDestroyContext(NULL);

    /* --- Last (Mesa does not check the size, and cannot render into it). */
    c = OSMesaCreateContext(OSMESA_RGBA, NULL);
    out("make_huge", OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16385, 1));
    fflush(stdout);
    return 0;
}
