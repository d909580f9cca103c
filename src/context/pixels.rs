//! glClear, glReadPixels and glPixelStore (GL 1.5 sections 4.2.3, 4.3.2 and 3.6.1).

use super::Context;
use crate::error::{GlError, GlResult};
use crate::fragment;
use crate::framebuffer::DEPTH_MAX;
use crate::gl_enums as gl;
use crate::raster::RasterOps;
use crate::raster::scene::Command;

/// What glReadPixels reads for one pixel: which components, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Source {
    /// Color components by index (0 r, 1 g, 2 b, 3 a; 4 luminance = r + g + b).
    Color(&'static [usize]),
    /// Depth.
    Depth,
    /// Stencil indices (integers, not normalized).
    Stencil,
}

fn source(format: u32) -> GlResult<Source> {
    Ok(match format {
        gl::RGB => Source::Color(&[0, 1, 2]),
        gl::RGBA => Source::Color(&[0, 1, 2, 3]),
        gl::BGR => Source::Color(&[2, 1, 0]),
        gl::BGRA => Source::Color(&[2, 1, 0, 3]),
        gl::RED => Source::Color(&[0]),
        gl::GREEN => Source::Color(&[1]),
        gl::BLUE => Source::Color(&[2]),
        gl::ALPHA => Source::Color(&[3]),
        gl::LUMINANCE => Source::Color(&[4]),
        gl::LUMINANCE_ALPHA => Source::Color(&[4, 3]),
        gl::DEPTH_COMPONENT => Source::Depth,
        gl::STENCIL_INDEX => Source::Stencil,
        // A valid format this context cannot read: no color index mode.
        gl::COLOR_INDEX => return Err(GlError::InvalidOperation),
        _ => return Err(GlError::InvalidEnum),
    })
}

/// Bytes per component of a glReadPixels type.
fn type_size(ty: u32) -> GlResult<usize> {
    Ok(match ty {
        gl::UNSIGNED_BYTE | gl::BYTE => 1,
        gl::UNSIGNED_SHORT | gl::SHORT => 2,
        gl::UNSIGNED_INT | gl::INT | gl::FLOAT => 4,
        _ => return Err(GlError::InvalidEnum),
    })
}

/// The layout of a glReadPixels destination.
#[derive(Clone, Copy, Debug)]
struct Layout {
    components: usize,
    size: usize,
    /// Bytes from one row to the next.
    stride: usize,
    /// Bytes before the first pixel.
    offset: usize,
    /// Total bytes touched.
    total: usize,
}

impl Context {
    fn pack_layout(
        &self,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
    ) -> GlResult<(Source, Layout)> {
        let src = source(format)?;
        let size = type_size(ty)?;
        if width < 0 || height < 0 {
            return Err(GlError::InvalidValue);
        }
        let components = match src {
            Source::Color(c) => c.len(),
            Source::Depth | Source::Stencil => 1,
        };
        let p = &self.pack;
        let row_len = if p.row_length > 0 {
            p.row_length as usize
        } else {
            width as usize
        };
        let group = components * size;
        let align = p.alignment.max(1) as usize;
        let row_bytes = group * row_len;
        let stride = if size >= align {
            row_bytes
        } else {
            row_bytes.div_ceil(align) * align
        };
        let offset = p.skip_rows.max(0) as usize * stride + p.skip_pixels.max(0) as usize * group;
        let total = if width == 0 || height == 0 {
            0
        } else {
            offset + (height as usize - 1) * stride + width as usize * group
        };
        Ok((
            src,
            Layout {
                components,
                size,
                stride,
                offset,
                total,
            },
        ))
    }

    /// The number of bytes glReadPixels with these arguments writes at most (the size
    /// the destination must have), under the current pack parameters.
    pub fn read_pixels_size(
        &self,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
    ) -> GlResult<usize> {
        Ok(self.pack_layout(width, height, format, ty)?.1.total)
    }

