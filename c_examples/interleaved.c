/* interleaved.c -- the fourteen glInterleavedArrays formats, one per cell of a 4x4 grid.
 *
 * A 400x400 window; cell k (left to right, bottom to top) draws a quad (a fan of four
 * vertices) from one interleaved array of format k in table 2.5's order: GL_V2F, GL_V3F,
 * GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F,
 * GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F.
 * Formats with normals are lit (with GL_COLOR_MATERIAL when they have colors), formats
 * with texture coordinates are textured (a checker; T4F ones with q != 1, projective).
 * Odd cells pass an explicit stride 8 bytes larger than the element (padding between
 * elements), even cells stride 0. Cell 14 draws the T2F_C4F_N3F_V3F data again from a
 * buffer object (the pointer is an offset); cell 15 checks the state glInterleavedArrays
 * leaves: it draws with GL_V2F after GL_T2F_C4F_N3F_V3F, so no color, normal or texture
 * array is left enabled (the current color, white, is used). */
#define GL_GLEXT_PROTOTYPES 1 /* the GL 1.2-1.5 prototypes of the system headers */
#include <GL/glut.h>
#include <string.h>

static const GLenum formats[14] = {
    GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F,
    GL_T2F_V3F, GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F,
    GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F};

/* Per format: texture coordinate size, color size (0: none), color as unsigned bytes,
 * normal, vertex size. */
static const int layout[14][5] = {
    {0, 0, 0, 0, 2}, {0, 0, 0, 0, 3}, {0, 4, 1, 0, 2}, {0, 4, 1, 0, 3}, {0, 3, 0, 0, 3},
    {0, 0, 0, 1, 3}, {0, 4, 0, 1, 3}, {2, 0, 0, 0, 3}, {4, 0, 0, 0, 4}, {2, 4, 1, 0, 3},
    {2, 3, 0, 0, 3}, {2, 0, 0, 1, 3}, {2, 4, 0, 1, 3}, {4, 4, 0, 1, 4}};

static unsigned char data[14][4 * 96];
static int strides[14];
static GLuint tex, vbo;

static const float corner[4][2] = {{-0.8f, -0.8f}, {0.8f, -0.8f}, {0.8f, 0.8f}, {-0.8f, 0.8f}};
static const float colors[4][4] = {
    {1.0f, 0.2f, 0.2f, 1.0f}, {0.2f, 1.0f, 0.2f, 1.0f}, {0.2f, 0.2f, 1.0f, 1.0f}, {1.0f, 1.0f, 0.2f, 1.0f}};
static const float normals[4][3] = {{-0.4f, -0.4f, 0.82f}, {0.4f, -0.4f, 0.82f}, {0.4f, 0.4f, 0.82f}, {-0.4f, 0.4f, 0.82f}};

static unsigned char *put_floats(unsigned char *p, const float *v, int n)
{
    memcpy(p, v, n * sizeof(float));
    return p + n * sizeof(float);
}

static void build(int k)
{
    const int *l = layout[k];
    int size = 0, i;
    size += l[0] * 4;
    size += l[1] ? (l[2] ? 4 : l[1] * 4) : 0;
    size += l[3] ? 12 : 0;
    size += l[4] * 4;
    strides[k] = (k & 1) ? size + 8 : 0;
    for (i = 0; i < 4; i++) {
        unsigned char *p = data[k] + i * (size + ((k & 1) ? 8 : 0));
        if (l[0]) {
            float q = l[0] == 4 ? (i == 2 ? 2.0f : 1.0f) : 1.0f;
            float t[4];
            t[0] = (i == 1 || i == 2) ? 2.0f * q : 0.0f;
            t[1] = (i >= 2) ? 2.0f * q : 0.0f;
            t[2] = 0.0f;
            t[3] = q;
            p = put_floats(p, t, l[0]);
        }
        if (l[1]) {
            if (l[2]) {
                int c;
                for (c = 0; c < 4; c++)
                    *p++ = (unsigned char)(colors[i][c] * 255.0f + 0.5f);
            } else {
                p = put_floats(p, colors[i], l[1]);
            }
        }
        if (l[3])
            p = put_floats(p, normals[i], 3);
        {
            float v[4];
            float w = l[4] == 4 ? (i == 0 ? 2.0f : 1.0f) : 1.0f;
            v[0] = corner[i][0] * w;
            v[1] = corner[i][1] * w;
            v[2] = 0.0f;
            v[3] = w;
            put_floats(p, v, l[4]);
        }
    }
}

static void init(void)
{
    GLubyte checker[8][8][3];
    GLfloat pos[] = {0.3f, 0.6f, 1.0f, 0.0f};
    int i, j, k;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte c = ((i + j) & 1) ? 255 : 110;
            checker[j][i][0] = c;
            checker[j][i][1] = c;
            checker[j][i][2] = (GLubyte)(c / 2 + 60);
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    for (k = 0; k < 14; k++)
        build(k);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof data[12], data[12], GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

static void cell(int k)
{
    glViewport((k % 4) * 100, (k / 4) * 100, 100, 100);
}

static void draw_format(int k, const void *pointer)
{
    static const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1.0f};
    static const GLfloat diffuse[4] = {0.8f, 0.8f, 0.8f, 1.0f};
    const int *l = layout[k];
    /* The material GL_COLOR_MATERIAL tracked in an earlier cell is indeterminate after a
     * drawing from arrays (as the current color is): set it again. */
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glColor3f(1, 1, 1);
    glInterleavedArrays(formats[k], strides[k], pointer);
    if (l[3]) {
        glEnable(GL_LIGHTING);
        if (l[1])
            glEnable(GL_COLOR_MATERIAL);
    }
    if (l[0])
        glEnable(GL_TEXTURE_2D);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_TEXTURE_2D);
}

static void display(void)
{
    int k;
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (k = 0; k < 14; k++) {
        cell(k);
        draw_format(k, data[k]);
    }
    cell(14);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glRotatef(20.0f, 0, 0, 1);
    draw_format(12, (const void *)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glLoadIdentity();
    cell(15);
    glInterleavedArrays(GL_T2F_C4F_N3F_V3F, 0, data[12]);
    glInterleavedArrays(GL_V2F, 0, data[0]);
    glColor3f(1, 1, 1);
    glScalef(0.6f, 0.6f, 1.0f);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(400, 400);
    glutCreateWindow("interleaved arrays");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
