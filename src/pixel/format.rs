//! Formats and types of pixel rectangles (spec tables 3.5, 3.6, 3.8) and the memory layout
//! the pixel store modes give them (section 3.6.4, "Unpacking"; 4.3.2 for packing).

use crate::error::{GlError, GlResult};
use crate::gl_enums as gl;
use crate::state::PixelStore;

/// What a format's groups are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// RGBA components (RED ... LUMINANCE_ALPHA).
    Color,
    /// `GL_COLOR_INDEX`.
    ColorIndex,
    /// `GL_STENCIL_INDEX`.
    Stencil,
    /// `GL_DEPTH_COMPONENT`.
    Depth,
}

/// Slot of a component: 0..=3 are R, G, B, A; `LUM` is luminance.
pub(crate) const LUM: u8 = 4;

/// A format: its kind and, for color, the slot each element of a group fills, in order.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Format {
    pub kind: Kind,
    pub slots: &'static [u8],
}

impl Format {
    pub fn components(&self) -> usize {
        self.slots.len()
    }
}

/// `format` as a [`Format`]; GL_INVALID_ENUM for anything else.
pub(crate) fn format(format: u32) -> GlResult<Format> {
    let (kind, slots): (Kind, &'static [u8]) = match format {
        gl::COLOR_INDEX => (Kind::ColorIndex, &[0]),
        gl::STENCIL_INDEX => (Kind::Stencil, &[0]),
        gl::DEPTH_COMPONENT => (Kind::Depth, &[0]),
        gl::RED => (Kind::Color, &[0]),
        gl::GREEN => (Kind::Color, &[1]),
        gl::BLUE => (Kind::Color, &[2]),
        gl::ALPHA => (Kind::Color, &[3]),
        gl::RGB => (Kind::Color, &[0, 1, 2]),
        gl::RGBA => (Kind::Color, &[0, 1, 2, 3]),
        gl::BGR => (Kind::Color, &[2, 1, 0]),
        gl::BGRA => (Kind::Color, &[2, 1, 0, 3]),
        gl::LUMINANCE => (Kind::Color, &[LUM]),
        gl::LUMINANCE_ALPHA => (Kind::Color, &[LUM, 3]),
        _ => return Err(GlError::InvalidEnum),
    };
    Ok(Format { kind, slots })
}

/// A type of element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Type {
    /// One component per element, `size` bytes, signed or not.
    Int { size: usize, signed: bool },
    /// `GL_FLOAT`.
    Float,
    /// `GL_BITMAP`: one bit per group (index formats only).
    Bitmap,
    /// A packed type: one element of `size` bytes per group holding `fields.len()`
    /// components, each `(shift, bits)`, in the order of the format's components.
    Packed {
        size: usize,
        fields: &'static [(u8, u8)],
    },
}

/// `ty` as a [`Type`]; GL_INVALID_ENUM for anything else.
pub(crate) fn ty(ty: u32) -> GlResult<Type> {
    use Type::*;
    Ok(match ty {
        gl::UNSIGNED_BYTE => Int {
            size: 1,
            signed: false,
        },
        gl::BYTE => Int {
            size: 1,
            signed: true,
        },
        gl::UNSIGNED_SHORT => Int {
            size: 2,
            signed: false,
        },
        gl::SHORT => Int {
            size: 2,
            signed: true,
        },
        gl::UNSIGNED_INT => Int {
            size: 4,
            signed: false,
        },
        gl::INT => Int {
            size: 4,
            signed: true,
        },
        gl::FLOAT => Float,
        gl::BITMAP => Bitmap,
        gl::UNSIGNED_BYTE_3_3_2 => Packed {
            size: 1,
            fields: &[(5, 3), (2, 3), (0, 2)],
        },
        gl::UNSIGNED_BYTE_2_3_3_REV => Packed {
            size: 1,
            fields: &[(0, 3), (3, 3), (6, 2)],
        },
        gl::UNSIGNED_SHORT_5_6_5 => Packed {
            size: 2,
            fields: &[(11, 5), (5, 6), (0, 5)],
        },
        gl::UNSIGNED_SHORT_5_6_5_REV => Packed {
            size: 2,
            fields: &[(0, 5), (5, 6), (11, 5)],
        },
        gl::UNSIGNED_SHORT_4_4_4_4 => Packed {
            size: 2,
            fields: &[(12, 4), (8, 4), (4, 4), (0, 4)],
        },
        gl::UNSIGNED_SHORT_4_4_4_4_REV => Packed {
            size: 2,
            fields: &[(0, 4), (4, 4), (8, 4), (12, 4)],
        },
        gl::UNSIGNED_SHORT_5_5_5_1 => Packed {
            size: 2,
            fields: &[(11, 5), (6, 5), (1, 5), (0, 1)],
        },
        gl::UNSIGNED_SHORT_1_5_5_5_REV => Packed {
            size: 2,
            fields: &[(0, 5), (5, 5), (10, 5), (15, 1)],
        },
        gl::UNSIGNED_INT_8_8_8_8 => Packed {
            size: 4,
            fields: &[(24, 8), (16, 8), (8, 8), (0, 8)],
        },
        gl::UNSIGNED_INT_8_8_8_8_REV => Packed {
            size: 4,
            fields: &[(0, 8), (8, 8), (16, 8), (24, 8)],
        },
        gl::UNSIGNED_INT_10_10_10_2 => Packed {
            size: 4,
            fields: &[(22, 10), (12, 10), (2, 10), (0, 2)],
        },
        gl::UNSIGNED_INT_2_10_10_10_REV => Packed {
            size: 4,
            fields: &[(0, 10), (10, 10), (20, 10), (30, 2)],
        },
        _ => return Err(GlError::InvalidEnum),
    })
}

