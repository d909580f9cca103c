/* softgl: <GL/GL.h> is <GL/gl.h>. */
#ifndef SOFTGL_FWD_GL_GL_h
#define SOFTGL_FWD_GL_GL_h
#include "gl.h"
#endif
