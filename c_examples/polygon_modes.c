/* polygon_modes.c -- glPolygonMode per face with glEdgeFlag (GL 1.5 sections 2.6.2 and
 * 3.5.4). A 320x240 window, glOrtho(0, w, 0, h), vertices on pixel centers:
 *   - top row, GL_LINE: a GL_POLYGON hexagon with every other edge flagged off; two
 *     GL_TRIANGLES making a quad whose shared diagonal is flagged off (the classic use);
 *     a GL_QUADS quad with one edge off (glEdgeFlagv);
 *   - middle row, GL_POINT (size 3): the same hexagon and quad: a vertex whose edge is
 *     flagged off is not drawn;
 *   - bottom row: front faces GL_LINE and back faces GL_FILL, then front GL_POINT and back
 *     GL_LINE, on a counter-clockwise and a clockwise triangle each; and a filled polygon
 *     (GL_FILL ignores the flags).
 * Edges are drawn as lines from each flagged vertex to the next; in GL_POINT mode the
 * flagged vertices are drawn as points.
 *
 * Not drawn here because Mesa's llvmpipe is not the spec there: triangle strips, fans and
 * quad strips ignore edge flags (GL 1.5 section 2.6.2: only polygons, independent
 * triangles and quads have flagged edges), so a GL_TRIANGLE_STRIP given with
 * glEdgeFlag(GL_FALSE) in GL_LINE mode shows every edge in softgl, and none in llvmpipe,
 * which applies the flags to strips too (src/context/style.rs tests softgl's). */
#include <GL/glut.h>
#include <math.h>

static void hexagon(float cx, float cy, float r)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        float a = i * 3.14159265f / 3.0f;
        glEdgeFlag(i % 2 == 0 ? GL_TRUE : GL_FALSE);
        glVertex2f(floorf(cx + r * cosf(a)) + 0.5f, floorf(cy + r * sinf(a)) + 0.5f);
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
}

static void split_quad(float x, float y, float s)
{
    /* Two triangles; the diagonal from (x + s, y) to (x, y + s) is an inner edge. */
    glBegin(GL_TRIANGLES);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x, y);
    glEdgeFlag(GL_FALSE);
    glVertex2f(x + s, y);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x, y + s);
    glEdgeFlag(GL_FALSE);
    glVertex2f(x, y + s);
    glEdgeFlag(GL_TRUE);
    glVertex2f(x + s, y);
    glVertex2f(x + s, y + s);
    glEnd();
}

static void one_edge_off_quad(float x, float y, float s)
{
    static const GLboolean on = GL_TRUE, off = GL_FALSE;
    glBegin(GL_QUADS);
    glEdgeFlagv(&on);
    glVertex2f(x, y);
    glVertex2f(x + s, y);
    glEdgeFlagv(&off);
    glVertex2f(x + s, y + s);
    glEdgeFlagv(&on);
    glVertex2f(x, y + s);
    glEnd();
}

static void triangle(float x, float y, int clockwise)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(x, y);
    if (clockwise) {
        glVertex2f(x + 15.0f, y + 45.0f);
        glVertex2f(x + 40.0f, y + 5.0f);
    } else {
        glVertex2f(x + 40.0f, y + 5.0f);
        glVertex2f(x + 15.0f, y + 45.0f);
    }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);

    /* GL_LINE with edge flags. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1.0, 1.0, 0.4);
    hexagon(40.0f, 200.0f, 28.0f);
    glColor3f(0.4, 1.0, 0.4);
    split_quad(90.5f, 175.5f, 50.0f);
    glColor3f(0.4, 0.8, 1.0);
    one_edge_off_quad(160.5f, 175.5f, 50.0f);

    /* GL_POINT with edge flags. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glPointSize(3.0f);
    glColor3f(1.0, 1.0, 0.4);
    hexagon(40.0f, 125.0f, 28.0f);
    glColor3f(0.4, 1.0, 0.4);
    split_quad(90.5f, 100.5f, 50.0f);
    glColor3f(0.4, 0.8, 1.0);
    one_edge_off_quad(160.5f, 100.5f, 50.0f);
    glPointSize(1.0f);

    /* Different modes per face. */
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_FILL);
    glColor3f(1.0, 0.6, 0.2);
    triangle(10.5f, 15.5f, 0);
    triangle(60.5f, 15.5f, 1);
    glPolygonMode(GL_FRONT, GL_POINT);
    glPolygonMode(GL_BACK, GL_LINE);
    glPointSize(2.0f);
    glColor3f(0.6, 0.6, 1.0);
    triangle(120.5f, 15.5f, 0);
    triangle(170.5f, 15.5f, 1);
    glPointSize(1.0f);

    /* GL_FILL ignores the flags. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColor3f(0.8, 0.8, 0.8);
    hexagon(260.0f, 50.0f, 30.0f);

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
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("polygon_modes");
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
