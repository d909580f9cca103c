//! Triangle rasterization with edge functions in 24.8 fixed point.
//!
//! Rules (GL 1.5 section 3.5.1 and common practice that Mesa follows):
//! - a pixel is covered when its center (x + 0.5, y + 0.5) is inside the triangle;
//! - centers exactly on an edge belong to the triangle only for left and bottom edges (in
//!   GL's window coordinates, y up), as Mesa decides these ties (the spec leaves them open),
//!   so triangles sharing an edge never both cover, and never both miss, a pixel on it;
//! - vertices are snapped to 1/256 pixel first, which makes the rule exact;
//! - color is interpolated perspective-correctly (through 1/w) from plane equations
//!   evaluated at each row's first pixel and stepped per pixel; depth linearly in window
//!   space, in 24.16 fixed point stepped exactly in integers.
//!
//! Each row's covered span is found exactly: triangles under six pixels wide test their
//! few pixel centers with the edge functions; wider ones solve each edge from a float
//! estimate checked by one exact integer evaluation. The span loop then only interpolates
//! and runs the fragment operations, in a routine chosen per triangle for the depth
//! function, depth writes and perspective (`choose_span`).

use super::{RasterOps, RasterVarying, RasterVertex};
use crate::fragment;
use crate::framebuffer::{DEPTH_MAX, Target};
use crate::texture::{self, MAX_UNITS};
use glam::Vec4;
use wide::i32x4;

/// Depth in fixed point: 24-bit depth units with 16 more fractional bits, stepped exactly
/// in integers along a span (so the same triangle always gets the same depths, whichever
/// path draws it).
const Z_SCALE: f64 = DEPTH_MAX as f64 * 65536.0;

/// Sub-pixel bits.
const SUB_BITS: u32 = 8;
const SUB: i64 = 1 << SUB_BITS;
const HALF: i64 = SUB / 2;

/// Coordinates beyond this many pixels are rejected (the clipper's guard band keeps
/// ordinary geometry well inside).
const MAX_COORD: f32 = 1.0e6;

/// Rounds half away from zero, as `f64::round`, with a truncating cast rather than a libm
/// call (the baseline x86-64 target has no rounding instruction).
#[inline(always)]
fn round_i64(v: f64) -> i64 {
    (v + 0.5f64.copysign(v)) as i64
}

/// floor(a / SUB), by an arithmetic shift.
#[inline(always)]
fn floor_sub(a: i64) -> i64 {
    a >> SUB_BITS
}

/// ceil(a / SUB).
#[inline(always)]
fn ceil_sub(a: i64) -> i64 {
    -((-a) >> SUB_BITS)
}

/// An edge function E(px, py) = a * px + b * py + c, in fixed point, with the fill-rule bias.
#[derive(Clone, Copy, Debug)]
struct Edge {
    a: i64,
    b: i64,
    c: i64,
}

impl Edge {
    fn new(xa: i64, ya: i64, xb: i64, yb: i64) -> Edge {
        let (dx, dy) = (xb - xa, yb - ya);
        // Inside of a counter-clockwise (y up) triangle: E > 0. Left edges go down and
        // bottom edges go right; only those keep centers that lie exactly on them.
        let owned = dy < 0 || (dy == 0 && dx > 0);
        let bias = if owned { 0 } else { -1 };
        Edge {
            a: -dy,
            b: dx,
            c: dy * xa - dx * ya + bias,
        }
    }
    #[inline]
    fn at(&self, px: i64, py: i64) -> i64 {
        self.a * px + self.b * py + self.c
    }
}

/// A plane equation value(x, y) = base + dx * (x - x0) + dy * (y - y0), in pixels.
#[derive(Clone, Copy, Debug, Default)]
struct Plane {
    base: f32,
    dx: f32,
    dy: f32,
}

impl Plane {
    /// The value at (x - x0, y - y0) = (fx, fy).
    #[inline(always)]
    fn at(&self, fx: f32, fy: f32) -> f32 {
        self.base + self.dy * fy + self.dx * fx
    }
}

/// Draws one triangle (either winding; culling happened before). With `GL_POLYGON_SMOOTH`
/// on, [`super::smooth::triangle`] draws it instead.
pub fn draw(fb: &mut Target, ops: &RasterOps, v: [&RasterVertex; 3]) {
    if ops.style.polygon_smooth {
        super::smooth::triangle(fb, ops, v, None);
        return;
    }
    draw_with(fb, ops, v, None, None, true);
}

/// Draws one textured triangle: `var` holds its vertices' texture coordinates and
/// secondary colors.
pub fn draw_textured(
    fb: &mut Target,
    ops: &RasterOps,
    v: [&RasterVertex; 3],
    var: [&RasterVarying; 3],
) {
    if ops.style.polygon_smooth {
        super::smooth::triangle(fb, ops, v, Some(var));
        return;
    }
    draw_with(fb, ops, v, Some(var), None, true);
}

/// [`draw`] with the span routine forced, and with or without coverage masks for narrow
/// triangles (tests compare the fast ways with the general ones).
fn draw_with(
    fb: &mut Target,
    ops: &RasterOps,
    v: [&RasterVertex; 3],
    var: Option<[&RasterVarying; 3]>,
    force: Option<SpanFn>,
    masks: bool,
) {
    for p in v {
        if !(p.x.abs() < MAX_COORD && p.y.abs() < MAX_COORD && p.inv_w.is_finite()) {
            return;
        }
    }
    let snap = |f: f32| round_i64((f * SUB as f32) as f64);
    let mut v = v;
    let mut var = var;
    let mut xs = [snap(v[0].x), snap(v[1].x), snap(v[2].x)];
    let mut ys = [snap(v[0].y), snap(v[1].y), snap(v[2].y)];
    let area = (xs[1] - xs[0]) * (ys[2] - ys[0]) - (xs[2] - xs[0]) * (ys[1] - ys[0]);
    if area == 0 {
        return;
    }
    if area < 0 {
        // Make it counter-clockwise, the orientation the edge functions assume.
        v.swap(1, 2);
        if let Some(w) = &mut var {
            w.swap(1, 2);
        }
        xs.swap(1, 2);
        ys.swap(1, 2);
    }
    let [bx0, by0, bx1, by1] = ops.bounds_in(fb);
    // The pixels whose centers lie within the vertices' extent (no other can be covered).
    let min_x = ceil_sub(xs[0].min(xs[1]).min(xs[2]) - HALF).max(bx0 as i64);
    let max_x = floor_sub(xs[0].max(xs[1]).max(xs[2]) - HALF).min(bx1 as i64 - 1);
    let min_y = ceil_sub(ys[0].min(ys[1]).min(ys[2]) - HALF).max(by0 as i64);
    let max_y = floor_sub(ys[0].max(ys[1]).max(ys[2]) - HALF).min(by1 as i64 - 1);
    if min_x > max_x || min_y > max_y {
        return;
    }
    let edges = [
        Edge::new(xs[1], ys[1], xs[2], ys[2]),
        Edge::new(xs[2], ys[2], xs[0], ys[0]),
        Edge::new(xs[0], ys[0], xs[1], ys[1]),
    ];

    // Plane equations from the snapped positions, relative to vertex 0, in pixel units.
    let x0 = xs[0] as f64 / SUB as f64;
    let y0 = ys[0] as f64 / SUB as f64;
    let x10 = (xs[1] - xs[0]) as f64 / SUB as f64;
    let y10 = (ys[1] - ys[0]) as f64 / SUB as f64;
    let x20 = (xs[2] - xs[0]) as f64 / SUB as f64;
    let y20 = (ys[2] - ys[0]) as f64 / SUB as f64;
    let inv_area = 1.0 / (x10 * y20 - x20 * y10);
    let plane64 = |a0: f64, a1: f64, a2: f64| -> (f64, f64, f64) {
        let (d1, d2) = (a1 - a0, a2 - a0);
        (
            a0,
            (d1 * y20 - d2 * y10) * inv_area,
            (d2 * x10 - d1 * x20) * inv_area,
        )
    };
    let z = plane64(v[0].z as f64, v[1].z as f64, v[2].z as f64);

    let flat_color = v[0].color == v[1].color && v[1].color == v[2].color;
    let same_w = v[0].inv_w == v[1].inv_w && v[1].inv_w == v[2].inv_w;
    let perspective = !same_w && !flat_color;
    // 1/w and color planes in f32, four channels at once (depth keeps f64: 24 bits must
    // survive).
    let (fx10, fy10, fx20, fy20, finv) = (
        x10 as f32,
        y10 as f32,
        x20 as f32,
        y20 as f32,
        inv_area as f32,
    );
    let vec_plane = |c0: Vec4, c1: Vec4, c2: Vec4| -> ColorPlane {
        let (d1, d2) = (c1 - c0, c2 - c0);
        ColorPlane {
            base: c0,
            dx: (d1 * fy20 - d2 * fy10) * finv,
            dy: (d2 * fx10 - d1 * fx20) * finv,
        }
    };
    let scalar_plane = |a0: f32, a1: f32, a2: f32| -> Plane {
        let (d1, d2) = (a1 - a0, a2 - a0);
        Plane {
            base: a0,
            dx: (d1 * fy20 - d2 * fy10) * finv,
            dy: (d2 * fx10 - d1 * fx20) * finv,
        }
    };
    let c = |k: usize| Vec4::from_array(v[k].color);
    let (q, color) = if perspective {
        let w = Vec4::new(v[0].inv_w, v[1].inv_w, v[2].inv_w, 0.0);
        let q = scalar_plane(w.x, w.y, w.z);
        (q, vec_plane(c(0) * w.x, c(1) * w.y, c(2) * w.z))
    } else if flat_color {
        (
            Plane::default(),
            ColorPlane {
                base: c(0),
                dx: Vec4::ZERO,
                dy: Vec4::ZERO,
            },
        )
    } else {
        (Plane::default(), vec_plane(c(0), c(1), c(2)))
    };
    let fog = ops.fog.map(|_| {
        if same_w {
            let one = Plane {
                base: 1.0,
                dx: 0.0,
                dy: 0.0,
            };
            (scalar_plane(v[0].fog, v[1].fog, v[2].fog), one)
        } else {
            let w = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
            (
                scalar_plane(v[0].fog * w[0], v[1].fog * w[1], v[2].fog * w[2]),
                scalar_plane(w[0], w[1], w[2]),
            )
        }
    });
    let tex = var.map(|var| {
        let w = [v[0].inv_w, v[1].inv_w, v[2].inv_w];
        Box::new(TexPlanes {
            units: std::array::from_fn(|u| {
                std::array::from_fn(|i| {
                    scalar_plane(
                        var[0].tex[u][i] * w[0],
                        var[1].tex[u][i] * w[1],
                        var[2].tex[u][i] * w[2],
                    )
                })
            }),
            secondary: vec_plane(
                var[0].secondary * w[0],
                var[1].secondary * w[1],
                var[2].secondary * w[2],
            ),
            w: scalar_plane(w[0], w[1], w[2]),
        })
    });
    let setup = Setup {
        x0,
        y0,
        z,
        dz_fixed: round_i64(z.1 * Z_SCALE),
        q,
        color,
        fog,
        tex,
    };

    let width = fb.width;
    let span_fn = force.unwrap_or_else(|| choose_span(ops, perspective));
    let cx = min_x * SUB + HALF;
    let mut e_row: [i64; 3] = std::array::from_fn(|i| edges[i].at(cx, min_y * SUB + HALF));
    let a_sub: [i64; 3] = std::array::from_fn(|i| edges[i].a * SUB);
    let b_sub: [i64; 3] = std::array::from_fn(|i| edges[i].b * SUB);
    // Narrow triangles: every pixel center of the row tested at once (cheaper than
    // solving for the span ends); wide ones: solve. Both test E >= 0 exactly.
    let box_width = max_x - min_x + 1;
    let rows = max_y - min_y + 1;
    if masks && box_width <= MASKED && CoverageLanes::fit(&e_row, &a_sub, &b_sub, rows) {
        let mut lanes = CoverageLanes::new(&e_row, &a_sub, &b_sub, box_width);
        for py in min_y..=max_y {
            // A row's covered pixels are contiguous (the triangle is convex): the lowest
            // and highest set bits are the span's ends.
            let bits = lanes.next_row();
            if bits == 0 {
                continue;
            }
            let lo = min_x + bits.trailing_zeros() as i64;
            let hi = min_x + 31 - bits.leading_zeros() as i64;
            let row = (py - fb.y0 as i64) as usize * width;
            emit_span(span_fn, fb, ops, &setup, row, py, lo, hi);
        }
        return;
    }
    // Each edge bounds the span on one side: the first (a > 0) or last (a < 0) pixel
    // step k from min_x with E(min_x + k) = e_row + a * SUB * k >= 0. The step is
    // estimated in floating point and corrected with exact integer evaluation, which
    // avoids three 64-bit divisions per row.
    let steps: [(i64, f64); 3] = std::array::from_fn(|i| {
        let step = edges[i].a * SUB;
        (step, if step != 0 { 1.0 / step as f64 } else { 0.0 })
    });
    for py in min_y..=max_y {
        let (mut lo, mut hi) = (min_x, max_x);
        solve_span(&edges, &steps, &mut e_row, min_x, &mut lo, &mut hi);
        if lo > hi {
            continue;
        }
        let row = (py - fb.y0 as i64) as usize * width;
        emit_span(span_fn, fb, ops, &setup, row, py, lo, hi);
    }
}

