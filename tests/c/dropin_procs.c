/*
 * dropin_procs.c -- built against the system's GL/glx.h and GL/freeglut.h and linked to the
 * system's libGL and freeglut (tests/dropin.rs), run on softgl through the drop-in sonames:
 * the look-ups with the system's prototypes. Prints "<name> <dlsym> <glXGetProcAddressARB>
 * <glXGetProcAddress> <glutGetProcAddress>" in hexadecimal for each name of argv.
 */
#define _GNU_SOURCE
#include <GL/glx.h>
#include <GL/freeglut.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

static unsigned long addr(void (*f)(void))
{
    unsigned long a;
    memcpy(&a, &f, sizeof a);
    return a;
}

int main(int argc, char **argv)
{
    int i;
    for (i = 1; i < argc; i++) {
        const char *name = argv[i];
        GLUTproc glut = glutGetProcAddress(name);
        void (*g)(void);
        memcpy(&g, &glut, sizeof g);
        printf("%s %lx %lx %lx %lx\n", name, (unsigned long)dlsym(RTLD_DEFAULT, name),
               addr(glXGetProcAddressARB((const GLubyte *)name)),
               addr(glXGetProcAddress((const GLubyte *)name)), addr(g));
    }
    return 0;
}
