//! GLUT's round and box shapes, vertex for vertex as freeglut 3.4 builds them.
//!
//! freeglut 3.4.0 (`src/fg_geometry.c`) makes each shape in two steps:
//!
//! 1. It fills one array of distinct vertex/normal pairs, all in `GLfloat`,
//!    from lookup tables of sines and cosines (`fghCircleTable`).
//! 2. It builds `GLushort` index lists and, on the fixed-function path
//!    (`fghDrawGeometrySolid11` / `fghDrawGeometryWire11`), sends them with
//!    `glVertexPointer` + `glNormalPointer` and one `glDrawElements` for each
//!    strip or loop (`glDrawArrays` for the cube).
//!
//! Here step 1 works the same way in `f32`, with the same operations in the
//! same order, so the values come out bit for bit the same. Where freeglut
//! calls the C library's double `sin`/`cos`/`sqrt`, we call them too
//! (`f64::sin` and the others use the same system libm). Each draw call
//! becomes one [`Batch`], already expanded by its index list and in
//! submission order. Indices are cut to 16 bits as freeglut's `GLushort`
//! lists cut them, so even past 65535 vertices (where freeglut warns
//! "indices will wrap") the output is what freeglut would draw.
//!
//! These functions are pure geometry: they don't touch any GL state.
//! freeglut's optional normal display (`GLUT_GEOMETRY_VISUALIZE_NORMALS`)
//! and its GL 2.0 attribute path are left to the caller.

use crate::gl_enums as gl;

/// One primitive submission: what freeglut sends as one
/// `glDrawElements`/`glDrawArrays` (or `glBegin`/`glEnd`).
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// The GL primitive, e.g. [`gl::TRIANGLE_STRIP`].
    pub mode: u32,
    /// Positions in submission order.
    pub vertices: Vec<[f32; 3]>,
    /// One normal for each vertex (same length as `vertices`).
    pub normals: Vec<[f32; 3]>,
    /// Texture coordinates, one for each vertex, or empty: freeglut sends them only for
    /// the solid teapot, teacup and teaspoon (`glTexCoordPointer`).
    pub texcoords: Vec<[f32; 2]>,
}

/// Largest number of vertices one shape call may emit (all its batches
/// together). freeglut has no cap of its own. It builds everything and
/// leaves its 16-bit indices to wrap past 65535 distinct vertices, and for
/// very large counts its `int` sizes overflow (undefined behaviour) or
/// `malloc` fails and it exits. We go 16 times past the 16-bit limit and
/// draw nothing beyond that. At this cap a shape takes about 50 MB.
pub const MAX_EMITTED_VERTICES: i64 = 1 << 21;

/// freeglut's distinct vertex/normal arrays (what it hands to
/// `glVertexPointer`/`glNormalPointer`).
struct Mesh {
    v: Vec<[f32; 3]>,
    n: Vec<[f32; 3]>,
}

impl Mesh {
    fn with_capacity(count: i64) -> Mesh {
        let c = usize::try_from(count).unwrap_or(0);
        Mesh {
            v: Vec::with_capacity(c),
            n: Vec::with_capacity(c),
        }
    }

    fn push(&mut self, v: [f32; 3], n: [f32; 3]) {
        self.v.push(v);
        self.n.push(n);
    }

    /// One `glDrawElements(mode, ..., GL_UNSIGNED_SHORT, ...)`. The indices
    /// are worked out in wide integers and then cut to 16 bits, as storing
    /// them in freeglut's `GLushort` arrays does.
    fn elements(&self, mode: u32, indices: impl IntoIterator<Item = i64>) -> Batch {
        let iter = indices.into_iter();
        let hint = iter.size_hint().0;
        let mut b = Batch {
            mode,
            vertices: Vec::with_capacity(hint),
            normals: Vec::with_capacity(hint),
            texcoords: Vec::new(),
        };
        for i in iter {
            let k = usize::from(i as u16);
            // By construction every cut index is below the vertex count; a
            // missing one would mean a bug here, so emit a zero rather than
            // panic.
            b.vertices.push(self.v.get(k).copied().unwrap_or_default());
            b.normals.push(self.n.get(k).copied().unwrap_or_default());
        }
        b
    }
}

/// True when a shape would go past [`MAX_EMITTED_VERTICES`], counting
/// either its distinct vertices or the vertices it emits.
fn too_big(distinct: i64, emitted: i64) -> bool {
    !(0..=MAX_EMITTED_VERTICES).contains(&distinct)
        || !(0..=MAX_EMITTED_VERTICES).contains(&emitted)
}

/// freeglut's `fghCircleTable`: `|n| + 1` samples of sine and cosine around
/// a full circle (a half circle if `half`), going the other way for a
/// negative `n`. The last sample repeats the first (full circle) or is
/// exactly (sin, cos) = (0, -1) (half circle).
///
/// The arithmetic follows freeglut's: the step angle is a `GLfloat`,
/// `(1 or 2) * (float)M_PI / (float)n`; sample `i` is `(float)sin(angle * i)`
/// with the product in float and `sin` in double.
fn circle_table(n: i32, half: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let turns: f32 = if half { 1.0 } else { 2.0 };
    let angle: f32 = turns * std::f64::consts::PI as f32 / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0.0f32; size + 1];
    let mut cos = vec![0.0f32; size + 1];
    sin[0] = 0.0;
    cos[0] = 1.0;
    for i in 1..size {
        let a = f64::from(angle * i as f32);
        sin[i] = a.sin() as f32;
        cos[i] = a.cos() as f32;
    }
    // For n == 0 (no caller passes it) this overwrites the only sample, as
    // in freeglut.
    if half {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (sin, cos)
}

/// `0, 1, ..., count - 1, 0`: the positions around a ring, going back to the
/// first one to close it, as freeglut's strips do.
fn closed_ring(count: i64) -> impl Iterator<Item = i64> {
    (0..=count).map(move |j| if j == count { 0 } else { j })
}

// ---------------------------------------------------------------------------
// Sphere
// ---------------------------------------------------------------------------

