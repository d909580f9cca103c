/*
 * animated.c -- a turning cube with a moon going round it.
 *
 * A 20 ms timer that registers itself again turns the cube by 3 degrees per tick and asks
 * for a redisplay; the moon's place comes from the clock (GLUT_ELAPSED_TIME, 90 degrees a
 * second). So each frame is a function of the tick count and the time: with a real clock
 * the pictures vary from run to run, with softgl's headless clock they must not.
 */
#include <gl/glut.h>

static int ticks = 0;

void timer(int value)
{
    ticks++;
    glutPostRedisplay();
    glutTimerFunc(20, timer, value);
}

void display(void)
{
    GLfloat orange[] = {0.9f, 0.5f, 0.15f, 1.0f};
    GLfloat grey[] = {0.7f, 0.7f, 0.75f, 1.0f};
    float moon = 0.09f * glutGet(GLUT_ELAPSED_TIME);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);

    glPushMatrix();
    glRotatef(3.0f * ticks, 1.0f, 1.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, orange);
    glutSolidCube(1.4);
    glPopMatrix();

    glRotatef(moon, 0.0f, 1.0f, 0.2f);
    glTranslatef(2.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, grey);
    glutSolidSphere(0.3, 16, 12);

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (h > 0 ? h : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

void init(void)
{
    GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
    glClearColor(0.05f, 0.05f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
}

void main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(300, 300);
    glutCreateWindow("animated");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutTimerFunc(20, timer, 0);
    glutMainLoop();
}
