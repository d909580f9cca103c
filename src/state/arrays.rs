//! Vertex array and buffer object state (GL 1.5 sections 2.8 and 2.9, state tables 6.6 to
//! 6.8), and the decoding of array elements from bytes (table 2.4's types; integer colors
//! and normals through table 2.9).
//!
//! Everything here is safe: client memory reaches it as byte slices that `src/ffi` made
//! (covering the elements a drawing command references); buffer objects' bytes are owned.

use std::collections::{BTreeSet, HashMap};

use crate::gl_enums as gl;
use crate::texture::MAX_UNITS;

/// Index of the vertex array in [`ArrayState::arrays`].
pub const VERTEX: usize = 0;
/// The normal array.
pub const NORMAL: usize = 1;
/// The color array.
pub const COLOR: usize = 2;
/// The secondary color array.
pub const SECONDARY: usize = 3;
/// The fog coordinate array.
pub const FOG: usize = 4;
/// The color index array.
pub const INDEX: usize = 5;
/// The edge flag array.
pub const EDGE: usize = 6;
/// The texture coordinate array of unit 0 (unit `u` is `TEX0 + u`).
pub const TEX0: usize = 7;
/// How many arrays there are.
pub const ARRAY_COUNT: usize = TEX0 + MAX_UNITS;

/// One array's pointer state: what a `gl*Pointer` call set, and its enable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayPointer {
    /// `glEnableClientState`.
    pub enabled: bool,
    /// Components per element.
    pub size: i32,
    /// Component type.
    pub ty: u32,
    /// Stride as given (0: tightly packed).
    pub stride: i32,
    /// The pointer as given: a client address, or an offset into `buffer`.
    pub pointer: usize,
    /// The array buffer bound when the pointer was set (0: client memory).
    pub buffer: u32,
}

impl ArrayPointer {
    fn new(size: i32, ty: u32) -> ArrayPointer {
        ArrayPointer {
            enabled: false,
            size,
            ty,
            stride: 0,
            pointer: 0,
            buffer: 0,
        }
    }

    /// Bytes of one element.
    pub fn element_bytes(&self) -> usize {
        self.size.max(0) as usize * type_size(self.ty).unwrap_or(1)
    }

    /// The distance between elements: the stride, or the element size for stride 0.
    pub fn effective_stride(&self) -> usize {
        if self.stride > 0 {
            self.stride as usize
        } else {
            self.element_bytes()
        }
    }

    /// The bytes elements `0..=max` span from the pointer (None on overflow).
    pub fn extent(&self, max: usize) -> Option<usize> {
        max.checked_mul(self.effective_stride())?
            .checked_add(self.element_bytes())
    }
}

/// The client vertex array state (GL 1.5 tables 6.6 and 6.7 without the client active
/// texture unit, which the texture state keeps), with the buffer bindings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrayState {
    /// Every array, indexed by [`VERTEX`], [`NORMAL`], ... [`TEX0`] + unit.
    pub arrays: [ArrayPointer; ARRAY_COUNT],
    /// `GL_ARRAY_BUFFER_BINDING`.
    pub array_buffer: u32,
    /// `GL_ELEMENT_ARRAY_BUFFER_BINDING`.
    pub element_buffer: u32,
}

impl Default for ArrayState {
    fn default() -> ArrayState {
        let mut arrays = [ArrayPointer::new(4, gl::FLOAT); ARRAY_COUNT];
        arrays[NORMAL] = ArrayPointer::new(3, gl::FLOAT);
        arrays[SECONDARY] = ArrayPointer::new(3, gl::FLOAT);
        arrays[FOG] = ArrayPointer::new(1, gl::FLOAT);
        arrays[INDEX] = ArrayPointer::new(1, gl::FLOAT);
        arrays[EDGE] = ArrayPointer::new(1, gl::UNSIGNED_BYTE);
        ArrayState {
            arrays,
            array_buffer: 0,
            element_buffer: 0,
        }
    }
}

/// The array a client state enum names (`GL_TEXTURE_COORD_ARRAY`: the client active unit's).
pub fn array_of_cap(cap: u32, client_unit: usize) -> Option<usize> {
    Some(match cap {
        gl::VERTEX_ARRAY => VERTEX,
        gl::NORMAL_ARRAY => NORMAL,
        gl::COLOR_ARRAY => COLOR,
        gl::SECONDARY_COLOR_ARRAY => SECONDARY,
        gl::FOG_COORDINATE_ARRAY => FOG,
        gl::INDEX_ARRAY => INDEX,
        gl::EDGE_FLAG_ARRAY => EDGE,
        gl::TEXTURE_COORD_ARRAY => TEX0 + client_unit,
        _ => return None,
    })
}