/// freeglut's `fghGenerateSphere` (the radius already cut to `GLfloat`).
/// Vertex 0 is the north pole (0, 0, r). Rings `i = 1 .. stacks-1` follow,
/// going down, `slices` vertices each; within a ring the angle goes
/// clockwise seen from +z (the table is built for `-slices`). The south
/// pole (0, 0, -r) comes last. The normal is the unit-circle point
/// `(x, y, z)` and the vertex is `(x*r, y*r, z*r)`, all in f32.
fn sphere_mesh(radius: f32, slices: i32, stacks: i32) -> Mesh {
    let (sin1, cos1) = circle_table(-slices, false);
    let (sin2, cos2) = circle_table(stacks, true);
    let mut m = Mesh::with_capacity(i64::from(slices) * i64::from(stacks - 1) + 2);
    m.push([0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let x = cos1[j] * sin2[i];
            let y = sin1[j] * sin2[i];
            let z = cos2[i];
            m.push([x * radius, y * radius, z * radius], [x, y, z]);
        }
    }
    m.push([0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    m
}

/// Sphere arguments freeglut draws something for. freeglut itself returns
/// for `slices == 0 || stacks < 2`. Negative `slices` slip past its check
/// into undefined behaviour (a negative `malloc` size or a heap overrun),
/// so we draw nothing for them.
fn sphere_ok(slices: i32, stacks: i32) -> bool {
    slices >= 1 && stacks >= 2
}

/// `glutSolidSphere`: `stacks` triangle strips of `2 * (slices + 1)`
/// vertices, from the north cap down to the south cap.
///
/// * North cap: `ring1[j], pole` for `j = 0..slices`, then `ring1[0], pole`.
/// * Band between ring `k` and ring `k+1` (k = 1 ..= stacks-2):
///   `ring(k+1)[j], ring(k)[j]`, closed with `ring(k+1)[0], ring(k)[0]`.
/// * South cap: `south, ring(last)[j]`, closed with `south, ring(last)[0]`.
///
/// Every other triangle of a cap strip has zero area (it uses the pole
/// twice), exactly as in freeglut.
pub fn solid_sphere(radius: f64, slices: i32, stacks: i32) -> Vec<Batch> {
    if !sphere_ok(slices, stacks) {
        return Vec::new();
    }
    let (s, t) = (i64::from(slices), i64::from(stacks));
    let n_vert = s * (t - 1) + 2;
    if too_big(n_vert, (s + 1) * 2 * t) {
        return Vec::new();
    }
    let m = sphere_mesh(radius as f32, slices, stacks);
    let south = n_vert - 1;
    let mut out = Vec::with_capacity(stacks as usize);
    out.push(m.elements(gl::TRIANGLE_STRIP, closed_ring(s).flat_map(|j| [j + 1, 0])));
    for i in 0..t - 2 {
        let offset = 1 + i * s;
        out.push(m.elements(
            gl::TRIANGLE_STRIP,
            closed_ring(s).flat_map(move |j| [offset + j + s, offset + j]),
        ));
    }
    let offset = 1 + (t - 2) * s;
    out.push(m.elements(
        gl::TRIANGLE_STRIP,
        closed_ring(s).flat_map(move |j| [south, offset + j]),
    ));
    out
}

/// `glutWireSphere`: first `slices` line strips (meridians) of `stacks + 1`
/// vertices each, running north pole, ring 1, ..., last ring, south pole.
/// Then `stacks - 1` line loops (parallels), one for each ring from north
/// to south, `slices` vertices each.
pub fn wire_sphere(radius: f64, slices: i32, stacks: i32) -> Vec<Batch> {
    if !sphere_ok(slices, stacks) {
        return Vec::new();
    }
    let (s, t) = (i64::from(slices), i64::from(stacks));
    let n_vert = s * (t - 1) + 2;
    if too_big(n_vert, s * (t + 1) + (t - 1) * s) {
        return Vec::new();
    }
    let m = sphere_mesh(radius as f32, slices, stacks);
    let south = n_vert - 1;
    let mut out = Vec::with_capacity((slices + stacks - 1) as usize);
    for i in 0..s {
        let meridian = std::iter::once(0)
            .chain((0..t - 1).map(move |j| 1 + i + j * s))
            .chain(std::iter::once(south));
        out.push(m.elements(gl::LINE_STRIP, meridian));
    }
    for i in 0..t - 1 {
        out.push(m.elements(gl::LINE_LOOP, (0..s).map(move |j| 1 + i * s + j)));
    }
    out
}

// ---------------------------------------------------------------------------
// Cone
// ---------------------------------------------------------------------------

/// freeglut's `fghGenerateCone` (base and height already cut to `GLfloat`).
/// Vertex 0 is the base centre (0, 0, 0) and `slices` base-rim vertices
/// follow, all with normal (0, 0, -1). Then come `stacks + 1` side rings
/// from z = 0 up to the apex, each `(cos*r, sin*r, z)` with normal
/// `(cos*cosn, sin*cosn, sinn)`. z and r change by adding `height/stacks`
/// and subtracting `base/stacks` in f32 after each ring (so the top ring's
/// radius is whatever that leaves, about 0). The normal factors are
/// `(float)(h / sqrt(h*h + b*b))` and `(float)(b / sqrt(h*h + b*b))`: the
/// squares and their sum in float, the square root and division in double.
fn cone_mesh(base: f32, height: f32, slices: i32, stacks: i32) -> Mesh {
    let mut z = 0.0f32;
    let mut r = base;
    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    let hyp = f64::from(height * height + base * base).sqrt();
    let cosn = (f64::from(height) / hyp) as f32;
    let sinn = (f64::from(base) / hyp) as f32;
    let (sin, cos) = circle_table(-slices, false);
    let mut m = Mesh::with_capacity(i64::from(slices) * i64::from(stacks + 2) + 1);
    m.push([0.0, 0.0, z], [0.0, 0.0, -1.0]);
    for j in 0..slices as usize {
        m.push([cos[j] * r, sin[j] * r, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            m.push(
                [cos[j] * r, sin[j] * r, z],
                [cos[j] * cosn, sin[j] * cosn, sinn],
            );
        }
        z += z_step;
        r -= r_step;
    }
    m
}

/// freeglut returns for `slices == 0 || stacks < 1`; negative `slices` is
/// undefined behaviour there, and nothing here.
fn cone_ok(slices: i32, stacks: i32) -> bool {
    slices >= 1 && stacks >= 1
}

/// `glutSolidCone`: `stacks + 1` triangle strips of `2 * (slices + 1)`
/// vertices. The first closes the base: `centre, rim[j]` for `j = 0..slices`,
/// then `centre, rim[0]`. Then one strip for each band between side rings
/// `k` and `k+1` (k = 0 .. stacks-1, from the base up):
/// `ring(k)[j], ring(k+1)[j]`, closed with `ring(k)[0], ring(k+1)[0]`.
pub fn solid_cone(base: f64, height: f64, slices: i32, stacks: i32) -> Vec<Batch> {
    if !cone_ok(slices, stacks) {
        return Vec::new();
    }
    let (s, t) = (i64::from(slices), i64::from(stacks));
    if too_big(s * (t + 2) + 1, (s + 1) * 2 * (t + 1)) {
        return Vec::new();
    }
    let m = cone_mesh(base as f32, height as f32, slices, stacks);
    let mut out = Vec::with_capacity(stacks as usize + 1);
    out.push(m.elements(gl::TRIANGLE_STRIP, closed_ring(s).flat_map(|j| [0, j + 1])));
    for i in 0..t {
        let offset = 1 + (i + 1) * s;
        out.push(m.elements(
            gl::TRIANGLE_STRIP,
            closed_ring(s).flat_map(move |j| [offset + j, offset + j + s]),
        ));
    }
    out
}

/// `glutWireCone`: first one `GL_LINES` batch of `2 * slices` vertices, the
/// slant lines from the bottom side ring to the apex ring in slice order.
/// Then `stacks` line loops of `slices` vertices, one for each side ring
/// from the base up, leaving out the apex ring. There's no line across the
/// base.
pub fn wire_cone(base: f64, height: f64, slices: i32, stacks: i32) -> Vec<Batch> {
    if !cone_ok(slices, stacks) {
        return Vec::new();
    }
    let (s, t) = (i64::from(slices), i64::from(stacks));
    if too_big(s * (t + 2) + 1, 2 * s + t * s) {
        return Vec::new();
    }
    let m = cone_mesh(base as f32, height as f32, slices, stacks);
    let mut out = Vec::with_capacity(stacks as usize + 1);
    out.push(m.elements(
        gl::LINES,
        (0..s).flat_map(move |i| [1 + i + s, 1 + i + (t + 1) * s]),
    ));
    for i in 0..t {
        let offset = 1 + (i + 1) * s;
        out.push(m.elements(gl::LINE_LOOP, (0..s).map(move |j| offset + j)));
    }
    out
}

// ---------------------------------------------------------------------------
// Cylinder (freeglut extension: glutSolidCylinder / glutWireCylinder)
// ---------------------------------------------------------------------------

/// freeglut's `fghGenerateCylinder` (radius and height already cut to
/// `GLfloat`). Vertex 0 is the bottom centre (0, 0, 0) and `slices`
/// bottom-rim vertices follow, with normal (0, 0, -1). Then come
/// `stacks + 1` side rings, with normal `(cos, sin, 0)` and z advanced by
/// `height/stacks` in f32 after each ring. Then `slices` top-rim vertices
/// with normal (0, 0, 1), at the z left after subtracting one step back.
/// Last is the top centre (0, 0, height).
fn cylinder_mesh(radius: f32, height: f32, slices: i32, stacks: i32) -> Mesh {
    let z_step = height / stacks as f32;
    let (sin, cos) = circle_table(-slices, false);
    let mut m = Mesh::with_capacity(i64::from(slices) * i64::from(stacks + 3) + 2);
    let mut z = 0.0f32;
    m.push([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    for j in 0..slices as usize {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, -1.0]);
    }
    for _ in 0..=stacks {
        for j in 0..slices as usize {
            m.push([cos[j] * radius, sin[j] * radius, z], [cos[j], sin[j], 0.0]);
        }
        z += z_step;
    }
    z -= z_step;
    for j in 0..slices as usize {
        m.push([cos[j] * radius, sin[j] * radius, z], [0.0, 0.0, 1.0]);
    }
    m.push([0.0, 0.0, height], [0.0, 0.0, 1.0]);
    m
}

/// `glutSolidCylinder`: `stacks + 2` triangle strips of `2 * (slices + 1)`.
/// The first is the bottom cap (`centre, rim[j]`), then the side bands from
/// the bottom up (`ring(k)[j], ring(k+1)[j]`), then the top cap
/// (`toprim[j], top centre`). Each closes by repeating its first pair.
pub fn solid_cylinder(radius: f64, height: f64, slices: i32, stacks: i32) -> Vec<Batch> {
    if !cone_ok(slices, stacks) {
        return Vec::new();
    }
    let (s, t) = (i64::from(slices), i64::from(stacks));
    let n_vert = s * (t + 3) + 2;
    if too_big(n_vert, (s + 1) * 2 * (t + 2)) {
        return Vec::new();
    }
    let m = cylinder_mesh(radius as f32, height as f32, slices, stacks);
    let mut out = Vec::with_capacity(stacks as usize + 2);
    out.push(m.elements(gl::TRIANGLE_STRIP, closed_ring(s).flat_map(|j| [0, j + 1])));
    for i in 0..t {
        let offset = 1 + (i + 1) * s;
        out.push(m.elements(
            gl::TRIANGLE_STRIP,
            closed_ring(s).flat_map(move |j| [offset + j, offset + j + s]),
        ));
    }
    let offset = 1 + (t + 2) * s;
    let top = n_vert - 1;
    out.push(m.elements(
        gl::TRIANGLE_STRIP,
        closed_ring(s).flat_map(move |j| [offset + j, top]),
    ));
    out
}

/// `glutWireCylinder`: one `GL_LINES` batch of `2 * slices` vertices (the
/// vertical lines, bottom side ring to top side ring), then `stacks + 1`
/// line loops, one for each side ring from the bottom up.
pub fn wire_cylinder(radius: f64, height: f64, slices: i32, stacks: i32) -> Vec<Batch> {
    if !cone_ok(slices, stacks) {
        return Vec::new();
    }
    let (s, t) = (i64::from(slices), i64::from(stacks));
    if too_big(s * (t + 3) + 2, 2 * s + (t + 1) * s) {
        return Vec::new();
    }
    let m = cylinder_mesh(radius as f32, height as f32, slices, stacks);
    let mut out = Vec::with_capacity(stacks as usize + 2);
    out.push(m.elements(
        gl::LINES,
        (0..s).flat_map(move |i| [1 + i + s, 1 + i + (t + 1) * s]),
    ));
    for i in 0..=t {
        let offset = 1 + (i + 1) * s;
        out.push(m.elements(gl::LINE_LOOP, (0..s).map(move |j| offset + j)));
    }
    out
}

// ---------------------------------------------------------------------------
// Torus
// ---------------------------------------------------------------------------

/// freeglut's `fghGenerateTorus` (radii cut to `GLfloat`). Vertex
/// `ring * sides + side` is
/// `(cpsi*(R + cphi*r), spsi*(R + cphi*r), sphi*r)` with normal
/// `(cpsi*cphi, spsi*cphi, sphi)`, all in f32. psi goes counter-clockwise
/// around z (table for `+rings`) and phi goes the other way around the tube
/// (table for `-sides`).
fn torus_mesh(inner: f32, outer: f32, sides: i32, rings: i32) -> Mesh {
    let (spsi, cpsi) = circle_table(rings, false);
    let (sphi, cphi) = circle_table(-sides, false);
    let mut m = Mesh::with_capacity(i64::from(sides) * i64::from(rings));
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let d = outer + cphi[i] * inner;
            m.push(
                [cpsi[j] * d, spsi[j] * d, sphi[i] * inner],
                [cpsi[j] * cphi[i], spsi[j] * cphi[i], sphi[i]],
            );
        }
    }
    m
}

/// freeglut draws nothing for `sides < 2 || rings < 2`.
fn torus_ok(sides: i32, rings: i32) -> bool {
    sides >= 2 && rings >= 2
}

/// `glutSolidTorus`: `sides` triangle strips of `2 * (rings + 1)` vertices.
/// Strip `i` runs once around the z axis between tube angles `i` and `i+1`
/// (wrapping to 0): `v(ring, i), v(ring, i+1)` for each ring, then the
/// first ring again.
pub fn solid_torus(inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) -> Vec<Batch> {
    if !torus_ok(sides, rings) {
        return Vec::new();
    }
    let (n_s, n_r) = (i64::from(sides), i64::from(rings));
    if too_big(n_s * n_r, (n_r + 1) * 2 * n_s) {
        return Vec::new();
    }
    let m = torus_mesh(inner_radius as f32, outer_radius as f32, sides, rings);
    let mut out = Vec::with_capacity(sides as usize);
    for i in 0..n_s {
        let ioff = if i == n_s - 1 { -i } else { 1 };
        out.push(m.elements(
            gl::TRIANGLE_STRIP,
            closed_ring(n_r).flat_map(move |j| [j * n_s + i, j * n_s + i + ioff]),
        ));
    }
    out
}

/// `glutWireTorus`: first `rings` line loops of `sides` vertices (the small
/// circles around the tube, one for each ring angle), then `sides` line
/// loops of `rings` vertices (the big circles around the z axis).
pub fn wire_torus(inner_radius: f64, outer_radius: f64, sides: i32, rings: i32) -> Vec<Batch> {
    if !torus_ok(sides, rings) {
        return Vec::new();
    }
    let (n_s, n_r) = (i64::from(sides), i64::from(rings));
    if too_big(n_s * n_r, 2 * n_s * n_r) {
        return Vec::new();
    }
    let m = torus_mesh(inner_radius as f32, outer_radius as f32, sides, rings);
    let mut out = Vec::with_capacity((sides + rings) as usize);
    for j in 0..n_r {
        out.push(m.elements(gl::LINE_LOOP, (0..n_s).map(move |i| j * n_s + i)));
    }
    for i in 0..n_s {
        out.push(m.elements(gl::LINE_LOOP, (0..n_r).map(move |j| j * n_s + i)));
    }
    out
}

// ---------------------------------------------------------------------------
// Cube
// ---------------------------------------------------------------------------

/// freeglut's unit cube corners (`cube_v`).
const CUBE_CORNERS: [[f32; 3]; 8] = [
    [0.5, 0.5, 0.5],
    [-0.5, 0.5, 0.5],
    [-0.5, -0.5, 0.5],
    [0.5, -0.5, 0.5],
    [0.5, -0.5, -0.5],
    [0.5, 0.5, -0.5],
    [-0.5, 0.5, -0.5],
    [-0.5, -0.5, -0.5],
];
/// Face normals, one per face, in face order (`cube_n`).
const CUBE_NORMALS: [[f32; 3]; 6] = [
    [0.0, 0.0, 1.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, -1.0],
];
/// Each face's corners, counter-clockwise seen from outside (`cube_vi`).
const CUBE_FACES: [[usize; 4]; 6] = [
    [0, 1, 2, 3],
    [0, 3, 4, 5],
    [0, 5, 6, 1],
    [1, 6, 7, 2],
    [7, 4, 3, 2],
    [4, 7, 6, 5],
];

/// The 24 face corners in face order, scaled by the `GLfloat` size (freeglut
/// multiplies each unit coordinate by the size in float, and skips that for
/// size 1, which gives the same bits).
fn cube_corner(size: f32, face: usize, k: usize) -> ([f32; 3], [f32; 3]) {
    let c = CUBE_CORNERS[CUBE_FACES[face][k]];
    ([c[0] * size, c[1] * size, c[2] * size], CUBE_NORMALS[face])
}

/// `glutSolidCube`: one `GL_TRIANGLES` batch of 36 vertices. Each face
/// (+z, +x, +y, -x, -y, -z, in that order) with corners `c0..c3` gives the
/// triangles `c0 c1 c2` and `c0 c2 c3`. freeglut sets no size check, so a
/// negative or zero size goes straight into the scale.
pub fn solid_cube(size: f64) -> Vec<Batch> {
    let size = size as f32;
    let mut b = Batch {
        mode: gl::TRIANGLES,
        vertices: Vec::with_capacity(36),
        normals: Vec::with_capacity(36),
        texcoords: Vec::new(),
    };
    for face in 0..6 {
        for k in [0, 1, 2, 0, 2, 3] {
            let (v, n) = cube_corner(size, face, k);
            b.vertices.push(v);
            b.normals.push(n);
        }
    }
    vec![b]
}

/// `glutWireCube`: six `GL_LINE_LOOP` batches of 4 vertices, one for each
/// face in the same order and corner order as the solid cube (so every edge
/// is drawn twice, as in freeglut).
pub fn wire_cube(size: f64) -> Vec<Batch> {
    let size = size as f32;
    (0..6)
        .map(|face| {
            let (vertices, normals) = (0..4).map(|k| cube_corner(size, face, k)).unzip();
            Batch {
                mode: gl::LINE_LOOP,
                vertices,
                normals,
                texcoords: Vec::new(),
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------
// Platonic solids, rhombic dodecahedron, Sierpinski sponge
// ---------------------------------------------------------------------------

// freeglut 3.4's tables (`fg_geometry.c`), with its literals: corners, one normal per
// face, and each face's corners counter-clockwise seen from outside.

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const DODECAHEDRON_V: [[f32; 3]; 20] = [
    [0.0, 1.61803398875, 0.61803398875],
    [-1.0, 1.0, 1.0],
    [-0.61803398875, 0.0, 1.61803398875],
    [0.61803398875, 0.0, 1.61803398875],
    [1.0, 1.0, 1.0],
    [0.0, 1.61803398875, -0.61803398875],
    [1.0, 1.0, -1.0],
    [0.61803398875, 0.0, -1.61803398875],
    [-0.61803398875, 0.0, -1.61803398875],
    [-1.0, 1.0, -1.0],
    [0.0, -1.61803398875, 0.61803398875],
    [1.0, -1.0, 1.0],
    [-1.0, -1.0, 1.0],
    [0.0, -1.61803398875, -0.61803398875],
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.61803398875, -0.61803398875, 0.0],
    [1.61803398875, 0.61803398875, 0.0],
    [-1.61803398875, 0.61803398875, 0.0],
    [-1.61803398875, -0.61803398875, 0.0],
];
#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const DODECAHEDRON_N: [[f32; 3]; 12] = [
    [0.0, 0.525731112119, 0.850650808354],
    [0.0, 0.525731112119, -0.850650808354],
    [0.0, -0.525731112119, 0.850650808354],
    [0.0, -0.525731112119, -0.850650808354],
    [0.850650808354, 0.0, 0.525731112119],
    [-0.850650808354, 0.0, 0.525731112119],
    [0.850650808354, 0.0, -0.525731112119],
    [-0.850650808354, 0.0, -0.525731112119],
    [0.525731112119, 0.850650808354, 0.0],
    [0.525731112119, -0.850650808354, 0.0],
    [-0.525731112119, 0.850650808354, 0.0],
    [-0.525731112119, -0.850650808354, 0.0],
];
const DODECAHEDRON_F: [u8; 60] = [
    0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15, //
    3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9, //
    17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12,
];

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const ICOSAHEDRON_V: [[f32; 3]; 12] = [
    [1.0, 0.0, 0.0],
    [0.447213595500, 0.894427191000, 0.0],
    [0.447213595500, 0.276393202252, 0.850650808354],
    [0.447213595500, -0.723606797748, 0.525731112119],
    [0.447213595500, -0.723606797748, -0.525731112119],
    [0.447213595500, 0.276393202252, -0.850650808354],
    [-0.447213595500, -0.894427191000, 0.0],
    [-0.447213595500, -0.276393202252, 0.850650808354],
    [-0.447213595500, 0.723606797748, 0.525731112119],
    [-0.447213595500, 0.723606797748, -0.525731112119],
    [-0.447213595500, -0.276393202252, -0.850650808354],
    [-1.0, 0.0, 0.0],
];
#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const ICOSAHEDRON_N: [[f32; 3]; 20] = [
    [0.760845213037948, 0.470228201835026, 0.341640786498800],
    [0.760845213036861, -0.179611190632978, 0.552786404500000],
    [0.760845213033849, -0.581234022404097, 0.0],
    [0.760845213036861, -0.179611190632978, -0.552786404500000],
    [0.760845213037948, 0.470228201835026, -0.341640786498800],
    [0.179611190628666, 0.760845213037948, 0.552786404498399],
    [0.179611190634277, -0.290617011204044, 0.894427191000000],
    [0.179611190633958, -0.940456403667806, 0.0],
    [0.179611190634278, -0.290617011204044, -0.894427191000000],
    [0.179611190628666, 0.760845213037948, -0.552786404498399],
    [-0.179611190633958, 0.940456403667806, 0.0],
    [-0.179611190634277, 0.290617011204044, 0.894427191000000],
    [-0.179611190628666, -0.760845213037948, 0.552786404498399],
    [-0.179611190628666, -0.760845213037948, -0.552786404498399],
    [-0.179611190634277, 0.290617011204044, -0.894427191000000],
    [-0.760845213036861, 0.179611190632978, -0.552786404500000],
    [-0.760845213033849, 0.581234022404097, 0.0],
    [-0.760845213036861, 0.179611190632978, 0.552786404500000],
    [-0.760845213037948, -0.470228201835026, 0.341640786498800],
    [-0.760845213037948, -0.470228201835026, -0.341640786498800],
];
const ICOSAHEDRON_F: [u8; 60] = [
    0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9, 1, 1,
    9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11, 10, 6,
];

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const OCTAHEDRON_V: [[f32; 3]; 6] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [-1.0, 0.0, 0.0],
    [0.0, -1.0, 0.0],
    [0.0, 0.0, -1.0],
];
#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const OCTAHEDRON_N: [[f32; 3]; 8] = [
    [0.577350269189, 0.577350269189, 0.577350269189],
    [0.577350269189, 0.577350269189, -0.577350269189],
    [0.577350269189, -0.577350269189, 0.577350269189],
    [0.577350269189, -0.577350269189, -0.577350269189],
    [-0.577350269189, 0.577350269189, 0.577350269189],
    [-0.577350269189, 0.577350269189, -0.577350269189],
    [-0.577350269189, -0.577350269189, 0.577350269189],
    [-0.577350269189, -0.577350269189, -0.577350269189],
];
const OCTAHEDRON_F: [u8; 24] = [
    0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4,
];

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const RHOMBIC_V: [[f32; 3]; 14] = [
    [0.0, 0.0, 1.0],
    [0.707106781187, 0.0, 0.5],
    [0.0, 0.707106781187, 0.5],
    [-0.707106781187, 0.0, 0.5],
    [0.0, -0.707106781187, 0.5],
    [0.707106781187, 0.707106781187, 0.0],
    [-0.707106781187, 0.707106781187, 0.0],
    [-0.707106781187, -0.707106781187, 0.0],
    [0.707106781187, -0.707106781187, 0.0],
    [0.707106781187, 0.0, -0.5],
    [0.0, 0.707106781187, -0.5],
    [-0.707106781187, 0.0, -0.5],
    [0.0, -0.707106781187, -0.5],
    [0.0, 0.0, -1.0],
];
#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const RHOMBIC_N: [[f32; 3]; 12] = [
    [0.353553390594, 0.353553390594, 0.5],
    [-0.353553390594, 0.353553390594, 0.5],
    [-0.353553390594, -0.353553390594, 0.5],
    [0.353553390594, -0.353553390594, 0.5],
    [0.0, 1.0, 0.0],
    [-1.0, 0.0, 0.0],
    [0.0, -1.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.353553390594, 0.353553390594, -0.5],
    [-0.353553390594, 0.353553390594, -0.5],
    [-0.353553390594, -0.353553390594, -0.5],
    [0.353553390594, -0.353553390594, -0.5],
];
const RHOMBIC_F: [u8; 48] = [
    0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3, 7, 12, 8, 4, 8, 9, 5,
    1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9,
];

