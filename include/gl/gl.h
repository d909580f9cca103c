/* softgl: <gl/gl.h> is <GL/gl.h>. */
#ifndef SOFTGL_FWD_gl_gl_h
#define SOFTGL_FWD_gl_gl_h
#include "../GL/gl.h"
#endif
