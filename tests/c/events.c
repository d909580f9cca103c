/* Logs every GLUT callback to stdout, one line each, so tests/events.rs can check what a
 * SOFTGL_EVENTS script delivers. argv[1] picks a variant:
 *   basic      all input callbacks, a menu with a submenu on the right button, timers
 *   wheel      as basic, plus glutMouseWheelFunc (the wheel is no longer buttons 3/4)
 *   returns    GLUT_ACTION_GLUTMAINLOOP_RETURNS: quit returns from glutMainLoop
 *   continue   GLUT_ACTION_CONTINUE_EXECUTION with two windows
 *   leave      'q' calls glutLeaveMainLoop (with GLUT_ACTION_GLUTMAINLOOP_RETURNS)
 *   loopevent  a program-owned loop of glutMainLoopEvent
 *   animate    a 20 ms timer animation; prints GLUT_ELAPSED_TIME at each display
 *   reinit     glutExit, then glutInit and a window named "again" (the window system stays)
 *   manage     window management from keys: h/u hide/show (visibility callback), f/g full
 *              screen on/off, p position + reshape, w warp the pointer, t title, k cursor,
 *              o glutGetModifiers outside an input callback (from the idle-less display)
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *variant = "basic";
static int win1, win2;
static int frame = 0;
static float shade = 0.0f;

static void out(const char *fmt, int a, int b, int c, int d)
{
    printf(fmt, a, b, c, d);
    printf("\n");
    fflush(stdout);
}

static void display(void)
{
    static int shown[8];
    int w = glutGetWindow();
    out("display w%d %d", w, glutGet(GLUT_ELAPSED_TIME), 0, 0);
    if (strcmp(variant, "continue") == 0 && w < 8 && !shown[w]) {
        /* Each window has its own GL state: window 2 set a line width of 3 at creation. */
        GLfloat width;
        glGetFloatv(GL_LINE_WIDTH, &width);
        out("state w%d line width %d", w, (int)width, 0, 0);
        shown[w] = 1;
    }
    glClearColor(shade, 0.5f, 1.0f - shade, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    frame++;
}

static void reshape(int w, int h)
{
    out("reshape w%d %d %d", glutGetWindow(), w, h, 0);
    glViewport(0, 0, w, h);
}

static void keyboard(unsigned char k, int x, int y)
{
    out("key %d %d %d mods=%d", k, x, y, glutGetModifiers());
    if (k == 'c') {
        shade = 1.0f;
        glutPostRedisplay();
        glutPostRedisplay(); /* coalesced: one display */
    }
    if (k == 'q')
        glutLeaveMainLoop();
    if (strcmp(variant, "manage") == 0) {
        switch (k) {
        case 'h': glutHideWindow(); break;
        case 'u': glutShowWindow(); break;
        case 'f': glutFullScreen(); break;
        case 'g': glutLeaveFullScreen(); break;
        case 'p':
            glutPositionWindow(30, 40);
            glutReshapeWindow(100, 50);
            break;
        case 'w': glutWarpPointer(11, 13); break;
        case 't': glutSetWindowTitle("renamed"); break;
        case 'k': glutSetCursor(GLUT_CURSOR_CROSSHAIR); break;
        }
        out("geometry %d %d %d %d", glutGet(GLUT_WINDOW_X), glutGet(GLUT_WINDOW_Y),
            glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
        out("fullscreen %d cursor %d", glutGet(GLUT_FULL_SCREEN), glutGet(GLUT_WINDOW_CURSOR), 0, 0);
    }
    if (k == 'd' && win2) {
        glutDestroyWindow(win2);
        win2 = 0;
    }
}

static void keyboard_up(unsigned char k, int x, int y)
{
    out("keyup %d %d %d mods=%d", k, x, y, glutGetModifiers());
}

static void special(int k, int x, int y)
{
    out("special %d %d %d mods=%d", k, x, y, glutGetModifiers());
}

static void special_up(int k, int x, int y)
{
    out("specialup %d %d %d mods=%d", k, x, y, glutGetModifiers());
}

static void mouse(int b, int s, int x, int y)
{
    printf("mouse %d %d %d %d mods=%d\n", b, s, x, y, glutGetModifiers());
    fflush(stdout);
}

static void wheel(int w, int d, int x, int y)
{
    printf("wheel %d %d %d %d mods=%d\n", w, d, x, y, glutGetModifiers());
    fflush(stdout);
}

static void motion(int x, int y) { out("motion %d %d", x, y, 0, 0); }
static void passive(int x, int y) { out("passive %d %d", x, y, 0, 0); }
static void status(int s) { out("status w%d %d", glutGetWindow(), s, 0, 0); }
static void menu_status(int s, int x, int y) { out("menustatus %d %d %d", s, x, y, 0); }
static void close_cb(void) { out("close w%d", glutGetWindow(), 0, 0, 0); }
static void entry(int state) { out("entry w%d %d", glutGetWindow(), state, 0, 0); }

static void menu_cb(int v)
{
    out("menu %d %d w%d", glutGetMenu(), v, glutGetWindow(), 0);
}

static void timer(int v)
{
    out("timer %d %d", v, glutGet(GLUT_ELAPSED_TIME), 0, 0);
    if (strcmp(variant, "animate") == 0) {
        shade += 0.05f;
        if (shade > 1.0f)
            shade = 0.0f;
        glutPostRedisplay();
        glutTimerFunc(20, timer, v + 1);
    }
}

static void visibility(int v) { out("visibility w%d %d", glutGetWindow(), v, 0, 0); }

static void idle(void) { out("idle %d", glutGet(GLUT_ELAPSED_TIME), 0, 0, 0); }

static void callbacks(void)
{
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboard_up);
    glutSpecialFunc(special);
    glutSpecialUpFunc(special_up);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutWindowStatusFunc(status);
    glutCloseFunc(close_cb);
    glutEntryFunc(entry); /* only real windows report the pointer entering */
}

