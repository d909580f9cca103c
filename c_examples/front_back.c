/* front_back.c -- the front and back buffers of a GLUT_DOUBLE window: glDrawBuffer
 * (GL_BACK, GL_FRONT, GL_FRONT_AND_BACK, GL_NONE) and glReadBuffer.
 *
 * CAPTURE_FRAME=2: tests/images.rs and scripts/mesa-reference/render.sh capture the
 * second swap (the first one is part of the test).
 *
 * display() draws the top half of its picture in two steps:
 *   1. into the back: a grey background and a red square (near), then glutSwapBuffers;
 *   2. into the front only: a scissored dark blue clear of the box on the right and a
 *      green square in it (near), then glFlush (what is drawn into the front shows at
 *      once); into no buffer (GL_NONE): a small square that writes only depth (nearest);
 *      into both buffers (GL_FRONT_AND_BACK): a yellow bar across the picture, behind the
 *      red and the green squares (one depth buffer for both) and holed by the depth-only
 *      square.
 * Then it reads, with glReadPixels, the box on the right from the front (blue, green,
 * yellow, the hole showing blue) and the box on the left from the back (red, yellow,
 * grey: what was drawn into the back before the swap is still there), and copies both, one
 * glRecti per pixel, into the bottom half of the back, which the second swap shows.
 *
 * Only what the program drew into the front since the swap is read from the front: what
 * a swap leaves there differs (GL: the front is the back as of the swap, as softgl does;
 * Mesa's llvmpipe under Xvfb reads its own copy of the front, not updated at swaps). What
 * a swap leaves in the back is undefined in GL; Mesa and softgl both keep it.
 */
#include <GL/glut.h>

#define W 320
#define H 240
#define BOX_W 120
#define BOX_H 100

static GLubyte front_box[BOX_W * BOX_H * 3];
static GLubyte back_box[BOX_W * BOX_H * 3];

void init(void)
{
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
}

/* An axis-aligned rectangle at depth z (larger is nearer) in window pixels. */
static void rect(int x0, int y0, int x1, int y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f((float)x0, (float)y0, z);
    glVertex3f((float)x1, (float)y0, z);
    glVertex3f((float)x1, (float)y1, z);
    glVertex3f((float)x0, (float)y1, z);
    glEnd();
}

/* Draws an image read with glReadPixels, one glRecti per pixel, its lower left at (x, y). */
static void copy_image(const GLubyte *image, int x, int y)
{
    int i, j;
    for (j = 0; j < BOX_H; j++) {
        for (i = 0; i < BOX_W; i++) {
            glColor3ubv(image + 3 * (j * BOX_W + i));
            glRecti(x + i, y + j, x + i + 1, y + j + 1);
        }
    }
}

void display(void)
{
    /* 1. The back buffer (the default draw buffer of a double-buffered window). */
    glDrawBuffer(GL_BACK);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.9f, 0.1f, 0.1f);
    rect(30, 140, 110, 220, 0.5f);
    glutSwapBuffers();

    /* 2. The front buffer: a scissored clear and a green square. */
    glDrawBuffer(GL_FRONT);
    glEnable(GL_SCISSOR_TEST);
    glScissor(180, 130, BOX_W, BOX_H);
    glClearColor(0.1f, 0.1f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glColor3f(0.1f, 0.8f, 0.2f);
    rect(200, 150, 250, 210, 0.25f);
    glFlush();

    /* No color buffer: only the depth of a small square (it holes the bar below). */
    glDrawBuffer(GL_NONE);
    glColor3f(1.0f, 1.0f, 1.0f);
    rect(265, 168, 285, 182, 0.75f);

    /* Both buffers, one depth test: a yellow bar behind the two squares. */
    glDrawBuffer(GL_FRONT_AND_BACK);
    glColor3f(0.95f, 0.85f, 0.1f);
    rect(60, 160, 295, 190, 0.0f);
    glFlush();

    /* Read the box on the right from the front, the box on the left from the back. */
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_FRONT);
    glReadPixels(180, 130, BOX_W, BOX_H, GL_RGB, GL_UNSIGNED_BYTE, front_box);
    glReadBuffer(GL_BACK);
    glReadPixels(10, 130, BOX_W, BOX_H, GL_RGB, GL_UNSIGNED_BYTE, back_box);

    /* Copy both into the bottom half of the back, and show it. */
    glDrawBuffer(GL_BACK);
    glDisable(GL_DEPTH_TEST);
    copy_image(back_box, 10, 15);
    copy_image(front_box, 180, 15);
    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(W, H);
    glutCreateWindow("front_back");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
