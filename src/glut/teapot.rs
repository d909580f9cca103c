//! Newell's teaset (teapot, teacup, teaspoon) as freeglut 3.4 draws it (`fg_teapot.c`).
//!
//! freeglut evaluates the bicubic Bézier patches itself (no GL evaluators) on a fixed grid,
//! 8 x 8 points per patch for the solid shapes and 10 x 10 for the wire ones, all in
//! `GLfloat`, and draws:
//!
//! * solid: one `glDrawElements(GL_TRIANGLES)` over every patch, each grid square as the
//!   triangles `(r,c) (r+1,c) (r+1,c+1)` and `(r,c) (r+1,c+1) (r,c+1)`, with texture
//!   coordinates `(r/(n-1), c/(n-1))`;
//! * wire: `GL_LINE_STRIP`s of `n` points, first along the rows' direction for every
//!   patch (constant column), then along the columns' (constant row).
//!
//! The control points are turned into freeglut's frame as they are read:
//! `(x, (z - z_offset), -y) * scale / 2`. The teapot and teacup's first six input patches
//! are drawn four times, rotated about y by 0, 90, 180 and 270 degrees; the others twice,
//! as given and mirrored in z (rows reversed to keep the winding). The teaspoon's are
//! drawn once. Normals are the cross product of the two tangents, normalized; the teapot's
//! lid top (patch 3) and bottom centre (patch 5) have their degenerate first row replaced
//! by (0, 1, 0) and (0, -1, 0).
//!
//! As freeglut says in its header: front faces of the teaset are wound *clockwise*.
//! freeglut changes no GL state around the draw (no `glFrontFace`).
//!
//! Every operation is done in f32 in freeglut's order (the square root in f64, as C's
//! `sqrt` of a float sum), so the vertices come out bit for bit as freeglut's.

use super::shapes::Batch;
use super::teapot_data as data;
use crate::gl_enums as gl;

/// Grid points per patch side (`GLUT_SOLID_N_SUBDIV`, `GLUT_WIRE_N_SUBDIV`).
const SOLID_N: usize = 8;
const WIRE_N: usize = 10;

/// One of the three objects: its data and how freeglut calls `fghTeaset` for it.
struct Teaset {
    points: &'static [[f32; 3]],
    patches: &'static [[u8; 16]],
    /// The teapot's lid and bottom normal fixes.
    normal_fix: bool,
    /// Rotate the first six patches into four quadrants and mirror the rest.
    rot_flip: bool,
    z_offset: f32,
    /// Divides the size (the teacup and teaspoon are drawn at `size / 2.5`).
    size_div: f32,
}

const TEAPOT: Teaset = Teaset {
    points: &data::TEAPOT_POINTS,
    patches: &data::TEAPOT_PATCHES,
    normal_fix: true,
    rot_flip: true,
    z_offset: 1.575,
    size_div: 1.0,
};
const TEACUP: Teaset = Teaset {
    points: &data::TEACUP_POINTS,
    patches: &data::TEACUP_PATCHES,
    normal_fix: false,
    rot_flip: true,
    z_offset: 1.5121,
    size_div: 2.5,
};
const TEASPOON: Teaset = Teaset {
    points: &data::TEASPOON_POINTS,
    patches: &data::TEASPOON_PATCHES,
    normal_fix: false,
    rot_flip: false,
    z_offset: -0.0315,
    size_div: 2.5,
};

/// freeglut's `bernstein3`: the cubic Bernstein polynomial `i` and its derivative at `x`.
fn bernstein3(i: usize, x: f32) -> (f32, f32) {
    let invx = 1.0f32 - x;
    match i {
        0 => {
            let t = invx * invx;
            (invx * t, -3.0 * t)
        }
        1 => {
            let t = invx * invx;
            (3.0 * x * t, 3.0 * t - 6.0 * x * invx)
        }
        2 => {
            let t = x * x;
            (3.0 * t * invx, 6.0 * x * invx - 3.0 * t)
        }
        _ => {
            let t = x * x;
            (x * t, 3.0 * t)
        }
    }
}

