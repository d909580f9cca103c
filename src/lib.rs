//! # softgl
//!
//! A software implementation of OpenGL 1.x (the fixed-function, immediate-mode API), GLU and
//! GLUT, usable from Rust through [`Context`] and from C through the exported GL/GLU/GLUT
//! symbols (headers in `include/`).
//!
//! ## Start reading here
//! The modules follow the GL pipeline in the spec's order:
//!
//! | stage | module |
//! |---|---|
//! | the API: one method per GL call | [`context`] |
//! | GL state by area, derived state and its validate step | [`state`] |
//! | per-vertex transform and lighting | [`vertex`] (`vertex/lighting.rs`) |
//! | primitive assembly, culling, clipping | [`primitive`] |
//! | rasterization of triangles, lines, points, bitmaps and pixel rectangles | [`raster`] |
//! | pixel transfer: unpacking, packing, conversions, scale/bias and maps | [`pixel`] |
//! | per-fragment operations (depth test, masks) | [`fragment`] |
//! | color and depth buffers, readback, image files | [`framebuffer`] |
//! | GLU and GLUT in safe Rust | [`glu`], [`glut`] |
//! | the C ABI (all `unsafe` lives here) | `ffi` |
//!
//! ```
//! use softgl::{Context, ContextConfig, gl};
//! let mut ctx = Context::new(ContextConfig::new(64, 64));
//! ctx.clear_color(0.0, 0.0, 0.5, 1.0).unwrap();
//! ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT).unwrap();
//! ctx.begin(gl::TRIANGLES).unwrap();
//! ctx.color3f(1.0, 0.0, 0.0);
//! ctx.vertex2f(-1.0, -1.0);
//! ctx.vertex2f(1.0, -1.0);
//! ctx.vertex2f(0.0, 1.0);
//! ctx.end().unwrap();
//! assert_eq!(ctx.framebuffer().pixel(32, 32), [255, 0, 0, 255]);
//! ```
#![deny(unsafe_code)]
#![warn(missing_docs)]
// `!(x >= 0.0)` and the like are how NaN arguments are rejected along with out-of-range ones.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod context;
pub mod error;
pub mod fragment;
pub mod framebuffer;
pub mod glu;
pub mod glut;
pub mod pixel;
pub mod primitive;
pub mod raster;
pub mod state;
pub mod texture;
pub mod vertex;

#[allow(unsafe_code)]
mod ffi;

/// GL enum values, named without the `GL_` prefix.
pub mod gl {
    pub use crate::gl_enums::*;
}
#[allow(missing_docs)]
mod gl_enums;

pub use context::{Context, ContextConfig, GetValue};
pub use error::{GlError, GlResult};
pub use framebuffer::Framebuffer;

/// `GL_VENDOR`.
pub const VENDOR: &str = "softgl";
/// `GL_RENDERER`.
pub const RENDERER: &str = "softgl software rasterizer";
// `VERSION_STRING` (GL_VERSION) and `EXTENSIONS` (GL_EXTENSIONS), computed by build.rs from
// the exported functions and src/ffi/gl_features.txt.
include!(concat!(env!("OUT_DIR"), "/gl_strings.rs"));
