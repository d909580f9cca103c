/* softgl: <gl/glu.h> is <GL/glu.h>. */
#ifndef SOFTGL_FWD_gl_glu_h
#define SOFTGL_FWD_gl_glu_h
#include "../GL/glu.h"
#endif
