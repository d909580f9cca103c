//! Texture state (GL 1.5 tables 6.15-6.20): texture objects with their images and
//! parameters, and per texture unit the enables, bindings, environment and coordinate
//! generation. The validate step turns the enabled units into [`crate::texture::Units`].

use std::collections::HashMap;
use std::sync::Arc;

use glam::Vec4;

use crate::gl_enums as gl;
use crate::state::fragment::CompareFunc;
use crate::texture::{BaseFormat, Dim, Filter, Image, MAX_UNITS, Sampler};

/// `GL_MAX_TEXTURE_SIZE` (and the largest 3D and cube map sizes).
pub const MAX_TEXTURE_SIZE: u32 = 4096;
/// `GL_MAX_3D_TEXTURE_SIZE`
pub const MAX_3D_TEXTURE_SIZE: u32 = 512;
/// `GL_MAX_CUBE_MAP_TEXTURE_SIZE`
pub const MAX_CUBE_MAP_TEXTURE_SIZE: u32 = 4096;
/// Mipmap levels a texture can have: log2(MAX_TEXTURE_SIZE) + 1.
pub const MAX_LEVELS: usize = 13;
pub use crate::texture::sample::MAX_TEXTURE_LOD_BIAS;

/// The four texture targets, in the order of [`TexUnit::enabled`] and [`TexUnit::bound`].
pub const DIMS: [Dim; 4] = [Dim::D1, Dim::D2, Dim::D3, Dim::Cube];

/// The index of a dimensionality in [`DIMS`].
pub fn dim_index(dim: Dim) -> usize {
    match dim {
        Dim::D1 => 0,
        Dim::D2 => 1,
        Dim::D3 => 2,
        Dim::Cube => 3,
    }
}

/// A texture target enum for binding and parameters (`GL_TEXTURE_2D` ...).
pub fn target_dim(target: u32) -> Option<Dim> {
    Some(match target {
        gl::TEXTURE_1D => Dim::D1,
        gl::TEXTURE_2D => Dim::D2,
        gl::TEXTURE_3D => Dim::D3,
        gl::TEXTURE_CUBE_MAP => Dim::Cube,
        _ => return None,
    })
}

/// An image target (`glTexImage2D`'s `GL_TEXTURE_2D` or a cube face): the dimensionality
/// and the face (0 for non-cube targets).
pub fn image_target(target: u32) -> Option<(Dim, usize)> {
    Some(match target {
        gl::TEXTURE_1D => (Dim::D1, 0),
        gl::TEXTURE_2D => (Dim::D2, 0),
        gl::TEXTURE_3D => (Dim::D3, 0),
        gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z => (
            Dim::Cube,
            (target - gl::TEXTURE_CUBE_MAP_POSITIVE_X) as usize,
        ),
        _ => return None,
    })
}

/// One texture object (section 3.8.12).
#[derive(Clone, Debug, PartialEq)]
pub struct TextureObject {
    /// The target it was first bound to (`None`: a name from glGenTextures never bound).
    pub dim: Option<Dim>,
    /// Images per face (one face but for cube maps) per level.
    pub faces: [Vec<Option<Arc<Image>>>; 6],
    /// Filters, wraps, border color, LOD clamps and bias, depth comparison.
    pub sampler: Sampler,
    /// `GL_TEXTURE_BASE_LEVEL`
    pub base_level: i32,
    /// `GL_TEXTURE_MAX_LEVEL`
    pub max_level: i32,
    /// `GL_TEXTURE_PRIORITY`, in [0, 1].
    pub priority: f32,
    /// `GL_GENERATE_MIPMAP` (1.4)
    pub generate_mipmap: bool,
    /// `GL_TEXTURE_COMPARE_MODE` is `GL_COMPARE_R_TO_TEXTURE` (1.4).
    pub compare_mode: bool,
    /// `GL_TEXTURE_COMPARE_FUNC` (the sampler compares with it when `compare_mode`).
    pub compare_func: CompareFunc,
}

