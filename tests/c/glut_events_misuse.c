/*
 * glut_events_misuse.c -- the window, menu, timer and loop calls of GLUT given bad
 * arguments (unknown ids, NULL strings and callbacks, huge and negative numbers, unknown
 * enums). Each must be ignored with a warning or clamped, never crash, and leave the
 * state as it was; the checks say what the state must be afterwards. Runs headless under
 * tests/bad_input.rs, with a SOFTGL_EVENTS script that exercises extreme steps.
 */
#include <GL/freeglut.h>
#include <limits.h>
#include "check.h"

static int win, menu, timers_fired;

static void menu_cb(int v) { (void)v; }
static void timer_cb(int v) { (void)v; timers_fired++; }

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void keyboard(unsigned char k, int x, int y)
{
    (void)x;
    (void)y;
    if (k != 'z')
        return;
    /* In a callback: the window is current, a menu is current. */
    CHECK_INT(glutGetWindow(), win);
    CHECK_INT(glutGetModifiers(), 0);
    /* The script's huge reshape was clamped to the largest window (16384). */
    CHECK(glutGet(GLUT_WINDOW_WIDTH) <= 16384);
    CHECK(glutGet(GLUT_WINDOW_HEIGHT) >= 1);
    exit(finish());
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(40, 30);
    win = glutCreateWindow(NULL); /* a NULL title is an empty one */
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);

    /* Unknown windows: ignored, the current window stays. */
    glutSetWindow(99);
    glutSetWindow(0);
    glutSetWindow(-5);
    CHECK_INT(glutGetWindow(), win);
    glutDestroyWindow(77);
    glutDestroyWindow(-1);
    glutPostWindowRedisplay(1234);
    CHECK_INT(glutGetWindow(), win);

    /* Bad sizes and positions. */
    glutReshapeWindow(-5, 0);
    glutReshapeWindow(0, 10);
    glutPositionWindow(INT_MIN, INT_MAX);
    glutWarpPointer(INT_MAX, INT_MIN);
    glutSetCursor(12345);
    glutSetWindowTitle(NULL);
    glutSetIconTitle(NULL);
    glutSetKeyRepeat(9);
    glutSetKeyRepeat(-1);
    CHECK_INT(glutDeviceGet(GLUT_DEVICE_KEY_REPEAT), GLUT_KEY_REPEAT_DEFAULT);
    glutIgnoreKeyRepeat(INT_MIN);

    /* Unknown enums. */
    CHECK_INT(glutGet(0xdead), -1);
    CHECK_INT(glutDeviceGet(0xdead), -1);
    glutSetOption(0xdead, 1);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, 7);
    CHECK_INT(glutGet(GLUT_ACTION_ON_WINDOW_CLOSE), GLUT_ACTION_EXIT);
    glutSetOption(GLUT_INIT_WINDOW_WIDTH, -3);
    CHECK_INT(glutGet(GLUT_INIT_WINDOW_WIDTH), 40);

    /* Menus: unknown ids, NULL labels, items out of range. */
    glutSetMenu(0);
    glutSetMenu(42);
    CHECK_INT(glutGetMenu(), 0);
    glutDestroyMenu(42);
    menu = glutCreateMenu(NULL); /* no callback: choosing does nothing */
    CHECK_INT(glutGetMenu(), menu);
    glutAddMenuEntry(NULL, 1);
    glutAddMenuEntry("ok", 2);
    glutAddSubMenu("missing", 99);
    glutAddSubMenu(NULL, menu); /* a menu as its own submenu: allowed, never opened here */
    CHECK_INT(glutGet(GLUT_MENU_NUM_ITEMS), 3);
    glutChangeToMenuEntry(0, "x", 1);
    glutChangeToMenuEntry(99, "x", 1);
    glutChangeToSubMenu(-1, "x", menu);
    glutChangeToSubMenu(1, "x", 1234);
    glutRemoveMenuItem(0);
    glutRemoveMenuItem(4);
    CHECK_INT(glutGet(GLUT_MENU_NUM_ITEMS), 3);
    glutAttachMenu(7);
    glutAttachMenu(-1);
    glutDetachMenu(99);
    glutAttachMenu(GLUT_MIDDLE_BUTTON);
    glutCreateMenu(menu_cb);
    glutDestroyMenu(menu); /* destroying a menu detaches it */
    CHECK(glutGetMenu() != menu);

    /* Timers: NULL callback ignored; the longest delay is fine. */
    glutTimerFunc(0, NULL, 0);
    glutTimerFunc(UINT_MAX, timer_cb, 1);
    glutTimerFunc(0, timer_cb, 2);

    /* Loop calls outside the loop. */
    glutLeaveMainLoop(); /* outside glutMainLoop: nothing to leave */
    glutMainLoop();
    return 1; /* not reached: the keyboard callback exits */
}
