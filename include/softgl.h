/*
 * softgl's offscreen rendering API: GL contexts with their own framebuffer and no window,
 * for programs that rendered with OSMesa (removed from Mesa 25.1).
 *
 * Create a context, make it current on the calling thread, render with the ordinary GL and
 * GLU calls (GL/gl.h, GL/glu.h), read the pixels back or write an image file, destroy it:
 *
 *     SoftglContext *ctx = softgl_context_create(640, 480, SOFTGL_DEPTH);
 *     unsigned char *rgba = malloc(640 * 480 * 4);
 *     softgl_make_current(ctx);
 *     glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
 *     ... glBegin, glVertex3f, glEnd ...
 *     softgl_read_rgba(ctx, rgba, 640 * 480 * 4);  (or softgl_write_image(ctx, "out.png"))
 *     softgl_context_destroy(ctx);
 *
 * The framebuffer is RGBA8 (alpha reads as 255 without SOFTGL_ALPHA) with, given
 * SOFTGL_DEPTH, a 24-bit depth buffer, given SOFTGL_STENCIL an 8-bit stencil buffer and
 * given SOFTGL_ACCUM an accumulation buffer. A new context is in GL's initial state, with the
 * viewport covering the whole framebuffer.
 *
 * Current context. Each thread has at most one current context, and GL calls go to it.
 * With none (before softgl_make_current, after softgl_make_current(NULL)), GL calls do
 * nothing: glGetError returns 0, glGetString NULL, glGet* leave their output alone.
 * A context is current on one thread at a time; its GL state stays with it across
 * softgl_make_current calls.
 *
 * Threads. Every function can be called from any thread with any handle: handles are
 * checked (they are never reused), so a destroyed or made-up handle is reported on stderr
 * and the call fails, without crashing. A context current on another thread cannot be
 * made current, read, written, resized or destroyed here (the call fails): release it on
 * its thread first with softgl_make_current(NULL). A thread that exits with a context
 * current loses that context's contents; its handle can then only be destroyed.
 *
 * GLUT in the same program. softgl_make_current(ctx) sets the current GLUT window's
 * context aside (glutGetWindow still names the window) and softgl_make_current(NULL)
 * gives it back. GLUT makes a window's context current again, releasing a softgl
 * context that was current (it stays valid), whenever it needs the window's: before
 * glutMainLoop calls a reshape or display callback (not the idle callback), in
 * glutSwapBuffers and in glutCreateWindow. While a softgl context is current, glFlush
 * and glFinish end no GLUT frame (they are the offscreen context's).
 *
 * Failures print a line on stderr starting with "softgl: " and the function's name.
 */

#ifndef SOFTGL_H
#define SOFTGL_H

/* Generated from src/ffi/softgl.rs by build.rs (cbindgen): do not edit.
 * After changing the API: SOFTGL_BLESS=1 cargo test --release --test offscreen */

#include <stddef.h>
#include <GL/gl.h>

/**
 * Flag: a 24-bit depth buffer.
 */
#define SOFTGL_DEPTH 1

/**
 * Flag: double-buffered, for code written for double-buffered windows (GL_DOUBLEBUFFER is
 * true, GL_DRAW_BUFFER and GL_READ_BUFFER start as GL_BACK). The back and the front are
 * separate color buffers (glDrawBuffer and glReadBuffer select them; there is no swap),
 * and softgl_read_rgba and softgl_write_image read the back.
 */
#define SOFTGL_DOUBLE 2

/**
 * Flag: destination alpha (GL_ALPHA_BITS is 8; otherwise 0 and alpha reads as 255).
 */
#define SOFTGL_ALPHA 4

/**
 * Flag: an 8-bit stencil buffer (GL_STENCIL_BITS 8).
 */
#define SOFTGL_STENCIL 8

/**
 * Flag: an accumulation buffer for glAccum (GL_ACCUM_*_BITS 16).
 */
#define SOFTGL_ACCUM 16

/**
 * The largest width and height of a context.
 */
#define SOFTGL_MAX_SIZE 16384

/**
 * An offscreen rendering context (opaque).
 */
typedef struct SoftglContext SoftglContext;

/**
 * A function found by softgl_get_proc_address: cast it to the function's real type.
 */
typedef void (*SoftglProc)(void);

#ifdef __cplusplus
extern "C" {
#endif /* __cplusplus */

/**
 * Creates a context of `width` x `height` pixels (1 to SOFTGL_MAX_SIZE each), black, in
 * GL's initial state; `flags` is 0 or SOFTGL_DEPTH, SOFTGL_DOUBLE, SOFTGL_ALPHA,
 * SOFTGL_STENCIL, SOFTGL_ACCUM or'ed.
 * It is not made current. Returns NULL (with a message) for a bad size or flag.
 */
SoftglContext *softgl_context_create(int width, int height, unsigned int flags);

/**
 * Makes `ctx` the calling thread's current context: GL calls go to it from now on. The
 * context that was current stays as it was, with its owner. NULL releases the current
 * softgl context (the current GLUT window's context, if any, is current again).
 * Returns 1 on success; 0, changing nothing, for a handle that is not a context or a
 * context current on another thread.
 */
int softgl_make_current(SoftglContext *ctx);

/**
 * The calling thread's current softgl context, or NULL (also while a GLUT window's
 * context is current).
 */
SoftglContext *softgl_get_current(void);

/**
 * Destroys a context; its handle is invalid from now on. If it is current on the
 * calling thread, it is released first (as by softgl_make_current(NULL)); any other
 * current context is left alone. NULL is ignored. A context current on another thread
 * is not destroyed (message).
 */
void softgl_context_destroy(SoftglContext *ctx);

/**
 * Resizes the framebuffer to `width` x `height` (1 to SOFTGL_MAX_SIZE each); its contents
 * become black (depth 1.0). GL state is kept, the viewport too: call glViewport. Returns
 * 1 on success, 0 (changing nothing) on failure.
 */
int softgl_context_resize(SoftglContext *ctx, int width, int height);

/**
 * Copies the color buffer (the back of a SOFTGL_DOUBLE context) into `dst` as RGBA8,
 * 4 bytes a pixel, top row first (the order of image files; glReadPixels gives the
 * bottom row first), rows not padded.
 * `len` is the size of `dst`, at least width * height * 4. The context need not be
 * current. Returns the bytes written, or -1 (writing nothing) on failure.
 */
int softgl_read_rgba(SoftglContext *ctx, unsigned char *dst, size_t len);

/**
 * Writes the color buffer (the back of a SOFTGL_DOUBLE context) to `path` as a binary
 * PPM if the name ends in ".ppm" (any case), else as a PNG (8-bit RGB). The context
 * need not be current. Returns 1 on success, 0 on failure.
 */
int softgl_write_image(SoftglContext *ctx, const char *path);

/**
 * softgl's version, "softgl X.Y.Z" (a static string).
 */
const char *softgl_version(void);

/**
 * The entry point of the GL function `name` (as glXGetProcAddress): the functions
 * softgl exports, by their names and by the extension names GL_EXTENSIONS promises
 * (glActiveTextureARB for glActiveTexture...). NULL for any other name, and for NULL.
 */
SoftglProc softgl_get_proc_address(const char *name);

#ifdef __cplusplus
} /* extern "C" */
#endif /* __cplusplus */

#endif  /* SOFTGL_H */
