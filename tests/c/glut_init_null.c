/*
 * glut_init_null.c -- glutInit given NULL or odd arguments, one way per run (argv[1]):
 * it must not crash, GLUT must be initialized, and a window must work afterwards.
 * Without a usable argv[0] the program is called "softgl" (messages, and the default
 * capture file softgl.png that the "null-null" run's main loop writes).
 */
#include <GL/freeglut.h> /* GLUT_INIT_STATE */
#include "check.h"

static void display(void)
{
    glClearColor(1, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    const char *c = argc > 1 ? argv[1] : "";
    char *none[2] = {NULL, NULL};
    char *odd[5];
    int n;
    odd[0] = argv[0];
    odd[1] = NULL; /* a NULL entry inside argc */
    odd[2] = "-iconic";
    odd[3] = "-geometry"; /* with no value after it */
    odd[4] = NULL;

    if (!strcmp(c, "null-null")) {
        glutInit(NULL, NULL);
    } else if (!strcmp(c, "argc-null")) {
        glutInit(NULL, argv);
    } else if (!strcmp(c, "argv-null")) {
        n = 1;
        glutInit(&n, NULL);
        CHECK_INT(n, 1);
    } else if (!strcmp(c, "argv0-null")) {
        n = 1;
        glutInit(&n, none);
        CHECK_INT(n, 1);
    } else if (!strcmp(c, "argc-zero")) {
        n = 0;
        glutInit(&n, none);
        CHECK_INT(n, 0);
    } else if (!strcmp(c, "argc-negative")) {
        n = -5;
        glutInit(&n, none);
    } else if (!strcmp(c, "odd-args")) {
        n = 4;
        glutInit(&n, odd);
        /* -iconic is GLUT's and is taken out; the NULL entry and the -geometry with no
           value (freeglut: an error) may stay or go, but nothing past argc is read. */
        CHECK(n >= 1 && n <= 3);
        CHECK(odd[0] == argv[0]);
    } else {
        fprintf(stderr, "glut_init_null: unknown case '%s'\n", c);
        return 2;
    }
    CHECK_INT(glutGet(GLUT_INIT_STATE), 1);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(24, 24);
    CHECK_INT(glutCreateWindow(NULL), 1);
    glClear(GL_COLOR_BUFFER_BIT);
    EXPECT_ERR(GL_NO_ERROR);
    CHECK_INT(glutGet(GLUT_WINDOW_WIDTH), 24);
    if (finish() != 0 || strcmp(c, "null-null") != 0) return g_failed ? 1 : 0;
    glutDisplayFunc(display);
    glutMainLoop();
    return 3;
}
