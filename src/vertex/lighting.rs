//! The lighting equation of GL 1.5 section 2.14.1, for one vertex and one face.

use glam::{Vec3, Vec3A, Vec4};

use crate::state::derived::LightSetup;
use crate::state::lighting::Material;

/// The lit color of a vertex at eye position `eye` with (transformed) normal `n`, using
/// material `m`. Returns the primary color plus, when the specular color is separate, the
/// secondary color added (each clamped to [0, 1] first). Alpha is the material's diffuse alpha.
pub fn shade(setup: &LightSetup, m: &Material, eye: Vec4, n: Vec3) -> Vec4 {
    // Vec3A: the 16-byte SIMD form, so dot products and normalization vectorize.
    let n = Vec3A::from(n);
    let v = if eye.w == 1.0 || eye.w == 0.0 {
        Vec3A::from_vec4(eye)
    } else {
        Vec3A::from_vec4(eye) / eye.w
    };
    let view_dir = if setup.local_viewer {
        (-v).normalize_or_zero()
    } else {
        Vec3A::Z
    };
    let (m_amb, m_dif, m_spe) = (
        Vec3A::from_vec4(m.ambient),
        Vec3A::from_vec4(m.diffuse),
        Vec3A::from_vec4(m.specular),
    );
    let mut color = Vec3A::from_vec4(m.emission) + m_amb * Vec3A::from_vec4(setup.model_ambient);
    let mut spec_sum = Vec3A::ZERO;
    for l in &setup.lights {
        let (to_light, factor) = if l.positional {
            let d = Vec3A::from(l.point) - v;
            let dist = d.length();
            let unit = if dist > 0.0 { d / dist } else { Vec3A::ZERO };
            let k = l.attenuation;
            let denom = k.x + k.y * dist + k.z * dist * dist;
            let mut factor = if denom != 0.0 { 1.0 / denom } else { 0.0 };
            if let Some((dir, cos_cutoff, exponent)) = l.spot {
                let cos_angle = (-unit).dot(Vec3A::from(dir));
                factor *= if cos_angle >= cos_cutoff {
                    spot_power(cos_angle.max(0.0), exponent)
                } else {
                    0.0
                };
            }
            (unit, factor)
        } else {
            (Vec3A::from(l.direction), 1.0)
        };
        if factor == 0.0 {
            continue;
        }
        let mut term = m_amb * Vec3A::from_vec4(l.ambient);
        let n_dot_l = n.dot(to_light);
        if n_dot_l > 0.0 {
            term += n_dot_l * m_dif * Vec3A::from_vec4(l.diffuse);
            // A directional light seen by an infinite viewer has one half vector.
            let h = match l.half {
                Some(h) if !setup.local_viewer => Vec3A::from(h),
                _ => (to_light + view_dir).normalize_or_zero(),
            };
            let n_dot_h = n.dot(h);
            if n_dot_h > 0.0 {
                let s = spot_power(n_dot_h, m.shininess);
                let spec = s * m_spe * Vec3A::from_vec4(l.specular);
                if setup.separate_specular {
                    spec_sum += factor * spec;
                } else {
                    term += spec;
                }
            }
        }
        color += factor * term;
    }
    let mut rgb = color.clamp(Vec3A::ZERO, Vec3A::ONE);
    if setup.separate_specular {
        rgb += spec_sum.clamp(Vec3A::ZERO, Vec3A::ONE);
    }
    rgb.extend(m.diffuse.w.clamp(0.0, 1.0))
}

/// `base^exponent` for base in [0, 1], with 0^0 = 1 as C's `pow`. Whole exponents (the
/// usual shininess and spot exponents) are computed by repeated squaring, several times
/// faster than `powf` and as accurate for these ranges.
fn spot_power(base: f32, exponent: f32) -> f32 {
    if exponent == 0.0 {
        1.0
    } else if exponent.fract() == 0.0 && exponent <= 128.0 {
        // Exponentiation by squaring, inline (powi is a call into compiler-builtins).
        let (mut result, mut square, mut e) = (1.0f32, base, exponent as u32);
        while e != 0 {
            if e & 1 != 0 {
                result *= square;
            }
            square *= square;
            e >>= 1;
        }
        result
    } else {
        base.powf(exponent)
    }
}

