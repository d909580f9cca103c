//! Texturing (GL 1.5 section 3.8): a fragment's texture coordinates select texels of the
//! enabled texture of each unit ([`sample`]), whose color the unit's texture environment
//! combines with the fragment's ([`env`]); then the color sum adds the secondary color.
//!
//! Like the rasterizer, this stage never sees a GLenum: the validate step turns the GL
//! state (texture objects, `glTexParameter`, `glTexEnv`) into a [`Units`] of
//! [`BoundTexture`]s and [`TexEnv`]s. Images are shared read-only ([`Arc`]) with the band
//! workers, so a texture respecified while earlier primitives wait to be drawn does not
//! change them (the spec's order of commands).

pub mod env;
pub mod image;
pub mod sample;

use std::sync::Arc;

use crate::state::fragment::CompareFunc;
pub use image::{BaseFormat, Image, TexelCache, Texels};

/// Texture units (GL 1.3 multitexture): `GL_MAX_TEXTURE_UNITS`.
pub const MAX_UNITS: usize = 4;

/// A texture magnification or minification filter within one level.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// `GL_NEAREST`
    Nearest,
    /// `GL_LINEAR`
    Linear,
}

/// The minification filter (table 3.19): the filter within a level, and between levels
/// (`None`: no mipmapping, the base level only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MinFilter {
    /// Within a level.
    pub filter: Filter,
    /// Between levels: `Some(Nearest)` for `*_MIPMAP_NEAREST`, `Some(Linear)` for
    /// `*_MIPMAP_LINEAR`.
    pub mip: Option<Filter>,
}

/// A wrap mode (section 3.8.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// `GL_REPEAT`
    Repeat,
    /// `GL_CLAMP`: clamped to [0, 1]; linear filtering then mixes in the border.
    Clamp,
    /// `GL_CLAMP_TO_EDGE`
    ClampToEdge,
    /// `GL_CLAMP_TO_BORDER`
    ClampToBorder,
    /// `GL_MIRRORED_REPEAT`
    MirroredRepeat,
}

/// Texture dimensionality (which target a unit's enabled texture is of).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// `GL_TEXTURE_1D`
    D1,
    /// `GL_TEXTURE_2D`
    D2,
    /// `GL_TEXTURE_3D`
    D3,
    /// `GL_TEXTURE_CUBE_MAP`
    Cube,
}

/// How a texture is sampled: `glTexParameter` state, without GL enums.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampler {
    /// `GL_TEXTURE_MIN_FILTER`
    pub min: MinFilter,
    /// `GL_TEXTURE_MAG_FILTER`
    pub mag: Filter,
    /// `GL_TEXTURE_WRAP_S`, `_T`, `_R`.
    pub wrap: [Wrap; 3],
    /// `GL_TEXTURE_BORDER_COLOR`, clamped to [0, 1].
    pub border_color: [f32; 4],
    /// `GL_TEXTURE_MIN_LOD`
    pub min_lod: f32,
    /// `GL_TEXTURE_MAX_LOD`
    pub max_lod: f32,
    /// The level-of-detail bias: the unit's `GL_TEXTURE_LOD_BIAS` plus the object's (1.4).
    pub lod_bias: f32,
    /// Depth textures: `GL_COMPARE_R_TO_TEXTURE` with this function (1.4), else `None`.
    pub compare: Option<CompareFunc>,
    /// Depth textures: `GL_DEPTH_TEXTURE_MODE` (Luminance, Intensity or Alpha).
    pub depth_mode: BaseFormat,
}

impl Default for Sampler {
    /// GL's initial texture parameters.
    fn default() -> Sampler {
        Sampler {
            min: MinFilter {
                filter: Filter::Nearest,
                mip: Some(Filter::Linear),
            },
            mag: Filter::Linear,
            wrap: [Wrap::Repeat; 3],
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            lod_bias: 0.0,
            compare: None,
            depth_mode: BaseFormat::Luminance,
        }
    }
}

