//! Point rasterization (GL 1.5 section 3.3), non-antialiased: the fragments whose centers
//! lie in the square of side `size` (rounded, at least 1) centered on the point.

use super::{RasterOps, RasterVertex};
use crate::fragment;
use crate::framebuffer::Target;

/// Draws a point.
pub fn draw(fb: &mut Target, ops: &RasterOps, v: &RasterVertex) {
    if !(v.x.is_finite() && v.y.is_finite()) {
        return;
    }
    let size = ops.point_size.round().max(1.0);
    let half = size * 0.5;
    // Pixel centers c + 0.5 in [x - half, x + half).
    let b = ops.bounds_in(fb);
    let x0 = ((v.x - half - 0.5).ceil() as i64).max(b[0] as i64);
    let x1 = ((v.x + half - 0.5).ceil() as i64).min(b[2] as i64);
    let y0 = ((v.y - half - 0.5).ceil() as i64).max(b[1] as i64);
    let y1 = ((v.y + half - 0.5).ceil() as i64).min(b[3] as i64);
    for y in y0..y1 {
        for x in x0..x1 {
            fragment::fragment(fb, ops, x as i32, y as i32, v.z as f64, v.color);
        }
    }
}
