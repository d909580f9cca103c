/* normalize.c -- scaled geometry: GL_NORMALIZE vs GL_RESCALE_NORMAL vs neither.
 *
 * glutSolidSphere gives unit normals; a glScalef in the modelview scales the eye-space
 * normals by the inverse factor, which brightens (scale < 1) or darkens (scale > 1) the
 * diffuse and specular terms unless normals are fixed up.
 *   top row:    glScalef(0.5) of a radius-1.6 sphere: none | GL_RESCALE_NORMAL | GL_NORMALIZE |
 *               non-uniform glScalef(1.5, 0.6, 1) with GL_NORMALIZE
 *   bottom row: glScalef(2.0) of a radius-0.4 sphere: none | GL_RESCALE_NORMAL | GL_NORMALIZE |
 *               an unscaled radius-0.8 sphere (what the middle two should match)
 */
#include <GL/glut.h>

void init(void)
{
    GLfloat light_pos[] = {-0.5f, 0.7f, 1.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat diffuse[] = {0.35f, 0.5f, 0.35f, 1.0f};
    GLfloat ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};
    GLfloat specular[] = {0.5f, 0.5f, 0.5f, 1.0f};

    glClearColor(0.15, 0.1, 0.15, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

/* mode: 0 none, 1 rescale, 2 normalize */
static void sphere(float x, float y, float scale, float radius, int mode)
{
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    if (mode == 1)
        glEnable(GL_RESCALE_NORMAL);
    if (mode == 2)
        glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glScalef(scale, scale, scale);
    glutSolidSphere(radius, 32, 24);
    glPopMatrix();
}

void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(15.0f, 0.0f, 1.0f, 0.0f);

    for (i = 0; i < 3; i++) {
        sphere(-3.0f + 2.0f * i, 1.0f, 0.5f, 1.6f, i);
        sphere(-3.0f + 2.0f * i, -1.0f, 2.0f, 0.4f, i);
    }

    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(3.0f, 1.0f, 0.0f);
    glScalef(1.5f, 0.6f, 1.0f);
    glutSolidSphere(0.6, 32, 24);
    glPopMatrix();
    glDisable(GL_NORMALIZE);

    sphere(3.0f, -1.0f, 1.0f, 0.8f, 0);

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
    glutInitWindowSize(400, 200);
    glutCreateWindow("Normals: normalize and rescale");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
