/* bitmaps.c -- glBitmap glyphs, as GLUT's bitmap fonts and the Red Book's drawf.c use them.
 *
 * glOrtho(0, w, 0, h), so raster positions are window coordinates. A 256x192 window:
 *   - the Red Book's "F" (10x12, two bytes a row), three in a row with xmove 11;
 *   - the same glyph with x/y origins, fractional moves and ymove, at raster positions on
 *     pixel corners, centers and quarters (floor(x - xorig) decides the column);
 *   - GL_UNPACK_LSB_FIRST with the bytes mirrored (the same picture);
 *   - GL_UNPACK_ALIGNMENT 4 (rows padded to 4 bytes), GL_UNPACK_ROW_LENGTH and
 *     GL_UNPACK_SKIP_PIXELS / SKIP_ROWS taking glyphs out of a glyph sheet;
 *   - the raster color latched at glRasterPos (a later glColor changes nothing), a NULL
 *     bitmap that only moves, an invalid raster position (nothing drawn, no move),
 *     glWindowPos putting a glyph partly off the window;
 *   - a lit raster color, the depth test against a polygon, blending. */
#define GL_GLEXT_PROTOTYPES /* glWindowPos (GL 1.4) is declared in glext.h */
#include <GL/glut.h>
#include <stddef.h>

static const GLubyte F[24] = {
    0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0x00,
    0xff, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xc0, 0x00, 0xff, 0xc0, 0xff, 0xc0};

/* F with each byte's bits in the other order, for GL_UNPACK_LSB_FIRST. */
static GLubyte F_lsb[24];

/* An arrow, 7x7, rows padded to 4 bytes (alignment 4). */
static const GLubyte arrow[28] = {
    0x10, 0, 0, 0, 0x38, 0, 0, 0, 0x7c, 0, 0, 0, 0xfe, 0, 0, 0,
    0x38, 0, 0, 0, 0x38, 0, 0, 0, 0x38, 0, 0, 0};

/* A sheet of 4 glyphs of 8x8 side by side: 32 pixels = 4 bytes a row, 8 rows. Glyph k
 * is in byte k of each row. */
static GLubyte sheet[32];

static void glyphs(void)
{
    int i, r;
    for (i = 0; i < 24; i++) {
        GLubyte b = F[i], m = 0;
        for (r = 0; r < 8; r++)
            if (b & (1 << r))
                m |= (GLubyte)(0x80 >> r);
        F_lsb[i] = m;
    }
    for (r = 0; r < 8; r++) {
        sheet[r * 4 + 0] = (GLubyte)(r == 0 || r == 7 ? 0xff : 0x81); /* box */
        sheet[r * 4 + 1] = (GLubyte)(0x80 >> r | 0x01 << r);           /* X */
        sheet[r * 4 + 2] = (GLubyte)(r < 4 ? 0xf0 : 0x0f);             /* checker */
        sheet[r * 4 + 3] = (GLubyte)(1 << (r % 8));                    /* diagonal */
    }
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Red Book drawf.c */
    glColor3f(1.0, 1.0, 1.0);
    glRasterPos2i(20, 20);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);

    /* Origins and fractional moves, on corners, centers and quarters. */
    glColor3f(1.0, 0.3, 0.3);
    glRasterPos2f(70.0, 20.0);
    glBitmap(10, 12, 2.0, 3.0, 12.5, 0.0, F);  /* at (68, 17) */
    glBitmap(10, 12, 2.0, 3.0, 12.5, 1.5, F);  /* x 82.5 - 2 = 80.5: column 80 */
    glBitmap(10, 12, 0.5, 0.5, 12.25, 0.0, F); /* from (95, 21.5): (94, 21) */
    glBitmap(10, 12, -1.0, 0.0, 0.0, 0.0, F);  /* from (107.25, 21.5): (108, 21) */
    glRasterPos2f(130.5, 20.5);
    glBitmap(10, 12, 0.0, 0.0, 0.0, 0.0, F);
    glRasterPos2f(145.75, 20.25);
    glBitmap(10, 12, 0.0, 0.0, 0.0, 0.0, F);

    /* LSB first: the same F. */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glColor3f(0.3, 1.0, 0.3);
    glRasterPos2i(170, 20);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F_lsb);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    /* ... and the plain F read LSB first: its mirror image per byte. */
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);

    /* Alignment 4. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glColor3f(0.3, 0.6, 1.0);
    glRasterPos2i(20, 50);
    for (i = 0; i < 5; i++)
        glBitmap(7, 7, 3.0, 3.0, 9.0, 2.0, arrow);

    /* A glyph sheet: ROW_LENGTH 32, SKIP_PIXELS picks the glyph, SKIP_ROWS cuts rows. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
    glColor3f(1.0, 1.0, 0.0);
    glRasterPos2i(80, 50);
    for (i = 0; i < 4; i++) {
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8 * i);
        glBitmap(8, 8, 0.0, 0.0, 10.0, 0.0, sheet);
    }
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3); /* straddles bytes */
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glBitmap(8, 6, 0.0, 0.0, 10.0, 0.0, sheet);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);

    /* The raster color is latched; a NULL bitmap moves; invalid positions draw nothing. */
    glColor3f(1.0, 0.0, 1.0);
    glRasterPos2i(20, 80);
    glColor3f(0.0, 1.0, 0.0); /* not the bitmap's */
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);
    glBitmap(0, 0, 0.0, 0.0, 20.0, 0.0, NULL);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);
    glRasterPos2i(-10, 80); /* outside: invalid */
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);
    glColor3f(0.0, 1.0, 1.0);
    glWindowPos2i(-4, 80); /* valid, partly off the window */
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);
    glWindowPos2f(250.0, 80.0);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);

    /* A lit raster color: light 0 from +z on a red material. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    {
        GLfloat red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, red);
    }
    glNormal3f(0.0, 0.0, 1.0);
    glRasterPos2i(100, 80);
    glDisable(GL_LIGHTING);
    glBitmap(10, 12, 0.0, 0.0, 11.0, 0.0, F);

    /* The depth test: a polygon at z = 0; glyphs in front (z 0.5) and behind (z -0.5). */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.4, 0.4, 0.4);
    glRecti(20, 110, 120, 140);
    glColor3f(1.0, 1.0, 1.0);
    for (i = 0; i < 8; i++) {
        glRasterPos3f(14.0f + i * 14.0f, 120.0f, i % 2 ? 0.5f : -0.5f);
        glBitmap(10, 12, 0.0, 0.0, 0.0, 0.0, F);
    }
    glDisable(GL_DEPTH_TEST);

    /* Blending: a half-transparent raster color over a bar. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor3f(0.0, 0.0, 1.0);
    glRecti(140, 110, 240, 140);
    glColor4f(1.0, 1.0, 0.0, 0.5);
    glRasterPos2i(150, 120);
    for (i = 0; i < 7; i++)
        glBitmap(10, 12, 0.0, 0.0, 12.0, 0.0, F);
    glDisable(GL_BLEND);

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
    glutInitWindowSize(256, 192);
    glutCreateWindow("bitmaps");
    glyphs();
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