/// Bytes of one component of a GL type (`GL_UNSIGNED_BYTE` for booleans).
pub fn type_size(ty: u32) -> Option<usize> {
    Some(match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT => 2,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT => 4,
        gl::DOUBLE => 8,
        _ => return None,
    })
}

/// The sizes and types table 2.4 allows for an array, as (sizes, types).
pub fn allowed(array: usize) -> (&'static [i32], &'static [u32]) {
    const COLOR_TYPES: &[u32] = &[
        gl::BYTE,
        gl::UNSIGNED_BYTE,
        gl::SHORT,
        gl::UNSIGNED_SHORT,
        gl::INT,
        gl::UNSIGNED_INT,
        gl::FLOAT,
        gl::DOUBLE,
    ];
    const POSITION_TYPES: &[u32] = &[gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE];
    match array {
        VERTEX => (&[2, 3, 4], POSITION_TYPES),
        NORMAL => (&[3], &[gl::BYTE, gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE]),
        COLOR => (&[3, 4], COLOR_TYPES),
        SECONDARY => (&[3], COLOR_TYPES),
        FOG => (&[1], &[gl::FLOAT, gl::DOUBLE]),
        INDEX => (
            &[1],
            &[gl::UNSIGNED_BYTE, gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE],
        ),
        EDGE => (&[1], &[gl::UNSIGNED_BYTE]),
        _ => (&[1, 2, 3, 4], POSITION_TYPES),
    }
}

/// Reads component `k` of type `ty` at `bytes[off..]`: its value as is, or, `normalized`,
/// mapped to [0, 1] (unsigned) or [-1, 1] (signed, (2c + 1) / (2^b - 1)) as table 2.9 says
/// for colors and normals. None when the bytes end first or the type is not a GL type.
pub fn component(bytes: &[u8], off: usize, ty: u32, normalized: bool) -> Option<f32> {
    let n = type_size(ty)?;
    let b = bytes.get(off..off.checked_add(n)?)?;
    let raw = |k| b[k];
    Some(match ty {
        gl::BYTE => {
            let c = raw(0) as i8;
            if normalized {
                (2.0 * c as f32 + 1.0) / 255.0
            } else {
                c as f32
            }
        }
        gl::UNSIGNED_BYTE => {
            let c = raw(0);
            if normalized {
                c as f32 / 255.0
            } else {
                c as f32
            }
        }
        gl::SHORT => {
            let c = i16::from_ne_bytes([raw(0), raw(1)]);
            if normalized {
                (2.0 * c as f32 + 1.0) / 65535.0
            } else {
                c as f32
            }
        }
        gl::UNSIGNED_SHORT => {
            let c = u16::from_ne_bytes([raw(0), raw(1)]);
            if normalized {
                c as f32 / 65535.0
            } else {
                c as f32
            }
        }
        gl::INT => {
            let c = i32::from_ne_bytes([raw(0), raw(1), raw(2), raw(3)]);
            if normalized {
                ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32
            } else {
                c as f32
            }
        }
        gl::UNSIGNED_INT => {
            let c = u32::from_ne_bytes([raw(0), raw(1), raw(2), raw(3)]);
            if normalized {
                (c as f64 / 4294967295.0) as f32
            } else {
                c as f32
            }
        }
        gl::FLOAT => f32::from_ne_bytes([raw(0), raw(1), raw(2), raw(3)]),
        gl::DOUBLE => {
            let mut d = [0u8; 8];
            d.copy_from_slice(b);
            f64::from_ne_bytes(d) as f32
        }
        _ => return None,
    })
}

/// Element `index` of an array whose bytes start at `bytes[0]` (the pointer): its `size`
/// components in a vector whose other components are `fill`. None when the element is not
/// all inside `bytes`.
pub fn element(
    bytes: &[u8],
    a: &ArrayPointer,
    index: usize,
    normalized: bool,
    fill: [f32; 4],
) -> Option<[f32; 4]> {
    let base = index.checked_mul(a.effective_stride())?;
    let n = type_size(a.ty)?;
    let mut v = fill;
    for (k, c) in v.iter_mut().enumerate().take(a.size.clamp(0, 4) as usize) {
        *c = component(bytes, base.checked_add(k * n)?, a.ty, normalized)?;
    }
    Some(v)
}

/// The index values of a glDrawElements index array of `ty` (`GL_UNSIGNED_BYTE`, `_SHORT`
/// or `_INT`) in `bytes`, native byte order.
pub fn decode_indices(ty: u32, bytes: &[u8]) -> Vec<u32> {
    match ty {
        gl::UNSIGNED_BYTE => bytes.iter().map(|&b| b as u32).collect(),
        gl::UNSIGNED_SHORT => bytes
            .chunks_exact(2)
            .map(|c| u16::from_ne_bytes([c[0], c[1]]) as u32)
            .collect(),
        _ => bytes
            .chunks_exact(4)
            .map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
    }
}

