/* local_viewer_separate_specular.c -- GL_LIGHT_MODEL_LOCAL_VIEWER and
 * GL_LIGHT_MODEL_COLOR_CONTROL = GL_SEPARATE_SPECULAR_COLOR.
 *
 * Four viewports, the same scene in each: a shiny coarse sphere and a shiny, finely
 * tessellated floor under a positional white light, seen with a wide-angle perspective.
 *   top left:  infinite viewer, single colour      top right:  local viewer, single colour
 *   bottom left: infinite viewer, separate specular  bottom right: local viewer, separate
 * The local viewer moves the highlights (the eye vector varies over the surface). With
 * separate specular and no texturing, only the clamping differs: the primary and the
 * specular colour are clamped and interpolated separately and added per fragment.
 */
#include <GL/glut.h>

static int win_w = 400, win_h = 400;

void init(void)
{
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};
    glClearColor(0.05, 0.05, 0.05, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static void floor_grid(void)
{
    const int n = 32;
    int i, j;
    glNormal3f(0.0f, 1.0f, 0.0f);
    for (j = 0; j < n; j++) {
        float z0 = -3.0f + 5.0f * j / n, z1 = -3.0f + 5.0f * (j + 1) / n;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            float x = -3.0f + 6.0f * i / n;
            glVertex3f(x, -1.0f, z1);
            glVertex3f(x, -1.0f, z0);
        }
        glEnd();
    }
}

static void scene(void)
{
    GLfloat light_pos[] = {1.5f, 1.2f, 0.8f, 1.0f};
    GLfloat floor_diffuse[] = {0.2f, 0.35f, 0.55f, 1.0f};
    GLfloat sphere_diffuse[] = {0.85f, 0.55f, 0.2f, 1.0f};
    GLfloat spec[] = {0.9f, 0.9f, 0.9f, 1.0f};

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(75.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.6, 3.0, 0.0, -0.3, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, floor_diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    floor_grid();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphere_diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, 15.0f);
    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.0f);
    glutSolidSphere(0.8, 14, 10);
    glPopMatrix();
}

void display(void)
{
    int hw = win_w / 2, hh = win_h / 2;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glViewport(0, hh, hw, hh);
    scene();
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glViewport(hw, hh, hw, hh);
    scene();

    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glViewport(0, 0, hw, hh);
    scene();
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
    glViewport(hw, 0, hw, hh);
    scene();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 400);
    glutCreateWindow("Local viewer, separate specular");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