#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const TETRAHEDRON_V: [[f32; 3]; 4] = [
    [1.0, 0.0, 0.0],
    [-0.333333333333, 0.942809041582, 0.0],
    [-0.333333333333, -0.471404520791, 0.816496580928],
    [-0.333333333333, -0.471404520791, -0.816496580928],
];
#[allow(clippy::excessive_precision, clippy::approx_constant)] // freeglut's literals
const TETRAHEDRON_N: [[f32; 3]; 4] = [
    [-1.0, 0.0, 0.0],
    [0.333333333333, -0.942809041582, 0.0],
    [0.333333333333, 0.471404520791, -0.816496580928],
    [0.333333333333, 0.471404520791, 0.816496580928],
];
const TETRAHEDRON_F: [u8; 12] = [1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2];

/// A polyhedron's table: corners, face normals, face corners (`per_face` each).
struct Polyhedron {
    v: &'static [[f32; 3]],
    n: &'static [[f32; 3]],
    faces: &'static [u8],
    per_face: usize,
}

const DODECAHEDRON: Polyhedron = Polyhedron {
    v: &DODECAHEDRON_V,
    n: &DODECAHEDRON_N,
    faces: &DODECAHEDRON_F,
    per_face: 5,
};
const ICOSAHEDRON: Polyhedron = Polyhedron {
    v: &ICOSAHEDRON_V,
    n: &ICOSAHEDRON_N,
    faces: &ICOSAHEDRON_F,
    per_face: 3,
};
const OCTAHEDRON: Polyhedron = Polyhedron {
    v: &OCTAHEDRON_V,
    n: &OCTAHEDRON_N,
    faces: &OCTAHEDRON_F,
    per_face: 3,
};
const RHOMBIC_DODECAHEDRON: Polyhedron = Polyhedron {
    v: &RHOMBIC_V,
    n: &RHOMBIC_N,
    faces: &RHOMBIC_F,
    per_face: 4,
};
const TETRAHEDRON: Polyhedron = Polyhedron {
    v: &TETRAHEDRON_V,
    n: &TETRAHEDRON_N,
    faces: &TETRAHEDRON_F,
    per_face: 3,
};

