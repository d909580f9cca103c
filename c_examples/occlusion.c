/* occlusion.c -- occlusion queries (GL 1.5 glBeginQuery(GL_SAMPLES_PASSED)), shown in
 * pixels. A 320x240 window, a unit is a pixel. Top: a near grey wall and five coloured
 * boxes behind it, partly or wholly hidden (depth test GL_LESS), one of them also cut by
 * the stencil test. Each box is drawn inside its own query, first as a colour-masked
 * "bounding box" pass (no colour or depth writes) and then for real. Bottom: one bar per
 * box, as long as its query's sample count / 40 pixels, and a thin bar per box for
 * GL_QUERY_RESULT_AVAILABLE (asked after the result); the counts are printed too.
 */
#include <GL/glut.h>
#include <stdio.h>

#ifndef GL_SAMPLES_PASSED
#define GL_SAMPLES_PASSED 0x8914
#endif

static const float boxes[5][4] = {
    { 20, 150, 70, 220 },   /* wholly behind the wall */
    { 80, 130, 150, 230 },  /* half behind */
    { 160, 200, 230, 235 }, /* above it: all visible */
    { 240, 140, 300, 220 }, /* partly; stencil cuts it too */
    { 30, 130, 300, 135 },  /* a thin strip below it */
};
static const float colors[5][3] = {
    { 0.9f, 0.2f, 0.2f }, { 0.2f, 0.9f, 0.2f }, { 0.2f, 0.4f, 1.0f },
    { 0.9f, 0.9f, 0.2f }, { 0.9f, 0.3f, 0.9f },
};

static void box(const float *b, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(b[0], b[1], z);
    glVertex3f(b[2], b[1], z);
    glVertex3f(b[2], b[3], z);
    glVertex3f(b[0], b[3], z);
    glEnd();
}

static void display(void)
{
    GLuint q[5];
    GLuint samples[5];
    GLint avail[5], bits = 0, current = -1;
    static const float wall[4] = { 10, 140, 200, 195 };
    int i;

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* The wall, near (z = 0.5), and a stencil hole over box 4's right part. */
    glColor3f(0.5f, 0.5f, 0.5f);
    box(wall, 0.5f);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glRectf(270, 100, 320, 240);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);

    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
    glGenQueries(5, q);
    for (i = 0; i < 5; i++) {
        /* Bounding-box pass: nothing written, samples counted. */
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_FALSE);
        glBeginQuery(GL_SAMPLES_PASSED, q[i]);
        if (i == 2)
            glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &current);
        box(boxes[i], 0.0f);
        glEndQuery(GL_SAMPLES_PASSED);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glColor3fv(colors[i]);
        box(boxes[i], 0.0f);
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    for (i = 0; i < 5; i++) {
        /* The result (waiting for it), then its availability: true from then on (asked
           first, it may still be false while the renderer works). */
        glGetQueryObjectuiv(q[i], GL_QUERY_RESULT, &samples[i]);
        glGetQueryObjectiv(q[i], GL_QUERY_RESULT_AVAILABLE, &avail[i]);
        printf("box %d: %u samples\n", i, samples[i]);
    }
    glDeleteQueries(5, q);

    /* The bars. */
    for (i = 0; i < 5; i++) {
        float y = 10 + i * 22;
        glColor3fv(colors[i]);
        glRectf(10, y, 10 + samples[i] / 40.0f, y + 14);
        glColor3f(1, 1, 1);
        if (avail[i])
            glRectf(4, y, 7, y + 14);
    }
    /* Checks drawn as squares: 64 counter bits, the current query inside its pair. */
    glColor3f(bits == 64 ? 0.2f : 1.0f, bits == 64 ? 1.0f : 0.2f, 0.2f);
    glRectf(296, 10, 310, 24);
    glColor3f(current == (GLint)q[2] ? 0.2f : 1.0f, current == (GLint)q[2] ? 1.0f : 0.2f, 0.2f);
    glRectf(296, 30, 310, 44);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(320, 240);
    glutCreateWindow("occlusion");
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
