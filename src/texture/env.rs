//! Texture environments (GL 1.5 section 3.8.13, GL 1.3 combine, GL 1.4 crossbar).
//! (Temporary: MODULATE and REPLACE only, for the pipeline's integration.)

use super::{BaseFormat, EnvMode, MAX_UNITS, TexEnv};

/// Applies a unit's environment.
pub fn apply(
    env: &TexEnv,
    _base: BaseFormat,
    cf: [f32; 4],
    ct: [f32; 4],
    _primary: [f32; 4],
    _textures: &[[f32; 4]; MAX_UNITS],
) -> [f32; 4] {
    match env.mode {
        EnvMode::Replace => ct,
        _ => std::array::from_fn(|i| cf[i] * ct[i]),
    }
}
