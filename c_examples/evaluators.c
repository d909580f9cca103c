/* evaluators.c -- Bezier curves and surfaces with glMap1/glMap2 (the Red Book's bezcurve,
 * bezsurf, bezmesh and texturesurf, side by side in a 480x360 window):
 *   - top left: a cubic curve, glEvalCoord1f in a GL_LINE_STRIP, its control points;
 *   - top middle: the same curve with glMapGrid1f + glEvalMesh1(GL_LINE), a color map
 *     (GL_MAP1_COLOR_4) along it, and glEvalMesh1(GL_POINT);
 *   - top right: a bicubic patch as glEvalMesh2(GL_LINE);
 *   - bottom left: the patch lit, glEvalMesh2(GL_FILL) with GL_AUTO_NORMAL;
 *   - bottom middle: the patch textured through GL_MAP2_TEXTURE_COORD_2 with a color map
 *     GL_MAP2_COLOR_4 modulating it, and the mesh in a display list;
 *   - bottom right: a rational patch (GL_MAP2_VERTEX_4) with GL_MAP2_NORMAL, glEvalPoint2
 *     grid points, and glEvalCoord2 on a subrange.
 * The current color and normal are not changed by evaluation. */
#include <GL/glut.h>

static GLfloat ctrl1[4][3] = {
    {-4.0, -4.0, 0.0}, {-2.0, 4.0, 0.0}, {2.0, -4.0, 0.0}, {4.0, 4.0, 0.0}};
static GLfloat colors1[2][4] = {{1.0, 0.0, 0.0, 1.0}, {0.0, 0.5, 1.0, 1.0}};
static GLfloat ctrl2[4][4][3] = {
    {{-1.5, -1.5, 4.0}, {-0.5, -1.5, 2.0}, {0.5, -1.5, -1.0}, {1.5, -1.5, 2.0}},
    {{-1.5, -0.5, 1.0}, {-0.5, -0.5, 3.0}, {0.5, -0.5, 0.0}, {1.5, -0.5, -1.0}},
    {{-1.5, 0.5, 4.0}, {-0.5, 0.5, 0.0}, {0.5, 0.5, 3.0}, {1.5, 0.5, 4.0}},
    {{-1.5, 1.5, -2.0}, {-0.5, 1.5, -2.0}, {0.5, 1.5, 0.0}, {1.5, 1.5, -1.0}}};
static GLfloat texpts[2][2][2] = {{{0.0, 0.0}, {0.0, 1.0}}, {{1.0, 0.0}, {1.0, 1.0}}};
static GLfloat colors2[2][2][4] = {
    {{1.0, 1.0, 1.0, 1.0}, {1.0, 1.0, 0.3, 1.0}}, {{0.3, 1.0, 1.0, 1.0}, {1.0, 0.3, 1.0, 1.0}}};
/* A rational quadratic patch: weights 1, 0.5, 1 along u (a circular-ish arch). */
static GLfloat ctrl4[3][2][4] = {
    {{-1.5, -1.0, 0.0, 1.0}, {-1.5, 1.0, 0.0, 1.0}},
    {{0.0, -0.5, 0.75, 0.5}, {0.0, 0.5, 0.75, 0.5}},
    {{1.5, -1.0, 0.0, 1.0}, {1.5, 1.0, 0.0, 1.0}}};
static GLfloat normals4[2][2][3] = {
    {{-0.7, 0.0, 0.7}, {-0.7, 0.0, 0.7}}, {{0.7, 0.0, 0.7}, {0.7, 0.0, 0.7}}};

static GLuint mesh_list, tex;

static void viewport(int col, int row)
{
    glViewport(col * 160, row * 180, 160, 180);
}

static void init(void)
{
    GLubyte image[16][16][3];
    int i, j;
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++) {
            GLubyte c = ((i / 4 + j / 4) % 2) ? 255 : 60;
            image[i][j][0] = c;
            image[i][j][1] = (GLubyte)(c / 2 + 60);
            image[i][j][2] = (GLubyte)(255 - c);
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    mesh_list = glGenLists(1);
    glNewList(mesh_list, GL_COMPILE);
    glMapGrid2f(12, 0.0, 1.0, 12, 0.0, 1.0);
    glEvalMesh2(GL_FILL, 0, 12, 0, 12);
    glEndList();
}