#[cfg(test)]
mod tests {
    //! The lighting equation against an independent f64 transcription of GL 1.5 section
    //! 2.14.1, over random lights, materials and vertices.
    use super::*;

    struct Rng(u64);
    impl Rng {
        fn f(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn v3(&mut self, s: f64) -> [f64; 3] {
            [
                (self.f() * 2.0 - 1.0) * s,
                (self.f() * 2.0 - 1.0) * s,
                (self.f() * 2.0 - 1.0) * s,
            ]
        }
        fn color(&mut self) -> [f64; 4] {
            [self.f(), self.f(), self.f(), self.f()]
        }
    }

    type V3 = [f64; 3];
    fn sub(a: V3, b: V3) -> V3 {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
    }
    fn dot(a: V3, b: V3) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    fn unit(a: V3) -> V3 {
        let l = dot(a, a).sqrt();
        [a[0] / l, a[1] / l, a[2] / l]
    }

    struct RefLight {
        amb: [f64; 4],
        dif: [f64; 4],
        spe: [f64; 4],
        pos: [f64; 4],
        spot_dir: V3,
        spot_exp: f64,
        spot_cut: f64,
        k: V3,
    }

    struct RefMaterial {
        e: [f64; 4],
        a: [f64; 4],
        d: [f64; 4],
        s: [f64; 4],
        shininess: f64,
    }

    /// The spec's equation, written out directly, with Mesa's convention that spot lights
    /// only affect positional lights.
    fn reference(
        lights: &[RefLight],
        scene: [f64; 4],
        local_viewer: bool,
        separate: bool,
        m: &RefMaterial,
        v: V3,
        n: V3,
    ) -> [f64; 4] {
        let mut c = [0.0; 3];
        let mut spec = [0.0; 3];
        for i in 0..3 {
            c[i] = m.e[i] + m.a[i] * scene[i];
        }
        for l in lights {
            let (vp, att, spot) = if l.pos[3] != 0.0 {
                let p = [
                    l.pos[0] / l.pos[3],
                    l.pos[1] / l.pos[3],
                    l.pos[2] / l.pos[3],
                ];
                let dvec = sub(p, v);
                let dist = dot(dvec, dvec).sqrt();
                let vp = unit(dvec);
                let att = 1.0 / (l.k[0] + l.k[1] * dist + l.k[2] * dist * dist);
                let spot = if l.spot_cut == 180.0 {
                    1.0
                } else {
                    let cosang = dot([-vp[0], -vp[1], -vp[2]], unit(l.spot_dir));
                    if cosang >= l.spot_cut.to_radians().cos() {
                        cosang.max(0.0).powf(l.spot_exp)
                    } else {
                        0.0
                    }
                };
                (vp, att, spot)
            } else {
                (unit([l.pos[0], l.pos[1], l.pos[2]]), 1.0, 1.0)
            };
            let ve = if local_viewer {
                unit([-v[0], -v[1], -v[2]])
            } else {
                [0.0, 0.0, 1.0]
            };
            let ndl = dot(n, vp);
            let f = if ndl > 0.0 { 1.0 } else { 0.0 };
            let h = unit([vp[0] + ve[0], vp[1] + ve[1], vp[2] + ve[2]]);
            let ndh = dot(n, h).max(0.0);
            let sp = if ndh > 0.0 {
                ndh.powf(m.shininess)
            } else {
                0.0
            };
            for i in 0..3 {
                let amb = m.a[i] * l.amb[i];
                let dif = ndl.max(0.0) * m.d[i] * l.dif[i];
                let spc = f * sp * m.s[i] * l.spe[i];
                if separate {
                    c[i] += att * spot * (amb + dif);
                    spec[i] += att * spot * spc;
                } else {
                    c[i] += att * spot * (amb + dif + spc);
                }
            }
        }
        let mut out = [0.0; 4];
        for i in 0..3 {
            out[i] = c[i].clamp(0.0, 1.0)
                + if separate {
                    spec[i].clamp(0.0, 1.0)
                } else {
                    0.0
                };
        }
        out[3] = m.d[3].clamp(0.0, 1.0);
        out
    }

