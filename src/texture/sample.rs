//! Texture sampling (GL 1.5 sections 3.8.7-3.8.9): wrap modes, level of detail, filters.
//! (Temporary: nearest texel of the base level, for the pipeline's integration.)

use super::BoundTexture;

/// log2 of the scale factor.
pub fn lambda(tex: &BoundTexture, d_dx: [f32; 3], d_dy: [f32; 3]) -> f32 {
    let b = tex.base();
    let (w, h) = (b.inner_width() as f32, b.inner_height() as f32);
    let rx = ((d_dx[0] * w).powi(2) + (d_dx[1] * h).powi(2)).sqrt();
    let ry = ((d_dy[0] * w).powi(2) + (d_dy[1] * h).powi(2)).sqrt();
    rx.max(ry).log2()
}

/// The texture's value at (s, t, r).
pub fn sample(tex: &BoundTexture, coord: [f32; 3], _lambda: f32) -> [f32; 4] {
    let b = tex.base();
    let (w, h) = (b.inner_width(), b.inner_height());
    let i = ((coord[0] - coord[0].floor()) * w as f32) as u32;
    let j = ((coord[1] - coord[1].floor()) * h as f32) as u32;
    b.texel(i.min(w - 1) + b.border, j.min(h - 1) + if b.height > 1 { b.border } else { 0 }, 0)
}
