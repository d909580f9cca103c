/*
 * capture_shim.c -- LD_PRELOAD shim that captures the exact frame Mesa rendered.
 *
 * Built by render.sh:  cc -shared -fPIC -O2 capture_shim.c -o capture_shim.so -ldl -lz -lGL -lglut
 *
 * It interposes glutSwapBuffers, glFlush and glFinish. Frames are counted as follows:
 *   - double-buffered window (glutGet(GLUT_WINDOW_DOUBLEBUFFER) != 0): every glutSwapBuffers
 *     call is one frame; at frame N the BACK buffer is read *before* the real swap.
 *     glFlush/glFinish are passed through untouched (freeglut's own glutSwapBuffers calls
 *     glFlush internally, and lecture code often calls glFlush after the swap).
 *   - single-buffered window: every glFlush, glFinish or glutSwapBuffers call made by the
 *     program is one frame; at frame N the FRONT buffer is read *after* the real call.
 * N comes from SOFTGL_CAPTURE_FRAME (default 1). The image is read with glReadPixels
 * (GL_PACK_ALIGNMENT 1, GL_RGB, GL_UNSIGNED_BYTE), flipped so the top row comes first,
 * written as an 8-bit RGB PNG to $SOFTGL_REF_OUT (default "capture.png"), and the process
 * then exit(0)s. Nothing else of the program's behaviour changes.
 *
 * Two more modes, for interact.sh (off unless their variable is set; render.sh sets neither):
 *   - SOFTGL_REF_STREAM=PATH: never exit; at EVERY frame of the program's first window
 *     (swaps drawn into freeglut's menu windows are skipped) the frame is written to PATH
 *     (through PATH.tmp and rename, so a reader never sees half a file), then the number of
 *     frames so far and the size ("12 400x400") to PATH.count (same way); GL pack and read
 *     buffer state is restored after. The X window id of that window (decimal) goes to
 *     PATH.window when it is created.
 *   - SOFTGL_REF_TRACE=PATH: the callbacks the program registers (display, reshape,
 *     keyboard(+up), special(+up), mouse, motion, passive motion, entry, menus, timers) are
 *     wrapped so that every call freeglut makes is appended to PATH as one line, with
 *     glutGetModifiers() for the input callbacks, before the program's callback runs.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>
#include <GL/gl.h>
#include <GL/glut.h>
#include <GL/freeglut_ext.h>
#include <GL/glx.h>

static int frame_count = 0;
static int busy = 0; /* set while inside an intercepted call, so nested calls are not counted */

static void *real(const char *name)
{
    void *p = dlsym(RTLD_NEXT, name);
    if (!p) {
        fprintf(stderr, "capture_shim: cannot find real %s\n", name);
        exit(3);
    }
    return p;
}

static void put32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static void chunk(FILE *f, const char *type, const unsigned char *data, unsigned long len)
{
    unsigned char hdr[8];
    unsigned long crc;
    put32(hdr, len);
    memcpy(hdr + 4, type, 4);
    fwrite(hdr, 1, 8, f);
    if (len)
        fwrite(data, 1, len, f);
    crc = crc32(0L, Z_NULL, 0);
    crc = crc32(crc, (const Bytef *)type, 4);
    if (len)
        crc = crc32(crc, data, (uInt)len);
    put32(hdr, crc);
    fwrite(hdr, 1, 4, f);
}