impl TextureObject {
    /// A texture object in its initial state.
    pub fn new(dim: Option<Dim>) -> TextureObject {
        TextureObject {
            dim,
            faces: Default::default(),
            sampler: Sampler::default(),
            base_level: 0,
            max_level: 1000,
            priority: 1.0,
            generate_mipmap: false,
            compare_mode: false,
            compare_func: CompareFunc::LessEqual,
        }
    }

    /// The image of a face and level, if specified.
    pub fn image(&self, face: usize, level: usize) -> Option<&Arc<Image>> {
        self.faces.get(face)?.get(level)?.as_ref()
    }

    /// Sets (or, with `None`, removes) the image of a face and level.
    pub fn set_image(&mut self, face: usize, level: usize, image: Option<Arc<Image>>) {
        let levels = &mut self.faces[face];
        if levels.len() <= level {
            levels.resize(level + 1, None);
        }
        levels[level] = image;
    }

    /// Whether the minification filter uses mipmaps.
    pub fn mipmapped(&self) -> bool {
        self.sampler.min.mip.is_some()
    }

    /// The levels a complete texture samples, per face, or `None` when it is not complete
    /// (section 3.8.10: texturing is then as if the unit were disabled).
    pub fn complete_levels(&self) -> Option<Vec<Vec<Arc<Image>>>> {
        let dim = self.dim?;
        let faces = if dim == Dim::Cube { 6 } else { 1 };
        let base = usize::try_from(self.base_level).ok()?;
        if self.max_level < self.base_level {
            return None;
        }
        let first = self.image(0, base)?.clone();
        if first.inner_width() == 0 || first.inner_height() == 0 || first.inner_depth() == 0 {
            return None;
        }
        let mut out = Vec::with_capacity(faces);
        for f in 0..faces {
            let b = self.image(f, base)?;
            if dim == Dim::Cube
                && (b.width != first.width
                    || b.height != first.height
                    || b.width != b.height
                    || b.internal_format != first.internal_format
                    || b.border != first.border)
            {
                return None;
            }
            let mut levels = vec![b.clone()];
            if self.mipmapped() {
                let (mut w, mut h, mut d) = (b.inner_width(), b.inner_height(), b.inner_depth());
                let mut level = base;
                while (w > 1 || h > 1 || d > 1) && (level as i32) < self.max_level {
                    level += 1;
                    w = (w / 2).max(1);
                    h = (h / 2).max(1);
                    d = (d / 2).max(1);
                    let img = self.image(f, level)?;
                    let dims_ok = img.inner_width() == w
                        && (dim == Dim::D1 || img.inner_height() == h)
                        && (dim != Dim::D3 || img.inner_depth() == d);
                    if !dims_ok
                        || img.internal_format != b.internal_format
                        || img.border != b.border
                    {
                        return None;
                    }
                    levels.push(img.clone());
                }
            }
            out.push(levels);
        }
        Some(out)
    }
}

/// A unit's `glTexEnv` state as set (GL enums, validated when set), for queries; the
/// validate step converts it to a [`crate::texture::TexEnv`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvParams {
    /// `GL_TEXTURE_ENV_MODE`
    pub mode: u32,
    /// `GL_TEXTURE_ENV_COLOR`
    pub color: [f32; 4],
    /// `GL_COMBINE_RGB`
    pub combine_rgb: u32,
    /// `GL_COMBINE_ALPHA`
    pub combine_alpha: u32,
    /// `GL_SOURCE0..2_RGB`
    pub src_rgb: [u32; 3],
    /// `GL_OPERAND0..2_RGB`
    pub op_rgb: [u32; 3],
    /// `GL_SOURCE0..2_ALPHA`
    pub src_alpha: [u32; 3],
    /// `GL_OPERAND0..2_ALPHA`
    pub op_alpha: [u32; 3],
    /// `GL_RGB_SCALE`
    pub scale_rgb: f32,
    /// `GL_ALPHA_SCALE`
    pub scale_alpha: f32,
}

