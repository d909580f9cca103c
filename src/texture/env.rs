//! Texture environments (GL 1.5 section 3.8.13, GL 1.3 combine, GL 1.4 crossbar).
//!
//! The contract: [`apply`] gives one unit's result color from the incoming fragment color
//! (the previous unit's result), this unit's texture value as
//! [`sample`](super::sample::sample) returns it, the fragment's primary color and every
//! unit's texture value, all RGBA in [0, 1]; the result is in [0, 1].
//!
//! Where the spec leaves DECAL undefined (ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY
//! textures), the fragment's color passes unchanged, as Mesa does (its
//! `calculate_derived_texenv` follows NV_texture_shader there).

use super::{BaseFormat, CombineFunc, CombineOperand, CombineSource, EnvMode, MAX_UNITS, TexEnv};

#[inline(always)]
fn clamp01(x: f32) -> f32 {
    x.clamp(0.0, 1.0)
}

/// MODULATE of an RGBA (or RGB, whose alpha is 1) texture: Cf * Ct, Af * At. For the
/// rasterizer's fast path; equal to [`apply`]'s.
#[inline(always)]
pub fn modulate(cf: [f32; 4], ct: [f32; 4]) -> [f32; 4] {
    [cf[0] * ct[0], cf[1] * ct[1], cf[2] * ct[2], cf[3] * ct[3]]
}

