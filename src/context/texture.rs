//! Texture objects, parameters, environments, coordinate generation and units (GL 1.5
//! sections 2.11.4, 3.8.4-3.8.13, 2.7 glMultiTexCoord): the calls that set texture state
//! other than images.

use glam::{DVec4, Vec4};

use super::Context;
use super::get::GetValue;
use crate::error::{GlError, GlResult};
use crate::gl_enums as gl;
use crate::state::fragment::CompareFunc;
use crate::state::texture::{
    self as tex, MAX_TEXTURE_LOD_BIAS, TextureObject, dim_index, filter_enum, target_dim,
};
use crate::texture::{BaseFormat, Filter, MAX_UNITS, MinFilter, Wrap};

fn min_filter(v: u32) -> Option<MinFilter> {
    let (filter, mip) = match v {
        gl::NEAREST => (Filter::Nearest, None),
        gl::LINEAR => (Filter::Linear, None),
        gl::NEAREST_MIPMAP_NEAREST => (Filter::Nearest, Some(Filter::Nearest)),
        gl::LINEAR_MIPMAP_NEAREST => (Filter::Linear, Some(Filter::Nearest)),
        gl::NEAREST_MIPMAP_LINEAR => (Filter::Nearest, Some(Filter::Linear)),
        gl::LINEAR_MIPMAP_LINEAR => (Filter::Linear, Some(Filter::Linear)),
        _ => return None,
    };
    Some(MinFilter { filter, mip })
}

fn min_filter_enum(m: MinFilter) -> u32 {
    match (m.filter, m.mip) {
        (Filter::Nearest, None) => gl::NEAREST,
        (Filter::Linear, None) => gl::LINEAR,
        (Filter::Nearest, Some(Filter::Nearest)) => gl::NEAREST_MIPMAP_NEAREST,
        (Filter::Linear, Some(Filter::Nearest)) => gl::LINEAR_MIPMAP_NEAREST,
        (Filter::Nearest, Some(Filter::Linear)) => gl::NEAREST_MIPMAP_LINEAR,
        (Filter::Linear, Some(Filter::Linear)) => gl::LINEAR_MIPMAP_LINEAR,
    }
}

const WRAPS: [(u32, Wrap); 5] = [
    (gl::REPEAT, Wrap::Repeat),
    (gl::CLAMP, Wrap::Clamp),
    (gl::CLAMP_TO_EDGE, Wrap::ClampToEdge),
    (gl::CLAMP_TO_BORDER, Wrap::ClampToBorder),
    (gl::MIRRORED_REPEAT, Wrap::MirroredRepeat),
];

const COMPARE_FUNCS: [(u32, CompareFunc); 8] = [
    (gl::NEVER, CompareFunc::Never),
    (gl::LESS, CompareFunc::Less),
    (gl::EQUAL, CompareFunc::Equal),
    (gl::LEQUAL, CompareFunc::LessEqual),
    (gl::GREATER, CompareFunc::Greater),
    (gl::NOTEQUAL, CompareFunc::NotEqual),
    (gl::GEQUAL, CompareFunc::GreaterEqual),
    (gl::ALWAYS, CompareFunc::Always),
];

const DEPTH_MODES: [(u32, BaseFormat); 3] = [
    (gl::LUMINANCE, BaseFormat::Luminance),
    (gl::INTENSITY, BaseFormat::Intensity),
    (gl::ALPHA, BaseFormat::Alpha),
];

fn lookup<T: Copy + PartialEq>(table: &[(u32, T)], v: u32) -> Option<T> {
    table.iter().find(|(e, _)| *e == v).map(|(_, t)| *t)
}

fn reverse<T: Copy + PartialEq>(table: &[(u32, T)], t: T) -> u32 {
    table.iter().find(|(_, x)| *x == t).map_or(0, |(e, _)| *e)
}

/// An enum-valued parameter from its float form (glTexParameterf with an enum value).
fn as_enum(v: f32) -> u32 {
    if v >= 0.0 && v <= u32::MAX as f32 {
        v as u32
    } else {
        0
    }
}

/// The number of values a glTexParameter pname takes (for the `v` forms), or None.
pub fn tex_parameter_count(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::TEXTURE_BORDER_COLOR => 4,
        gl::TEXTURE_MIN_FILTER
        | gl::TEXTURE_MAG_FILTER
        | gl::TEXTURE_WRAP_S
        | gl::TEXTURE_WRAP_T
        | gl::TEXTURE_WRAP_R
        | gl::TEXTURE_PRIORITY
        | gl::TEXTURE_MIN_LOD
        | gl::TEXTURE_MAX_LOD
        | gl::TEXTURE_BASE_LEVEL
        | gl::TEXTURE_MAX_LEVEL
        | gl::TEXTURE_LOD_BIAS
        | gl::TEXTURE_COMPARE_MODE
        | gl::TEXTURE_COMPARE_FUNC
        | gl::DEPTH_TEXTURE_MODE
        | gl::GENERATE_MIPMAP
        | gl::TEXTURE_RESIDENT => 1,
        _ => return None,
    })
}

/// The number of values a glTexEnv pname takes, or None.
pub fn tex_env_count(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::TEXTURE_ENV_COLOR => 4,
        gl::TEXTURE_ENV_MODE
        | gl::COMBINE_RGB
        | gl::COMBINE_ALPHA
        | gl::SOURCE0_RGB..=gl::SOURCE2_RGB
        | gl::SOURCE0_ALPHA..=gl::SOURCE2_ALPHA
        | gl::OPERAND0_RGB..=gl::OPERAND2_RGB
        | gl::OPERAND0_ALPHA..=gl::OPERAND2_ALPHA
        | gl::RGB_SCALE
        | gl::ALPHA_SCALE
        | gl::TEXTURE_LOD_BIAS => 1,
        _ => return None,
    })
}