/// Runs `span_fn` over the covered pixels `lo..=hi` of row `py`, or, with the polygon
/// stipple on, over each run of them the stipple keeps (GL 1.5 section 3.5.2: bit
/// (x mod 32) of stipple row (y mod 32)). Span routines start from their `lo`, so a run
/// gets the same values as in the whole span.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn emit_span(
    span_fn: SpanFn,
    fb: &mut Target,
    ops: &RasterOps,
    setup: &Setup,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    match &ops.style.polygon_stipple {
        None => span_fn(fb, ops, setup, row, py, lo, hi),
        Some(mask) => stippled_span(
            span_fn,
            fb,
            ops,
            setup,
            row,
            py,
            lo,
            hi,
            mask[(py & 31) as usize],
        ),
    }
}

/// [`emit_span`] with the stipple row `mask`.
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn stippled_span(
    span_fn: SpanFn,
    fb: &mut Target,
    ops: &RasterOps,
    setup: &Setup,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
    mask: u32,
) {
    let kept = |x: i64| mask >> (x & 31) & 1 != 0;
    let mut x = lo;
    while x <= hi {
        if !kept(x) {
            x += 1;
            continue;
        }
        let start = x;
        while x <= hi && kept(x) {
            x += 1;
        }
        span_fn(fb, ops, setup, row, py, start, x - 1);
    }
}

/// Triangles at most this many pixels wide find their spans from coverage masks.
const MASKED: i64 = 16;

/// The three edge functions at up to 16 pixel centers of a row, four 32-bit lanes at a
/// time: a row's coverage is one sign test per four pixels.
struct CoverageLanes {
    /// Per edge, per group of four pixels.
    e: [[i32x4; 4]; 3],
    /// Per edge, the step to the next row.
    step: [i32x4; 3],
    groups: usize,
    mask: u32,
}

impl CoverageLanes {
    /// Whether every value the rows need fits in 32 bits (small triangles: their edge
    /// functions are small near them; far vertices can make them large).
    fn fit(e_row: &[i64; 3], a_sub: &[i64; 3], b_sub: &[i64; 3], rows: i64) -> bool {
        (0..3).all(|i| {
            e_row[i].abs() + a_sub[i].abs() * (MASKED - 1) + b_sub[i].abs() * rows < i32::MAX as i64
        })
    }

    /// The lanes for a box `width` pixels wide (at most [`MASKED`]) from the edge values
    /// at its first pixel center and the steps along x (`a_sub`) and y (`b_sub`).
    fn new(e_row: &[i64; 3], a_sub: &[i64; 3], b_sub: &[i64; 3], width: i64) -> CoverageLanes {
        let groups = (width as usize).div_ceil(4);
        let mut e = [[i32x4::ZERO; 4]; 3];
        for i in 0..3 {
            // (`fit` keeps every sum below in range.)
            let (e0, a) = (e_row[i] as i32, a_sub[i] as i32);
            let mut v = i32x4::splat(e0) + i32x4::new([0, a, a + a, a + a + a]);
            let next = i32x4::splat(4 * a);
            for lane in e[i].iter_mut().take(groups) {
                *lane = v;
                v += next;
            }
        }
        CoverageLanes {
            e,
            step: std::array::from_fn(|i| i32x4::splat(b_sub[i] as i32)),
            groups,
            mask: (1u32 << width) - 1,
        }
    }

    /// The coverage of the current row (bit k: pixel k inside all three edges), then on
    /// to the next row.
    #[inline(always)]
    fn next_row(&mut self) -> u32 {
        let mut outside = 0;
        for g in 0..self.groups {
            let any_negative = self.e[0][g] | self.e[1][g] | self.e[2][g];
            outside |= any_negative.to_bitmask() << (4 * g);
            for i in 0..3 {
                self.e[i][g] += self.step[i];
            }
        }
        !outside & self.mask
    }
}

/// The covered span [lo, hi] of a row from the edge values at its first pixel center
/// (`e_row`, advanced to the next row here): each edge bounds it on one side, at the
/// first (a > 0) or last (a < 0) step k from `min_x` with e + a * SUB * k >= 0. The
/// step is estimated in floating point and corrected with exact integer evaluation,
/// which avoids three 64-bit divisions per row.
#[inline(always)]
fn solve_span(
    edges: &[Edge; 3],
    steps: &[(i64, f64); 3],
    e_row: &mut [i64; 3],
    min_x: i64,
    lo: &mut i64,
    hi: &mut i64,
) {
    for (i, e) in edges.iter().enumerate() {
        let e0 = e_row[i];
        e_row[i] += e.b * SUB;
        let (step, inv) = steps[i];
        // The f64 estimate is within one step of the exact value (|e0| < 2^53), so one
        // exact evaluation decides between est - 1, est and est + 1, without branches.
        if step > 0 {
            // Smallest k with e0 + step * k >= 0.
            let est = ((-e0) as f64 * inv) as i64;
            let v = e0 + step * est;
            let k = est + i64::from(v < 0) - i64::from(v - step >= 0);
            debug_assert!(e0 + step * k >= 0 && e0 + step * (k - 1) < 0);
            *lo = (*lo).max(min_x + k);
        } else if step < 0 {
            // Largest k with e0 + step * k >= 0.
            let est = ((-e0) as f64 * inv) as i64;
            let v = e0 + step * est;
            let k = est - i64::from(v < 0) + i64::from(v + step >= 0);
            debug_assert!(e0 + step * k >= 0 && e0 + step * (k + 1) < 0);
            *hi = (*hi).min(min_x + k);
        } else if e0 < 0 {
            *hi = *lo - 1;
        }
    }
}

/// A plane equation for four channels at once.
#[derive(Clone, Copy, Debug)]
struct ColorPlane {
    base: Vec4,
    dx: Vec4,
    dy: Vec4,
}

struct Setup {
    x0: f64,
    y0: f64,
    z: (f64, f64, f64),
    dz_fixed: i64,
    q: Plane,
    color: ColorPlane,
    /// With fog: the fog coordinate over w and 1/w (perspective-correct), or the fog
    /// coordinate itself and a constant 1 when w is the same at every vertex.
    fog: Option<(Plane, Plane)>,
    /// Textured triangles: the texture coordinates' and secondary color's planes (boxed:
    /// untextured triangles, the common case, then carry one pointer, not 260 bytes).
    tex: Option<Box<TexPlanes>>,
}

/// The planes of a textured triangle's varyings, each over w (perspective-correct).
struct TexPlanes {
    /// s, t, r and q over w, per unit.
    units: [[Plane; 4]; MAX_UNITS],
    /// The secondary color over w.
    secondary: ColorPlane,
    /// 1/w.
    w: Plane,
}

/// A span routine: fills pixels `lo..=hi` of the row starting at index `row`.
type SpanFn = fn(&mut Target, &RasterOps, &Setup, usize, i64, i64, i64);

/// The depth "function" of a span routine that runs no depth test.
const NO_DEPTH: u8 = 8;

