/* polygon_offset.c -- hidden-line wireframes with glPolygonOffset, as in the Red Book's
 * polyoff.c: the same geometry drawn filled and then as lines would z-fight; offsetting
 * one of them by glPolygonOffset(factor, units) settles it.
 *   left:   a lit sphere filled with GL_POLYGON_OFFSET_FILL (1, 1), its wireframe drawn
 *           on top with the depth test on: only the front lines show, unbroken;
 *   middle: a tilted torus, filled, then its edges in GL_LINE polygon mode pulled
 *           towards the eye with GL_POLYGON_OFFSET_LINE (-1, -1);
 *   right:  a tilted quad mesh filled, then its vertices in GL_POINT polygon mode pulled
 *           forward with GL_POLYGON_OFFSET_POINT (-2, -4), points of size 3.
 * A 480x200 window, double buffered, with a depth buffer. */
#include <GL/glut.h>

static void init(void)
{
    GLfloat light[] = {1.0, 1.0, 2.0, 0.0};
    GLfloat white[] = {1.0, 1.0, 1.0, 1.0};
    glClearColor(0.2, 0.2, 0.25, 0.0);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glEnable(GL_LIGHT0);
}

static void lit_material(float r, float g, float b)
{
    GLfloat c[] = {r, g, b, 1.0};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, c);
}

static void mesh(void)
{
    int i, j;
    for (j = 0; j < 6; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= 6; i++) {
            glVertex3f(-0.9f + i * 0.3f, -0.9f + j * 0.3f, 0.1f * ((i + j) % 2));
            glVertex3f(-0.9f + i * 0.3f, -0.6f + j * 0.3f, 0.1f * ((i + j + 1) % 2));
        }
        glEnd();
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Left: offset fill, lines on top. */
    glPushMatrix();
    glTranslatef(-2.2, 0.0, 0.0);
    glRotatef(30.0, 1.0, 0.0, 0.0);
    glEnable(GL_LIGHTING);
    lit_material(0.8, 0.3, 0.2);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0, 1.0);
    glutSolidSphere(0.9, 16, 12);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glColor3f(1.0, 1.0, 1.0);
    glutWireSphere(0.9, 16, 12);
    glPopMatrix();

    /* Middle: filled torus, then its edges offset towards the eye. */
    glPushMatrix();
    glRotatef(50.0, 1.0, 0.3, 0.0);
    glEnable(GL_LIGHTING);
    lit_material(0.2, 0.6, 0.9);
    glutSolidTorus(0.3, 0.7, 10, 16);
    glDisable(GL_LIGHTING);
    glColor3f(0.0, 0.0, 0.0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0, -1.0);
    glutSolidTorus(0.3, 0.7, 10, 16);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPopMatrix();

    /* Right: filled mesh, its vertices as points offset forward. */
    glPushMatrix();
    glTranslatef(2.2, 0.0, 0.0);
    glRotatef(-40.0, 1.0, 0.0, 0.0);
    glRotatef(20.0, 0.0, 1.0, 0.0);
    glColor3f(0.3, 0.7, 0.3);
    mesh();
    glColor3f(1.0, 1.0, 0.0);
    glPointSize(3.0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glEnable(GL_POLYGON_OFFSET_POINT);
    glPolygonOffset(-2.0, -4.0);
    mesh();
    glDisable(GL_POLYGON_OFFSET_POINT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glPointSize(1.0);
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
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 200);
    glutCreateWindow("polygon_offset");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
