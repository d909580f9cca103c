/*
 * front_window.c -- what a double-buffered window's program draws into the front buffer
 * shows at once (at glFlush), without a swap. tests/glut_window.rs runs it in a real window:
 *
 *   display: the back cleared red, swapped (the window shows red);
 *   a timer 100 ms later: into the front, the left half cleared green, glFlush (the window
 *     shows green | red); then into the back, blue, glFlush (the window does not change);
 *   key 's': the back cleared cyan, swapped (cyan; the context gives up its front copy);
 *   key 'f': the back cleared yellow (not shown), then the front selected: it is the frame
 *     the window shows (cyan), not the back (yellow); a white 10x10 corner drawn into it
 *     and glFlush: cyan with a white corner.
 */
#include <GL/glut.h>

static void clear_to(float r, float g, float b)
{
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void display(void)
{
    glDrawBuffer(GL_BACK);
    clear_to(1.0f, 0.0f, 0.0f);
    glutSwapBuffers();
}

static void timer(int value)
{
    (void)value;
    glDrawBuffer(GL_FRONT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 30, 40);
    clear_to(0.0f, 1.0f, 0.0f);
    glDisable(GL_SCISSOR_TEST);
    glFlush();
    glDrawBuffer(GL_BACK);
    clear_to(0.0f, 0.0f, 1.0f);
    glFlush();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 's') {
        glDrawBuffer(GL_BACK);
        clear_to(0.0f, 1.0f, 1.0f);
        glutSwapBuffers();
    } else if (key == 'f') {
        glDrawBuffer(GL_BACK);
        clear_to(1.0f, 1.0f, 0.0f);
        glDrawBuffer(GL_FRONT);
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 30, 10, 10);
        clear_to(1.0f, 1.0f, 1.0f);
        glDisable(GL_SCISSOR_TEST);
        glFlush();
        glDrawBuffer(GL_BACK);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(60, 40);
    glutCreateWindow("front_window");
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutTimerFunc(100, timer, 0);
    glutMainLoop();
    return 0;
}