/// freeglut's `pregenBernstein`: the polynomials and derivatives at `s / (n - 1)`.
fn bernstein_table(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut b0 = vec![[0.0f32; 4]; n];
    let mut b1 = vec![[0.0f32; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        for i in 0..4 {
            (b0[s][i], b1[s][i]) = bernstein3(i, x);
        }
    }
    (b0, b1)
}

/// The 4x4 control points of input patch `p`, in freeglut's frame at `scale`.
fn control_points(set: &Teaset, p: usize, scale: f32) -> [[[f32; 3]; 4]; 4] {
    let mut cp = [[[0.0f32; 3]; 4]; 4];
    for (i, &k) in set.patches[p].iter().enumerate() {
        let c = set.points[usize::from(k)];
        cp[i / 4][i % 4] = [
            c[0] * scale / 2.0,
            (c[2] - set.z_offset) * scale / 2.0,
            -c[1] * scale / 2.0,
        ];
    }
    cp
}

/// freeglut's `evalBezierWithNorm` for one patch: `n * n` points, row `u` by column `v`,
/// with their unit normals.
fn eval_patch(
    cp: &[[[f32; 3]; 4]; 4],
    b0: &[[f32; 4]],
    b1: &[[f32; 4]],
    n: usize,
) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let mut verts = Vec::with_capacity(n * n);
    let mut norms = Vec::with_capacity(n * n);
    for u in 0..n {
        for v in 0..n {
            let mut p = [0.0f32; 3];
            let mut tan1 = [0.0f32; 3];
            let mut tan2 = [0.0f32; 3];
            for i in 0..4 {
                let mut v0 = [0.0f32; 3];
                let mut v1 = [0.0f32; 3];
                for j in 0..4 {
                    for k in 0..3 {
                        v0[k] += b0[v][j] * cp[i][j][k];
                        v1[k] += b1[v][j] * cp[i][j][k];
                    }
                }
                for k in 0..3 {
                    p[k] += b0[u][i] * v0[k];
                    tan1[k] += b0[u][i] * v1[k];
                    tan2[k] += b1[u][i] * v0[k];
                }
            }
            let mut nm = [
                tan1[1] * tan2[2] - tan1[2] * tan2[1],
                tan1[2] * tan2[0] - tan1[0] * tan2[2],
                tan1[0] * tan2[1] - tan1[1] * tan2[0],
            ];
            let len = f64::from(nm[0] * nm[0] + nm[1] * nm[1] + nm[2] * nm[2]).sqrt() as f32;
            for c in &mut nm {
                *c /= len;
            }
            verts.push(p);
            norms.push(nm);
        }
    }
    (verts, norms)
}

/// freeglut's `rotOrReflect`: the copies of one evaluated patch (`flag` 4: the patch and its
/// rotations about y by 90, 180, 270 degrees; 2: the patch and its mirror in z, rows
/// reversed; 1: the patch alone), appended to `out`.
fn rot_or_reflect(flag: u32, n: usize, vals: &[[f32; 3]], out: &mut Vec<[f32; 3]>) {
    out.extend_from_slice(vals);
    match flag {
        4 => {
            out.extend(vals.iter().map(|v| [v[2], v[1], -v[0]]));
            out.extend(vals.iter().map(|v| [-v[0], v[1], -v[2]]));
            out.extend(vals.iter().map(|v| [-v[2], v[1], v[0]]));
        }
        2 => {
            for u in 0..n {
                let row = &vals[(n - u - 1) * n..(n - u) * n];
                out.extend(row.iter().map(|v| [v[0], v[1], -v[2]]));
            }
        }
        _ => {}
    }
}

/// freeglut's `fghTeaset`: every patch's grid points and normals, in drawing order.
///
/// freeglut computes the normals once, at the first call, with that call's scale, and
/// keeps them; they are scale-free up to rounding, so here they come from this call's
/// scale, or from scale 1 when this one is 0 or not finite (freeglut's would be NaN).
fn grid(set: &Teaset, scale: f32, n: usize) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let (b0, b1) = bernstein_table(n);
    let norm_scale = if scale.is_finite() && scale != 0.0 {
        scale
    } else {
        1.0
    };
    let mut verts = Vec::new();
    let mut norms = Vec::new();
    for p in 0..set.patches.len() {
        let flag = if !set.rot_flip {
            1
        } else if p < 6 {
            4
        } else {
            2
        };
        let normal_fix = match (set.normal_fix, p) {
            (true, 3) => 1.0,
            (true, 5) => -1.0,
            _ => 0.0,
        };
        let cp = control_points(set, p, scale);
        let (v, mut nm) = eval_patch(&cp, &b0, &b1, n);
        if norm_scale != scale {
            nm = eval_patch(&control_points(set, p, norm_scale), &b0, &b1, n).1;
        }
        if normal_fix != 0.0 {
            for x in &mut nm[..n] {
                *x = [0.0, normal_fix, 0.0];
            }
        }
        rot_or_reflect(flag, n, &v, &mut verts);
        rot_or_reflect(flag, n, &nm, &mut norms);
    }
    (verts, norms)
}

