/* softgl: <gl/GLU.h> is <GL/glu.h>. */
#ifndef SOFTGL_FWD_gl_GLU_h
#define SOFTGL_FWD_gl_GLU_h
#include "../GL/glu.h"
#endif
