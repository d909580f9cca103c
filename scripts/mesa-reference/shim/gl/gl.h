/* See glut.h beside this file. */
#include <GL/gl.h>
