/* gluScaleImage and the gluBuild*Mipmap* functions, printed byte by byte, for comparison
 * between Mesa's libGLU (on Mesa's OSMesa) and softgl's: tests/glu_images.rs builds this
 * file against both and compares what it prints. Each line is `key value...`; a key that
 * starts with `~` holds texels the GL converted from 16-bit or float components, where
 * Mesa and softgl may round differently (one count). */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static unsigned char in[65536];
static unsigned char out[65536];

static void fill_pattern(unsigned seed) {
    unsigned x = seed * 2654435761u + 12345u;
    for (int i = 0; i < (int)sizeof in; i++) {
        x = x * 1103515245u + 12345u;
        in[i] = (unsigned char)(x >> 16);
    }
}

/* Floats in [0, 1] (GLU and GL expect them there). */
static void fill_floats(unsigned seed, int n) {
    fill_pattern(seed);
    float *f = (float *)in;
    for (int i = 0; i < n; i++) f[i] = (float)in[4 * i + 1] / 255.0f * 0.9f + 0.05f;
}

static void print_bytes(const char *key, const unsigned char *p, int n) {
    printf("%s", key);
    for (int i = 0; i < n; i++) printf(" %02x", p[i]);
    printf("\n");
}

static void scale(const char *key, GLenum format, int wi, int hi, GLenum ti, int wo, int ho,
                  GLenum to, int out_bytes) {
    memset(out, 0xa5, sizeof out);
    GLint r = gluScaleImage(format, wi, hi, ti, in, wo, ho, to, out);
    char k[128];
    snprintf(k, sizeof k, "%s.ret", key);
    printf("%s %d\n", k, r);
    print_bytes(key, out, out_bytes);
}

static void dump_levels(const char *key, GLenum target, int approx) {
    GLint pack;
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int level = 0; level < 12; level++) {
        GLint w = 0, h = 0, d = 0;
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH, &d);
        if (w == 0) continue;
        printf("%s.level%d.size %d %d %d\n", key, level, w, h, d);
        memset(out, 0xa5, sizeof out);
        int n = w * h * (d ? d : 1) * 4;
        if (n > (int)sizeof out) n = sizeof out;
        glGetTexImage(target, level, GL_RGBA, GL_UNSIGNED_BYTE, out);
        char k[128];
        snprintf(k, sizeof k, "%s%s.level%d", approx ? "~" : "", key, level);
        print_bytes(k, out, n);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, pack);
    printf("%s.error %d\n", key, (int)glGetError());
}

static GLuint fresh(GLenum target) {
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(target, t);
    return t;
}

