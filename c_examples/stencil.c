/* stencil.c -- the stencil buffer (GLUT_STENCIL), in the Red Book's style.
 * A 480x240 window, gluOrtho2D so a unit is a pixel, eight cells of 120x120 (two rows).
 * Each cell writes stencil values with the colour mask off, then shows them: a full-cell
 * quad per value, drawn with glStencilFunc(GL_EQUAL, value, ...).
 *   top row:    1. a stencil mask: a disc written with GL_REPLACE, stripes drawn inside it
 *                  (GL_EQUAL) in one colour and outside it (GL_NOTEQUAL) in another;
 *               2. overlap counting: three rectangles with GL_INCR, each count shown in its
 *                  colour (1, 2, 3);
 *               3. GL_INCR against GL_INCR_WRAP, GL_DECR against GL_DECR_WRAP at the ends
 *                  of the range (a scissored stencil clear to 255 first);
 *               4. glStencilMask(0x0F) with GL_REPLACE 0xFF, and GL_INVERT through 0xF0;
 *                  the values shown with a value mask (glStencilFunc(.., 0x1F, 0x0F));
 *   bottom row: 5. with the depth test: a near square, then a far rectangle with
 *                  glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE): depth-fail and depth-pass
 *                  regions shown apart;
 *               6. glClear(GL_STENCIL_BUFFER_BIT) scissored and through glStencilMask(0xF0);
 *               7. an outline: a lit sphere writes 1, a bigger flat disc is drawn where
 *                  the stencil is not 1;
 *               8. points and lines through a stencil window (GL_LESS with a reference).
 */
#include <GL/glut.h>
#include <math.h>

static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 120.0f, (1 - row) * 120.0f, 0.0f);
}

/* Scissor box = cell (col, row) (window coordinates). */
static void cell_scissor(int col, int row)
{
    glScissor(col * 120, (1 - row) * 120, 120, 120);
}

static void disc(float x, float y, float r)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(x, y);
    for (i = 0; i <= 40; i++)
        glVertex2f(x + r * cosf(i * 6.2831853f / 40), y + r * sinf(i * 6.2831853f / 40));
    glEnd();
}

/* Writing stencil only. */
static void write_stencil(void)
{
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
}

/* Shows the pixels whose stencil equals v (under mask m) in a colour. */
static void show(int v, GLuint m, float r, float g, float b)
{
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_EQUAL, v, m);
    glColor3f(r, g, b);
    glRectf(2, 2, 118, 118);
}