/* rows: bottom-row-first RGB as glReadPixels returns it. Written top-row-first. */
static int write_png(const char *path, int w, int h, const unsigned char *rows)
{
    static const unsigned char sig[8] = {137, 'P', 'N', 'G', 13, 10, 26, 10};
    unsigned long rawlen = (unsigned long)(w * 3 + 1) * (unsigned long)h;
    unsigned char *raw = malloc(rawlen);
    uLongf zlen = compressBound(rawlen);
    unsigned char *z = malloc(zlen);
    unsigned char ihdr[13];
    FILE *f;
    int y;

    if (!raw || !z)
        return -1;
    for (y = 0; y < h; y++) {
        unsigned char *dst = raw + (unsigned long)y * (w * 3 + 1);
        dst[0] = 0; /* filter: none */
        memcpy(dst + 1, rows + (unsigned long)(h - 1 - y) * w * 3, (size_t)w * 3);
    }
    if (compress2(z, &zlen, raw, rawlen, 9) != Z_OK)
        return -1;
    f = fopen(path, "wb");
    if (!f)
        return -1;
    fwrite(sig, 1, 8, f);
    put32(ihdr, (unsigned long)w);
    put32(ihdr + 4, (unsigned long)h);
    ihdr[8] = 8;  /* bit depth */
    ihdr[9] = 2;  /* colour type: RGB */
    ihdr[10] = 0; /* compression */
    ihdr[11] = 0; /* filter */
    ihdr[12] = 0; /* no interlace */
    chunk(f, "IHDR", ihdr, 13);
    chunk(f, "IDAT", z, zlen);
    chunk(f, "IEND", NULL, 0);
    fclose(f);
    free(raw);
    free(z);
    return 0;
}

static int target_frame(void)
{
    const char *s = getenv("SOFTGL_CAPTURE_FRAME");
    int n = s ? atoi(s) : 1;
    return n > 0 ? n : 1;
}

static void capture_and_exit(GLenum buffer)
{
    const char *out = getenv("SOFTGL_REF_OUT");
    int w = glutGet(GLUT_WINDOW_WIDTH);
    int h = glutGet(GLUT_WINDOW_HEIGHT);
    unsigned char *px;

    if (!out || !*out)
        out = "capture.png";
    if (w <= 0 || h <= 0) {
        fprintf(stderr, "capture_shim: bad window size %dx%d\n", w, h);
        exit(4);
    }
    px = malloc((size_t)w * h * 3);
    if (!px)
        exit(5);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glReadBuffer(buffer);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, px);
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "capture_shim: GL error after glReadPixels\n");
    if (write_png(out, w, h, px) != 0) {
        fprintf(stderr, "capture_shim: cannot write %s\n", out);
        exit(6);
    }
    fprintf(stderr, "capture_shim: frame %d (%s buffer, %dx%d, %s) -> %s\n", frame_count,
            buffer == GL_BACK ? "back" : "front", w, h,
            (const char *)glGetString(GL_RENDERER), out);
    exit(0);
}

static int double_buffered(void)
{
    return glutGet(GLUT_WINDOW_DOUBLEBUFFER) != 0;
}

static int stream_frame(GLenum buffer); /* below */
static int main_window = 0;                /* the first window the program created */
#define MAX_WINDOWS 64
static unsigned char program_window[MAX_WINDOWS]; /* windows made by glutCreateWindow */

static int streaming(void)
{
    const char *s = getenv("SOFTGL_REF_STREAM");
    return s && *s;
}

static int in_main_window(void)
{
    return main_window != 0 && glutGetWindow() == main_window;
}

void glutSwapBuffers(void)
{
    static void (*real_swap)(void);
    if (!real_swap)
        real_swap = (void (*)(void))real("glutSwapBuffers");
    if (busy) {
        real_swap();
        return;
    }
    busy = 1;
    if (streaming()) {
        int db = double_buffered();
        if (db && in_main_window())
            stream_frame(GL_BACK);
        real_swap();
        if (!db && in_main_window())
            stream_frame(GL_FRONT);
    } else if (double_buffered()) {
        if (++frame_count == target_frame())
            capture_and_exit(GL_BACK);
        real_swap();
    } else {
        real_swap();
        if (++frame_count == target_frame())
            capture_and_exit(GL_FRONT);
    }
    busy = 0;
}

static void single_buffer_flush(void (*fn)(void))
{
    if (busy) {
        fn();
        return;
    }
    busy = 1;
    fn();
    if (streaming()) {
        if (!double_buffered() && in_main_window())
            stream_frame(GL_FRONT);
    } else if (!double_buffered() && ++frame_count == target_frame())
        capture_and_exit(GL_FRONT);
    busy = 0;
}

void glFlush(void)
{
    static void (*real_flush)(void);
    if (!real_flush)
        real_flush = (void (*)(void))real("glFlush");
    single_buffer_flush(real_flush);
}

