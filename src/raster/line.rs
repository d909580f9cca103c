//! Line rasterization (GL 1.5 section 3.4): the diamond-exit rule as a DDA over the major
//! axis. For an x-major segment, each column whose center lies in [x0, x1) (half-open, so
//! connected segments do not both draw their shared vertex) gets the fragment in the row
//! the segment crosses at that center; y-major likewise. Wide lines repeat the fragment
//! across the minor axis. Color is interpolated perspective-correctly, depth linearly.

use super::{RasterOps, RasterVertex};
use crate::fragment;
use crate::framebuffer::Target;

const MAX_COORD: f32 = 1.0e6;

/// Draws a segment from `a` to `b`.
pub fn draw(fb: &mut Target, ops: &RasterOps, a: &RasterVertex, b: &RasterVertex) {
    for p in [a, b] {
        if !(p.x.abs() < MAX_COORD && p.y.abs() < MAX_COORD && p.inv_w.is_finite()) {
            return;
        }
    }
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if dx == 0.0 && dy == 0.0 {
        return;
    }
    let x_major = dx.abs() >= dy.abs();
    let (a_major, b_major, a_minor, d_major, d_minor) = if x_major {
        (a.x, b.x, a.y, dx, dy)
    } else {
        (a.y, b.y, a.x, dy, dx)
    };
    let width = (ops.line_width.round() as i32).max(1);
    let [bx0, by0, bx1, by1] = ops.bounds_in(fb);
    // Centers c + 0.5 in [min, max) along the major axis, ordered from a to b.
    let (lo, hi) = if d_major > 0.0 {
        (
            (a_major - 0.5).ceil() as i64,
            (b_major - 0.5).ceil() as i64 - 1,
        )
    } else {
        (
            (b_major - 0.5).floor() as i64 + 1,
            (a_major - 0.5).floor() as i64,
        )
    };
    if lo > hi {
        return;
    }
    // Limit the walk to the bounds along the major axis.
    let (major_min, major_max) = if x_major {
        (bx0, bx1 - 1)
    } else {
        (by0, by1 - 1)
    };
    let lo = lo.max(major_min as i64);
    let hi = hi.min(major_max as i64);
    for m in lo..=hi {
        let center = m as f32 + 0.5;
        let t = (center - a_major) / d_major;
        let minor = a_minor + t * d_minor;
        let minor_px = minor.floor() as i64 - ((width - 1) / 2) as i64;
        // Perspective-correct weights.
        let qa = (1.0 - t) * a.inv_w;
        let qb = t * b.inv_w;
        let tp = if qa + qb != 0.0 { qb / (qa + qb) } else { t };
        let color: [f32; 4] = std::array::from_fn(|i| a.color[i] + (b.color[i] - a.color[i]) * tp);
        let z = a.z as f64 + (b.z as f64 - a.z as f64) * t as f64;
        for k in 0..width as i64 {
            let mn = minor_px + k;
            let (x, y) = if x_major { (m, mn) } else { (mn, m) };
            if x < bx0 as i64 || x >= bx1 as i64 || y < by0 as i64 || y >= by1 as i64 {
                continue;
            }
            fragment::fragment(fb, ops, x as i32, y as i32, z, color);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;

    fn rv(x: f32, y: f32) -> RasterVertex {
        RasterVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            color: [1.0; 4],
        }
    }

    #[test]
    fn horizontal_line_is_half_open() {
        let mut fb = Framebuffer::new(10, 3, false);
        let ops = RasterOps {
            bounds: [0, 0, 10, 3],
            ..RasterOps::default()
        };
        fb.draw_each(|tg| draw(tg, &ops, &rv(1.0, 1.5), &rv(6.0, 1.5)));
        let lit: Vec<u32> = (0..10).filter(|&x| fb.pixel(x, 1)[0] != 0).collect();
        assert_eq!(lit, vec![1, 2, 3, 4, 5]);
    }

    #[test]
    fn connected_strip_draws_shared_vertex_once_and_diagonals_step() {
        let mut fb = Framebuffer::new(10, 10, false);
        let ops = RasterOps {
            bounds: [0, 0, 10, 10],
            ..RasterOps::default()
        };
        fb.draw_each(|tg| draw(tg, &ops, &rv(0.5, 0.5), &rv(8.5, 8.5)));
        for i in 0..8 {
            assert_ne!(fb.pixel(i, i)[0], 0, "diagonal pixel {i}");
        }
        assert_eq!(fb.pixel(8, 8)[0], 0, "last pixel is not drawn");
    }
}
