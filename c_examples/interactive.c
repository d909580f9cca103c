/*
 * interactive.c -- a lit shape you can turn, zoom and restyle with the mouse, the keyboard
 * and a pop-up menu. Every input changes the picture; nothing depends on the clock.
 *
 *   left drag           turn the shape like a trackball: each movement turns it about the
 *                       screen axis across the movement, half a degree per pixel
 *   ctrl + left click   put a yellow marker where you clicked
 *   middle click        show / hide the axes
 *   mouse wheel         zoom in / out
 *   pointer movement    the white light comes from where the pointer is
 *   arrow keys          turn by 15 degrees
 *   Page Up / Down      zoom in / out by a big step
 *   F1                  solid / wireframe
 *   + -                 zoom in / out
 *   l                   second (blue) light on / off
 *   s                   smooth / flat shading
 *   b   B (shift+b)     next / previous background colour
 *   r                   reset the view (turns and zoom)
 *   right button        menu: colour, shape submenu, quit
 *   q, Esc              quit
 */
#include <gl/glut.h>
#include <math.h>
#include <stdlib.h>

#define SPHERE 1
#define CUBE 2
#define TORUS 3
#define CONE 4

static int width = 400, height = 400;
static float turnX = 20.0f, turnY = -30.0f; /* degrees, from the arrow keys */
static GLfloat dragged[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; /* drag turns */
static float distance = 6.0f;
static float lightX = 0.6f, lightY = 0.6f; /* light 0 direction, from the pointer */
static int light1 = 0, smooth = 1, wire = 0, axes = 0;
static int shape = SPHERE;
static int colour = 0;
static int background = 0;
static int dragging = 0, lastX, lastY;
static int marker = 0, markerX, markerY;

static const GLfloat colours[4][4] = {
    {0.8f, 0.15f, 0.1f, 1.0f},  /* red */
    {0.2f, 0.7f, 0.25f, 1.0f},  /* green */
    {0.2f, 0.3f, 0.85f, 1.0f},  /* blue */
    {0.85f, 0.65f, 0.2f, 1.0f}, /* gold */
};
#define BACKGROUNDS 4
static const GLfloat backgrounds[BACKGROUNDS][3] = {
    {0.1f, 0.1f, 0.2f}, {0.25f, 0.25f, 0.25f}, {0.05f, 0.2f, 0.1f}, {0.35f, 0.3f, 0.4f},
};

static void drawShape(void)
{
    switch (shape) {
    case SPHERE: if (wire) glutWireSphere(1.3, 16, 12); else glutSolidSphere(1.3, 16, 12); break;
    case CUBE: if (wire) glutWireCube(1.8); else glutSolidCube(1.8); break;
    case TORUS: if (wire) glutWireTorus(0.4, 1.0, 12, 24); else glutSolidTorus(0.4, 1.0, 12, 24); break;
    case CONE:
        glTranslatef(0.0f, 0.0f, -1.0f);
        if (wire) glutWireCone(1.0, 2.0, 16, 6); else glutSolidCone(1.0, 2.0, 16, 6);
        break;
    }
}

static void drawAxes(void)
{
    glDisable(GL_LIGHTING);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.3f, 0.3f); glVertex3f(0.0f, 0.0f, 0.0f); glVertex3f(2.2f, 0.0f, 0.0f);
    glColor3f(0.3f, 1.0f, 0.3f); glVertex3f(0.0f, 0.0f, 0.0f); glVertex3f(0.0f, 2.2f, 0.0f);
    glColor3f(0.4f, 0.6f, 1.0f); glVertex3f(0.0f, 0.0f, 0.0f); glVertex3f(0.0f, 0.0f, 2.2f);
    glEnd();
    glEnable(GL_LIGHTING);
}

/* A 21x21 pixel square centred on the pixel that was clicked, in window coordinates. */
static void drawMarker(void)
{
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0.0, width, height, 0.0, -1.0, 1.0); /* y down, as GLUT reports the pointer */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1.0f, 0.9f, 0.1f);
    glRecti(markerX - 10, markerY - 10, markerX + 11, markerY + 11);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
}

void display(void)
{
    GLfloat light0[] = {2.0f * lightX, 2.0f * lightY, 1.5f, 0.0f};
    GLfloat light1Position[] = {-2.0f, -1.0f, 1.0f, 0.0f};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};

    glClearColor(backgrounds[background][0], backgrounds[background][1],
                 backgrounds[background][2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(smooth ? GL_SMOOTH : GL_FLAT);

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light0); /* in eye coordinates: it does not turn */
    glLightfv(GL_LIGHT1, GL_POSITION, light1Position);
    if (light1) glEnable(GL_LIGHT1); else glDisable(GL_LIGHT1);

    glTranslatef(0.0f, 0.0f, -distance);
    glMultMatrixf(dragged);
    glRotatef(turnX, 1.0f, 0.0f, 0.0f);
    glRotatef(turnY, 0.0f, 1.0f, 0.0f);
    if (axes) drawAxes();

    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colours[colour]);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    drawShape();

    if (marker) drawMarker();
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    width = w;
    height = h > 0 ? h : 1;
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / height, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
}

