//! GLU's matrix helpers and error strings, in safe Rust over a [`Context`]. The arithmetic
//! follows the reference GLU (SGI's, as Mesa ships it) step for step, in the same
//! precision, so matrices match bit for bit.

pub mod mipmap;

use glam::{DMat4, DVec4, Mat4};

use crate::context::Context;
use crate::error::GlResult;
use crate::gl_enums as gl;

/// `GLU_INVALID_ENUM`
pub const GLU_INVALID_ENUM: u32 = 100900;
/// `GLU_INVALID_VALUE`
pub const GLU_INVALID_VALUE: u32 = 100901;
/// `GLU_OUT_OF_MEMORY`
pub const GLU_OUT_OF_MEMORY: u32 = 100902;
/// `GLU_INCOMPATIBLE_GL_VERSION`
pub const GLU_INCOMPATIBLE_GL_VERSION: u32 = 100903;
/// `GLU_INVALID_OPERATION`
pub const GLU_INVALID_OPERATION: u32 = 100904;
/// `GLU_VERSION`
pub const GLU_VERSION: u32 = 100800;
/// `GLU_EXTENSIONS`
pub const GLU_EXTENSIONS: u32 = 100801;

/// `gluPerspective`: does nothing when the depth range, sine of the angle or aspect is 0.
pub fn perspective(ctx: &mut Context, fovy: f64, aspect: f64, near: f64, far: f64) -> GlResult {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let delta_z = far - near;
    let sine = radians.sin();
    if delta_z == 0.0 || sine == 0.0 || aspect == 0.0 {
        return Ok(());
    }
    let cotangent = radians.cos() / sine;
    let m = DMat4::from_cols(
        DVec4::new(cotangent / aspect, 0.0, 0.0, 0.0),
        DVec4::new(0.0, cotangent, 0.0, 0.0),
        DVec4::new(0.0, 0.0, -(far + near) / delta_z, -1.0),
        DVec4::new(0.0, 0.0, -2.0 * near * far / delta_z, 0.0),
    );
    ctx.mult_matrix_d(&m)
}

/// GLU's normalize: in f32, with the square root taken in f64 as C's `sqrt`.
fn normalize(v: &mut [f32; 3]) {
    let r = ((v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) as f64).sqrt() as f32;
    if r == 0.0 {
        return;
    }
    for c in v.iter_mut() {
        *c /= r;
    }
}