    /// `glReadPixels` from the read buffer (glReadBuffer: the back or the front of a
    /// double-buffered context) into `out`, which must hold
    /// [`Context::read_pixels_size`] bytes (GL_INVALID_VALUE otherwise). Rows go bottom
    /// first, as GL; pixels outside the framebuffer are left untouched. Values are in
    /// native byte order (swapped with GL_PACK_SWAP_BYTES).
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(
        &mut self,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
        out: &mut [u8],
    ) -> GlResult {
        self.outside_begin_end()?;
        let (src, l) = self.pack_layout(width, height, format, ty)?;
        if src == Source::Depth && !self.render.has_depth()
            || src == Source::Stencil && !self.render.has_stencil()
        {
            return Err(GlError::InvalidOperation);
        }
        if out.len() < l.total {
            return Err(GlError::InvalidValue);
        }
        let plane = self.read_plane;
        let fb = self.render.sync();
        let (fw, fh) = (fb.width() as i64, fb.height() as i64);
        let swap = self.pack.swap_bytes;
        for row in 0..height as i64 {
            let sy = y as i64 + row;
            if sy < 0 || sy >= fh {
                continue;
            }
            for col in 0..width as i64 {
                let sx = x as i64 + col;
                if sx < 0 || sx >= fw {
                    continue;
                }
                let base =
                    l.offset + row as usize * l.stride + col as usize * l.components * l.size;
                let mut values = [0f64; 4];
                match src {
                    Source::Color(comps) => {
                        let p = fb.plane_row(plane, sy as usize)[sx as usize];
                        for (i, &c) in comps.iter().enumerate() {
                            values[i] = if c == 4 {
                                ((p[0] as f64 + p[1] as f64 + p[2] as f64) / 255.0).min(1.0)
                            } else {
                                p[c] as f64 / 255.0
                            };
                        }
                    }
                    Source::Depth => {
                        values[0] = fb.depth_row(sy as usize)[sx as usize] as f64 / DEPTH_MAX as f64
                    }
                    Source::Stencil => {
                        let s = fb.stencil_row(sy as usize)[sx as usize];
                        write_index(&mut out[base..base + l.size], ty, s, swap);
                        continue;
                    }
                }
                for (i, &v) in values[..l.components].iter().enumerate() {
                    let dst = &mut out[base + i * l.size..base + (i + 1) * l.size];
                    write_component(dst, ty, v, swap);
                }
            }
        }
        Ok(())
    }

    /// `glPixelStorei`/`glPixelStoref`: GL_INVALID_ENUM for a bad pname, GL_INVALID_VALUE
    /// for a negative count or an alignment other than 1, 2, 4, 8.
    pub fn pixel_store(&mut self, pname: u32, value: i32) -> GlResult {
        self.outside_begin_end()?;
        // Field numbers follow the enum order: swap, lsb, row length, skip rows, skip
        // pixels, alignment; then skip images, image height.
        let (is_pack, field) = match pname {
            gl::PACK_SWAP_BYTES..=gl::PACK_ALIGNMENT => (true, pname - gl::PACK_SWAP_BYTES),
            gl::UNPACK_SWAP_BYTES..=gl::UNPACK_ALIGNMENT => (false, pname - gl::UNPACK_SWAP_BYTES),
            gl::PACK_SKIP_IMAGES => (true, 6),
            gl::PACK_IMAGE_HEIGHT => (true, 7),
            gl::UNPACK_SKIP_IMAGES => (false, 6),
            gl::UNPACK_IMAGE_HEIGHT => (false, 7),
            _ => return Err(GlError::InvalidEnum),
        };
        if field == 5 && !matches!(value, 1 | 2 | 4 | 8) {
            return Err(GlError::InvalidValue);
        }
        if field >= 2 && value < 0 {
            return Err(GlError::InvalidValue);
        }
        let store = if is_pack {
            &mut self.pack
        } else {
            &mut self.unpack
        };
        match field {
            0 => store.swap_bytes = value != 0,
            1 => store.lsb_first = value != 0,
            2 => store.row_length = value,
            3 => store.skip_rows = value,
            4 => store.skip_pixels = value,
            5 => store.alignment = value,
            6 => store.skip_images = value,
            _ => store.image_height = value,
        }
        Ok(())
    }

