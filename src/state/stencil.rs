//! Stencil state (GL 1.5 sections 4.1.5 and 4.2.2-4.2.3; state table 6.20).

use super::fragment::CompareFunc;

/// What a stencil operation does to the stored value (GL 1.5 section 4.1.5, with GL 1.4's
/// wrapping increment and decrement), without GL enums.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StencilOp {
    /// `GL_KEEP`: unchanged.
    Keep,
    /// `GL_ZERO`: 0.
    Zero,
    /// `GL_REPLACE`: the reference value.
    Replace,
    /// `GL_INCR`: plus one, clamped at the largest value.
    Incr,
    /// `GL_DECR`: minus one, clamped at 0.
    Decr,
    /// `GL_INVERT`: bitwise inverted.
    Invert,
    /// `GL_INCR_WRAP`: plus one, the largest value wrapping to 0.
    IncrWrap,
    /// `GL_DECR_WRAP`: minus one, 0 wrapping to the largest value.
    DecrWrap,
}

impl StencilOp {
    /// The value the operation gives for `stored` (before the write mask), with
    /// reference `reference`.
    #[inline(always)]
    pub fn apply(self, stored: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => stored,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => stored.saturating_add(1),
            StencilOp::Decr => stored.saturating_sub(1),
            StencilOp::Invert => !stored,
            StencilOp::IncrWrap => stored.wrapping_add(1),
            StencilOp::DecrWrap => stored.wrapping_sub(1),
        }
    }
}

/// The stencil test's state and the stencil clear value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    /// `GL_STENCIL_TEST`
    pub enabled: bool,
    /// `GL_STENCIL_FUNC`
    pub func: CompareFunc,
    /// `GL_STENCIL_REF` as set (clamped to [0, 2^s - 1] where it is used and queried).
    pub reference: i32,
    /// `GL_STENCIL_VALUE_MASK` as set (all 32 bits kept, as queries return them).
    pub value_mask: u32,
    /// `GL_STENCIL_WRITEMASK` as set.
    pub write_mask: u32,
    /// `GL_STENCIL_FAIL`, `GL_STENCIL_PASS_DEPTH_FAIL`, `GL_STENCIL_PASS_DEPTH_PASS`.
    pub ops: [StencilOp; 3],
    /// `GL_STENCIL_CLEAR_VALUE` as set (masked to the buffer's bits when used).
    pub clear: i32,
}

impl Default for StencilState {
    fn default() -> StencilState {
        StencilState {
            enabled: false,
            func: CompareFunc::Always,
            reference: 0,
            value_mask: u32::MAX,
            write_mask: u32::MAX,
            ops: [StencilOp::Keep; 3],
            clear: 0,
        }
    }
}

impl StencilState {
    /// The reference clamped to the 8-bit buffer's range (GL 1.5 section 4.1.5).
    pub fn clamped_reference(&self) -> u8 {
        self.reference.clamp(0, 255) as u8
    }
}
