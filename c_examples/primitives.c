/* primitives.c -- all ten glBegin primitive types plus glRect, smooth shaded.
 *
 * A 4x3 grid of 100x100 cells in a 400x300 window, one primitive type per cell, every
 * vertex with its own colour (GL_SMOOTH), drawn with gluOrtho2D so one unit is one pixel.
 * Point and line vertices sit on pixel centres (x.5) so no rasterizer has to break a tie.
 *   top row:    GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP
 *   middle row: GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS
 *   bottom row: GL_QUAD_STRIP, GL_POLYGON, glRectf (one colour), glRecti/glRects/glRectd
 */
#include <GL/glut.h>
#include <math.h>

static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 100.0f, (2 - row) * 100.0f, 0.0f);
}

static void hue(float t)
{
    /* a smooth colour wheel, t in [0,1) */
    float r = 0.5f + 0.5f * cosf(6.2831853f * t);
    float g = 0.5f + 0.5f * cosf(6.2831853f * (t - 1.0f / 3.0f));
    float b = 0.5f + 0.5f * cosf(6.2831853f * (t - 2.0f / 3.0f));
    glColor3f(r, g, b);
}

void init(void)
{
    glClearColor(0.15, 0.15, 0.2, 0.0);
    glShadeModel(GL_SMOOTH);
}

void display(void)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);

    /* GL_POINTS: a 9x9 grid of single pixels */
    cell(0, 0);
    glBegin(GL_POINTS);
    for (i = 0; i < 9; i++)
        for (j = 0; j < 9; j++) {
            glColor3f(i / 8.0f, j / 8.0f, 1.0f - i / 8.0f);
            glVertex2f(10.5f + 10 * i, 10.5f + 10 * j);
        }
    glEnd();

    /* GL_LINES: a fan of separate segments, colour interpolated along each */
    cell(1, 0);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        float a = 3.14159265f * i / 8.0f;
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(50.5f, 15.5f);
        hue(i / 8.0f);
        glVertex2f(50.5f + 40.0f * cosf(a), 15.5f + 75.0f * sinf(a));
    }
    glEnd();

    /* GL_LINE_STRIP: a zig-zag */
    cell(2, 0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 9; i++) {
        hue(i / 9.0f);
        glVertex2f(10.5f + 10 * i, (i & 1) ? 85.5f : 15.5f);
    }
    glEnd();

    /* GL_LINE_LOOP: a pentagram */
    cell(3, 0);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) {
        float a = 1.5707963f + 2.0f * 6.2831853f * i / 5.0f;
        hue(i / 5.0f);
        glVertex2f(50.5f + 40.0f * cosf(a), 50.5f + 40.0f * sinf(a));
    }
    glEnd();

    /* GL_TRIANGLES: two triangles */
    cell(0, 1);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(8.3f, 10.2f);
    glColor3f(0, 1, 0); glVertex2f(60.1f, 14.7f);
    glColor3f(0, 0, 1); glVertex2f(20.6f, 70.4f);
    glColor3f(1, 1, 0); glVertex2f(92.2f, 30.3f);
    glColor3f(0, 1, 1); glVertex2f(88.7f, 91.6f);
    glColor3f(1, 0, 1); glVertex2f(35.4f, 85.1f);
    glEnd();

    /* GL_TRIANGLE_STRIP: a wavy ribbon */
    cell(1, 1);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        float x = 8.3f + 12.0f * i;
        float y = 30.0f + 10.0f * sinf(i * 0.9f);
        hue(i / 8.0f);
        glVertex2f(x, y + 40.0f);
        glColor3f(0.1f * i, 0.2f, 0.9f - 0.1f * i);
        glVertex2f(x + 2.5f, y);
    }
    glEnd();

    /* GL_TRIANGLE_FAN: a disc with a white centre */
    cell(2, 1);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(50.3f, 50.2f);
    for (i = 0; i <= 12; i++) {
        float a = 6.2831853f * i / 12.0f + 0.1f;
        hue(i / 12.0f);
        glVertex2f(50.3f + 42.0f * cosf(a), 50.2f + 42.0f * sinf(a));
    }
    glEnd();

    /* GL_QUADS: two quads, one a parallelogram, one a kite */
    cell(3, 1);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(6.2f, 8.4f);
    glColor3f(0, 1, 0); glVertex2f(48.7f, 12.3f);
    glColor3f(0, 0, 1); glVertex2f(56.1f, 46.6f);
    glColor3f(1, 1, 1); glVertex2f(12.9f, 44.2f);
    glColor3f(1, 1, 0); glVertex2f(70.3f, 52.2f);
    glColor3f(0, 1, 1); glVertex2f(94.4f, 70.1f);
    glColor3f(1, 0, 1); glVertex2f(70.6f, 94.3f);
    glColor3f(0.2f, 0.2f, 0.2f); glVertex2f(40.2f, 74.7f);
    glEnd();

    /* GL_QUAD_STRIP: a curved band */
    cell(0, 2);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 6; i++) {
        float a = 3.14159265f * i / 6.0f;
        hue(i / 7.0f);
        glVertex2f(50.2f + 44.0f * cosf(a), 8.3f + 84.0f * sinf(a) * 0.95f);
        glColor3f(0.9f, 0.9f - 0.12f * i, 0.3f);
        glVertex2f(50.2f + 20.0f * cosf(a), 8.3f + 40.0f * sinf(a));
    }
    glEnd();

    /* GL_POLYGON: a convex octagon */
    cell(1, 2);
    glBegin(GL_POLYGON);
    for (i = 0; i < 8; i++) {
        float a = 6.2831853f * i / 8.0f + 0.2f;
        hue(i / 8.0f);
        glVertex2f(50.4f + 43.0f * cosf(a), 50.1f + 40.0f * sinf(a));
    }
    glEnd();

    /* glRectf: rectangles take the current colour */
    cell(2, 2);
    glColor3f(0.9f, 0.5f, 0.1f);
    glRectf(10.0f, 10.0f, 90.0f, 60.0f);
    glColor3f(0.2f, 0.6f, 0.9f);
    glRectf(80.0f, 90.0f, 30.0f, 40.0f); /* corners given the other way round */

    /* glRecti / glRects / glRectd / glRectfv */
    cell(3, 2);
    glColor3ub(200, 40, 120);
    glRecti(10, 10, 60, 60);
    glColor3ub(40, 200, 120);
    glRects(40, 40, 90, 90);
    glColor3ub(230, 230, 60);
    glRectd(20.0, 70.0, 35.0, 92.0);
    {
        GLfloat a[2] = {65.0f, 8.0f}, b[2] = {92.0f, 30.0f};
        glColor3ub(120, 120, 250);
        glRectfv(a, b);
    }

    glFlush();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 400.0, 0.0, 300.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 300);
    glutCreateWindow("Primitives");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
