/* aligned.c -- geometry exactly aligned with the pixel grid, where rasterizers differ most:
 * edges through pixel centers and on pixel edges, lines on pixel edges and through centers,
 * points on pixel corners and centers, wide lines and points, polygon modes.
 *
 * glOrtho(0, w, 0, h) so one unit is one pixel, flat colours only. A 256x256 window:
 *   - the Red Book's "hello" square, scaled: glOrtho(0,1,0,1) quad from 0.25 to 0.75 in a
 *     64x64 viewport (edges through pixel centers);
 *   - glRecti squares (edges on pixel edges) and glRectf squares at .5 (through centers),
 *     one of them given clockwise;
 *   - triangles with edges through pixel centers, sharing their diagonal;
 *   - a grid of GL_LINES at integer coordinates (on pixel edges) and one at .5;
 *   - line loops around integer and .5 squares; lines of width 2 and 3;
 *   - points of sizes 1 to 4 at integer, .5 and .25/.75 coordinates;
 *   - rectangles in GL_LINE and GL_POINT polygon mode.
 * Every program built from integer coordinates and glOrtho(0, w, 0, h) depends on these
 * rules; tests/images.rs compares this one with Mesa's pixels exactly (no shift forgiven). */
#include <GL/glut.h>

static void line(float x0, float y0, float x1, float y1)
{
    glBegin(GL_LINES);
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
    glEnd();
}

static void point(float x, float y)
{
    glBegin(GL_POINTS);
    glVertex2f(x, y);
    glEnd();
}

static void display(void)
{
    int i;
    float s;
    glClear(GL_COLOR_BUFFER_BIT);

    /* Red Book hello, in the bottom-left 64x64 pixels. */
    glViewport(0, 0, 64, 64);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_POLYGON);
    glVertex3f(0.25, 0.25, 0.0);
    glVertex3f(0.75, 0.25, 0.0);
    glVertex3f(0.75, 0.75, 0.0);
    glVertex3f(0.25, 0.75, 0.0);
    glEnd();

    glViewport(0, 0, 256, 256);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Squares: on pixel edges, through pixel centers, clockwise, touching. */
    glColor3f(1.0, 0.0, 0.0);
    glRecti(70, 4, 80, 14);
    glColor3f(0.0, 1.0, 0.0);
    glRectf(82.5, 4.5, 92.5, 14.5);
    glColor3f(0.0, 0.0, 1.0);
    glRectf(104.5, 14.5, 94.5, 4.5);
    glColor3f(1.0, 1.0, 0.0);
    glRecti(106, 4, 111, 14);
    glColor3f(0.0, 1.0, 1.0);
    glRecti(111, 4, 116, 14);

    /* Two triangles through pixel centers sharing a diagonal. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0, 0.5, 0.0);
    glVertex2f(120.5, 4.5);
    glVertex2f(140.5, 4.5);
    glVertex2f(120.5, 24.5);
    glColor3f(0.5, 0.0, 1.0);
    glVertex2f(140.5, 24.5);
    glVertex2f(120.5, 24.5);
    glVertex2f(140.5, 4.5);
    glEnd();

    /* A grid of lines on pixel edges, and one through pixel centers. */
    glColor3f(1.0, 1.0, 1.0);
    for (i = 0; i <= 5; i++) {
        line(150.0f + i * 6.0f, 4.0f, 150.0f + i * 6.0f, 34.0f);
        line(150.0f, 4.0f + i * 6.0f, 180.0f, 4.0f + i * 6.0f);
    }
    glColor3f(1.0, 0.0, 1.0);
    for (i = 0; i <= 5; i++) {
        line(190.5f + i * 6.0f, 4.5f, 190.5f + i * 6.0f, 34.5f);
        line(190.5f, 4.5f + i * 6.0f, 220.5f, 4.5f + i * 6.0f);
    }
    /* Reversed direction, diagonals. */
    glColor3f(0.0, 1.0, 0.0);
    line(250.0f, 4.0f, 226.0f, 4.0f);
    line(226.0f, 10.5f, 250.0f, 10.5f);
    line(250.5f, 34.5f, 226.5f, 16.5f);
    line(226.0f, 40.0f, 250.0f, 64.0f);

    /* Line loops around integer and .5 squares. */
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_LINE_LOOP);
    glVertex2i(70, 40);
    glVertex2i(90, 40);
    glVertex2i(90, 60);
    glVertex2i(70, 60);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(95.5, 40.5);
    glVertex2f(115.5, 40.5);
    glVertex2f(115.5, 60.5);
    glVertex2f(95.5, 60.5);
    glEnd();

    /* Wide lines. */
    glColor3f(0.0, 1.0, 1.0);
    glLineWidth(2.0);
    line(120.0f, 40.0f, 140.0f, 40.0f);
    line(120.5f, 46.5f, 140.5f, 46.5f);
    line(144.0f, 40.0f, 144.0f, 60.0f);
    line(150.5f, 40.5f, 150.5f, 60.5f);
    glLineWidth(3.0);
    line(120.0f, 54.0f, 140.0f, 54.0f);
    line(120.5f, 60.5f, 140.5f, 60.5f);
    line(158.0f, 40.0f, 158.0f, 60.0f);
    line(164.5f, 40.5f, 164.5f, 60.5f);
    glLineWidth(1.0);

    /* Points of sizes 1 to 4 on corners, centers and in between. */
    glColor3f(1.0, 1.0, 1.0);
    for (i = 0; i < 4; i++) {
        s = (float)(i + 1);
        glPointSize(s);
        point(175.0f + i * 10.0f, 45.0f);
        point(175.5f + i * 10.0f, 55.5f);
        point(175.25f + i * 10.0f, 65.75f);
    }
    glPointSize(1.0);

    /* Polygon modes. */
    glColor3f(1.0, 0.5, 0.5);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glRecti(10, 80, 40, 110);
    glRectf(50.5, 80.5, 80.5, 110.5);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glRecti(90, 80, 120, 110);
    glRectf(130.5, 80.5, 160.5, 110.5);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* A checkerboard of 4x4 glRecti cells: every edge shared, no gaps, no overlaps. */
    for (i = 0; i < 64; i++) {
        int cx = i % 8, cy = i / 8;
        if ((cx + cy) % 2)
            glColor3f(0.8, 0.8, 0.8);
        else
            glColor3f(0.3, 0.3, 0.6);
        glRecti(170 + cx * 4, 80 + cy * 4, 174 + cx * 4, 84 + cy * 4);
    }

    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("aligned");
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
