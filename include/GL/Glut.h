/* softgl: <GL/Glut.h> is <GL/glut.h>. */
#ifndef SOFTGL_FWD_GL_Glut_h
#define SOFTGL_FWD_GL_Glut_h
#include "glut.h"
#endif