int main(void) {
    static unsigned char buffer[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, 64, 64)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }

    /* --- gluScaleImage --- */
    fill_pattern(1);
    scale("ub.2x2to1x1", GL_RGB, 2, 2, GL_UNSIGNED_BYTE, 1, 1, GL_UNSIGNED_BYTE, 8);
    scale("ub.3x3to2x2", GL_RGB, 3, 3, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE, 20);
    scale("ub.5x3to3x2", GL_RGBA, 5, 3, GL_UNSIGNED_BYTE, 3, 2, GL_UNSIGNED_BYTE, 28);
    scale("ub.3x2to7x5", GL_RGB, 3, 2, GL_UNSIGNED_BYTE, 7, 5, GL_UNSIGNED_BYTE, 5 * 24);
    scale("ub.10x7to4x3", GL_LUMINANCE_ALPHA, 10, 7, GL_UNSIGNED_BYTE, 4, 3, GL_UNSIGNED_BYTE, 3 * 8 + 4);
    scale("ub.4x4to2x2", GL_RGBA, 4, 4, GL_UNSIGNED_BYTE, 2, 2, GL_UNSIGNED_BYTE, 20);
    scale("ub.to.float", GL_RGB, 4, 3, GL_UNSIGNED_BYTE, 3, 3, GL_FLOAT, 3 * 3 * 12 + 4);
    scale("ub.to.short", GL_LUMINANCE, 6, 5, GL_UNSIGNED_BYTE, 4, 2, GL_SHORT, 20);
    scale("ub.to.int", GL_ALPHA, 6, 5, GL_UNSIGNED_BYTE, 4, 2, GL_INT, 36);
    scale("ub.to.uint", GL_RED, 6, 5, GL_UNSIGNED_BYTE, 4, 2, GL_UNSIGNED_INT, 36);
    scale("ub.to.byte", GL_RGBA, 3, 3, GL_UNSIGNED_BYTE, 2, 2, GL_BYTE, 20);
    scale("byte.to.ub", GL_RGBA, 3, 3, GL_BYTE, 2, 2, GL_UNSIGNED_BYTE, 20);
    scale("short.to.ushort", GL_RGB, 5, 4, GL_SHORT, 3, 3, GL_UNSIGNED_SHORT, 60);
    scale("int.to.ub", GL_RGB, 5, 4, GL_INT, 3, 2, GL_UNSIGNED_BYTE, 24);
    scale("uint.to.ub", GL_BGR, 5, 4, GL_UNSIGNED_INT, 3, 2, GL_UNSIGNED_BYTE, 24);
    scale("565.to.565", GL_RGB, 4, 3, GL_UNSIGNED_SHORT_5_6_5, 3, 2, GL_UNSIGNED_SHORT_5_6_5, 16);
    scale("565rev.to.ub", GL_RGB, 4, 3, GL_UNSIGNED_SHORT_5_6_5_REV, 3, 2, GL_UNSIGNED_BYTE, 24);
    scale("332.to.233rev", GL_RGB, 5, 5, GL_UNSIGNED_BYTE_3_3_2, 3, 3, GL_UNSIGNED_BYTE_2_3_3_REV, 12);
    scale("4444.to.5551", GL_RGBA, 5, 3, GL_UNSIGNED_SHORT_4_4_4_4, 2, 2, GL_UNSIGNED_SHORT_5_5_5_1, 12);
    scale("4444rev.to.1555rev", GL_BGRA, 5, 3, GL_UNSIGNED_SHORT_4_4_4_4_REV, 3, 2, GL_UNSIGNED_SHORT_1_5_5_5_REV, 16);
    scale("8888.to.8888rev", GL_RGBA, 4, 3, GL_UNSIGNED_INT_8_8_8_8, 3, 2, GL_UNSIGNED_INT_8_8_8_8_REV, 28);
    scale("1010102.to.2101010rev", GL_RGBA, 4, 3, GL_UNSIGNED_INT_10_10_10_2, 3, 2, GL_UNSIGNED_INT_2_10_10_10_REV, 28);
    scale("index.ub", GL_COLOR_INDEX, 5, 3, GL_UNSIGNED_BYTE, 3, 2, GL_UNSIGNED_BYTE, 12);
    scale("bitmap.lum", GL_LUMINANCE, 13, 3, GL_BITMAP, 9, 2, GL_BITMAP, 12);
    fill_floats(2, 64);
    scale("float.to.ub", GL_RGBA, 4, 3, GL_FLOAT, 3, 2, GL_UNSIGNED_BYTE, 28);
    scale("float.to.float", GL_LUMINANCE, 5, 3, GL_FLOAT, 2, 2, GL_FLOAT, 20);
    fill_pattern(3);
    /* Store modes: unpack row length, skips, alignment; pack alignment, skips, swap. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    scale("store.ub", GL_RGB, 4, 3, GL_UNSIGNED_BYTE, 5, 3, GL_UNSIGNED_BYTE, 4 * 24);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    glPixelStorei(GL_PACK_SWAP_BYTES, 1);
    scale("store.swap.ushort", GL_RGB, 4, 3, GL_UNSIGNED_SHORT, 3, 2, GL_UNSIGNED_SHORT, 3 * 24);
    scale("store.swap.565", GL_RGB, 4, 3, GL_UNSIGNED_SHORT_5_6_5, 3, 2, GL_UNSIGNED_SHORT_5_6_5, 3 * 8);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    /* Errors. */
    printf("err.zero %d\n", gluScaleImage(GL_RGB, 0, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out));
    printf("err.negative %d\n", gluScaleImage(GL_RGB, -1, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out));
    printf("err.format %d\n", gluScaleImage(GL_RGB8, 2, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_BYTE, out));
    printf("err.type %d\n", gluScaleImage(GL_RGB, 2, 2, GL_DOUBLE, in, 2, 2, GL_UNSIGNED_BYTE, out));
    printf("err.packed %d\n", gluScaleImage(GL_RGBA, 2, 2, GL_UNSIGNED_SHORT_5_6_5, in, 2, 2, GL_UNSIGNED_BYTE, out));
    printf("err.packed.out %d\n", gluScaleImage(GL_RGB, 2, 2, GL_UNSIGNED_BYTE, in, 2, 2, GL_UNSIGNED_INT_8_8_8_8, out));
    printf("err.string %s\n", (const char *)gluErrorString(GLU_INVALID_OPERATION));
    printf("gl.error %d\n", (int)glGetError());

    /* --- mipmaps --- */
    fill_pattern(4);
    fresh(GL_TEXTURE_2D);
    printf("b2.npot.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 10, 6, GL_RGB, GL_UNSIGNED_BYTE, in));
    dump_levels("b2.npot", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    printf("b2.pot.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 8, 4, GL_RGBA, GL_UNSIGNED_BYTE, in));
    dump_levels("b2.pot", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    printf("b2.big.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 100, 60, GL_RGB, GL_UNSIGNED_BYTE, in));
    dump_levels("b2.big", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    printf("b2.lum.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE, 7, 3, GL_LUMINANCE, GL_UNSIGNED_BYTE, in));
    dump_levels("b2.lum", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    printf("b2.align1.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 6, 6, GL_RGB, GL_UNSIGNED_BYTE, in));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    dump_levels("b2.align1", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    printf("b2.565.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 5, 3, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, in));
    dump_levels("b2.565", GL_TEXTURE_2D, 1);
    fresh(GL_TEXTURE_2D);
    printf("b2.4444pot.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, in));
    dump_levels("b2.4444pot", GL_TEXTURE_2D, 1);
    fresh(GL_TEXTURE_2D);
    printf("b2.levels.ret %d\n", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGBA, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0, 1, 2, in));
    dump_levels("b2.levels", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    /* Alignment 1: with 4, GLU hands the GL its 3x2 level unpadded and the GL reads past
     * the end of GLU's buffer. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    printf("b2.oddlevels.ret %d\n", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 6, 4, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 2, in));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    dump_levels("b2.oddlevels", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 11);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    printf("b2.store.pot.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, in));
    dump_levels("b2.store.pot", GL_TEXTURE_2D, 0);
    fresh(GL_TEXTURE_2D);
    printf("b2.store.npot.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE, in));
    dump_levels("b2.store.npot", GL_TEXTURE_2D, 0);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 1);
    fresh(GL_TEXTURE_2D);
    printf("b2.swap.ushort.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 5, 3, GL_RGB, GL_UNSIGNED_SHORT, in));
    dump_levels("b2.swap.ushort", GL_TEXTURE_2D, 1);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    fresh(GL_TEXTURE_2D);
    printf("b2.short.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE_ALPHA, 6, 5, GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT, in));
    dump_levels("b2.short", GL_TEXTURE_2D, 1);
    fresh(GL_TEXTURE_2D);
    printf("b2.bitmap.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE, 9, 5, GL_COLOR_INDEX, GL_BITMAP, in));
    dump_levels("b2.bitmap", GL_TEXTURE_2D, 1);
    fill_floats(5, 1024);
    fresh(GL_TEXTURE_2D);
    printf("b2.float.ret %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 5, 3, GL_RGBA, GL_FLOAT, in));
    dump_levels("b2.float", GL_TEXTURE_2D, 1);
    fill_pattern(6);
    fresh(GL_TEXTURE_1D);
    printf("b1.npot.ret %d\n", gluBuild1DMipmaps(GL_TEXTURE_1D, GL_RGB, 13, GL_RGB, GL_UNSIGNED_BYTE, in));
    dump_levels("b1.npot", GL_TEXTURE_1D, 1);
    fresh(GL_TEXTURE_1D);
    printf("b1.levels.ret %d\n", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGBA, 8, GL_RGBA, GL_UNSIGNED_BYTE, 0, 0, 3, in));
    dump_levels("b1.levels", GL_TEXTURE_1D, 1);
    fresh(GL_TEXTURE_3D);
    printf("b3.npot.ret %d\n", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGBA, 5, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, in));
    dump_levels("b3.npot", GL_TEXTURE_3D, 0);
    fresh(GL_TEXTURE_3D);
    printf("b3.pot.ret %d\n", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGB, 4, 2, 4, GL_RGB, GL_UNSIGNED_BYTE, in));
    dump_levels("b3.pot", GL_TEXTURE_3D, 0);
    /* Errors. */
    printf("b.err.size %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 0, 4, GL_RGB, GL_UNSIGNED_BYTE, in));
    printf("b.err.format %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGB8, GL_UNSIGNED_BYTE, in));
    printf("b.err.stencil %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, in));
    printf("b.err.packed %d\n", gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, in));
    printf("b.err.levels %d\n", gluBuild2DMipmapLevels(GL_TEXTURE_2D, GL_RGB, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, 1, 0, 2, in));
    printf("b.err.npotlevels %d\n", gluBuild1DMipmapLevels(GL_TEXTURE_1D, GL_RGB, 6, GL_RGB, GL_UNSIGNED_BYTE, 0, 0, 1, in));
    printf("b.err.bitmap3d %d\n", gluBuild3DMipmaps(GL_TEXTURE_3D, GL_RGB, 4, 4, 4, GL_COLOR_INDEX, GL_BITMAP, in));
    GLint align;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
    printf("store.restored %d\n", align);
    printf("gl.error.end %d\n", (int)glGetError());
    OSMesaDestroyContext(ctx);
    return 0;
}
