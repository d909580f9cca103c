/* mipmaps_glu.c -- gluBuild2DMipmaps of a non-power-of-two image, in the Red Book's style
 * (mipmap.c, texgen-free). A 400x300 window, gluPerspective: a floor plane receding from
 * the viewer to far away, and a wall tilted away on the right, both textured with a 100x60
 * checkerboard (10x10 squares of red / yellow and blue / white halves) that
 * gluBuild2DMipmaps scales to 128x64 and reduces to 1x1, sampled with
 * GL_LINEAR_MIPMAP_LINEAR (GL_LINEAR when magnified), GL_REPEAT, GL_MODULATE over white.
 * Far away the squares blend to the mean colours of the levels.
 */
#include <GL/glut.h>

#define IMAGE_W 100
#define IMAGE_H 60

static GLubyte image[IMAGE_H][IMAGE_W][3];
static GLuint texture;

static void make_image(void)
{
    int i, j;
    for (i = 0; i < IMAGE_H; i++) {
        for (j = 0; j < IMAGE_W; j++) {
            int odd = ((i / 10) + (j / 10)) % 2;
            if (j < IMAGE_W / 2) {
                image[i][j][0] = 255;
                image[i][j][1] = odd ? 220 : 30;
                image[i][j][2] = 30;
            } else {
                image[i][j][0] = odd ? 255 : 20;
                image[i][j][1] = odd ? 255 : 40;
                image[i][j][2] = 255;
            }
        }
    }
}

static void init(void)
{
    glClearColor(0.2, 0.25, 0.3, 1.0);
    glEnable(GL_DEPTH_TEST);
    make_image();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, IMAGE_W, IMAGE_H, GL_RGB, GL_UNSIGNED_BYTE, image);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1.0, 1.0, 1.0);

    /* The floor: y = -1, from z = -1.5 to z = -80, 8 repeats across, 40 along. */
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex3f(-4.0, -1.0, -1.5);
    glTexCoord2f(4.0, 0.0);
    glVertex3f(4.0, -1.0, -1.5);
    glTexCoord2f(4.0, 40.0);
    glVertex3f(4.0, -1.0, -80.0);
    glTexCoord2f(0.0, 40.0);
    glVertex3f(-4.0, -1.0, -80.0);
    glEnd();

    /* The wall: x = 2.5, tilted away, above the floor. */
    glBegin(GL_QUADS);
    glTexCoord2f(0.0, 0.0);
    glVertex3f(2.5, -0.9, -3.0);
    glTexCoord2f(12.0, 0.0);
    glVertex3f(2.5, -0.9, -40.0);
    glTexCoord2f(12.0, 2.0);
    glVertex3f(2.5, 1.6, -40.0);
    glTexCoord2f(0.0, 2.0);
    glVertex3f(2.5, 1.6, -3.0);
    glEnd();

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLdouble)w / (GLdouble)h, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("mipmaps_glu");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