/// Picks the span routine for the state, once per triangle: straight-line code for every
/// depth function with and without depth writes, with and without perspective
/// correction; the general routine (color masks, both color planes, the alpha test,
/// blending, logic ops) otherwise. Each is tested against the general one.
fn choose_span(ops: &RasterOps, perspective: bool) -> SpanFn {
    if let Some(t) = &ops.texture {
        return match (fast_texture(ops, &t.0), perspective) {
            (true, true) => span_tex_fast::<true>,
            (true, false) => span_tex_fast::<false>,
            (false, true) => span_textured::<true>,
            (false, false) => span_textured::<false>,
        };
    }
    if ops.needs_general_fragments() {
        return if perspective {
            span_general::<true>
        } else {
            span_general::<false>
        };
    }
    use crate::state::fragment::CompareFunc as F;
    let f = if !ops.depth_test {
        NO_DEPTH
    } else {
        match ops.depth_func {
            F::Never => 0,
            F::Less => 1,
            F::Equal => 2,
            F::LessEqual => 3,
            F::Greater => 4,
            F::NotEqual => 5,
            F::GreaterEqual => 6,
            F::Always => 7,
        }
    };
    macro_rules! pick {
        ($($f:literal)*) => {
            match (f, ops.depth_write, perspective) {
                $(
                    ($f, true, true) => span_fast::<$f, true, true>,
                    ($f, true, false) => span_fast::<$f, true, false>,
                    ($f, false, true) => span_fast::<$f, false, true>,
                    ($f, false, false) => span_fast::<$f, false, false>,
                )*
                _ => if perspective { span_general::<true> } else { span_general::<false> },
            }
        };
    }
    pick!(0 1 2 3 4 5 6 7 8)
}

/// The depth comparison `F` (numbered as in [`choose_span`]), resolved at compile time.
#[inline(always)]
fn passes<const F: u8>(incoming: u32, stored: u32) -> bool {
    match F {
        0 => false,
        1 => incoming < stored,
        2 => incoming == stored,
        3 => incoming <= stored,
        4 => incoming > stored,
        5 => incoming != stored,
        6 => incoming >= stored,
        _ => true,
    }
}

/// Where a span starts: depth in 24.16 fixed point, 1/w and color at the first pixel.
#[inline(always)]
fn span_start(s: &Setup, py: i64, lo: i64) -> (i64, f32, Vec4) {
    let fy = py as f64 + 0.5 - s.y0;
    let fx0 = lo as f64 + 0.5 - s.x0;
    let zf = round_i64((s.z.0 + s.z.2 * fy + s.z.1 * fx0) * Z_SCALE);
    let (fyf, fx0f) = (fy as f32, fx0 as f32);
    let q_row = s.q.at(fx0f, fyf);
    let c_row = s.color.base + s.color.dy * fyf + s.color.dx * fx0f;
    (zf, q_row, c_row)
}

/// The stored depth of a fixed-point depth.
#[inline(always)]
fn depth24(zf: i64) -> u32 {
    ((zf + 0x8000) >> 16).clamp(0, DEPTH_MAX as i64) as u32
}

/// The color at step `k` of a span.
#[inline(always)]
fn shade<const PERSP: bool>(s: &Setup, q_row: f32, c_row: Vec4, k: usize) -> [u8; 4] {
    fragment::to_unorm8x4(shade_color::<PERSP>(s, q_row, c_row, k))
}

/// The color at step `k` of a span, unclamped.
#[inline(always)]
fn shade_color<const PERSP: bool>(s: &Setup, q_row: f32, c_row: Vec4, k: usize) -> Vec4 {
    let kf = k as f32;
    let mut c = c_row + s.color.dx * kf;
    if PERSP {
        c *= 1.0 / (q_row + s.q.dx * kf);
    }
    c
}

/// The fast span: all color channels written, depth function `F` (or none), depth
/// writes `WRITE`, perspective correction `PERSP`. The row is sliced once, so the loop
/// has no bounds checks and no state decisions.
fn span_fast<const F: u8, const WRITE: bool, const PERSP: bool>(
    fb: &mut Target,
    _ops: &RasterOps,
    s: &Setup,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    let (mut zf, q_row, c_row) = span_start(s, py, lo);
    let (a, b) = (row + lo as usize, row + hi as usize + 1);
    let colors = &mut fb.color[a..b];
    if F == NO_DEPTH {
        for (k, px) in colors.iter_mut().enumerate() {
            *px = shade::<PERSP>(s, q_row, c_row, k);
        }
        return;
    }
    let depths = &mut fb.depth[a..b];
    for (k, (px, d)) in colors.iter_mut().zip(depths.iter_mut()).enumerate() {
        let z = depth24(zf);
        zf += s.dz_fixed;
        if !passes::<F>(z, *d) {
            continue;
        }
        if WRITE {
            *d = z;
        }
        *px = shade::<PERSP>(s, q_row, c_row, k);
    }
}

/// The general span: any state, through the fragment stage's per-pixel operations.
fn span_general<const PERSP: bool>(
    fb: &mut Target,
    ops: &RasterOps,
    s: &Setup,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    let (mut zf, q_row, c_row) = span_start(s, py, lo);
    // The fog planes at the span's first pixel.
    let fog_row = s.fog.map(|(f, w)| {
        let fy = (py as f64 + 0.5 - s.y0) as f32;
        let fx = (lo as f64 + 0.5 - s.x0) as f32;
        (f.at(fx, fy), w.at(fx, fy), f.dx, w.dx)
    });
    let (lo, hi) = (lo as usize, hi as usize);
    for (k, idx) in (row + lo..=row + hi).enumerate() {
        let z = depth24(zf);
        zf += s.dz_fixed;
        let mut color = shade_color::<PERSP>(s, q_row, c_row, k);
        if let Some((f0, w0, fdx, wdx)) = fog_row {
            let kf = k as f32;
            let c = (f0 + fdx * kf) / (w0 + wdx * kf);
            color = fragment::apply_fog(ops, color, c);
        }
        if !fragment::alpha_passes(ops, color.w) {
            continue;
        }
        if !fragment::tests_pass(fb, ops, idx, || z) {
            continue;
        }
        fragment::write_fragment(fb, ops, idx, color);
    }
}

/// Whether textured spans can take [`span_tex_fast`]: one unit with a 2D texture the
/// texture stage's fast sampler takes ([`texture::sample::Fast2d`]), in GL_MODULATE (a
/// base format whose stored texels multiply right: not GL_ALPHA) or GL_REPLACE of an RGBA
/// texture, no color sum, and no per-fragment operation but the stencil and depth tests
/// (and an occlusion query's count: [`fragment::tests_pass`]).
fn fast_texture(ops: &RasterOps, t: &texture::TextureOps) -> bool {
    use texture::{BaseFormat, EnvMode};
    let [u] = &t.units[..] else { return false };
    let base = u.texture.base().base;
    let env_ok = match u.env.mode {
        EnvMode::Modulate => !matches!(base, BaseFormat::Alpha | BaseFormat::Depth),
        EnvMode::Replace => base == BaseFormat::Rgba,
        _ => false,
    };
    env_ok
        && !t.color_sum
        && texture::sample::Fast2d::new(&u.texture).is_some()
        && ops.color_mask == [true; 4]
        && ops.planes != crate::framebuffer::DrawPlanes::Both
        && ops.fog.is_none()
        && ops.alpha_test.is_none()
        && ops.blend.is_none()
        && ops.logic_op.is_none()
}

/// The span of a textured triangle that [`fast_texture`] accepts, four pixels at a time:
/// the depth test first (nothing before it can discard a fragment; a group of four that
/// all fail samples nothing), then s/q and t/q for the four in SIMD (the planes' row parts
/// once per span; no division at all when q/w is the same at every vertex, as with
/// glOrtho), the fast sampler's four-fragment variant, the one environment and the write.
/// Equal to the bit to [`span_textured`] (every lane computes what it computes per pixel,
/// operation for operation), except LINEAR filtering in fixed point (x86-64), within one
/// step of 1/255: [`tex_span_wrapped`] where the image has wrapped texels, else
/// [`tex_span4`]'s `FIXED`. With the stencil test or an occlusion query on, one fragment
/// at a time ([`span_tex_tests`]).
fn span_tex_fast<const PERSP: bool>(
    fb: &mut Target,
    ops: &RasterOps,
    s: &Setup,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    let (Some(t), Some(tp)) = (&ops.texture, &s.tex) else {
        return span_general::<PERSP>(fb, ops, s, row, py, lo, hi);
    };
    let u = &t.0.units[0];
    let Some(fast) = texture::sample::Fast2d::new(&u.texture) else {
        return span_textured::<PERSP>(fb, ops, s, row, py, lo, hi);
    };
    let span = TexSpan {
        planes: &tp.units[u.index],
        fast,
        modulate: matches!(u.env.mode, texture::EnvMode::Modulate),
    };
    if ops.stencil.is_some() || ops.sample_counter != 0 {
        return span_tex_tests::<PERSP>(fb, ops, s, &span, row, py, lo, hi);
    }
    // q/w constant (and neither zero nor infinite): Plane::at gives exactly its base at
    // every pixel, so 1/q is one division per span.
    let q = &span.planes[3];
    let affine = q.dx == 0.0 && q.dy == 0.0 && q.base.is_finite() && q.base != 0.0;
    // LINEAR in fixed point where the fast sampler has it (power-of-two REPEAT or
    // CLAMP_TO_EDGE), on x86-64: within one step of 1/255 of the float filter.
    #[cfg(target_arch = "x86_64")]
    let fixed = span.fast.has_linear4_fixed();
    #[cfg(not(target_arch = "x86_64"))]
    let fixed = false;
    // LINEAR on the image's wrapped texels where it has them: see tex_span_wrapped.
    #[cfg(target_arch = "x86_64")]
    if fixed && let Some(w4) = span.fast.wrapped4() {
        let f = match (affine, span.fast.code()) {
            (true, 4) => tex_span_wrapped::<PERSP, false, false, false>,
            (true, 5) => tex_span_wrapped::<PERSP, false, false, true>,
            (true, 6) => tex_span_wrapped::<PERSP, false, true, false>,
            (true, 7) => tex_span_wrapped::<PERSP, false, true, true>,
            (false, 4) => tex_span_wrapped::<PERSP, true, false, false>,
            (false, 5) => tex_span_wrapped::<PERSP, true, false, true>,
            (false, 6) => tex_span_wrapped::<PERSP, true, true, false>,
            (false, 7) => tex_span_wrapped::<PERSP, true, true, true>,
            _ => unreachable!("has_linear4_fixed is LINEAR"),
        };
        return f(fb, ops, s, &span, &w4, row, py, lo, hi);
    }
    macro_rules! go {
        ($($code:literal => $l:literal $rs:literal $rt:literal),*) => {
            match (span.fast.code(), affine, fixed) {
                $(
                    ($code, true, false) => tex_span4::<PERSP, false, $l, $rs, $rt, false>(fb, ops, s, &span, row, py, lo, hi),
                    ($code, false, false) => tex_span4::<PERSP, true, $l, $rs, $rt, false>(fb, ops, s, &span, row, py, lo, hi),
                    ($code, true, true) => tex_span4::<PERSP, false, $l, $rs, $rt, $l>(fb, ops, s, &span, row, py, lo, hi),
                    ($code, false, true) => tex_span4::<PERSP, true, $l, $rs, $rt, $l>(fb, ops, s, &span, row, py, lo, hi),
                )*
                _ => unreachable!("Fast2d::code is below 8"),
            }
        };
    }
    go!(0 => false false false, 1 => false false true, 2 => false true false, 3 => false true true,
        4 => true false false, 5 => true false true, 6 => true true false, 7 => true true true)
}

