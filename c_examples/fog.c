/* fog.c -- fog, as in the Red Book's fog.c: five lit red spheres receding from the eye,
 * in four panels of a 640x200 window (one viewport each):
 *   1. GL_EXP, density 0.2;  2. GL_EXP2, density 0.2;  3. GL_LINEAR, start 1, end 5;
 *   4. GL_FOG_COORD_SRC = GL_FOG_COORD (GL 1.4): a quad whose vertices carry their own fog
 *      coordinates (glFogCoordf), GL_LINEAR from 0 to 10, and fogged lines and points
 *      (GL_FRAGMENT_DEPTH again) crossing the depth range.
 * The fog color is a grey-blue, also the clear color. */
/* glFogCoordf is GL 1.4: declared by glext.h with GL_GLEXT_PROTOTYPES (Mesa headers). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>

static GLfloat fog_color[4] = {0.5, 0.5, 0.6, 1.0};

static void spheres(void)
{
    int i;
    GLfloat red[] = {0.8, 0.1, 0.1, 1.0};
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    for (i = 0; i < 5; i++) {
        glPushMatrix();
        glTranslatef(-2.0f + i * 1.0f, -0.5f + i * 0.25f, -1.0f - i * 1.5f);
        glutSolidSphere(0.4, 20, 16);
        glPopMatrix();
    }
    glDisable(GL_LIGHTING);
}

static void panel(int i)
{
    glViewport(i * 160, 0, 160, 200);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 160.0 / 200.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 2.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);

    panel(0);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.2f);
    spheres();

    panel(1);
    glFogi(GL_FOG_MODE, GL_EXP2);
    spheres();

    panel(2);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 5.0f);
    spheres();

    panel(3);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 10.0f);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glBegin(GL_QUADS);
    glColor3f(1.0, 1.0, 0.0);
    glFogCoordf(0.0f);
    glVertex3f(-1.0f, 0.2f, 0.0f);
    glFogCoordf(10.0f);
    glVertex3f(1.0f, 0.2f, 0.0f);
    glFogCoordf(5.0f);
    glVertex3f(1.0f, 1.2f, 0.0f);
    glFogCoordf(0.0f);
    glVertex3f(-1.0f, 1.2f, 0.0f);
    glEnd();
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glColor3f(0.0, 1.0, 0.3);
    glLineWidth(2.0);
    glBegin(GL_LINES);
    for (i = 0; i < 5; i++) {
        glVertex3f(-1.0f, -0.2f - i * 0.2f, 2.0f);
        glVertex3f(1.0f, -0.2f - i * 0.2f, -8.0f);
    }
    glEnd();
    glLineWidth(1.0);
    glPointSize(4.0);
    glColor3f(1.0, 0.2, 1.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++)
        glVertex3f(-0.9f + i * 0.25f, -1.3f, 1.5f - i * 1.2f);
    glEnd();
    glPointSize(1.0);
    glDisable(GL_FOG);

    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    GLfloat light[] = {0.5, 0.5, 3.0, 0.0};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 200);
    glutCreateWindow("fog");
    glClearColor(fog_color[0], fog_color[1], fog_color[2], fog_color[3]);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