/// freeglut's `fghGenerateGeometryWithIndexArray` and its draw: each face's corners with
/// the face normal. Solid: one `GL_TRIANGLES` batch, the faces as they are (triangles) or
/// split as freeglut splits them: a quad `0 1 2, 0 2 3`, a pentagon `0 1 2, 0 2 4, 4 2 3`.
/// Wire: one `GL_LINE_LOOP` per face.
fn polyhedron(p: &Polyhedron, solid: bool) -> Vec<Batch> {
    let split: &[usize] = match p.per_face {
        4 => &[0, 1, 2, 0, 2, 3],
        5 => &[0, 1, 2, 0, 2, 4, 4, 2, 3],
        _ => &[0, 1, 2],
    };
    let corner = |face: usize, k: usize| {
        let v = p.v[usize::from(p.faces[face * p.per_face + k])];
        (v, p.n[face])
    };
    let faces = p.faces.len() / p.per_face;
    if solid {
        let (vertices, normals) = (0..faces)
            .flat_map(|f| split.iter().map(move |&k| corner(f, k)))
            .unzip();
        vec![Batch {
            mode: gl::TRIANGLES,
            vertices,
            normals,
            texcoords: Vec::new(),
        }]
    } else {
        (0..faces)
            .map(|f| {
                let (vertices, normals) = (0..p.per_face).map(|k| corner(f, k)).unzip();
                Batch {
                    mode: gl::LINE_LOOP,
                    vertices,
                    normals,
                    texcoords: Vec::new(),
                }
            })
            .collect()
    }
}

/// `glutSolidDodecahedron`: 12 pentagons of edge about 1.236, circumradius sqrt(3).
pub fn solid_dodecahedron() -> Vec<Batch> {
    polyhedron(&DODECAHEDRON, true)
}
/// `glutWireDodecahedron`.
pub fn wire_dodecahedron() -> Vec<Batch> {
    polyhedron(&DODECAHEDRON, false)
}
/// `glutSolidIcosahedron`: radius 1.
pub fn solid_icosahedron() -> Vec<Batch> {
    polyhedron(&ICOSAHEDRON, true)
}
/// `glutWireIcosahedron`.
pub fn wire_icosahedron() -> Vec<Batch> {
    polyhedron(&ICOSAHEDRON, false)
}
/// `glutSolidOctahedron`: radius 1.
pub fn solid_octahedron() -> Vec<Batch> {
    polyhedron(&OCTAHEDRON, true)
}
/// `glutWireOctahedron`.
pub fn wire_octahedron() -> Vec<Batch> {
    polyhedron(&OCTAHEDRON, false)
}
/// `glutSolidRhombicDodecahedron`: 12 rhombi, radius 1.
pub fn solid_rhombic_dodecahedron() -> Vec<Batch> {
    polyhedron(&RHOMBIC_DODECAHEDRON, true)
}
/// `glutWireRhombicDodecahedron`.
pub fn wire_rhombic_dodecahedron() -> Vec<Batch> {
    polyhedron(&RHOMBIC_DODECAHEDRON, false)
}
/// `glutSolidTetrahedron`: radius 1.
pub fn solid_tetrahedron() -> Vec<Batch> {
    polyhedron(&TETRAHEDRON, true)
}
/// `glutWireTetrahedron`.
pub fn wire_tetrahedron() -> Vec<Batch> {
    polyhedron(&TETRAHEDRON, false)
}

/// Deepest sponge drawn: `4^8` tetrahedra are 786,432 vertices, under
/// [`MAX_EMITTED_VERTICES`]. freeglut goes on (its `4^levels` wraps to 0, and it draws
/// nothing, from 16 levels up).
pub const MAX_SPONGE_LEVELS: i32 = 8;