fn cross(a: &[f32; 3], b: &[f32; 3]) -> [f32; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// `gluLookAt`.
#[allow(clippy::too_many_arguments)]
pub fn look_at(
    ctx: &mut Context,
    eye_x: f64,
    eye_y: f64,
    eye_z: f64,
    center_x: f64,
    center_y: f64,
    center_z: f64,
    up_x: f64,
    up_y: f64,
    up_z: f64,
) -> GlResult {
    let mut forward = [
        (center_x - eye_x) as f32,
        (center_y - eye_y) as f32,
        (center_z - eye_z) as f32,
    ];
    let up0 = [up_x as f32, up_y as f32, up_z as f32];
    normalize(&mut forward);
    let mut side = cross(&forward, &up0);
    normalize(&mut side);
    let up = cross(&side, &forward);
    let m = Mat4::from_cols_array(&[
        side[0],
        up[0],
        -forward[0],
        0.0,
        side[1],
        up[1],
        -forward[1],
        0.0,
        side[2],
        up[2],
        -forward[2],
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
    ]);
    ctx.mult_matrix(&m.to_cols_array())?;
    ctx.translate(-eye_x as f32, -eye_y as f32, -eye_z as f32)
}

/// `gluOrtho2D`: glOrtho with near -1 and far 1.
pub fn ortho_2d(ctx: &mut Context, left: f64, right: f64, bottom: f64, top: f64) -> GlResult {
    ctx.ortho(left, right, bottom, top, -1.0, 1.0)
}

/// `gluProject`: object to window coordinates, or None when w is 0.
pub fn project(
    obj: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
) -> Option<[f64; 3]> {
    let v = DMat4::from_cols_array(proj)
        * (DMat4::from_cols_array(model) * DVec4::new(obj[0], obj[1], obj[2], 1.0));
    if v.w == 0.0 {
        return None;
    }
    let n = v / v.w;
    Some([
        viewport[0] as f64 + (n.x * 0.5 + 0.5) * viewport[2] as f64,
        viewport[1] as f64 + (n.y * 0.5 + 0.5) * viewport[3] as f64,
        n.z * 0.5 + 0.5,
    ])
}

/// `gluUnProject`: window to object coordinates, or None when the matrix is singular.
pub fn unproject(
    win: [f64; 3],
    model: &[f64; 16],
    proj: &[f64; 16],
    viewport: &[i32; 4],
) -> Option<[f64; 3]> {
    let m = DMat4::from_cols_array(proj) * DMat4::from_cols_array(model);
    if m.determinant() == 0.0 || viewport[2] == 0 || viewport[3] == 0 {
        return None;
    }
    let inv = m.inverse();
    let ndc = DVec4::new(
        (win[0] - viewport[0] as f64) / viewport[2] as f64 * 2.0 - 1.0,
        (win[1] - viewport[1] as f64) / viewport[3] as f64 * 2.0 - 1.0,
        win[2] * 2.0 - 1.0,
        1.0,
    );
    let o = inv * ndc;
    if o.w == 0.0 {
        return None;
    }
    Some([o.x / o.w, o.y / o.w, o.z / o.w])
}

/// `gluErrorString`: the message for a GL or GLU error code, or None for an unknown code.
pub fn error_string(code: u32) -> Option<&'static str> {
    Some(match code {
        gl::NO_ERROR => "no error",
        gl::INVALID_ENUM | GLU_INVALID_ENUM => "invalid enumerant",
        gl::INVALID_VALUE | GLU_INVALID_VALUE => "invalid value",
        gl::INVALID_OPERATION | GLU_INVALID_OPERATION => "invalid operation",
        gl::STACK_OVERFLOW => "stack overflow",
        gl::STACK_UNDERFLOW => "stack underflow",
        gl::OUT_OF_MEMORY | GLU_OUT_OF_MEMORY => "out of memory",
        gl::TABLE_TOO_LARGE => "table too large",
        GLU_INCOMPATIBLE_GL_VERSION => "incompatible gl version",
        _ => return None,
    })
}

/// `gluGetString`: GLU_VERSION or GLU_EXTENSIONS.
pub fn get_string(name: u32) -> Option<&'static str> {
    match name {
        GLU_VERSION => Some("1.3"),
        GLU_EXTENSIONS => Some(""),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ContextConfig;

    #[test]
    fn project_and_unproject_are_inverse() {
        let mut ctx = Context::new(ContextConfig::new(100, 100));
        ctx.matrix_mode(gl::PROJECTION).unwrap();
        perspective(&mut ctx, 45.0, 1.0, 1.0, 100.0).unwrap();
        let p: [f64; 16] = ctx
            .matrix(crate::state::transform::MatrixMode::Projection)
            .to_cols_array()
            .map(f64::from);
        let mut m = [0.0; 16];
        for i in 0..4 {
            m[i * 5] = 1.0;
        }
        let vp = [0, 0, 100, 100];
        let w = project([0.3, -0.2, -5.0], &m, &p, &vp).unwrap();
        let o = unproject(w, &m, &p, &vp).unwrap();
        assert!(
            (o[0] - 0.3).abs() < 1e-5 && (o[1] + 0.2).abs() < 1e-5 && (o[2] + 5.0).abs() < 1e-4,
            "{o:?}"
        );
    }

    #[test]
    fn look_at_maps_eye_to_origin_and_center_to_minus_z() {
        let mut ctx = Context::new(ContextConfig::new(10, 10));
        look_at(&mut ctx, 0.0, 15.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0).unwrap();
        let mv = ctx.matrix(crate::state::transform::MatrixMode::Modelview);
        let eye = mv * glam::Vec4::new(0.0, 15.0, 5.0, 1.0);
        assert!(eye.truncate().length() < 1e-5);
        let c = mv * glam::Vec4::new(0.0, 0.0, 0.0, 1.0);
        assert!(c.x.abs() < 1e-5 && c.y.abs() < 1e-5 && c.z < 0.0);
    }

    #[test]
    fn error_strings() {
        assert_eq!(error_string(gl::INVALID_ENUM), Some("invalid enumerant"));
        assert_eq!(error_string(12345), None);
    }
}
