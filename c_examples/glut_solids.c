/* glut_solids.c -- GLUT's other solids, lit: freeglut's polyhedra, the Sierpinski
 * sponge and the cylinder.
 *
 * Top row: glutSolidTetrahedron, glutSolidOctahedron, glutSolidDodecahedron (scaled
 * down with GL_NORMALIZE), glutSolidIcosahedron (scaled with GL_RESCALE_NORMAL, which
 * keeps freeglut's normals as they are: a little short). Bottom row:
 * glutSolidRhombicDodecahedron (GL_RESCALE_NORMAL), glutSolidSierpinskiSponge at levels
 * 3 and 1 (an offset and a scale), glutSolidCylinder at two sizes. A white light with specular highlights;
 * depth test on.
 */
#include <GL/freeglut.h>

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
    glEnable(GL_LIGHTING);
}

static void material(float r, float g, float b)
{
    GLfloat diffuse[] = {r, g, b, 1.0f};
    GLfloat spec[] = {0.6f, 0.6f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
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
    material(0.85f, 0.3f, 0.25f);
    glutSolidTetrahedron();

    place(-1.0f, 1.0f, 25.0f, 20.0f);
    material(0.3f, 0.8f, 0.35f);
    glutSolidOctahedron();

    place(1.0f, 1.0f, 15.0f, 35.0f);
    glEnable(GL_NORMALIZE);
    glScalef(0.5f, 0.5f, 0.5f);
    material(0.3f, 0.45f, 0.9f);
    glutSolidDodecahedron();
    glDisable(GL_NORMALIZE);

    place(3.0f, 1.0f, 30.0f, 10.0f);
    glScalef(0.85f, 0.85f, 0.85f);
    glEnable(GL_RESCALE_NORMAL);
    material(0.9f, 0.8f, 0.3f);
    glutSolidIcosahedron();
    glDisable(GL_RESCALE_NORMAL);

    place(-3.0f, -1.0f, 35.0f, 25.0f);
    glScalef(0.9f, 0.9f, 0.9f);
    glEnable(GL_RESCALE_NORMAL);
    material(0.8f, 0.4f, 0.8f);
    glutSolidRhombicDodecahedron();
    glDisable(GL_RESCALE_NORMAL);

    place(-1.0f, -1.0f, -15.0f, 40.0f);
    material(0.95f, 0.6f, 0.3f);
    glutSolidSierpinskiSponge(3, offset, 0.95);

    place(1.0f, -1.0f, 30.0f, 75.0f);
    material(0.4f, 0.85f, 0.85f);
    glutSolidSierpinskiSponge(1, offset2, 0.7);

    place(2.7f, -1.4f, -65.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    material(0.75f, 0.75f, 0.75f);
    glutSolidCylinder(0.5, 0.9, 20, 3);
    glTranslatef(0.55f, 0.0f, 0.2f);
    material(0.9f, 0.35f, 0.5f);
    glutSolidCylinder(0.15, 1.2, 9, 1);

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
    glutCreateWindow("GLUT solids");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