    /// `glClear`: GL_INVALID_VALUE for bits other than the four buffer bits. Clears the
    /// color buffers glDrawBuffer selects (none for GL_NONE) and the depth buffer, within
    /// the scissor box, through the color and depth write masks.
    pub fn clear(&mut self, mask: u32) -> GlResult {
        self.outside_begin_end()?;
        let all = gl::COLOR_BUFFER_BIT
            | gl::DEPTH_BUFFER_BIT
            | gl::STENCIL_BUFFER_BIT
            | gl::ACCUM_BUFFER_BIT;
        if mask & !all != 0 {
            return Err(GlError::InvalidValue);
        }
        self.validate();
        // (glDrawBuffer(GL_NONE): no color buffer to clear.)
        let color = (mask & gl::COLOR_BUFFER_BIT != 0 && self.fragment.draw_planes.is_some())
            .then(|| fragment::to_unorm8x4(glam::Vec4::from_array(self.fragment.clear_color)));
        let depth = (mask & gl::DEPTH_BUFFER_BIT != 0 && self.render.has_depth())
            .then(|| fragment::to_depth24(self.fragment.clear_depth));
        if mask & gl::ACCUM_BUFFER_BIT != 0 {
            self.clear_accum_buffer();
        }
        if mask & gl::STENCIL_BUFFER_BIT != 0 {
            self.record_stencil_clear();
        }
        if color.is_none() && depth.is_none() {
            return Ok(());
        }
        // glClear is bounded by the scissor box only, not by the viewport.
        let ops = RasterOps {
            bounds: self.derived.clear_bounds,
            depth_write: self.fragment.depth_mask,
            generation: 0,
            texture: None,
            ..self.derived.ops.clone()
        };
        let h = self.render.height() as f32;
        self.render
            .record(Command::Clear { color, depth }, &ops, 0.0, h);
        Ok(())
    }
}

/// Stores a stencil index as type `ty`: the integer itself (as Mesa packs it: into
/// GL_BYTE only its low 7 bits), not a normalized value.
fn write_index(dst: &mut [u8], ty: u32, s: u8, swap: bool) {
    let mut bytes: [u8; 4] = [0; 4];
    let n = dst.len();
    match ty {
        gl::UNSIGNED_BYTE => bytes[0] = s,
        gl::BYTE => bytes[0] = s & 0x7F,
        gl::UNSIGNED_SHORT | gl::SHORT => bytes[..2].copy_from_slice(&u16::from(s).to_ne_bytes()),
        gl::UNSIGNED_INT | gl::INT => bytes.copy_from_slice(&u32::from(s).to_ne_bytes()),
        _ => bytes.copy_from_slice(&f32::from(s).to_ne_bytes()),
    }
    if swap {
        bytes[..n].reverse();
    }
    dst.copy_from_slice(&bytes[..n]);
}

/// Converts a value in [0, 1] to a component of type `ty` (spec table 4.7) and stores it.
fn write_component(dst: &mut [u8], ty: u32, v: f64, swap: bool) {
    let mut bytes: [u8; 4] = [0; 4];
    let n = dst.len();
    match ty {
        gl::UNSIGNED_BYTE => bytes[0] = (v * 255.0).round() as u8,
        gl::BYTE => bytes[0] = ((v * 255.0 - 1.0) / 2.0).round() as i8 as u8,
        gl::UNSIGNED_SHORT => {
            bytes[..2].copy_from_slice(&((v * 65535.0).round() as u16).to_ne_bytes())
        }
        gl::SHORT => {
            bytes[..2].copy_from_slice(&(((v * 65535.0 - 1.0) / 2.0).round() as i16).to_ne_bytes())
        }
        gl::UNSIGNED_INT => {
            bytes.copy_from_slice(&((v * 4294967295.0).round() as u32).to_ne_bytes())
        }
        gl::INT => {
            bytes.copy_from_slice(&(((v * 4294967295.0 - 1.0) / 2.0).round() as i32).to_ne_bytes())
        }
        _ => bytes.copy_from_slice(&(v as f32).to_ne_bytes()),
    }
    if swap {
        bytes[..n].reverse();
    }
    dst.copy_from_slice(&bytes[..n]);
}