/// One unit's texture function (tables 3.22 and 3.23; COMBINE: tables 3.24-3.26).
///
/// - `env`: the unit's environment (mode and `GL_TEXTURE_ENV_COLOR`, Cc).
/// - `base`: the base format of the unit's texture (for depth textures, the sampler's
///   depth texture mode: Luminance, Intensity or Alpha).
/// - `cf`: the incoming fragment color (the previous unit's result; the primary color for
///   the first unit): COMBINE's PREVIOUS.
/// - `ct`: this unit's texture value, with the components the base format lacks filled in
///   as stored (L is `ct[0]`, I is `ct[0]`, A is `ct[3]`): COMBINE's TEXTURE.
/// - `primary`: the fragment's color before texturing: COMBINE's PRIMARY_COLOR.
/// - `textures`: every unit's texture value, by unit: COMBINE's TEXTUREn (the GL 1.4
///   crossbar; what a unit without an enabled texture holds is the caller's choice, the
///   spec leaves the result undefined).
pub fn apply(
    env: &TexEnv,
    base: BaseFormat,
    cf: [f32; 4],
    ct: [f32; 4],
    primary: [f32; 4],
    textures: &[[f32; 4]; MAX_UNITS],
) -> [f32; 4] {
    use BaseFormat::*;
    let cc = env.color;
    let [rf, gf, bf, af] = cf;
    let at = ct[3];
    let lt = ct[0]; // L or I
    let rgb = |f: &dyn Fn(usize) -> f32, a: f32| [f(0), f(1), f(2), a];
    match env.mode {
        EnvMode::Replace => match base {
            Alpha => [rf, gf, bf, at],
            Luminance | Depth => [lt, lt, lt, af],
            LuminanceAlpha => [lt, lt, lt, at],
            Intensity => [lt, lt, lt, lt],
            Rgb => [ct[0], ct[1], ct[2], af],
            Rgba => ct,
        },
        EnvMode::Modulate => match base {
            Alpha => [rf, gf, bf, af * at],
            Luminance | Depth => [rf * lt, gf * lt, bf * lt, af],
            LuminanceAlpha => [rf * lt, gf * lt, bf * lt, af * at],
            Intensity => [rf * lt, gf * lt, bf * lt, af * lt],
            Rgb => [rf * ct[0], gf * ct[1], bf * ct[2], af],
            Rgba => modulate(cf, ct),
        },
        EnvMode::Decal => match base {
            // Undefined in the spec: Mesa passes the fragment's color.
            Alpha | Luminance | LuminanceAlpha | Intensity | Depth => cf,
            Rgb => [ct[0], ct[1], ct[2], af],
            // Cf (1 - At) + Ct At, Af
            Rgba => rgb(&|i| cf[i] * (1.0 - at) + ct[i] * at, af),
        },
        EnvMode::Blend => match base {
            Alpha => [rf, gf, bf, af * at],
            // Cf (1 - Lt) + Cc Lt
            Luminance | Depth => rgb(&|i| cf[i] * (1.0 - lt) + cc[i] * lt, af),
            LuminanceAlpha => rgb(&|i| cf[i] * (1.0 - lt) + cc[i] * lt, af * at),
            Intensity => [
                rf * (1.0 - lt) + cc[0] * lt,
                gf * (1.0 - lt) + cc[1] * lt,
                bf * (1.0 - lt) + cc[2] * lt,
                af * (1.0 - lt) + cc[3] * lt,
            ],
            // Cf (1 - Ct) + Cc Ct
            Rgb => rgb(&|i| cf[i] * (1.0 - ct[i]) + cc[i] * ct[i], af),
            Rgba => rgb(&|i| cf[i] * (1.0 - ct[i]) + cc[i] * ct[i], af * at),
        },
        EnvMode::Add => match base {
            Alpha => [rf, gf, bf, af * at],
            Luminance | Depth => rgb(&|i| clamp01(cf[i] + lt), af),
            LuminanceAlpha => rgb(&|i| clamp01(cf[i] + lt), af * at),
            Intensity => [cf[0] + lt, cf[1] + lt, cf[2] + lt, cf[3] + lt].map(clamp01),
            Rgb => rgb(&|i| clamp01(cf[i] + ct[i]), af),
            Rgba => rgb(&|i| clamp01(cf[i] + ct[i]), af * at),
        },
        EnvMode::Combine(c) => {
            let source = |s: CombineSource| match s {
                CombineSource::Texture => ct,
                CombineSource::TextureUnit(n) => textures[(n as usize).min(MAX_UNITS - 1)],
                CombineSource::Constant => cc,
                CombineSource::PrimaryColor => primary,
                CombineSource::Previous => cf,
            };
            let n = args(c.rgb);
            let mut a = [[0.0f32; 3]; 3];
            for (k, arg) in a.iter_mut().enumerate().take(n) {
                *arg = rgb_operand(source(c.src_rgb[k]), c.op_rgb[k]);
            }
            let mut out = [0.0f32; 4];
            match c.rgb {
                CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => {
                    // 4 ((Arg0r - .5)(Arg1r - .5) + (g) + (b)) into R, G and B.
                    let d = 4.0
                        * ((a[0][0] - 0.5) * (a[1][0] - 0.5)
                            + (a[0][1] - 0.5) * (a[1][1] - 0.5)
                            + (a[0][2] - 0.5) * (a[1][2] - 0.5));
                    let d = clamp01(d * c.scale_rgb);
                    out = [d, d, d, 0.0];
                }
                f => {
                    for i in 0..3 {
                        out[i] = clamp01(combine(f, a[0][i], a[1][i], a[2][i]) * c.scale_rgb);
                    }
                }
            }
            out[3] = if c.rgb == CombineFunc::Dot3Rgba {
                // The dot product is the alpha too (COMBINE_ALPHA ignored); scaled by
                // RGB_SCALE, as Mesa does.
                out[0]
            } else {
                let n = args(c.alpha);
                let mut a = [0.0f32; 3];
                for (k, arg) in a.iter_mut().enumerate().take(n) {
                    *arg = alpha_operand(source(c.src_alpha[k]), c.op_alpha[k]);
                }
                clamp01(combine(c.alpha, a[0], a[1], a[2]) * c.scale_alpha)
            };
            out
        }
    }
}

/// How many arguments a combine function reads.
fn args(f: CombineFunc) -> usize {
    match f {
        CombineFunc::Replace => 1,
        CombineFunc::Interpolate => 3,
        _ => 2,
    }
}

/// Table 3.24 for one component (a DOT3 function given for alpha, which the data model
/// excludes, is taken as REPLACE).
#[inline]
fn combine(f: CombineFunc, a0: f32, a1: f32, a2: f32) -> f32 {
    match f {
        CombineFunc::Replace | CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba => a0,
        CombineFunc::Modulate => a0 * a1,
        CombineFunc::Add => a0 + a1,
        CombineFunc::AddSigned => a0 + a1 - 0.5,
        CombineFunc::Interpolate => a0 * a2 + a1 * (1.0 - a2),
        CombineFunc::Subtract => a0 - a1,
    }
}

