/* scissor_colormask.c -- glScissor (for clears and drawing) and glColorMask.
 *
 * 300x300 window in four 150x150 quadrants:
 *   top left:     nested scissored glClears in four colours
 *   top right:    a lit sphere drawn with a scissor box smaller than the sphere
 *   bottom left:  a smooth gradient, then a white quad with only RED writable and a sphere
 *                 with only GREEN writable (glColorMask)
 *   bottom right: a gradient, then glClear to white with only BLUE writable in a scissor
 *                 box (the colour mask applies to clears too), then a quad with the depth
 *                 buffer cleared under a scissor box
 */
#include <GL/glut.h>

void init(void)
{
    GLfloat light_pos[] = {-0.5f, 1.0f, 1.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat mat[] = {0.3f, 0.55f, 0.9f, 1.0f};
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

static void clear_box(int x, int y, int w, int h, float r, float g, float b)
{
    glScissor(x, y, w, h);
    glClearColor(r, g, b, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void gradient(void)
{
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    glColor3f(0.1f, 0.1f, 0.1f); glVertex3f(-1.0f, -1.0f, -0.9f);
    glColor3f(0.9f, 0.1f, 0.1f); glVertex3f(1.0f, -1.0f, -0.9f);
    glColor3f(0.9f, 0.9f, 0.1f); glVertex3f(1.0f, 1.0f, -0.9f);
    glColor3f(0.1f, 0.9f, 0.1f); glVertex3f(-1.0f, 1.0f, -0.9f);
    glEnd();
}

void display(void)
{
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.2f, 0.2f, 0.2f, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* top left: nested scissored clears */
    glEnable(GL_SCISSOR_TEST);
    clear_box(10, 160, 130, 130, 0.1f, 0.2f, 0.8f);
    clear_box(25, 175, 100, 100, 0.8f, 0.1f, 0.1f);
    clear_box(40, 190, 70, 70, 0.9f, 0.8f, 0.2f);
    clear_box(60, 170, 12, 110, 0.1f, 0.8f, 0.3f);

    /* top right: a sphere cut by the scissor box */
    glViewport(150, 150, 150, 150);
    glScissor(185, 170, 80, 110);
    glEnable(GL_LIGHTING);
    glutSolidSphere(0.85, 32, 24);
    glDisable(GL_LIGHTING);
    glDisable(GL_SCISSOR_TEST);

    /* bottom left: colour masks while drawing */
    glViewport(0, 0, 150, 150);
    gradient();
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRectf(-0.8f, 0.104f, 0.8f, 0.8f);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(0.0f, -0.35f, 0.0f);
    glutSolidSphere(0.5, 24, 18);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* bottom right: colour mask on a scissored clear, then a scissored depth clear */
    glViewport(150, 0, 150, 150);
    gradient();
    glEnable(GL_SCISSOR_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
    clear_box(170, 80, 110, 50, 1.0f, 1.0f, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* the gradient wrote depth 0.95; clear depth to 0.0 in a box, so the quad (depth 0.5)
       below is hidden there */
    glScissor(200, 10, 40, 60);
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    glDisable(GL_SCISSOR_TEST);
    glColor3f(0.3f, 0.3f, 0.9f);
    glRectf(-0.85f, -0.85f, 0.85f, -0.25f);

    glViewport(0, 0, 300, 300);
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    (void)w;
    (void)h; /* fixed quadrants */
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(300, 300);
    glutCreateWindow("Scissor and colour mask");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
