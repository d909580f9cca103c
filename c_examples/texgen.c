/* texgen.c -- texture coordinate generation, after the Red Book's texgen.c: a 1D stripe
 * texture on lit spheres (glutSolidSphere) with GL_OBJECT_LINEAR (stripes fixed to the
 * object) and GL_EYE_LINEAR (stripes fixed to the eye, the object rotated), and a 2D
 * "environment" texture on a sphere with GL_SPHERE_MAP; a fourth sphere uses
 * GL_OBJECT_LINEAR for s and t with the texture matrix scaling and rotating the
 * coordinates. 560x200, four viewports, GL_MODULATE over white lit material. */
#include <GL/glut.h>

#define STRIPE 32
static GLubyte stripe[STRIPE][4];
static GLubyte env[16][16][3];
static GLuint tex[2];

static void init(void)
{
    int i, j;
    GLfloat light_pos[4] = {1.0f, 1.0f, 2.0f, 0.0f};
    GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    for (i = 0; i < STRIPE; i++) {
        stripe[i][0] = (i <= 4) ? 255 : 0;
        stripe[i][1] = (i > 4) ? 255 : 0;
        stripe[i][2] = 0;
        stripe[i][3] = 255;
    }
    for (i = 0; i < 16; i++)
        for (j = 0; j < 16; j++) {
            env[i][j][0] = 16 * i;
            env[i][j][1] = ((i / 4 + j / 4) & 1) ? 255 : 60;
            env[i][j][2] = 16 * j;
        }
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, STRIPE, 0, GL_RGBA, GL_UNSIGNED_BYTE, stripe);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, env);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void panel(int i)
{
    glViewport(i * 140, 0, 140, 200);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.7, 1.7, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void display(void)
{
    GLfloat plane_s[4] = {1.5f, 1.5f, 1.5f, 0.0f};
    GLfloat plane_t[4] = {0.0f, 2.0f, 0.5f, 0.25f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glEnable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_1D, tex[0]);
    glEnable(GL_TEXTURE_GEN_S);
    panel(0);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(1.0, 32, 24);

    panel(1);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, plane_s); /* with the identity modelview */
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(1.0, 32, 24);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_1D);

    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    panel(2);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glRotatef(20.0f, 1.0f, 1.0f, 0.0f);
    glutSolidSphere(1.0, 32, 24);

    panel(3);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, plane_t);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.5f, 0.5f, 1.0f);
    glMatrixMode(GL_MODELVIEW);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glutSolidSphere(1.0, 32, 24);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(560, 200);
    glutCreateWindow("texgen");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