/// freeglut's `fghSierpinskiSpongeGenerate`: at level 0 the tetrahedron's faces at
/// `(float)offset + scale * v` (in f32); above, the four half-size sponges at
/// `offset + scale/2 * v_i` (the product in f32, the sum in f64) for the corners `v_i`.
fn sponge_generate(
    levels: i32,
    offset: [f64; 3],
    scale: f32,
    v: &mut Vec<[f32; 3]>,
    n: &mut Vec<[f32; 3]>,
) {
    if levels == 0 {
        for face in 0..4 {
            for k in 0..3 {
                let c = TETRAHEDRON_V[usize::from(TETRAHEDRON_F[face * 3 + k])];
                v.push([
                    offset[0] as f32 + scale * c[0],
                    offset[1] as f32 + scale * c[1],
                    offset[2] as f32 + scale * c[2],
                ]);
                n.push(TETRAHEDRON_N[face]);
            }
        }
    } else if levels > 0 {
        let scale = (f64::from(scale) / 2.0) as f32;
        for c in TETRAHEDRON_V {
            let local = [
                offset[0] + f64::from(scale * c[0]),
                offset[1] + f64::from(scale * c[1]),
                offset[2] + f64::from(scale * c[2]),
            ];
            sponge_generate(levels - 1, local, scale, v, n);
        }
    }
}

/// Positions and normals.
type Points = (Vec<[f32; 3]>, Vec<[f32; 3]>);

/// The sponge's vertices and normals, or `None` for what freeglut draws nothing for
/// (negative levels) and for more than [`MAX_SPONGE_LEVELS`].
fn sponge(levels: i32, offset: [f64; 3], scale: f64) -> Option<Points> {
    if !(0..=MAX_SPONGE_LEVELS).contains(&levels) {
        return None;
    }
    let count = 12usize << (2 * levels);
    let mut v = Vec::with_capacity(count);
    let mut n = Vec::with_capacity(count);
    sponge_generate(levels, offset, scale as f32, &mut v, &mut n);
    Some((v, n))
}

/// `glutSolidSierpinskiSponge`: one `GL_TRIANGLES` batch of `4^levels` tetrahedra.
pub fn solid_sierpinski_sponge(levels: i32, offset: [f64; 3], scale: f64) -> Vec<Batch> {
    match sponge(levels, offset, scale) {
        Some((vertices, normals)) => vec![Batch {
            mode: gl::TRIANGLES,
            vertices,
            normals,
            texcoords: Vec::new(),
        }],
        None => Vec::new(),
    }
}

/// `glutWireSierpinskiSponge`: a `GL_LINE_LOOP` for each face of each tetrahedron.
pub fn wire_sierpinski_sponge(levels: i32, offset: [f64; 3], scale: f64) -> Vec<Batch> {
    match sponge(levels, offset, scale) {
        Some((v, n)) => v
            .chunks(3)
            .zip(n.chunks(3))
            .map(|(v, n)| Batch {
                mode: gl::LINE_LOOP,
                vertices: v.to_vec(),
                normals: n.to_vec(),
                texcoords: Vec::new(),
            })
            .collect(),
        None => Vec::new(),
    }
}

pub use super::teapot::{
    solid_teacup, solid_teapot, solid_teaspoon, wire_teacup, wire_teapot, wire_teaspoon,
};

#[cfg(test)]
mod tests {
    use super::*;

    fn sub(a: [f32; 3], b: [f32; 3]) -> [f64; 3] {
        [
            f64::from(a[0]) - f64::from(b[0]),
            f64::from(a[1]) - f64::from(b[1]),
            f64::from(a[2]) - f64::from(b[2]),
        ]
    }
    fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    fn len(a: [f32; 3]) -> f64 {
        let a = [f64::from(a[0]), f64::from(a[1]), f64::from(a[2])];
        dot(a, a).sqrt()
    }
    fn total(bs: &[Batch]) -> usize {
        bs.iter().map(|b| b.vertices.len()).sum()
    }
    fn bits(v: [f32; 3]) -> [u32; 3] {
        [v[0].to_bits(), v[1].to_bits(), v[2].to_bits()]
    }

    /// Checks that every triangle of a triangle strip or triangle list with
    /// non-zero area faces the way its vertex normals point. GL's strip rule
    /// is that odd triangles swap their first two vertices. Returns how many
    /// triangles were checked.
    fn check_front_faces_outward(bs: &[Batch]) -> usize {
        let mut checked = 0;
        for b in bs {
            let tris: Vec<[usize; 3]> = match b.mode {
                gl::TRIANGLE_STRIP => (0..b.vertices.len().saturating_sub(2))
                    .map(|k| {
                        if k % 2 == 0 {
                            [k, k + 1, k + 2]
                        } else {
                            [k + 1, k, k + 2]
                        }
                    })
                    .collect(),
                gl::TRIANGLES => (0..b.vertices.len() / 3)
                    .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
                    .collect(),
                m => panic!("unexpected mode {m:#x}"),
            };
            for [a, p, q] in tris {
                let c = cross(
                    sub(b.vertices[p], b.vertices[a]),
                    sub(b.vertices[q], b.vertices[a]),
                );
                if dot(c, c).sqrt() < 1e-6 {
                    continue; // zero-area triangle (e.g. a cap strip's pole twice)
                }
                let n = [b.normals[a], b.normals[p], b.normals[q]]
                    .iter()
                    .fold([0.0; 3], |s, n| {
                        [
                            s[0] + f64::from(n[0]),
                            s[1] + f64::from(n[1]),
                            s[2] + f64::from(n[2]),
                        ]
                    });
                assert!(
                    dot(c, n) > 0.0,
                    "triangle {a},{p},{q} faces inward: cross {c:?} normals {n:?}"
                );
                checked += 1;
            }
        }
        checked
    }

    fn modes(bs: &[Batch]) -> Vec<u32> {
        bs.iter().map(|b| b.mode).collect()
    }

    #[test]
    fn sphere_counts() {
        for (sl, st) in [(1, 2), (2, 2), (3, 5), (16, 16), (20, 7), (7, 20)] {
            let s = solid_sphere(1.0, sl, st);
            assert_eq!(s.len(), st as usize, "{sl}x{st}");
            for b in &s {
                assert_eq!(b.mode, gl::TRIANGLE_STRIP);
                assert_eq!(b.vertices.len(), 2 * (sl as usize + 1));
                assert_eq!(b.normals.len(), b.vertices.len());
            }
            let w = wire_sphere(1.0, sl, st);
            assert_eq!(w.len(), (sl + st - 1) as usize);
            for (k, b) in w.iter().enumerate() {
                if k < sl as usize {
                    assert_eq!(
                        (b.mode, b.vertices.len()),
                        (gl::LINE_STRIP, st as usize + 1)
                    );
                } else {
                    assert_eq!((b.mode, b.vertices.len()), (gl::LINE_LOOP, sl as usize));
                }
            }
        }
    }

    #[test]
    fn sphere_on_radius_normals_are_position_over_radius() {
        for radius in [1.0f64, 0.75, 2.5, 100.0] {
            let r = radius as f32;
            for b in solid_sphere(radius, 24, 13)
                .iter()
                .chain(wire_sphere(radius, 9, 5).iter())
            {
                for (v, n) in b.vertices.iter().zip(&b.normals) {
                    assert!(
                        (len(*v) - radius).abs() <= 1e-6 * radius,
                        "{v:?} not at {radius}"
                    );
                    assert!((len(*n) - 1.0).abs() <= 1e-6, "normal {n:?} not unit");
                    for c in 0..3 {
                        assert!((v[c] / r - n[c]).abs() <= 1e-6, "{v:?} / {r} != {n:?}");
                        if radius == 1.0 {
                            assert_eq!(v[c].to_bits(), n[c].to_bits());
                        }
                    }
                }
            }
        }
    }

    /// First and last vertices of the north cap strip and of the first band,
    /// worked out from freeglut's formulas here, step by step.
    #[test]
    fn sphere_first_strip_by_hand() {
        let (radius, slices, stacks) = (2.0f32, 8, 6);
        let s = solid_sphere(f64::from(radius), slices, stacks);
        // Ring 1: stack angle pi/6 (float step, double sin/cos).
        let step2 = std::f64::consts::PI as f32 / stacks as f32;
        let (s2, c2) = (
            (f64::from(step2)).sin() as f32,
            (f64::from(step2)).cos() as f32,
        );
        // Slice 0 sits at angle 0: (cos, sin) = (1, 0) exactly.
        let first = [1.0f32 * s2 * radius, 0.0f32 * s2 * radius, c2 * radius];
        let cap = &s[0];
        assert_eq!(bits(cap.vertices[0]), bits(first));
        assert_eq!(bits(cap.normals[0]), bits([s2, 0.0, c2]));
        assert_eq!(cap.vertices[1], [0.0, 0.0, radius]);
        assert_eq!(cap.normals[1], [0.0, 0.0, 1.0]);
        // Slice 1 goes clockwise: angle -2pi/8.
        let step1 = 2.0 * std::f64::consts::PI as f32 / -(slices as f32);
        let (s1, c1) = (
            (f64::from(step1)).sin() as f32,
            (f64::from(step1)).cos() as f32,
        );
        assert_eq!(
            bits(cap.vertices[2]),
            bits([c1 * s2 * radius, s1 * s2 * radius, c2 * radius])
        );
        assert!(cap.vertices[2][1] < 0.0);
        // The strip closes on slice 0 and the pole.
        let n = cap.vertices.len();
        assert_eq!(bits(cap.vertices[n - 2]), bits(first));
        assert_eq!(cap.vertices[n - 1], [0.0, 0.0, radius]);
        // First band: starts with ring 2, slice 0, then ring 1, slice 0.
        let step2x2 = f64::from(step2 * 2.0);
        let ring2 = [
            step2x2.sin() as f32 * radius,
            0.0,
            step2x2.cos() as f32 * radius,
        ];
        assert_eq!(bits(s[1].vertices[0]), bits(ring2));
        assert_eq!(bits(s[1].vertices[1]), bits(first));
        let m = s[1].vertices.len();
        assert_eq!(bits(s[1].vertices[m - 2]), bits(ring2));
        assert_eq!(bits(s[1].vertices[m - 1]), bits(first));
        // South cap: the pole first, then the last ring.
        let last = s.last().unwrap();
        assert_eq!(last.vertices[0], [0.0, 0.0, -radius]);
        assert_eq!(last.normals[0], [0.0, 0.0, -1.0]);
        assert_eq!(last.vertices[last.vertices.len() - 2], [0.0, 0.0, -radius]);
    }

