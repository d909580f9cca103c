/*
 * osmesa_render.c -- a program written for Mesa's OSMesa: it renders one scene (a lit
 * sphere, overlapping triangles with depth test, a quad of alpha 0.6 on a background
 * cleared to alpha 0.5) into a buffer of every OSMesa format, with both Y directions and
 * with rows padded past the width, and dumps each buffer as it is in memory (padding
 * included) and the depth buffer OSMesaGetDepthBuffer gives.
 *
 * tests/osmesa.rs builds it twice, against Mesa (cc osmesa_render.c -lOSMesa -lm) and
 * against softgl, runs both in their own folders and compares what they wrote:
 *
 *   <case>.color   the whole buffer (row length * height * bytes a pixel), which was
 *                  filled with 0xA5 before rendering, so untouched bytes show;
 *   <case>.depth   width, height, bytes per value (3 native ints), then the values;
 *   info.txt       one line a case: its name and what the calls returned.
 *
 * A case is <format>_<yup>_<pad>: format rgba, bgra, argb, rgb, bgr or 565 (bytes), rgbaus,
 * bgraus, rgbus (GL_UNSIGNED_SHORT), rgbaf, argbf or rgbf (GL_FLOAT); yup 1 (row 0
 * is the bottom, the default) or 0; pad 0 (OSMESA_ROW_LENGTH 0) or 7 (the row length is
 * the width + 7). A format the library refuses is written "make 0" and has no files.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 160
#define H 120
#define PAD 7

static void sphere(float r, int slices, int stacks)
{
    int i, j;
    const float pi = 3.14159265f;
    for (i = 0; i < stacks; i++) {
        float t0 = pi * i / stacks - pi / 2, t1 = pi * (i + 1) / stacks - pi / 2;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            float p = 2 * pi * j / slices;
            float x0 = cosf(t0) * cosf(p), y0 = sinf(t0), z0 = cosf(t0) * sinf(p);
            float x1 = cosf(t1) * cosf(p), y1 = sinf(t1), z1 = cosf(t1) * sinf(p);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

static void scene(void)
{
    static const GLfloat light_pos[4] = { 1.0f, 2.0f, 3.0f, 0.0f };
    static const GLfloat white[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    static const GLfloat red[4] = { 0.8f, 0.2f, 0.1f, 1.0f };
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);

    /* Triangles crossing each other in depth, in the upper left (not symmetric). */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(-2.0f, 0.2f, -1.0f);
    glVertex3f(0.0f, 0.4f, 1.0f);
    glVertex3f(-1.0f, 1.6f, 0.0f);
    glColor3f(0.0f, 1.0f, 0.5f);
    glVertex3f(-2.0f, 1.4f, 1.0f);
    glVertex3f(-0.2f, 1.2f, -1.0f);
    glVertex3f(-1.4f, 0.1f, 0.0f);
    glEnd();

    /* A lit sphere on the right. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glPushMatrix();
    glTranslatef(0.9f, -0.3f, 0.0f);
    sphere(1.0f, 32, 16);
    glPopMatrix();
    glDisable(GL_LIGHTING);

    /* A quad of alpha 0.6 in front of both, bottom left (its alpha is what the buffer
     * holds there; the background's is the clear color's 0.5). */
    glColor4f(0.2f, 0.4f, 1.0f, 0.6f);
    glBegin(GL_QUADS);
    glVertex3f(-1.8f, -1.3f, 0.8f);
    glVertex3f(0.6f, -1.3f, 0.8f);
    glVertex3f(0.6f, 0.6f, 0.8f);
    glVertex3f(-1.8f, 0.6f, 0.8f);
    glEnd();
}

struct format {
    const char *name;
    GLenum format;
    GLenum type;
    int bytes;
};