int main(int argc, char **argv)
{
    int sub, top;
    glutInit(&argc, argv);
    if (argc > 1)
        variant = argv[1];
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 48);
    win1 = glutCreateWindow("events");
    callbacks();
    if (strcmp(variant, "wheel") == 0)
        glutMouseWheelFunc(wheel);
    glutMenuStatusFunc(menu_status);
    sub = glutCreateMenu(menu_cb);
    glutAddMenuEntry("Cube", 21);
    glutAddMenuEntry("Sphere", 22);
    top = glutCreateMenu(menu_cb);
    glutAddMenuEntry("Red", 11);
    glutAddSubMenu("Shapes", sub);
    glutAddMenuEntry("Blue", 13);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    out("menus %d %d items=%d", sub, top, glutGet(GLUT_MENU_NUM_ITEMS), 0);

    if (strcmp(variant, "basic") == 0 || strcmp(variant, "wheel") == 0) {
        glutTimerFunc(100, timer, 1);
        glutTimerFunc(50, timer, 2);
        glutTimerFunc(100, timer, 3);
        glutIdleFunc(idle);
    }
    if (strcmp(variant, "returns") == 0 || strcmp(variant, "leave") == 0)
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    if (strcmp(variant, "continue") == 0) {
        glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_CONTINUE_EXECUTION);
        glutInitWindowSize(32, 16);
        win2 = glutCreateWindow("second");
        callbacks();
        glLineWidth(3.0f);
        glutSetWindow(win1);
    }
    if (strcmp(variant, "animate") == 0)
        glutTimerFunc(20, timer, 1);
    if (strcmp(variant, "manage") == 0) {
        glutVisibilityFunc(visibility);
        glutWindowStatusFunc(NULL);
        out("outside %d", glutGetModifiers(), 0, 0, 0);
    }
    if (strcmp(variant, "reinit") == 0) {
        glutExit();
        glutInit(&argc, argv);
        glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
        glutInitWindowSize(50, 40);
        win1 = glutCreateWindow("again");
        glutDisplayFunc(display);
        out("reinit w%d", win1, 0, 0, 0);
    }
    if (strcmp(variant, "loopevent") == 0) {
        int i;
        for (i = 0; i < 3; i++) {
            out("round %d", i, 0, 0, 0);
            glutMainLoopEvent();
        }
        out("own loop done", 0, 0, 0, 0);
        return 0;
    }
    glutMainLoop();
    out("after main loop", 0, 0, 0, 0);
    return 0;
}