    /// Values written down from the real freeglut 3.4.0 (Debian libglut3.12)
    /// as it ran here: its glVertexPointer/glDrawElements calls were caught
    /// during glutSolidSphere(1, 4, 3), glutWireCone(1, 2, 3, 2) and
    /// glutSolidTorus(0.25, 1, 3, 3).
    #[test]
    fn matches_freeglut_capture() {
        let s = solid_sphere(1.0, 4, 3);
        assert_eq!(bits(s[0].vertices[0]), [0x3f5db3d8, 0, 0x3effffff]);
        assert_eq!(bits(s[0].vertices[2]), [0xb3229634, 0xbf5db3d8, 0x3effffff]);
        assert_eq!(bits(s[0].vertices[4]), [0xbf5db3d8, 0x33a29634, 0x3effffff]);
        assert_eq!(bits(s[0].vertices[6]), [0x32316bba, 0x3f5db3d8, 0x3effffff]);
        assert_eq!(bits(s[1].vertices[0]), [0x3f5db3d7, 0, 0xbf000001]);
        assert_eq!(bits(s[1].vertices[6]), [0x32316bb9, 0x3f5db3d7, 0xbf000001]);
        let c = wire_cone(1.0, 2.0, 3, 2);
        assert_eq!(modes(&c), [gl::LINES, gl::LINE_LOOP, gl::LINE_LOOP]);
        assert_eq!(bits(c[0].normals[0]), [0x3f64f92e, 0, 0x3ee4f92e]);
        assert_eq!(bits(c[0].vertices[2]), [0xbf000001, 0xbf5db3d7, 0]);
        assert_eq!(bits(c[0].normals[2]), [0xbee4f930, 0xbf464bf7, 0x3ee4f92e]);
        assert_eq!(bits(c[0].vertices[3]), [0x80000000, 0x80000000, 0x40000000]);
        let t = solid_torus(0.25, 1.0, 3, 3);
        assert_eq!(bits(t[0].vertices[1]), [0x3f600000, 0, 0xbe5db3d7]);
        assert_eq!(bits(t[0].normals[1]), [0xbf000001, 0x80000000, 0xbf5db3d7]);
        assert_eq!(bits(t[0].vertices[2]), [0xbf200001, 0x3f8a9066, 0]);
        assert_eq!(bits(t[0].vertices[5]), [0xbedffffd, 0xbf41fd5d, 0xbe5db3d7]);
    }

    #[test]
    fn sphere_front_faces_outward() {
        for (sl, st) in [(3, 2), (4, 3), (16, 16), (30, 9)] {
            let s = solid_sphere(1.5, sl, st);
            assert!(check_front_faces_outward(&s) >= (sl * (2 * st - 2)) as usize);
            // And outward from the centre too, not only along the normals.
            for b in &s {
                for k in 0..b.vertices.len() - 2 {
                    let (a, p, q) = if k % 2 == 0 {
                        (k, k + 1, k + 2)
                    } else {
                        (k + 1, k, k + 2)
                    };
                    let c = cross(
                        sub(b.vertices[p], b.vertices[a]),
                        sub(b.vertices[q], b.vertices[a]),
                    );
                    if dot(c, c).sqrt() > 1e-6 {
                        let v = b.vertices[a];
                        assert!(dot(c, [f64::from(v[0]), f64::from(v[1]), f64::from(v[2])]) > 0.0);
                    }
                }
            }
        }
    }

    #[test]
    fn cone_counts_geometry_and_winding() {
        for (sl, st) in [(1, 1), (3, 1), (3, 2), (12, 5)] {
            let s = solid_cone(1.0, 2.0, sl, st);
            assert_eq!(s.len(), st as usize + 1);
            assert!(
                s.iter()
                    .all(|b| b.mode == gl::TRIANGLE_STRIP
                        && b.vertices.len() == 2 * (sl as usize + 1))
            );
            let w = wire_cone(1.0, 2.0, sl, st);
            assert_eq!(w.len(), st as usize + 1);
            assert_eq!(
                (w[0].mode, w[0].vertices.len()),
                (gl::LINES, 2 * sl as usize)
            );
            assert!(
                w[1..]
                    .iter()
                    .all(|b| b.mode == gl::LINE_LOOP && b.vertices.len() == sl as usize)
            );
        }
        let s = solid_cone(1.0, 2.0, 12, 5);
        // Base strip: centre then rim, normal down; first rim vertex (base, 0, 0).
        assert_eq!(s[0].vertices[0], [0.0, 0.0, 0.0]);
        assert_eq!(s[0].vertices[1], [1.0, 0.0, 0.0]);
        assert!(s[0].normals.iter().all(|n| *n == [0.0, 0.0, -1.0]));
        // Side normals: (cos*h/l, sin*h/l, b/l) with l = sqrt(5).
        let l = 5f64.sqrt();
        let n = s[1].normals[0];
        assert_eq!(n, [(2.0 / l) as f32, 0.0, (1.0 / l) as f32]);
        // The strips go up: z of the second vertex is one step higher.
        assert_eq!(s[1].vertices[1][2], 2.0f32 / 5.0);
        // The apex ring's z is height, up to f32 sums.
        assert!((s[5].vertices[1][2] - 2.0).abs() < 1e-6);
        assert!(check_front_faces_outward(&s) > 0);
        // The top band closes near the apex: radius about 0.
        assert!(len([s[5].vertices[1][0], s[5].vertices[1][1], 0.0]) < 1e-6);
    }

    #[test]
    fn cylinder_counts_and_winding() {
        let s = solid_cylinder(1.0, 3.0, 10, 4);
        assert_eq!(s.len(), 6);
        assert!(
            s.iter()
                .all(|b| b.mode == gl::TRIANGLE_STRIP && b.vertices.len() == 22)
        );
        assert!(s[5].vertices.iter().all(|v| (v[2] - 3.0).abs() < 1e-6));
        assert_eq!(s[5].vertices[1], [0.0, 0.0, 3.0]);
        assert!(check_front_faces_outward(&s) > 0);
        let w = wire_cylinder(1.0, 3.0, 10, 4);
        assert_eq!(modes(&w)[0], gl::LINES);
        assert_eq!(w.len(), 6);
        assert_eq!(w[0].vertices.len(), 20);
    }

    #[test]
    fn torus_counts_geometry_and_winding() {
        for (sides, rings) in [(2, 2), (3, 3), (8, 16), (25, 7)] {
            let s = solid_torus(0.3, 1.0, sides, rings);
            assert_eq!(s.len(), sides as usize);
            assert!(
                s.iter().all(|b| b.mode == gl::TRIANGLE_STRIP
                    && b.vertices.len() == 2 * (rings as usize + 1))
            );
            let w = wire_torus(0.3, 1.0, sides, rings);
            assert_eq!(w.len(), (sides + rings) as usize);
            assert!(
                w[..rings as usize]
                    .iter()
                    .all(|b| b.mode == gl::LINE_LOOP && b.vertices.len() == sides as usize)
            );
            assert!(
                w[rings as usize..]
                    .iter()
                    .all(|b| b.mode == gl::LINE_LOOP && b.vertices.len() == rings as usize)
            );
        }
        let s = solid_torus(0.3, 1.0, 12, 20);
        for b in &s {
            for (v, n) in b.vertices.iter().zip(&b.normals) {
                // Distance from the tube's centre circle is the inner radius.
                let rho = (f64::from(v[0]).hypot(f64::from(v[1])) - 1.0).hypot(f64::from(v[2]));
                assert!((rho - 0.3).abs() < 1e-6);
                assert!((len(*n) - 1.0).abs() < 1e-6);
            }
        }
        // Vertex 0: psi = phi = 0, so (R + r, 0, 0), normal +x.
        assert_eq!(s[0].vertices[0], [1.3f32, 0.0, 0.0]);
        assert_eq!(s[0].normals[0], [1.0, 0.0, 0.0]);
        assert!(check_front_faces_outward(&s) >= 12 * 20 * 2 - 12 * 2);
    }