impl Default for EnvParams {
    fn default() -> EnvParams {
        EnvParams {
            mode: gl::MODULATE,
            color: [0.0; 4],
            combine_rgb: gl::MODULATE,
            combine_alpha: gl::MODULATE,
            src_rgb: [gl::TEXTURE, gl::PREVIOUS, gl::CONSTANT],
            op_rgb: [gl::SRC_COLOR, gl::SRC_COLOR, gl::SRC_ALPHA],
            src_alpha: [gl::TEXTURE, gl::PREVIOUS, gl::CONSTANT],
            op_alpha: [gl::SRC_ALPHA, gl::SRC_ALPHA, gl::SRC_ALPHA],
            scale_rgb: 1.0,
            scale_alpha: 1.0,
        }
    }
}

/// Texture coordinate generation for one coordinate (s, t, r or q; section 2.11.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    /// `GL_TEXTURE_GEN_S` etc.
    pub enabled: bool,
    /// `GL_TEXTURE_GEN_MODE`: OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP, NORMAL_MAP or
    /// REFLECTION_MAP.
    pub mode: u32,
    /// `GL_OBJECT_PLANE`
    pub object_plane: Vec4,
    /// `GL_EYE_PLANE`, as stored: multiplied by the inverse modelview matrix of its time.
    pub eye_plane: Vec4,
}

/// One texture unit's state.
#[derive(Clone, Debug, PartialEq)]
pub struct TexUnit {
    /// `GL_TEXTURE_1D`, `_2D`, `_3D`, `_CUBE_MAP` enabled (cube map beats 3D beats 2D
    /// beats 1D when several are).
    pub enabled: [bool; 4],
    /// The texture names bound per target (0: the default texture).
    pub bound: [u32; 4],
    /// The environment.
    pub env: EnvParams,
    /// Coordinate generation for s, t, r and q.
    pub texgen: [TexGen; 4],
    /// The unit's `GL_TEXTURE_LOD_BIAS` (`GL_TEXTURE_FILTER_CONTROL`).
    pub lod_bias: f32,
}

impl Default for TexUnit {
    fn default() -> TexUnit {
        let plane = |i: usize| TexGen {
            enabled: false,
            mode: gl::EYE_LINEAR,
            object_plane: Vec4::ZERO.with_element(i, 1.0, i < 2),
            eye_plane: Vec4::ZERO.with_element(i, 1.0, i < 2),
        };
        TexUnit {
            enabled: [false; 4],
            bound: [0; 4],
            env: EnvParams::default(),
            texgen: [plane(0), plane(1), plane(2), plane(3)],
            lod_bias: 0.0,
        }
    }
}

/// A helper to write the initial planes: (1,0,0,0) for s and (0,1,0,0) for t, zero for r, q.
trait WithElement {
    fn with_element(self, i: usize, v: f32, set: bool) -> Self;
}

impl WithElement for Vec4 {
    fn with_element(mut self, i: usize, v: f32, set: bool) -> Vec4 {
        if set {
            self[i] = v;
        }
        self
    }
}

impl TexUnit {
    /// The dimensionality that wins among the enabled targets, if any.
    pub fn enabled_dim(&self) -> Option<Dim> {
        (0..4).rev().find(|&i| self.enabled[i]).map(|i| DIMS[i])
    }

    /// Whether any coordinate is generated.
    pub fn generates(&self) -> bool {
        self.texgen.iter().any(|g| g.enabled)
    }
}

