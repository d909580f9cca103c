//! Rasterization of bitmaps and pixel rectangles (GL 1.5 sections 3.7 and 3.6.4-3.6.5):
//! glBitmap, glDrawPixels and glCopyPixels become fragments at the raster position, which
//! go through the per-fragment operations as any other ([`fragment::fragment`]).
//! Their fragments are textured with the raster position's texture coordinates (every
//! unit; constant over the command, so the level of detail is the minimum) and take the
//! color sum with its secondary color, then fog from the raster distance (sections 3.6.4,
//! 3.7). Stencil rectangles write the stencil buffer directly.
//!
//! The commands carry their image in an `Arc`, so recording one costs no copy of it and a
//! band draws only its own rows.

use std::sync::Arc;

use super::{Lod, RasterOps, RasterVarying};
use crate::fragment;
use crate::framebuffer::Target;

/// A glBitmap: fragments where the bits are 1, its first bit at window pixel (x, y).
#[derive(Clone, Debug, PartialEq)]
pub struct BitmapCommand {
    /// Window pixel of the bitmap's first bit (floor(xr - xorig), floor(yr - yorig)).
    pub x: i32,
    /// See `x`.
    pub y: i32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The raster position's depth.
    pub z: f32,
    /// The raster color.
    pub color: [f32; 4],
    /// The raster distance (fog coordinate).
    pub fog: f32,
    /// One bool per pixel, row-major, the first row first (bottom).
    pub bits: Arc<[bool]>,
    /// With texturing on: the raster position's texture coordinates and secondary color.
    pub var: Option<Box<RasterVarying>>,
}

impl BitmapCommand {
    /// The rows it may touch, for binning.
    pub fn rows(&self) -> (f32, f32) {
        (self.y as f32, (self.y + self.height as i32) as f32)
    }

    /// The columns it may touch, `x0..=x1`.
    pub fn columns(&self) -> (i32, i32) {
        (self.x, self.x.saturating_add(self.width as i32 - 1))
    }

    /// Draws the rows of the bitmap inside `t` and the bounds.
    pub fn draw(&self, t: &mut Target, o: &RasterOps) {
        let b = o.bounds_in(t);
        let (w, h) = (self.width as i64, self.height as i64);
        let (x, y) = (self.x as i64, self.y as i64);
        let r0 = (b[1] as i64 - y).max(0);
        let r1 = (b[3] as i64 - y).min(h);
        let c0 = (b[0] as i64 - x).max(0);
        let c1 = (b[2] as i64 - x).min(w);
        // Every fragment has the same color, textured or not.
        let color = textured(o, self.color, self.var.as_deref());
        for r in r0..r1 {
            let row = &self.bits[(r * w) as usize..((r + 1) * w) as usize];
            for c in c0..c1 {
                if row[c as usize] {
                    let (px, py) = ((x + c) as i32, (y + r) as i32);
                    fragment::fragment(t, o, px, py, self.z as f64, color, self.fog);
                }
            }
        }
    }
}

/// `color` textured (with the color sum) at the raster position's varyings `var`, when
/// texturing is on.
#[inline]
fn textured(o: &RasterOps, color: [f32; 4], var: Option<&RasterVarying>) -> [f32; 4] {
    match (var, &o.texture) {
        (Some(v), Some(t)) => super::texture_fragment(&t.0, color, v, Lod::Constant),
        _ => color,
    }
}

/// What a pixel rectangle's groups are.
#[derive(Clone, Debug, PartialEq)]
pub enum RectData {
    /// Colors, drawn at the raster position's depth.
    Color(Vec<[f32; 4]>),
    /// Depths, drawn with the raster color.
    Depth(Vec<f32>),
    /// Stencil indices (after the pixel transfer, masked to the buffer's 8 bits): written
    /// straight to the stencil buffer through `write_mask`, past every per-fragment
    /// operation but the scissor and ownership tests (GL 1.5 section 4.3.1, "Writing to
    /// the Stencil Buffer").
    Stencil {
        /// The indices.
        values: Vec<u8>,
        /// `GL_STENCIL_WRITEMASK`'s low 8 bits when the command was given.
        write_mask: u8,
    },
}