/// A complete texture as a unit samples it (built by the validate step).
#[derive(Clone, Debug, PartialEq)]
pub struct BoundTexture {
    /// Which kind of texture.
    pub dim: Dim,
    /// The mipmap levels from `GL_TEXTURE_BASE_LEVEL` up to the last one used
    /// (`levels[0]` is the base level; one level when the min filter does not mipmap),
    /// per face: `faces[0]` for 1D, 2D and 3D textures; +X, -X, +Y, -Y, +Z, -Z for cube maps.
    pub faces: Vec<Vec<Arc<Image>>>,
    /// How it is sampled.
    pub sampler: Sampler,
}

impl BoundTexture {
    /// The base level (of the first face).
    pub fn base(&self) -> &Image {
        &self.faces[0][0]
    }
}

/// A texture environment function (`GL_TEXTURE_ENV_MODE`, table 3.22 and 3.23).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EnvMode {
    /// `GL_REPLACE`
    Replace,
    /// `GL_MODULATE`
    Modulate,
    /// `GL_DECAL`
    Decal,
    /// `GL_BLEND`
    Blend,
    /// `GL_ADD`
    Add,
    /// `GL_COMBINE` (GL 1.3, table 3.24-3.26).
    Combine(Combine),
}

/// `GL_COMBINE_RGB` / `GL_COMBINE_ALPHA` functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineFunc {
    /// `GL_REPLACE`: Arg0
    Replace,
    /// `GL_MODULATE`: Arg0 * Arg1
    Modulate,
    /// `GL_ADD`: Arg0 + Arg1
    Add,
    /// `GL_ADD_SIGNED`: Arg0 + Arg1 - 0.5
    AddSigned,
    /// `GL_INTERPOLATE`: Arg0 * Arg2 + Arg1 * (1 - Arg2)
    Interpolate,
    /// `GL_SUBTRACT`: Arg0 - Arg1
    Subtract,
    /// `GL_DOT3_RGB` (RGB only)
    Dot3Rgb,
    /// `GL_DOT3_RGBA` (RGB only; its result is the alpha too)
    Dot3Rgba,
}

/// A combiner argument's source (`GL_SOURCEn_RGB/ALPHA`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineSource {
    /// `GL_TEXTURE`: this unit's texture color.
    Texture,
    /// `GL_TEXTUREn` (GL 1.4 crossbar): unit n's texture color.
    TextureUnit(u8),
    /// `GL_CONSTANT`: the unit's `GL_TEXTURE_ENV_COLOR`.
    Constant,
    /// `GL_PRIMARY_COLOR`: the fragment's color before texturing.
    PrimaryColor,
    /// `GL_PREVIOUS`: the previous unit's result (the primary color for unit 0).
    Previous,
}

/// A combiner argument's operand (`GL_OPERANDn_RGB/ALPHA`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineOperand {
    /// `GL_SRC_COLOR`
    SrcColor,
    /// `GL_ONE_MINUS_SRC_COLOR`
    OneMinusSrcColor,
    /// `GL_SRC_ALPHA`
    SrcAlpha,
    /// `GL_ONE_MINUS_SRC_ALPHA`
    OneMinusSrcAlpha,
}

/// The `GL_COMBINE` state of a unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combine {
    /// `GL_COMBINE_RGB`
    pub rgb: CombineFunc,
    /// `GL_COMBINE_ALPHA` (never a DOT3 function)
    pub alpha: CombineFunc,
    /// `GL_SOURCE0_RGB` .. `GL_SOURCE2_RGB`
    pub src_rgb: [CombineSource; 3],
    /// `GL_OPERAND0_RGB` .. `GL_OPERAND2_RGB`
    pub op_rgb: [CombineOperand; 3],
    /// `GL_SOURCE0_ALPHA` .. `GL_SOURCE2_ALPHA`
    pub src_alpha: [CombineSource; 3],
    /// `GL_OPERAND0_ALPHA` .. `GL_OPERAND2_ALPHA` (SrcAlpha or OneMinusSrcAlpha)
    pub op_alpha: [CombineOperand; 3],
    /// `GL_RGB_SCALE`: 1, 2 or 4.
    pub scale_rgb: f32,
    /// `GL_ALPHA_SCALE`: 1, 2 or 4.
    pub scale_alpha: f32,
}

