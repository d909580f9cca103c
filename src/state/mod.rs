//! GL state, split by area as the spec's state tables are (section 6.2), plus the derived
//! state computed from it in one validate step (`derived.rs`).
//!
//! Setters live on [`crate::Context`]; they store values here and mark the derived state dirty.
//! Nothing but [`derived::Derived::validate`] writes derived state.

pub mod arrays;
pub mod derived;
pub mod fog;
pub mod fragment;
pub mod lighting;
pub mod pixel;
pub mod raster;
pub mod stencil;
pub mod texture;
pub mod transform;

pub use fog::FogState;
pub use fragment::FragmentState;
pub use lighting::{Light, LightingState, Material};
pub use pixel::{PixelMap, PixelStore, PixelTransfer};
pub use raster::RasterState;
pub use transform::{MatrixStack, TransformState, Viewport};
