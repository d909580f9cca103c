/* vertex_arrays.c -- every kind of vertex array, drawn every way GL 1.5 offers.
 *
 * A 400x300 window split into twelve 100x100 cells (glViewport), left to right, bottom to
 * top:
 *   0  a lit, colored, textured wavy grid: float vertices, float normals, unsigned byte
 *      colors (GL_COLOR_MATERIAL), float texture coordinates, glDrawElements of
 *      GL_UNSIGNED_INT triangles;
 *   1  the same grid from buffer objects: one interleaved GL_ARRAY_BUFFER (pointers are
 *      offsets), indices in a GL_ELEMENT_ARRAY_BUFFER as GL_UNSIGNED_SHORT, written once with
 *      glBufferData and once through glMapBuffer;
 *   2  a hexagon: double vertices, double colors, glDrawElements of GL_UNSIGNED_BYTE;
 *   3  glDrawRangeElements: short vertices (2 components), short colors (4);
 *   4  glMultiDrawArrays of three strips: int vertices, byte colors;
 *   5  glMultiDrawElements of two fans: unsigned short colors, then unsigned int colors
 *      (fans, not quads: how a quad is split into triangles is the implementation's, and
 *      Mesa splits quads drawn from arrays otherwise than immediate-mode ones);
 *   6  glArrayElement inside glBegin/glEnd: 4-component float vertices (w != 1), short
 *      texture coordinates, the checker texture;
 *   7  a secondary color array (unsigned bytes) with GL_COLOR_SUM, colors as floats;
 *   8  a fog coordinate array (GL_FOG_COORD_SRC = GL_FOG_COORD), linear fog;
 *   9  an edge flag array with glPolygonMode(GL_LINE): only the outline of a fan;
 *  10  a display list compiled from glDrawArrays, then the client arrays changed (colors
 *      and positions) before glCallList: the list draws what was there when compiled; the
 *      arrays as they are now are drawn beside it, smaller;
 *  11  two texture units from two texture coordinate arrays (glClientActiveTexture),
 *      integer texture coordinates on unit 1.
 * A color index array is enabled all along: RGBA rendering ignores it. */
#define GL_GLEXT_PROTOTYPES 1 /* the GL 1.2-1.5 prototypes of the system headers */
#include <GL/glut.h>
#include <math.h>
#include <string.h>

#define N 8 /* grid cells a side */

static GLfloat grid_v[(N + 1) * (N + 1)][3], grid_n[(N + 1) * (N + 1)][3];
static GLubyte grid_c[(N + 1) * (N + 1)][4];
static GLfloat grid_t[(N + 1) * (N + 1)][2];
static GLuint grid_i[N * N * 6];
static GLushort grid_is[N * N * 6];
static GLubyte index_values[64];
static GLuint tex[2], vbo[2];

struct vertex {
    GLfloat t[2];
    GLubyte c[4];
    GLfloat n[3];
    GLfloat v[3];
};

static void make_grid(void)
{
    int i, j, k = 0;
    for (j = 0; j <= N; j++) {
        for (i = 0; i <= N; i++) {
            int p = j * (N + 1) + i;
            float x = -1.0f + 2.0f * i / N, y = -1.0f + 2.0f * j / N;
            float z = 0.25f * sinf(3.0f * x) * cosf(2.0f * y);
            float dx = 0.75f * cosf(3.0f * x) * cosf(2.0f * y);
            float dy = -0.5f * sinf(3.0f * x) * sinf(2.0f * y);
            float l = sqrtf(dx * dx + dy * dy + 1.0f);
            grid_v[p][0] = x;
            grid_v[p][1] = y;
            grid_v[p][2] = z;
            grid_n[p][0] = -dx / l;
            grid_n[p][1] = -dy / l;
            grid_n[p][2] = 1.0f / l;
            grid_c[p][0] = (GLubyte)(255 * i / N);
            grid_c[p][1] = (GLubyte)(255 * j / N);
            grid_c[p][2] = 200;
            grid_c[p][3] = 255;
            grid_t[p][0] = (float)i / N * 2.0f;
            grid_t[p][1] = (float)j / N * 2.0f;
        }
    }
    for (j = 0; j < N; j++) {
        for (i = 0; i < N; i++) {
            GLuint a = j * (N + 1) + i, b = a + 1, c = a + N + 1, d = c + 1;
            grid_i[k++] = a, grid_i[k++] = b, grid_i[k++] = d;
            grid_i[k++] = a, grid_i[k++] = d, grid_i[k++] = c;
        }
    }
    for (k = 0; k < N * N * 6; k++)
        grid_is[k] = (GLushort)grid_i[k];
}

