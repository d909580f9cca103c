/* accum.c -- the accumulation buffer (GLUT_ACCUM), in the Red Book's style (accanti.c,
 * motion blur). A 480x240 window, gluOrtho2D-like projection so a unit is a pixel:
 *   left, 240x240:        antialiasing by jittering: eight passes of a scene of thin
 *                         triangles, lines and a disc, each moved by a sub-pixel offset
 *                         (the Red Book's j8 table) and added with glAccum(GL_ACCUM, 1/8),
 *                         then glAccum(GL_RETURN, 1);
 *   right top, 240x120:   GL_LOAD, GL_MULT and GL_ADD: a colour gradient loaded at 1,
 *                         halved, a quarter added, returned (scissored to the strip);
 *   right bottom, 240x120: motion blur: a disc at four positions, the first loaded and
 *                         the others accumulated with weights 0.1 to 0.4, then returned at
 *                         1.5 (clamped) with green masked off over a grey background.
 * Every glAccum here is bounded by the scissor box, as the spec says.
 */
#include <GL/glut.h>
#include <math.h>

static const float j8[8][2] = {
    { -0.334818f, 0.435331f }, { 0.286438f, -0.393495f }, { 0.459462f, 0.141540f },
    { -0.414498f, -0.192829f }, { -0.183790f, 0.082102f }, { -0.079263f, -0.317383f },
    { 0.102254f, 0.299133f }, { 0.164216f, -0.054399f },
};

static int width = 480, height = 240;

static void disc(float x, float y, float r)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(x, y);
    for (i = 0; i <= 40; i++)
        glVertex2f(x + r * cosf(i * 6.2831853f / 40), y + r * sinf(i * 6.2831853f / 40));
    glEnd();
}

static void projection(float dx, float dy)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-dx, width - dx, -dy, height - dy, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void scene(void)
{
    int i;
    glColor3f(0.9f, 0.8f, 0.2f);
    for (i = 0; i < 8; i++) {
        float a = i * 0.3926991f;
        glBegin(GL_TRIANGLES);
        glVertex2f(120, 120);
        glVertex2f(120 + 110 * cosf(a), 120 + 110 * sinf(a));
        glVertex2f(120 + 110 * cosf(a + 0.12f), 120 + 110 * sinf(a + 0.12f));
        glEnd();
    }
    glColor3f(0.3f, 0.6f, 1.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glVertex2f(10, 20 + i * 7);
        glVertex2f(230, 60 + i * 13);
    }
    glEnd();
    glColor3f(0.9f, 0.2f, 0.3f);
    disc(60, 190, 30);
}

static void display(void)
{
    int i;
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glEnable(GL_SCISSOR_TEST);

    /* Left: jittered antialiasing. */
    glScissor(0, 0, 240, 240);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        projection(j8[i][0], j8[i][1]);
        glClear(GL_COLOR_BUFFER_BIT);
        scene();
        glAccum(GL_ACCUM, 1.0f / 8);
    }
    glAccum(GL_RETURN, 1.0f);
    projection(0, 0);

    /* Right top: LOAD, MULT, ADD. */
    glScissor(240, 120, 240, 120);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(240, 120);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(480, 120);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(480, 240);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(240, 240);
    glEnd();
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_ADD, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    glScissor(300, 150, 120, 60);   /* a second return at 2 in the middle: clamped */
    glAccum(GL_RETURN, 2.0f);

    /* Right bottom: motion blur. */
    glScissor(240, 0, 240, 120);
    for (i = 0; i < 4; i++) {
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(1.0f, 0.7f, 0.3f);
        disc(300 + i * 40, 60, 28);
        glAccum(i == 0 ? GL_LOAD : GL_ACCUM, 0.1f * (i + 1));
    }
    glClearColor(0.4f, 0.4f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.5f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glDisable(GL_SCISSOR_TEST);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
    projection(0, 0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_ACCUM);
    glutInitWindowSize(480, 240);
    glutCreateWindow("accum");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
