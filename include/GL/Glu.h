/* softgl: <GL/Glu.h> is <GL/glu.h>. */
#ifndef SOFTGL_FWD_GL_Glu_h
#define SOFTGL_FWD_GL_Glu_h
#include "glu.h"
#endif
