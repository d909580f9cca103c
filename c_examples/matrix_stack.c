/* matrix_stack.c -- the matrix stacks: a little solar system.
 *
 * The view matrix is loaded with glLoadMatrixf (a hand-made look-at, column-major), the
 * projection with glFrustum. Planets are placed with nested glPushMatrix/glPopMatrix,
 * glRotatef and glTranslatef; a moon system three levels deep (glScaled); one planet
 * flattened with glScalef and one sheared with glMultMatrixd, placed with glRotated and
 * glTranslated (GL_NORMALIZE keeps their lighting right). The inset's modelview starts
 * from glLoadMatrixd(identity).
 * The sun is emissive and holds a positional light (set after the view matrix). The
 * projection stack is pushed and popped too, to draw a small inset in the corner with its
 * own glOrtho and viewport.
 */
#include <GL/glut.h>
#include <math.h>

static int win_w = 400, win_h = 400;

static void material(float r, float g, float b, float emit)
{
    GLfloat diffuse[] = {r, g, b, 1.0f};
    GLfloat emission[] = {r * emit, g * emit, b * emit, 1.0f};
    GLfloat spec[] = {0.4f, 0.4f, 0.4f, 1.0f};
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_EMISSION, emission);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

static void look_at_matrix(GLfloat m[16], float ex, float ey, float ez)
{
    /* camera at e looking at the origin, y up: rows of the rotation are s, u, -f */
    float fx = -ex, fy = -ey, fz = -ez;
    float fl = sqrtf(fx * fx + fy * fy + fz * fz);
    float sx, sy, sz, sl, ux, uy, uz;
    fx /= fl; fy /= fl; fz /= fl;
    sx = fy * 0.0f - fz * 1.0f; sy = fz * 0.0f - fx * 0.0f; sz = fx * 1.0f - fy * 0.0f;
    sl = sqrtf(sx * sx + sy * sy + sz * sz);
    sx /= sl; sy /= sl; sz /= sl;
    ux = sy * fz - sz * fy; uy = sz * fx - sx * fz; uz = sx * fy - sy * fx;
    m[0] = sx; m[4] = sy; m[8] = sz;   m[12] = -(sx * ex + sy * ey + sz * ez);
    m[1] = ux; m[5] = uy; m[9] = uz;   m[13] = -(ux * ex + uy * ey + uz * ez);
    m[2] = -fx; m[6] = -fy; m[10] = -fz; m[14] = (fx * ex + fy * ey + fz * ez);
    m[3] = 0.0f; m[7] = 0.0f; m[11] = 0.0f; m[15] = 1.0f;
}

void init(void)
{
    GLfloat white[] = {1.0f, 1.0f, 0.95f, 1.0f};
    GLfloat ambient[] = {0.12f, 0.12f, 0.15f, 1.0f};
    glClearColor(0.0, 0.0, 0.05, 0.0);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
}

static void solar_system(void)
{
    GLfloat origin[] = {0.0f, 0.0f, 0.0f, 1.0f};
    static const GLdouble shear[16] = {
        1.0, 0.0, 0.0, 0.0,  /* column 0 */
        0.6, 1.0, 0.0, 0.0,  /* column 1: x += 0.6 y */
        0.0, 0.0, 1.0, 0.0,  /* column 2 */
        0.0, 0.0, 0.0, 1.0}; /* column 3 */

    glLightfv(GL_LIGHT0, GL_POSITION, origin); /* at the sun, in world space */

    /* sun */
    material(1.0f, 0.75f, 0.2f, 0.9f);
    glutSolidSphere(1.0, 32, 24);

    /* planet 1: small, close */
    glPushMatrix();
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(1.9f, 0.0f, 0.0f);
    material(0.7f, 0.7f, 0.7f, 0.0f);
    glutSolidSphere(0.22, 16, 12);
    glPopMatrix();

    /* planet 2: with a moon that has its own moon */
    glPushMatrix();
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(3.3f, 0.0f, 0.0f);
    glRotatef(23.0f, 0.0f, 0.0f, 1.0f); /* axial tilt */
    material(0.2f, 0.45f, 1.0f, 0.0f);
    glutSolidSphere(0.45, 24, 18);
    glPushMatrix();
    glRotatef(120.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.85f, 0.0f, 0.0f);
    glScaled(0.5, 0.5, 0.5);
    material(0.8f, 0.8f, 0.75f, 0.0f);
    glutSolidSphere(0.35, 16, 12);
    glPushMatrix();
    glRotatef(70.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(0.75f, 0.0f, 0.0f);
    material(0.9f, 0.3f, 0.3f, 0.0f);
    glutSolidSphere(0.15, 12, 8);
    glPopMatrix();
    glPopMatrix();
    glPopMatrix();

    /* planet 3: flattened with glScalef */
    glPushMatrix();
    glRotatef(150.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(3.6f, 0.0f, 0.0f);
    glScalef(1.0f, 0.55f, 1.0f);
    material(0.9f, 0.6f, 0.35f, 0.0f);
    glutSolidSphere(0.6, 28, 20);
    glPopMatrix();

    /* planet 4: sheared with glMultMatrixd (and placed with the double forms) */
    glPushMatrix();
    glRotated(-120.0, 0.0, 1.0, 0.0);
    glTranslated(2.6, 0.0, 0.0);
    glMultMatrixd(shear);
    material(0.3f, 0.85f, 0.4f, 0.0f);
    glutSolidSphere(0.35, 20, 16);
    glPopMatrix();
}

void display(void)
{
    GLfloat view[16];
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glViewport(0, 0, win_w, win_h);
    glMatrixMode(GL_MODELVIEW);
    look_at_matrix(view, 0.0f, 4.5f, 8.0f);
    glLoadMatrixf(view);
    solar_system();

    /* inset: a top view with its own projection, pushed and popped */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(-4.5, 4.5, -4.5, 4.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    {
        static const GLdouble identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        glLoadMatrixd(identity);
    }
    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    glViewport(win_w - 110, win_h - 110, 100, 100);
    glClear(GL_DEPTH_BUFFER_BIT);
    solar_system();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, win_w, win_h);

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    float aspect = (float)w / (float)h;
    win_w = w;
    win_h = h;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 400);
    glutCreateWindow("Matrix stack: solar system");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