/// [`span_tex_fast`] one fragment at a time, through the fragment stage's stencil and
/// depth tests and occlusion counting: s/q and t/q along the row, the fast sampler, the
/// one environment, then the tests (first: nothing before them can discard the fragment)
/// and the write. Equal to the bit to [`span_textured`].
#[allow(clippy::too_many_arguments)]
fn span_tex_tests<const PERSP: bool>(
    fb: &mut Target,
    ops: &RasterOps,
    s: &Setup,
    span: &TexSpan,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    let (p, fast, modulate) = (span.planes, &span.fast, span.modulate);
    let (mut zf, q_row, c_row) = span_start(s, py, lo);
    let fy = (py as f64 + 0.5 - s.y0) as f32;
    let fx0 = (lo as f64 + 0.5 - s.x0) as f32;
    let (lo, hi) = (lo as usize, hi as usize);
    for (k, idx) in (row + lo..=row + hi).enumerate() {
        let z = depth24(zf);
        zf += s.dz_fixed;
        if !fragment::tests_pass(fb, ops, idx, || z) {
            continue;
        }
        let fx = fx0 + k as f32;
        let inv_q = 1.0 / p[3].at(fx, fy);
        let texel = Vec4::from_array(fast.sample(p[0].at(fx, fy) * inv_q, p[1].at(fx, fy) * inv_q));
        let color = if modulate {
            shade_color::<PERSP>(s, q_row, c_row, k).clamp(Vec4::ZERO, Vec4::ONE) * texel
        } else {
            texel
        };
        fragment::write_color(fb, ops, idx, fragment::to_unorm8x4(color));
    }
}

/// What [`tex_span4`] needs of the texture unit, found once per span.
struct TexSpan<'a> {
    /// s, t, r and q over w.
    planes: &'a [Plane; 4],
    fast: texture::sample::Fast2d<'a>,
    /// GL_MODULATE (else GL_REPLACE).
    modulate: bool,
}

/// [`span_tex_fast`] for one sampler variant (`LINEAR`, `REPEAT_S`, `REPEAT_T`: the
/// texture's, see `Fast2d::code`) with (`PROJ`) or without the division by q/w, filtering
/// in floats (equal to the bit to [`span_textured`]) or, `FIXED` (LINEAR on x86-64 only),
/// in fixed point (see [`fixed_env4`]).
#[allow(clippy::too_many_arguments)]
fn tex_span4<
    const PERSP: bool,
    const PROJ: bool,
    const LINEAR: bool,
    const REPEAT_S: bool,
    const REPEAT_T: bool,
    const FIXED: bool,
>(
    fb: &mut Target,
    ops: &RasterOps,
    s: &Setup,
    span: &TexSpan,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    use wide::f32x4;
    let p = span.planes;
    let (mut zf, q_row, c_row) = span_start(s, py, lo);
    let fy = (py as f64 + 0.5 - s.y0) as f32;
    let fx0 = (lo as f64 + 0.5 - s.x0) as f32;
    // Plane::at is base + dy * fy + dx * fx, added in that order: the first two once.
    let row_part = |p: &Plane| f32x4::splat(p.base + p.dy * fy);
    let (rs, rt, rq) = (row_part(&p[0]), row_part(&p[1]), row_part(&p[3]));
    let (ds, dt, dq) = (
        f32x4::splat(p[0].dx),
        f32x4::splat(p[1].dx),
        f32x4::splat(p[3].dx),
    );
    let inv_q_const = f32x4::splat(1.0 / p[3].base);
    let fx0 = f32x4::splat(fx0);
    let steps = f32x4::from([0.0, 1.0, 2.0, 3.0]);
    let (a, b) = (row + lo as usize, row + hi as usize + 1);
    let n = b - a;
    let colors = &mut fb.color[a..b];
    let mut no_depth: [u32; 0] = [];
    let depths: &mut [u32] = if ops.depth_test {
        &mut fb.depth[a..b]
    } else {
        &mut no_depth
    };
    let (func, write) = (ops.depth_func, ops.depth_write);
    let mut k = 0;
    while k < n {
        let m = (n - k).min(4);
        // The depth test of the group's fragments (bit j: fragment k + j passes), one
        // decision on the function per group.
        let valid = (1u32 << m) - 1;
        let pass = if ops.depth_test {
            let z: [u32; 4] = std::array::from_fn(|j| depth24(zf + s.dz_fixed * j as i64));
            zf += s.dz_fixed * 4;
            let group = &mut depths[k..k + m];
            let mut d = [0u32; 4];
            d[..m].copy_from_slice(group);
            let pass = depth_mask(func, z, d) & valid;
            if write && pass != 0 {
                for (j, stored) in group.iter_mut().enumerate() {
                    if pass & (1 << j) != 0 {
                        *stored = z[j];
                    }
                }
            }
            pass
        } else {
            valid
        };
        if pass != 0 {
            // fx = fx0 + k as f32 per lane (the integers are exact in f32).
            let fx = fx0 + (f32x4::splat(k as f32) + steps);
            let (sq, tq) = (rs + ds * fx, rt + dt * fx);
            let inv_q = if PROJ {
                f32x4::ONE / (rq + dq * fx)
            } else {
                inv_q_const
            };
            #[cfg(target_arch = "x86_64")]
            if FIXED {
                let v = span.fast.linear4_fixed::<REPEAT_S, REPEAT_T>(
                    (sq * inv_q).to_array(),
                    (tq * inv_q).to_array(),
                );
                let out = if span.modulate {
                    let c = |j: usize| shade_color::<PERSP>(s, q_row, c_row, k + j);
                    fixed_env4(v, Some([c(0), c(1), c(2), c(3)]))
                } else {
                    fixed_env4(v, None)
                };
                if pass == 0xf {
                    colors[k..k + 4].copy_from_slice(&out);
                } else {
                    for (j, px) in out.iter().enumerate().take(m) {
                        if pass & (1 << j) != 0 {
                            colors[k + j] = *px;
                        }
                    }
                }
                k += 4;
                continue;
            }
            let texels = span.fast.at4::<LINEAR, REPEAT_S, REPEAT_T>(
                (sq * inv_q).to_array(),
                (tq * inv_q).to_array(),
            );
            for (j, texel) in texels.iter().enumerate().take(m) {
                if pass & (1 << j) == 0 {
                    continue;
                }
                let texel = Vec4::from_array(*texel);
                let color = if span.modulate {
                    shade_color::<PERSP>(s, q_row, c_row, k + j).clamp(Vec4::ZERO, Vec4::ONE)
                        * texel
                } else {
                    texel
                };
                colors[k + j] = fragment::to_unorm8x4(color);
            }
        }
        k += 4;
    }
}

/// [`tex_span4`]'s fixed-point LINEAR span (`FIXED`) on the image's wrapped texels
/// ([`texture::sample::Wrapped4`]), four fragments at a time with everything in SIMD
/// lanes: the depths as 24.16 fixed point in 64-bit lanes (stepped by adds, their stored
/// values compared four at once), the texel positions as floats (a multiply and an add
/// per lane without q; with `PROJ` a division, and REPEAT's coordinates brought near 0
/// first), and, without `PERSP`, the primary color as fixed point in 32-bit lanes (one
/// add per fragment; packing to 16 bits clamps it). Where the span's ends show that a
/// depth, a REPEAT position or a color leaves what the lanes hold, [`tex_span4`] draws
/// it. Within one step of 1/255 per channel of [`span_textured`], like `tex_span4`'s
/// fixed point (`fixed_point_textured_spans_stay_within_one_step`), the depths equal.
#[cfg(target_arch = "x86_64")]
#[allow(clippy::too_many_arguments, unused_assignments)]
fn tex_span_wrapped<
    const PERSP: bool,
    const PROJ: bool,
    const REPEAT_S: bool,
    const REPEAT_T: bool,