/// Bytes of one index of a glDrawElements type, None for other types.
pub fn index_size(ty: u32) -> Option<usize> {
    match ty {
        gl::UNSIGNED_BYTE => Some(1),
        gl::UNSIGNED_SHORT => Some(2),
        gl::UNSIGNED_INT => Some(4),
        _ => None,
    }
}

/// One buffer object (GL 1.5 section 2.9, table 6.9).
#[derive(Clone, Debug)]
pub struct BufferObject {
    /// The data store (its heap block stays where it is while the buffer is mapped).
    pub data: Box<[u8]>,
    /// `GL_BUFFER_USAGE`.
    pub usage: u32,
    /// `GL_BUFFER_ACCESS`.
    pub access: u32,
    /// `GL_BUFFER_MAPPED`.
    pub mapped: bool,
}

impl Default for BufferObject {
    /// A new buffer object: no data, GL_STATIC_DRAW, GL_READ_WRITE.
    fn default() -> BufferObject {
        BufferObject {
            data: Box::default(),
            usage: gl::STATIC_DRAW,
            access: gl::READ_WRITE,
            mapped: false,
        }
    }
}

/// The buffer objects of a context and the names glGenBuffers reserved.
#[derive(Clone, Debug, Default)]
pub struct Buffers {
    /// Buffer objects, made by the first glBindBuffer of their name.
    pub objects: HashMap<u32, BufferObject>,
    /// Names glGenBuffers returned that are not bound yet.
    pub reserved: BTreeSet<u32>,
}

impl Buffers {
    /// Whether `name` is in use (an object, or reserved by glGenBuffers).
    pub fn in_use(&self, name: u32) -> bool {
        self.objects.contains_key(&name) || self.reserved.contains(&name)
    }
}

/// `glInterleavedArrays` layouts (table 2.5): (texture coordinates size, color size and
/// type, normal, vertex size, color offset, normal offset, vertex offset, stride), offsets
/// in bytes; sizes 0 for a missing part.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interleaved {
    /// Texture coordinate components (0: none), at offset 0.
    pub tex: i32,
    /// Color components (0: none).
    pub color: i32,
    /// Color type.
    pub color_type: u32,
    /// Whether there is a normal.
    pub normal: bool,
    /// Vertex components.
    pub vertex: i32,
    /// Color offset.
    pub pc: usize,
    /// Normal offset.
    pub pn: usize,
    /// Vertex offset.
    pub pv: usize,
    /// Bytes of one element (the stride when 0 is given).
    pub size: usize,
}

/// The layout of a `glInterleavedArrays` format, None for other enums.
pub fn interleaved(format: u32) -> Option<Interleaved> {
    const F: usize = 4;
    // c: four unsigned bytes rounded up to a multiple of the float size.
    const C: usize = 4;
    let l = |tex, color, color_type, normal, vertex, pc, pn, pv, size| Interleaved {
        tex,
        color,
        color_type,
        normal,
        vertex,
        pc,
        pn,
        pv,
        size,
    };
    let ub = gl::UNSIGNED_BYTE;
    let fl = gl::FLOAT;
    Some(match format {
        gl::V2F => l(0, 0, fl, false, 2, 0, 0, 0, 2 * F),
        gl::V3F => l(0, 0, fl, false, 3, 0, 0, 0, 3 * F),
        gl::C4UB_V2F => l(0, 4, ub, false, 2, 0, 0, C, C + 2 * F),
        gl::C4UB_V3F => l(0, 4, ub, false, 3, 0, 0, C, C + 3 * F),
        gl::C3F_V3F => l(0, 3, fl, false, 3, 0, 0, 3 * F, 6 * F),
        gl::N3F_V3F => l(0, 0, fl, true, 3, 0, 0, 3 * F, 6 * F),
        gl::C4F_N3F_V3F => l(0, 4, fl, true, 3, 0, 4 * F, 7 * F, 10 * F),
        gl::T2F_V3F => l(2, 0, fl, false, 3, 0, 0, 2 * F, 5 * F),
        gl::T4F_V4F => l(4, 0, fl, false, 4, 0, 0, 4 * F, 8 * F),
        gl::T2F_C4UB_V3F => l(2, 4, ub, false, 3, 2 * F, 0, C + 2 * F, C + 5 * F),
        gl::T2F_C3F_V3F => l(2, 3, fl, false, 3, 2 * F, 0, 5 * F, 8 * F),
        gl::T2F_N3F_V3F => l(2, 0, fl, true, 3, 0, 2 * F, 5 * F, 8 * F),
        gl::T2F_C4F_N3F_V3F => l(2, 4, fl, true, 3, 2 * F, 6 * F, 9 * F, 12 * F),
        gl::T4F_C4F_N3F_V4F => l(4, 4, fl, true, 4, 4 * F, 8 * F, 11 * F, 15 * F),
        _ => return None,
    })
}
