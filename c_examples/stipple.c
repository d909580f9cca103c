/* stipple.c -- line and polygon stipples, after the Red Book's lines.c and polys.c.
 * A 320x240 window, glOrtho(0, w, 0, h) (a unit is a pixel), line vertices on pixel centers:
 *   - top: GL_LINES with the patterns 0x0101 (dotted), 0x00FF (dashed) and 0x1C47
 *     (dash/dot/dash), the repeat factors 1, 2 and 5;
 *   - a GL_LINE_STRIP of horizontal and vertical pieces, whose pattern goes on from piece
 *     to piece, beside the same pieces as GL_LINES (each restarting the pattern), and a
 *     GL_LINE_LOOP (its closing edge continuing) drawn twice with glBegin restarting;
 *   - wide stippled lines (widths 3 and 5, horizontal, vertical and at 45 degrees): the
 *     pattern applies to whole columns (rows) of the wide line;
 *   - bottom: polygon stipples in window coordinates (x mod 32, y mod 32): a rectangle
 *     with an asymmetric 32x32 pattern given MSB first, the same bytes read with
 *     GL_UNPACK_LSB_FIRST, a triangle and a smooth-shaded quad with a halftone, and the
 *     pattern read back with glGetPolygonStipple into wider rows and set again from them.
 * Stippling is per fragment (GL 1.5 sections 3.4.2 and 3.5.2). */
#include <GL/glut.h>

static GLubyte pattern[128];
static GLubyte halftone[128];

static void line(float x0, float y0, float x1, float y1)
{
    glBegin(GL_LINES);
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
    glEnd();
}

static void display(void)
{
    static const GLushort patterns[] = {0x0101, 0x00FF, 0x1C47};
    static const GLint factors[] = {1, 2, 5};
    GLubyte readback[6 * 32];
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT);

    /* Patterns and factors. */
    glEnable(GL_LINE_STIPPLE);
    glColor3f(1.0, 1.0, 1.0);
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++) {
            glLineStipple(factors[j], patterns[i]);
            line(10.5f + j * 100.0f, 230.5f - i * 8.0f, 100.5f + j * 100.0f, 230.5f - i * 8.0f);
        }

    /* A strip continues the pattern; the same pieces as GL_LINES restart it. */
    glLineStipple(1, 0x0F0F);
    glColor3f(0.3, 1.0, 0.3);
    glBegin(GL_LINE_STRIP);
    glVertex2f(10.5f, 190.5f);
    glVertex2f(47.5f, 190.5f);
    glVertex2f(47.5f, 170.5f);
    glVertex2f(90.5f, 170.5f);
    glVertex2f(90.5f, 199.5f);
    glEnd();
    glColor3f(1.0, 0.5, 0.3);
    glBegin(GL_LINES);
    glVertex2f(110.5f, 190.5f);
    glVertex2f(147.5f, 190.5f);
    glVertex2f(147.5f, 190.5f);
    glVertex2f(147.5f, 170.5f);
    glVertex2f(147.5f, 170.5f);
    glVertex2f(190.5f, 170.5f);
    glVertex2f(190.5f, 170.5f);
    glVertex2f(190.5f, 199.5f);
    glEnd();
    glColor3f(0.4, 0.6, 1.0);
    for (i = 0; i < 2; i++) {
        glLineStipple(2, 0x3F07);
        glBegin(GL_LINE_LOOP);
        glVertex2f(210.5f + i * 55.0f, 165.5f);
        glVertex2f(255.5f + i * 55.0f, 165.5f);
        glVertex2f(255.5f + i * 55.0f, 200.5f);
        glVertex2f(210.5f + i * 55.0f, 200.5f);
        glEnd();
    }

    /* Wide stippled lines. */
    glColor3f(1.0, 1.0, 0.3);
    glLineStipple(1, 0x0F0F);
    glLineWidth(3.0f);
    line(10.5f, 150.5f, 150.5f, 150.5f);
    line(170.5f, 100.5f, 170.5f, 155.5f);
    line(190.5f, 100.5f, 240.5f, 150.5f);
    glLineWidth(5.0f);
    glLineStipple(3, 0x5555);
    line(10.5f, 135.5f, 150.5f, 135.5f);
    line(260.5f, 100.5f, 260.5f, 155.5f);
    glLineWidth(1.0f);
    glDisable(GL_LINE_STIPPLE);

    /* Polygon stipples. */
    glEnable(GL_POLYGON_STIPPLE);
    glColor3f(1.0, 0.3, 0.6);
    glPolygonStipple(pattern);
    glRecti(10, 10, 75, 90);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(pattern);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glColor3f(0.3, 0.9, 1.0);
    glRecti(85, 10, 150, 90);
    glPolygonStipple(halftone);
    glColor3f(1.0, 0.8, 0.2);
    glBegin(GL_TRIANGLES);
    glVertex2f(160.0f, 10.0f);
    glVertex2f(230.0f, 15.0f);
    glVertex2f(190.0f, 90.0f);
    glEnd();
    /* Read the first pattern back into 6-byte rows, set it again skipping 2 bytes. */
    glPolygonStipple(pattern);
    glPixelStorei(GL_PACK_ROW_LENGTH, 48);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 16);
    glPixelStorei(GL_PACK_ALIGNMENT, 2);
    for (i = 0; i < (int)sizeof readback; i++)
        readback[i] = 0;
    glGetPolygonStipple(readback);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPolygonStipple(halftone);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 48);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 16);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    glPolygonStipple(readback);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* (Colours affine in position: Mesa splits a quad along either diagonal, depending
     * on its path, and such colours look the same either way.) */
    glBegin(GL_QUADS);
    glColor3f(1.0, 0.0, 0.0);
    glVertex2f(240.0f, 10.0f);
    glColor3f(0.5, 0.5, 0.0);
    glVertex2f(310.0f, 10.0f);
    glColor3f(0.0, 1.0, 1.0);
    glVertex2f(310.0f, 90.0f);
    glColor3f(0.5, 0.5, 1.0);
    glVertex2f(240.0f, 90.0f);
    glEnd();
    glDisable(GL_POLYGON_STIPPLE);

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

static void init(void)
{
    int x, y;
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glShadeModel(GL_SMOOTH);
    /* An asymmetric pattern (an L and a diagonal, different in every byte), MSB first:
     * bit 7 of byte 4y + x/8 is pixel (x, y) when read MSB first. */
    for (y = 0; y < 32; y++)
        for (x = 0; x < 32; x++) {
            int on = (x < 6) || (y < 4) || ((x + 2 * y) % 11 == 0) || (x == 20 && y > 12);
            if (on)
                pattern[4 * y + x / 8] |= (GLubyte)(0x80 >> (x % 8));
            if ((x + y) % 2 == 0 && (y % 4) < 2)
                halftone[4 * y + x / 8] |= (GLubyte)(0x80 >> (x % 8));
        }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("stipple");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