    /// Rounds through f32, so both sides start from the same numbers.
    fn r4(a: [f64; 4]) -> [f64; 4] {
        a.map(|x| x as f32 as f64)
    }
    fn r3(a: V3) -> V3 {
        a.map(|x| x as f32 as f64)
    }
    fn v4(a: [f64; 4]) -> Vec4 {
        Vec4::new(a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32)
    }
    fn v3(a: V3) -> Vec3 {
        Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32)
    }

    #[test]
    fn matches_the_spec_equation_in_f64() {
        let mut r = Rng(0x9E3779B97F4A7C15);
        for case in 0..3000 {
            let mut state = crate::state::LightingState {
                enabled: true,
                ..Default::default()
            };
            let mut refs = Vec::new();
            for i in 0..1 + case % 4 {
                let positional = r.f() < 0.6;
                let p = r.v3(5.0);
                let spot = positional && r.f() < 0.5;
                let l = RefLight {
                    amb: r4(r.color()),
                    dif: r4(r.color()),
                    spe: r4(r.color()),
                    pos: r4([p[0], p[1], p[2], if positional { 0.5 + r.f() } else { 0.0 }]),
                    spot_dir: r3(r.v3(1.0)),
                    spot_exp: if spot { (r.f() * 40.0).floor() } else { 0.0 },
                    spot_cut: if spot {
                        (10.0 + r.f() * 80.0).floor()
                    } else {
                        180.0
                    },
                    k: r3([0.5 + r.f(), r.f() * 0.3, r.f() * 0.1]),
                };
                let light = &mut state.lights[i];
                light.enabled = true;
                light.ambient = v4(l.amb);
                light.diffuse = v4(l.dif);
                light.specular = v4(l.spe);
                light.position = v4(l.pos);
                light.spot_direction = v3(l.spot_dir);
                light.spot_exponent = l.spot_exp as f32;
                light.spot_cutoff = l.spot_cut as f32;
                light.constant_attenuation = l.k[0] as f32;
                light.linear_attenuation = l.k[1] as f32;
                light.quadratic_attenuation = l.k[2] as f32;
                refs.push(l);
            }
            state.local_viewer = r.f() < 0.5;
            state.separate_specular = r.f() < 0.5;
            let scene = r4(r.color());
            state.model_ambient = v4(scene);
            let mut derived = crate::state::derived::Derived::default();
            derived.validate(
                &crate::state::TransformState::new(1, 1),
                &state,
                &crate::state::RasterState::default(),
                &crate::state::FragmentState::new(1, 1),
                (1, 1),
                true,
            );
            let setup = derived.lighting.expect("lighting on");
            let m = RefMaterial {
                e: r4(r.color()),
                a: r4(r.color()),
                d: r4(r.color()),
                s: r4(r.color()),
                shininess: (r.f() * 128.0).floor(),
            };
            let mat = Material {
                ambient: v4(m.a),
                diffuse: v4(m.d),
                specular: v4(m.s),
                emission: v4(m.e),
                shininess: m.shininess as f32,
            };
            let v = r3(r.v3(3.0));
            let n = r3(unit(r.v3(1.0)));
            let expected = reference(
                &refs,
                scene,
                state.local_viewer,
                state.separate_specular,
                &m,
                v,
                n,
            );
            let got = shade(&setup, &mat, v3(v).extend(1.0), v3(n));
            for i in 0..4 {
                let err = (got[i] as f64 - expected[i]).abs();
                assert!(
                    err < 2e-4,
                    "case {case} channel {i}: got {} expected {}",
                    got[i],
                    expected[i]
                );
            }
        }
    }
}
