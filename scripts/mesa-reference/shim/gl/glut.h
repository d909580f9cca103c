/* Lets lecture code's `#include <gl/glut.h>` (a Windows-style path) find the SYSTEM
 * freeglut header. Only put this folder on the include path with -I; it holds no GL/ folder
 * of its own, so <GL/glut.h> below resolves to /usr/include/GL/glut.h. */
#include <GL/glut.h>
