/* When a headless run ends (SOFTGL_CAPTURE, SOFTGL_CAPTURE_FRAME, or the default first
 * frame): the frame is captured at its swap (or flush), and the run ends when the
 * callback returns to GLUT's loop, so code after the swap runs; a program that leaves the
 * loop itself, exits, or never enters the loop ends as it says. tests/run_end.rs runs each
 * variant (argv[1]) and checks what it printed, its exit status and the capture. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *variant = "";
static int frames = 0;

static void say(const char *what)
{
    printf("%s\n", what);
    fflush(stdout);
}

/* Clears to a color that tells the frame number (frame n: red n * 40). */
static void draw_frame(void)
{
    frames++;
    glClearColor(frames * 40 / 255.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void probe(void)
{
    unsigned char p[4] = {0, 0, 0, 0};
    glReadPixels(5, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    printf("frame %d read after the swap: %d %d %d\n", frames, p[0], p[1], p[2]);
    fflush(stdout);
}

static void display(void)
{
    draw_frame();
    if (strcmp(variant, "single") == 0) {
        glFlush();
        probe();
        return;
    }
    glutSwapBuffers();
    probe();
    if (strcmp(variant, "leave-returns") == 0 || strcmp(variant, "leave-exit") == 0) {
        say("leaving the loop");
        glutLeaveMainLoop();
    } else if (strcmp(variant, "destroy") == 0) {
        glutDestroyWindow(glutGetWindow());
        say("window destroyed");
        return;
    } else if (strcmp(variant, "exit-in-callback") == 0) {
        say("exit(4)");
        exit(4);
    }
    glutPostRedisplay(); /* more frames than the one captured */
    say("display returns");
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc > 1)
        variant = argv[1];
    glutInitDisplayMode(strcmp(variant, "single") == 0 ? GLUT_SINGLE | GLUT_RGB
                                                        : GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 48);
    glutCreateWindow("run_end");
    glutDisplayFunc(display);
    if (strcmp(variant, "leave-returns") == 0 || strcmp(variant, "destroy") == 0)
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    if (strcmp(variant, "no-loop") == 0) {
        draw_frame();
        glutSwapBuffers();
        probe();
        say("main returns 5 without entering the loop");
        return 5;
    }
    if (strcmp(variant, "swap-then-loop") == 0) {
        draw_frame();
        glutSwapBuffers();
        say("entering the loop");
    }
    glutMainLoop();
    say("glutMainLoop returned; main returns 7");
    return 7;
}
