/* color_sum.c -- the color sum (GL 1.5 section 3.9): textured, lit spheres with
 * GL_LIGHT_MODEL_COLOR_CONTROL GL_SINGLE_COLOR (the specular highlight is modulated by
 * the dark texture) and GL_SEPARATE_SPECULAR_COLOR (the highlight is added after
 * texturing: white); then unlit textured quads with glSecondaryColor3f per vertex and
 * GL_COLOR_SUM on and off, and an untextured one. 480x240. */
#define GL_GLEXT_PROTOTYPES
#include <GL/glut.h>
#include <GL/glext.h>

static GLubyte checks[8][8][3];

static void init(void)
{
    int i, j;
    GLfloat light_pos[4] = {-1.0f, 1.0f, 2.0f, 0.0f};
    GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++) {
            int c = (i + j) & 1;
            checks[i][j][0] = c ? 160 : 40;
            checks[i][j][1] = c ? 60 : 30;
            checks[i][j][2] = c ? 40 : 120;
        }
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checks);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
}

static void quad(float x, float y)
{
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glSecondaryColor3f(0.0f, 0.0f, 0.0f); glTexCoord2f(0, 0); glVertex2f(x, y);
    glSecondaryColor3f(0.8f, 0.0f, 0.0f); glTexCoord2f(2, 0); glVertex2f(x + 100, y);
    glSecondaryColor3f(0.0f, 0.8f, 0.0f); glTexCoord2f(2, 2); glVertex2f(x + 100, y + 100);
    glSecondaryColor3f(0.0f, 0.0f, 0.8f); glTexCoord2f(0, 2); glVertex2f(x, y + 100);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glViewport(0, 120, 240, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.0, 2.0, -1.0, 1.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glTranslatef(-1.0f, 0.0f, 0.0f);
    glutSolidSphere(0.9, 32, 24);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glTranslatef(2.0f, 0.0f, 0.0f);
    glutSolidSphere(0.9, 32, 24);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_LIGHTING);

    glViewport(0, 0, 480, 240);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 480, 0, 240);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_COLOR_SUM);
    quad(10, 10);
    glDisable(GL_COLOR_SUM);
    quad(130, 10);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_COLOR_SUM);
    quad(250, 10);
    glDisable(GL_COLOR_SUM);
    glEnable(GL_TEXTURE_2D);
    glColor3f(0.5f, 0.5f, 0.5f);
    glEnable(GL_COLOR_SUM);
    quad(370, 10);
    glDisable(GL_COLOR_SUM);
    glDisable(GL_TEXTURE_2D);
    glFlush();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 240);
    glutCreateWindow("color_sum");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
