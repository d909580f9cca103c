/* tex_pixels.c -- textured glBitmap, glDrawPixels and glCopyPixels fragments. They take
 * the current raster position's texture coordinates and go through texturing and fog like
 * any fragment (GL 1.5 sections 3.6.4 and 3.7). A 480x240 window, glOrtho so a unit is a
 * pixel, eight cells of 120x120 (two rows); a 4x4 RGBA texture, GL_NEAREST, whose texel
 * (i, j) is picked by the raster texture coordinates ((i + 0.5) / 4, (j + 0.5) / 4):
 *   top row:    1. GL_MODULATE bitmaps (a white raster color): one glyph per texel;
 *               2. GL_MODULATE with a coloured raster color, and GL_REPLACE (which ignores
 *                  it), bitmaps;
 *               3. a 16x16 RGB gradient drawn with glDrawPixels (zoom 2) under GL_MODULATE,
 *                  one copy per texel;
 *               4. the gradient under GL_REPLACE, GL_DECAL, GL_ADD and GL_BLEND;
 *   bottom row: 5. GL_LINEAR fog (from -4 to 4, fog coordinate 0: half fog colour) after
 *                  texturing, on bitmaps and pixel rectangles;
 *               6. a GL_INTENSITY texture, its alpha blended (GL_SRC_ALPHA) over stripes;
 *               7. a GL_LINEAR magnification filter between texels (coordinates on texel
 *                  edges), bitmaps and rectangles, and the alpha test on the texel alpha;
 *               8. an untextured reference: the gradient and glyphs with texturing off.
 * The raster positions are on pixel corners and the texture coordinates constant, so the
 * colours are exact.
 *
 * Where Mesa's llvmpipe (the reference picture) is not the spec, this program keeps to
 * what both do, and the unit tests in src/context/pixel_tests.rs check the spec's:
 *   - llvmpipe collects glBitmaps in a cache drawn later, with the texture coordinates
 *     current then rather than each bitmap's raster position's: a glFlush after each
 *     textured glBitmap draws it at once (softgl needs none);
 *   - its pixel fragments have fog coordinate 0, not the raster distance (here 0 too,
 *     glFogCoord 0 with GL_FOG_COORDINATE);
 *   - it does not texture glCopyPixels fragments (no copies here);
 *   - it takes glTexCoord's current coordinates, not the raster position's (the same
 *     here: glTexCoord just before glRasterPos, no texgen, an identity texture matrix). */
#define GL_GLEXT_PROTOTYPES /* glFogCoordf (GL 1.4) is declared in glext.h */
#include <GL/glut.h>

static GLubyte texels[4 * 4 * 4];
static GLubyte gradient[16 * 16 * 3];
static GLubyte glyph[16 * 2];
static GLubyte levels[4 * 4];
static GLuint tex, intensity;

static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 120.0f, (1 - row) * 120.0f, 0.0f);
}

static void texel(int i, int j)
{
    glTexCoord2f((i + 0.5f) / 4.0f, (j + 0.5f) / 4.0f);
}

static void env(GLint mode)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
}

static void bitmap_at(int x, int y)
{
    glRasterPos2i(x, y);
    glBitmap(16, 16, 0, 0, 0, 0, glyph);
    glFlush();
}

static void gradient_at(int x, int y)
{
    glRasterPos2i(x, y);
    glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, gradient);
}

