/* color_material.c -- GL_COLOR_MATERIAL and glMaterial inside glBegin/glEnd.
 *
 * Top row: five lit spheres. Each starts from the same grey material (set with
 * glMaterialfv while GL_COLOR_MATERIAL is off), then glColorMaterial picks the property that
 * follows glColor, GL_COLOR_MATERIAL is enabled and a colour is given:
 *   GL_AMBIENT (red) | GL_DIFFUSE (green) | GL_SPECULAR (yellow) | GL_EMISSION (blue) |
 *   GL_AMBIENT_AND_DIFFUSE on GL_FRONT_AND_BACK (magenta)
 * Bottom: two lit half-cylinders. The left one tracks per-vertex glColor into the diffuse
 * colour; the right one calls glMaterialfv(GL_FRONT, GL_DIFFUSE, ...) per vertex between
 * glBegin and glEnd, with colour material off. Both should look alike.
 */
#include <GL/glut.h>
#include <math.h>

static void base_material(void)
{
    GLfloat ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    GLfloat diffuse[] = {0.45f, 0.45f, 0.45f, 1.0f};
    GLfloat specular[] = {0.3f, 0.3f, 0.3f, 1.0f};
    GLfloat emission[] = {0.0f, 0.0f, 0.0f, 1.0f};
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
}

void init(void)
{
    GLfloat light_pos[] = {-0.6f, 0.9f, 1.0f, 0.0f};
    GLfloat light_ambient[] = {0.5f, 0.5f, 0.5f, 1.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat model_ambient[] = {0.1f, 0.1f, 0.1f, 1.0f};

    glClearColor(0.18, 0.18, 0.2, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
}

static void sphere_with(GLenum face, GLenum mode, float r, float g, float b, float x)
{
    base_material();
    glColorMaterial(face, mode);
    glEnable(GL_COLOR_MATERIAL);
    glColor3f(r, g, b);
    glPushMatrix();
    glTranslatef(x, 1.1f, 0.0f);
    glutSolidSphere(0.42, 28, 20);
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
}

static void colour_at(float t, GLfloat c[4])
{
    c[0] = 0.5f + 0.5f * cosf(6.2831853f * t);
    c[1] = 0.5f + 0.5f * cosf(6.2831853f * (t - 0.3333333f));
    c[2] = 0.5f + 0.5f * cosf(6.2831853f * (t - 0.6666667f));
    c[3] = 1.0f;
}

/* a half cylinder along x, from x0 to x0 + 2, seen from the front */
static void half_cylinder(float x0, int use_material_calls)
{
    const int nx = 12, na = 12;
    int i, j;
    GLfloat c[4];
    for (j = 0; j < na; j++) {
        float a0 = 3.14159265f * j / na, a1 = 3.14159265f * (j + 1) / na;
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= nx; i++) {
            float x = x0 + 2.0f * i / nx;
            colour_at((float)i / nx, c);
            if (use_material_calls)
                glMaterialfv(GL_FRONT, GL_DIFFUSE, c);
            else
                glColor4fv(c);
            glNormal3f(0.0f, cosf(a1), sinf(a1));
            glVertex3f(x, 0.6f * cosf(a1), 0.6f * sinf(a1));
            glNormal3f(0.0f, cosf(a0), sinf(a0));
            glVertex3f(x, 0.6f * cosf(a0), 0.6f * sinf(a0));
        }
        glEnd();
    }
}

void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    sphere_with(GL_FRONT, GL_AMBIENT, 1.0f, 0.0f, 0.0f, -2.0f);
    sphere_with(GL_FRONT, GL_DIFFUSE, 0.1f, 0.9f, 0.2f, -1.0f);
    sphere_with(GL_FRONT, GL_SPECULAR, 1.0f, 0.9f, 0.0f, 0.0f);
    sphere_with(GL_FRONT, GL_EMISSION, 0.0f, 0.1f, 0.6f, 1.0f);
    sphere_with(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.2f, 0.8f, 2.0f);

    base_material();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(0.0f, -0.5f, 0.0f);
    glRotatef(-25.0f, 1.0f, 0.0f, 0.0f);
    half_cylinder(-2.3f, 0);
    glDisable(GL_COLOR_MATERIAL);
    base_material();
    half_cylinder(0.3f, 1);
    glPopMatrix();

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.5, 2.5, -1.75, 1.75, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(500, 350);
    glutCreateWindow("Colour material");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