    #[test]
    fn cube_corners_and_order() {
        for size in [1.0f64, 2.0, 0.3] {
            let h = (size as f32) * 0.5;
            let s = solid_cube(size);
            assert_eq!(modes(&s), [gl::TRIANGLES]);
            assert_eq!(s[0].vertices.len(), 36);
            for v in &s[0].vertices {
                assert!(v.iter().all(|c| c.abs() == h), "{v:?} not at ±{h}");
            }
            assert_eq!(check_front_faces_outward(&s), 12);
            // Each face: both triangles have the face normal, and every
            // vertex lies on the face's plane.
            for f in 0..6 {
                let n = s[0].normals[6 * f];
                for k in 0..6 {
                    assert_eq!(s[0].normals[6 * f + k], n);
                    let v = s[0].vertices[6 * f + k];
                    assert_eq!(v[0] * n[0] + v[1] * n[1] + v[2] * n[2], h);
                }
            }
            let w = wire_cube(size);
            assert_eq!(modes(&w), [gl::LINE_LOOP; 6]);
            assert!(w.iter().all(|b| b.vertices.len() == 4));
            // The loops use the same corners in the same order as the solid's
            // c0 c1 c2 | c0 c2 c3.
            for (f, face_loop) in w.iter().enumerate() {
                let t = &s[0].vertices[6 * f..6 * f + 6];
                assert_eq!(face_loop.vertices, vec![t[0], t[1], t[2], t[5]]);
            }
        }
        assert_eq!(solid_cube(2.0)[0].vertices[0], [1.0, 1.0, 1.0]);
        assert_eq!(solid_cube(2.0)[0].normals[0], [0.0, 0.0, 1.0]);
        // No size check in freeglut: zero collapses, negative mirrors.
        assert!(
            solid_cube(0.0)[0]
                .vertices
                .iter()
                .all(|v| v.iter().all(|c| *c == 0.0))
        );
        assert_eq!(solid_cube(-2.0)[0].vertices[0], [-1.0, -1.0, -1.0]);
    }

    #[test]
    fn bad_arguments_draw_nothing_and_never_panic() {
        for (sl, st) in [
            (0, 5),
            (5, 1),
            (5, 0),
            (-3, 5),
            (5, -3),
            (i32::MIN, i32::MIN),
            (i32::MAX, i32::MAX),
            (-1, 2),
        ] {
            assert!(solid_sphere(1.0, sl, st).is_empty(), "{sl} {st}");
            assert!(wire_sphere(1.0, sl, st).is_empty(), "{sl} {st}");
        }
        for (sl, st) in [
            (0, 5),
            (5, 0),
            (-1, 3),
            (3, -1),
            (i32::MAX, 2),
            (2, i32::MAX),
            (i32::MIN, i32::MAX),
        ] {
            assert!(solid_cone(1.0, 1.0, sl, st).is_empty());
            assert!(wire_cone(1.0, 1.0, sl, st).is_empty());
            assert!(solid_cylinder(1.0, 1.0, sl, st).is_empty());
            assert!(wire_cylinder(1.0, 1.0, sl, st).is_empty());
        }
        for (a, b) in [
            (1, 5),
            (5, 1),
            (0, 0),
            (-4, 4),
            (4, -4),
            (i32::MAX, i32::MAX),
            (65536, 65536),
        ] {
            assert!(solid_torus(0.2, 1.0, a, b).is_empty());
            assert!(wire_torus(0.2, 1.0, a, b).is_empty());
        }
        // Smallest accepted: freeglut draws degenerate shapes for these.
        assert_eq!(total(&solid_sphere(1.0, 1, 2)), 8);
        assert_eq!(total(&wire_sphere(1.0, 1, 2)), 4);
        assert_eq!(total(&solid_cone(1.0, 1.0, 1, 1)), 8);
        assert_eq!(total(&solid_torus(0.2, 1.0, 2, 2)), 12);
        // Odd float arguments pass through as in freeglut, without panicking.
        assert_eq!(total(&solid_sphere(f64::NAN, 4, 4)), 40);
        assert_eq!(total(&solid_cone(-1.0, 0.0, 4, 4)), 50);
        assert_eq!(total(&solid_torus(f64::INFINITY, -1.0, 3, 3)), 24);
    }

    /// Past 65535 distinct vertices freeglut's GLushort indices wrap, and so
    /// do ours: a 300x300 sphere has 89,702 vertices. Its bottom cap
    /// starts with vertex 89701 taken mod 65536 (= 24165), which is
    /// ring 81, slice 164.
    #[test]
    fn indices_wrap_like_glushort() {
        let s = solid_sphere(1.0, 300, 300);
        assert_eq!(s.len(), 300);
        let bottom = s.last().unwrap();
        let m = sphere_mesh(1.0, 300, 300);
        assert_eq!(m.v.len(), 89_702);
        assert_eq!(bottom.vertices[0], m.v[89_701 % 65_536]);
        assert_ne!(bottom.vertices[0], [0.0, 0.0, -1.0]);
        // A shape within the cap but well past the 16-bit limit still builds.
        assert_eq!(total(&wire_torus(0.1, 1.0, 1000, 1000)), 2_000_000);
        // Over the cap (1100 * 1001 * 2 = 2,202,200 emitted): nothing.
        assert!(solid_torus(0.1, 1.0, 1100, 1000).is_empty());
        assert!(!solid_torus(0.1, 1.0, 1000, 1000).is_empty());
    }

    #[test]
    fn circle_table_properties() {
        let (s, c) = circle_table(-4, false);
        assert_eq!(s.len(), 5);
        assert_eq!((s[0], c[0]), (0.0, 1.0));
        assert_eq!((s[4], c[4]), (0.0, 1.0));
        assert!(s[1] < -0.999 && c[1].abs() < 1e-6);
        let (s, c) = circle_table(3, true);
        assert_eq!(s.len(), 4);
        assert_eq!((s[3], c[3]), (0.0, -1.0));
        assert!((c[1] - 0.5).abs() < 1e-6 && s[1] > 0.0);
        let (s, c) = circle_table(0, false);
        assert_eq!((s.len(), c.len()), (1, 1));
    }
    /// FNV-1a over 32-bit words, as `shape_hashes.c` (see `matches_freeglut_draw_calls`) hashes
    /// freeglut's draw calls: per call the mode (+0x1000) and count, then per vertex its
    /// position and normal bits (and texture coordinates when the call has them).
    fn draw_hash(bs: &[Batch]) -> (usize, u64) {
        let mut h: u64 = 14695981039346656037;
        let mut mix = |x: u32| {
            h ^= u64::from(x);
            h = h.wrapping_mul(1099511628211);
        };
        let mut count = 0;
        for b in bs {
            mix(0x1000 + b.mode);
            mix(b.vertices.len() as u32);
            for (k, (v, n)) in b.vertices.iter().zip(&b.normals).enumerate() {
                for c in v.iter().chain(n) {
                    mix(c.to_bits());
                }
                if let Some(t) = b.texcoords.get(k) {
                    mix(t[0].to_bits());
                    mix(t[1].to_bits());
                }
                count += 1;
            }
        }
        (count, h)
    }

    /// The real freeglut 3.4.0 (Debian libglut3.12), its vertex-array calls caught and
    /// hashed by scripts/mesa-reference/shape_hashes.c (each teaset shape the first of its
    /// kind in the process: freeglut keeps the normals of its first call). Every vertex,
    /// normal and texture coordinate bit, every draw call and mode, in order.
    #[test]
    fn matches_freeglut_draw_calls() {
        let off = [0.25, -0.5, 0.125];
        let cases: [(&str, Vec<Batch>, usize, u64); 21] = [
            (
                "solid teapot 1",
                solid_teapot(1.0),
                9408,
                0xa7d9a144c48b55f0,
            ),
            (
                "solid teapot 0.75",
                solid_teapot(0.75),
                9408,
                0x80869f7479c76677,
            ),
            ("wire teapot 1", wire_teapot(1.0), 6400, 0xda6f68e76aa83ec1),
            (
                "solid teacup 1",
                solid_teacup(1.0),
                7644,
                0x4018709939bba86c,
            ),
            (
                "wire teacup 0.6",
                wire_teacup(0.6),
                5200,
                0x3ea8f92100a98c19,
            ),
            (
                "solid teaspoon 1",
                solid_teaspoon(1.0),
                4704,
                0x091474e3a3901055,
            ),
            (
                "wire teaspoon 1.5",
                wire_teaspoon(1.5),
                3200,
                0x8f8758954942e3d9,
            ),
            (
                "solid tetrahedron",
                solid_tetrahedron(),
                12,
                0xb574fe406a9f813d,
            ),
            (
                "wire tetrahedron",
                wire_tetrahedron(),
                12,
                0x16cc7f7e12006c3d,
            ),
            (
                "solid octahedron",
                solid_octahedron(),
                24,
                0xca834193afb7ccf1,
            ),
            ("wire octahedron", wire_octahedron(), 24, 0xfebb82c5ef607005),
            (
                "solid dodecahedron",
                solid_dodecahedron(),
                108,
                0x8ee4539931a190ad,
            ),
            (
                "wire dodecahedron",
                wire_dodecahedron(),
                60,
                0x9e206edafa2eb535,
            ),
            (
                "solid icosahedron",
                solid_icosahedron(),
                60,
                0x72231372eb0c1fb9,
            ),
            (
                "wire icosahedron",
                wire_icosahedron(),
                60,
                0x3a4092fc0424e1d1,
            ),
            (
                "solid rhombic",
                solid_rhombic_dodecahedron(),
                72,
                0x8595055083ba8d21,
            ),
            (
                "wire rhombic",
                wire_rhombic_dodecahedron(),
                48,
                0xa948bdefcc6c4265,
            ),
            (
                "solid sponge 3",
                solid_sierpinski_sponge(3, off, 1.3),
                768,
                0xe3cb6ab7a3d9c885,
            ),
            (
                "wire sponge 2",
                wire_sierpinski_sponge(2, off, 0.7),
                192,
                0xef8ceea0c1ced358,
            ),
            (
                "solid cylinder",
                solid_cylinder(0.5, 1.5, 7, 3),
                80,
                0xf6b2cfb53cb82064,
            ),
            (
                "wire cylinder",
                wire_cylinder(0.5, 1.5, 7, 3),
                42,
                0x63e655ba94533a6a,
            ),
        ];
        let mut bad = Vec::new();
        for (name, bs, count, hash) in &cases {
            let got = draw_hash(bs);
            if got != (*count, *hash) {
                bad.push(format!(
                    "{name}: {} {:016x}, freeglut {count} {hash:016x}",
                    got.0, got.1
                ));
            }
        }
        assert!(bad.is_empty(), "{}", bad.join("\n"));
    }

