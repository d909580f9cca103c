/* softgl: <gl/Gl.h> is <GL/gl.h>. */
#ifndef SOFTGL_FWD_gl_Gl_h
#define SOFTGL_FWD_gl_Gl_h
#include "../GL/gl.h"
#endif
