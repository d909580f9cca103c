/* point_params.c -- GL 1.4 point parameters: points whose size falls off with the eye
 * distance, the way particle systems use glPointParameter. A 400x200 window of 8x4 cells
 * of 50x50 pixels, each a gluPerspective(60) view down -z with one point at a depth that
 * grows along the row (2, 3, ... 9 units; the point lies 0.3 pixel off the view axis, so
 * that even sizes do not tie on a pixel corner):
 *   row 1: glPointSize(24), GL_POINT_DISTANCE_ATTENUATION (0, 0, 0.0625): size 96 / d;
 *   row 2: glPointSize(30), attenuation (1, 0.5, 0): 30 / sqrt(1 + d / 2);
 *   row 3: row 1's rule clamped by GL_POINT_SIZE_MIN 14 and GL_POINT_SIZE_MAX 30
 *          (glPointParameteri and glPointParameterf);
 *   row 4: no attenuation, glPointSize(3) and GL_POINT_FADE_THRESHOLD_SIZE 8: without
 *          multisampling the threshold changes nothing (GL 1.5 section 3.3), points of
 *          size 3 in every cell; colours from glColor4f with alpha 1.
 * The eye distance d is the length of the eye-space position (the spec); Mesa takes |z|
 * instead, the same on the view axis, which is why every point sits (nearly) on it. */
/* glPointParameter* is GL 1.4: declared by glext.h with GL_GLEXT_PROTOTYPES (Mesa headers). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <math.h>

#define CELL 50

static void cell_point(int col, int row, float z)
{
    /* Eye-space size of a pixel at depth z in a CELL-pixel view of fovy 60. */
    float pixel = 2.0f * (float)tan(30.0 * 3.14159265358979 / 180.0) * z / CELL;
    glViewport(col * CELL, (3 - row) * CELL, CELL, CELL);
    glBegin(GL_POINTS);
    glColor4f(0.3f + 0.1f * col, 1.0f - 0.2f * row, 0.4f + 0.15f * row, 1.0f);
    glVertex3f(0.3f * pixel, 0.3f * pixel, -z);
    glEnd();
}

static void row_of_points(int row)
{
    int col;
    for (col = 0; col < 8; col++)
        cell_point(col, row, 2.0f + col);
}

static void display(void)
{
    static const GLfloat quadratic[3] = {0.0f, 0.0f, 0.0625f};
    static const GLfloat linear[3] = {1.0f, 0.5f, 0.0f};
    static const GLfloat none[3] = {1.0f, 0.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT);

    glPointSize(24.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    row_of_points(0);

    glPointSize(30.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, linear);
    row_of_points(1);

    glPointSize(24.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
    glPointParameteri(GL_POINT_SIZE_MIN, 14);
    glPointParameterf(GL_POINT_SIZE_MAX, 30.0f);
    row_of_points(2);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 64.0f);

    glPointSize(3.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 8.0f);
    row_of_points(3);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1.0f);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    (void)w;
    (void)h;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, 1.0, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(8 * CELL, 4 * CELL);
    glutCreateWindow("point_params");
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
