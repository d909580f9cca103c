/* tex_smooth.c -- textured antialiased lines and polygons: GL_LINE_SMOOTH and
 * GL_POLYGON_SMOOTH primitives are textured like the aliased ones (perspective-correct
 * coordinates, the same level of detail), the coverage multiplying the textured alpha
 * (GL 1.5 sections 3.4.2, 3.5.6, 3.11). A 320x240 window with destination alpha
 * (GLUT_ALPHA), glOrtho so a unit is a pixel:
 *   - top: smooth lines of widths 1, 2 and 3, horizontal and vertical through pixel
 *     centers, GL_MODULATE with a smooth 8x8 texture (GL_LINEAR), some with a texture q
 *     going from 1 to 4 along the line (s / q per fragment: the texture is compressed
 *     towards the far end), with glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA), as
 *     the Red Book's aargb.c;
 *   - bottom: smooth polygons the Red Book's antipoly.c way (glBlendFunc(
 *     GL_SRC_ALPHA_SATURATE, GL_ONE), front to back over black with alpha 0): a quad in
 *     perspective with a trilinear mipmapped checker (its levels tinted apart, so the
 *     level of detail shows), a GL_QUAD_STRIP under GL_REPLACE, a GL_DECAL quad with a
 *     coloured vertex gradient, and a textured glRect (constant coordinates).
 *
 * Where Mesa's llvmpipe (the reference picture) is not the spec:
 *   - its smooth polygons have no coverage (the pixels whose centers are inside, alpha
 *     unchanged), so only polygons whose edges are on pixel edges are drawn: the spec's
 *     coverage there is 1 too, and along the diagonal each quad is split on, the spec's
 *     two partial coverages add up to 1 under GL_SRC_ALPHA_SATURATE, as Mesa's single
 *     fragment does (softgl's coverage of cut edges is checked by the unit tests in
 *     src/context/smooth_tex_tests.rs and src/raster/smooth.rs);
 *   - its smooth line coverage is a ramp of the distance, equal to the spec's area for
 *     horizontal and vertical lines through pixel centers, so the lines are those; and
 *     when w differs at the ends (a line in perspective) its coverage is wrong (down to
 *     a quarter of the alpha at the near end of a line from w 1 to 4), so the lines here
 *     have w 1 and take their projective texturing from q; src/context/smooth_tex_tests.rs
 *     checks smooth lines in perspective. */
#include <GL/glut.h>

static GLubyte smooth_tex[8 * 8 * 4];
static GLuint line_tex, checker_tex;

/* A segment from (x0, y0) to (x1, y1) with texture coordinates (s, t, 0, q) at each end
 * (s and t times q: with q going from q0 to q1, the texture is compressed towards the end
 * of larger q, as in perspective). */
static void line_q(float x0, float y0, float s0, float q0, float x1, float y1, float s1,
                   float q1, float t)
{
    glBegin(GL_LINES);
    glTexCoord4f(s0 * q0, t * q0, 0.0f, q0);
    glVertex2f(x0, y0);
    glTexCoord4f(s1 * q1, t * q1, 0.0f, q1);
    glVertex2f(x1, y1);
    glEnd();
}