static const struct format formats[] = {
    { "rgba", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4 },
    { "bgra", OSMESA_BGRA, GL_UNSIGNED_BYTE, 4 },
    { "argb", OSMESA_ARGB, GL_UNSIGNED_BYTE, 4 },
    { "rgb", OSMESA_RGB, GL_UNSIGNED_BYTE, 3 },
    { "bgr", OSMESA_BGR, GL_UNSIGNED_BYTE, 3 },
    { "565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2 },
    { "rgbaus", OSMESA_RGBA, GL_UNSIGNED_SHORT, 8 },
    { "bgraus", OSMESA_BGRA, GL_UNSIGNED_SHORT, 8 },
    { "rgbus", OSMESA_RGB, GL_UNSIGNED_SHORT, 6 },
    { "rgbaf", OSMESA_RGBA, GL_FLOAT, 16 },
    { "argbf", OSMESA_ARGB, GL_FLOAT, 16 },
    { "rgbf", OSMESA_RGB, GL_FLOAT, 12 },
};

static int write_file(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, n, f) != n) {
        perror(path);
        return 0;
    }
    return fclose(f) == 0;
}

int main(void)
{
    FILE *info = fopen("info.txt", "w");
    unsigned f;
    int yup, pad;
    if (!info) {
        perror("info.txt");
        return 1;
    }
    for (f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        for (yup = 1; yup >= 0; yup--) {
            for (pad = 0; pad <= PAD; pad += PAD) {
                const struct format *fm = &formats[f];
                int row = W + pad;
                size_t size = (size_t)row * H * fm->bytes;
                unsigned char *buf = malloc(size);
                char name[64], path[80];
                GLint v[8], bits[2];
                GLint zw = -1, zh = -1, zb = -1;
                void *zbuf = NULL;
                GLboolean ok;
                /* OSMesaCreateContext for RGBA (24 depth, 8 stencil), Ext elsewhere. */
                OSMesaContext ctx = fm->format == OSMESA_RGBA
                                        ? OSMesaCreateContext(fm->format, NULL)
                                        : OSMesaCreateContextExt(fm->format, 24, 0, 0, NULL);
                sprintf(name, "%s_%d_%d", fm->name, yup, pad);
                if (!ctx || !buf) {
                    fprintf(info, "%s create failed\n", name);
                    return 1;
                }
                memset(buf, 0xA5, size);
                ok = OSMesaMakeCurrent(ctx, buf, fm->type, W, H);
                if (!ok) {
                    fprintf(info, "%s make 0\n", name);
                    OSMesaDestroyContext(ctx);
                    free(buf);
                    continue;
                }
                OSMesaPixelStore(OSMESA_Y_UP, yup);
                OSMesaPixelStore(OSMESA_ROW_LENGTH, pad ? row : 0);
                scene();
                glFinish();
                OSMesaGetIntegerv(OSMESA_WIDTH, &v[0]);
                OSMesaGetIntegerv(OSMESA_HEIGHT, &v[1]);
                OSMesaGetIntegerv(OSMESA_FORMAT, &v[2]);
                OSMesaGetIntegerv(OSMESA_TYPE, &v[3]);
                OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v[4]);
                OSMesaGetIntegerv(OSMESA_Y_UP, &v[5]);
                OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &v[6]);
                OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v[7]);
                glGetIntegerv(GL_ALPHA_BITS, &bits[0]);
                glGetIntegerv(GL_DEPTH_BITS, &bits[1]);
                fprintf(info,
                        "%s make 1 width %d height %d format %d type %d row_length %d "
                        "y_up %d max %d %d alpha_bits %d depth_bits %d error %d\n",
                        name, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], bits[0],
                        bits[1], (int)glGetError());
                sprintf(path, "%s.color", name);
                if (!write_file(path, buf, size))
                    return 1;
                if (OSMesaGetDepthBuffer(ctx, &zw, &zh, &zb, &zbuf)) {
                    int hdr[3];
                    FILE *d;
                    hdr[0] = zw;
                    hdr[1] = zh;
                    hdr[2] = zb;
                    sprintf(path, "%s.depth", name);
                    d = fopen(path, "wb");
                    if (!d || fwrite(hdr, sizeof hdr, 1, d) != 1 ||
                        fwrite(zbuf, (size_t)zb, (size_t)zw * zh, d) != (size_t)zw * zh) {
                        perror(path);
                        return 1;
                    }
                    fclose(d);
                }
                OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
                OSMesaDestroyContext(ctx);
                free(buf);
            }
        }
    }
    fclose(info);
    return 0;
}
