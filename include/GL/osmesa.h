/*
 * softgl - GL/osmesa.h: Mesa's off-screen rendering interface (OSMesa).
 *
 * Copyright (c) the softgl authors.
 *
 * Permission is hereby granted, free of charge, to any person obtaining a
 * copy of this software and associated documentation files (the "Software"),
 * to deal in the Software without restriction, including without limitation
 * the rights to use, copy, modify, merge, publish, distribute, sublicense,
 * and/or sell copies of the Software, and to permit persons to whom the
 * Software is furnished to do so, subject to the following conditions:
 *
 * The above copyright notice and this permission notice shall be included
 * in all copies or substantial portions of the Software.
 *
 * THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS
 * OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
 * FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT.  IN NO EVENT SHALL
 * THE AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR
 * OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE,
 * ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR
 * OTHER DEALINGS IN THE SOFTWARE.
 */

/*
 * The OSMesa interface of Mesa's <GL/osmesa.h> (version 11.2): the same
 * macros with the same values, the same types and the same prototypes, so
 * that a program written for Mesa's OSMesa compiles unchanged and renders
 * into its own buffer with softgl (link with -lsoftgl).
 *
 * softgl renders into its own framebuffer and copies the frame into the
 * buffer given to OSMesaMakeCurrent at glFlush and glFinish, and when another
 * context is made current, if anything was drawn since the last copy, as
 * Mesa's gallium OSMesa does. Buffer formats:
 * OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB and OSMESA_BGR with
 * GL_UNSIGNED_BYTE, OSMESA_RGB_565 with GL_UNSIGNED_SHORT_5_6_5, and (as
 * Mesa, in RGBA or RGB order, holding 8-bit values) OSMESA_RGBA, OSMESA_BGRA,
 * OSMESA_ARGB and OSMESA_RGB with GL_UNSIGNED_SHORT or GL_FLOAT. The depth
 * buffer is 24-bit (OSMesaGetDepthBuffer: 4 bytes a value, the depth in the
 * low 24 bits); there is no stencil or accumulation buffer yet.
 * src/ffi/osmesa.rs documents every function, and where softgl differs.
 *
 * This file is C89 (no // comments) and C++ clean. tests/headers.rs checks
 * the values, the prototypes and the exports against Mesa's header.
 */

#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* The format parameter of OSMesaCreateContext(). */
#define OSMESA_COLOR_INDEX	GL_COLOR_INDEX
#define OSMESA_RGBA		GL_RGBA
#define OSMESA_BGRA		0x1
#define OSMESA_ARGB		0x2
#define OSMESA_RGB		GL_RGB
#define OSMESA_BGR		0x4
#define OSMESA_RGB_565		0x5

/* OSMesaPixelStore() parameters. */
#define OSMESA_ROW_LENGTH	0x10
#define OSMESA_Y_UP		0x11

/* Accepted by OSMesaGetIntegerv. */
#define OSMESA_WIDTH		0x20
#define OSMESA_HEIGHT		0x21
#define OSMESA_FORMAT		0x22
#define OSMESA_TYPE		0x23
#define OSMESA_MAX_WIDTH	0x24
#define OSMESA_MAX_HEIGHT	0x25

/* Accepted in OSMesaCreateContextAttribs's attribute list. */
#define OSMESA_DEPTH_BITS            0x30
#define OSMESA_STENCIL_BITS          0x31
#define OSMESA_ACCUM_BITS            0x32
#define OSMESA_PROFILE               0x33
#define OSMESA_CORE_PROFILE          0x34
#define OSMESA_COMPAT_PROFILE        0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

typedef struct osmesa_context *OSMesaContext;

/*
 * A function of any parameters, as Mesa declares it: in C an old-style
 * (non-prototype) declaration, which -Wstrict-prototypes would point out.
 */
#if defined(__GNUC__) && !defined(__cplusplus)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstrict-prototypes"
#endif
typedef void (*OSMESAproc)();
#if defined(__GNUC__) && !defined(__cplusplus)
#pragma GCC diagnostic pop
#endif

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext (GLenum format, OSMesaContext sharelist);
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt (GLenum format, GLint depthBits, GLint stencilBits, GLint accumBits, OSMesaContext sharelist);
GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs (const int *attribList, OSMesaContext sharelist);
GLAPI void GLAPIENTRY OSMesaDestroyContext (OSMesaContext ctx);
GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent (OSMesaContext ctx, void *buffer, GLenum type, GLsizei width, GLsizei height);
GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext (void);
GLAPI void GLAPIENTRY OSMesaPixelStore (GLint pname, GLint value);
GLAPI void GLAPIENTRY OSMesaGetIntegerv (GLint pname, GLint *value);
GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer (OSMesaContext c, GLint *width, GLint *height, GLint *bytesPerValue, void **buffer);
GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer (OSMesaContext c, GLint *width, GLint *height, GLint *format, void **buffer);
GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress (const char *funcName);
GLAPI void GLAPIENTRY OSMesaColorClamp (GLboolean enable);
GLAPI void GLAPIENTRY OSMesaPostprocess (OSMesaContext osmesa, const char *filter, unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
