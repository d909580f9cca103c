/* GL alone (no GLUT, no OSMesa): an offscreen softgl context, a red triangle on blue,
 * written to the file named by argv[1]; checks a few pixels itself and exits 0 if right. */
#include <GL/gl.h>
#include <softgl.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv) {
    enum { W = 64, H = 64 };
    static unsigned char rgba[W * H * 4];
    SoftglContext *ctx = softgl_context_create(W, H, SOFTGL_DEPTH);
    if (!ctx || !softgl_make_current(ctx)) {
        fprintf(stderr, "gl_only: no context\n");
        return 1;
    }
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 1);
    glEnd();
    glFinish();
    if (softgl_read_rgba(ctx, rgba, sizeof rgba) < 0) {
        fprintf(stderr, "gl_only: read failed\n");
        return 1;
    }
    if (argc > 1 && !softgl_write_image(ctx, argv[1])) {
        fprintf(stderr, "gl_only: writing %s failed\n", argv[1]);
        return 1;
    }
    printf("%s\n", (const char *)glGetString(GL_VERSION));
    softgl_context_destroy(ctx);
    /* the middle is red, a top corner blue (rows in either order: both are top corners
     * or both bottom; the bottom corners are inside the triangle's base) */
    const unsigned char *mid = rgba + ((H / 2) * W + W / 2) * 4;
    if (mid[0] != 255 || mid[1] != 0 || mid[2] != 0) {
        fprintf(stderr, "gl_only: middle is %d,%d,%d, not red\n", mid[0], mid[1], mid[2]);
        return 1;
    }
    int blue = 0;
    const unsigned char *c0 = rgba, *c1 = rgba + ((H - 1) * W) * 4;
    blue += c0[0] == 0 && c0[2] == 255;
    blue += c1[0] == 0 && c1[2] == 255;
    if (blue != 1) {
        fprintf(stderr, "gl_only: expected exactly one blue left corner, got %d\n", blue);
        return 1;
    }
    return 0;
}