/// The number of values a glTexGen pname takes, or None.
pub fn tex_gen_count(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::TEXTURE_GEN_MODE => 1,
        gl::OBJECT_PLANE | gl::EYE_PLANE => 4,
        _ => return None,
    })
}

/// Whether a glTexEnv pname is a color (integer forms map it, not convert it).
pub fn is_color_pname(pname: u32) -> bool {
    pname == gl::TEXTURE_ENV_COLOR || pname == gl::TEXTURE_BORDER_COLOR
}

impl Context {
    /// `glGenTextures`: `n` names not in use.
    pub fn gen_textures(&mut self, n: i32) -> GlResult<Vec<u32>> {
        if n < 0 {
            return Err(GlError::InvalidValue);
        }
        self.outside_begin_end()?;
        let t = &mut self.texture;
        let mut names = Vec::with_capacity(n as usize);
        let mut next = 1u32;
        while names.len() < n as usize {
            if !t.objects.contains_key(&next) && !t.reserved.contains(&next) {
                names.push(next);
                t.reserved.insert(next);
            }
            next = next.checked_add(1).ok_or(GlError::OutOfMemory)?;
        }
        Ok(names)
    }

    /// `glDeleteTextures`: bound textures revert to the default (name 0) first; unknown
    /// names and 0 are ignored.
    pub fn delete_textures(&mut self, names: &[u32]) -> GlResult {
        self.outside_begin_end()?;
        let t = &mut self.texture;
        for &name in names {
            if name == 0 {
                continue;
            }
            t.reserved.remove(&name);
            if t.objects.remove(&name).is_some() {
                for unit in &mut t.units {
                    for b in &mut unit.bound {
                        if *b == name {
                            *b = 0;
                        }
                    }
                }
            }
        }
        self.dirty();
        Ok(())
    }

    /// `glIsTexture`: whether the name is a texture object (bound at least once).
    pub fn is_texture(&self, name: u32) -> GlResult<bool> {
        self.outside_begin_end()?;
        Ok(name != 0 && self.texture.objects.contains_key(&name))
    }

    /// `glBindTexture`. GL_INVALID_OPERATION when the texture was made for another target.
    pub fn bind_texture(&mut self, target: u32, name: u32) -> GlResult {
        let dim = target_dim(target).ok_or(GlError::InvalidEnum)?;
        self.outside_begin_end()?;
        let t = &mut self.texture;
        if name != 0 {
            match t.objects.get(&name) {
                Some(o) if o.dim != Some(dim) => return Err(GlError::InvalidOperation),
                Some(_) => {}
                None => {
                    t.reserved.remove(&name);
                    t.objects.insert(name, TextureObject::new(Some(dim)));
                }
            }
        }
        t.units[t.active].bound[dim_index(dim)] = name;
        self.dirty();
        Ok(())
    }

    /// `glPrioritizeTextures`: priorities clamped to [0, 1]; names that are no textures
    /// (0 included) are ignored.
    pub fn prioritize_textures(&mut self, names: &[u32], priorities: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        for (name, p) in names.iter().zip(priorities) {
            if let Some(o) = self.texture.objects.get_mut(name) {
                o.priority = p.clamp(0.0, 1.0);
            }
        }
        Ok(())
    }

    /// `glAreTexturesResident`: every texture is resident (all are in memory); a name
    /// that is no texture is GL_INVALID_VALUE.
    pub fn are_textures_resident(&self, names: &[u32]) -> GlResult<bool> {
        self.outside_begin_end()?;
        if names
            .iter()
            .any(|n| *n == 0 || !self.texture.objects.contains_key(n))
        {
            return Err(GlError::InvalidValue);
        }
        Ok(true)
    }

    /// `glTexParameter{if}[v]`: `v` holds as many values as the pname takes (enums as
    /// their values; an integer border color already mapped to [0, 1]).
    pub fn tex_parameter(&mut self, target: u32, pname: u32, v: &[f32]) -> GlResult {
        let dim = target_dim(target).ok_or(GlError::InvalidEnum)?;
        let count = tex_parameter_count(pname).ok_or(GlError::InvalidEnum)?;
        if pname == gl::TEXTURE_RESIDENT || v.len() < count {
            return Err(GlError::InvalidEnum);
        }
        self.outside_begin_end()?;
        let o = self.texture.bound_mut(dim);
        let x = v[0];
        let e = as_enum(x);
        let s = &mut o.sampler;
        match pname {
            gl::TEXTURE_MIN_FILTER => s.min = min_filter(e).ok_or(GlError::InvalidEnum)?,
            gl::TEXTURE_MAG_FILTER => {
                s.mag = match e {
                    gl::NEAREST => Filter::Nearest,
                    gl::LINEAR => Filter::Linear,
                    _ => return Err(GlError::InvalidEnum),
                }
            }
            gl::TEXTURE_WRAP_S | gl::TEXTURE_WRAP_T | gl::TEXTURE_WRAP_R => {
                let i = match pname {
                    gl::TEXTURE_WRAP_S => 0,
                    gl::TEXTURE_WRAP_T => 1,
                    _ => 2,
                };
                s.wrap[i] = lookup(&WRAPS, e).ok_or(GlError::InvalidEnum)?;
            }
            gl::TEXTURE_BORDER_COLOR => {
                s.border_color = std::array::from_fn(|i| v[i].clamp(0.0, 1.0));
            }
            gl::TEXTURE_PRIORITY => o.priority = x.clamp(0.0, 1.0),
            gl::TEXTURE_MIN_LOD => s.min_lod = x,
            gl::TEXTURE_MAX_LOD => s.max_lod = x,
            gl::TEXTURE_LOD_BIAS => s.lod_bias = x,
            gl::TEXTURE_BASE_LEVEL | gl::TEXTURE_MAX_LEVEL => {
                if x < 0.0 {
                    return Err(GlError::InvalidValue);
                }
                let level = x.round().min(i32::MAX as f32) as i32;
                if pname == gl::TEXTURE_BASE_LEVEL {
                    o.base_level = level;
                } else {
                    o.max_level = level;
                }
            }
            gl::TEXTURE_COMPARE_MODE => {
                o.compare_mode = match e {
                    gl::NONE => false,
                    gl::COMPARE_R_TO_TEXTURE => true,
                    _ => return Err(GlError::InvalidEnum),
                };
            }
            gl::TEXTURE_COMPARE_FUNC => {
                o.compare_func = lookup(&COMPARE_FUNCS, e).ok_or(GlError::InvalidEnum)?
            }
            gl::DEPTH_TEXTURE_MODE => {
                s.depth_mode = lookup(&DEPTH_MODES, e).ok_or(GlError::InvalidEnum)?
            }
            gl::GENERATE_MIPMAP => o.generate_mipmap = x != 0.0,
            _ => return Err(GlError::InvalidEnum),
        }
        o.sampler.compare = o.compare_mode.then_some(o.compare_func);
        self.dirty();
        Ok(())
    }
}

