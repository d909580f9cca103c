/* softgl: <OpenGL/gl.h> is <GL/gl.h>. */
#ifndef SOFTGL_FWD_OpenGL_gl_h
#define SOFTGL_FWD_OpenGL_gl_h
#include "../GL/gl.h"
#endif