/// Which source column (or row) each window column (row) of a zoomed rectangle shows.
#[derive(Clone, Debug, PartialEq)]
pub struct ZoomMap {
    /// The first window column (row).
    pub first: i32,
    /// For each window column (row) from `first`, the group's column (row).
    pub source: Vec<u32>,
}

impl ZoomMap {
    /// The zoom of `n` groups from window coordinate `origin` by `zoom` (section 3.6.5,
    /// "Final Conversion" and the zoom rule): group i covers the fragments whose centers
    /// lie in the interval between origin + zoom i and origin + zoom (i + 1), its lower
    /// end included. A negative zoom goes the other way; zero covers nothing. Only the
    /// window coordinates in `clip` (lo..hi, the pixels that may be drawn) are mapped, so
    /// a huge zoom costs no more than the window.
    pub fn new(origin: f32, zoom: f32, n: usize, clip: (i32, i32)) -> ZoomMap {
        if n == 0 || zoom == 0.0 || !origin.is_finite() || !zoom.is_finite() {
            return ZoomMap {
                first: 0,
                source: Vec::new(),
            };
        }
        let (o, z) = (origin as f64, zoom as f64);
        // The first fragment whose center c = p + 0.5 is >= e: p = ceil(e - 0.5).
        let first_at = |e: f64| (e - 0.5).ceil();
        let end = o + z * n as f64;
        let (lo, hi) = if z > 0.0 { (o, end) } else { (end, o) };
        let (p0, p1) = (first_at(lo), first_at(hi));
        let clamp = |v: f64| v.clamp(clip.0 as f64, clip.1.max(clip.0) as f64) as i64;
        let (p0, p1) = (clamp(p0), clamp(p1));
        let mut source = Vec::with_capacity((p1 - p0).max(0) as usize);
        for p in p0..p1 {
            let c = p as f64 + 0.5;
            // c in [o + z i, o + z (i + 1)) for z > 0: i = floor((c - o) / z); for z < 0
            // the interval is [o + z (i + 1), o + z i): i = ceil((c - o) / z) - 1.
            let t = (c - o) / z;
            let i = if z > 0.0 { t.floor() } else { t.ceil() - 1.0 };
            source.push((i.max(0.0) as usize).min(n - 1) as u32);
        }
        ZoomMap {
            first: p0 as i32,
            source,
        }
    }

    /// The window range covered, `first..end`.
    pub fn end(&self) -> i32 {
        self.first + self.source.len() as i32
    }
}

/// A glDrawPixels or glCopyPixels rectangle, zoomed, at the raster position.
#[derive(Clone, Debug, PartialEq)]
pub struct RectCommand {
    /// Groups per row.
    pub width: usize,
    /// The groups, row-major, the first row first.
    pub data: RectData,
    /// Window columns.
    pub cols: ZoomMap,
    /// Window rows.
    pub rows: ZoomMap,
    /// The raster position's depth (for color rectangles).
    pub z: f32,
    /// The raster color (for depth rectangles).
    pub color: [f32; 4],
    /// The raster distance (fog coordinate).
    pub fog: f32,
    /// With texturing on: the raster position's texture coordinates and secondary color.
    pub var: Option<RasterVarying>,
}

impl RectCommand {
    /// The rows it may touch, for binning.
    pub fn rows(&self) -> (f32, f32) {
        (self.rows.first as f32, self.rows.end() as f32)
    }

    /// The columns it may touch, `x0..=x1`.
    pub fn columns(&self) -> (i32, i32) {
        (self.cols.first, self.cols.end() - 1)
    }