static void display(void)
{
    static const float widths[3] = {1.0f, 2.0f, 3.0f};
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_BLEND);

    /* Lines. */
    glBindTexture(GL_TEXTURE_2D, line_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    for (i = 0; i < 3; i++) {
        glLineWidth(widths[i]);
        /* q 1 at both ends, then q from 1 to 4. */
        glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
        line_q(10.0f, 225.5f - i * 12, 0.0f, 1.0f, 150.0f, 225.5f - i * 12, 2.0f, 1.0f,
               0.2f + 0.3f * i);
        line_q(10.0f, 187.5f - i * 12, 0.0f, 1.0f, 150.0f, 187.5f - i * 12, 2.0f, 4.0f,
               0.2f + 0.3f * i);
        /* Vertical, tinted. */
        glColor4f(1.0f, 0.8f, 0.6f, 1.0f);
        line_q(170.5f + i * 14, 130.0f, 0.0f, 1.0f, 170.5f + i * 14, 230.0f, 1.5f, 3.0f,
               0.7f);
        line_q(220.5f + i * 14, 230.0f, 0.25f, 1.0f, 220.5f + i * 14, 130.0f, 1.0f, 1.0f,
               0.4f);
    }
    /* A width-1 pair crossing at right angles. */
    glLineWidth(1.0f);
    glColor4f(0.6f, 1.0f, 0.6f, 1.0f);
    line_q(270.0f, 180.5f, 0.0f, 1.0f, 310.0f, 180.5f, 1.0f, 2.0f, 0.9f);
    line_q(290.5f, 140.0f, 0.0f, 2.0f, 290.5f, 220.0f, 1.0f, 1.0f, 0.1f);
    glDisable(GL_LINE_SMOOTH);

    /* Polygons, front to back. */
    glEnable(GL_POLYGON_SMOOTH);
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
    glBindTexture(GL_TEXTURE_2D, checker_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    /* A quad in perspective: w 1 on the left, 5 on the right. */
    glBegin(GL_QUADS);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
    glVertex4f(10.0f, 10.0f, 0.0f, 1.0f);
    glTexCoord4f(8.0f, 0.0f, 0.0f, 1.0f);
    glVertex4f(130.0f * 5, 10.0f * 5, 0.0f, 5.0f);
    glTexCoord4f(8.0f, 2.0f, 0.0f, 1.0f);
    glVertex4f(130.0f * 5, 110.0f * 5, 0.0f, 5.0f);
    glTexCoord4f(0.0f, 2.0f, 0.0f, 1.0f);
    glVertex4f(10.0f, 110.0f, 0.0f, 1.0f);
    glEnd();

    /* A quad strip, GL_REPLACE, the smooth texture. */
    glBindTexture(GL_TEXTURE_2D, line_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 4; i++) {
        glTexCoord2f(i * 0.25f, 0.0f);
        glVertex2i(145 + i * 20, 10);
        glTexCoord2f(i * 0.25f, 1.0f);
        glVertex2i(145 + i * 20, 60);
    }
    glEnd();

    /* GL_DECAL (the texture's alpha mixes it with the vertex colors). */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2i(145, 70);
    glColor3f(0.0f, 1.0f, 0.0f);
    glTexCoord2f(1.0f, 0.0f);
    glVertex2i(225, 70);
    glColor3f(0.0f, 0.0f, 1.0f);
    glTexCoord2f(1.0f, 1.0f);
    glVertex2i(225, 115);
    glColor3f(1.0f, 1.0f, 0.0f);
    glTexCoord2f(0.0f, 1.0f);
    glVertex2i(145, 115);
    glEnd();

    /* A glRect: one texture coordinate for every vertex. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(0.8f, 0.8f, 1.0f);
    glTexCoord2f(0.6f, 0.3f);
    glRecti(240, 10, 310, 110);
    glDisable(GL_POLYGON_SMOOTH);

    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    int i, j, level;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_ALPHA);
    glutInitWindowSize(320, 240);
    glutCreateWindow("tex_smooth");
    glDisable(GL_DITHER);

    /* A smooth texture: red across s, green across t, alpha 0.4 to 1. */
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte *p = &smooth_tex[(j * 8 + i) * 4];
            p[0] = (GLubyte)(40 + 30 * i);
            p[1] = (GLubyte)(40 + 30 * j);
            p[2] = (GLubyte)(200 - 20 * i);
            p[3] = (GLubyte)(100 + 20 * j);
        }
    glGenTextures(1, &line_tex);
    glBindTexture(GL_TEXTURE_2D, line_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, smooth_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    /* A checker of 4x4-texel squares, its mipmap levels tinted apart. */
    glGenTextures(1, &checker_tex);
    glBindTexture(GL_TEXTURE_2D, checker_tex);
    for (level = 0; level <= 5; level++) {
        static GLubyte img[32 * 32 * 3];
        int n = 32 >> level;
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++) {
                GLubyte *p = &img[(j * n + i) * 3];
                int on = ((i << level) / 4 + (j << level) / 4) & 1;
                p[0] = (GLubyte)(on ? 230 : 40 + 30 * level);
                p[1] = (GLubyte)(on ? 230 - 35 * level : 60);
                p[2] = (GLubyte)(on ? 80 + 30 * level : 120);
            }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, n, n, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);

    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
