/*
 * failed_flush.c -- in a single-buffered window a frame ends at glFlush or glFinish. A
 * glFlush or glFinish that fails (between glBegin and glEnd: GL_INVALID_OPERATION, the
 * call ignored) or that has no context (before glutCreateWindow) ends no frame, so the
 * headless capture of frame 1 (tests/bad_input.rs sets SOFTGL_CAPTURE) is the first real
 * one: the blue picture display() draws, written after this program's checks passed.
 * Also: the buffers a single-buffered window without depth does not have.
 */
#include "check.h"

static void display(void)
{
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush(); /* frame 1 */
}

int main(int argc, char **argv)
{
    int one = 1;
    /* argv[1] "inside-only": only the failed calls between glBegin and glEnd. */
    int all = argc < 2 || strcmp(argv[1], "inside-only") != 0;
    if (all) {
        glFlush(); /* no context yet */
        glFinish();
    }
    glutInit(&one, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    if (all) {
        glFlush(); /* still none */
        glFinish();
    }
    glutCreateWindow("failed flush");
    EXPECT_ERR(GL_NO_ERROR);

    /* This window has no back buffer and no depth buffer. */
    glDrawBuffer(GL_BACK);
    EXPECT_ERR(GL_INVALID_OPERATION);
    glReadBuffer(GL_BACK_LEFT);
    EXPECT_ERR(GL_INVALID_OPERATION);
    CHECK_INT(geti(GL_DRAW_BUFFER), GL_FRONT);
    CHECK_INT(geti(GL_READ_BUFFER), GL_FRONT);
    CHECK_INT(geti(GL_DEPTH_BITS), 0);
    {
        float depth[4] = {-1, -1, -1, -1};
        glReadPixels(0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
        EXPECT_ERR(GL_INVALID_OPERATION);
        CHECK_FLOAT(depth[0], -1.0);
    }
    glClear(GL_DEPTH_BUFFER_BIT); /* no depth buffer: nothing to clear, no error */
    EXPECT_ERR(GL_NO_ERROR);

    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glFlush();
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glFinish();
    glEnd();
    EXPECT_ERR(GL_INVALID_OPERATION);

    if (finish() != 0) return 1;
    glutDisplayFunc(display);
    glutMainLoop();
    return 3;
}
