/* freeglut's context requests and message handlers on softgl: glutInitContextVersion,
 * glutInitContextFlags, glutInitContextProfile (read back with glutGet; a request above
 * what softgl implements is refused at glutCreateWindow as freeglut refuses it),
 * glutInitErrorFunc and glutInitWarningFunc (GLUT's messages go to them).
 * Usage: glut_context MAJOR MINOR FLAGS PROFILE [error-func] [warning-func]
 * tests/run_end.rs runs it. */
#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void on_error(const char *fmt, va_list ap)
{
    printf("error handler: ");
    vprintf(fmt, ap);
    printf("\n");
    fflush(stdout);
    /* returns: freeglut would go on without a context; softgl ends the run (status 1) */
}

static void on_warning(const char *fmt, va_list ap)
{
    char text[512];
    vsnprintf(text, sizeof text, fmt, ap);
    printf("warning handler: %s\n", text);
    fflush(stdout);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    int i;
    int major = argc > 1 ? atoi(argv[1]) : 1;
    int minor = argc > 2 ? atoi(argv[2]) : 0;
    int flags = argc > 3 ? atoi(argv[3]) : 0;
    int profile = argc > 4 ? atoi(argv[4]) : 0;
    for (i = 5; i < argc; i++) {
        if (strcmp(argv[i], "error-func") == 0)
            glutInitErrorFunc(on_error);
        if (strcmp(argv[i], "warning-func") == 0)
            glutInitWarningFunc(on_warning);
    }
    glutInitContextVersion(major, minor);
    glutInitContextFlags(flags);
    glutInitContextProfile(profile);
    glutInit(&argc, argv);
    glutInit(&argc, argv); /* a second glutInit: freeglut warns and ignores it */
    printf("asked for %d.%d flags %d profile %d\n", glutGet(GLUT_INIT_MAJOR_VERSION),
           glutGet(GLUT_INIT_MINOR_VERSION), glutGet(GLUT_INIT_FLAGS),
           glutGet(GLUT_INIT_PROFILE));
    fflush(stdout);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("glut_context");
    printf("created; GL_VERSION %s\n", (const char *)glGetString(GL_VERSION));
    fflush(stdout);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