const ENV_MODES: [u32; 6] = [
    gl::REPLACE,
    gl::MODULATE,
    gl::DECAL,
    gl::BLEND,
    gl::ADD,
    gl::COMBINE,
];

const COMBINE_FUNCS: [(u32, crate::texture::CombineFunc); 8] = {
    use crate::texture::CombineFunc::*;
    [
        (gl::REPLACE, Replace),
        (gl::MODULATE, Modulate),
        (gl::ADD, Add),
        (gl::ADD_SIGNED, AddSigned),
        (gl::INTERPOLATE, Interpolate),
        (gl::SUBTRACT, Subtract),
        (gl::DOT3_RGB, Dot3Rgb),
        (gl::DOT3_RGBA, Dot3Rgba),
    ]
};

const OPERANDS: [(u32, crate::texture::CombineOperand); 4] = {
    use crate::texture::CombineOperand::*;
    [
        (gl::SRC_COLOR, SrcColor),
        (gl::ONE_MINUS_SRC_COLOR, OneMinusSrcColor),
        (gl::SRC_ALPHA, SrcAlpha),
        (gl::ONE_MINUS_SRC_ALPHA, OneMinusSrcAlpha),
    ]
};

fn combine_source(e: u32) -> Option<crate::texture::CombineSource> {
    use crate::texture::CombineSource::*;
    Some(match e {
        gl::TEXTURE => Texture,
        gl::CONSTANT => Constant,
        gl::PRIMARY_COLOR => PrimaryColor,
        gl::PREVIOUS => Previous,
        _ if (gl::TEXTURE0..gl::TEXTURE0 + MAX_UNITS as u32).contains(&e) => {
            TextureUnit((e - gl::TEXTURE0) as u8)
        }
        _ => return None,
    })
}

/// The texture environment the fragment stage applies, from the state as set.
pub(crate) fn tex_env(p: &tex::EnvParams) -> crate::texture::TexEnv {
    use crate::texture::{Combine, EnvMode, TexEnv};
    let mode = match p.mode {
        gl::REPLACE => EnvMode::Replace,
        gl::DECAL => EnvMode::Decal,
        gl::BLEND => EnvMode::Blend,
        gl::ADD => EnvMode::Add,
        gl::COMBINE => {
            let d = Combine::default();
            let src = |e: u32, dflt| combine_source(e).unwrap_or(dflt);
            let op = |e: u32, dflt| lookup(&OPERANDS, e).unwrap_or(dflt);
            EnvMode::Combine(Combine {
                rgb: lookup(&COMBINE_FUNCS, p.combine_rgb).unwrap_or(d.rgb),
                alpha: lookup(&COMBINE_FUNCS, p.combine_alpha).unwrap_or(d.alpha),
                src_rgb: std::array::from_fn(|i| src(p.src_rgb[i], d.src_rgb[i])),
                op_rgb: std::array::from_fn(|i| op(p.op_rgb[i], d.op_rgb[i])),
                src_alpha: std::array::from_fn(|i| src(p.src_alpha[i], d.src_alpha[i])),
                op_alpha: std::array::from_fn(|i| op(p.op_alpha[i], d.op_alpha[i])),
                scale_rgb: p.scale_rgb,
                scale_alpha: p.scale_alpha,
            })
        }
        _ => EnvMode::Modulate,
    };
    TexEnv {
        mode,
        color: p.color.map(|c| c.clamp(0.0, 1.0)),
    }
}

/// The enabled units with complete textures, as the fragment stage samples them.
pub(crate) fn units(t: &tex::TextureState) -> crate::texture::Units {
    let mut out = Vec::new();
    for (index, unit) in t.units.iter().enumerate() {
        let Some(dim) = unit.enabled_dim() else {
            continue;
        };
        let obj = t.bound(index, dim);
        let Some(faces) = obj.complete_levels() else {
            continue;
        };
        let mut sampler = obj.sampler;
        // (The sampler clamps the sum to +-MAX_TEXTURE_LOD_BIAS.)
        sampler.lod_bias += unit.lod_bias;
        out.push(crate::texture::Unit {
            index,
            texture: crate::texture::BoundTexture {
                dim,
                faces,
                sampler,
            },
            env: tex_env(&unit.env),
        });
    }
    out
}

fn scale_ok(x: f32) -> bool {
    x == 1.0 || x == 2.0 || x == 4.0
}

