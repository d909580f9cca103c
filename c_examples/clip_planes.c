/* clip_planes.c -- user clip planes (glClipPlane), as in the Red Book's clip.c.
 *   left:   clip.c itself: a wire sphere cut by y >= 0 and x >= 0, the planes given under
 *           a rotation (they are stored in eye coordinates, through the inverse of the
 *           modelview in force at glClipPlane);
 *   middle: a lit solid sphere with two-sided lighting cut by a tilted plane, so its
 *           inside shows (back faces lit with the back material), the plane set before
 *           the sphere's own rotation;
 *   right:  points and lines and a torus cut by three planes at once, one of them
 *           re-specified under another modelview between primitives.
 * A 480x200 window, double buffered, with a depth buffer. */
#include <GL/glut.h>

static void display(void)
{
    GLdouble eqn[4] = {0.0, 1.0, 0.0, 0.0};
    GLdouble eqn2[4] = {1.0, 0.0, 0.0, 0.0};
    GLdouble tilt[4] = {-0.4, 0.3, -1.0, 0.1};
    GLdouble a[4] = {0.0, -1.0, 0.0, 0.3};
    GLdouble b[4] = {-1.0, 0.0, 0.0, 0.5};
    GLdouble c[4] = {1.0, 1.0, 0.0, 0.6};
    GLfloat front[] = {0.9, 0.5, 0.2, 1.0};
    GLfloat back[] = {0.2, 0.4, 0.9, 1.0};
    int i, j;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Left: the Red Book's clip.c. */
    glColor3f(1.0, 1.0, 1.0);
    glPushMatrix();
    glTranslatef(-2.2, 0.0, 0.0);
    glClipPlane(GL_CLIP_PLANE0, eqn);
    glEnable(GL_CLIP_PLANE0);
    glClipPlane(GL_CLIP_PLANE1, eqn2);
    glEnable(GL_CLIP_PLANE1);
    glRotatef(90.0, 1.0, 0.0, 0.0);
    glutWireSphere(0.9, 20, 16);
    glPopMatrix();
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);

    /* Middle: the inside of a lit sphere. */
    glPushMatrix();
    glClipPlane(GL_CLIP_PLANE2, tilt);
    glEnable(GL_CLIP_PLANE2);
    glRotatef(35.0, 0.0, 1.0, 0.0);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    glutSolidSphere(0.9, 24, 18);
    glDisable(GL_LIGHTING);
    glDisable(GL_CLIP_PLANE2);
    glPopMatrix();

    /* Right: points, lines and a torus under three planes. */
    glPushMatrix();
    glTranslatef(2.2, 0.0, 0.0);
    glClipPlane(GL_CLIP_PLANE3, a);
    glClipPlane(GL_CLIP_PLANE4, b);
    glClipPlane(GL_CLIP_PLANE5, c);
    glEnable(GL_CLIP_PLANE3);
    glEnable(GL_CLIP_PLANE4);
    glEnable(GL_CLIP_PLANE5);
    glPointSize(3.0);
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_POINTS);
    for (j = 0; j < 9; j++)
        for (i = 0; i < 9; i++)
            glVertex3f(-0.75f + i * 0.2f, -0.75f + j * 0.2f, 0.5f);
    glEnd();
    glPointSize(1.0);
    glColor3f(0.0, 1.0, 1.0);
    glBegin(GL_LINES);
    for (i = 0; i < 9; i++) {
        glVertex3f(-0.9f, -0.8f + i * 0.2f + 0.1f, 0.5f);
        glVertex3f(0.9f, -0.8f + i * 0.2f + 0.1f, 0.5f);
    }
    glEnd();
    /* Plane 5 again, now under a rotation: it turns with it. */
    glRotatef(40.0, 0.0, 0.0, 1.0);
    glClipPlane(GL_CLIP_PLANE5, c);
    glRotatef(60.0, 1.0, 0.0, 0.0);
    glColor3f(0.9, 0.3, 0.6);
    glutSolidTorus(0.2, 0.6, 12, 24);
    glDisable(GL_CLIP_PLANE3);
    glDisable(GL_CLIP_PLANE4);
    glDisable(GL_CLIP_PLANE5);
    glPopMatrix();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, (GLdouble)w / (GLdouble)h, 4.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    GLfloat light[] = {1.0, 1.0, 2.0, 0.0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 200);
    glutCreateWindow("clip_planes");
    glClearColor(0.1, 0.1, 0.15, 0.0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHT0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
