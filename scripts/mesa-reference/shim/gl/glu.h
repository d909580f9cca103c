/* See glut.h beside this file. */
#include <GL/glu.h>