    /// Each polyhedron: unit normals, every face flat and facing its normal (counter-
    /// clockwise seen from outside), and closed: every edge of the wire faces is used by
    /// exactly two faces, once in each direction.
    #[test]
    fn polyhedra_are_closed_unit_normal_and_outward() {
        type Shape = fn() -> Vec<Batch>;
        let cases: [(Shape, Shape, usize, usize, f64); 5] = [
            (solid_tetrahedron, wire_tetrahedron, 4, 3, 1.0),
            (solid_octahedron, wire_octahedron, 8, 3, 1.0),
            (solid_icosahedron, wire_icosahedron, 20, 3, 1.0),
            (solid_dodecahedron, wire_dodecahedron, 12, 5, 3f64.sqrt()),
            (
                solid_rhombic_dodecahedron,
                wire_rhombic_dodecahedron,
                12,
                4,
                1.0,
            ),
        ];
        for (solid, wire, faces, per_face, radius) in cases {
            let s = solid();
            assert_eq!(modes(&s), [gl::TRIANGLES]);
            assert_eq!(total(&s), faces * (per_face - 2) * 3);
            assert_eq!(check_front_faces_outward(&s), faces * (per_face - 2));
            for n in &s[0].normals {
                // freeglut's tables have short normals for the icosahedron (0.957) and
                // for eight faces of the rhombic dodecahedron (0.707); the rest are unit.
                let l = len(*n);
                let short = match (faces, per_face) {
                    (20, _) => (l - 0.9575).abs() < 1e-3,
                    (12, 4) => (l - 0.5f64.sqrt()).abs() < 1e-6,
                    _ => false,
                };
                assert!(short || (l - 1.0).abs() < 1e-6, "normal {n:?}");
            }
            let w = wire();
            assert_eq!(w.len(), faces);
            let mut edges = std::collections::HashMap::new();
            for b in &w {
                assert_eq!((b.mode, b.vertices.len()), (gl::LINE_LOOP, per_face));
                let n = b.normals[0];
                for k in 0..per_face {
                    let (a, c) = (b.vertices[k], b.vertices[(k + 1) % per_face]);
                    // On the face's plane: the same distance along the normal.
                    let d = |v: [f32; 3]| dot(sub(v, [0.0; 3]), sub(n, [0.0; 3]));
                    assert!((d(a) - d(b.vertices[0])).abs() < 1e-5);
                    assert!(d(a) > 0.0);
                    assert!(len(a) <= radius + 1e-6);
                    *edges.entry((bits(a), bits(c))).or_insert(0) += 1;
                }
            }
            for ((a, c), k) in &edges {
                assert_eq!(*k, 1, "edge used twice the same way");
                assert_eq!(edges.get(&(*c, *a)), Some(&1), "edge without its twin");
            }
        }
    }

    #[test]
    fn sponge_counts_offsets_and_bad_input() {
        for levels in 0..=4 {
            let s = solid_sierpinski_sponge(levels, [0.0; 3], 1.0);
            assert_eq!(total(&s), 12 << (2 * levels));
            assert_eq!(check_front_faces_outward(&s), 4 << (2 * levels));
            let w = wire_sierpinski_sponge(levels, [0.0; 3], 1.0);
            assert_eq!(w.len(), 4 << (2 * levels));
        }
        // Level 1 at an offset: four half tetrahedra, each at offset + corner / 2.
        let s = solid_sierpinski_sponge(1, [1.0, 2.0, 3.0], 2.0);
        let v = &s[0].vertices;
        for (k, c) in TETRAHEDRON_V.iter().enumerate() {
            let centre: [f64; 3] = (0..3)
                .map(|i| {
                    v[12 * k..12 * k + 12]
                        .iter()
                        .map(|p| f64::from(p[i]))
                        .sum::<f64>()
                        / 12.0
                })
                .collect::<Vec<_>>()
                .try_into()
                .unwrap();
            for i in 0..3 {
                let want = [1.0, 2.0, 3.0][i] + f64::from(c[i]);
                assert!((centre[i] - want).abs() < 1e-5, "child {k}: {centre:?}");
            }
        }
        for levels in [-1, i32::MIN, MAX_SPONGE_LEVELS + 1, 16, i32::MAX] {
            assert!(solid_sierpinski_sponge(levels, [0.0; 3], 1.0).is_empty());
            assert!(wire_sierpinski_sponge(levels, [0.0; 3], 1.0).is_empty());
        }
        assert_eq!(
            total(&solid_sierpinski_sponge(MAX_SPONGE_LEVELS, [0.0; 3], 1.0)),
            12 << 16
        );
        assert_eq!(
            total(&solid_sierpinski_sponge(0, [f64::NAN; 3], f64::INFINITY)),
            12
        );
    }

    /// The teaset: counts, unit normals (none NaN), texture coordinates on the solid ones
    /// only, and freeglut's clockwise front faces: nearly every triangle with area winds
    /// clockwise about its normals (the few others sit at the lid knob's and spout's
    /// creases, where freeglut's normals are as they are).
    #[test]
    fn teaset_counts_normals_and_clockwise_winding() {
        type Shape = fn(f64) -> Vec<Batch>;
        let cases: [(Shape, Shape, usize); 3] = [
            (solid_teapot, wire_teapot, 32),
            (solid_teacup, wire_teacup, 26),
            (solid_teaspoon, wire_teaspoon, 16),
        ];
        for (solid, wire, patches) in cases {
            for size in [1.0, 0.5, 3.0] {
                let s = solid(size);
                assert_eq!(modes(&s), [gl::TRIANGLES]);
                assert_eq!(total(&s), patches * 49 * 6);
                assert_eq!(s[0].texcoords.len(), s[0].vertices.len());
                assert!(
                    s[0].texcoords
                        .iter()
                        .all(|t| (0.0..=1.0).contains(&t[0]) && (0.0..=1.0).contains(&t[1]))
                );
                // Unit normals, except where the tangents vanish: freeglut's teaspoon has
                // three such grid points near its tip, with NaN normals (0 / 0), as here.
                let mut nan = std::collections::HashSet::new();
                for (v, n) in s[0].vertices.iter().zip(&s[0].normals) {
                    if n.iter().any(|c| c.is_nan()) {
                        nan.insert(bits(*v));
                    } else {
                        assert!((len(*n) - 1.0).abs() < 1e-5, "normal {n:?}");
                    }
                }
                assert_eq!(nan.len(), if patches == 16 { 3 } else { 0 });
                let (mut cw, mut ccw) = (0, 0);
                for t in 0..s[0].vertices.len() / 3 {
                    let [a, p, q] = [3 * t, 3 * t + 1, 3 * t + 2];
                    let c = cross(
                        sub(s[0].vertices[p], s[0].vertices[a]),
                        sub(s[0].vertices[q], s[0].vertices[a]),
                    );
                    if dot(c, c).sqrt() < 1e-7 * size * size {
                        continue;
                    }
                    let n = sub(s[0].normals[a], [0.0; 3]);
                    if dot(c, n) < 0.0 { cw += 1 } else { ccw += 1 }
                }
                assert!(
                    ccw * 50 < cw,
                    "{patches} patches: {cw} clockwise, {ccw} not"
                );
                let w = wire(size);
                assert_eq!(w.len(), patches * 20);
                assert!(w.iter().all(|b| b.mode == gl::LINE_STRIP
                    && b.vertices.len() == 10
                    && b.texcoords.is_empty()));
            }
        }
        // Size scales the teapot: half the control points' size (spout tip at x 1.72,
        // handle at -1.5, 1.575 above and below its centre).
        let extent = |bs: &[Batch], c: usize| {
            let it = || bs.iter().flat_map(|b| &b.vertices).map(move |v| v[c]);
            (it().fold(f32::MAX, f32::min), it().fold(f32::MIN, f32::max))
        };
        let (x0, x1) = extent(&solid_teapot(1.0), 0);
        assert!(
            (1.7..1.75).contains(&x1) && (-1.55..-1.45).contains(&x0),
            "{x0} {x1}"
        );
        let (y0, y1) = extent(&solid_teapot(1.0), 1);
        assert!(
            (y0 + 0.7875).abs() < 1e-6 && (y1 - 0.7875).abs() < 1e-6,
            "{y0} {y1}"
        );
        let (x0_2, x1_2) = extent(&solid_teapot(2.0), 0);
        assert!((x0_2 - 2.0 * x0).abs() < 1e-5 && (x1_2 - 2.0 * x1).abs() < 1e-5);
        // Bad sizes never panic; 0 collapses to the origin with finite normals.
        for size in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e300] {
            let s = solid_teapot(size);
            assert_eq!(total(&s), 9408);
            let _ = wire_teaspoon(size);
        }
        assert!(
            solid_teapot(0.0)[0]
                .normals
                .iter()
                .all(|n| n.iter().all(|c| c.is_finite()))
        );
    }
}
