/* clipping.c -- primitives crossing the near plane and primitives far outside the view.
 *
 * Left half (perspective, near plane at 1): a floor triangle and a wall triangle that each
 * have one vertex BEHIND the eye, so they are clipped at the near plane and the colours
 * along the new edges come from interpolating across the clipped edges (perspective-correct
 * in OpenGL); a triangle entirely behind the eye (must not show); a line crossing the near
 * plane too.
 * Right half (orthographic, gluOrtho2D(0,1,0,1), no depth test): a triangle whose vertices
 * are 2-4 viewports away (colours interpolated across the clipped edges), a flat triangle
 * 1e6 units across covering the top third (huge coordinates), a wedge of a triangle with a
 * vertex 1e5 units away crossing the right edge, a pentagon cut by the left and right
 * planes, and a quad cut by the bottom plane.
 * (Mesa splits a GL_QUADS quad along the v0-v2 diagonal when it needs no clipping but along
 * v1-v3 when it does, so the clipped quad here has affine colours: any split looks the same.)
 */
#include <GL/glut.h>

static int win_w = 400, win_h = 300;

void init(void)
{
    glClearColor(0.1, 0.1, 0.1, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
}

static void perspective_half(void)
{
    glViewport(0, 0, win_w / 2, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLdouble)(win_w / 2) / win_h, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* floor: the blue vertex is 3 units behind the eye */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.1f, 0.1f); glVertex3f(-5.3f, -1.2f, -14.0f);
    glColor3f(0.1f, 1.0f, 0.1f); glVertex3f(4.1f, -1.2f, -13.0f);
    glColor3f(0.1f, 0.2f, 1.0f); glVertex3f(0.4f, -1.2f, 3.0f);
    glEnd();

    /* a wall on the right, from far in front to behind the eye */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.2f); glVertex3f(1.1f, 2.5f, -9.0f);
    glColor3f(0.9f, 0.2f, 0.9f); glVertex3f(1.1f, -1.0f, -9.5f);
    glColor3f(0.2f, 0.9f, 0.9f); glVertex3f(1.1f, 0.6f, 2.0f);
    glEnd();

    /* entirely behind the eye: nothing of it may appear */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(-3.0f, -3.0f, 2.0f);
    glVertex3f(3.0f, -3.0f, 2.5f);
    glVertex3f(0.0f, 3.0f, 3.0f);
    glEnd();

    /* a line from in front of the eye to behind it */
    glBegin(GL_LINES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.5f, 1.3f, -6.0f);
    glColor3f(1.0f, 0.5f, 0.0f); glVertex3f(-0.3f, 0.2f, 4.0f);
    glEnd();
}

static void ortho_half(void)
{
    glViewport(win_w / 2, 0, win_w - win_w / 2, win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 1.0, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST); /* everything here is at z = 0: drawing order decides */

    /* vertices 2-4 viewports away: the colours must still interpolate correctly inside */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex2f(-2.3f, -1.6f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex2f(3.2f, 0.1f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex2f(0.3f, 4.1f);
    glEnd();

    /* vertices 1e4 to 1e6 units away: a flat band over the top third */
    glBegin(GL_TRIANGLES);
    glColor3f(0.1f, 0.1f, 0.4f); glVertex2f(-1.0e6f, 0.62f);
    glColor3f(0.1f, 0.1f, 0.4f); glVertex2f(1.0e6f, 0.66f);
    glColor3f(0.1f, 0.1f, 0.4f); glVertex2f(0.2f, 1.0e4f);
    glEnd();

    /* one vertex 1e5 units away: a wedge of it crosses the right edge */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(0.55f, 1.3f);
    glColor3f(0.0f, 0.0f, 0.0f); glVertex2f(100000.0f, -90000.0f);
    glColor3f(1.0f, 0.6f, 0.0f); glVertex2f(1.3f, 0.42f);
    glEnd();

    /* a pentagon sticking out on the left and the right, a distinct colour at each vertex
       (a polygon is a fan from its first vertex, so its interpolation is well defined) */
    glBegin(GL_POLYGON);
    glColor3f(0.9f, 0.9f, 0.1f); glVertex2f(-0.6f, 0.08f);
    glColor3f(0.1f, 0.9f, 0.9f); glVertex2f(1.7f, 0.12f);
    glColor3f(0.9f, 0.1f, 0.9f); glVertex2f(1.6f, 0.27f);
    glColor3f(0.2f, 0.3f, 0.9f); glVertex2f(0.45f, 0.33f);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex2f(-0.5f, 0.23f);
    glEnd();

    /* a quad cut by the bottom plane; its colours are an affine function of position,
       so how it is split into triangles does not matter */
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.8f, 0.3f); glVertex2f(0.05f, -0.3f);
    glColor3f(0.8f, 0.8f, 0.3f); glVertex2f(0.65f, -0.3f);
    glColor3f(0.8f, 0.2f, 0.3f); glVertex2f(0.65f, 0.05f);
    glColor3f(0.2f, 0.2f, 0.3f); glVertex2f(0.05f, 0.05f);
    glEnd();

    glEnable(GL_DEPTH_TEST);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    perspective_half();
    ortho_half();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 300);
    glutCreateWindow("Clipping");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
