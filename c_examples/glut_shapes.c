/* glut_shapes.c -- the other GLUT solids and wireframes: cube, cone and torus.
 *
 * Top row, lit and smooth shaded: glutSolidCube, glutSolidCone, glutSolidTorus.
 * Bottom row, unlit: glutWireCube, glutWireCone, glutWireTorus.
 * Each shape is rotated so that several faces show; depth test on.
 */
#include <GL/glut.h>

void init(void)
{
    GLfloat light_pos[] = {-1.0f, 1.5f, 2.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
    glClearColor(0.12, 0.14, 0.18, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);
}

static void material(float r, float g, float b)
{
    GLfloat diffuse[] = {r, g, b, 1.0f};
    GLfloat spec[] = {0.5f, 0.5f, 0.5f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
}

static void place(float x, float y)
{
    glLoadIdentity();
    glTranslatef(x, y, 0.0f);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);

    glEnable(GL_LIGHTING);
    place(-2.0f, 0.95f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    material(0.8f, 0.3f, 0.25f);
    glutSolidCube(1.0);

    place(0.0f, 0.6f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    material(0.3f, 0.8f, 0.35f);
    glutSolidCone(0.6, 1.2, 20, 6);

    place(2.0f, 0.95f);
    glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(10.0f, 0.0f, 1.0f, 0.0f);
    material(0.3f, 0.45f, 0.9f);
    glutSolidTorus(0.22, 0.6, 16, 28);
    glDisable(GL_LIGHTING);

    place(-2.0f, -0.95f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(1.0f, 0.6f, 0.5f);
    glutWireCube(1.0);

    place(0.0f, -1.35f);
    glRotatef(-75.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.6f, 1.0f, 0.6f);
    glutWireCone(0.6, 1.2, 12, 4);

    place(2.0f, -0.95f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.6f, 0.7f, 1.0f);
    glutWireTorus(0.22, 0.6, 8, 16);

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.0, 3.0, -2.0, 2.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(360, 240);
    glutCreateWindow("GLUT shapes");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
