//! GLU quadrics: `gluSphere`, `gluCylinder`, `gluDisk` and `gluPartialDisk`, ported from
//! SGI's GLU (`libutil/quad.c`, the code Mesa's libGLU ships) so that they make the same
//! GL calls: the same primitives, vertices in the same order, the same normals and
//! texture coordinates, computed in the same precision (`GLfloat` caches filled from the
//! C library's double `sin`/`cos`, with the same mixed float/double expressions).
//!
//! The drawing functions emit through a [`QuadricSink`]; the [`Context`] is one (each
//! call is the GL command of that name), and tests record the calls with another.
//!
//! One deliberate difference: where SGI's code reads caches it did not fill (flat normals
//! with `GLU_POINT` or `GLU_SILHOUETTE`, which use the smooth-normal caches; the sphere's
//! south-pole normal when `stacks > slices`, which reads the slice cache at index
//! `stacks`), it passes uninitialized stack memory to `glNormal3f`. Here the caches are
//! always filled, with the values SGI computes when it needs them, and the slice caches
//! hold 0 past `slices`.

use crate::context::Context;
use crate::gl_enums as gl;

use super::{GLU_INVALID_ENUM, GLU_INVALID_VALUE};

/// `GLU_SMOOTH`
pub const GLU_SMOOTH: u32 = 100000;
/// `GLU_FLAT`
pub const GLU_FLAT: u32 = 100001;
/// `GLU_NONE`
pub const GLU_NONE: u32 = 100002;
/// `GLU_POINT`
pub const GLU_POINT: u32 = 100010;
/// `GLU_LINE`
pub const GLU_LINE: u32 = 100011;
/// `GLU_FILL`
pub const GLU_FILL: u32 = 100012;
/// `GLU_SILHOUETTE`
pub const GLU_SILHOUETTE: u32 = 100013;
/// `GLU_OUTSIDE`
pub const GLU_OUTSIDE: u32 = 100020;
/// `GLU_INSIDE`
pub const GLU_INSIDE: u32 = 100021;
/// `GLU_ERROR` (the one quadric callback)
pub const GLU_ERROR: u32 = 100103;

/// SGI's cache size: at most `CACHE_SIZE - 1` slices (and sphere stacks) are drawn.
const CACHE_SIZE: usize = 240;

const PI: f64 = std::f64::consts::PI;

/// A quadric's drawing settings (`GLUquadric` without its error callback), captured by
/// value when a quadric is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct QuadricSettings {
    /// `gluQuadricNormals`: GLU_SMOOTH, GLU_FLAT or GLU_NONE.
    pub normals: u32,
    /// `gluQuadricTexture`.
    pub texture: bool,
    /// `gluQuadricOrientation`: GLU_OUTSIDE or GLU_INSIDE.
    pub orientation: u32,
    /// `gluQuadricDrawStyle`: GLU_FILL, GLU_LINE, GLU_SILHOUETTE or GLU_POINT.
    pub draw_style: u32,
}

impl Default for QuadricSettings {
    /// `gluNewQuadric`'s: smooth normals, no texture coordinates, outside, filled.
    fn default() -> Self {
        QuadricSettings {
            normals: GLU_SMOOTH,
            texture: false,
            orientation: GLU_OUTSIDE,
            draw_style: GLU_FILL,
        }
    }
}

