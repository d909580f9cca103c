/* draw_pixels.c -- glDrawPixels in several formats and types, with glPixelZoom (negative
 * too), pixel transfer (scale, bias, a color map, a color-index palette), unpack store
 * modes, and the depth test against a polygon.
 *
 * glOrtho(0, w, 0, h), so raster positions are window coordinates. A 256x256 window, one
 * 16x16 test image (a smooth red/green ramp with a blue checker) drawn as:
 *   - RGB UNSIGNED_BYTE at a pixel corner and at a pixel center (the centers on the
 *     rectangle's lower and left edges are drawn), zoom 2 and 3, zoom (-1, 1), (1, -2),
 *     (-2, -2) (flipped);
 *   - BGRA, LUMINANCE, LUMINANCE_ALPHA (blended), ALPHA, RGBA FLOAT, BYTE, UNSIGNED_SHORT,
 *     and the packed UNSIGNED_SHORT_5_6_5, UNSIGNED_SHORT_4_4_4_4,
 *     UNSIGNED_INT_8_8_8_8_REV, UNSIGNED_BYTE_3_3_2;
 *   - a sub-image taken with GL_UNPACK_ROW_LENGTH, SKIP_PIXELS, SKIP_ROWS;
 *   - GL_RED_SCALE/GL_GREEN_BIAS, GL_MAP_COLOR with an inverting R_TO_R map, and
 *     GL_COLOR_INDEX through an 8-entry I_TO_R/G/B/A palette (indices masked by the map
 *     size; no GL_INDEX_OFFSET: Mesa's llvmpipe leaves it out of glDrawPixels);
 *   - with the depth test on, in front of and behind a polygon at z = 0; and a
 *     GL_DEPTH_COMPONENT rectangle that writes depth only (color masked), which a polygon
 *     drawn after it is then tested against. */
#include <GL/glut.h>

#define N 16
static GLubyte rgb[N * N * 3], rgba[N * N * 4], bgra[N * N * 4], lum[N * N], la[N * N * 2];
static GLbyte srgb[N * N * 3];
static GLushort us[N * N * 3], p565[N * N], p4444[N * N];
static GLuint p8888rev[N * N];
static GLubyte p332[N * N], index8[N * N];
static GLfloat frgba[N * N * 4], depth[N * N];

static void images(void)
{
    int x, y;
    for (y = 0; y < N; y++)
        for (x = 0; x < N; x++) {
            int i = y * N + x;
            GLubyte r = (GLubyte)(x * 17), g = (GLubyte)(y * 17);
            GLubyte b = (GLubyte)(((x / 4 + y / 4) % 2) ? 255 : 0);
            GLubyte a = (GLubyte)(255 - x * 12);
            rgb[3 * i] = r; rgb[3 * i + 1] = g; rgb[3 * i + 2] = b;
            rgba[4 * i] = r; rgba[4 * i + 1] = g; rgba[4 * i + 2] = b; rgba[4 * i + 3] = a;
            bgra[4 * i] = b; bgra[4 * i + 1] = g; bgra[4 * i + 2] = r; bgra[4 * i + 3] = a;
            lum[i] = (GLubyte)((r + g) / 2);
            la[2 * i] = r; la[2 * i + 1] = (GLubyte)(y * 17);
            srgb[3 * i] = (GLbyte)(r / 2); srgb[3 * i + 1] = (GLbyte)(g / 2);
            srgb[3 * i + 2] = (GLbyte)(b / 2);
            us[3 * i] = (GLushort)(r * 257); us[3 * i + 1] = (GLushort)(g * 257);
            us[3 * i + 2] = (GLushort)(b * 257);
            p565[i] = (GLushort)((r >> 3) << 11 | (g >> 2) << 5 | (b >> 3));
            p4444[i] = (GLushort)((r >> 4) << 12 | (g >> 4) << 8 | (b >> 4) << 4 | 0xf);
            p8888rev[i] = (GLuint)a << 24 | (GLuint)b << 16 | (GLuint)g << 8 | r;
            p332[i] = (GLubyte)((r >> 5) << 5 | (g >> 5) << 2 | (b >> 6));
            index8[i] = (GLubyte)((x / 2 + y / 2) % 8 + 8 * (x / 8)); /* masked by the map size */
            frgba[4 * i] = r / 255.0f; frgba[4 * i + 1] = g / 255.0f;
            frgba[4 * i + 2] = b / 255.0f; frgba[4 * i + 3] = 1.0f;
            depth[i] = (x + y) / 30.0f; /* 0 .. 1 */
        }
}

