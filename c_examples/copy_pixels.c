/* copy_pixels.c -- glCopyPixels of the color and depth buffers: zoomed, flipped, with a
 * pixel transfer scale, overlapping its own source, and partly off the window.
 *
 * glOrtho(0, w, 0, h), so raster positions are window coordinates. A 256x200 window:
 *   - a source picture in the bottom left (smooth triangles, a white frame, a checker);
 *   - copies of it at zoom 1, 2, (-1, 1) and (1, -1), and with GL_RED_SCALE 0.3;
 *   - a strip copied onto itself shifted by (6, 3): the source is read before anything
 *     is written, so the copy shows the strip as it was;
 *   - a copy whose source is partly off the window (only the part inside is copied);
 *   - GL_DEPTH: a depth ramp drawn with color masked, copied elsewhere (the copied
 *     fragments take the raster color, lilac); a polygon at z = 0 drawn over both with the
 *     depth test shows the same triangle twice. */
#include <GL/glut.h>

static void source(void)
{
    int i, j;
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2i(4, 4);
    glColor3f(0, 1, 0); glVertex2i(36, 4);
    glColor3f(0, 0, 1); glVertex2i(4, 36);
    glColor3f(1, 1, 0); glVertex2i(36, 4);
    glColor3f(0, 1, 1); glVertex2i(36, 36);
    glColor3f(1, 0, 1); glVertex2i(4, 36);
    glEnd();
    glColor3f(1, 1, 1);
    glRecti(2, 2, 40, 4);
    glRecti(2, 36, 40, 38);
    glRecti(2, 4, 4, 36);
    glRecti(36, 4, 40, 36);
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            if ((i + j) % 2) {
                glColor3f(0.2f * i, 0.2f * j, 1.0f);
                glRecti(12 + 4 * i, 12 + 4 * j, 16 + 4 * i, 16 + 4 * j);
            }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    source();

    glRasterPos2i(50, 2);
    glCopyPixels(2, 2, 38, 36, GL_COLOR);
    glPixelZoom(2.0, 2.0);
    glRasterPos2i(100, 2);
    glCopyPixels(2, 2, 38, 36, GL_COLOR);
    glPixelZoom(-1.0, 1.0);
    glRasterPos2i(226, 2);
    glCopyPixels(2, 2, 38, 36, GL_COLOR);
    glPixelZoom(1.0, -1.0);
    glRasterPos2i(180, 80);
    glCopyPixels(2, 2, 38, 36, GL_COLOR);
    glPixelZoom(1.0, 1.0);

    glPixelTransferf(GL_RED_SCALE, 0.3);
    glRasterPos2i(2, 46);
    glCopyPixels(2, 2, 38, 36, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1.0);

    /* Overlap: a copy of the first copy onto itself, 6 right and 3 up. */
    glRasterPos2i(56, 5);
    glCopyPixels(50, 2, 38, 36, GL_COLOR);

    /* Partly off the window: the source starts 20 pixels left of it. */
    glRasterPos2i(60, 46);
    glCopyPixels(-20, 2, 40, 36, GL_COLOR);

    /* Depth: a ramp written with color masked, copied; then a polygon at z = 0. */
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex3f(10, 100, -1.0f);
    glVertex3f(70, 100, 1.0f);
    glVertex3f(10, 160, 1.0f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glRasterPos2i(90, 100);
    glCopyPixels(10, 100, 60, 60, GL_DEPTH);
    glColor3f(0.9f, 0.6f, 0.2f);
    glRecti(5, 95, 155, 165);
    glDisable(GL_DEPTH_TEST);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, w, 0.0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 200);
    glutCreateWindow("copy_pixels");
    glClearColor(0.1, 0.1, 0.15, 0.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