static void make_textures(void)
{
    GLubyte checker[8][8][3], stripes[8][8][3];
    int i, j;
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 8; i++) {
            GLubyte c = ((i + j) & 1) ? 255 : 90;
            checker[j][i][0] = checker[j][i][1] = checker[j][i][2] = c;
            stripes[j][i][0] = 255;
            stripes[j][i][1] = (j & 2) ? 255 : 60;
            stripes[j][i][2] = (j & 2) ? 60 : 255;
        }
    }
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes);
}

static void make_buffers(void)
{
    static struct vertex verts[(N + 1) * (N + 1)];
    struct vertex *mapped;
    int p;
    for (p = 0; p < (N + 1) * (N + 1); p++) {
        memcpy(verts[p].t, grid_t[p], sizeof verts[p].t);
        memcpy(verts[p].c, grid_c[p], sizeof verts[p].c);
        verts[p].c[2] = 60; /* the buffer's grid is yellower */
        memcpy(verts[p].n, grid_n[p], sizeof verts[p].n);
        memcpy(verts[p].v, grid_v[p], sizeof verts[p].v);
    }
    glGenBuffers(2, vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof verts, NULL, GL_STATIC_DRAW);
    mapped = (struct vertex *)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    if (mapped)
        memcpy(mapped, verts, sizeof verts);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, vbo[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof grid_is, grid_is, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

static void cell(int k)
{
    glViewport((k % 4) * 100, (k / 4) * 100, 100, 100);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2, 1.2, -3, 3);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void lit_textured(int on)
{
    if (on) {
        glEnable(GL_LIGHTING);
        glEnable(GL_TEXTURE_2D);
        glBindTexture(GL_TEXTURE_2D, tex[0]);
    } else {
        glDisable(GL_LIGHTING);
        glDisable(GL_TEXTURE_2D);
    }
}

static void grid_client(void)
{
    cell(0);
    glRotatef(-35.0f, 1, 0, 0);
    glRotatef(20.0f, 0, 0, 1);
    lit_textured(1);
    glVertexPointer(3, GL_FLOAT, 0, grid_v);
    glNormalPointer(GL_FLOAT, 0, grid_n);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, grid_c);
    glTexCoordPointer(2, GL_FLOAT, 0, grid_t);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glDrawElements(GL_TRIANGLES, N * N * 6, GL_UNSIGNED_INT, grid_i);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    lit_textured(0);
}

static void grid_buffers(void)
{
    cell(1);
    glRotatef(-35.0f, 1, 0, 0);
    glRotatef(-20.0f, 0, 0, 1);
    lit_textured(1);
    glBindBuffer(GL_ARRAY_BUFFER, vbo[0]);
    glTexCoordPointer(2, GL_FLOAT, sizeof(struct vertex), (GLvoid *)0);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vertex), (GLvoid *)8);
    glNormalPointer(GL_FLOAT, sizeof(struct vertex), (GLvoid *)12);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vertex), (GLvoid *)24);
    glBindBuffer(GL_ARRAY_BUFFER, 0); /* the arrays keep their binding */
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, vbo[1]);
    glDrawElements(GL_TRIANGLES, N * N * 6, GL_UNSIGNED_SHORT, (GLvoid *)0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    lit_textured(0);
}

static void hexagon(void)
{
    static GLdouble v[7][2], c[7][3];
    static const GLubyte idx[8] = {0, 1, 2, 3, 4, 5, 6, 1};
    int i;
    cell(2);
    v[0][0] = v[0][1] = 0.0;
    c[0][0] = c[0][1] = c[0][2] = 1.0;
    for (i = 1; i < 7; i++) {
        v[i][0] = cos(i * 3.14159265 / 3.0);
        v[i][1] = sin(i * 3.14159265 / 3.0);
        c[i][0] = (i & 1) ? 1.0 : 0.1;
        c[i][1] = (i & 2) ? 0.9 : 0.2;
        c[i][2] = (i & 4) ? 1.0 : 0.3;
    }
    glVertexPointer(2, GL_DOUBLE, 0, v);
    glColorPointer(3, GL_DOUBLE, 0, c);
    glDrawElements(GL_TRIANGLE_FAN, 8, GL_UNSIGNED_BYTE, idx);
}