>(
    fb: &mut Target,
    ops: &RasterOps,
    s: &Setup,
    span: &TexSpan,
    w4: &texture::sample::Wrapped4,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    use crate::state::fragment::CompareFunc as F;
    use safe_arch::*;
    let fallback = |fb: &mut Target| {
        tex_span4::<PERSP, PROJ, true, REPEAT_S, REPEAT_T, true>(fb, ops, s, span, row, py, lo, hi)
    };
    let p = span.planes;
    let (zf, q_row, c_row) = span_start(s, py, lo);
    let fy = (py as f64 + 0.5 - s.y0) as f32;
    let fx0 = (lo as f64 + 0.5 - s.x0) as f32;
    let (a, b) = (row + lo as usize, row + hi as usize + 1);
    let n = b - a;
    // The last lane computed (the last group is padded to four).
    let last = n.div_ceil(4) * 4 - 1;

    // Depths: (zf + 0x8000) >> 16 without the clamp, where every lane is in 0..=DEPTH_MAX
    // (the ends bound a linear function).
    let z_end = zf + s.dz_fixed * last as i64;
    let z_in = |z: i64| (-0x8000..((DEPTH_MAX as i64 + 1) << 16) - 0x8000).contains(&z);
    if ops.depth_test && !(z_in(zf) && z_in(z_end)) {
        return fallback(fb);
    }
    let mut z01 = set_i64_m128i(zf + s.dz_fixed + 0x8000, zf + 0x8000);
    let mut z23 = set_i64_m128i(zf + 3 * s.dz_fixed + 0x8000, zf + 2 * s.dz_fixed + 0x8000);
    let z_step = set_splat_i64_m128i(4 * s.dz_fixed);

    // Texel positions u = s * w * 65536 - 32768 (and v): without q, a + b * k for
    // fragment k, whose ends show whether REPEAT's lanes hold them.
    let row_part = |p: &Plane| p.base + p.dy * fy;
    let (rs, rt, rq) = (row_part(&p[0]), row_part(&p[1]), row_part(&p[3]));
    let inv_q = 1.0 / p[3].base;
    let (su, sv) = (w4.scale_s, w4.scale_t);
    let (ua, ub) = (
        (rs + p[0].dx * fx0) * inv_q * su - 32768.0,
        p[0].dx * inv_q * su,
    );
    let (va, vb) = (
        (rt + p[1].dx * fx0) * inv_q * sv - 32768.0,
        p[1].dx * inv_q * sv,
    );
    if !PROJ {
        let lanes_hold = |a: f32, b: f32| {
            let end = a + b * last as f32;
            a.abs() < 2.0e9 && end.abs() < 2.0e9
        };
        if (REPEAT_S && !lanes_hold(ua, ub)) || (REPEAT_T && !lanes_hold(va, vb)) {
            return fallback(fb);
        }
    }
    let (ua, ub, va, vb) = (
        set_splat_m128(ua),
        set_splat_m128(ub),
        set_splat_m128(va),
        set_splat_m128(vb),
    );
    let mut kv = m128::from_array([0.0, 1.0, 2.0, 3.0]);
    let four = set_splat_m128(4.0);
    let fx0v = set_splat_m128(fx0);
    let (ps, pt, pq) = (
        (set_splat_m128(rs), set_splat_m128(p[0].dx)),
        (set_splat_m128(rt), set_splat_m128(p[1].dx)),
        (set_splat_m128(rq), set_splat_m128(p[3].dx)),
    );

    // The primary color (GL_MODULATE without PERSP) as 256 * (65535 * c - 32768) in
    // 32-bit lanes, RGBA, at the group's first fragment (and the other three as constant
    // offsets from it), where every lane holds it (|c| below 100 at the ends).
    const C_SCALE: f64 = 65535.0 * 256.0;
    let fixed_color = span.modulate && !PERSP;
    let color_at = |k: usize| c_row + s.color.dx * k as f32;
    if fixed_color {
        let ok = |c: Vec4| c.abs().max_element() < 100.0;
        if !(ok(color_at(0)) && ok(color_at(last))) {
            return fallback(fb);
        }
    }
    #[cfg(test)]
    WRAPPED_SPANS.with(|c| c.set(c.get() + 1));
    // Rounded to integers (no libm call: the values are below 2^31 in magnitude).
    let lanes = |c: glam::DVec4| m128i::from(c.to_array().map(|x| (x + 0.5f64.copysign(x)) as i32));
    let (mut cv, c_step) = if fixed_color {
        let dx = s.color.dx.as_dvec4();
        let c0 = color_at(0).as_dvec4() * C_SCALE - glam::DVec4::splat(32768.0 * 256.0);
        let steps: [m128i; 5] = std::array::from_fn(|j| lanes(dx * (j as f64 * C_SCALE)));
        (lanes(c0), steps)
    } else {
        (m128i::default(), [m128i::default(); 5])
    };

    let (func, write, modulate) = (ops.depth_func, ops.depth_write, span.modulate);
    let ones = set_splat_i32_m128i(-1);
    let flip = set_splat_i16_m128i(i16::MIN);
    let mut k = 0usize;
    // One group of four fragments (a macro: the full groups' loop and the last group's
    // copy inline it).
    macro_rules! group {
        ($depth:expr, $color:expr) => {{
            let depth: Option<&mut [u32; 4]> = $depth;
            let color: &mut [[u8; 4]; 4] = $color;
            // The depth test: `pass` all ones in the lanes that pass.
            let pass = match depth {
                Some(d) => {
                    let z = cast_to_m128i_from_m128(shuffle_abi_f32_all_m128::<0b10_00_10_00>(
                        cast_to_m128_from_m128i(shr_imm_u64_m128i::<16>(z01)),
                        cast_to_m128_from_m128i(shr_imm_u64_m128i::<16>(z23)),
                    ));
                    z01 = add_i64_m128i(z01, z_step);
                    z23 = add_i64_m128i(z23, z_step);
                    // Both below 2^24: the signed comparisons order them.
                    let stored = m128i::from(*d);
                    let pass = match func {
                        F::Never => m128i::default(),
                        F::Less => cmp_gt_mask_i32_m128i(stored, z),
                        F::Equal => cmp_eq_mask_i32_m128i(z, stored),
                        F::LessEqual => bitxor_m128i(cmp_gt_mask_i32_m128i(z, stored), ones),
                        F::Greater => cmp_gt_mask_i32_m128i(z, stored),
                        F::NotEqual => bitxor_m128i(cmp_eq_mask_i32_m128i(z, stored), ones),
                        F::GreaterEqual => bitxor_m128i(cmp_gt_mask_i32_m128i(stored, z), ones),
                        F::Always => ones,
                    };
                    if write {
                        *d = bitor_m128i(bitand_m128i(pass, z), bitandnot_m128i(pass, stored))
                            .into();
                    }
                    pass
                }
                None => ones,
            };
            let bits = move_mask_m128(cast_to_m128_from_m128i(pass));
            let c16 = if fixed_color {
                let c16 = |x: m128i, y: m128i| {
                    bitxor_m128i(
                        pack_i32_to_i16_m128i(shr_imm_i32_m128i::<8>(x), shr_imm_i32_m128i::<8>(y)),
                        flip,
                    )
                };
                let at = |j: usize| add_i32_m128i(cv, c_step[j]);
                let c = [c16(cv, at(1)), c16(at(2), at(3))];
                cv = at(4);
                Some(c)
            } else {
                None
            };
            if bits != 0 {
                let (u, v) = if PROJ {
                    let fx = fx0v + kv;
                    let iq = set_splat_m128(1.0) / (pq.0 + pq.1 * fx);
                    let (sc, tc) = ((ps.0 + ps.1 * fx) * iq, (pt.0 + pt.1 * fx) * iq);
                    let sc = if REPEAT_S {
                        texture::sample::fract4(sc)
                    } else {
                        sc
                    };
                    let tc = if REPEAT_T {
                        texture::sample::fract4(tc)
                    } else {
                        tc
                    };
                    let half = set_splat_m128(32768.0);
                    (
                        sc * set_splat_m128(su) - half,
                        tc * set_splat_m128(sv) - half,
                    )
                } else {
                    (ua + ub * kv, va + vb * kv)
                };
                let texels = w4.filter::<REPEAT_S, REPEAT_T>(u, v);
                let round8 =
                    |x: m128i| shr_imm_u16_m128i::<8>(add_i16_m128i(x, set_splat_i16_m128i(128)));
                let (lo, hi) = if !modulate {
                    (round8(texels[0]), round8(texels[1]))
                } else {
                    let c = c16.unwrap_or_else(|| {
                        // PERSP: the colors in floats, as fixed_env4 takes them.
                        let to16 = |c: Vec4| {
                            let c = c.clamp(Vec4::ZERO, Vec4::ONE) * 65535.0 - Vec4::splat(32768.0);
                            convert_to_i32_m128i_from_m128(m128(c.into()))
                        };
                        let c = |j: usize| to16(shade_color::<PERSP>(s, q_row, c_row, k + j));
                        [
                            bitxor_m128i(pack_i32_to_i16_m128i(c(0), c(1)), flip),
                            bitxor_m128i(pack_i32_to_i16_m128i(c(2), c(3)), flip),
                        ]
                    });
                    (
                        round8(mul_u16_keep_high_m128i(texels[0], c[0])),
                        round8(mul_u16_keep_high_m128i(texels[1], c[1])),
                    )
                };
                let out = pack_i16_to_u8_m128i(lo, hi);
                let out = if bits == 0xf {
                    out
                } else {
                    let old = m128i::from(color.map(u32::from_le_bytes));
                    bitor_m128i(bitand_m128i(pass, out), bitandnot_m128i(pass, old))
                };
                *color = <[u32; 4]>::from(out).map(u32::to_le_bytes);
            }
            kv += four;
            k += 4;
        }};
    }

    let colors = &mut fb.color[a..b];
    let mut cc = colors.chunks_exact_mut(4);
    let m = n % 4;
    if ops.depth_test {
        let mut dc = fb.depth[a..b].chunks_exact_mut(4);
        for (c, d) in (&mut cc).zip(&mut dc) {
            group!(Some(d.try_into().unwrap()), c.try_into().unwrap());
        }
        let (cr, dr) = (cc.into_remainder(), dc.into_remainder());
        if m != 0 {
            let (mut ct, mut dt) = ([[0u8; 4]; 4], [0u32; 4]);
            ct[..m].copy_from_slice(cr);
            dt[..m].copy_from_slice(dr);
            group!(Some(&mut dt), &mut ct);
            cr.copy_from_slice(&ct[..m]);
            dr.copy_from_slice(&dt[..m]);
        }
    } else {
        for c in &mut cc {
            group!(None, c.try_into().unwrap());
        }
        let cr = cc.into_remainder();
        if m != 0 {
            let mut ct = [[0u8; 4]; 4];
            ct[..m].copy_from_slice(cr);
            group!(None, &mut ct);
            cr.copy_from_slice(&ct[..m]);
        }
    }
}

#[cfg(test)]
thread_local! {
    /// Spans [`tex_span_wrapped`] drew (not handed to [`tex_span4`]), for the tests.
    static WRAPPED_SPANS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// Which of four fragments at depths `z` pass the depth test `func` against the stored
/// depths `d` (bit j: fragment j): one decision on the function for the four.
#[inline(always)]
fn depth_mask(func: crate::state::fragment::CompareFunc, z: [u32; 4], d: [u32; 4]) -> u32 {
    use crate::state::fragment::CompareFunc as F;
    #[inline(always)]
    fn mask<const G: u8>(z: [u32; 4], d: [u32; 4]) -> u32 {
        (0..4).fold(0, |m, j| m | (u32::from(passes::<G>(z[j], d[j])) << j))
    }
    match func {
        F::Never => 0,
        F::Less => mask::<1>(z, d),
        F::Equal => mask::<2>(z, d),
        F::LessEqual => mask::<3>(z, d),
        F::Greater => mask::<4>(z, d),
        F::NotEqual => mask::<5>(z, d),
        F::GreaterEqual => mask::<6>(z, d),
        F::Always => 0xf,
    }
}

/// GL_MODULATE (with the fragments' unclamped colors) or GL_REPLACE (None) of four
/// fragments' texture values from [`texture::sample::Fast2d::linear4_fixed`] (8.8 fixed
/// point), in integers: the colors clamped and scaled to 0..=65535, the products' high
/// halves, rounded to 8 bits. Each channel is within one step of 1/255 of what the float
/// path writes (both round values within 1/8 of a step of each other), as
/// `fixed_point_textured_spans_stay_within_one_step` checks.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn fixed_env4(v: [safe_arch::m128i; 2], colors: Option<[Vec4; 4]>) -> [[u8; 4]; 4] {
    use safe_arch::*;
    let round8 = |x: m128i| shr_imm_u16_m128i::<8>(add_i16_m128i(x, set_splat_i16_m128i(128)));
    let (lo, hi) = match colors {
        Some(c) => {
            // 65535 * c - 32768 packs exactly with signed saturation; the sign flip gives
            // 65535 * c as u16.
            let to16 = |c: Vec4| {
                let c = c.clamp(Vec4::ZERO, Vec4::ONE) * 65535.0 - Vec4::splat(32768.0);
                convert_to_i32_m128i_from_m128(m128(c.into()))
            };
            let flip = set_splat_i16_m128i(i16::MIN);
            let c01 = bitxor_m128i(pack_i32_to_i16_m128i(to16(c[0]), to16(c[1])), flip);
            let c23 = bitxor_m128i(pack_i32_to_i16_m128i(to16(c[2]), to16(c[3])), flip);
            (
                round8(mul_u16_keep_high_m128i(v[0], c01)),
                round8(mul_u16_keep_high_m128i(v[1], c23)),
            )
        }
        None => (round8(v[0]), round8(v[1])),
    };
    let bytes: [u32; 4] = pack_i16_to_u8_m128i(lo, hi).into();
    [
        bytes[0].to_le_bytes(),
        bytes[1].to_le_bytes(),
        bytes[2].to_le_bytes(),
        bytes[3].to_le_bytes(),
    ]
}

