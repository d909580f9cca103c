//! GL entry points: each converts its C arguments and calls one [`Context`] method on the
//! current context, recording any error in GL's sticky flag.
//!
//! Integer color and normal components convert to float as the GL 1.5 spec's table 2.9
//! says: unsigned values map [0, max] to [0, 1], signed ones (2c + 1) / (2^b - 1).

// The attribute entry points are written uniformly over every C type, so some casts are
// from a type to itself.
#![allow(clippy::unnecessary_cast)]

use std::ffi::c_void;

use super::{
    call, cmd, cmd_client_data, cmd0, copy_params, entry, read_array, slice, slice_mut, with_ctx,
};
use crate::context::Context;
use crate::context::{
    fog_param_count, light_model_param_count, light_param_count, material_param_count,
};
use crate::gl_enums as gl;
use crate::glut::FrameEnd;

pub(super) fn b2f(c: i8) -> f32 {
    (2.0 * c as f32 + 1.0) / 255.0
}
pub(super) fn s2f(c: i16) -> f32 {
    (2.0 * c as f32 + 1.0) / 65535.0
}
pub(super) fn i2f(c: i32) -> f32 {
    ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32
}
pub(super) fn ub2f(c: u8) -> f32 {
    c as f32 / 255.0
}
pub(super) fn us2f(c: u16) -> f32 {
    c as f32 / 65535.0
}
pub(super) fn ui2f(c: u32) -> f32 {
    (c as f64 / 4294967295.0) as f32
}
fn f2f(c: f32) -> f32 {
    c
}
fn d2f(c: f64) -> f32 {
    c as f32
}

/// Float to the signed integer range, for colors queried as integers (table 4.7).
pub(super) fn f2i_color(c: f32) -> i32 {
    (c.clamp(-1.0, 1.0) as f64 * 2147483647.0) as i32
}

/// Whether an integer light, material or fog parameter is a color (mapped, not converted).
fn is_color_param(pname: u32) -> bool {
    matches!(
        pname,
        gl::AMBIENT
            | gl::DIFFUSE
            | gl::SPECULAR
            | gl::EMISSION
            | gl::AMBIENT_AND_DIFFUSE
            | gl::LIGHT_MODEL_AMBIENT
            | gl::FOG_COLOR
    )
}

fn int_params(pname: u32, v: &[i32]) -> Vec<f32> {
    if is_color_param(pname) {
        v.iter().map(|&c| i2f(c)).collect()
    } else {
        v.iter().map(|&c| c as f32).collect()
    }
}

/// Light and material values for glGet*iv: colors map onto the integer range, the rest round.
fn params_to_ints(pname: u32, v: &[f32]) -> Vec<i32> {
    v.iter()
        .map(|&x| {
            if is_color_param(pname) {
                f2i_color(x)
            } else {
                x.round() as i32
            }
        })
        .collect()
}

/// Copies query results to a C array of `T`.
pub(super) fn write_out<T: Copy>(dst: *mut T, values: &[T]) {
    // SAFETY: GL requires dst to have room for every value the query returns.
    if let Some(out) = unsafe { slice_mut(dst, values.len()) } {
        out.copy_from_slice(values);
    }
}

