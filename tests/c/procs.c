/*
 * procs.c -- looks function names up every way softgl offers, for tests/procs.rs.
 *
 * Reads names from stdin, one a line (an empty line is the name ""), and prints for each
 *     <name> <dlsym> <glXGetProcAddressARB> <glXGetProcAddress> <softgl_get_proc_address>
 *            <glutGetProcAddress> <OSMesaGetProcAddress>
 * as hexadecimal addresses (0 for NULL), dlsym searching the whole program (which is linked
 * to libsoftgl only). Then the same five for a NULL name ("(null)": must not crash), and,
 * with a softgl context current, the lines "version <GL_VERSION>" and
 * "extensions <GL_EXTENSIONS>".
 */
#define _GNU_SOURCE
#include <softgl.h>
#include <GL/gl.h>
#include <GL/freeglut_ext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stdio.h>
#include <string.h>

/* As /usr/include/GL/glx.h declares them (softgl has no glx.h). */
typedef void (*__GLXextFuncPtr)(void);
extern __GLXextFuncPtr glXGetProcAddressARB(const GLubyte *procName);
extern __GLXextFuncPtr glXGetProcAddress(const GLubyte *procName);

/* A function pointer as a number (NULL as 0). */
static unsigned long addr_fn(void (*f)(void))
{
    unsigned long a;
    memcpy(&a, &f, sizeof a);
    return a;
}

static void show(const char *name)
{
    GLUTproc glut = glutGetProcAddress(name);
    OSMESAproc osmesa = OSMesaGetProcAddress(name);
    void (*g)(void);
    void (*o)(void);
    memcpy(&g, &glut, sizeof g);
    memcpy(&o, &osmesa, sizeof o);
    printf("%s %lx %lx %lx %lx %lx %lx\n", name ? name : "(null)",
           name ? (unsigned long)dlsym(RTLD_DEFAULT, name) : 0UL,
           addr_fn(glXGetProcAddressARB((const GLubyte *)name)),
           addr_fn(glXGetProcAddress((const GLubyte *)name)),
           addr_fn(softgl_get_proc_address(name)), addr_fn(g), addr_fn(o));
}

int main(void)
{
    char line[512];
    SoftglContext *ctx;
    const GLubyte *s;
    while (fgets(line, sizeof line, stdin)) {
        line[strcspn(line, "\n")] = '\0';
        show(line);
    }
    show(NULL);
    ctx = softgl_context_create(8, 8, 0);
    if (!ctx || !softgl_make_current(ctx)) {
        fprintf(stderr, "no softgl context\n");
        return 1;
    }
    s = glGetString(GL_VERSION);
    printf("version %s\n", s ? (const char *)s : "(null)");
    s = glGetString(GL_EXTENSIONS);
    printf("extensions %s\n", s ? (const char *)s : "(null)");
    softgl_context_destroy(ctx);
    return 0;
}
