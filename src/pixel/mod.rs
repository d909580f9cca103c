//! Pixel transfer: the one conversion path for every pixel rectangle going into GL
//! (glDrawPixels, glTexImage*, glTexSubImage*, glBitmap, glPolygonStipple) and out of it
//! (glReadPixels, glGetTexImage). GL 1.5 spec sections 3.6.4 (unpacking and conversion),
//! 3.6.5 (pixel transfer operations) and 4.3.2 (packing).
//!
//! - [`unpack`]: client memory, laid out by the unpack [`PixelStore`] modes, to groups in
//!   float ([`Pixels`]), after the pixel transfer operations of [`PixelTransfer`].
//! - [`pack`]: the reverse, for the pack store modes.
//! - [`image_size`]: how many bytes a client rectangle spans (the length of the slice the
//!   C layer makes from a pointer).
//! - [`unpack_bitmap`]: a GL_BITMAP image (glBitmap, glPolygonStipple) as bits, with no
//!   transfer operations.
//!
//! Groups are row-major, the first row first (GL's bottom row), images one after the
//! other for 3D images. Formats are the GL 1.5 ones: COLOR_INDEX, STENCIL_INDEX,
//! DEPTH_COMPONENT, RED, GREEN, BLUE, ALPHA, RGB, RGBA, BGR, BGRA, LUMINANCE,
//! LUMINANCE_ALPHA; types UNSIGNED_BYTE, BYTE, UNSIGNED_SHORT, SHORT, UNSIGNED_INT, INT,
//! FLOAT, BITMAP (index formats) and the GL 1.2 packed types.
//!
//! softgl contexts are RGBA: COLOR_INDEX groups unpack to RGBA through the I_TO_R, G, B,
//! A maps (as [`Pixels::Color`]) and cannot be packed (GL_INVALID_OPERATION).

mod format;
pub mod transfer;

use crate::error::{GlError, GlResult};
use crate::state::{PixelStore, PixelTransfer};
use format::{Kind, LUM, Layout, Type, read_elem, write_elem};

/// Groups of a pixel rectangle after conversion, row-major, first row first.
#[derive(Clone, Debug, PartialEq)]
pub enum Pixels {
    /// RGBA colors in [0, 1] (color formats, and COLOR_INDEX after the index-to-RGBA maps).
    Color(Vec<[f32; 4]>),
    /// Depth values in [0, 1].
    Depth(Vec<f32>),
    /// Stencil indices (not yet masked to the stencil buffer's bits).
    Index(Vec<u32>),
}

impl Pixels {
    /// The number of groups.
    pub fn len(&self) -> usize {
        match self {
            Pixels::Color(v) => v.len(),
            Pixels::Depth(v) => v.len(),
            Pixels::Index(v) => v.len(),
        }
    }

