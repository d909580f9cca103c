//! Image comparison for the rendering tests: our frame against Mesa's reference frame.
//!
//! Use from an integration test as
//! ```ignore
//! #[path = "common/compare.rs"]
//! mod compare;
//! ```
//!
//! # The rule
//!
//! Two rasterizers that both follow the OpenGL rules still disagree by a pixel here and there
//! along edges (sub-pixel snapping, tie-breaking, line endpoints) and by a count or two in
//! colours (rounding). So differences are measured *after forgiving one-pixel shifts*:
//!
//! * one-sided difference of `a` against `b` at pixel `p`:
//!   `min over q in the 3x3 neighbourhood of p (inside the image) of max_channel |a(p) - b(q)|`
//!   — 0 when `a(p)` appears anywhere within one pixel of `p` in `b`;
//! * the **forgiven difference** at `p` is the **maximum of the two one-sided differences**
//!   (ours against the reference, and the reference against ours). Taking the max (rather than
//!   the smaller of the two) means a thin feature that exists in only one image — a missing
//!   line, an extra dot — is still caught: seen from the image that has it, none of the other
//!   image's neighbours match. An edge moved by one pixel is forgiven in both directions.
//!
//! An image **passes** when
//! * at most [`MAX_OVER_FRACTION`] (0.1 %) of all pixels have a forgiven difference above
//!   [`CHANNEL_TOLERANCE`] (16 counts of 255), and
//! * the mean of the forgiven difference over all pixels is at most [`MAX_MEAN`] (1.0 count).
//!
//! Images of different sizes never pass. Alpha is ignored (the references are RGB).
//! `scripts/mesa-reference/compare.py` applies the same rule with numpy.
#![allow(dead_code)]

use std::fs::File;
use std::io::{BufReader, BufWriter};
use std::path::{Path, PathBuf};

/// A forgiven difference above this many counts (in the worst channel) counts as "differs".
pub const CHANNEL_TOLERANCE: u8 = 16;
/// At most this fraction of the pixels may differ by more than [`CHANNEL_TOLERANCE`].
pub const MAX_OVER_FRACTION: f64 = 0.001;
/// The mean forgiven difference (counts) may be at most this.
pub const MAX_MEAN: f64 = 1.0;

/// An 8-bit RGB image, top row first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    pub width: usize,
    pub height: usize,
    /// `width * height * 3` bytes, rows top to bottom.
    pub rgb: Vec<u8>,
}

impl Image {
    /// A black image.
    pub fn new(width: usize, height: usize) -> Image {
        Image {
            width,
            height,
            rgb: vec![0; width * height * 3],
        }
    }

    pub fn pixel(&self, x: usize, y: usize) -> [u8; 3] {
        let i = (y * self.width + x) * 3;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    pub fn set_pixel(&mut self, x: usize, y: usize, c: [u8; 3]) {
        let i = (y * self.width + x) * 3;
        self.rgb[i..i + 3].copy_from_slice(&c);
    }

    /// Reads a PNG of any colour type / depth (converted to 8-bit RGB, alpha dropped).
    pub fn read_png(path: &Path) -> Result<Image, String> {
        let file = File::open(path).map_err(|e| format!("opening {}: {e}", path.display()))?;
        let mut decoder = png::Decoder::new(BufReader::new(file));
        decoder.set_transformations(png::Transformations::normalize_to_color8());
        let mut reader = decoder
            .read_info()
            .map_err(|e| format!("reading {}: {e}", path.display()))?;
        let size = reader
            .output_buffer_size()
            .ok_or_else(|| format!("{}: image too large", path.display()))?;
        let mut buf = vec![0; size];
        let info = reader
            .next_frame(&mut buf)
            .map_err(|e| format!("decoding {}: {e}", path.display()))?;
        let (w, h) = (info.width as usize, info.height as usize);
        let channels = match info.color_type {
            png::ColorType::Grayscale => 1,
            png::ColorType::GrayscaleAlpha => 2,
            png::ColorType::Rgb => 3,
            png::ColorType::Rgba => 4,
            png::ColorType::Indexed => {
                return Err(format!("{}: palette not expanded", path.display()));
            }
        };
        let mut img = Image::new(w, h);
        for y in 0..h {
            let row = &buf[y * info.line_size..y * info.line_size + w * channels];
            for x in 0..w {
                let p = &row[x * channels..(x + 1) * channels];
                let c = if channels < 3 {
                    [p[0], p[0], p[0]]
                } else {
                    [p[0], p[1], p[2]]
                };
                img.set_pixel(x, y, c);
            }
        }
        Ok(img)
    }

    /// Reads a binary PPM (`P6`, maxval 255), the other format softgl captures to.
    pub fn read_ppm(path: &Path) -> Result<Image, String> {
        let data = std::fs::read(path).map_err(|e| format!("reading {}: {e}", path.display()))?;
        let bad = || format!("{}: not a binary 8-bit PPM", path.display());
        let mut fields = Vec::new();
        let mut at = 0;
        while fields.len() < 4 {
            while data.get(at).ok_or_else(bad)?.is_ascii_whitespace() {
                at += 1;
            }
            let start = at;
            while !data.get(at).ok_or_else(bad)?.is_ascii_whitespace() {
                at += 1;
            }
            fields.push(String::from_utf8_lossy(&data[start..at]).into_owned());
        }
        if fields[0] != "P6" || fields[3] != "255" {
            return Err(bad());
        }
        let (w, h): (usize, usize) = match (fields[1].parse(), fields[2].parse()) {
            (Ok(w), Ok(h)) => (w, h),
            _ => return Err(bad()),
        };
        let rgb = data[at + 1..].to_vec();
        if rgb.len() != w * h * 3 {
            return Err(format!(
                "{}: {} bytes of pixels for {w}x{h}",
                path.display(),
                rgb.len()
            ));
        }
        Ok(Image {
            width: w,
            height: h,
            rgb,
        })
    }

    /// Writes an 8-bit RGB PNG.
    pub fn write_png(&self, path: &Path) -> Result<(), String> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
        }
        let file = File::create(path).map_err(|e| format!("creating {}: {e}", path.display()))?;
        let mut encoder =
            png::Encoder::new(BufWriter::new(file), self.width as u32, self.height as u32);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder
            .write_header()
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
        writer
            .write_image_data(&self.rgb)
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
        writer
            .finish()
            .map_err(|e| format!("writing {}: {e}", path.display()))
    }
}

