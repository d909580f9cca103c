//! The stencil test (GL 1.5 section 4.1.5), between the alpha test and the depth test, and
//! the stencil operations it and the depth test choose; the stencil part of glClear
//! (section 4.2.3). Without a stencil buffer the test is off (the validate step leaves
//! [`RasterOps::stencil`] None), so every fragment passes it.

use crate::framebuffer::Target;
use crate::raster::RasterOps;
use crate::state::fragment::CompareFunc;
use crate::state::stencil::StencilOp;

/// The stencil test's state for the fragment stage, values already fitted to the 8-bit
/// buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Stencil {
    /// The comparison of the masked reference with the masked stored value.
    pub func: CompareFunc,
    /// The reference, clamped to [0, 255].
    pub reference: u8,
    /// `GL_STENCIL_VALUE_MASK`'s low 8 bits.
    pub value_mask: u8,
    /// `GL_STENCIL_WRITEMASK`'s low 8 bits.
    pub write_mask: u8,
    /// The operations when the stencil test fails, when it passes and the depth test
    /// fails, when both pass (or the depth test is off).
    pub ops: [StencilOp; 3],
}

impl Stencil {
    /// Whether the stencil test passes for a stored value: (ref & mask) FUNC (stored & mask).
    #[inline(always)]
    pub fn passes(&self, stored: u8) -> bool {
        self.func.test(
            u32::from(self.reference & self.value_mask),
            u32::from(stored & self.value_mask),
        )
    }

    /// The stored value after operation `op` on `stored`, through the write mask.
    #[inline(always)]
    pub fn update(&self, op: StencilOp, stored: u8) -> u8 {
        let new = op.apply(stored, self.reference);
        (stored & !self.write_mask) | (new & self.write_mask)
    }
}

/// The stencil test, then the depth test, for pixel `idx` with depth `z`, updating the
/// stencil and depth buffers as the spec says. True when the fragment survives both.
#[inline(always)]
pub fn stencil_depth_test(fb: &mut Target, ops: &RasterOps, idx: usize, z: u32) -> bool {
    let Some(s) = &ops.stencil else {
        return !ops.depth_test || super::depth_test(fb, ops, idx, z);
    };
    let stored = fb.stencil[idx];
    if !s.passes(stored) {
        fb.stencil[idx] = s.update(s.ops[0], stored);
        return false;
    }
    let depth_ok = !ops.depth_test || super::depth_test(fb, ops, idx, z);
    let op = if depth_ok { s.ops[2] } else { s.ops[1] };
    fb.stencil[idx] = s.update(op, stored);
    depth_ok
}

