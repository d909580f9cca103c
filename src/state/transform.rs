//! Transformation state: the three matrix stacks, the viewport and the depth range
//! (GL 1.5 spec, section 2.11).

use glam::Mat4;

/// A matrix stack with a fixed maximum depth. Never empty.
#[derive(Clone, Debug)]
pub struct MatrixStack {
    stack: Vec<Mat4>,
    max_depth: usize,
}

impl MatrixStack {
    /// A stack holding the identity, which can grow to `max_depth` entries.
    pub fn new(max_depth: usize) -> MatrixStack {
        let mut stack = Vec::with_capacity(max_depth);
        stack.push(Mat4::IDENTITY);
        MatrixStack { stack, max_depth }
    }
    /// The top matrix.
    pub fn top(&self) -> &Mat4 {
        self.stack.last().expect("matrix stack is never empty")
    }
    /// The top matrix, for changing it.
    pub fn top_mut(&mut self) -> &mut Mat4 {
        self.stack.last_mut().expect("matrix stack is never empty")
    }
    /// Number of entries (1 when nothing was pushed).
    pub fn depth(&self) -> usize {
        self.stack.len()
    }
    /// Maximum number of entries.
    pub fn max_depth(&self) -> usize {
        self.max_depth
    }
    /// Duplicates the top; false (and no change) when full.
    pub fn push(&mut self) -> bool {
        if self.stack.len() >= self.max_depth {
            return false;
        }
        let top = *self.top();
        self.stack.push(top);
        true
    }
    /// Removes the top; false (and no change) when only one entry is left.
    pub fn pop(&mut self) -> bool {
        if self.stack.len() <= 1 {
            return false;
        }
        self.stack.pop();
        true
    }
}

/// Which stack matrix calls act on (`glMatrixMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixMode {
    /// `GL_MODELVIEW`
    Modelview,
    /// `GL_PROJECTION`
    Projection,
    /// `GL_TEXTURE`
    Texture,
}

/// The viewport rectangle in window pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Lower-left corner x.
    pub x: i32,
    /// Lower-left corner y.
    pub y: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

/// Maximum modelview stack depth.
pub const MAX_MODELVIEW_DEPTH: usize = 32;
/// Maximum projection stack depth.
pub const MAX_PROJECTION_DEPTH: usize = 32;
/// Maximum texture stack depth.
pub const MAX_TEXTURE_DEPTH: usize = 10;
/// Largest viewport dimension.
pub const MAX_VIEWPORT_DIM: i32 = 16384;

/// Matrix stacks, viewport, depth range and normal processing.
#[derive(Clone, Debug)]
pub struct TransformState {
    /// The current matrix mode.
    pub mode: MatrixMode,
    /// The modelview stack.
    pub modelview: MatrixStack,
    /// The projection stack.
    pub projection: MatrixStack,
    /// The texture stacks, one per texture unit.
    pub texture: [MatrixStack; crate::texture::MAX_UNITS],
    /// The unit whose texture stack `GL_TEXTURE` mode selects (`glActiveTexture`).
    pub texture_unit: usize,
    /// The viewport.
    pub viewport: Viewport,
    /// `glDepthRange` near and far, clamped to [0, 1].
    pub depth_range: [f64; 2],
    /// `GL_NORMALIZE`
    pub normalize: bool,
    /// `GL_RESCALE_NORMAL`
    pub rescale_normal: bool,
    /// User clip planes in eye coordinates (`glClipPlane`, transformed by the inverse of
    /// the modelview matrix in force then), with `GL_CLIP_PLANEi` enabled or not.
    pub clip_planes: [[f64; 4]; MAX_CLIP_PLANES],
    /// `GL_CLIP_PLANEi`
    pub clip_enabled: [bool; MAX_CLIP_PLANES],
}

/// `GL_MAX_CLIP_PLANES`.
pub const MAX_CLIP_PLANES: usize = 6;

impl TransformState {
    /// The initial state for a window of the given size.
    pub fn new(width: u32, height: u32) -> TransformState {
        TransformState {
            mode: MatrixMode::Modelview,
            modelview: MatrixStack::new(MAX_MODELVIEW_DEPTH),
            projection: MatrixStack::new(MAX_PROJECTION_DEPTH),
            texture: std::array::from_fn(|_| MatrixStack::new(MAX_TEXTURE_DEPTH)),
            texture_unit: 0,
            viewport: Viewport {
                x: 0,
                y: 0,
                width: width as i32,
                height: height as i32,
            },
            depth_range: [0.0, 1.0],
            normalize: false,
            rescale_normal: false,
            clip_planes: [[0.0; 4]; MAX_CLIP_PLANES],
            clip_enabled: [false; MAX_CLIP_PLANES],
        }
    }

    /// The stack the matrix mode selects.
    pub fn current_stack(&mut self) -> &mut MatrixStack {
        match self.mode {
            MatrixMode::Modelview => &mut self.modelview,
            MatrixMode::Projection => &mut self.projection,
            MatrixMode::Texture => &mut self.texture[self.texture_unit],
        }
    }
}