/// All texture state.
#[derive(Clone, Debug)]
pub struct TextureState {
    /// Named texture objects (names from glGenTextures or first bound).
    pub objects: HashMap<u32, TextureObject>,
    /// The default textures (name 0) of each target, in [`DIMS`] order.
    pub defaults: [TextureObject; 4],
    /// The units.
    pub units: [TexUnit; MAX_UNITS],
    /// `GL_ACTIVE_TEXTURE` as an index.
    pub active: usize,
    /// `GL_CLIENT_ACTIVE_TEXTURE` as an index.
    pub client_active: usize,
    /// Names handed out by glGenTextures that are not yet bound or deleted (they are
    /// names, though not yet objects; glIsTexture is false for them).
    pub reserved: std::collections::BTreeSet<u32>,
    /// The proxy textures' state (`GL_PROXY_TEXTURE_*`: sizes only), in [`DIMS`] order.
    pub proxies: [TextureObject; 4],
    /// `GL_COLOR_SUM` (1.4; the color sum runs with lighting's separate specular color too).
    pub color_sum: bool,
}

impl Default for TextureState {
    fn default() -> TextureState {
        TextureState {
            objects: HashMap::new(),
            defaults: DIMS.map(|d| TextureObject::new(Some(d))),
            units: Default::default(),
            active: 0,
            client_active: 0,
            reserved: Default::default(),
            color_sum: false,
            proxies: DIMS.map(|d| TextureObject::new(Some(d))),
        }
    }
}

impl TextureState {
    /// The object a unit has bound to a target.
    pub fn bound(&self, unit: usize, dim: Dim) -> &TextureObject {
        let name = self.units[unit].bound[dim_index(dim)];
        if name == 0 {
            &self.defaults[dim_index(dim)]
        } else {
            self.objects
                .get(&name)
                .unwrap_or(&self.defaults[dim_index(dim)])
        }
    }

    /// The object the active unit has bound to a target, for changing.
    pub fn bound_mut(&mut self, dim: Dim) -> &mut TextureObject {
        let name = self.units[self.active].bound[dim_index(dim)];
        if name == 0 {
            &mut self.defaults[dim_index(dim)]
        } else {
            self.objects
                .entry(name)
                .or_insert_with(|| TextureObject::new(Some(dim)))
        }
    }
}

/// The base internal format of a `glTexImage` internal format (table 3.15 and 3.16), if
/// it is one.
pub fn base_format(internal: i32) -> Option<BaseFormat> {
    let f = internal as u32;
    Some(match f {
        1 | gl::LUMINANCE | gl::LUMINANCE4 | gl::LUMINANCE8 | gl::LUMINANCE12 | gl::LUMINANCE16 => {
            BaseFormat::Luminance
        }
        2
        | gl::LUMINANCE_ALPHA
        | gl::LUMINANCE4_ALPHA4
        | gl::LUMINANCE6_ALPHA2
        | gl::LUMINANCE8_ALPHA8
        | gl::LUMINANCE12_ALPHA4
        | gl::LUMINANCE12_ALPHA12
        | gl::LUMINANCE16_ALPHA16 => BaseFormat::LuminanceAlpha,
        3
        | gl::RGB
        | gl::R3_G3_B2
        | gl::RGB4
        | gl::RGB5
        | gl::RGB8
        | gl::RGB10
        | gl::RGB12
        | gl::RGB16 => BaseFormat::Rgb,
        4
        | gl::RGBA
        | gl::RGBA2
        | gl::RGBA4
        | gl::RGB5_A1
        | gl::RGBA8
        | gl::RGB10_A2
        | gl::RGBA12
        | gl::RGBA16 => BaseFormat::Rgba,
        gl::ALPHA | gl::ALPHA4 | gl::ALPHA8 | gl::ALPHA12 | gl::ALPHA16 => BaseFormat::Alpha,
        gl::INTENSITY | gl::INTENSITY4 | gl::INTENSITY8 | gl::INTENSITY12 | gl::INTENSITY16 => {
            BaseFormat::Intensity
        }
        gl::DEPTH_COMPONENT
        | gl::DEPTH_COMPONENT16
        | gl::DEPTH_COMPONENT24
        | gl::DEPTH_COMPONENT32 => BaseFormat::Depth,
        _ => return None,
    })
}

/// The filter enum of a magnification filter.
pub fn filter_enum(f: Filter) -> u32 {
    match f {
        Filter::Nearest => gl::NEAREST,
        Filter::Linear => gl::LINEAR,
    }
}
