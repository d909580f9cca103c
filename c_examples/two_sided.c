/* two_sided.c -- GL_LIGHT_MODEL_TWO_SIDE with different front and back materials.
 *
 * An open tube (a GL_QUAD_STRIP with outward normals, counter-clockwise seen from outside)
 * tilted so that both its outside (front faces) and its inside (back faces) show, and two
 * curved sheets (non-uniformly scaled, GL_NORMALIZE), one seen from the front and one from
 * behind. Left half of the window: two-sided lighting ON,
 * gold front material and purple back material (back faces are lit with the normal
 * reversed). Right half: the same scene with two-sided lighting OFF, so back faces use the
 * front material with the unreversed normal.
 */
#include <GL/glut.h>
#include <math.h>

static int win_w = 400, win_h = 300;

void init(void)
{
    GLfloat light_pos[] = {0.4f, 1.0f, 1.5f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
    GLfloat front_diffuse[] = {0.85f, 0.65f, 0.2f, 1.0f};
    GLfloat back_diffuse[] = {0.45f, 0.25f, 0.85f, 1.0f};
    GLfloat front_spec[] = {0.6f, 0.6f, 0.5f, 1.0f};
    GLfloat back_spec[] = {0.0f, 0.0f, 0.0f, 1.0f};

    glClearColor(0.1, 0.12, 0.1, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos); /* fixed in eye space */
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, front_spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back_diffuse);
    glMaterialfv(GL_BACK, GL_SPECULAR, back_spec);
    glMaterialf(GL_BACK, GL_SHININESS, 1.0f);
}

static void tube(void)
{
    const int n = 28;
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= n; i++) {
        float a = 6.2831853f * i / n;
        float c = cosf(a), s = sinf(a);
        glNormal3f(c, s, 0.0f);
        glVertex3f(c, s, 1.3f);
        glVertex3f(c, s, -1.3f);
    }
    glEnd();
}

static void sheet(void)
{
    /* a quarter cylinder, normals pointing away from its axis */
    const int n = 16;
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= n; i++) {
        float a = 1.5707963f * i / n - 0.8f;
        float c = cosf(a), s = sinf(a);
        glNormal3f(s, 0.0f, c);
        glVertex3f(1.2f * s, 0.9f, 1.2f * c);
        glVertex3f(1.2f * s, -0.9f, 1.2f * c);
    }
    glEnd();
}

static void scene(void)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -7.0f);

    glPushMatrix();
    glTranslatef(0.0f, 1.05f, 0.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.75f, 0.75f, 0.75f);
    glEnable(GL_RESCALE_NORMAL);
    tube();
    glDisable(GL_RESCALE_NORMAL);
    glPopMatrix();

    /* the sheet's outside (front) faces the viewer on the left, its inside (back) on the right */
    glPushMatrix();
    glTranslatef(-0.75f, -1.3f, -1.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(10.0f, 1.0f, 0.0f, 0.0f);
    glScalef(0.6f, 0.8f, 0.6f);
    glEnable(GL_NORMALIZE);
    sheet();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.8f, -1.3f, 0.0f);
    glRotatef(165.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-10.0f, 1.0f, 0.0f, 0.0f);
    glScalef(0.6f, 0.8f, 0.6f);
    sheet();
    glDisable(GL_NORMALIZE);
    glPopMatrix();
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glViewport(0, 0, win_w / 2, win_h);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    scene();

    glViewport(win_w / 2, 0, win_w - win_w / 2, win_h);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    scene();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)(w / 2) / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 300);
    glutCreateWindow("Two-sided lighting");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
