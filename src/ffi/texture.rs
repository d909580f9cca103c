//! Texturing entry points (GL 1.1 texture objects, 1.3 multitexture, 1.4 secondary
//! color; `glTexImage*` and friends are in `teximage.rs`): each converts its C arguments
//! and calls one [`crate::context::Context`] method, recording any error.

// Written uniformly over every C type, so some casts are from a type to itself.
#![allow(clippy::unnecessary_cast)]

use std::ffi::c_void;

use super::gl::{b2f, f2i_color, i2f, s2f, ub2f, ui2f, us2f, write_out};
use super::{
    call, cmd, cmd_client_data, cmd0, copy_params, entry, read_array, slice, slice_mut, with_ctx,
};
use crate::context::{GetValue, is_color_pname, tex_env_count, tex_gen_count, tex_parameter_count};

/// Integer texture parameters as floats: colors mapped to [0, 1], the rest converted.
fn int_params(pname: u32, v: &[i32]) -> Vec<f32> {
    if is_color_pname(pname) {
        v.iter().map(|&c| i2f(c)).collect()
    } else {
        v.iter().map(|&c| c as f32).collect()
    }
}

/// A queried value as glGet*iv returns texture state: colors on the integer range,
/// the rest rounded.
fn to_ints(pname: u32, v: &GetValue) -> Vec<i32> {
    if is_color_pname(pname) {
        v.to_doubles()
            .iter()
            .map(|&x| f2i_color(x as f32))
            .collect()
    } else {
        v.to_ints()
    }
}

fn to_floats(v: &GetValue) -> Vec<f32> {
    v.to_doubles().iter().map(|&d| d as f32).collect()
}

