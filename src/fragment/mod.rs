//! Per-fragment operations (GL 1.5 chapter 4, in order): scissor (folded into the raster
//! bounds), depth test, then the masked write of the color, after the color sum's clamp.

use crate::framebuffer::{DEPTH_MAX, DrawPlanes, Target};
use crate::raster::RasterOps;

/// Converts a color channel in [0, 1] (clamped here) to 8 bits, rounding to nearest with
/// ties to even in f32, as Mesa does (0.3 becomes 76, not 77).
#[inline(always)]
pub fn to_unorm8(c: f32) -> u8 {
    // Adding 1.5 * 2^23 leaves the value rounded (ties to even) in the low mantissa bits;
    // unlike `round_ties_even` this needs no SSE4.1 and vectorizes (see `to_unorm8x4`).
    ((c.clamp(0.0, 1.0) * 255.0 + ROUND_MAGIC).to_bits() & 0xFF) as u8
}

/// 1.5 * 2^23: see [`to_unorm8`].
pub const ROUND_MAGIC: f32 = 12_582_912.0;

/// [`to_unorm8`] on four channels at once.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub fn to_unorm8x4(c: glam::Vec4) -> [u8; 4] {
    use safe_arch::{
        convert_to_i32_m128i_from_m128, get_i32_from_m128i_s, m128, m128i, pack_i16_to_u8_m128i,
        pack_i32_to_i16_m128i,
    };
    // The conversion rounds as the current rounding mode says: to nearest, ties to even
    // (Rust code may assume that mode), as the magic-number addition does.
    let v = c.clamp(glam::Vec4::ZERO, glam::Vec4::ONE) * 255.0;
    let i = convert_to_i32_m128i_from_m128(m128(v.into()));
    let bytes = pack_i16_to_u8_m128i(pack_i32_to_i16_m128i(i, i), m128i::default());
    (get_i32_from_m128i_s(bytes) as u32).to_le_bytes()
}

/// [`to_unorm8`] on four channels at once.
#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
pub fn to_unorm8x4(c: glam::Vec4) -> [u8; 4] {
    let v = c.clamp(glam::Vec4::ZERO, glam::Vec4::ONE) * 255.0 + glam::Vec4::splat(ROUND_MAGIC);
    let a = v.to_array();
    [
        a[0].to_bits() as u8,
        a[1].to_bits() as u8,
        a[2].to_bits() as u8,
        a[3].to_bits() as u8,
    ]
}

/// Converts a window depth in [0, 1] to the 24-bit stored value, rounding to nearest.
#[inline(always)]
pub fn to_depth24(z: f64) -> u32 {
    (z.clamp(0.0, 1.0) * DEPTH_MAX as f64 + 0.5) as u32
}

/// Runs the depth test for pixel `idx` with fragment depth `z`, updating the depth buffer
/// when the fragment passes and writes are on. True when the fragment survives.
#[inline(always)]
pub fn depth_test(fb: &mut Target, ops: &RasterOps, idx: usize, z: u32) -> bool {
    if !ops.depth_test {
        return true;
    }
    let stored = &mut fb.depth[idx];
    if !ops.depth_func.test(z, *stored) {
        return false;
    }
    if ops.depth_write {
        *stored = z;
    }
    true
}

/// Writes a color to pixel `idx` through the color mask, in the plane drawn into, and in
/// the other one too when drawing into both.
#[inline(always)]
pub fn write_color(fb: &mut Target, ops: &RasterOps, idx: usize, rgba: [u8; 4]) {
    masked_write(&mut fb.color[idx], ops.color_mask, rgba);
    if ops.planes == DrawPlanes::Both
        && let Some(dst) = fb.other.get_mut(idx)
    {
        masked_write(dst, ops.color_mask, rgba);
    }
}

#[inline(always)]
fn masked_write(dst: &mut [u8; 4], mask: [bool; 4], rgba: [u8; 4]) {
    if mask == [true; 4] {
        *dst = rgba;
    } else {
        for c in 0..4 {
            if mask[c] {
                dst[c] = rgba[c];
            }
        }
    }
}

/// One fragment at window pixel (x, y), already inside the bounds: depth test, then write.
#[inline(always)]
pub fn fragment(fb: &mut Target, ops: &RasterOps, x: i32, y: i32, z: f64, color: [f32; 4]) {
    let idx = fb.index(x, y);
    if ops.depth_test && !depth_test(fb, ops, idx, to_depth24(z)) {
        return;
    }
    let rgba = [
        to_unorm8(color[0]),
        to_unorm8(color[1]),
        to_unorm8(color[2]),
        to_unorm8(color[3]),
    ];
    write_color(fb, ops, idx, rgba);
}

/// Clears color and/or depth inside `ops.bounds` (as far as they lie in the target),
/// honoring the color mask; depth is cleared only when `ops.depth_write`. A clear of the
/// whole target (all channels, for color) is deferred (see [`Target::prepare`]).
pub fn clear(fb: &mut Target, ops: &RasterOps, color: Option<[u8; 4]>, depth: Option<u32>) {
    let [x0, by0, x1, by1] = ops.bounds;
    let (y0, y1) = (by0.max(fb.y0), by1.min(fb.y1));
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let full_rows = x0 == 0 && x1 as usize == fb.width;
    let whole = full_rows && y0 == fb.y0 && y1 == fb.y1;
    let color_deferred = whole && ops.color_mask == [true; 4];
    let depth_deferred = whole;
    let writes_color = color.is_some() && !color_deferred;
    let writes_depth = depth.is_some() && ops.depth_write && !depth_deferred;
    if writes_color || writes_depth {
        // What is written here over a deferred clear must find that clear written first.
        fb.prepare(x0, x1 - 1);
    }
    if let (Some(rgba), true) = (color, color_deferred) {
        fb.defer_color_clear(rgba);
    }
    if let (Some(d), true, true) = (depth, ops.depth_write, depth_deferred) {
        fb.defer_depth_clear(d);
    }
    if let (Some(rgba), true) = (color, writes_color) {
        if ops.color_mask == [true; 4] && full_rows {
            let (a, b) = (fb.index(0, y0), fb.index(0, y1));
            fb.color[a..b].fill(rgba);
        } else {
            for y in y0..y1 {
                for x in x0..x1 {
                    let idx = fb.index(x, y);
                    write_color(fb, ops, idx, rgba);
                }
            }
        }
    }
    if let (Some(d), true, false) = (depth, writes_depth, fb.depth.is_empty()) {
        for y in y0..y1 {
            let (a, b) = (fb.index(x0, y), fb.index(x1, y));
            fb.depth[a..b].fill(d);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm8_rounds_ties_to_even_like_mesa() {
        for i in 0..=100_000 {
            let c = i as f32 / 100_000.0;
            let expected = (c * 255.0).round_ties_even() as u8;
            assert_eq!(to_unorm8(c), expected, "{c}");
            assert_eq!(to_unorm8x4(glam::Vec4::splat(c)), [expected; 4]);
        }
        assert_eq!(to_unorm8(0.3), 76);
        assert_eq!(to_unorm8(-1.0), 0);
        assert_eq!(to_unorm8(7.0), 255);
        assert_eq!(to_unorm8(f32::NAN), 0);
    }
}