entry! {
    /// `glBegin`
    fn glBegin(mode: u32) {
        cmd(move |c| c.begin(mode));
    }
    /// `glEnd`
    fn glEnd() {
        cmd(move |c| c.end());
    }
    fn glVertex2d(x: f64, y: f64) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, 0.0, 1.0));
    }
    fn glVertex2dv(v: *const f64) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f64, 2>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glVertex2f(x: f32, y: f32) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, 0.0, 1.0));
    }
    fn glVertex2fv(v: *const f32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f32, 2>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glVertex2i(x: i32, y: i32) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, 0.0, 1.0));
    }
    fn glVertex2iv(v: *const i32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i32, 2>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glVertex2s(x: i16, y: i16) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, 0.0, 1.0));
    }
    fn glVertex2sv(v: *const i16) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i16, 2>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glVertex3d(x: f64, y: f64, z: f64) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, 1.0));
    }
    fn glVertex3dv(v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glVertex3f(x: f32, y: f32, z: f32) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, 1.0));
    }
    fn glVertex3fv(v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glVertex3i(x: i32, y: i32, z: i32) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, 1.0));
    }
    fn glVertex3iv(v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glVertex3s(x: i16, y: i16, z: i16) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, 1.0));
    }
    fn glVertex3sv(v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glVertex4d(x: f64, y: f64, z: f64, w: f64) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, w as f32));
    }
    fn glVertex4dv(v: *const f64) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f64, 4>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glVertex4f(x: f32, y: f32, z: f32, w: f32) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, w as f32));
    }
    fn glVertex4fv(v: *const f32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f32, 4>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glVertex4i(x: i32, y: i32, z: i32, w: i32) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, w as f32));
    }
    fn glVertex4iv(v: *const i32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i32, 4>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glVertex4s(x: i16, y: i16, z: i16, w: i16) {
        cmd0(move |c| c.vertex4f(x as f32, y as f32, z as f32, w as f32));
    }
    fn glVertex4sv(v: *const i16) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i16, 4>(v) } {
            cmd0(move |c| c.vertex4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glColor3b(r: i8, g: i8, b: i8) {
        cmd0(move |c| c.color4f(b2f(r), b2f(g), b2f(b), 1.0));
    }
    fn glColor3bv(v: *const i8) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i8, 3>(v) } {
            cmd0(move |c| c.color4f(b2f(v[0]), b2f(v[1]), b2f(v[2]), 1.0));
        }
    }
    fn glColor3d(r: f64, g: f64, b: f64) {
        cmd0(move |c| c.color4f(d2f(r), d2f(g), d2f(b), 1.0));
    }
    fn glColor3dv(v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd0(move |c| c.color4f(d2f(v[0]), d2f(v[1]), d2f(v[2]), 1.0));
        }
    }
    fn glColor3f(r: f32, g: f32, b: f32) {
        cmd0(move |c| c.color4f(f2f(r), f2f(g), f2f(b), 1.0));
    }
    fn glColor3fv(v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd0(move |c| c.color4f(f2f(v[0]), f2f(v[1]), f2f(v[2]), 1.0));
        }
    }
    fn glColor3i(r: i32, g: i32, b: i32) {
        cmd0(move |c| c.color4f(i2f(r), i2f(g), i2f(b), 1.0));
    }
    fn glColor3iv(v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd0(move |c| c.color4f(i2f(v[0]), i2f(v[1]), i2f(v[2]), 1.0));
        }
    }
    fn glColor3s(r: i16, g: i16, b: i16) {
        cmd0(move |c| c.color4f(s2f(r), s2f(g), s2f(b), 1.0));
    }
    fn glColor3sv(v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd0(move |c| c.color4f(s2f(v[0]), s2f(v[1]), s2f(v[2]), 1.0));
        }
    }
    fn glColor3ub(r: u8, g: u8, b: u8) {
        cmd0(move |c| c.color4f(ub2f(r), ub2f(g), ub2f(b), 1.0));
    }
    fn glColor3ubv(v: *const u8) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<u8, 3>(v) } {
            cmd0(move |c| c.color4f(ub2f(v[0]), ub2f(v[1]), ub2f(v[2]), 1.0));
        }
    }
    fn glColor3ui(r: u32, g: u32, b: u32) {
        cmd0(move |c| c.color4f(ui2f(r), ui2f(g), ui2f(b), 1.0));
    }
    fn glColor3uiv(v: *const u32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<u32, 3>(v) } {
            cmd0(move |c| c.color4f(ui2f(v[0]), ui2f(v[1]), ui2f(v[2]), 1.0));
        }
    }
    fn glColor3us(r: u16, g: u16, b: u16) {
        cmd0(move |c| c.color4f(us2f(r), us2f(g), us2f(b), 1.0));
    }
    fn glColor3usv(v: *const u16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<u16, 3>(v) } {
            cmd0(move |c| c.color4f(us2f(v[0]), us2f(v[1]), us2f(v[2]), 1.0));
        }
    }
    fn glColor4b(r: i8, g: i8, b: i8, a: i8) {
        cmd0(move |c| c.color4f(b2f(r), b2f(g), b2f(b), b2f(a)));
    }
    fn glColor4bv(v: *const i8) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i8, 4>(v) } {
            cmd0(move |c| c.color4f(b2f(v[0]), b2f(v[1]), b2f(v[2]), b2f(v[3])));
        }
    }
    fn glColor4d(r: f64, g: f64, b: f64, a: f64) {
        cmd0(move |c| c.color4f(d2f(r), d2f(g), d2f(b), d2f(a)));
    }
    fn glColor4dv(v: *const f64) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f64, 4>(v) } {
            cmd0(move |c| c.color4f(d2f(v[0]), d2f(v[1]), d2f(v[2]), d2f(v[3])));
        }
    }
    fn glColor4f(r: f32, g: f32, b: f32, a: f32) {
        cmd0(move |c| c.color4f(f2f(r), f2f(g), f2f(b), f2f(a)));
    }
    fn glColor4fv(v: *const f32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f32, 4>(v) } {
            cmd0(move |c| c.color4f(f2f(v[0]), f2f(v[1]), f2f(v[2]), f2f(v[3])));
        }
    }
    fn glColor4i(r: i32, g: i32, b: i32, a: i32) {
        cmd0(move |c| c.color4f(i2f(r), i2f(g), i2f(b), i2f(a)));
    }
    fn glColor4iv(v: *const i32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i32, 4>(v) } {
            cmd0(move |c| c.color4f(i2f(v[0]), i2f(v[1]), i2f(v[2]), i2f(v[3])));
        }
    }
    fn glColor4s(r: i16, g: i16, b: i16, a: i16) {
        cmd0(move |c| c.color4f(s2f(r), s2f(g), s2f(b), s2f(a)));
    }
    fn glColor4sv(v: *const i16) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i16, 4>(v) } {
            cmd0(move |c| c.color4f(s2f(v[0]), s2f(v[1]), s2f(v[2]), s2f(v[3])));
        }
    }
    fn glColor4ub(r: u8, g: u8, b: u8, a: u8) {
        cmd0(move |c| c.color4f(ub2f(r), ub2f(g), ub2f(b), ub2f(a)));
    }
    fn glColor4ubv(v: *const u8) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<u8, 4>(v) } {
            cmd0(move |c| c.color4f(ub2f(v[0]), ub2f(v[1]), ub2f(v[2]), ub2f(v[3])));
        }
    }
    fn glColor4ui(r: u32, g: u32, b: u32, a: u32) {
        cmd0(move |c| c.color4f(ui2f(r), ui2f(g), ui2f(b), ui2f(a)));
    }
    fn glColor4uiv(v: *const u32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<u32, 4>(v) } {
            cmd0(move |c| c.color4f(ui2f(v[0]), ui2f(v[1]), ui2f(v[2]), ui2f(v[3])));
        }
    }
    fn glColor4us(r: u16, g: u16, b: u16, a: u16) {
        cmd0(move |c| c.color4f(us2f(r), us2f(g), us2f(b), us2f(a)));
    }
    fn glColor4usv(v: *const u16) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<u16, 4>(v) } {
            cmd0(move |c| c.color4f(us2f(v[0]), us2f(v[1]), us2f(v[2]), us2f(v[3])));
        }
    }
    fn glNormal3b(nx: i8, ny: i8, nz: i8) {
        cmd0(move |c| c.normal3f(b2f(nx), b2f(ny), b2f(nz)));
    }
    fn glNormal3bv(v: *const i8) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i8, 3>(v) } {
            cmd0(move |c| c.normal3f(b2f(v[0]), b2f(v[1]), b2f(v[2])));
        }
    }
    fn glNormal3d(nx: f64, ny: f64, nz: f64) {
        cmd0(move |c| c.normal3f(d2f(nx), d2f(ny), d2f(nz)));
    }
    fn glNormal3dv(v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd0(move |c| c.normal3f(d2f(v[0]), d2f(v[1]), d2f(v[2])));
        }
    }
    fn glNormal3f(nx: f32, ny: f32, nz: f32) {
        cmd0(move |c| c.normal3f(f2f(nx), f2f(ny), f2f(nz)));
    }
    fn glNormal3fv(v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd0(move |c| c.normal3f(f2f(v[0]), f2f(v[1]), f2f(v[2])));
        }
    }
    fn glNormal3i(nx: i32, ny: i32, nz: i32) {
        cmd0(move |c| c.normal3f(i2f(nx), i2f(ny), i2f(nz)));
    }
    fn glNormal3iv(v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd0(move |c| c.normal3f(i2f(v[0]), i2f(v[1]), i2f(v[2])));
        }
    }
    fn glNormal3s(nx: i16, ny: i16, nz: i16) {
        cmd0(move |c| c.normal3f(s2f(nx), s2f(ny), s2f(nz)));
    }
    fn glNormal3sv(v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd0(move |c| c.normal3f(s2f(v[0]), s2f(v[1]), s2f(v[2])));
        }
    }
    fn glTexCoord1d(s: f64) {
        cmd0(move |c| c.tex_coord4f(s as f32, 0.0, 0.0, 1.0));
    }
    fn glTexCoord1dv(v: *const f64) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<f64, 1>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glTexCoord1f(s: f32) {
        cmd0(move |c| c.tex_coord4f(s as f32, 0.0, 0.0, 1.0));
    }
    fn glTexCoord1fv(v: *const f32) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<f32, 1>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glTexCoord1i(s: i32) {
        cmd0(move |c| c.tex_coord4f(s as f32, 0.0, 0.0, 1.0));
    }
    fn glTexCoord1iv(v: *const i32) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<i32, 1>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glTexCoord1s(s: i16) {
        cmd0(move |c| c.tex_coord4f(s as f32, 0.0, 0.0, 1.0));
    }
    fn glTexCoord1sv(v: *const i16) {
        // SAFETY: GL requires v to point at 1 values.
        if let Some(v) = unsafe { read_array::<i16, 1>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, 0.0, 0.0, 1.0));
        }
    }
    fn glTexCoord2d(s: f64, t: f64) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, 0.0, 1.0));
    }
    fn glTexCoord2dv(v: *const f64) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f64, 2>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glTexCoord2f(s: f32, t: f32) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, 0.0, 1.0));
    }
    fn glTexCoord2fv(v: *const f32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f32, 2>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glTexCoord2i(s: i32, t: i32) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, 0.0, 1.0));
    }
    fn glTexCoord2iv(v: *const i32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i32, 2>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glTexCoord2s(s: i16, t: i16) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, 0.0, 1.0));
    }
    fn glTexCoord2sv(v: *const i16) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i16, 2>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glTexCoord3d(s: f64, t: f64, r: f64) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, 1.0));
    }
    fn glTexCoord3dv(v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glTexCoord3f(s: f32, t: f32, r: f32) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, 1.0));
    }
    fn glTexCoord3fv(v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glTexCoord3i(s: i32, t: i32, r: i32) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, 1.0));
    }
    fn glTexCoord3iv(v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glTexCoord3s(s: i16, t: i16, r: i16) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, 1.0));
    }
    fn glTexCoord3sv(v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glTexCoord4d(s: f64, t: f64, r: f64, q: f64) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, q as f32));
    }
    fn glTexCoord4dv(v: *const f64) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f64, 4>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glTexCoord4f(s: f32, t: f32, r: f32, q: f32) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, q as f32));
    }
    fn glTexCoord4fv(v: *const f32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f32, 4>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glTexCoord4i(s: i32, t: i32, r: i32, q: i32) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, q as f32));
    }
    fn glTexCoord4iv(v: *const i32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i32, 4>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glTexCoord4s(s: i16, t: i16, r: i16, q: i16) {
        cmd0(move |c| c.tex_coord4f(s as f32, t as f32, r as f32, q as f32));
    }
    fn glTexCoord4sv(v: *const i16) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i16, 4>(v) } {
            cmd0(move |c| c.tex_coord4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glRectd(x1: f64, y1: f64, x2: f64, y2: f64) {
        cmd(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
    }
    fn glRectdv(v1: *const f64, v2: *const f64) {
        // SAFETY: GL requires v1 and v2 to point at 2 values each.
        let (a, b) = unsafe { (read_array::<f64, 2>(v1), read_array::<f64, 2>(v2)) };
        if let (Some(a), Some(b)) = (a, b) {
            cmd(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32));
        }
    }
    fn glRectf(x1: f32, y1: f32, x2: f32, y2: f32) {
        cmd(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
    }
    fn glRectfv(v1: *const f32, v2: *const f32) {
        // SAFETY: GL requires v1 and v2 to point at 2 values each.
        let (a, b) = unsafe { (read_array::<f32, 2>(v1), read_array::<f32, 2>(v2)) };
        if let (Some(a), Some(b)) = (a, b) {
            cmd(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32));
        }
    }
    fn glRecti(x1: i32, y1: i32, x2: i32, y2: i32) {
        cmd(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
    }
    fn glRectiv(v1: *const i32, v2: *const i32) {
        // SAFETY: GL requires v1 and v2 to point at 2 values each.
        let (a, b) = unsafe { (read_array::<i32, 2>(v1), read_array::<i32, 2>(v2)) };
        if let (Some(a), Some(b)) = (a, b) {
            cmd(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32));
        }
    }
    fn glRects(x1: i16, y1: i16, x2: i16, y2: i16) {
        cmd(move |c| c.rect(x1 as f32, y1 as f32, x2 as f32, y2 as f32));
    }
    fn glRectsv(v1: *const i16, v2: *const i16) {
        // SAFETY: GL requires v1 and v2 to point at 2 values each.
        let (a, b) = unsafe { (read_array::<i16, 2>(v1), read_array::<i16, 2>(v2)) };
        if let (Some(a), Some(b)) = (a, b) {
            cmd(move |c| c.rect(a[0] as f32, a[1] as f32, b[0] as f32, b[1] as f32));
        }
    }
    /// `glEdgeFlag`
    fn glEdgeFlag(flag: u8) {
        cmd0(move |c| c.edge_flag(flag != 0));
    }
    /// `glEdgeFlagv`
    fn glEdgeFlagv(flag: *const u8) {
        // SAFETY: GL requires flag to point at one GLboolean.
        if let Some([f]) = unsafe { read_array::<u8, 1>(flag) } {
            cmd0(move |c| c.edge_flag(f != 0));
        }
    }

    fn glMatrixMode(mode: u32) {
        cmd(move |c| c.matrix_mode(mode));
    }
    fn glLoadIdentity() {
        cmd(move |c| c.load_identity());
    }
    fn glLoadMatrixf(m: *const f32) {
        // SAFETY: GL requires m to point at 16 floats.
        if let Some(m) = unsafe { read_array::<f32, 16>(m) } {
            cmd(move |c| c.load_matrix(&m));
        }
    }
    fn glLoadMatrixd(m: *const f64) {
        // SAFETY: GL requires m to point at 16 doubles.
        if let Some(m) = unsafe { read_array::<f64, 16>(m) } {
            cmd(move |c| c.load_matrix(&m.map(|v| v as f32)));
        }
    }
    fn glMultMatrixf(m: *const f32) {
        // SAFETY: GL requires m to point at 16 floats.
        if let Some(m) = unsafe { read_array::<f32, 16>(m) } {
            cmd(move |c| c.mult_matrix(&m));
        }
    }
    fn glMultMatrixd(m: *const f64) {
        // SAFETY: GL requires m to point at 16 doubles.
        if let Some(m) = unsafe { read_array::<f64, 16>(m) } {
            cmd(move |c| c.mult_matrix_d(&glam::DMat4::from_cols_array(&m)));
        }
    }
    fn glTranslatef(x: f32, y: f32, z: f32) {
        cmd(move |c| c.translate(x, y, z));
    }
    fn glTranslated(x: f64, y: f64, z: f64) {
        cmd(move |c| c.translate(x as f32, y as f32, z as f32));
    }
    fn glRotatef(angle: f32, x: f32, y: f32, z: f32) {
        cmd(move |c| c.rotate(angle, x, y, z));
    }
    fn glRotated(angle: f64, x: f64, y: f64, z: f64) {
        cmd(move |c| c.rotate(angle as f32, x as f32, y as f32, z as f32));
    }
    fn glScalef(x: f32, y: f32, z: f32) {
        cmd(move |c| c.scale(x, y, z));
    }
    fn glScaled(x: f64, y: f64, z: f64) {
        cmd(move |c| c.scale(x as f32, y as f32, z as f32));
    }
    fn glFrustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        cmd(move |c| c.frustum(l, r, b, t, n, f));
    }
    fn glOrtho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
        cmd(move |c| c.ortho(l, r, b, t, n, f));
    }
    fn glPushAttrib(mask: u32) {
        cmd(move |c| c.push_attrib(mask));
    }
    fn glPopAttrib() {
        cmd(|c| c.pop_attrib());
    }
    fn glPushMatrix() {
        cmd(move |c| c.push_matrix());
    }
    fn glPopMatrix() {
        cmd(move |c| c.pop_matrix());
    }
    fn glViewport(x: i32, y: i32, width: i32, height: i32) {
        cmd(move |c| c.viewport(x, y, width, height));
    }
    fn glDepthRange(near: f64, far: f64) {
        cmd(move |c| c.depth_range(near, far));
    }

    fn glClear(mask: u32) {
        cmd(move |c| c.clear(mask));
    }
    fn glClearColor(r: f32, g: f32, b: f32, a: f32) {
        cmd(move |c| c.clear_color(r, g, b, a));
    }
    fn glClearDepth(depth: f64) {
        cmd(move |c| c.clear_depth(depth));
    }
    fn glEnable(cap: u32) {
        cmd(move |c| c.enable(cap));
    }
    fn glDisable(cap: u32) {
        cmd(move |c| c.disable(cap));
    }
    fn glIsEnabled(cap: u32) -> u8 {
        with_ctx(|c| {
            let r = c.is_enabled(cap);
            c.record(r).map_or(0, u8::from)
        })
    }
    fn glDepthFunc(func: u32) {
        cmd(move |c| c.depth_func(func));
    }
    fn glDepthMask(flag: u8) {
        cmd(move |c| c.depth_mask(flag != 0));
    }
    fn glShadeModel(mode: u32) {
        cmd(move |c| c.shade_model(mode));
    }
    fn glCullFace(mode: u32) {
        cmd(move |c| c.cull_face(mode));
    }
    fn glFrontFace(mode: u32) {
        cmd(move |c| c.front_face(mode));
    }
    fn glColorMask(r: u8, g: u8, b: u8, a: u8) {
        cmd(move |c| c.color_mask(r != 0, g != 0, b != 0, a != 0));
    }
    fn glScissor(x: i32, y: i32, width: i32, height: i32) {
        cmd(move |c| c.scissor(x, y, width, height));
    }
    fn glPointSize(size: f32) {
        cmd(move |c| c.point_size(size));
    }
    fn glLineWidth(width: f32) {
        cmd(move |c| c.line_width(width));
    }
    fn glHint(target: u32, mode: u32) {
        cmd(move |c| c.hint(target, mode));
    }
    fn glDrawBuffer(mode: u32) {
        cmd(move |c| c.draw_buffer(mode));
        super::glut::front_from_window();
    }
    fn glReadBuffer(mode: u32) {
        cmd(move |c| c.read_buffer(mode));
        super::glut::front_from_window();
    }
    fn glPolygonMode(face: u32, mode: u32) {
        cmd(move |c| c.polygon_mode(face, mode));
    }
    fn glLineStipple(factor: i32, pattern: u16) {
        cmd(move |c| c.line_stipple(factor, pattern));
    }
    fn glPolygonStipple(mask: *const u8) {
        if mask.is_null() {
            eprintln!("softgl: glPolygonStipple: NULL mask; ignored");
            return;
        }
        // SAFETY: GL requires mask to hold the 32x32 bitmap the unpack parameters
        // describe, the bytes `polygon_stipple_size` computes (not NULL: checked above).
        unsafe {
            cmd_client_data(
                mask,
                |c| Ok(c.polygon_stipple_size()),
                |c, data| c.polygon_stipple(data.unwrap_or(&[])),
            )
        }
    }
    fn glGetPolygonStipple(mask: *mut u8) {
        call(|c| {
            let n = c.get_polygon_stipple_size();
            // SAFETY: GL requires mask to have room for the 32x32 bitmap the pack
            // parameters describe, which spans `n` bytes (NULL: nothing is written).
            match unsafe { slice_mut(mask, n) } {
                Some(out) => c.get_polygon_stipple(out),
                None => Ok(()),
            }
        });
    }
    fn glPointParameterf(pname: u32, param: f32) {
        cmd(move |c| c.point_parameter(pname, &[param], false));
    }
    fn glPointParameteri(pname: u32, param: i32) {
        cmd(move |c| c.point_parameter(pname, &[param as f32], false));
    }
    fn glPointParameterfv(pname: u32, params: *const f32) {
        let n = crate::context::point_parameter_count(pname);
        // SAFETY: GL requires params to hold as many values as pname takes (NULL: none).
        let p = unsafe { copy_params(params, n) };
        if params.is_null() && n > 0 {
            eprintln!("softgl: glPointParameterfv: NULL params; ignored");
            return;
        }
        cmd(move |c| c.point_parameter(pname, &p, true));
    }
    fn glPointParameteriv(pname: u32, params: *const i32) {
        let n = crate::context::point_parameter_count(pname);
        // SAFETY: GL requires params to hold as many values as pname takes (NULL: none).
        let p: Vec<f32> = unsafe { slice(params, n) }.iter().map(|&v| v as f32).collect();
        if params.is_null() && n > 0 {
            eprintln!("softgl: glPointParameteriv: NULL params; ignored");
            return;
        }
        cmd(move |c| c.point_parameter(pname, &p, true));
    }
    fn glClipPlane(plane: u32, equation: *const f64) {
        // SAFETY: GL requires equation to point at four doubles (read unaligned; NULL:
        // nothing to read, the call is ignored).
        match unsafe { read_array::<f64, 4>(equation) } {
            Some(eq) => cmd(move |c| c.clip_plane(plane, eq)),
            None => eprintln!("softgl: glClipPlane: NULL equation; ignored"),
        }
    }
    fn glGetClipPlane(plane: u32, equation: *mut f64) {
        with_ctx(|c| {
            let r = c.get_clip_plane(plane);
            if let Some(v) = c.record(r) {
                write_out(equation, &v);
            }
        });
    }
    fn glFogf(pname: u32, param: f32) {
        cmd(move |c| c.fog(pname, &[param]));
    }
    fn glFogi(pname: u32, param: i32) {
        cmd(move |c| c.fog(pname, &[param as f32]));
    }
    fn glFogfv(pname: u32, params: *const f32) {
        let n = fog_param_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = unsafe { copy_params(params, n) };
        cmd(move |c| c.fog(pname, &p));
    }
    fn glFogiv(pname: u32, params: *const i32) {
        let n = fog_param_count(pname).unwrap_or(0);
        // The fog color maps integers onto [-1, 1] (table 2.9); the rest convert.
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = int_params(pname, unsafe { slice(params, n) });
        cmd(move |c| c.fog(pname, &p));
    }
    fn glFogCoordf(coord: f32) {
        cmd0(move |c| c.fog_coord(coord));
    }
    fn glFogCoordfv(coord: *const f32) {
        // SAFETY: GL requires coord to point at one float (NULL: nothing to read).
        if let Some([v]) = unsafe { read_array::<f32, 1>(coord) } {
            cmd0(move |c| c.fog_coord(v));
        }
    }
    fn glFogCoordd(coord: f64) {
        cmd0(move |c| c.fog_coord(coord as f32));
    }
    fn glFogCoorddv(coord: *const f64) {
        // SAFETY: GL requires coord to point at one double (NULL: nothing to read).
        if let Some([v]) = unsafe { read_array::<f64, 1>(coord) } {
            cmd0(move |c| c.fog_coord(v as f32));
        }
    }
    fn glAlphaFunc(func: u32, reference: f32) {
        cmd(move |c| c.alpha_func(func, reference));
    }
    fn glBlendFunc(sfactor: u32, dfactor: u32) {
        cmd(move |c| c.blend_func(sfactor, dfactor));
    }
    fn glBlendFuncSeparate(src_rgb: u32, dst_rgb: u32, src_alpha: u32, dst_alpha: u32) {
        cmd(move |c| c.blend_func_separate(src_rgb, dst_rgb, src_alpha, dst_alpha));
    }
    fn glBlendEquation(mode: u32) {
        cmd(move |c| c.blend_equation(mode));
    }
    fn glBlendColor(red: f32, green: f32, blue: f32, alpha: f32) {
        cmd(move |c| c.blend_color(red, green, blue, alpha));
    }
    fn glLogicOp(opcode: u32) {
        cmd(move |c| c.logic_op(opcode));
    }
    fn glPolygonOffset(factor: f32, units: f32) {
        cmd(move |c| c.polygon_offset(factor, units));
    }

    fn glLightf(light: u32, pname: u32, param: f32) {
        cmd(move |c| c.light_f(light, pname, param));
    }
    fn glLighti(light: u32, pname: u32, param: i32) {
        cmd(move |c| c.light_f(light, pname, param as f32));
    }
    fn glLightfv(light: u32, pname: u32, params: *const f32) {
        let n = light_param_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = unsafe { copy_params(params, n) };
        cmd(move |c| c.light(light, pname, &p));
    }
    fn glLightiv(light: u32, pname: u32, params: *const i32) {
        let n = light_param_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = int_params(pname, unsafe { slice(params, n) });
        cmd(move |c| c.light(light, pname, &p));
    }
    fn glLightModelf(pname: u32, param: f32) {
        cmd(move |c| c.light_model_f(pname, param));
    }
    fn glLightModeli(pname: u32, param: i32) {
        cmd(move |c| c.light_model_f(pname, param as f32));
    }
    fn glLightModelfv(pname: u32, params: *const f32) {
        let n = light_model_param_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = unsafe { copy_params(params, n) };
        cmd(move |c| c.light_model(pname, &p));
    }
    fn glLightModeliv(pname: u32, params: *const i32) {
        let n = light_model_param_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = int_params(pname, unsafe { slice(params, n) });
        cmd(move |c| c.light_model(pname, &p));
    }
    fn glMaterialf(face: u32, pname: u32, param: f32) {
        cmd(move |c| c.material_f(face, pname, param));
    }
    fn glMateriali(face: u32, pname: u32, param: i32) {
        cmd(move |c| c.material_f(face, pname, param as f32));
    }
    fn glMaterialfv(face: u32, pname: u32, params: *const f32) {
        let n = material_param_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = unsafe { copy_params(params, n) };
        cmd(move |c| c.material(face, pname, &p));
    }
    fn glMaterialiv(face: u32, pname: u32, params: *const i32) {
        let n = material_param_count(pname).unwrap_or(0);
        // SAFETY: GL requires params to hold as many values as pname takes.
        let p = int_params(pname, unsafe { slice(params, n) });
        cmd(move |c| c.material(face, pname, &p));
    }
    fn glColorMaterial(face: u32, mode: u32) {
        cmd(move |c| c.color_material(face, mode));
    }
    fn glGetLightfv(light: u32, pname: u32, params: *mut f32) {
        with_ctx(|c| {
            let r = c.get_light(light, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v);
            }
        });
    }
    fn glGetLightiv(light: u32, pname: u32, params: *mut i32) {
        with_ctx(|c| {
            let r = c.get_light(light, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &params_to_ints(pname, &v));
            }
        });
    }
    fn glGetMaterialfv(face: u32, pname: u32, params: *mut f32) {
        with_ctx(|c| {
            let r = c.get_material(face, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v);
            }
        });
    }
    fn glGetMaterialiv(face: u32, pname: u32, params: *mut i32) {
        with_ctx(|c| {
            let r = c.get_material(face, pname);
            if let Some(v) = c.record(r) {
                write_out(params, &params_to_ints(pname, &v));
            }
        });
    }

    fn glGetError() -> u32 {
        with_ctx(Context::get_error)
    }
    fn glGetBooleanv(pname: u32, params: *mut u8) {
        with_ctx(|c| {
            let r = c.get(pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v.to_bools().iter().map(|&b| u8::from(b)).collect::<Vec<_>>());
            }
        });
    }
    fn glGetIntegerv(pname: u32, params: *mut i32) {
        with_ctx(|c| {
            let r = c.get(pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v.to_ints());
            }
        });
    }
    fn glGetFloatv(pname: u32, params: *mut f32) {
        with_ctx(|c| {
            let r = c.get(pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v.to_doubles().iter().map(|&d| d as f32).collect::<Vec<_>>());
            }
        });
    }
    fn glGetDoublev(pname: u32, params: *mut f64) {
        with_ctx(|c| {
            let r = c.get(pname);
            if let Some(v) = c.record(r) {
                write_out(params, &v.to_doubles());
            }
        });
    }
    fn glGetString(name: u32) -> *const u8 {
        with_ctx(|c| {
            let r = c.get_string(name);
            match c.record(r) {
                Some(_) => static_string(name),
                None => std::ptr::null(),
            }
        })
    }
    fn glFlush() {
        // A glFlush that fails (between glBegin and glEnd) or has no context is ignored:
        // it ends no frame.
        if with_ctx(|c| {
            let r = c.flush();
            c.record(r)
        })
        .is_some()
        {
            super::osmesa::flush_current();
            super::glut::frame_end(FrameEnd::Flush);
        }
    }
    fn glFinish() {
        if with_ctx(|c| {
            let r = c.finish();
            c.record(r)
        })
        .is_some()
        {
            super::osmesa::flush_current();
            super::glut::frame_end(FrameEnd::Flush);
        }
    }
    fn glReadPixels(x: i32, y: i32, width: i32, height: i32, format: u32, ty: u32, pixels: *mut c_void) {
        call(|c| {
            let size = c.read_pixels_size(width, height, format, ty)?;
            // SAFETY: GL requires pixels to have room for the image the pack parameters
            // describe, which is `size` bytes.
            match unsafe { slice_mut(pixels.cast::<u8>(), size) } {
                Some(out) => c.read_pixels(x, y, width, height, format, ty, out),
                None => c.read_pixels(x, y, width, height, format, ty, &mut []),
            }
        });
    }
    fn glPixelStorei(pname: u32, param: i32) {
        call(|c| c.pixel_store(pname, param));
    }
    fn glPixelStoref(pname: u32, param: f32) {
        call(|c| c.pixel_store(pname, param.round() as i32));
    }
}

/// The NUL-terminated strings glGetString returns (valid for the program's lifetime).
fn static_string(name: u32) -> *const u8 {
    let s: &'static std::ffi::CStr = match name {
        gl::VENDOR => c"softgl",
        gl::RENDERER => c"softgl software rasterizer",
        gl::VERSION => super::procs::VERSION_C,
        gl::EXTENSIONS => super::procs::EXTENSIONS_C,
        _ => c"",
    };
    s.as_ptr().cast()
}

#[cfg(test)]
mod tests {
    #[test]
    fn static_strings_match_the_rust_api() {
        for (name, s) in [
            (super::gl::VENDOR, crate::VENDOR),
            (super::gl::RENDERER, crate::RENDERER),
            (super::gl::VERSION, crate::VERSION_STRING),
            (super::gl::EXTENSIONS, crate::EXTENSIONS),
        ] {
            let p = super::static_string(name);
            // SAFETY: static_string returns a pointer to a NUL-terminated 'static string.
            let c = unsafe { std::ffi::CStr::from_ptr(p.cast()) };
            assert_eq!(c.to_str().unwrap(), s);
        }
    }
}
