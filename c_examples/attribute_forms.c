/* attribute_forms.c -- every form of glColor, glVertex, glNormal and glTexCoord.
 *
 * Top: 32 cells, one per glColor form (3/4 components x b, d, f, i, s, ub, ui, us x plain/v),
 * each a quad whose four corners use one of the 24 glVertex forms (2/3/4 components x d, f,
 * i, s x plain/v; the 4-component forms pass w = 2 with x, y doubled) and one of the 32
 * glTexCoord forms (texturing is off, so texture coordinates must change nothing).
 * Signed colour components are non-negative here (negative ones clamp to 0 either way).
 * Bottom: 10 lit cells, one per glNormal form (3 components x b, d, f, i, s x plain/v),
 * with light and material set through the f, fv, i and iv forms of glLight, glLightModel
 * and glMaterial.
 */
#include <GL/glut.h>
#include <limits.h>

static void vertex_form(int form, int x, int y)
{
    GLdouble d[4] = {x, y, 0.0, 1.0}, d4[4] = {2.0 * x, 2.0 * y, 0.0, 2.0};
    GLfloat f[4] = {(GLfloat)x, (GLfloat)y, 0.0f, 1.0f}, f4[4] = {2.0f * x, 2.0f * y, 0.0f, 2.0f};
    GLint i[4] = {x, y, 0, 1}, i4[4] = {2 * x, 2 * y, 0, 2};
    GLshort s[4] = {(GLshort)x, (GLshort)y, 0, 1}, s4[4] = {(GLshort)(2 * x), (GLshort)(2 * y), 0, 2};
    switch (form % 24) {
    case 0: glVertex2d(x, y); break;
    case 1: glVertex2dv(d); break;
    case 2: glVertex2f((GLfloat)x, (GLfloat)y); break;
    case 3: glVertex2fv(f); break;
    case 4: glVertex2i(x, y); break;
    case 5: glVertex2iv(i); break;
    case 6: glVertex2s((GLshort)x, (GLshort)y); break;
    case 7: glVertex2sv(s); break;
    case 8: glVertex3d(x, y, 0.0); break;
    case 9: glVertex3dv(d); break;
    case 10: glVertex3f((GLfloat)x, (GLfloat)y, 0.0f); break;
    case 11: glVertex3fv(f); break;
    case 12: glVertex3i(x, y, 0); break;
    case 13: glVertex3iv(i); break;
    case 14: glVertex3s((GLshort)x, (GLshort)y, 0); break;
    case 15: glVertex3sv(s); break;
    case 16: glVertex4d(2.0 * x, 2.0 * y, 0.0, 2.0); break;
    case 17: glVertex4dv(d4); break;
    case 18: glVertex4f(2.0f * x, 2.0f * y, 0.0f, 2.0f); break;
    case 19: glVertex4fv(f4); break;
    case 20: glVertex4i(2 * x, 2 * y, 0, 2); break;
    case 21: glVertex4iv(i4); break;
    case 22: glVertex4s((GLshort)(2 * x), (GLshort)(2 * y), 0, 2); break;
    default: glVertex4sv(s4); break;
    }
}