void glFinish(void)
{
    static void (*real_finish)(void);
    if (!real_finish)
        real_finish = (void (*)(void))real("glFinish");
    single_buffer_flush(real_finish);
}

/* ---- stream mode ------------------------------------------------------------------------ */

static int write_text_atomically(const char *path, const char *text)
{
    char tmp[4300];
    FILE *f;
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    f = fopen(tmp, "w");
    if (!f)
        return -1;
    fputs(text, f);
    fclose(f);
    return rename(tmp, path);
}

/* Writes the current frame of the main window to $SOFTGL_REF_STREAM (atomically), then the
 * frame count to $SOFTGL_REF_STREAM.count. Restores the GL state it touches. */
static int stream_frame(GLenum buffer)
{
    const char *out = getenv("SOFTGL_REF_STREAM");
    char tmp[4200], count_path[4200], count[64];
    int w = glutGet(GLUT_WINDOW_WIDTH);
    int h = glutGet(GLUT_WINDOW_HEIGHT);
    GLint align, row_length, skip_rows, skip_pixels, read_buffer;
    unsigned char *px;

    frame_count++;
    if (w <= 0 || h <= 0)
        return -1;
    px = malloc((size_t)w * h * 3);
    if (!px)
        exit(5);
    glGetIntegerv(GL_PACK_ALIGNMENT, &align);
    glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length);
    glGetIntegerv(GL_PACK_SKIP_ROWS, &skip_rows);
    glGetIntegerv(GL_PACK_SKIP_PIXELS, &skip_pixels);
    glGetIntegerv(GL_READ_BUFFER, &read_buffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glReadBuffer(buffer);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, px);
    if (glGetError() != GL_NO_ERROR)
        fprintf(stderr, "capture_shim: GL error after glReadPixels\n");
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    glPixelStorei(GL_PACK_ROW_LENGTH, row_length);
    glPixelStorei(GL_PACK_SKIP_ROWS, skip_rows);
    glPixelStorei(GL_PACK_SKIP_PIXELS, skip_pixels);
    glReadBuffer((GLenum)read_buffer);

    snprintf(tmp, sizeof tmp, "%s.tmp", out);
    if (write_png(tmp, w, h, px) != 0 || rename(tmp, out) != 0) {
        fprintf(stderr, "capture_shim: cannot write %s\n", out);
        exit(6);
    }
    free(px);
    snprintf(count_path, sizeof count_path, "%s.count", out);
    snprintf(count, sizeof count, "%d %dx%d\n", frame_count, w, h);
    write_text_atomically(count_path, count);
    return 0;
}

int glutCreateWindow(const char *title)
{
    static int (*real_create)(const char *);
    int id;
    if (!real_create)
        real_create = (int (*)(const char *))real("glutCreateWindow");
    id = real_create(title);
    if (!main_window)
        main_window = id;
    if (id > 0 && id < MAX_WINDOWS)
        program_window[id] = 1;
    if (streaming() && id == main_window) {
        /* freeglut has just made the new window's context current: its GLX drawable is the
         * X window, which interact.sh drives with xdotool. */
        char path[4200], text[64];
        snprintf(path, sizeof path, "%s.window", getenv("SOFTGL_REF_STREAM"));
        snprintf(text, sizeof text, "%lu\n", (unsigned long)glXGetCurrentDrawable());
        write_text_atomically(path, text);
    }
    return id;
}

/* ---- trace mode ------------------------------------------------------------------------- */

static FILE *trace_file(void)
{
    static FILE *f;
    static int tried;
    if (!tried) {
        const char *p = getenv("SOFTGL_REF_TRACE");
        tried = 1;
        if (p && *p) {
            f = fopen(p, "a"); /* O_APPEND: interact.sh appends its step lines to it too */
            if (!f)
                fprintf(stderr, "capture_shim: cannot open trace %s\n", p);
        }
    }
    return f;
}

