//! Matrix stacks, viewport and depth range (GL 1.5 section 2.11).

use glam::{DMat4, DVec3, Mat4};

use super::Context;
use crate::error::{GlError, GlResult};
use crate::gl_enums as gl;
use crate::state::transform::{MAX_VIEWPORT_DIM, MatrixMode};

impl Context {
    /// `glMatrixMode`: GL_MODELVIEW, GL_PROJECTION or GL_TEXTURE.
    pub fn matrix_mode(&mut self, mode: u32) -> GlResult {
        self.outside_begin_end()?;
        self.transform.mode = match mode {
            gl::MODELVIEW => MatrixMode::Modelview,
            gl::PROJECTION => MatrixMode::Projection,
            gl::TEXTURE => MatrixMode::Texture,
            _ => return Err(GlError::InvalidEnum),
        };
        Ok(())
    }

    fn set_top(&mut self, f: impl FnOnce(&Mat4) -> Mat4) -> GlResult {
        self.outside_begin_end()?;
        let stack = self.transform.current_stack();
        let m = f(stack.top());
        *stack.top_mut() = m;
        self.dirty();
        Ok(())
    }

    /// `glLoadIdentity`.
    pub fn load_identity(&mut self) -> GlResult {
        self.set_top(|_| Mat4::IDENTITY)
    }

