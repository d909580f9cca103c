//! GL errors as a Rust type. The core returns `Result<_, GlError>`; the C boundary turns an
//! `Err` into GL's sticky error flag (the first error sticks until `glGetError`).

use crate::gl_enums as gl;

/// One of GL's error codes (the spec's section 2.5). A call that fails changes no state.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum GlError {
    /// `GL_INVALID_ENUM`: an enum argument out of range.
    InvalidEnum,
    /// `GL_INVALID_VALUE`: a numeric argument out of range.
    InvalidValue,
    /// `GL_INVALID_OPERATION`: not allowed in the current state (e.g. between glBegin/glEnd).
    InvalidOperation,
    /// `GL_STACK_OVERFLOW`: a push onto a full stack.
    StackOverflow,
    /// `GL_STACK_UNDERFLOW`: a pop from a stack holding one entry.
    StackUnderflow,
    /// `GL_OUT_OF_MEMORY`.
    OutOfMemory,
}

impl GlError {
    /// The GLenum value `glGetError` returns for this error.
    pub fn code(self) -> u32 {
        match self {
            GlError::InvalidEnum => gl::INVALID_ENUM,
            GlError::InvalidValue => gl::INVALID_VALUE,
            GlError::InvalidOperation => gl::INVALID_OPERATION,
            GlError::StackOverflow => gl::STACK_OVERFLOW,
            GlError::StackUnderflow => gl::STACK_UNDERFLOW,
            GlError::OutOfMemory => gl::OUT_OF_MEMORY,
        }
    }
}

impl std::fmt::Display for GlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            GlError::InvalidEnum => "invalid enumerant",
            GlError::InvalidValue => "invalid value",
            GlError::InvalidOperation => "invalid operation",
            GlError::StackOverflow => "stack overflow",
            GlError::StackUnderflow => "stack underflow",
            GlError::OutOfMemory => "out of memory",
        })
    }
}

impl std::error::Error for GlError {}

/// The result of a GL call in the core.
pub type GlResult<T = ()> = Result<T, GlError>;