impl Context {
    /// `glGetTexParameter{if}v`.
    pub fn get_tex_parameter(&self, target: u32, pname: u32) -> GlResult<GetValue> {
        let dim = target_dim(target).ok_or(GlError::InvalidEnum)?;
        tex_parameter_count(pname).ok_or(GlError::InvalidEnum)?;
        self.outside_begin_end()?;
        let o = self.texture.bound(self.texture.active, dim);
        let s = &o.sampler;
        let e = |v: u32| GetValue::Int(vec![v as i64]);
        let f = |v: f32| GetValue::Float(vec![v as f64]);
        Ok(match pname {
            gl::TEXTURE_MIN_FILTER => e(min_filter_enum(s.min)),
            gl::TEXTURE_MAG_FILTER => e(filter_enum(s.mag)),
            gl::TEXTURE_WRAP_S => e(reverse(&WRAPS, s.wrap[0])),
            gl::TEXTURE_WRAP_T => e(reverse(&WRAPS, s.wrap[1])),
            gl::TEXTURE_WRAP_R => e(reverse(&WRAPS, s.wrap[2])),
            gl::TEXTURE_BORDER_COLOR => {
                GetValue::Normalized(s.border_color.map(f64::from).to_vec())
            }
            gl::TEXTURE_PRIORITY => f(o.priority),
            gl::TEXTURE_RESIDENT => GetValue::Bool(vec![true]),
            gl::TEXTURE_MIN_LOD => f(s.min_lod),
            gl::TEXTURE_MAX_LOD => f(s.max_lod),
            gl::TEXTURE_LOD_BIAS => f(s.lod_bias),
            gl::TEXTURE_BASE_LEVEL => GetValue::Int(vec![o.base_level as i64]),
            gl::TEXTURE_MAX_LEVEL => GetValue::Int(vec![o.max_level as i64]),
            gl::TEXTURE_COMPARE_MODE => e(if o.compare_mode {
                gl::COMPARE_R_TO_TEXTURE
            } else {
                gl::NONE
            }),
            gl::TEXTURE_COMPARE_FUNC => e(reverse(&COMPARE_FUNCS, o.compare_func)),
            gl::DEPTH_TEXTURE_MODE => e(reverse(&DEPTH_MODES, s.depth_mode)),
            gl::GENERATE_MIPMAP => GetValue::Bool(vec![o.generate_mipmap]),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// `glTexEnv{if}[v]`: target GL_TEXTURE_ENV or GL_TEXTURE_FILTER_CONTROL (the LOD bias).
    pub fn tex_env_param(&mut self, target: u32, pname: u32, v: &[f32]) -> GlResult {
        let count = tex_env_count(pname).ok_or(GlError::InvalidEnum)?;
        if v.len() < count {
            return Err(GlError::InvalidEnum);
        }
        match (target, pname) {
            (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => {}
            (gl::TEXTURE_ENV, p) if p != gl::TEXTURE_LOD_BIAS => {}
            _ => return Err(GlError::InvalidEnum),
        }
        self.outside_begin_end()?;
        let unit = &mut self.texture.units[self.texture.active];
        let env = &mut unit.env;
        let x = v[0];
        let e = as_enum(x);
        let valid_src = |e: u32| combine_source(e).is_some();
        match pname {
            gl::TEXTURE_LOD_BIAS => unit.lod_bias = x,
            gl::TEXTURE_ENV_MODE if ENV_MODES.contains(&e) => env.mode = e,
            gl::TEXTURE_ENV_COLOR => env.color = std::array::from_fn(|i| v[i]),
            gl::COMBINE_RGB if lookup(&COMBINE_FUNCS, e).is_some() => env.combine_rgb = e,
            gl::COMBINE_ALPHA
                if lookup(&COMBINE_FUNCS, e).is_some()
                    && e != gl::DOT3_RGB
                    && e != gl::DOT3_RGBA =>
            {
                env.combine_alpha = e
            }
            gl::SOURCE0_RGB..=gl::SOURCE2_RGB if valid_src(e) => {
                env.src_rgb[(pname - gl::SOURCE0_RGB) as usize] = e
            }
            gl::SOURCE0_ALPHA..=gl::SOURCE2_ALPHA if valid_src(e) => {
                env.src_alpha[(pname - gl::SOURCE0_ALPHA) as usize] = e
            }
            gl::OPERAND0_RGB..=gl::OPERAND2_RGB if lookup(&OPERANDS, e).is_some() => {
                env.op_rgb[(pname - gl::OPERAND0_RGB) as usize] = e
            }
            gl::OPERAND0_ALPHA..=gl::OPERAND2_ALPHA
                if e == gl::SRC_ALPHA || e == gl::ONE_MINUS_SRC_ALPHA =>
            {
                env.op_alpha[(pname - gl::OPERAND0_ALPHA) as usize] = e
            }
            gl::RGB_SCALE | gl::ALPHA_SCALE => {
                if !scale_ok(x) {
                    return Err(GlError::InvalidValue);
                }
                if pname == gl::RGB_SCALE {
                    env.scale_rgb = x;
                } else {
                    env.scale_alpha = x;
                }
            }
            _ => return Err(GlError::InvalidEnum),
        }
        self.dirty();
        Ok(())
    }

    /// `glGetTexEnv{if}v`.
    pub fn get_tex_env(&self, target: u32, pname: u32) -> GlResult<GetValue> {
        tex_env_count(pname).ok_or(GlError::InvalidEnum)?;
        match (target, pname) {
            (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => {}
            (gl::TEXTURE_ENV, p) if p != gl::TEXTURE_LOD_BIAS => {}
            _ => return Err(GlError::InvalidEnum),
        }
        self.outside_begin_end()?;
        let unit = &self.texture.units[self.texture.active];
        let env = &unit.env;
        let e = |v: u32| GetValue::Int(vec![v as i64]);
        Ok(match pname {
            gl::TEXTURE_LOD_BIAS => GetValue::Float(vec![unit.lod_bias as f64]),
            gl::TEXTURE_ENV_MODE => e(env.mode),
            gl::TEXTURE_ENV_COLOR => GetValue::Normalized(env.color.map(f64::from).to_vec()),
            gl::COMBINE_RGB => e(env.combine_rgb),
            gl::COMBINE_ALPHA => e(env.combine_alpha),
            gl::SOURCE0_RGB..=gl::SOURCE2_RGB => e(env.src_rgb[(pname - gl::SOURCE0_RGB) as usize]),
            gl::SOURCE0_ALPHA..=gl::SOURCE2_ALPHA => {
                e(env.src_alpha[(pname - gl::SOURCE0_ALPHA) as usize])
            }
            gl::OPERAND0_RGB..=gl::OPERAND2_RGB => {
                e(env.op_rgb[(pname - gl::OPERAND0_RGB) as usize])
            }
            gl::OPERAND0_ALPHA..=gl::OPERAND2_ALPHA => {
                e(env.op_alpha[(pname - gl::OPERAND0_ALPHA) as usize])
            }
            gl::RGB_SCALE => GetValue::Float(vec![env.scale_rgb as f64]),
            gl::ALPHA_SCALE => GetValue::Float(vec![env.scale_alpha as f64]),
            _ => return Err(GlError::InvalidEnum),
        })
    }

    /// `glTexGen{ifd}[v]`: coord GL_S, GL_T, GL_R or GL_Q.
    pub fn tex_gen(&mut self, coord: u32, pname: u32, v: &[f64]) -> GlResult {
        let c = match coord {
            gl::S => 0,
            gl::T => 1,
            gl::R => 2,
            gl::Q => 3,
            _ => return Err(GlError::InvalidEnum),
        };
        let count = tex_gen_count(pname).ok_or(GlError::InvalidEnum)?;
        if v.len() < count {
            return Err(GlError::InvalidEnum);
        }
        self.outside_begin_end()?;
        let plane = || Vec4::new(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32);
        match pname {
            gl::TEXTURE_GEN_MODE => {
                let mode = as_enum(v[0] as f32);
                let ok = match mode {
                    gl::OBJECT_LINEAR | gl::EYE_LINEAR => true,
                    gl::SPHERE_MAP => c < 2,
                    gl::NORMAL_MAP | gl::REFLECTION_MAP => c < 3,
                    _ => false,
                };
                if !ok {
                    return Err(GlError::InvalidEnum);
                }
                self.texture.units[self.texture.active].texgen[c].mode = mode;
            }
            gl::OBJECT_PLANE => {
                self.texture.units[self.texture.active].texgen[c].object_plane = plane()
            }
            _ => {
                // p_eye = (p1 p2 p3 p4) M^-1, M the modelview matrix now (2.11.4).
                let m = self.transform.modelview.top().as_dmat4();
                let p = DVec4::new(v[0], v[1], v[2], v[3]);
                let eye = m.inverse().transpose() * p;
                self.texture.units[self.texture.active].texgen[c].eye_plane = eye.as_vec4();
            }
        }
        self.dirty();
        Ok(())
    }

    /// `glGetTexGen{ifd}v`.
    pub fn get_tex_gen(&self, coord: u32, pname: u32) -> GlResult<GetValue> {
        let c = match coord {
            gl::S => 0,
            gl::T => 1,
            gl::R => 2,
            gl::Q => 3,
            _ => return Err(GlError::InvalidEnum),
        };
        tex_gen_count(pname).ok_or(GlError::InvalidEnum)?;
        self.outside_begin_end()?;
        let g = &self.texture.units[self.texture.active].texgen[c];
        let p = |v: Vec4| GetValue::Float(v.to_array().map(f64::from).to_vec());
        Ok(match pname {
            gl::TEXTURE_GEN_MODE => GetValue::Int(vec![g.mode as i64]),
            gl::OBJECT_PLANE => p(g.object_plane),
            _ => p(g.eye_plane),
        })
    }

    /// `glActiveTexture`.
    pub fn active_texture(&mut self, texture: u32) -> GlResult {
        let unit = texture.wrapping_sub(gl::TEXTURE0) as usize;
        if unit >= MAX_UNITS {
            return Err(GlError::InvalidEnum);
        }
        self.outside_begin_end()?;
        self.texture.active = unit;
        self.transform.texture_unit = unit;
        Ok(())
    }

    /// `glClientActiveTexture`.
    pub fn client_active_texture(&mut self, texture: u32) -> GlResult {
        let unit = texture.wrapping_sub(gl::TEXTURE0) as usize;
        if unit >= MAX_UNITS {
            return Err(GlError::InvalidEnum);
        }
        self.texture.client_active = unit;
        Ok(())
    }

    /// `glMultiTexCoord4f`: the current texture coordinates of a unit.
    pub fn multi_tex_coord4f(&mut self, target: u32, s: f32, t: f32, r: f32, q: f32) -> GlResult {
        let unit = target.wrapping_sub(gl::TEXTURE0) as usize;
        if unit >= MAX_UNITS {
            return Err(GlError::InvalidEnum);
        }
        self.current.tex[unit] = Vec4::new(s, t, r, q);
        Ok(())
    }

    /// glEnable/glDisable of the texture capabilities of the active unit and of
    /// `GL_COLOR_SUM`; `None` for other capabilities.
    pub(crate) fn set_texture_cap(&mut self, cap: u32, on: bool) -> Option<()> {
        let unit = &mut self.texture.units[self.texture.active];
        match cap {
            gl::COLOR_SUM => self.texture.color_sum = on,
            gl::TEXTURE_1D => unit.enabled[0] = on,
            gl::TEXTURE_2D => unit.enabled[1] = on,
            gl::TEXTURE_3D => unit.enabled[2] = on,
            gl::TEXTURE_CUBE_MAP => unit.enabled[3] = on,
            gl::TEXTURE_GEN_S..=gl::TEXTURE_GEN_Q => {
                unit.texgen[(cap - gl::TEXTURE_GEN_S) as usize].enabled = on
            }
            _ => return None,
        }
        Some(())
    }

    /// glIsEnabled of the texture capabilities of the active unit and `GL_COLOR_SUM`.
    pub(crate) fn texture_cap(&self, cap: u32) -> Option<bool> {
        let unit = &self.texture.units[self.texture.active];
        Some(match cap {
            gl::COLOR_SUM => self.texture.color_sum,
            gl::TEXTURE_1D => unit.enabled[0],
            gl::TEXTURE_2D => unit.enabled[1],
            gl::TEXTURE_3D => unit.enabled[2],
            gl::TEXTURE_CUBE_MAP => unit.enabled[3],
            gl::TEXTURE_GEN_S..=gl::TEXTURE_GEN_Q => {
                unit.texgen[(cap - gl::TEXTURE_GEN_S) as usize].enabled
            }
            _ => return None,
        })
    }

    /// glGet of texture state; `None` for other names.
    pub(crate) fn query_texture(&self, pname: u32) -> Option<GetValue> {
        let t = &self.texture;
        let i = |v: i64| GetValue::Int(vec![v]);
        if let Some(on) = self.texture_cap(pname) {
            return Some(GetValue::Bool(vec![on]));
        }
        Some(match pname {
            gl::TEXTURE_BINDING_1D => i(t.units[t.active].bound[0] as i64),
            gl::TEXTURE_BINDING_2D => i(t.units[t.active].bound[1] as i64),
            gl::TEXTURE_BINDING_3D => i(t.units[t.active].bound[2] as i64),
            gl::TEXTURE_BINDING_CUBE_MAP => i(t.units[t.active].bound[3] as i64),
            gl::ACTIVE_TEXTURE => i((gl::TEXTURE0 + t.active as u32) as i64),
            gl::CLIENT_ACTIVE_TEXTURE => i((gl::TEXTURE0 + t.client_active as u32) as i64),
            gl::MAX_TEXTURE_UNITS => i(MAX_UNITS as i64),
            gl::MAX_TEXTURE_SIZE => i(tex::MAX_TEXTURE_SIZE as i64),
            gl::MAX_3D_TEXTURE_SIZE => i(tex::MAX_3D_TEXTURE_SIZE as i64),
            gl::MAX_CUBE_MAP_TEXTURE_SIZE => i(tex::MAX_CUBE_MAP_TEXTURE_SIZE as i64),
            gl::MAX_TEXTURE_LOD_BIAS => GetValue::Float(vec![MAX_TEXTURE_LOD_BIAS as f64]),
            gl::NUM_COMPRESSED_TEXTURE_FORMATS => i(0),
            gl::COMPRESSED_TEXTURE_FORMATS => GetValue::Int(vec![]),
            gl::CURRENT_SECONDARY_COLOR => {
                GetValue::Normalized(self.current.secondary.to_array().map(f64::from).to_vec())
            }
            gl::CURRENT_TEXTURE_COORDS => GetValue::Float(
                self.current.tex[t.active]
                    .to_array()
                    .map(f64::from)
                    .to_vec(),
            ),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::context::{Context, ContextConfig};
    use crate::error::GlError;
    use crate::gl_enums as gl;

    fn ctx() -> Context {
        Context::new(ContextConfig::new(8, 8))
    }

    fn rgba(w: usize, h: usize) -> Vec<u8> {
        (0..w * h * 4).map(|i| (i * 7) as u8).collect()
    }

    #[test]
    fn objects_follow_the_spec() {
        let mut c = ctx();
        let names = c.gen_textures(3).unwrap();
        assert_eq!(names, vec![1, 2, 3]);
        assert_eq!(c.gen_textures(-1), Err(GlError::InvalidValue));
        // A generated name is no texture until bound.
        assert!(!c.is_texture(1).unwrap());
        c.bind_texture(gl::TEXTURE_2D, 1).unwrap();
        assert!(c.is_texture(1).unwrap());
        // Bound to another target: GL_INVALID_OPERATION, binding unchanged.
        assert_eq!(
            c.bind_texture(gl::TEXTURE_1D, 1),
            Err(GlError::InvalidOperation)
        );
        assert_eq!(c.get(gl::TEXTURE_BINDING_1D).unwrap().to_ints(), vec![0]);
        assert_eq!(c.get(gl::TEXTURE_BINDING_2D).unwrap().to_ints(), vec![1]);
        assert_eq!(c.bind_texture(gl::TEXTURE, 1), Err(GlError::InvalidEnum));
        // Deleting a bound texture binds 0; its name is free again.
        c.delete_textures(&[1, 99, 0]).unwrap();
        assert_eq!(c.get(gl::TEXTURE_BINDING_2D).unwrap().to_ints(), vec![0]);
        assert!(!c.is_texture(1).unwrap());
        assert_eq!(c.gen_textures(1).unwrap(), vec![1]);
        // Binding a name never generated makes it a texture.
        c.bind_texture(gl::TEXTURE_3D, 40).unwrap();
        assert!(c.is_texture(40).unwrap());
        assert_eq!(c.are_textures_resident(&[40]), Ok(true));
        assert_eq!(c.are_textures_resident(&[41]), Err(GlError::InvalidValue));
        c.prioritize_textures(&[40], &[2.0]).unwrap();
        assert_eq!(
            c.get_tex_parameter(gl::TEXTURE_3D, gl::TEXTURE_PRIORITY)
                .unwrap()
                .to_doubles(),
            vec![1.0]
        );
    }

    #[test]
    fn parameters_and_their_errors() {
        let mut c = ctx();
        let p = |c: &Context, pname| {
            c.get_tex_parameter(gl::TEXTURE_2D, pname)
                .unwrap()
                .to_ints()
        };
        assert_eq!(
            p(&c, gl::TEXTURE_MIN_FILTER),
            vec![gl::NEAREST_MIPMAP_LINEAR as i32]
        );
        assert_eq!(p(&c, gl::TEXTURE_WRAP_S), vec![gl::REPEAT as i32]);
        c.tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, &[gl::LINEAR as f32])
            .unwrap();
        c.tex_parameter(
            gl::TEXTURE_2D,
            gl::TEXTURE_WRAP_T,
            &[gl::MIRRORED_REPEAT as f32],
        )
        .unwrap();
        assert_eq!(p(&c, gl::TEXTURE_MIN_FILTER), vec![gl::LINEAR as i32]);
        assert_eq!(p(&c, gl::TEXTURE_WRAP_T), vec![gl::MIRRORED_REPEAT as i32]);
        // Bad values change nothing.
        assert_eq!(
            c.tex_parameter(
                gl::TEXTURE_2D,
                gl::TEXTURE_MAG_FILTER,
                &[gl::LINEAR_MIPMAP_LINEAR as f32]
            ),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, &[-1.0]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, &[gl::LINEAR as f32]),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(p(&c, gl::TEXTURE_WRAP_S), vec![gl::REPEAT as i32]);
        assert_eq!(p(&c, gl::TEXTURE_MAG_FILTER), vec![gl::LINEAR as i32]);
        // Border colors are clamped.
        c.tex_parameter(
            gl::TEXTURE_2D,
            gl::TEXTURE_BORDER_COLOR,
            &[2.0, -1.0, 0.5, 1.0],
        )
        .unwrap();
        assert_eq!(
            c.get_tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR)
                .unwrap()
                .to_doubles(),
            vec![1.0, 0.0, 0.5, 1.0]
        );
    }

    #[test]
    fn environments_texgen_and_units() {
        let mut c = ctx();
        assert_eq!(
            c.tex_env_param(gl::TEXTURE_ENV, gl::RGB_SCALE, &[3.0]),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::LINEAR as f32]),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.tex_env_param(gl::TEXTURE_ENV, gl::COMBINE_ALPHA, &[gl::DOT3_RGB as f32]),
            Err(GlError::InvalidEnum)
        );
        c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::DECAL as f32])
            .unwrap();
        c.active_texture(gl::TEXTURE1).unwrap();
        // Each unit has its own environment.
        let mode = |c: &Context| {
            c.get_tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE)
                .unwrap()
                .to_ints()
        };
        assert_eq!(mode(&c), vec![gl::MODULATE as i32]);
        c.active_texture(gl::TEXTURE0).unwrap();
        assert_eq!(mode(&c), vec![gl::DECAL as i32]);
        assert_eq!(
            c.active_texture(gl::TEXTURE0 + 4),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(c.get(gl::MAX_TEXTURE_UNITS).unwrap().to_ints(), vec![4]);
        // Sphere maps only for s and t, normal and reflection maps not for q.
        assert_eq!(
            c.tex_gen(gl::R, gl::TEXTURE_GEN_MODE, &[gl::SPHERE_MAP as f64]),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            c.tex_gen(gl::Q, gl::TEXTURE_GEN_MODE, &[gl::NORMAL_MAP as f64]),
            Err(GlError::InvalidEnum)
        );
        c.tex_gen(gl::R, gl::TEXTURE_GEN_MODE, &[gl::REFLECTION_MAP as f64])
            .unwrap();
        // Eye planes are stored times the inverse modelview: a translation by 2 in x
        // makes (1, 0, 0, 0) into (1, 0, 0, -2).
        c.translate(2.0, 0.0, 0.0).unwrap();
        c.tex_gen(gl::S, gl::EYE_PLANE, &[1.0, 0.0, 0.0, 0.0])
            .unwrap();
        assert_eq!(
            c.get_tex_gen(gl::S, gl::EYE_PLANE).unwrap().to_doubles(),
            vec![1.0, 0.0, 0.0, -2.0]
        );
        // Texture enables are per unit.
        c.enable(gl::TEXTURE_2D).unwrap();
        c.active_texture(gl::TEXTURE2).unwrap();
        assert!(!c.is_enabled(gl::TEXTURE_2D).unwrap());
        c.multi_tex_coord4f(gl::TEXTURE2, 0.5, 0.25, 0.0, 1.0)
            .unwrap();
        assert_eq!(
            c.get(gl::CURRENT_TEXTURE_COORDS).unwrap().to_doubles(),
            vec![0.5, 0.25, 0.0, 1.0]
        );
    }

    #[test]
    fn image_errors_follow_the_spec() {
        let mut c = ctx();
        let img = rgba(4, 4);
        let t2 = |c: &mut Context, level, internal, w, h, border, format| {
            c.tex_image(
                2,
                gl::TEXTURE_2D,
                level,
                internal,
                [w, h, 1],
                border,
                format,
                gl::UNSIGNED_BYTE,
                Some(&img),
            )
        };
        assert_eq!(
            t2(&mut c, 0, gl::RGBA as i32, 4, 4, 2, gl::RGBA),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            t2(&mut c, -1, gl::RGBA as i32, 4, 4, 0, gl::RGBA),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            t2(&mut c, 0, 5, 4, 4, 0, gl::RGBA),
            Err(GlError::InvalidValue)
        );
        assert_eq!(
            t2(&mut c, 0, gl::RGBA as i32, 4, 4, 0, gl::TEXTURE_2D),
            Err(GlError::InvalidEnum)
        );
        assert_eq!(
            t2(&mut c, 0, gl::DEPTH_COMPONENT as i32, 4, 4, 0, gl::RGBA),
            Err(GlError::InvalidOperation)
        );
        // Nothing was stored.
        let w = |c: &Context, level| {
            c.get_tex_level_parameter(gl::TEXTURE_2D, level, gl::TEXTURE_WIDTH)
                .unwrap()
                .to_ints()
        };
        assert_eq!(w(&c, 0), vec![0]);
        // Non-power-of-two sizes are fine.
        t2(&mut c, 0, gl::RGB as i32, 3, 2, 0, gl::RGBA).unwrap();
        assert_eq!(w(&c, 0), vec![3]);
        // Sub-images: inside the level only, and only of a level that exists.
        let sub = |c: &mut Context, level, x, y, w, h| {
            c.tex_sub_image(
                2,
                gl::TEXTURE_2D,
                level,
                [x, y, 0],
                [w, h, 1],
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                &img,
            )
        };
        assert_eq!(sub(&mut c, 0, 2, 0, 2, 1), Err(GlError::InvalidValue));
        assert_eq!(sub(&mut c, 1, 0, 0, 1, 1), Err(GlError::InvalidOperation));
        sub(&mut c, 0, 1, 1, 2, 1).unwrap();
        // Cube faces must be square.
        assert_eq!(
            c.tex_image(
                2,
                gl::TEXTURE_CUBE_MAP_POSITIVE_X,
                0,
                gl::RGB as i32,
                [4, 2, 1],
                0,
                gl::RGBA,
                gl::UNSIGNED_BYTE,
                Some(&img)
            ),
            Err(GlError::InvalidValue)
        );
        // A proxy too large is no error: its level stays empty.
        c.tex_image(
            2,
            gl::PROXY_TEXTURE_2D,
            0,
            gl::RGBA as i32,
            [1 << 20, 4, 1],
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            None,
        )
        .unwrap();
        assert_eq!(
            c.get_tex_level_parameter(gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH)
                .unwrap()
                .to_ints(),
            vec![0]
        );
        assert_eq!(
            c.compressed_tex_image(2, gl::TEXTURE_2D),
            Err(GlError::InvalidEnum)
        );
    }

    #[test]
    fn images_read_back_by_base_format() {
        let mut c = ctx();
        // One texel (R, G, B, A) = (10, 20, 30, 40) as LUMINANCE_ALPHA keeps R as L and A.
        c.tex_image(
            2,
            gl::TEXTURE_2D,
            0,
            gl::LUMINANCE_ALPHA as i32,
            [1, 1, 1],
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&[10, 20, 30, 40]),
        )
        .unwrap();
        let mut out = [0u8; 4];
        c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out)
            .unwrap();
        // glGetTexImage gives L as R, 0 for G and B (section 6.1.4).
        assert_eq!(out, [10, 0, 0, 40]);
        assert_eq!(
            c.get_tex_level_parameter(gl::TEXTURE_2D, 0, gl::TEXTURE_LUMINANCE_SIZE)
                .unwrap()
                .to_ints(),
            vec![8]
        );
        // GL_GENERATE_MIPMAP makes every level: a 4x2 image gets 2x1 and 1x1 levels,
        // each texel the rounded mean of the 2x2 (or 2x1) block below.
        c.tex_parameter(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, &[1.0])
            .unwrap();
        let img: Vec<u8> = [0u8, 10, 20, 30, 40, 50, 60, 70]
            .iter()
            .flat_map(|&v| [v, v, v, 255])
            .collect();
        c.tex_image(
            2,
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            [4, 2, 1],
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&img),
        )
        .unwrap();
        let mut l1 = [0u8; 8];
        c.get_tex_image(gl::TEXTURE_2D, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut l1)
            .unwrap();
        // (0 + 10 + 40 + 50 + 2) / 4 = 25, (20 + 30 + 60 + 70 + 2) / 4 = 45.
        assert_eq!(l1, [25, 25, 25, 255, 45, 45, 45, 255]);
        let mut l2 = [0u8; 4];
        c.get_tex_image(gl::TEXTURE_2D, 2, gl::RGBA, gl::UNSIGNED_BYTE, &mut l2)
            .unwrap();
        assert_eq!(l2, [35, 35, 35, 255]);
    }

    #[test]
    fn copies_from_the_framebuffer() {
        // An 8x8 framebuffer cleared to (51, 102, 153, 255) in its left half, 0 elsewhere.
        let mut c = ctx();
        c.clear_color(0.2, 0.4, 0.6, 1.0).unwrap();
        c.enable(gl::SCISSOR_TEST).unwrap();
        c.scissor(0, 0, 4, 8).unwrap();
        c.clear(gl::COLOR_BUFFER_BIT).unwrap();
        c.disable(gl::SCISSOR_TEST).unwrap();
        // A 4x1 copy from x = 2: two pixels of the clear color, two black; then a copy
        // from x = -1, whose first pixel is outside the framebuffer (undefined: zero here).
        c.copy_tex_image(2, gl::TEXTURE_2D, 0, gl::RGB, 2, 3, 4, 1, 0)
            .unwrap();
        let mut out = [0u8; 16];
        c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out)
            .unwrap();
        assert_eq!(
            out,
            [
                51, 102, 153, 255, 51, 102, 153, 255, 0, 0, 0, 255, 0, 0, 0, 255
            ]
        );
        c.copy_tex_sub_image(2, gl::TEXTURE_2D, 0, [1, 0, 0], -1, 0, 2, 1)
            .unwrap();
        c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut out)
            .unwrap();
        assert_eq!(out[4..12], [0, 0, 0, 255, 51, 102, 153, 255]);
        // Depth needs a depth internal format and a depth buffer; 1..4 are no copy formats.
        assert_eq!(
            c.copy_tex_image(2, gl::TEXTURE_2D, 0, 3, 0, 0, 2, 2, 0),
            Err(GlError::InvalidValue)
        );
    }
}