// The GL_ARB_multitexture names, which the system gl.h declares (so programs link to
// them), call their core functions.
entry! {
    fn glGenTextures(n: i32, textures: *mut u32) {
        with_ctx(|c| {
            let r = c.gen_textures(n);
            if let Some(names) = c.record(r) {
                write_out(textures, &names);
            }
        });
    }
    fn glDeleteTextures(n: i32, textures: *const u32) {
        if n < 0 {
            return call(|_| Err(crate::error::GlError::InvalidValue));
        }
        // SAFETY: GL requires textures to hold n names.
        let names = unsafe { slice(textures, n as usize) };
        call(|c| c.delete_textures(names));
    }
    fn glBindTexture(target: u32, texture: u32) {
        cmd(move |c| c.bind_texture(target, texture));
    }
    fn glIsTexture(texture: u32) -> u8 {
        with_ctx(|c| {
            let r = c.is_texture(texture);
            c.record(r).map_or(0, u8::from)
        })
    }
    fn glPrioritizeTextures(n: i32, textures: *const u32, priorities: *const f32) {
        if n < 0 {
            return cmd(|_| Err(crate::error::GlError::InvalidValue));
        }
        // SAFETY: GL requires both arrays to hold n values.
        let (names, p) = unsafe { (slice(textures, n as usize), slice(priorities, n as usize)) };
        let (names, p) = (names.to_vec(), p.to_vec());
        cmd(move |c| c.prioritize_textures(&names, &p));
    }
    fn glAreTexturesResident(n: i32, textures: *const u32, residences: *mut u8) -> u8 {
        if n < 0 {
            call(|_| Err(crate::error::GlError::InvalidValue));
            return 0;
        }
        // SAFETY: GL requires textures to hold n names; residences is not written when
        // every texture is resident (softgl's always are).
        let names = unsafe { slice(textures, n as usize) };
        let _ = residences;
        with_ctx(|c| {
            let r = c.are_textures_resident(names);
            c.record(r).map_or(0, u8::from)
        })
    }
    fn glTexParameterf(target: u32, pname: u32, param: f32) {
        if tex_parameter_count(pname) == Some(1) {
            cmd(move |c| c.tex_parameter(target, pname, &[param]));
        } else {
            cmd(|_| Err(crate::error::GlError::InvalidEnum));
        }
    }
    fn glTexParameteri(target: u32, pname: u32, param: i32) {
        if tex_parameter_count(pname) == Some(1) {
            cmd(move |c| c.tex_parameter(target, pname, &[param as f32]));
        } else {
            cmd(|_| Err(crate::error::GlError::InvalidEnum));
        }
    }
    fn glTexParameterfv(target: u32, pname: u32, params: *const f32) {
        let n = tex_parameter_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = unsafe { copy_params(params, n) };
        cmd(move |c| c.tex_parameter(target, pname, &p));
    }
    fn glTexParameteriv(target: u32, pname: u32, params: *const i32) {
        let n = tex_parameter_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = int_params(pname, unsafe { slice(params, n) });
        cmd(move |c| c.tex_parameter(target, pname, &p));
    }
    fn glGetTexParameterfv(target: u32, pname: u32, params: *mut f32) {
        with_ctx(|c| {
            let r = c.get_tex_parameter(target, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &to_floats(&v));
            }
        });
    }
    fn glGetTexParameteriv(target: u32, pname: u32, params: *mut i32) {
        with_ctx(|c| {
            let r = c.get_tex_parameter(target, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &to_ints(pname, &v));
            }
        });
    }
    fn glTexEnvf(target: u32, pname: u32, param: f32) {
        if tex_env_count(pname) == Some(1) {
            cmd(move |c| c.tex_env_param(target, pname, &[param]));
        } else {
            cmd(|_| Err(crate::error::GlError::InvalidEnum));
        }
    }
    fn glTexEnvi(target: u32, pname: u32, param: i32) {
        if tex_env_count(pname) == Some(1) {
            cmd(move |c| c.tex_env_param(target, pname, &[param as f32]));
        } else {
            cmd(|_| Err(crate::error::GlError::InvalidEnum));
        }
    }
    fn glTexEnvfv(target: u32, pname: u32, params: *const f32) {
        let n = tex_env_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = unsafe { copy_params(params, n) };
        cmd(move |c| c.tex_env_param(target, pname, &p));
    }
    fn glTexEnviv(target: u32, pname: u32, params: *const i32) {
        let n = tex_env_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = int_params(pname, unsafe { slice(params, n) });
        cmd(move |c| c.tex_env_param(target, pname, &p));
    }
    fn glGetTexEnvfv(target: u32, pname: u32, params: *mut f32) {
        with_ctx(|c| {
            let r = c.get_tex_env(target, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &to_floats(&v));
            }
        });
    }
    fn glGetTexEnviv(target: u32, pname: u32, params: *mut i32) {
        with_ctx(|c| {
            let r = c.get_tex_env(target, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &to_ints(pname, &v));
            }
        });
    }
    fn glTexGeni(coord: u32, pname: u32, param: i32) {
        if tex_gen_count(pname) == Some(1) {
            cmd(move |c| c.tex_gen(coord, pname, &[param as f64]));
        } else {
            cmd(|_| Err(crate::error::GlError::InvalidEnum));
        }
    }
    fn glTexGenf(coord: u32, pname: u32, param: f32) {
        if tex_gen_count(pname) == Some(1) {
            cmd(move |c| c.tex_gen(coord, pname, &[param as f64]));
        } else {
            cmd(|_| Err(crate::error::GlError::InvalidEnum));
        }
    }
    fn glTexGend(coord: u32, pname: u32, param: f64) {
        if tex_gen_count(pname) == Some(1) {
            cmd(move |c| c.tex_gen(coord, pname, &[param]));
        } else {
            cmd(|_| Err(crate::error::GlError::InvalidEnum));
        }
    }
    fn glTexGeniv(coord: u32, pname: u32, params: *const i32) {
        let n = tex_gen_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p: Vec<f64> = unsafe { slice(params, n) }.iter().map(|&v| v as f64).collect();
        cmd(move |c| c.tex_gen(coord, pname, &p));
    }
    fn glTexGenfv(coord: u32, pname: u32, params: *const f32) {
        let n = tex_gen_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p: Vec<f64> = unsafe { slice(params, n) }.iter().map(|&v| v as f64).collect();
        cmd(move |c| c.tex_gen(coord, pname, &p));
    }
    fn glTexGendv(coord: u32, pname: u32, params: *const f64) {
        let n = tex_gen_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = unsafe { copy_params(params, n) };
        cmd(move |c| c.tex_gen(coord, pname, &p));
    }
    fn glGetTexGeniv(coord: u32, pname: u32, params: *mut i32) {
        with_ctx(|c| {
            let r = c.get_tex_gen(coord, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v.to_ints());
            }
        });
    }
    fn glGetTexGenfv(coord: u32, pname: u32, params: *mut f32) {
        with_ctx(|c| {
            let r = c.get_tex_gen(coord, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &to_floats(&v));
            }
        });
    }
    fn glGetTexGendv(coord: u32, pname: u32, params: *mut f64) {
        with_ctx(|c| {
            let r = c.get_tex_gen(coord, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v.to_doubles());
            }
        });
    }
    fn glActiveTexture(texture: u32) {
        cmd(move |c| c.active_texture(texture));
    }
    fn glActiveTextureARB(texture: u32) {
        glActiveTexture(texture);
    }
    fn glClientActiveTexture(texture: u32) {
        call(|c| c.client_active_texture(texture));
    }
    fn glClientActiveTextureARB(texture: u32) {
        glClientActiveTexture(texture);
    }
    fn glMultiTexCoord1s(target: u32, s: i16) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, 0.0, 0.0, 1.0));
    }
    fn glMultiTexCoord1sv(target: u32, v: *const i16) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<i16, 1>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord1i(target: u32, s: i32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, 0.0, 0.0, 1.0));
    }
    fn glMultiTexCoord1iv(target: u32, v: *const i32) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<i32, 1>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord1f(target: u32, s: f32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, 0.0, 0.0, 1.0));
    }
    fn glMultiTexCoord1fv(target: u32, v: *const f32) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<f32, 1>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord1d(target: u32, s: f64) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, 0.0, 0.0, 1.0));
    }
    fn glMultiTexCoord1dv(target: u32, v: *const f64) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<f64, 1>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord2s(target: u32, s: i16, t: i16) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, 0.0, 1.0));
    }
    fn glMultiTexCoord2sv(target: u32, v: *const i16) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i16, 2>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord2i(target: u32, s: i32, t: i32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, 0.0, 1.0));
    }
    fn glMultiTexCoord2iv(target: u32, v: *const i32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i32, 2>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord2f(target: u32, s: f32, t: f32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, 0.0, 1.0));
    }
    fn glMultiTexCoord2fv(target: u32, v: *const f32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f32, 2>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord2d(target: u32, s: f64, t: f64) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, 0.0, 1.0));
    }
    fn glMultiTexCoord2dv(target: u32, v: *const f64) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f64, 2>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glMultiTexCoord3s(target: u32, s: i16, t: i16, r: i16) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, 1.0));
    }
    fn glMultiTexCoord3sv(target: u32, v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glMultiTexCoord3i(target: u32, s: i32, t: i32, r: i32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, 1.0));
    }
    fn glMultiTexCoord3iv(target: u32, v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glMultiTexCoord3f(target: u32, s: f32, t: f32, r: f32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, 1.0));
    }
    fn glMultiTexCoord3fv(target: u32, v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glMultiTexCoord3d(target: u32, s: f64, t: f64, r: f64) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, 1.0));
    }
    fn glMultiTexCoord3dv(target: u32, v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glMultiTexCoord4s(target: u32, s: i16, t: i16, r: i16, q: i16) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, q as f32));
    }
    fn glMultiTexCoord4sv(target: u32, v: *const i16) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i16, 4>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glMultiTexCoord4i(target: u32, s: i32, t: i32, r: i32, q: i32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, q as f32));
    }
    fn glMultiTexCoord4iv(target: u32, v: *const i32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i32, 4>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glMultiTexCoord4f(target: u32, s: f32, t: f32, r: f32, q: f32) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, q as f32));
    }
    fn glMultiTexCoord4fv(target: u32, v: *const f32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f32, 4>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glMultiTexCoord4d(target: u32, s: f64, t: f64, r: f64, q: f64) {
        cmd(move |c| c.multi_tex_coord4f(target, s as f32, t as f32, r as f32, q as f32));
    }
    fn glMultiTexCoord4dv(target: u32, v: *const f64) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f64, 4>(v) } {
            cmd(move |c| c.multi_tex_coord4f(target, v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glMultiTexCoord1sARB(target: u32, s: i16) {
        glMultiTexCoord1s(target, s);
    }
    fn glMultiTexCoord1svARB(target: u32, v: *const i16) {
        glMultiTexCoord1sv(target, v);
    }
    fn glMultiTexCoord1iARB(target: u32, s: i32) {
        glMultiTexCoord1i(target, s);
    }
    fn glMultiTexCoord1ivARB(target: u32, v: *const i32) {
        glMultiTexCoord1iv(target, v);
    }
    fn glMultiTexCoord1fARB(target: u32, s: f32) {
        glMultiTexCoord1f(target, s);
    }
    fn glMultiTexCoord1fvARB(target: u32, v: *const f32) {
        glMultiTexCoord1fv(target, v);
    }
    fn glMultiTexCoord1dARB(target: u32, s: f64) {
        glMultiTexCoord1d(target, s);
    }
    fn glMultiTexCoord1dvARB(target: u32, v: *const f64) {
        glMultiTexCoord1dv(target, v);
    }
    fn glMultiTexCoord2sARB(target: u32, s: i16, t: i16) {
        glMultiTexCoord2s(target, s, t);
    }
    fn glMultiTexCoord2svARB(target: u32, v: *const i16) {
        glMultiTexCoord2sv(target, v);
    }
    fn glMultiTexCoord2iARB(target: u32, s: i32, t: i32) {
        glMultiTexCoord2i(target, s, t);
    }
    fn glMultiTexCoord2ivARB(target: u32, v: *const i32) {
        glMultiTexCoord2iv(target, v);
    }
    fn glMultiTexCoord2fARB(target: u32, s: f32, t: f32) {
        glMultiTexCoord2f(target, s, t);
    }
    fn glMultiTexCoord2fvARB(target: u32, v: *const f32) {
        glMultiTexCoord2fv(target, v);
    }
    fn glMultiTexCoord2dARB(target: u32, s: f64, t: f64) {
        glMultiTexCoord2d(target, s, t);
    }
    fn glMultiTexCoord2dvARB(target: u32, v: *const f64) {
        glMultiTexCoord2dv(target, v);
    }
    fn glMultiTexCoord3sARB(target: u32, s: i16, t: i16, r: i16) {
        glMultiTexCoord3s(target, s, t, r);
    }
    fn glMultiTexCoord3svARB(target: u32, v: *const i16) {
        glMultiTexCoord3sv(target, v);
    }
    fn glMultiTexCoord3iARB(target: u32, s: i32, t: i32, r: i32) {
        glMultiTexCoord3i(target, s, t, r);
    }
    fn glMultiTexCoord3ivARB(target: u32, v: *const i32) {
        glMultiTexCoord3iv(target, v);
    }
    fn glMultiTexCoord3fARB(target: u32, s: f32, t: f32, r: f32) {
        glMultiTexCoord3f(target, s, t, r);
    }
    fn glMultiTexCoord3fvARB(target: u32, v: *const f32) {
        glMultiTexCoord3fv(target, v);
    }
    fn glMultiTexCoord3dARB(target: u32, s: f64, t: f64, r: f64) {
        glMultiTexCoord3d(target, s, t, r);
    }
    fn glMultiTexCoord3dvARB(target: u32, v: *const f64) {
        glMultiTexCoord3dv(target, v);
    }
    fn glMultiTexCoord4sARB(target: u32, s: i16, t: i16, r: i16, q: i16) {
        glMultiTexCoord4s(target, s, t, r, q);
    }
    fn glMultiTexCoord4svARB(target: u32, v: *const i16) {
        glMultiTexCoord4sv(target, v);
    }
    fn glMultiTexCoord4iARB(target: u32, s: i32, t: i32, r: i32, q: i32) {
        glMultiTexCoord4i(target, s, t, r, q);
    }
    fn glMultiTexCoord4ivARB(target: u32, v: *const i32) {
        glMultiTexCoord4iv(target, v);
    }
    fn glMultiTexCoord4fARB(target: u32, s: f32, t: f32, r: f32, q: f32) {
        glMultiTexCoord4f(target, s, t, r, q);
    }
    fn glMultiTexCoord4fvARB(target: u32, v: *const f32) {
        glMultiTexCoord4fv(target, v);
    }
    fn glMultiTexCoord4dARB(target: u32, s: f64, t: f64, r: f64, q: f64) {
        glMultiTexCoord4d(target, s, t, r, q);
    }
    fn glMultiTexCoord4dvARB(target: u32, v: *const f64) {
        glMultiTexCoord4dv(target, v);
    }
    fn glSecondaryColor3b(r: i8, g: i8, b: i8) {
        cmd0(move |c| c.secondary_color3f(b2f(r), b2f(g), b2f(b)));
    }
    fn glSecondaryColor3bv(v: *const i8) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i8, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(b2f(v[0]), b2f(v[1]), b2f(v[2])));
        }
    }
    fn glSecondaryColor3s(r: i16, g: i16, b: i16) {
        cmd0(move |c| c.secondary_color3f(s2f(r), s2f(g), s2f(b)));
    }
    fn glSecondaryColor3sv(v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(s2f(v[0]), s2f(v[1]), s2f(v[2])));
        }
    }
    fn glSecondaryColor3i(r: i32, g: i32, b: i32) {
        cmd0(move |c| c.secondary_color3f(i2f(r), i2f(g), i2f(b)));
    }
    fn glSecondaryColor3iv(v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(i2f(v[0]), i2f(v[1]), i2f(v[2])));
        }
    }
    fn glSecondaryColor3f(r: f32, g: f32, b: f32) {
        cmd0(move |c| c.secondary_color3f(r, g, b));
    }
    fn glSecondaryColor3fv(v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(v[0], v[1], v[2]));
        }
    }
    fn glSecondaryColor3d(r: f64, g: f64, b: f64) {
        cmd0(move |c| c.secondary_color3f(r as f32, g as f32, b as f32));
    }
    fn glSecondaryColor3dv(v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(v[0] as f32, v[1] as f32, v[2] as f32));
        }
    }
    fn glSecondaryColor3ub(r: u8, g: u8, b: u8) {
        cmd0(move |c| c.secondary_color3f(ub2f(r), ub2f(g), ub2f(b)));
    }
    fn glSecondaryColor3ubv(v: *const u8) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<u8, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(ub2f(v[0]), ub2f(v[1]), ub2f(v[2])));
        }
    }
    fn glSecondaryColor3us(r: u16, g: u16, b: u16) {
        cmd0(move |c| c.secondary_color3f(us2f(r), us2f(g), us2f(b)));
    }
    fn glSecondaryColor3usv(v: *const u16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<u16, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(us2f(v[0]), us2f(v[1]), us2f(v[2])));
        }
    }
    fn glSecondaryColor3ui(r: u32, g: u32, b: u32) {
        cmd0(move |c| c.secondary_color3f(ui2f(r), ui2f(g), ui2f(b)));
    }
    fn glSecondaryColor3uiv(v: *const u32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<u32, 3>(v) } {
            cmd0(move |c| c.secondary_color3f(ui2f(v[0]), ui2f(v[1]), ui2f(v[2])));
        }
    }
    fn glTexImage1D(
        target: u32,
        level: i32,
        internalformat: i32,
        width: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: *const c_void,
    ) {
        tex_image(1, target, level, internalformat, [width, 1, 1], border, format, ty, pixels);
    }
    fn glTexImage2D(
        target: u32,
        level: i32,
        internalformat: i32,
        width: i32,
        height: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: *const c_void,
    ) {
        let size = [width, height, 1];
        tex_image(2, target, level, internalformat, size, border, format, ty, pixels);
    }
    fn glTexImage3D(
        target: u32,
        level: i32,
        internalformat: i32,
        width: i32,
        height: i32,
        depth: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: *const c_void,
    ) {
        let size = [width, height, depth];
        tex_image(3, target, level, internalformat, size, border, format, ty, pixels);
    }
    fn glTexSubImage1D(
        target: u32,
        level: i32,
        xoffset: i32,
        width: i32,
        format: u32,
        ty: u32,
        pixels: *const c_void,
    ) {
        tex_sub_image(1, target, level, [xoffset, 0, 0], [width, 1, 1], format, ty, pixels);
    }
    fn glTexSubImage2D(
        target: u32,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
        pixels: *const c_void,
    ) {
        let (offset, size) = ([xoffset, yoffset, 0], [width, height, 1]);
        tex_sub_image(2, target, level, offset, size, format, ty, pixels);
    }
    fn glTexSubImage3D(
        target: u32,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        zoffset: i32,
        width: i32,
        height: i32,
        depth: i32,
        format: u32,
        ty: u32,
        pixels: *const c_void,
    ) {
        let (offset, size) = ([xoffset, yoffset, zoffset], [width, height, depth]);
        tex_sub_image(3, target, level, offset, size, format, ty, pixels);
    }
    fn glCopyTexImage1D(
        target: u32,
        level: i32,
        internalformat: u32,
        x: i32,
        y: i32,
        width: i32,
        border: i32,
    ) {
        cmd(move |c| c.copy_tex_image(1, target, level, internalformat, x, y, width, 1, border));
    }
    fn glCopyTexImage2D(
        target: u32,
        level: i32,
        internalformat: u32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        border: i32,
    ) {
        cmd(move |c| c.copy_tex_image(2, target, level, internalformat, x, y, width, height, border));
    }
    fn glCopyTexSubImage1D(target: u32, level: i32, xoffset: i32, x: i32, y: i32, width: i32) {
        cmd(move |c| c.copy_tex_sub_image(1, target, level, [xoffset, 0, 0], x, y, width, 1));
    }
    fn glCopyTexSubImage2D(
        target: u32,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        let offset = [xoffset, yoffset, 0];
        cmd(move |c| c.copy_tex_sub_image(2, target, level, offset, x, y, width, height));
    }
    fn glCopyTexSubImage3D(
        target: u32,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        zoffset: i32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) {
        let offset = [xoffset, yoffset, zoffset];
        cmd(move |c| c.copy_tex_sub_image(3, target, level, offset, x, y, width, height));
    }
    fn glGetTexImage(target: u32, level: i32, format: u32, ty: u32, pixels: *mut c_void) {
        with_ctx(|c| {
            let n = c.tex_image_size(target, level, format, ty);
            // SAFETY: GL requires pixels to have room for the image glGetTexImage returns
            // under the pack modes (n bytes, computed the same way).
            let out = unsafe { slice_mut(pixels.cast::<u8>(), n) };
            let r = match out {
                Some(out) => c.get_tex_image(target, level, format, ty, out),
                None if n == 0 => c.get_tex_image(target, level, format, ty, &mut []),
                None => Ok(()),
            };
            c.record(r);
        });
    }
    fn glGetTexLevelParameterfv(target: u32, level: i32, pname: u32, params: *mut f32) {
        with_ctx(|c| {
            let r = c.get_tex_level_parameter(target, level, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &to_floats(&v));
            }
        });
    }
    fn glGetTexLevelParameteriv(target: u32, level: i32, pname: u32, params: *mut i32) {
        with_ctx(|c| {
            let r = c.get_tex_level_parameter(target, level, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v.to_ints());
            }
        });
    }
    fn glCompressedTexImage1D(
        target: u32,
        level: i32,
        internalformat: u32,
        width: i32,
        border: i32,
        image_size: i32,
        data: *const c_void,
    ) {
        let _ = (level, internalformat, width, border, image_size, data);
        cmd(move |c| c.compressed_tex_image(1, target));
    }
    fn glCompressedTexImage2D(
        target: u32,
        level: i32,
        internalformat: u32,
        width: i32,
        height: i32,
        border: i32,
        image_size: i32,
        data: *const c_void,
    ) {
        let _ = (level, internalformat, width, height, border, image_size, data);
        cmd(move |c| c.compressed_tex_image(2, target));
    }
    fn glCompressedTexImage3D(
        target: u32,
        level: i32,
        internalformat: u32,
        width: i32,
        height: i32,
        depth: i32,
        border: i32,
        image_size: i32,
        data: *const c_void,
    ) {
        let _ = (level, internalformat, width, height, depth, border, image_size, data);
        cmd(move |c| c.compressed_tex_image(3, target));
    }
    fn glCompressedTexSubImage1D(
        target: u32,
        level: i32,
        xoffset: i32,
        width: i32,
        format: u32,
        image_size: i32,
        data: *const c_void,
    ) {
        let _ = (level, xoffset, width, format, image_size, data);
        cmd(move |c| c.compressed_tex_sub_image(1, target));
    }
    fn glCompressedTexSubImage2D(
        target: u32,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: u32,
        image_size: i32,
        data: *const c_void,
    ) {
        let _ = (level, xoffset, yoffset, width, height, format, image_size, data);
        cmd(move |c| c.compressed_tex_sub_image(2, target));
    }
    fn glCompressedTexSubImage3D(
        target: u32,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        zoffset: i32,
        width: i32,
        height: i32,
        depth: i32,
        format: u32,
        image_size: i32,
        data: *const c_void,
    ) {
        let _ = (level, xoffset, yoffset, zoffset, width, height, depth, format, image_size, data);
        cmd(move |c| c.compressed_tex_sub_image(3, target));
    }
    fn glGetCompressedTexImage(target: u32, level: i32, img: *mut c_void) {
        let _ = (level, img);
        call(|c| c.get_compressed_tex_image(target));
    }
}

