//! Texture images as stored (GL 1.5 section 3.8.1): each texel expanded to RGBA in 8 bits
//! per component (or a depth value), with the base internal format kept, which the
//! texture environments need (table 3.23 treats missing components differently from
//! present ones).

/// The base internal format of a texture image (table 3.15).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseFormat {
    /// `GL_ALPHA`: stored as (0, 0, 0, A).
    Alpha,
    /// `GL_LUMINANCE`: stored as (L, L, L, 1).
    Luminance,
    /// `GL_LUMINANCE_ALPHA`: stored as (L, L, L, A).
    LuminanceAlpha,
    /// `GL_INTENSITY`: stored as (I, I, I, I).
    Intensity,
    /// `GL_RGB`: stored as (R, G, B, 1).
    Rgb,
    /// `GL_RGBA`
    Rgba,
    /// `GL_DEPTH_COMPONENT` (1.4): depth values in [0, 1].
    Depth,
}

impl BaseFormat {
    /// Whether the format has color (R, G, B or L/I) components.
    pub fn has_color(self) -> bool {
        !matches!(self, BaseFormat::Alpha | BaseFormat::Depth)
    }

    /// Whether the format has an alpha (A or I) component.
    pub fn has_alpha(self) -> bool {
        matches!(
            self,
            BaseFormat::Alpha
                | BaseFormat::LuminanceAlpha
                | BaseFormat::Intensity
                | BaseFormat::Rgba
        )
    }
}

/// The texels of an image.
#[derive(Clone, Debug, PartialEq)]
pub enum Texels {
    /// Color formats: RGBA, expanded as [`BaseFormat`] says.
    Color(Vec<[u8; 4]>),
    /// `GL_DEPTH_COMPONENT`: depth in [0, 1].
    Depth(Vec<f32>),
}

/// One image of a texture (one level of one face), borders included.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width including both borders (w_s + 2 b_s).
    pub width: u32,
    /// Height including both borders (1 for 1D images).
    pub height: u32,
    /// Depth including both borders (1 for 1D and 2D images).
    pub depth: u32,
    /// The border width, 0 or 1.
    pub border: u32,
    /// The internal format as the application asked for it (`GL_TEXTURE_INTERNAL_FORMAT`:
    /// 1..4 or a format enum).
    pub internal_format: i32,
    /// Its base internal format.
    pub base: BaseFormat,
    /// Texels, x fastest, then y, then z; `width * height * depth` of them.
    pub texels: Texels,
    /// The texels as the fixed-point bilinear sampler reads them, made on first use
    /// ([`Image::wrapped_texels`]). Images are never changed once stored (a sub-image makes
    /// a new one), so the copy stays valid; `TexelCache::default()` for a new image.
    pub cache: TexelCache,
}

/// A lazily made copy of an image's texels ([`Image::wrapped_texels`]): never part of
/// the image's value (equal for any two images, empty in a clone).
#[derive(Default)]
pub struct TexelCache(std::sync::OnceLock<Option<Vec<u32>>>);

impl Clone for TexelCache {
    fn clone(&self) -> TexelCache {
        TexelCache::default()
    }
}

impl PartialEq for TexelCache {
    fn eq(&self, _: &TexelCache) -> bool {
        true
    }
}

impl std::fmt::Debug for TexelCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("TexelCache")
    }
}

/// The largest image [`Image::wrapped_texels`] copies (4 MB of copy).
const WRAPPED_MAX_TEXELS: usize = 1 << 20;

impl Image {
    /// A 2D color image's texels (border included, if any) as little-endian RGBA `u32`s
    /// with one more column and one more row, `width + 1` per row: column `width` repeats
    /// column 0 and row `height` row 0, so that a bilinear filter's second texel in s
    /// and in t is always the next one in memory (REPEAT's wrap at the last texel; with
    /// CLAMP_TO_EDGE the extra texel gets weight 0). Made on first use and kept; None for
    /// depth, 3D and large images (over 2^20 texels, or 2^15 - 1 in a row or column).
    pub fn wrapped_texels(&self) -> Option<&[u32]> {
        self.cache
            .0
            .get_or_init(|| {
                let Texels::Color(t) = &self.texels else {
                    return None;
                };
                let (w, h) = (self.width as usize, self.height as usize);
                if self.depth != 1
                    || w == 0
                    || h == 0
                    || w >= (1 << 15) - 1
                    || h >= (1 << 15) - 1
                    || w * h > WRAPPED_MAX_TEXELS
                    || t.len() != w * h
                {
                    return None;
                }
                let mut out = Vec::with_capacity((w + 1) * (h + 1));
                for j in 0..=h {
                    let row = &t[(j % h) * w..][..w];
                    out.extend(row.iter().map(|&c| u32::from_le_bytes(c)));
                    out.push(u32::from_le_bytes(row[0]));
                }
                Some(out)
            })
            .as_deref()
    }

    /// The width without borders (w_s).
    pub fn inner_width(&self) -> u32 {
        self.width - 2 * self.border
    }

    /// The height without borders (h_s; 1 for 1D images, which have no border in y).
    pub fn inner_height(&self) -> u32 {
        if self.height == 1 {
            1
        } else {
            self.height - 2 * self.border
        }
    }

    /// The depth without borders (d_s; 1 for 1D and 2D images).
    pub fn inner_depth(&self) -> u32 {
        if self.depth == 1 {
            1
        } else {
            self.depth - 2 * self.border
        }
    }

    /// The texel at (i, j, k) counted from the first texel of the border (so (b, b, b) is
    /// the first inside it), as RGBA in [0, 1]; depth images give (d, d, d, 1).
    #[inline]
    pub fn texel(&self, i: u32, j: u32, k: u32) -> [f32; 4] {
        let idx = ((k * self.height + j) * self.width + i) as usize;
        match &self.texels {
            Texels::Color(t) => {
                let c = t[idx];
                [
                    c[0] as f32 / 255.0,
                    c[1] as f32 / 255.0,
                    c[2] as f32 / 255.0,
                    c[3] as f32 / 255.0,
                ]
            }
            Texels::Depth(d) => [d[idx], d[idx], d[idx], 1.0],
        }
    }
}
