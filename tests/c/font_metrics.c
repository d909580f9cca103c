/* font_metrics.c -- prints every GLUT font metric and what the font calls do to the GL
 * state, for tests/fonts.rs to compare between freeglut + Mesa and softgl:
 *   - glutBitmapHeight, glutBitmapWidth of every code -1..256, glutBitmapLength of strings
 *     (empty, NULL, '\n' lines, Latin-1, all 255 codes) for the seven bitmap fonts;
 *   - glutStrokeHeight, glutStrokeWidth(f) of every code, glutStrokeLength(f) of strings
 *     (codes the font lacks, codes >= 128) for the two stroke fonts;
 *   - bad handles (NULL, a stray pointer, a stroke font to a bitmap call and back): the
 *     warning (through glutInitWarningFunc; the handle's address masked) and the result;
 *   - in a window: the raster position after glutBitmapCharacter/String (incl. codes out
 *     of range and '\n'), the modelview translation after glutStrokeCharacter/String, the
 *     unpack alignment kept, no GL error.
 * Built against either header set (system or softgl's); output is one fact per line. */
#include <GL/freeglut.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int mask_addresses;

static void warning(const char *fmt, va_list ap)
{
    char buf[512];
    size_t n;
    vsnprintf(buf, sizeof buf, fmt, ap);
    n = strlen(buf);
    while (n > 0 && buf[n - 1] == '\n')
        buf[--n] = 0;
    if (mask_addresses) {
        char *p = strstr(buf, "0x");
        if (p && strlen(p) >= 10)
            memcpy(p + 2, "XXXXXXXX", 8);
    }
    printf("warning: %s\n", buf);
}

static const char *bitmap_names[7] = {
    "8_BY_13", "9_BY_15", "TIMES_ROMAN_10", "TIMES_ROMAN_24",
    "HELVETICA_10", "HELVETICA_12", "HELVETICA_18"};
static void *bitmap_fonts[7];
static void *stroke_fonts[2];
static const char *stroke_names[2] = {"ROMAN", "MONO_ROMAN"};

static const unsigned char *strings[] = {
    (const unsigned char *)"",
    (const unsigned char *)"Hello, World!",
    (const unsigned char *)"a\nbb\nccc",
    (const unsigned char *)"long line first\nshort",
    (const unsigned char *)"\n\n",
    (const unsigned char *)"tab\there \x01\x1f\x7f",
    (const unsigned char *)"caf\xe9 \xc0\xff\x80\xa0",
};
#define NSTRINGS (int)(sizeof strings / sizeof strings[0])

static unsigned char all_codes[256];

static void metrics(void)
{
    int f, c, s;
    for (c = 1; c < 256; c++)
        all_codes[c - 1] = (unsigned char)c;
    all_codes[255] = 0;
    for (f = 0; f < 7; f++) {
        void *font = bitmap_fonts[f];
        printf("bitmap %s height %d\n", bitmap_names[f], glutBitmapHeight(font));
        printf("bitmap %s widths", bitmap_names[f]);
        for (c = -1; c <= 256; c++)
            printf(" %d", glutBitmapWidth(font, c));
        printf("\n");
        for (s = 0; s < NSTRINGS; s++)
            printf("bitmap %s length %d: %d\n", bitmap_names[f], s,
                   glutBitmapLength(font, strings[s]));
        printf("bitmap %s length all: %d\n", bitmap_names[f],
               glutBitmapLength(font, all_codes));
        printf("bitmap %s length NULL: %d\n", bitmap_names[f],
               glutBitmapLength(font, NULL));
    }
    for (f = 0; f < 2; f++) {
        void *font = stroke_fonts[f];
        printf("stroke %s height %.9g\n", stroke_names[f], glutStrokeHeight(font));
        printf("stroke %s widths", stroke_names[f]);
        for (c = -1; c <= 256; c++)
            printf(" %d", glutStrokeWidth(font, c));
        printf("\n");
        printf("stroke %s widthsf", stroke_names[f]);
        for (c = -1; c <= 256; c++)
            printf(" %.9g", glutStrokeWidthf(font, c));
        printf("\n");
        for (s = 0; s < NSTRINGS; s++)
            printf("stroke %s length %d: %d %.9g\n", stroke_names[f], s,
                   glutStrokeLength(font, strings[s]),
                   glutStrokeLengthf(font, strings[s]));
        printf("stroke %s length all: %d %.9g\n", stroke_names[f],
               glutStrokeLength(font, all_codes), glutStrokeLengthf(font, all_codes));
        printf("stroke %s length NULL: %d %.9g\n", stroke_names[f],
               glutStrokeLength(font, NULL), glutStrokeLengthf(font, NULL));
    }
}