static void range_elements(void)
{
    static const GLshort v[6][2] = {{-100, -100}, {0, -100}, {100, -100},
                                    {-100, 100}, {0, 100}, {100, 100}};
    static const GLshort c[6][4] = {{32767, 0, 0, 32767}, {0, 32767, 0, 32767},
                                    {0, 0, 32767, 32767}, {32767, 32767, 0, 32767},
                                    {0, 32767, 32767, 32767}, {16000, 16000, 16000, 32767}};
    static const GLuint idx[12] = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
    cell(3);
    glScalef(0.01f, 0.01f, 1.0f);
    glVertexPointer(2, GL_SHORT, 0, v);
    glColorPointer(4, GL_SHORT, 0, c);
    glDrawRangeElements(GL_TRIANGLES, 0, 5, 12, GL_UNSIGNED_INT, idx);
}

static void multi_arrays(void)
{
    static GLint v[12][2];
    static GLbyte c[12][3];
    static const GLint first[3] = {0, 4, 8};
    static const GLsizei count[3] = {4, 4, 4};
    int s, i;
    cell(4);
    glScalef(0.1f, 0.1f, 1.0f);
    for (s = 0; s < 3; s++) {
        for (i = 0; i < 4; i++) {
            v[4 * s + i][0] = -10 + s * 7 + (i & 1) * 6;
            v[4 * s + i][1] = -10 + (i >> 1) * 20 - s * 2;
            c[4 * s + i][0] = (GLbyte)(s == 0 ? 127 : 20 * i);
            c[4 * s + i][1] = (GLbyte)(s == 1 ? 127 : 30 * i);
            c[4 * s + i][2] = (GLbyte)(s == 2 ? 127 : 10 * i);
        }
    }
    glVertexPointer(2, GL_INT, 0, v);
    glColorPointer(3, GL_BYTE, 0, c);
    glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 3);
}

static void multi_elements(void)
{
    static const GLfloat v[8][2] = {{-1, -1}, {-0.1f, -1}, {-0.1f, 1}, {-1, 1},
                                    {0.1f, -1}, {1, -1}, {1, 1}, {0.1f, 1}};
    static const GLushort cs[8][3] = {{65535, 0, 0}, {65535, 40000, 0}, {20000, 0, 65535},
                                      {0, 0, 0}, {0}, {0}, {0}, {0}};
    static const GLuint ci[8][4] = {{0}, {0}, {0}, {0},
                                    {0, 4294967295u, 0, 4294967295u},
                                    {0, 2147483648u, 4294967295u, 4294967295u},
                                    {4294967295u, 4294967295u, 4294967295u, 4294967295u},
                                    {1000000000u, 0, 3000000000u, 4294967295u}};
    static const GLubyte a[4] = {0, 1, 2, 3}, b[4] = {4, 5, 6, 7};
    const GLvoid *lists[2];
    GLsizei counts[2] = {4, 4};
    cell(5);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_UNSIGNED_SHORT, 0, cs);
    lists[0] = a;
    lists[1] = a;
    glMultiDrawElements(GL_TRIANGLE_FAN, counts, GL_UNSIGNED_BYTE, lists, 1);
    glColorPointer(4, GL_UNSIGNED_INT, 0, ci);
    lists[0] = b;
    glMultiDrawElements(GL_TRIANGLE_FAN, counts, GL_UNSIGNED_BYTE, lists, 1);
}

static void array_element(void)
{
    static const GLfloat v[4][4] = {{-2, -2, 0, 2}, {1, -1, 0, 1}, {2, 2, 0, 2}, {-0.5f, 0.5f, 0, 0.5f}};
    static const GLshort t[4][2] = {{0, 0}, {3, 0}, {3, 3}, {0, 3}};
    int i;
    cell(6);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1.0f, 0.8f, 0.6f);
    glVertexPointer(4, GL_FLOAT, 0, v);
    glTexCoordPointer(2, GL_SHORT, 0, t);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glBegin(GL_QUADS);
    for (i = 0; i < 4; i++)
        glArrayElement(i);
    glEnd();
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDisable(GL_TEXTURE_2D);
}

