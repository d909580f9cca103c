/* softgl: <gl/GL.h> is <GL/gl.h>. */
#ifndef SOFTGL_FWD_gl_GL_h
#define SOFTGL_FWD_gl_GL_h
#include "../GL/gl.h"
#endif
