/* tex_filters.c -- texture filters and wrap modes on a 600x300 window, 2D (gluOrtho2D):
 * an 8x8 RGBA texture of colored checks (with one distinct texel at each corner), one
 * texture object whose parameters change between quads:
 *   top row:    GL_NEAREST magnified; GL_LINEAR magnified; GL_REPEAT (s, t from -1 to 2)
 *               with GL_NEAREST; GL_MIRRORED_REPEAT with GL_LINEAR;
 *   bottom row: GL_CLAMP with GL_LINEAR (the border color blends in at the edges);
 *               GL_CLAMP_TO_EDGE with GL_LINEAR; GL_CLAMP_TO_BORDER with GL_NEAREST and
 *               GL_LINEAR (s, t from -0.5 to 1.5);
 * plus a 5x3 non-power-of-two texture, minified and magnified, and a 1D texture. Quads are
 * drawn at integer coordinates and at half-pixel offsets. GL_REPLACE. */
#include <GL/glut.h>

#define W 8
static GLubyte checks[W][W][4];
static GLubyte npot[3][5][3];
static GLubyte strip[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}};
static GLuint tex[3];

static void init(void)
{
    int i, j;
    GLfloat border[4] = {0.2f, 0.4f, 1.0f, 1.0f};
    for (i = 0; i < W; i++)
        for (j = 0; j < W; j++) {
            int c = (i + j) & 1;
            checks[i][j][0] = c ? 240 : 30 + 25 * j;
            checks[i][j][1] = c ? 220 : 20 * i;
            checks[i][j][2] = c ? 60 : 200;
            checks[i][j][3] = 255;
        }
    checks[0][0][0] = 255; checks[0][0][1] = 0; checks[0][0][2] = 255;
    checks[W - 1][W - 1][0] = 0; checks[W - 1][W - 1][1] = 255; checks[W - 1][W - 1][2] = 255;
    for (i = 0; i < 3; i++)
        for (j = 0; j < 5; j++) {
            npot[i][j][0] = 50 * j;
            npot[i][j][1] = 120 * i;
            npot[i][j][2] = ((i + j) & 1) ? 255 : 0;
        }
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, W, W, 0, GL_RGBA, GL_UNSIGNED_BYTE, checks);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 5, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, npot);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, strip);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

static void quad(float x, float y, float w, float h, float s0, float s1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, s0); glVertex2f(x, y);
    glTexCoord2f(s1, s0); glVertex2f(x + w, y);
    glTexCoord2f(s1, s1); glVertex2f(x + w, y + h);
    glTexCoord2f(s0, s1); glVertex2f(x, y + h);
    glEnd();
}

static void params(GLenum filter, GLenum wrap)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    params(GL_NEAREST, GL_REPEAT);
    quad(10, 160, 128, 128, 0, 1);
    params(GL_LINEAR, GL_REPEAT);
    quad(150.5f, 160.5f, 128, 128, 0, 1);
    params(GL_NEAREST, GL_REPEAT);
    quad(290, 160, 120, 120, -1, 2);
    params(GL_LINEAR, GL_MIRRORED_REPEAT);
    quad(420, 160, 120, 120, -1, 2);

    params(GL_LINEAR, GL_CLAMP);
    quad(10, 20, 128, 128, -0.5f, 1.5f);
    params(GL_LINEAR, GL_CLAMP_TO_EDGE);
    quad(150, 20, 128, 128, -0.5f, 1.5f);
    params(GL_NEAREST, GL_CLAMP_TO_BORDER);
    quad(290, 80, 60, 60, -0.5f, 1.5f);
    params(GL_LINEAR, GL_CLAMP_TO_BORDER);
    quad(290, 10, 60, 60, -0.5f, 1.5f);

    glBindTexture(GL_TEXTURE_2D, tex[1]);
    quad(360, 80, 100, 60, 0, 1);
    quad(470, 100, 3, 2, 0, 1);          /* minified: nearest texels */
    glBegin(GL_TRIANGLES);               /* a rotated, magnified triangle */
    glTexCoord2f(0, 0); glVertex2f(480, 20);
    glTexCoord2f(1, 0); glVertex2f(590, 40);
    glTexCoord2f(0.5f, 1); glVertex2f(520, 95);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    glEnable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glBegin(GL_QUADS);
    glTexCoord1f(0); glVertex2f(360, 10);
    glTexCoord1f(1); glVertex2f(470, 10);
    glTexCoord1f(1); glVertex2f(470, 70);
    glTexCoord1f(0); glVertex2f(360, 70);
    glEnd();
    glDisable(GL_TEXTURE_1D);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, w, 0, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(600, 300);
    glutCreateWindow("tex_filters");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
