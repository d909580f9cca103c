//! The framebuffer: an RGBA8 color buffer and an optional 24-bit depth buffer, stored
//! bottom row first (GL's window coordinates: row 0 is the bottom of the window).
//! Readback into GL pixel layouts and image files (PNG, PPM) live here too.

use std::io::Write;
use std::path::Path;

/// The largest depth value (24 bits).
pub const DEPTH_MAX: u32 = 0x00FF_FFFF;

/// Color and depth storage for one window or offscreen surface.
#[derive(Clone, Debug)]
pub struct Framebuffer {
    width: usize,
    height: usize,
    /// RGBA8, one `[r, g, b, a]` per pixel, bottom row first.
    pub(crate) color: Vec<[u8; 4]>,
    /// 24-bit depth in the low bits of a `u32`; empty when there is no depth buffer.
    pub(crate) depth: Vec<u32>,
}

impl Framebuffer {
    /// A framebuffer of `width` x `height` pixels, black, depth cleared to 1.0 when `has_depth`.
    pub fn new(width: u32, height: u32, has_depth: bool) -> Framebuffer {
        let (w, h) = (width.max(1) as usize, height.max(1) as usize);
        Framebuffer {
            width: w,
            height: h,
            color: vec![[0, 0, 0, 0]; w * h],
            depth: if has_depth {
                vec![DEPTH_MAX; w * h]
            } else {
                Vec::new()
            },
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width as u32
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height as u32
    }

    /// Whether there is a depth buffer.
    pub fn has_depth(&self) -> bool {
        !self.depth.is_empty()
    }

    /// Resizes, keeping nothing (the contents become black, depth 1.0). No-op if unchanged.
    pub fn resize(&mut self, width: u32, height: u32) {
        let (w, h) = (width.max(1) as usize, height.max(1) as usize);
        if (w, h) == (self.width, self.height) {
            return;
        }
        let has_depth = self.has_depth();
        *self = Framebuffer::new(w as u32, h as u32, has_depth);
    }

    /// The whole buffer as one drawing target.
    pub fn target(&mut self) -> Target<'_> {
        let height = self.height as i32;
        Target {
            width: self.width,
            y0: 0,
            y1: height,
            color: &mut self.color,
            depth: &mut self.depth,
        }
    }

    /// The buffer as disjoint bands of `rows` rows each (the last may be shorter), bottom
    /// band first: each can be drawn by a different thread.
    pub fn bands(&mut self, rows: usize) -> Vec<Target<'_>> {
        let rows = rows.max(1);
        let w = self.width;
        let has_depth = self.has_depth();
        let mut depth_chunks = self.depth.chunks_mut(w * rows);
        self.color
            .chunks_mut(w * rows)
            .enumerate()
            .map(|(i, color)| {
                let y0 = (i * rows) as i32;
                let y1 = y0 + (color.len() / w) as i32;
                let depth = if has_depth {
                    depth_chunks.next().unwrap_or_default()
                } else {
                    &mut []
                };
                Target {
                    width: w,
                    y0,
                    y1,
                    color,
                    depth,
                }
            })
            .collect()
    }

    /// The pixel at window coordinates (x, y), y up. Panics if outside.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        self.color[y as usize * self.width + x as usize]
    }

    /// The depth value at (x, y) in [0, 1], or None without a depth buffer.
    pub fn depth_at(&self, x: u32, y: u32) -> Option<f32> {
        self.depth
            .get(y as usize * self.width + x as usize)
            .map(|&d| d as f32 / DEPTH_MAX as f32)
    }

    /// The whole color buffer as RGB8 rows, top row first (image-file order).
    pub fn to_rgb_top_down(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.width * self.height * 3);
        for row in self.color.chunks_exact(self.width).rev() {
            for p in row {
                out.extend_from_slice(&p[..3]);
            }
        }
        out
    }

    /// The whole color buffer as `0x00RRGGBB` values, top row first (what a window shows),
    /// into `out` (resized to fit).
    pub fn to_xrgb_top_down(&self, out: &mut Vec<u32>) {
        out.clear();
        out.reserve(self.width * self.height);
        for row in self.color.chunks_exact(self.width.max(1)).rev() {
            out.extend(
                row.iter()
                    .map(|p| (u32::from(p[0]) << 16) | (u32::from(p[1]) << 8) | u32::from(p[2])),
            );
        }
    }

    /// Writes the color buffer as a PNG (8-bit RGB) or, for a `.ppm` path, a binary PPM.
    pub fn write_image(&self, path: &Path) -> std::io::Result<()> {
        let is_ppm = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ppm"));
        let rgb = self.to_rgb_top_down();
        let file = std::fs::File::create(path)?;
        let mut w = std::io::BufWriter::new(file);
        if is_ppm {
            write!(w, "P6\n{} {}\n255\n", self.width, self.height)?;
            w.write_all(&rgb)?;
        } else {
            let mut enc = png::Encoder::new(&mut w, self.width as u32, self.height as u32);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut writer = enc.write_header().map_err(std::io::Error::other)?;
            writer
                .write_image_data(&rgb)
                .map_err(std::io::Error::other)?;
            writer.finish().map_err(std::io::Error::other)?;
        }
        w.flush()
    }
}

/// Rows `y0..y1` of a framebuffer, borrowed for drawing. Fragment operations index it with
/// `(y - y0) * width + x`. The depth slice is empty when there is no depth buffer.
pub struct Target<'a> {
    /// Row width in pixels.
    pub width: usize,
    /// First row (window y).
    pub y0: i32,
    /// One past the last row.
    pub y1: i32,
    /// Color of the rows.
    pub color: &'a mut [[u8; 4]],
    /// Depth of the rows (empty without a depth buffer).
    pub depth: &'a mut [u32],
}

impl Target<'_> {
    /// The index of window pixel (x, y), which must lie in the band.
    #[inline(always)]
    pub fn index(&self, x: i32, y: i32) -> usize {
        (y - self.y0) as usize * self.width + x as usize
    }
}