static void zoom(float step)
{
    distance -= step;
    if (distance < 2.5f) distance = 2.5f;
    if (distance > 15.0f) distance = 15.0f;
}

void keyboard(unsigned char key, int x, int y)
{
    int i;
    switch (key) {
    case '+': zoom(0.5f); break;
    case '-': zoom(-0.5f); break;
    case 'l': light1 = !light1; break;
    case 's': smooth = !smooth; break;
    case 'b':
    case 'B': /* shift+b gives 'B'; glutGetModifiers says shift was down */
        if (glutGetModifiers() & GLUT_ACTIVE_SHIFT)
            background = (background + BACKGROUNDS - 1) % BACKGROUNDS;
        else
            background = (background + 1) % BACKGROUNDS;
        break;
    case 'r': /* back to the start: no drag turns, the first turn and zoom */
        for (i = 0; i < 16; i++) dragged[i] = (i % 5 == 0); /* identity */
        turnX = 20.0f; turnY = -30.0f; distance = 6.0f;
        break;
    case 'q':
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

void special(int key, int x, int y)
{
    switch (key) {
    case GLUT_KEY_LEFT: turnY -= 15.0f; break;
    case GLUT_KEY_RIGHT: turnY += 15.0f; break;
    case GLUT_KEY_UP: turnX -= 15.0f; break;
    case GLUT_KEY_DOWN: turnX += 15.0f; break;
    case GLUT_KEY_PAGE_UP: zoom(1.5f); break;
    case GLUT_KEY_PAGE_DOWN: zoom(-1.5f); break;
    case GLUT_KEY_F1: wire = !wire; break;
    default: return; /* e.g. the shift and ctrl keys themselves */
    }
    glutPostRedisplay();
}

void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        if (glutGetModifiers() & GLUT_ACTIVE_CTRL) {
            marker = 1;
            markerX = x;
            markerY = y;
        } else {
            dragging = 1;
            lastX = x;
            lastY = y;
        }
    } else if (button == GLUT_LEFT_BUTTON && state == GLUT_UP) {
        dragging = 0;
    } else if (button == GLUT_MIDDLE_BUTTON && state == GLUT_DOWN) {
        axes = !axes;
    } else if (button == 3 && state == GLUT_DOWN) { /* wheel up */
        zoom(0.5f);
    } else if (button == 4 && state == GLUT_DOWN) { /* wheel down */
        zoom(-0.5f);
    } else {
        return;
    }
    glutPostRedisplay();
}

void motion(int x, int y)
{
    int dx = x - lastX, dy = y - lastY;
    if (!dragging || (dx == 0 && dy == 0)) return;
    /* dragged = rotation about (dy, dx, 0) x dragged: the newest turn is about screen axes */
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glRotatef(0.5f * (float)sqrt((double)(dx * dx + dy * dy)), (float)dy, (float)dx, 0.0f);
    glMultMatrixf(dragged);
    glGetFloatv(GL_MODELVIEW_MATRIX, dragged);
    glPopMatrix();
    lastX = x;
    lastY = y;
    glutPostRedisplay();
}

void passiveMotion(int x, int y)
{
    lightX = (x - 0.5f * width) / (0.5f * width);
    lightY = (0.5f * height - y) / (0.5f * height);
    glutPostRedisplay();
}

void colourMenu(int value)
{
    if (value == 99) exit(0);
    colour = value;
    glutPostRedisplay();
}

void shapeMenu(int value)
{
    shape = value;
    glutPostRedisplay();
}

void init(void)
{
    GLfloat blue[] = {0.3f, 0.4f, 1.0f, 1.0f};
    GLfloat ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
    int shapes;

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, blue);
    glLightfv(GL_LIGHT1, GL_SPECULAR, blue);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);

    shapes = glutCreateMenu(shapeMenu);
    glutAddMenuEntry("Sphere", SPHERE);
    glutAddMenuEntry("Cube", CUBE);
    glutAddMenuEntry("Torus", TORUS);
    glutAddMenuEntry("Cone", CONE);
    glutCreateMenu(colourMenu);
    glutAddMenuEntry("Red", 0);
    glutAddMenuEntry("Green", 1);
    glutAddMenuEntry("Blue", 2);
    glutAddMenuEntry("Gold", 3);
    glutAddSubMenu("Shape", shapes);
    glutAddMenuEntry("Quit", 99);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
}

void main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 400);
    glutCreateWindow("interactive");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passiveMotion);
    glutMainLoop();
}
