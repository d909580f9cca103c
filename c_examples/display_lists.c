/* display_lists.c -- display lists recorded under one state and called under another.
 *
 * A 400x300 window, lit, gluPerspective. Lists made once in init():
 *   - `ball`: a material and glutSolidSphere, compiled (GL_COMPILE: nothing drawn then);
 *   - `row`: three glCallList(ball) with glTranslatef between them, nested inside
 *     glPushMatrix/glPopMatrix (a list that calls a list);
 *   - `quad`: glColorMaterial-tracked colors on an unlit-looking quad (glColor inside the
 *     list), made with GL_COMPILE_AND_EXECUTE into a frame that is then cleared;
 *   - `font_base`: the Red Book's font.c idea: one list per glyph (glBitmap of 8x8 glyphs
 *     from a sheet read with GL_UNPACK_ROW_LENGTH / SKIP_PIXELS / ALIGNMENT 1 at compile
 *     time; the unpack modes are reset before the lists are called, which must not
 *     matter: bitmaps are unpacked when compiled), called with glListBase + glCallLists
 *     of GL_UNSIGNED_BYTE, GL_INT, GL_FLOAT and GL_2_BYTES arrays;
 *   - `spin`: a glRotatef, so the modelview a list leaves behind applies after it;
 *   - `later`: glCallList of a list defined only after `later` was compiled (names are
 *     looked up when called), and a glColor3f the light overrides.
 * In display(): `row` under two modelviews and with the light moved (lighting happens at
 * call time); `ball` called with a different glShadeModel; `quad` under a scale; the
 * glyph strings; `later`.
 * glGenLists, glIsList and glDeleteLists are executed at once, even while compiling. */
#include <GL/glut.h>

static GLuint ball, row, quad, font_base, spin, later, target;

/* Four 8x8 glyphs side by side, 4 bytes a row: box, X, checker, diagonal. */
static GLubyte sheet[32];

static void init(void)
{
    GLfloat red[] = {0.9f, 0.2f, 0.2f, 1.0f}, white[] = {1, 1, 1, 1};
    GLfloat pos[] = {1.0f, 1.0f, 1.0f, 0.0f};
    int r, g;
    GLuint scratch;

    for (r = 0; r < 8; r++) {
        sheet[r * 4 + 0] = (GLubyte)(r == 0 || r == 7 ? 0xff : 0x81);
        sheet[r * 4 + 1] = (GLubyte)(0x80 >> r | 0x01 << r);
        sheet[r * 4 + 2] = (GLubyte)(r < 4 ? 0xf0 : 0x0f);
        sheet[r * 4 + 3] = (GLubyte)(1 << r);
    }

    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);

    ball = glGenLists(1);
    glNewList(ball, GL_COMPILE);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glutSolidSphere(0.5, 20, 12);
    glEndList();

    row = glGenLists(1);
    glNewList(row, GL_COMPILE);
    glPushMatrix();
    glTranslatef(-1.2f, 0.0f, 0.0f);
    glCallList(ball);
    for (g = 0; g < 2; g++) {
        glTranslatef(1.2f, 0.0f, 0.0f);
        glCallList(ball);
    }
    glPopMatrix();
    /* Executed at once, not compiled: a name made and dropped while compiling. */
    scratch = glGenLists(1);
    glDeleteLists(scratch, 1);
    glEndList();

    /* COMPILE_AND_EXECUTE draws now too; display() clears it. */
    quad = glGenLists(1);
    glNewList(quad, GL_COMPILE_AND_EXECUTE);
    glDisable(GL_LIGHTING);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.4f, 1.0f);
    glVertex2f(-0.5f, -0.5f);
    glVertex2f(0.5f, -0.5f);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex2f(0.5f, 0.5f);
    glVertex2f(-0.5f, 0.5f);
    glEnd();
    glEnable(GL_LIGHTING);
    glEndList();

    /* One list per glyph, 'a'..'d'; the unpack modes are read now. */
    font_base = glGenLists(128);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 32);
    for (g = 0; g < 4; g++) {
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8 * g);
        glNewList(font_base + 'a' + g, GL_COMPILE);
        glBitmap(8, 8, 0.0f, 0.0f, 10.0f, 0.0f, sheet);
        glEndList();
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);

    spin = glGenLists(1);
    glNewList(spin, GL_COMPILE);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glEndList();

    later = glGenLists(2);
    target = later + 1;
    glNewList(later, GL_COMPILE);
    glColor3f(0.0f, 1.0f, 0.0f); /* lighting is on: no effect on the cube */
    glCallList(target);
    glEndList();
    glNewList(target, GL_COMPILE);
    glutSolidCube(0.5);
    glEndList();
}

static void text(float x, float y, GLenum type, const void *s, int n)
{
    glRasterPos2f(x, y);
    glListBase(font_base);
    glCallLists(n, type, s);
}

static void display(void)
{
    static const GLubyte bytes[] = "abcdcba";
    static const GLint ints[] = {'d', 'c', 'b', 'a'};
    static const GLfloat floats[] = {'b', 'b', 'd', 'd'};
    static const GLubyte pairs[] = {0, 'a', 0, 'c', 0, 'a'};
    GLfloat pos2[] = {-1.0f, 0.5f, 0.3f, 0.0f};

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glPushMatrix();
    glTranslatef(0.0f, 1.3f, 0.0f);
    glCallList(row);
    glPopMatrix();

    /* The same list, another light direction and a scale. */
    glPushMatrix();
    glLightfv(GL_LIGHT0, GL_POSITION, pos2);
    glTranslatef(0.0f, 0.2f, 0.0f);
    glScalef(0.8f, 0.8f, 0.8f);
    glCallList(row);
    glPopMatrix();

    /* Flat shading at call time. */
    glPushMatrix();
    glShadeModel(GL_FLAT);
    glTranslatef(-2.2f, -1.2f, 0.0f);
    glCallList(ball);
    glShadeModel(GL_SMOOTH);
    glPopMatrix();

    /* The quad list, scaled and rotated by the spin list. */
    glPushMatrix();
    glTranslatef(0.0f, -1.3f, 0.0f);
    glCallList(spin);
    glScalef(1.2f, 0.8f, 1.0f);
    glCallList(quad);
    glPopMatrix();

    /* A list calling one defined after it. */
    glPushMatrix();
    glTranslatef(2.2f, -1.2f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glCallList(later);
    glPopMatrix();

    /* Glyph strings in window coordinates. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0, 400, 0, 300);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 1.0f);
    text(10, 280, GL_UNSIGNED_BYTE, bytes, 7);
    glColor3f(1.0f, 0.5f, 0.0f);
    text(10, 265, GL_INT, ints, 4);
    glColor3f(0.0f, 1.0f, 1.0f);
    text(10, 250, GL_FLOAT, floats, 4);
    glColor3f(1.0f, 0.0f, 1.0f);
    text(10, 235, GL_2_BYTES, pairs, 3);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);

    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("display lists");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
