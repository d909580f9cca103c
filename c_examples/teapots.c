/* teapots.c -- freeglut's teaset: glutSolidTeapot, glutSolidTeacup,
 * glutSolidTeaspoon and their wire versions, lit with a specular highlight.
 *
 * Top row: the solid teapot, teacup and teaspoon, rotated, and on the right the
 * classic back-face-culled teapot (GL_CULL_FACE with glFrontFace(GL_CW): freeglut's
 * teaset winds its front faces clockwise) from a display list.
 * Bottom row: the wire teapot (lit: lines take the patch normals), wire teacup and
 * teaspoon (unlit), and the same display list called again under another rotation
 * and material. Smaller and larger sizes; a perspective projection.
 */
#include <GL/freeglut.h>

static GLuint list;

static void material(float r, float g, float b, float shininess)
{
    GLfloat diffuse[] = {r, g, b, 1.0f};
    GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

void init(void)
{
    GLfloat light_pos[] = {-2.0f, 3.0f, 4.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
    glClearColor(0.1, 0.12, 0.16, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);

    /* The culled teapot: culling and winding inside the list, restored after. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    glutSolidTeapot(0.6);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    glEndList();
}

static void place(float x, float y, float ax, float ay)
{
    glLoadIdentity();
    glTranslatef(x, y, -8.0f);
    glRotatef(ax, 1.0f, 0.0f, 0.0f);
    glRotatef(ay, 0.0f, 1.0f, 0.0f);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);

    place(-3.0f, 1.05f, 20.0f, -30.0f);
    material(0.8f, 0.3f, 0.25f, 50.0f);
    glutSolidTeapot(0.7);

    place(-1.0f, 1.0f, 35.0f, 20.0f);
    material(0.3f, 0.5f, 0.9f, 30.0f);
    glutSolidTeacup(1.3);

    place(0.9f, 1.0f, 60.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 0.0f, 1.0f);
    material(0.85f, 0.85f, 0.8f, 80.0f);
    glutSolidTeaspoon(1.6);

    place(3.0f, 1.05f, 15.0f, 60.0f);
    material(0.3f, 0.75f, 0.4f, 40.0f);
    glCallList(list);

    place(-2.85f, -1.1f, 25.0f, 40.0f);
    material(0.95f, 0.75f, 0.35f, 20.0f);
    glutWireTeapot(0.6);
    glDisable(GL_LIGHTING);

    place(-1.0f, -1.1f, 30.0f, -25.0f);
    glColor3f(0.6f, 0.75f, 1.0f);
    glutWireTeacup(1.2);

    place(0.9f, -1.0f, 70.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 0.85f);
    glutWireTeaspoon(1.5);

    glEnable(GL_LIGHTING);
    place(3.0f, -1.05f, -20.0f, 200.0f);
    glScalef(0.85f, 0.85f, 0.85f);
    glEnable(GL_NORMALIZE);
    material(0.8f, 0.4f, 0.75f, 60.0f);
    glCallList(list);
    glDisable(GL_NORMALIZE);

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(32.0, (double)w / (double)h, 4.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(560, 320);
    glutCreateWindow("teapots");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
