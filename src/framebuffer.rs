//! The framebuffer: an RGBA8 color buffer and an optional 24-bit depth buffer, stored
//! bottom row first (GL's window coordinates: row 0 is the bottom of the window) in bands
//! of [`BAND_ROWS`] rows, each band owning its rows, so that bands can be drawn on
//! different threads.
//! Readback into GL pixel layouts and image files (PNG, PPM) live here too.

use std::io::Write;
use std::path::Path;

/// The largest depth value (24 bits).
pub const DEPTH_MAX: u32 = 0x00FF_FFFF;

/// Rows per band: the framebuffer is stored, and rasterized, in bands of this many rows.
pub const BAND_ROWS: usize = 64;

/// The color and depth of one band of rows, owned on its own so that a band can be moved
/// to whichever thread draws it.
#[derive(Clone, Debug, Default)]
pub struct Band {
    /// RGBA8, one `[r, g, b, a]` per pixel, the band's bottom row first.
    pub(crate) color: Vec<[u8; 4]>,
    /// 24-bit depth in the low bits of a `u32`; empty when there is no depth buffer.
    pub(crate) depth: Vec<u32>,
}

/// Color and depth storage for one window or offscreen surface, in bands of
/// [`BAND_ROWS`] rows (the last band may be shorter).
#[derive(Clone, Debug)]
pub struct Framebuffer {
    width: usize,
    height: usize,
    has_depth: bool,
    bands: Vec<Band>,
}

impl Framebuffer {
    /// A framebuffer of `width` x `height` pixels, black, depth cleared to 1.0 when `has_depth`.
    pub fn new(width: u32, height: u32, has_depth: bool) -> Framebuffer {
        let (w, h) = (width.max(1) as usize, height.max(1) as usize);
        let bands = (0..h.div_ceil(BAND_ROWS))
            .map(|b| {
                let rows = BAND_ROWS.min(h - b * BAND_ROWS);
                Band {
                    color: vec![[0, 0, 0, 0]; w * rows],
                    depth: if has_depth {
                        vec![DEPTH_MAX; w * rows]
                    } else {
                        Vec::new()
                    },
                }
            })
            .collect();
        Framebuffer {
            width: w,
            height: h,
            has_depth,
            bands,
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
        self.has_depth
    }

    /// Resizes, keeping nothing (the contents become black, depth 1.0). No-op if unchanged.
    pub fn resize(&mut self, width: u32, height: u32) {
        let (w, h) = (width.max(1) as usize, height.max(1) as usize);
        if (w, h) == (self.width, self.height) {
            return;
        }
        *self = Framebuffer::new(w as u32, h as u32, self.has_depth);
    }

    /// The number of bands.
    pub fn band_count(&self) -> usize {
        self.bands.len()
    }

    /// Band `i` for drawing.
    pub fn target(&mut self, i: usize) -> Target<'_> {
        let (width, height) = (self.width, self.height);
        band_target(width, height, i, &mut self.bands[i])
    }

    /// Every band for drawing, bottom first.
    pub fn targets(&mut self) -> Vec<Target<'_>> {
        let (width, height) = (self.width, self.height);
        self.bands
            .iter_mut()
            .enumerate()
            .map(|(i, b)| band_target(width, height, i, b))
            .collect()
    }

    /// Calls `f` with every band for drawing, bottom first (drawing a primitive into each
    /// band is drawing it into the whole framebuffer).
    pub fn draw_each(&mut self, mut f: impl FnMut(&mut Target)) {
        for mut t in self.targets() {
            f(&mut t);
        }
    }

    /// Sets the depth buffer from `depth(i)` for every pixel index i (bottom row first).
    #[cfg(test)]
    pub(crate) fn fill_depth(&mut self, mut depth: impl FnMut(usize) -> u32) {
        self.draw_each(|t| {
            let base = t.y0 as usize * t.width;
            for (i, d) in t.depth.iter_mut().enumerate() {
                *d = depth(base + i);
            }
        });
    }

    /// Takes band `i` out (to draw it on another thread), leaving it empty until
    /// [`Framebuffer::put_band`] returns it.
    pub(crate) fn take_band(&mut self, i: usize) -> Band {
        std::mem::take(&mut self.bands[i])
    }

    /// Returns band `i` taken with [`Framebuffer::take_band`].
    pub(crate) fn put_band(&mut self, i: usize, band: Band) {
        self.bands[i] = band;
    }

    /// The band holding row `y` and the row's pixel range in it.
    fn row(&self, y: usize) -> (&Band, std::ops::Range<usize>) {
        let start = (y % BAND_ROWS) * self.width;
        (&self.bands[y / BAND_ROWS], start..start + self.width)
    }

    /// Row `y` of the color buffer (bottom row 0). Panics if outside.
    pub fn color_row(&self, y: usize) -> &[[u8; 4]] {
        let (band, range) = self.row(y);
        &band.color[range]
    }

    /// Row `y` of the depth buffer (empty without one). Panics if outside.
    pub fn depth_row(&self, y: usize) -> &[u32] {
        if !self.has_depth {
            return &[];
        }
        let (band, range) = self.row(y);
        &band.depth[range]
    }

    /// The whole color buffer, bottom row first (a copy).
    pub fn color_pixels(&self) -> Vec<[u8; 4]> {
        self.bands
            .iter()
            .flat_map(|b| b.color.iter().copied())
            .collect()
    }

    /// The whole depth buffer, bottom row first (a copy; empty without one).
    pub fn depth_values(&self) -> Vec<u32> {
        self.bands
            .iter()
            .flat_map(|b| b.depth.iter().copied())
            .collect()
    }

    /// The pixel at window coordinates (x, y), y up. Panics if outside.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        self.color_row(y as usize)[x as usize]
    }

    /// The depth value at (x, y) in [0, 1], or None without a depth buffer.
    pub fn depth_at(&self, x: u32, y: u32) -> Option<f32> {
        self.depth_row(y as usize)
            .get(x as usize)
            .map(|&d| d as f32 / DEPTH_MAX as f32)
    }

    /// The whole color buffer as RGB8 rows, top row first (image-file order).
    pub fn to_rgb_top_down(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.width * self.height * 3);
        for y in (0..self.height).rev() {
            for p in self.color_row(y) {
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
        for y in (0..self.height).rev() {
            out.extend(
                self.color_row(y)
                    .iter()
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

/// The drawing view of band `i` of a framebuffer `width` x `height`.
pub(crate) fn band_target(width: usize, height: usize, i: usize, b: &mut Band) -> Target<'_> {
    let y0 = i * BAND_ROWS;
    Target {
        width,
        y0: y0 as i32,
        y1: (y0 + BAND_ROWS).min(height) as i32,
        color: &mut b.color,
        depth: &mut b.depth,
    }
}

/// Rows `y0..y1` of a framebuffer (one band), borrowed for drawing. Fragment operations
/// index it with `(y - y0) * width + x`. The depth slice is empty when there is no depth buffer.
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
