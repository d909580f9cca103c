/* culling.c -- glCullFace GL_BACK / GL_FRONT / GL_FRONT_AND_BACK and glFrontFace CW / CCW.
 *
 * Six 150x150 viewports (3 columns x 2 rows). Each shows the same scene: a red quad wound
 * counter-clockwise, a green triangle wound clockwise, a lit sphere (glutSolidSphere, whose
 * outside is counter-clockwise) and a white GL_LINE_LOOP frame (lines are never culled).
 *   top:    culling off | cull GL_BACK | cull GL_FRONT
 *   bottom: cull GL_FRONT_AND_BACK | glFrontFace(GL_CW) + cull GL_BACK | GL_CW + cull GL_FRONT
 * With the front of the sphere culled you look at the inside of its far half.
 */
#include <GL/glut.h>

void init(void)
{
    GLfloat light_pos[] = {-0.5f, 0.8f, 1.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.25f, 0.25f, 0.25f, 1.0f};
    GLfloat mat[] = {0.3f, 0.55f, 0.95f, 1.0f};

    glClearColor(0.2, 0.2, 0.22, 0.0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat);
    glEnable(GL_LIGHT0);
}

static void scene(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5, 1.5, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glDisable(GL_LIGHTING);
    glColor3f(0.9f, 0.15f, 0.1f);
    glBegin(GL_QUADS); /* counter-clockwise */
    glVertex2f(-1.3f, 0.2f);
    glVertex2f(-0.2f, 0.25f);
    glVertex2f(-0.25f, 1.3f);
    glVertex2f(-1.25f, 1.2f);
    glEnd();
    glColor3f(0.1f, 0.85f, 0.2f);
    glBegin(GL_TRIANGLES); /* clockwise */
    glVertex2f(0.2f, 0.3f);
    glVertex2f(0.75f, 1.3f);
    glVertex2f(1.3f, 0.25f);
    glEnd();

    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-1.45f, -1.45f);
    glVertex2f(1.45f, -1.45f);
    glVertex2f(1.45f, 1.45f);
    glVertex2f(-1.45f, 1.45f);
    glEnd();

    glEnable(GL_LIGHTING);
    glTranslatef(0.0f, -0.65f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(0.75, 24, 18);
}

static void panel(int col, int row)
{
    glViewport(col * 150, (1 - row) * 150, 150, 150);
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glFrontFace(GL_CCW);
    panel(0, 0);
    glDisable(GL_CULL_FACE);
    scene();

    panel(1, 0);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    scene();

    panel(2, 0);
    glCullFace(GL_FRONT);
    scene();

    panel(0, 1);
    glCullFace(GL_FRONT_AND_BACK);
    scene();

    panel(1, 1);
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
    scene();

    panel(2, 1);
    glCullFace(GL_FRONT);
    scene();

    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    (void)w;
    (void)h; /* the panels have fixed sizes */
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(450, 300);
    glutCreateWindow("Face culling");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
