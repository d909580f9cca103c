/* softgl: <gl/Glu.h> is <GL/glu.h>. */
#ifndef SOFTGL_FWD_gl_Glu_h
#define SOFTGL_FWD_gl_Glu_h
#include "../GL/glu.h"
#endif
