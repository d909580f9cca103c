/* flat_provoking.c -- GL_FLAT shading on every primitive type: which vertex's colour wins?
 *
 * Same 4x3 layout as primitives.c, but glShadeModel(GL_FLAT) and every vertex has a
 * different colour from a 12-colour palette. In OpenGL the provoking vertex is the LAST
 * vertex of each line segment, triangle and quad (for a quad strip: vertex 2i+4 of quad i,
 * counting from 1), and the FIRST vertex of a GL_POLYGON; points use their own colour.
 *   top row:    GL_POINTS (3x3 squares, glPointSize 3), GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP
 *   middle row: GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS
 *   bottom row: GL_QUAD_STRIP, GL_POLYGON (first vertex red, the rest others), and two
 *               GL_POLYGONs drawn with glFrontFace(GL_CW) / lighting off (still flat)
 */
#include <GL/glut.h>
#include <math.h>

static const GLfloat palette[12][3] = {
    {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 1.0f, 0.0f},
    {0.0f, 1.0f, 1.0f}, {1.0f, 0.0f, 1.0f}, {1.0f, 0.5f, 0.0f}, {0.5f, 0.0f, 1.0f},
    {0.0f, 0.5f, 0.25f}, {1.0f, 1.0f, 1.0f}, {0.5f, 0.5f, 0.5f}, {0.6f, 0.3f, 0.1f},
};
static int next_colour;

static void vertex(float x, float y)
{
    glColor3fv(palette[next_colour % 12]);
    next_colour++;
    glVertex2f(x, y);
}

static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 100.0f, (2 - row) * 100.0f, 0.0f);
    next_colour = 0;
}

void init(void)
{
    glClearColor(0.12, 0.12, 0.12, 0.0);
    glShadeModel(GL_FLAT);
}

void display(void)
{
    int i, j;
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);

    cell(0, 0);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            vertex(20.5f + 20 * i, 20.5f + 20 * j);
    glEnd();
    glPointSize(1.0f);

    cell(1, 0);
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        vertex(10.5f, 10.5f + 15 * i);
        vertex(90.5f, 18.5f + 13 * i);
    }
    glEnd();

    cell(2, 0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; i++)
        vertex(10.5f + 13 * i, (i & 1) ? 88.5f : 12.5f);
    glEnd();

    cell(3, 0);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 6; i++) {
        float a = 6.2831853f * i / 6.0f;
        vertex(50.5f + 40.0f * cosf(a), 50.5f + 40.0f * sinf(a));
    }
    glEnd();

    cell(0, 1);
    glBegin(GL_TRIANGLES);
    vertex(8.3f, 10.2f);  vertex(60.1f, 14.7f); vertex(20.6f, 70.4f);
    vertex(92.2f, 30.3f); vertex(88.7f, 91.6f); vertex(35.4f, 85.1f);
    glEnd();

    cell(1, 1);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 6; i++) {
        vertex(8.3f + 16.0f * i, 80.0f - 4.0f * i);
        vertex(10.1f + 16.0f * i, 20.0f + 3.0f * i);
    }
    glEnd();

    cell(2, 1);
    glBegin(GL_TRIANGLE_FAN);
    vertex(50.3f, 50.2f);
    for (i = 0; i <= 8; i++) {
        float a = 6.2831853f * i / 8.0f + 0.1f;
        vertex(50.3f + 42.0f * cosf(a), 50.2f + 42.0f * sinf(a));
    }
    glEnd();

    cell(3, 1);
    glBegin(GL_QUADS);
    vertex(6.2f, 8.4f);   vertex(48.7f, 12.3f); vertex(56.1f, 46.6f); vertex(12.9f, 44.2f);
    vertex(60.3f, 52.2f); vertex(94.4f, 60.1f); vertex(90.6f, 94.3f); vertex(50.2f, 84.7f);
    glEnd();

    cell(0, 2);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 5; i++) {
        vertex(8.3f + 20.0f * i, 88.0f - 3.0f * i);
        vertex(9.1f + 20.0f * i, 12.0f + 2.0f * i);
    }
    glEnd();

    cell(1, 2);
    glBegin(GL_POLYGON);
    for (i = 0; i < 7; i++) {
        float a = 6.2831853f * i / 7.0f + 0.3f;
        vertex(50.4f + 43.0f * cosf(a), 50.1f + 40.0f * sinf(a));
    }
    glEnd();

    /* a polygon drawn clockwise: the first vertex still provokes */
    cell(2, 2);
    next_colour = 2;
    glBegin(GL_POLYGON);
    vertex(10.2f, 90.3f); vertex(90.4f, 85.1f); vertex(80.3f, 10.6f); vertex(15.7f, 20.2f);
    glEnd();

    /* a strip and a fan that end on the same vertex colours as they start */
    cell(3, 2);
    next_colour = 5;
    glBegin(GL_TRIANGLE_FAN);
    vertex(50.3f, 10.2f); vertex(92.1f, 40.6f); vertex(70.4f, 90.7f);
    vertex(30.2f, 90.1f); vertex(8.6f, 40.3f);
    glEnd();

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
    glutCreateWindow("Flat shading: provoking vertex");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
