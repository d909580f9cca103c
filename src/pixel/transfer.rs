//! The pixel transfer operations (GL 1.5 spec section 3.6.5), shared by unpacking and
//! packing: scale and bias, index shift and offset, the pixel maps.

use crate::state::{PixelMap, PixelTransfer};

/// RGBA scale and bias, then the RGBA-to-RGBA maps when `GL_MAP_COLOR` is on, then the
/// final clamp to [0, 1].
#[inline]
pub fn color(t: &PixelTransfer, mut c: [f32; 4]) -> [f32; 4] {
    for (i, v) in c.iter_mut().enumerate() {
        *v = *v * t.scale[i] + t.bias[i];
    }
    if t.map_color {
        for (i, v) in c.iter_mut().enumerate() {
            *v = lookup_color(t.map(MAP_RGBA[i]), *v);
        }
    }
    c.map(|v| v.clamp(0.0, 1.0))
}

const MAP_RGBA: [PixelMap; 4] = [
    PixelMap::RToR,
    PixelMap::GToG,
    PixelMap::BToB,
    PixelMap::AToA,
];
const MAP_INDEX_RGBA: [PixelMap; 4] = [
    PixelMap::IToR,
    PixelMap::IToG,
    PixelMap::IToB,
    PixelMap::IToA,
];

/// A component through an RGBA-to-RGBA map: clamped to [0, 1], times the size less one,
/// rounded to the nearest entry.
#[inline]
fn lookup_color(map: &[f32], c: f32) -> f32 {
    let last = map.len() - 1;
    let i = (c.clamp(0.0, 1.0) * last as f32).round() as usize;
    map[i.min(last)]
}

/// An entry of a map looked up by index: the index masked by the size less one (sizes
/// of these maps are powers of two).
#[inline]
fn lookup_index(map: &[f32], i: i64) -> f32 {
    map[(i & (map.len() as i64 - 1)) as usize]
}

/// Index shift (left for positive `GL_INDEX_SHIFT`, right for negative) and offset.
#[inline]
pub fn index(t: &PixelTransfer, i: i64) -> i64 {
    let s = t.index_shift.clamp(-63, 63);
    let shifted = if s >= 0 {
        i.wrapping_shl(s as u32)
    } else {
        i >> (-s)
    };
    shifted.wrapping_add(t.index_offset as i64)
}

/// A color index (after [`index`]) to RGBA through the I_TO_R, G, B, A maps, as an RGBA
/// context does for COLOR_INDEX groups; clamped to [0, 1].
#[inline]
pub fn index_to_rgba(t: &PixelTransfer, i: i64) -> [f32; 4] {
    MAP_INDEX_RGBA.map(|m| lookup_index(t.map(m), i).clamp(0.0, 1.0))
}

/// A stencil index: shift and offset, then the S_TO_S map when `GL_MAP_STENCIL` is on.
#[inline]
pub fn stencil(t: &PixelTransfer, i: i64) -> i64 {
    let i = index(t, i);
    if t.map_stencil {
        lookup_index(t.map(PixelMap::SToS), i).round() as i64
    } else {
        i
    }
}

/// Depth scale and bias, clamped to [0, 1].
#[inline]
pub fn depth(t: &PixelTransfer, d: f32) -> f32 {
    (d * t.depth_scale + t.depth_bias).clamp(0.0, 1.0)
}
