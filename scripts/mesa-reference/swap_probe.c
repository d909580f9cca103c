/* swap_probe.c -- what a buffer swap leaves in the front and back buffers, and what
 * drawing into GL_FRONT, GL_FRONT_AND_BACK and GL_NONE does: prints pixel (10, 10) of
 * each buffer after each step. Not a test; the record of what Mesa does, for softgl's
 * choices (src/context/mod.rs, Context::swap_buffers):
 *
 *   cc scripts/mesa-reference/swap_probe.c -o /tmp/swap_probe -lglut -lGL
 *   LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe xvfb-run -a ./swap_probe
 *
 * Mesa 22.3.6 llvmpipe under Xvfb: the back keeps its content at a swap; drawing into the
 * front leaves the back alone; GL_FRONT_AND_BACK writes both, GL_NONE neither. Reading
 * GL_FRONT after a swap does not give the swapped frame: Mesa reads its own copy of the
 * front (black before anything is drawn into it), which swaps do not update. GL says the
 * front is then the frame shown; softgl follows GL there.
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
static void rd(const char *what, GLenum buf) {
    unsigned char p[4];
    glReadBuffer(buf);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("%-40s %s: %3d %3d %3d\n", what, buf == GL_FRONT ? "FRONT" : "BACK ", p[0], p[1], p[2]);
}
static void display(void) {
    glClearColor(1, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT);
    rd("red drawn to back, before swap", GL_BACK);
    rd("red drawn to back, before swap", GL_FRONT);
    glutSwapBuffers();
    rd("after swap 1", GL_BACK);
    rd("after swap 1", GL_FRONT);
    glDrawBuffer(GL_FRONT);
    glClearColor(0, 1, 0, 1); glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    rd("green cleared in front + flush", GL_FRONT);
    rd("green cleared in front + flush", GL_BACK);
    glDrawBuffer(GL_BACK);
    glClearColor(0, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT);
    rd("blue in back, before swap 2", GL_FRONT);
    glutSwapBuffers();
    rd("after swap 2", GL_BACK);
    rd("after swap 2", GL_FRONT);
    glDrawBuffer(GL_FRONT);
    glClearColor(1, 1, 0, 1); glClear(GL_COLOR_BUFFER_BIT);
    glDrawBuffer(GL_BACK);
    glutSwapBuffers();
    rd("yellow front, nothing drawn, swap 3", GL_BACK);
    rd("yellow front, nothing drawn, swap 3", GL_FRONT);
    glDrawBuffer(GL_FRONT_AND_BACK);
    glClearColor(1, 0, 1, 1); glClear(GL_COLOR_BUFFER_BIT);
    rd("magenta FRONT_AND_BACK", GL_BACK);
    rd("magenta FRONT_AND_BACK", GL_FRONT);
    glDrawBuffer(GL_NONE);
    glClearColor(1, 1, 1, 1); glClear(GL_COLOR_BUFFER_BIT);
    rd("white NONE", GL_BACK);
    rd("white NONE", GL_FRONT);
    glDrawBuffer(GL_BACK);
    glClearColor(0, 1, 1, 1); glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    glutSwapBuffers();
    rd("cyan back, swap, swap", GL_BACK);
    rd("cyan back, swap, swap", GL_FRONT);
    printf("err %x\n", glGetError());
    exit(0);
}
int main(int argc, char **argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(64, 64);
    glutCreateWindow("probe");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
