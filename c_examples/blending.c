/* blending.c -- blending, the alpha test and logic ops, in the Red Book's style.
 * A 480x240 window with destination alpha (GLUT_ALPHA), gluOrtho2D so a unit is a pixel,
 * eight cells of 120x120 (two rows):
 *   top row:    1. alpha.c: a yellow and a cyan triangle at alpha 0.75 over each other,
 *                  GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA;
 *               2. additive (GL_ONE, GL_ONE) circles of red, green and blue;
 *               3. GL_CONSTANT_COLOR / GL_ONE_MINUS_CONSTANT_ALPHA with glBlendColor, and
 *                  GL_DST_COLOR / GL_ZERO (a multiply) stripes;
 *               4. glBlendEquation GL_MIN, GL_MAX, GL_FUNC_SUBTRACT and
 *                  GL_FUNC_REVERSE_SUBTRACT bars over a gradient;
 *   bottom row: 5. the alpha test: a quad whose alpha runs 0 to 1, drawn with
 *                  glAlphaFunc(GL_GREATER, 0.5), then (GL_LESS, 0.25) in another colour;
 *               6. glLogicOp GL_XOR (and GL_INVERT, GL_AND) over a checkerboard;
 *               7. destination alpha: cleared alpha written by a first pass (colour mask
 *                  alpha only), then GL_DST_ALPHA / GL_ONE_MINUS_DST_ALPHA, and
 *                  GL_SRC_ALPHA_SATURATE;
 *               8. glBlendFuncSeparate: RGB additive, alpha replaced; the alpha then shown
 *                  through GL_DST_ALPHA.
 */
#include <GL/glut.h>
#include <math.h>

static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef(col * 120.0f, (1 - row) * 120.0f, 0.0f);
}

static void disc(float x, float y, float r)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(x, y);
    for (i = 0; i <= 32; i++)
        glVertex2f(x + r * cosf(i * 6.2831853f / 32), y + r * sinf(i * 6.2831853f / 32));
    glEnd();
}

static void gradient(void)
{
    glBegin(GL_QUADS);
    glColor4f(0.0, 0.0, 0.0, 0.0);
    glVertex2f(10, 10);
    glColor4f(1.0, 0.5, 0.0, 1.0);
    glVertex2f(110, 10);
    glColor4f(1.0, 0.5, 1.0, 1.0);
    glVertex2f(110, 110);
    glColor4f(0.0, 0.0, 1.0, 0.0);
    glVertex2f(10, 110);
    glEnd();
}

static void display(void)
{
    int i, j;
    glDisable(GL_BLEND);
    glClearColor(0.1, 0.1, 0.1, 0.5);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);

    /* 1. alpha.c */
    cell(0, 0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1.0, 1.0, 0.0, 0.75);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glVertex2f(100, 30);
    glVertex2f(40, 110);
    glEnd();
    glColor4f(0.0, 1.0, 1.0, 0.75);
    glBegin(GL_TRIANGLES);
    glVertex2f(110, 10);
    glVertex2f(80, 110);
    glVertex2f(20, 50);
    glEnd();

    /* 2. additive */
    cell(1, 0);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.8, 0.0, 0.0);
    disc(45, 70, 35);
    glColor3f(0.0, 0.8, 0.0);
    disc(75, 70, 35);
    glColor3f(0.0, 0.0, 0.8);
    disc(60, 42, 35);

    /* 3. constant color, multiply */
    cell(2, 0);
    glDisable(GL_BLEND);
    gradient();
    glEnable(GL_BLEND);
    glBlendColor(0.2, 0.6, 0.9, 0.25);
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_ALPHA);
    glColor3f(1.0, 1.0, 1.0);
    glRectf(20, 20, 50, 100);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    glColor3f(0.5, 1.0, 0.25);
    glRectf(70, 20, 100, 100);

    /* 4. equations */
    cell(3, 0);
    glDisable(GL_BLEND);
    gradient();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor3f(0.5, 0.5, 0.5);
    glBlendEquation(GL_MIN);
    glRectf(15, 15, 35, 105);
    glBlendEquation(GL_MAX);
    glRectf(40, 15, 60, 105);
    glBlendEquation(GL_FUNC_SUBTRACT);
    glRectf(65, 15, 85, 105);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glRectf(90, 15, 110, 105);
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);

    /* 5. alpha test */
    cell(0, 1);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5);
    glBegin(GL_QUADS);
    glColor4f(1.0, 0.3, 0.3, 0.0);
    glVertex2f(10, 10);
    glColor4f(1.0, 0.3, 0.3, 1.0);
    glVertex2f(110, 10);
    glVertex2f(110, 60);
    glColor4f(1.0, 0.3, 0.3, 0.0);
    glVertex2f(10, 60);
    glEnd();
    glAlphaFunc(GL_LESS, 0.25);
    glBegin(GL_QUADS);
    glColor4f(0.3, 0.3, 1.0, 0.0);
    glVertex2f(10, 65);
    glColor4f(0.3, 0.3, 1.0, 1.0);
    glVertex2f(110, 65);
    glVertex2f(110, 110);
    glColor4f(0.3, 0.3, 1.0, 0.0);
    glVertex2f(10, 110);
    glEnd();
    glDisable(GL_ALPHA_TEST);

    /* 6. logic ops */
    cell(1, 1);
    for (j = 0; j < 10; j++)
        for (i = 0; i < 10; i++) {
            if ((i + j) % 2)
                glColor3f(0.9, 0.9, 0.2);
            else
                glColor3f(0.2, 0.4, 0.8);
            glRecti(10 + i * 10, 10 + j * 10, 20 + i * 10, 20 + j * 10);
        }
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor3f(1.0, 0.0, 1.0);
    disc(45, 60, 30);
    glLogicOp(GL_INVERT);
    glRectf(70, 15, 105, 50);
    glLogicOp(GL_AND);
    glColor3f(0.0, 1.0, 1.0);
    glRectf(70, 60, 105, 105);
    glLogicOp(GL_COPY);
    glDisable(GL_COLOR_LOGIC_OP);

    /* 7. destination alpha */
    cell(2, 1);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glBegin(GL_QUADS);
    glColor4f(0.0, 0.0, 0.0, 0.0);
    glVertex2f(10, 10);
    glVertex2f(110, 10);
    glColor4f(0.0, 0.0, 0.0, 1.0);
    glVertex2f(110, 110);
    glVertex2f(10, 110);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    glColor4f(0.2, 1.0, 0.4, 1.0);
    glRectf(15, 15, 55, 105);
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    glColor4f(1.0, 0.4, 0.2, 0.6);
    glRectf(65, 15, 105, 105);

    /* 8. separate functions */
    cell(3, 1);
    glDisable(GL_BLEND);
    glColor4f(0.3, 0.1, 0.1, 0.0);
    glRectf(10, 10, 110, 110);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ZERO);
    glColor4f(0.0, 0.5, 0.2, 0.8);
    glRectf(20, 20, 100, 60);
    glColor4f(0.4, 0.0, 0.6, 0.3);
    glRectf(20, 70, 100, 100);
    glBlendFunc(GL_DST_ALPHA, GL_ZERO);
    glColor3f(1.0, 1.0, 1.0);
    glRectf(60, 15, 105, 105);
    glDisable(GL_BLEND);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, w, 0.0, h);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA);
    glutInitWindowSize(480, 240);
    glutCreateWindow("blending");
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
