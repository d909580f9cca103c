/*
 * shape_hashes.c: what the system's freeglut sends for each GLUT shape, hashed.
 *
 *   cc scripts/mesa-reference/shape_hashes.c -o /tmp/shape_hashes -lglut -lGL
 *   xvfb-run -a /tmp/shape_hashes [NAME]      # DUMP=1 also prints every vertex
 *
 * The program defines glVertexPointer, glNormalPointer, glTexCoordPointer,
 * glEnableClientState, glDisableClientState, glDrawArrays and glDrawElements itself,
 * so freeglut's calls land here instead of in libGL. For each shape it prints the
 * number of vertices drawn and an FNV-1a hash over 32-bit words: per draw call the
 * mode (+0x1000) and count, then per vertex the position and normal bits (and the
 * texture coordinates while GL_TEXTURE_COORD_ARRAY is on). src/glut/shapes.rs's
 * matches_freeglut_draw_calls test holds the values (freeglut 3.4.0). Run one NAME
 * per process for the teaset at sizes other than 1: freeglut keeps the normals of
 * its first call.
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>
#include <stdint.h>
static const float *vp, *np, *tp; static int tex_on;
static uint64_t h; static long count;
static void mix(uint32_t x){ h ^= x; h *= 1099511628211ULL; }
static void emit(unsigned mode, int k){
  uint32_t b[8]; memcpy(b, vp+3*k, 12); memcpy(b+3, np+3*k, 12);
  for(int i=0;i<6;i++) mix(b[i]);
  if(tex_on){ memcpy(b+6, tp+2*k, 8); mix(b[6]); mix(b[7]); }
  count++;
  if(getenv("DUMP")) printf("%u %08x %08x %08x %08x %08x %08x\n", mode, b[0],b[1],b[2],b[3],b[4],b[5]);
}
void glVertexPointer(GLint s, GLenum t, GLsizei st, const void *p){ vp=p; }
void glNormalPointer(GLenum t, GLsizei st, const void *p){ np=p; }
void glTexCoordPointer(GLint s, GLenum t, GLsizei st, const void *p){ tp=p; }
void glEnableClientState(GLenum a){ if(a==GL_TEXTURE_COORD_ARRAY) tex_on=1; }
void glDisableClientState(GLenum a){ if(a==GL_TEXTURE_COORD_ARRAY) tex_on=0; }
void glDrawArrays(GLenum m, GLint first, GLsizei n){ mix(0x1000+m); mix(n); for(int i=0;i<n;i++) emit(m, first+i); }
void glDrawElements(GLenum m, GLsizei n, GLenum t, const void *ix){ const GLushort *u=ix; mix(0x1000+m); mix(n); for(int i=0;i<n;i++) emit(m, u[i]); }
#define RUN(name, call) do { h=14695981039346656037ULL; count=0; call; printf("%s %ld %016llx\n", name, count, (unsigned long long)h); } while(0)
int main(int argc, char **argv){
  glutInit(&argc, argv);
  double off[3] = {0.25, -0.5, 0.125};
  const char *only = argc > 1 ? argv[1] : 0;
#define R(name, call) if(!only || !strcmp(only,name)) RUN(name, call)
  R("solid_teapot_1", glutSolidTeapot(1));
  R("solid_teapot_0.75", glutSolidTeapot(0.75));
  R("wire_teapot_1", glutWireTeapot(1));
  R("solid_teacup_1", glutSolidTeacup(1));
  R("wire_teacup_0.6", glutWireTeacup(0.6));
  R("solid_teaspoon_1", glutSolidTeaspoon(1));
  R("wire_teaspoon_1.5", glutWireTeaspoon(1.5));
  R("solid_tetrahedron", glutSolidTetrahedron());
  R("wire_tetrahedron", glutWireTetrahedron());
  R("solid_octahedron", glutSolidOctahedron());
  R("wire_octahedron", glutWireOctahedron());
  R("solid_dodecahedron", glutSolidDodecahedron());
  R("wire_dodecahedron", glutWireDodecahedron());
  R("solid_icosahedron", glutSolidIcosahedron());
  R("wire_icosahedron", glutWireIcosahedron());
  R("solid_rhombic", glutSolidRhombicDodecahedron());
  R("wire_rhombic", glutWireRhombicDodecahedron());
  R("solid_sponge_3", glutSolidSierpinskiSponge(3, off, 1.3));
  R("wire_sponge_2", glutWireSierpinskiSponge(2, off, 0.7));
  R("solid_cylinder", glutSolidCylinder(0.5, 1.5, 7, 3));
  R("wire_cylinder", glutWireCylinder(0.5, 1.5, 7, 3));
  return 0;
}