/// An RGB argument (`GL_OPERANDn_RGB`).
#[inline]
fn rgb_operand(c: [f32; 4], op: CombineOperand) -> [f32; 3] {
    match op {
        CombineOperand::SrcColor => [c[0], c[1], c[2]],
        CombineOperand::OneMinusSrcColor => [1.0 - c[0], 1.0 - c[1], 1.0 - c[2]],
        CombineOperand::SrcAlpha => [c[3]; 3],
        CombineOperand::OneMinusSrcAlpha => [1.0 - c[3]; 3],
    }
}

/// An alpha argument (`GL_OPERANDn_ALPHA`: the source's alpha or one minus it; the color
/// operands, which the data model excludes, are taken as the alpha ones).
#[inline]
fn alpha_operand(c: [f32; 4], op: CombineOperand) -> f32 {
    match op {
        CombineOperand::SrcAlpha | CombineOperand::SrcColor => c[3],
        CombineOperand::OneMinusSrcAlpha | CombineOperand::OneMinusSrcColor => 1.0 - c[3],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::Combine;
    use BaseFormat::*;

    const CF: [f32; 4] = [0.5, 0.4, 0.2, 0.8];
    const CC: [f32; 4] = [0.2, 0.7, 1.0, 0.5];
    const PRIMARY: [f32; 4] = [0.6, 0.5, 0.7, 0.9];
    const UNITS: [[f32; 4]; MAX_UNITS] = [[0.0; 4], [0.0; 4], [0.11, 0.22, 0.33, 0.44], [0.0; 4]];

    /// The texture value of each base format as the sampler gives it: L = I = .6,
    /// RGB (.1, .3, .9), A .25.
    fn ct(base: BaseFormat) -> [f32; 4] {
        match base {
            Alpha => [0.0, 0.0, 0.0, 0.25],
            Luminance => [0.6, 0.6, 0.6, 1.0],
            LuminanceAlpha => [0.6, 0.6, 0.6, 0.25],
            Intensity => [0.6; 4],
            Rgb => [0.1, 0.3, 0.9, 1.0],
            Rgba => [0.1, 0.3, 0.9, 0.25],
            Depth => unreachable!(),
        }
    }

    #[track_caller]
    fn check(mode: EnvMode, base: BaseFormat, ct: [f32; 4], expected: [f32; 4]) {
        let env = TexEnv { mode, color: CC };
        let v = apply(&env, base, CF, ct, PRIMARY, &UNITS);
        assert!(
            v.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-6),
            "{mode:?} {base:?}: {v:?}, expected {expected:?}"
        );
    }

    #[test]
    fn the_five_functions_for_each_base_format() {
        // Cf = (.5, .4, .2, .8), Cc = (.2, .7, 1, .5); Lt = It = .6, Ct = (.1, .3, .9), At = .25.
        let rows: &[(EnvMode, [[f32; 4]; 6])] = &[
            (
                EnvMode::Replace,
                [
                    [0.5, 0.4, 0.2, 0.25], // ALPHA: Cf, At
                    [0.6, 0.6, 0.6, 0.8],  // L: Lt, Af
                    [0.6, 0.6, 0.6, 0.25], // LA: Lt, At
                    [0.6, 0.6, 0.6, 0.6],  // I: It, It
                    [0.1, 0.3, 0.9, 0.8],  // RGB: Ct, Af
                    [0.1, 0.3, 0.9, 0.25], // RGBA: Ct, At
                ],
            ),
            (
                EnvMode::Modulate,
                [
                    [0.5, 0.4, 0.2, 0.2],    // Cf, Af At = .8 * .25
                    [0.3, 0.24, 0.12, 0.8],  // Cf Lt = (.5, .4, .2) * .6, Af
                    [0.3, 0.24, 0.12, 0.2],  // Cf Lt, Af At
                    [0.3, 0.24, 0.12, 0.48], // Cf It, Af It = .8 * .6
                    [0.05, 0.12, 0.18, 0.8], // Cf Ct = (.5*.1, .4*.3, .2*.9), Af
                    [0.05, 0.12, 0.18, 0.2], // Cf Ct, Af At
                ],
            ),
            (
                EnvMode::Decal,
                [
                    CF, // undefined: Mesa passes Cf
                    CF,
                    CF,
                    CF,
                    [0.1, 0.3, 0.9, 0.8], // Ct, Af
                    // Cf (1 - At) + Ct At: .5*.75 + .1*.25 = .4, .4*.75 + .3*.25 = .375,
                    // .2*.75 + .9*.25 = .375; Af
                    [0.4, 0.375, 0.375, 0.8],
                ],
            ),
            (
                EnvMode::Blend,
                [
                    [0.5, 0.4, 0.2, 0.2], // Cf, Af At
                    // Cf (1 - Lt) + Cc Lt: .5*.4 + .2*.6 = .32, .4*.4 + .7*.6 = .58,
                    // .2*.4 + 1*.6 = .68; Af
                    [0.32, 0.58, 0.68, 0.8],
                    [0.32, 0.58, 0.68, 0.2], // ..., Af At
                    // ..., Af (1 - It) + Ac It = .8*.4 + .5*.6 = .62
                    [0.32, 0.58, 0.68, 0.62],
                    // Cf (1 - Ct) + Cc Ct: .5*.9 + .2*.1 = .47, .4*.7 + .7*.3 = .49,
                    // .2*.1 + 1*.9 = .92; Af
                    [0.47, 0.49, 0.92, 0.8],
                    [0.47, 0.49, 0.92, 0.2], // ..., Af At
                ],
            ),
            (
                EnvMode::Add,
                [
                    [0.5, 0.4, 0.2, 0.2], // Cf, Af At
                    [1.0, 1.0, 0.8, 0.8], // Cf + Lt: 1.1 -> 1, 1.0, .8; Af
                    [1.0, 1.0, 0.8, 0.2], // ..., Af At
                    [1.0, 1.0, 0.8, 1.0], // ..., Af + It = 1.4 -> 1
                    [0.6, 0.7, 1.0, 0.8], // Cf + Ct: .6, .7, 1.1 -> 1; Af
                    [0.6, 0.7, 1.0, 0.2], // ..., Af At
                ],
            ),
        ];
        let bases = [Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba];
        for (mode, expected) in rows {
            for (base, e) in bases.iter().zip(expected) {
                check(*mode, *base, ct(*base), *e);
            }
        }
        // Depth textures are passed with their depth texture mode as the base format.
        check(
            EnvMode::Modulate,
            Luminance,
            [0.5, 0.5, 0.5, 1.0],
            [0.25, 0.2, 0.1, 0.8],
        );
    }

    fn combine(rgb: CombineFunc, alpha: CombineFunc) -> Combine {
        Combine {
            rgb,
            alpha,
            ..Combine::default()
        }
    }

    #[test]
    fn combine_functions() {
        use CombineFunc::*;
        // Default sources and operands: Arg0 = texture (.1, .3, .9, .25),
        // Arg1 = previous (.5, .4, .2, .8), Arg2 = constant's alpha .5 (RGB) / alpha .5.
        let t = ct(Rgba);
        let rows: &[(CombineFunc, CombineFunc, [f32; 4])] = &[
            (Replace, Replace, [0.1, 0.3, 0.9, 0.25]),
            (Modulate, Modulate, [0.05, 0.12, 0.18, 0.2]),
            (Add, Add, [0.6, 0.7, 1.0, 1.0]), // 1.1 and 1.05 clamped
            // Arg0 + Arg1 - .5: .1, .2, .6; .25 + .8 - .5 = .55
            (AddSigned, AddSigned, [0.1, 0.2, 0.6, 0.55]),
            // Arg0 * .5 + Arg1 * .5: .3, .35, .55; .25 * .5 + .8 * .5 = .525
            (Interpolate, Interpolate, [0.3, 0.35, 0.55, 0.525]),
            // -.4 -> 0, -.1 -> 0, .7; -.55 -> 0
            (Subtract, Subtract, [0.0, 0.0, 0.7, 0.0]),
        ];
        for (rgb, alpha, e) in rows {
            check(EnvMode::Combine(combine(*rgb, *alpha)), Rgba, t, *e);
        }
        // DOT3 with Arg1 = primary (.6, .5, .7): 4 ((.1-.5)(.6-.5) + (.3-.5)(.5-.5)
        // + (.9-.5)(.7-.5)) = 4 (-.04 + 0 + .08) = .16; alpha by COMBINE_ALPHA (modulate:
        // .25 * .8 = .2) for DOT3_RGB, the dot product for DOT3_RGBA.
        let mut c = combine(Dot3Rgb, Modulate);
        c.src_rgb[1] = CombineSource::PrimaryColor;
        check(EnvMode::Combine(c), Rgba, t, [0.16, 0.16, 0.16, 0.2]);
        c.rgb = Dot3Rgba;
        check(EnvMode::Combine(c), Rgba, t, [0.16; 4]);
        // RGB_SCALE 2 doubles it, alpha included for DOT3_RGBA (as Mesa).
        c.scale_rgb = 2.0;
        check(EnvMode::Combine(c), Rgba, t, [0.32; 4]);
        // A negative dot product clamps to 0: Arg1 = previous: 4 (0 + .02 - .12) = -.4.
        c.src_rgb[1] = CombineSource::Previous;
        check(EnvMode::Combine(c), Rgba, t, [0.0; 4]);
    }

    #[test]
    fn combine_operands_sources_and_scales() {
        use CombineFunc::*;
        use CombineOperand::*;
        use CombineSource::*;
        let t = ct(Rgba);
        let mut c = combine(Replace, Replace);
        // Operands on Arg0 = texture (.1, .3, .9, .25).
        for (op, e) in [
            (SrcColor, [0.1, 0.3, 0.9]),
            (OneMinusSrcColor, [0.9, 0.7, 0.1]),
            (SrcAlpha, [0.25; 3]),
            (OneMinusSrcAlpha, [0.75; 3]),
        ] {
            c.op_rgb[0] = op;
            check(EnvMode::Combine(c), Rgba, t, [e[0], e[1], e[2], 0.25]);
        }
        c.op_rgb[0] = SrcColor;
        c.op_alpha[0] = OneMinusSrcAlpha;
        check(EnvMode::Combine(c), Rgba, t, [0.1, 0.3, 0.9, 0.75]);
        c.op_alpha[0] = SrcAlpha;
        // Sources.
        for (src, e) in [
            (Texture, t),
            (TextureUnit(2), UNITS[2]),
            (Constant, CC),
            (PrimaryColor, PRIMARY),
            (Previous, CF),
        ] {
            c.src_rgb[0] = src;
            c.src_alpha[0] = src;
            check(EnvMode::Combine(c), Rgba, t, e);
        }
        // Scales: MODULATE * 4 / * 2: (.05, .12, .18) * 4 = (.2, .48, .72), .2 * 2 = .4.
        let mut c = combine(Modulate, Modulate);
        c.scale_rgb = 4.0;
        c.scale_alpha = 2.0;
        check(EnvMode::Combine(c), Rgba, t, [0.2, 0.48, 0.72, 0.4]);
        // ADD_SIGNED * 4: (.1, .2, .6) * 4 = (.4, .8, 2.4 -> 1); .55 * 2 = 1.1 -> 1.
        c.rgb = AddSigned;
        c.alpha = AddSigned;
        check(EnvMode::Combine(c), Rgba, t, [0.4, 0.8, 1.0, 1.0]);
        // INTERPOLATE with Arg2 = primary's color, one minus: (.4, .5, .3):
        // .1*.4 + .5*.6 = .34, .3*.5 + .4*.5 = .35, .9*.3 + .2*.7 = .41;
        // alpha Arg2 = 1 - primary alpha = .1: .25*.1 + .8*.9 = .745.
        let mut c = combine(Interpolate, Interpolate);
        c.src_rgb[2] = PrimaryColor;
        c.op_rgb[2] = OneMinusSrcColor;
        c.src_alpha[2] = PrimaryColor;
        c.op_alpha[2] = OneMinusSrcAlpha;
        check(EnvMode::Combine(c), Rgba, t, [0.34, 0.35, 0.41, 0.745]);
    }
}