/// The size freeglut's entry point hands `fghTeaset`: `(GLfloat)size`, divided in float
/// for the teacup and teaspoon.
fn scale_of(set: &Teaset, size: f64) -> f32 {
    let s = size as f32;
    if set.size_div == 1.0 {
        s
    } else {
        s / set.size_div
    }
}

fn solid(set: &Teaset, size: f64) -> Vec<Batch> {
    let n = SOLID_N;
    let (verts, norms) = grid(set, scale_of(set, size), n);
    let patches = verts.len() / (n * n);
    let tex: Vec<[f32; 2]> = (0..n)
        .flat_map(|r| {
            (0..n).map(move |c| [r as f32 / (n as f32 - 1.0), c as f32 / (n as f32 - 1.0)])
        })
        .collect();
    let count = patches * (n - 1) * (n - 1) * 6;
    let mut b = Batch {
        mode: gl::TRIANGLES,
        vertices: Vec::with_capacity(count),
        normals: Vec::with_capacity(count),
        texcoords: Vec::with_capacity(count),
    };
    for p in 0..patches {
        let idx = p * n * n;
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let row1 = idx + r * n + c;
                let row2 = row1 + n;
                for k in [row1, row2, row2 + 1, row1, row2 + 1, row1 + 1] {
                    b.vertices.push(verts[k]);
                    b.normals.push(norms[k]);
                    b.texcoords.push(tex[k - idx]);
                }
            }
        }
    }
    vec![b]
}

fn wire(set: &Teaset, size: f64) -> Vec<Batch> {
    let n = WIRE_N;
    let (verts, norms) = grid(set, scale_of(set, size), n);
    let patches = verts.len() / (n * n);
    let strip = |ks: &mut dyn Iterator<Item = usize>| {
        let (vertices, normals) = ks.map(|k| (verts[k], norms[k])).unzip();
        Batch {
            mode: gl::LINE_STRIP,
            vertices,
            normals,
            texcoords: Vec::new(),
        }
    };
    let mut out = Vec::with_capacity(patches * n * 2);
    for p in 0..patches {
        let idx = p * n * n;
        for c in 0..n {
            out.push(strip(&mut (0..n).map(|r| idx + r * n + c)));
        }
    }
    for p in 0..patches {
        let idx = p * n * n;
        for r in 0..n {
            out.push(strip(&mut (0..n).map(|c| idx + r * n + c)));
        }
    }
    out
}

/// `glutSolidTeapot`: 32 patches of 8 x 8 points, 3136 triangles.
pub fn solid_teapot(size: f64) -> Vec<Batch> {
    solid(&TEAPOT, size)
}
/// `glutWireTeapot`: 32 patches, 640 line strips of 10 points.
pub fn wire_teapot(size: f64) -> Vec<Batch> {
    wire(&TEAPOT, size)
}
/// `glutSolidTeacup`: 26 patches of 8 x 8 points (freeglut scales by `size / 2.5`).
pub fn solid_teacup(size: f64) -> Vec<Batch> {
    solid(&TEACUP, size)
}
/// `glutWireTeacup`: 26 patches, 520 line strips of 10 points.
pub fn wire_teacup(size: f64) -> Vec<Batch> {
    wire(&TEACUP, size)
}
/// `glutSolidTeaspoon`: 16 patches of 8 x 8 points (freeglut scales by `size / 2.5`).
pub fn solid_teaspoon(size: f64) -> Vec<Batch> {
    solid(&TEASPOON, size)
}
/// `glutWireTeaspoon`: 16 patches, 320 line strips of 10 points.
pub fn wire_teaspoon(size: f64) -> Vec<Batch> {
    wire(&TEASPOON, size)
}