static void texcoord_form(int form)
{
    GLdouble d[4] = {0.25, 0.5, 0.75, 1.0};
    GLfloat f[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    GLint i[4] = {1, 2, 3, 1};
    GLshort s[4] = {1, 2, 3, 1};
    switch (form % 32) {
    case 0: glTexCoord1d(0.5); break;
    case 1: glTexCoord1dv(d); break;
    case 2: glTexCoord1f(0.5f); break;
    case 3: glTexCoord1fv(f); break;
    case 4: glTexCoord1i(1); break;
    case 5: glTexCoord1iv(i); break;
    case 6: glTexCoord1s(1); break;
    case 7: glTexCoord1sv(s); break;
    case 8: glTexCoord2d(0.5, 0.25); break;
    case 9: glTexCoord2dv(d); break;
    case 10: glTexCoord2f(0.5f, 0.25f); break;
    case 11: glTexCoord2fv(f); break;
    case 12: glTexCoord2i(1, 2); break;
    case 13: glTexCoord2iv(i); break;
    case 14: glTexCoord2s(1, 2); break;
    case 15: glTexCoord2sv(s); break;
    case 16: glTexCoord3d(0.5, 0.25, 0.125); break;
    case 17: glTexCoord3dv(d); break;
    case 18: glTexCoord3f(0.5f, 0.25f, 0.125f); break;
    case 19: glTexCoord3fv(f); break;
    case 20: glTexCoord3i(1, 2, 3); break;
    case 21: glTexCoord3iv(i); break;
    case 22: glTexCoord3s(1, 2, 3); break;
    case 23: glTexCoord3sv(s); break;
    case 24: glTexCoord4d(0.5, 0.25, 0.125, 1.0); break;
    case 25: glTexCoord4dv(d); break;
    case 26: glTexCoord4f(0.5f, 0.25f, 0.125f, 1.0f); break;
    case 27: glTexCoord4fv(f); break;
    case 28: glTexCoord4i(1, 2, 3, 1); break;
    case 29: glTexCoord4iv(i); break;
    case 30: glTexCoord4s(1, 2, 3, 1); break;
    default: glTexCoord4sv(s); break;
    }
}

/* colour (r, g, b) in [0,1] given through form `form` */
static void colour_form(int form, float r, float g, float b)
{
    GLbyte bv[4] = {(GLbyte)(r * 127), (GLbyte)(g * 127), (GLbyte)(b * 127), 127};
    GLdouble dv[4] = {r, g, b, 1.0};
    GLfloat fv[4] = {r, g, b, 1.0f};
    GLint iv[4] = {(GLint)(r * (double)INT_MAX), (GLint)(g * (double)INT_MAX), (GLint)(b * (double)INT_MAX), INT_MAX};
    GLshort sv[4] = {(GLshort)(r * 32767), (GLshort)(g * 32767), (GLshort)(b * 32767), 32767};
    GLubyte ubv[4] = {(GLubyte)(r * 255), (GLubyte)(g * 255), (GLubyte)(b * 255), 255};
    GLuint uiv[4] = {(GLuint)(r * (double)UINT_MAX), (GLuint)(g * (double)UINT_MAX), (GLuint)(b * (double)UINT_MAX), UINT_MAX};
    GLushort usv[4] = {(GLushort)(r * 65535), (GLushort)(g * 65535), (GLushort)(b * 65535), 65535};
    switch (form % 32) {
    case 0: glColor3b(bv[0], bv[1], bv[2]); break;
    case 1: glColor3bv(bv); break;
    case 2: glColor3d(dv[0], dv[1], dv[2]); break;
    case 3: glColor3dv(dv); break;
    case 4: glColor3f(fv[0], fv[1], fv[2]); break;
    case 5: glColor3fv(fv); break;
    case 6: glColor3i(iv[0], iv[1], iv[2]); break;
    case 7: glColor3iv(iv); break;
    case 8: glColor3s(sv[0], sv[1], sv[2]); break;
    case 9: glColor3sv(sv); break;
    case 10: glColor3ub(ubv[0], ubv[1], ubv[2]); break;
    case 11: glColor3ubv(ubv); break;
    case 12: glColor3ui(uiv[0], uiv[1], uiv[2]); break;
    case 13: glColor3uiv(uiv); break;
    case 14: glColor3us(usv[0], usv[1], usv[2]); break;
    case 15: glColor3usv(usv); break;
    case 16: glColor4b(bv[0], bv[1], bv[2], bv[3]); break;
    case 17: glColor4bv(bv); break;
    case 18: glColor4d(dv[0], dv[1], dv[2], dv[3]); break;
    case 19: glColor4dv(dv); break;
    case 20: glColor4f(fv[0], fv[1], fv[2], fv[3]); break;
    case 21: glColor4fv(fv); break;
    case 22: glColor4i(iv[0], iv[1], iv[2], iv[3]); break;
    case 23: glColor4iv(iv); break;
    case 24: glColor4s(sv[0], sv[1], sv[2], sv[3]); break;
    case 25: glColor4sv(sv); break;
    case 26: glColor4ub(ubv[0], ubv[1], ubv[2], ubv[3]); break;
    case 27: glColor4ubv(ubv); break;
    case 28: glColor4ui(uiv[0], uiv[1], uiv[2], uiv[3]); break;
    case 29: glColor4uiv(uiv); break;
    case 30: glColor4us(usv[0], usv[1], usv[2], usv[3]); break;
    default: glColor4usv(usv); break;
    }
}

/* normal roughly (nx, ny, nz), |n| <= 1, through form `form` */
static void normal_form(int form, float nx, float ny, float nz)
{
    GLbyte bv[3] = {(GLbyte)(nx * 127), (GLbyte)(ny * 127), (GLbyte)(nz * 127)};
    GLdouble dv[3] = {nx, ny, nz};
    GLfloat fv[3] = {nx, ny, nz};
    GLint iv[3] = {(GLint)(nx * (double)INT_MAX), (GLint)(ny * (double)INT_MAX), (GLint)(nz * (double)INT_MAX)};
    GLshort sv[3] = {(GLshort)(nx * 32767), (GLshort)(ny * 32767), (GLshort)(nz * 32767)};
    switch (form % 10) {
    case 0: glNormal3b(bv[0], bv[1], bv[2]); break;
    case 1: glNormal3bv(bv); break;
    case 2: glNormal3d(dv[0], dv[1], dv[2]); break;
    case 3: glNormal3dv(dv); break;
    case 4: glNormal3f(fv[0], fv[1], fv[2]); break;
    case 5: glNormal3fv(fv); break;
    case 6: glNormal3i(iv[0], iv[1], iv[2]); break;
    case 7: glNormal3iv(iv); break;
    case 8: glNormal3s(sv[0], sv[1], sv[2]); break;
    default: glNormal3sv(sv); break;
    }
}

void init(void)
{
    GLint light_pos[] = {-1, 2, 3, 0};
    GLint half_grey[] = {INT_MAX / 2, INT_MAX / 2, INT_MAX / 2, INT_MAX};
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat model_ambient[] = {0.15f, 0.15f, 0.15f, 1.0f};
    GLint mat_specular[] = {INT_MAX / 4, INT_MAX / 4, INT_MAX / 4, INT_MAX};
    GLfloat mat_diffuse[] = {0.9f, 0.75f, 0.35f, 1.0f};

    glClearColor(0.1, 0.1, 0.1, 0.0);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightiv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightiv(GL_LIGHT0, GL_SPECULAR, half_grey);
    glLighti(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, 0.0f);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_diffuse);
    glMaterialiv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMateriali(GL_FRONT, GL_SHININESS, 8);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
}