static void trace(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void trace(const char *fmt, ...)
{
    FILE *f = trace_file();
    va_list ap;
    if (!f)
        return;
    va_start(ap, fmt);
    vfprintf(f, fmt, ap);
    va_end(ap);
    fputc('\n', f);
    fflush(f);
}

static const char *mods_text(void)
{
    static char buf[32];
    int m = glutGetModifiers();
    snprintf(buf, sizeof buf, "%s%s%s%s", m & GLUT_ACTIVE_SHIFT ? "+shift" : "",
             m & GLUT_ACTIVE_CTRL ? "+ctrl" : "", m & GLUT_ACTIVE_ALT ? "+alt" : "",
             m ? "" : "none");
    return buf[0] == '+' ? buf + 1 : buf;
}

static const char *key_text(unsigned char k)
{
    static char buf[16];
    if (k >= 33 && k < 127)
        snprintf(buf, sizeof buf, "'%c'", k);
    else
        snprintf(buf, sizeof buf, "%d", k);
    return buf;
}

/* Callbacks are per window, and freeglut registers its own for its menu windows (through
 * these same functions), so the program's callbacks are kept per window id and looked up
 * with glutGetWindow() (freeglut makes the window current before calling). Only calls into
 * windows the program made with glutCreateWindow are traced; lines for a window other than
 * the first start with "[window N] ". */
static int traced_window(int *id)
{
    *id = glutGetWindow();
    return *id > 0 && *id < MAX_WINDOWS && program_window[*id];
}

#define TRACE_WINDOW(id)                                                                     \
    do {                                                                                     \
        if ((id) != main_window)                                                             \
            trace_prefix(id);                                                                \
    } while (0)

static char prefix[32];
static void trace_prefix(int id) { snprintf(prefix, sizeof prefix, "[window %d] ", id); }

/* REG declares the interposed registration function `name` for callbacks of type `type`,
 * keeping them in `saved[window]` and registering `wrapper` in their place. */
#define REG(name, type, wrapper, saved)                                                      \
    static type saved[MAX_WINDOWS];                                                          \
    void name(type cb)                                                                       \
    {                                                                                        \
        static void (*real_reg)(type);                                                       \
        int id = glutGetWindow();                                                            \
        if (!real_reg)                                                                       \
            real_reg = (void (*)(type))real(#name);                                          \
        if (!trace_file() || !cb || id <= 0 || id >= MAX_WINDOWS) {                          \
            if (id > 0 && id < MAX_WINDOWS)                                                  \
                saved[id] = NULL;                                                            \
            real_reg(cb);                                                                    \
            return;                                                                          \
        }                                                                                    \
        saved[id] = cb;                                                                      \
        real_reg(wrapper);                                                                   \
    }

/* WRAP defines `wrapper`: finds the program's callback, traces, calls it. */
#define WRAP(wrapper, saved, params, args, fmt, ...)                                         \
    static void wrapper params                                                               \
    {                                                                                        \
        int id;                                                                              \
        if (traced_window(&id)) {                                                            \
            prefix[0] = 0;                                                                   \
            TRACE_WINDOW(id);                                                                \
            trace("%s" fmt, prefix, __VA_ARGS__);                                            \
        }                                                                                    \
        saved[id] args;                                                                      \
    }

typedef void (*cb_void)(void);
typedef void (*cb_ii)(int, int);
typedef void (*cb_i)(int);
typedef void (*cb_key)(unsigned char, int, int);
typedef void (*cb_iii)(int, int, int);
typedef void (*cb_iiii)(int, int, int, int);

static void w_display(void);
static void w_reshape(int, int);
static void w_keyboard(unsigned char, int, int);
static void w_keyboard_up(unsigned char, int, int);
static void w_special(int, int, int);
static void w_special_up(int, int, int);
static void w_mouse(int, int, int, int);
static void w_motion(int, int);
static void w_passive(int, int);
static void w_entry(int);

REG(glutDisplayFunc, cb_void, w_display, u_display)
REG(glutReshapeFunc, cb_ii, w_reshape, u_reshape)
REG(glutKeyboardFunc, cb_key, w_keyboard, u_keyboard)
REG(glutKeyboardUpFunc, cb_key, w_keyboard_up, u_keyboard_up)
REG(glutSpecialFunc, cb_iii, w_special, u_special)
REG(glutSpecialUpFunc, cb_iii, w_special_up, u_special_up)
REG(glutMouseFunc, cb_iiii, w_mouse, u_mouse)
REG(glutMotionFunc, cb_ii, w_motion, u_motion)
REG(glutPassiveMotionFunc, cb_ii, w_passive, u_passive)
REG(glutEntryFunc, cb_i, w_entry, u_entry)

WRAP(w_display, u_display, (void), (), "display%s", "")
WRAP(w_reshape, u_reshape, (int w, int h), (w, h), "reshape %d %d", w, h)
WRAP(w_keyboard, u_keyboard, (unsigned char k, int x, int y), (k, x, y),
     "keyboard %s %d %d mods=%s", key_text(k), x, y, mods_text())
WRAP(w_keyboard_up, u_keyboard_up, (unsigned char k, int x, int y), (k, x, y),
     "keyboard-up %s %d %d mods=%s", key_text(k), x, y, mods_text())
WRAP(w_special, u_special, (int k, int x, int y), (k, x, y), "special %d %d %d mods=%s", k, x,
     y, mods_text())
WRAP(w_special_up, u_special_up, (int k, int x, int y), (k, x, y),
     "special-up %d %d %d mods=%s", k, x, y, mods_text())
WRAP(w_mouse, u_mouse, (int b, int s, int x, int y), (b, s, x, y), "mouse %d %s %d %d mods=%s",
     b, s == GLUT_DOWN ? "down" : "up", x, y, mods_text())
WRAP(w_motion, u_motion, (int x, int y), (x, y), "motion %d %d mods=%s", x, y, mods_text())
WRAP(w_passive, u_passive, (int x, int y), (x, y), "passive %d %d mods=%s", x, y, mods_text())
WRAP(w_entry, u_entry, (int s), (s), "entry %s", s == GLUT_ENTERED ? "entered" : "left")

/* Menus: one callback per menu; the wrapper finds it through glutGetMenu() (freeglut makes
 * the chosen entry's menu current before calling it). */
#define MAX_TRACED_MENUS 64
static cb_i menu_callbacks[MAX_TRACED_MENUS];

static void w_menu(int value)
{
    int id = glutGetMenu();
    trace("menu %d value %d", id, value);
    if (id > 0 && id < MAX_TRACED_MENUS && menu_callbacks[id])
        menu_callbacks[id](value);
}

int glutCreateMenu(void (*cb)(int))
{
    static int (*real_create_menu)(void (*)(int));
    int id;
    if (!real_create_menu)
        real_create_menu = (int (*)(void (*)(int)))real("glutCreateMenu");
    if (!trace_file() || !cb)
        return real_create_menu(cb);
    id = real_create_menu(w_menu);
    if (id > 0 && id < MAX_TRACED_MENUS)
        menu_callbacks[id] = cb;
    else
        fprintf(stderr, "capture_shim: menu %d not traced\n", id);
    return id;
}

/* Timers: the wrapper gets a slot number in place of the value. */
#define TIMER_SLOTS 1024
static struct {
    cb_i cb;
    int value;
} timers[TIMER_SLOTS];
static unsigned next_timer;

static void w_timer(int slot)
{
    cb_i cb = timers[slot].cb;
    int value = timers[slot].value;
    timers[slot].cb = NULL;
    trace("timer value %d", value);
    cb(value);
}

void glutTimerFunc(unsigned int ms, void (*cb)(int), int value)
{
    static void (*real_timer)(unsigned int, void (*)(int), int);
    unsigned i;
    if (!real_timer)
        real_timer = (void (*)(unsigned int, void (*)(int), int))real("glutTimerFunc");
    if (!trace_file() || !cb) {
        real_timer(ms, cb, value);
        return;
    }
    for (i = 0; i < TIMER_SLOTS; i++) {
        unsigned slot = (next_timer + i) % TIMER_SLOTS;
        if (!timers[slot].cb) {
            timers[slot].cb = cb;
            timers[slot].value = value;
            next_timer = slot + 1;
            real_timer(ms, w_timer, (int)slot);
            return;
        }
    }
    fprintf(stderr, "capture_shim: too many pending timers to trace\n");
    real_timer(ms, cb, value);
}
