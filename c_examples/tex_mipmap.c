/* tex_mipmap.c -- mipmapping, as in the Red Book's mipmap.c: a long textured floor
 * receding in perspective, its texture's six levels each a different solid color (32x32
 * yellow, 16 magenta, 8 red, 4 green, 2 blue, 1 white) with a dark cross in the largest,
 * so the level chosen shows at each pixel. Six panels (640x300, two rows): min filters
 * GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
 * GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR; in the last panel also
 * GL_TEXTURE_BASE_LEVEL 1 and GL_TEXTURE_MIN_LOD 0.5 on a second floor, and
 * GL_GENERATE_MIPMAP for a third texture (a fine checkerboard, which averages to grey).
 * The level of detail takes its derivatives across 2x2 pixel quads, as llvmpipe does
 * (an approximation the spec allows); with exact per-pixel derivatives the mipmap bands
 * sit about 0.07 levels off Mesa's and this comparison fails. */
#include <GL/glut.h>

static GLuint tex[2];
static GLubyte level_images[6][32 * 32 * 3];
static GLubyte fine[64][64][3];

static void init(void)
{
    static const GLubyte colors[6][3] = {{255, 255, 0}, {255, 0, 255}, {255, 0, 0},
                                         {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    int l, i, j;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    for (l = 0; l < 6; l++) {
        int size = 32 >> l;
        for (i = 0; i < size * size; i++) {
            level_images[l][3 * i + 0] = colors[l][0];
            level_images[l][3 * i + 1] = colors[l][1];
            level_images[l][3 * i + 2] = colors[l][2];
        }
        if (l == 0)
            for (i = 0; i < 32; i++) {
                GLubyte *a = &level_images[0][3 * (16 * 32 + i)];
                GLubyte *b = &level_images[0][3 * (i * 32 + 16)];
                a[0] = a[1] = a[2] = 40;
                b[0] = b[1] = b[2] = 40;
            }
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     level_images[l]);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (i = 0; i < 64; i++)
        for (j = 0; j < 64; j++) {
            GLubyte c = ((i + j) & 1) ? 255 : 0;
            fine[i][j][0] = c;
            fine[i][j][1] = (i & 8) ? c : 128;
            fine[i][j][2] = 255 - c;
        }
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, fine);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

static void floor_quad(float x0, float x1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(x0, -1.0f, 0.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex3f(x1, -1.0f, 0.0f);
    glTexCoord2f(1.0f, 40.0f); glVertex3f(x1, -1.0f, -60.0f);
    glTexCoord2f(0.0f, 40.0f); glVertex3f(x0, -1.0f, -60.0f);
    glEnd();
}

static void display(void)
{
    static const GLenum filters[6] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                      GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                                      GL_LINEAR_MIPMAP_LINEAR};
    int p;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    for (p = 0; p < 6; p++) {
        glViewport((p % 3) * 213, (1 - p / 3) * 150, 213, 150);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPerspective(60.0, 213.0 / 150.0, 0.5, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glBindTexture(GL_TEXTURE_2D, tex[0]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filters[p]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);
        if (p < 5) {
            floor_quad(-2.0f, 2.0f);
        } else {
            floor_quad(-2.5f, -0.9f);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.5f);
            floor_quad(-0.8f, 0.7f);
            glBindTexture(GL_TEXTURE_2D, tex[1]);
            floor_quad(0.8f, 2.5f);
        }
    }
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(640, 300);
    glutCreateWindow("tex_mipmap");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
