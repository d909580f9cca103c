/* fonts.c -- text with GLUT's fonts, as course programs print labels and titles.
 *
 * A 520x400 window, gluOrtho2D(0, 520, 0, 400), so raster positions are window
 * coordinates. The top part (y >= 155) is bitmap text only:
 *   - a line in each of the seven bitmap fonts, glutBitmapCharacter by character, each
 *     line glutBitmapHeight below the last, in its own color;
 *   - a right-aligned line (x = 510 - glutBitmapLength) and a centered one
 *     (x = (520 - glutBitmapLength) / 2), and a centered word placed with
 *     glutBitmapWidth of each letter;
 *   - glutBitmapString with '\n' (each line back at the start, glutBitmapHeight down);
 *   - Latin-1 letters (codes 192-255) and 8x13's line-drawing glyphs (codes 1-31);
 *   - a string compiled into a display list, called at two raster positions;
 *   - the pixel store left as the program set it (alignment 8 here: GLUT sets 1
 *     around its glBitmap calls and restores it, so the F drawn after is right).
 * The bottom part: both stroke fonts with glutStrokeString, scaled, rotated, two lines
 * ('\n' goes back by the line's length and down by glutStrokeHeight), centered with
 * glutStrokeLength, glutStrokeCharacter in a loop with GLUT_STROKE_FONT_DRAW_JOIN_DOTS,
 * glLineWidth 2. */
#include <GL/freeglut.h> /* glutBitmapString, glutBitmapHeight... are freeglut's */

#define W 520
#define H 400

static void *bitmap_fonts[7];
static const char *font_names[7] = {
    "8 by 13", "9 by 15", "Times Roman 10", "Times Roman 24",
    "Helvetica 10", "Helvetica 12", "Helvetica 18"};
static GLuint list;

/* The Red Book's F, 10x12, two bytes a row: drawn after the text, with alignment 8 in
 * effect it must come out as with alignment 2 (rows of 2 bytes padded to 8). */
static const GLubyte F[96] = {
    0xc0, 0x00, 0, 0, 0, 0, 0, 0, 0xc0, 0x00, 0, 0, 0, 0, 0, 0,
    0xc0, 0x00, 0, 0, 0, 0, 0, 0, 0xc0, 0x00, 0, 0, 0, 0, 0, 0,
    0xc0, 0x00, 0, 0, 0, 0, 0, 0, 0xff, 0x00, 0, 0, 0, 0, 0, 0,
    0xff, 0x00, 0, 0, 0, 0, 0, 0, 0xc0, 0x00, 0, 0, 0, 0, 0, 0,
    0xc0, 0x00, 0, 0, 0, 0, 0, 0, 0xc0, 0x00, 0, 0, 0, 0, 0, 0,
    0xff, 0xc0, 0, 0, 0, 0, 0, 0, 0xff, 0xc0, 0, 0, 0, 0, 0, 0};

static void print(int x, int y, void *font, const char *s)
{
    glRasterPos2i(x, y);
    while (*s)
        glutBitmapCharacter(font, (unsigned char)*s++);
}

