/* softgl: <GL/GLU.h> is <GL/glu.h>. */
#ifndef SOFTGL_FWD_GL_GLU_h
#define SOFTGL_FWD_GL_GLU_h
#include "glu.h"
#endif
