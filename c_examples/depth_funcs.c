/* depth_funcs.c -- glDepthFunc, glDepthMask, glClearDepth, glDepthRange.
 *
 * Twelve 100x100 cells (glViewport + glScissor, each clears its own depth). In each, a blue
 * horizontal band is drawn first at depth 0.5 with GL_LESS; then, under the cell's setting, a
 * red vertical bar at depth 0.3 (nearer) and a green one at depth 0.7 (farther), both
 * crossing the band. Depths are window depths; glOrtho(..., -1, 1) so z_eye = 1 - 2*depth.
 *   row 1: GL_LESS      GL_GREATER   GL_LEQUAL   GL_GEQUAL
 *   row 2: GL_EQUAL (+ band redrawn yellow with EQUAL)   GL_NOTEQUAL   GL_ALWAYS   GL_NEVER
 *   row 3: glDepthMask(GL_FALSE) for the bars, then a white square at 0.4 drawn with LESS;
 *          glClearDepth(0.6) (green is beyond the cleared depth);
 *          glDepthRange(0.5,1) for red and (0,0.4) for green (their order flips);
 *          GL_DEPTH_TEST disabled (drawing order wins)
 */
#include <GL/glut.h>

static void quad(float x0, float y0, float x1, float y1, float depth)
{
    float z = 1.0f - 2.0f * depth;
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

static void band(void)
{
    glColor3f(0.15f, 0.3f, 0.95f);
    quad(-0.9f, -0.3f, 0.9f, 0.3f, 0.5f);
}

static void bars(void)
{
    glColor3f(0.95f, 0.2f, 0.15f);
    quad(-0.62f, -0.846f, -0.18f, 0.846f, 0.3f);
    glColor3f(0.2f, 0.9f, 0.25f);
    quad(0.18f, -0.846f, 0.62f, 0.846f, 0.7f);
}

static void begin_cell(int col, int row, double clear_depth)
{
    int x = col * 100, y = (2 - row) * 100;
    glViewport(x, y, 100, 100);
    glScissor(x, y, 100, 100);
    glEnable(GL_SCISSOR_TEST);
    glClearDepth(clear_depth);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    band();
}

void init(void)
{
    glClearColor(0.25, 0.25, 0.25, 0.0);
    glShadeModel(GL_FLAT);
}

void display(void)
{
    static const GLenum funcs[8] = {GL_LESS, GL_GREATER, GL_LEQUAL, GL_GEQUAL,
                                    GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_NEVER};
    int i;

    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (i = 0; i < 8; i++) {
        begin_cell(i % 4, i / 4, 1.0);
        glDepthFunc(funcs[i]);
        bars();
        if (funcs[i] == GL_EQUAL) {
            glColor3f(0.95f, 0.9f, 0.2f);
            quad(-0.9f, -0.3f, 0.9f, 0.3f, 0.5f);
        }
    }

    /* depth writes off for the bars: the later white square is not hidden by red */
    begin_cell(0, 2, 1.0);
    glDepthMask(GL_FALSE);
    bars();
    glDepthMask(GL_TRUE);
    glColor3f(1.0f, 1.0f, 1.0f);
    quad(-0.746f, -0.6f, -0.054f, 0.1f, 0.4f);

    /* a cleared depth of 0.6 hides everything farther, green included */
    begin_cell(1, 2, 0.6);
    bars();

    /* depth ranges: red 0.3 -> 0.65 (behind the band), green 0.7 -> 0.28 (in front) */
    begin_cell(2, 2, 1.0);
    glDepthRange(0.5, 1.0);
    glColor3f(0.95f, 0.2f, 0.15f);
    quad(-0.62f, -0.846f, -0.18f, 0.846f, 0.3f);
    glDepthRange(0.0, 0.4);
    glColor3f(0.2f, 0.9f, 0.25f);
    quad(0.18f, -0.846f, 0.62f, 0.846f, 0.7f);
    glDepthRange(0.0, 1.0);

    /* no depth test: last drawn wins */
    begin_cell(3, 2, 1.0);
    glDisable(GL_DEPTH_TEST);
    bars();

    glViewport(0, 0, 400, 300);
    glFinish();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    (void)w;
    (void)h; /* fixed cell layout */
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 300);
    glutCreateWindow("Depth functions");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