impl QuadricSettings {
    /// `gluQuadricNormals`: Err(GLU_INVALID_ENUM), and no change, for another value.
    pub fn set_normals(&mut self, v: u32) -> Result<(), u32> {
        match v {
            GLU_SMOOTH | GLU_FLAT | GLU_NONE => {
                self.normals = v;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }

    /// `gluQuadricOrientation`: Err(GLU_INVALID_ENUM), and no change, for another value.
    pub fn set_orientation(&mut self, v: u32) -> Result<(), u32> {
        match v {
            GLU_OUTSIDE | GLU_INSIDE => {
                self.orientation = v;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }

    /// `gluQuadricDrawStyle`: Err(GLU_INVALID_ENUM), and no change, for another value.
    pub fn set_draw_style(&mut self, v: u32) -> Result<(), u32> {
        match v {
            GLU_POINT | GLU_LINE | GLU_FILL | GLU_SILHOUETTE => {
                self.draw_style = v;
                Ok(())
            }
            _ => Err(GLU_INVALID_ENUM),
        }
    }

    fn outside(&self) -> bool {
        self.orientation == GLU_OUTSIDE
    }
}

/// Where a quadric's GL calls go.
pub trait QuadricSink {
    /// `glBegin(mode)`.
    fn begin(&mut self, mode: u32);
    /// `glEnd()`.
    fn end(&mut self);
    /// `glNormal3f`.
    fn normal(&mut self, x: f32, y: f32, z: f32);
    /// `glTexCoord2f`.
    fn tex_coord(&mut self, s: f32, t: f32);
    /// `glVertex3f`.
    fn vertex(&mut self, x: f32, y: f32, z: f32);
}

impl QuadricSink for Context {
    fn begin(&mut self, mode: u32) {
        let r = Context::begin(self, mode);
        self.record(r);
    }
    fn end(&mut self) {
        let r = Context::end(self);
        self.record(r);
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        self.normal3f(x, y, z);
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        self.tex_coord4f(s, t, 0.0, 1.0);
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        self.vertex3f(x, y, z);
    }
}

/// C's `(float) sin(x)` for a float `x`.
fn sin(x: f32) -> f32 {
    (x as f64).sin() as f32
}

/// C's `(float) cos(x)` for a float `x`.
fn cos(x: f32) -> f32 {
    (x as f64).cos() as f32
}

/// C's `(float) a / b` for ints.
fn ratio(a: i32, b: i32) -> f32 {
    a as f32 / b as f32
}

/// C's `(float) (a * b + 0.5)` for floats `a`, `b` (the sum in double).
fn half_plus(a: f32, b: f32) -> f32 {
    ((a * b) as f64 + 0.5) as f32
}

type Cache = [f32; CACHE_SIZE];

/// The error `gluCylinder` reports for these arguments (GLU_INVALID_VALUE), if any;
/// `slices` past 239 are first reduced to 239, as SGI's.
pub fn cylinder_error(base: f64, top: f64, height: f64, slices: i32, stacks: i32) -> Option<u32> {
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    if slices < 2 || stacks < 1 || base < 0.0 || top < 0.0 || height < 0.0 {
        return Some(GLU_INVALID_VALUE);
    }
    let delta = (base - top) as f32;
    let length = (((delta * delta) as f64) + height * height).sqrt() as f32;
    (length == 0.0).then_some(GLU_INVALID_VALUE)
}

/// `gluCylinder`: nothing for arguments [`cylinder_error`] refuses.
pub fn cylinder(
    out: &mut impl QuadricSink,
    q: &QuadricSettings,
    base: f64,
    top: f64,
    height: f64,
    slices: i32,
    stacks: i32,
) {
    if cylinder_error(base, top, height, slices, stacks).is_some() {
        return;
    }
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    let n = slices as usize;
    let delta_radius = (base - top) as f32;
    let length = (((delta_radius * delta_radius) as f64) + height * height).sqrt() as f32;
    let z_normal = delta_radius / length;
    let xy_ratio = (height / length as f64) as f32;
    let sign = if q.outside() { 1.0 } else { -1.0 };

    let (mut sin_c, mut cos_c): (Cache, Cache) = ([0.0; CACHE_SIZE], [0.0; CACHE_SIZE]);
    let (mut sin_c2, mut cos_c2): (Cache, Cache) = ([0.0; CACHE_SIZE], [0.0; CACHE_SIZE]);
    let (mut sin_c3, mut cos_c3): (Cache, Cache) = ([0.0; CACHE_SIZE], [0.0; CACHE_SIZE]);
    for i in 0..n {
        let angle = (2.0 * PI * i as f64 / slices as f64) as f32;
        sin_c2[i] = (sign * xy_ratio as f64 * (angle as f64).sin()) as f32;
        cos_c2[i] = (sign * xy_ratio as f64 * (angle as f64).cos()) as f32;
        sin_c[i] = sin(angle);
        cos_c[i] = cos(angle);
    }
    for i in 0..n {
        let angle = (2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32;
        sin_c3[i] = (sign * xy_ratio as f64 * (angle as f64).sin()) as f32;
        cos_c3[i] = (sign * xy_ratio as f64 * (angle as f64).cos()) as f32;
    }
    for c in [
        &mut sin_c,
        &mut cos_c,
        &mut sin_c2,
        &mut cos_c2,
        &mut sin_c3,
        &mut cos_c3,
    ] {
        c[n] = c[0];
    }

    let z_at = |j: i32| (j as f64 * height / stacks as f64) as f32;
    let radius_at = |j: i32| (base - (delta_radius * ratio(j, stacks)) as f64) as f32;
    let tex = |out: &mut dyn QuadricSinkDyn, i: i32, j: i32| {
        if q.texture {
            out.tex_coord(1.0 - ratio(i, slices), ratio(j, stacks));
        }
    };
    // The normal SGI gives each vertex of a ring (flat: the face's; smooth: the vertex's).
    let ring_normal = |out: &mut dyn QuadricSinkDyn, i: usize| match q.normals {
        GLU_FLAT => out.normal(sin_c3[i], cos_c3[i], z_normal),
        GLU_SMOOTH => out.normal(sin_c2[i], cos_c2[i], z_normal),
        _ => {}
    };
    let out: &mut dyn QuadricSinkDyn = out;

    match q.draw_style {
        GLU_FILL => {
            for j in 0..stacks {
                let (z_low, z_high) = (z_at(j), z_at(j + 1));
                let (r_low, r_high) = (radius_at(j), radius_at(j + 1));
                out.begin(gl::QUAD_STRIP);
                for i in 0..=slices {
                    let k = i as usize;
                    ring_normal(out, k);
                    let (lo, hi) = if q.outside() { (j, j + 1) } else { (j + 1, j) };
                    let (r_a, z_a, r_b, z_b) = if q.outside() {
                        (r_low, z_low, r_high, z_high)
                    } else {
                        (r_high, z_high, r_low, z_low)
                    };
                    tex(out, i, lo);
                    out.vertex(r_a * sin_c[k], r_a * cos_c[k], z_a);
                    tex(out, i, hi);
                    out.vertex(r_b * sin_c[k], r_b * cos_c[k], z_b);
                }
                out.end();
            }
        }
        GLU_POINT => {
            out.begin(gl::POINTS);
            for i in 0..slices {
                let k = i as usize;
                if matches!(q.normals, GLU_FLAT | GLU_SMOOTH) {
                    out.normal(sin_c2[k], cos_c2[k], z_normal);
                }
                for j in 0..=stacks {
                    let (z, r) = (z_at(j), radius_at(j));
                    tex(out, i, j);
                    out.vertex(r * sin_c[k], r * cos_c[k], z);
                }
            }
            out.end();
        }
        GLU_LINE | GLU_SILHOUETTE => {
            // GLU_LINE draws the inner rings, then (falling through) what GLU_SILHOUETTE
            // draws: the two end rings and the slice lines.
            let inner = if q.draw_style == GLU_LINE {
                1..stacks
            } else {
                1..1
            };
            for j in inner.chain([0, stacks]) {
                let (z, r) = (z_at(j), radius_at(j));
                out.begin(gl::LINE_STRIP);
                for i in 0..=slices {
                    let k = i as usize;
                    ring_normal(out, k);
                    tex(out, i, j);
                    out.vertex(r * sin_c[k], r * cos_c[k], z);
                }
                out.end();
            }
            for i in 0..slices {
                let k = i as usize;
                if matches!(q.normals, GLU_FLAT | GLU_SMOOTH) {
                    out.normal(sin_c2[k], cos_c2[k], 0.0);
                }
                out.begin(gl::LINE_STRIP);
                for j in 0..=stacks {
                    let (z, r) = (z_at(j), radius_at(j));
                    tex(out, i, j);
                    out.vertex(r * sin_c[k], r * cos_c[k], z);
                }
                out.end();
            }
        }
        _ => {}
    }
}

/// [`QuadricSink`] as a trait object (the drawing code is written once over it).
trait QuadricSinkDyn {
    fn begin(&mut self, mode: u32);
    fn end(&mut self);
    fn normal(&mut self, x: f32, y: f32, z: f32);
    fn tex_coord(&mut self, s: f32, t: f32);
    fn vertex(&mut self, x: f32, y: f32, z: f32);
}

impl<T: QuadricSink> QuadricSinkDyn for T {
    fn begin(&mut self, mode: u32) {
        QuadricSink::begin(self, mode)
    }
    fn end(&mut self) {
        QuadricSink::end(self)
    }
    fn normal(&mut self, x: f32, y: f32, z: f32) {
        QuadricSink::normal(self, x, y, z)
    }
    fn tex_coord(&mut self, s: f32, t: f32) {
        QuadricSink::tex_coord(self, s, t)
    }
    fn vertex(&mut self, x: f32, y: f32, z: f32) {
        QuadricSink::vertex(self, x, y, z)
    }
}

/// The error `gluPartialDisk` (and `gluDisk`) reports for these arguments
/// (GLU_INVALID_VALUE), if any; `slices` past 239 are first reduced to 239.
pub fn disk_error(inner: f64, outer: f64, slices: i32, loops: i32) -> Option<u32> {
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer)
        .then_some(GLU_INVALID_VALUE)
}

/// `gluDisk`: `gluPartialDisk` from 0 through 360 degrees.
pub fn disk(
    out: &mut impl QuadricSink,
    q: &QuadricSettings,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
) {
    partial_disk(out, q, inner, outer, slices, loops, 0.0, 360.0)
}

/// `gluPartialDisk`: nothing for arguments [`disk_error`] refuses. As SGI's, a sweep
/// below -360 becomes 360 (not -360), one above 360 becomes 360, and a negative sweep
/// is drawn from `start + sweep` through `-sweep` degrees.
#[allow(clippy::too_many_arguments)]
pub fn partial_disk(
    out: &mut impl QuadricSink,
    q: &QuadricSettings,
    inner: f64,
    outer: f64,
    slices: i32,
    loops: i32,
    start: f64,
    sweep: f64,
) {
    if disk_error(inner, outer, slices, loops).is_some() {
        return;
    }
    let out: &mut dyn QuadricSinkDyn = out;
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    let n = slices as usize;
    let (mut start, mut sweep) = (start, sweep);
    if sweep < -360.0 {
        sweep = 360.0;
    }
    if sweep > 360.0 {
        sweep = 360.0;
    }
    if sweep < 0.0 {
        start += sweep;
        sweep = -sweep;
    }
    let slices2 = if sweep == 360.0 { slices } else { slices + 1 };
    let delta_radius = (outer - inner) as f32;

    let (mut sin_c, mut cos_c): (Cache, Cache) = ([0.0; CACHE_SIZE], [0.0; CACHE_SIZE]);
    let angle_offset = (start / 180.0 * PI) as f32;
    for i in 0..=n {
        let angle =
            (angle_offset as f64 + ((PI * sweep) / 180.0) * i as f64 / slices as f64) as f32;
        sin_c[i] = sin(angle);
        cos_c[i] = cos(angle);
    }
    if sweep == 360.0 {
        sin_c[n] = sin_c[0];
        cos_c[n] = cos_c[0];
    }

    if matches!(q.normals, GLU_FLAT | GLU_SMOOTH) {
        out.normal(0.0, 0.0, if q.outside() { 1.0 } else { -1.0 });
    }

    let radius_at = |j: i32| (outer - (delta_radius * ratio(j, loops)) as f64) as f32;
    let tex_of = |r: f32| (r as f64 / outer / 2.0) as f32;
    // A vertex at radius r on spoke i, with its texture coordinate when texturing.
    let point = |out: &mut dyn QuadricSinkDyn, r: f32, i: usize| {
        if q.texture {
            let t = tex_of(r);
            out.tex_coord(half_plus(t, sin_c[i]), half_plus(t, cos_c[i]));
        }
        out.vertex(r * sin_c[i], r * cos_c[i], 0.0);
    };

    match q.draw_style {
        GLU_FILL => {
            let finish = if inner == 0.0 {
                out.begin(gl::TRIANGLE_FAN);
                if q.texture {
                    out.tex_coord(0.5, 0.5);
                }
                out.vertex(0.0, 0.0, 0.0);
                let r = radius_at(loops - 1);
                if q.outside() {
                    for i in (0..=n).rev() {
                        point(out, r, i);
                    }
                } else {
                    for i in 0..=n {
                        point(out, r, i);
                    }
                }
                out.end();
                loops - 1
            } else {
                loops
            };
            for j in 0..finish {
                let (r_low, r_high) = (radius_at(j), radius_at(j + 1));
                let (a, b) = if q.outside() {
                    (r_low, r_high)
                } else {
                    (r_high, r_low)
                };
                out.begin(gl::QUAD_STRIP);
                for i in 0..=n {
                    point(out, a, i);
                    point(out, b, i);
                }
                out.end();
            }
        }
        GLU_POINT => {
            out.begin(gl::POINTS);
            for i in 0..slices2 as usize {
                for j in 0..=loops {
                    point(out, radius_at(j), i);
                }
            }
            out.end();
        }
        GLU_LINE => {
            if inner == outer {
                out.begin(gl::LINE_STRIP);
                for i in 0..=n {
                    if q.texture {
                        out.tex_coord(
                            ((sin_c[i] / 2.0) as f64 + 0.5) as f32,
                            ((cos_c[i] / 2.0) as f64 + 0.5) as f32,
                        );
                    }
                    out.vertex(
                        (inner * sin_c[i] as f64) as f32,
                        (inner * cos_c[i] as f64) as f32,
                        0.0,
                    );
                }
                out.end();
                return;
            }
            for j in 0..=loops {
                let r = radius_at(j);
                out.begin(gl::LINE_STRIP);
                for i in 0..=n {
                    point(out, r, i);
                }
                out.end();
            }
            for i in 0..slices2 as usize {
                out.begin(gl::LINE_STRIP);
                for j in 0..=loops {
                    point(out, radius_at(j), i);
                }
                out.end();
            }
        }
        GLU_SILHOUETTE => {
            if sweep < 360.0 {
                for i in [0, n] {
                    out.begin(gl::LINE_STRIP);
                    for j in 0..=loops {
                        point(out, radius_at(j), i);
                    }
                    out.end();
                }
            }
            for j in [0, loops] {
                let r = radius_at(j);
                out.begin(gl::LINE_STRIP);
                for i in 0..=n {
                    point(out, r, i);
                }
                out.end();
                if inner == outer {
                    break;
                }
            }
        }
        _ => {}
    }
}

/// The error `gluSphere` reports for these arguments (GLU_INVALID_VALUE), if any;
/// `slices` and `stacks` past 239 are first reduced to 239.
pub fn sphere_error(radius: f64, slices: i32, stacks: i32) -> Option<u32> {
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    let stacks = stacks.min(CACHE_SIZE as i32 - 1);
    (slices < 2 || stacks < 1 || radius < 0.0).then_some(GLU_INVALID_VALUE)
}

/// `gluSphere`: nothing for arguments [`sphere_error`] refuses.
pub fn sphere(
    out: &mut impl QuadricSink,
    q: &QuadricSettings,
    radius: f64,
    slices: i32,
    stacks: i32,
) {
    if sphere_error(radius, slices, stacks).is_some() {
        return;
    }
    let out: &mut dyn QuadricSinkDyn = out;
    let slices = slices.min(CACHE_SIZE as i32 - 1);
    let stacks = stacks.min(CACHE_SIZE as i32 - 1);
    let (n, m) = (slices as usize, stacks as usize);
    let sign = if q.outside() { 1.0f64 } else { -1.0 };
    let z = || [0.0f32; CACHE_SIZE];
    let (mut sin1a, mut cos1a, mut sin2a, mut cos2a, mut sin3a, mut cos3a) =
        (z(), z(), z(), z(), z(), z());
    let (mut sin1b, mut cos1b, mut sin2b, mut cos2b, mut sin3b, mut cos3b) =
        (z(), z(), z(), z(), z(), z());

    for i in 0..n {
        let angle = (2.0 * PI * i as f64 / slices as f64) as f32;
        sin1a[i] = sin(angle);
        cos1a[i] = cos(angle);
        sin2a[i] = sin1a[i];
        cos2a[i] = cos1a[i];
    }
    for j in 0..=m {
        let angle = (PI * j as f64 / stacks as f64) as f32;
        sin2b[j] = (sign * (angle as f64).sin()) as f32;
        cos2b[j] = (sign * (angle as f64).cos()) as f32;
        sin1b[j] = (radius * (angle as f64).sin()) as f32;
        cos1b[j] = (radius * (angle as f64).cos()) as f32;
    }
    // Make sure it comes to a point.
    sin1b[0] = 0.0;
    sin1b[m] = 0.0;
    for i in 0..n {
        let angle = (2.0 * PI * (i as f64 - 0.5) / slices as f64) as f32;
        sin3a[i] = sin(angle);
        cos3a[i] = cos(angle);
    }
    for j in 0..=m {
        let angle = (PI * (j as f64 - 0.5) / stacks as f64) as f32;
        sin3b[j] = (sign * (angle as f64).sin()) as f32;
        cos3b[j] = (sign * (angle as f64).cos()) as f32;
    }
    for c in [
        &mut sin1a, &mut cos1a, &mut sin2a, &mut cos2a, &mut sin3a, &mut cos3a,
    ] {
        c[n] = c[0];
    }

    let smooth = q.normals == GLU_SMOOTH;
    let flat = q.normals == GLU_FLAT;
    let tex = |out: &mut dyn QuadricSinkDyn, i: i32, j: i32| {
        if q.texture {
            out.tex_coord(1.0 - ratio(i, slices), 1.0 - ratio(j, stacks));
        }
    };

    match q.draw_style {
        GLU_FILL => {
            let (start, finish);
            if !q.texture {
                // The poles as triangle fans (with texture coordinates the apex would need
                // a coordinate per triangle).
                start = 1;
                finish = m - 1;
                for north in [true, false] {
                    let (s2, z_high, s3, c3);
                    if north {
                        s2 = sin1b[1];
                        z_high = cos1b[1];
                        (s3, c3) = if flat {
                            (sin3b[1], cos3b[1])
                        } else {
                            (sin2b[1], cos2b[1])
                        };
                        if smooth {
                            out.normal(sin2a[0] * sin2b[0], cos2a[0] * sin2b[0], cos2b[0]);
                        }
                    } else {
                        s2 = sin1b[m - 1];
                        z_high = cos1b[m - 1];
                        (s3, c3) = if flat {
                            (sin3b[m], cos3b[m])
                        } else {
                            (sin2b[m - 1], cos2b[m - 1])
                        };
                        if smooth {
                            out.normal(sin2a[m] * sin2b[m], cos2a[m] * sin2b[m], cos2b[m]);
                        }
                    }
                    out.begin(gl::TRIANGLE_FAN);
                    out.vertex(0.0, 0.0, (if north { radius } else { -radius }) as f32);
                    // Counterclockwise seen from outside: north from slice n down, south
                    // from 0 up (and the other way round inside).
                    let descending = north == q.outside();
                    let order: Box<dyn Iterator<Item = usize>> = if descending {
                        Box::new((0..=n).rev())
                    } else {
                        Box::new(0..=n)
                    };
                    for i in order {
                        if smooth {
                            out.normal(sin2a[i] * s3, cos2a[i] * s3, c3);
                        } else if flat {
                            if descending {
                                if i != n {
                                    out.normal(sin3a[i + 1] * s3, cos3a[i + 1] * s3, c3);
                                }
                            } else {
                                out.normal(sin3a[i] * s3, cos3a[i] * s3, c3);
                            }
                        }
                        out.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high);
                    }
                    out.end();
                }
            } else {
                start = 0;
                finish = m;
            }
            for j in start..finish {
                let (z_low, z_high) = (cos1b[j], cos1b[j + 1]);
                let (s1, s2) = (sin1b[j], sin1b[j + 1]);
                let (mut s3, mut c3, mut s4, mut c4) = (0.0, 0.0, 0.0, 0.0);
                if flat {
                    (s4, c4) = (sin3b[j + 1], cos3b[j + 1]);
                } else if smooth {
                    if q.outside() {
                        (s3, c3, s4, c4) = (sin2b[j + 1], cos2b[j + 1], sin2b[j], cos2b[j]);
                    } else {
                        (s3, c3, s4, c4) = (sin2b[j], cos2b[j], sin2b[j + 1], cos2b[j + 1]);
                    }
                }
                let (j, ji) = (j as i32, j as i32 + 1);
                out.begin(gl::QUAD_STRIP);
                for i in 0..=n {
                    let ii = i as i32;
                    if smooth {
                        out.normal(sin2a[i] * s3, cos2a[i] * s3, c3);
                    }
                    if q.outside() {
                        tex(out, ii, ji);
                        out.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high);
                    } else {
                        tex(out, ii, j);
                        out.vertex(s1 * sin1a[i], s1 * cos1a[i], z_low);
                    }
                    if smooth {
                        out.normal(sin2a[i] * s4, cos2a[i] * s4, c4);
                    } else if flat {
                        out.normal(sin3a[i] * s4, cos3a[i] * s4, c4);
                    }
                    if q.outside() {
                        tex(out, ii, j);
                        out.vertex(s1 * sin1a[i], s1 * cos1a[i], z_low);
                    } else {
                        tex(out, ii, ji);
                        out.vertex(s2 * sin1a[i], s2 * cos1a[i], z_high);
                    }
                }
                out.end();
            }
        }
        GLU_POINT => {
            out.begin(gl::POINTS);
            for j in 0..=m {
                let (s1, c1) = (sin1b[j], cos1b[j]);
                let (s2, c2) = (sin2b[j], cos2b[j]);
                for i in 0..n {
                    if smooth || flat {
                        out.normal(sin2a[i] * s2, cos2a[i] * s2, c2);
                    }
                    tex(out, i as i32, j as i32);
                    out.vertex(s1 * sin1a[i], s1 * cos1a[i], c1);
                }
            }
            out.end();
        }
        GLU_LINE | GLU_SILHOUETTE => {
            for j in 1..m {
                let (s1, c1) = (sin1b[j], cos1b[j]);
                let (s2, c2) = (sin2b[j], cos2b[j]);
                out.begin(gl::LINE_STRIP);
                for i in 0..=n {
                    if flat {
                        out.normal(sin3a[i] * s2, cos3a[i] * s2, c2);
                    } else if smooth {
                        out.normal(sin2a[i] * s2, cos2a[i] * s2, c2);
                    }
                    tex(out, i as i32, j as i32);
                    out.vertex(s1 * sin1a[i], s1 * cos1a[i], c1);
                }
                out.end();
            }
            for i in 0..n {
                let (s1, c1) = (sin1a[i], cos1a[i]);
                let (s2, c2) = (sin2a[i], cos2a[i]);
                out.begin(gl::LINE_STRIP);
                for j in 0..=m {
                    if flat {
                        out.normal(s2 * sin3b[j], c2 * sin3b[j], cos3b[j]);
                    } else if smooth {
                        out.normal(s2 * sin2b[j], c2 * sin2b[j], cos2b[j]);
                    }
                    tex(out, i as i32, j as i32);
                    out.vertex(s1 * sin1b[j], c1 * sin1b[j], cos1b[j]);
                }
                out.end();
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A vertex and the normal current when it was given.
    type Vertex = ([f32; 3], [f32; 3]);

    /// The primitives drawn: (mode, vertices).
    #[derive(Default)]
    struct Prims {
        prims: Vec<(u32, Vec<Vertex>)>,
        normal: [f32; 3],
        normals_set: usize,
        tex_set: usize,
    }

    impl QuadricSink for Prims {
        fn begin(&mut self, mode: u32) {
            self.prims.push((mode, Vec::new()));
        }
        fn end(&mut self) {}
        fn normal(&mut self, x: f32, y: f32, z: f32) {
            self.normal = [x, y, z];
            self.normals_set += 1;
        }
        fn tex_coord(&mut self, _: f32, _: f32) {
            self.tex_set += 1;
        }
        fn vertex(&mut self, x: f32, y: f32, z: f32) {
            let n = self.normal;
            self.prims.last_mut().unwrap().1.push(([x, y, z], n));
        }
    }

    impl Prims {
        fn shape(&self) -> Vec<(u32, usize)> {
            self.prims.iter().map(|(m, v)| (*m, v.len())).collect()
        }
    }

    fn settings(draw_style: u32, normals: u32, orientation: u32, texture: bool) -> QuadricSettings {
        QuadricSettings {
            normals,
            texture,
            orientation,
            draw_style,
        }
    }

    #[test]
    fn sphere_fill_is_two_fans_and_quad_strips_or_strips_only_when_textured() {
        let mut p = Prims::default();
        sphere(
            &mut p,
            &settings(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, false),
            2.0,
            6,
            4,
        );
        let mut want = vec![(gl::TRIANGLE_FAN, 8), (gl::TRIANGLE_FAN, 8)];
        want.extend([(gl::QUAD_STRIP, 14); 2]);
        assert_eq!(p.shape(), want);
        let mut p = Prims::default();
        sphere(
            &mut p,
            &settings(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, true),
            2.0,
            6,
            4,
        );
        assert_eq!(p.shape(), vec![(gl::QUAD_STRIP, 14); 4]);
        assert_eq!(p.tex_set, 4 * 14);
    }

    #[test]
    fn smooth_sphere_normals_are_the_unit_radius_outside_and_its_opposite_inside() {
        for (orientation, sign) in [(GLU_OUTSIDE, 1.0f32), (GLU_INSIDE, -1.0)] {
            let mut p = Prims::default();
            sphere(
                &mut p,
                &settings(GLU_FILL, GLU_SMOOTH, orientation, true),
                2.0,
                9,
                7,
            );
            for (_, verts) in &p.prims {
                for (v, n) in verts {
                    for k in 0..3 {
                        assert!((n[k] * sign - v[k] / 2.0).abs() < 1e-5, "{v:?} {n:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn sphere_lines_points_and_counts_clamp() {
        let mut p = Prims::default();
        sphere(
            &mut p,
            &settings(GLU_LINE, GLU_NONE, GLU_OUTSIDE, false),
            1.0,
            5,
            3,
        );
        let mut want = vec![(gl::LINE_STRIP, 6); 2];
        want.extend([(gl::LINE_STRIP, 4); 5]);
        assert_eq!(p.shape(), want);
        assert_eq!(p.normals_set, 0);
        let mut p = Prims::default();
        sphere(
            &mut p,
            &settings(GLU_POINT, GLU_SMOOTH, GLU_OUTSIDE, false),
            1.0,
            400,
            2,
        );
        assert_eq!(p.shape(), vec![(gl::POINTS, 239 * 3)]);
    }

    #[test]
    fn cylinder_strips_rings_and_slice_lines() {
        let s = |d| settings(d, GLU_FLAT, GLU_OUTSIDE, false);
        let mut p = Prims::default();
        cylinder(&mut p, &s(GLU_FILL), 1.0, 0.5, 2.0, 8, 3);
        assert_eq!(p.shape(), vec![(gl::QUAD_STRIP, 18); 3]);
        // Every vertex has a normal perpendicular to the slant: (cos a, sin a) * h/len, dr/len.
        let mut p = Prims::default();
        cylinder(
            &mut p,
            &settings(GLU_LINE, GLU_SMOOTH, GLU_OUTSIDE, false),
            1.0,
            0.5,
            2.0,
            8,
            3,
        );
        let mut want = vec![(gl::LINE_STRIP, 9); 4];
        want.extend([(gl::LINE_STRIP, 4); 8]);
        assert_eq!(p.shape(), want);
        let (_, ring) = &p.prims[0];
        for (v, n) in ring {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            assert!((len - 1.0).abs() < 1e-5 && (n[2] - 0.5 / 4.25f32.sqrt()).abs() < 1e-6);
            assert!(
                (v[0] * n[1] - v[1] * n[0]).abs() < 1e-5,
                "normal points away from the axis"
            );
        }
        let mut p = Prims::default();
        cylinder(
            &mut p,
            &settings(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE, false),
            1.0,
            0.5,
            2.0,
            8,
            3,
        );
        let mut want = vec![(gl::LINE_STRIP, 9); 2];
        want.extend([(gl::LINE_STRIP, 4); 8]);
        assert_eq!(p.shape(), want);
    }

    #[test]
    fn disks_fans_strips_points_and_silhouettes() {
        let mut p = Prims::default();
        disk(
            &mut p,
            &settings(GLU_FILL, GLU_SMOOTH, GLU_OUTSIDE, false),
            0.0,
            1.0,
            6,
            3,
        );
        assert_eq!(
            p.shape(),
            vec![
                (gl::TRIANGLE_FAN, 8),
                (gl::QUAD_STRIP, 14),
                (gl::QUAD_STRIP, 14)
            ]
        );
        assert_eq!((p.normals_set, p.normal), (1, [0.0, 0.0, 1.0]));
        let mut p = Prims::default();
        disk(
            &mut p,
            &settings(GLU_POINT, GLU_SMOOTH, GLU_INSIDE, false),
            0.5,
            1.0,
            6,
            3,
        );
        assert_eq!(p.shape(), vec![(gl::POINTS, 6 * 4)]);
        assert_eq!(p.normal, [0.0, 0.0, -1.0]);
        // A partial disk has one more spoke than slices, and silhouette edges on its sides.
        let mut p = Prims::default();
        let q = settings(GLU_POINT, GLU_NONE, GLU_OUTSIDE, false);
        partial_disk(&mut p, &q, 0.5, 1.0, 6, 3, 10.0, 90.0);
        assert_eq!(p.shape(), vec![(gl::POINTS, 7 * 4)]);
        let mut p = Prims::default();
        let q = settings(GLU_SILHOUETTE, GLU_NONE, GLU_OUTSIDE, false);
        partial_disk(&mut p, &q, 0.5, 1.0, 6, 3, 10.0, 90.0);
        assert_eq!(
            p.shape(),
            vec![
                (gl::LINE_STRIP, 4),
                (gl::LINE_STRIP, 4),
                (gl::LINE_STRIP, 7),
                (gl::LINE_STRIP, 7)
            ]
        );
        // A negative sweep starts at start + sweep.
        let mut p = Prims::default();
        let q = settings(GLU_LINE, GLU_NONE, GLU_OUTSIDE, false);
        partial_disk(&mut p, &q, 1.0, 1.0, 4, 1, 90.0, -90.0);
        let (_, v) = &p.prims[0];
        assert_eq!(v.len(), 5);
        assert!(
            v[0].0[0].abs() < 1e-6 && (v[0].0[1] - 1.0).abs() < 1e-6,
            "{:?}",
            v[0]
        );
        assert!(
            (v[4].0[0] - 1.0).abs() < 1e-6 && v[4].0[1].abs() < 1e-6,
            "{:?}",
            v[4]
        );
    }

    #[test]
    fn bad_arguments_draw_nothing_and_name_the_error() {
        assert_eq!(sphere_error(-1.0, 8, 8), Some(GLU_INVALID_VALUE));
        assert_eq!(sphere_error(1.0, 1, 8), Some(GLU_INVALID_VALUE));
        assert_eq!(sphere_error(0.0, 500, 500), None);
        assert_eq!(cylinder_error(0.0, 0.0, 0.0, 8, 1), Some(GLU_INVALID_VALUE));
        assert_eq!(cylinder_error(1.0, 1.0, 1.0, 8, 0), Some(GLU_INVALID_VALUE));
        assert_eq!(cylinder_error(0.0, 1.0, 0.0, 8, 1), None);
        assert_eq!(disk_error(1.5, 1.0, 8, 1), Some(GLU_INVALID_VALUE));
        assert_eq!(disk_error(0.0, 0.0, 8, 1), Some(GLU_INVALID_VALUE));
        assert_eq!(disk_error(1.0, 1.0, 8, 1), None);
        let mut p = Prims::default();
        sphere(&mut p, &QuadricSettings::default(), -1.0, 8, 8);
        cylinder(&mut p, &QuadricSettings::default(), 1.0, 1.0, 1.0, 1, 1);
        disk(&mut p, &QuadricSettings::default(), 0.0, 1.0, 8, 0);
        assert!(p.prims.is_empty() && p.normals_set == 0);
    }

    #[test]
    fn settings_refuse_other_enums_and_keep_their_value() {
        let mut s = QuadricSettings::default();
        assert_eq!(s.set_draw_style(gl::LINE), Err(GLU_INVALID_ENUM));
        assert_eq!(s.set_normals(GLU_OUTSIDE), Err(GLU_INVALID_ENUM));
        assert_eq!(s.set_orientation(GLU_FILL), Err(GLU_INVALID_ENUM));
        assert_eq!(s, QuadricSettings::default());
        s.set_draw_style(GLU_SILHOUETTE).unwrap();
        s.set_normals(GLU_NONE).unwrap();
        s.set_orientation(GLU_INSIDE).unwrap();
        assert_eq!(s, settings(GLU_SILHOUETTE, GLU_NONE, GLU_INSIDE, false));
    }
}
