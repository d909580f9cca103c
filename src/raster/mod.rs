//! Rasterization (GL 1.5 chapter 3): triangles, lines and points in window coordinates
//! become fragments, which [`crate::fragment`] tests and writes.
//!
//! This stage never sees a GLenum: its whole input is [`RasterVertex`] and [`RasterOps`],
//! prepared by the validate step.

pub mod line;
pub mod point;
pub mod scene;
pub mod triangle;

use crate::framebuffer::DrawPlanes;
use crate::state::fragment::CompareFunc;

/// A vertex in window coordinates (y up, pixel centers at .5).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RasterVertex {
    /// Window x.
    pub x: f32,
    /// Window y.
    pub y: f32,
    /// Window depth in [0, 1].
    pub z: f32,
    /// 1 / clip w, for perspective-correct interpolation.
    pub inv_w: f32,
    /// RGBA, unclamped (clamped per fragment).
    pub color: [f32; 4],
}

/// Everything the rasterizer and fragment stage need to know about GL state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RasterOps {
    /// Whether the depth test runs (enabled and a depth buffer exists).
    pub depth_test: bool,
    /// The comparison (Always when the test is off).
    pub depth_func: CompareFunc,
    /// Whether depth is written (only when the test runs).
    pub depth_write: bool,
    /// Color channel write mask (all false for glDrawBuffer(GL_NONE)).
    pub color_mask: [bool; 4],
    /// The color planes written.
    pub planes: DrawPlanes,
    /// Pixels that may be touched: [x0, y0, x1, y1), the framebuffer and the scissor box.
    pub bounds: [i32; 4],
    /// Smooth shading (otherwise colors are already the provoking vertex's).
    pub smooth: bool,
    /// Point size.
    pub point_size: f32,
    /// Line width.
    pub line_width: f32,
}

impl RasterOps {
    /// The bounds limited to the rows of `t`.
    #[inline]
    pub fn bounds_in(&self, t: &crate::framebuffer::Target) -> [i32; 4] {
        let [x0, y0, x1, y1] = self.bounds;
        [x0, y0.max(t.y0), x1, y1.min(t.y1)]
    }
}

impl Default for RasterOps {
    fn default() -> RasterOps {
        RasterOps {
            depth_test: false,
            depth_func: CompareFunc::Always,
            depth_write: false,
            color_mask: [true; 4],
            planes: DrawPlanes::Main,
            bounds: [0, 0, 0, 0],
            smooth: true,
            point_size: 1.0,
            line_width: 1.0,
        }
    }
}
