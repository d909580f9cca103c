/* softgl: <gl/Glut.h> is <GL/glut.h>. */
#ifndef SOFTGL_FWD_gl_Glut_h
#define SOFTGL_FWD_gl_Glut_h
#include "../GL/glut.h"
#endif
