/* softgl: <gl/GLUT.h> is <GL/glut.h>. */
#ifndef SOFTGL_FWD_gl_GLUT_h
#define SOFTGL_FWD_gl_GLUT_h
#include "../GL/glut.h"
#endif
