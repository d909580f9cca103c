/* single_buffer.c -- a GLUT_SINGLE window: the picture is finished by glFlush, no swap.
 *
 * Draws straight into the front buffer: a smooth-shaded background made of one
 * GL_QUAD_STRIP, a lit sphere with a local light, and a flat-shaded GL_TRIANGLE_FAN star
 * drawn on top with depth testing and lighting turned off. display() ends with glFlush().
 */
#include <GL/glut.h>
#include <math.h>

void init(void)
{
    GLfloat light_pos[] = {2.0f, 3.0f, 4.0f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat mat[] = {0.85f, 0.3f, 0.25f, 1.0f};
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    glEnable(GL_LIGHT0);
}

void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* background gradient, far away */
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 4; i++) {
        float y = -2.0f + i;
        glColor3f(0.1f + 0.1f * i, 0.15f, 0.45f - 0.08f * i);
        glVertex3f(-2.0f, y, -4.0f);
        glVertex3f(2.0f, y, -4.0f);
    }
    glEnd();

    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(-0.3137f, -0.2571f, 0.0f);
    glutSolidSphere(1.1, 36, 28);
    glPopMatrix();

    /* a five-pointed star in front, flat shaded */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(1.15f, 1.15f);
    for (i = 0; i <= 10; i++) {
        float a = 1.5707963f + 6.2831853f * i / 10.0f;
        float r = (i & 1) ? 0.2f : 0.5f;
        glColor3f((i & 1) ? 1.0f : 0.95f, (i & 1) ? 0.85f : 0.7f, 0.1f);
        glVertex2f(1.15f + r * cosf(a), 1.15f + r * sinf(a));
    }
    glEnd();
    glEnable(GL_DEPTH_TEST);

    glFlush();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -2.0, 2.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(300, 300);
    glutCreateWindow("Single buffered");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
