/* quadrics.c -- every GLU quadric in every draw style. A 512x320 window of 8 columns and 5
 * rows of 64x64 cells (one glViewport each, glOrtho, the shape tilted towards the viewer).
 *
 * Rows 0-3: gluSphere(1, 12, 8); gluCylinder(0.8, 0.4, 1.6, 10, 3) (a cut cone, centred);
 * gluDisk(0.3, 1, 12, 3); gluPartialDisk(0.2, 1, 10, 3, 30, -250) (a negative sweep: drawn
 * from -220 through 250 degrees).
 *
 * Columns: 0 GLU_FILL, GLU_SMOOTH normals, lit; 1 GLU_FILL, GLU_FLAT, lit; 2 GLU_FILL,
 * GLU_INSIDE (normals point in: the near side is dark, the far inside of the cylinder lit);
 * 3 GLU_FILL, GLU_NONE, unlit colour; 4 GLU_LINE, smooth, lit; 5 GLU_SILHOUETTE, unlit;
 * 6 GLU_POINT (size 2), smooth, lit; 7 GLU_FILL with gluQuadricTexture, an 8x8 checker
 * texture modulating the lit colour, drawn from a display list compiled before the
 * quadric's settings were changed (the list keeps the settings of then).
 * Row 4 holds the odd cases: a filled partial disk with no hole, GLU_INSIDE and texture;
 * a ring whose radii are equal (GLU_LINE draws one circle, GLU_SILHOUETTE its arcs);
 * GLU_FLAT lines on a sphere; a sphere of 239 clamped slices (asked 400) in silhouette;
 * cylinder and disk GLU_LINE with texture; a cone (top radius 0) filled flat.
 */
#include <GL/glut.h>

#define CELL 64

static GLUquadric *q;
static GLuint list;
static GLuint texture;

