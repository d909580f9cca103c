/* glut_solids_wire.c -- the wire versions of glut_solids.c's shapes.
 *
 * Top row, unlit colours: glutWireTetrahedron, glutWireOctahedron,
 * glutWireDodecahedron (scaled down), glutWireIcosahedron. Bottom row:
 * glutWireRhombicDodecahedron and glutWireSierpinskiSponge (levels 2 and 1) lit (the
 * lines take freeglut's face normals), glutWireCylinder at two sizes, unlit.
 * Depth test on, lines 1 pixel wide.
 */
#include <GL/freeglut.h>

void init(void)
{
    GLfloat light_pos[] = {-1.0f, 1.5f, 2.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    glClearColor(0.08, 0.08, 0.1, 0.0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);
}

static void material(float r, float g, float b)
{
    GLfloat diffuse[] = {r, g, b, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
}

static void place(float x, float y, float ax, float ay)
{
    glLoadIdentity();
    glTranslatef(x, y, 0.0f);
    glRotatef(ax, 1.0f, 0.0f, 0.0f);
    glRotatef(ay, 0.0f, 1.0f, 0.0f);
}

void display(void)
{
    double offset[3] = {0.0, -0.1, 0.0};
    double offset2[3] = {0.3, 0.2, -0.1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);

    place(-3.0f, 1.0f, 20.0f, 30.0f);
    glColor3f(1.0f, 0.5f, 0.45f);
    glutWireTetrahedron();

    place(-1.0f, 1.0f, 25.0f, 20.0f);
    glColor3f(0.5f, 1.0f, 0.55f);
    glutWireOctahedron();

    place(1.0f, 1.0f, 15.0f, 35.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    glColor3f(0.55f, 0.65f, 1.0f);
    glutWireDodecahedron();

    place(3.0f, 1.0f, 30.0f, 10.0f);
    glScalef(0.85f, 0.85f, 0.85f);
    glColor3f(1.0f, 0.9f, 0.45f);
    glutWireIcosahedron();

    glEnable(GL_LIGHTING);
    place(-3.0f, -1.0f, 35.0f, 25.0f);
    glScalef(0.9f, 0.9f, 0.9f);
    glEnable(GL_RESCALE_NORMAL);
    material(0.9f, 0.5f, 0.9f);
    glutWireRhombicDodecahedron();
    glDisable(GL_RESCALE_NORMAL);

    place(-1.0f, -1.0f, -15.0f, 40.0f);
    material(1.0f, 0.7f, 0.35f);
    glutWireSierpinskiSponge(2, offset, 0.95);

    place(1.0f, -1.0f, 30.0f, 75.0f);
    material(0.45f, 0.95f, 0.95f);
    glutWireSierpinskiSponge(1, offset2, 0.7);
    glDisable(GL_LIGHTING);

    place(2.7f, -1.4f, -65.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(0.85f, 0.85f, 0.85f);
    glutWireCylinder(0.5, 0.9, 14, 3);
    glTranslatef(0.55f, 0.0f, 0.2f);
    glColor3f(1.0f, 0.45f, 0.6f);
    glutWireCylinder(0.15, 1.2, 7, 2);

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -2.0, 2.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(480, 240);
    glutCreateWindow("GLUT wire solids");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