void display(void)
{
    int k;
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glDisable(GL_LIGHTING);
    for (k = 0; k < 32; k++) {
        int col = k % 8, row = k / 8;
        int x0 = 6 + 49 * col, y0 = 296 - 46 * (row + 1);
        float r = (col + 1) / 8.0f, g = (row + 1) / 4.0f, b = 1.0f - col / 8.0f;
        colour_form(k, r, g, b);
        glBegin(GL_QUADS);
        texcoord_form(k);
        vertex_form(k, x0, y0);
        vertex_form(k, x0 + 43, y0);
        texcoord_form(k + 7);
        vertex_form(k, x0 + 43, y0 + 40);
        vertex_form(k, x0, y0 + 40);
        glEnd();
    }

    glEnable(GL_LIGHTING);
    for (k = 0; k < 10; k++) {
        int col = k % 5, row = k / 5;
        int x0 = 10 + 78 * col, y0 = 100 - 50 * (row + 1) + 4;
        float nx = -0.6f + 0.3f * col, ny = row ? 0.45f : -0.35f;
        glBegin(GL_QUADS);
        normal_form(k, nx, ny, 0.7f);
        glVertex2i(x0, y0);
        glVertex2i(x0 + 70, y0);
        normal_form(k, nx + 0.2f, ny + 0.2f, 0.7f);
        glVertex2i(x0 + 70, y0 + 44);
        glVertex2i(x0, y0 + 44);
        glEnd();
    }

    glutSwapBuffers();
}

void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 400.0, 0.0, 300.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowPosition(100, 100);
    glutInitWindowSize(400, 300);
    glutCreateWindow("Attribute forms");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
