//! Line rasterization (GL 1.5 section 3.4): the diamond-exit rule as a DDA over the major
//! axis. For an x-major segment, each column whose center lies in [x0, x1) (half-open, so
//! connected segments do not both draw their shared vertex) gets the fragment in the row
//! the segment crosses at that center; y-major likewise. A segment crossing exactly on
//! the edge between two rows (columns) is decided as Mesa decides it (the spec's diamonds
//! leave it open: it perturbs the segment by a tiny amount): as if the segment were the
//! parallelogram one pixel across it, filled by the triangles' rule (left and bottom edges
//! owned). So a y-major segment takes the column on the left; an x-major one the row
//! below, or the row above when it rises to the right (its upper side is then a left
//! edge). Wide lines are the
//! spec's: the segment offset by -(w - 1) / 2 in the minor direction, rasterized as a
//! width-1 segment, each fragment the lowest of a column (row) of w. Color is interpolated
//! perspective-correctly, depth linearly.

use super::{RasterOps, RasterVarying, RasterVertex};
use crate::fragment;
use crate::framebuffer::Target;

const MAX_COORD: f32 = 1.0e6;

/// Draws a segment from `a` to `b`.
pub fn draw(fb: &mut Target, ops: &RasterOps, a: &RasterVertex, b: &RasterVertex) {
    draw_textured(fb, ops, a, b, None);
}

/// [`draw`], textured when `var` holds the ends' varyings (and the ops texture).
pub fn draw_textured(
    fb: &mut Target,
    ops: &RasterOps,
    a: &RasterVertex,
    b: &RasterVertex,
    var: Option<[&RasterVarying; 2]>,
) {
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
    let rising_x_major = x_major && (d_major > 0.0) == (d_minor > 0.0) && d_minor != 0.0;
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
        let minor = a_minor + t * d_minor - (width - 1) as f32 * 0.5;
        // The row (column) holding `minor`; on the edge between two, as the module says.
        let minor_px = if rising_x_major {
            minor.floor() as i64
        } else {
            minor.ceil() as i64 - 1
        };
        // Perspective-correct weights.
        let persp = |t: f32| {
            let qa = (1.0 - t) * a.inv_w;
            let qb = t * b.inv_w;
            if qa + qb != 0.0 { qb / (qa + qb) } else { t }
        };
        let tp = persp(t);
        let mut color: [f32; 4] =
            std::array::from_fn(|i| a.color[i] + (b.color[i] - a.color[i]) * tp);
        if let (Some([va, vb]), Some(tx)) = (var, &ops.texture) {
            let next = va.lerp(vb, persp((center + 1.0 - a_major) / d_major));
            color = super::texture_color(&tx.0, color, &va.lerp(vb, tp), Some((&next, x_major)));
        }
        let fog = a.fog + (b.fog - a.fog) * tp;
        let z = a.z as f64 + (b.z as f64 - a.z as f64) * t as f64;
        for k in 0..width as i64 {
            let mn = minor_px + k;
            let (x, y) = if x_major { (m, mn) } else { (mn, m) };
            if x < bx0 as i64 || x >= bx1 as i64 || y < by0 as i64 || y >= by1 as i64 {
                continue;
            }
            fragment::fragment(fb, ops, x as i32, y as i32, z, color, fog);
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
            fog: 0.0,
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

    /// The rows a horizontal segment at `y` of width `w` covers in column 3.
    fn rows(y: f32, w: f32) -> Vec<u32> {
        let mut fb = Framebuffer::new(8, 12, false);
        let ops = RasterOps {
            bounds: [0, 0, 8, 12],
            line_width: w,
            ..RasterOps::default()
        };
        fb.draw_each(|tg| draw(tg, &ops, &rv(1.0, y), &rv(6.0, y)));
        (0..12).filter(|&r| fb.pixel(3, r)[0] != 0).collect()
    }

    #[test]
    fn ties_between_rows_go_to_the_lower_row_and_wide_lines_follow_the_spec() {
        // On the edge between rows 5 and 6: row 5. Through row 5's centers: row 5.
        assert_eq!(rows(6.0, 1.0), vec![5]);
        assert_eq!(rows(5.5, 1.0), vec![5]);
        assert_eq!(rows(5.9, 1.0), vec![5]);
        assert_eq!(rows(6.1, 1.0), vec![6]);
        // Width 2 at 6.0: offset to 5.5, row 5 and the one above. At 6.5: offset to 6.0,
        // a tie, so row 5 and 6. Width 3 at 6.0: offset to 5.0, a tie: rows 4 to 6.
        assert_eq!(rows(6.0, 2.0), vec![5, 6]);
        assert_eq!(rows(6.5, 2.0), vec![5, 6]);
        assert_eq!(rows(6.0, 3.0), vec![4, 5, 6]);
        assert_eq!(rows(6.5, 3.0), vec![5, 6, 7]);
    }

    #[test]
    fn a_rising_x_major_segment_takes_the_row_above_at_a_tie() {
        // Slope 1/2 through (1.5, 2.0): at the center x = 2.5 it crosses y = 2.5, at 3.5
        // exactly y = 3.0, the edge between rows 2 and 3: row 3, either direction.
        for (a, b) in [(rv(1.5, 2.0), rv(7.5, 5.0)), (rv(7.5, 5.0), rv(1.5, 2.0))] {
            let mut fb = Framebuffer::new(10, 8, false);
            let ops = RasterOps {
                bounds: [0, 0, 10, 8],
                ..RasterOps::default()
            };
            fb.draw_each(|tg| draw(tg, &ops, &a, &b));
            assert_ne!(fb.pixel(3, 3)[0], 0);
            assert_eq!(fb.pixel(3, 2)[0], 0);
        }
        // Falling: the row below.
        let mut fb = Framebuffer::new(10, 8, false);
        let ops = RasterOps {
            bounds: [0, 0, 10, 8],
            ..RasterOps::default()
        };
        fb.draw_each(|tg| draw(tg, &ops, &rv(1.5, 5.0), &rv(7.5, 2.0)));
        assert_ne!(fb.pixel(3, 3)[0], 0); // at x = 3.5: y = 4.0, row 3
        assert_eq!(fb.pixel(3, 4)[0], 0);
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
