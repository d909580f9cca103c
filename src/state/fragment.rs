//! Per-fragment operation state and clear values (GL 1.5 spec, sections 4.1-4.2).

use crate::framebuffer::DrawPlanes;

/// A depth (or any) comparison function, without GL enums.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareFunc {
    /// `GL_NEVER`
    Never,
    /// `GL_LESS`
    Less,
    /// `GL_EQUAL`
    Equal,
    /// `GL_LEQUAL`
    LessEqual,
    /// `GL_GREATER`
    Greater,
    /// `GL_NOTEQUAL`
    NotEqual,
    /// `GL_GEQUAL`
    GreaterEqual,
    /// `GL_ALWAYS`
    Always,
}

impl CompareFunc {
    /// Whether `incoming` passes against `stored`.
    #[inline(always)]
    pub fn test(self, incoming: u32, stored: u32) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::LessEqual => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::NotEqual => incoming != stored,
            CompareFunc::GreaterEqual => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

/// A rectangle in window pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rect {
    /// Left.
    pub x: i32,
    /// Bottom.
    pub y: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

/// Fragment operations and clear values.
#[derive(Clone, Debug)]
pub struct FragmentState {
    /// `GL_DEPTH_TEST`
    pub depth_test: bool,
    /// `GL_DEPTH_FUNC`
    pub depth_func: CompareFunc,
    /// `GL_DEPTH_WRITEMASK`
    pub depth_mask: bool,
    /// `GL_COLOR_WRITEMASK`, r g b a.
    pub color_mask: [bool; 4],
    /// `GL_SCISSOR_TEST`
    pub scissor_test: bool,
    /// `GL_SCISSOR_BOX`
    pub scissor: Rect,
    /// `GL_DITHER` (no visible effect: dithering is implementation-dependent).
    pub dither: bool,
    /// `GL_COLOR_CLEAR_VALUE`
    pub clear_color: [f32; 4],
    /// `GL_DEPTH_CLEAR_VALUE`
    pub clear_depth: f64,
    /// The color planes `GL_DRAW_BUFFER` selects (None: `GL_NONE`, no color is written).
    pub draw_planes: Option<DrawPlanes>,
}

impl FragmentState {
    /// The initial state for a window of the given size.
    pub fn new(width: u32, height: u32) -> FragmentState {
        FragmentState {
            depth_test: false,
            depth_func: CompareFunc::Less,
            depth_mask: true,
            color_mask: [true; 4],
            scissor_test: false,
            scissor: Rect {
                x: 0,
                y: 0,
                width: width as i32,
                height: height as i32,
            },
            dither: true,
            clear_color: [0.0; 4],
            clear_depth: 1.0,
            draw_planes: Some(DrawPlanes::Main),
        }
    }
}
