/* tex_cube_3d.c -- GL 1.2 3D textures, GL 1.3 cube maps, GL 1.4 depth textures. 600x200:
 *  1. a cube map (six faces of distinct colors with a dark grid) on a sphere with
 *     GL_REFLECTION_MAP, and a smaller one with GL_NORMAL_MAP;
 *  2. a 4x4x4 3D texture (colors by position) sampled on three slanted quads at different
 *     r, GL_LINEAR and GL_NEAREST;
 *  3. a depth texture (a ramp) with GL_COMPARE_R_TO_TEXTURE: GL_LEQUAL and GL_GREATER,
 *     GL_DEPTH_TEXTURE_MODE GL_LUMINANCE / GL_INTENSITY / GL_ALPHA (blended), r from 0 to 1
 *     across each quad. */
#include <GL/glut.h>

static GLuint tex[3];
static GLubyte face[6][8][8][3];
static GLubyte vol[4][4][4][3];
static GLfloat ramp[8][8];

static void init(void)
{
    static const GLubyte colors[6][3] = {{255, 60, 60}, {60, 255, 60}, {60, 60, 255},
                                         {255, 255, 60}, {255, 60, 255}, {60, 255, 255}};
    int f, i, j, k;
    glClearColor(0.15f, 0.15f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    for (f = 0; f < 6; f++) {
        for (i = 0; i < 8; i++)
            for (j = 0; j < 8; j++)
                for (k = 0; k < 3; k++)
                    face[f][i][j][k] = (i == 0 || j == 0) ? colors[f][k] / 3 : colors[f][k];
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 8, 8, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, face[f]);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            for (k = 0; k < 4; k++) {
                vol[i][j][k][0] = 80 * k;
                vol[i][j][k][1] = 80 * j;
                vol[i][j][k][2] = 80 * i;
            }
    glBindTexture(GL_TEXTURE_3D, tex[1]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 4, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, vol);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++)
            ramp[i][j] = (i * 8 + j) / 63.0f;
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                 ramp);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

static void slice(float x, float r0, float r1)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r0); glVertex2f(x, 20);
    glTexCoord3f(1, 0, r0); glVertex2f(x + 50, 20);
    glTexCoord3f(1, 1, r1); glVertex2f(x + 50, 180);
    glTexCoord3f(0, 1, r1); glVertex2f(x, 180);
    glEnd();
}

static void depth_quad(float x, float y)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0); glVertex2f(x, y);
    glTexCoord3f(1, 0, 1); glVertex2f(x + 60, y);
    glTexCoord3f(1, 1, 1); glVertex2f(x + 60, y + 60);
    glTexCoord3f(0, 1, 0); glVertex2f(x, y + 60);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glViewport(0, 0, 200, 200);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.5, 1.5, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_CUBE_MAP);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glPushMatrix();
    glTranslatef(-0.3f, 0.3f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glutSolidSphere(1.0, 32, 24);
    glPopMatrix();
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTranslatef(0.9f, -0.9f, 2.0f);
    glutSolidSphere(0.5, 24, 16);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_CUBE_MAP);

    glViewport(0, 0, 600, 200);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 600, 0, 200);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_3D, tex[1]);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    slice(210, 0.0f, 1.0f);
    slice(270, 0.5f, 0.5f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    slice(330, 1.0f, 0.1f);
    glDisable(GL_TEXTURE_3D);

    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    depth_quad(400, 120);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
    depth_quad(470, 120);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    depth_quad(540, 120);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    depth_quad(400, 40);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1.0f, 0.5f, 0.0f);
    depth_quad(470, 40);
    glDisable(GL_BLEND);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(600, 200);
    glutCreateWindow("tex_cube_3d");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
