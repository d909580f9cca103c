/* wire_shapes.c -- line drawing: glutWireSphere, GL_LINE_STRIP and GL_LINE_LOOP.
 *
 * Top left: an unlit green glutWireSphere, tilted. Top right: a lit glutWireSphere (lines
 * are lit with the sphere's normals). Bottom: a smooth-coloured GL_LINE_STRIP spiral and a
 * GL_LINE_LOOP circle with a flat-shaded GL_LINE_LOOP square inside. All lines 1 pixel wide
 * over a dark background, depth test on for the spheres.
 */
#include <GL/glut.h>
#include <math.h>

void init(void)
{
    GLfloat light_pos[] = {-1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat mat[] = {0.95f, 0.6f, 0.3f, 1.0f};
    glClearColor(0.05, 0.05, 0.12, 0.0);
    glEnable(GL_DEPTH_TEST);
    glLineWidth(1.0f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, mat);
    glEnable(GL_LIGHT0);
}

void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);

    glPushMatrix();
    glTranslatef(-0.95f, 0.9f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(0.3f, 0.95f, 0.4f);
    glutWireSphere(0.75, 12, 8);
    glPopMatrix();

    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(0.95f, 0.9f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glutWireSphere(0.75, 16, 10);
    glPopMatrix();
    glDisable(GL_LIGHTING);

    /* spiral */
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 120; i++) {
        float t = i / 120.0f;
        float a = t * 4.0f * 6.2831853f;
        float r = 0.05f + 0.65f * t;
        glColor3f(1.0f - t, 0.4f + 0.6f * t, 0.3f + 0.7f * t);
        glVertex2f(-0.95f + r * cosf(a), -0.95f + r * sinf(a));
    }
    glEnd();

    /* circle and square */
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 48; i++) {
        float a = 6.2831853f * i / 48.0f;
        glColor3f(0.9f, 0.9f, 0.9f * (i & 1));
        glVertex2f(0.95f + 0.7f * cosf(a), -0.95f + 0.7f * sinf(a));
    }
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 0.2f, 0.2f); glVertex2f(0.63f, -1.27f);
    glColor3f(0.2f, 1.0f, 0.2f); glVertex2f(1.27f, -1.24f);
    glColor3f(0.3f, 0.3f, 1.0f); glVertex2f(1.24f, -0.63f);
    glColor3f(1.0f, 1.0f, 0.2f); glVertex2f(0.66f, -0.66f);
    glEnd();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.85, 1.85, -1.85, 1.85, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(300, 300);
    glutCreateWindow("Wire shapes and line strips");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