/// Checks a format and type pair: GL_INVALID_ENUM for unknown enums or GL_BITMAP with a
/// format other than COLOR_INDEX or STENCIL_INDEX (as the spec, section 3.6.4, and Mesa
/// say); GL_INVALID_OPERATION for a packed type whose component count is not the
/// format's (3-component types need RGB, 4-component ones RGBA or BGRA; never index or
/// depth formats).
pub(crate) fn check(format_enum: u32, ty_enum: u32) -> GlResult<(Format, Type)> {
    let f = format(format_enum)?;
    let t = ty(ty_enum)?;
    match t {
        Type::Bitmap if !matches!(f.kind, Kind::ColorIndex | Kind::Stencil) => {
            return Err(GlError::InvalidEnum);
        }
        Type::Packed { fields, .. } => {
            let ok = match fields.len() {
                3 => format_enum == gl::RGB,
                _ => matches!(format_enum, gl::RGBA | gl::BGRA),
            };
            if !ok {
                return Err(GlError::InvalidOperation);
            }
        }
        _ => {}
    }
    Ok((f, t))
}

/// Where the groups of an image are in memory, in bytes (bits for GL_BITMAP).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Layout {
    /// Bytes of one group (0 for GL_BITMAP, whose groups are bits).
    pub group: usize,
    /// Bytes from a row to the next.
    pub row: usize,
    /// Bytes from an image to the next.
    pub image: usize,
    /// Bytes before the first group (for GL_BITMAP, before the first row's byte).
    pub offset: usize,
    /// Bits skipped in each row before its first group (GL_BITMAP only).
    pub bit_offset: usize,
    /// Bytes the memory must hold.
    pub total: usize,
}

impl Layout {
    /// The layout of a `width` x `height` x `depth` image under `store` (sizes must not be
    /// negative); GL_OUT_OF_MEMORY if it spans more bytes than an address space holds.
    pub fn new(
        store: &PixelStore,
        width: i32,
        height: i32,
        depth: i32,
        f: Format,
        t: Type,
    ) -> GlResult<Layout> {
        // In u128: no product of these i32s overflows it.
        let (w, h, d) = (
            width.max(0) as u128,
            height.max(0) as u128,
            depth.max(0) as u128,
        );
        if w == 0 || h == 0 || d == 0 {
            return Ok(Layout {
                group: 0,
                row: 0,
                image: 0,
                offset: 0,
                bit_offset: 0,
                total: 0,
            });
        }
        let l = if store.row_length > 0 {
            store.row_length as u128
        } else {
            w
        };
        let rows = if store.image_height > 0 {
            store.image_height as u128
        } else {
            h
        };
        let a = store.alignment.max(1) as u128;
        let (skip_p, skip_r, skip_i) = (
            store.skip_pixels.max(0) as u128,
            store.skip_rows.max(0) as u128,
            store.skip_images.max(0) as u128,
        );
        let (group, row, offset, bit_offset, last) = if t == Type::Bitmap {
            let row = l.div_ceil(8 * a) * a;
            let bit_offset = skip_p % 8;
            (
                0,
                row,
                skip_r * row + skip_p / 8,
                bit_offset,
                (bit_offset + w).div_ceil(8),
            )
        } else {
            let (elem, n) = match t {
                Type::Int { size, .. } => (size as u128, f.components() as u128),
                Type::Float => (4, f.components() as u128),
                Type::Packed { size, .. } => (size as u128, 1),
                Type::Bitmap => unreachable!(),
            };
            let group = elem * n;
            let row = if elem >= a {
                group * l
            } else {
                (group * l).div_ceil(a) * a
            };
            (group, row, skip_r * row + skip_p * group, 0, w * group)
        };
        let image = rows * row;
        let offset = offset + skip_i * image;
        let total = offset + (d - 1) * image + (h - 1) * row + last;
        if total > isize::MAX as u128 {
            return Err(GlError::OutOfMemory);
        }
        // Every value is at most `total`.
        Ok(Layout {
            group: group as usize,
            row: row as usize,
            image: image as usize,
            offset: offset as usize,
            bit_offset: bit_offset as usize,
            total: total as usize,
        })
    }
}

/// Reads an element of `size` bytes at `at` in native byte order, swapped if `swap`.
#[inline]
pub(crate) fn read_elem(data: &[u8], at: usize, size: usize, swap: bool) -> u32 {
    let mut b = [0u8; 4];
    b[..size].copy_from_slice(&data[at..at + size]);
    if swap {
        b[..size].reverse();
    }
    match size {
        1 => b[0] as u32,
        2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
        _ => u32::from_ne_bytes(b),
    }
}

/// Writes the low `size` bytes of `v` at `at` in native byte order, swapped if `swap`.
#[inline]
pub(crate) fn write_elem(out: &mut [u8], at: usize, size: usize, v: u32, swap: bool) {
    let mut b = [0u8; 4];
    match size {
        1 => b[0] = v as u8,
        2 => b[..2].copy_from_slice(&(v as u16).to_ne_bytes()),
        _ => b = v.to_ne_bytes(),
    }
    if swap {
        b[..size].reverse();
    }
    out[at..at + size].copy_from_slice(&b[..size]);
}