static void at(float x, float y)
{
    glRasterPos2f(x, y);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Row 1: positions and zooms. */
    at(4, 4);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    at(24.5, 4.5);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(2.0, 2.0);
    at(44, 4);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(3.0, 3.0);
    at(80, 4);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(-1.0, 1.0);
    at(150, 4);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(1.0, -2.0);
    at(154, 36);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(-2.0, -2.0);
    at(210, 36);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(1.0, 1.0);

    /* Row 2: formats and types. */
    at(4, 60);
    glDrawPixels(N, N, GL_BGRA, GL_UNSIGNED_BYTE, bgra);
    at(24, 60);
    glDrawPixels(N, N, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(0.0, 0.0, 1.0);
    glRecti(44, 60, 60, 76);
    at(44, 60);
    glDrawPixels(N, N, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
    at(64, 60);
    glDrawPixels(N, N, GL_ALPHA, GL_UNSIGNED_BYTE, lum);
    glDisable(GL_BLEND);
    at(84, 60);
    glDrawPixels(N, N, GL_RGBA, GL_FLOAT, frgba);
    at(104, 60);
    glDrawPixels(N, N, GL_RGB, GL_BYTE, srgb);
    at(124, 60);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_SHORT, us);
    at(144, 60);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, p565);
    at(164, 60);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, p4444);
    at(184, 60);
    glDrawPixels(N, N, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, p8888rev);
    at(204, 60);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, p332);

    /* Row 3: a sub-image, pixel transfer. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, N);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 6);
    at(4, 90);
    glDrawPixels(8, 6, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);

    glPixelTransferf(GL_RED_SCALE, 0.5);
    glPixelTransferf(GL_GREEN_BIAS, 0.25);
    at(24, 90);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelTransferf(GL_RED_SCALE, 1.0);
    glPixelTransferf(GL_GREEN_BIAS, 0.0);
    {
        GLfloat inv[2] = {1.0f, 0.0f}, id[2] = {0.0f, 1.0f};
        glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, inv);
        glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, id);
        glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, id);
        glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, id);
        glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
        at(44, 90);
        glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
        glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    }
    {
        GLushort r[8] = {0, 65535, 0, 0, 65535, 65535, 0, 32768};
        GLushort g[8] = {0, 0, 65535, 0, 65535, 0, 65535, 32768};
        GLushort b[8] = {0, 0, 0, 65535, 0, 65535, 65535, 32768};
        GLushort a[8] = {65535, 65535, 65535, 65535, 65535, 65535, 65535, 65535};
        glPixelMapusv(GL_PIXEL_MAP_I_TO_R, 8, r);
        glPixelMapusv(GL_PIXEL_MAP_I_TO_G, 8, g);
        glPixelMapusv(GL_PIXEL_MAP_I_TO_B, 8, b);
        glPixelMapusv(GL_PIXEL_MAP_I_TO_A, 8, a);
        glPixelZoom(2.0, 2.0);
        at(64, 90);
        glDrawPixels(N, N, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, index8);
        glPixelZoom(1.0, 1.0);
    }

    /* Row 4: the depth test against a polygon at z = 0 (window depth 0.5). */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.3, 0.3, 0.3);
    glRecti(4, 140, 120, 170);
    glRasterPos3f(10, 130, 0.5); /* in front */
    glPixelZoom(2.0, 2.0);
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glRasterPos3f(60, 130, -0.5); /* behind: only outside the polygon */
    glDrawPixels(N, N, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelZoom(1.0, 1.0);

    /* A depth-only rectangle (color masked), then a polygon at z = 0 tested against it:
     * visible where the written depth is farther than 0.5. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glPixelZoom(4.0, 3.0);
    at(140, 130);
    glDrawPixels(N, N, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glPixelZoom(1.0, 1.0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColor3f(1.0, 0.8, 0.2);
    glRecti(130, 125, 250, 185);
    glDisable(GL_DEPTH_TEST);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 200);
    glutCreateWindow("draw_pixels");
    images();
    glClearColor(0.1, 0.1, 0.1, 0.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