    /// Whether there are no groups.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

fn check_size(width: i32, height: i32, depth: i32) -> GlResult {
    if width < 0 || height < 0 || depth < 0 {
        Err(GlError::InvalidValue)
    } else {
        Ok(())
    }
}

/// The bytes a `width` x `height` x `depth` rectangle of `format` and `ty` spans in
/// client memory under `store` (from its start to its last byte, skips included; 0 for
/// an empty rectangle). Errors: GL_INVALID_ENUM for a bad format or type, or GL_BITMAP
/// with a format other than COLOR_INDEX or STENCIL_INDEX; GL_INVALID_OPERATION for a
/// packed type that does not fit the format; GL_INVALID_VALUE for a negative size.
pub fn image_size(
    store: &PixelStore,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
) -> GlResult<usize> {
    let (f, t) = format::check(format, ty)?;
    check_size(width, height, depth)?;
    Ok(Layout::new(store, width, height, depth, f, t)?.total)
}

/// Calls `each(byte, bit)` for every group of the image in order: the byte offset of the
/// group (for GL_BITMAP, of the byte holding it, and the bit within the row counting
/// from the row's first bit).
fn for_each_group(l: &Layout, w: usize, h: usize, d: usize, mut each: impl FnMut(usize, usize)) {
    for img in 0..d {
        for row in 0..h {
            let base = l.offset + img * l.image + row * l.row;
            if l.group == 0 {
                for col in 0..w {
                    let bit = l.bit_offset + col;
                    each(base + bit / 8, bit % 8);
                }
            } else {
                for col in 0..w {
                    each(base + col * l.group, 0);
                }
            }
        }
    }
}

/// The mask of bit `bit` (0..8) of a bitmap byte: the most significant bit first, or the
/// least with LSB_FIRST.
#[inline]
fn bit_mask(bit: usize, lsb_first: bool) -> u8 {
    if lsb_first { 1 << bit } else { 0x80 >> bit }
}

/// An unsigned integer component of `bits` bits as a float in [0, 1] (table 2.9).
#[inline]
fn unorm(c: u32, bits: u32) -> f32 {
    (c as f64 / ((1u64 << bits) - 1) as f64) as f32
}

/// A signed integer component of `bits` bits as a float in [-1, 1] (table 2.9).
#[inline]
fn snorm(c: i32, bits: u32) -> f32 {
    ((2.0 * c as f64 + 1.0) / ((1u64 << bits) - 1) as f64) as f32
}

#[inline]
fn sign_extend(raw: u32, size: usize) -> i32 {
    match size {
        1 => raw as u8 as i8 as i32,
        2 => raw as u16 as i16 as i32,
        _ => raw as i32,
    }
}

/// Unpacks a `width` x `height` x `depth` image of `format` and `ty` from `data`, laid
/// out as `store` says, and applies the pixel transfer operations of `transfer`:
///
/// - color formats: components to float (table 2.9), missing R, G, B 0 and A 1,
///   luminance to R, G and B; then scale and bias, the RGBA maps with MAP_COLOR, and the
///   clamp to [0, 1]. Result: [`Pixels::Color`].
/// - COLOR_INDEX: index shift and offset, then RGBA through the I_TO_* maps:
///   [`Pixels::Color`].
/// - STENCIL_INDEX: shift and offset, S_TO_S with MAP_STENCIL: [`Pixels::Index`].
/// - DEPTH_COMPONENT: to float, scale and bias, clamp: [`Pixels::Depth`].
///
/// Errors as [`image_size`], and GL_INVALID_VALUE if `data` is shorter than it says.
#[allow(clippy::too_many_arguments)]
pub fn unpack(
    store: &PixelStore,
    transfer: &PixelTransfer,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
    data: &[u8],
) -> GlResult<Pixels> {
    let (f, t) = format::check(format, ty)?;
    check_size(width, height, depth)?;
    let l = Layout::new(store, width, height, depth, f, t)?;
    if data.len() < l.total {
        return Err(GlError::InvalidValue);
    }
    let (w, h, d) = (width as usize, height as usize, depth as usize);
    let n = w * h * d;
    let swap = store.swap_bytes;
    // One component (element k of the group at `at`) as a float.
    let norm = |at: usize, k: usize| -> f32 {
        match t {
            Type::Int { size, signed } => {
                let raw = read_elem(data, at + k * size, size, swap);
                let bits = 8 * size as u32;
                if signed {
                    snorm(sign_extend(raw, size), bits)
                } else {
                    unorm(raw, bits)
                }
            }
            Type::Float => f32::from_bits(read_elem(data, at + k * 4, 4, swap)),
            _ => unreachable!("checked: packed and bitmap types are handled apart"),
        }
    };
    // An index group as an integer.
    let index = |at: usize, bit: usize| -> i64 {
        match t {
            Type::Int { size, signed } => {
                let raw = read_elem(data, at, size, swap);
                if signed {
                    sign_extend(raw, size) as i64
                } else {
                    raw as i64
                }
            }
            Type::Float => f32::from_bits(read_elem(data, at, 4, swap)) as i64,
            Type::Bitmap => (data[at] & bit_mask(bit, store.lsb_first) != 0) as i64,
            Type::Packed { .. } => unreachable!("checked: no packed index types"),
        }
    };
    Ok(match f.kind {
        Kind::Color => {
            let mut out = Vec::with_capacity(n);
            for_each_group(&l, w, h, d, |at, _| {
                let mut c = [0.0, 0.0, 0.0, 1.0];
                let mut put = |slot: u8, v: f32| {
                    if slot == LUM {
                        c[..3].fill(v);
                    } else {
                        c[slot as usize] = v;
                    }
                };
                if let Type::Packed { size, fields } = t {
                    let raw = read_elem(data, at, size, swap);
                    for (k, &(shift, bits)) in fields.iter().enumerate() {
                        let mask = (1u32 << bits) - 1;
                        put(f.slots[k], unorm((raw >> shift) & mask, bits as u32));
                    }
                } else {
                    for (k, &slot) in f.slots.iter().enumerate() {
                        put(slot, norm(at, k));
                    }
                }
                out.push(transfer::color(transfer, c));
            });
            Pixels::Color(out)
        }
        Kind::ColorIndex => {
            let mut out = Vec::with_capacity(n);
            for_each_group(&l, w, h, d, |at, bit| {
                let i = transfer::index(transfer, index(at, bit));
                out.push(transfer::index_to_rgba(transfer, i));
            });
            Pixels::Color(out)
        }
        Kind::Stencil => {
            let mut out = Vec::with_capacity(n);
            for_each_group(&l, w, h, d, |at, bit| {
                out.push(transfer::stencil(transfer, index(at, bit)) as u32);
            });
            Pixels::Index(out)
        }
        Kind::Depth => {
            let mut out = Vec::with_capacity(n);
            for_each_group(&l, w, h, d, |at, _| {
                out.push(transfer::depth(transfer, norm(at, 0)));
            });
            Pixels::Depth(out)
        }
    })
}

/// A `width` x `height` GL_BITMAP image (glBitmap, glPolygonStipple) as one bool per
/// pixel, row-major, first row first, laid out as `store` says (ALIGNMENT, ROW_LENGTH,
/// SKIP_ROWS, SKIP_PIXELS, LSB_FIRST; SWAP_BYTES does not apply to bitmaps). No pixel
/// transfer operation applies. GL_INVALID_VALUE for a negative size or a short `data`.
pub fn unpack_bitmap(
    store: &PixelStore,
    width: i32,
    height: i32,
    data: &[u8],
) -> GlResult<Vec<bool>> {
    check_size(width, height, 1)?;
    let f = format::format(crate::gl_enums::COLOR_INDEX)?;
    let store = PixelStore {
        skip_images: 0,
        ..*store
    };
    let l = Layout::new(&store, width, height, 1, f, Type::Bitmap)?;
    if data.len() < l.total {
        return Err(GlError::InvalidValue);
    }
    let mut out = Vec::with_capacity(width as usize * height as usize);
    for_each_group(&l, width as usize, height as usize, 1, |at, bit| {
        out.push(data[at] & bit_mask(bit, store.lsb_first) != 0);
    });
    Ok(out)
}

/// A float in [0, 1] (or [-1, 1]) as an integer component of `size` bytes (table 4.7):
/// unsigned `round(f (2^b - 1))`, signed `round(((2^b - 1) f - 1) / 2)`.
#[inline]
fn encode_int(v: f32, size: usize, signed: bool) -> u32 {
    let max = ((1u64 << (8 * size)) - 1) as f64;
    if signed {
        ((max * v as f64 - 1.0) / 2.0 + 0.5).floor() as i64 as u32
    } else {
        (v as f64 * max).round() as u64 as u32
    }
}

/// Packs `pixels` (a `width` x `height` x `depth` image, as [`unpack`] gives) into `out`
/// as `format` and `ty`, laid out as `store` says (4.3.2), after the pixel transfer
/// operations: for color, scale and bias, the RGBA maps with MAP_COLOR, the clamp, then
/// luminance as R + G + B (clamped); for depth, scale, bias, clamp; for stencil indices,
/// shift, offset and S_TO_S with MAP_STENCIL, masked to the type's bits. Bytes between
/// groups are left as they were. Errors as [`image_size`]; GL_INVALID_OPERATION if the
/// groups do not fit the format (COLOR_INDEX in an RGBA context, color groups for
/// DEPTH_COMPONENT...); GL_INVALID_VALUE if `out` is shorter than [`image_size`] or
/// `pixels` has not `width * height * depth` groups.
#[allow(clippy::too_many_arguments)]
pub fn pack(
    store: &PixelStore,
    transfer: &PixelTransfer,
    width: i32,
    height: i32,
    depth: i32,
    format: u32,
    ty: u32,
    pixels: &Pixels,
    out: &mut [u8],
) -> GlResult {
    let (f, t) = format::check(format, ty)?;
    check_size(width, height, depth)?;
    let matches = matches!(
        (f.kind, pixels),
        (Kind::Color, Pixels::Color(_))
            | (Kind::Depth, Pixels::Depth(_))
            | (Kind::Stencil, Pixels::Index(_))
    );
    if !matches {
        return Err(GlError::InvalidOperation);
    }
    let l = Layout::new(store, width, height, depth, f, t)?;
    let (w, h, d) = (width as usize, height as usize, depth as usize);
    if out.len() < l.total || pixels.len() != w * h * d {
        return Err(GlError::InvalidValue);
    }
    let swap = store.swap_bytes;
    let mut i = 0;
    // Writes component k (value v in [0, 1]) of the group at `at`.
    let put = |out: &mut [u8], at: usize, k: usize, v: f32| match t {
        Type::Int { size, signed } => {
            write_elem(out, at + k * size, size, encode_int(v, size, signed), swap)
        }
        Type::Float => write_elem(out, at + k * 4, 4, v.to_bits(), swap),
        _ => unreachable!(),
    };
    match pixels {
        Pixels::Color(px) => for_each_group(&l, w, h, d, |at, _| {
            let c = transfer::color(transfer, px[i]);
            i += 1;
            let value = |slot: u8| {
                if slot == LUM {
                    (c[0] + c[1] + c[2]).min(1.0)
                } else {
                    c[slot as usize]
                }
            };
            if let Type::Packed { size, fields } = t {
                let mut raw = 0u32;
                for (k, &(shift, bits)) in fields.iter().enumerate() {
                    let mask = (1u32 << bits) - 1;
                    let v = (value(f.slots[k]) * mask as f32).round() as u32;
                    raw |= v.min(mask) << shift;
                }
                write_elem(out, at, size, raw, swap);
            } else {
                for (k, &slot) in f.slots.iter().enumerate() {
                    put(out, at, k, value(slot));
                }
            }
        }),
        Pixels::Depth(px) => for_each_group(&l, w, h, d, |at, _| {
            put(out, at, 0, transfer::depth(transfer, px[i]));
            i += 1;
        }),
        Pixels::Index(px) => for_each_group(&l, w, h, d, |at, bit| {
            let v = transfer::stencil(transfer, px[i] as i64);
            i += 1;
            match t {
                Type::Int { size, signed } => {
                    // Masked to the type's bits, one fewer for signed types (GL 1.5
                    // section 4.3.2, table 4.8: 2^7 - 1 for GL_BYTE).
                    let bits = 8 * size as u32 - u32::from(signed);
                    let mask = if bits >= 32 {
                        u32::MAX
                    } else {
                        (1u32 << bits) - 1
                    };
                    write_elem(out, at, size, v as u32 & mask, swap)
                }
                Type::Float => write_elem(out, at, 4, (v as f32).to_bits(), swap),
                Type::Bitmap => {
                    let m = bit_mask(bit, store.lsb_first);
                    if v & 1 != 0 {
                        out[at] |= m;
                    } else {
                        out[at] &= !m;
                    }
                }
                Type::Packed { .. } => unreachable!(),
            }
        }),
    }
    Ok(())
}

#[cfg(test)]
mod tests;