static void secondary(void)
{
    static const GLfloat v[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    static const GLfloat c[4][3] = {{0.3f, 0, 0}, {0, 0.3f, 0}, {0, 0, 0.3f}, {0.3f, 0.3f, 0}};
    static const GLubyte s[4][3] = {{0, 0, 200}, {200, 0, 0}, {0, 200, 0}, {100, 100, 100}};
    cell(7);
    glEnable(GL_COLOR_SUM);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glColorPointer(3, GL_FLOAT, 0, c);
    glSecondaryColorPointer(3, GL_UNSIGNED_BYTE, 0, s);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisable(GL_COLOR_SUM);
}

static void fog_coords(void)
{
    static const GLfloat v[6][2] = {{-1, -1}, {-1, 1}, {0, -1}, {0, 1}, {1, -1}, {1, 1}};
    static const GLfloat f[6] = {0.0f, 0.2f, 0.5f, 0.6f, 1.0f, 0.9f};
    static const GLfloat fog_color[4] = {0.2f, 0.3f, 0.8f, 1.0f};
    cell(8);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1.0f, 0.9f, 0.2f);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glFogCoordPointer(GL_FLOAT, 0, f);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glDrawArrays(GL_QUAD_STRIP, 0, 6);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glDisable(GL_FOG);
}

static void edge_flags(void)
{
    /* A pentagon as three triangles; the interior edges are flagged off. */
    static const GLfloat v[9][2] = {{0, 1}, {-0.95f, 0.31f}, {-0.59f, -0.81f},
                                    {0, 1}, {-0.59f, -0.81f}, {0.59f, -0.81f},
                                    {0, 1}, {0.59f, -0.81f}, {0.95f, 0.31f}};
    static const GLboolean e[9] = {GL_TRUE, GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE,
                                   GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE};
    cell(9);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1, 1, 1);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glEdgeFlagPointer(0, e);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 9);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnableClientState(GL_COLOR_ARRAY);
}

static GLfloat list_v[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
static GLubyte list_c[4][3] = {{255, 0, 0}, {255, 128, 0}, {255, 0, 128}, {255, 255, 0}};
static GLuint list;

static void list_of_arrays(void)
{
    int i;
    cell(10);
    glScalef(0.5f, 0.5f, 1.0f);
    glTranslatef(-0.9f, 0.0f, 0.0f);
    glCallList(list);
    /* the arrays as they are now: */
    glLoadIdentity();
    glTranslatef(0.6f, 0.0f, 0.0f);
    glScalef(0.4f, 0.4f, 1.0f);
    glVertexPointer(2, GL_FLOAT, 0, list_v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, list_c);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    (void)i;
}

static void two_units(void)
{
    static const GLfloat v[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    static const GLfloat t0[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    static const GLint t1[4][2] = {{0, 0}, {0, 0}, {0, 1}, {0, 1}};
    cell(11);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1, 1, 1);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glClientActiveTexture(GL_TEXTURE0);
    glTexCoordPointer(2, GL_FLOAT, 0, t0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE1);
    glTexCoordPointer(2, GL_INT, 0, t1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_2D);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    glEnableClientState(GL_COLOR_ARRAY);
}

static void init(void)
{
    GLfloat pos[] = {0.5f, 0.5f, 1.0f, 0.0f};
    int i;
    make_grid();
    make_textures();
    make_buffers();
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    for (i = 0; i < 64; i++)
        index_values[i] = (GLubyte)i;
    glIndexPointer(GL_UNSIGNED_BYTE, 0, index_values);
    glEnableClientState(GL_INDEX_ARRAY);

    /* The display list dereferences the arrays now... */
    glVertexPointer(2, GL_FLOAT, 0, list_v);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, list_c);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glEndList();
    /* ...so changing them afterwards does not change the list. */
    for (i = 0; i < 4; i++) {
        list_c[i][0] = 0;
        list_c[i][2] = 255;
    }
    list_v[3][0] = 0.0f;
}

static void display(void)
{
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    grid_client();
    grid_buffers();
    hexagon();
    range_elements();
    multi_arrays();
    multi_elements();
    array_element();
    secondary();
    fog_coords();
    edge_flags();
    list_of_arrays();
    two_units();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("vertex arrays");
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