impl Default for Combine {
    /// GL's initial combiner state.
    fn default() -> Combine {
        use CombineOperand::*;
        use CombineSource::*;
        Combine {
            rgb: CombineFunc::Modulate,
            alpha: CombineFunc::Modulate,
            src_rgb: [Texture, Previous, Constant],
            op_rgb: [SrcColor, SrcColor, SrcAlpha],
            src_alpha: [Texture, Previous, Constant],
            op_alpha: [SrcAlpha, SrcAlpha, SrcAlpha],
            scale_rgb: 1.0,
            scale_alpha: 1.0,
        }
    }
}

/// A unit's texture environment, as the fragment stage applies it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexEnv {
    /// The function.
    pub mode: EnvMode,
    /// `GL_TEXTURE_ENV_COLOR`, clamped to [0, 1].
    pub color: [f32; 4],
}

impl Default for TexEnv {
    fn default() -> TexEnv {
        TexEnv {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
        }
    }
}

/// One enabled texture unit: its texture and environment.
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    /// Which unit (its texture coordinates' index).
    pub index: usize,
    /// The texture.
    pub texture: BoundTexture,
    /// The environment.
    pub env: TexEnv,
}

/// The enabled units, in order (units without an enabled, complete texture are skipped:
/// they pass the color through).
pub type Units = Vec<Unit>;

/// What the fragment stage needs for texturing: the enabled units, and whether the color
/// sum adds the secondary color after them.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureOps {
    /// The enabled units with complete textures (at least one).
    pub units: Units,
    /// Whether the color sum adds the fragment's secondary color after texturing.
    pub color_sum: bool,
}

/// Shared [`TextureOps`] in [`crate::raster::RasterOps`]: equal when the same allocation
/// (the validate step makes a new one each time; comparing images would cost more than
/// recording the ops again).
#[derive(Clone, Debug)]
pub struct Texturing(pub Arc<TextureOps>);

impl PartialEq for Texturing {
    fn eq(&self, other: &Texturing) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

/// Texturing and the color sum of one fragment (GL 1.5 sections 3.8.13 and 3.9): each
/// enabled unit samples its texture at `coords[unit]` (s, t, r divided by q) with level
/// of detail `lambda[unit]` and applies its environment to the color so far; then the
/// secondary color is added when the color sum is on. `color` is the fragment's primary
/// color (clamped here).
#[inline]
pub fn shade_fragment(
    t: &TextureOps,
    color: glam::Vec4,
    coords: &[[f32; 3]; MAX_UNITS],
    lambda: &[f32; MAX_UNITS],
    secondary: glam::Vec4,
) -> glam::Vec4 {
    let primary = color.clamp(glam::Vec4::ZERO, glam::Vec4::ONE).to_array();
    let mut texels = [[0.0f32; 4]; MAX_UNITS];
    for u in &t.units {
        texels[u.index] = sample::sample(&u.texture, coords[u.index], lambda[u.index]);
    }
    let mut c = primary;
    for u in &t.units {
        let mut base = u.texture.base().base;
        if base == BaseFormat::Depth {
            base = u.texture.sampler.depth_mode;
        }
        c = env::apply(&u.env, base, c, texels[u.index], primary, &texels);
    }
    let mut c = glam::Vec4::from_array(c);
    if t.color_sum {
        c += secondary.truncate().extend(0.0);
    }
    c.clamp(glam::Vec4::ZERO, glam::Vec4::ONE)
}

/// Whether a texture's sampling depends on the level of detail (otherwise the rasterizer
/// need not compute it): mipmapping, or different filters for magnification and
/// minification.
pub fn needs_lambda(t: &BoundTexture) -> bool {
    let s = &t.sampler;
    s.min.mip.is_some() || s.min.filter != s.mag
}

/// The level of detail (unbiased) at coordinates `c` with derivatives `d_dx`, `d_dy`
/// (for cube maps exactly, through the face `c` selects).
#[inline]
pub fn lambda(t: &BoundTexture, c: [f32; 3], d_dx: [f32; 3], d_dy: [f32; 3]) -> f32 {
    if t.dim == Dim::Cube {
        sample::lambda_cube(t, c, d_dx, d_dy)
    } else {
        sample::lambda(t, d_dx, d_dy)
    }
}
