/* spot_attenuation.c -- positional lights: spot cutoff, spot exponent and attenuation.
 *
 * A finely tessellated floor (48x48 cells as GL_TRIANGLE_STRIPs, normal up) and a sphere,
 * seen in perspective from above. Per-vertex lighting, so the fine grid makes the pools
 * of light visible:
 *   LIGHT0  warm spot, wide cutoff (40 deg), soft (exponent 2), constant attenuation only
 *   LIGHT1  blue spot, narrow cutoff (18 deg), sharp (exponent 30), linear attenuation
 *   LIGHT2  green point light (cutoff 180), quadratic attenuation, low over the floor
 * plus a dim global ambient. The sphere also has a specular highlight.
 */
#include <GL/glut.h>

void init(void)
{
    GLfloat ambient[] = {0.08f, 0.08f, 0.08f, 1.0f};
    GLfloat warm[] = {1.0f, 0.8f, 0.5f, 1.0f};
    GLfloat blue[] = {0.35f, 0.5f, 1.0f, 1.0f};
    GLfloat green[] = {0.3f, 1.0f, 0.35f, 1.0f};
    GLfloat black[] = {0.0f, 0.0f, 0.0f, 1.0f};

    glClearColor(0.05, 0.05, 0.1, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);

    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, warm);
    glLightfv(GL_LIGHT0, GL_SPECULAR, warm);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 40.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.1f);

    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_SPECULAR, blue);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 18.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 30.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.25f);

    glLightfv(GL_LIGHT2, GL_DIFFUSE, green);
    glLightfv(GL_LIGHT2, GL_SPECULAR, black);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 1.3f);

    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
}

static void floor_grid(void)
{
    const int n = 48;
    const float size = 6.0f;
    int i, j;
    GLfloat diffuse[] = {0.8f, 0.8f, 0.8f, 1.0f};
    GLfloat nospec[] = {0.0f, 0.0f, 0.0f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, nospec);
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < n; j++) {
        float z0 = -size / 2 + size * j / n;
        float z1 = -size / 2 + size * (j + 1) / n;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -size / 2 + size * i / n;
            glVertex3f(x, 0.0f, z1);
            glVertex3f(x, 0.0f, z0);
        }
        glEnd();
    }
}

void display(void)
{
    GLfloat pos0[] = {-1.37f, 2.6f, 0.83f, 1.0f};
    GLfloat dir0[] = {0.1f, -1.0f, -0.25f};
    GLfloat pos1[] = {1.21f, 2.3f, -0.47f, 1.0f};
    GLfloat dir1[] = {0.35f, -1.0f, 0.45f};
    GLfloat pos2[] = {0.93f, 0.45f, 1.61f, 1.0f};
    GLfloat red[] = {0.9f, 0.25f, 0.2f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat shininess[] = {40.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.3, 5.2, 5.4, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    /* positions and directions are transformed by the modelview in force when set */
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir0);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, dir1);
    glLightfv(GL_LIGHT2, GL_POSITION, pos2);

    floor_grid();

    glPushMatrix();
    glTranslatef(-0.2f, 0.7f, -0.3f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glutSolidSphere(0.7, 40, 30);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (GLdouble)w / (GLdouble)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 400);
    glutCreateWindow("Spot lights and attenuation");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