/// The figures of one comparison.
#[derive(Clone, Debug)]
pub struct Comparison {
    pub width: usize,
    pub height: usize,
    /// Pixels whose forgiven difference is above [`CHANNEL_TOLERANCE`].
    pub over_count: usize,
    /// `over_count` as a fraction of all pixels.
    pub over_fraction: f64,
    /// Mean forgiven difference over all pixels, in counts.
    pub mean: f64,
    /// Largest forgiven difference.
    pub max: u8,
    /// Pixels that differ at all before forgiving anything (for information).
    pub raw_differing: usize,
    /// Largest difference before forgiving anything (for information).
    pub raw_max: u8,
    /// The forgiven difference of every pixel, row-major, top row first.
    pub forgiven: Vec<u8>,
}

impl Comparison {
    pub fn passes(&self) -> bool {
        self.over_fraction <= MAX_OVER_FRACTION && self.mean <= MAX_MEAN
    }

    /// One line with the figures, e.g. for `println!`.
    pub fn summary(&self) -> String {
        format!(
            "{}x{}: {} px ({:.4}%, limit {:.1}%) differ by more than {}; mean {:.4} (limit {:.1}); \
             max {}; before forgiving shifts: {} px differ, max {} -> {}",
            self.width,
            self.height,
            self.over_count,
            100.0 * self.over_fraction,
            100.0 * MAX_OVER_FRACTION,
            CHANNEL_TOLERANCE,
            self.mean,
            MAX_MEAN,
            self.max,
            self.raw_differing,
            self.raw_max,
            if self.passes() { "PASS" } else { "FAIL" }
        )
    }

    /// An amplified picture of the differences, drawn over a dimmed grey copy of `context`
    /// (normally the reference): red where the forgiven difference is above the tolerance,
    /// yellow-to-green ramp (difference x 12) for smaller differences, dim grey where equal.
    pub fn diff_image(&self, context: &Image) -> Image {
        let mut out = Image::new(self.width, self.height);
        for y in 0..self.height {
            for x in 0..self.width {
                let d = self.forgiven[y * self.width + x];
                let c = if d > CHANNEL_TOLERANCE {
                    [255, 0, 0]
                } else if d > 0 {
                    let v = (60 + 12 * d as u32).min(255) as u8;
                    [v / 2, v, 0]
                } else if context.width == self.width && context.height == self.height {
                    let p = context.pixel(x, y);
                    let l = (p[0] as u32 * 3 + p[1] as u32 * 6 + p[2] as u32) / 10;
                    let g = (l / 4) as u8;
                    [g, g, g]
                } else {
                    [0, 0, 0]
                };
                out.set_pixel(x, y, c);
            }
        }
        out
    }
}

fn channel_diff(a: [u8; 3], b: [u8; 3]) -> u8 {
    (0..3).map(|i| a[i].abs_diff(b[i])).max().unwrap()
}

