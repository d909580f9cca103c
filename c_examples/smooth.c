/* smooth.c -- antialiased lines, the Red Book's aargb.c way: GL_LINE_SMOOTH with
 * glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) and the hint at GL_NICEST, over a dark
 * background. A 320x240 window, glOrtho(0, w, 0, h) (a unit is a pixel):
 *   - top: horizontal lines of widths 1, 1.5 and 2.5 between fractional x and at
 *     fractional y (partly covered end and edge pixels), and stippled smooth lines;
 *   - middle: smooth lines of widths 1, 1.5, 2, 3 and 5, horizontal and vertical through
 *     pixel centers, and fans of lines of width 1 and 2.5 at angles from 0 to 90 degrees;
 *   - bottom: a smooth GL_LINE_LOOP and a colour-interpolated GL_LINE_STRIP zigzag.
 * Each fragment's alpha is multiplied by the area of its square inside the line's
 * rectangle (GL 1.5 section 3.4.2).
 *
 * Where Mesa's llvmpipe (the reference picture) is not the spec:
 *   - its coverage is a linear ramp of the distance to the line rather than the area: equal
 *     for horizontal and vertical edges, up to 0.09 more at 45 degrees (the fan's width-1
 *     line at 45 degrees: 255 against the spec's 236 at its center pixels, 102 against 92
 *     beside them; about 40 pixels differ by more than 16, which the image rule allows);
 *   - GL_POINT_SMOOTH draws hard-edged discs (the pixels whose center is inside the circle,
 *     alpha unchanged), with no coverage at all, so smooth points are not drawn here: the
 *     unit tests in src/raster/smooth.rs check softgl's against hand-computed areas.
 *   - GL_POLYGON_SMOOTH likewise has no coverage in llvmpipe (left out too). */
#include <GL/glut.h>
#include <math.h>

static void line(float x0, float y0, float x1, float y1)
{
    glBegin(GL_LINES);
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
    glEnd();
}

static void display(void)
{
    static const float widths[] = {1.0f, 1.5f, 2.0f, 3.0f, 5.0f};
    int i;
    glClear(GL_COLOR_BUFFER_BIT);

    /* Fractional ends and rows. */
    glColor4f(1.0f, 1.0f, 0.3f, 1.0f);
    glLineWidth(1.0f);
    line(10.25f, 225.0f, 150.75f, 225.0f);
    glLineWidth(1.5f);
    line(10.7f, 215.3f, 150.2f, 215.3f);
    glLineWidth(2.5f);
    line(10.0f, 204.0f, 150.0f, 204.0f);
    line(165.25f, 180.0f, 165.25f, 230.75f);
    /* Stippled smooth lines: the stipple picks unit pieces of the rectangle. */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x0F0F);
    glLineWidth(1.0f);
    line(180.5f, 225.5f, 310.5f, 225.5f);
    glLineStipple(1, 0x00FF);
    glLineWidth(2.0f);
    line(180.5f, 210.5f, 310.5f, 210.5f);
    glLineStipple(3, 0x1C47);
    line(180.0f, 195.0f, 310.0f, 195.0f);
    glDisable(GL_LINE_STIPPLE);

    /* Horizontal and vertical lines of several widths. */
    glColor4f(0.4f, 1.0f, 0.4f, 1.0f);
    for (i = 0; i < 5; i++) {
        glLineWidth(widths[i]);
        line(10.5f, 160.5f - i * 8.0f, 110.5f, 160.5f - i * 8.0f);
        line(130.5f + i * 10.0f, 100.5f, 130.5f + i * 10.0f, 170.5f);
    }

    /* A fan of lines at several angles, width 1 and 2.5. */
    glColor4f(0.5f, 0.7f, 1.0f, 1.0f);
    for (i = 0; i <= 6; i++) {
        float a = i * 3.14159265f / 12.0f;
        glLineWidth(1.0f);
        line(200.5f, 100.5f, 200.5f + 60.0f * cosf(a), 100.5f + 60.0f * sinf(a));
        glLineWidth(2.5f);
        line(240.5f, 20.5f, 240.5f + 70.0f * cosf(a), 20.5f + 70.0f * sinf(a));
    }

    /* A loop and a colour-interpolated strip. */
    glLineWidth(1.5f);
    glColor4f(1.0f, 0.5f, 0.2f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(20.5f, 20.5f);
    glVertex2f(80.5f, 25.5f);
    glVertex2f(75.5f, 85.5f);
    glVertex2f(15.5f, 80.5f);
    glEnd();
    glLineWidth(2.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 6; i++) {
        glColor4f(i / 5.0f, 0.3f, 1.0f - i / 5.0f, 1.0f);
        glVertex2f(100.5f + i * 15.0f, (i % 2) ? 80.5f : 20.5f);
    }
    glEnd();
    glLineWidth(1.0f);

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
    glClearColor(0.05f, 0.05f, 0.15f, 0.0f);
    glEnable(GL_LINE_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("smooth");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
