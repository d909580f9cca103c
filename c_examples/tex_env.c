/* tex_env.c -- the texture environment functions (GL 1.5 tables 3.22 and 3.23): six base
 * internal formats (columns: GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY,
 * GL_RGB, GL_RGBA, made from one RGBA image) under five functions (rows, top to bottom:
 * GL_REPLACE, GL_MODULATE, GL_DECAL (RGB and RGBA only: the others are undefined),
 * GL_BLEND with an environment color, GL_ADD), on smooth-colored quads with a varying
 * alpha, blended (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) over a grey background, so every
 * component of the result shows. 480x400, GL_NEAREST. */
#include <GL/glut.h>

static GLubyte image[4][4][4];
static GLuint tex[6];
static const GLenum formats[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                                  GL_INTENSITY, GL_RGB, GL_RGBA};
static const GLenum modes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};

static void init(void)
{
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            image[i][j][0] = 60 * j + 40;
            image[i][j][1] = 60 * i + 20;
            image[i][j][2] = ((i + j) & 1) ? 230 : 40;
            image[i][j][3] = 50 * (i + j) + 30;
        }
    glClearColor(0.5f, 0.5f, 0.5f, 1.0f);
    glGenTextures(6, tex);
    for (i = 0; i < 6; i++) {
        glBindTexture(GL_TEXTURE_2D, tex[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, formats[i], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, image);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

static void cell(float x, float y)
{
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.2f, 1.0f); glTexCoord2f(0, 0); glVertex2f(x, y);
    glColor4f(0.2f, 1.0f, 0.2f, 0.8f); glTexCoord2f(1, 0); glVertex2f(x + 72, y);
    glColor4f(0.2f, 0.2f, 1.0f, 0.4f); glTexCoord2f(1, 1); glVertex2f(x + 72, y + 72);
    glColor4f(1.0f, 1.0f, 1.0f, 0.6f); glTexCoord2f(0, 1); glVertex2f(x, y + 72);
    glEnd();
}

static void display(void)
{
    int f, m;
    GLfloat env_color[4] = {0.1f, 0.9f, 0.6f, 0.3f};
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    for (m = 0; m < 5; m++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
        for (f = 0; f < 6; f++) {
            if (modes[m] == GL_DECAL && f < 4)
                continue;
            glBindTexture(GL_TEXTURE_2D, tex[f]);
            cell(6 + 79 * f, 400 - 78 * (m + 1));
        }
    }
    glDisable(GL_TEXTURE_2D);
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
    glutInitWindowSize(480, 400);
    glutCreateWindow("tex_env");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
