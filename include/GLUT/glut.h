/* softgl: <GLUT/glut.h> is <GL/glut.h>. */
#ifndef SOFTGL_FWD_GLUT_glut_h
#define SOFTGL_FWD_GLUT_glut_h
#include "../GL/glut.h"
#endif