/// The span of a textured triangle: texturing and the color sum (per unit: coordinates
/// divided by q, the level of detail from their exact derivatives), then what
/// [`span_general`] does.
fn span_textured<const PERSP: bool>(
    fb: &mut Target,
    ops: &RasterOps,
    s: &Setup,
    row: usize,
    py: i64,
    lo: i64,
    hi: i64,
) {
    let (Some(t), Some(tp)) = (&ops.texture, &s.tex) else {
        return span_general::<PERSP>(fb, ops, s, row, py, lo, hi);
    };
    let t = &t.0;
    let (mut zf, q_row, c_row) = span_start(s, py, lo);
    let fy = (py as f64 + 0.5 - s.y0) as f32;
    let fx0 = (lo as f64 + 0.5 - s.x0) as f32;
    let fog_row = s
        .fog
        .map(|(f, w)| (f.at(fx0, fy), w.at(fx0, fy), f.dx, w.dx));
    let (lo, hi) = (lo as usize, hi as usize);
    for (k, idx) in (row + lo..=row + hi).enumerate() {
        let z = depth24(zf);
        zf += s.dz_fixed;
        let fx = fx0 + k as f32;
        let mut coords = [[0.0f32; 3]; MAX_UNITS];
        let mut lambda = [0.0f32; MAX_UNITS];
        for u in &t.units {
            let p = &tp.units[u.index];
            let inv_q = 1.0 / p[3].at(fx, fy);
            let c: [f32; 3] = std::array::from_fn(|i| p[i].at(fx, fy) * inv_q);
            coords[u.index] = c;
            if texture::needs_lambda(&u.texture) {
                // Derivatives as differences across the 2x2 quad of pixels this one is
                // in (the same for its four pixels), as Mesa's llvmpipe takes them; the
                // spec allows such approximations of the exact derivatives.
                let px = (lo + k) as i64;
                let qx = (px & !1) as f64 + 0.5 - s.x0;
                let qy = (py & !1) as f64 + 0.5 - s.y0;
                let at = |fx: f32, fy: f32| -> [f32; 3] {
                    let iq = 1.0 / p[3].at(fx, fy);
                    std::array::from_fn(|i| p[i].at(fx, fy) * iq)
                };
                let (qx, qy) = (qx as f32, qy as f32);
                let c00 = at(qx, qy);
                let c10 = at(qx + 1.0, qy);
                let c01 = at(qx, qy + 1.0);
                let d_dx = std::array::from_fn(|i| c10[i] - c00[i]);
                let d_dy = std::array::from_fn(|i| c01[i] - c00[i]);
                lambda[u.index] = texture::lambda(&u.texture, c00, d_dx, d_dy);
            }
        }
        let secondary = if t.color_sum {
            let sp = &tp.secondary;
            (sp.base + sp.dy * fy + sp.dx * fx) / tp.w.at(fx, fy)
        } else {
            Vec4::ZERO
        };
        let color = shade_color::<PERSP>(s, q_row, c_row, k);
        let mut color = texture::shade_fragment(t, color, &coords, &lambda, secondary);
        if let Some((f0, w0, fdx, wdx)) = fog_row {
            let kf = k as f32;
            let c = (f0 + fdx * kf) / (w0 + wdx * kf);
            color = fragment::apply_fog(ops, color, c);
        }
        if !fragment::alpha_passes(ops, color.w) {
            continue;
        }
        if !fragment::tests_pass(fb, ops, idx, || z) {
            continue;
        }
        fragment::write_fragment(fb, ops, idx, color);
    }
}

#[cfg(test)]
mod tests {
    /// A xorshift32 generator from `seed`: each call gives the next value modulo n.
    fn xorshift(mut seed: u32) -> impl FnMut(u32) -> u32 {
        move |n| {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed % n
        }
    }

    use super::*;
    use crate::framebuffer::Framebuffer;

    fn ops(w: i32, h: i32) -> RasterOps {
        RasterOps {
            bounds: [0, 0, w, h],
            ..RasterOps::default()
        }
    }

