/* softgl: <gl/freeglut.h> is <GL/freeglut.h>. */
#ifndef SOFTGL_FWD_gl_freeglut_h
#define SOFTGL_FWD_gl_freeglut_h
#include "../GL/freeglut.h"
#endif
