//! Fog state (GL 1.5 spec, section 3.10; the fog coordinate of GL 1.4).

/// `GL_FOG_MODE`, without GL enums.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogMode {
    /// `GL_LINEAR`: f = (end - c) / (end - start)
    Linear,
    /// `GL_EXP`: f = exp(-density * c)
    Exp,
    /// `GL_EXP2`: f = exp(-(density * c)^2)
    Exp2,
}

/// Fog state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    /// `GL_FOG`
    pub enabled: bool,
    /// `GL_FOG_MODE`
    pub mode: FogMode,
    /// `GL_FOG_DENSITY` (not negative)
    pub density: f32,
    /// `GL_FOG_START`
    pub start: f32,
    /// `GL_FOG_END`
    pub end: f32,
    /// `GL_FOG_COLOR`, clamped to [0, 1].
    pub color: [f32; 4],
    /// `GL_FOG_INDEX` (color-index mode only; kept for queries).
    pub index: f32,
    /// `GL_FOG_COORD_SRC` is `GL_FOG_COORD` (the current fog coordinate), not
    /// `GL_FRAGMENT_DEPTH` (the eye distance).
    pub from_coord: bool,
}

impl Default for FogState {
    fn default() -> FogState {
        FogState {
            enabled: false,
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            color: [0.0; 4],
            index: 0.0,
            from_coord: false,
        }
    }
}

impl FogMode {
    /// The fog factor for fog coordinate `c` (GL 1.5 section 3.10), clamped to [0, 1].
    #[inline]
    pub fn factor(self, density: f32, start: f32, end: f32, c: f32) -> f32 {
        let f = match self {
            FogMode::Linear => {
                if end == start {
                    // The spec's division is undefined here; Mesa then scales by 1.
                    end - c
                } else {
                    (end - c) / (end - start)
                }
            }
            FogMode::Exp => (-density * c).exp(),
            FogMode::Exp2 => (-(density * c) * (density * c)).exp(),
        };
        if f.is_nan() { 1.0 } else { f.clamp(0.0, 1.0) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Fog factors computed by hand from GL 1.5 section 3.10 (f clamped to [0, 1]).
    #[test]
    fn fog_factors_by_hand() {
        let rows: &[(FogMode, f32, f32, f32, f32, f32)] = &[
            // mode, density, start, end, c, f
            (FogMode::Linear, 1.0, 1.0, 5.0, 3.0, 0.5),
            (FogMode::Linear, 1.0, 1.0, 5.0, 1.0, 1.0),
            (FogMode::Linear, 1.0, 1.0, 5.0, 0.0, 1.0), // (5 - 0) / 4 = 1.25, clamped
            (FogMode::Linear, 1.0, 1.0, 5.0, 7.0, 0.0), // -0.5, clamped
            (FogMode::Linear, 1.0, 2.0, 2.0, 1.5, 0.5), // end = start: end - c (Mesa)
            (FogMode::Exp, 0.5, 0.0, 1.0, 2.0, 0.367_879_44), // e^-1
            (FogMode::Exp, 0.0, 0.0, 1.0, 9.0, 1.0),
            (FogMode::Exp, 1.0, 0.0, 1.0, 0.0, 1.0),
            (FogMode::Exp2, 0.5, 0.0, 1.0, 2.0, 0.367_879_44), // e^-(1^2)
            (FogMode::Exp2, 0.25, 0.0, 1.0, 4.0, 0.367_879_44),
            (FogMode::Exp2, 1.0, 0.0, 1.0, 2.0, 0.018_315_64), // e^-4
        ];
        for &(mode, density, start, end, c, want) in rows {
            let got = mode.factor(density, start, end, c);
            assert!(
                (got - want).abs() < 1e-6,
                "{mode:?} d {density} [{start}, {end}] c {c}: {got}, want {want}"
            );
        }
    }
}
