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
//! perspective-correctly, depth linearly. Endpoints are first snapped to 1/256 pixel, as
//! triangles' vertices (and Mesa's) are.
//!
//! The line stipple (section 3.4.2) counts the fragments along the major axis from the
//! segment's first: fragment k is kept when bit ((s + k) / factor) mod 16 of the pattern is
//! set, s the counter the command carries (primitive assembly computes it: 0 for each
//! `GL_LINES` segment and the first of a strip or loop, the previous segment's s plus its
//! [`stipple_advance`] otherwise). A wide line keeps or drops whole columns (rows). With
//! `GL_LINE_SMOOTH` [`super::smooth::line`] draws the segment instead.

use super::{RasterOps, RasterVarying, RasterVertex};
use crate::fragment;
use crate::framebuffer::Target;

const MAX_COORD: f32 = 1.0e6;

/// The fragments along the major axis a segment from `a` to `b` generates before any
/// bounds: the range `lo..=hi` of columns (rows, for a y-major segment) whose centers lie in
/// the half-open extent, and whether it is x-major. None for a segment drawing nothing.
fn major_range(a: &RasterVertex, b: &RasterVertex) -> Option<(bool, i64, i64)> {
    for p in [a, b] {
        if !(p.x.abs() < MAX_COORD && p.y.abs() < MAX_COORD && p.inv_w.is_finite()) {
            return None;
        }
    }
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    if dx == 0.0 && dy == 0.0 {
        return None;
    }
    let x_major = dx.abs() >= dy.abs();
    let (a_major, b_major, d_major) = if x_major {
        (a.x, b.x, dx)
    } else {
        (a.y, b.y, dy)
    };
    // Centers c + 0.5 in [min, max) along the major axis.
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
    (lo <= hi).then_some((x_major, lo, hi))
}

/// How far a segment advances the line stipple counter (GL 1.5 section 3.4.2: by one per
/// fragment along the major axis, whatever the bounds; a smooth line by its length in
/// pixels, rounded up, as its unit sub-rectangles count): what the next segment of a strip
/// or loop starts from.
pub fn stipple_advance(ops: &RasterOps, a: &RasterVertex, b: &RasterVertex) -> u32 {
    if ops.style.line_smooth {
        return super::smooth::stipple_length(a, b);
    }
    major_range(&snapped(a), &snapped(b))
        .map_or(0, |(_, lo, hi)| (hi - lo + 1).min(u32::MAX as i64) as u32)
}

/// Whether the line stipple keeps the fragment with counter value `s` (GL 1.5 section
/// 3.4.2: bit (s / factor) mod 16 of the pattern).
#[inline(always)]
pub fn stipple_bit(pattern: u16, factor: u32, s: u32) -> bool {
    pattern >> ((s / factor.max(1)) % 16) & 1 != 0
}

/// Draws a segment from `a` to `b`; `stipple` is the line stipple counter of its first
/// fragment (used when the line stipple is on).
pub fn draw(fb: &mut Target, ops: &RasterOps, a: &RasterVertex, b: &RasterVertex, stipple: u32) {
    draw_textured(fb, ops, a, b, stipple, None);
}

/// [`draw`], textured when `var` holds the ends' varyings (and the ops texture).
pub fn draw_textured(
    fb: &mut Target,
    ops: &RasterOps,
    a: &RasterVertex,
    b: &RasterVertex,
    stipple: u32,
    var: Option<[&RasterVarying; 2]>,
) {
    if ops.style.line_smooth {
        super::smooth::line(fb, ops, a, b, stipple, var);
    } else if ops.style.line_stipple.is_some() {
        draw_aliased::<true>(fb, ops, &snapped(a), &snapped(b), stipple, var);
    } else {
        draw_aliased::<false>(fb, ops, &snapped(a), &snapped(b), 0, var);
    }
}

/// The vertex with x and y snapped to 1/256 pixel, as triangles' are (and Mesa's): a
/// vertex meant to be on a pixel center is then exactly on it, whatever rounding the
/// transform left, which decides whether its fragment is the segment's first.
#[inline(always)]
fn snapped(v: &RasterVertex) -> RasterVertex {
    let snap = |c: f32| {
        if c.abs() < MAX_COORD {
            (c * 256.0).round() / 256.0
        } else {
            c
        }
    };
    RasterVertex {
        x: snap(v.x),
        y: snap(v.y),
        ..*v
    }
}

/// The aliased segment, stippled or not (decided per segment, not per fragment).
fn draw_aliased<const STIPPLE: bool>(
    fb: &mut Target,
    ops: &RasterOps,
    a: &RasterVertex,
    b: &RasterVertex,
    stipple: u32,
    var: Option<[&RasterVarying; 2]>,
) {
    let Some((x_major, lo, hi)) = major_range(a, b) else {
        return;
    };
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let (a_major, a_minor, d_major, d_minor) = if x_major {
        (a.x, a.y, dx, dy)
    } else {
        (a.y, a.x, dy, dx)
    };
    let width = (ops.line_width.round() as i32).max(1);
    let rising_x_major = x_major && (d_major > 0.0) == (d_minor > 0.0) && d_minor != 0.0;
    let [bx0, by0, bx1, by1] = ops.bounds_in(fb);
    let (pattern, factor) = ops.style.line_stipple.unwrap_or((0xFFFF, 1));
    // The fragment at major position m is the k-th from a: its counter is stipple + k.
    let first = if d_major > 0.0 { lo } else { hi };
    // Limit the walk to the bounds along the major axis.
    let (major_min, major_max) = if x_major {
        (bx0, bx1 - 1)
    } else {
        (by0, by1 - 1)
    };
    let lo = lo.max(major_min as i64);
    let hi = hi.min(major_max as i64);
    for m in lo..=hi {
        if STIPPLE {
            let k = (m - first).unsigned_abs() as u32;
            if !stipple_bit(pattern, factor, stipple.wrapping_add(k)) {
                continue;
            }
        }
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
        fb.draw_each(|tg| draw(tg, &ops, &rv(1.0, 1.5), &rv(6.0, 1.5), 0));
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
        fb.draw_each(|tg| draw(tg, &ops, &rv(1.0, y), &rv(6.0, y), 0));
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
            fb.draw_each(|tg| draw(tg, &ops, &a, &b, 0));
            assert_ne!(fb.pixel(3, 3)[0], 0);
            assert_eq!(fb.pixel(3, 2)[0], 0);
        }
        // Falling: the row below.
        let mut fb = Framebuffer::new(10, 8, false);
        let ops = RasterOps {
            bounds: [0, 0, 10, 8],
            ..RasterOps::default()
        };
        fb.draw_each(|tg| draw(tg, &ops, &rv(1.5, 5.0), &rv(7.5, 2.0), 0));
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
        fb.draw_each(|tg| draw(tg, &ops, &rv(0.5, 0.5), &rv(8.5, 8.5), 0));
        for i in 0..8 {
            assert_ne!(fb.pixel(i, i)[0], 0, "diagonal pixel {i}");
        }
        assert_eq!(fb.pixel(8, 8)[0], 0, "last pixel is not drawn");
    }
}