/// For every pixel p: min over the 3x3 neighbourhood q of p in `b` of max_channel |a(p) - b(q)|.
fn one_sided(a: &Image, b: &Image) -> Vec<u8> {
    let (w, h) = (a.width, a.height);
    let mut out = vec![0u8; w * h];
    for y in 0..h {
        let y0 = y.saturating_sub(1);
        let y1 = (y + 1).min(h - 1);
        for x in 0..w {
            let x0 = x.saturating_sub(1);
            let x1 = (x + 1).min(w - 1);
            let pa = a.pixel(x, y);
            let mut best = channel_diff(pa, b.pixel(x, y));
            'search: for qy in y0..=y1 {
                for qx in x0..=x1 {
                    if best == 0 {
                        break 'search;
                    }
                    best = best.min(channel_diff(pa, b.pixel(qx, qy)));
                }
            }
            out[y * w + x] = best;
        }
    }
    out
}

/// Compares `ours` with `reference` under the rule described in the module documentation.
/// Errors if the sizes differ.
pub fn compare(ours: &Image, reference: &Image) -> Result<Comparison, String> {
    if ours.width != reference.width || ours.height != reference.height {
        return Err(format!(
            "size differs: ours {}x{}, reference {}x{}",
            ours.width, ours.height, reference.width, reference.height
        ));
    }
    let (w, h) = (ours.width, ours.height);
    let n = w * h;
    if n == 0 {
        return Err("empty image".to_string());
    }
    let a = one_sided(ours, reference);
    let b = one_sided(reference, ours);
    let forgiven: Vec<u8> = a.iter().zip(&b).map(|(x, y)| *x.max(y)).collect();
    let over_count = forgiven.iter().filter(|&&d| d > CHANNEL_TOLERANCE).count();
    let sum: u64 = forgiven.iter().map(|&d| d as u64).sum();
    let mut raw_differing = 0;
    let mut raw_max = 0;
    for y in 0..h {
        for x in 0..w {
            let d = channel_diff(ours.pixel(x, y), reference.pixel(x, y));
            if d > 0 {
                raw_differing += 1;
            }
            raw_max = raw_max.max(d);
        }
    }
    Ok(Comparison {
        width: w,
        height: h,
        over_count,
        over_fraction: over_count as f64 / n as f64,
        mean: sum as f64 / n as f64,
        max: forgiven.iter().copied().max().unwrap_or(0),
        raw_differing,
        raw_max,
        forgiven,
    })
}

/// `target/test-scratch/<name>/`, where failure images go.
pub fn scratch_dir(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/test-scratch")
        .join(name)
}

/// Writes `ours.png`, `ref.png` and `diff.png` (see [`Comparison::diff_image`]) into `dir`.
/// Returns the folder.
pub fn write_failure_images(
    dir: &Path,
    ours: &Image,
    reference: &Image,
    cmp: Option<&Comparison>,
) -> PathBuf {
    let _ = std::fs::create_dir_all(dir);
    let _ = ours.write_png(&dir.join("ours.png"));
    let _ = reference.write_png(&dir.join("ref.png"));
    if let Some(cmp) = cmp {
        let _ = cmp.diff_image(reference).write_png(&dir.join("diff.png"));
    }
    dir.to_path_buf()
}

/// Reads both PNGs, compares them, prints the figures (labelled `name`), and panics if the
/// rule fails — after writing ours, the reference and the diff to
/// `target/test-scratch/<name>/`. Returns the figures when it passes.
pub fn assert_matches_reference(name: &str, ours_png: &Path, reference_png: &Path) -> Comparison {
    let reference = Image::read_png(reference_png)
        .unwrap_or_else(|e| panic!("{name}: cannot read the reference: {e}"));
    let ours =
        Image::read_png(ours_png).unwrap_or_else(|e| panic!("{name}: cannot read our image: {e}"));
    match compare(&ours, &reference) {
        Err(e) => {
            let dir = write_failure_images(&scratch_dir(name), &ours, &reference, None);
            panic!("{name}: {e} (images in {})", dir.display());
        }
        Ok(cmp) => {
            println!("{name}: {}", cmp.summary());
            if !cmp.passes() {
                let dir = write_failure_images(&scratch_dir(name), &ours, &reference, Some(&cmp));
                panic!(
                    "{name} differs from {}: {}\n  ours.png, ref.png and diff.png (red: > {} counts) are in {}",
                    reference_png.display(),
                    cmp.summary(),
                    CHANNEL_TOLERANCE,
                    dir.display()
                );
            }
            cmp
        }
    }
}
