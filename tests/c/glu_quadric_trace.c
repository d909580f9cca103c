/* The GL calls GLU's quadrics make, recorded: this program defines glBegin, glEnd,
 * glNormal3f, glTexCoord2f and glVertex3f itself (exported with -rdynamic, so the system
 * libGLU it is linked with calls these instead of libGL's) and prints every call, floats
 * as their bit patterns. tests/glu_quadrics.rs runs it against the system's libGLU (SGI's
 * code, as Mesa ships it) and replays every `Q` line through softgl's quadric code, which
 * must make exactly the same calls.
 *
 * Each case starts with a line
 *   Q shape style normals orientation texture args...
 * (shape: sphere, cylinder, disk, partial; the GLU enums as numbers; args as %.17g),
 * followed by the calls: `B mode`, `E`, `N x y z`, `T s t`, `V x y z`, or `ERR code`
 * from the GLU_ERROR callback; `done` ends the output. (tests/c/glu_numeric.c checks the
 * quadric calls' enum errors and callbacks against softgl's C API.) */
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <string.h>

static unsigned bits(float f) {
    unsigned u;
    memcpy(&u, &f, sizeof u);
    return u;
}

void glBegin(GLenum mode) { printf("B %u\n", mode); }
void glEnd(void) { printf("E\n"); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) {
    printf("N %08x %08x %08x\n", bits(x), bits(y), bits(z));
}
void glTexCoord2f(GLfloat s, GLfloat t) { printf("T %08x %08x\n", bits(s), bits(t)); }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
    printf("V %08x %08x %08x\n", bits(x), bits(y), bits(z));
}

static void GLAPIENTRY on_error(GLenum code) { printf("ERR %u\n", code); }

static const GLenum styles[] = {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT};
static const GLenum normals[] = {GLU_SMOOTH, GLU_FLAT, GLU_NONE};
static const GLenum orients[] = {GLU_OUTSIDE, GLU_INSIDE};

struct shape {
    const char *name;
    double a[6];
};

static const struct shape shapes[] = {
    {"sphere", {1.5, 7, 5}},
    {"sphere", {0.75, 12, 12}},
    {"sphere", {2.0, 3, 1}},
    {"sphere", {1.0, 2, 2}},
    {"sphere", {1.0, 1, 4}},   /* too few slices */
    {"sphere", {-1.0, 8, 4}},  /* negative radius */
    {"cylinder", {1.0, 0.5, 2.0, 6, 3}},
    {"cylinder", {1.0, 0.0, 1.5, 5, 2}},
    {"cylinder", {0.5, 1.25, 1.0, 7, 1}},
    {"cylinder", {0.7, 0.7, 0.0, 4, 2}},
    {"cylinder", {0.3, 0.3, 3.0, 250, 1}}, /* slices clamped to 239 */
    {"cylinder", {0.0, 0.0, 0.0, 4, 2}},   /* zero length */
    {"cylinder", {1.0, 1.0, 1.0, 4, 0}},   /* no stacks */
    {"disk", {0.5, 1.5, 6, 3}},
    {"disk", {0.0, 1.0, 5, 2}},
    {"disk", {0.0, 2.0, 8, 1}},
    {"disk", {1.0, 1.0, 6, 2}},
    {"disk", {1.5, 1.0, 6, 2}},  /* inner > outer */
    {"disk", {0.0, 0.0, 6, 2}},  /* zero outer radius */
    {"partial", {0.3, 1.2, 5, 2, 30, 100}},
    {"partial", {0.0, 1.0, 4, 3, 45, -90}},
    {"partial", {0.5, 1.0, 4, 2, 10, 360}},
    {"partial", {0.5, 1.0, 4, 2, 10, -360}},
    {"partial", {0.2, 1.0, 6, 2, 20, -400}},
    {"partial", {0.2, 1.0, 6, 2, -20, 500}},
    {"partial", {1.0, 1.0, 6, 2, 0, 270}},
    {"partial", {0.0, 1.5, 3, 1, 90, 180}},
};

int main(void) {
    GLUquadric *q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);
    for (unsigned s = 0; s < sizeof shapes / sizeof shapes[0]; s++) {
        const struct shape *sh = &shapes[s];
        int sphere_or_cyl = sh->name[0] == 's' || sh->name[0] == 'c';
        for (int st = 0; st < 4; st++)
            for (int n = 0; n < 3; n++)
                for (int o = 0; o < 2; o++)
                    for (int t = 0; t < 2; t++) {
                        /* SGI's code reads caches it never filled for flat normals with
                         * points or silhouettes of spheres and cylinders: undefined. */
                        if (sphere_or_cyl && normals[n] == GLU_FLAT &&
                            (styles[st] == GLU_POINT || styles[st] == GLU_SILHOUETTE))
                            continue;
                        gluQuadricDrawStyle(q, styles[st]);
                        gluQuadricNormals(q, normals[n]);
                        gluQuadricOrientation(q, orients[o]);
                        gluQuadricTexture(q, (GLboolean)t);
                        printf("Q %s %u %u %u %d", sh->name, styles[st], normals[n], orients[o], t);
                        int nargs = sh->name[0] == 's' ? 3 : sh->name[0] == 'c' ? 5
                                  : sh->name[0] == 'd' ? 4 : 6;
                        for (int i = 0; i < nargs; i++) printf(" %.17g", sh->a[i]);
                        printf("\n");
                        const double *a = sh->a;
                        switch (sh->name[0]) {
                        case 's': gluSphere(q, a[0], (int)a[1], (int)a[2]); break;
                        case 'c': gluCylinder(q, a[0], a[1], a[2], (int)a[3], (int)a[4]); break;
                        case 'd': gluDisk(q, a[0], a[1], (int)a[2], (int)a[3]); break;
                        default:
                            gluPartialDisk(q, a[0], a[1], (int)a[2], (int)a[3], a[4], a[5]);
                        }
                    }
    }
    printf("done\n");
    gluDeleteQuadric(q);
    gluDeleteQuadric(NULL);
    return 0;
}