    /// `glLoadMatrixf`: column-major, as GL.
    pub fn load_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        self.set_top(|_| Mat4::from_cols_array(m))
    }

    /// `glMultMatrixf`: top = top x m.
    pub fn mult_matrix(&mut self, m: &[f32; 16]) -> GlResult {
        self.set_top(|t| *t * Mat4::from_cols_array(m))
    }

    /// `glMultMatrixd`: the product is formed from the f64 matrix converted to f32.
    pub fn mult_matrix_d(&mut self, m: &DMat4) -> GlResult {
        self.set_top(|t| *t * m.as_mat4())
    }

    /// `glTranslatef`.
    pub fn translate(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        self.set_top(|t| *t * Mat4::from_translation(glam::Vec3::new(x, y, z)))
    }

    /// `glScalef`.
    pub fn scale(&mut self, x: f32, y: f32, z: f32) -> GlResult {
        self.set_top(|t| *t * Mat4::from_scale(glam::Vec3::new(x, y, z)))
    }

    /// `glRotatef`: `angle` degrees about (x, y, z), normalized. A zero axis leaves the
    /// matrix unchanged (as Mesa).
    pub fn rotate(&mut self, angle: f32, x: f32, y: f32, z: f32) -> GlResult {
        let axis = DVec3::new(x as f64, y as f64, z as f64);
        let len = axis.length();
        if len == 0.0 || !len.is_finite() {
            return self.outside_begin_end();
        }
        let r = DMat4::from_axis_angle(axis / len, (angle as f64).to_radians()).as_mat4();
        self.set_top(|t| *t * r)
    }

    /// `glFrustum`: GL_INVALID_VALUE if near or far <= 0, left == right, bottom == top,
    /// or near == far.
    pub fn frustum(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.outside_begin_end()?;
        if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
            return Err(GlError::InvalidValue);
        }
        let m = DMat4::from_cols_array(&[
            2.0 * n / (r - l),
            0.0,
            0.0,
            0.0,
            0.0,
            2.0 * n / (t - b),
            0.0,
            0.0,
            (r + l) / (r - l),
            (t + b) / (t - b),
            -(f + n) / (f - n),
            -1.0,
            0.0,
            0.0,
            -2.0 * f * n / (f - n),
            0.0,
        ]);
        self.mult_matrix_d(&m)
    }

    /// `glOrtho`: GL_INVALID_VALUE if left == right, bottom == top or near == far.
    pub fn ortho(&mut self, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> GlResult {
        self.outside_begin_end()?;
        if l == r || b == t || n == f {
            return Err(GlError::InvalidValue);
        }
        let m = DMat4::from_cols_array(&[
            2.0 / (r - l),
            0.0,
            0.0,
            0.0,
            0.0,
            2.0 / (t - b),
            0.0,
            0.0,
            0.0,
            0.0,
            -2.0 / (f - n),
            0.0,
            -(r + l) / (r - l),
            -(t + b) / (t - b),
            -(f + n) / (f - n),
            1.0,
        ]);
        self.mult_matrix_d(&m)
    }

    /// `glPushMatrix`: GL_STACK_OVERFLOW when the current stack is full.
    pub fn push_matrix(&mut self) -> GlResult {
        self.outside_begin_end()?;
        if self.transform.current_stack().push() {
            Ok(())
        } else {
            Err(GlError::StackOverflow)
        }
    }

    /// `glPopMatrix`: GL_STACK_UNDERFLOW when the current stack holds one matrix.
    pub fn pop_matrix(&mut self) -> GlResult {
        self.outside_begin_end()?;
        if !self.transform.current_stack().pop() {
            return Err(GlError::StackUnderflow);
        }
        self.dirty();
        Ok(())
    }

    /// `glViewport`: GL_INVALID_VALUE for a negative size; sizes are clamped to the maximum.
    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) -> GlResult {
        self.outside_begin_end()?;
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        self.transform.viewport = crate::state::Viewport {
            x,
            y,
            width: width.min(MAX_VIEWPORT_DIM),
            height: height.min(MAX_VIEWPORT_DIM),
        };
        self.dirty();
        Ok(())
    }

    /// `glDepthRange`: both values clamped to [0, 1].
    pub fn depth_range(&mut self, near: f64, far: f64) -> GlResult {
        self.outside_begin_end()?;
        let c = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
        self.transform.depth_range = [c(near), c(far)];
        self.dirty();
        Ok(())
    }

    /// The top of a stack (for queries and GLU).
    pub fn matrix(&self, mode: MatrixMode) -> Mat4 {
        match mode {
            MatrixMode::Modelview => *self.transform.modelview.top(),
            MatrixMode::Projection => *self.transform.projection.top(),
            MatrixMode::Texture => *self.transform.texture[self.transform.texture_unit].top(),
        }
    }

    /// The viewport as (x, y, width, height).
    pub fn viewport_rect(&self) -> [i32; 4] {
        let v = self.transform.viewport;
        [v.x, v.y, v.width, v.height]
    }

    /// `glClipPlane`: the plane (a, b, c, d) in object coordinates, stored in eye
    /// coordinates: multiplied by the inverse of the current modelview matrix (GL 1.5
    /// section 2.12). GL_INVALID_ENUM for a plane other than GL_CLIP_PLANE0..5.
    pub fn clip_plane(&mut self, plane: u32, equation: [f64; 4]) -> GlResult {
        self.outside_begin_end()?;
        let i = clip_plane_index(plane)?;
        let mv = self.transform.modelview.top().as_dmat4();
        // A singular modelview has no inverse; the plane then keeps nothing it cannot map
        // (all zeros: every point is on it, so inside).
        let inv = if mv.determinant() != 0.0 {
            mv.inverse()
        } else {
            DMat4::ZERO
        };
        // p_eye = p_obj M^-1 (a row vector): (M^-1)^T p_obj.
        let eye = inv.transpose() * glam::DVec4::from_array(equation);
        self.transform.clip_planes[i] = eye.to_array();
        self.dirty();
        Ok(())
    }

    /// `glGetClipPlane`: the plane in eye coordinates.
    pub fn get_clip_plane(&mut self, plane: u32) -> GlResult<[f64; 4]> {
        self.outside_begin_end()?;
        Ok(self.transform.clip_planes[clip_plane_index(plane)?])
    }
}

fn clip_plane_index(plane: u32) -> GlResult<usize> {
    match plane {
        gl::CLIP_PLANE0..=gl::CLIP_PLANE5 => Ok((plane - gl::CLIP_PLANE0) as usize),
        _ => Err(GlError::InvalidEnum),
    }
}