    /// Draws the rows of the rectangle inside `t` and the bounds.
    pub fn draw(&self, t: &mut Target, o: &RasterOps) {
        let b = o.bounds_in(t);
        let y0 = self.rows.first.max(b[1]);
        let y1 = self.rows.end().min(b[3]);
        let x0 = self.cols.first.max(b[0]);
        let x1 = self.cols.end().min(b[2]);
        if let RectData::Stencil { values, write_mask } = &self.data {
            if t.stencil.is_empty() || *write_mask == 0 {
                return;
            }
            let m = *write_mask;
            for y in y0..y1 {
                let base = self.rows.source[(y - self.rows.first) as usize] as usize * self.width;
                for x in x0..x1 {
                    let i = base + self.cols.source[(x - self.cols.first) as usize] as usize;
                    let idx = t.index(x, y);
                    let s = &mut t.stencil[idx];
                    *s = (*s & !m) | (values[i] & m);
                }
            }
            return;
        }
        let var = self.var.as_ref().filter(|_| o.texture.is_some());
        // Depth rectangles: one color (the raster color, textured) for every fragment.
        let color = textured(o, self.color, var);
        for y in y0..y1 {
            let base = self.rows.source[(y - self.rows.first) as usize] as usize * self.width;
            for x in x0..x1 {
                let i = base + self.cols.source[(x - self.cols.first) as usize] as usize;
                match &self.data {
                    RectData::Color(c) => {
                        let c = textured(o, c[i], var);
                        fragment::fragment(t, o, x, y, self.z as f64, c, self.fog)
                    }
                    RectData::Depth(d) => {
                        fragment::fragment(t, o, x, y, d[i] as f64, color, self.fog)
                    }
                    RectData::Stencil { .. } => {} // written above
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cover(origin: f32, zoom: f32, n: usize) -> (i32, Vec<u32>) {
        let m = ZoomMap::new(origin, zoom, n, (-100, 100));
        (m.first, m.source)
    }

    #[test]
    fn zoom_blocks_follow_the_center_rule() {
        // Zoom 1 at a pixel corner: one fragment per group.
        assert_eq!(cover(3.0, 1.0, 3), (3, vec![0, 1, 2]));
        // At a pixel center: the center on the lower edge is included.
        assert_eq!(cover(3.5, 1.0, 2), (3, vec![0, 1]));
        // Just past a center: the next pixel.
        assert_eq!(cover(3.51, 1.0, 2), (4, vec![0, 1]));
        // Zoom 2 and 3 at corners: blocks of 2 and 3.
        assert_eq!(cover(0.0, 2.0, 2), (0, vec![0, 0, 1, 1]));
        assert_eq!(cover(1.0, 3.0, 2), (1, vec![0, 0, 0, 1, 1, 1]));
        // Fractional zoom: 1.5 from 0 covers centers 0.5, 1.5 | 2.5 (group 1: [1.5, 3)).
        assert_eq!(cover(0.0, 1.5, 2), (0, vec![0, 1, 1]));
        // Half zoom: two groups share a fragment; the one whose interval holds the center.
        assert_eq!(cover(0.0, 0.5, 4), (0, vec![1, 3]));
        // Negative zoom flips: group 0 at the right, ending at the origin.
        assert_eq!(cover(4.0, -1.0, 3), (1, vec![2, 1, 0]));
        assert_eq!(cover(4.0, -2.0, 2), (0, vec![1, 1, 0, 0]));
        // Negative zoom with a center on the boundary: the lower end belongs to the group
        // below it on the window axis (here group 1's interval is [2.5, 3.5)).
        assert_eq!(cover(4.5, -1.0, 2), (2, vec![1, 0]));
        // Zero zoom, or no groups: nothing.
        assert_eq!(cover(4.0, 0.0, 3), (0, vec![]));
        assert_eq!(cover(4.0, 2.0, 0), (0, vec![]));
        // Only the window is mapped: a huge zoom, or a rectangle starting outside.
        let m = ZoomMap::new(-5.0, 1e30, 2, (0, 4));
        assert_eq!((m.first, m.source), (0, vec![0, 0, 0, 0]));
        let m = ZoomMap::new(-2.0, 1.0, 4, (0, 10));
        assert_eq!((m.first, m.source), (0, vec![2, 3]));
        let m = ZoomMap::new(20.0, 1.0, 4, (0, 10));
        assert!(m.source.is_empty());
    }
}
