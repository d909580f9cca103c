/* softgl: <GL/Gl.h> is <GL/gl.h>. */
#ifndef SOFTGL_FWD_GL_Gl_h
#define SOFTGL_FWD_GL_Gl_h
#include "gl.h"
#endif
