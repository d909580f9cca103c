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
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>
#include <GL/gl.h>
#include <GL/glut.h>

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
    if (double_buffered()) {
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
    if (!double_buffered() && ++frame_count == target_frame())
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
