//! Fog (GL 1.5 section 3.10) and the fog coordinate (GL 1.4).

use super::Context;
use crate::error::{GlError, GlResult};
use crate::gl_enums as gl;
use crate::state::fog::FogMode;

/// How many values `glFog*v` reads for `pname` (None: not a fog parameter).
pub fn fog_param_count(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::FOG_COLOR => 4,
        gl::FOG_MODE | gl::FOG_DENSITY | gl::FOG_START | gl::FOG_END | gl::FOG_INDEX => 1,
        gl::FOG_COORD_SRC => 1,
        _ => return None,
    })
}

impl Context {
    /// `glFog*`: `params` holds [`fog_param_count`] values (colors already mapped from
    /// integers by the caller). GL_INVALID_ENUM for an unknown parameter or mode,
    /// GL_INVALID_VALUE for a negative density; a failing call changes nothing.
    pub fn fog(&mut self, pname: u32, params: &[f32]) -> GlResult {
        self.outside_begin_end()?;
        let n = fog_param_count(pname).ok_or(GlError::InvalidEnum)?;
        if params.len() < n {
            return Err(GlError::InvalidValue);
        }
        let v = params[0];
        let f = &mut self.fog;
        match pname {
            gl::FOG_MODE => {
                f.mode = match v as u32 {
                    gl::LINEAR if v == gl::LINEAR as f32 => FogMode::Linear,
                    gl::EXP if v == gl::EXP as f32 => FogMode::Exp,
                    gl::EXP2 if v == gl::EXP2 as f32 => FogMode::Exp2,
                    _ => return Err(GlError::InvalidEnum),
                }
            }
            gl::FOG_DENSITY => {
                if !(v >= 0.0) {
                    return Err(GlError::InvalidValue);
                }
                f.density = v;
            }
            gl::FOG_START => f.start = v,
            gl::FOG_END => f.end = v,
            gl::FOG_INDEX => f.index = v,
            gl::FOG_COLOR => {
                f.color = std::array::from_fn(|i| {
                    let c = params[i];
                    if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) }
                })
            }
            gl::FOG_COORD_SRC => {
                f.from_coord = match v as u32 {
                    gl::FOG_COORD if v == gl::FOG_COORD as f32 => true,
                    gl::FRAGMENT_DEPTH if v == gl::FRAGMENT_DEPTH as f32 => false,
                    _ => return Err(GlError::InvalidEnum),
                }
            }
            _ => return Err(GlError::InvalidEnum),
        }
        self.dirty();
        Ok(())
    }

    /// `glFogCoord` (GL 1.4): the current fog coordinate (allowed between glBegin and glEnd).
    pub fn fog_coord(&mut self, c: f32) {
        self.current.fog_coord = c;
    }
}