static void bitmap_text(void)
{
    static const GLfloat colors[7][3] = {
        {1, 1, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0.5f, 0.5f},
        {0.5f, 1, 0.5f}, {0.6f, 0.6f, 1}, {1, 0.7f, 0.2f}};
    const unsigned char *right = (const unsigned char *)"right-aligned (Helvetica 12)";
    const unsigned char *centered = (const unsigned char *)"centered in Times Roman 24";
    const char *word = "Width";
    const unsigned char latin[] = {
        0xc0, 0xc9, 0xd1, 0xd6, 0xdf, ' ', 0xe0, 0xe9, 0xee, 0xf5, 0xfc, 0xff, ' ',
        0xa9, 0xb0, 0xbd, 0};
    char dec[32];
    int i, y = H - 16, x;

    for (i = 0; i < 7; i++) {
        glColor3fv(colors[i]);
        print(8, y, bitmap_fonts[i], font_names[i]);
        print(190, y, bitmap_fonts[i], "The quick brown fox 0123 {}[]@&?!");
        y -= glutBitmapHeight(bitmap_fonts[i]) + 1;
    }

    glColor3f(0.9f, 0.9f, 0.2f);
    glRasterPos2i(W - 10 - glutBitmapLength(GLUT_BITMAP_HELVETICA_12, right), y);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, right);
    y -= 26;
    glColor3f(0.3f, 0.8f, 1.0f);
    glRasterPos2i((W - glutBitmapLength(GLUT_BITMAP_TIMES_ROMAN_24, centered)) / 2, y);
    glutBitmapString(GLUT_BITMAP_TIMES_ROMAN_24, centered);

    /* A word centered from the widths of its letters. */
    x = 0;
    for (i = 0; word[i]; i++)
        x += glutBitmapWidth(GLUT_BITMAP_HELVETICA_18, word[i]);
    glColor3f(1.0f, 0.4f, 0.8f);
    print((W - x) / 2, y - 24, GLUT_BITMAP_HELVETICA_18, word);

    /* Lines with '\n'. */
    glColor3f(0.8f, 1.0f, 0.8f);
    glRasterPos2i(10, y - 14);
    glutBitmapString(GLUT_BITMAP_9_BY_15,
                     (const unsigned char *)"first line\nsecond\n\nfourth line");
    glColor3f(1.0f, 0.8f, 0.6f);
    glRasterPos2i(360, y - 20);
    glutBitmapString(GLUT_BITMAP_HELVETICA_10, latin);
    for (i = 0; i < 31; i++)
        dec[i] = (char)(i + 1);
    dec[31] = 0;
    glColor3f(0.7f, 0.7f, 0.7f);
    glRasterPos2i(260, y - 36);
    glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char *)dec);

    /* The list, compiled once, drawn at two raster positions in two colors. */
    glColor3f(1.0f, 0.3f, 0.3f);
    glRasterPos2i(150, y - 60);
    glCallList(list);
    glColor3f(0.3f, 1.0f, 0.3f);
    glRasterPos2i(330, y - 60);
    glCallList(list);

    /* After all that text, the program's alignment (8) still unpacks the F. */
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(480, y - 60);
    glBitmap(10, 12, 0, 0, 12, 0, F);
}

static void stroke_text(void)
{
    const unsigned char *title = (const unsigned char *)"Stroke Roman";
    float len;
    int i;

    glLineWidth(2.0f);
    glColor3f(1.0f, 1.0f, 0.4f);
    glPushMatrix();
    glTranslatef(10.0f, 100.0f, 0.0f);
    glScalef(0.2f, 0.2f, 1.0f);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Roman, two\nlines: Ag&9");
    glPopMatrix();

    glColor3f(0.4f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(300.0f, 20.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.16f, 0.12f, 1.0f);
    glutStrokeString(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"MonoRoman 42");
    glPopMatrix();

    /* Centered with glutStrokeLength, at half the size. */
    len = glutStrokeLengthf(GLUT_STROKE_ROMAN, title) * 0.1f;
    glColor3f(1.0f, 0.5f, 1.0f);
    glPushMatrix();
    glTranslatef((W - len) / 2.0f, 134.0f, 0.0f);
    glScalef(0.1f, 0.1f, 1.0f);
    glutStrokeString(GLUT_STROKE_ROMAN, title);
    glPopMatrix();

    /* glutStrokeCharacter one at a time, thin lines, freeglut's join dots (points at the
     * strips' vertices, 3 pixels). */
    glLineWidth(1.0f);
    glPointSize(3.0f);
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 1);
    glColor3f(0.6f, 0.8f, 1.0f);
    glPushMatrix();
    glTranslatef(10.0f, 10.0f, 0.0f);
    glScalef(0.1f, 0.1f, 1.0f);
    for (i = 'a'; i <= 'z'; i++)
        glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, i);
    glPopMatrix();
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 0);
    glPointSize(1.0f);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, W, 0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    bitmap_text();
    stroke_text();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(W, H);
    glutCreateWindow("fonts");
    bitmap_fonts[0] = GLUT_BITMAP_8_BY_13;
    bitmap_fonts[1] = GLUT_BITMAP_9_BY_15;
    bitmap_fonts[2] = GLUT_BITMAP_TIMES_ROMAN_10;
    bitmap_fonts[3] = GLUT_BITMAP_TIMES_ROMAN_24;
    bitmap_fonts[4] = GLUT_BITMAP_HELVETICA_10;
    bitmap_fonts[5] = GLUT_BITMAP_HELVETICA_12;
    bitmap_fonts[6] = GLUT_BITMAP_HELVETICA_18;
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glutBitmapString(GLUT_BITMAP_HELVETICA_12, (const unsigned char *)"from a display list");
    glEndList();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