static void ortho(float s)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-s, s, -s * 1.125, s * 1.125, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void display(void)
{
    int i, j;
    GLfloat pos[] = {0.0, 0.0, 2.0, 1.0}, amb[] = {0.2, 0.2, 0.2, 1.0};
    GLfloat diffuse[] = {0.6, 0.6, 0.6, 1.0}, spec[] = {1.0, 1.0, 1.0, 1.0};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Curve with glEvalCoord1f. */
    viewport(0, 1);
    ortho(5.0);
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &ctrl1[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glColor3f(1.0, 1.0, 1.0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 30; i++)
        glEvalCoord1f((GLfloat)i / 30.0f);
    glEnd();
    glPointSize(5.0);
    glColor3f(1.0, 1.0, 0.0);
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++)
        glVertex3fv(&ctrl1[i][0]);
    glEnd();

    /* The same curve with a grid, a color map, and points. */
    viewport(1, 1);
    ortho(5.0);
    glMap1f(GL_MAP1_COLOR_4, 0.0, 1.0, 4, 2, &colors1[0][0]);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(20, 0.0, 1.0);
    glLineWidth(2.0);
    glEvalMesh1(GL_LINE, 0, 20);
    glLineWidth(1.0);
    glPointSize(3.0);
    glTranslatef(0.0, -1.0, 0.0);
    glEvalMesh1(GL_POINT, 0, 20);
    glDisable(GL_MAP1_COLOR_4);
    glDisable(GL_MAP1_VERTEX_3);
    /* Not changed by the color map: */
    glBegin(GL_POINTS);
    glVertex2f(0.0, 4.0);
    glEnd();

    /* Wire patch. */
    viewport(2, 1);
    ortho(2.5);
    glRotatef(60.0, 1.0, 1.0, 1.0);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &ctrl2[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0);
    glColor3f(0.6, 1.0, 0.6);
    glEvalMesh2(GL_LINE, 0, 8, 0, 8);

    /* Lit patch with automatic normals. */
    viewport(0, 0);
    ortho(2.5);
    glRotatef(85.0, 1.0, 1.0, 1.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50.0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0);
    glEvalMesh2(GL_FILL, 0, 20, 0, 20);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_LIGHTING);

    /* Textured, color-mapped patch from a display list. */
    viewport(1, 0);
    ortho(2.5);
    glRotatef(85.0, 1.0, 1.0, 1.0);
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 2, 2, 0, 1, 4, 2, &texpts[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &colors2[0][0][0]);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glCallList(mesh_list);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_MAP2_TEXTURE_COORD_2);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_MAP2_VERTEX_3);

    /* Rational patch with a normal map, grid points and a subrange. */
    viewport(2, 0);
    ortho(2.5);
    glRotatef(-50.0, 1.0, 0.0, 0.0);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 8, 3, 0, 1, 4, 2, &ctrl4[0][0][0]);
    glMap2f(GL_MAP2_NORMAL, 0, 1, 6, 2, 0, 1, 3, 2, &normals4[0][0][0]);
    glEnable(GL_MAP2_VERTEX_4);
    glEnable(GL_MAP2_NORMAL);
    glEnable(GL_LIGHTING);
    glMapGrid2f(16, 0.0, 1.0, 4, 0.0, 1.0);
    glEvalMesh2(GL_FILL, 0, 16, 0, 2);
    glDisable(GL_LIGHTING);
    glColor3f(1.0, 0.3, 0.3);
    glPointSize(4.0);
    glBegin(GL_POINTS);
    for (i = 0; i <= 16; i += 4)
        for (j = 2; j <= 4; j++)
            glEvalPoint2(i, j);
    glEnd();
    glColor3f(0.3, 0.3, 1.0);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 10; i++)
        glEvalCoord2f(0.2f + 0.06f * i, 0.9f);
    glEnd();
    glDisable(GL_MAP2_VERTEX_4);
    glDisable(GL_MAP2_NORMAL);

    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("evaluators");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
