/* softgl: <GL/GLUT.h> is <GL/glut.h>. */
#ifndef SOFTGL_FWD_GL_GLUT_h
#define SOFTGL_FWD_GL_GLUT_h
#include "glut.h"
#endif
