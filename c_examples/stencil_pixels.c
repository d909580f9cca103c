/* stencil_pixels.c -- glDrawPixels(GL_STENCIL_INDEX) and glCopyPixels(GL_STENCIL), made
 * visible with the stencil test. A 480x240 window (GLUT_STENCIL), glOrtho so a unit is a
 * pixel, eight cells of 120x120 (two rows). Each cell writes stencil indices with the
 * pixel commands, then shows them: a full-cell quad per value v = 1..63, drawn with
 * glStencilFunc(GL_EQUAL, v, 0x3F) in a colour made of v's bits (value 0 stays grey).
 *   top row:    1. a 24x24 pattern of indices (1..18) drawn at a pixel corner and at a
 *                  fractional raster position (50.25, 60.75);
 *               2. the pattern zoomed (3, 2), flipped (-2, 3) and by (1.5, 2.5);
 *               3. glStencilMask: indices 0x20..0x2F through mask 0x0F over a cleared 0x30
 *                  (the result is 0x30 | low bits), and indices through 0x30 over 0x05;
 *               4. the types GL_UNSIGNED_SHORT (low 8 bits kept) and GL_FLOAT, and a
 *                  sub-image by GL_UNPACK_ROW_LENGTH and the skips;
 *   bottom row: 5. a zoomed pattern clipped by a scissor box, and one partly below the
 *                  window (glWindowPos at a negative y);
 *               6. glCopyPixels(GL_STENCIL) of cell 1 zoomed by 2, and an overlapping copy
 *                  of that copy 5 pixels to the right;
 *               7. a copy through the write mask 0x07 and a scissor box;
 *               8. drawn with the stencil test (GL_NEVER, GL_ZERO ops), the depth test
 *                  (GL_NEVER) and the colour mask all set to reject or change them: stencil
 *                  indices bypass every per-fragment operation but the scissor and pixel
 *                  ownership tests (GL 1.5 section 4.3.1), so the pattern lands unchanged.
 * Every raster position is on a pixel corner (or the fractional one of cell 1), the zooms
 * integer or half-integer, so the image equals Mesa's pixel for pixel.
 *
 * Where Mesa's llvmpipe (the reference picture) is not the spec: it leaves the index
 * shift and offset (GL_INDEX_SHIFT, GL_INDEX_OFFSET) and GL_MAP_STENCIL out of stencil
 * indices drawn or copied, which section 3.6.4 applies to them ("Arithmetic on Indices",
 * "Stencil Index Lookup"); softgl applies them. So they are not drawn here: the unit
 * tests in src/context/fragops_tests.rs check them against hand-computed values. Nor is
 * GL_STENCIL_INDEX with GL_BITMAP, which llvmpipe refuses ("Unsupported format/type")
 * and draws nothing for (the unit tests check softgl's: bits as indices 0 and 1). */
#define GL_GLEXT_PROTOTYPES /* glWindowPos (GL 1.4) is declared in glext.h */
#include <GL/glut.h>

#define N 24

static GLubyte pattern[N * N];

static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 120.0f, (1 - row) * 120.0f, 0.0f);
}

/* The stencil values of the current cell as colours. */
static void show(void)
{
    int v;
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (v = 1; v < 64; v++) {
        glStencilFunc(GL_EQUAL, v, 0x3F);
        glColor3f(0.2f + 0.8f * (v & 3) / 3.0f, 0.2f + 0.8f * ((v >> 2) & 3) / 3.0f,
                  0.2f + 0.8f * ((v >> 4) & 3) / 3.0f);
        glRecti(0, 0, 120, 120);
    }
    glDisable(GL_STENCIL_TEST);
}

static void draw_pattern(void)
{
    glDrawPixels(N, N, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pattern);
}