static void checker(void)
{
    GLubyte img[8][8][3];
    int i, j;
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            int on = (i + j) % 2;
            img[i][j][0] = on ? 255 : 40;
            img[i][j][1] = on ? 255 : 90;
            img[i][j][2] = on ? 255 : 200;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

/* One shape of row `row` with the quadric's current settings. */
static void shape(int row)
{
    switch (row) {
    case 0: gluSphere(q, 1.0, 12, 8); break;
    case 1:
        glTranslatef(0.0f, 0.0f, -0.8f);
        gluCylinder(q, 0.8, 0.4, 1.6, 10, 3);
        break;
    case 2: gluDisk(q, 0.3, 1.0, 12, 3); break;
    default: gluPartialDisk(q, 0.2, 1.0, 10, 3, 30.0, -250.0); break;
    }
}

static void cell(int col, int row)
{
    /* Row 0 at the top. */
    glViewport(col * CELL, (4 - row) * CELL, CELL, CELL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.25, 1.25, -1.25, 1.25, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
}

static void lit(int on, float r, float g, float b)
{
    GLfloat diffuse[4];
    diffuse[0] = r;
    diffuse[1] = g;
    diffuse[2] = b;
    diffuse[3] = 1.0f;
    if (on) {
        glEnable(GL_LIGHTING);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    } else {
        glDisable(GL_LIGHTING);
        glColor3f(r, g, b);
    }
}

static void style(GLenum draw, GLenum normals, GLenum orientation, GLboolean tex)
{
    gluQuadricDrawStyle(q, draw);
    gluQuadricNormals(q, normals);
    gluQuadricOrientation(q, orientation);
    gluQuadricTexture(q, tex);
}

static void init(void)
{
    static const GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    static const GLfloat ambient[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    int row;
    glClearColor(0.12f, 0.12f, 0.16f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_NORMALIZE);
    glPointSize(2.0f);
    checker();
    q = gluNewQuadric();

    /* Column 7's list: textured, filled, smooth, outside, compiled now. */
    style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_TRUE);
    list = glGenLists(4);
    for (row = 0; row < 4; row++) {
        glNewList(list + row, GL_COMPILE);
        shape(row);
        glEndList();
    }
    /* Settings changed after compiling: the lists must not see this. */
    style(GLU_POINT, GLU_NONE, GLU_INSIDE, GL_FALSE);
}

static void display(void)
{
    int row;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (row = 0; row < 4; row++) {
        cell(0, row); lit(1, 0.9f, 0.5f, 0.3f); style(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE); shape(row);
        cell(1, row); lit(1, 0.4f, 0.8f, 0.4f); style(GLU_FILL, GLU_FLAT, GLU_OUTSIDE, GL_FALSE); shape(row);
        cell(2, row); lit(1, 0.5f, 0.6f, 0.95f); style(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_FALSE); shape(row);
        cell(3, row); lit(0, 0.85f, 0.8f, 0.3f); style(GLU_FILL, GLU_NONE, GLU_OUTSIDE, GL_FALSE); shape(row);
        cell(4, row); lit(1, 1.0f, 0.9f, 0.6f); style(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE); shape(row);
        cell(5, row); lit(0, 0.6f, 1.0f, 0.9f); style(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE, GL_FALSE); shape(row);
        cell(6, row); lit(1, 1.0f, 0.6f, 0.9f); style(GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE, GL_FALSE); shape(row);
        cell(7, row); lit(1, 1.0f, 1.0f, 1.0f);
        glEnable(GL_TEXTURE_2D);
        glCallList(list + row);
        glDisable(GL_TEXTURE_2D);
    }

    /* Row 4: the odd cases. */
    cell(0, 4); lit(1, 0.9f, 0.7f, 0.5f); style(GLU_FILL, GLU_SMOOTH, GLU_INSIDE, GL_TRUE);
    glEnable(GL_TEXTURE_2D);
    gluPartialDisk(q, 0.0, 1.0, 7, 2, 200.0, 100.0);
    glDisable(GL_TEXTURE_2D);
    cell(1, 4); lit(0, 1.0f, 0.8f, 0.3f); style(GLU_LINE, GLU_NONE, GLU_OUTSIDE, GL_FALSE);
    gluPartialDisk(q, 0.6, 0.6, 9, 1, 0.0, 270.0);
    style(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE, GL_FALSE);
    glColor3f(0.3f, 0.9f, 1.0f);
    gluPartialDisk(q, 0.9, 0.9, 9, 2, 45.0, 200.0);
    cell(2, 4); lit(1, 0.8f, 0.8f, 1.0f); style(GLU_LINE, GLU_FLAT, GLU_OUTSIDE, GL_FALSE);
    gluSphere(q, 1.0, 10, 6);
    cell(3, 4); lit(0, 0.9f, 0.9f, 0.9f); style(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE, GL_FALSE);
    gluSphere(q, 1.0, 400, 3);
    cell(4, 4); lit(1, 1.0f, 1.0f, 1.0f); style(GLU_LINE, GLU_SMOOTH, GLU_INSIDE, GL_TRUE);
    glEnable(GL_TEXTURE_2D);
    glTranslatef(0.0f, 0.0f, -0.8f);
    gluCylinder(q, 0.6, 0.9, 1.6, 8, 4);
    glDisable(GL_TEXTURE_2D);
    cell(5, 4); lit(1, 1.0f, 1.0f, 1.0f); style(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, GL_TRUE);
    glEnable(GL_TEXTURE_2D);
    gluDisk(q, 0.25, 1.0, 10, 4);
    glDisable(GL_TEXTURE_2D);
    cell(6, 4); lit(1, 0.9f, 0.4f, 0.4f); style(GLU_FILL, GLU_FLAT, GLU_OUTSIDE, GL_FALSE);
    glTranslatef(0.0f, 0.0f, -0.8f);
    gluCylinder(q, 0.9, 0.0, 1.6, 9, 2);
    cell(7, 4); lit(1, 0.5f, 0.9f, 0.9f); style(GLU_POINT, GLU_FLAT, GLU_OUTSIDE, GL_FALSE);
    gluDisk(q, 0.0, 1.0, 14, 5);

    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(8 * CELL, 5 * CELL);
    glutCreateWindow("quadrics");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