/// Makes the source slice of a glTexImage call (None for a null pointer) and calls it
/// (compiled into a display list with a copy of the image, except for proxy targets,
/// which execute at once).
#[allow(clippy::too_many_arguments)]
fn tex_image(
    dims: u8,
    target: u32,
    level: i32,
    internal: i32,
    size: [i32; 3],
    border: i32,
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    use crate::gl_enums as gl;
    if matches!(
        target,
        gl::PROXY_TEXTURE_1D
            | gl::PROXY_TEXTURE_2D
            | gl::PROXY_TEXTURE_3D
            | gl::PROXY_TEXTURE_CUBE_MAP
    ) {
        return call(|c| {
            c.tex_image(
                dims, target, level, internal, size, border, format, ty, None,
            )
        });
    }
    let extent = move |c: &crate::context::Context| {
        if pixels.is_null() {
            Ok(0)
        } else {
            c.unpack_size(dims, size, format, ty)
        }
    };
    // SAFETY: GL requires pixels to hold the image the unpack modes describe, the bytes
    // `extent` computes by the same rules.
    unsafe {
        cmd_client_data(pixels.cast::<u8>(), extent, move |c, data| {
            c.tex_image(
                dims, target, level, internal, size, border, format, ty, data,
            )
        })
    }
}

/// Makes the source slice of a glTexSubImage call and calls it (a null pointer is
/// GL_INVALID_VALUE: the spec leaves it undefined).
#[allow(clippy::too_many_arguments)]
fn tex_sub_image(
    dims: u8,
    target: u32,
    level: i32,
    offset: [i32; 3],
    size: [i32; 3],
    format: u32,
    ty: u32,
    pixels: *const c_void,
) {
    let extent = move |c: &crate::context::Context| c.unpack_size(dims, size, format, ty);
    // SAFETY: GL requires pixels to hold the image the unpack modes describe, the bytes
    // `extent` computes by the same rules.
    unsafe {
        cmd_client_data(pixels.cast::<u8>(), extent, move |c, data| match data {
            None if !matches!(c.unpack_size(dims, size, format, ty), Ok(0)) => {
                Err(crate::error::GlError::InvalidValue)
            }
            data => c.tex_sub_image(
                dims,
                target,
                level,
                offset,
                size,
                format,
                ty,
                data.unwrap_or(&[]),
            ),
        })
    }
}
