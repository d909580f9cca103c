//! Point rasterization (GL 1.5 section 3.3), non-antialiased, as the spec defines it: a
//! square of `size` (rounded, at least 1) fragments; for an odd size centered on the
//! fragment (floor(x), floor(y)) holding the point, for an even size with its corner at
//! the pixel corner nearest the point, (floor(x + 1/2), floor(y + 1/2)). (So a point
//! exactly on a pixel corner goes to the pixel above and right of it, as in Mesa.)
//! With `GL_POINT_SMOOTH` the point is the circle of diameter `size` instead, each
//! fragment's alpha multiplied by its square's coverage ([`super::smooth::point`]).
//!
//! The size comes with each point (the primitive stage derives it: `glPointSize`, or the
//! point parameters' attenuated size); it is clamped to [1, 64] here, and rounded when
//! aliased.

use super::{RasterOps, RasterVarying, RasterVertex};
use crate::fragment;
use crate::framebuffer::Target;
use crate::state::raster::MAX_POINT_SIZE;

/// Draws a point of `size` pixels.
pub fn draw(fb: &mut Target, ops: &RasterOps, v: &RasterVertex, size: f32) {
    draw_textured(fb, ops, v, size, None);
}

/// [`draw`], textured when `var` holds the point's varyings (and the ops texture).
pub fn draw_textured(
    fb: &mut Target,
    ops: &RasterOps,
    v: &RasterVertex,
    size: f32,
    var: Option<&RasterVarying>,
) {
    if !(v.x.is_finite() && v.y.is_finite()) {
        return;
    }
    let textured;
    let v = match (var, &ops.texture) {
        (Some(var), Some(t)) => {
            textured = RasterVertex {
                color: super::texture_color(&t.0, v.color, var, None),
                ..*v
            };
            &textured
        }
        _ => v,
    };
    if ops.style.point_smooth {
        super::smooth::point(fb, ops, v, size);
        return;
    }
    let size = size.min(MAX_POINT_SIZE).round().max(1.0) as i64;
    // The first fragment of the square along one axis.
    let first = |c: f32| -> i64 {
        if size % 2 == 1 {
            c.floor() as i64 - (size - 1) / 2
        } else {
            (c + 0.5).floor() as i64 - size / 2
        }
    };
    let b = ops.bounds_in(fb);
    let (fx, fy) = (first(v.x), first(v.y));
    let x0 = fx.max(b[0] as i64);
    let x1 = (fx + size).min(b[2] as i64);
    let y0 = fy.max(b[1] as i64);
    let y1 = (fy + size).min(b[3] as i64);
    for y in y0..y1 {
        for x in x0..x1 {
            fragment::fragment(fb, ops, x as i32, y as i32, v.z as f64, v.color, v.fog);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;

    /// The columns and rows a point of `size` at (x, y) covers.
    fn covered(x: f32, y: f32, size: f32) -> (Vec<u32>, Vec<u32>) {
        let mut fb = Framebuffer::new(12, 12, false);
        let ops = RasterOps {
            bounds: [0, 0, 12, 12],
            point_size: size,
            ..RasterOps::default()
        };
        let v = RasterVertex {
            x,
            y,
            z: 0.5,
            inv_w: 1.0,
            color: [1.0; 4],
            fog: 0.0,
        };
        fb.draw_each(|tg| draw(tg, &ops, &v, size));
        let lit = |x: u32, y: u32| fb.pixel(x, y)[0] != 0;
        let cols = (0..12).filter(|&c| (0..12).any(|r| lit(c, r))).collect();
        let rows = (0..12).filter(|&r| (0..12).any(|c| lit(c, r))).collect();
        (cols, rows)
    }

    #[test]
    fn points_follow_the_spec_on_pixel_corners_and_centers() {
        // Size 1: the fragment (floor(x), floor(y)), also on a pixel corner.
        assert_eq!(covered(5.0, 5.0, 1.0), (vec![5], vec![5]));
        assert_eq!(covered(5.5, 5.99, 1.0), (vec![5], vec![5]));
        // Even sizes: the square's corner at the nearest pixel corner.
        assert_eq!(covered(5.0, 5.0, 2.0), (vec![4, 5], vec![4, 5]));
        assert_eq!(covered(5.5, 5.5, 2.0), (vec![5, 6], vec![5, 6]));
        assert_eq!(
            covered(5.25, 5.75, 4.0),
            (vec![3, 4, 5, 6], vec![4, 5, 6, 7])
        );
        // Odd sizes: centered on the point's fragment.
        assert_eq!(covered(5.0, 5.5, 3.0), (vec![4, 5, 6], vec![4, 5, 6]));
    }
}