    fn rv(x: f32, y: f32) -> RasterVertex {
        RasterVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            color: [1.0, 1.0, 1.0, 1.0],
            fog: 0.0,
        }
    }

    /// Counts how often each pixel is covered by drawing each triangle into a fresh buffer.
    fn coverage(w: u32, h: u32, tris: &[[RasterVertex; 3]]) -> Vec<u32> {
        let mut count = vec![0u32; (w * h) as usize];
        for t in tris {
            let mut fb = Framebuffer::new(w, h, false);
            fb.draw_each(|tg| draw(tg, &ops(w as i32, h as i32), [&t[0], &t[1], &t[2]]));
            for (i, p) in fb.color_pixels().iter().enumerate() {
                if p[0] != 0 {
                    count[i] += 1;
                }
            }
        }
        count
    }

    #[test]
    fn mesh_covers_every_pixel_exactly_once() {
        // Cells of about 9 pixels find their spans from coverage masks, of about 80 solve.
        mesh_coverage(64, 48, 7);
        mesh_coverage(240, 200, 3);
    }

    fn mesh_coverage(w: u32, h: u32, n: usize) {
        // A jittered grid of vertices (including some on pixel centers and some on exact
        // half-pixel lines), split into triangles both ways, covering the whole buffer.
        let mut s = 1234567u32;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            s
        };
        let mut grid = vec![vec![(0.0f32, 0.0f32); n + 1]; n + 1];
        for (j, row) in grid.iter_mut().enumerate() {
            for (i, p) in row.iter_mut().enumerate() {
                let mut x = i as f32 * w as f32 / n as f32;
                let mut y = j as f32 * h as f32 / n as f32;
                if i > 0 && i < n {
                    x += (rnd() % 64) as f32 / 16.0 - 2.0; // multiples of 1/16 incl. x.5
                }
                if j > 0 && j < n {
                    y += (rnd() % 64) as f32 / 16.0 - 2.0;
                }
                *p = (x, y);
            }
        }
        let mut tris = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let a = rv(grid[j][i].0, grid[j][i].1);
                let b = rv(grid[j][i + 1].0, grid[j][i + 1].1);
                let c = rv(grid[j + 1][i + 1].0, grid[j + 1][i + 1].1);
                let d = rv(grid[j + 1][i].0, grid[j + 1][i].1);
                if (i + j) % 2 == 0 {
                    tris.push([a, b, c]);
                    tris.push([a, c, d]);
                } else {
                    tris.push([a, b, d]);
                    tris.push([b, c, d]);
                }
            }
        }
        let count = coverage(w, h, &tris);
        for (i, &c) in count.iter().enumerate() {
            assert_eq!(
                c,
                1,
                "pixel ({}, {}) covered {} times",
                i as u32 % w,
                i as u32 / w,
                c
            );
        }
    }

    #[test]
    fn fan_around_a_pixel_center_covers_it_once() {
        // Many triangles meeting exactly at a pixel center: exactly one owns it.
        let c = (8.5f32, 8.5f32);
        let k = 12;
        let mut tris = Vec::new();
        for i in 0..k {
            let a0 = i as f32 / k as f32 * std::f32::consts::TAU;
            let a1 = (i + 1) as f32 / k as f32 * std::f32::consts::TAU;
            tris.push([
                rv(c.0, c.1),
                rv(c.0 + 6.0 * a0.cos(), c.1 + 6.0 * a0.sin()),
                rv(c.0 + 6.0 * a1.cos(), c.1 + 6.0 * a1.sin()),
            ]);
        }
        let count = coverage(17, 17, &tris);
        assert_eq!(count[8 * 17 + 8], 1);
        assert!(count.iter().all(|&n| n <= 1));
    }

    #[test]
    fn left_bottom_rule_on_an_axis_aligned_square() {
        // The square [2, 6] x [2, 6] has edges exactly through no centers; [2.5, 6.5] has
        // edges through centers: left and bottom ones are in, right and top ones out.
        let mut fb = Framebuffer::new(10, 10, false);
        let (a, b, c, d) = (rv(2.5, 2.5), rv(6.5, 2.5), rv(6.5, 6.5), rv(2.5, 6.5));
        fb.draw_each(|tg| draw(tg, &ops(10, 10), [&a, &b, &c]));
        fb.draw_each(|tg| draw(tg, &ops(10, 10), [&a, &c, &d]));
        let covered = |x, y| fb.pixel(x, y)[0] != 0;
        assert!(covered(2, 3)); // left edge x = 2.5: in
        assert!(!covered(6, 3)); // right edge x = 6.5: out
        assert!(!covered(3, 6)); // top edge y = 6.5: out
        assert!(covered(3, 2)); // bottom edge y = 2.5: in
        let total = fb.color_pixels().iter().filter(|p| p[0] != 0).count();
        assert_eq!(total, 16);
    }

    #[test]
    fn colors_are_interpolated_perspective_correctly() {
        // A triangle whose vertices have different w: the midpoint color in window space is
        // weighted by 1/w, not linear.
        let mut fb = Framebuffer::new(64, 1, false);
        let mk = |x: f32, y: f32, inv_w: f32, c: f32| RasterVertex {
            x,
            y,
            z: 0.5,
            inv_w,
            color: [c, 0.0, 0.0, 1.0],
            fog: 0.0,
        };
        let (a, b, c) = (
            mk(0.0, -10.0, 1.0, 0.0),
            mk(64.0, 0.5, 0.25, 1.0),
            mk(0.0, 10.0, 1.0, 0.0),
        );
        fb.draw_each(|tg| draw(tg, &ops(64, 1), [&a, &b, &c]));
        // At x = 32.5 on the row y = 0.5, the window-space weight of b is about 32.5/64.
        let t = 32.5f32 / 64.0;
        let expected = (t * 0.25) / ((1.0 - t) * 1.0 + t * 0.25);
        let got = fb.pixel(32, 0)[0] as f32 / 255.0;
        assert!(
            (got - expected).abs() < 2.0 / 255.0,
            "got {got}, expected {expected}"
        );
    }

    #[test]
    fn fast_spans_equal_the_general_span() {
        use crate::state::fragment::CompareFunc as F;
        let funcs = [
            F::Never,
            F::Less,
            F::Equal,
            F::LessEqual,
            F::Greater,
            F::NotEqual,
            F::GreaterEqual,
            F::Always,
        ];
        let mk = |x: f32, y: f32, z: f32, inv_w: f32, c: [f32; 4]| RasterVertex {
            x,
            y,
            z,
            inv_w,
            color: c,
            fog: 0.0,
        };
        let tris = [
            [
                mk(1.0, 1.0, 0.2, 1.0, [1.0, 0.0, 0.0, 1.0]),
                mk(60.0, 5.0, 0.7, 0.5, [0.0, 1.0, 0.0, 0.5]),
                mk(20.0, 40.0, 0.4, 0.25, [0.0, 0.0, 1.0, 1.0]),
            ],
            [
                mk(5.0, 30.0, 0.5, 1.0, [0.3, 0.3, 0.3, 1.0]),
                mk(55.0, 2.0, 0.5, 1.0, [0.9, 0.1, 0.5, 1.0]),
                mk(58.0, 44.0, 0.5, 1.0, [0.2, 0.8, 0.4, 1.0]),
            ],
        ];
        for f in funcs {
            for write in [false, true] {
                for depth_test in [false, true] {
                    let ops = RasterOps {
                        bounds: [0, 0, 64, 48],
                        depth_test,
                        depth_func: f,
                        depth_write: write && depth_test,
                        ..RasterOps::default()
                    };
                    let run = |general: bool| {
                        let mut fb = Framebuffer::new(64, 48, true);
                        // A depth pattern so every comparison has both outcomes.
                        fb.fill_depth(|i| (i as u32).wrapping_mul(2654435761) >> 8);
                        // First pass: the same triangles with LESS and depth writes, so the
                        // second pass meets equal depths (EQUAL, LEQUAL, ... both ways).
                        let prime = RasterOps {
                            depth_test: true,
                            depth_func: F::Less,
                            depth_write: true,
                            ..ops.clone()
                        };
                        for t in &tris {
                            fb.draw_each(|tg| {
                                draw_with(
                                    tg,
                                    &prime,
                                    [&t[0], &t[1], &t[2]],
                                    None,
                                    Some(span_general::<false>),
                                    true,
                                )
                            });
                        }
                        for t in &tris {
                            if general {
                                let persp = !(t[0].inv_w == t[1].inv_w && t[1].inv_w == t[2].inv_w);
                                let g: SpanFn = if persp {
                                    span_general::<true>
                                } else {
                                    span_general::<false>
                                };
                                fb.draw_each(|tg| {
                                    draw_with(tg, &ops, [&t[0], &t[1], &t[2]], None, Some(g), true)
                                });
                            } else {
                                fb.draw_each(|tg| draw(tg, &ops, [&t[0], &t[1], &t[2]]));
                            }
                        }
                        (fb.color_pixels(), fb.depth_values())
                    };
                    assert!(
                        run(false) == run(true),
                        "{f:?} write {write} test {depth_test}"
                    );
                }
            }
        }
    }

    /// The fast textured span against the general one ([`span_textured`]) on many random
    /// triangles (affine and perspective, flat and smooth colors, constant and varying q),
    /// for every sampler variant the fast path takes (NEAREST and LINEAR, REPEAT and
    /// CLAMP_TO_EDGE, power-of-two and other sizes), GL_MODULATE and GL_REPLACE, with and
    /// without the depth test: the same depths and the same pixels written; equal colors
    /// to the bit where the fast span filters in floats, and within one step of 1/255 per
    /// channel (and rarely off by that step at all) where it filters LINEAR in fixed point.
    #[test]
    fn fast_textured_spans_match_the_general_span() {
        use crate::state::fragment::CompareFunc as F;
        use crate::texture::{
            BaseFormat, BoundTexture, Dim, EnvMode, Filter, Image, MinFilter, Sampler, TexEnv,
            Texels, TextureOps, Texturing, Unit, Wrap,
        };
        use std::sync::Arc;
        let mut rnd = xorshift(4242);
        let (w, h) = (64u32, 48u32);
        let mut tris = Vec::new();
        for i in 0..80 {
            let kind = i % 4; // 0, 1: one w (affine); 2: perspective; 3: one w, varying q
            let flat = i % 5 == 0;
            let color = [
                rnd(256) as f32 / 255.0,
                rnd(256) as f32 / 255.0,
                0.8,
                rnd(256) as f32 / 255.0,
            ];
            let mut vert = |_k: usize| {
                let inv_w = if kind == 2 {
                    0.2 + rnd(100) as f32 / 50.0
                } else {
                    0.5
                };
                let c = if flat {
                    color
                } else {
                    [
                        rnd(300) as f32 / 255.0,
                        rnd(256) as f32 / 255.0,
                        rnd(256) as f32 / 255.0,
                        1.0,
                    ]
                };
                let q = if kind == 3 {
                    0.5 + rnd(100) as f32 / 40.0
                } else {
                    1.0
                };
                let v = RasterVertex {
                    x: rnd(w * 16 + 160) as f32 / 16.0 - 5.0,
                    y: rnd(h * 16 + 160) as f32 / 16.0 - 5.0,
                    z: rnd(1000) as f32 / 1000.0,
                    inv_w,
                    color: c,
                    fog: 0.0,
                };
                let mut tex = [Vec4::ZERO; MAX_UNITS];
                // Some far from the origin: 2^15 texels and more, beyond the 16.16 positions.
                let far = if i % 7 == 0 { 3000.0 } else { 0.0 };
                let (s, t) = (
                    rnd(5000) as f32 / 1000.0 - 2.0 + far,
                    rnd(5000) as f32 / 1000.0 - 2.0,
                );
                tex[0] = Vec4::new(s * q, t * q, 0.0, q);
                (
                    v,
                    RasterVarying {
                        tex,
                        secondary: Vec4::ZERO,
                    },
                )
            };
            tris.push([vert(0), vert(1), vert(2)]);
        }
        let mut image = |iw: u32, ih: u32| {
            let texels = (0..iw * ih).map(|_| {
                [
                    rnd(256) as u8,
                    rnd(256) as u8,
                    rnd(256) as u8,
                    rnd(256) as u8,
                ]
            });
            Arc::new(Image {
                width: iw,
                height: ih,
                depth: 1,
                border: 0,
                internal_format: 0,
                base: BaseFormat::Rgba,
                texels: Texels::Color(texels.collect()),
                cache: Default::default(),
            })
        };
        let images = [image(16, 8), image(12, 6), image(1, 4)];
        let (mut fixed_channels, mut off_by_one) = (0usize, 0usize);
        for img in &images {
            for filter in [Filter::Nearest, Filter::Linear] {
                for (ws, wt) in [
                    (Wrap::Repeat, Wrap::Repeat),
                    (Wrap::ClampToEdge, Wrap::ClampToEdge),
                    (Wrap::Repeat, Wrap::ClampToEdge),
                    (Wrap::ClampToEdge, Wrap::Repeat),
                ] {
                    for mode in [EnvMode::Modulate, EnvMode::Replace] {
                        for (depth_test, func, depth_write) in [
                            (true, F::Less, true),
                            (true, F::GreaterEqual, false),
                            (false, F::Always, false),
                        ] {
                            let texture = BoundTexture {
                                dim: Dim::D2,
                                faces: vec![vec![img.clone()]],
                                sampler: Sampler {
                                    min: MinFilter { filter, mip: None },
                                    mag: filter,
                                    wrap: [ws, wt, Wrap::Repeat],
                                    ..Sampler::default()
                                },
                            };
                            let fast =
                                texture::sample::Fast2d::new(&texture).expect("fast sampler");
                            #[cfg(target_arch = "x86_64")]
                            let fixed = fast.has_linear4_fixed();
                            #[cfg(not(target_arch = "x86_64"))]
                            let fixed = false;
                            let ops = RasterOps {
                                bounds: [0, 0, w as i32, h as i32],
                                depth_test,
                                depth_func: func,
                                depth_write,
                                texture: Some(Texturing(Arc::new(TextureOps {
                                    units: vec![Unit {
                                        index: 0,
                                        texture,
                                        env: TexEnv {
                                            mode,
                                            color: [0.0; 4],
                                        },
                                    }],
                                    color_sum: false,
                                }))),
                                ..RasterOps::default()
                            };
                            assert!(fast_texture(&ops, &ops.texture.as_ref().unwrap().0));
                            let run = |general: bool| {
                                let mut fb = Framebuffer::new(w, h, true);
                                fb.fill_depth(|i| (i as u32).wrapping_mul(2654435761) >> 8);
                                for t in &tris {
                                    let v = [&t[0].0, &t[1].0, &t[2].0];
                                    let var = Some([&t[0].1, &t[1].1, &t[2].1]);
                                    let persp = (v[0].inv_w != v[1].inv_w
                                        || v[1].inv_w != v[2].inv_w)
                                        && !(v[0].color == v[1].color && v[1].color == v[2].color);
                                    let force: Option<SpanFn> = match (general, persp) {
                                        (false, _) => None,
                                        (true, true) => Some(span_textured::<true>),
                                        (true, false) => Some(span_textured::<false>),
                                    };
                                    fb.draw_each(|tg| draw_with(tg, &ops, v, var, force, true));
                                }
                                (fb.color_pixels(), fb.depth_values())
                            };
                            let (got, want) = (run(false), run(true));
                            let what = format!(
                                "{}x{} {filter:?} {ws:?} {wt:?} {mode:?} {func:?}",
                                img.width, img.height
                            );
                            assert!(got.1 == want.1, "depths differ: {what}");
                            let drawn = want.0.iter().filter(|p| **p != [0; 4]).count();
                            assert!(drawn > 500, "{what}: {drawn} pixels drawn");
                            if !(fixed && filter == Filter::Linear) {
                                assert!(got.0 == want.0, "colors differ: {what}");
                                continue;
                            }
                            for (i, (a, b)) in got.0.iter().zip(&want.0).enumerate() {
                                for c in 0..4 {
                                    let d = (a[c] as i32 - b[c] as i32).abs();
                                    assert!(
                                        d <= 1,
                                        "{what}: pixel {i} channel {c}: {a:?} against {b:?}"
                                    );
                                    fixed_channels += 1;
                                    off_by_one += d as usize;
                                }
                            }
                        }
                    }
                }
            }
        }
        // The fixed point and the floats round values within 1/8 of a step of each other:
        // they disagree only near halves, rarely (but they do: the fixed point ran).
        #[cfg(target_arch = "x86_64")]
        assert!(
            off_by_one > 0 && off_by_one * 50 < fixed_channels,
            "{off_by_one} of {fixed_channels}"
        );
        let _ = (fixed_channels, off_by_one);
    }

    /// The wrapped-texel span ([`tex_span_wrapped`]) against the general one on rows 900
    /// pixels long (its positions, depths and colors are stepped along the row): large
    /// triangles, magnified and minified, affine and perspective, colors beyond [0, 1],
    /// every depth function with and without writes, every wrap; depths equal, colors
    /// within one step of 1/255. Some spans leave what its lanes hold (depths at 0 and 1,
    /// huge colors, far coordinates) and go to [`tex_span4`].
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn wrapped_texel_spans_match_the_general_span_on_long_rows() {
        use crate::state::fragment::CompareFunc as F;
        use crate::texture::{
            BaseFormat, BoundTexture, Dim, EnvMode, Filter, Image, MinFilter, Sampler, TexEnv,
            Texels, TextureOps, Texturing, Unit, Wrap,
        };
        use std::sync::Arc;
        let mut rnd = xorshift(777);
        let (w, h) = (900u32, 10u32);
        let mut tris = Vec::new();
        for i in 0..24 {
            let kind = i % 4; // 0, 1: affine; 2: perspective; 3: one w, varying q
            let scale = [0.3, 3.0, 40.0][i % 3]; // texture repeats across the row
            let xs = [rnd(40) as f32, rnd(40) as f32, rnd(w) as f32, rnd(8) as f32];
            let (y0, y1) = (rnd(40) as f32 / 4.0 - 2.0, rnd(40) as f32 / 4.0 + 2.0);
            let mut vert = |x: f32, y: f32| {
                let inv_w = if kind == 2 {
                    0.2 + rnd(100) as f32 / 40.0
                } else {
                    1.0
                };
                let q = if kind == 3 {
                    0.5 + rnd(100) as f32 / 40.0
                } else {
                    1.0
                };
                let color = if i == 5 {
                    [300.0, 0.5, -200.0, 1.0]
                } else {
                    std::array::from_fn(|_| rnd(400) as f32 / 255.0 - 0.3)
                };
                let z = match i {
                    6 => 0.0,
                    7 => 1.0,
                    _ => 0.05 + rnd(900) as f32 / 1000.0,
                };
                let far = if i == 9 { 20000.0 } else { 0.0 };
                let (s, t) = (
                    (rnd(2000) as f32 / 1000.0 - 1.0) * scale + far,
                    rnd(3000) as f32 / 1000.0 - 1.5,
                );
                let mut tex = [Vec4::ZERO; MAX_UNITS];
                tex[0] = Vec4::new(s * q, t * q, 0.0, q);
                (
                    RasterVertex {
                        x,
                        y,
                        z,
                        inv_w,
                        color,
                        fog: 0.0,
                    },
                    RasterVarying {
                        tex,
                        secondary: Vec4::ZERO,
                    },
                )
            };
            tris.push([
                vert(-20.0 + xs[0], y0),
                vert(w as f32 + 20.0 - xs[1], y0 + xs[3]),
                vert(xs[2], y1 + 4.0),
            ]);
        }
        let mut image = |iw: u32, ih: u32| {
            let texels: Vec<[u8; 4]> = (0..iw * ih)
                .map(|_| std::array::from_fn(|_| rnd(256) as u8))
                .collect();
            Arc::new(Image {
                width: iw,
                height: ih,
                depth: 1,
                border: 0,
                internal_format: 0,
                base: BaseFormat::Rgba,
                texels: Texels::Color(texels),
                cache: Default::default(),
            })
        };
        let images = [image(256, 256), image(32, 4), image(6, 10)];
        let funcs = [
            (true, F::Less, true),
            (true, F::LessEqual, false),
            (true, F::Equal, true),
            (true, F::Greater, true),
            (true, F::NotEqual, false),
            (true, F::GreaterEqual, true),
            (true, F::Always, true),
            (true, F::Never, true),
            (false, F::Always, false),
        ];
        let (mut channels, mut off_by_one) = (0usize, 0usize);
        let before = WRAPPED_SPANS.with(|c| c.get());
        for img in &images {
            for (ws, wt) in [
                (Wrap::Repeat, Wrap::Repeat),
                (Wrap::ClampToEdge, Wrap::ClampToEdge),
                (Wrap::Repeat, Wrap::ClampToEdge),
                (Wrap::ClampToEdge, Wrap::Repeat),
            ] {
                for (m, mode) in [EnvMode::Modulate, EnvMode::Replace]
                    .into_iter()
                    .enumerate()
                {
                    for (f, &(depth_test, func, depth_write)) in funcs.iter().enumerate() {
                        // Not every combination: every function with both modes and wraps.
                        if (f + m) % 2 == 1 && func != F::Less {
                            continue;
                        }
                        let texture = BoundTexture {
                            dim: Dim::D2,
                            faces: vec![vec![img.clone()]],
                            sampler: Sampler {
                                min: MinFilter {
                                    filter: Filter::Linear,
                                    mip: None,
                                },
                                mag: Filter::Linear,
                                wrap: [ws, wt, Wrap::Repeat],
                                ..Sampler::default()
                            },
                        };
                        let fast = texture::sample::Fast2d::new(&texture).expect("fast sampler");
                        let wrapped = fast.wrapped4().is_some();
                        let ops = RasterOps {
                            bounds: [0, 0, w as i32, h as i32],
                            depth_test,
                            depth_func: func,
                            depth_write,
                            texture: Some(Texturing(Arc::new(TextureOps {
                                units: vec![Unit {
                                    index: 0,
                                    texture,
                                    env: TexEnv {
                                        mode,
                                        color: [0.0; 4],
                                    },
                                }],
                                color_sum: false,
                            }))),
                            ..RasterOps::default()
                        };
                        let run = |general: bool| {
                            let mut fb = Framebuffer::new(w, h, true);
                            fb.fill_depth(|i| (i as u32).wrapping_mul(2654435761) >> 8);
                            for t in &tris {
                                let v = [&t[0].0, &t[1].0, &t[2].0];
                                let var = Some([&t[0].1, &t[1].1, &t[2].1]);
                                let persp = (v[0].inv_w != v[1].inv_w || v[1].inv_w != v[2].inv_w)
                                    && !(v[0].color == v[1].color && v[1].color == v[2].color);
                                let force: Option<SpanFn> = match (general, persp) {
                                    (false, _) => None,
                                    (true, true) => Some(span_textured::<true>),
                                    (true, false) => Some(span_textured::<false>),
                                };
                                fb.draw_each(|tg| draw_with(tg, &ops, v, var, force, true));
                            }
                            (fb.color_pixels(), fb.depth_values())
                        };
                        let (got, want) = (run(false), run(true));
                        let what = format!(
                            "{}x{} {ws:?} {wt:?} {mode:?} {func:?}",
                            img.width, img.height
                        );
                        assert!(got.1 == want.1, "depths differ: {what}");
                        assert!(wrapped || img.width == 6, "{what}: no wrapped texels");
                        for (i, (a, b)) in got.0.iter().zip(&want.0).enumerate() {
                            for c in 0..4 {
                                let d = (a[c] as i32 - b[c] as i32).abs();
                                assert!(
                                    d <= 1,
                                    "{what}: pixel {i} channel {c}: {a:?} against {b:?}"
                                );
                                channels += 1;
                                off_by_one += d as usize;
                            }
                        }
                    }
                }
            }
        }
        let spans = WRAPPED_SPANS.with(|c| c.get()) - before;
        assert!(spans > 10_000, "{spans} wrapped spans");
        assert!(off_by_one * 50 < channels, "{off_by_one} of {channels}");
    }

    /// Spans found from coverage masks equal spans solved edge by edge: small triangles
    /// (1 to 20 pixels wide, vertices on and off pixel centers and half-pixel lines) and
    /// narrow ones with far vertices (whose edge values do not fit the lanes).
    #[test]
    fn coverage_masks_equal_solved_spans() {
        let mut rnd = xorshift(777);
        let ops = RasterOps {
            bounds: [0, 0, 64, 48],
            depth_test: true,
            depth_func: crate::state::fragment::CompareFunc::Less,
            depth_write: true,
            ..RasterOps::default()
        };
        let mut tris = Vec::new();
        for i in 0..3000 {
            let (cx, cy) = (rnd(64 * 16) as f32 / 16.0, rnd(48 * 16) as f32 / 16.0);
            let size = 1 + rnd(20);
            let far = if i % 10 == 0 { 1.0e5 } else { 0.0 };
            let mut p = |k: u32| {
                let dx = rnd(size * 16) as f32 / 16.0 - size as f32 / 2.0;
                let dy = rnd(size * 16) as f32 / 16.0 - size as f32 / 2.0;
                let y = cy + dy + if k == 2 { far } else { 0.0 };
                RasterVertex {
                    x: cx + dx,
                    y,
                    z: rnd(1000) as f32 / 1000.0,
                    inv_w: 1.0,
                    color: [rnd(256) as f32 / 255.0, 0.5, 0.5, 1.0],
                    fog: 0.0,
                }
            };
            tris.push([p(0), p(1), p(2)]);
        }
        let run = |masks: bool| {
            let mut fb = Framebuffer::new(64, 48, true);
            for t in &tris {
                fb.draw_each(|tg| draw_with(tg, &ops, [&t[0], &t[1], &t[2]], None, None, masks));
            }
            (fb.color_pixels(), fb.depth_values())
        };
        let (with, without) = (run(true), run(false));
        assert!(with.0.iter().any(|p| p[0] != 0));
        assert!(with == without);
    }

    #[test]
    fn degenerate_and_non_finite_triangles_draw_nothing() {
        let mut fb = Framebuffer::new(8, 8, false);
        let (a, b, c) = (rv(1.0, 1.0), rv(5.0, 5.0), rv(3.0, 3.0));
        fb.draw_each(|tg| draw(tg, &ops(8, 8), [&a, &b, &c]));
        let n = rv(f32::NAN, 1.0);
        fb.draw_each(|tg| draw(tg, &ops(8, 8), [&a, &b, &n]));
        assert!(fb.color_pixels().iter().all(|p| p[0] == 0));
    }
}
