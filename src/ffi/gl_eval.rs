//! Evaluator entry points (GL 1.5 section 5.1). Every command but glGetMap is compiled
//! into display lists; glMap copies its control points when called (compiled too).

use super::gl::write_out;
use super::{cmd, cmd0, entry, read_array, slice, with_ctx};
use crate::context::{map_dimension, map_extent};

/// The control points glMap1/glMap2 read: as many values as the orders and strides span
/// for the target's components (none for a bad target, whose error the context gives).
///
/// # Safety
/// `points` must be null or hold that many values.
unsafe fn points<T: Copy + Into<f64>>(
    target: u32,
    points: *const T,
    (ustride, uorder): (i32, i32),
    (vstride, vorder): (i32, i32),
) -> Vec<f32> {
    let dim = map_dimension(target);
    if dim == 0 || uorder < 1 || vorder < 1 || ustride < dim || vstride < 0 {
        return Vec::new();
    }
    let n = map_extent(ustride, uorder, vstride, vorder, dim);
    // SAFETY: the caller guarantees `n` values at `points` (or null: none).
    unsafe { slice(points, n) }
        .iter()
        .map(|&x| x.into() as f32)
        .collect()
}

fn get_map<T: Copy>(target: u32, query: u32, v: *mut T, conv: impl Fn(f64) -> T) {
    with_ctx(|c| {
        let r = c.get_map(target, query);
        if let Some(vals) = c.record(r) {
            let vals: Vec<T> = vals.into_iter().map(conv).collect();
            write_out(v, &vals);
        }
    })
}

entry! {
    fn glMap1f(target: u32, u1: f32, u2: f32, stride: i32, order: i32, p: *const f32) {
        // SAFETY: GL requires p to hold the points stride and order span.
        let pts = unsafe { points(target, p, (stride, order), (0, 1)) };
        cmd(move |c| c.map(target, [u1, u2], stride, order, [0.0, 1.0], 0, 1, &pts));
    }
    fn glMap1d(target: u32, u1: f64, u2: f64, stride: i32, order: i32, p: *const f64) {
        // SAFETY: GL requires p to hold the points stride and order span.
        let pts = unsafe { points(target, p, (stride, order), (0, 1)) };
        let u = [u1 as f32, u2 as f32];
        cmd(move |c| c.map(target, u, stride, order, [0.0, 1.0], 0, 1, &pts));
    }
    fn glMap2f(
        target: u32, u1: f32, u2: f32, ustride: i32, uorder: i32,
        v1: f32, v2: f32, vstride: i32, vorder: i32, p: *const f32,
    ) {
        // SAFETY: GL requires p to hold the points the strides and orders span.
        let pts = unsafe { points(target, p, (ustride, uorder), (vstride, vorder)) };
        cmd(move |c| c.map(target, [u1, u2], ustride, uorder, [v1, v2], vstride, vorder, &pts));
    }
    fn glMap2d(
        target: u32, u1: f64, u2: f64, ustride: i32, uorder: i32,
        v1: f64, v2: f64, vstride: i32, vorder: i32, p: *const f64,
    ) {
        // SAFETY: GL requires p to hold the points the strides and orders span.
        let pts = unsafe { points(target, p, (ustride, uorder), (vstride, vorder)) };
        let (u, v) = ([u1 as f32, u2 as f32], [v1 as f32, v2 as f32]);
        cmd(move |c| c.map(target, u, ustride, uorder, v, vstride, vorder, &pts));
    }
    fn glGetMapfv(target: u32, query: u32, v: *mut f32) {
        get_map(target, query, v, |x| x as f32);
    }
    fn glGetMapdv(target: u32, query: u32, v: *mut f64) {
        get_map(target, query, v, |x| x);
    }
    fn glGetMapiv(target: u32, query: u32, v: *mut i32) {
        get_map(target, query, v, |x| x.round() as i32);
    }
    fn glEvalCoord1f(u: f32) {
        cmd0(move |c| c.eval_coord(u, None));
    }
    fn glEvalCoord1d(u: f64) {
        cmd0(move |c| c.eval_coord(u as f32, None));
    }
    fn glEvalCoord1fv(u: *const f32) {
        // SAFETY: GL requires u to point at one value.
        if let Some([u]) = unsafe { read_array::<f32, 1>(u) } {
            cmd0(move |c| c.eval_coord(u, None));
        }
    }
    fn glEvalCoord1dv(u: *const f64) {
        // SAFETY: GL requires u to point at one value.
        if let Some([u]) = unsafe { read_array::<f64, 1>(u) } {
            cmd0(move |c| c.eval_coord(u as f32, None));
        }
    }
    fn glEvalCoord2f(u: f32, v: f32) {
        cmd0(move |c| c.eval_coord(u, Some(v)));
    }
    fn glEvalCoord2d(u: f64, v: f64) {
        cmd0(move |c| c.eval_coord(u as f32, Some(v as f32)));
    }
    fn glEvalCoord2fv(u: *const f32) {
        // SAFETY: GL requires u to point at two values.
        if let Some([u, v]) = unsafe { read_array::<f32, 2>(u) } {
            cmd0(move |c| c.eval_coord(u, Some(v)));
        }
    }
    fn glEvalCoord2dv(u: *const f64) {
        // SAFETY: GL requires u to point at two values.
        if let Some([u, v]) = unsafe { read_array::<f64, 2>(u) } {
            cmd0(move |c| c.eval_coord(u as f32, Some(v as f32)));
        }
    }
    fn glMapGrid1f(un: i32, u1: f32, u2: f32) {
        cmd(move |c| c.map_grid((un, [u1, u2]), None));
    }
    fn glMapGrid1d(un: i32, u1: f64, u2: f64) {
        cmd(move |c| c.map_grid((un, [u1 as f32, u2 as f32]), None));
    }
    fn glMapGrid2f(un: i32, u1: f32, u2: f32, vn: i32, v1: f32, v2: f32) {
        cmd(move |c| c.map_grid((un, [u1, u2]), Some((vn, [v1, v2]))));
    }
    fn glMapGrid2d(un: i32, u1: f64, u2: f64, vn: i32, v1: f64, v2: f64) {
        let (u, v) = ([u1 as f32, u2 as f32], [v1 as f32, v2 as f32]);
        cmd(move |c| c.map_grid((un, u), Some((vn, v))));
    }
    fn glEvalPoint1(i: i32) {
        cmd0(move |c| c.eval_point(i, None));
    }
    fn glEvalPoint2(i: i32, j: i32) {
        cmd0(move |c| c.eval_point(i, Some(j)));
    }
    fn glEvalMesh1(mode: u32, i1: i32, i2: i32) {
        cmd(move |c| c.eval_mesh1(mode, i1, i2));
    }
    fn glEvalMesh2(mode: u32, i1: i32, i2: i32, j1: i32, j2: i32) {
        cmd(move |c| c.eval_mesh2(mode, i1, i2, j1, j2));
    }
}