static void display(void)
{
    GLubyte ramp[16 * 8], high[4 * 8];
    GLushort shorts[16];
    GLfloat floats[16];
    static const GLubyte fill = 0x28;
    int i;

    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* 1. At a pixel corner and at a fractional position. */
    cell(0, 0);
    glRasterPos2i(10, 10);
    draw_pattern();
    glRasterPos2f(50.25f, 60.75f);
    draw_pattern();
    show();

    /* 2. Zoomed, flipped, fractional zoom. */
    cell(1, 0);
    glPixelZoom(3.0f, 2.0f);
    glRasterPos2i(4, 4);
    draw_pattern();
    glPixelZoom(-2.0f, 3.0f);
    glRasterPos2i(116, 4);
    draw_pattern();
    glPixelZoom(1.5f, 2.5f);
    glRasterPos2i(4, 56);
    draw_pattern();
    glPixelZoom(1.0f, 1.0f);
    show();

    /* 3. The write mask. */
    cell(2, 0);
    for (i = 0; i < 16 * 8; i++)
        ramp[i] = (GLubyte)(0x20 | (i % 16));
    for (i = 0; i < 4 * 8; i++)
        high[i] = (GLubyte)((i % 4) << 4 | 0x0A);
    glEnable(GL_SCISSOR_TEST);
    glScissor(240, 120, 120, 60);
    glClearStencil(0x30);
    glClear(GL_STENCIL_BUFFER_BIT);
    glScissor(240, 180, 120, 60);
    glClearStencil(0x05);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearStencil(0);
    glStencilMask(0x0F);
    glPixelZoom(6.0f, 5.0f);
    glRasterPos2i(12, 8);
    glDrawPixels(16, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, ramp);
    glStencilMask(0x30);
    glPixelZoom(20.0f, 6.0f);
    glRasterPos2i(20, 64);
    glDrawPixels(4, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, high);
    glStencilMask(0xFF);
    glPixelZoom(1.0f, 1.0f);
    show();

    /* 4. Other types and unpack modes: GL_UNSIGNED_SHORT (the low 8 bits: 0x0104 is 4),
     * GL_FLOAT, and a sub-image picked with
     * GL_UNPACK_ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS. */
    cell(3, 0);
    for (i = 0; i < 16; i++) {
        shorts[i] = (GLushort)(0x0100 * i + 1 + i * 3);
        floats[i] = (GLfloat)(20 + i);
    }
    glPixelZoom(6.0f, 6.0f);
    glRasterPos2i(6, 6);
    glDrawPixels(4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_SHORT, shorts);
    glRasterPos2i(36, 6);
    glDrawPixels(4, 4, GL_STENCIL_INDEX, GL_FLOAT, floats);
    glPixelZoom(3.0f, 3.0f);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, N);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 8);
    glRasterPos2i(40, 50);
    glDrawPixels(16, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, pattern);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelZoom(1.0f, 1.0f);
    show();

    /* 5. Clipped: a zoomed pattern partly below the window and inside a scissor box. */
    cell(0, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 0, 80, 200);
    glPixelZoom(4.0f, 4.0f);
    glRasterPos2i(12, 12);
    draw_pattern();
    glWindowPos2i(4, -40);
    draw_pattern();
    glPixelZoom(1.0f, 1.0f);
    glDisable(GL_SCISSOR_TEST);
    show();

    /* 6. Copies of cell 1's first pattern (window (10, 130)): zoomed, then overlapping. */
    cell(1, 1);
    glPixelZoom(2.0f, 2.0f);
    glRasterPos2i(8, 8);
    glCopyPixels(10, 130, N, N, GL_STENCIL);
    glPixelZoom(1.0f, 1.0f);
    glRasterPos2i(13, 70);
    glCopyPixels(128, 8, 48, 40, GL_STENCIL);
    show();

    /* 7. A copy through the write mask 0x07 (over indices 0x28 drawn first) and a
     * scissor box. */
    cell(2, 1);
    glPixelZoom(90.0f, 90.0f);
    glRasterPos2i(10, 10);
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &fill);
    glStencilMask(0x07);
    glEnable(GL_SCISSOR_TEST);
    glScissor(250, 0, 90, 100);
    glPixelZoom(3.0f, 3.0f);
    glRasterPos2i(4, 4);
    glCopyPixels(10, 130, N, N, GL_STENCIL);
    glDisable(GL_SCISSOR_TEST);
    glStencilMask(0xFF);
    glPixelZoom(1.0f, 1.0f);
    show();

    /* 8. Past the stencil and depth tests and the colour mask. */
    cell(3, 1);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xFF);
    glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glPixelZoom(3.0f, 3.0f);
    glRasterPos2i(20, 20);
    draw_pattern();
    glPixelZoom(1.0f, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    show();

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
    int x, y;
    for (y = 0; y < N; y++)
        for (x = 0; x < N; x++)
            pattern[y * N + x] = (GLubyte)(1 + x / 4 + 6 * (y / 8));
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(480, 240);
    glutCreateWindow("stencil_pixels");
    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glDisable(GL_DITHER);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
