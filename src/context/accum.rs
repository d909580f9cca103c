//! glAccum and glClearAccum (GL 1.5 section 4.2.4), and the accumulation buffer's glGet
//! values. The buffer itself is [`crate::fragment::accum::AccumBuffer`].

use super::Context;
use super::get::GetValue;
use crate::error::{GlError, GlResult};
use crate::fragment::accum::{AccumBuffer, AccumOp};
use crate::gl_enums as gl;

impl Context {
    /// `glClearAccum`: the values are clamped to [-1, 1].
    pub fn clear_accum(&mut self, r: f32, g: f32, b: f32, a: f32) -> GlResult {
        self.outside_begin_end()?;
        self.accum_clear = [r, g, b, a].map(|c| if c.is_nan() { 0.0 } else { c.clamp(-1.0, 1.0) });
        Ok(())
    }

    /// The accumulation part of glClear (nothing without an accumulation buffer): within
    /// the scissor box. The state is validated.
    pub(super) fn clear_accum_buffer(&mut self) {
        let bounds = self.derived.clear_bounds;
        let value = self.accum_clear;
        if let Some(a) = &mut self.accum {
            a.clear(bounds, value);
        }
    }

    /// `glAccum`: GL_INVALID_ENUM for an op other than ACCUM, LOAD, RETURN, MULT, ADD;
    /// GL_INVALID_OPERATION without an accumulation buffer. Works on the pixels inside
    /// the scissor box: ACCUM and LOAD read the read buffer, RETURN writes the draw
    /// buffers through the color mask, clamped.
    pub fn accum(&mut self, op: u32, value: f32) -> GlResult {
        self.outside_begin_end()?;
        let op = match op {
            gl::ACCUM => AccumOp::Accum,
            gl::LOAD => AccumOp::Load,
            gl::RETURN => AccumOp::Return,
            gl::MULT => AccumOp::Mult,
            gl::ADD => AccumOp::Add,
            _ => return Err(GlError::InvalidEnum),
        };
        if self.accum.is_none() {
            return Err(GlError::InvalidOperation);
        }
        if !self.rendering() {
            return Ok(());
        }
        self.validate();
        let bounds = self.derived.clear_bounds;
        let has_alpha = self.config.alpha;
        let Some(acc) = self.accum.as_mut() else {
            return Err(GlError::InvalidOperation);
        };
        match op {
            AccumOp::Add if value != 0.0 => acc.scale_or_bias(bounds, value, true),
            AccumOp::Mult if value != 1.0 => acc.scale_or_bias(bounds, value, false),
            AccumOp::Accum | AccumOp::Load if op == AccumOp::Load || value != 0.0 => {
                // The color buffer as drawn so far.
                let plane = self.read_plane;
                let fb = self.render.sync();
                acc.accum_or_load(bounds, value, op == AccumOp::Load, |x, y| {
                    let p = fb.plane_row(plane, y)[x];
                    let a = if has_alpha { p[3] as f32 / 255.0 } else { 1.0 };
                    [
                        p[0] as f32 / 255.0,
                        p[1] as f32 / 255.0,
                        p[2] as f32 / 255.0,
                        a,
                    ]
                });
            }
            AccumOp::Return => {
                let mask = self.derived.ops.color_mask;
                let planes: &[crate::framebuffer::Plane] = match self.fragment.draw_planes {
                    None => &[],
                    Some(crate::framebuffer::DrawPlanes::Main) => {
                        &[crate::framebuffer::Plane::Main]
                    }
                    Some(crate::framebuffer::DrawPlanes::Front) => {
                        &[crate::framebuffer::Plane::Front]
                    }
                    Some(crate::framebuffer::DrawPlanes::Both) => &[
                        crate::framebuffer::Plane::Main,
                        crate::framebuffer::Plane::Front,
                    ],
                };
                let fb = self.render.sync();
                for &plane in planes {
                    if plane == crate::framebuffer::Plane::Front && !fb.has_front() {
                        continue;
                    }
                    acc.returned(bounds, value, |x, y, c| {
                        let rgba = crate::fragment::to_unorm8x4(glam::Vec4::from_array(c));
                        let dst = &mut fb.plane_row_mut(plane, y)[x];
                        for i in 0..4 {
                            if mask[i] {
                                dst[i] = rgba[i];
                            }
                        }
                    });
                }
                // The color buffer changed outside the recorded commands.
                self.render.mark_drawn();
            }
            _ => {}
        }
        Ok(())
    }

    /// The accumulation buffer's glGet values (None for other names).
    pub(super) fn query_accum(&self, pname: u32) -> Option<GetValue> {
        Some(match pname {
            gl::ACCUM_RED_BITS
            | gl::ACCUM_GREEN_BITS
            | gl::ACCUM_BLUE_BITS
            | gl::ACCUM_ALPHA_BITS => {
                GetValue::Int(vec![if self.accum.is_some() { 16 } else { 0 }])
            }
            gl::ACCUM_CLEAR_VALUE => GetValue::Normalized(self.accum_clear.map(f64::from).to_vec()),
            _ => return None,
        })
    }

    /// A new accumulation buffer for the framebuffer's size, if the context has one.
    pub(super) fn new_accum_buffer(config: &super::ContextConfig) -> Option<AccumBuffer> {
        config
            .accum
            .then(|| AccumBuffer::new(config.width.max(1), config.height.max(1)))
    }
}