static void display(void)
{
    static const GLfloat env_color[4] = {0.2f, 0.9f, 0.4f, 1.0f};
    static const GLfloat fog_color[4] = {0.6f, 0.6f, 0.9f, 1.0f};
    int i, j;

    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glEnable(GL_TEXTURE_2D);

    /* 1. One glyph per texel, modulated by white. */
    cell(0, 0);
    env(GL_MODULATE);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            texel(i, j);
            bitmap_at(8 + i * 28, 8 + j * 28);
        }

    /* 2. A coloured raster color: modulated (left), replaced (right). */
    cell(1, 0);
    glColor3f(1.0f, 0.5f, 0.25f);
    for (j = 0; j < 4; j++) {
        texel(3, j);
        bitmap_at(8, 8 + j * 28);
        texel(j, 3);
        bitmap_at(32, 8 + j * 28);
    }
    env(GL_REPLACE);
    for (j = 0; j < 4; j++) {
        texel(3, j);
        bitmap_at(68, 8 + j * 28);
        texel(j, 3);
        bitmap_at(92, 8 + j * 28);
    }

    /* 3. The gradient modulated by four texels. */
    cell(2, 0);
    env(GL_MODULATE);
    glPixelZoom(2.0f, 2.0f);
    for (j = 0; j < 2; j++)
        for (i = 0; i < 2; i++) {
            texel(3 - i, 1 + 2 * j);
            gradient_at(20 + i * 48, 20 + j * 48);
        }

    /* 4. The other environments. */
    cell(3, 0);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    texel(1, 2);
    env(GL_REPLACE);
    gradient_at(20, 68);
    env(GL_DECAL);
    gradient_at(68, 68);
    env(GL_ADD);
    gradient_at(20, 20);
    env(GL_BLEND);
    gradient_at(68, 20);
    glPixelZoom(1.0f, 1.0f);

    /* 5. Fog from the raster distance, here the fog coordinate. */
    cell(0, 1);
    env(GL_MODULATE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, -4.0f);
    glFogf(GL_FOG_END, 4.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE);
    for (i = 0; i < 4; i++) {
        glFogCoordf(0.0f);
        texel(i, 0);
        bitmap_at(8 + i * 28, 84);
        texel(3, i);
        bitmap_at(8 + i * 28, 60);
        texel(2, 2);
        gradient_at(8 + i * 28, 36);
        texel(i, 1);
        gradient_at(8 + i * 28, 8);
    }
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH);
    glDisable(GL_FOG);

    /* 6. A GL_INTENSITY texture (alpha = intensity) blended over stripes. */
    cell(1, 1);
    glDisable(GL_TEXTURE_2D);
    for (i = 0; i < 6; i++) {
        glColor3f(i & 1 ? 0.9f : 0.1f, 0.3f, 0.5f);
        glRecti(0, i * 20, 120, i * 20 + 10);
    }
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, intensity);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(1.0f, 1.0f, 1.0f);
    for (i = 0; i < 4; i++) {
        texel(i, i);
        bitmap_at(8 + i * 28, 92);
        texel(i, 3 - i);
        gradient_at(8 + i * 28, 60);
        texel(i, 0);
        glPixelZoom(1.0f, 2.0f);
        gradient_at(8 + i * 28, 10);
        glPixelZoom(1.0f, 1.0f);
    }
    glDisable(GL_BLEND);
    glBindTexture(GL_TEXTURE_2D, tex);

    /* 7. Linear magnification between texels; the alpha test on texel alpha. */
    cell(2, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexCoord2f(0.5f, 0.5f); /* the corner of four texels: their average */
    bitmap_at(8, 92);
    glTexCoord2f(0.25f, 0.625f); /* halfway between two texels in s */
    bitmap_at(36, 92);
    glTexCoord2f(0.375f, 0.25f);
    glPixelZoom(2.0f, 2.0f);
    gradient_at(64, 72);
    glTexCoord2f(0.75f, 0.75f);
    gradient_at(8, 40);
    glPixelZoom(1.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    for (i = 0; i < 4; i++) {
        texel(i, (i + 1) % 4); /* alpha 40, 100, 160, 220: the last two pass */
        bitmap_at(64 + (i % 2) * 24, 8 + (i / 2) * 24);
    }
    glDisable(GL_ALPHA_TEST);

    /* 8. Texturing off. */
    cell(3, 1);
    glDisable(GL_TEXTURE_2D);
    glColor3f(0.9f, 0.8f, 0.2f);
    bitmap_at(8, 8);
    texel(0, 0);
    bitmap_at(8, 40);
    glPixelZoom(2.0f, 2.0f);
    gradient_at(60, 30);
    glPixelZoom(1.0f, 1.0f);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    int i, j;
    for (j = 0; j < 4; j++)
        for (i = 0; i < 4; i++) {
            GLubyte *t = &texels[(j * 4 + i) * 4];
            t[0] = (GLubyte)(60 + 65 * i);
            t[1] = (GLubyte)(60 + 65 * j);
            t[2] = (GLubyte)(((i + j) & 1) ? 220 : 40);
            t[3] = (GLubyte)(i == j ? 255 : 40 + 60 * i);
            levels[j * 4 + i] = (GLubyte)(30 + 15 * i + 60 * j);
        }
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++) {
            GLubyte *g = &gradient[(j * 16 + i) * 3];
            g[0] = (GLubyte)(i * 17);
            g[1] = (GLubyte)(j * 17);
            g[2] = (GLubyte)(255 - i * 8 - j * 8);
        }
    for (j = 0; j < 16; j++) {
        /* A ring: rows 0-2 and 13-15 full, the others their two ends. */
        unsigned bits = (j < 3 || j > 12) ? 0xFFFF : 0xE007;
        glyph[j * 2] = (GLubyte)(bits >> 8);
        glyph[j * 2 + 1] = (GLubyte)(bits & 0xFF);
    }
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(480, 240);
    glutCreateWindow("tex_pixels");
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glDisable(GL_DITHER);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenTextures(1, &intensity);
    glBindTexture(GL_TEXTURE_2D, intensity);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_INTENSITY, 4, 4, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 levels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