/// Clears the stencil values inside `ops.bounds` (as far as they lie in the target) to
/// `value` through `mask`. A clear of the whole target with every bit written is deferred.
pub fn clear(fb: &mut Target, ops: &RasterOps, value: u8, mask: u8) {
    if fb.stencil.is_empty() || mask == 0 {
        return;
    }
    let [x0, by0, x1, by1] = ops.bounds;
    let (y0, y1) = (by0.max(fb.y0), by1.min(fb.y1));
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let whole = x0 == 0 && x1 as usize == fb.width && y0 == fb.y0 && y1 == fb.y1;
    if whole && mask == 0xFF {
        fb.defer_stencil_clear(value);
        return;
    }
    // What is written here over a deferred clear must find that clear written first.
    fb.prepare(x0, x1 - 1);
    for y in y0..y1 {
        let (a, b) = (fb.index(x0, y), fb.index(x1, y));
        for s in &mut fb.stencil[a..b] {
            *s = (*s & !mask) | (value & mask);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::Framebuffer;
    use crate::state::fragment::CompareFunc as F;
    use crate::state::stencil::StencilOp as Op;

    #[test]
    fn every_stencil_op_by_hand() {
        // (op, stored, reference, result)
        let rows = [
            (Op::Keep, 0x5A, 0x33, 0x5A),
            (Op::Zero, 0x5A, 0x33, 0x00),
            (Op::Replace, 0x5A, 0x33, 0x33),
            (Op::Incr, 0x5A, 0x33, 0x5B),
            (Op::Incr, 0xFF, 0x33, 0xFF), // clamps
            (Op::Decr, 0x5A, 0x33, 0x59),
            (Op::Decr, 0x00, 0x33, 0x00), // clamps
            (Op::Invert, 0x5A, 0x33, 0xA5),
            (Op::IncrWrap, 0xFE, 0x33, 0xFF),
            (Op::IncrWrap, 0xFF, 0x33, 0x00), // wraps
            (Op::DecrWrap, 0x01, 0x33, 0x00),
            (Op::DecrWrap, 0x00, 0x33, 0xFF), // wraps
        ];
        for (op, stored, reference, want) in rows {
            assert_eq!(op.apply(stored, reference), want, "{op:?} on {stored:#x}");
        }
    }

    fn st(func: F, reference: u8, value_mask: u8, write_mask: u8) -> Stencil {
        Stencil {
            func,
            reference,
            value_mask,
            write_mask,
            ops: [Op::Keep; 3],
        }
    }

    #[test]
    fn write_mask_keeps_the_masked_bits() {
        // INVERT of 0b1010_0101 through mask 0b0000_1111: the high nibble stays.
        let s = st(F::Always, 0, 0xFF, 0x0F);
        assert_eq!(s.update(Op::Invert, 0b1010_0101), 0b1010_1010);
        // REPLACE 0x3C through 0xF0: 0x3_ from the reference, _5 kept.
        let s = st(F::Always, 0x3C, 0xFF, 0xF0);
        assert_eq!(s.update(Op::Replace, 0xA5), 0x35);
        // INCR_WRAP of 0xFF through 0x01: only bit 0 may change: 0xFF + 1 = 0x00 -> 0xFE.
        let s = st(F::Always, 0, 0xFF, 0x01);
        assert_eq!(s.update(Op::IncrWrap, 0xFF), 0xFE);
        // Mask 0: nothing changes.
        let s = st(F::Always, 7, 0xFF, 0x00);
        assert_eq!(s.update(Op::Zero, 0x42), 0x42);
    }

    #[test]
    fn the_function_compares_masked_reference_with_masked_stored_value() {
        // reference 0x12, mask 0x0F: 0x2 against stored & 0xF.
        let cases = [
            (F::Never, 0x02, false),
            (F::Always, 0x00, true),
            (F::Less, 0xF3, true), // 2 < 3
            (F::Less, 0x02, false),
            (F::LessEqual, 0x32, true), // 2 <= 2 (the high nibble is masked off)
            (F::Equal, 0xA2, true),
            (F::Equal, 0x12 ^ 0x01, false),
            (F::Greater, 0xF1, true), // 2 > 1
            (F::GreaterEqual, 0x03, false),
            (F::NotEqual, 0x52, false),
            (F::NotEqual, 0x50, true),
        ];
        for (func, stored, want) in cases {
            assert_eq!(
                st(func, 0x12, 0x0F, 0xFF).passes(stored),
                want,
                "{func:?} stored {stored:#x}"
            );
        }
    }

    #[test]
    fn fail_zfail_and_zpass_ops_follow_the_tests() {
        let mut fb = Framebuffer::with_buffers(4, 1, true, true);
        let stencil = Stencil {
            func: F::Equal,
            reference: 1,
            value_mask: 0xFF,
            write_mask: 0xFF,
            ops: [Op::Invert, Op::Incr, Op::Replace],
        };
        let ops = RasterOps {
            bounds: [0, 0, 4, 1],
            depth_test: true,
            depth_func: F::Less,
            depth_write: true,
            stencil: Some(stencil),
            ..RasterOps::default()
        };
        fb.draw_each(|t| {
            t.stencil.copy_from_slice(&[1, 1, 0, 1]);
            t.depth.copy_from_slice(&[100, 10, 100, 100]);
            // Pixel 0: both pass: REPLACE (1), depth written.
            assert!(stencil_depth_test(t, &ops, 0, 50));
            // Pixel 1: stencil passes, depth fails: INCR (2), depth kept.
            assert!(!stencil_depth_test(t, &ops, 1, 50));
            // Pixel 2: stencil fails: INVERT (0xFF), depth untouched.
            assert!(!stencil_depth_test(t, &ops, 2, 50));
            // Pixel 3 without the depth test: the depth-pass op.
            let no_depth = RasterOps {
                depth_test: false,
                depth_write: false,
                stencil: Some(Stencil {
                    ops: [Op::Keep, Op::Keep, Op::Zero],
                    ..stencil
                }),
                ..ops.clone()
            };
            assert!(stencil_depth_test(t, &no_depth, 3, 500));
            assert_eq!(t.stencil, &[1, 2, 0xFF, 0]);
            assert_eq!(t.depth, &[50, 10, 100, 100]);
        });
    }

    #[test]
    fn masked_and_scissored_clears() {
        let mut fb = Framebuffer::with_buffers(100, 70, false, true);
        let mut ops = RasterOps {
            bounds: [0, 0, 100, 70],
            ..RasterOps::default()
        };
        // A whole clear (deferred in each band), then a scissored, masked one.
        fb.draw_each(|t| clear(t, &ops, 0xA5, 0xFF));
        ops.bounds = [10, 60, 20, 66];
        fb.draw_each(|t| clear(t, &ops, 0x0F, 0x3C));
        fb.settle();
        let v = fb.stencil_values();
        assert_eq!(v[0], 0xA5);
        assert_eq!(v[69 * 100 + 99], 0xA5);
        // (0xA5 & !0x3C) | (0x0F & 0x3C) = 0x81 | 0x0C = 0x8D
        assert_eq!(v[60 * 100 + 10], 0x8D);
        assert_eq!(v[65 * 100 + 19], 0x8D);
        assert_eq!(v[66 * 100 + 19], 0xA5);
        assert_eq!(v[65 * 100 + 20], 0xA5);
        assert_eq!(v.iter().filter(|&&s| s == 0x8D).count(), 60);
        assert_eq!(
            fb.read_stencil(9, 59, 3, 2),
            Some(vec![0xA5, 0xA5, 0xA5, 0xA5, 0x8D, 0x8D])
        );
        assert_eq!(Framebuffer::new(4, 4, true).read_stencil(0, 0, 1, 1), None);
    }
}