static void bad_handles(void)
{
    void *stray = (void *)0x1234;
    printf("bad: width NULL %d\n", glutBitmapWidth(NULL, 'a'));
    printf("bad: width stray %d\n", glutBitmapWidth(stray, 'a'));
    printf("bad: width stray code 0 %d\n", glutBitmapWidth(stray, 0));
    printf("bad: length stray %d\n", glutBitmapLength(stray, (const unsigned char *)"ab"));
    printf("bad: height stray %d\n", glutBitmapHeight(stray));
    printf("bad: stroke width stray %d\n", glutStrokeWidth(stray, 'a'));
    printf("bad: stroke widthf stray %.9g\n", glutStrokeWidthf(stray, 'a'));
    printf("bad: stroke length stray %d\n", glutStrokeLength(stray, (const unsigned char *)"ab"));
    printf("bad: stroke height NULL %.9g\n", glutStrokeHeight(NULL));
    mask_addresses = 1;
    printf("bad: bitmap height of a stroke font %d\n", glutBitmapHeight(GLUT_STROKE_ROMAN));
    printf("bad: bitmap width of a stroke font %d\n", glutBitmapWidth(GLUT_STROKE_MONO_ROMAN, 'a'));
    printf("bad: stroke height of a bitmap font %.9g\n", glutStrokeHeight(GLUT_BITMAP_8_BY_13));
    printf("bad: stroke length of a bitmap font %.9g\n",
           glutStrokeLengthf(GLUT_BITMAP_HELVETICA_18, (const unsigned char *)"ab"));
    mask_addresses = 0;
}

static void raster(const char *what)
{
    GLfloat p[4];
    GLint valid;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
    glGetIntegerv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    printf("raster after %s: %.9g %.9g valid %d\n", what, p[0], p[1], valid);
}

static void translation(const char *what)
{
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    printf("modelview after %s: %.9g %.9g %.9g\n", what, m[12], m[13], m[14]);
}

static void drawing(void)
{
    GLint align;
    int f;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    for (f = 0; f < 7; f++) {
        glRasterPos2i(3, 60);
        glutBitmapCharacter(bitmap_fonts[f], 'W');
        glutBitmapCharacter(bitmap_fonts[f], 0);
        glutBitmapCharacter(bitmap_fonts[f], 256);
        glutBitmapCharacter(bitmap_fonts[f], -3);
        glutBitmapCharacter(bitmap_fonts[f], 0xe9);
        raster(bitmap_names[f]);
        glRasterPos2i(3, 60);
        glutBitmapString(bitmap_fonts[f], (const unsigned char *)"ab\ncde\n\nf\xe9");
        raster("a string");
        glutBitmapString(bitmap_fonts[f], (const unsigned char *)"");
        glutBitmapString(bitmap_fonts[f], NULL);
        raster("empty strings");
    }
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
    printf("unpack alignment %d\n", align);
    for (f = 0; f < 2; f++) {
        glLoadIdentity();
        glutStrokeCharacter(stroke_fonts[f], 'A');
        glutStrokeCharacter(stroke_fonts[f], 5);
        glutStrokeCharacter(stroke_fonts[f], 200);
        glutStrokeCharacter(stroke_fonts[f], -1);
        translation(stroke_names[f]);
        glLoadIdentity();
        glutStrokeString(stroke_fonts[f], (const unsigned char *)"AB\nCDE\x01\x80\n\nxy");
        translation("a string");
        glutStrokeString(stroke_fonts[f], (const unsigned char *)"");
        glutStrokeString(stroke_fonts[f], NULL);
        translation("empty strings");
    }
    printf("join dots %d\n", glutGet(GLUT_STROKE_FONT_DRAW_JOIN_DOTS));
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 5);
    printf("join dots after setting 5: %d\n", glutGet(GLUT_STROKE_FONT_DRAW_JOIN_DOTS));
    glLoadIdentity();
    glutStrokeCharacter(GLUT_STROKE_ROMAN, 'W');
    translation("W with join dots");
    glutSetOption(GLUT_STROKE_FONT_DRAW_JOIN_DOTS, 0);
    printf("GL error %d\n", (int)glGetError());
}

static void display(void)
{
    drawing();
    fflush(stdout);
    glutLeaveMainLoop();
}

int main(int argc, char **argv)
{
    glutInitWarningFunc(warning);
    glutInit(&argc, argv);
    bitmap_fonts[0] = GLUT_BITMAP_8_BY_13;
    bitmap_fonts[1] = GLUT_BITMAP_9_BY_15;
    bitmap_fonts[2] = GLUT_BITMAP_TIMES_ROMAN_10;
    bitmap_fonts[3] = GLUT_BITMAP_TIMES_ROMAN_24;
    bitmap_fonts[4] = GLUT_BITMAP_HELVETICA_10;
    bitmap_fonts[5] = GLUT_BITMAP_HELVETICA_12;
    bitmap_fonts[6] = GLUT_BITMAP_HELVETICA_18;
    stroke_fonts[0] = GLUT_STROKE_ROMAN;
    stroke_fonts[1] = GLUT_STROKE_MONO_ROMAN;
    metrics();
    bad_handles();
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE);
    glutInitWindowSize(64, 64);
    glutCreateWindow("font_metrics");
    glutDisplayFunc(display);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutMainLoop();
    printf("done\n");
    return 0;
}