static void display(void)
{
    int i;
    GLfloat light[] = { -1.0f, 1.0f, 1.0f, 0.0f };
    GLfloat white[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat mat[] = { 0.2f, 0.5f, 0.9f, 1.0f };

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearStencil(0);
    glStencilMask(0xFF);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_STENCIL_TEST);

    /* 1. a mask */
    cell(0, 0);
    write_stencil();
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    disc(60, 60, 45);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (i = 0; i < 6; i++) {
        glStencilFunc(GL_EQUAL, 1, 0xFF);
        glColor3f(1.0f, 0.8f, 0.1f);
        glRectf(4 + i * 19, 4, 14 + i * 19, 116);
        glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
        glColor3f(0.2f, 0.4f, 0.9f);
        glRectf(4, 4 + i * 19, 116, 14 + i * 19);
    }

    /* 2. counting overlaps */
    cell(1, 0);
    write_stencil();
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glRectf(10, 10, 80, 80);
    glRectf(40, 30, 110, 100);
    glRectf(25, 55, 95, 112);
    show(1, 0xFF, 0.8f, 0.2f, 0.2f);
    show(2, 0xFF, 0.2f, 0.8f, 0.2f);
    show(3, 0xFF, 0.9f, 0.9f, 0.9f);

    /* 3. clamping and wrapping at 0 and 255 */
    cell(2, 0);
    glEnable(GL_SCISSOR_TEST);
    cell_scissor(2, 0);
    glClearStencil(255);
    glClear(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    write_stencil();
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);       /* 255 stays 255 */
    glRectf(8, 64, 56, 112);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);  /* 255 becomes 0 */
    glRectf(64, 64, 112, 112);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glRectf(8, 8, 112, 56);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);       /* 0 stays 0 */
    glRectf(8, 8, 56, 56);
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);  /* 0 becomes 255, then 254 */
    glRectf(64, 8, 112, 56);
    glRectf(64, 8, 88, 32);
    show(255, 0xFF, 0.9f, 0.5f, 0.1f);
    show(0, 0xFF, 0.1f, 0.5f, 0.9f);
    show(254, 0xFF, 0.6f, 0.9f, 0.3f);

    /* 4. write masks and value masks */
    cell(3, 0);
    write_stencil();
    glStencilMask(0x0F);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 0xFF, 0xFF);
    glRectf(10, 10, 110, 60);                     /* 0x0F */
    glStencilMask(0xF0);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glRectf(10, 40, 60, 110);                     /* 0xF0 (or 0xFF where 0x0F was) */
    glStencilMask(0xFF);
    show(0x1F, 0x0F, 0.9f, 0.3f, 0.6f);           /* low nibble 0xF: 0x0F and 0xFF */
    show(0xF0, 0xFF, 0.3f, 0.9f, 0.9f);
    show(0xFF, 0xFF, 1.0f, 1.0f, 0.3f);           /* 0xFF: where both wrote */

    /* 5. depth fail and depth pass */
    cell(0, 1);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.4f, 0.4f, 0.4f);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBegin(GL_QUADS);                            /* near: z = 0.5 */
    glVertex3f(20, 20, 0.5f);
    glVertex3f(70, 20, 0.5f);
    glVertex3f(70, 100, 0.5f);
    glVertex3f(20, 100, 0.5f);
    glEnd();
    write_stencil();
    glStencilFunc(GL_ALWAYS, 2, 0xFF);
    glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
    glRectf(45, 40, 110, 80);                     /* far: z = 0 */
    glDisable(GL_DEPTH_TEST);
    show(1, 0xFF, 0.9f, 0.2f, 0.2f);              /* depth failed */
    show(2, 0xFF, 0.2f, 0.9f, 0.3f);              /* depth passed */

    /* 6. a scissored, masked stencil clear */
    cell(1, 1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(120 + 10, 10, 100, 100);
    glClearStencil(0x5A);
    glClear(GL_STENCIL_BUFFER_BIT);               /* 0x5A in the box */
    glScissor(120 + 40, 40, 70, 40);
    glStencilMask(0xF0);
    glClearStencil(0xA5);
    glClear(GL_STENCIL_BUFFER_BIT);               /* 0xAA in the smaller box */
    glStencilMask(0xFF);
    glDisable(GL_SCISSOR_TEST);
    show(0x5A, 0xFF, 0.7f, 0.3f, 0.9f);
    show(0xAA, 0xFF, 0.9f, 0.9f, 0.2f);

    /* 7. an outline */
    cell(2, 1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glEnable(GL_DEPTH_TEST);
    glPushMatrix();
    glTranslatef(60, 60, 0);
    glutSolidSphere(40, 24, 16);
    glPopMatrix();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 0.6f, 0.0f);
    disc(60, 60, 46);

    /* 8. points and lines through a window */
    cell(3, 1);
    write_stencil();
    glStencilFunc(GL_ALWAYS, 3, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glRectf(30, 30, 90, 90);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilFunc(GL_LESS, 2, 0xFF);              /* 2 < stencil: inside the window */
    glColor3f(0.3f, 1.0f, 0.3f);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        int j;
        for (j = 0; j < 12; j++)
            glVertex2f(5.5f + i * 10, 5.5f + j * 10);
    }
    glEnd();
    glStencilFunc(GL_GEQUAL, 2, 0xFF);            /* 2 >= stencil: outside */
    glColor3f(1.0f, 0.3f, 0.8f);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        glVertex2f(0.5f, 10.5f + i * 10);
        glVertex2f(119.5f, 10.5f + i * 10);
    }
    glEnd();
    glPointSize(1);

    glDisable(GL_STENCIL_TEST);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -100, 100);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(480, 240);
    glutCreateWindow("stencil");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
